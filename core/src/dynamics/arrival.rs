//! The settling phase that carries a morph onto its target when the free dynamics does not
//! (method.md §6, issue #19).
//!
//! The free dynamics of the paper (eq. 10-22) arrives when the shape passes within the
//! approach threshold of its target on its first swing. It misses when the modes that carry
//! the change swing out of phase (different ω² under the same attraction), when the swing
//! samples the target too coarsely for a threshold in pixels (a large move: the first pass
//! lands a fraction of the move away), or when the elastic stiffness holds part of the change
//! back: the equilibrium (K + k M̂) U = k M̂ (T − X₁) lies short of the target by
//! (K + k M̂)⁻¹ K (T − X₁). Light damping (0.5-3 %) then leaves it swinging for hundreds of
//! steps.
//!
//! The settling phase begins at the first sign that the free motion has had its chance: the
//! mean distance to the targets grows (the first pass is over), the shape stops moving
//! (equilibrium short of the target), or two quarter periods of the attraction,
//! π / √κ, have passed without arriving. From then on every modal equation
//! ([`super::ModalEquation`]) has its attraction raised, the spring κ quadrupled each step
//! (through 4/Δt² up to [`cap`]), and its dashpot made critical, c + d = 2 √(ω² + κ). The
//! attraction is treated implicitly, as the explicit step is unstable past κΔt² = 4. This is
//! the servo a control engineer would put on the target: a critically damped spring closes
//! the remaining gap without overshoot, and at 4/Δt² the average-acceleration rule lands a
//! critically damped coordinate on its equilibrium in two steps (its amplification is
//! (1 − ΩΔt/2)/(1 + ΩΔt/2) = 0). That equilibrium misses the target by ω²/(ω² + κ) of each
//! mode's share, under 1 % for the normalised spectra of the material rule
//! (ω² ≤ 0.04 ≪ 4); the spring keeps growing past it, so the miss shrinks fourfold a step
//! until the approach criterion holds (large shapes, whose pixel threshold is a small
//! fraction of their size, need those steps). The strain energy and loads of these steps are
//! reported as for any other.
//!
//! Settling needs uncoupled modal equations, i.e. consistent loads; with the paper's nodal
//! loads the free dynamics runs alone.

/// Growth of the attraction's spring per settling step. From the default κ = 1/55 the ramp
/// reaches 4/Δt² in four steps. Measured on the 56 different-object pairs of
/// `examples/different_objects_survey.rs` (ordered matches, 60 nodes), total steps at
/// k = 0.5, 1, 2, 4: growth 2 gives 985, 776, 838, 393 (k = 2 slower than k = 1, against the
/// paper's claim that a larger k needs fewer steps); growth 4 gives 985, 749, 735, 388.
pub const GROWTH: f64 = 4.0;

/// The spring κ = 4/Δt² at which a critically damped coordinate is deadbeat under the
/// average-acceleration rule (module docs), for the time step `dt`. The self-contact's
/// barrier stays at most this stiff, as it is explicit.
pub fn deadbeat(dt: f64) -> f64 {
    4.0 / (dt * dt)
}

/// The spring at which settling stops raising the attraction: 10⁶ × [`deadbeat`]. Past the
/// deadbeat spring the rule still damps a critically damped coordinate (its amplification
/// (1 − ΩΔt/2)/(1 + ΩΔt/2) lies in (−1, 0)), and what it damps is only the step-to-step move
/// of the equilibrium, four times smaller each step; the miss ω²/(ω² + κ) then falls below
/// 10⁻⁸ of each mode's share, so that a large shape (a threshold in pixels is a smaller
/// fraction of it) arrives too.
pub fn cap(dt: f64) -> f64 {
    1e6 * deadbeat(dt)
}

/// The window of settling steps over which [`Arrival::stalled`] looks for progress.
pub const STALL_STEPS: usize = 5;

