//! Plane geometry: points, shapes (ordered node lists) and their normalised frame.
//!
//! Conventions (method.md §0): coordinates are image pixels with y pointing down; a closed
//! contour's node m-1 is adjacent to node 0; contours are stored counter-clockwise *as the image
//! shows them*, which with y down means a negative shoelace sum in raw coordinates.

use crate::contour::MAX_NODES;
use serde::{Deserialize, Serialize};
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A point or vector of the plane, in pixels unless stated otherwise.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(from = "[f64; 2]", into = "[f64; 2]")]
pub struct Point {
    /// Horizontal coordinate, growing to the right.
    pub x: f64,
    /// Vertical coordinate, growing downwards (image convention).
    pub y: f64,
}

impl Point {
    /// The point (x, y).
    pub const fn new(x: f64, y: f64) -> Point {
        Point { x, y }
    }

    /// Dot product.
    pub fn dot(self, o: Point) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// z component of the cross product `self × o`.
    pub fn cross(self, o: Point) -> f64 {
        self.x * o.y - self.y * o.x
    }

    /// Squared Euclidean norm.
    pub fn norm2(self) -> f64 {
        self.dot(self)
    }

    /// Euclidean norm.
    pub fn norm(self) -> f64 {
        self.norm2().sqrt()
    }

    /// Distance to another point.
    pub fn distance(self, o: Point) -> f64 {
        (self - o).norm()
    }

    /// Both coordinates are finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// Linear interpolation `self + t (o - self)`.
    pub fn lerp(self, o: Point, t: f64) -> Point {
        self + (o - self) * t
    }
}

impl From<[f64; 2]> for Point {
    fn from(p: [f64; 2]) -> Point {
        Point::new(p[0], p[1])
    }
}

impl From<Point> for [f64; 2] {
    fn from(p: Point) -> [f64; 2] {
        [p.x, p.y]
    }
}

impl Add for Point {
    type Output = Point;
    fn add(self, o: Point) -> Point {
        Point::new(self.x + o.x, self.y + o.y)
    }
}

impl AddAssign for Point {
    fn add_assign(&mut self, o: Point) {
        *self = *self + o;
    }
}

impl Sub for Point {
    type Output = Point;
    fn sub(self, o: Point) -> Point {
        Point::new(self.x - o.x, self.y - o.y)
    }
}

impl SubAssign for Point {
    fn sub_assign(&mut self, o: Point) {
        *self = *self - o;
    }
}

impl Mul<f64> for Point {
    type Output = Point;
    fn mul(self, s: f64) -> Point {
        Point::new(self.x * s, self.y * s)
    }
}

impl Div<f64> for Point {
    type Output = Point;
    fn div(self, s: f64) -> Point {
        Point::new(self.x / s, self.y / s)
    }
}

impl Neg for Point {
    type Output = Point;
    fn neg(self) -> Point {
        Point::new(-self.x, -self.y)
    }
}

