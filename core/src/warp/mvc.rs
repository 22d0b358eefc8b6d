//! The backward map of the image morph: mean-value coordinates of a contour inside a fixed
//! rectangle (method.md §9).
//!
//! A point p of the frame, whose shape is the polygon S (nodes s_i), is given its mean-value
//! coordinates λ_i(p) (Floater 2003, in the signed form of Hormann & Floater 2006, "Mean value
//! coordinates for arbitrary planar polygons"): with d_i = s_i − p, r_i = |d_i| and α_i the
//! signed angle between d_i and d_{i+1},
//!
//! w_i = (tan(α_{i−1}/2) + tan(α_i/2)) / r_i,  λ_i = w_i / Σ_j w_j,
//!
//! tan(α_i/2) = (d_i × d_{i+1}) / (r_i r_{i+1} + d_i · d_{i+1}). The source point is then
//! ψ(p) = Σ_i λ_i(p) x_i with x_i the nodes of the source shape (same order). The λ reproduce
//! linear functions (Σ λ_i s_i = p) and are linear along each edge, so ψ takes S's boundary
//! exactly onto the source polygon's, edge by edge, and is the identity when the two shapes
//! are the same.
//!
//! **Outside.** Beyond S the signed coordinates of the polygon alone change sign and their sum
//! can vanish, so they are not used there: the map outside is [`super::ring`], which matches
//! this one on S (both are linear along each edge there) and fades to the identity.

use super::ring::Ring;
use crate::geometry::{contains, Point};

/// Where a point lies with respect to the cage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Region {
    /// Inside the frame's contour.
    Inside,
    /// Outside the contour, within the bounding box of the fall-off (the map may move it).
    Ring,
    /// Farther than the fall-off length from the contour's bounding box: the identity.
    Outside,
}

/// ψ: the frame's plane to the source's (module documentation).
#[derive(Clone, Debug)]
pub(crate) struct MeanValueMap {
    frame: Vec<Point>,
    source: Vec<Point>,
    ring: Ring,
    /// The frame's bounding box grown by the fall-off length.
    min: Point,
    max: Point,
}

impl MeanValueMap {
    /// The map taking polygon `frame` onto polygon `source` (same length, at least 3 nodes),
    /// fading to the identity outside over at least `falloff` pixels and on the border of a
    /// frame of `size` (width, height) pixels ([`Ring`]).
    pub(crate) fn new(
        frame: &[Point],
        source: &[Point],
        falloff: f64,
        size: (f64, f64),
    ) -> MeanValueMap {
        let ring = Ring::new(frame, source, falloff, size);
        let grow = Point::new(ring.length(), ring.length());
        let min = frame.iter().fold(Point::new(f64::MAX, f64::MAX), |m, p| {
            Point::new(m.x.min(p.x), m.y.min(p.y))
        }) - grow;
        let max = frame.iter().fold(Point::new(f64::MIN, f64::MIN), |m, p| {
            Point::new(m.x.max(p.x), m.y.max(p.y))
        }) + grow;
        MeanValueMap {
            frame: frame.to_vec(),
            source: source.to_vec(),
            ring,
            min,
            max,
        }
    }

    /// Where `p` lies: inside the frame's contour (crossing-number rule), outside it but within
    /// the fall-off's bounding box, or beyond that box.
    pub(crate) fn region(&self, p: Point) -> Region {
        if p.x <= self.min.x || p.y <= self.min.y || p.x >= self.max.x || p.y >= self.max.y {
            return Region::Outside;
        }
        if contains(&self.frame, p) {
            Region::Inside
        } else {
            Region::Ring
        }
    }

    /// ψ(p): the source point shown at frame point `p`, pixels.
    pub(crate) fn map(&self, p: Point) -> Point {
        match self.region(p) {
            Region::Outside => p,
            Region::Ring => p + self.ring.displacement(p),
            Region::Inside => {
                let mut sum = Accumulator::default();
                if let Some(exact) = sum.add(p, &self.frame, &self.source) {
                    return exact;
                }
                if sum.weight.abs() > 0.0 && sum.weight.is_finite() {
                    sum.point * (1.0 / sum.weight)
                } else {
                    p
                }
            }
        }
    }
}

/// Σ w_i x_i and Σ w_i over the polygons of a cage.
#[derive(Default)]
struct Accumulator {
    point: Point,
    weight: f64,
}

