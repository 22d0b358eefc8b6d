//! Dense linear-algebra kernels on nalgebra matrices.
//!
//! This is the one place the numerical backend is chosen. nalgebra stays the type at every
//! public API; its `DMatrix` is column-major and contiguous like faer's `Mat` and LAPACK's
//! arrays, so the kernels work on the same memory without copies.
//!
//! - By default the kernels are faer's ([`faer`](self::faer) module): its blocked, SIMD
//!   Cholesky, triangular solves, products and symmetric eigensolver are several times faster
//!   than nalgebra's at the orders of a contour model (2m = 400..2000), and it builds for
//!   `wasm32-unknown-unknown` without threads.
//! - With the crate feature `lapack` (native only) the Cholesky factor, the triangular solves
//!   and the symmetric eigensolver are LAPACK's dpotrf, dtrtrs and dsyevd from the system's
//!   OpenBLAS (Debian: `libopenblas-dev`), which is what `scipy.linalg.eigh` runs: about 1.25×
//!   faster than faer's eigensolver at order 1000 (`examples/bench_eigen.rs`). Products stay
//!   faer's.
//!
//! With the crate feature `parallel` the kernels may use threads: rayon's global pool for faer,
//! OpenBLAS's own threads for LAPACK; without it both run on the calling thread.

#[cfg(all(feature = "lapack", target_arch = "wasm32"))]
compile_error!("the `lapack` feature links the system's OpenBLAS and is for native builds only");

#[cfg(not(feature = "lapack"))]
mod faer;
#[cfg(feature = "lapack")]
mod lapack;

#[cfg(not(feature = "lapack"))]
use self::faer as backend;
#[cfg(feature = "lapack")]
use self::lapack as backend;

use ::faer::linalg::matmul::matmul;
use ::faer::linalg::matmul::triangular::{self, BlockStructure as Structure};
use ::faer::linalg::triangular_inverse;
use ::faer::{Accum, MatMut, MatRef, Par};
use nalgebra::{DMatrix, DVector};

/// The name of the backend this build computes the kernels with.
pub const BACKEND: &str = backend::NAME;

/// The parallelism faer may use: rayon's global pool when the `parallel` feature is on.
fn par() -> Par {
    #[cfg(feature = "parallel")]
    {
        Par::rayon(0)
    }
    #[cfg(not(feature = "parallel"))]
    {
        Par::Seq
    }
}

/// faer's view of a whole nalgebra matrix (same memory, column-major).
fn view(a: &DMatrix<f64>) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(a.as_slice(), a.nrows(), a.ncols())
}

/// faer's mutable view of a whole nalgebra matrix.
fn view_mut(a: &mut DMatrix<f64>) -> MatMut<'_, f64> {
    let (r, c) = a.shape();
    MatMut::from_column_major_slice_mut(a.as_mut_slice(), r, c)
}

/// A lower-triangular Cholesky factor L of a symmetric positive definite matrix, A = L Lᵀ,
/// possibly block diagonal: A = diag(B, …, B) with `blocks` copies of one block B = L_B L_Bᵀ,
/// as the element's mass matrix is (method.md §1). Factoring and applying only L_B does the
/// same arithmetic as the dense factor restricted to its non-zero blocks.
#[derive(Clone, Debug)]
pub struct Cholesky {
    l: DMatrix<f64>,
    blocks: usize,
}

impl Cholesky {
    /// Factors the symmetric matrix `a` (only its lower triangle is read); `None` when a
    /// pivot is not positive, i.e. `a` is not numerically positive definite.
    pub fn new(a: &DMatrix<f64>) -> Option<Cholesky> {
        Cholesky::block_diagonal(a.clone(), 1)
    }

    /// Factors diag(B, …, B) with `blocks` copies of the symmetric block `b`, factored in its
    /// own storage (a block copied out of a larger matrix is not copied again).
    pub fn block_diagonal(b: DMatrix<f64>, blocks: usize) -> Option<Cholesky> {
        if !b.is_square() || blocks == 0 {
            return None;
        }
        let mut l = b;
        if !backend::factor_lower(&mut l) {
            return None;
        }
        l.fill_upper_triangle(0.0, 1);
        Some(Cholesky { l, blocks })
    }

