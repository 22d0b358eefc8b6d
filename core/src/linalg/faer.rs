//! The kernels of [`super`] computed by faer (the default backend; builds for wasm32).

use super::{par, view, view_mut};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor as llt;
use faer::linalg::evd;
use faer::linalg::triangular_solve;
use faer::reborrow::ReborrowMut;
use nalgebra::DMatrix;

/// This backend's name, [`super::BACKEND`].
pub(super) const NAME: &str = "faer";

/// Overwrites the lower triangle of the symmetric `a` with its Cholesky factor L (A = L Lᵀ);
/// `false` when a pivot is not positive. The upper triangle is left as it was.
pub(super) fn factor_lower(a: &mut DMatrix<f64>) -> bool {
    let n = a.nrows();
    let mut mem = MemBuffer::new(llt::cholesky_in_place_scratch::<f64>(
        n,
        par(),
        Default::default(),
    ));
    llt::cholesky_in_place(
        view_mut(a),
        Default::default(),
        par(),
        MemStack::new(&mut mem),
        Default::default(),
    )
    .is_ok()
}

/// B[r, :] ← L⁻¹ B[r, :] (or L⁻ᵀ B[r, :] when `transpose`) for the rows r = `row0`..`row0` + n
/// of B, with L the n × n lower-triangular `l`.
pub(super) fn solve_lower(l: &DMatrix<f64>, b: &mut DMatrix<f64>, row0: usize, transpose: bool) {
    let n = l.nrows();
    let mut all = view_mut(b);
    let rows = all.rb_mut().subrows_mut(row0, n);
    if transpose {
        triangular_solve::solve_upper_triangular_in_place(view(l).transpose(), rows, par());
    } else {
        triangular_solve::solve_lower_triangular_in_place(view(l), rows, par());
    }
}

/// Eigenvalues ascending and, when `vectors`, orthonormal eigenvectors of the symmetric
/// finite `a` (lower triangle read); `None` when the iteration does not converge.
pub(super) fn symmetric_evd(
    a: &DMatrix<f64>,
    vectors: bool,
) -> Option<(Vec<f64>, Option<DMatrix<f64>>)> {
    let n = a.nrows();
    let compute = if vectors {
        evd::ComputeEigenvectors::Yes
    } else {
        evd::ComputeEigenvectors::No
    };
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut u = vectors.then(|| DMatrix::<f64>::zeros(n, n));
    let mut mem = MemBuffer::new(evd::self_adjoint_evd_scratch::<f64>(
        n,
        compute,
        par(),
        Default::default(),
    ));
    evd::self_adjoint_evd(
        view(a),
        s.as_mut(),
        u.as_mut().map(view_mut),
        par(),
        MemStack::new(&mut mem),
        Default::default(),
    )
    .ok()?;
    let values: Vec<f64> = s.column_vector().iter().copied().collect();
    Some((values, u))
}
