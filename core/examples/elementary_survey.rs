//! Elementary moves with the default parameters (issue #19): translations, uniform scalings
//! about the centre and turns, on polygons with corners and on smooth shapes, at several
//! sizes, node i of A matched to node i of B (so that matching plays no part).
//!
//! ```text
//! cargo run --release -p physmorph --example elementary_survey -- [key=value ...]
//! ```
//!
//! Keys: `loads=consistent|nodal`, `rigid_modes=exact|element`, `implicit=true|false`,
//! `k=K`. For every case it prints the steps, the stop criterion and the worst shape error of
//! an in-between: the RMS distance of its nodes from the start's shape moved by the best
//! similarity, over the start's RMS radius. A summary line counts the cases arriving within
//! 30 steps with every in-between within 1 %.

use physmorph::examples::{ellipse, flower, polar};
use physmorph::matching::Matches;
use physmorph::morph::{morph, MorphConfig};
use physmorph::rigid::{estimate, Similarity};
use physmorph::{Point, Shape};

fn square(c: Point, half: f64, per_side: usize) -> Vec<Point> {
    let corners = [(-1.0, -1.0), (-1.0, 1.0), (1.0, 1.0), (1.0, -1.0)];
    let mut out = Vec::new();
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        for s in 0..per_side {
            let t = s as f64 / per_side as f64;
            out.push(Point::new(
                c.x + half * (a.0 + (b.0 - a.0) * t),
                c.y + half * (a.1 + (b.1 - a.1) * t),
            ));
        }
    }
    out
}

fn shapes(size: f64) -> Vec<(&'static str, Shape)> {
    let c = Point::new(4.0 * size, 4.0 * size);
    let ccw = |n: Vec<Point>| Shape::new(n).unwrap().to_counter_clockwise();
    vec![
        ("square40", ccw(square(c, size, 10))),
        ("triangle", {
            let mut n = Vec::new();
            let v: Vec<Point> = (0..3)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / 3.0;
                    Point::new(c.x + size * a.cos(), c.y + size * a.sin())
                })
                .collect();
            for k in 0..3 {
                for s in 0..16 {
                    n.push(v[k].lerp(v[(k + 1) % 3], s as f64 / 16.0));
                }
            }
            ccw(n)
        }),
        ("ellipse", ccw(ellipse(c, size, 0.6 * size, 0.3, 60))),
        (
            "blob",
            ccw(polar(c, 60, |t| {
                size * (1.0 + 0.15 * (2.0 * t).cos() + 0.1 * (3.0 * t + 1.0).sin())
            })),
        ),
        ("flower", ccw(flower(c, size, 5, 0.25, 80))),
    ]
}

fn moved(shape: &Shape, s: Similarity) -> Shape {
    Shape::new(shape.nodes.iter().map(|&p| s.apply(p)).collect()).unwrap()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut config = MorphConfig::default();
    for arg in std::env::args().skip(1) {
        let (key, value) = arg.split_once('=').ok_or("arguments are key=value")?;
        let v = serde_json::Value::String(value.into());
        match key {
            "loads" => config.loads = serde_json::from_value(v)?,
            "rigid_modes" => config.rigid_modes = serde_json::from_value(v)?,
            "implicit" => config.implicit_loads = value.parse()?,
            "k" => config.k = value.parse()?,
            _ => return Err(format!("unknown argument {key}").into()),
        }
    }
    let (mut total, mut good) = (0, 0);
    println!(
        "{:<9} {:>5} {:<22} {:>5} {:<10} {:>8} {:>8}",
        "shape", "size", "move", "steps", "stop", "shape%", "mean px"
    );
    for size in [30.0, 100.0, 300.0] {
        for (name, a) in shapes(size) {
            let c = a.centroid();
            let mut moves: Vec<(String, Similarity)> = Vec::new();
            for (dx, dy) in [(1.0, 0.0), (0.0, -1.0), (-3.0, 2.0), (2.0, 2.0)] {
                moves.push((
                    format!("shift {dx},{dy} sizes"),
                    Similarity {
                        angle_rad: 0.0,
                        scale: 1.0,
                        translation: Point::new(dx * 2.0 * size, dy * 2.0 * size),
                    },
                ));
            }
            for f in [0.5, 0.8, 1.5, 2.0] {
                moves.push((format!("scale {f}"), about(c, 0.0, f)));
            }
            for deg in [-30.0, -10.0, 15.0, 30.0] {
                moves.push((format!("turn {deg}°"), about(c, f64::to_radians(deg), 1.0)));
            }
            for (label, s) in moves {
                let b = moved(&a, s);
                let pairs: Vec<(usize, usize)> = (0..a.len()).map(|i| (i, i)).collect();
                let m = Matches::given(pairs, a.len(), b.len())?;
                let r = morph(&a, &b, Some(&m), &config)?;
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
                    "{name:<9} {size:>5} {label:<22} {steps:>5} {:<10} {:>8.3} {:>8.2}{}",
                    format!("{:?}", r.stop),
                    100.0 * worst,
                    last,
                    if ok { "" } else { "  <-" }
                );
            }
        }
    }
    println!("arrive ≤ 30 steps with every in-between within 1 %: {good} of {total}");
    Ok(())
}

/// The similarity turning by `angle` and scaling by `scale` about `c`.
fn about(c: Point, angle: f64, scale: f64) -> Similarity {
    let s = Similarity {
        angle_rad: angle,
        scale,
        translation: Point::default(),
    };
    let moved = s.apply(c);
    Similarity {
        translation: c - moved,
        ..s
    }
}

/// RMS distance of `nodes` from `start` moved by the best similarity, over the RMS radius of
/// `start`.
fn shape_error(start: &[Point], nodes: &[Point]) -> f64 {
    let s = estimate(start, nodes).expect("a similarity");
    let c = physmorph::geometry::centroid(nodes);
    let radius = (nodes.iter().map(|p| (*p - c).norm2()).sum::<f64>() / nodes.len() as f64).sqrt();
    s.rms_error(start, nodes) / radius
}
