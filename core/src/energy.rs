//! Strain energy of a displacement field, global and per node (eq. 23-26, method.md §7).
//!
//! E = Uᵀ K U, as the paper writes it (eq. 23): without the usual factor ½. The share of node
//! i sums its two degrees of freedom, e_i = u_i (K U)_{u_i} + v_i (K U)_{v_i} (eq. 26), so the
//! shares add up to E (eq. 25). A share may be negative (K U and U can point apart at a node);
//! only their sum is a quadratic form.

use nalgebra::{DMatrix, DVector};

/// The unit the energies are reported in (the `"energy_unit"` of physmorph-result/1).
pub const UNIT: &str = "normalised: E = UᵀKU (eq. 23, no factor ½), U in units of the initial shape's RMS radius L, K of the normalised material";

/// Why an energy cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnergyError {
    /// K is not square or does not match U's length.
    #[error("stiffness of {rows}×{cols} does not fit a displacement of {len} entries (give a square K of the displacement's size)")]
    Dimension {
        /// Rows of K.
        rows: usize,
        /// Columns of K.
        cols: usize,
        /// Entries of U.
        len: usize,
    },
}

/// Global strain energy and its per-node shares.
#[derive(Clone, Debug, PartialEq)]
pub struct StrainEnergy {
    /// E = Uᵀ K U (eq. 23).
    pub global: f64,
    /// e_i for each of the m nodes (eq. 26); their sum is `global`.
    pub local: Vec<f64>,
}

/// Strain energy of the displacement `u` (layout [u..., v...], method.md §0) for the stiffness
/// `stiffness` (2m × 2m), eq. 23-26.
pub fn strain_energy(
    stiffness: &DMatrix<f64>,
    u: &DVector<f64>,
) -> Result<StrainEnergy, EnergyError> {
    let (rows, cols) = stiffness.shape();
    if rows != cols || rows != u.len() || u.len() % 2 != 0 {
        return Err(EnergyError::Dimension {
            rows,
            cols,
            len: u.len(),
        });
    }
    // faer's product: a recorded step's K U, 2m × 2m (crate::linalg::apply).
    let ku = crate::linalg::apply(stiffness, u);
    let m = u.len() / 2;
    let local: Vec<f64> = (0..m)
        .map(|i| u[i] * ku[i] + u[m + i] * ku[m + i])
        .collect();
    Ok(StrainEnergy {
        global: u.dot(&ku),
        local,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spd(n: usize) -> DMatrix<f64> {
        let b = DMatrix::from_fn(n, n, |i, j| (((i + 2) * (j + 3)) % 7) as f64 - 3.0);
        &b * b.transpose() + DMatrix::identity(n, n)
    }

    #[test]
    fn shares_sum_to_the_quadratic_form() {
        let k = spd(8);
        let u = DVector::from_fn(8, |i, _| (i as f64 * 0.7).sin());
        let e = strain_energy(&k, &u).unwrap();
        let direct = (u.transpose() * &k * &u)[(0, 0)];
        let sum: f64 = e.local.iter().sum();
        // Three ways to add the same eight products: rounding only (≈ 1e-15 relative).
        assert!((e.global - direct).abs() <= 1e-12 * direct.abs());
        assert!((sum - e.global).abs() <= 1e-12 * e.global.abs());
        assert!(e.global > 0.0, "K is positive definite");
        assert_eq!(e.local.len(), 4);
        // Node 1's share pairs DOF 1 (u) with DOF 5 (v).
        let ku = &k * &u;
        assert!((e.local[1] - (u[1] * ku[1] + u[5] * ku[5])).abs() < 1e-12);
    }

    #[test]
    fn zero_displacement_has_zero_energy() {
        let e = strain_energy(&spd(6), &DVector::zeros(6)).unwrap();
        assert_eq!(e.global, 0.0);
        assert!(e.local.iter().all(|&x| x == 0.0));
    }

    #[test]
    fn mismatched_sizes_are_refused() {
        let err = strain_energy(&spd(6), &DVector::zeros(4)).unwrap_err();
        assert_eq!(
            err,
            EnergyError::Dimension {
                rows: 6,
                cols: 6,
                len: 4
            }
        );
    }
}
