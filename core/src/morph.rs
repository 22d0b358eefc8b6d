//! The whole morph (method.md §0-8): one function from two shapes, and optionally their
//! matches, to the trajectory of intermediate shapes, serialising to `physmorph-result/1`
//! (shared/cli.md).
//!
//! The stages, each a value the next one takes:
//!
//! 1. matches: given, or modal matching of A and B (as [`crate::matching::match_shapes`]);
//! 2. rigid part (method.md §8, paper §6.2): with [`RigidMode::Remove`] or
//!    [`RigidMode::Animate`] the similarity best mapping the matched nodes of A onto B
//!    ([`crate::rigid::estimate`]) is applied to A first;
//! 3. one model, that of the initial shape (A, or A aligned), in its normalised frame and with
//!    the σ relative to size that the matching gives both shapes (method.md §0,
//!    [`crate::matching::common_sigma`]): the matching's own model of A; its modes, the kept
//!    band (all or a fraction, lowest first) and Rayleigh damping from two ratios (method.md
//!    §2);
//! 4. targets of every node (eq. 20-21, [`crate::dynamics::loads`]) expressed in that frame;
//! 5. Newmark mode superposition ([`crate::dynamics::Integration`]) step by step, each state
//!    mapped back to pixels, its strain energy (eq. 23-26) and loads recorded ([`Step`]), until a stop
//!    criterion ([`crate::dynamics::stop`]) fires;
//! 6. the quality of the in-betweens ([`crate::quality`]) measured on the recorded steps.
//!
//! Limits on work (docs/limits.md): a morph takes at most [`MAX_STEPS`] steps, and records at
//! most [`MAX_NODE_STATES`] node states (steps + 1 times A's nodes), checked before any model
//! is built; past either, [`DynamicsError::TooMuchWork`] or a `max_steps` parameter error names
//! `max_steps` (`--max-steps`) and the node count as what to lower. Frames drawn from a result
//! are bounded where they are drawn (the CLI's picture exports).
//!
//! Scale invariance (method.md §0): scaling both shapes (and the pixel thresholds) by s
//! leaves every normalised quantity unchanged, so the number of steps, the energies and the
//! loads are the same and every intermediate shape is scaled by s.

use crate::dynamics::arrival::Arrival;
use crate::dynamics::rigid_path::RigidPath;
use crate::dynamics::stop::FARTHEST;
use crate::dynamics::{contact, ContactSettings};
use crate::dynamics::{
    Criteria, DynamicsError, Integration, LoadError, Loads, Monitor, Newmark, Settings, Stop,
    System, Targets, Unmatched,
};
use crate::energy;
use crate::fem::damping::DampingFit;
use crate::fem::{Material, ModelParams, RigidModes, Sigma};
use crate::geometry::{centroid, stack, Normalization, Point, Shape, Turn};
use crate::matching::{common_sigma, match_modes, MatchParams, Matches, GIVEN};
use crate::modal::{PreparedShape, PreparedShapes};
use crate::quality::Quality;
pub use crate::record::Step;
use crate::record::{distance_of, shown, Recorder};
use crate::rigid::{self, Similarity};
use crate::schema;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The `"format"` of a morph result.
pub const FORMAT: &str = "physmorph-result/1";

/// Largest accepted step limit ([`MorphConfig::max_steps`]). The paper's morphs take 7 to 10
/// steps and the default limit is 200; a limit a thousand times the paper's still runs in
/// seconds on a 60-node contour, and bounds the time of a mistaken `--max-steps 1e9`.
pub const MAX_STEPS: usize = 10_000;

/// Largest number of node states a morph may record: (max_steps + 1) × A's node count. Each
/// state keeps a position, a local energy and a load (32 bytes, about 80 in JSON), so the
/// result stays under 160 MB in memory; 200 steps of a 5000-node shape, or 10 000 steps of a
/// 500-node one, fit.
pub const MAX_NODE_STATES: usize = 5_000_000;

/// What to do with the similarity (rotation, uniform scale, translation) between the shapes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RigidMode {
    /// Morph A as given: the dynamics carries the rigid part as well, as the paper does. A
    /// turn then shrinks half-way, as a node-wise blend does (a 90° turn to half the area,
    /// docs/bench/inbetween_quality.txt): the attraction pulls each node along the chord.
    None,
    /// Apply the similarity best mapping A's matched nodes onto B's to A first, and morph
    /// from the result: only the non-rigid part is simulated (paper §6.2, method.md §8,
    /// `--rigid`). The trajectory starts from the aligned shape.
    Remove,
    /// Split the similarity off as for `Remove`, simulate the non-rigid part, and animate
    /// the similarity alongside it (angle and area interpolated, translation linear; the
    /// scale also makes up in between for the area the non-rigid part changes late),
    /// its progress that of a rigid body pulled by the same attraction and integrated with
    /// the same Newmark steps, so that step 0 is A itself and the last step lands where the
    /// dynamics does (`--rigid-animate`, issue #11). Energies and loads are the non-rigid
    /// part's. The default: a turned, scaled or moved copy turns, scales and moves without
    /// shrinking on the way.
    #[default]
    Animate,
}

/// Every parameter of a morph (the `"parameters"` of physmorph-result/1). Missing fields
/// take their defaults: the paper's settings where it gives them (§7: polyethylene, k = 1,
/// Δt = 1, damping 0.5-3 %, all modes, approach at 3.7 px a node).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MorphConfig {
    /// Width σ of the Gaussians of the element (eq. 1), as a multiple of the mean node
    /// spacing or in pixels (default: [`crate::fem::DEFAULT_SIGMA_FACTOR`] spacings).
    pub sigma: Sigma,
    /// The virtual material, physical SI values mapped into normalised units by the rule
    /// of [`crate::fem::material::RULE`] (method.md §1; default polyethylene, the paper's).
    pub material: Material,
    /// Global stiffness constant k of the loads R = k (X₂ − X) (eq. 20-21), in normalised
    /// force per normalised length; default 1 (the paper's). ≥ 0.
    pub k: f64,
    /// Time step Δt of the integration (eq. 15), normalised time; default 1 (the paper's).
    pub dt: f64,
    /// Critical damping ratios [ξ₁, ξ₂] at the lowest non-rigid (the 4th) and the highest
    /// kept mode, giving Rayleigh's C = α̂ M + β̂ K (eq. 5, method.md §2); default
    /// [0.005, 0.03], the paper's 0.5 % to 3 %.
    pub damping: [f64; 2],
    /// Newmark's α and δ (eq. 15-17); default α = ¼, δ = ½ (average acceleration, no
    /// numerical damping). [`Newmark::dissipative`] gives eq. 17's choice.
    pub newmark: Newmark,
    /// Fraction of the 2m modes kept in the superposition (eq. 12), lowest first: 1 = all
    /// (default), 0.667 = two thirds (the paper's §7 comparison). In (0, 1].
    pub modes_fraction: f64,
    /// c_X of the initial displacement U⁰ = c_X (X₂ − X₁) (eq. 18, 22), dimensionless;
    /// default 0 (the morph starts from A itself).
    pub cx: f64,
    /// c_V of the initial modal velocity Ẋ⁰ = c_V X⁰ (eq. 19), per unit time; default 0.
    /// Acts only with c_X ≠ 0.
    pub cv: f64,
    /// What to do with the rigid part (method.md §8); default animated apart from the dynamics.
    pub rigid: RigidMode,
    /// How nodes are matched when no matches are given (method.md §3).
    pub matching: MatchParams,
    /// Approach criterion on the summed distance of the nodes to their targets (method.md
    /// §5-6), pixels (the paper: 220 px over 59 nodes); default none.
    pub stop_total: Option<f64>,
    /// Approach criterion on the mean distance of the nodes to their targets, pixels;
    /// default 3.7 (the paper's 220 px over 59 nodes).
    pub stop_mean: Option<f64>,
    /// Equilibrium criterion: stop when no node moves more than this in a step, pixels;
    /// default 0.01. This and the approach thresholds shrink with a target of under 50 px
    /// RMS radius ([`Criteria::for_target`], method.md §6).
    pub equilibrium: f64,
    /// Step limit; default 200.
    pub max_steps: usize,
    /// Divergence criterion: stop when the summed distance grew this many steps running
    /// beyond its value at t = 0 (method.md §4); default 5.
    pub divergence_steps: usize,
    /// Treat the attraction implicitly, stable for any k (beyond the paper, see
    /// [`Integration`]); default false (the paper's explicit loads R^t, eq. 16).
    pub implicit_loads: bool,
    /// How the attraction becomes forces (method.md §5); default consistent.
    pub loads: Loads,
    /// Whether the model's three lowest modes are made exactly rigid (method.md §1); default
    /// exact.
    pub rigid_modes: RigidModes,
    /// Carry the shape onto its target by the settling phase when the free dynamics does not
    /// arrive ([`crate::dynamics::arrival`], method.md §6); default true. Needs consistent
    /// loads: with nodal ones the free dynamics runs alone.
    pub settle: bool,
    /// Keep the in-betweens from crossing themselves by self-contact, a barrier between
    /// non-adjacent parts of the contour, taken implicitly ([`crate::dynamics::contact`]);
    /// default true. Acts with consistent loads.
    pub self_contact: bool,
    /// Where unmatched nodes are pulled (method.md §5); default along the target's contour.
    pub unmatched: Unmatched,
}

