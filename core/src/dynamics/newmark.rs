//! Newmark's time integration of one decoupled modal equation ẍ + c ẋ + ω² x = f
//! (eq. 13, 15-17, method.md §4).
//!
//! Newmark's scheme (eq. 15) assumes, over a step Δt,
//!
//! ```text
//! ẋ⁽ᵗ⁺ᐃᵗ⁾ = ẋᵗ + [(1 − δ) ẍᵗ + δ ẍ⁽ᵗ⁺ᐃᵗ⁾] Δt
//! x⁽ᵗ⁺ᐃᵗ⁾ = xᵗ + ẋᵗ Δt + [(½ − α) ẍᵗ + α ẍ⁽ᵗ⁺ᐃᵗ⁾] Δt²
//! ```
//!
//! and, substituted into the equation of motion at t + Δt, gives the effective equation of
//! eq. 16, `k̂ x⁽ᵗ⁺ᐃᵗ⁾ = f + h(xᵗ, ẋᵗ, ẍᵗ)`. The coefficients a₀…a₇ below are the usual ones
//! (Bathe, *Finite Element Procedures*, table 9.3); eq. 16 of the paper is the same update
//! written with its load evaluated at t (R^t), which is the caller's choice of `f`.

use crate::schema;
use serde::{Deserialize, Serialize};

/// Why Newmark parameters or a time step were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NewmarkError {
    /// A parameter is NaN or infinite.
    #[error("Newmark parameters must be finite numbers, got α = {alpha}, δ = {delta} (give finite values, e.g. α = 0.25, δ = 0.5)")]
    NonFinite {
        /// The α given.
        alpha: f64,
        /// The δ given.
        delta: f64,
    },
    /// δ < ½: the scheme adds negative numerical damping and every mode grows.
    #[error("Newmark δ = {delta} is below 0.5, where the scheme amplifies every mode and is unstable (use δ ≥ 0.5; δ = 0.5 adds no numerical damping)")]
    DeltaBelowHalf {
        /// The δ given.
        delta: f64,
    },
    /// 2α < δ: the scheme is then only conditionally stable.
    #[error("Newmark α = {alpha} is below δ/2 = {half_delta}, where the scheme is only conditionally stable and high modes blow up (use α ≥ δ/2, e.g. α = (δ + 0.5)²/4 as in eq. 17)")]
    AlphaBelowHalfDelta {
        /// The α given.
        alpha: f64,
        /// δ/2, the smallest α accepted.
        half_delta: f64,
    },
    /// The time step is not a positive finite number.
    #[error("the time step Δt = {0} is not a positive finite number (give Δt > 0, e.g. 1)")]
    TimeStep(f64),
}

/// Newmark's parameters α (the paper's α, often called β) and δ (often γ), valid for
/// unconditional stability of linear problems: 2α ≥ δ ≥ ½ (eq. 15, method.md §4).
///
/// The fields are private so that a `Newmark` always holds valid values; it serialises as
/// `{"alpha": α, "delta": δ}` and is validated when read back.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "NewmarkParams", into = "NewmarkParams")]
pub struct Newmark {
    alpha: f64,
    delta: f64,
}

/// The serialised form of [`Newmark`], unvalidated.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct NewmarkParams {
    alpha: f64,
    delta: f64,
}

impl TryFrom<NewmarkParams> for Newmark {
    type Error = NewmarkError;
    fn try_from(p: NewmarkParams) -> Result<Newmark, NewmarkError> {
        Newmark::new(p.alpha, p.delta)
    }
}

impl From<Newmark> for NewmarkParams {
    fn from(n: Newmark) -> NewmarkParams {
        NewmarkParams {
            alpha: n.alpha,
            delta: n.delta,
        }
    }
}

impl Default for Newmark {
    /// The average-acceleration rule α = ¼, δ = ½: second order, no numerical damping.
    fn default() -> Newmark {
        Newmark::average_acceleration()
    }
}

