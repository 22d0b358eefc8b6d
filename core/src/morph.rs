//! The whole morph (method.md §0-8): one function from two shapes, and optionally their
//! matches, to the trajectory of intermediate shapes, serialising to `physmorph-result/1`
//! (shared/cli.md).
//!
//! The stages, each a value the next one takes:
//!
//! 1. matches: given, or modal matching of A and B ([`crate::matching::match_shapes`]);
//! 2. rigid part (method.md §8, paper §6.2): with [`RigidMode::Remove`] or
//!    [`RigidMode::Animate`] the similarity best mapping the matched nodes of A onto B
//!    ([`crate::rigid::estimate`]) is applied to A first;
//! 3. one model, that of the initial shape (A, or A aligned), in its normalised frame
//!    (method.md §0); its modes, the kept band (all or a fraction, lowest first) and Rayleigh
//!    damping from two ratios (method.md §2);
//! 4. targets of every node (eq. 20-21, [`crate::dynamics::loads`]) expressed in that frame;
//! 5. Newmark mode superposition ([`crate::dynamics::Integration`]) step by step, each state
//!    mapped back to pixels, its strain energy (eq. 23-26) and loads recorded, until a stop
//!    criterion ([`crate::dynamics::stop`]) fires.
//!
//! Scale invariance (method.md §0): scaling both shapes (and the pixel thresholds) by s
//! leaves every normalised quantity unchanged, so the number of steps, the energies and the
//! loads are the same and every intermediate shape is scaled by s.

use crate::dynamics::{
    loads, Criteria, Distance, DynamicsError, Integration, Monitor, Newmark, Settings, Stop,
    System, Targets,
};
use crate::energy::{self, strain_energy};
use crate::fem::{FemError, Material, Model, ModelParams, Rayleigh, Sigma};
use crate::geometry::{Normalization, Point, Shape};
use crate::matching::{match_modal, MatchParams, Matches, ModalShape};
use crate::modal::Modes;
use crate::rigid::{self, Similarity};
use crate::Error;
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// The `"format"` of a morph result.
pub const FORMAT: &str = "physmorph-result/1";

/// What to do with the similarity (rotation, uniform scale, translation) between the shapes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RigidMode {
    /// Morph A as given: the dynamics carries the rigid part as well.
    #[default]
    None,
    /// Apply the similarity best mapping A's matched nodes onto B's to A first, and morph
    /// from the result: only the non-rigid part is simulated (paper §6.2, method.md §8,
    /// `--rigid`). The trajectory starts from the aligned shape.
    Remove,
    /// Split the similarity off as for `Remove`, simulate the non-rigid part, and animate
    /// the similarity alongside it (angle and log-scale interpolated, translation linear),
    /// driven by the same progress — the fraction of the initial distance to the target
    /// covered — so that step 0 is A itself and the last step lands where the dynamics
    /// does (`--rigid-animate`, issue #11). Energies and loads are the non-rigid part's.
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
    /// What to do with the rigid part (method.md §8); default none.
    pub rigid: RigidMode,
    /// How nodes are matched when no matches are given (method.md §3).
    pub matching: MatchParams,
    /// Approach criterion on the summed distance of the matched nodes to their partners,
    /// pixels (the paper: 220 px over 59 nodes); default none.
    pub stop_total: Option<f64>,
    /// Approach criterion on the mean distance of the matched nodes to their partners,
    /// pixels; default 3.7 (the paper's 220 px over 59 nodes).
    pub stop_mean: Option<f64>,
    /// Equilibrium criterion: stop when no node moves more than this in a step, pixels;
    /// default 0.01.
    pub equilibrium: f64,
    /// Step limit; default 200.
    pub max_steps: usize,
    /// Divergence criterion: stop when the summed distance grew this many steps running
    /// beyond its value at t = 0 (method.md §4); default 5.
    pub divergence_steps: usize,
    /// Treat the attraction implicitly, stable for any k (beyond the paper, see
    /// [`Integration`]); default false (the paper's explicit loads R^t, eq. 16).
    pub implicit_loads: bool,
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
            rigid: RigidMode::None,
            matching: MatchParams::default(),
            stop_total: None,
            stop_mean: Some(3.7),
            equilibrium: 0.01,
            max_steps: 200,
            divergence_steps: 5,
            implicit_loads: false,
        }
    }
}

