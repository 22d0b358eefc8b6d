//! Where a run of unmatched nodes lands on the target (method.md §5, "along the contour"):
//! the a nodes of the initial shape between two matched neighbours A and C are placed on the
//! target's stretch from A' to C', which holds b target nodes of its own.
//!
//! Placing them at their shares of the arc alone (A's share of the arc from A to C, laid on
//! the stretch) puts them between the target's nodes, so the last state's polygon cuts every
//! corner of the stretch that no node happens to reach: the tip of an E's middle arm, two
//! nodes for six, ended as a chord 21 px inside it. So the target's own nodes come first:
//!
//! - **a ≥ b**: each of the stretch's nodes is the target of one node of the run, the one
//!   whose share is nearest its share (an order-keeping assignment, least total difference of
//!   shares); the other nodes of the run go to their shares of the arc between the targets of
//!   their placed neighbours, which are one edge of the target apart.
//! - **a < b**: the run's nodes go to a of the stretch's nodes, those for which the polygon
//!   A', the chosen nodes, C' is nearest the stretch: least sum of the squared distances of the
//!   stretch's nodes from the polygon's edges that cut them off (optimal polygon
//!   approximation, Perez and Vidal 1994). [`SPREAD`] adds the squared difference of each
//!   node's share from its target's, so that where the stretch is straight (every choice
//!   costs nothing) the nodes keep their order and spacing along the arc.
//! - **b = 0** (A' and C' adjacent), or a stretch of more than [`MAX_NODES`] nodes: the shares
//!   of the arc.
//!
//! Every target lies on the target's outline, as before, and now every node of the stretch
//! lies on the last state's outline when a ≥ b.

use crate::geometry::{closest_on_segment, cumulative_arc, distance_to_polyline, Point};

/// Weight of a node's share, relative to the stretch's length squared, against the squared
/// distances of the approximation: a node moved a tenth of the stretch from its share costs
/// as much as cutting a node off by 1 % of the stretch's length. Corners cut by more than that
/// decide where the nodes go; on a straight or evenly curved stretch their shares do.
pub const SPREAD: f64 = 0.01;

/// Most target nodes in a stretch that are chosen among (a < b): the choice costs O(b³) to
/// set up and O(a b²) to make. Longer stretches (a match that skips most of the target) are
/// placed by their shares of the arc.
pub const MAX_NODES: usize = 128;

/// The targets of a run's nodes, whose shares `shares` (ascending, in (0, 1)) of the arc from
/// their matched neighbour A to C are given, on the target's stretch `stretch` from A' (first)
/// to C' (last), its own nodes between (module documentation). Coordinates in px.
pub fn place(shares: &[f64], stretch: &[Point]) -> Vec<Point> {
    let b = stretch.len().saturating_sub(2);
    if shares.is_empty() {
        return Vec::new();
    }
    let cumulative = cumulative_arc(stretch, false);
    let total = cumulative.last().copied().unwrap_or(0.0);
    let at = |s: f64| at_length(stretch, &cumulative, s);
    if b == 0 || total <= 0.0 || !total.is_finite() || (shares.len() < b && b > MAX_NODES) {
        return shares.iter().map(|&f| at(f * total)).collect();
    }
    // The share of each node of the stretch, A' at 0 and C' at 1.
    let own: Vec<f64> = cumulative.iter().map(|&c| c / total).collect();
    let chosen = if shares.len() >= b {
        cover(shares, &own[1..=b])
    } else {
        simplify(shares, stretch, &own, total)
    };
    // chosen[k]: the stretch node (1..=b) that run node k lands on, if any.
    let mut out = Vec::with_capacity(shares.len());
    for (k, &f) in shares.iter().enumerate() {
        if let Some(l) = chosen[k] {
            out.push(stretch[l]);
            continue;
        }
        // Between the nearest placed neighbours (A and C themselves at the ends): its share
        // of their arc on the target between their targets.
        let before = (0..k)
            .rev()
            .find_map(|q| chosen[q].map(|l| (shares[q], own[l])));
        let after = (k + 1..shares.len()).find_map(|q| chosen[q].map(|l| (shares[q], own[l])));
        let (f0, g0) = before.unwrap_or((0.0, 0.0));
        let (f1, g1) = after.unwrap_or((1.0, 1.0));
        let t = if f1 > f0 { (f - f0) / (f1 - f0) } else { 0.5 };
        out.push(at((g0 + t * (g1 - g0)) * total));
    }
    out
}

