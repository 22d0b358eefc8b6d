//! Synthetic pairs of shapes with a known node correspondence, for measuring matching and
//! morphing (issue #4; reused by the dynamics and quality tests).
//!
//! A pair is made the way real inputs arise: a smooth random contour A, the same contour carried
//! through a smooth non-rigid deformation and a similarity transform (rotation up to 30°, scale
//! 0.8–1.25, a shift), both contours resampled evenly in arc length as contour tracing does,
//! B's numbering started at a random point (a cyclic shift), and noise of a fraction of a pixel
//! on every node of both. The truth maps node i of A to the node of B nearest, along B, to the
//! image of A's node i. Everything is drawn from a seeded generator, so a seed always gives
//! the same pairs on every platform.

use crate::contour::resample::resample;
use crate::examples::{ellipse, flower, polar};
use crate::geometry::{centroid, cumulative_arc, Point, Shape};
use crate::rigid::Similarity;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// How strongly B differs from A besides the similarity transform.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Local strain of a few per cent (non-rigid displacement ≈ 5 % of the size), noise 0.4 %
    /// of the size: the changes under which the paper's modal matching is meant to work.
    Mild,
    /// Twice the deformation and the noise of `Mild`.
    Moderate,
}

impl Severity {
    /// Multiplier of the deformation and noise amplitudes.
    fn factor(self) -> f64 {
        match self {
            Severity::Mild => 1.0,
            Severity::Moderate => 2.0,
        }
    }
}

/// What pairs to make.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairSpec {
    /// Nodes of shape A (at least 3 are made).
    pub nodes_a: usize,
    /// Nodes of shape B (at least 3 are made).
    pub nodes_b: usize,
    /// Strength of the non-rigid change and the noise.
    pub severity: Severity,
}

impl Default for PairSpec {
    /// 60 nodes on each shape (the paper's contours had 59–61), mild changes.
    fn default() -> PairSpec {
        PairSpec {
            nodes_a: 60,
            nodes_b: 60,
            severity: Severity::Mild,
        }
    }
}

/// A generated pair with its ground truth.
#[derive(Clone, Debug)]
pub struct Pair {
    /// Source shape, pixels, counter-clockwise on screen.
    pub a: Shape,
    /// Target shape, pixels, counter-clockwise on screen.
    pub b: Shape,
    /// `truth[i]` is the node of B that node i of A truly corresponds to.
    pub truth: Vec<usize>,
    /// The similarity part of the change from A to B (the non-rigid part comes first).
    pub similarity: Similarity,
}

/// How well a set of pairs agrees with the truth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Score {
    /// Share of the reported pairs whose B node is within the tolerance of the truth.
    pub correct: f64,
    /// Share of A's nodes that appear in a pair.
    pub matched: f64,
}

impl Pair {
    /// The truth as one-to-one pairs (node of A, node of B), ascending in A: the first node of
    /// A for each node of B, since the truth may send two neighbours to one node.
    pub fn one_to_one_truth(&self) -> Vec<(usize, usize)> {
        let mut used = vec![false; self.b.len()];
        self.truth
            .iter()
            .enumerate()
            .filter(|&(_, &j)| j < used.len() && !std::mem::replace(&mut used[j], true))
            .map(|(i, &j)| (i, j))
            .collect()
    }

    /// Scores `pairs` (node of A, node of B): a pair is correct when its B node is at most
    /// `tolerance` nodes, along B's closed contour, from the truth.
    pub fn score(&self, pairs: &[(usize, usize)], tolerance: usize) -> Score {
        let n = self.b.len();
        let correct = pairs
            .iter()
            .filter(|&&(i, j)| {
                let d = (j + n - self.truth[i] % n) % n;
                d.min(n - d) <= tolerance
            })
            .count();
        let mut seen = vec![false; self.a.len()];
        for &(i, _) in pairs {
            seen[i] = true;
        }
        Score {
            correct: correct as f64 / pairs.len().max(1) as f64,
            matched: seen.iter().filter(|&&s| s).count() as f64 / self.a.len() as f64,
        }
    }
}

/// `count` pairs drawn from `seed`. The first k pairs do not depend on `count`.
pub fn pairs(count: usize, seed: u64, spec: &PairSpec) -> Vec<Pair> {
    let mut rng = Gen(fastrand::Rng::with_seed(seed));
    (0..count).map(|_| make_pair(&mut rng, spec)).collect()
}

/// One pair drawn from `seed`.
pub fn pair(seed: u64, spec: &PairSpec) -> Pair {
    make_pair(&mut Gen(fastrand::Rng::with_seed(seed)), spec)
}

