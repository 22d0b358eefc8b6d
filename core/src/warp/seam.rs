//! Where the morph's final shape lies along the target's own contour (method.md §9): the seam
//! that lets image B be mapped onto an in-between outline edge by edge with all of B's
//! outline, not only the chords between the nodes the morph moved there.
//!
//! The morph moves A's n nodes onto B, but B's contour has its own m nodes, and where A's nodes
//! are spread unevenly over B (several nodes on one side, few on another, unmatched nodes
//! placed by eq. 21), the chords of the final shape S_T cut pieces off B's outline. Those
//! pieces would fall outside every in-between outline and show as a ghost of B in the
//! background. So each node k of S_T is given its place u_k along B's contour (arc length, the
//! nearest point of the polygon), the places are made to go once round the contour in order,
//! and every node of B between u_k and u_{k+1} is inserted into edge k of the in-between
//! outline at the same share of the edge's length as of the arc. The in-between outline keeps
//! its shape (the new vertices lie on its edges), and its source polygon is B's contour itself.
//!
//! **Order.** Nodes that step back along the contour (u_{k+1} a little before u_k, which
//! happens where eq. 21 places unmatched nodes) are held at the furthest place reached, so the
//! places never decrease; their edges then map onto a single point of B. When the places do
//! not go round the contour exactly once in either direction (the final shape is folded over
//! B), there is no such seam, and the warp keeps the final shape's own chords.
//!
//! **Both ends.** A's nodes get a seam along A's contour the same way where A's shape has its
//! object's outline as traced (whose edge bulges out of the chords or dips into them between
//! the nodes), and a [`Joint`] of the two puts every vertex of either on the in-between
//! outline, each with its source on both contours.

use crate::geometry::{douglas_peucker, Point};

/// A contour's points closer than this to the chord that would replace them are left out,
/// pixels: the outline stays within a quarter pixel of the contour, with far fewer vertices on
/// its smooth stretches (each vertex costs every pixel of the map near the outline its share).
const CHORD_TOLERANCE: f64 = 0.25;

/// The in-between outline refined with a contour's points (B's, or A's), and its source
/// polygon on that contour.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Seam {
    /// Per vertex of the refined outline: the edge k of the in-between outline it lies on, and
    /// its share of the way from node k to node k + 1 (0 for node k itself).
    at: Vec<(usize, f64)>,
    /// The refined outline's source points on B's contour, pixels.
    pub(crate) source: Vec<Point>,
    /// Where any share of any edge lies on the contour.
    walk: Walk,
}

/// How a seam finds the contour's point for a share of an edge of the in-between outline.
#[derive(Clone, Debug, PartialEq)]
enum Walk {
    /// No contour beyond the shape's own nodes: the chords between them.
    Chords(Vec<Point>),
    /// The contour walked from the first node's place (module documentation).
    Contour(ContourWalk),
}

/// A contour walked once round from the first node's place, and each node's place on it.
#[derive(Clone, Debug, PartialEq)]
struct ContourWalk {
    contour: Vec<Point>,
    /// Arc length of each contour vertex from vertex 0.
    start: Vec<f64>,
    total: f64,
    /// +1 walking the contour forwards, −1 backwards.
    sign: f64,
    /// The first node's arc place on the contour, and its unwrapped place.
    origin: (f64, f64),
    /// Each node's unwrapped place, never back, and the first's again once round.
    places: Vec<f64>,
}

impl Walk {
    /// The contour's point at share f of edge k.
    fn at(&self, k: usize, f: f64) -> Point {
        match self {
            Walk::Chords(nodes) => nodes[k].lerp(nodes[(k + 1) % nodes.len()], f),
            Walk::Contour(walk) => {
                walk.point_at(walk.places[k] + f * (walk.places[k + 1] - walk.places[k]))
            }
        }
    }
}

