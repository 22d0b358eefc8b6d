//! How good the in-between shapes of a morph are (issue #11): people judge a morph by its
//! in-betweens first, and a node-wise linear blend — like linear elasticity — shrinks an
//! object that turns and can fold it over itself.
//!
//! The measures are taken on a *trajectory*: states 0..=N (node lists in pixels, state 0 the
//! start, state N the end) each with a *progress* p_n, the fraction of the way covered.
//! [`Quality::of_steps`] takes the fraction of the nodes' whole path travelled,
//! p_n = L_n / L_N with L_n = Σ_i Σ_{k ≤ n} |x_i^k − x_i^{k−1}| (every node of every step
//! up to n, pixels), so p₀ = 0 and p_N = 1 (a trajectory that never moves is measured by
//! step, p_n = n / N). A node-wise linear blend (1 − t) a + t b travels its straight paths at
//! constant speed, so its progress is t itself; a shape turned by θ at any pace is half-way
//! at θ / 2 (measured by the distance left to the target, a turn would read as half done
//! past θ / 2: a chord shrinks slower than its arc).
//!
//! - **Self-intersection**: whether either end crosses itself, and the first in-between state
//!   (1..N − 1) whose contour crosses itself ([`crate::geometry::polyline_self_intersects`]).
//!   A fold is a defect only when neither end has one.
//! - **Half-way area**: the area (shoelace, px²) at progress ½ against the mean of the two end
//!   areas. The half-way area is that of the first state n with p_n ≥ ½, interpolated
//!   linearly in progress with state n − 1's: A(½) = A_{n−1} + w (A_n − A_{n−1}),
//!   w = (½ − p_{n−1}) / (p_n − p_{n−1}). Interpolating the areas, not the nodes, keeps a turn
//!   between two recorded states from reading as a shrink. The ratio A(½) / ((A₀ + A_N)/2) is
//!   1 for a pure translation; a linear blend of a shape and its copy turned by θ gives
//!   (1 + cos θ)/2 (0.75 at 60°).
//! - **Edge-length distortion**: for every in-between edge (neighbouring nodes), how far its
//!   length ℓ falls outside the range its lengths at the two ends span:
//!   max(ℓ / max(ℓ₀, ℓ_N), min(ℓ₀, ℓ_N) / ℓ) − 1, or 0 inside the range. The worst over
//!   in-betweens and edges, and the mean. A blend through a turn by θ shortens every edge by
//!   cos(θ/2) half-way: distortion 1 / cos(θ/2) − 1.
//!
//! In physmorph-result/1 (shared/cli.md) the measures are the additive field `"quality"`:
//! `{"ends_simple": bool, "first_self_intersection": step or null, "halfway_area": px²,
//! "end_area_mean": px², "halfway_area_ratio", "edge_distortion_max",
//! "edge_distortion_mean"}` (absent in results written before it).

use crate::geometry::{polyline_self_intersects, signed_area, Point};
use crate::morph::Step;
use serde::{Deserialize, Serialize};

/// Quality measures of a trajectory of in-between shapes (module docs give the definitions).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quality {
    /// Neither the first nor the last state crosses itself.
    pub ends_simple: bool,
    /// The first in-between state (1..N − 1) whose contour crosses itself, or `None`.
    pub first_self_intersection: Option<usize>,
    /// Area at progress ½, px² (interpolated in progress between the bracketing states).
    pub halfway_area: f64,
    /// Mean of the first and last states' areas, px².
    pub end_area_mean: f64,
    /// `halfway_area / end_area_mean` (1 when the end areas are both 0).
    pub halfway_area_ratio: f64,
    /// Worst relative excess of an in-between edge's length beyond the range of its end
    /// lengths (0: every edge stays between its end lengths).
    pub edge_distortion_max: f64,
    /// Mean of that excess over all in-between edges.
    pub edge_distortion_mean: f64,
}