/// Why a list of nodes is not a usable shape.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShapeError {
    /// Fewer nodes than an element needs.
    #[error("a shape needs at least 3 nodes, got {0} (sample the contour with more nodes)")]
    TooFewNodes(usize),
    /// More nodes than [`crate::contour::MAX_NODES`]: the model's dense 2m × 2m matrices
    /// (method.md §1) would not fit in memory.
    #[error("the shape has {nodes} nodes, more than the {max} a shape may have (resample the contour with fewer nodes)")]
    TooManyNodes {
        /// Nodes given.
        nodes: usize,
        /// [`crate::contour::MAX_NODES`].
        max: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("node {index} has a non-finite coordinate ({x}, {y}) (every coordinate must be a finite number)")]
    NonFinite {
        /// Index of the offending node.
        index: usize,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// Two nodes at (numerically) the same place make G singular.
    #[error(
        "nodes {first} and {second} coincide (remove duplicate nodes or resample the contour)"
    )]
    Duplicate {
        /// The earlier node.
        first: usize,
        /// The later node.
        second: usize,
    },
    /// All nodes of a closed shape on one line: it has no extent in one direction, and no
    /// inside. (An open curve may be straight.)
    #[error("all nodes lie on one line (a closed shape needs extent in two directions; a straight open curve is given with \"closed\": false)")]
    Collinear,
    /// A coordinate beyond [`MAX_COORDINATE`]: squared distances would overflow f64.
    #[error("node {index} at ({x:e}, {y:e}) is too far from the origin (give pixel coordinates within ±1e9)")]
    TooFar {
        /// Index of the offending node.
        index: usize,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// The nodes are distinct but spread over less than f64 can resolve at their position.
    #[error("the shape is only {size:.3e} px across at coordinates up to {reach:.3e} px, too small to model (give a shape at least {min:.3e} px across)")]
    TooSmall {
        /// RMS distance of the nodes to their centroid, in pixels.
        size: f64,
        /// Largest |coordinate|, in pixels.
        reach: f64,
        /// The smallest size accepted there: [`MIN_RELATIVE_SIZE`] × max(1, reach).
        min: f64,
    },
}

/// Largest |coordinate| of a node, in pixels: far beyond any image ([`crate::io::image`] allows
/// 8192 px a side), and far enough from f64's range that sums of squared distances stay finite.
pub const MAX_COORDINATE: f64 = 1e9;

/// Smallest size of a shape (RMS distance to its centroid) relative to its largest coordinate
/// (or 1 px): below it the normalised nodes (method.md §0) keep fewer than ~6 significant
/// digits, and their second moments may underflow.
pub const MIN_RELATIVE_SIZE: f64 = 1e-9;

/// An ordered list of nodes in pixels: the object's contour (method.md §0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Shape {
    /// The nodes, in contour order.
    pub nodes: Vec<Point>,
    /// Whether node m-1 is adjacent to node 0.
    pub closed: bool,
}

impl Shape {
    /// A closed shape from nodes, validated: at least 3 nodes, all finite, no two coinciding
    /// (relative to the shape's size), not all collinear.
    pub fn new(nodes: Vec<Point>) -> Result<Shape, ShapeError> {
        Shape::with_closed(nodes, true)
    }

    /// A shape, closed or open, validated as [`Shape::new`], except that an open curve may be
    /// straight: a line of Gaussians is a body as any other (the element's integrals run over
    /// the whole plane, method.md §1), and a line morphs into an arc and back.
    pub fn with_closed(nodes: Vec<Point>, closed: bool) -> Result<Shape, ShapeError> {
        match validate(&nodes) {
            Err(ShapeError::Collinear) if !closed => {}
            other => other?,
        }
        Ok(Shape { nodes, closed })
    }

    /// Number of nodes m.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when there are no nodes (never for a validated shape).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Arithmetic mean of the nodes.
    pub fn centroid(&self) -> Point {
        centroid(&self.nodes)
    }

    /// Signed shoelace area in raw (y-down) coordinates. Negative for a contour that runs
    /// counter-clockwise as the image shows it.
    pub fn signed_area(&self) -> f64 {
        signed_area(&self.nodes)
    }

    /// Enclosed area in px², whatever the orientation.
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    /// True when the contour runs counter-clockwise as the image shows it (method.md §0).
    pub fn is_counter_clockwise(&self) -> bool {
        self.signed_area() < 0.0
    }

    /// The same shape running counter-clockwise as the image shows it, keeping node 0 first.
    pub fn to_counter_clockwise(&self) -> Shape {
        if self.is_counter_clockwise() {
            return self.clone();
        }
        self.reversed()
    }

    /// The same contour walked the other way round from the same first node: node k is node
    /// [`reversed_index`]`(k, m)` of this one.
    pub fn reversed(&self) -> Shape {
        Shape {
            nodes: reversed_nodes(&self.nodes),
            closed: self.closed,
        }
    }