impl ContourWalk {
    /// The contour's point at unwrapped place u.
    fn point_at(&self, u: f64) -> Point {
        let m = self.contour.len();
        let s = (self.sign * (u - self.origin.1) + self.origin.0).rem_euclid(self.total);
        let j = self.start.partition_point(|&x| x <= s).saturating_sub(1);
        let (a, b) = (self.contour[j], self.contour[(j + 1) % m]);
        let len = a.distance(b);
        a.lerp(
            b,
            if len > 0.0 {
                (s - self.start[j]) / len
            } else {
                0.0
            },
        )
    }
}

impl Seam {
    /// The seam of a shape on its own nodes: every vertex a node, the edges its chords.
    pub(crate) fn chords(nodes: &[Point]) -> Seam {
        Seam {
            at: (0..nodes.len()).map(|k| (k, 0.0)).collect(),
            source: nodes.to_vec(),
            walk: Walk::Chords(nodes.to_vec()),
        }
    }

    /// The seam of final shape `last` (n nodes, closed) along contour `contour` (closed), or
    /// `None` when `last` does not go once round it (module documentation).
    pub(crate) fn new(last: &[Point], contour: &[Point]) -> Option<Seam> {
        let (n, m) = (last.len(), contour.len());
        if n < 3 || m < 3 {
            return None;
        }
        let edge = |j: usize| (contour[j], contour[(j + 1) % m]);
        let mut start = Vec::with_capacity(m + 1);
        let mut total = 0.0;
        for j in 0..m {
            start.push(total);
            let (a, b) = edge(j);
            total += a.distance(b);
        }
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        // Each node's place: the arc length of its nearest point on the contour.
        let place = |p: Point| {
            let mut best = (f64::INFINITY, 0.0);
            for (j, &s) in start.iter().enumerate() {
                let (a, b) = edge(j);
                let d = b - a;
                let f = if d.norm2() > 0.0 {
                    ((p - a).dot(d) / d.norm2()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let gap = p.distance(a + d * f);
                if gap < best.0 {
                    best = (gap, s + f * d.norm());
                }
            }
            best.1
        };
        let raw: Vec<f64> = last.iter().map(|&p| place(p)).collect();
        // Forwards or backwards round the contour, whichever goes round once.
        let walk = |sign: f64| -> Option<Vec<f64>> {
            let mut unwrapped = vec![raw[0]];
            for k in 1..=n {
                let step = sign * (raw[k % n] - raw[k - 1]);
                let step = step - total * (step / total).round();
                unwrapped.push(unwrapped[k - 1] + step);
            }
            ((unwrapped[n] - unwrapped[0] - total).abs() < 1e-6 * total).then_some(unwrapped)
        };
        let (sign, unwrapped) = walk(1.0)
            .map(|u| (1.0, u))
            .or_else(|| walk(-1.0).map(|u| (-1.0, u)))?;
        // Never back: the furthest place reached, and no further than once round.
        let end = unwrapped[0] + total;
        let mut places = Vec::with_capacity(n + 1);
        let mut furthest = unwrapped[0];
        for &u in &unwrapped {
            furthest = furthest.max(u).min(end);
            places.push(furthest);
        }
        let walk = ContourWalk {
            contour: contour.to_vec(),
            start,
            total,
            sign,
            origin: (raw[0], unwrapped[0]),
            places,
        };
        // The contour's nodes at their unwrapped places, in walking order, twice round so
        // every edge's arc finds its nodes in one ascending list.
        let mut nodes: Vec<(f64, Point)> = Vec::with_capacity(2 * m);
        for lap in 0..2 {
            for (j, &s) in walk.start.iter().enumerate() {
                let offset = (sign * (s - raw[0])).rem_euclid(total);
                nodes.push((unwrapped[0] + offset + lap as f64 * total, contour[j]));
            }
        }
        nodes.sort_by(|x, y| x.0.total_cmp(&y.0));
        // A contour node closer than this to an edge's end is that end already.
        let tie = 1e-9 * total;
        let mut at = Vec::with_capacity(n + m);
        let mut source = Vec::with_capacity(n + m);
        for k in 0..n {
            let (u0, u1) = (walk.places[k], walk.places[k + 1]);
            at.push((k, 0.0));
            source.push(walk.point_at(u0));
            if u1 - u0 <= tie {
                continue;
            }
            let first = nodes.partition_point(|x| x.0 <= u0 + tie);
            let arc: Vec<(f64, Point)> = std::iter::once((u0, walk.point_at(u0)))
                .chain(
                    nodes[first..]
                        .iter()
                        .copied()
                        .take_while(|x| x.0 < u1 - tie),
                )
                .chain(std::iter::once((u1, walk.point_at(u1))))
                .collect();
            let points: Vec<Point> = arc.iter().map(|x| x.1).collect();
            let mut keep = douglas_peucker(&points, CHORD_TOLERANCE);
            // The ends are the edge's own nodes: node k, already in, and node k + 1, next.
            keep[0] = false;
            keep[arc.len() - 1] = false;
            for (&(u, p), _) in arc.iter().zip(&keep).filter(|(_, &k)| k) {
                at.push((k, (u - u0) / (u1 - u0)));
                source.push(p);
            }
        }
        Some(Seam {
            at,
            source,
            walk: Walk::Contour(walk),
        })
    }

    /// The in-between outline `frame` (the final shape's node count and order) with B's
    /// nodes inserted on its edges: the polygon whose source is [`Seam::source`].
    #[cfg(test)]
    fn refine(&self, frame: &[Point]) -> Vec<Point> {
        on_edges(&self.at, frame)
    }
}

/// The points at (edge k, share f) of the closed polygon `frame`.
fn on_edges(at: &[(usize, f64)], frame: &[Point]) -> Vec<Point> {
    let n = frame.len();
    at.iter()
        .map(|&(k, f)| frame[k].lerp(frame[(k + 1) % n], f))
        .collect()
}

/// The seams of both ends on the same in-between outline joined (method.md §9): every vertex
/// of either, in order along each edge, with its source point on A's contour and on B's. A
/// seam on a shape's own nodes ([`Seam::chords`]) adds no vertex but the nodes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Joint {
    /// Per vertex: the edge of the in-between outline it lies on and its share of the edge.
    at: Vec<(usize, f64)>,
    /// The vertices' source points on A's contour, pixels.
    pub(crate) a: Vec<Point>,
    /// The vertices' source points on B's contour, pixels.
    pub(crate) b: Vec<Point>,
}

impl Joint {
    /// The joint of `a`, the seam of A's nodes along A's contour, and `b`, the final shape's
    /// along B's (both of the same node count).
    pub(crate) fn new(a: &Seam, b: &Seam) -> Joint {
        // Shares closer than this are one vertex (a node is at share 0 in both).
        const TIE: f64 = 1e-12;
        let (mut i, mut j) = (0, 0);
        let size = a.at.len() + b.at.len();
        let mut joint = Joint {
            at: Vec::with_capacity(size),
            a: Vec::with_capacity(size),
            b: Vec::with_capacity(size),
        };
        while i < a.at.len() || j < b.at.len() {
            let (ka, fa) = a.at.get(i).copied().unwrap_or((usize::MAX, 0.0));
            let (kb, fb) = b.at.get(j).copied().unwrap_or((usize::MAX, 0.0));
            if ka == kb && (fa - fb).abs() <= TIE {
                joint.at.push((ka, fa));
                joint.a.push(a.source[i]);
                joint.b.push(b.source[j]);
                (i, j) = (i + 1, j + 1);
            } else if (ka, fa) < (kb, fb) {
                joint.at.push((ka, fa));
                joint.a.push(a.source[i]);
                joint.b.push(b.walk.at(ka, fa));
                i += 1;
            } else {
                joint.at.push((kb, fb));
                joint.a.push(a.walk.at(kb, fb));
                joint.b.push(b.source[j]);
                j += 1;
            }
        }
        joint
    }