impl Newmark {
    /// Newmark's scheme with parameters α and δ, refused unless 2α ≥ δ ≥ ½ (the range of
    /// unconditional stability quoted by the paper after eq. 16).
    pub fn new(alpha: f64, delta: f64) -> Result<Newmark, NewmarkError> {
        if !alpha.is_finite() || !delta.is_finite() {
            return Err(NewmarkError::NonFinite { alpha, delta });
        }
        if !schema::NEWMARK_DELTA.accepts(delta) {
            return Err(NewmarkError::DeltaBelowHalf { delta });
        }
        if let Some(least) = schema::NEWMARK_ALPHA.at_least() {
            if alpha < least.factor * delta {
                return Err(NewmarkError::AlphaBelowHalfDelta {
                    alpha,
                    half_delta: least.factor * delta,
                });
            }
        }
        Ok(Newmark { alpha, delta })
    }

    /// α = ¼, δ = ½ (constant average acceleration, the trapezoidal rule): unconditionally
    /// stable, second-order accurate, conserves the energy of an undamped free oscillator.
    pub const fn average_acceleration() -> Newmark {
        Newmark {
            alpha: 0.25,
            delta: 0.5,
        }
    }

    /// The choice of eq. 17, α = (δ + ½)²/4, which maximises high-frequency dissipation for
    /// δ > ½ (at the cost of first-order accuracy). δ = ½ gives the average-acceleration rule.
    pub fn dissipative(delta: f64) -> Result<Newmark, NewmarkError> {
        Newmark::new(0.25 * (delta + 0.5).powi(2), delta)
    }

    /// The paper's α (often called β).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// The paper's δ (often called γ).
    pub fn delta(&self) -> f64 {
        self.delta
    }

    /// The integration constants for a time step Δt (> 0, in the model's time unit).
    pub fn step(&self, dt: f64) -> Result<Step, NewmarkError> {
        if !schema::DT.accepts(dt) {
            return Err(NewmarkError::TimeStep(dt));
        }
        let (a, d) = (self.alpha, self.delta);
        Ok(Step {
            a0: 1.0 / (a * dt * dt),
            a1: d / (a * dt),
            a2: 1.0 / (a * dt),
            a3: 1.0 / (2.0 * a) - 1.0,
            a4: d / a - 1.0,
            a5: 0.5 * dt * (d / a - 2.0),
            a6: dt * (1.0 - d),
            a7: d * dt,
        })
    }
}

/// State of one modal coordinate at a time t: displacement x, velocity ẋ, acceleration ẍ.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// Displacement x.
    pub x: f64,
    /// Velocity ẋ.
    pub v: f64,
    /// Acceleration ẍ.
    pub a: f64,
}

/// Newmark's integration constants for one time step Δt (Bathe's a₀…a₇), shared by every
/// modal equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    a6: f64,
    a7: f64,
}

impl Step {
    /// Effective stiffness k̂ = 1/(αΔt²) + c δ/(αΔt) + ω² of the equation ẍ + c ẋ + ω² x = f
    /// (left-hand side of eq. 16).
    pub fn effective_stiffness(&self, c: f64, omega2: f64) -> f64 {
        self.a0 + self.a1 * c + omega2
    }

    /// History term h of the effective equation k̂ x⁽ᵗ⁺ᐃᵗ⁾ = f + h (right-hand side of eq. 16
    /// without the load): [`Step::inertia_history`] + c · [`Step::damping_history`].
    pub fn history(&self, c: f64, now: Motion) -> f64 {
        self.inertia_history(now) + c * self.damping_history(now)
    }

    /// The part of the history term carried by the unit mass: x/(αΔt²) + ẋ/(αΔt) + (1/(2α) − 1) ẍ.
    pub fn inertia_history(&self, now: Motion) -> f64 {
        self.a0 * now.x + self.a2 * now.v + self.a3 * now.a
    }

    /// The part carried by a unit damping coefficient: δ/(αΔt) x + (δ/α − 1) ẋ +
    /// Δt/2 (δ/α − 2) ẍ. For coupled equations it multiplies the damping matrix.
    pub fn damping_history(&self, now: Motion) -> f64 {
        self.a1 * now.x + self.a4 * now.v + self.a5 * now.a
    }

    /// δ/(αΔt), the weight of the damping in the effective stiffness (k̂ = 1/(αΔt²) +
    /// c δ/(αΔt) + ω²).
    pub fn damping_weight(&self) -> f64 {
        self.a1
    }

