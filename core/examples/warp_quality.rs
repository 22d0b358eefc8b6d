//! Measures the image morph (issue #21, method.md §9) on generated pairs: white objects on
//! black, 512×512, each pair's shapes filled with tiny-skia and morphed with the defaults.
//!
//! ```text
//! cargo run --release -p physmorph --example warp_quality > docs/bench/warp_quality.txt
//! cargo run --release -p physmorph --example warp_quality -- outlines
//! cargo run --release -p physmorph --example warp_quality -- traced
//! ```
//!
//! With `outlines`, the pairs are instead all 56 ordered pairs of the eight different objects
//! of [`physmorph::synth::outlines`] (block letters, cardioid, blob, superellipse, star; the
//! different-object survey's), scaled by 1.2 about the canvas' centre, and the last lines
//! count the pairs that meet each of issue #21's targets: grey ≤ 2 %, IoU ≥ 0.97, far ≤
//! 0.5 %, first and last frame within 2 levels; and those whose grey is within 0.5 % of the
//! in-between polygon's own (`grey_t`), for the objects whose anti-aliased edge alone is near
//! or over 2 % of their area. With `moves`, each of those outlines at 0.8 of
//! its size is instead moved by 1.2 of its RMS radius, scaled to 1.2, turned by 25°, or all
//! three at once (1.1, −20°, moved diagonally): the elementary moves of issue #19, as images.
//! With `traced`, the 56 pairs of `outlines` are drawn from those outlines at 600 nodes and
//! each image is traced back to its 60 nodes by the contour tracer, as the CLI and the page
//! do with a user's images ([`physmorph::contour::from_rgba`]): the morph then runs between
//! the traced contours, the images are mapped from the traced outlines between the nodes
//! ([`physmorph::morph::MorphResult::image_morph_along`]), and the frames are scored against
//! the drawn images.
//! With `WARP_DUMP=DIR` in the environment,
//! each pair's middle frame is written to DIR/PAIR.png, to look at.
//!
//! Per pair, at the step nearest to t = ½ ([`physmorph::warp::score`]): the grey pixels as a
//! share of the in-between's area (`grey`; for scale, `grey_a` is image A's own anti-aliased
//! edge and `grey_t` the in-between polygon's own, filled as A was: the least a frame showing
//! that outline can have, the edge's partly covered pixels), the IoU of the frame's object
//! with the filled in-between polygon, and the share of the frame's pixels far (> 6 px) from
//! every object that differ from the background (`far`). Then the mean level difference of
//! the first frame from A and of the last from B, the folds (pixels where the backward map's
//! Jacobian is not positive) summed over all frames, and the milliseconds per warped frame.

use physmorph::contour::{from_rgba, ContourParams};
use physmorph::examples::{ellipse, flower, polar, rounded_square};
use physmorph::morph::{morph, MorphConfig};
use physmorph::warp::score::{filled_polygon, mean_level_difference, score};
use physmorph::warp::WarpOptions;
use physmorph::{Normalization, Point, Shape};
use std::time::Instant;