    /// Mean distance between neighbouring nodes (including m-1 → 0 when closed), in pixels.
    /// σ is given relative to it (method.md §0).
    pub fn mean_spacing(&self) -> f64 {
        let segs = self.segment_lengths();
        segs.iter().sum::<f64>() / segs.len().max(1) as f64
    }

    /// Lengths of the segments between neighbouring nodes, in contour order.
    pub fn segment_lengths(&self) -> Vec<f64> {
        let m = self.nodes.len();
        let count = if self.closed { m } else { m.saturating_sub(1) };
        (0..count)
            .map(|i| self.nodes[i].distance(self.nodes[(i + 1) % m]))
            .collect()
    }

    /// Total contour length in pixels.
    pub fn perimeter(&self) -> f64 {
        self.segment_lengths().iter().sum()
    }

    /// The frame of method.md §0: centroid and RMS distance of the nodes to it.
    pub fn normalization(&self) -> Normalization {
        Normalization::of(&self.nodes)
    }

    /// The nodes in a given normalised frame.
    pub fn normalized_nodes(&self, frame: &Normalization) -> Vec<Point> {
        self.nodes.iter().map(|&p| frame.to_normalized(p)).collect()
    }

    /// True when two non-adjacent segments of the closed polyline cross (O(m²), exact
    /// orientation tests).
    pub fn self_intersects(&self) -> bool {
        polyline_self_intersects(&self.nodes, self.closed)
    }
}

fn validate(nodes: &[Point]) -> Result<(), ShapeError> {
    if nodes.len() < 3 {
        return Err(ShapeError::TooFewNodes(nodes.len()));
    }
    if nodes.len() > MAX_NODES {
        return Err(ShapeError::TooManyNodes {
            nodes: nodes.len(),
            max: MAX_NODES,
        });
    }
    for (index, p) in nodes.iter().enumerate() {
        if !p.is_finite() {
            return Err(ShapeError::NonFinite {
                index,
                x: p.x,
                y: p.y,
            });
        }
    }
    if let Some(index) = nodes
        .iter()
        .position(|p| p.x.abs() > MAX_COORDINATE || p.y.abs() > MAX_COORDINATE)
    {
        let p = nodes[index];
        return Err(ShapeError::TooFar {
            index,
            x: p.x,
            y: p.y,
        });
    }
    let frame = Normalization::of(nodes);
    let reach = nodes
        .iter()
        .fold(0.0f64, |r, p| r.max(p.x.abs()).max(p.y.abs()));
    let min = MIN_RELATIVE_SIZE * reach.max(1.0);
    if frame.scale < min {
        if nodes.iter().all(|&p| p == nodes[0]) {
            return Err(ShapeError::Duplicate {
                first: 0,
                second: 1,
            });
        }
        return Err(ShapeError::TooSmall {
            size: frame.scale,
            reach,
            min,
        });
    }
    // Two nodes closer than 1e-9 of the shape's size make G exactly singular in f64.
    let tol2 = (1e-9 * frame.scale).powi(2);
    let mut order: Vec<usize> = (0..nodes.len()).collect();
    order.sort_by(|&a, &b| nodes[a].x.total_cmp(&nodes[b].x));
    for w in 0..order.len() {
        for v in order.iter().skip(w + 1) {
            let (a, b) = (nodes[order[w]], nodes[*v]);
            if (b.x - a.x).powi(2) > tol2 {
                break;
            }
            if (b - a).norm2() <= tol2 {
                let (first, second) = (order[w].min(*v), order[w].max(*v));
                return Err(ShapeError::Duplicate { first, second });
            }
        }
    }
    // Collinear: the smaller principal second moment vanishes relative to the larger one.
    let c = frame.centroid;
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for &p in nodes {
        let d = p - c;
        sxx += d.x * d.x;
        syy += d.y * d.y;
        sxy += d.x * d.y;
    }
    let tr = sxx + syy;
    let det = sxx * syy - sxy * sxy;
    if det <= 1e-12 * tr * tr {
        return Err(ShapeError::Collinear);
    }
    Ok(())
}

