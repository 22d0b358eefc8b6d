//! The command line's grammar (clap derive): every subcommand, flag and default of
//! shared/cli.md, each documented with its meaning and, for the method's parameters, the
//! paper's equation (method.md).

use crate::failure::Failure;
use clap::builder::TypedValueParser;
use clap::{Args, Parser, Subcommand};
use physmorph::contour::{
    ColourPick, ContourParams, ObjectPick, Threshold, DEFAULT_NODES, DEFAULT_TOLERANCE, MAX_NODES,
};
use physmorph::dynamics::{Loads, Newmark, Unmatched};
use physmorph::fem::{Material, ModelParams, RigidModes, Sigma, DEFAULT_SIGMA_FACTOR};
use physmorph::matching::{MatchParams, Method, DEFAULT_SKIP_LOW};
use physmorph::morph::{MorphConfig, RigidMode};
use physmorph::render::ColorMode;
use physmorph::schema::{self, Parameter};
use physmorph::Point;
use std::fmt;
use std::path::PathBuf;

/// Physics-based morphing of image-represented objects.
///
/// Each object's contour becomes a virtual elastic body (Sclaroff's Gaussian finite element);
/// the nodes of two bodies are matched through their vibration modes, and loads pull the first
/// body into the second under Newmark integration of M Ü + C U̇ + K U = R. Equation numbers
/// (eq. N) are those of Pinho and Tavares, "Morphing of Image Represented Objects Using a
/// Physical Methodology".
///
/// SHAPE, A and B are an image file (PNG, JPEG, GIF, BMP: its contour is traced first
/// with the contour flags), a physmorph-shape/1 JSON file, or a built-in example shape such as
/// `example:circle-to-ellipse:a` (see `physmorph examples`).
#[derive(Debug, Parser)]
#[command(
    name = "physmorph",
    version,
    propagate_version = true,
    max_term_width = 100
)]
pub struct Cli {
    /// Silence the progress bar (it is shown only when standard error is a terminal).
    #[arg(short, long, global = true)]
    pub quiet: bool,

    /// The stage to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Trace an image's object into a shape of N nodes (physmorph-shape/1).
    Contour(ContourCommand),
    /// Build a shape's finite element and solve its vibration modes (physmorph-modes/1).
    Modes(ModesCommand),
    /// Match the nodes of two shapes by modal analysis (physmorph-matches/1).
    Match(MatchCommand),
    /// Morph A into B: match, then integrate the dynamics (physmorph-result/1), and export.
    Morph(MorphCommand),
    /// Morph many pairs in parallel, from a list file or two folders matched by name.
    Batch(BatchCommand),
    /// Draw a result file again: GIF, PNG frames or SVG.
    Render(RenderCommand),
    /// List the built-in example pairs, or write one of their shapes.
    Examples(ExamplesCommand),
    /// Write the parameter schema: every morph parameter with its default, bounds, unit,
    /// equation and help (JSON, the table the page's panel reads).
    Params(ParamsCommand),
    /// Time every stage of the pipeline at growing node counts (physmorph-bench/1 with --json).
    Bench(BenchCommand),
}

/// How an image becomes a shape (method.md §0, issue #6). Applies to every image input.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Contour of image inputs")]
pub struct ContourArgs {
    /// Number of nodes the contour is resampled to, evenly spaced, counter-clockwise.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_NODES,
          value_parser = clap::value_parser!(u32).range(3..=MAX_NODES as i64).map(|n| n as usize))]
    pub nodes: usize,

    /// Grey level 0-255 separating object from background [default: Otsu's, see --otsu].
    #[arg(long, value_name = "T", conflicts_with = "otsu")]
    pub threshold: Option<u8>,

    /// Choose the threshold by Otsu's method (the default).
    #[arg(long)]
    pub otsu: bool,

    /// The object is dark on a light background [default: guessed from the image border].
    #[arg(long, conflicts_with = "no_invert")]
    pub invert: bool,

    /// The object is light on a dark background.
    #[arg(long)]
    pub no_invert: bool,

    /// Which connected region is the object: `largest`, or the one under the pixel X,Y.
    #[arg(long, value_name = "largest|X,Y", default_value = "largest", value_parser = parse_object)]
    pub object: ObjectPick,

    /// Gaussian blur before thresholding, in pixels (about 1 for noisy photos; 0 = none).
    #[arg(long, value_name = "PX", default_value_t = 0.0, value_parser = parse_blur)]
    pub blur: f32,

    /// Pick the object by colour instead of a threshold: a flood fill from the pixel X,Y
    /// through the colours within --tolerance of its own (CIE Lab), holes filled, its boundary
    /// then refined by a graph cut of the colours and edges within 15 px of it. Given once,
    /// the same pixel is picked in A and B; given twice (`--pick AX,AY --pick BX,BY`), the
    /// first is A's and the second B's.
    #[arg(long, value_name = "X,Y", value_parser = parse_point, action = clap::ArgAction::Append,
          conflicts_with_all = ["threshold", "otsu", "invert", "no_invert", "object"])]
    pub pick: Vec<Point>,

    /// How far in colour the picked object may stray from the clicked pixel, ΔE (CIE76,
    /// 0-260): about 5 for a plain object on a plain background, 15-30 for a textured photo
    /// [default: 15].
    #[arg(long, value_name = "T", requires = "pick", value_parser = parse_tolerance)]
    pub tolerance: Option<f64>,
}

