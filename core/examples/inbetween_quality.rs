//! Scores the in-betweens (issue #11, [`physmorph::quality`]) of physmorph in each rigid mode
//! against a node-wise linear blend on the same matches, on generated pairs turned by 0° to 90°
//! on top of the deformations of [`physmorph::synth`]; `scripts/bench_flubber.mjs` adds the
//! npm package flubber on the same shapes and prints the one table of all of them.
//!
//! ```text
//! cargo run --release -p physmorph --example inbetween_quality -- \
//!     [pairs=N] [seed=S] [severity=mild|moderate] [out=FILE]
//! (cd scripts && npm ci) && node scripts/bench_flubber.mjs [FILE]
//! ```
//!
//! For every angle θ in 0°, 15°, …, 90° it makes N pairs (default 6) from seed S (default 1),
//! turns B about its centroid so that the whole turn from A to B is θ (alternately
//! counter-clockwise and clockwise), and matches each node of A to its true partner (the first
//! node of A for each node of B, as the tests do), so that matching plays no part. Then:
//!
//! - physmorph with the default parameters and `rigid` none, remove (`--rigid`), animate
//!   (`--rigid-animate`); measured on the recorded steps, progress by path travelled;
//! - the blend (1 − t) a_i + t T_i of every node towards its target T_i (method.md §5: the
//!   partner, or the neighbourhood rule for the few unmatched nodes), at t = 0, 1/20, …, 1.
//!
//! It prints, per angle, the range of the half-way area ratio (module docs of
//! `physmorph::quality`), the number of pairs whose simple ends are joined by an in-between
//! that crosses itself, and the worst edge-length distortion; and writes FILE (default
//! `target/inbetween_quality.json`) with the shapes and every measure, which the flubber
//! script reads. "remove" starts from A aligned on B, so its ends are those of the non-rigid
//! part only, and when that part is already within the approach threshold its morph has no
//! in-between (step 0 only, ratio 1 by definition). θ is the turn applied to the pair; the one
//! estimated from the matches differs by what the strain adds (a few degrees).

use physmorph::dynamics::{Targets, Unmatched};
use physmorph::matching::Matches;
use physmorph::morph::{morph, MorphConfig, RigidMode};
use physmorph::quality::{linear_blend, Quality};
use physmorph::rigid::Similarity;
use physmorph::synth::{pair, Pair, PairSpec, Severity};
use physmorph::{Point, Shape};
use serde::Serialize;
use serde_json::Value;

const ANGLES: [f64; 7] = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0];
const METHODS: [&str; 4] = ["none", "remove", "animate", "blend"];
/// States of the linear blend (t = n / BLEND_STATES).
const BLEND_STATES: usize = 20;

#[derive(Serialize)]
struct Row {
    angle_deg: f64,
    seed: u64,
    a: Vec<Point>,
    b: Vec<Point>,
    steps: Vec<usize>,
    quality: Vec<Quality>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut count = 6;
    let mut seed = 1u64;
    let mut severity = Severity::Mild;
    let mut out = String::from("target/inbetween_quality.json");
    for arg in std::env::args().skip(1) {
        let (key, value) = arg.split_once('=').ok_or("arguments are key=value")?;
        match key {
            "pairs" => count = value.parse()?,
            "seed" => seed = value.parse()?,
            "severity" => severity = serde_json::from_value(Value::String(value.into()))?,
            "out" => out = value.into(),
            _ => return Err(format!("unknown argument {key}").into()),
        }
    }
    let spec = PairSpec {
        severity,
        ..PairSpec::default()
    };
    let mut rows = Vec::new();
    for (k, &angle) in ANGLES.iter().enumerate() {
        for i in 0..count {
            let s = seed + 1000 * k as u64 + i as u64;
            let sense = if i % 2 == 0 { 1.0 } else { -1.0 };
            let p = turned_to(&pair(s, &spec), sense * angle);
            rows.push(score(&p, sense * angle, s)?);
        }
    }
    print_table(&rows);
    std::fs::write(
        &out,
        serde_json::to_string(&serde_json::json!({
            "format": "physmorph-inbetween-bench/1",
            "methods": METHODS,
            "pairs": rows,
        }))?,
    )?;
    println!("shapes and measures written to {out}");
    Ok(())
}

/// The pair with B turned about its centroid so that the whole turn A → B is `degrees`.
fn turned_to(p: &Pair, degrees: f64) -> Pair {
    let c = p.b.centroid();
    let turn = Similarity {
        angle_rad: degrees.to_radians() - p.similarity.angle_rad,
        scale: 1.0,
        translation: Point::default(),
    };
    let nodes = p.b.nodes.iter().map(|&q| turn.apply(q - c) + c).collect();
    Pair {
        b: Shape::new(nodes).expect("a turned shape stays valid"),
        ..p.clone()
    }
}

fn score(p: &Pair, angle_deg: f64, seed: u64) -> Result<Row, Box<dyn std::error::Error>> {
    let pairs = p.one_to_one_truth();
    let matches = Matches::given(pairs.clone(), p.a.len(), p.b.len())?;
    let mut quality = Vec::new();
    let mut steps = Vec::new();
    for rigid in [RigidMode::None, RigidMode::Remove, RigidMode::Animate] {
        let config = MorphConfig {
            rigid,
            ..MorphConfig::default()
        };
        let r = morph(&p.a, &p.b, Some(&matches), &config)?;
        steps.push(r.steps.len() - 1);
        quality.push(r.quality.ok_or("a morph without quality")?);
    }
    // The truth is given: the morph keeps it, and so does the blend.
    let targets = Targets::new(&p.a, &p.b, &pairs, Unmatched::default(), false)?;
    let (states, t) = linear_blend(&p.a.nodes, &targets.points, BLEND_STATES);
    quality.push(Quality::of_trajectory(&states, &t, true).ok_or("blend states disagree")?);
    steps.push(BLEND_STATES);
    Ok(Row {
        angle_deg,
        seed,
        a: p.a.nodes.clone(),
        b: p.b.nodes.clone(),
        steps,
        quality,
    })
}

fn print_table(rows: &[Row]) {
    println!(
        "half-way area / mean end area (min–max), pairs folding (simple ends, an in-between \
         crossing itself), worst edge-length distortion; {} pairs per |angle|",
        rows.iter().filter(|r| r.angle_deg == 0.0).count()
    );
    print!("{:>5}", "angle");
    for m in METHODS {
        print!(" | {m:^27}");
    }
    println!();
    for &angle in &ANGLES {
        let group: Vec<&Row> = rows.iter().filter(|r| r.angle_deg.abs() == angle).collect();
        print!("{:>4}°", angle);
        for k in 0..METHODS.len() {
            let q: Vec<&Quality> = group.iter().map(|r| &r.quality[k]).collect();
            let lo = q
                .iter()
                .map(|q| q.halfway_area_ratio)
                .fold(f64::INFINITY, f64::min);
            let hi = q.iter().map(|q| q.halfway_area_ratio).fold(0.0, f64::max);
            let folds = q
                .iter()
                .filter(|q| q.ends_simple && q.first_self_intersection.is_some())
                .count();
            let edge = q.iter().map(|q| q.edge_distortion_max).fold(0.0, f64::max);
            print!(" | {lo:.3}–{hi:.3} {folds:>2} fold {edge:>5.2}");
        }
        println!();
    }
}
