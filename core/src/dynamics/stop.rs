//! When the morph stops (§7 of the paper, method.md §6): approach to the target, equilibrium,
//! step limit, divergence, or cancellation by the caller.

use super::DynamicsError;
use crate::schema;
use serde::{Deserialize, Serialize};

/// Which criterion ended the morph (the `"stop"` field of physmorph-result/1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// The nodes came within the approach threshold of their targets.
    Approach,
    /// The shape stopped moving: the largest node displacement of a step fell below the
    /// equilibrium tolerance (the loads balance the elastic forces, maybe short of the target).
    Equilibrium,
    /// The step limit was reached first.
    MaxSteps,
    /// The motion blew up: non-finite values, or the distance to the target kept growing
    /// beyond where it started (explicit loads with too large a k, method.md §4).
    Diverged,
    /// The caller's progress callback asked to stop.
    Cancelled,
}

/// The stop criteria and their thresholds (method.md §6). Distances are in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Criteria {
    /// Approach: stop when the summed distance of the nodes to their targets (method.md §5:
    /// the matched nodes' partners, the unmatched nodes' points of B) is at most this (px;
    /// the paper uses 220 px over 59 nodes).
    pub total_px: Option<f64>,
    /// Approach: stop when the mean distance of the nodes to their targets is at most this
    /// (px; the paper's 220 px over 59 nodes is 3.7 px).
    pub mean_px: Option<f64>,
    /// Approach, besides `total_px` or `mean_px`: no node farther than this from its target
    /// (px; `None`, the paper's criterion, has no such bound). [`crate::morph::MorphConfig`]
    /// sets it to [`FARTHEST`] × `mean_px` when the morph settles on all of A's modes
    /// (method.md §6), so that a few nodes still on their way, which a small mean hides,
    /// arrive too.
    pub farthest_px: Option<f64>,
    /// Equilibrium: stop when no node moved more than this in the last step (px).
    pub equilibrium_px: f64,
    /// Stop after this many steps.
    pub max_steps: usize,
    /// Divergence: stop when the total distance has climbed to a new high above its value at
    /// t = 0 this many times. A damped motion towards the target never gets farther than it
    /// started; an unstable one does, steadily or in growing swings (the count follows the
    /// envelope, so swings do not reset it).
    pub divergence_steps: usize,
}

/// The target's RMS radius (px, method.md §0) from which down the criteria's distances shrink
/// with it ([`Criteria::for_target`]): there the paper's 3.7 px a node is 7.4 % of the object.
/// Every object of the surveys behind the defaults is larger (RMS radii 75-101 px; the
/// elementary survey's 100 and 300 px shapes), so their thresholds stay the pixels measured.
pub const REFERENCE_RADIUS: f64 = 50.0;

/// The bound on the farthest node's distance to its target, in multiples of the mean's
/// threshold, that a settling morph's approach also needs ([`Criteria::farthest_px`]): 7.4 px
/// at the default 3.7 px. Measured on the different-object survey (60 and 120 nodes, with and
/// without the glyphs): the pairs whose last state reaches within a tenth of B's RMS radius of
/// every node of B went from 52, 55, 138 and 140 without the bound to 55, 55, 151 and 151
/// with twice the mean (148 and 142 with three times it), for 1-2 % more steps, every pair
/// still fold-free.
pub const FARTHEST: f64 = 2.0;

/// Distance of the current shape to its targets over every node, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distance {
    /// Σ over the nodes of |X_i − T_i|, T_i node i's target (px).
    pub total: f64,
    /// `total` divided by the number of nodes (px).
    pub mean: f64,
    /// The largest |X_i − T_i| (px).
    pub farthest: f64,
}

