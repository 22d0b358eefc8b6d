//! `physmorph bench`: the time each stage of the pipeline takes at growing node counts, as a
//! table or as physmorph-bench/1 JSON (shared/cli.md).
//!
//! At each node count m, each stage is timed alone on inputs prepared beforehand, and
//! repeated; the median, least and greatest time are reported. Speed figures come from here,
//! never from timed tests (GUIDE.md). The stages:
//!
//! - `contour`: decode a 512×512 PNG of a five-petal flower and trace it to m nodes;
//! - `element`: the model of the m-node circle of the `circle-to-ellipse` example (G, its
//!   factor, M and K, method.md §1);
//! - `modal_solve`: its 2m modes (K Φ = M Φ Ω);
//! - `matching`: modal matching against the example's ellipse at m nodes, modes known
//!   (eq. 6-9);
//! - `integration`: the dynamics of the morph of the circle into the ellipse as the morph
//!   runs it ([`physmorph::morph::integrate`]: every step with its strain energy, loads and
//!   distances, the settling phase and self-contact included), model and modes prepared;
//! - `render`: that morph's frames at 640×480 and their GIF;
//! - `warp`: the warped, cross-dissolved 400×400 images of every step (method.md §9);
//! - `pipeline`: what `physmorph morph A.png B.png --gif F` computes from the two 400×400
//!   images: contours, models, modes, matching, morph and GIF.

use crate::args::{BenchCommand, PictureArgs};
use crate::failure::Failure;
use crate::progress::Progress;
use crate::{output, pictures};
use physmorph::contour::{self, ContourParams};
use physmorph::examples;
use physmorph::fem::{Model, ModelParams};
use physmorph::io::image::DecodeLimits;
use physmorph::matching;
use physmorph::modal::Modes;
use physmorph::morph::{self, MorphConfig};
use physmorph::render::ColorMode;
use physmorph::{geometry, Point, Shape};
use serde::Serialize;
use std::time::Instant;

/// The `format` of the JSON output.
pub const FORMAT: &str = "physmorph-bench/1";

/// The stages timed, in pipeline order.
pub const STAGES: [&str; 8] = [
    "contour",
    "element",
    "modal_solve",
    "matching",
    "integration",
    "render",
    "warp",
    "pipeline",
];

/// Side of the square test image, pixels: its flower's contour is ~1900 px long, room for
/// the largest node count at the tracer's 0.5 px minimum spacing.
const IMAGE_SIDE: u32 = 512;

/// One stage at one node count (an element of `runs`).
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    /// Stage name, one of [`STAGES`].
    pub stage: &'static str,
    /// Nodes m.
    pub nodes: usize,
    /// Degrees of freedom 2m.
    pub dof: usize,
    /// Median time, seconds.
    pub median_s: f64,
    /// Least time, seconds.
    pub min_s: f64,
    /// Greatest time, seconds.
    pub max_s: f64,
    /// Number of timed runs.
    pub repeats: usize,
    /// Steps of the morph drawn or integrated (integration, render, warp).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<usize>,
}

/// What the figures were measured on.
#[derive(Debug, Clone, Serialize)]
pub struct Machine {
    /// Operating system.
    pub os: &'static str,
    /// CPU architecture.
    pub arch: &'static str,
    /// CPU model, when the system says.
    pub cpu: Option<String>,
    /// Logical CPUs available to this process.
    pub cpus: usize,
    /// physmorph's version.
    pub physmorph: &'static str,
    /// "release" or "debug": debug figures say nothing about speed.
    pub profile: &'static str,
}

/// The physmorph-bench/1 document.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Always [`FORMAT`].
    pub format: &'static str,
    /// The machine.
    pub machine: Machine,
    /// One entry per stage and node count.
    pub runs: Vec<Run>,
}

/// Times every stage at every node count and writes the table or the JSON.
pub fn run(cmd: &BenchCommand, quiet: bool) -> Result<(), Failure> {
    let selected: Vec<String> = STAGES
        .iter()
        .filter(|s| cmd.stages.iter().any(|c| c == *s))
        .map(|s| s.to_string())
        .collect();
    let units = (selected.len() * cmd.nodes.len()) as u64;
    let progress = Progress::bar(units, "stages", quiet);
    let image = flower_png()?;
    let mut runs = Vec::new();
    for &m in &cmd.nodes {
        let repeats = cmd.repeats.unwrap_or_else(|| default_repeats(m));
        progress.message(format!("{m} nodes"));
        runs.extend(stages(m, repeats, &selected, &image, &progress)?);
    }
    drop(progress);
    let report = Report {
        format: FORMAT,
        machine: machine(),
        runs,
    };
    let text = if cmd.json {
        physmorph::export::json(&report).map_err(|e| Failure::new(e.to_string()))?
    } else {
        table(&report, &cmd.nodes)
    };
    output::write(cmd.output.as_deref(), text.as_bytes())
}