/// Mean radius of the base contour, pixels.
const RADIUS: f64 = 100.0;
/// Centre of shape A on the 400 px canvas of [`crate::examples`].
const CENTER: Point = Point::new(200.0, 200.0);
/// Samples of the dense polyline that stands for the continuous contour.
const DENSE: usize = 4096;
/// Base contours whose radius varies less than this (coefficient of variation) are near-circles
/// whose correspondence is undetermined up to a turn; they are drawn again.
const MIN_RADIUS_VARIATION: f64 = 0.1;

struct Gen(fastrand::Rng);

impl Gen {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.0.f64()
    }

    /// Standard normal deviate (Box–Muller).
    fn normal(&mut self) -> f64 {
        let u = 1.0 - self.0.f64();
        let v = self.0.f64();
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }
}

fn make_pair(rng: &mut Gen, spec: &PairSpec) -> Pair {
    loop {
        if let Some(p) = try_pair(rng, spec) {
            return p;
        }
    }
}

fn try_pair(rng: &mut Gen, spec: &PairSpec) -> Option<Pair> {
    let f = spec.severity.factor();
    let base = base_contour(rng);
    // Non-rigid part in units of RADIUS: a small affine strain plus two smooth waves.
    let strain = [
        0.05 * f * rng.normal(),
        0.05 * f * rng.normal(),
        0.05 * f * rng.normal(),
        0.05 * f * rng.normal(),
    ];
    let waves: Vec<(Point, f64, Point)> = (0..2)
        .map(|_| {
            let k = Point::new(1.5 * rng.normal(), 1.5 * rng.normal());
            let phase = rng.uniform(0.0, TAU);
            let amp = Point::new(0.03 * f * rng.normal(), 0.03 * f * rng.normal());
            (k, phase, amp)
        })
        .collect();
    let similarity = Similarity {
        angle_rad: rng.uniform(-30.0, 30.0).to_radians(),
        scale: rng.uniform(0.8f64.ln(), 1.25f64.ln()).exp(),
        translation: Point::new(rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0)),
    };
    let deform = |p: Point| {
        let q = (p - CENTER) / RADIUS;
        let mut d = Point::new(
            q.x + strain[0] * q.x + strain[1] * q.y,
            q.y + strain[2] * q.x + strain[3] * q.y,
        );
        for &(k, phase, amp) in &waves {
            d += amp * (k.dot(q) + phase).sin();
        }
        // Rotate and scale about the centre, then shift.
        let turned = Similarity {
            translation: Point::default(),
            ..similarity
        }
        .apply(d * RADIUS);
        turned + CENTER + similarity.translation
    };
    let dense_b: Vec<Point> = base.iter().map(|&p| deform(p)).collect();

    let arc_a = cumulative_arc(&base, true);
    let arc_b = cumulative_arc(&dense_b, true);
    let (m, n) = (spec.nodes_a.max(3), spec.nodes_b.max(3));
    let (len_a, len_b) = (arc_a[DENSE], arc_b[DENSE]);
    let start_b = rng.uniform(0.0, 1.0);
    let mut truth = Vec::with_capacity(m);
    let mut nodes_a = Vec::with_capacity(m);
    for i in 0..m {
        let at = locate(&arc_a, len_a * i as f64 / m as f64);
        nodes_a.push(sample(&base, at));
        // Arc position of the image of A's node along B, as a fraction of B's length.
        let s = arc_b[at.0] + at.1 * (arc_b[at.0 + 1] - arc_b[at.0]);
        let fraction = (s / len_b - start_b).rem_euclid(1.0);
        truth.push((fraction * n as f64).round() as usize % n);
    }
    let nodes_b: Vec<Point> = (0..n)
        .map(|j| {
            let s = len_b * ((start_b + j as f64 / n as f64) % 1.0);
            sample(&dense_b, locate(&arc_b, s))
        })
        .collect();
    let noise = 0.004 * f * RADIUS;
    let mut jitter = |nodes: Vec<Point>| -> Vec<Point> {
        nodes
            .into_iter()
            .map(|p| p + Point::new(rng.normal(), rng.normal()) * noise)
            .collect()
    };
    let (nodes_a, nodes_b) = (jitter(nodes_a), jitter(nodes_b));
    let a = Shape::new(nodes_a).ok()?;
    let b = Shape::new(nodes_b).ok()?;
    if !a.is_counter_clockwise() || !b.is_counter_clockwise() {
        return None;
    }
    if a.self_intersects() || b.self_intersects() {
        return None;
    }
    Some(Pair {
        a,
        b,
        truth,
        similarity,
    })
}

