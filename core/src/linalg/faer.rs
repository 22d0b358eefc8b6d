//! The kernels of [`super`] computed by faer (the default backend; builds for wasm32).

use super::{par, view, view_mut};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor as llt;
use faer::linalg::evd;
use faer::linalg::triangular_solve;
use faer::{MatMut, MatRef};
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

/// B ← diag(L, …, L)⁻¹ B (or diag(L, …, L)⁻ᵀ B when `transpose`) with `blocks` copies of the
/// n × n lower-triangular `l`: each block of n rows of B is solved on its own, the blocks side
/// by side ([`crate::threads::join`]). Each block's solve is the same call on the same rows
/// whichever thread makes it, so the result does not depend on the threads.
pub(super) fn solve_lower_blocks(
    l: &DMatrix<f64>,
    b: &mut DMatrix<f64>,
    blocks: usize,
    transpose: bool,
) {
    fn solve(l: MatRef<'_, f64>, rows: MatMut<'_, f64>, blocks: usize, transpose: bool) {
        if blocks > 1 {
            let half = blocks / 2;
            let (top, bottom) = rows.split_at_row_mut(half * l.nrows());
            crate::threads::join(
                || solve(l, top, half, transpose),
                || solve(l, bottom, blocks - half, transpose),
            );
        } else if transpose {
            triangular_solve::solve_upper_triangular_in_place(l.transpose(), rows, par());
        } else {
            triangular_solve::solve_lower_triangular_in_place(l, rows, par());
        }
    }
    assert_eq!(blocks * l.nrows(), b.nrows(), "row blocks out of range");
    solve(view(l), view_mut(b), blocks, transpose);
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