/// The least fall of the mean distance over [`STALL_STEPS`] settling steps that is not a
/// stall: halved. Unhindered, settling shrinks the miss about fourfold a step (module docs),
/// a thousandfold over the window; a shape that only creeps (the self-contact holds it, and
/// gives way a fraction of a percent a step) would take hundreds of steps to arrive.
pub const STALL_FALL: f64 = 0.5;

/// Decides when the settling phase begins (module docs), and when it has stalled.
#[derive(Clone, Debug)]
pub struct Arrival {
    /// Steps after which the free dynamics has had two quarter periods of the attraction.
    patience: usize,
    previous: f64,
    begun: Option<usize>,
    /// The mean distances of the settling steps since the last stall.
    settling: Vec<f64>,
}

impl Arrival {
    /// A watcher for free dynamics whose attraction spring is `kappa` (κ = k / μ̄), with time
    /// step `dt`, starting at mean distance `start` (px).
    pub fn new(kappa: f64, dt: f64, start: f64) -> Arrival {
        // Two quarter periods π/√κ of the attraction alone, in steps; at least one step.
        let patience = if kappa > 0.0 {
            (std::f64::consts::PI / kappa.sqrt() / dt)
                .ceil()
                .clamp(1.0, 1e6) as usize
        } else {
            1
        };
        Arrival {
            patience,
            previous: start,
            begun: None,
            settling: Vec::new(),
        }
    }

    /// Judges a settling step's mean distance `mean` (px): true when it is more than
    /// [`STALL_FALL`] of the mean distance [`STALL_STEPS`] steps before, i.e. something other
    /// than the attraction holds the shape (the self-contact, [`super::contact`]); the count
    /// then starts again.
    pub fn stalled(&mut self, mean: f64) -> bool {
        self.settling.push(mean);
        let n = self.settling.len();
        if n > STALL_STEPS && mean > STALL_FALL * self.settling[n - 1 - STALL_STEPS] {
            self.settling.clear();
            return true;
        }
        false
    }

    /// The step at which settling began, if it has.
    pub fn begun(&self) -> Option<usize> {
        self.begun
    }

    /// Judges free step `step` (1-based) with its mean distance `mean` (px) and whether it is
    /// an equilibrium (the shape stopped moving); true when settling begins at this step.
    pub fn begins(&mut self, step: usize, mean: f64, equilibrium: bool) -> bool {
        if self.begun.is_some() {
            return false;
        }
        let growing = mean > self.previous;
        self.previous = mean;
        if growing || equilibrium || step >= self.patience {
            self.begun = Some(step);
            return true;
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn begins_when_the_distance_grows_or_patience_runs_out() {
        let mut a = Arrival::new(1.0 / 55.0, 1.0, 100.0);
        // π √55 ≈ 23.3: patience 24 steps.
        assert_eq!(a.patience, 24);
        assert!(!a.begins(1, 90.0, false));
        assert!(!a.begins(2, 50.0, false));
        assert!(a.begins(3, 51.0, false));
        assert_eq!(a.begun(), Some(3));
        assert!(!a.begins(4, 60.0, false));

        let mut b = Arrival::new(1.0 / 55.0, 1.0, 100.0);
        for step in 1..24 {
            assert!(!b.begins(step, 100.0 - step as f64, false));
        }
        assert!(b.begins(24, 70.0, false));

        let mut c = Arrival::new(0.5, 1.0, 100.0);
        assert!(c.begins(1, 10.0, true));
    }

    #[test]
    fn a_settling_morph_stalls_when_five_steps_do_not_halve_its_distance() {
        let mut a = Arrival::new(0.5, 1.0, 100.0);
        // Settling as it should: fourfold a step, never a stall.
        for k in 0..10 {
            assert!(!a.stalled(40.0 / 4f64.powi(k)));
        }
        let mut b = Arrival::new(0.5, 1.0, 100.0);
        // Creeping by 10 % a step: 0.9⁵ = 0.59 of the distance five steps before.
        for k in 0..5 {
            assert!(!b.stalled(40.0 * 0.9f64.powi(k)));
        }
        assert!(b.stalled(40.0 * 0.9f64.powi(5)));
        // The count starts again.
        assert!(!b.stalled(20.0));
    }
}