/// a ≥ b: the run node each of the stretch's nodes is assigned to, order kept, least
/// Σ |share − own share| (dynamic programme over run nodes × stretch nodes); `chosen[k]` is
/// the stretch node (1-based) of run node k.
fn cover(shares: &[f64], own: &[f64]) -> Vec<Option<usize>> {
    let (a, b) = (shares.len(), own.len());
    // cost[k][l]: least cost with stretch nodes 0..l assigned to run nodes 0..k.
    let mut cost = vec![vec![f64::INFINITY; b + 1]; a + 1];
    for row in cost.iter_mut() {
        row[0] = 0.0;
    }
    for k in 1..=a {
        for l in 1..=b.min(k) {
            let skip = cost[k - 1][l];
            let take = cost[k - 1][l - 1] + (shares[k - 1] - own[l - 1]).abs();
            cost[k][l] = skip.min(take);
        }
    }
    let mut chosen = vec![None; a];
    let (mut k, mut l) = (a, b);
    while l > 0 {
        let take = cost[k - 1][l - 1] + (shares[k - 1] - own[l - 1]).abs();
        // Ties go to the later run node: either is as near.
        if k == l || take <= cost[k - 1][l] {
            chosen[k - 1] = Some(l);
            l -= 1;
        }
        k -= 1;
    }
    chosen
}

/// a < b: the stretch nodes (1..=b) the run's nodes land on, in order, by the least sum of
/// squared distances of the stretch's nodes from the polygon through A', them and C', plus
/// [`SPREAD`] times the squared share differences (module documentation).
fn simplify(shares: &[f64], stretch: &[Point], own: &[f64], total: f64) -> Vec<Option<usize>> {
    let (a, last) = (shares.len(), stretch.len() - 1);
    // cut[p][q]: the squared distances of the nodes strictly between p and q from segment pq.
    let mut cut = vec![vec![0.0; last + 1]; last + 1];
    for p in 0..last {
        for q in p + 2..=last {
            cut[p][q] = (p + 1..q)
                .map(|l| segment_distance2(stretch[l], stretch[p], stretch[q]))
                .sum();
        }
    }
    let spread = SPREAD * total * total;
    // best[k][l]: least cost with run node k (0-based) on stretch node l, nodes before placed.
    let mut best = vec![vec![f64::INFINITY; last]; a];
    let mut from = vec![vec![0usize; last]; a];
    for l in 1..last {
        best[0][l] = cut[0][l] + spread * (shares[0] - own[l]).powi(2);
    }
    for k in 1..a {
        for l in k + 1..last {
            let own_cost = spread * (shares[k] - own[l]).powi(2);
            for p in k..l {
                let c = best[k - 1][p] + cut[p][l] + own_cost;
                if c < best[k][l] {
                    best[k][l] = c;
                    from[k][l] = p;
                }
            }
        }
    }
    let end = (a..last)
        .min_by(|&x, &y| {
            (best[a - 1][x] + cut[x][last]).total_cmp(&(best[a - 1][y] + cut[y][last]))
        })
        .unwrap_or(a);
    let mut chosen = vec![None; a];
    let mut l = end;
    for k in (0..a).rev() {
        chosen[k] = Some(l);
        l = from[k][l];
    }
    chosen
}

/// How far the target's nodes of `stretch` (first and last excepted) lie from the polygon
/// through its first point, the `placed` run and its last point: the farthest node's distance
/// (px), 0 when the run covers every node.
pub fn cut(placed: &[Point], stretch: &[Point]) -> f64 {
    let [first, .., last] = stretch else {
        return 0.0;
    };
    let polygon: Vec<Point> = std::iter::once(*first)
        .chain(placed.iter().copied())
        .chain(std::iter::once(*last))
        .collect();
    stretch[1..stretch.len() - 1]
        .iter()
        .map(|&p| distance_to_polyline(p, &polygon, false))
        .fold(0.0, f64::max)
}

/// Squared distance from `p` to the segment from `u` to `v`.
fn segment_distance2(p: Point, u: Point, v: Point) -> f64 {
    (closest_on_segment(p, u, v) - p).norm2()
}