/// The chord from node i's neighbour before it to the one after it, one-sided at the ends of
/// an open contour: the contour's direction at node i (increasing index), not normalised.
pub fn neighbour_chord(nodes: &[Point], i: usize, closed: bool) -> Point {
    let m = nodes.len();
    let (prev, next) = if closed {
        (nodes[(i + m - 1) % m], nodes[(i + 1) % m])
    } else {
        (nodes[i.saturating_sub(1)], nodes[(i + 1).min(m - 1)])
    };
    next - prev
}

/// Arithmetic mean of points (the origin for an empty slice).
pub fn centroid(points: &[Point]) -> Point {
    if points.is_empty() {
        return Point::default();
    }
    let sum = points.iter().fold(Point::default(), |s, &p| s + p);
    sum / points.len() as f64
}

/// Whether two closed contours run round in opposite directions (their signed areas have
/// opposite signs; a contour of zero area has no direction and runs with any).
pub fn opposite_turns(a: &[Point], b: &[Point]) -> bool {
    signed_area(a) * signed_area(b) < 0.0
}

/// The nodes of a contour walked the other way round from the same first node: node k is
/// node [`reversed_index`]`(k, n)` of `nodes`.
pub fn reversed_nodes(nodes: &[Point]) -> Vec<Point> {
    let mut out = nodes.to_vec();
    if !out.is_empty() {
        out[1..].reverse();
    }
    out
}

/// The node of a contour of `n` nodes that is node `k` of the contour walked the other way
/// round from the same first node: (n − k) mod n, its own inverse.
pub fn reversed_index(k: usize, n: usize) -> usize {
    (n - k % n) % n
}

/// Whether `p` lies inside the closed polygon `polygon` by the even-odd (crossing-number)
/// rule: a ray from `p` towards +x crosses its edges an odd number of times. Any winding and
/// self-crossing polygons alike; a point exactly on an edge may fall either way.
pub fn contains(polygon: &[Point], p: Point) -> bool {
    let n = polygon.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
    }
    inside
}

/// Signed shoelace area of a closed polygon, in raw coordinates.
pub fn signed_area(points: &[Point]) -> f64 {
    let m = points.len();
    (0..m)
        .map(|i| points[i].cross(points[(i + 1) % m]))
        .sum::<f64>()
        * 0.5
}

/// The distance from `p` to the polyline `points` (closed: the last point joins the first),
/// in the points' units: to the nearest point of its nearest segment; the distance to the one
/// point of a single-point polyline, infinite for an empty one.
pub fn distance_to_polyline(p: Point, points: &[Point], closed: bool) -> f64 {
    let m = points.len();
    if m == 1 {
        return p.distance(points[0]);
    }
    let segments = if closed { m } else { m.saturating_sub(1) };
    (0..segments)
        .map(|i| p.distance(closest_on_segment(p, points[i], points[(i + 1) % m])))
        .fold(f64::INFINITY, f64::min)
}

/// Arc length from the first point to each point of the polyline, in the points' units: one
/// entry per point, the first 0, and with `closed` one more, the perimeter (back round to the
/// first point).
pub fn cumulative_arc(points: &[Point], closed: bool) -> Vec<f64> {
    let n = points.len();
    let mut arc = Vec::with_capacity(n + 1);
    arc.push(0.0);
    let edges = if closed { n } else { n.saturating_sub(1) };
    for i in 0..edges {
        arc.push(arc[i] + points[i].distance(points[(i + 1) % n]));
    }
    arc
}

