//! Rayleigh damping C = α̂ M + β̂ K (eq. 5, method.md §2).
//!
//! In mass-normalised modal coordinates ΦᵀCΦ = α̂ I + β̂ Ω², diagonal, so each mode j has the
//! damping coefficient c_j = α̂ + β̂ ω_j² and the critical damping ratio
//! ξ(ω) = α̂ / (2ω) + β̂ ω / 2. The user gives ξ at two frequencies (the paper: 0.5 % to 3 %
//! at the lowest and highest non-rigid frequency used) and the two coefficients follow.

use super::FemError;
use crate::schema;
use serde::{Deserialize, Serialize};

/// Rayleigh damping coefficients: C = α̂ M + β̂ K (eq. 5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rayleigh {
    /// Mass-proportional coefficient α̂ (1/time).
    pub alpha: f64,
    /// Stiffness-proportional coefficient β̂ (time).
    pub beta: f64,
}

impl Rayleigh {
    /// The coefficients giving critical damping ratio `xi1` at circular frequency `omega1` and
    /// `xi2` at `omega2` (rad per unit time), by solving ξ = α̂/(2ω) + β̂ω/2 at both:
    /// β̂ = 2 (ξ₂ω₂ − ξ₁ω₁) / (ω₂² − ω₁²), α̂ = 2ξ₁ω₁ − β̂ω₁².
    ///
    /// Errors when a ratio is negative or not finite, a frequency is not positive and finite,
    /// the two frequencies coincide, or the ratios would make α̂ or β̂ negative (some modes
    /// would then gain energy).
    pub fn from_ratios(xi1: f64, omega1: f64, xi2: f64, omega2: f64) -> Result<Rayleigh, FemError> {
        for (xi, bounds) in [(xi1, schema::DAMPING_LOW), (xi2, schema::DAMPING_HIGH)] {
            if !bounds.accepts(xi) {
                return Err(FemError::InvalidDampingRatio(xi));
            }
        }
        for w in [omega1, omega2] {
            if !(w.is_finite() && w > 0.0) {
                return Err(FemError::InvalidFrequency(w));
            }
        }
        let span = omega2 * omega2 - omega1 * omega1;
        if span.abs() <= 1e-12 * omega1.max(omega2).powi(2) {
            return Err(FemError::EqualFrequencies(omega1));
        }
        let beta = 2.0 * (xi2 * omega2 - xi1 * omega1) / span;
        let alpha = 2.0 * xi1 * omega1 - beta * omega1 * omega1;
        // Rounding can leave −ε where the exact value is 0 (e.g. ξ₁ = ξ₂ = 0).
        let tol = 1e-12 * (2.0 * xi1 * omega1).max(2.0 * xi2 * omega2);
        if alpha < -tol || beta * omega1.max(omega2).powi(2) < -tol {
            return Err(FemError::NegativeDamping {
                xi1,
                omega1,
                xi2,
                omega2,
            });
        }
        Ok(Rayleigh {
            alpha: alpha.max(0.0),
            beta: beta.max(0.0),
        })
    }

    /// Coefficient of Ẋ_j in the modal equation of a mode with eigenvalue ω² (= ω_j²):
    /// α̂ + β̂ ω² (method.md §2).
    pub fn modal_damping(&self, omega2: f64) -> f64 {
        self.alpha + self.beta * omega2
    }

    /// Critical damping ratio ξ(ω) = α̂/(2ω) + β̂ω/2 at circular frequency ω > 0.
    pub fn ratio(&self, omega: f64) -> f64 {
        self.alpha / (2.0 * omega) + self.beta * omega / 2.0
    }
}

/// The Rayleigh damping a morph uses for the critical damping ratios it was given, and whether
/// it honours them exactly (method.md §2; the `"damping"` of physmorph-result/1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DampingFit {
    /// The ratios asked for, [ξ₁, ξ₂].
    pub ratios: [f64; 2],
    /// ω₁ (lowest non-rigid kept mode) and ω₂ (highest kept mode), rad per unit time.
    pub omegas: [f64; 2],
    /// α̂ and β̂ as used.
    pub rayleigh: Rayleigh,
    /// True when ξ(ω₁) = ξ₁ and ξ(ω₂) = ξ₂ exactly; false when the fit would need α̂ < 0 and
    /// the stiffness-proportional substitute was used ([`DampingFit::over_band`]).
    pub exact: bool,
}

