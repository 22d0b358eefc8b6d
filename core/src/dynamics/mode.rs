//! One modal equation under the attraction: a damped oscillator pulled towards its own target
//! (eq. 13 with the consistent loads of method.md §5, issue #19).
//!
//! With consistent loads R = k M̂ (T − X), M̂ = M / μ̄, and mass-normalised modes (ΦᵀMΦ = I),
//! the modal load is Φᵀ R = κ (g − x) with κ = k / μ̄ and g = Φᵀ M (T − X₁): diagonal, so
//! every kept mode j is its own equation
//!
//! ```text
//! ẍ + (c + β̂ κ) ẋ + ω² x = κ (g − x)            (c = α̂ + β̂ ω², eq. 5 and 13)
//! ```
//!
//! where β̂ κ is the attraction's share of the stiffness-proportional Rayleigh damping (the
//! attraction is a spring, damped like the structure: see [`super::Integration`]). The rigid
//! path of `--rigid-animate` is one more such equation, for the progress along the similarity
//! (ω² = 0 with exact rigid modes, target 1).
//!
//! Newmark (eq. 15-16) steps it with the load either
//! - *explicit*, as the paper's eq. 16: x at t + Δt from the load at t, then the acceleration
//!   from the equation of motion at t + Δt with the load of the new position (the velocity
//!   the attraction's dashpot sees predicted from the acceleration at t). For the undamped
//!   spring this is velocity Verlet: stable while κ Δt² < 4;
//! - or *implicit*: the spring κ and its dashpot enter the step's effective stiffness, which
//!   is Newmark on ẍ + (c + β̂κ) ẋ + (ω² + κ) x = κ g, unconditionally stable for 2α ≥ δ ≥ ½.

use super::newmark::{Motion, Step};

/// One modal coordinate with its equation of motion under the attraction (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModalEquation {
    /// Modal damping c = α̂ + β̂ ω² (eq. 5, 13).
    pub damping: f64,
    /// ω² of the mode.
    pub omega2: f64,
    /// The attraction's spring κ as this coordinate feels it.
    pub spring: f64,
    /// The attraction's dashpot (β̂ κ).
    pub dashpot: f64,
    /// The coordinate's target g: where the spring pulls it.
    pub goal: f64,
    /// The state at the current time.
    pub motion: Motion,
}

impl ModalEquation {
    /// The equation started at `x`, `v` at t = 0, its acceleration from the equation of
    /// motion there (eq. 13).
    pub fn start(
        damping: f64,
        omega2: f64,
        spring: f64,
        dashpot: f64,
        goal: f64,
        x: f64,
        v: f64,
    ) -> Self {
        let mut eq = ModalEquation {
            damping,
            omega2,
            spring,
            dashpot,
            goal,
            motion: Motion { x, v, a: 0.0 },
        };
        eq.motion.a = eq.load(x, v) - damping * v - omega2 * x;
        eq
    }

    /// The attraction's load κ (g − x) − β̂κ ẋ at position x and velocity v.
    pub fn load(&self, x: f64, v: f64) -> f64 {
        self.spring * (self.goal - x) - self.dashpot * v
    }

    /// Advances one step Δt (eq. 15-16) with the load explicit (R^t) or implicit (module
    /// docs).
    pub fn advance(&mut self, step: &Step, dt: f64, implicit: bool) {
        self.advance_with(step, dt, implicit, 0.0);
    }

    /// The effective stiffness k̂ of this coordinate's step (eq. 16), with the load explicit
    /// or implicit: the end of the step moves by `extra` / k̂ under a further load `extra`
    /// ([`ModalEquation::advance_with`]).
    pub fn stiffness(&self, step: &Step, implicit: bool) -> f64 {
        if implicit {
            step.effective_stiffness(self.damping + self.dashpot, self.omega2 + self.spring)
        } else {
            step.effective_stiffness(self.damping, self.omega2)
        }
    }

    /// [`ModalEquation::advance`] with a further load `extra` held over the step (the
    /// self-contact's, [`super::contact`]).
    pub fn advance_with(&mut self, step: &Step, dt: f64, implicit: bool, extra: f64) {
        let now = self.motion;
        self.motion = if implicit {
            step.advance(
                self.damping + self.dashpot,
                self.omega2 + self.spring,
                now,
                self.spring * self.goal + extra,
            )
        } else {
            let felt = self.load(now.x, now.v) + extra;
            let x = (felt + step.history(self.damping, now)) / self.stiffness(step, false);
            // The dashpot's velocity at t + Δt predicted from the acceleration at t (the new
            // acceleration is what is being solved for).
            let next = self.load(x, now.v + dt * now.a) + extra;
            step.complete_in_equilibrium(self.damping, self.omega2, now, x, next)
        };
    }