/// Which points of the open polyline `points` to keep so that dropping the others moves none
/// by more than `tolerance` from the chord that replaces it (Douglas–Peucker: the point
/// furthest from the chord, the first of equals, is kept and both halves done again); the
/// ends are kept.
pub fn douglas_peucker(points: &[Point], tolerance: f64) -> Vec<bool> {
    fn mark(points: &[Point], lo: usize, hi: usize, tolerance: f64, keep: &mut [bool]) {
        if hi <= lo + 1 {
            return;
        }
        let (a, b) = (points[lo], points[hi]);
        let (far, gap) = (lo + 1..hi)
            .map(|i| (i, points[i].distance(closest_on_segment(points[i], a, b))))
            .fold((lo, 0.0), |best, x| if x.1 > best.1 { x } else { best });
        if gap > tolerance {
            keep[far] = true;
            mark(points, lo, far, tolerance, keep);
            mark(points, far, hi, tolerance, keep);
        }
    }
    let mut keep = vec![false; points.len()];
    if let Some(last) = points.len().checked_sub(1) {
        keep[0] = true;
        keep[last] = true;
        mark(points, 0, last, tolerance, &mut keep);
    }
    keep
}

/// The point of the segment from `a` to `b` nearest `p` (`a` when the segment is a point).
pub fn closest_on_segment(p: Point, a: Point, b: Point) -> Point {
    let ab = b - a;
    let len2 = ab.norm2();
    let s = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + ab * s
}

/// True when two non-adjacent segments of the polyline cross (exact orientation tests).
///
/// A sweep over x: segments sorted by their left end, each tested only against the ones after
/// it whose x-range overlaps its own, so that a trajectory of thousands of nodes can be checked
/// at every step (typically O(m √m) tests rather than m²/2).
pub fn polyline_self_intersects(points: &[Point], closed: bool) -> bool {
    let m = points.len();
    let segs = if closed { m } else { m.saturating_sub(1) };
    let seg = |i: usize| (points[i], points[(i + 1) % m]);
    let left = |i: usize| points[i].x.min(points[(i + 1) % m].x);
    let mut order: Vec<usize> = (0..segs).collect();
    order.sort_by(|&i, &j| left(i).total_cmp(&left(j)));
    for (k, &i) in order.iter().enumerate() {
        let (a, b) = seg(i);
        let right = a.x.max(b.x);
        for &j in &order[k + 1..] {
            if left(j) > right {
                break;
            }
            let (lo, hi) = (i.min(j), i.max(j));
            if hi - lo == 1 || (closed && lo == 0 && hi == segs - 1) {
                continue;
            }
            let (c, d) = seg(j);
            if segments_intersect(a, b, c, d) {
                return true;
            }
        }
    }
    false
}

fn segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool {
    let d1 = (b - a).cross(c - a);
    let d2 = (b - a).cross(d - a);
    let d3 = (d - c).cross(a - c);
    let d4 = (d - c).cross(b - c);
    (d1 * d2 < 0.0) && (d3 * d4 < 0.0)
}

/// Stacks points in the layout [x₁..x_m, y₁..y_m] (method.md §0).
pub fn stack(points: &[Point]) -> nalgebra::DVector<f64> {
    let m = points.len();
    nalgebra::DVector::from_fn(
        2 * m,
        |r, _| {
            if r < m {
                points[r].x
            } else {
                points[r - m].y
            }
        },
    )
}

/// Splits a vector in the layout [x₁..x_m, y₁..y_m] into points.
pub fn unstack(v: &nalgebra::DVector<f64>) -> Vec<Point> {
    let m = v.len() / 2;
    (0..m).map(|i| Point::new(v[i], v[m + i])).collect()
}

/// The normalised frame of method.md §0: p_norm = (p − centroid) / scale.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normalization {
    /// Centroid of the nodes, in pixels.
    pub centroid: Point,
    /// Length scale L in pixels: RMS distance of the nodes to the centroid.
    pub scale: f64,
}

