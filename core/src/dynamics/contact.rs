//! Self-contact: the body does not pass through itself (issue #19).
//!
//! The in-betweens of a morph are the states of one elastic body, and a body's boundary does
//! not cross itself. Two things keep it so, after Incremental Potential Contact (Li et al.,
//! SIGGRAPH 2020) in its simplest form:
//!
//! - a **barrier** on the distance d between each node and each contour edge not adjacent to
//!   it: b(d) = −(d − d̂)² ln(d / d̂) for d < d̂, 0 beyond (IPC's C² log barrier), whose
//!   force −κ_c b′(d) ∇d pushes the node away from the edge and the edge's two ends back, by
//!   their barycentric shares. It grows without bound as d → 0, so no finite load closes a
//!   gap;
//! - a **step limit** standing in for IPC's continuous collision detection: a step whose
//!   outline crosses itself, from one that does not, is cut back to its start and taken again
//!   on a halved increment ([`limit_step`]), so every recorded state is simple.
//!
//! d̂ is half the mean node spacing of the initial shape (normalised units), and κ_c the
//! attraction's k (raised with it while settling), so contact and attraction keep their
//! ratio whatever the units. Forces are computed from the current state and held over the
//! step, like the paper's R^t.

use crate::geometry::{polyline_self_intersects, Point};
use nalgebra::DVector;

/// The barrier's reach d̂ for a contour of mean node spacing `spacing` (normalised units).
pub fn reach(spacing: f64) -> f64 {
    0.5 * spacing
}

/// −b′(d) of the barrier b(d) = −(d − d̂)² ln(d / d̂), d < d̂ (module docs): ≥ 0, growing
/// without bound as d → 0, and 0 at d̂.
fn push(d: f64, dhat: f64) -> f64 {
    if d >= dhat {
        return 0.0;
    }
    let d = d.max(1e-9 * dhat);
    2.0 * (d - dhat) * (d / dhat).ln() + (d - dhat).powi(2) / d
}

/// The barrier's nodal forces on the stacked positions `x` ([x…, y…], normalised units) of a
/// contour (closed or open), with stiffness `kappa` and reach `dhat`: a vector in the same
/// layout. O(m²) node-edge pairs, each rejected by a bounding-box test first.
pub fn forces(x: &DVector<f64>, closed: bool, kappa: f64, dhat: f64) -> DVector<f64> {
    let m = x.len() / 2;
    let p = |i: usize| Point::new(x[i], x[m + i]);
    let mut f = DVector::zeros(2 * m);
    if m < 4 || kappa == 0.0 {
        return f;
    }
    let edges = if closed { m } else { m - 1 };
    for e in 0..edges {
        let (i0, i1) = (e, (e + 1) % m);
        let (a, b) = (p(i0), p(i1));
        let (lo_x, hi_x) = (a.x.min(b.x) - dhat, a.x.max(b.x) + dhat);
        let (lo_y, hi_y) = (a.y.min(b.y) - dhat, a.y.max(b.y) + dhat);
        let ab = b - a;
        let len2 = ab.norm2();
        for n in 0..m {
            if n == i0 || n == i1 {
                continue;
            }
            // Nodes next to the edge along the contour touch it by construction.
            let next_to = |k: usize| (n + m - k) % m == 1 || (k + m - n) % m == 1;
            if next_to(i0) && next_to(i1) {
                continue;
            }
            let q = p(n);
            if q.x < lo_x || q.x > hi_x || q.y < lo_y || q.y > hi_y {
                continue;
            }
            let s = if len2 > 0.0 {
                ((q - a).dot(ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let c = a + ab * s;
            let gap = q - c;
            let d = gap.norm();
            if d >= dhat || d == 0.0 {
                continue;
            }
            let along = gap * (kappa * push(d, dhat) / d);
            f[n] += along.x;
            f[m + n] += along.y;
            for (k, w) in [(i0, 1.0 - s), (i1, s)] {
                f[k] -= along.x * w;
                f[m + k] -= along.y * w;
            }
        }
    }
    f
}

/// The step limit of the module docs: given the state before a step, `from`, and after it,
/// `to`, returns the fraction α ∈ {1, ½, ¼, …, 2⁻¹⁰, 0} of the step whose end
/// `from + α (to − from)` keeps the outline simple (`positions` maps a blended state to the
/// stacked node positions). α = 1 when `to` is simple or `from` already crossed itself.
pub fn limit_step(
    from_simple: bool,
    closed: bool,
    mut positions_at: impl FnMut(f64) -> Vec<Point>,
) -> f64 {
    if !from_simple {
        return 1.0;
    }
    let mut alpha = 1.0;
    for _ in 0..=10 {
        if !polyline_self_intersects(&positions_at(alpha), closed) {
            return alpha;
        }
        alpha *= 0.5;
    }
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::stack;

    #[test]
    fn the_barrier_pushes_a_node_off_a_near_edge_and_sums_to_zero() {
        // A thin U: node 5 (on the right arm) sits 0.1 from the edge 1-2 of the left arm.
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(0.0, 2.0),
            Point::new(0.0, 4.0),
            Point::new(1.0, 4.0),
            Point::new(1.0, 2.5),
            Point::new(0.1, 3.0),
            Point::new(1.0, 0.0),
        ];
        let x = stack(&pts);
        let f = forces(&x, true, 1.0, 0.5);
        let m = pts.len();
        // Node 5 is pushed to +x, away from the edge at x = 0.
        assert!(f[5] > 0.0, "{f}");
        // Internal forces: they sum to zero (Newton's third law, by the barycentric shares).
        let (sx, sy) = (
            (0..m).map(|i| f[i]).sum::<f64>(),
            (0..m).map(|i| f[m + i]).sum::<f64>(),
        );
        assert!(sx.abs() < 1e-12 && sy.abs() < 1e-12, "{sx} {sy}");
        // Beyond the reach nothing acts.
        let far = forces(&x, true, 1.0, 0.05);
        assert!(far.iter().all(|&v| v == 0.0));
    }

    #[test]
    fn the_barrier_grows_without_bound_and_vanishes_at_its_reach() {
        assert_eq!(push(0.5, 0.5), 0.0);
        assert!(push(0.25, 0.5) > 0.0);
        assert!(push(1e-6, 0.5) > 1e4);
        // Monotone: closer pushes harder.
        assert!(push(0.1, 0.5) > push(0.2, 0.5));
    }

    #[test]
    fn a_crossing_step_is_cut_back_until_the_outline_is_simple() {
        // A square whose node 2 moves down across the side 0-1: the full step crosses it,
        // the halved one does not.
        let base = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        let at = |alpha: f64| {
            let mut p = base.to_vec();
            p[2] = Point::new(1.0 - 0.5 * alpha, 1.0 - 1.5 * alpha);
            p
        };
        let alpha = limit_step(true, true, at);
        assert!(alpha < 1.0 && alpha > 0.0, "{alpha}");
        assert!(!polyline_self_intersects(&at(alpha), true));
        assert_eq!(limit_step(false, true, at), 1.0);
    }
}