    /// Takes back all but the fraction `alpha` of the step from `before` (the state at its
    /// start): position, velocity and acceleration blended as (1 − α) before + α now.
    pub fn cut_back(&mut self, before: Motion, alpha: f64) {
        let now = self.motion;
        self.motion = Motion {
            x: before.x + alpha * (now.x - before.x),
            v: before.v + alpha * (now.v - before.v),
            a: before.a + alpha * (now.a - before.a),
        };
    }

    /// Changes the spring to `spring` (and the dashpot with it, in proportion), keeping
    /// position and velocity: the acceleration is made to satisfy the equation of motion with
    /// the new spring, as after a sudden change of the load.
    pub fn set_spring(&mut self, spring: f64, dashpot: f64) {
        self.spring = spring;
        self.dashpot = dashpot;
        let Motion { x, v, .. } = self.motion;
        self.motion.a = self.load(x, v) - self.damping * v - self.omega2 * x;
    }
}

impl ModalEquation {
    /// One step of the settling schedule ([`super::arrival`]): the spring multiplied by
    /// `growth`, at most to `cap`, and the attraction's dashpot made critical for the
    /// stiffened coordinate, c + dashpot = 2 √(ω² + κ) (never below its Rayleigh share
    /// β̂ κ, `beta`).
    pub fn stiffen_critically(&mut self, growth: f64, cap: f64, beta: f64) {
        let spring = (self.spring * growth).min(cap).max(self.spring);
        let critical = 2.0 * (self.omega2 + spring).sqrt() - self.damping;
        self.set_spring(spring, critical.max(beta * spring));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Newmark;

    /// Exact x(t) of ẍ + 2ζΩ ẋ + Ω² x = Ω² g from rest at 0 (ζ < 1).
    fn exact(omega: f64, zeta: f64, g: f64, t: f64) -> f64 {
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        g - g * (-zeta * omega * t).exp() * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin())
    }

    #[test]
    fn both_treatments_follow_the_exact_pull_towards_the_goal() {
        // A rigid mode (ω² = 0) on the spring κ with a light dashpot: a damped oscillator of
        // Ω = √κ about g. With Ω Δt = 0.05 both schemes are second-order accurate: the error
        // after 4 periods is O((ΩΔt)²) of the amplitude, under 1e-2 · g.
        let (kappa, dash, g): (f64, f64, f64) = (0.04, 0.004, 3.0);
        let omega = kappa.sqrt();
        let zeta = dash / (2.0 * omega);
        let dt = 0.05 / omega;
        let step = Newmark::average_acceleration().step(dt).unwrap();
        for implicit in [false, true] {
            let mut eq = ModalEquation::start(0.0, 0.0, kappa, dash, g, 0.0, 0.0);
            let n = (8.0 * std::f64::consts::PI / omega / dt) as usize;
            for _ in 0..n {
                eq.advance(&step, dt, implicit);
            }
            let want = exact(omega, zeta, g, n as f64 * dt);
            assert!(
                (eq.motion.x - want).abs() < 1e-2 * g,
                "{implicit}: {} {want}",
                eq.motion.x
            );
        }
    }

    #[test]
    fn implicit_is_stable_past_the_explicit_limit() {
        // κ Δt² = 9 > 4: the explicit spring blows up, the implicit one settles on g.
        let step = Newmark::average_acceleration().step(1.0).unwrap();
        let mut explicit = ModalEquation::start(0.01, 0.0, 9.0, 0.3, 1.0, 0.0, 0.0);
        let mut implicit = explicit;
        for _ in 0..200 {
            explicit.advance(&step, 1.0, false);
            implicit.advance(&step, 1.0, true);
        }
        assert!(explicit.motion.x.abs() > 1e6 || !explicit.motion.x.is_finite());
        // Damping ratio (0.01 + 0.3)/(2·3) ≈ 0.05 at Ω = 3; over 200 steps the swing decays
        // well below 1e-3 in the trapezoidal rule's damped response.
        assert!(
            (implicit.motion.x - 1.0).abs() < 1e-3,
            "{}",
            implicit.motion.x
        );
    }
}
