//! From the traced polyline to the shape's N nodes: orientation, start node, even spacing.
//!
//! - Orientation: counter-clockwise as the image shows it (negative shoelace sum in raw, y-down
//!   coordinates; method.md §0).
//! - Start node: node 0 is where the horizontal line through the contour's area centroid meets
//!   the contour furthest to the right ("three o'clock"). Unlike the topmost or leftmost point,
//!   it does not jump along a flat top or side under a sub-pixel change, and the line always
//!   meets the contour, since the centroid's height lies strictly between the contour's top and
//!   bottom. From there the nodes run upwards on screen.
//! - Spacing: first evenly by arc length from node 0; then each node is moved along the contour,
//!   between its neighbours, to where it is as far from the one before as from the one after
//!   (Gauss-Seidel sweeps, node 0 fixed), whose fixed point has all N chords equal. On smooth
//!   stretches this changes next to nothing; at a sharp corner of angle θ, where equal arcs
//!   shorten the chord straddling it to sin(θ/2) of the others (half at 60°, a third at a
//!   star's 36° tip), it spreads the shortfall over the neighbouring nodes. The more even of the
//!   two spacings (largest over smallest chord) is kept.
//! - Corners kept ([`resample_keeping`], for the traced outline's corners, corners.rs): a node
//!   on each, the others shared out between the stretches from corner to corner by their
//!   lengths and relaxed within them, so that no node has to straddle a corner and cut it.

use crate::geometry::{signed_area, Point};

/// The closed polyline's length, in pixels.
pub fn perimeter(points: &[Point]) -> f64 {
    let m = points.len();
    (0..m)
        .map(|i| points[i].distance(points[(i + 1) % m]))
        .sum()
}

/// The area centroid of a closed polygon (Green's theorem: C = 1/(6A) Σ (pᵢ + pᵢ₊₁)(pᵢ × pᵢ₊₁));
/// the mean of the vertices when the area vanishes.
pub fn area_centroid(points: &[Point]) -> Point {
    let m = points.len();
    let a = signed_area(points);
    if a.abs() <= f64::EPSILON {
        return crate::geometry::centroid(points);
    }
    let mut c = Point::default();
    for i in 0..m {
        let (p, q) = (points[i], points[(i + 1) % m]);
        c += (p + q) * p.cross(q);
    }
    c / (6.0 * a)
}

/// N nodes on the closed polyline `points` (any orientation, at least 3 points with non-zero
/// area), counter-clockwise on screen, starting at three o'clock, evenly spaced.
pub fn resample(points: &[Point], n: usize) -> Vec<Point> {
    let ring = Ring::new(points);
    let arcs = ring.equal_arcs(n);
    let fixed = vec![false; n];
    let even = ring.points_at(&arcs);
    let relaxed = ring.points_at(&ring.relaxed(arcs, &fixed));
    if spacing_ratio(&relaxed) <= spacing_ratio(&even) {
        relaxed
    } else {
        even
    }
}

