//! The matching ablation of issue #20: how each matching method does on pairs whose
//! correspondence index order does not give away, and how often the morphs it leads to fold.
//!
//! ```text
//! cargo run --release -p physmorph --example match_survey > docs/bench/match_survey.txt
//! cargo run --release -p physmorph --example match_survey nodes=240
//! ```
//!
//! `nodes=M` puts A at M nodes instead of 60 (a divisor of 3840: 120, 240, 480, …), B at 3/4,
//! 1 and 5/4 of that, and the different-object pairs at M nodes each: the offset search's mode
//! budget (matching/gauge.rs) only binds on bands of more modes than 60-node shapes have.
//!
//! - *Stretched pairs* ([`physmorph::stretch`]): each of the seven outlines at 60 nodes
//!   against itself under an uneven stretch of 20-30 %, resampled at 45, 60 and 75 nodes and
//!   started elsewhere (21 pairs, seeds from 1). "matched" is the share of A's nodes in a
//!   pair, "right" the share of pairs within 0.75 of B's spacing of where A's node lands, both
//!   averaged over the pairs.
//! - *Different-object pairs* ([`physmorph::stretch::DIFFERENT`], 60 nodes each): the morph
//!   with the method's matches and the default configuration, and "fold-free" the share of
//!   pairs none of whose in-betweens crosses itself ([`physmorph::quality`]).
//!
//! The rows: `paper` (eq. 9 in image axes, signs fixed), `contour frame` (eq. 9 on signatures in
//! the contour frame, signs fixed, mutual best), `+ alignment` (clusters of near-degenerate
//! modes aligned: the `mutual` method), `optimal`, `ordered`, `sequence`, and flubber's
//! cyclic-offset method as the anchor: A's node i paired with B at i n / m + s nodes, s the
//! cyclic offset of least Σ |a_i − b|² in pixels, and its morph the node-wise linear blend
//! (as scripts/bench_flubber.mjs and core/examples/inbetween_quality.rs measure flubber).

use physmorph::fem::{Model, ModelParams};
use physmorph::matching::{
    self, criteria, signature::Frame, MatchParams, Matches, Method, ModalShape,
};
use physmorph::modal::Modes;
use physmorph::morph::{morph, MorphConfig};
use physmorph::quality::{linear_blend, Quality};
use physmorph::stretch;
use physmorph::{Point, Shape};

/// The rows of the table.
const ROWS: [&str; 7] = [
    "paper",
    "contour frame",
    "+ alignment",
    "optimal",
    "ordered",
    "sequence",
    "flubber",
];

/// States of flubber's linear blend (t = k / BLEND_STATES).
const BLEND_STATES: usize = 20;

type Pairs = Vec<(usize, usize)>;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // `nodes=M`: A at M nodes (a divisor of 3840), B at 3/4, 1 and 5/4 of it; 60 by default.
    let m: usize = std::env::args()
        .find_map(|a| a.strip_prefix("nodes=").map(str::to_string))
        .map_or(Ok(stretch::NODES_A), |v| v.parse())?;
    let counts = [m * 3 / 4, m, m * 5 / 4];
    let stretched = stretch::stretched_pairs_from(m, &counts, 1);
    if stretched.is_empty() {
        return Err(format!("no stretched pairs with A at {m} nodes (a divisor of 3840)").into());
    }
    let mut scores = vec![Vec::new(); ROWS.len()];
    for p in &stretched {
        let found = every_row(&p.a, &p.b)?;
        for (k, pairs) in found.iter().enumerate() {
            scores[k].push(p.score(pairs));
        }
        let line: Vec<String> = found
            .iter()
            .map(|pairs| {
                let s = p.score(pairs);
                format!("{:>3.0}/{:<3.0}", 100.0 * s.right, 100.0 * s.matched)
            })
            .collect();
        println!(
            "{:<13} n={:<3} g={:.2}  {}",
            p.name,
            p.b.len(),
            p.growth,
            line.join(" ")
        );
    }
    let mut fold_free = vec![0usize; ROWS.len()];
    for (from, to) in stretch::DIFFERENT {
        let a = stretch::outline(from, m).ok_or("unknown outline")?;
        let b = stretch::outline(to, m).ok_or("unknown outline")?;
        let found = every_row(&a, &b)?;
        let mut line = Vec::new();
        for (k, pairs) in found.iter().enumerate() {
            let quality = if ROWS[k] == "flubber" {
                flubber_blend(&a, &b)
            } else {
                let matches = Matches::given(pairs.clone(), a.len(), b.len())?;
                morph(&a, &b, Some(&matches), &MorphConfig::default())?
                    .quality
                    .ok_or("a morph without quality")?
            };
            let folds = quality.ends_simple && quality.first_self_intersection.is_some();
            fold_free[k] += usize::from(!folds);
            line.push(if folds { "fold" } else { "ok" });
        }
        println!("{from:>12} → {to:<12} {}", line.join(" "));
    }
    println!();
    println!(
        "{} stretched pairs (7 outlines × B at {}, {}, {} nodes), {} different-object pairs",
        stretched.len(),
        counts[0],
        counts[1],
        counts[2],
        stretch::DIFFERENT.len()
    );
    println!(
        "{:<14} {:>9} {:>9} {:>10}",
        "method", "matched", "right", "fold-free"
    );
    for (k, row) in ROWS.iter().enumerate() {
        let mean = |f: &dyn Fn(&stretch::Score) -> f64| {
            scores[k].iter().map(f).sum::<f64>() / scores[k].len() as f64
        };
        println!(
            "{row:<14} {:>7.1} % {:>7.1} % {:>6}/{}",
            100.0 * mean(&|s| s.matched),
            100.0 * mean(&|s| s.right),
            fold_free[k],
            stretch::DIFFERENT.len()
        );
    }
    Ok(())
}