    /// Order of the factored matrix.
    pub fn order(&self) -> usize {
        self.l.nrows() * self.blocks
    }

    /// B ← L⁻¹ B (the tests' independent check of [`Cholesky::reduce`]).
    #[cfg(test)]
    pub fn solve_l_in_place(&self, b: &mut DMatrix<f64>) {
        self.solve_blocks(b, false);
    }

    /// B ← L⁻ᵀ B.
    pub fn solve_lt_in_place(&self, b: &mut DMatrix<f64>) {
        self.solve_blocks(b, true);
    }

    /// Applies L_B⁻¹ (or L_B⁻ᵀ) to each block of rows of B.
    fn solve_blocks(&self, b: &mut DMatrix<f64>, transpose: bool) {
        backend::solve_lower_blocks(&self.l, b, self.blocks, transpose);
    }

    /// A⁻¹ = L⁻ᵀ L⁻¹ (LAPACK's dpotri): L_B⁻¹ formed once, then the lower triangle of the
    /// triangular product, mirrored, so the inverse is exactly symmetric. n³/3 + n³/3 flops per
    /// block, where solving against the identity took 2n³.
    pub fn inverse(&self) -> DMatrix<f64> {
        let linv = self.block_inverse();
        let mut block = DMatrix::zeros(linv.nrows(), linv.nrows());
        triangular_matmul(
            view_mut(&mut block),
            Structure::TriangularLower,
            view(&linv).transpose(),
            Structure::TriangularUpper,
            view(&linv),
            Structure::TriangularLower,
        );
        block.fill_upper_triangle_with_lower_triangle();
        self.block_diagonal_of(block)
    }

    /// C = L⁻¹ K L⁻ᵀ for the symmetric `k` (its lower triangle read): the reduction of
    /// K Φ = A Φ Ω to the standard problem C U = U Ω (method.md §3). Block by block,
    /// C_ij = L_B⁻¹ K_ij L_B⁻ᵀ for i ≥ j with L_B⁻¹ formed once and only the lower triangles
    /// of the diagonal blocks computed, then mirrored, so C is exactly symmetric. For the
    /// element's M = diag(M_uu, M_uu) of order 2m: 5m³ flops, where two triangular solves of
    /// the whole K took 8m³.
    pub fn reduce(&self, k: &DMatrix<f64>) -> DMatrix<f64> {
        let n = self.order();
        assert_eq!(
            k.shape(),
            (n, n),
            "the matrix reduced must be of the factor's order"
        );
        let linv = self.block_inverse();
        let h = linv.nrows();
        let mut c = DMatrix::zeros(n, n);
        let mut y = DMatrix::zeros(h, h);
        for j in 0..self.blocks {
            for i in j..self.blocks {
                // A diagonal block is read from its lower triangle alone; the others are in
                // K's lower triangle whole and are read in place.
                let diagonal = (i == j).then(|| {
                    let mut kii = k.view((i * h, i * h), (h, h)).clone_owned();
                    kii.fill_upper_triangle_with_lower_triangle();
                    kii
                });
                let kij = match &diagonal {
                    Some(kii) => view(kii),
                    None => view(k).submatrix(i * h, j * h, h, h),
                };
                // Y = L_B⁻¹ K_ij, then C_ij = Y L_B⁻ᵀ (only its lower triangle when i = j).
                triangular_matmul(
                    view_mut(&mut y),
                    Structure::Rectangular,
                    view(&linv),
                    Structure::TriangularLower,
                    kij,
                    Structure::Rectangular,
                );
                triangular_matmul(
                    view_mut(&mut c).submatrix_mut(i * h, j * h, h, h),
                    if diagonal.is_some() {
                        Structure::TriangularLower
                    } else {
                        Structure::Rectangular
                    },
                    view(&y),
                    Structure::Rectangular,
                    view(&linv).transpose(),
                    Structure::TriangularUpper,
                );
            }
        }
        c.fill_upper_triangle_with_lower_triangle();
        c
    }