/// A random star-shaped contour around CENTER: r(θ) = R (1 + Σₖ aₖ cos(kθ + φₖ)), k = 1..5,
/// squeezed vertically by up to 40 %, densely sampled counter-clockwise on screen. Closed: the
/// last sample is followed by the first.
fn base_contour(rng: &mut Gen) -> Vec<Point> {
    loop {
        let harmonics: Vec<(f64, f64, f64)> = (1..=5)
            .map(|k| {
                let amp = if k == 1 {
                    rng.uniform(0.0, 0.08)
                } else {
                    rng.uniform(0.02, 0.12)
                };
                (k as f64, amp, rng.uniform(0.0, TAU))
            })
            .collect();
        let squeeze = rng.uniform(0.6, 1.0);
        let radius = |t: f64| {
            RADIUS
                * (1.0
                    + harmonics
                        .iter()
                        .map(|&(k, a, p)| a * (k * t + p).cos())
                        .sum::<f64>())
        };
        let dense: Vec<Point> = (0..DENSE)
            .map(|i| {
                let t = TAU * i as f64 / DENSE as f64;
                let r = radius(t);
                Point::new(CENTER.x + r * t.cos(), CENTER.y - squeeze * r * t.sin())
            })
            .collect();
        let radii: Vec<f64> = dense.iter().map(|&p| p.distance(CENTER)).collect();
        let mean = radii.iter().sum::<f64>() / DENSE as f64;
        let var = radii.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / DENSE as f64;
        let min = radii.iter().cloned().fold(f64::INFINITY, f64::min);
        if var.sqrt() / mean >= MIN_RADIUS_VARIATION && min > 0.3 * RADIUS {
            return dense;
        }
    }
}

/// Segment index and fraction along it of the arc position `s` (0 ≤ s < perimeter).
pub(crate) fn locate(arc: &[f64], s: f64) -> (usize, f64) {
    let k = arc.partition_point(|&a| a <= s).clamp(1, arc.len() - 1) - 1;
    let len = arc[k + 1] - arc[k];
    let w = if len > 0.0 { (s - arc[k]) / len } else { 0.0 };
    (k, w.clamp(0.0, 1.0))
}

pub(crate) fn sample(points: &[Point], (k, w): (usize, f64)) -> Point {
    points[k].lerp(points[(k + 1) % points.len()], w)
}

/// An elementary move of a shape (issue #19): B is A moved by a similarity, node i of B the
/// image of node i of A.
#[derive(Clone, Debug)]
pub struct ElementaryMove {
    /// The shape's name: `square`, `triangle` (polygons with corners), `ellipse`, `blob`,
    /// `flower` (smooth).
    pub shape: &'static str,
    /// What the move is, e.g. `shift 1,0 sizes`, `scale 1.5`, `turn 30°`.
    pub motion: String,
    /// The shape.
    pub a: Shape,
    /// The shape moved.
    pub b: Shape,
    /// The move.
    pub similarity: Similarity,
}

/// Elementary moves of five shapes of radius `size` px (a 40-node square, a 48-node
/// triangle, a 60-node ellipse and blob, an 80-node flower): translations by 2, 2, 7.2 and
/// 5.7 sizes in four directions, uniform scalings by 0.5, 0.8, 1.5 and 2 about the centroid,
/// and turns by −30°, −10°, 15° and 30° about it.
pub fn elementary_moves(size: f64) -> Vec<ElementaryMove> {
    let c = Point::new(4.0 * size, 4.0 * size);
    let polygon = |corners: &[Point], per_side: usize| -> Vec<Point> {
        let k = corners.len();
        (0..k)
            .flat_map(|i| {
                (0..per_side)
                    .map(move |s| corners[i].lerp(corners[(i + 1) % k], s as f64 / per_side as f64))
            })
            .collect()
    };
    let corner = |k: usize, of: usize, phase: f64| {
        let a = TAU * k as f64 / of as f64 + phase;
        c + Point::new(a.cos(), a.sin()) * size
    };
    let square: Vec<Point> = (0..4).map(|k| corner(k, 4, TAU / 8.0)).collect();
    let triangle: Vec<Point> = (0..3).map(|k| corner(k, 3, 0.0)).collect();
    let shapes = [
        ("square", polygon(&square, 10)),
        ("triangle", polygon(&triangle, 16)),
        ("ellipse", ellipse(c, size, 0.6 * size, 0.3, 60)),
        (
            "blob",
            polar(c, 60, |t| {
                size * (1.0 + 0.15 * (2.0 * t).cos() + 0.1 * (3.0 * t + 1.0).sin())
            }),
        ),
        ("flower", flower(c, size, 5, 0.25, 80)),
    ];
    let mut out = Vec::new();
    for (name, nodes) in shapes {
        let a = Shape::new(nodes)
            .expect("distinct nodes")
            .to_counter_clockwise();
        let centre = centroid(&a.nodes);
        let mut moves: Vec<(String, Similarity)> = Vec::new();
        for (dx, dy) in [(1.0, 0.0), (0.0, -1.0), (-3.0, 2.0), (2.0, 2.0)] {
            let shift = Similarity {
                angle_rad: 0.0,
                scale: 1.0,
                translation: Point::new(dx, dy) * (2.0 * size),
            };
            moves.push((format!("shift {dx},{dy} sizes"), shift));
        }
        for f in [0.5, 0.8, 1.5, 2.0] {
            moves.push((format!("scale {f}"), about(centre, 0.0, f)));
        }
        for deg in [-30.0, -10.0, 15.0, 30.0] {
            let turn = about(centre, f64::to_radians(deg), 1.0);
            moves.push((format!("turn {deg}°"), turn));
        }
        for (motion, similarity) in moves {
            let b =
                Shape::new(similarity.apply_all(&a.nodes)).expect("a similarity keeps nodes apart");
            out.push(ElementaryMove {
                shape: name,
                motion,
                a: a.clone(),
                b,
                similarity,
            });
        }
    }
    out
}

