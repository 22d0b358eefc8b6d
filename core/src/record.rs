//! The recorded states of a morph: each state of the integration in pixels, with its strain
//! energy (eq. 23-26), loads and distances to the target, as the result keeps them.

use crate::dynamics::rigid_path::RigidPath;
use crate::dynamics::{loads, Distance, Integration};
use crate::energy::strain_energy;
use crate::fem::Model;
use crate::geometry::{unstack, Normalization, Point, Turn};
use crate::Error;
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// One recorded state of the morph (an element of `"steps"` in physmorph-result/1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// Time t (normalised time; step n is at t = n Δt).
    pub t: f64,
    /// The intermediate shape's nodes, pixels.
    pub nodes: Vec<Point>,
    /// Global strain energy E = UᵀKU (eq. 23), in [`crate::energy::UNIT`].
    pub energy_global: f64,
    /// Each node's share e_i (eq. 26); they sum to `energy_global`.
    pub energy_local: Vec<f64>,
    /// Magnitude |R_i| of each node's load ("charge", eq. 20-21), normalised force.
    pub charges: Vec<f64>,
    /// Summed distance of the nodes to their targets (a matched node's partner, an
    /// unmatched node's point of the target, method.md §5), pixels.
    pub total_distance: f64,
    /// Mean distance of the nodes to their targets, pixels.
    pub mean_distance: f64,
}

/// Turns the states of the morph into recorded steps in pixels.
pub(crate) struct Recorder<'a> {
    pub(crate) frame: Normalization,
    /// The turn from the model's orientation to the frame's.
    pub(crate) turn: Turn,
    pub(crate) model: &'a Model,
    pub(crate) initial: &'a DVector<f64>,
    /// The target point of every node (dynamics::Targets), pixels.
    pub(crate) targets: &'a [Point],
}

impl Recorder<'_> {
    pub(crate) fn record(&self, sim: &Integration<'_>) -> Result<Step, Error> {
        let u = sim.displacement();
        let nodes: Vec<Point> = unstack(&(self.initial + u))
            .into_iter()
            .map(|p| self.frame.to_pixels(self.turn.apply(p)))
            .collect();
        let e = strain_energy(&self.model.stiffness, u)?;
        let (total, mean) = target_distance(&nodes, self.targets);
        Ok(Step {
            t: sim.time(),
            nodes,
            energy_global: e.global,
            energy_local: e.local,
            charges: loads::magnitudes(sim.loads()),
            total_distance: total,
            mean_distance: mean,
        })
    }
}

impl Step {
    /// Every number of the step is finite (the result never holds NaN or infinities).
    pub(crate) fn is_finite(&self) -> bool {
        self.t.is_finite()
            && self.nodes.iter().all(|p| p.is_finite())
            && self.energy_global.is_finite()
            && self.energy_local.iter().all(|e| e.is_finite())
            && self.charges.iter().all(|c| c.is_finite())
            && self.total_distance.is_finite()
    }
}

/// The step's distance to its targets for the stop criteria: its summed and mean distance,
/// and its farthest node's, pixels.
pub(crate) fn distance_of(step: &Step, targets: &[Point]) -> Distance {
    Distance {
        total: step.total_distance,
        mean: step.mean_distance,
        farthest: farthest(&step.nodes, targets),
    }
}

/// The largest distance of a node to its target point, pixels.
fn farthest(nodes: &[Point], targets: &[Point]) -> f64 {
    nodes
        .iter()
        .zip(targets)
        .map(|(p, t)| p.distance(*t))
        .fold(0.0, f64::max)
}

/// Summed and mean distance of the nodes to their target points, pixels (what a step keeps;
/// [`distance_of`] adds the farthest node when the stop asks).
fn target_distance(nodes: &[Point], targets: &[Point]) -> (f64, f64) {
    let total: f64 = nodes.iter().zip(targets).map(|(p, t)| p.distance(*t)).sum();
    (total, total / nodes.len().max(1) as f64)
}

/// The recorded step as shown: the dynamics' own, or with [`crate::morph::RigidMode::Animate`] moved back
/// by s⁻¹ and along s to the rigid path's progress, its distances to the target recomputed.
pub(crate) fn shown(step: &Step, turn: Option<&RigidPath>, targets: &[Point]) -> Step {
    let Some(turn) = turn else {
        return step.clone();
    };
    let along = turn.at(&step.nodes);
    let nodes: Vec<Point> = step
        .nodes
        .iter()
        .map(|&q| along.apply(turn.inverse().apply(q)))
        .collect();
    let (total, mean) = target_distance(&nodes, targets);
    Step {
        nodes,
        total_distance: total,
        mean_distance: mean,
        ..step.clone()
    }
}