impl Quality {
    /// The measures of a trajectory: `states[n]` the nodes of state n (all of the same
    /// length, at least one state), `progress[n]` its progress p_n (p₀ = 0, p_N = 1, not
    /// necessarily monotone in between), `closed` whether the last node joins the first.
    /// `None` when the lengths disagree or no state is given.
    pub fn of_trajectory(states: &[Vec<Point>], progress: &[f64], closed: bool) -> Option<Quality> {
        let (first, last) = (states.first()?, states.last()?);
        if progress.len() != states.len() || states.iter().any(|s| s.len() != first.len()) {
            return None;
        }
        let inner = &states[1..states.len().saturating_sub(1).max(1)];
        let ends_simple =
            !polyline_self_intersects(first, closed) && !polyline_self_intersects(last, closed);
        let first_self_intersection = inner
            .iter()
            .position(|s| polyline_self_intersects(s, closed))
            .map(|n| n + 1);

        let area = |s: &[Point]| signed_area(s).abs();
        let halfway_area = match halfway(progress) {
            (0, _) => area(first),
            (n, w) => area(&states[n - 1]) + w * (area(&states[n]) - area(&states[n - 1])),
        };
        let end_area_mean = 0.5 * (area(first) + area(last));
        let halfway_area_ratio = if end_area_mean > 0.0 {
            halfway_area / end_area_mean
        } else {
            1.0
        };

        let (ends0, ends1) = (edge_lengths(first, closed), edge_lengths(last, closed));
        let (mut worst, mut sum, mut count) = (0.0f64, 0.0, 0usize);
        for s in inner {
            for ((l, a), b) in edge_lengths(s, closed).iter().zip(&ends0).zip(&ends1) {
                let e = excess(*l, a.min(*b), a.max(*b));
                worst = worst.max(e);
                sum += e;
                count += 1;
            }
        }
        Some(Quality {
            ends_simple,
            first_self_intersection,
            halfway_area,
            end_area_mean,
            halfway_area_ratio,
            edge_distortion_max: worst,
            edge_distortion_mean: sum / count.max(1) as f64,
        })
    }

    /// The measures of a morph's steps, progress by path length (module docs).
    pub fn of_steps(steps: &[Step], closed: bool) -> Option<Quality> {
        let states: Vec<Vec<Point>> = steps.iter().map(|s| s.nodes.clone()).collect();
        Quality::of_trajectory(&states, &progress_by_path(&states), closed)
    }
}

/// Progress p_n = L_n / L_N of each state, L_n the nodes' summed path length from state 0
/// to state n (pixels); n / N when nothing moves. A single state has progress 1.
pub fn progress_by_path(states: &[Vec<Point>]) -> Vec<f64> {
    let mut travelled = vec![0.0];
    for w in states.windows(2) {
        let step: f64 = w[0].iter().zip(&w[1]).map(|(p, q)| p.distance(*q)).sum();
        travelled.push(travelled[travelled.len() - 1] + step);
    }
    let last = states.len().saturating_sub(1);
    let total = travelled[last.min(travelled.len() - 1)];
    (0..states.len())
        .map(|n| {
            if n == last {
                1.0
            } else if total > 0.0 && total.is_finite() {
                travelled[n] / total
            } else {
                n as f64 / last as f64
            }
        })
        .collect()
}

/// The first state n ≥ 1 with p_n ≥ ½ and the weight w of state n against n − 1 that puts
/// the linear interpolation of progress at ½; (0, 1) for a single state.
fn halfway(progress: &[f64]) -> (usize, f64) {
    let Some(n) = (1..progress.len()).find(|&n| progress[n] >= 0.5) else {
        return (0, 1.0);
    };
    let (p0, p1) = (progress[n - 1], progress[n]);
    let w = if p1 > p0 {
        ((0.5 - p0) / (p1 - p0)).clamp(0.0, 1.0)
    } else {
        1.0
    };
    (n, w)
}

/// Lengths of the edges between neighbouring nodes (m − 1 → 0 included when closed), px.
fn edge_lengths(nodes: &[Point], closed: bool) -> Vec<f64> {
    let m = nodes.len();
    let count = if closed { m } else { m.saturating_sub(1) };
    (0..count)
        .map(|i| nodes[i].distance(nodes[(i + 1) % m]))
        .collect()
}