impl Default for MorphConfig {
    fn default() -> MorphConfig {
        MorphConfig {
            sigma: Sigma::default(),
            material: Material::default(),
            k: 1.0,
            dt: 1.0,
            damping: [0.005, 0.03],
            newmark: Newmark::average_acceleration(),
            modes_fraction: 1.0,
            cx: 0.0,
            cv: 0.0,
            rigid: RigidMode::default(),
            matching: MatchParams::default(),
            stop_total: None,
            stop_mean: Some(3.7),
            equilibrium: 0.01,
            max_steps: 200,
            divergence_steps: 5,
            implicit_loads: false,
            loads: Loads::Consistent,
            rigid_modes: RigidModes::Exact,
            settle: true,
            self_contact: true,
            unmatched: Unmatched::default(),
        }
    }
}

impl MorphConfig {
    /// Whether the morph settles (method.md §6): asked for, and possible with consistent
    /// loads only (the uncoupled modal equations).
    pub fn settles(&self) -> bool {
        self.settle && self.loads == Loads::Consistent
    }

    /// The stop criteria of this configuration (method.md §6).
    pub fn criteria(&self) -> Criteria {
        Criteria {
            total_px: self.stop_total,
            mean_px: self.stop_mean,
            // Only a settling morph on every mode can be held to every node: the free dynamics
            // swings past, and a part of the modes cannot move a node everywhere (two thirds
            // of them: 7 of the survey's 56 pairs ran to the step limit with the bound).
            farthest_px: self
                .stop_mean
                .filter(|_| self.settles() && self.modes_fraction >= 1.0)
                .map(|t| FARTHEST * t),
            equilibrium_px: self.equilibrium,
            max_steps: self.max_steps,
            divergence_steps: self.divergence_steps,
        }
    }

    /// The integration settings of this configuration (method.md §4-5).
    pub fn settings(&self) -> Settings {
        Settings {
            k: self.k,
            dt: self.dt,
            newmark: self.newmark,
            cx: self.cx,
            cv: self.cv,
            implicit_loads: self.implicit_loads,
            loads: self.loads,
            contact: None,
        }
    }

    /// The model parameters of this configuration.
    pub fn model(&self) -> ModelParams {
        ModelParams {
            sigma: self.sigma,
            material: self.material.clone(),
            rigid_modes: self.rigid_modes,
        }
    }

    /// Number of modes kept out of `total`: the fraction, rounded, at least 2 (Rayleigh
    /// damping needs two frequencies).
    fn kept_modes(&self, total: usize) -> Result<usize, DynamicsError> {
        let f = self.modes_fraction;
        let bounds = schema::MODES_FRACTION;
        DynamicsError::check(bounds.name, f, bounds.range())?;
        Ok(((f * total as f64).round() as usize).clamp(2.min(total), total))
    }
}

/// The outcome of a morph: `physmorph-result/1` (shared/cli.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MorphResult {
    /// Always [`FORMAT`].
    pub format: String,
    /// Every parameter used, defaults included.
    pub parameters: MorphConfig,
    /// The source shape, as given.
    #[serde(with = "shape_file")]
    pub a: Shape,
    /// The target shape.
    #[serde(with = "shape_file")]
    pub b: Shape,
    /// The node pairs that drove the morph.
    pub matches: Matches,
    /// The similarity split off A (method.md §8), or `null`.
    pub rigid: Option<Similarity>,
    /// The criterion that ended the morph.
    pub stop: Stop,
    /// The states from t = 0 (step 0, the initial shape) to the last step.
    pub steps: Vec<Step>,
    /// The unit of the energies.
    pub energy_unit: String,
    /// How good the in-betweens are ([`crate::quality`]): folds, half-way area, edge-length
    /// distortion. Always given by [`morph`]; absent in results written before it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quality: Option<Quality>,
    /// The Rayleigh damping used for the ratios asked (method.md §2): α̂, β̂, and whether the
    /// two ratios are honoured exactly. Always given by [`morph`]; absent in older results.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<DampingFit>,
    /// The step at which the settling phase began ([`crate::dynamics::arrival`]), or `null`
    /// when the free dynamics stopped by itself.
    #[serde(default)]
    pub settled_from: Option<usize>,
    /// The step after which the self-contact was released because it held the settling
    /// shape short of its target ([`crate::dynamics::contact`]), or `null`.
    #[serde(default)]
    pub contact_released: Option<usize>,
}

/// Morphs shape `a` into shape `b` (method.md §0-8). `matches` pairs nodes of `a` with
/// nodes of `b`; without them the shapes are matched by `config.matching`.
pub fn morph(
    a: &Shape,
    b: &Shape,
    matches: Option<&Matches>,
    config: &MorphConfig,
) -> Result<MorphResult, Error> {
    morph_with_progress(a, b, matches, config, &mut |_, _| true)
}