impl ContourArgs {
    /// The tracer's parameters for a command that reads one image (a second --pick is refused
    /// there).
    pub fn params(&self) -> Result<ContourParams, Failure> {
        if self.pick.len() > 1 {
            return Err(Failure::usage(
                "--pick is given twice, but this command reads one image (give it once)",
            ));
        }
        Ok(self.params_of(0))
    }

    /// The tracer's parameters for A (`side` 0) and B (1) of a command that reads two.
    pub fn pair_params(&self) -> Result<(ContourParams, ContourParams), Failure> {
        if self.pick.len() > 2 {
            return Err(Failure::usage(format!(
                "--pick is given {} times; give it once (the same pixel in A and B) or twice (A's, then B's)",
                self.pick.len()
            )));
        }
        Ok((self.params_of(0), self.params_of(1)))
    }

    /// The parameters with the `side`-th pick (the last one given when there are fewer).
    fn params_of(&self, side: usize) -> ContourParams {
        let pick = self.pick.get(side).or(self.pick.last()).copied();
        ContourParams {
            nodes: self.nodes,
            threshold: self.threshold.map_or(Threshold::Otsu, Threshold::Level),
            invert: if self.invert {
                Some(true)
            } else if self.no_invert {
                Some(false)
            } else {
                None
            },
            object: self.object,
            blur: self.blur,
            pick: pick.map(|at| ColourPick {
                at,
                tolerance: self.tolerance.unwrap_or(DEFAULT_TOLERANCE),
            }),
        }
    }
}

/// The finite-element model of a shape (method.md §1).
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Model")]
pub struct ModelArgs {
    /// Gaussian width σ of the element (eq. 1) as a multiple of the mean distance between
    /// neighbouring nodes.
    #[arg(long, value_name = "F", default_value_t = DEFAULT_SIGMA_FACTOR, value_parser = bounded(schema::SIGMA_FACTOR))]
    pub sigma_factor: f64,

    /// Gaussian width σ (eq. 1) in pixels, instead of --sigma-factor [default: none, σ from
    /// --sigma-factor].
    #[arg(long, value_name = "PX", conflicts_with = "sigma_factor", value_parser = bounded(schema::SIGMA_ABSOLUTE))]
    pub sigma: Option<f64>,

    /// Virtual material: polyethylene (the paper's), rubber, aluminium, steel, or `E,nu,rho`
    /// in SI units (Pa, -, kg/m³). E and ν make the stiffness K, ρ the mass M of the element
    /// (method.md §1), whose modes are K Φ = M Φ Ω (eq. 6).
    #[arg(long, value_name = "NAME", default_value = "polyethylene", value_parser = parse_material)]
    pub material: Material,

    /// Rigid-body modes: `exact` projects K off the nodal translations and rotation, so the
    /// lowest three modes have ω² = 0 and a rigid motion costs no strain energy; `element`
    /// keeps the element's K as the paper builds it, whose three lowest modes are only
    /// rigid-like (method.md §1).
    #[arg(long, value_name = "MODE", default_value = "exact", value_parser = parse_rigid_modes)]
    pub rigid_modes: RigidModes,
}

impl ModelArgs {
    /// The model's parameters.
    pub fn params(&self) -> ModelParams {
        ModelParams {
            sigma: self
                .sigma
                .map_or(Sigma::Factor(self.sigma_factor), Sigma::Absolute),
            material: self.material.clone(),
            rigid_modes: self.rigid_modes,
        }
    }
}

/// `physmorph contour`.
#[derive(Debug, Args)]
pub struct ContourCommand {
    /// The image (PNG, JPEG, GIF or BMP), or an SVG file (`FILE.svg#ID` for the path of that
    /// id), whose first closed path is sampled to --nodes nodes.
    #[arg(value_name = "IMAGE")]
    pub image: PathBuf,

    /// Write the shape here (default: standard output).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    #[command(flatten)]
    pub contour: ContourArgs,
}

/// `physmorph modes`.
#[derive(Debug, Args)]
pub struct ModesCommand {
    /// The shape: image, shape JSON or example:NAME:a|b.
    #[arg(value_name = "SHAPE")]
    pub shape: String,

    /// Write the modes here (default: standard output).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    /// Also write the mass and stiffness matrices M and K (method.md §1), 2m rows each.
    #[arg(long)]
    pub dump_matrices: bool,

    #[command(flatten)]
    pub model: ModelArgs,

    #[command(flatten)]
    pub contour: ContourArgs,
}

/// How nodes are matched from the modes (method.md §3, eq. 6-9).
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Matching")]
pub struct MatchArgs {
    /// Lowest (rigid-like) modes left out of the modal signatures (eq. 8).
    #[arg(long, value_name = "S", default_value_t = DEFAULT_SKIP_LOW, value_parser = count(schema::SKIP_LOW))]
    pub skip_low: usize,

    /// Modes kept in the signatures after the skipped ones (eq. 8) [default: a quarter of
    /// min(2m, 2n)].
    #[arg(long, value_name = "C", value_parser = count(schema::MATCH_COUNT))]
    pub modes: Option<usize>,
}

impl MatchArgs {
    /// The matching parameters with criterion `method`.
    pub fn params(&self, method: Method) -> MatchParams {
        MatchParams {
            method,
            skip_low: self.skip_low,
            count: self.modes,
        }
    }
}