/// How far `l` falls outside [lo, hi], relatively: l / hi − 1 above, lo / l − 1 below, else 0.
/// A collapsed edge counts as shortened a billion times rather than infinitely (finite
/// output).
fn excess(l: f64, lo: f64, hi: f64) -> f64 {
    const FLOOR: f64 = 1e-9;
    if l > hi {
        l / hi.max(FLOOR * l) - 1.0
    } else if l < lo {
        lo / l.max(FLOOR * lo) - 1.0
    } else {
        0.0
    }
}

/// The node-wise linear blend (1 − t) a + t b that browser shape-morphing libraries use, the
/// reference the measures are compared against: states at t = n / count (n = 0..=count) with
/// their progress t, for [`Quality::of_trajectory`]. Node i of `a` goes to node i of `b`.
pub fn linear_blend(a: &[Point], b: &[Point], count: usize) -> (Vec<Vec<Point>>, Vec<f64>) {
    let count = count.max(1);
    let t: Vec<f64> = (0..=count).map(|n| n as f64 / count as f64).collect();
    let states = t
        .iter()
        .map(|&t| a.iter().zip(b).map(|(p, q)| p.lerp(*q, t)).collect())
        .collect();
    (states, t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid::Similarity;

    fn square(side: f64) -> Vec<Point> {
        let h = side / 2.0;
        vec![
            Point::new(-h, -h),
            Point::new(h, -h),
            Point::new(h, h),
            Point::new(-h, h),
        ]
    }

    #[test]
    fn a_growing_square_is_measured_against_the_mean_of_its_end_areas() {
        // Side 10 → 20 by a blend about the centre: side 15 half-way, 225 px² against the
        // mean (100 + 400) / 2 = 250 px².
        let (states, t) = linear_blend(&square(10.0), &square(20.0), 10);
        let q = Quality::of_trajectory(&states, &t, true).unwrap();
        assert!((q.halfway_area - 225.0).abs() < 1e-9, "{}", q.halfway_area);
        assert!((q.end_area_mean - 250.0).abs() < 1e-9);
        assert!((q.halfway_area_ratio - 0.9).abs() < 1e-12);
        assert!(q.ends_simple);
        assert_eq!(q.first_self_intersection, None);
        // Every edge grows from 10 to 20: always inside its range.
        assert_eq!(q.edge_distortion_max, 0.0);
    }

    #[test]
    fn a_figure_eight_in_between_is_reported_with_its_step() {
        let sq = square(10.0);
        // Nodes 1 and 2 swapped: the contour crosses itself (a bow tie).
        let eight = vec![sq[0], sq[2], sq[1], sq[3]];
        let states = vec![sq.clone(), sq.clone(), eight.clone(), sq.clone()];
        let q = Quality::of_trajectory(&states, &[0.0, 0.3, 0.6, 1.0], true).unwrap();
        assert!(q.ends_simple);
        assert_eq!(q.first_self_intersection, Some(2));
        // The eight's shoelace area is 0 (its lobes cancel): half-way is 2/3 of the way from
        // state 1 (100 px²) to state 2 (0 px²).
        assert!(
            (q.halfway_area - 100.0 / 3.0).abs() < 1e-9,
            "{}",
            q.halfway_area
        );
        let q = Quality::of_trajectory(&[eight.clone(), sq.clone()], &[0.0, 1.0], true).unwrap();
        assert!(!q.ends_simple);
    }

    #[test]
    fn a_turning_blend_shrinks_by_the_analytic_amount() {
        // Node-wise blend of a shape and its copy turned by θ about its centroid: half-way it
        // is the shape scaled by |1 + e^{iθ}| / 2 = cos(θ/2), so the area ratio is
        // cos²(θ/2) = (1 + cos θ)/2 and every edge is cos(θ/2) of its length.
        let shape = crate::examples::ellipse(Point::new(0.0, 0.0), 80.0, 40.0, 0.0, 60);
        for degrees in [30.0f64, 60.0, 90.0] {
            let turn = Similarity {
                angle_rad: degrees.to_radians(),
                scale: 1.0,
                translation: Point::default(),
            };
            let (states, t) = linear_blend(&shape, &turn.apply_all(&shape), 20);
            let q = Quality::of_trajectory(&states, &t, true).unwrap();
            let half = (0.5 * degrees.to_radians()).cos();
            assert!(
                (q.halfway_area_ratio - half * half).abs() < 1e-9,
                "{degrees}°: {}",
                q.halfway_area_ratio
            );
            assert!((q.edge_distortion_max - (1.0 / half - 1.0)).abs() < 1e-9);
            assert!(q.edge_distortion_mean > 0.0 && q.edge_distortion_mean < q.edge_distortion_max);
            assert_eq!(q.first_self_intersection, None);
        }
        // The same turn done as a turn (a similarity interpolated in angle) keeps the area.
        let turn = Similarity {
            angle_rad: 1.0,
            scale: 1.0,
            translation: Point::default(),
        };
        let t: Vec<f64> = (0..=7).map(|n| n as f64 / 7.0).collect();
        let states: Vec<Vec<Point>> = t
            .iter()
            .map(|&t| turn.interpolate(t).apply_all(&shape))
            .collect();
        let q = Quality::of_trajectory(&states, &t, true).unwrap();
        assert!((q.halfway_area_ratio - 1.0).abs() < 1e-9);
        assert!(q.edge_distortion_max < 1e-9);
    }

    #[test]
    fn progress_follows_the_path_travelled_and_falls_back_to_steps() {
        let sq = square(2.0);
        let shifted =
            |dx: f64| -> Vec<Point> { sq.iter().map(|&p| p + Point::new(dx, 0.0)).collect() };
        // Moves of 1, 3 and 4 px (every node): 1/8, 4/8 and the end.
        let states = vec![shifted(0.0), shifted(1.0), shifted(4.0), shifted(0.0)];
        assert_eq!(progress_by_path(&states), vec![0.0, 0.125, 0.5, 1.0]);
        // Nothing moves: by step.
        assert_eq!(
            progress_by_path(&[sq.clone(), sq.clone(), sq.clone()]),
            vec![0.0, 0.5, 1.0]
        );
        assert_eq!(progress_by_path(std::slice::from_ref(&sq)), vec![1.0]);
        // A turn done at an uneven pace is half-way at half the angle.
        let shape = crate::examples::ellipse(Point::new(50.0, 0.0), 80.0, 40.0, 0.0, 40);
        let turn = Similarity {
            angle_rad: 1.5,
            scale: 1.0,
            translation: Point::default(),
        };
        let pace = [0.0, 0.05, 0.3, 0.5, 0.9, 1.0];
        let states: Vec<Vec<Point>> = pace
            .iter()
            .map(|&q| turn.interpolate(q).apply_all(&shape))
            .collect();
        let p = progress_by_path(&states);
        // Each step's chords are the same fraction shorter than its arcs only to second order
        // in the step angle (0.6 rad at most): 2 % of the progress.
        for (got, want) in p.iter().zip(pace) {
            assert!((got - want).abs() < 0.02, "{got} vs {want}");
        }
        // Half-way between two states at progress 0.4 and 0.9: a fifth of the way.
        let (n, w) = halfway(&[0.0, 0.4, 0.9, 1.0]);
        assert_eq!(n, 2);
        assert!((w - 0.2).abs() < 1e-12);
    }

    #[test]
    fn mismatched_or_empty_trajectories_have_no_measures() {
        let sq = square(4.0);
        assert!(Quality::of_trajectory(&[], &[], true).is_none());
        assert!(Quality::of_trajectory(std::slice::from_ref(&sq), &[0.0, 1.0], true).is_none());
        assert!(
            Quality::of_trajectory(&[sq.clone(), sq[..3].to_vec()], &[0.0, 1.0], true).is_none()
        );
        let q = Quality::of_trajectory(std::slice::from_ref(&sq), &[1.0], true).unwrap();
        assert_eq!(q.halfway_area_ratio, 1.0);
        assert_eq!(q.edge_distortion_mean, 0.0);
    }
}
