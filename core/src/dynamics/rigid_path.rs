//! The animated rigid part of `--rigid-animate` (issue #11): how far along the similarity s
//! (A → aligned A) the shown shape is, moved by the same dynamics as the modes.
//!
//! The rigid part moves as a rigid body pulled by the same attraction as the nodes. Its
//! progress q ∈ [0, 1] is one more [`ModalEquation`]: that of the rigid modes (the lowest
//! three, method.md §3), with their mean ω² (0 with exact rigid modes) and damping, on the
//! attraction's spring as a rigid mode feels it (κ = k / μ̄ with consistent loads,
//! k |φ_j|² averaged over the three with nodal ones) and its dashpot, started at q = c_X
//! (eq. 18-19: velocity c_V c_X) and pulled towards q = 1. It is stepped with the morph's
//! Newmark rule, Δt and explicit or implicit loads, so that it takes the time the whole
//! dynamics would take to turn the shape. Where it would overshoot (q > 1) the rigid part has
//! arrived and stays: it carries no strain, and swinging past the target's orientation would
//! only be a detour.
//!
//! The shown shape at progress q is s_q ∘ s⁻¹ applied to the non-rigid dynamics' shape, s_q
//! the similarity interpolated to q about the centroid of A's matched nodes, which moves on
//! a straight line ([`Similarity::interpolate_about`]), its scale corrected in between for
//! the area the non-rigid part has yet to change ([`RigidPath::at`]).

use super::mode::ModalEquation;
use super::newmark::Step;
use super::{Loads, Settings, System};
use crate::geometry::{signed_area, Point};
use crate::rigid::Similarity;

/// The rigid part's progress along the similarity (module docs).
#[derive(Clone, Debug)]
pub struct RigidPath {
    similarity: Similarity,
    inverse: Similarity,
    /// Centroid of A's matched nodes: the shape turns and scales about it while it moves
    /// on a straight line ([`Similarity::interpolate_about`]).
    pivot: Point,
    /// The areas of A and B (px²) when both are closed: see [`RigidPath::at`].
    areas: Option<(f64, f64)>,
    /// The progress q as a modal equation pulled towards 1.
    progress: ModalEquation,
    /// Set once q has reached 1: it stays there.
    arrived: bool,
    step: Step,
    dt: f64,
    implicit: bool,
    settling: bool,
    /// β̂, the attraction dashpot's floor while settling.
    beta: f64,
}

impl RigidPath {
    /// The path along `s` about `pivot`, for the dynamics of `system` and `settings`, with the
    /// end areas `areas` of two closed shapes (px²).
    pub fn new(
        s: Similarity,
        pivot: Point,
        areas: Option<(f64, f64)>,
        system: &System<'_>,
        settings: &Settings,
    ) -> Result<Self, super::DynamicsError> {
        let rigid = 3.min(system.omega2.len());
        let mean = |f: &dyn Fn(usize) -> f64| (0..rigid).map(f).sum::<f64>() / rigid as f64;
        let spring = match settings.loads {
            Loads::Consistent => settings.k / system.mean_mass(),
            Loads::Nodal => settings.k * mean(&|j| system.modes.column(j).norm_squared()),
        };
        let q0 = settings.cx.clamp(0.0, 1.0);
        let progress = ModalEquation::start(
            mean(&|j| system.damping[j]),
            mean(&|j| system.omega2[j].max(0.0)),
            spring,
            system.stiffness_damping * spring,
            1.0,
            q0,
            settings.cv * settings.cx,
        );
        Ok(RigidPath {
            similarity: s,
            inverse: s.inverse(),
            pivot,
            areas,
            progress,
            arrived: q0 >= 1.0,
            step: settings.newmark.step(settings.dt)?,
            dt: settings.dt,
            implicit: settings.implicit_loads,
            settling: false,
            beta: system.stiffness_damping,
        })
    }

    /// The progress q ∈ [0, 1].
    pub fn progress(&self) -> f64 {
        if self.arrived {
            1.0
        } else {
            self.progress.motion.x.clamp(0.0, 1.0)
        }
    }

    /// Puts the rigid part at its end, q = 1 (the last step lands where the dynamics does).
    pub fn finish(&mut self) {
        self.arrived = true;
    }

    /// Begins the settling phase with the modes ([`super::arrival`]).
    pub fn begin_settling(&mut self) {
        self.settling = true;
        self.implicit = true;
    }

    /// s⁻¹, which takes the dynamics' shape back to A's place.
    pub fn inverse(&self) -> Similarity {
        self.inverse
    }

    /// The similarity along s at the progress q, applied after s⁻¹ to the non-rigid state
    /// `nodes` (px): s_q of [`Similarity::interpolate_about`], its scale corrected so that the
    /// shown area follows the blend (1 − q) area(A) + q area(B) of the end areas.
    ///
    /// The non-rigid dynamics can change the area late (its loads pull nodes along before the
    /// outline fills out or shrinks), and s_q alone then shows that lag: on 210 generated
    /// moderate pairs (issue #11's script, seed 500) up to 1.045 of the mean end area
    /// half-way, and 0.994-1.010 with the correction. The correction c = √(blend / area),
    /// clamped to [½, 2] against an in-between whose area collapses, is applied with the
    /// weight w = 4 q (1 − q): whole half-way, none at q = 1, where the shown state must be
    /// the dynamics' own (it is the one the approach criterion accepted); at q = 0 the state
    /// is s(A) and c = 1 anyway.
    pub fn at(&self, nodes: &[Point]) -> Similarity {
        let q = self.progress();
        let along = self.similarity.interpolate_about(self.pivot, q);
        let Some((from, to)) = self.areas else {
            return along;
        };
        // s⁻¹ scales areas by 1 / s², and s_q by s_q²: the shown area is (s_q / s)² · here.
        let here = signed_area(nodes).abs() / (self.similarity.scale * self.similarity.scale);
        let blend = (1.0 - q) * from + q * to;
        if !(here > 0.0 && blend > 0.0) {
            return along;
        }
        let c = (blend / (here * along.scale * along.scale))
            .sqrt()
            .clamp(0.5, 2.0);
        let w = 4.0 * q * (1.0 - q);
        let scaled = Similarity {
            scale: along.scale * (1.0 - w + w * c),
            ..along
        };
        // Scaled about the pivot's place, which keeps its straight path.
        Similarity {
            translation: scaled.translation + (along.apply(self.pivot) - scaled.apply(self.pivot)),
            ..scaled
        }
    }

    /// One Newmark step (eq. 15-16) of the progress; q stays at 1 once there.
    pub fn advance(&mut self) {
        if self.arrived {
            return;
        }
        if self.settling {
            let cap = super::arrival::cap(self.dt);
            self.progress
                .stiffen_critically(super::arrival::GROWTH, cap, self.beta);
        }
        self.progress.advance(&self.step, self.dt, self.implicit);
        if self.progress.motion.x >= 1.0 {
            self.arrived = true;
        }
    }
}