/// `physmorph match`.
#[derive(Debug, Args)]
pub struct MatchCommand {
    /// The first shape: image, shape JSON or example:NAME:a|b.
    #[arg(value_name = "A")]
    pub a: String,

    /// The second shape.
    #[arg(value_name = "B")]
    pub b: String,

    /// Write the matches here (default: standard output).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    /// Matching method (method.md §3): `paper` (eq. 9 as written, image axes, Z_ij least in
    /// its row and column), `mutual` (the same criterion on Z in the contour frame, modes
    /// aligned), `optimal` (least total Z, one to one), `ordered` (least total Z keeping the
    /// contour order, every node of the smaller shape matched) or `sequence` (the contour order
    /// kept, nodes of either shape skipped where cheaper, Z plus shape contexts and
    /// where each node sits in its shape).
    #[arg(long, value_name = "METHOD", default_value = "sequence", value_parser = parse_method,
          help_heading = "Matching")]
    pub method: Method,

    #[command(flatten)]
    pub matching: MatchArgs,

    /// Include the affinity matrix Z (eq. 9, m rows by n columns) in the file.
    #[arg(long)]
    pub affinity: bool,

    #[command(flatten)]
    pub model: ModelArgs,

    #[command(flatten)]
    pub contour: ContourArgs,
}

/// The parameters of the dynamics (method.md §2-8). The defaults are
/// `MorphConfig::default()`: the paper's settings where it gives them.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Dynamics")]
pub struct DynamicsArgs {
    /// Stiffness constant k of the loads R_i = k (X₂,ᵢ' − Xᵢ) pulling each node to its target
    /// (eq. 20-21), ≥ 0. Large k with explicit loads diverges, as the paper reports.
    #[arg(long, value_name = "K", default_value_t = MorphConfig::default().k, value_parser = bounded(schema::K))]
    pub k: f64,

    /// Time step Δt of the Newmark integration (eq. 15-16), in the model's time unit.
    #[arg(long, value_name = "DT", default_value_t = MorphConfig::default().dt, value_parser = bounded(schema::DT))]
    pub dt: f64,

    /// Critical damping ratios ξ₁,ξ₂ at the lowest non-rigid and the highest kept mode, giving
    /// Rayleigh damping C = α̂ M + β̂ K (eq. 5); the paper uses 0.5 % to 3 %.
    #[arg(long, value_name = "XI1,XI2", default_value_t = Damping(MorphConfig::default().damping),
          value_parser = parse_damping)]
    pub damping: Damping,

    /// Newmark's α (eq. 15-16); unconditionally stable for 2α ≥ δ ≥ ½, and eq. 17's
    /// α = (δ + ½)²/4 damps the highest frequencies most.
    #[arg(long, value_name = "ALPHA", default_value_t = MorphConfig::default().newmark.alpha(),
          value_parser = bounded(schema::NEWMARK_ALPHA))]
    pub newmark_alpha: f64,

    /// Newmark's δ (eq. 15-16); ½ with α = ¼ is the average-acceleration rule, without
    /// numerical damping.
    #[arg(long, value_name = "DELTA", default_value_t = MorphConfig::default().newmark.delta(),
          value_parser = bounded(schema::NEWMARK_DELTA))]
    pub newmark_delta: f64,

    /// Fraction of the 2m modes kept in the superposition U = Φ X (eq. 12), lowest first:
    /// 1 = all, 0.667 = two thirds.
    #[arg(long, value_name = "F", default_value_t = MorphConfig::default().modes_fraction,
          value_parser = bounded(schema::MODES_FRACTION))]
    pub modes_fraction: f64,

    /// c_X of the initial displacement U⁰ = c_X (X₂ − X₁) (eq. 18, and eq. 22 for unmatched
    /// nodes); 0 starts from A itself.
    #[arg(long, value_name = "CX", default_value_t = MorphConfig::default().cx, value_parser = bounded(schema::CX))]
    pub cx: f64,

    /// c_V of the initial modal velocity Ẋ⁰ = c_V X⁰ (eq. 19); acts only with c_X ≠ 0.
    #[arg(long, value_name = "CV", default_value_t = MorphConfig::default().cv, value_parser = bounded(schema::CV))]
    pub cv: f64,

    /// Remove the rigid part first: align A on B by the least-squares similarity of the
    /// matched nodes and morph only the rest (paper §6.2, method.md §8).
    #[arg(long, conflicts_with_all = ["rigid_animate", "rigid_in_dynamics"])]
    pub rigid: bool,

    /// Split the rigid part off as --rigid does, and animate it as a turn and a scaling while
    /// the dynamics carries the rest (the default).
    #[arg(long, conflicts_with = "rigid_in_dynamics")]
    pub rigid_animate: bool,

    /// Leave the rigid part to the dynamics, as the paper does (and --preset paper-literal): a
    /// turn then shrinks half-way, as a node-wise blend does.
    #[arg(long)]
    pub rigid_in_dynamics: bool,

    /// Treat the attraction implicitly (beyond the paper): stable for any k.
    #[arg(long)]
    pub implicit_loads: bool,

    /// How the attraction of eq. 20-21 becomes forces: `consistent` reads k (X₂ − X) as a
    /// body force interpolated like the displacement, R = k M̂ (X₂ − X) with M̂ = M / mean
    /// diag(M), so a uniform pull moves the body uniformly and the modes stay uncoupled;
    /// `nodal` applies k (X₂ − X) as a force on each node, the paper's literal reading
    /// (method.md §5).
    #[arg(long, value_name = "KIND", default_value = "consistent", value_parser = parse_loads)]
    pub loads: Loads,

    /// Where unmatched nodes are pulled: `contour` puts the nodes between two matched
    /// neighbours on B's outline between their partners, on B's own nodes there first (its
    /// corners when they are fewer), the rest at their shares of the arc, so the morph ends on
    /// B's outline; `paper` is eq. 21, a weighted mean of B's nodes between the partners
    /// (method.md §5).
    #[arg(long, value_name = "RULE", default_value = "contour", value_parser = parse_unmatched)]
    pub unmatched: Unmatched,

    /// No settling phase: stop where the free dynamics stops, even short of the target. By
    /// default, when the free motion has had its first swing without arriving, the attraction
    /// is raised and critically damped until the shape lands on B (method.md §6; consistent
    /// loads only).
    #[arg(long)]
    pub no_settle: bool,

    /// No self-contact: let the in-betweens cross themselves. By default a barrier between
    /// non-adjacent parts of the contour, taken implicitly with each step ending simple,
    /// keeps every in-between simple (consistent loads only).
    #[arg(long)]
    pub no_self_contact: bool,

    /// `paper-literal`: the paper's dynamics as printed, to reproduce its figures (its
    /// matching is `--match=paper`): nodal
    /// loads, the element's rigid-like modes, explicit loads, no settling phase, no
    /// self-contact, eq. 21 for unmatched nodes, the rigid part left to the dynamics (the same
    /// as --loads nodal --rigid-modes element --no-settle --no-self-contact --unmatched paper
    /// --rigid-in-dynamics).
    #[arg(long, value_name = "NAME", value_parser = ["paper-literal"],
          conflicts_with_all = ["loads", "no_settle", "no_self_contact", "implicit_loads", "unmatched"])]
    pub preset: Option<String>,
}