/// [`morph`], calling `progress(step, mean distance in px)` after every recorded step
/// (step 0 included); returning false stops the morph with [`Stop::Cancelled`], keeping
/// the steps so far.
pub fn morph_with_progress(
    a: &Shape,
    b: &Shape,
    matches: Option<&Matches>,
    config: &MorphConfig,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<MorphResult, Error> {
    integrate(&prepare(a, b, matches, config)?, config, progress)
}

/// [`morph_with_progress`] with the shapes' models and modes taken from `kept` when it has
/// them, and kept there when solved: a morph run again with other loads, steps, damping or
/// matches solves nothing (issue #23).
pub fn morph_in(
    kept: &mut PreparedShapes,
    a: &Shape,
    b: &Shape,
    matches: Option<&Matches>,
    config: &MorphConfig,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<MorphResult, Error> {
    integrate(&prepare_in(kept, a, b, matches, config)?, config, progress)
}

/// A morph made ready to integrate (stages 1-4 of the module docs): the matches, the rigid
/// part, the initial shape with its model and all its modes, and the targets.
#[derive(Clone, Debug)]
pub struct Prepared {
    a: Shape,
    b: Shape,
    matches: Matches,
    similarity: Option<Similarity>,
    /// A's matched nodes (the rigid path turns about their centroid).
    from: Vec<Point>,
    start: Shape,
    targets: Targets,
    /// A's model and all its modes. The initial shape is A moved by the similarity: in its
    /// normalised frame (`frame`) it is A's normalised shape turned by `turn`, and so is its
    /// model (K' = 𝓡K𝓡ᵀ, Φ' = 𝓡Φ). The dynamics runs in A's orientation instead, with the
    /// targets turned back and each recorded state turned on, which gives the same numbers
    /// without forming the turned 2m × 2m matrices on every morph (method.md §0).
    solved: Arc<PreparedShape>,
    /// The initial shape's normalised frame.
    frame: Normalization,
    /// The turn from A's orientation to the initial shape's (the identity without a similarity).
    turn: Turn,
}

/// Stages 1-4 of the module docs for `a` into `b` under `config`: `matches` given, or found
/// by modal matching; the rigid part; the model and modes of the initial shape; the targets.
pub fn prepare(
    a: &Shape,
    b: &Shape,
    matches: Option<&Matches>,
    config: &MorphConfig,
) -> Result<Prepared, Error> {
    prepare_in(&mut PreparedShapes::new(usize::MAX), a, b, matches, config)
}

/// [`prepare`] with the models and modes of A (and of B for the matching) taken from `kept`
/// when it has them, and kept there when solved.
pub fn prepare_in(
    kept: &mut PreparedShapes,
    a: &Shape,
    b: &Shape,
    matches: Option<&Matches>,
    config: &MorphConfig,
) -> Result<Prepared, Error> {
    config.criteria().validate()?;
    check_work(config.max_steps, a.len())?;
    // Traced outlines are smoothed until they do not cross themselves (contour::smooth); shape
    // files, drawings and SVG paths may, and are refused here rather than morphed into folds.
    for (which, shape) in [("A", a), ("B", b)] {
        if shape.self_intersects() {
            return Err(Error::NotSimple { which });
        }
    }
    // One model of A serves the matching and the dynamics (issue #23: one modal solve per
    // shape): both shapes take one σ relative to their size, the denser one's (method.md §3,
    // common_sigma), whether the matches are found or given.
    let (params_a, params_b) = common_sigma(a, b, &config.model());
    let (matches, found_a) = match matches {
        Some(m) => (m.clone(), None),
        None => {
            // As match_shapes_in, but a model that cannot be built is the morph's own error
            // (Error::Fem, naming the parameter), not a matching error.
            let (ka, kb) = kept.pair((a, &params_a), (b, &params_b))?;
            let found = match_modes(a, &ka.modes, b, &kb.modes, &config.matching)?;
            (found, Some(ka))
        }
    };

    // Method.md §8: the similarity of the matched pairs, applied to A.
    // Given matches may name nodes that do not exist: refused before anything indexes them.
    let (m, n) = (a.len(), b.len());
    if let Some(&(i, j)) = matches.pairs.iter().find(|&&(i, j)| i >= m || j >= n) {
        return Err(DynamicsError::from(LoadError::OutOfRange { a: i, b: j, m, n }).into());
    }
    let from: Vec<Point> = matches.pairs.iter().map(|&(i, _)| a.nodes[i]).collect();
    let similarity = match config.rigid {
        RigidMode::None => None,
        RigidMode::Remove | RigidMode::Animate => {
            let to: Vec<Point> = matches.pairs.iter().map(|&(_, j)| b.nodes[j]).collect();
            Some(rigid::estimate(&from, &to)?)
        }
    };
    let start = match &similarity {
        Some(s) => Shape::with_closed(a.nodes.iter().map(|&p| s.apply(p)).collect(), a.closed)?,
        None => a.clone(),
    };
    // The user's own pairs are kept as given; a computed correspondence may be widened where
    // it cuts B short (dynamics::loads).
    let computed = matches.method != GIVEN;
    let targets = Targets::new(&start, b, &matches.pairs, config.unmatched, computed)
        .map_err(DynamicsError::from)?;

    let solved = match found_a {
        Some(own) => own,
        None => kept.get(a, &params_a)?,
    };
    let (frame, turn) = match &similarity {
        Some(s) => (start.normalization(), s.turn()),
        None => (solved.model.frame, Turn::new(0.0)),
    };
    Ok(Prepared {
        a: a.clone(),
        b: b.clone(),
        matches,
        similarity,
        from,
        start,
        targets,
        solved,
        frame,
        turn,
    })
}

/// Stages 5-6 of the module docs: the dynamics of a [`prepare`]d morph under `config` (the
/// same configuration), step by step until a stop criterion, and the quality of its
/// in-betweens; `progress` as for [`morph_with_progress`].
pub fn integrate(
    prepared: &Prepared,
    config: &MorphConfig,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<MorphResult, Error> {
    let Prepared {
        a,
        b,
        matches,
        similarity,
        from,
        start,
        targets,
        solved,
        frame,
        turn: orientation,
    } = prepared;
    let (model, modes) = (&solved.model, &solved.modes);
    let (matches, similarity) = (matches.clone(), *similarity);
    let criteria = config.criteria().for_target(b.normalization().scale);
    let settings = config.settings();
    // All modes (the default) are A's own, borrowed: a band is a copy of its columns.
    let count = config.kept_modes(modes.len())?;
    let band;
    let kept = if count == modes.len() {
        modes
    } else {
        band = modes.band(0, count);
        &band
    };
    let n = kept.len();
    let omega = |j: usize| kept.eigenvalues[j].max(0.0).sqrt();
    // The lowest non-rigid mode is the 4th (method.md §3: the first three are rigid-like).
    let fit = DampingFit::over_band(config.damping, omega(3.min(n - 2)), omega(n - 1))?;
    let rayleigh = fit.rayleigh;
    let damping: Vec<f64> = kept
        .eigenvalues
        .iter()
        .map(|&w2| rayleigh.modal_damping(w2))
        .collect();

    let frame = *frame;
    // In A's orientation (see Prepared::solved): the targets turned back.
    let back = orientation.inverse();
    let initial = stack(&model.nodes);
    let goal = stack(
        &targets
            .points
            .iter()
            .map(|&p| back.apply(frame.to_normalized(p)))
            .collect::<Vec<_>>(),
    );
    let matched: Vec<bool> = targets.partner.iter().map(Option::is_some).collect();
    let system = System {
        mass: &model.mass,
        modes: &kept.vectors,
        omega2: &kept.eigenvalues,
        damping: &damping,
        stiffness_damping: rayleigh.beta,
    };
    // Self-contact acts on the uncoupled equations of consistent loads.
    let contact =
        (config.self_contact && config.loads == Loads::Consistent).then(|| ContactSettings {
            reach: contact::reach(start.mean_spacing() / frame.scale),
            closed: start.closed,
        });
    let settings = Settings {
        contact,
        ..settings
    };
    let mut sim = Integration::start(system, &settings, &initial, &goal, &matched)?;
    let mut turn = match (config.rigid, similarity) {
        (RigidMode::Animate, Some(s)) => {
            let areas = (a.closed && b.closed).then(|| (a.area(), b.area()));
            Some(RigidPath::new(
                s,
                centroid(from),
                areas,
                &system,
                &settings,
            )?)
        }
        _ => None,
    };
    let recorder = Recorder {
        frame,
        turn: *orientation,
        model,
        initial: &initial,
        targets: &targets.points,
    };

    let mut raw = recorder.record(&sim)?;
    let first = shown(&raw, turn.as_ref(), &targets.points);
    if !first.is_finite() {
        return Err(DynamicsError::NonFiniteStart.into());
    }
    let start = distance_of(&first, &targets.points);
    let mut monitor = Monitor::new(criteria, start);
    let keep_going = progress(0, first.mean_distance);
    let mut stop = if criteria.approached(start) {
        Some(Stop::Approach)
    } else if !keep_going {
        Some(Stop::Cancelled)
    } else if criteria.max_steps == 0 {
        Some(Stop::MaxSteps)
    } else {
        None
    };
    let mut arrival = config
        .settles()
        .then(|| Arrival::new(sim.spring(), config.dt, first.mean_distance));
    let mut contact_released = None;
    let mut steps = vec![first];
    while stop.is_none() {
        sim.advance();
        if let Some(t) = turn.as_mut() {
            t.advance();
        }
        raw = recorder.record(&sim)?;
        let step = shown(&raw, turn.as_ref(), &targets.points);
        if !step.is_finite() {
            // The blown-up state is not recorded: the result holds finite numbers only.
            stop = Some(Stop::Diverged);
            break;
        }
        let n = steps.len();
        let movement = steps[n - 1]
            .nodes
            .iter()
            .zip(&step.nodes)
            .map(|(p, q)| p.distance(*q))
            .fold(0.0, f64::max);
        let mut verdict = monitor.observe(n, distance_of(&step, &targets.points), movement, true);
        if let Some(arrival) = arrival.as_mut() {
            // The free dynamics short of the target, at rest or swinging: settle instead.
            let equilibrium = verdict == Some(Stop::Equilibrium);
            if (verdict.is_none() || equilibrium)
                && arrival.begins(n, step.mean_distance, equilibrium)
            {
                sim.begin_settling();
                if let Some(t) = turn.as_mut() {
                    t.begin_settling();
                }
                verdict = None;
            } else if arrival.begun().is_some() && sim.has_contact() {
                // Settling held short of the target by the self-contact (the matches ask for
                // a path the contact cannot find): arriving comes first, and the folds that
                // follow are reported in `quality`.
                let held = verdict == Some(Stop::Equilibrium);
                if held || (verdict.is_none() && arrival.stalled(step.mean_distance)) {
                    sim.release_contact();
                    contact_released = Some(n);
                    verdict = None;
                }
            }
        }
        let keep_going = progress(n, step.mean_distance);
        steps.push(step);
        stop = verdict.or((!keep_going).then_some(Stop::Cancelled));
    }
    let stop = stop.unwrap_or(Stop::MaxSteps);

    // The last step lands where the dynamics does, however the morph stopped.
    if let (Some(t), Some(last)) = (turn.as_mut(), steps.last_mut()) {
        if t.progress() < 1.0 && raw.t == last.t {
            t.finish();
            *last = shown(&raw, Some(t), &targets.points);
        }
    }
    let quality = Quality::of_steps(&steps, a.closed);
    Ok(MorphResult {
        format: FORMAT.to_string(),
        parameters: config.clone(),
        a: a.clone(),
        b: b.clone(),
        matches,
        rigid: similarity,
        stop,
        steps,
        energy_unit: energy::UNIT.to_string(),
        quality,
        damping: Some(fit),
        settled_from: arrival.and_then(|a| a.begun()),
        contact_released,
    })
}

/// Refuses a step limit past [`MAX_STEPS`], or one that would record more than
/// [`MAX_NODE_STATES`] states of `nodes` nodes.
fn check_work(max_steps: usize, nodes: usize) -> Result<(), DynamicsError> {
    let bounds = schema::MAX_STEPS_PARAM;
    DynamicsError::check(bounds.name, max_steps as f64, bounds.range())?;
    let states = (max_steps + 1).saturating_mul(nodes);
    if states > MAX_NODE_STATES {
        return Err(DynamicsError::TooMuchWork {
            steps: max_steps,
            nodes,
            max: MAX_NODE_STATES,
        });
    }
    Ok(())
}

/// (De)serialises a [`Shape`] as a `physmorph-shape/1` object inside the result.
mod shape_file {
    use crate::geometry::{Point, Shape};
    use serde::{de::Error as _, Deserialize, Deserializer, Serialize, Serializer};

    const FORMAT: &str = "physmorph-shape/1";

    #[derive(Serialize, Deserialize)]
    struct File {
        format: String,
        nodes: Vec<Point>,
        closed: bool,
    }

    pub fn serialize<S: Serializer>(shape: &Shape, s: S) -> Result<S::Ok, S::Error> {
        File {
            format: FORMAT.to_string(),
            nodes: shape.nodes.clone(),
            closed: shape.closed,
        }
        .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Shape, D::Error> {
        let f = File::deserialize(d)?;
        if f.format != FORMAT {
            return Err(D::Error::custom(format!(
                "shape format \"{}\" is not {FORMAT}",
                f.format
            )));
        }
        Shape::with_closed(f.nodes, f.closed).map_err(D::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Turn;
    use crate::synth::{self, Pair, PairSpec};

    #[test]
    fn a_pair_in_small_units_morphs_as_the_same_pair_in_pixels() {
        // A point list in units of about 1 (and an icon of a few px) once started within the
        // 3.7 px approach and stopped at step 0. Below the reference radius the thresholds
        // shrink with the target, so a pair under it scaled by 0.01 (or 0.3, with a turn and a
        // shift) takes its steps and matches, every node at 0.01 (0.3) of its place.
        let half = |s: &Shape| Shape::new(s.nodes.iter().map(|&p| p * 0.5).collect()).unwrap();
        let shapes: Vec<(&str, Shape)> = synth::outlines(40)
            .into_iter()
            .map(|(n, s)| (n, half(&s)))
            .collect();
        let config = MorphConfig::default();
        for (na, nb) in [("L", "E"), ("blob", "star"), ("superellipse", "cardioid")] {
            let get = |n: &str| shapes.iter().find(|s| s.0 == n).unwrap().1.clone();
            let (a, b) = (get(na), get(nb));
            assert!(b.normalization().scale < crate::dynamics::stop::REFERENCE_RADIUS);
            let base = morph(&a, &b, None, &config).unwrap();
            for s in [
                Similarity {
                    angle_rad: 0.0,
                    scale: 0.01,
                    translation: Point::new(0.0, 0.0),
                },
                Similarity {
                    angle_rad: 0.7,
                    scale: 0.3,
                    translation: Point::new(-40.0, 9.0),
                },
            ] {
                let moved = |x: &Shape| Shape::new(s.apply_all(&x.nodes));
                let r = morph(&moved(&a).unwrap(), &moved(&b).unwrap(), None, &config).unwrap();
                assert_eq!(r.stop, base.stop, "{na} → {nb}");
                assert_eq!(r.steps.len(), base.steps.len(), "{na} → {nb}");
                assert_eq!(r.matches.pairs, base.matches.pairs, "{na} → {nb}");
                // Rounding of an 8-12 step integration, relative to the shape's size (px).
                let last = (base.steps.last().unwrap(), r.steps.last().unwrap());
                for (p, q) in last.0.nodes.iter().zip(&last.1.nodes) {
                    assert!(s.apply(*p).distance(*q) < 1e-6 * s.scale, "{na} → {nb}");
                }
            }
        }
    }

    #[test]
    fn a_turned_copy_turns_without_shrinking_by_default() {
        // The rigid part animated apart (the default): turned by 90° and by 180°, node i onto
        // its twin, every in-between is A's shape at A's size. Left to the dynamics, the
        // attraction pulls each node along its chord: half-way the shape is 0.71 of its size
        // at 90° and collapses through its centre at 180°.
        let config = MorphConfig::default();
        for case in synth::elementary_moves(100.0)
            .iter()
            .filter(|c| c.motion == "scale 0.5")
        {
            let a = &case.a;
            let centre = centroid(&a.nodes);
            let size = a.normalization().scale;
            for degrees in [90.0, 180.0] {
                let turn = synth::about(centre, f64::to_radians(degrees), 1.0);
                let turn = Similarity {
                    translation: turn.translation + Point::new(40.0, 0.0),
                    ..turn
                };
                let b = Shape::new(turn.apply_all(&a.nodes)).unwrap();
                let twins =
                    Matches::given((0..a.len()).map(|i| (i, i)).collect(), a.len(), b.len())
                        .unwrap();
                let r = morph(a, &b, Some(&twins), &config).unwrap();
                assert_eq!(r.stop, Stop::Approach, "{} {degrees}°", case.shape);
                for st in &r.steps {
                    // 1 %: the survey's bound on an in-between's shape (elementary_survey.rs).
                    let own = crate::geometry::Normalization::of(&st.nodes).scale / size;
                    assert!(
                        (own - 1.0).abs() < 0.01,
                        "{} {degrees}°: size {own}",
                        case.shape
                    );
                    assert!(
                        synth::shape_error(&a.nodes, &st.nodes) < 0.01,
                        "{}",
                        case.shape
                    );
                }
                let none = MorphConfig {
                    rigid: RigidMode::None,
                    ..MorphConfig::default()
                };
                let plain = morph(a, &b, Some(&twins), &none).unwrap();
                let least = plain
                    .steps
                    .iter()
                    .map(|st| crate::geometry::Normalization::of(&st.nodes).scale / size)
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    least < 0.8,
                    "{} {degrees}° left to the dynamics: {least}",
                    case.shape
                );
            }
        }
    }

    #[test]
    fn a_target_given_the_other_way_round_morphs_as_the_same_target() {
        // B's node list walked the other way round (a clockwise drawing or point list against
        // a traced outline): matched to its twins in B's own numbering, and the same morph,
        // node for node. Before, A against its own reversed node list matched 22 of 60 nodes,
        // none to its twin, and the unmatched nodes were walked the long way round B.
        let shapes = synth::outlines(48);
        let get = |n: &str| shapes.iter().find(|s| s.0 == n).unwrap().1.clone();
        for (na, nb) in [("L", "L"), ("E", "blob"), ("star", "C"), ("cardioid", "T")] {
            let (a, b) = (get(na), get(nb));
            let r = b.reversed();
            assert!(crate::geometry::opposite_turns(&b.nodes, &r.nodes));
            let (x, y) = (
                morph(&a, &b, None, &MorphConfig::default()).unwrap(),
                morph(&a, &r, None, &MorphConfig::default()).unwrap(),
            );
            let back = |j: usize| crate::geometry::reversed_index(j, b.len());
            let mapped: Vec<(usize, usize)> =
                y.matches.pairs.iter().map(|&(i, j)| (i, back(j))).collect();
            assert_eq!(mapped, x.matches.pairs, "{na} → {nb}");
            assert_eq!(x.steps.len(), y.steps.len(), "{na} → {nb}");
            // The two B's are solved apart (their mode signs and rounding differ): 1e-6 px.
            for (s, t) in x.steps.iter().zip(&y.steps) {
                for (p, q) in s.nodes.iter().zip(&t.nodes) {
                    assert!(p.distance(*q) < 1e-6, "{na} → {nb}: {p:?} {q:?}");
                }
            }
            if na == nb {
                assert_eq!(y.steps.len(), 1, "a shape onto itself does not move");
                assert!(y.matches.pairs.iter().all(|&(i, j)| back(j) == i));
            }
        }
    }

    #[test]
    fn a_polygon_of_a_few_vertices_morphs_into_a_dense_outline() {
        // A triangle or a square given by its corners, into a circle or a flower of 60 nodes.
        // Before, the common σ / L was the dense shape's, a small fraction of the polygon's
        // spacing: its Gaussians barely overlapped, its deformation modes shared one
        // frequency, and the damping's two-point fit refused the morph.
        let triangle = vec![
            Point::new(256.0, 100.0),
            Point::new(400.0, 380.0),
            Point::new(112.0, 380.0),
        ];
        let square = vec![
            Point::new(156.0, 156.0),
            Point::new(356.0, 156.0),
            Point::new(356.0, 356.0),
            Point::new(156.0, 356.0),
        ];
        let circle = Shape::new(crate::examples::ellipse(
            Point::new(256.0, 256.0),
            100.0,
            100.0,
            0.0,
            60,
        ))
        .unwrap();
        let flower = Shape::new(crate::examples::flower(
            Point::new(256.0, 256.0),
            100.0,
            5,
            0.3,
            60,
        ))
        .unwrap();
        for corners in [triangle, square] {
            let a = Shape::new(corners).unwrap();
            let a = if crate::geometry::opposite_turns(&a.nodes, &circle.nodes) {
                a.reversed()
            } else {
                a
            };
            // The polygon keeps at least half its own σ.
            let (pa, _) = common_sigma(&a, &circle, &ModelParams::default());
            let own = ModelParams::default().sigma.pixels(&a);
            assert!(pa.sigma.pixels(&a) >= 0.5 * own - 1e-9);
            for b in [&circle, &flower] {
                for (x, y) in [(&a, b), (b, &a)] {
                    let r = morph(x, y, None, &MorphConfig::default()).unwrap();
                    assert_eq!(r.stop, Stop::Approach, "{} → {} nodes", x.len(), y.len());
                    // Every mode damped between the two ratios asked for.
                    let [lo, hi] = r.damping.unwrap().ratios_used();
                    assert!(lo >= 0.005 - 1e-12 && hi <= 0.03 + 1e-12, "{lo} {hi}");
                }
            }
        }
    }

    #[test]
    fn an_open_curve_given_from_its_other_end_morphs_as_the_same_curve() {
        // Open curves have no turning to tell their direction by: B given from its other end
        // is matched the way round that pairs more nodes. Before, A against B given from its
        // other end paired 2-3 of 40 nodes (arc, zigzag or hook into a spiral), and the morph
        // diverged; an arc of 30 nodes into a spiral of 50 given from its inner end ended 0.16
        // of the spiral's RMS radius off its outer turn.
        let curve = |m: usize, f: &dyn Fn(f64) -> Point| -> Shape {
            let nodes = (0..m).map(|i| f(i as f64 / (m - 1) as f64)).collect();
            Shape::with_closed(nodes, false).unwrap()
        };
        let arc = |s: f64| {
            let t = std::f64::consts::PI * (1.0 - s);
            Point::new(256.0 + 150.0 * t.cos(), 300.0 - 150.0 * t.sin())
        };
        let spiral = |s: f64| {
            let (r, t) = (30.0 + 120.0 * s, 3.0 * std::f64::consts::PI * s);
            Point::new(256.0 + r * t.cos(), 256.0 + r * t.sin())
        };
        let zigzag = |s: f64| {
            let z = ((s * 6.0) % 2.0 - 1.0).abs() * 2.0 - 1.0;
            Point::new(100.0 + 300.0 * s, 256.0 + 40.0 * z)
        };
        // A straight line, refused before as a shape with no extent in one direction.
        let line = |s: f64| Point::new(100.0 + 300.0 * s, 256.0);
        for (m, n, a, b, same) in [
            (
                40,
                40,
                &zigzag as &dyn Fn(f64) -> Point,
                &spiral as &dyn Fn(f64) -> Point,
                true,
            ),
            (30, 50, &arc, &spiral, true),
            (40, 40, &spiral, &zigzag, true),
            (40, 40, &line, &arc, false),
            (30, 50, &arc, &line, false),
        ] {
            let (a, b) = (curve(m, a), curve(n, b));
            let r = Shape::with_closed(b.nodes.iter().rev().copied().collect(), false).unwrap();
            let (x, y) = (
                morph(&a, &b, None, &MorphConfig::default()).unwrap(),
                morph(&a, &r, None, &MorphConfig::default()).unwrap(),
            );
            let mapped: Vec<(usize, usize)> = y
                .matches
                .pairs
                .iter()
                .map(|&(i, j)| (i, n - 1 - j))
                .collect();
            // A line and an arc are their own mirror images end for end, so either way round
            // pairs as well, and rounding chooses: only the other pairs must come back the same.
            if same {
                assert_eq!(mapped, x.matches.pairs, "{m} → {n}");
            }
            for result in [&x, &y] {
                assert_eq!(result.stop, Stop::Approach, "{m} → {n}");
                // Every node of B within a tenth of its RMS radius of the last state (the
                // surveys' measure of ending on B's whole outline).
                let last = &result.steps[result.steps.len() - 1].nodes;
                let radius = b.normalization().scale;
                for q in &b.nodes {
                    let off = crate::geometry::distance_to_polyline(*q, last, false);
                    assert!(off < 0.1 * radius, "{m} → {n}: {q:?} is {off} off");
                }
            }
        }
    }

    /// The true correspondence of a synthetic pair as matches, keeping the first node of A
    /// for each node of B (the truth may send two neighbours to one node).
    fn truth(p: &Pair) -> Matches {
        Matches::given(p.one_to_one_truth(), p.a.len(), p.b.len()).unwrap()
    }

    fn mild(count: usize, seed: u64) -> Vec<Pair> {
        synth::pairs(count, seed, &PairSpec::default())
    }

    fn steps(r: &MorphResult) -> usize {
        r.steps.len() - 1
    }

    fn median(mut v: Vec<usize>) -> usize {
        v.sort_unstable();
        v[v.len() / 2]
    }

    fn run(p: &Pair, config: &MorphConfig) -> MorphResult {
        morph(&p.a, &p.b, Some(&truth(p)), config).unwrap()
    }

    #[test]
    fn defaults_reach_the_target_on_mild_pairs_in_a_handful_of_steps() {
        // The whole default pipeline, modal matching included.
        let config = MorphConfig::default();
        let results: Vec<MorphResult> = mild(20, 11)
            .iter()
            .map(|p| morph(&p.a, &p.b, None, &config).unwrap())
            .collect();
        let reached: Vec<usize> = results
            .iter()
            .filter(|r| r.stop == Stop::Approach)
            .map(steps)
            .collect();
        // Every morph arrives (the settling phase carries those that would not), and in a
        // handful of steps: the paper reports 7 to 10.
        assert_eq!(reached.len(), 20, "{} of 20 reached", reached.len());
        let most = *reached.iter().max().unwrap();
        assert!(most <= 15, "{reached:?} steps");
        for r in &results {
            let last = r.steps.last().unwrap();
            if r.stop == Stop::Approach {
                assert!(last.mean_distance <= 3.7);
            }
        }
    }

    #[test]
    fn removing_the_rigid_part_runs_a_s_modes_as_the_morph_a_fresh_solve_gives() {
        // The morph of A's similar shape runs A's model and modes in A's orientation, the
        // targets turned back; the morph of that similar shape itself, with the rigid part
        // left in, builds and solves its own afresh.
        for (name, angle) in [("rotated-ellipse", 0.0), ("square-to-flower", 35.0)] {
            let p = crate::examples::pair(name).unwrap();
            let c = p.b.centroid();
            let turn = Turn::new(f64::to_radians(angle));
            let b = Shape::new(p.b.nodes.iter().map(|&q| turn.apply(q - c) + c).collect()).unwrap();
            let config = MorphConfig {
                rigid: RigidMode::Remove,
                ..MorphConfig::default()
            };
            let found = morph(&p.a, &b, None, &config).unwrap();
            let start = Shape::new(found.steps[0].nodes.clone()).unwrap();
            let kept = MorphConfig {
                rigid: RigidMode::None,
                ..MorphConfig::default()
            };
            let given = morph(&start, &b, Some(&found.matches), &kept).unwrap();
            assert_eq!(found.steps.len(), given.steps.len(), "{name}");
            // M, K and 𝓡Φ agree to ~1e-13 relative (fem::model's test); over the few steps of
            // the integration that stays far below 1e-6 px.
            for (x, y) in found.steps.iter().zip(&given.steps) {
                for (q, r) in x.nodes.iter().zip(&y.nodes) {
                    assert!((*q - *r).norm() < 1e-6, "{name}: {q:?} {r:?}");
                }
                assert!(
                    (x.energy_global - y.energy_global).abs() <= 1e-9 * y.energy_global.max(1.0)
                );
            }
        }
    }

    #[test]
    fn every_built_in_example_reaches_its_target_with_the_default_pipeline() {
        // The page's and the CLI's examples, modally matched, with the defaults. The rotated
        // ellipse is the paper's case for removing the rigid part first (§6.2): with the rigid
        // part left to the dynamics, a 50° turn is a large linear strain that the loads never
        // close; animated apart (the default) it arrives as the others do.
        for p in crate::examples::pairs() {
            let r = morph(&p.a, &p.b, None, &MorphConfig::default()).unwrap();
            assert_eq!(r.stop, Stop::Approach, "{}", p.name);
            assert!(steps(&r) <= 30, "{}: {} steps", p.name, steps(&r));
            // The matching turns the numbering little: the similarity of the matches turns
            // by the pair's own turn (50° for the rotated ellipse, none for the others) to
            // within 10° (a square once matched onto the five-petal flower by a 132° turn,
            // and swung past without arriving), and once it is taken out nodes start within a
            // fifth of the shapes' ~100 px radius of their targets.
            let s = r.rigid.unwrap_or_default();
            let own = if p.name == "rotated-ellipse" {
                50.0
            } else {
                0.0
            };
            assert!(
                (s.angle_rad.to_degrees() - own).abs() < 10.0,
                "{}: {s:?}",
                p.name
            );
            let pairs = &r.matches.pairs;
            let start = pairs
                .iter()
                .map(|&(i, j)| s.apply(p.a.nodes[i]).distance(p.b.nodes[j]))
                .sum::<f64>()
                / pairs.len() as f64;
            assert!(start < 40.0, "{}: {start}", p.name);
        }
    }

    #[test]
    fn a_larger_k_needs_fewer_steps_inside_the_stable_range() {
        // Medians on 30 pairs (examples/morph_survey): k = 0.5, 1, 3, 4 take 16, 12, 7, 6
        // steps. Around k = 1.5-2 a few pairs' first pass misses the threshold by a fraction
        // of a pixel and the lightly damped swing takes ~150 more steps, so the test uses
        // k = 0.5, 1, 3.
        let pairs = mild(6, 3);
        let median_steps = |k: f64| {
            let config = MorphConfig {
                k,
                ..MorphConfig::default()
            };
            let runs: Vec<MorphResult> = pairs.iter().map(|p| run(p, &config)).collect();
            assert!(runs.iter().all(|r| r.stop == Stop::Approach), "k = {k}");
            median(runs.iter().map(steps).collect())
        };
        let (half, one, three) = (median_steps(0.5), median_steps(1.0), median_steps(3.0));
        assert!(
            half > one && one > three,
            "k 0.5/1/3: {half}/{one}/{three} steps"
        );
    }

    #[test]
    fn explicit_loads_past_the_limit_diverge_with_finite_output_and_implicit_ones_converge() {
        let p = &mild(1, 5)[0];
        // Consistent loads put the spring κ = k / μ̄ on every mode (μ̄ = 55, the rule's mean
        // mass per node); explicit loads are stable while κΔt² < 4, i.e. k < 220.
        // The free dynamics alone (no settling phase, no self-contact, whose implicit
        // barrier would hold the blown-up steps back) shows the paper's divergence.
        let explicit = MorphConfig {
            k: 400.0,
            settle: false,
            self_contact: false,
            rigid: RigidMode::None,
            ..MorphConfig::default()
        };
        let r = run(p, &explicit);
        assert_eq!(r.stop, Stop::Diverged);
        assert!(steps(&r) < 20, "caught within {} steps", steps(&r));
        assert!(r.steps.iter().all(Step::is_finite));
        // The steps hold numbers only (serde_json would write NaN or ∞ as null).
        assert!(!serde_json::to_string(&r.steps).unwrap().contains("null"));

        let implicit = MorphConfig {
            implicit_loads: true,
            ..explicit.clone()
        };
        let r = run(p, &implicit);
        assert_eq!(r.stop, Stop::Approach);
        assert!(steps(&r) <= 10);
        // With the settling phase (the default) the growing distance of the first step hands
        // the morph to the implicit, critically damped attraction, which arrives.
        let settled = run(
            p,
            &MorphConfig {
                settle: true,
                ..explicit
            },
        );
        assert_eq!(settled.stop, Stop::Approach);
        assert_eq!(settled.settled_from, Some(1));
        assert!(settled.steps.iter().all(Step::is_finite));
    }

    /// The default morph of an elementary move, node i matched to node i.
    fn elementary(case: &synth::ElementaryMove, config: &MorphConfig) -> MorphResult {
        let pairs: Vec<(usize, usize)> = (0..case.a.len()).map(|i| (i, i)).collect();
        let m = Matches::given(pairs, case.a.len(), case.b.len()).unwrap();
        morph(&case.a, &case.b, Some(&m), config).unwrap()
    }

    #[test]
    fn elementary_moves_arrive_undeformed_within_30_steps() {
        // Issue #19: translations by 2 to 7 sizes in four directions, scalings 0.5-2, turns up
        // to 30°, on polygons with corners and smooth shapes, at 30 and 300 px (the approach
        // threshold is 3.7 px, so the large size asks for a precise landing).
        for size in [30.0, 300.0] {
            for case in synth::elementary_moves(size) {
                let r = elementary(&case, &MorphConfig::default());
                let label = format!("{} {} at {size} px", case.shape, case.motion);
                assert_eq!(r.stop, Stop::Approach, "{label}");
                assert!(steps(&r) <= 30, "{label}: {} steps", steps(&r));
                let worst = r
                    .steps
                    .iter()
                    .map(|st| synth::shape_error(&case.a.nodes, &st.nodes))
                    .fold(0.0, f64::max);
                // The survey (examples/elementary_survey.rs) sees at most 0.6 %: scalings
                // excite the deformation modes a little, since they have ω² > 0.
                assert!(
                    worst <= 0.01,
                    "{label}: in-between {:.3} % off",
                    100.0 * worst
                );
                if case.motion.starts_with("shift") {
                    // A translation lies in the span of the exact rigid modes, M-orthogonal to
                    // every deformation mode: only rounding deforms it, and it costs no
                    // strain energy (eq. 23).
                    assert!(worst <= 1e-9, "{label}: {worst:e}");
                    let top = r
                        .steps
                        .iter()
                        .map(|st| st.energy_global.abs())
                        .fold(0.0, f64::max);
                    assert!(top <= 1e-12, "{label}: energy {top:e}");
                }
            }
        }
    }

    #[test]
    fn the_paper_s_literal_setting_does_not_carry_a_square_across_its_own_side() {
        // The first case of flubber's test suite, a square moved right by its own side, with
        // the paper's nodal loads on the element's rigid-like modes and no settling: it
        // swings without arriving in 200 steps (issue #19). The defaults arrive.
        let case = synth::elementary_moves(100.0)
            .into_iter()
            .find(|c| c.shape == "square" && c.motion == "shift 1,0 sizes")
            .unwrap();
        let literal = MorphConfig {
            loads: Loads::Nodal,
            rigid_modes: RigidModes::Element,
            settle: false,
            rigid: RigidMode::None,
            ..MorphConfig::default()
        };
        let r = elementary(&case, &literal);
        assert_ne!(r.stop, Stop::Approach);
        let r = elementary(&case, &MorphConfig::default());
        assert_eq!(r.stop, Stop::Approach);
        assert!(steps(&r) <= 15, "{}", steps(&r));
    }

    #[test]
    fn a_morph_between_different_objects_ends_on_the_whole_target_outline() {
        // Pairs of the different-object survey whose matching left a stretch of B (a T's foot,
        // an E's arms) opposite no node of A before the alignment balanced what it leaves out
        // (matching::criteria::BALANCE): the last state's outline cut across it, 0.44-0.87 of
        // B's RMS radius from B's farthest node. The next three ended 0.13-0.24 off: their runs
        // of unmatched nodes fell between B's corners (dynamics::runs), and a few nodes were
        // still on their way when the mean distance met the approach criterion
        // (dynamics::stop::FARTHEST). Star → E ended 0.103 off: matched neighbours skipped
        // two nodes at the tips of the E's arms with no node of A between them, until the run
        // was widened over a neighbour with nodes to spare (dynamics::loads, CUT). Now every
        // node of B lies within 0.008-0.078 of the radius of the last state's outline; a
        // tenth is the survey's bound (END_GAP).
        let shapes = synth::outlines(60);
        let get = |name: &str| shapes.iter().find(|s| s.0 == name).unwrap().1.clone();
        let pairs = [
            ("superellipse", "T"),
            ("L", "E"),
            ("T", "E"),
            ("C", "E"),
            ("E", "C"),
            ("L", "T"),
            ("star", "E"),
        ];
        for (from, to) in pairs {
            let (a, b) = (get(from), get(to));
            let r = morph(&a, &b, None, &MorphConfig::default()).unwrap();
            assert_eq!(r.stop, Stop::Approach, "{from} -> {to}");
            let last = &r.steps.last().unwrap().nodes;
            let farthest = b
                .nodes
                .iter()
                .map(|&q| crate::geometry::distance_to_polyline(q, last, true))
                .fold(0.0, f64::max);
            let radius = b.normalization().scale;
            assert!(
                farthest < 0.1 * radius,
                "{from} -> {to}: {farthest} px of {radius}"
            );
        }
    }

    #[test]
    fn the_user_s_pairs_are_kept_where_a_computed_correspondence_is_widened() {
        // Star → E: the computed matches skip the tips of the E's arms, and the loads widen
        // those runs (dynamics::loads), so some matched node ends away from its partner. The
        // same pairs given by the user are kept: every matched node ends on its partner, to
        // the approach criterion's farthest node (2 × 3.7 px, dynamics::stop::FARTHEST).
        // Measured: 33 px off at most computed, 0.9 px given.
        let shapes = synth::outlines(60);
        let get = |name: &str| shapes.iter().find(|s| s.0 == name).unwrap().1.clone();
        let (a, b) = (get("star"), get("E"));
        let config = MorphConfig::default();
        let computed = morph(&a, &b, None, &config).unwrap();
        let off = |r: &MorphResult| {
            let last = &r.steps.last().unwrap().nodes;
            r.matches
                .pairs
                .iter()
                .map(|&(i, j)| last[i].distance(b.nodes[j]))
                .fold(0.0, f64::max)
        };
        assert!(off(&computed) > 10.0, "{}", off(&computed));
        let given = Matches::given(computed.matches.pairs.clone(), a.len(), b.len()).unwrap();
        let kept = morph(&a, &b, Some(&given), &config).unwrap();
        assert_eq!(kept.stop, Stop::Approach);
        assert!(off(&kept) < 2.0 * 3.7, "{}", off(&kept));
    }

    #[test]
    fn self_contact_keeps_a_morph_between_different_objects_simple_where_the_blend_folds() {
        // The letter E into a blob (issue #19's survey, examples/different_objects_survey.rs),
        // ordered matches: the node-wise blend of those matches crosses itself, and so does
        // the dynamics without self-contact; with it (the default) no in-between does, and it
        // still arrives.
        let shapes = synth::outlines(60);
        let get = |name: &str| shapes.iter().find(|s| s.0 == name).unwrap().1.clone();
        let (a, b) = (get("E"), get("blob"));
        // The rigid part left to the dynamics, which then carries the whole change: animated
        // apart, the non-rigid rest of this pair happens not to fold even without contact.
        let config = MorphConfig {
            matching: MatchParams {
                method: crate::matching::Method::Ordered,
                ..MatchParams::default()
            },
            rigid: RigidMode::None,
            ..MorphConfig::default()
        };
        let with = morph(&a, &b, None, &config).unwrap();
        assert_eq!(with.stop, Stop::Approach);
        assert!(steps(&with) <= 60);
        assert_eq!(with.contact_released, None);
        assert!(with
            .steps
            .iter()
            .all(|s| !crate::geometry::polyline_self_intersects(&s.nodes, true)));

        let without = morph(
            &a,
            &b,
            Some(&with.matches),
            &MorphConfig {
                self_contact: false,
                ..config.clone()
            },
        )
        .unwrap();
        let q = without.quality.unwrap();
        assert!(q.first_self_intersection.is_some(), "{q:?}");
        let targets =
            Targets::new(&a, &b, &with.matches.pairs, Unmatched::default(), true).unwrap();
        let (states, t) = crate::quality::linear_blend(&a.nodes, &targets.points, 20);
        let blend = Quality::of_trajectory(&states, &t, true).unwrap();
        assert!(blend.first_self_intersection.is_some());
    }

    #[test]
    fn keeping_two_thirds_of_the_modes_changes_the_trajectory() {
        let p = &mild(1, 23)[0];
        let all = run(p, &MorphConfig::default());
        let part = run(
            p,
            &MorphConfig {
                modes_fraction: 2.0 / 3.0,
                ..MorphConfig::default()
            },
        );
        // Step 3 of each: the high modes carry a visible share of the non-rigid change.
        let gap = all.steps[3]
            .nodes
            .iter()
            .zip(&part.steps[3].nodes)
            .map(|(p, q)| p.distance(*q))
            .fold(0.0, f64::max);
        assert!(gap > 0.1, "{gap} px");
    }

    #[test]
    fn two_thirds_of_the_modes_need_at_least_as_many_steps_as_all() {
        let fraction = MorphConfig {
            modes_fraction: 2.0 / 3.0,
            ..MorphConfig::default()
        };
        for p in mild(5, 17) {
            let all = run(&p, &MorphConfig::default());
            let part = run(&p, &fraction);
            assert_eq!(all.stop, Stop::Approach);
            assert!(
                steps(&part) >= steps(&all),
                "{} < {}",
                steps(&part),
                steps(&all)
            );
        }
    }

    #[test]
    fn larger_initial_displacement_and_velocity_need_fewer_steps() {
        let pushed = MorphConfig {
            cx: 0.3,
            cv: 0.1,
            ..MorphConfig::default()
        };
        let pairs = mild(6, 23);
        let plain = median(
            pairs
                .iter()
                .map(|p| steps(&run(p, &MorphConfig::default())))
                .collect(),
        );
        let faster = median(pairs.iter().map(|p| steps(&run(p, &pushed))).collect());
        assert!(faster < plain, "{faster} vs {plain}");
        // c_X alone starts part of the way there.
        let r = run(
            &pairs[0],
            &MorphConfig {
                cx: 0.3,
                ..MorphConfig::default()
            },
        );
        let start = run(&pairs[0], &MorphConfig::default());
        let d = |r: &MorphResult| r.steps[0].mean_distance;
        assert!((d(&r) - 0.7 * d(&start)).abs() < 0.05 * d(&start));
    }

    /// The pair turned by a further `degrees` about B's centroid (truth unchanged).
    fn turned(p: &Pair, degrees: f64) -> Pair {
        let c = p.b.centroid();
        let turn = Similarity {
            angle_rad: degrees.to_radians(),
            scale: 1.0,
            translation: Point::default(),
        };
        let nodes = p.b.nodes.iter().map(|&q| turn.apply(q - c) + c).collect();
        Pair {
            b: Shape::new(nodes).unwrap(),
            ..p.clone()
        }
    }

    /// Mean over the steps of the mean node movement in a step, pixels (0 without steps).
    fn mean_movement(r: &MorphResult) -> f64 {
        let per_step: Vec<f64> = r
            .steps
            .windows(2)
            .map(|w| {
                let total: f64 = w[0]
                    .nodes
                    .iter()
                    .zip(&w[1].nodes)
                    .map(|(a, b)| a.distance(*b))
                    .sum();
                total / w[0].nodes.len() as f64
            })
            .collect();
        per_step.iter().sum::<f64>() / per_step.len().max(1) as f64
    }

    #[test]
    fn removing_the_rigid_part_needs_fewer_steps_and_smaller_displacements_on_rotated_pairs() {
        let remove = MorphConfig {
            rigid: RigidMode::Remove,
            ..MorphConfig::default()
        };
        // A further 40° in the sense of the pair's own turn (up to 30°).
        let rotated = mild(4, 29)
            .iter()
            .map(|p| turned(p, 40f64.copysign(p.similarity.angle_rad)))
            .collect::<Vec<_>>();
        for p in rotated {
            let whole = run(&p, &MorphConfig::default());
            let nonrigid = run(&p, &remove);
            assert_eq!(nonrigid.stop, Stop::Approach);
            assert!(
                steps(&nonrigid) < steps(&whole),
                "{} vs {}",
                steps(&nonrigid),
                steps(&whole)
            );
            assert!(
                mean_movement(&nonrigid) < mean_movement(&whole),
                "{} {} {} {}",
                mean_movement(&nonrigid),
                mean_movement(&whole),
                steps(&nonrigid),
                steps(&whole)
            );
            let s = nonrigid.rigid.unwrap();
            assert!(
                s.angle_rad.to_degrees().abs() > 30.0,
                "{}",
                s.angle_rad.to_degrees()
            );
        }
    }

    #[test]
    fn a_stiffer_material_resists_the_non_rigid_part() {
        // Steel's K is 14 times polyethylene's (rule of fem/material.rs): the non-rigid part
        // of the change costs more strain energy, so the shape lags behind the attraction and
        // needs more steps, and its intermediate shapes differ by pixels.
        let steel = MorphConfig {
            material: Material::preset("steel").unwrap(),
            ..MorphConfig::default()
        };
        for p in mild(3, 31) {
            let pe = run(&p, &MorphConfig::default());
            let st = run(&p, &steel);
            assert!(steps(&st) > steps(&pe), "{} vs {}", steps(&st), steps(&pe));
            let n = steps(&pe) / 2;
            let apart: f64 = pe.steps[n]
                .nodes
                .iter()
                .zip(&st.steps[n].nodes)
                .map(|(a, b)| a.distance(*b))
                .sum::<f64>()
                / p.a.len() as f64;
            assert!(
                apart > 1.0,
                "shapes at step {n} differ by {apart} px a node"
            );
        }
    }

    #[test]
    fn scaling_both_shapes_by_two_scales_the_trajectory() {
        let p = &mild(1, 37)[0];
        let double = |s: &Shape| Shape::new(s.nodes.iter().map(|&q| q * 2.0).collect()).unwrap();
        let config = MorphConfig::default();
        let config2 = MorphConfig {
            stop_mean: config.stop_mean.map(|t| 2.0 * t),
            equilibrium: 2.0 * config.equilibrium,
            ..config.clone()
        };
        let r1 = morph(&p.a, &p.b, None, &config).unwrap();
        let r2 = morph(&double(&p.a), &double(&p.b), None, &config2).unwrap();
        assert_eq!(r1.matches.pairs, r2.matches.pairs);
        assert_eq!((r1.stop, r1.steps.len()), (r2.stop, r2.steps.len()));
        let mut worst: f64 = 0.0;
        for (s1, s2) in r1.steps.iter().zip(&r2.steps) {
            for (a, b) in s1.nodes.iter().zip(&s2.nodes) {
                worst = worst.max((*b - *a * 2.0).norm() / (2.0 * a.norm()));
            }
            assert!(
                (s2.energy_global - s1.energy_global).abs()
                    <= 1e-6 * s1.energy_global.abs().max(1e-12)
            );
        }
        assert!(worst <= 1e-6, "relative deviation {worst:e}");
    }

    #[test]
    fn steps_record_energy_loads_and_distances() {
        let p = &mild(1, 41)[0];
        let m = truth(p);
        let r = morph(&p.a, &p.b, Some(&m), &MorphConfig::default()).unwrap();
        // Step 0 is A itself (c_X = 0), at rest, unstrained.
        assert_eq!(r.steps[0].t, 0.0);
        for (q, a) in r.steps[0].nodes.iter().zip(&p.a.nodes) {
            assert!((*q - *a).norm() < 1e-9);
        }
        assert_eq!(r.steps[0].energy_global, 0.0);
        for (n, s) in r.steps.iter().enumerate() {
            assert_eq!(s.t, n as f64);
            let sum: f64 = s.energy_local.iter().sum();
            assert!((sum - s.energy_global).abs() <= 1e-9 * s.energy_global.abs().max(1e-12));
            let total: f64 = m
                .pairs
                .iter()
                .map(|&(i, j)| s.nodes[i].distance(p.b.nodes[j]))
                .sum();
            assert!((total - s.total_distance).abs() < 1e-9);
            assert!((s.mean_distance - total / m.pairs.len() as f64).abs() < 1e-9);
            assert_eq!(s.charges.len(), p.a.len());
        }
        assert!(r.steps.last().unwrap().energy_global > 0.0);
    }

    #[test]
    fn one_model_of_a_serves_the_matching_and_the_dynamics_found_or_given_matches() {
        // The ellipse's nodes are denser for its size than the rounded square's, so A's
        // model takes B's σ relative to size (common_sigma), not its own.
        let c = Point::new(200.0, 200.0);
        let a = Shape::new(crate::examples::rounded_square(c, 100.0, 40)).unwrap();
        let b = Shape::new(crate::examples::ellipse(c, 120.0, 80.0, 0.3, 40)).unwrap();
        let config = MorphConfig::default();
        let (pa, _) = crate::matching::common_sigma(&a, &b, &config.model());
        assert!(pa.sigma.pixels(&a) < config.model().sigma.pixels(&a));
        let mut kept = PreparedShapes::new(usize::MAX);
        let first = morph_in(&mut kept, &a, &b, None, &config, &mut |_, _| true).unwrap();
        assert_eq!(kept.solves(), 2);
        let again = morph_in(&mut kept, &a, &b, None, &config, &mut |_, _| true).unwrap();
        // The same matches given: the same model of A, so nothing is solved and the morph is
        // the one with found matches.
        let given = morph_in(
            &mut kept,
            &a,
            &b,
            Some(&first.matches),
            &config,
            &mut |_, _| true,
        )
        .unwrap();
        assert_eq!(kept.solves(), 2);
        assert_eq!(given.steps, first.steps);
        // The same computations as a morph that solves everything afresh, bit for bit.
        let fresh = morph(&a, &b, None, &config).unwrap();
        assert_eq!(first, fresh);
        assert_eq!(again, fresh);
        let fresh_given = morph(&a, &b, Some(&first.matches), &config).unwrap();
        assert_eq!(given, fresh_given);
    }

    #[test]
    fn progress_is_reported_and_cancellation_keeps_the_steps_so_far() {
        let p = &mild(1, 43)[0];
        let mut seen = Vec::new();
        // The rigid part left to the dynamics: animated apart, the last step of a stopped
        // morph is finished onto the dynamics' end after its progress was reported.
        let kept = MorphConfig {
            rigid: RigidMode::None,
            ..MorphConfig::default()
        };
        let r = morph_with_progress(&p.a, &p.b, Some(&truth(p)), &kept, &mut |n, d| {
            seen.push((n, d));
            n < 3
        })
        .unwrap();
        assert_eq!(r.stop, Stop::Cancelled);
        assert_eq!(r.steps.len(), 4);
        assert_eq!(
            seen.iter().map(|s| s.0).collect::<Vec<_>>(),
            vec![0, 1, 2, 3]
        );
        assert_eq!(seen[3].1, r.steps[3].mean_distance);
    }

    #[test]
    fn result_serialises_to_the_physmorph_result_format() {
        let p = &mild(1, 47)[0];
        let r = run(p, &MorphConfig::default());
        let v = serde_json::to_value(&r).unwrap();
        assert_eq!(v["format"], "physmorph-result/1");
        assert_eq!(v["a"]["format"], "physmorph-shape/1");
        assert_eq!(v["b"]["nodes"].as_array().unwrap().len(), p.b.len());
        assert_eq!(v["matches"]["format"], "physmorph-matches/1");
        // The similarity animated apart (the default) is recorded.
        assert!(v["rigid"]["angle_rad"].is_number(), "{}", v["rigid"]);
        assert_eq!(v["stop"], "approach");
        assert_eq!(v["parameters"]["k"], 1.0);
        assert_eq!(v["parameters"]["stop_mean"], 3.7);
        assert_eq!(v["parameters"]["newmark"]["alpha"], 0.25);
        assert_eq!(v["parameters"]["material"]["name"], "polyethylene");
        let step = &v["steps"][1];
        for key in [
            "t",
            "nodes",
            "energy_global",
            "energy_local",
            "charges",
            "total_distance",
            "mean_distance",
        ] {
            assert!(!step[key].is_null(), "{key}");
        }
        assert_eq!(v["energy_unit"], energy::UNIT);
        assert!(v["quality"]["halfway_area_ratio"].is_number());
        assert!(v["quality"]["first_self_intersection"].is_null());
        let back: MorphResult = serde_json::from_value(v.clone()).unwrap();
        assert_eq!(back, r);
        // A result written before the quality measures still reads.
        let mut old = v;
        old.as_object_mut().unwrap().remove("quality");
        let back: MorphResult = serde_json::from_value(old).unwrap();
        assert_eq!(back.quality, None);
        // A configuration file may give only what differs from the defaults.
        let c: MorphConfig = serde_json::from_str(r#"{"k": 2, "rigid": "remove"}"#).unwrap();
        assert_eq!((c.k, c.rigid, c.dt), (2.0, RigidMode::Remove, 1.0));
        assert!(serde_json::from_str::<MorphConfig>(r#"{"kk": 2}"#).is_err());
    }

    #[test]
    fn animated_rigid_part_starts_at_a_turns_steadily_and_lands_on_the_target() {
        let p = turned(&mild(1, 53)[0], 35.0);
        let config = MorphConfig {
            rigid: RigidMode::Animate,
            ..MorphConfig::default()
        };
        let r = run(&p, &config);
        assert_eq!(r.stop, Stop::Approach);
        for (q, a) in r.steps[0].nodes.iter().zip(&p.a.nodes) {
            assert!((*q - *a).norm() < 1e-9);
        }
        let last = r.steps.last().unwrap();
        assert!(last.mean_distance <= 3.7);
        // The last step is the aligned dynamics' own state at that time (the whole similarity
        // applied): a run without the animation, held to as many steps, ends there too.
        let removed = run(
            &p,
            &MorphConfig {
                rigid: RigidMode::Remove,
                stop_mean: None,
                equilibrium: 0.0,
                max_steps: steps(&r),
                ..config.clone()
            },
        );
        assert_eq!(removed.steps.len(), r.steps.len());
        for (q, w) in last.nodes.iter().zip(&removed.steps.last().unwrap().nodes) {
            assert!((*q - *w).norm() < 1e-9);
        }
        // The turn takes the time the attraction needs to turn a rigid body (≈ 11 steps at
        // k = 1, as the unaligned dynamics takes), not the few steps of the non-rigid rest.
        let plain = run(&p, &MorphConfig::default());
        assert!(
            steps(&r) + 3 >= steps(&plain),
            "{} vs {}",
            steps(&r),
            steps(&plain)
        );
        // In between, the angle turns monotonically: the shape's orientation relative to A
        // follows the progress, never going back.
        let angle = |nodes: &[Point]| rigid::estimate(&p.a.nodes, nodes).unwrap().angle_rad;
        let angles: Vec<f64> = r.steps.iter().map(|s| angle(&s.nodes)).collect();
        assert!(angles
            .windows(2)
            .all(|w| (w[1] - w[0]) * angles[angles.len() - 1].signum() >= -1e-3));
    }

    #[test]
    fn the_animated_scale_makes_up_for_the_area_the_non_rigid_part_changes_late() {
        // Generated moderate pair 520 (core/examples/inbetween_quality.rs, pairs=30 seed=500),
        // not turned: its non-rigid dynamics (`Remove`) is half-way by path while its area is
        // 4.4 % above the mean of the ends, and so was `Animate` (1.045) with the interpolated
        // similarity alone, RigidPath::at without its area correction.
        let spec = PairSpec {
            severity: synth::Severity::Moderate,
            ..PairSpec::default()
        };
        let base = synth::pair(520, &spec);
        let p = turned(&base, -base.similarity.angle_rad.to_degrees());
        let ratio = |rigid| {
            let config = MorphConfig {
                rigid,
                ..MorphConfig::default()
            };
            let r = morph(&p.a, &p.b, Some(&truth(&p)), &config).unwrap();
            assert_eq!(r.stop, Stop::Approach);
            r.quality.unwrap().halfway_area_ratio
        };
        let plain = ratio(RigidMode::Remove);
        assert!(plain > 1.04, "{plain}");
        // 0.997 with the correction.
        let animated = ratio(RigidMode::Animate);
        assert!((animated - 1.0).abs() <= 0.01, "{animated}");
    }

    #[test]
    fn animating_the_rigid_part_keeps_the_half_way_area_that_a_blend_loses() {
        // A generated pair turned 60° in all: the node-wise blend towards the same targets is
        // ≈ (1 + cos 60°)/2 = 0.75 of the mean end area half-way (quality.rs); turning the
        // rigid part as a turn leaves only the non-rigid part (a few % strain) to the
        // dynamics, whose half-way area the issue wants within 3 % of the mean.
        let p = &mild(1, 61)[0];
        let p = turned(p, 60.0 - p.similarity.angle_rad.to_degrees());
        let m = truth(&p);
        let animate = MorphConfig {
            rigid: RigidMode::Animate,
            ..MorphConfig::default()
        };
        let r = morph(&p.a, &p.b, Some(&m), &animate).unwrap();
        assert_eq!(r.stop, Stop::Approach);
        // The estimated turn differs from the one applied by what the strain adds (5° here).
        let turn = r.rigid.unwrap().angle_rad.to_degrees();
        assert!(turn > 50.0, "{turn}°");
        let q = r.quality.unwrap();
        assert!(q.ends_simple);
        assert_eq!(q.first_self_intersection, None);
        assert!(
            (q.halfway_area_ratio - 1.0).abs() <= 0.03,
            "{}",
            q.halfway_area_ratio
        );

        let targets = Targets::new(&p.a, &p.b, &m.pairs, Unmatched::default(), false).unwrap();
        let (blend, t) = crate::quality::linear_blend(&p.a.nodes, &targets.points, 20);
        let lost = Quality::of_trajectory(&blend, &t, true).unwrap();
        assert!(lost.halfway_area_ratio < 0.9, "{}", lost.halfway_area_ratio);
    }

    #[test]
    fn invalid_configurations_are_refused() {
        let p = &mild(1, 59)[0];
        let m = truth(p);
        let bad = |c: MorphConfig| morph(&p.a, &p.b, Some(&m), &c).unwrap_err().to_string();
        let e = bad(MorphConfig {
            modes_fraction: 0.0,
            ..MorphConfig::default()
        });
        assert!(e.contains("modes_fraction"), "{e}");
        let e = bad(MorphConfig {
            k: -1.0,
            ..MorphConfig::default()
        });
        assert!(e.contains("k = -1"), "{e}");
        let e = bad(MorphConfig {
            dt: f64::NAN,
            ..MorphConfig::default()
        });
        assert!(e.contains("time step"), "{e}");
        let e = bad(MorphConfig {
            stop_mean: Some(-1.0),
            ..MorphConfig::default()
        });
        assert!(e.contains("stop_mean"), "{e}");
        let e = bad(MorphConfig {
            max_steps: MAX_STEPS + 1,
            ..MorphConfig::default()
        });
        assert!(e.starts_with("max_steps = 10001 is invalid"), "{e}");
        assert!(e.contains(&MAX_STEPS.to_string()), "{e}");
        // Within MAX_STEPS, but (10⁴ + 1) × 600 node states is past MAX_NODE_STATES.
        let spec = PairSpec {
            nodes_a: 600,
            ..PairSpec::default()
        };
        let big = &synth::pairs(1, 3, &spec)[0];
        let at_limit = MorphConfig {
            max_steps: MAX_STEPS,
            ..MorphConfig::default()
        };
        let e = morph(&big.a, &big.b, None, &at_limit)
            .unwrap_err()
            .to_string();
        assert!(e.contains("max_steps") && e.contains("600 nodes"), "{e}");
        // Matches for other shapes.
        let other = Matches::given(vec![(0, 0), (200, 1)], 300, 300).unwrap();
        for rigid in [RigidMode::None, RigidMode::Remove, RigidMode::Animate] {
            let c = MorphConfig {
                rigid,
                ..MorphConfig::default()
            };
            let e = morph(&p.a, &p.b, Some(&other), &c).unwrap_err().to_string();
            assert!(e.contains("missing node"), "{e}");
        }
    }
}