/// Fewer repeats where one run takes seconds.
fn default_repeats(m: usize) -> usize {
    match m {
        0..=250 => 7,
        251..=600 => 5,
        _ => 3,
    }
}

/// Times the selected stages at one node count; the others run once, untimed, when a later
/// stage needs what they make.
struct Timer<'a> {
    m: usize,
    repeats: usize,
    selected: &'a [String],
    progress: &'a Progress,
    runs: Vec<Run>,
}

impl Timer<'_> {
    /// The value of stage `stage`, timed when it is selected.
    fn stage<T, E: std::fmt::Display>(
        &mut self,
        stage: &'static str,
        steps: Option<usize>,
        f: impl FnMut() -> Result<T, E>,
    ) -> Result<T, Failure> {
        let value = if self.selected.iter().any(|s| s == stage) {
            let (times, value) = time(self.repeats, f);
            self.runs.push(Run {
                steps,
                ..summary(stage, self.m, times)
            });
            self.progress.inc();
            value
        } else {
            let mut f = f;
            f()
        };
        value.map_err(|e| Failure::new(format!("bench at {} nodes, {stage}: {e}", self.m)))
    }

    /// Whether any of `stages` is selected.
    fn any(&self, stages: &[&str]) -> bool {
        self.selected.iter().any(|s| stages.contains(&s.as_str()))
    }
}

/// The runs of the selected stages at `m` nodes.
fn stages(
    m: usize,
    repeats: usize,
    selected: &[String],
    image: &[u8],
    progress: &Progress,
) -> Result<Vec<Run>, Failure> {
    let mut timer = Timer {
        m,
        repeats,
        selected,
        progress,
        runs: Vec::new(),
    };
    let params = ModelParams::default();
    let config = MorphConfig::default();
    let contour = ContourParams {
        nodes: m,
        ..ContourParams::default()
    };
    if timer.any(&["contour"]) {
        timer.stage("contour", None, || {
            contour::shape_file(image, None, &contour, &DecodeLimits::default())
        })?;
    }
    if !timer.any(&STAGES[1..]) {
        return Ok(timer.runs);
    }
    let (a, b) = pair(m).map_err(|e| Failure::new(format!("bench at {m} nodes: {e}")))?;
    let model = timer.stage("element", None, || Model::build(&a, &params))?;
    let modes_a = timer.stage("modal_solve", None, || Modes::of(&model))?;
    let modes_b = Model::build(&b, &params)
        .map_err(physmorph::Error::from)
        .and_then(|model| Modes::of(&model).map_err(physmorph::Error::from))
        .map_err(|e| Failure::new(format!("bench at {m} nodes: {e}")))?;
    let matches = timer.stage("matching", None, || {
        matching::match_modes(&a, &modes_a, &b, &modes_b, &config.matching)
    })?;
    if !timer.any(&STAGES[4..]) {
        return Ok(timer.runs);
    }

    // The morph itself, once, for its number of steps and its trajectory; then its dynamics
    // alone, as the morph runs it, on the model and modes prepared once.
    let prepared = morph::prepare(&a, &b, Some(&matches), &config)
        .map_err(|e| Failure::new(format!("bench at {m} nodes, morph: {e}")))?;
    let result = morph::integrate(&prepared, &config, &mut |_, _| true)
        .map_err(|e| Failure::new(format!("bench at {m} nodes, morph: {e}")))?;
    let steps = Some(result.steps.len() - 1);
    timer.stage("integration", steps, || {
        morph::integrate(&prepared, &config, &mut |_, _| true)
    })?;
    let picture = PictureArgs {
        color: ColorMode::EnergyLocal,
        size: (640, 480),
        delay: 200,
    };
    timer.stage("render", steps, || {
        pictures::frames(&result, &picture).and_then(|f| f.gif(&picture))
    })?;
    let (ia, ib) = (
        shape_image(&a, [40, 90, 200]),
        shape_image(&b, [200, 60, 40]),
    );
    // Warping alone: each frame is dropped once drawn.
    timer.stage("warp", steps, || {
        pictures::warped_frames(&result, (&ia, None), (&ib, None))
            .and_then(|f| f.each(|_, _| Ok(())))
    })?;
    let (pa, pb) = (png(&ia)?, png(&ib)?);
    timer.stage("pipeline", None, || {
        pipeline(&pa, &pb, m, &config, &picture)
    })?;
    Ok(timer.runs)
}