/// When the morph stops (§7 of the paper, method.md §6).
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Stop criteria")]
pub struct StopArgs {
    /// Approach (paper §7): stop when the summed distance of the nodes to their targets
    /// (matched: the partner; unmatched: a point of B's outline) is at most PX pixels (the paper: 220 px over 59 nodes), or `none`.
    #[arg(long, value_name = "PX", default_value_t = Limit(MorphConfig::default().stop_total),
          value_parser = limit(schema::STOP_TOTAL))]
    pub stop_total: Limit,

    /// Approach (paper §7): stop when the mean distance of the nodes to their targets is at
    /// most PX pixels (the paper's 220 px over 59 nodes), or `none`; a settling morph on all
    /// of A's modes also waits until no node is farther than 2 × PX. This, the total and the
    /// equilibrium shrink with a target under 50 px RMS radius, × its radius / 50 px
    /// (method.md §6).
    #[arg(long, value_name = "PX", default_value_t = Limit(MorphConfig::default().stop_mean),
          value_parser = limit(schema::STOP_MEAN))]
    pub stop_mean: Limit,

    /// Equilibrium (paper §7, method.md §6): stop when no node moves more than PX pixels in a
    /// step.
    #[arg(long, value_name = "PX", default_value_t = MorphConfig::default().equilibrium,
          value_parser = bounded(schema::EQUILIBRIUM))]
    pub equilibrium: f64,

    /// Step limit (method.md §6): stop after N Newmark steps of Δt (at most 10000, and at most
    /// 5 million node states: N + 1 times the nodes of A).
    #[arg(long, value_name = "N", default_value_t = MorphConfig::default().max_steps,
          value_parser = count(schema::MAX_STEPS_PARAM))]
    pub max_steps: usize,

    /// Divergence (method.md §4): stop when the summed distance to the targets has reached a
    /// new high above its value at the start N times, or is not finite.
    #[arg(long, value_name = "N", default_value_t = MorphConfig::default().divergence_steps,
          value_parser = count(schema::DIVERGENCE_STEPS))]
    pub divergence_steps: usize,
}

/// How the nodes of A and B are paired for the morph.
#[derive(Debug, Clone, PartialEq)]
pub enum MatchSource {
    /// Modal matching with this criterion.
    Modal(Method),
    /// A physmorph-matches/1 file.
    File(PathBuf),
}

/// The morph's parameters, all of `MorphConfig` and the matches.
#[derive(Debug, Clone, Args)]
pub struct MorphArgs {
    /// Include the affinity matrix Z (eq. 9, m rows by n columns) in the result; left out by
    /// default, as it is m × n numbers (about 20 MB of JSON at 1000 nodes).
    #[arg(long, help_heading = "Matching")]
    pub affinity: bool,

    #[command(flatten)]
    pub model: ModelArgs,

    #[command(flatten)]
    pub dynamics: DynamicsArgs,

    #[command(flatten)]
    pub stop: StopArgs,

    /// Node pairs: matching by `sequence`, `paper` (eq. 9 as written), `mutual`, `optimal` or
    /// `ordered` (see `physmorph match --help`), or a physmorph-matches/1 FILE.
    #[arg(long = "match", value_name = "METHOD|FILE", default_value = "sequence",
          value_parser = parse_match_source, help_heading = "Matching")]
    pub matches: MatchSource,

    #[command(flatten)]
    pub matching: MatchArgs,
}