impl DampingFit {
    /// Rayleigh damping with ratio ξ₁ at ω₁ (lowest non-rigid kept mode) and ξ₂ at ω₂
    /// (highest kept), method.md §2.
    ///
    /// The Gaussian element's spectrum is narrow (K and M share the factor A, so ω_max/ω_min
    /// ≈ 6 on 60-node contours), and when ω₂/ω₁ < ξ₂/ξ₁ the exact two-point fit needs α̂ < 0,
    /// which would feed energy into the low modes ([`FemError::NegativeDamping`] of
    /// [`Rayleigh::from_ratios`]). Then the stiffness-proportional damping α̂ = 0,
    /// β̂ = 2 √(ξ₁ξ₂ / (ω₁ω₂)) is used, and `exact` says so: its ratios β̂ω/2 run from
    /// √(ξ₁ξ₂ ω₁/ω₂) ≥ ξ₁ to √(ξ₁ξ₂ ω₂/ω₁) ≤ ξ₂, so every kept non-rigid mode is damped between
    /// ξ₁ and ξ₂ — the paper's "critical damping levels between 0.5 % and 3 %". So is it when
    /// ω₁ = ω₂ (a body of 3 or 4 nodes whose kept non-rigid modes share one frequency), where
    /// no two-point fit exists: every mode is then damped at √(ξ₁ξ₂). Every other error of
    /// the fit is returned.
    pub fn over_band(xi: [f64; 2], omega1: f64, omega2: f64) -> Result<DampingFit, FemError> {
        let (rayleigh, exact) = match Rayleigh::from_ratios(xi[0], omega1, xi[1], omega2) {
            Err(FemError::NegativeDamping { .. } | FemError::EqualFrequencies(_)) => (
                Rayleigh {
                    alpha: 0.0,
                    beta: 2.0 * (xi[0] * xi[1] / (omega1 * omega2)).sqrt(),
                },
                false,
            ),
            other => (other?, true),
        };
        Ok(DampingFit {
            ratios: xi,
            omegas: [omega1, omega2],
            rayleigh,
            exact,
        })
    }

    /// The critical damping ratios the fit actually gives at ω₁ and ω₂.
    pub fn ratios_used(&self) -> [f64; 2] {
        [
            self.rayleigh.ratio(self.omegas[0]),
            self.rayleigh.ratio(self.omegas[1]),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_the_requested_ratios() {
        let r = Rayleigh::from_ratios(0.005, 0.02, 0.03, 1.5).unwrap();
        // Two linear equations solved in closed form: exact to rounding.
        assert!((r.ratio(0.02) - 0.005).abs() < 1e-14);
        assert!((r.ratio(1.5) - 0.03).abs() < 1e-14);
        assert!(r.alpha > 0.0 && r.beta > 0.0);
        // c = 2ξω for an underdamped single-degree-of-freedom oscillator.
        assert!((r.modal_damping(1.5 * 1.5) - 2.0 * 0.03 * 1.5).abs() < 1e-14);
        let swapped = Rayleigh::from_ratios(0.03, 1.5, 0.005, 0.02).unwrap();
        assert!((swapped.alpha - r.alpha).abs() < 1e-15);
        assert!((swapped.beta - r.beta).abs() < 1e-15);
    }

    #[test]
    fn one_frequency_is_damped_at_the_geometric_mean_of_the_ratios() {
        // No two-point fit through one frequency: the stiffness-proportional substitute.
        let fit = DampingFit::over_band([0.005, 0.03], 0.06, 0.06).unwrap();
        assert!(!fit.exact);
        assert_eq!(fit.rayleigh.alpha, 0.0);
        let mean = (0.005f64 * 0.03).sqrt();
        for r in fit.ratios_used() {
            assert!((r - mean).abs() < 1e-15, "{r}");
        }
    }

    #[test]
    fn zero_damping_is_allowed() {
        let r = Rayleigh::from_ratios(0.0, 0.1, 0.0, 2.0).unwrap();
        assert_eq!((r.alpha, r.beta), (0.0, 0.0));
    }

    #[test]
    fn bad_ratios_and_frequencies_are_errors() {
        assert!(matches!(
            Rayleigh::from_ratios(-0.01, 0.1, 0.03, 1.0),
            Err(FemError::InvalidDampingRatio(_))
        ));
        assert!(matches!(
            Rayleigh::from_ratios(0.01, 0.0, 0.03, 1.0),
            Err(FemError::InvalidFrequency(_))
        ));
        assert!(matches!(
            Rayleigh::from_ratios(0.01, 1.0, 0.03, 1.0),
            Err(FemError::EqualFrequencies(_))
        ));
        // ξ rising faster than ω forces α̂ < 0: low modes would be driven, not damped.
        assert!(matches!(
            Rayleigh::from_ratios(0.001, 0.1, 0.5, 1.0),
            Err(FemError::NegativeDamping { .. })
        ));
        // ξ falling faster than 1/ω forces β̂ < 0.
        assert!(matches!(
            Rayleigh::from_ratios(0.5, 0.1, 0.001, 1.0),
            Err(FemError::NegativeDamping { .. })
        ));
    }
}