/// What `physmorph morph A.png B.png --gif F` computes: both contours, the matching, the
/// morph and the animation.
fn pipeline(
    a: &[u8],
    b: &[u8],
    m: usize,
    config: &MorphConfig,
    picture: &PictureArgs,
) -> Result<Vec<u8>, Failure> {
    let params = ContourParams {
        nodes: m,
        ..ContourParams::default()
    };
    let trace = |bytes: &[u8]| {
        contour::shape_file(bytes, None, &params, &DecodeLimits::default())
            .map(|f| f.shape)
            .map_err(|e| Failure::new(e.to_string()))
    };
    let (sa, sb) = (trace(a)?, trace(b)?);
    let result = morph::morph(&sa, &sb, None, config).map_err(|e| Failure::new(e.to_string()))?;
    pictures::frames(&result, picture)?.gif(picture)
}

/// A 400×400 picture of a shape: the shape filled in `color` on a light grey gradient.
fn shape_image(shape: &Shape, color: [u8; 3]) -> image::DynamicImage {
    let side = examples::CANVAS as u32;
    let inside = |x: f64, y: f64| geometry::contains(&shape.nodes, Point::new(x, y));
    image::DynamicImage::ImageRgba8(image::RgbaImage::from_fn(side, side, |i, j| {
        let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
        if inside(x, y) {
            image::Rgba([color[0], color[1], color[2], 255])
        } else {
            let g = (200.0 + 40.0 * x / side as f64) as u8;
            image::Rgba([g, g, g, 255])
        }
    }))
}

/// An image as PNG bytes.
fn png(img: &image::DynamicImage) -> Result<Vec<u8>, Failure> {
    let mut bytes = Vec::new();
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| {
        Failure::new(format!(
            "cannot encode a test image: {e} (report this as a bug)"
        ))
    })?;
    Ok(bytes)
}

/// The two shapes of the built-in `circle-to-ellipse` pair at `m` nodes each: a pair the
/// default parameters morph to the approach threshold in 15 or so steps.
fn pair(m: usize) -> Result<(Shape, Shape), physmorph::ShapeError> {
    let c = Point::new(examples::CANVAS / 2.0, examples::CANVAS / 2.0);
    Ok((
        Shape::new(examples::ellipse(c, 110.0, 110.0, 0.0, m))?,
        Shape::new(examples::ellipse(c, 150.0, 80.0, 0.0, m))?,
    ))
}

/// A PNG of a white five-petal flower on black, edges anti-aliased over one pixel.
fn flower_png() -> Result<Vec<u8>, Failure> {
    let side = IMAGE_SIDE as f64;
    let (cx, cy, r) = (side / 2.0, side / 2.0, 0.36 * side);
    let img = image::GrayImage::from_fn(IMAGE_SIDE, IMAGE_SIDE, |i, j| {
        let (x, y) = (i as f64 + 0.5 - cx, j as f64 + 0.5 - cy);
        let edge = r * (1.0 + 0.25 * (5.0 * y.atan2(x)).cos());
        let inside = (edge - x.hypot(y) + 0.5).clamp(0.0, 1.0);
        image::Luma([(255.0 * inside).round() as u8])
    });
    png(&image::DynamicImage::ImageLuma8(img))
}