    /// The in-between outline `frame` (the morph's node count and order) with the joint's
    /// vertices on its edges.
    pub(crate) fn refine(&self, frame: &[Point]) -> Vec<Point> {
        on_edges(&self.at, frame)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{ellipse, flower};
    use crate::geometry::distance_to_polyline;

    #[test]
    fn nodes_on_the_contour_bring_in_every_contour_node_between_them() {
        let contour = flower(Point::new(100.0, 100.0), 50.0, 5, 0.3, 40);
        // Final nodes on contour nodes 0, 3, 4, …: every third node from 3 on, so most
        // contour nodes lie between two final nodes.
        let picks: Vec<usize> = std::iter::once(0).chain((3..40).step_by(3)).collect();
        let last: Vec<Point> = picks.iter().map(|&j| contour[j]).collect();
        let seam = Seam::new(&last, &contour).unwrap();
        // The source is the whole contour, in order, each node once (rounding of the
        // nearest-point places: 1e-9 px).
        assert_eq!(seam.source.len(), 40);
        for (p, q) in seam.source.iter().zip(&contour) {
            assert!(p.distance(*q) < 1e-9);
        }
        // Refining the final shape puts each inserted node on the chord of its edge at its
        // share of the arc: contour node 1 on the chord 0 → 3 at |c₀c₁| / (|c₀c₁| + |c₁c₂| +
        // |c₂c₃|).
        let refined = seam.refine(&last);
        assert_eq!(refined.len(), 40);
        assert!(refined[0].distance(contour[0]) < 1e-9);
        let len = |i: usize| contour[i].distance(contour[i + 1]);
        let share = len(0) / (len(0) + len(1) + len(2));
        assert!(refined[1].distance(contour[0].lerp(contour[3], share)) < 1e-9);
    }

    #[test]
    fn a_joint_has_every_vertex_of_either_seam_with_its_source_on_both_contours() {
        let contour_a = flower(Point::new(100.0, 100.0), 50.0, 5, 0.3, 40);
        let contour_b = ellipse(Point::new(120.0, 90.0), 60.0, 35.0, 0.2, 30);
        let a_nodes: Vec<Point> = (0..10).map(|k| contour_a[4 * k]).collect();
        let b_nodes: Vec<Point> = (0..10).map(|k| contour_b[3 * k]).collect();
        let (sa, sb) = (
            Seam::new(&a_nodes, &contour_a).unwrap(),
            Seam::new(&b_nodes, &contour_b).unwrap(),
        );
        let joint = Joint::new(&sa, &sb);
        // The nodes are vertices of both (share 0); every other vertex of either comes once.
        assert_eq!(joint.at.len(), sa.at.len() + sb.at.len() - 10);
        assert!(joint.at.windows(2).all(|w| w[0] < w[1]));
        // Each vertex's sources lie on both contours (to the rounding of the places), and
        // A's own vertices keep their sources.
        for (p, q) in joint.a.iter().zip(&joint.b) {
            assert!(distance_to_polyline(*p, &contour_a, true) < 1e-9);
            assert!(distance_to_polyline(*q, &contour_b, true) < 1e-9);
        }
        for (at, source) in sa.at.iter().zip(&sa.source) {
            let i = joint.at.iter().position(|x| x == at).unwrap();
            assert!(joint.a[i].distance(*source) < 1e-12);
        }
        // Joined with a shape's own chords, the joint is the seam as it was: A's sources on
        // A's chords at B's vertices' shares.
        let plain = Joint::new(&Seam::chords(&a_nodes), &sb);
        assert_eq!(plain.a, sb.refine(&a_nodes));
        assert_eq!(plain.b, sb.source);
    }

    #[test]
    fn a_reversed_or_shifted_walk_is_found_and_a_fold_has_no_seam() {
        let contour = ellipse(Point::new(0.0, 0.0), 40.0, 25.0, 0.0, 30);
        // The final shape walks the contour backwards from node 7, a little off it.
        let last: Vec<Point> = (0..20)
            .map(|k| contour[(37 - (3 * k) / 2) % 30] * 1.01)
            .collect();
        let seam = Seam::new(&last, &contour).unwrap();
        assert_eq!(seam.refine(&last).len(), seam.source.len());
        // Each contour node once, plus the final nodes' own (projected) places.
        assert!(seam.source.len() >= 30 && seam.source.len() <= 50);
        // Twice round: no seam.
        let twice: Vec<Point> = (0..30).map(|k| contour[(2 * k) % 30]).collect();
        assert_eq!(Seam::new(&twice, &contour), None);
    }
}