impl Accumulator {
    /// Adds polygon `cage` (source values `values`) seen from `p`; returns the value itself
    /// when `p` is on the polygon (a node, or an edge, where tan(α/2) has no limit).
    fn add(&mut self, p: Point, cage: &[Point], values: &[Point]) -> Option<Point> {
        let n = cage.len();
        let d = |i: usize| cage[i % n] - p;
        let r0 = d(0).norm();
        let (mut r, mut di) = (r0, d(0));
        if r == 0.0 {
            return Some(values[0]);
        }
        // tan(α_{n−1}/2), the edge into node 0, then each edge from node i in turn.
        let last = half_tangent(d(n - 1), d(n - 1).norm(), di, r0);
        let mut before = match last {
            Edge::On(f) => return Some(values[n - 1].lerp(values[0], f)),
            Edge::Off(t) => t,
        };
        for i in 0..n {
            let next = d(i + 1);
            let rn = if i + 1 == n { r0 } else { next.norm() };
            if rn == 0.0 {
                return Some(values[(i + 1) % n]);
            }
            let after = match half_tangent(di, r, next, rn) {
                Edge::On(f) => return Some(values[i].lerp(values[(i + 1) % n], f)),
                Edge::Off(t) => t,
            };
            let w = (before + after) / r;
            self.point += values[i] * w;
            self.weight += w;
            (before, di, r) = (after, next, rn);
        }
        None
    }
}

/// tan(α/2) of the signed angle α from `a` to `b`, or the point's place along the edge.
enum Edge {
    Off(f64),
    /// On the edge, at this fraction of the way from its first node.
    On(f64),
}

/// tan(α/2) = (a × b) / (|a||b| + a · b) for the vectors `a`, `b` from the point to an edge's
/// nodes, lengths `ra`, `rb`: stable except at α = ±π, where the point is on the edge.
fn half_tangent(a: Point, ra: f64, b: Point, rb: f64) -> Edge {
    let (cross, dot) = (a.cross(b), a.dot(b));
    let den = ra * rb + dot;
    if den <= 1e-12 * ra * rb {
        Edge::On(ra / (ra + rb))
    } else {
        Edge::Off(cross / den)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{ellipse, flower};

    #[test]
    fn the_same_shape_gives_the_identity_and_linear_functions_are_reproduced() {
        let s = flower(Point::new(100.0, 90.0), 50.0, 5, 0.3, 40);
        let map = MeanValueMap::new(&s, &s, 30.0, (1000.0, 1000.0));
        for (x, y) in [
            (100.0, 90.0),
            (60.5, 70.25),
            (140.0, 140.0),
            (10.0, 10.0),
            (171.0, 95.0),
        ] {
            let p = Point::new(x, y);
            // Σ λ_i s_i = p: rounding of sums of ~40 terms of size ~100, relative 1e-15.
            assert!((map.map(p) - p).norm() < 1e-9, "{p:?}");
        }
        // An affine source: ψ is that affine map inside (λ reproduce linear functions).
        let affine = |p: Point| Point::new(1.2 * p.x + 0.3 * p.y + 5.0, -0.1 * p.x + 0.9 * p.y);
        let moved: Vec<Point> = s.iter().map(|&p| affine(p)).collect();
        let map = MeanValueMap::new(&s, &moved, 30.0, (1000.0, 1000.0));
        let p = Point::new(104.0, 85.0);
        assert_eq!(map.region(p), Region::Inside);
        assert!((map.map(p) - affine(p)).norm() < 1e-9);
    }

    #[test]
    fn the_boundary_goes_edge_by_edge_from_both_sides() {
        let s = ellipse(Point::new(100.0, 100.0), 50.0, 40.0, 0.0, 30);
        let x = flower(Point::new(110.0, 95.0), 45.0, 4, 0.3, 30);
        let map = MeanValueMap::new(&s, &x, 20.0, (1000.0, 1000.0));
        for i in 0..30 {
            let (a, b) = (s[i], s[(i + 1) % 30]);
            for f in [0.0, 0.3, 0.5] {
                let want = x[i].lerp(x[(i + 1) % 30], f);
                // A point just inside or outside the edge: ψ is continuous there, so within
                // a small multiple of the 1e-6 px offset times |∇ψ| (a few units).
                let p = a.lerp(b, f);
                let normal = Point::new(b.y - a.y, a.x - b.x) * (1e-6 / (b - a).norm());
                for q in [p, p + normal, p - normal] {
                    assert!((map.map(q) - want).norm() < 1e-4, "edge {i} at {f}");
                }
            }
        }
        // Beyond the fall-off's box: the identity.
        let (lo, hi) = (map.min, map.max);
        for p in [
            Point::new(lo.x - 1e-9, 100.0),
            Point::new(120.0, hi.y + 1.0),
        ] {
            assert_eq!(map.map(p), p);
        }
    }
}