impl MorphConfig {
    /// The stop criteria of this configuration (method.md §6).
    pub fn criteria(&self) -> Criteria {
        Criteria {
            total_px: self.stop_total,
            mean_px: self.stop_mean,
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
        }
    }

    /// The model parameters of this configuration.
    pub fn model(&self) -> ModelParams {
        ModelParams {
            sigma: self.sigma,
            material: self.material.clone(),
        }
    }

    /// Number of modes kept out of `total`: the fraction, rounded, at least 2 (Rayleigh
    /// damping needs two frequencies).
    fn kept_modes(&self, total: usize) -> Result<usize, DynamicsError> {
        let f = self.modes_fraction;
        if !(f.is_finite() && f > 0.0 && f <= 1.0) {
            return Err(DynamicsError::Parameter {
                name: "modes_fraction",
                value: f,
                expected: "a fraction in (0, 1], e.g. 1 for all modes or 0.667 for two thirds",
            });
        }
        Ok(((f * total as f64).round() as usize).clamp(2.min(total), total))
    }
}

/// One recorded state of the morph (an element of `"steps"` in physmorph-result/1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// Time t (normalised time; step n is at t = n Δt).
    pub t: f64,
    /// The intermediate shape's nodes, pixels.
    pub nodes: Vec<Point>,
    /// Global strain energy E = UᵀKU (eq. 23), in [`energy::UNIT`].
    pub energy_global: f64,
    /// Each node's share e_i (eq. 26); they sum to `energy_global`.
    pub energy_local: Vec<f64>,
    /// Magnitude |R_i| of each node's load ("charge", eq. 20-21), normalised force.
    pub charges: Vec<f64>,
    /// Summed distance of the matched nodes to their partners, pixels.
    pub total_distance: f64,
    /// Mean distance of the matched nodes to their partners, pixels.
    pub mean_distance: f64,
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
    let criteria = config.criteria();
    criteria.validate()?;
    let settings = config.settings();
    let params = config.model();
    // A's model and modes, kept when the matching builds them and the dynamics can reuse them.
    let mut model_a = None;
    let matches = match matches {
        Some(m) => m.clone(),
        None => {
            let (ma, modes_a) = model_and_modes(a, &params)?;
            let (_, modes_b) = model_and_modes(b, &params)?;
            let found = match_modal(
                modal_shape(a, &modes_a),
                modal_shape(b, &modes_b),
                &config.matching,
            )?;
            model_a = Some((ma, modes_a));
            found
        }
    };

    // Method.md §8: the similarity of the matched pairs, applied to A.
    let similarity = match config.rigid {
        RigidMode::None => None,
        RigidMode::Remove | RigidMode::Animate => {
            let from: Vec<Point> = matches.pairs.iter().map(|&(i, _)| a.nodes[i]).collect();
            let to: Vec<Point> = matches.pairs.iter().map(|&(_, j)| b.nodes[j]).collect();
            Some(rigid::estimate(&from, &to)?)
        }
    };
    let start = match &similarity {
        Some(s) => Shape::with_closed(a.nodes.iter().map(|&p| s.apply(p)).collect(), a.closed)?,
        None => a.clone(),
    };
    let targets = Targets::new(&start, b, &matches.pairs).map_err(DynamicsError::from)?;

    let (model, modes) = match (&similarity, model_a) {
        (None, Some(built)) => built,
        _ => model_and_modes(&start, &params)?,
    };
    let kept = modes.band(0, config.kept_modes(modes.len())?);
    let n = kept.len();
    let omega = |j: usize| kept.eigenvalues[j].max(0.0).sqrt();
    // The lowest non-rigid mode is the 4th (method.md §3: the first three are rigid-like).
    let rayleigh = damping_over_band(config.damping, omega(3.min(n - 2)), omega(n - 1))?;
    let damping: Vec<f64> = kept
        .eigenvalues
        .iter()
        .map(|&w2| rayleigh.modal_damping(w2))
        .collect();

    let frame = model.frame;
    let initial = stack(&model.nodes);
    let goal = stack(
        &targets
            .points
            .iter()
            .map(|&p| frame.to_normalized(p))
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
    let mut sim = Integration::start(system, &settings, &initial, &goal, &matched)?;
    let recorder = Recorder {
        frame,
        model: &model,
        initial: &initial,
        partners: &matches.pairs,
        target: b,
    };

    let first = recorder.record(&sim)?;
    if !first.is_finite() {
        return Err(DynamicsError::NonFiniteStart.into());
    }
    let mut monitor = Monitor::new(
        criteria,
        Distance {
            total: first.total_distance,
            mean: first.mean_distance,
        },
    );
    let keep_going = progress(0, first.mean_distance);
    let mut stop = if criteria.approached(distance_of(&first)) {
        Some(Stop::Approach)
    } else if !keep_going {
        Some(Stop::Cancelled)
    } else if criteria.max_steps == 0 {
        Some(Stop::MaxSteps)
    } else {
        None
    };
    let mut steps = vec![first];
    while stop.is_none() {
        sim.advance();
        let step = recorder.record(&sim)?;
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
        let verdict = monitor.observe(n, distance_of(&step), movement, true);
        let keep_going = progress(n, step.mean_distance);
        steps.push(step);
        stop = verdict.or((!keep_going).then_some(Stop::Cancelled));
    }
    let stop = stop.unwrap_or(Stop::MaxSteps);

    if let (RigidMode::Animate, Some(s)) = (config.rigid, &similarity) {
        animate_rigid(&mut steps, s, &matches.pairs, b);
    }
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
    })
}

