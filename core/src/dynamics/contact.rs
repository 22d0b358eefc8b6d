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
//! - the barrier taken **implicitly**, as IPC does: each step's end minimises the incremental
//!   potential E(q) = ½ Σ k̂ⱼ (qⱼ − q̃ⱼ)² + κ_c Σ b (q̃ the Newmark step without contact,
//!   [`Incremental`]), by moves that lower E and keep the outline simple, the crossing test
//!   standing in for IPC's continuous collision detection. So every recorded state is
//!   simple, the parts of the body clear of contact take their whole step, and the parts in
//!   contact slide along each other instead of holding the whole body still.
//!
//! d̂ is half the mean node spacing of the initial shape (normalised units), and κ_c the
//! attraction's spring κ = k / μ̄ (raised with it while settling), so contact and
//! attraction keep their ratio whatever the units.

use crate::geometry::{polyline_self_intersects, unstack, Point};
use nalgebra::{DMatrix, DVector};

/// The barrier's reach d̂ for a contour of mean node spacing `spacing` (normalised units).
pub fn reach(spacing: f64) -> f64 {
    0.5 * spacing
}

/// The barrier b(d) = −(d − d̂)² ln(d / d̂) for d < d̂, 0 beyond (module docs): ≥ 0, infinite
/// at d = 0.
fn barrier(d: f64, dhat: f64) -> f64 {
    if d >= dhat {
        return 0.0;
    }
    if d <= 0.0 {
        return f64::INFINITY;
    }
    -(d - dhat).powi(2) * (d / dhat).ln()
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

/// One node within the barrier's reach of an edge not adjacent to it: the node `n`, the
/// edge's ends `i0`, `i1`, the barycentric place `s` of the closest point on the edge, the
/// gap from that point to the node and its length d < d̂.
#[derive(Clone, Copy)]
struct Near {
    n: usize,
    i0: usize,
    i1: usize,
    s: f64,
    gap: Point,
    d: f64,
}

/// Calls `visit` on every node-edge pair of the stacked positions `x` within the reach
/// `dhat`, edge by edge and, for each edge, node by node in index order.
///
/// An edge's candidates are the nodes in the cells of a [`Grid`] that its bounding box,
/// widened by `dhat`, overlaps; they are visited in index order, so that the sums over the
/// pairs (energy, forces) add in the same order as a scan of every node would. A 200-node
/// contour's edge has a handful of candidates, not 200: the O(m²) scan was a third of a
/// morph's integration, and a sort by x alone let an edge on a straight vertical side see
/// every node of that side. Non-finite nodes and edges take part in no pair (their distances
/// are not below any reach).
fn each_near(x: &DVector<f64>, closed: bool, dhat: f64, mut visit: impl FnMut(Near)) {
    let m = x.len() / 2;
    if m < 4 {
        return;
    }
    let p = |i: usize| Point::new(x[i], x[m + i]);
    let points: Vec<Point> = (0..m).map(p).collect();
    let edges = if closed { m } else { m - 1 };
    let spacing = (0..edges)
        .map(|e| points[e].distance(points[(e + 1) % m]))
        .filter(|l| l.is_finite())
        .sum::<f64>()
        / edges as f64;
    let grid = Grid::new(&points, spacing + 2.0 * dhat);
    let mut candidates = Vec::new();
    for e in 0..edges {
        let (i0, i1) = (e, (e + 1) % m);
        let (a, b) = (points[i0], points[i1]);
        let (lo_x, hi_x) = (a.x.min(b.x) - dhat, a.x.max(b.x) + dhat);
        let (lo_y, hi_y) = (a.y.min(b.y) - dhat, a.y.max(b.y) + dhat);
        if !(lo_x.is_finite() && hi_x.is_finite() && lo_y.is_finite() && hi_y.is_finite()) {
            continue;
        }
        let ab = b - a;
        let len2 = ab.norm2();
        candidates.clear();
        grid.in_box(
            Point::new(lo_x, lo_y),
            Point::new(hi_x, hi_y),
            &mut candidates,
        );
        candidates.sort_unstable();
        for &n in &candidates {
            // The exact box first: the neighbour test below costs four integer divisions.
            let q = points[n];
            if q.x < lo_x || q.x > hi_x || q.y < lo_y || q.y > hi_y {
                continue;
            }
            if n == i0 || n == i1 {
                continue;
            }
            // Nodes next to the edge along the contour touch it by construction.
            let next_to = |k: usize| (n + m - k) % m == 1 || (k + m - n) % m == 1;
            if next_to(i0) && next_to(i1) {
                continue;
            }
            let s = if len2 > 0.0 {
                ((q - a).dot(ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let gap = q - (a + ab * s);
            let d = gap.norm();
            if d < dhat {
                visit(Near {
                    n,
                    i0,
                    i1,
                    s,
                    gap,
                    d,
                });
            }
        }
    }
}

/// The finite nodes of a contour bucketed into square cells (a uniform grid over their
/// bounding box), each cell's nodes in index order: the nodes in a box are among those of
/// the cells it overlaps.
struct Grid {
    origin: Point,
    /// The cells' side (normalised units).
    side: f64,
    cols: usize,
    rows: usize,
    /// Cell c's nodes are `nodes[start[c]..start[c + 1]]` (cells row by row).
    start: Vec<usize>,
    nodes: Vec<usize>,
}

impl Grid {
    /// The grid of `points` with cells of side `side`, widened as needed so that there are
    /// at most about four cells per point (a long edge or a far node would otherwise ask for
    /// a grid much larger than the contour).
    fn new(points: &[Point], side: f64) -> Grid {
        let finite: Vec<usize> = (0..points.len())
            .filter(|&i| points[i].x.is_finite() && points[i].y.is_finite())
            .collect();
        let (mut lo, mut hi) = (
            Point::new(f64::INFINITY, f64::INFINITY),
            Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for &i in &finite {
            lo = Point::new(lo.x.min(points[i].x), lo.y.min(points[i].y));
            hi = Point::new(hi.x.max(points[i].x), hi.y.max(points[i].y));
        }
        let (width, height) = ((hi.x - lo.x).max(0.0), (hi.y - lo.y).max(0.0));
        let most = 4.0 * finite.len() as f64 + 16.0;
        let side = [
            side,
            (width * height / most).sqrt(),
            width / most,
            height / most,
        ]
        .into_iter()
        .filter(|s| s.is_finite())
        .fold(f64::MIN_POSITIVE, f64::max);
        let count = |extent: f64| ((extent / side).floor() as usize).saturating_add(1);
        let (cols, rows) = if finite.is_empty() {
            (1, 1)
        } else {
            (count(width), count(height))
        };
        let mut grid = Grid {
            origin: lo,
            side,
            cols,
            rows,
            start: vec![0; cols * rows + 1],
            nodes: vec![0; finite.len()],
        };
        let cells: Vec<usize> = finite.iter().map(|&i| grid.cell(points[i])).collect();
        for &c in &cells {
            grid.start[c + 1] += 1;
        }
        for c in 0..cols * rows {
            grid.start[c + 1] += grid.start[c];
        }
        let mut next = grid.start.clone();
        for (&i, &c) in finite.iter().zip(&cells) {
            grid.nodes[next[c]] = i;
            next[c] += 1;
        }
        grid
    }

    /// The column (or row) of coordinate `v` along an axis from `origin` with `count` cells,
    /// clamped to the grid: monotone in `v`, so a box's nodes lie in its corners' range.
    fn index(&self, v: f64, origin: f64, count: usize) -> usize {
        // Truncation is the floor of a non-negative number (and far cheaper: without SSE4.1
        // `floor` is a call into libm).
        (((v - origin) / self.side).max(0.0) as usize).min(count - 1)
    }

    fn cell(&self, q: Point) -> usize {
        let (col, row) = (
            self.index(q.x, self.origin.x, self.cols),
            self.index(q.y, self.origin.y, self.rows),
        );
        row * self.cols + col
    }

    /// Appends the nodes of every cell that the box [lo, hi] (finite corners) overlaps.
    fn in_box(&self, lo: Point, hi: Point, out: &mut Vec<usize>) {
        let (c0, c1) = (
            self.index(lo.x, self.origin.x, self.cols),
            self.index(hi.x, self.origin.x, self.cols),
        );
        for row in
            self.index(lo.y, self.origin.y, self.rows)..=self.index(hi.y, self.origin.y, self.rows)
        {
            let (from, to) = (
                self.start[row * self.cols + c0],
                self.start[row * self.cols + c1 + 1],
            );
            out.extend_from_slice(&self.nodes[from..to]);
        }
    }
}

/// The node-edge pairs of the stacked positions `x` within the reach `dhat`, in the order of
/// [`each_near`].
fn near_pairs(x: &DVector<f64>, closed: bool, dhat: f64) -> Vec<Near> {
    let mut pairs = Vec::new();
    each_near(x, closed, dhat, |near| pairs.push(near));
    pairs
}

/// The barrier's energy κ Σ b(d) over the node-edge pairs of the stacked positions `x`
/// ([x…, y…], normalised units) of a contour (closed or open), with stiffness `kappa` and
/// reach `dhat`: infinite when a node lies on an edge.
pub fn energy(x: &DVector<f64>, closed: bool, kappa: f64, dhat: f64) -> f64 {
    if kappa > 0.0 {
        energy_of_pairs(&near_pairs(x, closed, dhat), kappa, dhat)
    } else {
        0.0
    }
}

/// κ Σ b(d) over `pairs` (see [`energy`]).
fn energy_of_pairs(pairs: &[Near], kappa: f64, dhat: f64) -> f64 {
    let mut e = 0.0;
    for near in pairs {
        e += barrier(near.d, dhat);
    }
    kappa * e
}

/// The barrier's nodal forces −∇(κ Σ b) over the node-edge pairs `pairs` ([`near_pairs`]) of
/// a contour of `m` nodes, with stiffness `kappa` and reach `dhat`: a vector in the stacked
/// layout [x…, y…] of the positions (normalised units).
fn forces_of_pairs(pairs: &[Near], m: usize, kappa: f64, dhat: f64) -> DVector<f64> {
    let mut f = DVector::zeros(2 * m);
    for &Near {
        n,
        i0,
        i1,
        s,
        gap,
        d,
    } in pairs
    {
        if d == 0.0 {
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
    f
}

/// One time step's incremental potential with contact (IPC, Li et al. 2020, §3), in modal
/// coordinates q:
///
/// ```text
/// E(q) = ½ Σⱼ k̂ⱼ (qⱼ − q̃ⱼ)² + κ Σ b(d(X₁ + Φ q))
/// ```
///
/// where q̃ is the step's end without contact and k̂ⱼ each mode's effective stiffness in that
/// step (eq. 16): its minimiser is the Newmark step with the barrier's load taken at the
/// step's end, k̂ⱼ (qⱼ − q̃ⱼ) = (Φᵀ F)ⱼ, i.e. the contact treated implicitly, which no
/// stiffness of the barrier can make unstable.
pub struct Incremental<'a> {
    /// Φ, the kept modes as columns (normalised units).
    pub modes: &'a DMatrix<f64>,
    /// X₁, the initial nodes (stacked).
    pub initial: &'a DVector<f64>,
    /// k̂ⱼ of every kept mode in this step.
    pub stiffness: &'a [f64],
    /// q̃, the step's end without contact.
    pub free: &'a DVector<f64>,
    /// The barrier's stiffness κ and reach d̂.
    pub kappa: f64,
    /// The barrier's reach d̂ (normalised units, [`reach`]).
    pub reach: f64,
    /// Whether the contour is closed.
    pub closed: bool,
}

/// Moves of [`Incremental::minimise`] at most. Each step needs only a state that is simple
/// and lower in E than its start, not E's exact minimiser; measured on the different-object
/// survey (`examples/different_objects_survey.rs`, 156 pairs with the glyphs, at 60 / 120
/// nodes), 10, 30 and 100 moves give 156 / 156, 156 / 156 and 156 / 155 fold-free pairs,
/// with the self-contact released to arrive on 0 / 2, 1 / 3 and 1 / 2 pairs, in 2.2 / 11.9,
/// 3.1 / 12.9 and 2.7 / 17.0 s.
pub const ITERATIONS: usize = 10;

impl Incremental<'_> {
    fn positions(&self, q: &DVector<f64>) -> DVector<f64> {
        self.initial + crate::linalg::apply(self.modes, q)
    }

    /// E(q) (type docs), infinite where the outline X₁ + Φ q crosses itself.
    pub fn energy(&self, q: &DVector<f64>) -> f64 {
        self.energy_of(q, &self.positions(q)).0
    }

    /// E(q) with the positions x = X₁ + Φ q given, and the node-edge pairs within the reach
    /// there (none where E is infinite): the next move's forces are those of the same pairs.
    fn energy_of(&self, q: &DVector<f64>, x: &DVector<f64>) -> (f64, Vec<Near>) {
        if polyline_self_intersects(&unstack(x), self.closed) {
            return (f64::INFINITY, Vec::new());
        }
        let inertia: f64 = (0..q.len())
            .map(|j| 0.5 * self.stiffness[j] * (q[j] - self.free[j]).powi(2))
            .sum();
        if self.kappa > 0.0 {
            let pairs = near_pairs(x, self.closed, self.reach);
            (
                inertia + energy_of_pairs(&pairs, self.kappa, self.reach),
                pairs,
            )
        } else {
            (inertia, Vec::new())
        }
    }

    /// The end of the step from `start` (the step's beginning, whose outline is simple): q̃
    /// itself when its outline is simple and out of every barrier's reach; otherwise E
    /// descended from `start` along its gradient scaled by 1/k̂ⱼ (the inverse of E's
    /// Hessian without the barrier), each move halved until E falls, for at most
    /// [`ITERATIONS`] moves. As E is infinite where the outline crosses itself, every
    /// accepted state is simple: the crossing test stands in for IPC's continuous collision
    /// detection. The parts of the body clear of contact take their step, and the parts in
    /// contact slide along each other.
    ///
    /// IPC itself takes Newton moves, with the barrier's Hessian; measured on the
    /// different-object survey (`examples/different_objects_survey.rs`, 156 pairs at 60 and
    /// 120 nodes), they press the contacts into the stiff end of the barrier, where the body
    /// jams: 154 and 147 fold-free, against 156 and 156 with these scaled-gradient moves,
    /// and nine times the time at 120 nodes.
    pub fn minimise(&self, start: &DVector<f64>) -> DVector<f64> {
        let free_x = self.positions(self.free);
        if energy(&free_x, self.closed, self.kappa, self.reach) == 0.0
            && !polyline_self_intersects(&unstack(&free_x), self.closed)
        {
            return self.free.clone();
        }
        let mut q = start.clone();
        let mut x = self.positions(&q);
        let (mut e, mut pairs) = self.energy_of(&q, &x);
        if !e.is_finite() {
            return q;
        }
        let m = x.len() / 2;
        for _ in 0..ITERATIONS {
            let pushes = crate::linalg::apply_transposed(
                self.modes,
                &forces_of_pairs(&pairs, m, self.kappa, self.reach),
            );
            let dir = DVector::from_fn(q.len(), |j, _| {
                self.free[j] - q[j] + pushes[j] / self.stiffness[j]
            });
            // The positions are linear in q: each trial's are x + s Φ d, one product with Φ
            // per move instead of one per halving (at 1000 nodes the halvings' products were
            // three quarters of a contact-held morph's integration).
            let along = crate::linalg::apply(self.modes, &dir);
            let mut s = 1.0;
            let mut moved = false;
            for _ in 0..=20 {
                let trial = &q + &dir * s;
                let xt = &x + &along * s;
                let (et, near) = self.energy_of(&trial, &xt);
                if et < e {
                    (q, e, x, pairs, moved) = (trial, et, xt, near, true);
                    break;
                }
                s *= 0.5;
            }
            // Converged: the move changes q by rounding only, or none lowers E.
            if !moved || s * dir.amax() <= 1e-12 * (1.0 + q.amax()) {
                break;
            }
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::stack;

    /// The barrier's nodal forces on the stacked positions `x` of a contour, as
    /// [`Incremental::minimise`] takes them from the pairs its energy found.
    fn forces(x: &DVector<f64>, closed: bool, kappa: f64, dhat: f64) -> DVector<f64> {
        forces_of_pairs(&near_pairs(x, closed, dhat), x.len() / 2, kappa, dhat)
    }

    /// A thin U whose node 5, on the right arm, sits `gap` from the edge 1-2 of the left arm
    /// (x = 0).
    fn thin_u(gap: f64) -> [Point; 7] {
        [
            Point::new(0.0, 0.0),
            Point::new(0.0, 2.0),
            Point::new(0.0, 4.0),
            Point::new(1.0, 4.0),
            Point::new(1.0, 2.5),
            Point::new(gap, 3.0),
            Point::new(1.0, 0.0),
        ]
    }

    #[test]
    fn the_grid_search_visits_the_pairs_of_a_scan_of_every_node_in_its_order() {
        // A wavy ring whose waves nearly touch: many node-edge pairs within reach, and nodes
        // of equal x and y (the ring's symmetry) on cell edges. Then the same ring with one
        // node pulled far out (a grid widened past its spacing, and two long edges), and a
        // comb of straight vertical teeth (many nodes of one x, as a sort by x would see).
        let m = 120;
        let ring: Vec<Point> = (0..m)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / m as f64;
                let r = 1.0 + 0.45 * (9.0 * t).sin();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect();
        let mut pulled = ring.clone();
        pulled[7] = Point::new(40.0, -25.0);
        let comb: Vec<Point> = (0..m)
            .map(|i| {
                let (tooth, k) = (i / 20, i % 20);
                let up = if k < 10 { k } else { 19 - k };
                Point::new(
                    0.1 * tooth as f64 + 0.03 * (k / 10) as f64,
                    0.05 * up as f64,
                )
            })
            .collect();
        for (pts, closed, dhat) in [
            (&ring, true, 0.05),
            (&ring, true, 0.2),
            (&ring, false, 0.2),
            (&pulled, true, 0.2),
            (&comb, true, 0.04),
            (&comb, false, 0.04),
        ] {
            let x = stack(pts);
            let mut found = Vec::new();
            each_near(&x, closed, dhat, |n| found.push((n.i0, n.n, n.d.to_bits())));
            // Every node of every edge, the neighbours along the contour left out.
            let mut scan = Vec::new();
            let edges = if closed { m } else { m - 1 };
            for e in 0..edges {
                let (i0, i1) = (e, (e + 1) % m);
                let (a, b) = (pts[i0], pts[i1]);
                for (n, &q) in pts.iter().enumerate() {
                    let next_to = |k: usize| (n + m - k) % m == 1 || (k + m - n) % m == 1;
                    if n == i0 || n == i1 || (next_to(i0) && next_to(i1)) {
                        continue;
                    }
                    let ab = b - a;
                    let s = ((q - a).dot(ab) / ab.norm2()).clamp(0.0, 1.0);
                    let d = (q - (a + ab * s)).norm();
                    if d < dhat {
                        scan.push((i0, n, d.to_bits()));
                    }
                }
            }
            assert!(!scan.is_empty());
            assert_eq!(found, scan, "closed {closed}, reach {dhat}");
        }
    }

    #[test]
    fn non_finite_nodes_and_their_edges_take_part_in_no_pair() {
        // The wavy ring of the test above, with two nodes made NaN and infinite: the pairs
        // are those of the finite ring without any that involves them.
        let m = 120;
        let mut pts: Vec<Point> = (0..m)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / m as f64;
                let r = 1.0 + 0.45 * (9.0 * t).sin();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect();
        let pairs = |pts: &[Point]| {
            let mut found = Vec::new();
            each_near(&stack(pts), true, 0.2, |n| found.push((n.i0, n.i1, n.n)));
            found
        };
        let bad = [3, 40];
        let full: Vec<_> = pairs(&pts)
            .into_iter()
            .filter(|&(i0, i1, n)| ![i0, i1, n].iter().any(|k| bad.contains(k)))
            .collect();
        pts[3] = Point::new(f64::NAN, 0.5);
        pts[40] = Point::new(f64::INFINITY, -0.5);
        assert!(!full.is_empty());
        assert_eq!(pairs(&pts), full);
    }

    #[test]
    fn the_barrier_pushes_a_node_off_a_near_edge_and_sums_to_zero() {
        let pts = thin_u(0.1);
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
    fn the_forces_are_minus_the_gradient_of_the_energy() {
        // The thin U, every coordinate perturbed by central differences.
        let (x, kappa, dhat) = (stack(&thin_u(0.2)), 0.7, 0.5);
        let f = forces(&x, true, kappa, dhat);
        assert!(f.amax() > 0.1, "the barrier acts: {f}");
        let h = 1e-6;
        for k in 0..x.len() {
            let (mut up, mut down) = (x.clone(), x.clone());
            up[k] += h;
            down[k] -= h;
            let slope =
                (energy(&up, true, kappa, dhat) - energy(&down, true, kappa, dhat)) / (2.0 * h);
            // Central differences of a smooth function: error O(h²) times the third
            // derivative, and 1e-16/h of rounding; 1e-6 relative to the largest force.
            assert!(
                (f[k] + slope).abs() < 1e-6 * f.amax(),
                "{k}: {} vs {}",
                f[k],
                -slope
            );
        }
        assert_eq!(barrier(dhat, dhat), 0.0);
        assert!(barrier(0.0, dhat).is_infinite());
    }

    /// The step's end of [`Incremental::minimise`] from rest for a house-shaped pentagon
    /// (a unit square with its apex, node 3, at (0.5, 1.2)) in node coordinates (Φ = I,
    /// k̂ = 1, κ = 1, d̂ = 0.1), with the free step `step` (stacked displacements): the
    /// initial nodes, the free step's and the minimised end's displacements, and E at the
    /// start and at the end.
    fn house_step(step: &[f64]) -> (DVector<f64>, DVector<f64>, DVector<f64>, f64, f64) {
        let base = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.5, 1.2),
            Point::new(0.0, 1.0),
        ];
        let (x, phi) = (stack(&base), DMatrix::identity(10, 10));
        let free = DVector::from_column_slice(step);
        let problem = Incremental {
            modes: &phi,
            initial: &x,
            stiffness: &[1.0; 10],
            free: &free,
            kappa: 1.0,
            reach: 0.1,
            closed: true,
        };
        let start = DVector::zeros(10);
        let end = problem.minimise(&start);
        let (e0, e1) = (problem.energy(&start), problem.energy(&end));
        (x, free, end, e0, e1)
    }

    #[test]
    fn a_step_clear_of_contact_is_the_free_step() {
        // Everything moves 3 to the right: no node nears an edge.
        let step = [3.0, 3.0, 3.0, 3.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let (_, free, end, _, _) = house_step(&step);
        assert_eq!(end, free);
    }

    #[test]
    fn a_crossing_step_ends_simple_and_lower_and_the_free_parts_take_their_step() {
        // Node 3 (the roof's apex) is sent down through the floor 0-1, node 2 moves right
        // by 0.3, and node 4 up by 0.2, clear of every barrier.
        let mut step = [0.0; 10];
        step[5 + 3] = -1.5;
        step[2] = 0.3;
        step[5 + 4] = 0.2;
        let (x, free, end, e_start, e_end) = house_step(&step);
        assert!(polyline_self_intersects(&unstack(&(&x + &free)), true));
        assert!(!polyline_self_intersects(&unstack(&(&x + &end)), true));
        assert!(e_end < e_start, "{e_end} {e_start}");
        // The apex comes down as far as the floor's barrier lets it: below its start, above
        // the floor, which gives way a little under the barrier's reaction.
        let p = unstack(&(&x + &end));
        assert!(p[3].y < 1.0 && p[3].y > p[0].y.max(p[1].y), "{p:?}");
        // The nodes clear of contact are not held with the apex: each move takes them the
        // share s of what is left of their step, s halved only as far as the contact needs,
        // so that a few moves bring them most of the way (96.8 % measured for both; the
        // whole step cut back until simple, as a uniform step limit does, leaves 50 %).
        assert!(end[2] > 0.95 * step[2], "{}", end[2]);
        assert!(end[5 + 4] > 0.95 * step[5 + 4], "{}", end[5 + 4]);
    }
}