    /// L_B⁻¹, lower triangular (its upper triangle zero).
    fn block_inverse(&self) -> DMatrix<f64> {
        let h = self.l.nrows();
        let mut linv = DMatrix::zeros(h, h);
        triangular_inverse::invert_lower_triangular(view_mut(&mut linv), view(&self.l), par());
        linv
    }

    /// diag(B, …, B) with this factor's number of blocks.
    fn block_diagonal_of(&self, block: DMatrix<f64>) -> DMatrix<f64> {
        if self.blocks == 1 {
            return block;
        }
        let h = block.nrows();
        let mut whole = DMatrix::zeros(self.order(), self.order());
        for b in 0..self.blocks {
            whole.view_mut((b * h, b * h), (h, h)).copy_from(&block);
        }
        whole
    }
}

/// dst ← lhs rhs over `dst_part` of dst, reading the parts of lhs and rhs that their
/// structures name (faer's triangular products: the flops of the zero triangles are skipped).
fn triangular_matmul(
    dst: MatMut<'_, f64>,
    dst_part: Structure,
    lhs: MatRef<'_, f64>,
    lhs_part: Structure,
    rhs: MatRef<'_, f64>,
    rhs_part: Structure,
) {
    triangular::matmul(
        dst,
        dst_part,
        Accum::Replace,
        lhs,
        lhs_part,
        rhs,
        rhs_part,
        1.0,
        par(),
    );
}

/// Eigenvalues of a symmetric matrix (lower triangle read), ascending; `None` when the
/// iteration fails to converge or the input is not finite. The tests' independent check of
/// definiteness and of the element's condition estimate.
#[cfg(test)]
pub fn symmetric_eigenvalues(a: &DMatrix<f64>) -> Option<Vec<f64>> {
    symmetric_evd(a, false).map(|(values, _)| values)
}

/// Eigen decomposition A = U diag(λ) Uᵀ of a symmetric matrix (lower triangle read):
/// eigenvalues ascending, orthonormal eigenvectors as the columns of U.
pub fn symmetric_eigen(a: &DMatrix<f64>) -> Option<(Vec<f64>, DMatrix<f64>)> {
    symmetric_evd(a, true).map(|(values, u)| (values, u.unwrap_or_default()))
}

fn symmetric_evd(a: &DMatrix<f64>, vectors: bool) -> Option<(Vec<f64>, Option<DMatrix<f64>>)> {
    if !a.is_square() || a.iter().any(|v| !v.is_finite()) {
        return None;
    }
    backend::symmetric_evd(a, vectors)
}

/// The product A x: faer's kernel, about twice as fast as nalgebra's at the orders of a model
/// (the self-contact's line search multiplies by the modes a few times a step).
pub fn apply(a: &DMatrix<f64>, x: &DVector<f64>) -> DVector<f64> {
    let mut c = DVector::zeros(a.nrows());
    let cv = MatMut::from_column_major_slice_mut(c.as_mut_slice(), a.nrows(), 1);
    let xv = MatRef::from_column_major_slice(x.as_slice(), x.len(), 1);
    matmul(cv, Accum::Replace, view(a), xv, 1.0, par());
    c
}

/// The product Aᵀ x, as [`apply`].
pub fn apply_transposed(a: &DMatrix<f64>, x: &DVector<f64>) -> DVector<f64> {
    let mut c = DVector::zeros(a.ncols());
    let cv = MatMut::from_column_major_slice_mut(c.as_mut_slice(), a.ncols(), 1);
    let xv = MatRef::from_column_major_slice(x.as_slice(), x.len(), 1);
    matmul(cv, Accum::Replace, view(a).transpose(), xv, 1.0, par());
    c
}

/// The product A B.
pub fn product(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let mut c = DMatrix::zeros(a.nrows(), b.ncols());
    matmul(
        view_mut(&mut c),
        Accum::Replace,
        view(a),
        view(b),
        1.0,
        par(),
    );
    c
}

