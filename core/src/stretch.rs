//! Pairs whose correspondence index order does not give away (issue #20): seven outlines
//! (letters drawn as polygons, a blob, a limaçon, a superellipse, a star), each carried through
//! an uneven stretch, and pairs of different outlines.
//!
//! A *stretched pair* is made so: A is the outline sampled at 60 nodes evenly in arc length; B
//! is the same dense outline after a map that scales one side of it about the centroid by
//! 1 + g (g drawn in 20-30 %) and leaves the opposite side as it is, with a smooth step in
//! between (so points do not slide along the contour), resampled evenly along B's own length
//! at `n` nodes with its list started at a random point. Node i of A *lands* where the map
//! takes it on B, and a pair (i, j) is right when B's node j lies within [`RIGHT_WITHIN`] of
//! B's node spacing, along B, of that place. Everything is drawn from a seeded generator.

use crate::geometry::{cumulative_arc, signed_area, Point, Shape};
use crate::synth::{locate, sample};
use std::f64::consts::TAU;

/// Nodes of A in a stretched pair.
pub const NODES_A: usize = 60;
/// A pair is right when B's node lies within this share of B's node spacing of where A's
/// node lands (issue #20's criterion).
pub const RIGHT_WITHIN: f64 = 0.75;
/// Samples of the dense outline: a multiple of [`NODES_A`], so that A's nodes are samples.
const DENSE: usize = 64 * NODES_A;

/// The outlines' names, in the order of [`outline`].
pub const OUTLINES: [&str; 7] = [
    "blob",
    "limacon",
    "superellipse",
    "star",
    "letter-l",
    "letter-t",
    "letter-f",
];

/// The pairs of different outlines the survey morphs (names from [`OUTLINES`]): letters into
/// letters, blob into letters, and the rounded outlines into each other and into letters.
pub const DIFFERENT: [(&str, &str); 12] = [
    ("letter-l", "letter-t"),
    ("letter-t", "letter-f"),
    ("letter-f", "letter-l"),
    ("letter-t", "letter-l"),
    ("blob", "letter-l"),
    ("blob", "letter-t"),
    ("letter-f", "blob"),
    ("star", "limacon"),
    ("superellipse", "star"),
    ("limacon", "letter-f"),
    ("star", "letter-l"),
    ("superellipse", "blob"),
];

/// A stretched pair (module docs).
#[derive(Clone, Debug)]
pub struct Stretched {
    /// The outline's name.
    pub name: &'static str,
    /// Source shape, [`NODES_A`] nodes unless made by [`stretched_from`], pixels.
    pub a: Shape,
    /// Target shape, pixels.
    pub b: Shape,
    /// Where node i of A lands on B, as a fraction of B's length from B's node 0, in [0, 1).
    pub landing: Vec<f64>,
    /// The growth g of the stretched side.
    pub growth: f64,
}

/// How well pairs agree with where A's nodes land.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Score {
    /// Share of the pairs that are right.
    pub right: f64,
    /// Share of A's nodes in a pair.
    pub matched: f64,
}

impl Stretched {
    /// Whether (i, j) is right: B's node j within [`RIGHT_WITHIN`] spacings of where node i
    /// of A lands.
    pub fn is_right(&self, i: usize, j: usize) -> bool {
        let n = self.b.len() as f64;
        let d = (j as f64 / n - self.landing[i]).rem_euclid(1.0);
        d.min(1.0 - d) * n <= RIGHT_WITHIN
    }

    /// The score of `pairs` (node of A, node of B).
    pub fn score(&self, pairs: &[(usize, usize)]) -> Score {
        let right = pairs.iter().filter(|&&(i, j)| self.is_right(i, j)).count();
        let mut seen = vec![false; self.a.len()];
        for &(i, _) in pairs {
            seen[i] = true;
        }
        Score {
            right: right as f64 / pairs.len().max(1) as f64,
            matched: seen.iter().filter(|&&s| s).count() as f64 / self.a.len() as f64,
        }
    }
}