/// Rayleigh damping with ratio ξ₁ at ω₁ (lowest non-rigid kept mode) and ξ₂ at ω₂ (highest
/// kept), method.md §2.
///
/// The Gaussian element's spectrum is narrow (K and M share the factor A, so
/// ω_max/ω_min ≈ 6 on 60-node contours), and when ω₂/ω₁ < ξ₂/ξ₁ the exact two-point fit
/// needs α̂ < 0, which would feed energy into the low modes. Then the stiffness-proportional
/// damping α̂ = 0, β̂ = 2 √(ξ₁ξ₂ / (ω₁ω₂)) is used: its ratios β̂ω/2 run from
/// √(ξ₁ξ₂ ω₁/ω₂) ≥ ξ₁ to √(ξ₁ξ₂ ω₂/ω₁) ≤ ξ₂, so every kept non-rigid mode is damped between
/// ξ₁ and ξ₂ — the paper's "critical damping levels between 0.5 % and 3 %".
fn damping_over_band(xi: [f64; 2], omega1: f64, omega2: f64) -> Result<Rayleigh, Error> {
    match Rayleigh::from_ratios(xi[0], omega1, xi[1], omega2) {
        Err(FemError::NegativeDamping { .. }) => Ok(Rayleigh {
            alpha: 0.0,
            beta: 2.0 * (xi[0] * xi[1] / (omega1 * omega2)).sqrt(),
        }),
        other => Ok(other?),
    }
}

/// A shape's model and all its modes.
fn model_and_modes(shape: &Shape, params: &ModelParams) -> Result<(Model, Modes), Error> {
    let model = Model::build(shape, params)?;
    let modes = Modes::of(&model)?;
    Ok((model, modes))
}

/// A shape and its modes as modal matching takes them.
fn modal_shape<'a>(shape: &'a Shape, modes: &'a Modes) -> ModalShape<'a> {
    ModalShape {
        nodes: &shape.nodes,
        closed: shape.closed,
        eigenvalues: &modes.eigenvalues,
        vectors: &modes.vectors,
    }
}

