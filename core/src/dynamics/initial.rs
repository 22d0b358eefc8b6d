//! Initial conditions of the morph: displacement, velocity and acceleration at t = 0
//! (eq. 18, 19, 22, method.md §5).
//!
//! The paper writes eq. 18 and 19 per node ("modal initial displacement"); we read them, as
//! method.md §5 does, as a nodal initial displacement U⁰ projected onto the kept modes:
//!
//! - U⁰_i = c_X (X₂,ᵢ' − X₁,ᵢ) for a matched node (eq. 18);
//! - U⁰_B = (c_X / k) R_B = c_X (T_B − X₁,B) for an unmatched one, 0 when k = 0 (eq. 22), with
//!   T_B its target point of eq. 21 ([`super::loads`]);
//! - X⁰ = Φᵀ M U⁰ (the M-orthogonal projection, exact when every mode is kept since
//!   Φᵀ M Φ = I), Ẋ⁰ = c_V X⁰ (eq. 19), and Ẍ⁰ from the modal equation of motion at t = 0.

use nalgebra::{DMatrix, DVector};

/// Nodal initial displacement U⁰ (eq. 18 and 22) in the layout [u..., v...]:
/// `c_X (T − X₁)` on matched nodes and, unless k = 0, on unmatched ones too.
///
/// `targets` and `initial` are the stacked target points and initial nodes; `matched[i]`
/// tells whether node i has a partner.
pub fn displacement(
    cx: f64,
    k: f64,
    targets: &DVector<f64>,
    initial: &DVector<f64>,
    matched: &[bool],
) -> DVector<f64> {
    let m = matched.len();
    let mut u0 = (targets - initial) * cx;
    if k == 0.0 {
        for (i, _) in matched.iter().enumerate().filter(|(_, &is)| !is) {
            u0[i] = 0.0;
            u0[m + i] = 0.0;
        }
    }
    u0
}

/// Modal initial displacement and velocity (X⁰, Ẋ⁰) = (Φᵀ M U⁰, c_V Φᵀ M U⁰) for the modes
/// in the columns of `phi` (eq. 18-19).
pub fn modal(
    phi: &DMatrix<f64>,
    mass: &DMatrix<f64>,
    u0: &DVector<f64>,
    cv: f64,
) -> (DVector<f64>, DVector<f64>) {
    let x0 = phi.tr_mul(&(mass * u0));
    let v0 = &x0 * cv;
    (x0, v0)
}

/// Modal initial acceleration Ẍ⁰ = Φᵀ R⁰ − (α̂ + β̂ ω²) Ẋ⁰ − ω² X⁰ from the equation of motion
/// (eq. 13) at t = 0, given the modal load `force` = Φᵀ R⁰, the modal damping coefficients
/// `damping` and the squared frequencies `omega2`.
pub fn acceleration(
    force: &DVector<f64>,
    damping: &[f64],
    omega2: &[f64],
    x0: &DVector<f64>,
    v0: &DVector<f64>,
) -> DVector<f64> {
    DVector::from_iterator(
        force.len(),
        (0..force.len()).map(|j| force[j] - damping[j] * v0[j] - omega2[j] * x0[j]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small generalised eigenproblem K Φ = M Φ Ω with Φᵀ M Φ = I, solved with nalgebra
    /// (Cholesky of M, then a symmetric eigen decomposition of L⁻¹ K L⁻ᵀ).
    fn mass_normalised_modes(n: usize) -> (DMatrix<f64>, DMatrix<f64>, Vec<f64>) {
        let b = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 5) as f64 * 0.1);
        let mass = &b * b.transpose() + DMatrix::identity(n, n) * 2.0;
        let c = DMatrix::from_fn(n, n, |i, j| ((i * 5 + j * 11) % 7) as f64 * 0.2 - 0.5);
        let stiffness = &c * c.transpose() + DMatrix::identity(n, n);
        let l = mass.clone().cholesky().unwrap().l();
        let linv = l.clone().try_inverse().unwrap();
        let eig = (&linv * &stiffness * linv.transpose()).symmetric_eigen();
        let phi = linv.transpose() * eig.eigenvectors;
        (mass, phi, eig.eigenvalues.iter().copied().collect())
    }

    #[test]
    fn displacement_follows_eq18_and_eq22() {
        let targets = DVector::from_vec(vec![2.0, 4.0, 1.0, -2.0]);
        let initial = DVector::from_vec(vec![0.0, 1.0, 1.0, 0.0]);
        let matched = [true, false];
        let u = displacement(0.5, 1.0, &targets, &initial, &matched);
        assert_eq!(u.as_slice(), &[1.0, 1.5, 0.0, -1.0]);
        // k = 0: the unmatched node gets no initial displacement (eq. 22).
        let u = displacement(0.5, 0.0, &targets, &initial, &matched);
        assert_eq!(u.as_slice(), &[1.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn modal_projection_recovers_u0_with_every_mode_and_acceleration_solves_eq13() {
        let (mass, phi, omega2) = mass_normalised_modes(6);
        let u0 = DVector::from_vec(vec![0.3, -0.2, 0.5, 0.1, 0.0, -0.4]);
        let (x0, v0) = modal(&phi, &mass, &u0, 0.7);
        // Φ Φᵀ M = I when Φ is square and M-orthonormal; rounding of the small eigen solve
        // stays far below 1e-10.
        assert!((&phi * &x0 - &u0).norm() < 1e-10);
        assert!((&v0 - &x0 * 0.7).norm() < 1e-15);
        let force = DVector::from_vec(vec![1.0, 0.0, -1.0, 0.5, 0.2, 0.0]);
        let damping: Vec<f64> = omega2.iter().map(|w| 0.01 + 0.002 * w).collect();
        let a0 = acceleration(&force, &damping, &omega2, &x0, &v0);
        for j in 0..6 {
            let residual = a0[j] + damping[j] * v0[j] + omega2[j] * x0[j] - force[j];
            assert!(residual.abs() < 1e-12);
        }
        // With fewer modes the projection is the M-orthogonal one: the remainder
        // U⁰ − Φ_r X⁰_r is M-orthogonal to the kept modes.
        let kept = phi.columns(0, 4).into_owned();
        let (xr, _) = modal(&kept, &mass, &u0, 0.0);
        let rest = &u0 - &kept * &xr;
        assert!(kept.tr_mul(&(&mass * rest)).norm() < 1e-10);
    }
}
