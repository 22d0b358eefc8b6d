//! Benchmark of the whole morph pipeline (no rendering): modal matching of two shapes, the
//! model and modes of the initial shape, and the Newmark integration to the stop criterion.
//!
//! The pair is the built-in "square-to-flower" (a rounded square into a five-petal flower)
//! sampled at m = 60, 200, 1000 nodes (other counts may be given as arguments), default
//! `MorphConfig`. For each m it prints the median, min and max time of a few runs of
//! `morph(a, b, None, ..)` (the pipeline) and of `morph(a, b, Some(matches), ..)` (without the
//! matching: one model, one modal solve, the integration) and of the pipeline with the rigid
//! part removed first (`rigid: remove`), each with the steps taken and why the morph stopped.
//!
//! Run: `cargo run -p physmorph --release --example bench_morph [-- 60 200 1000]`.

use physmorph::examples;
use physmorph::geometry::{Point, Shape};
use physmorph::morph::{morph, MorphConfig, MorphResult, RigidMode};
use std::time::Instant;

fn time<T>(repeats: usize, mut f: impl FnMut() -> T) -> ([f64; 3], T) {
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats {
        let t0 = Instant::now();
        last = Some(f());
        times.push(t0.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let out = last.expect("at least one repeat");
    (
        [times[times.len() / 2], times[0], times[times.len() - 1]],
        out,
    )
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let given: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse())
        .collect::<Result<_, _>>()?;
    let counts = if given.is_empty() {
        vec![60, 200, 1000]
    } else {
        given
    };
    let config = MorphConfig::default();
    let c = Point::new(200.0, 200.0);
    println!("nodes  stage      median_s   min_s     max_s    repeats  steps  stop");
    for m in counts {
        let a = Shape::new(examples::rounded_square(c, 100.0, m))?;
        let b = Shape::new(examples::flower(c, 110.0, 5, 0.25, m))?;
        let repeats = if m >= 1000 {
            3
        } else if m >= 200 {
            7
        } else {
            21
        };
        let (t, r) = time(repeats, || morph(&a, &b, None, &config));
        let r = r?;
        let row = |stage: &str, t: [f64; 3], r: &MorphResult| -> serde_json::Result<()> {
            let stop = serde_json::to_value(r.stop)?;
            println!(
                "{m:5}  {stage:9} {:9.4} {:9.4} {:9.4} {repeats:6} {:7}  {}",
                t[0],
                t[1],
                t[2],
                r.steps.len() - 1,
                stop.as_str().unwrap_or("?")
            );
            Ok(())
        };
        row("pipeline", t, &r)?;
        let (t, given) = time(repeats, || morph(&a, &b, Some(&r.matches), &config));
        row("no-match", t, &given?)?;
        let remove = MorphConfig {
            rigid: RigidMode::Remove,
            ..config.clone()
        };
        let (t, removed) = time(repeats, || morph(&a, &b, None, &remove));
        row("rigid", t, &removed?)?;
    }
    Ok(())
}
