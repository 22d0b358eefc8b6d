//! The generalised symmetric eigenproblem K Φ = M Φ Ω (eq. 6-7, method.md §3), by Cholesky
//! reduction to a standard one.
//!
//! With M = L Lᵀ: C = L⁻¹ K L⁻ᵀ is symmetric with the same eigenvalues; C = U Ω Uᵀ with U
//! orthogonal gives Φ = L⁻ᵀ U, and ΦᵀMΦ = UᵀU = I, ΦᵀKΦ = Ω. This is LAPACK's dsygvd
//! algorithm (scipy.linalg.eigh(K, M)); the kernels are faer's (see the crate's `linalg` module). The
//! element's M = diag(M_uu, M_uu) is detected and only M_uu is factored.

use super::ModalError;
use crate::linalg::{self, Cholesky};
use nalgebra::DMatrix;

/// Relative size below which a negative eigenvalue of a positive semi-definite K is rounding
/// (the reduction is backward stable: errors are ~ n ε ‖K‖ ‖M⁻¹‖).
const NEGATIVE_TOLERANCE: f64 = 1e-8;

/// Eigenvalues ω² ascending and mass-normalised eigenvectors of K Φ = M Φ Ω, for symmetric
/// positive definite M and symmetric positive semi-definite K (only lower triangles are
/// read). Eigenvalues that rounding pushes below zero, by less than a 1e-8 fraction of the
/// largest, are reported as 0. Each eigenvector's sign is fixed so that its component of
/// largest magnitude is positive.
pub fn generalized_eigen(
    mass: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
) -> Result<(Vec<f64>, DMatrix<f64>), ModalError> {
    let n = mass.nrows();
    if !mass.is_square() || stiffness.shape() != mass.shape() {
        return Err(ModalError::Dimensions {
            mass: mass.shape(),
            stiffness: stiffness.shape(),
        });
    }
    if n == 0 {
        return Err(ModalError::Empty);
    }
    if mass.iter().chain(stiffness.iter()).any(|v| !v.is_finite()) {
        return Err(ModalError::NonFinite);
    }
    let chol = factor_mass(mass).ok_or(ModalError::MassNotPositiveDefinite)?;
    factored_eigen(&chol, stiffness)
}

/// [`generalized_eigen`] with M given by its Cholesky factor (a model's
/// [`crate::fem::Model::mass_factor`], made when M was): the same arithmetic from the
/// reduction on. Errors as there for K; its order must be the factor's.
pub fn factored_eigen(
    chol: &Cholesky,
    stiffness: &DMatrix<f64>,
) -> Result<(Vec<f64>, DMatrix<f64>), ModalError> {
    let n = chol.order();
    if stiffness.shape() != (n, n) {
        return Err(ModalError::Dimensions {
            mass: (n, n),
            stiffness: stiffness.shape(),
        });
    }
    if n == 0 {
        return Err(ModalError::Empty);
    }
    if stiffness.iter().any(|v| !v.is_finite()) {
        return Err(ModalError::NonFinite);
    }

    let c = chol.reduce(stiffness);
    let (mut values, mut phi) = linalg::symmetric_eigen(&c).ok_or(ModalError::NoConvergence)?;
    chol.solve_lt_in_place(&mut phi);

    let top = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if let Some(&low) = values.first() {
        if low < -NEGATIVE_TOLERANCE * top {
            return Err(ModalError::StiffnessIndefinite {
                eigenvalue: low,
                largest: top,
            });
        }
    }
    for v in &mut values {
        *v = v.max(0.0);
    }
    for mut col in phi.column_iter_mut() {
        let big = col
            .iter()
            .fold(0.0f64, |a, &x| if x.abs() > a.abs() { x } else { a });
        if big < 0.0 {
            col.neg_mut();
        }
    }
    Ok((values, phi))
}

/// Cholesky factor of M, exploiting M = diag(M_uu, M_uu) (method.md §1) when M has that
/// structure exactly: factoring and applying the m × m block halves the reduction's work.
fn factor_mass(mass: &DMatrix<f64>) -> Option<Cholesky> {
    let n = mass.nrows();
    let h = n / 2;
    let block_diagonal = n % 2 == 0
        && h > 0
        && mass.view((h, 0), (h, h)).iter().all(|&v| v == 0.0)
        && mass.view((0, 0), (h, h)) == mass.view((h, h), (h, h));
    if block_diagonal {
        Cholesky::block_diagonal(mass.view((0, 0), (h, h)).clone_owned(), 2)
    } else {
        Cholesky::new(mass)
    }
}
