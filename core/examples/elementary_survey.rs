//! Elementary moves with the default parameters (issue #19): translations, uniform scalings
//! about the centre and turns, on polygons with corners and on smooth shapes, at several
//! sizes, node i of A matched to node i of B (so that matching plays no part).
//!
//! ```text
//! cargo run --release -p physmorph --example elementary_survey -- [key=value ...]
//! ```
//!
//! Keys: `loads=consistent|nodal`, `rigid_modes=exact|element`, `implicit=true|false`,
//! `settle=true|false`, `rigid=none|remove|animate`,
//! `k=K`. For every case it prints the steps, the stop criterion and the worst shape error of
//! an in-between: the RMS distance of its nodes from the start's shape moved by the best
//! similarity, over the start's RMS radius. A summary line counts the cases arriving within
//! 30 steps with every in-between within 1 %.
//!
//! With `matching=modal` the pairs are not given: B's node list starts 7 nodes later, and the
//! default modal matching (`sequence`) has to find the twins; the survey then also counts the
//! cases whose every node is paired with its twin.

use physmorph::matching::Matches;
use physmorph::morph::{morph, MorphConfig};
use physmorph::synth::{elementary_moves, shape_error};
use physmorph::Shape;

/// How far B's node list is started along when the matching has to find the twins.
const RENUMBER: usize = 7;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut config = MorphConfig::default();
    let mut modal = false;
    for arg in std::env::args().skip(1) {
        let (key, value) = arg.split_once('=').ok_or("arguments are key=value")?;
        let v = serde_json::Value::String(value.into());
        match key {
            "loads" => config.loads = serde_json::from_value(v)?,
            "rigid_modes" => config.rigid_modes = serde_json::from_value(v)?,
            "implicit" => config.implicit_loads = value.parse()?,
            "settle" => config.settle = value.parse()?,
            "rigid" => config.rigid = serde_json::from_value(v)?,
            "k" => config.k = value.parse()?,
            "matching" => modal = value == "modal",
            _ => return Err(format!("unknown argument {key}").into()),
        }
    }
    let (mut total, mut good, mut twins) = (0, 0, 0);
    println!(
        "{:<9} {:>5} {:<22} {:>5} {:<10} {:>8} {:>8}",
        "shape", "size", "move", "steps", "stop", "shape%", "mean px"
    );
    for size in [30.0, 100.0, 300.0] {
        for case in elementary_moves(size) {
            let a = &case.a;
            let n = case.b.len();
            let r = if modal {
                let b = Shape::with_closed(
                    (0..n).map(|j| case.b.nodes[(j + RENUMBER) % n]).collect(),
                    case.b.closed,
                )?;
                let r = morph(a, &b, None, &config)?;
                let all = r.matches.pairs.len() == a.len()
                    && r.matches
                        .pairs
                        .iter()
                        .all(|&(i, j)| (j + RENUMBER) % n == i);
                twins += usize::from(all);
                r
            } else {
                let pairs: Vec<(usize, usize)> = (0..a.len()).map(|i| (i, i)).collect();
                let m = Matches::given(pairs, a.len(), n)?;
                morph(a, &case.b, Some(&m), &config)?
            };
            let worst = r
                .steps
                .iter()
                .map(|st| shape_error(&a.nodes, &st.nodes))
                .fold(0.0, f64::max);
            let steps = r.steps.len() - 1;
            let last = r.steps.last().unwrap().mean_distance;
            total += 1;
            let ok = steps <= 30 && worst <= 0.01 && format!("{:?}", r.stop) == "Approach";
            good += usize::from(ok);
            println!(
                "{:<9} {size:>5} {:<22} {steps:>5} {:<10} {:>8.3} {:>8.2}{}",
                case.shape,
                case.motion,
                format!("{:?}", r.stop),
                100.0 * worst,
                last,
                if ok { "" } else { "  <-" }
            );
        }
    }
    println!("arrive ≤ 30 steps with every in-between within 1 %: {good} of {total}");
    if modal {
        println!("every node paired with its twin: {twins} of {total}");
    }
    Ok(())
}