/// The similarity turning by `angle` (rad) and scaling by `scale` about `c`.
pub(crate) fn about(c: Point, angle: f64, scale: f64) -> Similarity {
    let s = Similarity {
        angle_rad: angle,
        scale,
        translation: Point::default(),
    };
    Similarity {
        translation: c - s.apply(c),
        ..s
    }
}

/// How far `nodes` are from `start`'s shape: the RMS distance of `nodes` from `start` moved by
/// the best similarity ([`crate::rigid::estimate`]), over the RMS radius of `nodes` about their
/// centroid. 0 for any similar copy.
pub fn shape_error(start: &[Point], nodes: &[Point]) -> f64 {
    let Ok(s) = crate::rigid::estimate(start, nodes) else {
        return f64::INFINITY;
    };
    let c = centroid(nodes);
    let radius = (nodes.iter().map(|p| (*p - c).norm2()).sum::<f64>() / nodes.len() as f64).sqrt();
    s.rms_error(start, nodes) / radius
}

/// A polygon on a grid of 20 px units about (200, 200).
fn letter(outline: &[(f64, f64)]) -> Vec<Point> {
    outline
        .iter()
        .map(|&(x, y)| Point::new(200.0 + 20.0 * x, 200.0 + 20.0 * y))
        .collect()
}