/// Outline `name` of [`OUTLINES`] sampled at `m` nodes evenly in arc length, pixels,
/// counter-clockwise on screen, about (200, 200) with a size of about 100 px.
pub fn outline(name: &str, m: usize) -> Option<Shape> {
    let dense = dense_outline(name)?;
    let arc = cumulative_arc(&dense, true);
    let len = arc[dense.len()];
    let nodes = (0..m)
        .map(|i| sample(&dense, locate(&arc, len * i as f64 / m as f64)))
        .collect();
    Shape::new(nodes).ok()
}

/// The stretched pair of outline `name` with B at `n` nodes, drawn from `seed`; `None` for an
/// unknown name.
pub fn stretched(name: &str, n: usize, seed: u64) -> Option<Stretched> {
    stretched_from(name, NODES_A, n, seed)
}

/// [`stretched`] with A at `m` nodes instead of [`NODES_A`]; `None` for an unknown name or an
/// `m` that does not divide the dense outline's 3840 samples (60, 120, 240, 480, 960, …), whose
/// samples A's nodes are.
pub fn stretched_from(name: &str, m: usize, n: usize, seed: u64) -> Option<Stretched> {
    if m == 0 || DENSE % m != 0 {
        return None;
    }
    let name = OUTLINES.iter().copied().find(|&o| o == name)?;
    let dense = dense_outline(name)?;
    let mut rng = fastrand::Rng::with_seed(seed);
    loop {
        let growth = 0.2 + 0.1 * rng.f64();
        let direction = TAU * rng.f64();
        let start = rng.f64();
        if let Some(p) = try_stretch(name, &dense, (m, n), growth, direction, start) {
            return Some(p);
        }
    }
}

/// Every outline stretched at each B node count of `counts`, from seeds `seed`, `seed + 1`, …
pub fn stretched_pairs(counts: &[usize], seed: u64) -> Vec<Stretched> {
    stretched_pairs_from(NODES_A, counts, seed)
}

/// [`stretched_pairs`] with A at `m` nodes ([`stretched_from`]).
pub fn stretched_pairs_from(m: usize, counts: &[usize], seed: u64) -> Vec<Stretched> {
    let mut out = Vec::new();
    let mut s = seed;
    for name in OUTLINES {
        for &n in counts {
            out.extend(stretched_from(name, m, n, s));
            s += 1;
        }
    }
    out
}

fn try_stretch(
    name: &'static str,
    dense: &[Point],
    (m, n): (usize, usize),
    growth: f64,
    direction: f64,
    start: f64,
) -> Option<Stretched> {
    let c = crate::geometry::centroid(dense);
    let rms = (dense.iter().map(|&p| (p - c).norm2()).sum::<f64>() / dense.len() as f64).sqrt();
    let d = Point::new(direction.cos(), direction.sin());
    let map = |p: Point| {
        let q = (p - c) / rms;
        // 0 on the far side (q·d ≤ −0.25), 1 on the near side (q·d ≥ 0.75), smooth between.
        let t = (q.dot(d) + 0.25).clamp(0.0, 1.0);
        let w = t * t * (3.0 - 2.0 * t);
        c + q * (rms * (1.0 + growth * w))
    };
    let dense_b: Vec<Point> = dense.iter().map(|&p| map(p)).collect();
    let arc_b = cumulative_arc(&dense_b, true);
    let len_b = arc_b[DENSE];
    let step = DENSE / m;
    let landing = (0..m)
        .map(|i| (arc_b[i * step] / len_b - start).rem_euclid(1.0))
        .collect();
    let nodes_b = (0..n)
        .map(|j| {
            sample(
                &dense_b,
                locate(&arc_b, len_b * ((start + j as f64 / n as f64) % 1.0)),
            )
        })
        .collect();
    let a = Shape::new((0..m).map(|i| dense[i * step]).collect()).ok()?;
    let b = Shape::new(nodes_b).ok()?;
    if a.self_intersects() || b.self_intersects() || !b.is_counter_clockwise() {
        return None;
    }
    Some(Stretched {
        name,
        a,
        b,
        landing,
        growth,
    })
}