impl MorphArgs {
    /// The configuration of the morph; bad usage when the Newmark pair is outside its range.
    pub fn config(&self) -> Result<MorphConfig, Failure> {
        let d = &self.dynamics;
        let newmark = Newmark::new(d.newmark_alpha, d.newmark_delta).map_err(|e| {
            Failure::usage(format!(
                "--newmark-alpha {} --newmark-delta {}: {e}",
                d.newmark_alpha, d.newmark_delta
            ))
        })?;
        let method = match self.matches {
            MatchSource::Modal(m) => m,
            MatchSource::File(_) => Method::default(),
        };
        let model = self.model.params();
        let literal = d.preset.is_some();
        Ok(MorphConfig {
            sigma: model.sigma,
            material: model.material,
            k: d.k,
            dt: d.dt,
            damping: d.damping.0,
            newmark,
            modes_fraction: d.modes_fraction,
            cx: d.cx,
            cv: d.cv,
            rigid: if d.rigid {
                RigidMode::Remove
            } else if d.rigid_animate {
                RigidMode::Animate
            } else if literal || d.rigid_in_dynamics {
                RigidMode::None
            } else {
                RigidMode::default()
            },
            matching: self.matching.params(method),
            stop_total: self.stop.stop_total.0,
            stop_mean: self.stop.stop_mean.0,
            equilibrium: self.stop.equilibrium,
            max_steps: self.stop.max_steps,
            divergence_steps: self.stop.divergence_steps,
            implicit_loads: d.implicit_loads,
            loads: if literal { Loads::Nodal } else { d.loads },
            rigid_modes: if literal {
                RigidModes::Element
            } else {
                model.rigid_modes
            },
            settle: !(literal || d.no_settle),
            self_contact: !(literal || d.no_self_contact),
            unmatched: if literal {
                Unmatched::Paper
            } else {
                d.unmatched
            },
        })
    }
}

/// Pictures of a morph (the renderer's settings).
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Pictures")]
pub struct PictureArgs {
    /// What colours the intermediate shapes: `energy-local` (each node's strain energy,
    /// eq. 26), `energy-global` (the shape's, eq. 23-25) or `charges` (each node's load,
    /// eq. 20-21).
    #[arg(long, value_name = "MODE", default_value = "energy-local", value_parser = parse_color)]
    pub color: ColorMode,

    /// Size of the GIF and PNG frames, pixels.
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = parse_size)]
    pub size: (u32, u32),

    /// Time each GIF frame shows, milliseconds (the last one shows 1 s).
    #[arg(long, value_name = "MS", default_value_t = 200)]
    pub delay: u32,
}

/// Where a morph's pictures go.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Pictures")]
pub struct ExportArgs {
    /// Write an animated GIF of the steps.
    #[arg(long, value_name = "FILE")]
    pub gif: Option<PathBuf>,

    /// Write one PNG per step into DIR (frame_000.png, ...).
    #[arg(long, value_name = "DIR")]
    pub frames: Option<PathBuf>,

    /// Write an SVG of every step over both shapes (vector, for papers and slides).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,

    #[command(flatten)]
    pub picture: PictureArgs,
}

/// `physmorph morph`.
#[derive(Debug, Args)]
pub struct MorphCommand {
    /// The initial shape: image, shape JSON or example:NAME:a|b.
    #[arg(value_name = "A", required_unless_present = "example")]
    pub a: Option<String>,

    /// The target shape.
    #[arg(value_name = "B", required_unless_present = "example")]
    pub b: Option<String>,

    /// Morph a built-in example pair instead of A and B (see `physmorph examples`).
    #[arg(long, value_name = "NAME", conflicts_with_all = ["a", "b"])]
    pub example: Option<String>,

    /// Write the result here (default: standard output).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    #[command(flatten)]
    pub morph: MorphArgs,

    #[command(flatten)]
    pub export: ExportArgs,

    /// With A and B images: also write the warped, cross-dissolved images, one PNG per step,
    /// into the --frames DIR (warp_000.png, ...); see also --warp-gif.
    #[arg(long, requires = "frames", help_heading = "Pictures")]
    pub warp: bool,

    /// With A and B images: write an animated GIF of the warped, cross-dissolved images.
    #[arg(long, value_name = "FILE", help_heading = "Pictures")]
    pub warp_gif: Option<PathBuf>,

    /// With A and B images: write one PNG of a few warped, cross-dissolved images side by
    /// side, from A to B (how many: --sheet-frames).
    #[arg(long, value_name = "FILE", help_heading = "Pictures")]
    pub warp_sheet: Option<PathBuf>,

    /// How many images --warp-sheet shows, evenly spaced from the first step to the last
    /// (2 to 12).
    #[arg(long, value_name = "N", default_value_t = 5, help_heading = "Pictures")]
    pub sheet_frames: usize,

    #[command(flatten)]
    pub contour: ContourArgs,
}