    /// The state at t + Δt once its displacement is known: acceleration and velocity from
    /// Newmark's relations (eq. 15).
    pub fn complete(&self, now: Motion, x_next: f64) -> Motion {
        let a = self.a0 * (x_next - now.x) - self.a2 * now.v - self.a3 * now.a;
        let v = now.v + self.a6 * now.a + self.a7 * a;
        Motion { x: x_next, v, a }
    }

    /// The state at t + Δt once its displacement and the load there, `f_next`, are known:
    /// the acceleration from the equation of motion ẍ + c ẋ + ω² x = f at t + Δt (eq. 13),
    /// with the velocity of eq. 15. When the displacement was found from the same load (an
    /// implicit step) this equals [`Step::complete`]; when it was predicted from the load at
    /// t (explicit loads) it keeps the equation of motion satisfied with the load actually
    /// felt at the new position.
    pub fn complete_in_equilibrium(
        &self,
        c: f64,
        omega2: f64,
        now: Motion,
        x_next: f64,
        f_next: f64,
    ) -> Motion {
        let v_known = now.v + self.a6 * now.a;
        let a = (f_next - c * v_known - omega2 * x_next) / (1.0 + c * self.a7);
        Motion {
            x: x_next,
            v: v_known + self.a7 * a,
            a,
        }
    }

    /// One step of ẍ + c ẋ + ω² x = f with the load f applied at t + Δt.
    pub fn advance(&self, c: f64, omega2: f64, now: Motion, f: f64) -> Motion {
        let x = (f + self.history(c, now)) / self.effective_stiffness(c, omega2);
        self.complete(now, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact solution of ẍ + 2ζω ẋ + ω² x = f (constant f, ζ < 1) from x(0) = x0, ẋ(0) = 0.
    fn damped_exact(omega: f64, zeta: f64, f: f64, x0: f64, t: f64) -> f64 {
        let xs = f / (omega * omega);
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let y0 = x0 - xs;
        xs + y0 * (-zeta * omega * t).exp() * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin())
    }

    fn integrate(nm: Newmark, omega: f64, zeta: f64, f: f64, x0: f64, t_end: f64, n: usize) -> f64 {
        let dt = t_end / n as f64;
        let step = nm.step(dt).unwrap();
        let (c, w2) = (2.0 * zeta * omega, omega * omega);
        let mut m = Motion {
            x: x0,
            v: 0.0,
            a: f - w2 * x0,
        };
        for _ in 0..n {
            m = step.advance(c, w2, m, f);
        }
        m.x
    }

    #[test]
    fn average_acceleration_converges_at_second_order() {
        let (omega, zeta, f, x0, t) = (2.0, 0.05, 0.5, 1.0, 10.0);
        let exact = damped_exact(omega, zeta, f, x0, t);
        let nm = Newmark::new(0.25, 0.5).unwrap();
        let errs: Vec<f64> = [200, 400, 800, 1600]
            .iter()
            .map(|&n| (integrate(nm, omega, zeta, f, x0, t, n) - exact).abs())
            .collect();
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            // Halving Δt must divide the error by 4; 0.1 of slack covers the
            // higher-order terms still present at ωΔt = 0.1.
            assert!((order - 2.0).abs() < 0.1, "order {order}, errors {errs:?}");
        }
        assert!(errs[3] < 1e-4, "{errs:?}");
    }

    #[test]
    fn eq17_choice_is_first_order_and_damps_high_frequencies() {
        let (omega, zeta, f, x0, t) = (2.0, 0.05, 0.5, 1.0, 10.0);
        let exact = damped_exact(omega, zeta, f, x0, t);
        let nm = Newmark::dissipative(0.6).unwrap();
        assert!((nm.alpha() - 0.3025).abs() < 1e-15);
        let e1 = (integrate(nm, omega, zeta, f, x0, t, 800) - exact).abs();
        let e2 = (integrate(nm, omega, zeta, f, x0, t, 1600) - exact).abs();
        let order = (e1 / e2).log2();
        // Numerical damping of order (δ − ½) Δt makes the scheme first order.
        assert!((order - 1.0).abs() < 0.15, "order {order}");

        // A mode far above the step's resolution (ωΔt = 100), undamped and unforced: the
        // average-acceleration rule keeps its amplitude, eq. 17 removes it within a few steps.
        let decay = |nm: Newmark| {
            let step = nm.step(1.0).unwrap();
            let w2 = 1e4;
            let mut m = Motion {
                x: 1.0,
                v: 0.0,
                a: -w2,
            };
            for _ in 0..10 {
                m = step.advance(0.0, w2, m, 0.0);
            }
            m.x.abs()
        };
        assert!(decay(Newmark::average_acceleration()) > 0.9);
        assert!(decay(nm) < 0.2);
    }