/// A turn of the plane about the origin by θ radians, counter-clockwise as the image shows it.
/// In raw (y-down) coordinates that is the matrix [[cos θ, sin θ], [−sin θ, cos θ]].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turn {
    /// cos θ.
    pub cos: f64,
    /// sin θ.
    pub sin: f64,
}

impl Turn {
    /// The turn by `angle_rad` radians.
    pub fn new(angle_rad: f64) -> Turn {
        let (sin, cos) = angle_rad.sin_cos();
        Turn { cos, sin }
    }

    /// The turn by −θ, which undoes this one.
    pub fn inverse(&self) -> Turn {
        Turn {
            cos: self.cos,
            sin: -self.sin,
        }
    }

    /// The image of a point or vector.
    pub fn apply(&self, p: Point) -> Point {
        Point::new(
            self.cos * p.x + self.sin * p.y,
            -self.sin * p.x + self.cos * p.y,
        )
    }
}

/// `points` in their own normalised frame (method.md §0: about the centroid, in units of the
/// RMS radius), or only about the centroid when all coincide, which a valid shape never does.
pub fn normalised(points: &[Point]) -> Vec<Point> {
    let frame = Normalization::of(points);
    points
        .iter()
        .map(|&p| {
            if frame.scale > 0.0 {
                frame.to_normalized(p)
            } else {
                p - frame.centroid
            }
        })
        .collect()
}

impl Normalization {
    /// The frame of a set of points: centroid and RMS distance to it.
    pub fn of(points: &[Point]) -> Normalization {
        let c = centroid(points);
        let n = points.len().max(1) as f64;
        let rms = (points.iter().map(|&p| (p - c).norm2()).sum::<f64>() / n).sqrt();
        Normalization {
            centroid: c,
            scale: rms,
        }
    }

    /// Pixels → normalised units.
    pub fn to_normalized(&self, p: Point) -> Point {
        (p - self.centroid) / self.scale
    }