/// `physmorph batch`.
#[derive(Debug, Args)]
#[command(
    after_help = "A list file has one pair a line, `A B [NAME]`, separated by tabs (or spaces \
when no path holds one); blank lines and lines starting with # are skipped. With --dirs, each \
file of A_DIR is paired with the file of B_DIR of the same name up to the extension. Each pair \
writes OUT/NAME.json (and NAME.gif, NAME.svg on request); OUT/batch.json lists every pair's \
status. A failed pair does not stop the others; the exit status is 1 when any failed."
)]
pub struct BatchCommand {
    /// The list file of pairs.
    #[arg(
        value_name = "LIST",
        required_unless_present = "dirs",
        conflicts_with = "dirs"
    )]
    pub list: Option<PathBuf>,

    /// Pair the files of two folders by name instead of a list.
    #[arg(long, num_args = 2, value_names = ["A_DIR", "B_DIR"])]
    pub dirs: Option<Vec<PathBuf>>,

    /// Folder for the results (created if missing).
    #[arg(long = "out", value_name = "OUT")]
    pub out: PathBuf,

    /// Pairs morphed at once [default: every core].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..).map(|n| n as usize))]
    pub jobs: Option<usize>,

    /// Also write OUT/NAME.gif for each pair.
    #[arg(long, help_heading = "Pictures")]
    pub gif: bool,

    /// Also write OUT/NAME.svg for each pair.
    #[arg(long, help_heading = "Pictures")]
    pub svg: bool,

    #[command(flatten)]
    pub picture: PictureArgs,

    #[command(flatten)]
    pub morph: MorphArgs,

    #[command(flatten)]
    pub contour: ContourArgs,
}

/// `physmorph render`.
#[derive(Debug, Args)]
pub struct RenderCommand {
    /// A physmorph-result/1 file written by `physmorph morph` or the page.
    #[arg(value_name = "RESULT")]
    pub result: PathBuf,

    #[command(flatten)]
    pub export: ExportArgs,
}

/// `physmorph examples`.
#[derive(Debug, Args)]
pub struct ExamplesCommand {
    /// A pair's name: write its shape A or B (see --side) instead of listing the pairs.
    #[arg(value_name = "NAME")]
    pub name: Option<String>,

    /// Which shape of the pair to write.
    #[arg(long, value_name = "a|b", default_value = "a", value_parser = ["a", "b"], requires = "name")]
    pub side: String,

    /// Write the shape here (default: standard output).
    #[arg(short, long, value_name = "FILE", requires = "name")]
    pub output: Option<PathBuf>,
}

/// `physmorph params`.
#[derive(Debug, Args)]
pub struct ParamsCommand {
    /// Write the schema here (default: standard output).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `physmorph bench`.
#[derive(Debug, Args)]
pub struct BenchCommand {
    /// Write physmorph-bench/1 JSON instead of a table.
    #[arg(long)]
    pub json: bool,

    /// Node counts m to time each stage at, comma-separated.
    #[arg(long, value_name = "M,...", value_delimiter = ',', default_value = "60,200,500,1000",
          value_parser = clap::value_parser!(u32).range(3..=MAX_NODES as i64).map(|n| n as usize))]
    pub nodes: Vec<usize>,

    /// Stages to time, comma-separated (the others run untimed when a later stage needs them).
    #[arg(long, value_name = "STAGE,...", value_delimiter = ',',
          default_values_t = crate::commands::bench::STAGES.map(String::from),
          value_parser = clap::builder::PossibleValuesParser::new(crate::commands::bench::STAGES))]
    pub stages: Vec<String>,

    /// Timed runs of each stage [default: 7 up to 250 nodes, 5 up to 600, then 3].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..).map(|n| n as usize))]
    pub repeats: Option<usize>,

    /// Write the figures here (default: standard output).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// An optional threshold: a number, or `none`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit(pub Option<f64>);

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(v) => write!(f, "{v}"),
            None => f.write_str("none"),
        }
    }
}

/// Two critical damping ratios ξ₁,ξ₂.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damping(pub [f64; 2]);

impl fmt::Display for Damping {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{},{}", self.0[0], self.0[1])
    }
}

/// The parser of the number parameter `p` within its bounds, the core's ([`schema`]).
fn bounded(p: Parameter) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync {
    move |s: &str| p.range().parse(s)
}

/// [`bounded`] for a whole-number parameter (its range is whole, so the cast is exact).
fn count(p: Parameter) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync {
    move |s: &str| p.range().parse(s).map(|v| v as usize)
}

/// [`bounded`] for an optional threshold: a number, or `none`.
fn limit(p: Parameter) -> impl Fn(&str) -> Result<Limit, String> + Clone + Send + Sync {
    move |s: &str| {
        if s.trim().eq_ignore_ascii_case("none") {
            Ok(Limit(None))
        } else {
            p.range().parse(s).map(|v| Limit(Some(v)))
        }
    }
}

fn parse_damping(s: &str) -> Result<Damping, String> {
    let (a, b) = s
        .split_once(',')
        .ok_or("give two ratios XI1,XI2, e.g. 0.005,0.03")?;
    Ok(Damping([
        bounded(schema::DAMPING_LOW)(a)?,
        bounded(schema::DAMPING_HIGH)(b)?,
    ]))
}

fn parse_match_source(s: &str) -> Result<MatchSource, String> {
    Ok(match Method::parse(s) {
        Ok(m) => MatchSource::Modal(m),
        Err(_) => MatchSource::File(PathBuf::from(s)),
    })
}

fn parse_color(s: &str) -> Result<ColorMode, String> {
    s.parse::<ColorMode>().map_err(|e| e.to_string())
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("'{s}' is not a size WxH of 16 to 4096 pixels a side, e.g. 640x480");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |t: &str| {
        t.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (16..=4096).contains(v))
            .ok_or_else(bad)
    };
    Ok((side(w)?, side(h)?))
}