/// [`resample`] with a node on each of the points `kept` (vertices of `points`: the outline's
/// corners, contour/corners.rs). Node 0 is at three o'clock, or on the kept point nearest it
/// where one lies within ¾ of a spacing of it (a node at three o'clock would leave a chord
/// that short beside the corner); each stretch between two fixed nodes gets its share of the
/// others by its length (largest remainders), evenly spaced, and the relaxation towards equal
/// chords moves only those. Kept points that are not vertices of `points` or fall on another
/// kept point are passed over; at most (n − 1)/2 are kept.
pub fn resample_keeping(points: &[Point], n: usize, kept: &[Point]) -> Vec<Point> {
    let mut ring = Ring::new(points);
    let end = ring.length();
    let near = 0.75 * end / n as f64;
    let on_ring = |ring: &Ring, p: Point| {
        ring.points[..ring.points.len() - 1]
            .iter()
            .position(|&q| q == p)
    };
    let from_start = |ring: &Ring, j: usize| ring.arc[j].min(end - ring.arc[j]);
    if let Some(j) = kept
        .iter()
        .filter_map(|&p| on_ring(&ring, p))
        .filter(|&j| from_start(&ring, j) < near)
        .min_by(|&i, &j| from_start(&ring, i).total_cmp(&from_start(&ring, j)))
    {
        ring = ring.starting_at(j);
    }
    let mut fixed_arcs: Vec<f64> = kept
        .iter()
        .filter_map(|&p| on_ring(&ring, p).map(|j| ring.arc[j]))
        .filter(|&a| a > 0.0)
        .collect();
    fixed_arcs.sort_by(f64::total_cmp);
    fixed_arcs.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * end);
    fixed_arcs.truncate(n.saturating_sub(1) / 2);
    if fixed_arcs.is_empty() {
        return resample(points, n);
    }
    fixed_arcs.insert(0, 0.0);
    let f = fixed_arcs.len();
    // Stretch k runs from fixed_arcs[k] to the next (or round to the end); its share of the
    // n − f free nodes by largest remainders of n ℓ/L − 1 (at least none).
    let lengths: Vec<f64> = (0..f)
        .map(|k| fixed_arcs.get(k + 1).copied().unwrap_or(end) - fixed_arcs[k])
        .collect();
    let ideal: Vec<f64> = lengths
        .iter()
        .map(|&l| (n as f64 * l / end - 1.0).max(0.0))
        .collect();
    let mut count: Vec<usize> = ideal.iter().map(|&x| x.floor() as usize).collect();
    let mut by_remainder: Vec<usize> = (0..f).collect();
    by_remainder.sort_by(|&a, &b| {
        let (ra, rb) = (ideal[a] - ideal[a].floor(), ideal[b] - ideal[b].floor());
        rb.total_cmp(&ra).then(a.cmp(&b))
    });
    let mut free: isize = (n - f) as isize - count.iter().sum::<usize>() as isize;
    // Too many (a stretch too short for a node of its own was given none): taken back from the
    // smallest remainders.
    if free < 0 {
        by_remainder.reverse();
    }
    let mut k = 0;
    while free != 0 {
        let s = by_remainder[k % f];
        if free > 0 {
            count[s] += 1;
            free -= 1;
        } else if count[s] > 0 {
            count[s] -= 1;
            free += 1;
        }
        k += 1;
    }
    let (mut arcs, mut is_fixed) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for k in 0..f {
        arcs.push(fixed_arcs[k]);
        is_fixed.push(true);
        for j in 1..=count[k] {
            arcs.push(fixed_arcs[k] + lengths[k] * j as f64 / (count[k] + 1) as f64);
            is_fixed.push(false);
        }
    }
    let even = ring.points_at(&arcs);
    let relaxed = ring.points_at(&ring.relaxed(arcs, &is_fixed));
    if spacing_ratio(&relaxed) <= spacing_ratio(&even) {
        relaxed
    } else {
        even
    }
}