/// The point at arc length `s` along the polyline (`cumulative` its [`cumulative_arc`]),
/// clamped to its ends.
fn at_length(points: &[Point], cumulative: &[f64], s: f64) -> Point {
    for k in 1..points.len() {
        if s <= cumulative[k] {
            let len = cumulative[k] - cumulative[k - 1];
            let t = if len > 0.0 {
                (s - cumulative[k - 1]) / len
            } else {
                0.0
            };
            return points[k - 1].lerp(points[k], t.clamp(0.0, 1.0));
        }
    }
    points.last().copied().unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    /// The tip of an E's middle arm, as in the different-object survey's C → E: from A'
    /// along the arm's top, down its end and back along its bottom to C', corners at
    /// (260, 220) and (260, 180).
    fn arm_tip() -> Vec<Point> {
        vec![
            p(227.0, 220.0),
            p(243.0, 220.0),
            p(260.0, 220.0),
            p(260.0, 200.0),
            p(260.0, 180.0),
            p(243.0, 180.0),
            p(227.0, 180.0),
            p(210.0, 180.0),
        ]
    }

    #[test]
    fn a_cut_is_the_farthest_node_of_the_stretch_off_the_placed_polygon() {
        // A roof: (0,0), (1,1), (2,2) up, (3,1), (4,0). With no node between the ends, the
        // chord on y = 0 leaves the apex 2 off; with the apex placed, the nodes on either side
        // lie on the polygon's edges.
        let roof = [
            p(0.0, 0.0),
            p(1.0, 1.0),
            p(2.0, 2.0),
            p(3.0, 1.0),
            p(4.0, 0.0),
        ];
        assert_eq!(cut(&[], &roof), 2.0);
        assert_eq!(cut(&[roof[2]], &roof), 0.0);
        // The edge from (1,1) to (4,0), direction (3,−1)/√10: (2,2) is |(1,1) × (3,−1)|/√10
        // = 4/√10 off it, (3,1) is |(2,0) × (3,−1)|/√10 = 2/√10.
        let one = cut(&[roof[1]], &roof);
        assert!((one - 4.0 / 10f64.sqrt()).abs() < 1e-12, "{one}");
        // A stretch of its two ends alone has nothing to leave off.
        assert_eq!(cut(&[], &roof[..2]), 0.0);
    }

    #[test]
    fn fewer_nodes_than_the_stretch_take_its_corners() {
        // Two nodes for six: at their shares of the arc they cut the arm's end off (the
        // chord from a third to two thirds of the way lies 10 px and more inside it); on the
        // corners the polygon is the stretch itself, every node on it to rounding.
        let stretch = arm_tip();
        let placed = place(&[1.0 / 3.0, 2.0 / 3.0], &stretch);
        assert_eq!(placed, vec![p(260.0, 220.0), p(260.0, 180.0)]);
        let mut polygon = vec![stretch[0]];
        polygon.extend(&placed);
        polygon.push(stretch[7]);
        for q in &stretch {
            let d = crate::geometry::distance_to_polyline(*q, &polygon, false);
            assert!(d < 1e-9, "{q:?} is {d} px off");
        }
    }

    #[test]
    fn as_many_or_more_nodes_cover_every_node_of_the_stretch_in_order() {
        let stretch = arm_tip();
        for a in [6usize, 7, 9, 14] {
            let shares: Vec<f64> = (1..=a).map(|k| k as f64 / (a + 1) as f64).collect();
            let placed = place(&shares, &stretch);
            // Every node of the stretch is some node's target.
            for q in &stretch[1..7] {
                assert!(placed.contains(q), "{a} nodes: {q:?} not covered");
            }
            // In order along the stretch: each target at or after the one before.
            let cumulative = cumulative_arc(&stretch, false);
            let along = |t: Point| {
                (0..7)
                    .map(|k| {
                        let d = segment_distance2(t, stretch[k], stretch[k + 1]);
                        (d, cumulative[k] + t.distance(stretch[k]))
                    })
                    .min_by(|x, y| x.0.total_cmp(&y.0))
                    .map(|(_, s)| s)
                    .unwrap()
            };
            let s: Vec<f64> = placed.iter().map(|&t| along(t)).collect();
            assert!(
                s.windows(2).all(|w| w[0] <= w[1] + 1e-9),
                "{a} nodes: {s:?}"
            );
        }
    }

    #[test]
    fn on_a_straight_stretch_the_nodes_keep_their_shares() {
        // Collinear nodes: every choice cuts nothing, and the spread picks the nodes nearest
        // the shares (0.25 and 0.75 of 8 evenly spaced nodes: nodes 2 and 6 of 0..=8).
        let stretch: Vec<Point> = (0..=8).map(|k| p(10.0 * k as f64, 5.0)).collect();
        let placed = place(&[0.25, 0.75], &stretch);
        assert_eq!(placed, vec![p(20.0, 5.0), p(60.0, 5.0)]);
        // No node between A' and C': the shares of the segment.
        let edge = [p(0.0, 0.0), p(10.0, 0.0)];
        assert_eq!(place(&[0.5], &edge), vec![p(5.0, 0.0)]);
    }

    #[test]
    fn a_zero_length_stretch_keeps_every_node_on_its_point() {
        let q = p(3.0, 4.0);
        assert_eq!(place(&[0.2, 0.6], &[q, q, q]), vec![q, q]);
    }
}