/// A finite number.
pub fn number(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("'{s}' is not a finite number")),
    }
}

fn parse_blur(s: &str) -> Result<f32, String> {
    let v = number(s)?;
    if (0.0..=f64::from(physmorph::contour::MAX_BLUR)).contains(&v) {
        Ok(v as f32)
    } else {
        Err(format!(
            "{v} is not in 0..={} (0 for none, about 1 for a noisy photo)",
            physmorph::contour::MAX_BLUR
        ))
    }
}

fn parse_object(s: &str) -> Result<ObjectPick, String> {
    if s.trim().eq_ignore_ascii_case("largest") {
        return Ok(ObjectPick::Largest);
    }
    parse_point(s)
        .map(ObjectPick::At)
        .map_err(|_| "give `largest` or a pixel X,Y on the object".to_string())
}

fn parse_point(s: &str) -> Result<Point, String> {
    match s.split_once(',') {
        Some((x, y)) => Ok(Point::new(number(x)?, number(y)?)),
        None => Err("give a pixel X,Y on the object".to_string()),
    }
}

/// A tolerance the core accepts (its bounds, checked once there).
fn parse_tolerance(s: &str) -> Result<f64, String> {
    let tolerance = number(s)?;
    ColourPick {
        at: Point::default(),
        tolerance,
    }
    .validate()
    .map(|()| tolerance)
    .map_err(|e| e.to_string())
}

fn parse_material(s: &str) -> Result<Material, String> {
    s.parse::<Material>().map_err(|e| e.to_string())
}

/// The option of `options` named `s` (by each option's `name`), or the message "'s' is not
/// WHAT (give a or b)".
fn parse_named<T: Copy>(
    s: &str,
    options: &[T],
    name: fn(T) -> &'static str,
    what: &str,
) -> Result<T, String> {
    let s = s.trim();
    options
        .iter()
        .copied()
        .find(|&o| name(o) == s)
        .ok_or_else(|| {
            let names: Vec<&str> = options.iter().map(|&o| name(o)).collect();
            format!("'{s}' is not {what} (give {})", names.join(" or "))
        })
}

fn parse_loads(s: &str) -> Result<Loads, String> {
    parse_named(
        s,
        &[Loads::Consistent, Loads::Nodal],
        Loads::name,
        "a kind of loads",
    )
}

fn parse_unmatched(s: &str) -> Result<Unmatched, String> {
    parse_named(
        s,
        &[Unmatched::Contour, Unmatched::Paper],
        Unmatched::name,
        "a rule for unmatched nodes",
    )
}

fn parse_rigid_modes(s: &str) -> Result<RigidModes, String> {
    parse_named(
        s,
        &[RigidModes::Exact, RigidModes::Element],
        RigidModes::name,
        "a rigid-modes setting",
    )
}