/// S X S for symmetric S and X, symmetrised: the congruence that maps Gaussian-basis
/// integrals to interpolation-basis ones (M = ρ A Γ A, method.md §1).
///
/// Both products are whole and the result is averaged with its transpose. (Forming only the
/// lower triangle of (S X) S takes a quarter less work, but with G's condition near 10¹⁰ M_uu
/// is positive definite only to rounding, and that form's rounding made a survey shape's M_uu
/// fail its Cholesky factor: warp_quality's blob-to-cardioid pair at 60 nodes.)
pub fn congruence(s: &DMatrix<f64>, x: &DMatrix<f64>) -> DMatrix<f64> {
    let mut c = product(&product(s, x), s);
    symmetrize(&mut c);
    c
}

/// Replaces A by (A + Aᵀ)/2.
fn symmetrize(a: &mut DMatrix<f64>) {
    let n = a.nrows().min(a.ncols());
    for j in 0..n {
        for i in (j + 1)..n {
            let v = 0.5 * (a[(i, j)] + a[(j, i)]);
            a[(i, j)] = v;
            a[(j, i)] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spd(n: usize) -> DMatrix<f64> {
        // A Gaussian kernel on scattered points plus a ridge: SPD and moderately conditioned.
        let pts: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let t = i as f64;
                ((t * 0.7).sin() * 3.0, (t * 1.3).cos() * 2.0 + 0.1 * t)
            })
            .collect();
        DMatrix::from_fn(n, n, |i, j| {
            let d2 = (pts[i].0 - pts[j].0).powi(2) + (pts[i].1 - pts[j].1).powi(2);
            (-d2).exp() + if i == j { 0.5 } else { 0.0 }
        })
    }

    #[test]
    fn cholesky_reconstructs_and_inverts() {
        let a = spd(40);
        let c = Cholesky::new(&a).unwrap();
        let l = &c.l;
        // Backward-stable factorisation: residual at rounding level of ‖A‖ (~1e-16 · n).
        assert!((l * l.transpose() - &a).amax() < 1e-12);
        assert!((&a * c.inverse() - DMatrix::identity(40, 40)).amax() < 1e-10);
        let mut not_pd = a.clone();
        not_pd[(3, 3)] = -1.0;
        assert!(Cholesky::new(&not_pd).is_none());
    }

    #[test]
    fn block_diagonal_factor_acts_like_the_dense_one() {
        let b = spd(15);
        let mut a = DMatrix::zeros(30, 30);
        a.view_mut((0, 0), (15, 15)).copy_from(&b);
        a.view_mut((15, 15), (15, 15)).copy_from(&b);
        let (dense, block) = (
            Cholesky::new(&a).unwrap(),
            Cholesky::block_diagonal(b.clone(), 2).unwrap(),
        );
        let rhs = DMatrix::from_fn(30, 7, |i, j| ((i * 7 + j) as f64).cos());
        for f in [Cholesky::solve_l_in_place, Cholesky::solve_lt_in_place] {
            let (mut x, mut y) = (rhs.clone(), rhs.clone());
            f(&dense, &mut x);
            f(&block, &mut y);
            // Same arithmetic on the non-zero blocks, up to operation order.
            assert!((x - y).amax() < 1e-12);
        }
        assert!((&a * block.inverse() - DMatrix::identity(30, 30)).amax() < 1e-10);
        // Three blocks, solved side by side: each block of rows is exactly what solving it
        // alone gives, whichever thread solved it.
        let (single, three) = (
            Cholesky::new(&b).unwrap(),
            Cholesky::block_diagonal(b.clone(), 3).unwrap(),
        );
        let rhs = DMatrix::from_fn(45, 7, |i, j| ((i * 7 + j) as f64).sin());
        for f in [Cholesky::solve_l_in_place, Cholesky::solve_lt_in_place] {
            let mut all = rhs.clone();
            f(&three, &mut all);
            for k in 0..3 {
                let mut alone = rhs.rows(15 * k, 15).clone_owned();
                f(&single, &mut alone);
                assert_eq!(all.rows(15 * k, 15), alone);
            }
        }
    }

    #[test]
    fn the_inverse_and_the_reduction_match_dense_inverses_and_are_symmetric() {
        // spd(n) has entries of order 1 and a ridge of 0.5, so ‖A⁻¹‖ ≤ 2: products of the
        // inverse factor agree with nalgebra's dense ones to 1e-12 (rounding, n ~ 40).
        let b = spd(20);
        let k = {
            let x = DMatrix::from_fn(40, 40, |i, j| ((i * 3 + j * 5) as f64 * 0.1).sin());
            &x * x.transpose()
        };
        for (factor, a) in [
            (Cholesky::new(&b).unwrap(), b.clone()),
            (Cholesky::block_diagonal(b.clone(), 2).unwrap(), {
                let mut a = DMatrix::zeros(40, 40);
                a.view_mut((0, 0), (20, 20)).copy_from(&b);
                a.view_mut((20, 20), (20, 20)).copy_from(&b);
                a
            }),
        ] {
            let n = a.nrows();
            let inverse = factor.inverse();
            assert_eq!(inverse, inverse.transpose());
            assert!((&inverse - a.clone().try_inverse().unwrap()).amax() < 1e-12);
            let linv = {
                let mut l = DMatrix::identity(n, n);
                factor.solve_l_in_place(&mut l);
                l
            };
            let k = k.view((0, 0), (n, n)).clone_owned();
            let c = factor.reduce(&k);
            assert_eq!(c, c.transpose());
            let dense = &linv * &k * linv.transpose();
            assert!((&c - dense).amax() < 1e-12 * k.amax());
            // Only K's lower triangle is read.
            let mut lower = k.clone();
            lower.fill_upper_triangle(f64::NAN, 1);
            assert_eq!(factor.reduce(&lower), c);
        }
    }

    #[test]
    fn the_congruence_is_symmetric_and_matches_nalgebra() {
        let (s, x) = (spd(25), spd(25) * 0.5 + DMatrix::identity(25, 25));
        let c = congruence(&s, &x);
        assert_eq!(c, c.transpose());
        // Entries of S X S are of order 25² here; rounding ~1e-16 of that per product.
        assert!((&c - &s * &x * &s).amax() < 1e-12 * c.amax());
    }

    #[test]
    fn eigen_decomposes() {
        let a = spd(30);
        let (values, u) = symmetric_eigen(&a).unwrap();
        assert!(values.windows(2).all(|w| w[0] <= w[1]));
        let recon = &u
            * DMatrix::from_diagonal(&nalgebra::DVector::from_vec(values.clone()))
            * u.transpose();
        assert!((recon - &a).amax() < 1e-12);
        assert!((u.transpose() * &u - DMatrix::identity(30, 30)).amax() < 1e-12);
        let only = symmetric_eigenvalues(&a).unwrap();
        for (x, y) in only.iter().zip(&values) {
            assert!((x - y).abs() < 1e-12);
        }
    }

    #[test]
    fn products_with_a_vector_match_nalgebra() {
        // Rounding only: faer sums in another order (1e-15 of entries of order 1).
        let a = DMatrix::from_fn(37, 23, |i, j| (i as f64 * 0.3 - j as f64 * 0.7).cos());
        let (x, y) = (
            DVector::from_fn(23, |i, _| (i as f64).sin()),
            DVector::from_fn(37, |i, _| (0.5 * i as f64).cos()),
        );
        assert!((apply(&a, &x) - &a * &x).amax() < 1e-13);
        assert!((apply_transposed(&a, &y) - a.tr_mul(&y)).amax() < 1e-13);
    }

    #[test]
    fn products_match_nalgebra() {
        let a = DMatrix::from_fn(7, 5, |i, j| (i as f64 - 2.0 * j as f64).sin());
        let b = DMatrix::from_fn(5, 3, |i, j| (i * j) as f64 + 0.5);
        assert!((product(&a, &b) - &a * &b).amax() < 1e-12);
    }
}
