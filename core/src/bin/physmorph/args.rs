//! The command line's grammar (clap derive): every subcommand, flag and default of
//! shared/cli.md, each documented with its meaning and, for the method's parameters, the
//! paper's equation (method.md).

use clap::builder::TypedValueParser;
use clap::{Args, Parser, Subcommand};
use physmorph::contour::{ContourParams, ObjectPick, Threshold, DEFAULT_NODES, MAX_NODES};
use physmorph::fem::{Material, ModelParams, Sigma, DEFAULT_SIGMA_FACTOR};
use physmorph::matching::{MatchParams, Method, DEFAULT_SKIP_LOW};
use physmorph::Point;
use std::path::PathBuf;

/// Physics-based morphing of image-represented objects.
///
/// Each object's contour becomes a virtual elastic body (Sclaroff's Gaussian finite element);
/// the nodes of two bodies are matched through their vibration modes, and loads pull the first
/// body into the second under Newmark integration of M Ü + C U̇ + K U = R. Equation numbers
/// (eq. N) are those of Pinho and Tavares, "Morphing of Image Represented Objects Using a
/// Physical Methodology".
///
/// SHAPE, A and B are an image file (PNG, JPEG, GIF, BMP, WebP: its contour is traced first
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
    /// List the built-in example pairs, or write one of their shapes.
    Examples(ExamplesCommand),
}

/// How an image becomes a shape (method.md §0, issue #6). Applies to every image input.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Contour of image inputs")]
pub struct ContourArgs {
    /// Number of nodes the contour is resampled to, evenly spaced, counter-clockwise.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_NODES,
          value_parser = clap::value_parser!(u32).range(3..=MAX_NODES as i64).map(|n| n as usize))]
    pub nodes: usize,

    /// Grey level 0-255 separating object from background (instead of Otsu's).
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
}

impl ContourArgs {
    /// The tracer's parameters.
    pub fn params(&self) -> ContourParams {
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
        }
    }
}

/// The finite-element model of a shape (method.md §1).
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Model")]
pub struct ModelArgs {
    /// Gaussian width σ of the element (eq. 1) as a multiple of the mean distance between
    /// neighbouring nodes.
    #[arg(long, value_name = "F", default_value_t = DEFAULT_SIGMA_FACTOR, value_parser = positive)]
    pub sigma_factor: f64,

    /// Gaussian width σ (eq. 1) in pixels, instead of --sigma-factor.
    #[arg(long, value_name = "PX", conflicts_with = "sigma_factor", value_parser = positive)]
    pub sigma: Option<f64>,

    /// Virtual material: polyethylene (the paper's), rubber, aluminium, steel, or `E,nu,rho`
    /// in SI units (Pa, -, kg/m³). Enters K through E and ν (eq. 14) and M through ρ.
    #[arg(long, value_name = "NAME", default_value = "polyethylene", value_parser = parse_material)]
    pub material: Material,
}

impl ModelArgs {
    /// The model's parameters.
    pub fn params(&self) -> ModelParams {
        ModelParams {
            sigma: self
                .sigma
                .map_or(Sigma::Factor(self.sigma_factor), Sigma::Absolute),
            material: self.material.clone(),
        }
    }
}

/// `physmorph contour`.
#[derive(Debug, Args)]
pub struct ContourCommand {
    /// The image (PNG, JPEG, GIF, BMP or WebP).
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

    /// Also write the mass and stiffness matrices M and K (eq. 14), 2m rows each.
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
    #[arg(long, value_name = "S", default_value_t = DEFAULT_SKIP_LOW)]
    pub skip_low: usize,

    /// Modes kept in the signatures after the skipped ones (eq. 8) [default: a quarter of
    /// min(2m, 2n)].
    #[arg(long, value_name = "C", value_parser = clap::value_parser!(u32).range(1..).map(|n| n as usize))]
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

    /// Criterion on the affinity matrix Z (eq. 9): `mutual` (the paper's: Z_ij least in its
    /// row and column), `optimal` (least total Z, one to one) or `ordered` (least total Z
    /// keeping the contour order).
    #[arg(long, value_name = "METHOD", default_value = "mutual", value_parser = parse_method,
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

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v} is not positive (give a number > 0)"))
    }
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
    match s.split_once(',') {
        Some((x, y)) => Ok(ObjectPick::At(Point::new(number(x)?, number(y)?))),
        None => Err("give `largest` or a pixel X,Y on the object".to_string()),
    }
}

fn parse_material(s: &str) -> Result<Material, String> {
    s.parse::<Material>().map_err(|e| e.to_string())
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
        assert_eq!(m.contour.params(), ContourParams::default());
        assert_eq!(m.model.params(), ModelParams::default());
        assert_eq!(m.matching.params(Method::default()), MatchParams::default());
        assert_eq!(m.method, Method::default());
    }

    #[test]
    fn values_are_parsed_and_checked() {
        assert_eq!(
            parse_object("12.5, 40").unwrap(),
            ObjectPick::At(Point::new(12.5, 40.0))
        );
        assert_eq!(parse_object("Largest").unwrap(), ObjectPick::Largest);
        assert!(parse_object("12").is_err());
        assert!(positive("0").is_err());
        assert!(positive("nan").is_err());
        assert!(parse_blur("-1").is_err());
        assert_eq!(parse_material("steel").unwrap().name, "steel");
        assert_eq!(parse_material("1e9,0.3,1000").unwrap().name, "custom");
        assert!(parse_material("unobtainium").is_err());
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