/// The pairs of every row of the table, in the order of [`ROWS`].
fn every_row(a: &Shape, b: &Shape) -> Result<Vec<Pairs>, Box<dyn std::error::Error>> {
    let (pa, pb) = matching::common_sigma(a, b, &ModelParams::default());
    let ma = Modes::of(&Model::build(a, &pa)?)?;
    let mb = Modes::of(&Model::build(b, &pb)?)?;
    let (sa, sb) = (ModalShape::new(a, &ma), ModalShape::new(b, &mb));
    let method = |method: Method| -> Result<Pairs, matching::MatchError> {
        let params = MatchParams {
            method,
            ..MatchParams::default()
        };
        let z = matching::modal_affinity(sa, sb, &params)?;
        Ok(criteria::assign(&z, method, true)?.pairs)
    };
    let signs_only = matching::eq_9(sa, sb, &MatchParams::default(), Frame::Contour, 0.0)?;
    Ok(vec![
        method(Method::Paper)?,
        criteria::mutual(&signs_only),
        method(Method::Mutual)?,
        method(Method::Optimal)?,
        method(Method::Ordered)?,
        method(Method::Sequence)?,
        flubber(a, b).0,
    ])
}

/// Flubber's correspondence (module docs): the pairs, nearest node of B for each node of A,
/// and the cyclic offset s in B's nodes.
fn flubber(a: &Shape, b: &Shape) -> (Pairs, f64) {
    let (m, n) = (a.len(), b.len());
    let ratio = n as f64 / m as f64;
    let cost = |s: usize| -> f64 {
        (0..m)
            .map(|i| {
                a.nodes[i]
                    .distance(at(b, i as f64 * ratio + s as f64))
                    .powi(2)
            })
            .sum()
    };
    let s = (0..n)
        .min_by(|&p, &q| cost(p).total_cmp(&cost(q)))
        .unwrap_or(0);
    let pairs = (0..m)
        .map(|i| (i, (i as f64 * ratio + s as f64).round() as usize % n))
        .collect();
    (pairs, s as f64)
}

/// The point of B's closed polyline at fractional node position `f`.
fn at(b: &Shape, f: f64) -> Point {
    let n = b.len();
    let k = f.floor();
    let w = f - k;
    let k = k as usize % n;
    b.nodes[k].lerp(b.nodes[(k + 1) % n], w)
}

/// The quality of flubber's node-wise linear blend from A's nodes to their places on B.
fn flubber_blend(a: &Shape, b: &Shape) -> Quality {
    let (_, s) = flubber(a, b);
    let ratio = b.len() as f64 / a.len() as f64;
    let targets: Vec<Point> = (0..a.len()).map(|i| at(b, i as f64 * ratio + s)).collect();
    let (states, t) = linear_blend(&a.nodes, &targets, BLEND_STATES);
    Quality::of_trajectory(&states, &t, true).expect("blend states of one length")
}