fn parse_method(s: &str) -> Result<Method, String> {
    Method::parse(s).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_grammar_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn defaults_are_the_libraries_defaults() {
        let cli = Cli::try_parse_from(["physmorph", "match", "x.json", "y.json"]).unwrap();
        let Command::Match(m) = cli.command else {
            panic!("parsed as another command");
        };
        assert_eq!(m.contour.params().unwrap(), ContourParams::default());
        assert_eq!(m.model.params(), ModelParams::default());
        assert_eq!(m.matching.params(Method::default()), MatchParams::default());
        assert_eq!(m.method, Method::default());
    }

    #[test]
    fn morph_defaults_are_morph_config_default() {
        let cli = Cli::try_parse_from(["physmorph", "morph", "a.json", "b.json"]).unwrap();
        let Command::Morph(m) = cli.command else {
            panic!("parsed as another command");
        };
        assert_eq!(m.morph.config().unwrap(), MorphConfig::default());
        assert_eq!(m.morph.matches, MatchSource::Modal(Method::default()));
        let cli = Cli::try_parse_from(["physmorph", "batch", "l.txt", "--out", "o"]).unwrap();
        let Command::Batch(b) = cli.command else {
            panic!("parsed as another command");
        };
        assert_eq!(b.morph.config().unwrap(), MorphConfig::default());
    }

    #[test]
    fn every_morph_flag_reaches_the_config() {
        let cli = Cli::try_parse_from([
            "physmorph",
            "morph",
            "a.json",
            "b.json",
            "--sigma-factor",
            "1.5",
            "--material",
            "steel",
            "--k",
            "2",
            "--dt",
            "0.5",
            "--damping",
            "0.01,0.02",
            "--newmark-alpha",
            "0.3",
            "--newmark-delta",
            "0.55",
            "--modes-fraction",
            "0.667",
            "--cx",
            "0.1",
            "--cv",
            "0.2",
            "--rigid-animate",
            "--match",
            "ordered",
            "--skip-low",
            "4",
            "--modes",
            "20",
            "--stop-total",
            "100",
            "--stop-mean",
            "none",
            "--equilibrium",
            "0.5",
            "--max-steps",
            "30",
            "--divergence-steps",
            "7",
            "--implicit-loads",
            "--loads",
            "nodal",
            "--rigid-modes",
            "element",
            "--no-settle",
            "--no-self-contact",
            "--unmatched",
            "paper",
        ])
        .unwrap();
        let Command::Morph(m) = cli.command else {
            panic!("parsed as another command");
        };
        let c = m.morph.config().unwrap();
        let expected = MorphConfig {
            sigma: Sigma::Factor(1.5),
            material: Material::preset("steel").unwrap(),
            k: 2.0,
            dt: 0.5,
            damping: [0.01, 0.02],
            newmark: Newmark::new(0.3, 0.55).unwrap(),
            modes_fraction: 0.667,
            cx: 0.1,
            cv: 0.2,
            rigid: RigidMode::Animate,
            matching: MatchParams {
                method: Method::Ordered,
                skip_low: 4,
                count: Some(20),
            },
            stop_total: Some(100.0),
            stop_mean: None,
            equilibrium: 0.5,
            max_steps: 30,
            divergence_steps: 7,
            implicit_loads: true,
            loads: Loads::Nodal,
            rigid_modes: RigidModes::Element,
            settle: false,
            self_contact: false,
            unmatched: Unmatched::Paper,
        };
        assert_eq!(c, expected);
        let literal = Cli::try_parse_from([
            "physmorph",
            "morph",
            "a.json",
            "b.json",
            "--preset",
            "paper-literal",
        ])
        .unwrap();
        let Command::Morph(m) = literal.command else {
            panic!("parsed as another command");
        };
        let c = m.morph.config().unwrap();
        assert_eq!(
            (
                c.loads,
                c.rigid_modes,
                c.settle,
                c.self_contact,
                c.implicit_loads,
                c.unmatched,
                c.rigid
            ),
            (
                Loads::Nodal,
                RigidModes::Element,
                false,
                false,
                false,
                Unmatched::Paper,
                RigidMode::None
            )
        );
        // Without a flag the rigid part is animated apart, the core's default.
        let plain = Cli::try_parse_from(["physmorph", "morph", "a.json", "b.json"]).unwrap();
        let Command::Morph(m) = plain.command else {
            panic!("parsed as another command");
        };
        assert_eq!(m.morph.config().unwrap().rigid, RigidMode::Animate);
        let bad = Cli::try_parse_from([
            "physmorph",
            "morph",
            "a.json",
            "b.json",
            "--newmark-alpha",
            "0.1",
        ])
        .unwrap();
        let Command::Morph(m) = bad.command else {
            panic!("parsed as another command");
        };
        assert_eq!(m.morph.config().unwrap_err().code(), 2);
    }

    #[test]
    fn values_are_parsed_and_checked() {
        assert_eq!(
            parse_object("12.5, 40").unwrap(),
            ObjectPick::At(Point::new(12.5, 40.0))
        );
        assert_eq!(parse_object("Largest").unwrap(), ObjectPick::Largest);
        assert!(parse_object("12").is_err());
        assert!(bounded(schema::DT)("0").is_err());
        assert!(bounded(schema::DT)("nan").is_err());
        assert_eq!(bounded(schema::K)("2000"), Ok(2000.0));
        assert_eq!(count(schema::MAX_STEPS_PARAM)("10000"), Ok(10000));
        assert!(count(schema::MAX_STEPS_PARAM)("10001").is_err());
        assert!(count(schema::MAX_STEPS_PARAM)("2.5").is_err());
        assert!(parse_blur("-1").is_err());
        assert_eq!(parse_tolerance("12.5").unwrap(), 12.5);
        for bad in ["-1", "nan", "inf", "261"] {
            assert!(parse_tolerance(bad).is_err(), "{bad}");
        }
        assert!(parse_point("3").is_err());
        assert_eq!(parse_material("steel").unwrap().name, "steel");
        assert_eq!(parse_material("1e9,0.3,1000").unwrap().name, "custom");
        assert!(parse_material("unobtainium").is_err());
        assert_eq!(parse_size("320x200").unwrap(), (320, 200));
        assert!(parse_size("8x8").is_err());
        assert_eq!(limit(schema::STOP_MEAN)("none").unwrap(), Limit(None));
        assert_eq!(parse_damping("0.005,0.03").unwrap(), Damping([0.005, 0.03]));
        assert!(parse_damping("0.005").is_err());
        assert!(bounded(schema::MODES_FRACTION)("1.5").is_err());
        assert_eq!(
            parse_match_source("m.json").unwrap(),
            MatchSource::File(PathBuf::from("m.json"))
        );
        for bad in [
            vec!["physmorph", "contour", "x.png", "--nodes", "2"],
            vec![
                "physmorph",
                "contour",
                "x.png",
                "--threshold",
                "9",
                "--otsu",
            ],
            vec!["physmorph", "contour", "x.png", "--pick", "3,4", "--otsu"],
            vec![
                "physmorph",
                "contour",
                "x.png",
                "--pick",
                "3,4",
                "--threshold",
                "9",
            ],
            vec![
                "physmorph",
                "contour",
                "x.png",
                "--pick",
                "3,4",
                "--object",
                "1,2",
            ],
            vec!["physmorph", "contour", "x.png", "--pick", "3,4", "--invert"],
            vec!["physmorph", "contour", "x.png", "--tolerance", "9"],
            vec![
                "physmorph",
                "modes",
                "s.json",
                "--sigma",
                "3",
                "--sigma-factor",
                "1",
            ],
        ] {
            assert!(Cli::try_parse_from(&bad).is_err(), "{bad:?}");
        }
    }
}