    /// Normalised units → pixels.
    pub fn to_pixels(&self, p: Point) -> Point {
        p * self.scale + self.centroid
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn containment_is_the_even_odd_rule_either_way_round() {
        // An L (concave), both windings, and a bow tie whose crossing leaves two lobes.
        let l = [
            (0.0, 0.0),
            (3.0, 0.0),
            (3.0, 1.0),
            (1.0, 1.0),
            (1.0, 3.0),
            (0.0, 3.0),
        ]
        .map(|(x, y)| Point::new(x, y));
        let mut back = l;
        back.reverse();
        for poly in [&l[..], &back[..]] {
            assert!(contains(poly, Point::new(0.5, 2.5)) && contains(poly, Point::new(2.5, 0.5)));
            // The L's notch, and beyond it on either side.
            assert!(!contains(poly, Point::new(2.0, 2.0)));
            assert!(
                !contains(poly, Point::new(-0.5, 0.5)) && !contains(poly, Point::new(3.5, 0.5))
            );
        }
        let bow = [(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)].map(|(x, y)| Point::new(x, y));
        assert!(contains(&bow, Point::new(0.3, 1.0)) && contains(&bow, Point::new(1.7, 1.0)));
        assert!(!contains(&bow, Point::new(1.0, 0.3)) && !contains(&bow, Point::new(1.0, 1.7)));
        assert!(!contains(&[], Point::new(0.0, 0.0)));
    }

    #[test]
    fn distance_to_a_polyline_is_to_its_nearest_segment() {
        let square = [
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(0.0, 2.0),
        ];
        // Inside, nearest the left side; beyond a corner; on an edge.
        assert_eq!(
            distance_to_polyline(Point::new(0.5, 1.0), &square, true),
            0.5
        );
        assert_eq!(
            distance_to_polyline(Point::new(5.0, 6.0), &square, true),
            5.0
        );
        assert_eq!(
            distance_to_polyline(Point::new(1.0, 2.0), &square, true),
            0.0
        );
        // Open, the closing side 3-0 is not there: (-1, 1) is nearest the corner (0, 0).
        let open = distance_to_polyline(Point::new(-1.0, 1.0), &square, false);
        assert!((open - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(
            distance_to_polyline(Point::new(3.0, 4.0), &square[..1], true),
            5.0
        );
        assert!(distance_to_polyline(Point::new(3.0, 4.0), &[], true).is_infinite());
    }
    #[test]
    fn a_turn_s_inverse_undoes_it() {
        for angle in [0.0, 0.4, -2.5, 3.1] {
            let turn = Turn::new(angle);
            let p = Point::new(3.0, -7.5);
            // Two 2 × 2 products of unit-norm rows: a few ulps of |p| ≈ 8.
            assert!((turn.inverse().apply(turn.apply(p)) - p).norm() < 1e-14);
            assert!((turn.apply(turn.inverse().apply(p)) - p).norm() < 1e-14);
            assert_eq!(turn.inverse().apply(Point::new(1.0, 0.0)).x, angle.cos());
        }
    }

    #[test]
    fn a_contour_walked_the_other_way_round_keeps_node_0_and_turns_the_other_way() {
        let s = Shape::new(square()).unwrap();
        let r = s.reversed();
        assert!(opposite_turns(&s.nodes, &r.nodes) && !opposite_turns(&s.nodes, &s.nodes));
        assert_eq!(r.reversed(), s);
        for k in 0..4 {
            assert_eq!(r.nodes[k], s.nodes[reversed_index(k, 4)]);
            assert_eq!(reversed_index(reversed_index(k, 4), 4), k);
        }
        // A contour of no area has no direction.
        let flat = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(2.0, 0.0),
        ];
        assert!(!opposite_turns(&flat, &s.nodes));
    }

    fn square() -> Vec<Point> {
        // Counter-clockwise on screen (y down): right, up, left, down.
        vec![
            Point::new(0.0, 0.0),
            Point::new(0.0, 10.0),
            Point::new(10.0, 10.0),
            Point::new(10.0, 0.0),
        ]
    }

    #[test]
    fn orientation_and_area() {
        let s = Shape::new(square()).unwrap();
        assert_eq!(s.area(), 100.0);
        assert!(s.is_counter_clockwise());
        let mut rev = square();
        rev.reverse();
        let r = Shape::new(rev).unwrap();
        assert!(!r.is_counter_clockwise());
        assert!(r.to_counter_clockwise().is_counter_clockwise());
        assert_eq!(r.to_counter_clockwise().nodes[0], r.nodes[0]);
    }

    #[test]
    fn normalization_round_trip() {
        let s = Shape::new(square()).unwrap();
        let f = s.normalization();
        assert_eq!(f.centroid, Point::new(5.0, 5.0));
        assert!((f.scale - 50f64.sqrt()).abs() < 1e-12);
        for &p in &s.nodes {
            let q = f.to_pixels(f.to_normalized(p));
            assert!((q - p).norm() < 1e-12);
        }
        let rms = (s
            .normalized_nodes(&f)
            .iter()
            .map(|p| p.norm2())
            .sum::<f64>()
            / 4.0)
            .sqrt();
        assert!((rms - 1.0).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_nodes() {
        assert_eq!(
            Shape::new(vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)]),
            Err(ShapeError::TooFewNodes(2))
        );
        let mut nan = square();
        nan[2].y = f64::NAN;
        assert!(matches!(
            Shape::new(nan),
            Err(ShapeError::NonFinite { index: 2, .. })
        ));
        let mut dup = square();
        dup[3] = dup[1];
        assert_eq!(
            Shape::new(dup),
            Err(ShapeError::Duplicate {
                first: 1,
                second: 3
            })
        );
        let line: Vec<Point> = (0..5)
            .map(|i| Point::new(i as f64, 2.0 * i as f64))
            .collect();
        assert_eq!(Shape::new(line.clone()), Err(ShapeError::Collinear));
        // An open curve may be straight.
        assert!(Shape::with_closed(line, false).is_ok());
    }

    #[test]
    fn rejects_coordinates_out_of_range() {
        // Found by the junk-node property test: at 1e300 the squared distances overflow and
        // every pair looked coincident; at 1e-160 the second moments underflow and the shape
        // looked collinear.
        let huge = square().into_iter().map(|p| p * 1e300).collect();
        assert!(matches!(
            Shape::new(huge),
            Err(ShapeError::TooFar { index: 1, .. })
        ));
        let tiny = square().into_iter().map(|p| p * 1e-160).collect();
        assert!(matches!(Shape::new(tiny), Err(ShapeError::TooSmall { .. })));
        // Far out but of a reasonable size, and small but near the origin, are fine.
        let far = square()
            .into_iter()
            .map(|p| p + Point::new(9e8, -9e8))
            .collect();
        assert!(Shape::new(far).is_ok());
        let small = square().into_iter().map(|p| p * 1e-6).collect();
        assert!(Shape::new(small).is_ok());
    }

    #[test]
    fn rejects_more_nodes_than_a_model_can_hold() {
        // Without the limit a shape file of 10⁵ nodes on two vertical lines made the duplicate
        // search quadratic, and the model then asked for 2 × 2m × 2m × 8 bytes = 640 GB.
        let nodes: Vec<Point> = (0..100_000)
            .map(|i| Point::new(f64::from(i % 2), f64::from(i / 2)))
            .collect();
        assert_eq!(
            Shape::new(nodes),
            Err(ShapeError::TooManyNodes {
                nodes: 100_000,
                max: MAX_NODES
            })
        );
        let ring = crate::examples::ellipse(Point::new(0.0, 0.0), 1e4, 1e4, 0.0, MAX_NODES);
        assert!(Shape::new(ring).is_ok());
    }

    #[test]
    fn self_intersection() {
        let s = Shape::new(square()).unwrap();
        assert!(!s.self_intersects());
        let bow = Shape::new(vec![
            Point::new(0.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(10.0, 0.0),
            Point::new(0.0, 10.0),
        ])
        .unwrap();
        assert!(bow.self_intersects());
    }

    #[test]
    fn sweep_finds_the_crossings_that_testing_every_pair_finds() {
        // Random polylines, some simple and many not: the sweep must agree with the plain
        // test of every non-adjacent pair, closed and open.
        let brute = |p: &[Point], closed: bool| {
            let m = p.len();
            let segs = if closed { m } else { m - 1 };
            (0..segs).any(|i| {
                ((i + 2)..segs).any(|j| {
                    !(closed && i == 0 && j == m - 1)
                        && segments_intersect(p[i], p[(i + 1) % m], p[j], p[(j + 1) % m])
                })
            })
        };
        let mut rng = fastrand::Rng::with_seed(5);
        let (mut crossing, mut simple) = (0, 0);
        for _ in 0..400 {
            let m = rng.usize(3..40);
            let wobble = rng.f64();
            let points: Vec<Point> = (0..m)
                .map(|i| {
                    // Angles jittered by up to ±2 node spacings: some nodes swap order.
                    let t = std::f64::consts::TAU * (i as f64 + 4.0 * wobble * (rng.f64() - 0.5))
                        / m as f64;
                    let r = 10.0 * (1.0 + wobble * (rng.f64() - 0.5));
                    Point::new(r * t.cos(), r * t.sin())
                })
                .collect();
            for closed in [true, false] {
                let want = brute(&points, closed);
                assert_eq!(polyline_self_intersects(&points, closed), want);
                if want {
                    crossing += 1;
                } else {
                    simple += 1;
                }
            }
        }
        assert!(crossing > 50 && simple > 50, "{crossing} {simple}");
    }
}