/// Turns the states of the morph into recorded steps in pixels.
struct Recorder<'a> {
    frame: Normalization,
    model: &'a Model,
    initial: &'a DVector<f64>,
    partners: &'a [(usize, usize)],
    target: &'a Shape,
}

impl Recorder<'_> {
    fn record(&self, sim: &Integration<'_>) -> Result<Step, Error> {
        let u = sim.displacement();
        let nodes: Vec<Point> = unstack(&(self.initial + u))
            .into_iter()
            .map(|p| self.frame.to_pixels(p))
            .collect();
        let e = strain_energy(&self.model.stiffness, u)?;
        let d = matched_distance(&nodes, self.partners, self.target);
        Ok(Step {
            t: sim.time(),
            nodes,
            energy_global: e.global,
            energy_local: e.local,
            charges: loads::magnitudes(sim.loads()),
            total_distance: d.total,
            mean_distance: d.mean,
        })
    }
}

impl Step {
    /// Every number of the step is finite (the result never holds NaN or infinities).
    fn is_finite(&self) -> bool {
        self.t.is_finite()
            && self.nodes.iter().all(|p| p.is_finite())
            && self.energy_global.is_finite()
            && self.energy_local.iter().all(|e| e.is_finite())
            && self.charges.iter().all(|c| c.is_finite())
            && self.total_distance.is_finite()
    }
}

fn distance_of(step: &Step) -> Distance {
    Distance {
        total: step.total_distance,
        mean: step.mean_distance,
    }
}

/// Summed and mean distance of the matched nodes to their partners, pixels.
fn matched_distance(nodes: &[Point], pairs: &[(usize, usize)], target: &Shape) -> Distance {
    let total: f64 = pairs
        .iter()
        .map(|&(i, j)| nodes[i].distance(target.nodes[j]))
        .sum();
    Distance {
        total,
        mean: total / pairs.len().max(1) as f64,
    }
}

/// [`RigidMode::Animate`]: re-expresses the non-rigid trajectory (from s(A)) as the full
/// one from A. Step n shows s_p ∘ s⁻¹ applied to the dynamic shape, where s_p is the
/// similarity interpolated to the progress p = fraction of the initial distance covered
/// (made monotone, 0 at step 0 and 1 at the last step).
fn animate_rigid(steps: &mut [Step], s: &Similarity, pairs: &[(usize, usize)], target: &Shape) {
    let last = steps.len() - 1;
    let d0 = steps[0].total_distance;
    let span = d0 - steps[last].total_distance;
    let inverse = s.inverse();
    let mut p_max: f64 = 0.0;
    for (n, step) in steps.iter_mut().enumerate() {
        let covered = if span > 0.0 {
            (d0 - step.total_distance) / span
        } else {
            0.0
        };
        p_max = p_max.max(covered.clamp(0.0, 1.0));
        let p = if n == last { 1.0 } else { p_max };
        let shown = s.interpolate(p);
        for q in step.nodes.iter_mut() {
            *q = shown.apply(inverse.apply(*q));
        }
        let d = matched_distance(&step.nodes, pairs, target);
        step.total_distance = d.total;
        step.mean_distance = d.mean;
    }
}

/// Stacks points in the layout [x₁..x_m, y₁..y_m] (method.md §0).
fn stack(points: &[Point]) -> DVector<f64> {
    let m = points.len();
    DVector::from_fn(
        2 * m,
        |r, _| {
            if r < m {
                points[r].x
            } else {
                points[r - m].y
            }
        },
    )
}

/// Splits a vector in the layout [x₁..x_m, y₁..y_m] into points.
fn unstack(v: &DVector<f64>) -> Vec<Point> {
    let m = v.len() / 2;
    (0..m).map(|i| Point::new(v[i], v[m + i])).collect()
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