/// [`DENSE`] samples evenly in arc length of outline `name`, counter-clockwise on screen.
fn dense_outline(name: &str) -> Option<Vec<Point>> {
    let corners: Vec<Point> = match name {
        "blob" => polar(|t| 1.0 + 0.22 * (2.0 * t + 0.3).cos() + 0.12 * (3.0 * t).sin()),
        "limacon" => polar(|t| 0.8 - 0.5 * t.cos()),
        "superellipse" => (0..DENSE)
            .map(|k| {
                let t = TAU * k as f64 / DENSE as f64;
                let (s, c) = t.sin_cos();
                let f = |v: f64| v.signum() * v.abs().sqrt();
                Point::new(1.1 * f(c), 0.7 * f(s))
            })
            .collect(),
        "star" => (0..10)
            .map(|k| {
                let t = TAU * k as f64 / 10.0 + TAU / 4.0;
                let r = if k % 2 == 0 { 1.2 } else { 0.55 };
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect(),
        "letter-l" => letter(&[(0, 0), (8, 0), (8, 2), (2, 2), (2, 10), (0, 10)]),
        "letter-t" => letter(&[
            (0, 8),
            (0, 10),
            (8, 10),
            (8, 8),
            (5, 8),
            (5, 0),
            (3, 0),
            (3, 8),
        ]),
        "letter-f" => letter(&[
            (0, 0),
            (2, 0),
            (2, 4),
            (6, 4),
            (6, 6),
            (2, 6),
            (2, 8),
            (8, 8),
            (8, 10),
            (0, 10),
        ]),
        _ => return None,
    };
    // Evenly in arc length along the closed polygon of `corners`, in pixels, y down.
    let to_screen = |p: Point| Point::new(200.0 + 100.0 * p.x, 200.0 - 100.0 * p.y);
    let corners: Vec<Point> = corners.into_iter().map(to_screen).collect();
    let arc = cumulative_arc(&corners, true);
    let len = arc[corners.len()];
    let mut dense: Vec<Point> = (0..DENSE)
        .map(|k| sample(&corners, locate(&arc, len * k as f64 / DENSE as f64)))
        .collect();
    if signed_area(&dense) > 0.0 {
        dense.reverse();
    }
    Some(dense)
}

/// A closed curve r(θ), θ counter-clockwise, as DENSE points (unit size).
fn polar(r: impl Fn(f64) -> f64) -> Vec<Point> {
    (0..DENSE)
        .map(|k| {
            let t = TAU * k as f64 / DENSE as f64;
            Point::new(r(t) * t.cos(), r(t) * t.sin())
        })
        .collect()
}

/// A letter's corners on a grid of 8 × 10 cells (x right, y up), centred and scaled to 2 units
/// high.
fn letter(corners: &[(i32, i32)]) -> Vec<Point> {
    corners
        .iter()
        .map(|&(x, y)| Point::new(0.2 * x as f64 - 0.8, 0.2 * y as f64 - 1.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pair_from_more_nodes_lands_as_the_60_node_one_does() {
        // The same seed draws the same stretch whatever A's count: A's nodes at 240 are the
        // dense samples every 16th, and every 4th of them is a node of the 60-node A with the
        // same landing on the same B.
        let (few, many) = (
            stretched("star", 75, 5).unwrap(),
            stretched_from("star", 240, 75, 5).unwrap(),
        );
        assert_eq!((many.a.len(), many.landing.len()), (240, 240));
        assert_eq!(many.b.nodes, few.b.nodes);
        for i in 0..NODES_A {
            assert_eq!(many.a.nodes[4 * i], few.a.nodes[i]);
            assert_eq!(many.landing[4 * i], few.landing[i]);
        }
        // A's count must divide the dense outline's samples.
        assert!(stretched_from("star", 200, 75, 5).is_none());
        assert!(stretched_from("star", 0, 75, 5).is_none());
    }
}
