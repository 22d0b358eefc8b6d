//! The kernels of [`super`] computed by LAPACK (dpotrf, dtrtrs, dsyevd) from the system's
//! OpenBLAS: crate feature `lapack`, native only.
//!
//! The calls are unsafe FFI; each passes column-major arrays whose leading dimension is the
//! nalgebra matrix's row count, which `DMatrix`'s contiguous storage guarantees, and checks
//! LAPACK's `info`.

use lapack_sys::{dpotrf_, dsyevd_, dtrtrs_};
use nalgebra::DMatrix;
use std::os::raw::c_int;
use std::sync::Once;

// The LAPACK symbols come from OpenBLAS, which bundles them; openblas_set_num_threads is its own.
#[link(name = "openblas")]
unsafe extern "C" {
    fn openblas_set_num_threads(threads: c_int);
}

/// OpenBLAS starts one thread per core; without the `parallel` feature the kernels run on the
/// calling thread, like faer's (on shared 2-core machines OpenBLAS's default threads made
/// scipy's eigh 7× slower, see `examples/bench_eigen.rs`).
fn init() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if !cfg!(feature = "parallel") {
            // SAFETY: sets a global thread count; no arguments to validate.
            unsafe { openblas_set_num_threads(1) }
        }
    });
}

/// An order or a leading dimension as LAPACK's 32-bit integer; `None` past `i32::MAX`.
fn int(n: usize) -> Option<c_int> {
    c_int::try_from(n).ok()
}

/// This backend's name, [`super::BACKEND`].
pub(super) const NAME: &str = "LAPACK (OpenBLAS)";

/// Overwrites the lower triangle of the symmetric `a` with its Cholesky factor L (A = L Lᵀ);
/// `false` when a pivot is not positive. The upper triangle is left as it was.
pub(super) fn factor_lower(a: &mut DMatrix<f64>) -> bool {
    init();
    let Some(n) = int(a.nrows()) else {
        return false;
    };
    let mut info: c_int = 0;
    // SAFETY: `a` is n × n, contiguous and column-major with leading dimension n.
    unsafe { dpotrf_(c"L".as_ptr(), &n, a.as_mut_ptr(), &n.max(1), &mut info) };
    info == 0
}

/// B ← diag(L, …, L)⁻¹ B (or diag(L, …, L)⁻ᵀ B when `transpose`) with `blocks` copies of the
/// n × n lower-triangular `l`, one block of n rows after the other (with `parallel`, OpenBLAS
/// threads each solve itself).
pub(super) fn solve_lower_blocks(
    l: &DMatrix<f64>,
    b: &mut DMatrix<f64>,
    blocks: usize,
    transpose: bool,
) {
    for k in 0..blocks {
        solve_lower(l, b, k * l.nrows(), transpose);
    }
}

/// B[r, :] ← L⁻¹ B[r, :] (or L⁻ᵀ B[r, :] when `transpose`) for the rows r = `row0`..`row0` + n
/// of B, with L the n × n lower-triangular `l`.
fn solve_lower(l: &DMatrix<f64>, b: &mut DMatrix<f64>, row0: usize, transpose: bool) {
    init();
    assert!(row0 + l.nrows() <= b.nrows(), "row block out of range");
    let (Some(n), Some(nrhs), Some(ldb)) = (int(l.nrows()), int(b.ncols()), int(b.nrows())) else {
        // Orders past i32::MAX would need 2³¹ rows of f64: no contour model gets there.
        unreachable!("matrix too large for LAPACK's 32-bit indices");
    };
    if n == 0 || nrhs == 0 {
        return;
    }
    let trans = if transpose { c"T" } else { c"N" }.as_ptr();
    let mut info: c_int = 0;
    // SAFETY: `l` is n × n with leading dimension n; the rows row0..row0+n of the column-major
    // `b` (leading dimension ldb ≥ n, checked above) start row0 elements into its storage.
    unsafe {
        dtrtrs_(
            c"L".as_ptr(),
            trans,
            c"N".as_ptr(),
            &n,
            &nrhs,
            l.as_ptr(),
            &n,
            b.as_mut_ptr().add(row0),
            &ldb,
            &mut info,
        )
    };
    // info > 0 is a zero on L's diagonal, which a successful Cholesky factor cannot have.
    debug_assert!(info == 0, "dtrtrs info = {info}");
}

/// Eigenvalues ascending and, when `vectors`, orthonormal eigenvectors of the symmetric
/// finite `a` (lower triangle read), by divide and conquer (dsyevd, as `scipy.linalg.eigh`);
/// `None` when the iteration does not converge.
pub(super) fn symmetric_evd(
    a: &DMatrix<f64>,
    vectors: bool,
) -> Option<(Vec<f64>, Option<DMatrix<f64>>)> {
    init();
    let n = int(a.nrows())?;
    if n == 0 {
        return Some((Vec::new(), vectors.then(|| DMatrix::zeros(0, 0))));
    }
    let jobz = if vectors { c"V" } else { c"N" }.as_ptr();
    let mut u = a.clone();
    let mut values = vec![0.0; a.nrows()];
    // dsyevd on `u` with the work arrays given: first a query (lengths -1), then the solve.
    let mut solve = |work: &mut [f64], lwork: c_int, iwork: &mut [c_int], liwork: c_int| {
        let mut info: c_int = 0;
        // SAFETY: `u` is n × n column-major with leading dimension n, `values` holds n values,
        // and `work`, `iwork` hold at least lwork, liwork values (one each in the query).
        unsafe {
            dsyevd_(
                jobz,
                c"L".as_ptr(),
                &n,
                u.as_mut_ptr(),
                &n,
                values.as_mut_ptr(),
                work.as_mut_ptr(),
                &lwork,
                iwork.as_mut_ptr(),
                &liwork,
                &mut info,
            )
        };
        info
    };
    let (mut lwork, mut liwork) = ([0.0f64], [0 as c_int]);
    if solve(&mut lwork, -1, &mut liwork, -1) != 0 {
        return None;
    }
    let mut work = vec![0.0; (lwork[0] as usize).max(1)];
    let mut iwork = vec![0 as c_int; (liwork[0] as usize).max(1)];
    let (lw, liw) = (int(work.len())?, int(iwork.len())?);
    let info = solve(&mut work, lw, &mut iwork, liw);
    (info == 0).then(|| (values, vectors.then_some(u)))
}