const SIDE: u32 = 512;
const NODES: usize = 60;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let c = Point::new(256.0, 256.0);
    let traced = std::env::args().any(|a| a == "traced");
    let outlines = traced || std::env::args().any(|a| a == "outlines");
    let moves = std::env::args().any(|a| a == "moves");
    let pairs: Vec<(String, Vec<Point>, Vec<Point>)> = if moves {
        let shapes = physmorph::synth::outlines(NODES);
        let mut pairs = Vec::new();
        for (name, s) in &shapes {
            let centre = physmorph::geometry::centroid(&s.nodes);
            let size = Normalization::of(&s.nodes).scale;
            let about = |p: Point, k: f64, turn: f64| {
                let d = (p - centre) * k;
                let (sn, cs) = turn.to_radians().sin_cos();
                Point::new(d.x * cs - d.y * sn, d.x * sn + d.y * cs)
            };
            let start: Vec<Point> = s
                .nodes
                .iter()
                .map(|&p| c + about(p, 0.8, 0.0) + Point::new(-size * 0.6, 0.0))
                .collect();
            for (what, k, turn, shift) in [
                ("moved", 0.8, 0.0, Point::new(size * 1.2, 0.0)),
                ("scaled", 1.2, 0.0, Point::new(0.0, 0.0)),
                ("turned", 0.8, 25.0, Point::new(0.0, 0.0)),
                ("all", 1.1, -20.0, Point::new(size * 1.0, size * 0.4)),
            ] {
                let end = s
                    .nodes
                    .iter()
                    .map(|&p| c + about(p, k, turn) + Point::new(-size * 0.6, 0.0) + shift)
                    .collect();
                pairs.push((format!("{name}-{what}"), start.clone(), end));
            }
        }
        pairs
    } else if outlines {
        let shapes = physmorph::synth::outlines(if traced { 10 * NODES } else { NODES });
        let placed = |s: &Shape| -> Vec<Point> {
            s.nodes
                .iter()
                .map(|&p| c + (p - Point::new(200.0, 200.0)) * 1.2)
                .collect()
        };
        let mut pairs = Vec::new();
        for (na, a) in &shapes {
            for (nb, b) in &shapes {
                if na != nb {
                    pairs.push((format!("{na}-to-{nb}"), placed(a), placed(b)));
                }
            }
        }
        pairs
    } else {
        vec![
            (
                "blob-to-cardioid".into(),
                polar(c, NODES, |t| {
                    140.0 * (1.0 + 0.1 * (2.0 * t).cos() + 0.05 * (3.0 * t).sin())
                }),
                polar(Point::new(200.0, 256.0), NODES, |t| {
                    100.0 * (1.0 + 0.8 * t.cos())
                }),
            ),
            (
                "ellipse-to-flower".into(),
                ellipse(c, 170.0, 100.0, 0.0, NODES),
                flower(c, 140.0, 5, 0.25, NODES),
            ),
            (
                "circle-to-moved-ellipse".into(),
                ellipse(Point::new(220.0, 240.0), 110.0, 110.0, 0.0, NODES),
                ellipse(Point::new(290.0, 270.0), 150.0, 80.0, 0.3, NODES),
            ),
            (
                "square-to-deep-flower".into(),
                rounded_square(c, 130.0, NODES),
                flower(c, 150.0, 4, 0.4, NODES),
            ),
        ]
    };
    println!(
        "{:<24} {:>5} {:>4} {:>5} {:>7} {:>7} {:>7} {:>6} {:>8} {:>7} {:>7} {:>6} {:>8}",
        "pair",
        "steps",
        "mid",
        "t",
        "grey_a%",
        "grey_t%",
        "grey%",
        "iou",
        "far%",
        "first",
        "last",
        "folds",
        "ms/frame"
    );
    let mut met = [0usize; 5];
    let total = pairs.len();
    for (name, a, b) in pairs {
        let (ia, ib) = (
            filled_polygon(&a, SIDE, SIDE)?,
            filled_polygon(&b, SIDE, SIDE)?,
        );
        let (a, b, outlines) = if traced {
            let params = ContourParams {
                nodes: NODES,
                ..ContourParams::default()
            };
            let trace = |image: &tiny_skia::Pixmap| from_rgba(image.data(), SIDE, SIDE, &params);
            let (ta, tb) = (trace(&ia)?, trace(&ib)?);
            (ta.shape, tb.shape, Some((ta.outline, tb.outline)))
        } else {
            (Shape::new(a)?, Shape::new(b)?, None)
        };
        let result = morph(&a, &b, None, &MorphConfig::default())?;
        let images = result.image_morph_along(
            ia.as_ref(),
            outlines.as_ref().map(|o| o.0.as_slice()),
            ib.as_ref(),
            outlines.as_ref().map(|o| o.1.as_slice()),
            WarpOptions::default(),
        )?;
        let count = result.steps.len();
        let mid = (count - 1) / 2 + (count - 1) % 2;
        let t = mid as f64 / (count - 1).max(1) as f64;
        let start = Instant::now();
        let mut frames = Vec::with_capacity(count);
        for k in 0..count {
            frames.push(result.warped_frame(&images, k)?);
        }
        let ms = start.elapsed().as_secs_f64() * 1e3 / count as f64;
        let folds: usize = (0..count)
            .map(|k| images.folds(&result.steps[k].nodes, k as f64 / (count - 1).max(1) as f64))
            .sum::<Result<usize, _>>()?;
        let between = &result.steps[mid].nodes;
        let s = score(&frames[mid], &ia, &ib, between)?;
        if let Ok(dir) = std::env::var("WARP_DUMP") {
            frames[mid].save_png(format!("{dir}/{name}.png"))?;
        }
        let own = score(&ia, &ia, &ia, &a.nodes)?;
        let (first, last) = (
            mean_level_difference(&frames[0], &ia),
            mean_level_difference(&frames[count - 1], &ib),
        );
        let ideal = filled_polygon(between, SIDE, SIDE)?;
        let own_t = score(&ideal, &ideal, &ideal, between)?;
        println!(
            "{:<24} {:>5} {:>4} {:>5.2} {:>7.2} {:>7.2} {:>7.2} {:>6.3} {:>8.3} {:>7.2} {:>7.2} {:>6} {:>8.1}",
            name,
            count,
            mid,
            t,
            100.0 * own.grey,
            100.0 * own_t.grey,
            100.0 * s.grey,
            s.iou,
            100.0 * s.far,
            first,
            last,
            folds,
            ms
        );
        for (k, ok) in [
            s.grey <= 0.02,
            s.iou >= 0.97,
            s.far <= 0.005,
            first <= 2.0 && last <= 2.0,
            s.grey <= own_t.grey + 0.005,
        ]
        .into_iter()
        .enumerate()
        {
            met[k] += usize::from(ok);
        }
    }
    if outlines || moves {
        println!(
            "of {total} pairs: grey <= 2 % {}, IoU >= 0.97 {}, far <= 0.5 % {}, ends within 2 levels {}, grey within 0.5 % of the in-between's own {}",
            met[0], met[1], met[2], met[3], met[4]
        );
    }
    Ok(())
}