impl Criteria {
    /// Checks that every threshold is a finite, non-negative number and that the divergence
    /// test looks at least at one step.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        let check = |p: schema::Parameter, v: f64| DynamicsError::check(p.name, v, p.range());
        if let Some(v) = self.total_px {
            check(schema::STOP_TOTAL, v)?;
        }
        if let Some(v) = self.mean_px {
            check(schema::STOP_MEAN, v)?;
        }
        if let Some(v) = self.farthest_px {
            DynamicsError::check("farthest_px", v, schema::STOP_MEAN.range())?;
        }
        check(schema::EQUILIBRIUM, self.equilibrium_px)?;
        check(schema::DIVERGENCE_STEPS, self.divergence_steps as f64)
    }

    /// These criteria for a target of RMS radius `radius` px (method.md §6): the approach and
    /// equilibrium distances times min(1, `radius` / [`REFERENCE_RADIUS`]). A threshold in
    /// pixels is a share of the object that grows as the object shrinks: 3.7 px is 7.4 % of a
    /// 50 px object but 37 % of an icon's 10 px, and a shape given in small units (a point
    /// list in [0, 1]) would start within it and never move. Below the reference size the
    /// morph is thus the same as that of the pair scaled up to it, scaled back down.
    pub fn for_target(self, radius: f64) -> Criteria {
        let f = (radius / REFERENCE_RADIUS).min(1.0);
        // A degenerate radius (0 or not a number) leaves the pixels as given.
        if f.is_nan() || f <= 0.0 {
            return self;
        }
        Criteria {
            total_px: self.total_px.map(|t| t * f),
            mean_px: self.mean_px.map(|t| t * f),
            farthest_px: self.farthest_px.map(|t| t * f),
            equilibrium_px: self.equilibrium_px * f,
            ..self
        }
    }

    /// True when the distance is within an approach threshold, and the farthest node within
    /// its bound if there is one.
    pub fn approached(&self, d: Distance) -> bool {
        (self.total_px.is_some_and(|t| d.total <= t) || self.mean_px.is_some_and(|t| d.mean <= t))
            && self.farthest_px.is_none_or(|f| d.farthest <= f)
    }
}

/// Watches the steps of one morph and says when to stop.
#[derive(Clone, Debug)]
pub struct Monitor {
    criteria: Criteria,
    highest: f64,
    highs: usize,
}

impl Monitor {
    /// A monitor starting from the distance at t = 0.
    pub fn new(criteria: Criteria, start: Distance) -> Monitor {
        Monitor {
            criteria,
            highest: start.total,
            highs: 0,
        }
    }

