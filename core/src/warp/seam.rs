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

use crate::geometry::Point;

/// B's nodes closer than this to the chord that would replace them are left out, pixels: the
/// outline stays within a quarter pixel of B's, with far fewer vertices on B's smooth
/// stretches (each vertex costs every pixel of the map near the outline its share).
const CHORD_TOLERANCE: f64 = 0.25;

/// Marks the points of `arc` strictly between `lo` and `hi` that the chord from `lo` to `hi`
/// would leave more than [`CHORD_TOLERANCE`] away (Douglas–Peucker).
fn keep_off_chord(arc: &[(f64, Point)], lo: usize, hi: usize, keep: &mut [bool]) {
    if hi <= lo + 1 {
        return;
    }
    let (a, b) = (arc[lo].1, arc[hi].1);
    let d = b - a;
    let off = |p: Point| {
        if d.norm2() > 0.0 {
            let f = ((p - a).dot(d) / d.norm2()).clamp(0.0, 1.0);
            p.distance(a + d * f)
        } else {
            p.distance(a)
        }
    };
    let (far, gap) = (lo + 1..hi)
        .map(|i| (i, off(arc[i].1)))
        .fold((lo, 0.0), |best, x| if x.1 > best.1 { x } else { best });
    if gap > CHORD_TOLERANCE {
        keep[far] = true;
        keep_off_chord(arc, lo, far, keep);
        keep_off_chord(arc, far, hi, keep);
    }
}

/// The in-between outline refined with B's nodes, and its source polygon on B's contour.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Seam {
    /// Per vertex of the refined outline: the edge k of the in-between outline it lies on, and
    /// its share of the way from node k to node k + 1 (0 for node k itself).
    at: Vec<(usize, f64)>,
    /// The refined outline's source points on B's contour, pixels.
    pub(crate) source: Vec<Point>,
}

impl Seam {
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
        // The point of the contour at unwrapped place u walked in direction `sign`.
        let point_at = |u: f64| {
            let s = (sign * (u - unwrapped[0]) + raw[0]).rem_euclid(total);
            let j = start.partition_point(|&x| x <= s).saturating_sub(1);
            let (a, b) = edge(j);
            let len = a.distance(b);
            a.lerp(b, if len > 0.0 { (s - start[j]) / len } else { 0.0 })
        };
        // The contour's nodes at their unwrapped places, in walking order, twice round so
        // every edge's arc finds its nodes in one ascending list.
        let mut nodes: Vec<(f64, Point)> = Vec::with_capacity(2 * m);
        for lap in 0..2 {
            for (j, &s) in start.iter().enumerate() {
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
            let (u0, u1) = (places[k], places[k + 1]);
            at.push((k, 0.0));
            source.push(point_at(u0));
            if u1 - u0 <= tie {
                continue;
            }
            let first = nodes.partition_point(|x| x.0 <= u0 + tie);
            let arc: Vec<(f64, Point)> = std::iter::once((u0, point_at(u0)))
                .chain(
                    nodes[first..]
                        .iter()
                        .copied()
                        .take_while(|x| x.0 < u1 - tie),
                )
                .chain(std::iter::once((u1, point_at(u1))))
                .collect();
            let mut keep = vec![false; arc.len()];
            keep_off_chord(&arc, 0, arc.len() - 1, &mut keep);
            for (&(u, p), _) in arc.iter().zip(&keep).filter(|(_, &k)| k) {
                at.push((k, (u - u0) / (u1 - u0)));
                source.push(p);
            }
        }
        Some(Seam { at, source })
    }

    /// The in-between outline `frame` (the final shape's node count and order) with B's
    /// nodes inserted on its edges: the polygon whose source is [`Seam::source`].
    pub(crate) fn refine(&self, frame: &[Point]) -> Vec<Point> {
        let n = frame.len();
        self.at
            .iter()
            .map(|&(k, f)| frame[k].lerp(frame[(k + 1) % n], f))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{ellipse, flower};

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