/// Largest over smallest distance between neighbouring nodes of a closed polygon.
pub fn spacing_ratio(nodes: &[Point]) -> f64 {
    let m = nodes.len();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..m {
        let d = nodes[i].distance(nodes[(i + 1) % m]);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    hi / lo
}

/// The polyline oriented counter-clockwise on screen, rotated to start at three o'clock,
/// repeated start point at the end, zero-length segments removed.
struct Ring {
    points: Vec<Point>,
    /// Arc length from the start to each point.
    arc: Vec<f64>,
}

impl Ring {
    fn new(points: &[Point]) -> Ring {
        let mut pts = points.to_vec();
        if signed_area(&pts) > 0.0 {
            pts.reverse();
        }
        let (k, start) = three_oclock(&pts);
        let m = pts.len();
        let mut ring = vec![start];
        let mut last = start;
        for j in 1..=m {
            let p = pts[(k + j) % m];
            if p.distance(last) > 1e-12 && p.distance(start) > 1e-12 {
                ring.push(p);
                last = p;
            }
        }
        ring.push(start);
        Ring::closed(ring)
    }

    /// The ring of `points`, whose last repeats the first.
    fn closed(points: Vec<Point>) -> Ring {
        let arc = crate::geometry::cumulative_arc(&points, false);
        Ring { points, arc }
    }

    /// The same closed polyline started at its vertex j.
    fn starting_at(&self, j: usize) -> Ring {
        let m = self.points.len() - 1;
        Ring::closed((0..=m).map(|k| self.points[(j + k) % m]).collect())
    }

    fn length(&self) -> f64 {
        self.arc.last().copied().unwrap_or(0.0)
    }

    /// The point at arc length s ∈ [0, length].
    fn at(&self, s: f64) -> Point {
        let j = self
            .arc
            .partition_point(|&a| a <= s)
            .clamp(1, self.arc.len() - 1);
        let (a0, a1) = (self.arc[j - 1], self.arc[j]);
        let t = if a1 > a0 { (s - a0) / (a1 - a0) } else { 0.0 };
        self.points[j - 1].lerp(self.points[j], t.clamp(0.0, 1.0))
    }

    fn equal_arcs(&self, n: usize) -> Vec<f64> {
        let step = self.length() / n as f64;
        (0..n).map(|k| k as f64 * step).collect()
    }

    fn points_at(&self, s: &[f64]) -> Vec<Point> {
        s.iter().map(|&t| self.at(t)).collect()
    }

    /// Arc positions of the nodes adjusted towards equal chords (node 0 and those `fixed`
    /// stay): Gauss-Seidel
    /// sweeps, alternately forwards and backwards, each moving node i along the contour by half
    /// the difference of its two chords, |pᵢ pᵢ₊₁| − |pᵢ₋₁ pᵢ| (moving by δ lengthens one chord
    /// and shortens the other by about δ each), kept strictly between its neighbours. At the
    /// fixed point every node is as far from its predecessor as from its successor, so all N
    /// chords are equal.
    fn relaxed(&self, mut s: Vec<f64>, fixed: &[bool]) -> Vec<f64> {
        let n = s.len();
        let end = self.length();
        let mut p: Vec<Point> = s.iter().map(|&t| self.at(t)).collect();
        let tolerance = 1e-4 * end / n as f64;
        for sweep in 0..MAX_SWEEPS {
            let mut moved = 0.0f64;
            for k in 1..n {
                let i = if sweep % 2 == 0 { k } else { n - k };
                if fixed[i] {
                    continue;
                }
                let (prev, next) = (p[i - 1], p[(i + 1) % n]);
                let (lo, hi) = (s[i - 1], if i + 1 < n { s[i + 1] } else { end });
                let delta = 0.5 * (p[i].distance(next) - p[i].distance(prev));
                let margin = 0.05 * (hi - lo);
                let t = (s[i] + delta).clamp(lo + margin, hi - margin);
                moved = moved.max((t - s[i]).abs());
                s[i] = t;
                p[i] = self.at(t);
            }
            if moved < tolerance {
                break;
            }
        }
        s
    }
}

/// Most relaxation sweeps. The corrections are local (a corner's shortfall spreads over a few
/// neighbours), so the spacing is even long before the sweeps could carry length round the
/// whole contour; smooth contours stop after a sweep or two.
const MAX_SWEEPS: usize = 200;

/// The rightmost crossing of the closed polygon with the horizontal line through its area
/// centroid: (index of the segment's first vertex, crossing point).
fn three_oclock(points: &[Point]) -> (usize, Point) {
    let cy = area_centroid(points).y;
    let m = points.len();
    let mut best: Option<(usize, Point)> = None;
    for i in 0..m {
        let (a, b) = (points[i], points[(i + 1) % m]);
        if (a.y > cy) != (b.y > cy) {
            let x = a.x + (cy - a.y) / (b.y - a.y) * (b.x - a.x);
            if best.is_none_or(|(_, p)| x > p.x) {
                best = Some((i, Point::new(x, cy)));
            }
        }
    }
    best.unwrap_or_else(|| {
        let i = (0..m)
            .max_by(|&a, &b| points[a].x.total_cmp(&points[b].x))
            .unwrap_or(0);
        (i, points[i])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A fine polygon on the circle of radius r about c, clockwise on screen (positive
    /// shoelace), starting at an arbitrary angle.
    fn circle(c: Point, r: f64, m: usize, phase: f64) -> Vec<Point> {
        (0..m)
            .map(|k| {
                let a = phase + 2.0 * PI * k as f64 / m as f64;
                c + Point::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    #[test]
    fn centroid_of_a_rectangle() {
        let rect = [
            Point::new(1.0, 2.0),
            Point::new(7.0, 2.0),
            Point::new(7.0, 4.0),
            Point::new(1.0, 4.0),
        ];
        assert_eq!(area_centroid(&rect), Point::new(4.0, 3.0));
        // Vertex mean is biased by uneven vertices; the area centroid is not.
        let mut dense = rect.to_vec();
        dense.splice(1..1, (1..20).map(|k| Point::new(1.0 + 0.3 * k as f64, 2.0)));
        let c = area_centroid(&dense);
        assert!((c - Point::new(4.0, 3.0)).norm() < 1e-12);
    }

    #[test]
    fn circle_orientation_start_and_spacing() {
        let c = Point::new(50.0, 40.0);
        let nodes = resample(&circle(c, 20.0, 1000, 0.7), 60);
        assert_eq!(nodes.len(), 60);
        assert!(signed_area(&nodes) < 0.0, "counter-clockwise on screen");
        // Three o'clock, then upwards on screen (y decreasing).
        assert!(
            (nodes[0] - Point::new(70.0, 40.0)).norm() < 1e-3,
            "{:?}",
            nodes[0]
        );
        assert!(nodes[1].y < nodes[0].y);
        assert!(spacing_ratio(&nodes) < 1.0 + 1e-6);
        for p in &nodes {
            assert!(((*p - c).norm() - 20.0).abs() < 0.01);
        }
    }

    /// A square of 100 px with a notch of 40 × 55 px cut from its lower right (y down): its
    /// area centroid is at y = (10000·50 − 2200·72.5)/7800 = 43.65, so three o'clock is
    /// (100, 43.65), 1.35 px above the corner (100, 45).
    const NOTCHED: [Point; 6] = [
        Point::new(0.0, 0.0),
        Point::new(100.0, 0.0),
        Point::new(100.0, 45.0),
        Point::new(60.0, 45.0),
        Point::new(60.0, 100.0),
        Point::new(0.0, 100.0),
    ];

    #[test]
    fn kept_corners_are_nodes_and_the_others_spread_evenly_between_them() {
        // Without the corner next to three o'clock: node 0 stays at three o'clock and every
        // other corner is a node, exactly (they are vertices of the polygon).
        let kept: Vec<Point> = NOTCHED
            .iter()
            .copied()
            .filter(|p| p.y != 45.0 || p.x != 100.0)
            .collect();
        for n in [20, 40, 61] {
            let nodes = resample_keeping(&NOTCHED, n, &kept);
            assert_eq!(nodes.len(), n);
            assert!(
                nodes[0].distance(Point::new(100.0, 43.653_846)) < 1e-5,
                "{:?}",
                nodes[0]
            );
            for c in &kept {
                let d = nodes
                    .iter()
                    .map(|p| p.distance(*c))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    d < 1e-9,
                    "n = {n}: corner {c:?} {d} px from the nearest node"
                );
            }
            // Each side between corners gets whole spacings of its own; sides of 40 to 100 px
            // at spacings of 6.6-20 px leave chords within a factor 1.3 of one another.
            assert!(
                spacing_ratio(&nodes) < 1.3,
                "n = {n}: {}",
                spacing_ratio(&nodes)
            );
            assert!(signed_area(&nodes) < 0.0);
        }
        assert_eq!(resample_keeping(&NOTCHED, 40, &[]), resample(&NOTCHED, 40));
    }

    #[test]
    fn a_corner_next_to_three_oclock_takes_node_0() {
        // 1.35 px from three o'clock at a spacing of 10 px: a node at three o'clock beside a
        // node on the corner would leave a chord of 1.35 px, so node 0 moves onto the corner.
        let nodes = resample_keeping(&NOTCHED, 40, &NOTCHED);
        assert_eq!(nodes[0], Point::new(100.0, 45.0));
        for c in &NOTCHED {
            let d = nodes
                .iter()
                .map(|p| p.distance(*c))
                .fold(f64::INFINITY, f64::min);
            assert!(d < 1e-9, "corner {c:?} {d} px from the nearest node");
        }
        assert!(spacing_ratio(&nodes) < 1.3, "{}", spacing_ratio(&nodes));
    }

    #[test]
    fn triangle_corners_keep_chords_equal() {
        // Equal arcs would make the chord across a 60° corner half the others (sin 30°); the
        // relaxation brings every chord within a few per cent of the others (observed ≤ 1.02).
        let tri = [
            Point::new(0.0, 0.0),
            Point::new(100.0, 0.0),
            Point::new(50.0, 86.6),
        ];
        for n in [7, 30, 61, 100, 400] {
            let nodes = resample(&tri, n);
            assert_eq!(nodes.len(), n);
            assert!(
                spacing_ratio(&nodes) < 1.05,
                "n = {n}: {}",
                spacing_ratio(&nodes)
            );
            assert!(signed_area(&nodes) < 0.0);
        }
    }

    #[test]
    fn star_tips_keep_chords_even() {
        // Five-pointed star, 36° tips: equal arcs would shorten a chord to sin 18° = 0.31 of the
        // others (observed ≤ 1.03 after relaxation; the contract is 1.5).
        let star: Vec<Point> = (0..10)
            .map(|k| {
                let r = if k % 2 == 0 { 100.0 } else { 38.2 };
                let a = PI * k as f64 / 5.0;
                Point::new(r * a.sin(), -r * a.cos())
            })
            .collect();
        for n in [20, 60, 200] {
            let nodes = resample(&star, n);
            assert!(
                spacing_ratio(&nodes) < 1.1,
                "n = {n}: {}",
                spacing_ratio(&nodes)
            );
        }
    }

    #[test]
    fn start_is_stable_under_a_shift_of_the_trace_start() {
        let c = Point::new(0.0, 0.0);
        let a = resample(&circle(c, 10.0, 400, 0.0), 24);
        let b = resample(&circle(c, 10.0, 400, 1.234), 24);
        for (p, q) in a.iter().zip(&b) {
            assert!((*p - *q).norm() < 0.01, "{p:?} {q:?}");
        }
    }

    #[test]
    fn c_shape_with_centroid_outside() {
        // A "C" opening to the right: its centroid lies in the gap, outside the shape; the
        // line through it still meets the contour, furthest right on the inside of the C's back.
        let c_shape = [
            Point::new(0.0, 0.0),
            Point::new(0.0, 30.0),
            Point::new(30.0, 30.0),
            Point::new(30.0, 20.0),
            Point::new(10.0, 20.0),
            Point::new(10.0, 10.0),
            Point::new(30.0, 10.0),
            Point::new(30.0, 0.0),
        ];
        let nodes = resample(&c_shape, 40);
        assert_eq!(nodes[0], Point::new(10.0, 15.0));
        assert!(signed_area(&nodes) < 0.0);
        assert!(spacing_ratio(&nodes) < 1.5);
    }

    #[test]
    fn perimeter_of_a_square() {
        let sq = [
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.0),
            Point::new(3.0, 3.0),
            Point::new(0.0, 3.0),
        ];
        assert_eq!(perimeter(&sq), 12.0);
        // Marching-squares-like chamfers aside, the corners are right angles: even chords.
        let nodes = resample(&sq, 12);
        assert!(spacing_ratio(&nodes) < 1.1, "{}", spacing_ratio(&nodes));
    }
}