    #[test]
    fn completion_in_equilibrium_agrees_with_newmark_for_the_same_load() {
        // An implicit step satisfies the equation of motion at t + Δt, so completing it from
        // that equation or from eq. 15 gives the same state (to rounding).
        let step = Newmark::average_acceleration().step(0.5).unwrap();
        let (c, w2, f) = (0.3, 2.0, 0.7);
        let now = Motion {
            x: 0.4,
            v: -0.2,
            a: f - c * -0.2 - w2 * 0.4,
        };
        let next = step.advance(c, w2, now, f);
        let other = step.complete_in_equilibrium(c, w2, now, next.x, f);
        assert!((next.a - other.a).abs() < 1e-12 && (next.v - other.v).abs() < 1e-12);
    }

    #[test]
    fn lagged_load_completed_in_equilibrium_is_velocity_verlet() {
        // ẍ = −κx with the load predicted from x at t and the state completed in
        // equilibrium: velocity Verlet, stable below κΔt² = 4 and unstable above.
        let run = |kappa: f64| {
            let step = Newmark::average_acceleration().step(1.0).unwrap();
            let mut m = Motion {
                x: 1.0,
                v: 0.0,
                a: -kappa,
            };
            let mut peak: f64 = 0.0;
            for _ in 0..2000 {
                let x = step.advance(0.0, 0.0, m, -kappa * m.x).x;
                m = step.complete_in_equilibrium(0.0, 0.0, m, x, -kappa * x);
                peak = peak.max(m.x.abs());
            }
            peak
        };
        // From rest, Verlet gives x_n = cos(nθ) with cos θ = 1 − κΔt²/2: below the limit the
        // amplitude stays exactly 1 (up to rounding over 2000 steps).
        assert!(run(0.01) <= 1.0 + 1e-9);
        assert!(run(3.6) <= 1.0 + 1e-9);
        assert!(run(4.4) > 1e6);
    }

    #[test]
    fn undamped_free_vibration_keeps_its_energy() {
        let step = Newmark::average_acceleration().step(0.3).unwrap();
        let w2 = 3.0;
        let energy = |m: Motion| 0.5 * (m.v * m.v + w2 * m.x * m.x);
        let mut m = Motion {
            x: 1.0,
            v: 0.5,
            a: -w2,
        };
        let e0 = energy(m);
        for _ in 0..1000 {
            m = step.advance(0.0, w2, m, 0.0);
        }
        // The trapezoidal rule conserves this quadratic exactly; only rounding (≈ 1e-16 a
        // step) remains.
        assert!((energy(m) - e0).abs() / e0 <= 1e-10);
    }

    #[test]
    fn stability_bound_is_enforced() {
        assert!(Newmark::new(0.25, 0.5).is_ok());
        assert!(Newmark::new(0.3, 0.6).is_ok());
        let err = Newmark::new(0.2, 0.5).unwrap_err();
        assert!(matches!(err, NewmarkError::AlphaBelowHalfDelta { .. }));
        assert!(err.to_string().contains("conditionally stable"), "{err}");
        let err = Newmark::new(0.3, 0.4).unwrap_err();
        assert_eq!(err, NewmarkError::DeltaBelowHalf { delta: 0.4 });
        assert!(err.to_string().contains("unstable"), "{err}");
        assert!(Newmark::new(f64::NAN, 0.5).is_err());
        assert!(Newmark::dissipative(0.4).is_err());
        assert_eq!(
            Newmark::default().step(0.0),
            Err(NewmarkError::TimeStep(0.0))
        );
        // Read back from JSON, invalid values are refused too.
        let bad: Result<Newmark, _> = serde_json::from_str(r#"{"alpha":0.1,"delta":0.5}"#);
        assert!(bad.is_err());
        let good: Newmark = serde_json::from_str(r#"{"alpha":0.3,"delta":0.6}"#).unwrap();
        assert_eq!((good.alpha(), good.delta()), (0.3, 0.6));
    }
}