    /// Judges step `step` (1-based): its distance to the target, the largest node movement
    /// during the step (px), and whether every value it produced is finite. The first
    /// criterion met, in the order diverged (non-finite), approach, diverged (new highs),
    /// equilibrium, step limit, is returned.
    pub fn observe(
        &mut self,
        step: usize,
        d: Distance,
        movement_px: f64,
        finite: bool,
    ) -> Option<Stop> {
        if !finite || !d.total.is_finite() || !movement_px.is_finite() {
            return Some(Stop::Diverged);
        }
        if self.criteria.approached(d) {
            return Some(Stop::Approach);
        }
        if d.total > self.highest {
            self.highest = d.total;
            self.highs += 1;
            if self.highs >= self.criteria.divergence_steps {
                return Some(Stop::Diverged);
            }
        }
        if movement_px <= self.criteria.equilibrium_px {
            return Some(Stop::Equilibrium);
        }
        if step >= self.criteria.max_steps {
            return Some(Stop::MaxSteps);
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn criteria() -> Criteria {
        Criteria {
            total_px: Some(100.0),
            mean_px: Some(2.0),
            farthest_px: None,
            equilibrium_px: 0.01,
            max_steps: 50,
            divergence_steps: 3,
        }
    }

    #[test]
    fn thresholds_shrink_with_a_target_smaller_than_the_reference() {
        let c = criteria();
        let small = c.for_target(REFERENCE_RADIUS / 4.0);
        assert_eq!(small.total_px, Some(25.0));
        assert_eq!(small.mean_px, Some(0.5));
        assert_eq!(small.equilibrium_px, 0.0025);
        assert_eq!((small.max_steps, small.divergence_steps), (50, 3));
        // At and above the reference, and for a degenerate radius, the pixels stand.
        for r in [REFERENCE_RADIUS, 300.0, 0.0, f64::NAN] {
            assert_eq!(c.for_target(r), c, "{r}");
        }
    }

    /// A distance of `total` px over 100 nodes, each as far as the mean.
    fn d(total: f64) -> Distance {
        Distance {
            total,
            mean: total / 100.0,
            farthest: total / 100.0,
        }
    }

    #[test]
    fn approach_by_total_or_mean() {
        let c = criteria();
        assert!(c.approached(d(100.0)));
        assert!(!c.approached(d(250.0)));
        let mean_only = Criteria {
            total_px: None,
            ..c
        };
        assert!(mean_only.approached(d(150.0)));
        assert!(!mean_only.approached(d(250.0)));
        let mut m = Monitor::new(c, d(1000.0));
        assert_eq!(m.observe(1, d(500.0), 5.0, true), None);
        assert_eq!(m.observe(2, d(90.0), 5.0, true), Some(Stop::Approach));
    }

    #[test]
    fn a_bound_on_the_farthest_node_holds_the_approach_back_until_it_arrives() {
        // A mean within the threshold with one node 5 px off: not there with a 4 px bound,
        // there once that node is within 4 px; without a bound, there at once.
        let bounded = Criteria {
            farthest_px: Some(4.0),
            ..criteria()
        };
        let lagging = Distance {
            farthest: 5.0,
            ..d(90.0)
        };
        assert!(criteria().approached(lagging));
        assert!(!bounded.approached(lagging));
        assert!(bounded.approached(Distance {
            farthest: 4.0,
            ..d(90.0)
        }));
        let mut m = Monitor::new(bounded, d(1000.0));
        assert_eq!(m.observe(1, lagging, 5.0, true), None);
        // The bound shrinks with a small target as the other distances do.
        assert_eq!(
            bounded.for_target(REFERENCE_RADIUS / 4.0).farthest_px,
            Some(1.0)
        );
    }

    #[test]
    fn equilibrium_and_step_limit() {
        let mut m = Monitor::new(criteria(), d(1000.0));
        assert_eq!(m.observe(1, d(600.0), 0.005, true), Some(Stop::Equilibrium));
        let mut m = Monitor::new(criteria(), d(1000.0));
        assert_eq!(m.observe(49, d(600.0), 1.0, true), None);
        assert_eq!(m.observe(50, d(590.0), 1.0, true), Some(Stop::MaxSteps));
    }

    #[test]
    fn divergence_needs_repeated_growth_beyond_the_start() {
        // An overshoot that grows back towards, but stays below, the initial distance is a
        // physical oscillation, not a divergence.
        let mut m = Monitor::new(criteria(), d(1000.0));
        for (s, t) in [300.0, 400.0, 500.0, 600.0, 700.0, 999.0]
            .iter()
            .enumerate()
        {
            assert_eq!(m.observe(s + 1, d(*t), 1.0, true), None);
        }
        // Growth past the initial distance to a third new high: diverged.
        let mut m = Monitor::new(criteria(), d(1000.0));
        assert_eq!(m.observe(1, d(900.0), 1.0, true), None);
        assert_eq!(m.observe(2, d(1100.0), 1.0, true), None);
        assert_eq!(m.observe(3, d(1500.0), 1.0, true), None);
        assert_eq!(m.observe(4, d(2500.0), 1.0, true), Some(Stop::Diverged));
        // Growing swings (as explicit loads with a large k give) count their new highs even
        // though the distance falls in between.
        let mut m = Monitor::new(criteria(), d(1000.0));
        let swings = [400.0, 1200.0, 300.0, 1800.0, 250.0];
        for (s, t) in swings.iter().enumerate() {
            assert_eq!(m.observe(s + 1, d(*t), 1.0, true), None);
        }
        assert_eq!(m.observe(6, d(2600.0), 1.0, true), Some(Stop::Diverged));
        // Non-finite values: diverged at once.
        let mut m = Monitor::new(criteria(), d(1000.0));
        assert_eq!(m.observe(1, d(f64::NAN), 1.0, true), Some(Stop::Diverged));
        let mut m = Monitor::new(criteria(), d(1000.0));
        assert_eq!(m.observe(1, d(10.0), 1.0, false), Some(Stop::Diverged));
    }

    #[test]
    fn invalid_thresholds_are_refused() {
        assert!(criteria().validate().is_ok());
        let bad = Criteria {
            mean_px: Some(-1.0),
            ..criteria()
        };
        let err = bad.validate().unwrap_err();
        assert!(err.to_string().contains("stop_mean"), "{err}");
        let bad = Criteria {
            divergence_steps: 0,
            ..criteria()
        };
        assert!(bad.validate().is_err());
    }

    #[test]
    fn stop_serialises_as_the_result_format_says() {
        assert_eq!(
            serde_json::to_string(&Stop::MaxSteps).unwrap(),
            "\"max_steps\""
        );
        assert_eq!(
            serde_json::to_string(&Stop::Approach).unwrap(),
            "\"approach\""
        );
    }
}