/// Eight different objects (issue #19's survey of morphs between them): block letters L, T,
/// C, E drawn as polygons, a cardioid, a blob, a superellipse and a five-pointed star, each
/// about 200 px across, resampled evenly to `n` nodes, counter-clockwise. An outline that
/// `n` is too few nodes for (one whose resampling crosses itself) is left out.
pub fn outlines(n: usize) -> Vec<(&'static str, Shape)> {
    let c = Point::new(200.0, 200.0);
    // Block letters on a 10 × 10 grid (units of 20 px), counter-clockwise on screen.
    let l = letter(&[
        (-4.0, -5.0),
        (-4.0, 5.0),
        (4.0, 5.0),
        (4.0, 2.0),
        (-1.0, 2.0),
        (-1.0, -5.0),
    ]);
    let t = letter(&[
        (-5.0, -5.0),
        (-5.0, -2.0),
        (-1.5, -2.0),
        (-1.5, 5.0),
        (1.5, 5.0),
        (1.5, -2.0),
        (5.0, -2.0),
        (5.0, -5.0),
    ]);
    let arc = |r0: f64, r1: f64, from: f64, to: f64, k: usize| -> Vec<Point> {
        // An annular sector from angle `from` to `to` (outer edge forward, inner back).
        let outer = (0..=k).map(|i| from + (to - from) * i as f64 / k as f64);
        let inner = (0..=k)
            .rev()
            .map(|i| from + (to - from) * i as f64 / k as f64);
        outer
            .map(|a| c + Point::new(a.cos(), a.sin()) * r1)
            .chain(inner.map(|a| c + Point::new(a.cos(), a.sin()) * r0))
            .collect()
    };
    let c_letter = arc(55.0, 100.0, 0.9, TAU - 0.9, 40);
    let e_letter = letter(&[
        (-4.0, -5.0),
        (-4.0, 5.0),
        (4.0, 5.0),
        (4.0, 3.0),
        (-1.0, 3.0),
        (-1.0, 1.0),
        (3.0, 1.0),
        (3.0, -1.0),
        (-1.0, -1.0),
        (-1.0, -3.0),
        (4.0, -3.0),
        (4.0, -5.0),
    ]);
    let shapes: Vec<(&'static str, Vec<Point>)> = vec![
        ("L", l),
        ("T", t),
        ("C", c_letter),
        ("E", e_letter),
        (
            "cardioid",
            polar(c, 240, |a| 50.0 * (1.0 - (a + TAU / 4.0).sin()) + 20.0),
        ),
        (
            "blob",
            polar(c, 240, |a| {
                90.0 * (1.0 + 0.2 * (2.0 * a).cos() + 0.12 * (3.0 * a + 1.0).sin())
            }),
        ),
        (
            "superellipse",
            (0..240)
                .map(|i| {
                    let a = TAU * i as f64 / 240.0;
                    let f = |v: f64| v.signum() * v.abs().powf(0.25);
                    c + Point::new(110.0 * f(a.cos()), 70.0 * f(a.sin()))
                })
                .collect(),
        ),
        (
            "star",
            polar(c, 240, |a| 100.0 * (0.7 + 0.3 * (5.0 * a).cos())),
        ),
    ];
    shapes
        .into_iter()
        .filter_map(|(name, outline)| {
            let s = Shape::new(resample(&outline, n))
                .ok()?
                .to_counter_clockwise();
            (!s.self_intersects()).then_some((name, s))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid;

    #[test]
    fn pairs_are_valid_deterministic_and_varied() {
        let spec = PairSpec::default();
        let first = pairs(5, 7, &spec);
        let again = pairs(3, 7, &spec);
        for (p, q) in first.iter().zip(&again) {
            assert_eq!(p.a, q.a);
            assert_eq!(p.truth, q.truth);
        }
        assert_ne!(first[0].a, first[1].a);
        for p in &first {
            assert_eq!((p.a.len(), p.b.len(), p.truth.len()), (60, 60, 60));
            assert!(p.a.is_counter_clockwise() && p.b.is_counter_clockwise());
            assert!(p.truth.iter().all(|&j| j < 60));
        }
    }

    #[test]
    fn truth_is_a_cyclic_order_preserving_map() {
        for spec in [
            PairSpec::default(),
            PairSpec {
                nodes_a: 48,
                nodes_b: 60,
                severity: Severity::Moderate,
            },
        ] {
            for p in pairs(10, 3, &spec) {
                let n = p.b.len();
                // Steps along B between consecutive A nodes: all small and forward, and they
                // wind once around B.
                let steps: Vec<usize> = (0..p.a.len())
                    .map(|i| (p.truth[(i + 1) % p.a.len()] + n - p.truth[i]) % n)
                    .collect();
                assert!(steps.iter().all(|&s| s <= 4), "{steps:?}");
                assert_eq!(steps.iter().sum::<usize>(), n);
            }
        }
    }

    #[test]
    fn truth_points_at_the_deformed_image() {
        // Undo the similarity: the true partner of each node lies near it, within the
        // non-rigid displacement (≈ 5 % of the 100 px radius, a few times that at most) .
        let made = pairs(10, 11, &PairSpec::default());
        for p in &made {
            let back = rigid::Similarity {
                translation: p.similarity.translation + CENTER,
                ..p.similarity
            };
            let worst = (0..p.a.len())
                .map(|i| {
                    let image = back.apply(p.a.nodes[i] - CENTER);
                    image.distance(p.b.nodes[p.truth[i]]) / p.similarity.scale
                })
                .fold(0.0, f64::max);
            assert!(worst < 0.3 * RADIUS, "{worst}");
        }
        // The numbering of B starts anywhere along it.
        let mut starts: Vec<usize> = made.iter().map(|p| p.truth[0]).collect();
        starts.sort_unstable();
        starts.dedup();
        assert!(starts.len() >= 5, "{starts:?}");
    }

    #[test]
    fn score_counts_within_tolerance_cyclically() {
        let mut p = pair(1, &PairSpec::default());
        p.truth = (0..60).map(|i| (i + 59) % 60).collect();
        let exact: Vec<(usize, usize)> = (0..60).map(|i| (i, (i + 59) % 60)).collect();
        assert_eq!(p.score(&exact, 0).correct, 1.0);
        let off_by_one: Vec<(usize, usize)> = (0..30).map(|i| (i, i)).collect();
        let s = p.score(&off_by_one, 1);
        assert_eq!(s.correct, 1.0);
        assert_eq!(s.matched, 0.5);
        assert_eq!(p.score(&off_by_one, 0).correct, 0.0);
    }
}