/// Runs `f` once untimed (warming caches and the allocator), then `repeats` times timed;
/// returns the times in seconds and the last result.
fn time<T>(repeats: usize, mut f: impl FnMut() -> T) -> (Vec<f64>, T) {
    let mut last = f();
    let times = (0..repeats.max(1))
        .map(|_| {
            let start = Instant::now();
            last = f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    (times, last)
}

/// Median, least and greatest of the times of one stage.
fn summary(stage: &'static str, m: usize, mut times: Vec<f64>) -> Run {
    times.sort_by(f64::total_cmp);
    let n = times.len();
    let median = if n % 2 == 1 {
        times[n / 2]
    } else {
        0.5 * (times[n / 2 - 1] + times[n / 2])
    };
    Run {
        stage,
        nodes: m,
        dof: 2 * m,
        median_s: median,
        min_s: times[0],
        max_s: times[n - 1],
        repeats: n,
        steps: None,
    }
}

/// The machine's description.
fn machine() -> Machine {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        });
    Machine {
        os: std::env::consts::OS,
        arch: std::env::consts::ARCH,
        cpu,
        cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
        physmorph: env!("CARGO_PKG_VERSION"),
        profile: if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        },
    }
}

/// Medians as a table: one row per stage, one column per node count.
fn table(report: &Report, nodes: &[usize]) -> String {
    let mut s = String::new();
    let m = &report.machine;
    s.push_str(&format!(
        "physmorph {} bench ({} build), {} {}, {} CPUs{}\n",
        m.physmorph,
        m.profile,
        m.os,
        m.arch,
        m.cpus,
        m.cpu.as_ref().map_or(String::new(), |c| format!(", {c}"))
    ));
    s.push_str("median time per stage (least-greatest), by number of nodes m\n\n");
    s.push_str(&format!("{:<12}", "stage"));
    for &n in nodes {
        s.push_str(&format!("{:>28}", format!("m = {n}")));
    }
    s.push('\n');
    for stage in STAGES {
        if !report.runs.iter().any(|r| r.stage == stage) {
            continue;
        }
        s.push_str(&format!("{stage:<12}"));
        for &n in nodes {
            let text = report
                .runs
                .iter()
                .find(|r| r.stage == stage && r.nodes == n)
                .map_or("-".to_string(), |r| cell(r.median_s, r.min_s, r.max_s));
            s.push_str(&format!("{text:>28}"));
        }
        s.push('\n');
    }
    let steps: Vec<String> = nodes
        .iter()
        .filter_map(|&n| {
            let r = report
                .runs
                .iter()
                .find(|r| r.nodes == n && r.steps.is_some())?;
            Some(format!("{} at m = {n}", r.steps.unwrap_or_default()))
        })
        .collect();
    if !steps.is_empty() {
        s.push_str(&format!(
            "\nsteps of the morph integrated, drawn and warped: {}\n",
            steps.join(", ")
        ));
    }
    if report.machine.profile == "debug" {
        s.push_str("\nThis is a debug build: build with --release for meaningful figures.\n");
    }
    s
}

/// A median and its range in the median's unit, three significant digits:
/// `141 ms (135-148)`.
fn cell(median: f64, min: f64, max: f64) -> String {
    let (scale, unit) = if median >= 1.0 {
        (1.0, "s")
    } else if median >= 1e-3 {
        (1e3, "ms")
    } else {
        (1e6, "µs")
    };
    let v = |x: f64| {
        let x = x * scale;
        let decimals = if x >= 100.0 {
            0
        } else if x >= 10.0 {
            1
        } else {
            2
        };
        format!("{x:.decimals$}")
    };
    format!("{} {unit} ({}-{})", v(median), v(min), v(max))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_takes_the_median_and_extremes() {
        let r = summary("element", 60, vec![3.0, 1.0, 2.0]);
        assert_eq!(
            (r.median_s, r.min_s, r.max_s, r.repeats),
            (2.0, 1.0, 3.0, 3)
        );
        assert_eq!(r.dof, 120);
        let even = summary("element", 60, vec![4.0, 1.0, 2.0, 3.0]);
        assert_eq!(even.median_s, 2.5);
    }

    #[test]
    fn the_test_image_traces_at_the_largest_node_count() {
        let png = flower_png().unwrap();
        let params = ContourParams {
            nodes: 1000,
            ..ContourParams::default()
        };
        let file = contour::shape_file(&png, None, &params, &DecodeLimits::default()).unwrap();
        assert_eq!(file.shape.len(), 1000);
    }

    #[test]
    fn durations_read_well() {
        assert_eq!(cell(2.345, 2.0, 3.5), "2.35 s (2.00-3.50)");
        assert_eq!(cell(0.01234, 0.012, 0.0151), "12.3 ms (12.0-15.1)");
        assert_eq!(cell(0.000_145, 0.000_14, 0.000_2), "145 µs (140-200)");
    }
}
