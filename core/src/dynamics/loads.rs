//! Applied loads ("charges") pulling the initial shape towards the target (eq. 20-21,
//! method.md §5).
//!
//! Every node of the initial shape gets a *target point*: a matched node its partner (eq. 20);
//! an unmatched node B, lying between its nearest matched neighbours A and C along the contour
//! (A ↔ A', C ↔ C'), a point of the target between A' and C', by one of two rules
//! ([`Unmatched`]).
//!
//! **Along the contour** (the default): the unmatched nodes between A and C are placed as one
//! run on the target's stretch from A' to C' ([`super::runs`]): on the stretch's own nodes
//! first (each of them taken when the run has as many nodes or more, its corners when it has
//! fewer), the rest at their shares of the arc length from A to C between their placed
//! neighbours. Every target then lies on the target's outline, so the morph ends on B's
//! outline, not on chords or inside it, and the image morph's last frame is B itself
//! (method.md §9). Where matched neighbours (or a run short of nodes) would leave a corner of
//! B off the last state's outline, the run is widened over the pairs around it, for a computed
//! correspondence (`mend` below); pairs the user gave are kept.
//!
//! **Eq. 21** (`paper`): a point built from the target nodes B' between A' and C':
//!
//! - several candidates B': their weighted mean with weights w_B' ∝ D_tot − D_B', normalised to
//!   sum to one (the paper's weights (D_tot − D_B')/D_tot do not, and vanish for a single
//!   candidate), where D_B' = |X₁,B − X₂,B'| and D_tot = Σ D_B';
//! - a single candidate: that node (weight 1);
//! - none (A' and C' adjacent): the point of the segment A'C' at B's proportional arc position
//!   between A and C.
//!
//! The weights are read from the initial shape X₁, as eq. 21 writes, so the target point is
//! fixed; the load on every node is then R_i = k (T_i − X_{j,i}) from the current shape X_j.
//! For a matched node this is eq. 20; for an unmatched one it replaces eq. 21's X₁,i by the
//! current position, so that the load vanishes when the node reaches its target (eq. 21 as
//! printed never vanishes, and no equilibrium could be reached). Being affine in U, this form
//! also allows the implicit treatment of the attraction (see [`crate::dynamics`]).
//!
//! Contours are walked forward (both are stored counter-clockwise, method.md §0). On an open
//! contour a node before the first (after the last) matched node has one matched neighbour A;
//! its candidates are the target nodes before (after) A', and with none its target is A'; along
//! the contour, its target is at its share of the arc from the contour's start to A (from A to
//! the end) on the target's arc from its start to A' (from A' to its end).

use crate::geometry::{opposite_turns, reversed_index, Point, Shape};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// How the attraction towards the targets becomes forces on the body (method.md §5,
/// `--loads`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Loads {
    /// The attraction k (T − X) read as a body force interpolated like the displacement
    /// (method.md §1: u(X) = Σ h_i(X) u_i): its consistent nodal load vector is
    /// R = k M̂ (T − X) with M̂ = M / μ̄, μ̄ the mean diagonal of M, so that k keeps its
    /// meaning. A uniform pull then gives a uniform acceleration, and in modal coordinates the
    /// attraction is diagonal (Φᵀ M̂ Φ = I / μ̄).
    #[default]
    Consistent,
    /// The paper's literal reading of eq. 20: R_i = k (T_i − X_i) as a force on node i. With
    /// the element's consistent (far from diagonal) mass, a uniform pull gives non-uniform
    /// accelerations that excite the zig-zag modes, and the modes are coupled by k ΦᵀΦ.
    Nodal,
}

impl Loads {
    /// The lowercase name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Loads::Consistent => "consistent",
            Loads::Nodal => "nodal",
        }
    }
}

/// Where an unmatched node is pulled (method.md §5, module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Unmatched {
    /// Along the target's contour between its matched neighbours' partners: the run of
    /// unmatched nodes between them on the target's own nodes there first, the rest at their
    /// shares of the arc ([`super::runs`]): the morph ends on the target's outline.
    #[default]
    Contour,
    /// The paper's eq. 21: a weighted mean of the target nodes between the partners, which
    /// lies inside a convex stretch of the target's outline.
    Paper,
}

impl Unmatched {
    /// The lowercase name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Unmatched::Contour => "contour",
            Unmatched::Paper => "paper",
        }
    }
}

/// Why the node pairs cannot drive a morph.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// No pair at all: nothing pulls the shape.
    #[error("no matched node pairs, and the loads of eq. 20-21 need at least one (match the shapes with another method or give matches)")]
    NoMatches,
    /// A pair refers to a node that does not exist.
    #[error("match ({a}, {b}) refers to a missing node: the shapes have {m} and {n} nodes (give indices below the node counts)")]
    OutOfRange {
        /// Node of the initial shape.
        a: usize,
        /// Node of the target shape.
        b: usize,
        /// Nodes of the initial shape.
        m: usize,
        /// Nodes of the target shape.
        n: usize,
    },
    /// A node of the initial shape has two partners.
    #[error("node {0} of the initial shape is matched more than once (give each node at most one partner)")]
    MatchedTwice(usize),
}

/// The point each node of the initial shape is pulled to (method.md §5), in the coordinates
/// of the shapes it was built from.
#[derive(Clone, Debug, PartialEq)]
pub struct Targets {
    /// Target point T_i of each node of the initial shape.
    pub points: Vec<Point>,
    /// The partner of node i in the target shape, `None` for an unmatched node (whose target
    /// comes from eq. 21).
    pub partner: Vec<Option<usize>>,
}

impl Targets {
    /// Targets of the nodes of `initial` towards `target` given the matched pairs
    /// (i in `initial`, j in `target`): eq. 20 for matched nodes, `rule` for the others
    /// (method.md §5). With `widen`, a stretch of the target that matched neighbours cut short
    /// is widened over the pairs around it (along the contour only, the module's `mend`): for a computed
    /// correspondence. Without, every matched node keeps its partner: for pairs the user gave.
    /// The construction is invariant under a similarity applied to both shapes.
    pub fn new(
        initial: &Shape,
        target: &Shape,
        pairs: &[(usize, usize)],
        rule: Unmatched,
        widen: bool,
    ) -> Result<Targets, LoadError> {
        let (m, n) = (initial.len(), target.len());
        if pairs.is_empty() {
            return Err(LoadError::NoMatches);
        }
        let mut partner = vec![None; m];
        for &(a, b) in pairs {
            if a >= m || b >= n {
                return Err(LoadError::OutOfRange { a, b, m, n });
            }
            if partner[a].replace(b).is_some() {
                return Err(LoadError::MatchedTwice(a));
            }
        }
        // Matched nodes in contour order, with their partners. Unmatched nodes are placed
        // walking B between partners the way A runs: B's nodes taken the other way round
        // when its contour turns the other way (a clockwise drawing against a traced outline).
        let back = |j: usize| reversed_index(j, n);
        let reversed =
            initial.closed && target.closed && opposite_turns(&initial.nodes, &target.nodes);
        let walked = if reversed {
            Cow::Owned(target.reversed())
        } else {
            Cow::Borrowed(target)
        };
        let matched: Vec<(usize, usize)> = (0..m)
            .filter_map(|i| partner[i].map(|j| (i, if reversed { back(j) } else { j })))
            .collect();
        let runs = match rule {
            Unmatched::Contour => along_contour(initial, &walked, &matched, widen),
            Unmatched::Paper => Vec::new(),
        };
        // A matched node inside a mended window ([`mend`]) goes where its run places it.
        let points = (0..m)
            .map(
                |i| match (partner[i], rule, runs.get(i).copied().flatten()) {
                    (_, Unmatched::Contour, Some(t)) => t,
                    (Some(j), _, _) => target.nodes[j],
                    (None, Unmatched::Contour, None) => walked.nodes[0],
                    (None, Unmatched::Paper, _) => unmatched_target(initial, &walked, &matched, i),
                },
            )
            .collect();
        Ok(Targets { points, partner })
    }

    /// Number of matched nodes.
    pub fn matched_count(&self) -> usize {
        self.partner.iter().filter(|p| p.is_some()).count()
    }
}

/// Target of the unmatched node `b` by the neighbourhood rule (eq. 21, method.md §5);
/// `matched` lists the (node, partner) pairs in contour order, at least one.
fn unmatched_target(
    initial: &Shape,
    target: &Shape,
    matched: &[(usize, usize)],
    b: usize,
) -> Point {
    let m = initial.len();
    let (x1, x2) = (&initial.nodes, &target.nodes);
    let first = matched[0];
    let last = matched[matched.len() - 1];
    // Nearest matched nodes after and before b, in contour order.
    let next = matched.iter().copied().find(|&(i, _)| i > b);
    let prev = matched.iter().rev().copied().find(|&(i, _)| i < b);
    if !initial.closed {
        // Before the first matched node: candidates are the target nodes before its partner.
        if prev.is_none() {
            let (_, cp) = next.unwrap_or(first);
            return weighted(x1[b], &x2[..cp]).unwrap_or(x2[cp]);
        }
        // After the last one: the target nodes after its partner.
        if next.is_none() {
            let (_, ap) = prev.unwrap_or(last);
            return weighted(x1[b], &x2[ap + 1..]).unwrap_or(x2[ap]);
        }
    }
    let (a, ap) = prev.unwrap_or(last);
    let (c, cp) = next.unwrap_or(first);
    let candidates: Vec<Point> = between(target, ap, cp, a == c)
        .into_iter()
        .map(|j| x2[j])
        .collect();
    if let Some(t) = weighted(x1[b], &candidates) {
        return t;
    }
    // No node between A' and C': B's proportional arc position on the segment A'C'.
    let arc = |from: usize, to: usize| -> f64 {
        let mut len = 0.0;
        let mut i = from;
        while i != to {
            let k = (i + 1) % m;
            len += x1[i].distance(x1[k]);
            i = k;
        }
        len
    };
    let total = arc(a, c);
    let s = if total > 0.0 { arc(a, b) / total } else { 0.5 };
    x2[ap].lerp(x2[cp], s)
}

/// Length of the polyline `points` from node `from` forward to node `to` (wrapping round when
/// `closed`; the whole loop when `from == to` and `whole`).
fn arc(points: &[Point], closed: bool, from: usize, to: usize, whole: bool) -> f64 {
    let n = points.len();
    let mut len = 0.0;
    let mut i = from;
    let mut first = whole;
    while (i != to || first) && (closed || i + 1 < n) {
        first = false;
        let k = (i + 1) % n;
        len += points[i].distance(points[k]);
        i = k;
    }
    len
}

/// The point at arc length `s` along `points` from node `from` forward (wrapping when
/// `closed`), the last node reached when `s` is beyond the polyline's end.
fn at_arc(points: &[Point], closed: bool, from: usize, s: f64) -> Point {
    let n = points.len();
    let (mut i, mut left) = (from, s);
    for _ in 0..n {
        if !closed && i + 1 >= n {
            break;
        }
        let k = (i + 1) % n;
        let len = points[i].distance(points[k]);
        if left <= len {
            return points[i].lerp(points[k], if len > 0.0 { left / len } else { 0.0 });
        }
        left -= len;
        i = k;
    }
    points[i]
}

/// Targets of the unmatched nodes along the target's contour (module documentation), `None`
/// for the matched nodes outside every mended window; `matched` lists the (node, partner)
/// pairs in contour order, at least one. The nodes between two matched neighbours are placed
/// as one run ([`super::runs`]), and a run that would cut B's outline short is widened over
/// its neighbours ([`mend`]); on an open contour the nodes before the first (after the last)
/// matched node go to their shares of the arc from the contour's start (to its end). With
/// `widen`, an open contour's ends go to B's ends ([`pinned_ends`]).
fn along_contour(
    initial: &Shape,
    target: &Shape,
    matched: &[(usize, usize)],
    widen: bool,
) -> Vec<Option<Point>> {
    let (x1, x2) = (&initial.nodes, &target.nodes);
    let (m, n) = (x1.len(), x2.len());
    let closed = initial.closed && target.closed;
    let share = |done: f64, all: f64| if all > 0.0 { done / all } else { 0.5 };
    let mut out = vec![None; m];
    let pinned;
    let matched = if !closed && widen {
        pinned = pinned_ends(matched, m, n);
        out[0] = Some(x2[pinned[0].1]);
        out[m - 1] = Some(x2[pinned[pinned.len() - 1].1]);
        &pinned[..]
    } else {
        matched
    };
    let count = matched.len();
    for window in mend(initial, target, matched, widen) {
        for (i, t) in window.run.into_iter().zip(window.placed) {
            out[i] = Some(t);
        }
    }
    if !closed {
        let (first, firstp) = matched[0];
        let (last, lastp) = matched[count - 1];
        for (b, t) in out.iter_mut().enumerate() {
            if b < first {
                let f = share(arc(x1, false, 0, b, false), arc(x1, false, 0, first, false));
                *t = Some(at_arc(x2, false, 0, f * arc(x2, false, 0, firstp, false)));
            } else if b > last {
                let all = arc(x1, false, last, m - 1, false);
                let f = share(arc(x1, false, last, b, false), all);
                *t = Some(at_arc(
                    x2,
                    false,
                    lastp,
                    f * arc(x2, false, lastp, n - 1, false),
                ));
            }
        }
    }
    out
}

/// The matched pairs of two open contours with their ends paired end to end, A's first node
/// with B's first and A's last with B's last (or the other way round when the partners run
/// backwards along B): a curve's ends are its own, and the modes can pair an end with a node
/// inside the other curve (an arc of 30 nodes into a spiral of 50 paired its last node with
/// the spiral's 39th, and the morph ended with the spiral's outer turn left out, 2.5 of its
/// RMS radii from the arc's end). An end matched elsewhere keeps its partner in the
/// correspondence; its target is B's end, and the nodes between go to the stretch between as
/// any run does.
fn pinned_ends(matched: &[(usize, usize)], m: usize, n: usize) -> Vec<(usize, usize)> {
    let forward = matched[0].1 <= matched[matched.len() - 1].1;
    let (first, last) = if forward { (0, n - 1) } else { (n - 1, 0) };
    let mut pinned: Vec<(usize, usize)> = matched
        .iter()
        .copied()
        .filter(|&(i, _)| i != 0 && i != m - 1)
        .collect();
    pinned.insert(0, (0, first));
    pinned.push((m - 1, last));
    pinned
}

/// How far a placed run may leave the target's nodes of its stretch off its polygon before
/// `mend` widens it, as a share of the target's mean node spacing. A run that skips a node
/// of an evenly curved stretch stays well within it (the sagitta across two spacings of a
/// circle of 60 nodes is 5 % of one spacing); a corner left to a chord does not. Measured on
/// the different-object survey with the glyphs (`examples/different_objects_survey.rs`,
/// 156 pairs at 60 / 120 nodes): pairs ending with every node of B within a tenth of B's RMS
/// radius of the last state's outline, 151 / 151 unmended, 151 / 156 at 1, 155 / 156 at 0.5,
/// 156 / 156 at 0.25 and at 0; 0 widens for any node left off, even on a straight stretch,
/// and changed 42 / 28 of the pairs' survey lines against 12 / 8 at 0.25. Every pair arrives
/// fold-free at each.
pub const CUT: f64 = 0.25;

/// A window of consecutive matched pairs: `len` steps from pair `first` to pair
/// `first + len` (cyclically), and the run of A's nodes strictly between its two ends placed
/// on the target's stretch between their partners. The matched pairs inside the window are
/// part of its run.
struct Window {
    first: usize,
    len: usize,
    /// Edges of A and of B from the window's first end to its last, walked forward.
    steps: (usize, usize),
    run: Vec<usize>,
    placed: Vec<Point>,
    /// Farthest node of the target's stretch from the polygon of the placed run (px).
    cut: f64,
}

impl Window {
    /// Nodes of A and of B strictly inside: a − b is what the window has to spare.
    fn surplus(&self) -> isize {
        self.steps.0 as isize - self.steps.1 as isize
    }
}

/// The runs between matched neighbours, mended where one cuts the target short.
///
/// Between two matched neighbours whose partners are b nodes of B apart, a run of a < b
/// nodes of A leaves b − a of B's nodes to its polygon's edges; where those nodes are a corner
/// (a glyph 3 whose neighbouring nodes match across the whole curl of an S) no node of A ever
/// goes there, and the morph ends on a chord across it. Such a run is *cut*: a node of its
/// stretch lies more than [`CUT`] × B's spacing from the polygon of its placement. When A has
/// as many nodes as B or more, a run short of nodes here leaves nodes to spare elsewhere: a cut
/// window is merged, one neighbour at a time, towards the nearest windows with nodes to spare
/// (the fewest merges after which it has a ≥ b), and placed again, the matched pairs inside it
/// now part of its run; it stops as soon as it is no longer cut (with a ≥ b every node of the
/// stretch is a node's target, [`super::runs`]). When no widening can give a cut window enough
/// nodes (B has more nodes than A about it), it is *thinned* instead ([`thinning`]): widened
/// until its placement (a < b) leaves out of B's nodes those on its flattest stretches, not
/// the corner (a thin rectangle of 60 nodes from a heart of 48 ended with a chord across one
/// end, 0.33 of its RMS radius inside it). When the partners do not keep B's order, a cut
/// window that no widening gives enough nodes stays as it is. The worst cut is mended first.
/// Without `widen`, every window is one run between two matched neighbours.
fn mend(initial: &Shape, target: &Shape, matched: &[(usize, usize)], widen: bool) -> Vec<Window> {
    let closed = initial.closed && target.closed;
    let count = matched.len();
    let segments = if closed { count } else { count - 1 };
    let tolerance = CUT * target.mean_spacing();
    let mut windows: Vec<Window> = (0..segments)
        .map(|r| window(initial, target, matched, r, 1))
        .collect();
    if !widen {
        return windows;
    }
    // Windows that no widening mends.
    let mut hopeless = vec![false; windows.len()];
    // Whether the partners walk B once, in order: the windows' steps of B add up to B.
    let walked: usize = windows.iter().map(|w| w.steps.1).sum();
    let in_order = if closed {
        walked == target.len()
    } else {
        walked == matched[0].1.abs_diff(matched[count - 1].1)
    };
    loop {
        let worst = (0..windows.len())
            .filter(|&w| !hopeless[w] && windows[w].surplus() < 0 && windows[w].cut > tolerance)
            .max_by(|&p, &q| windows[p].cut.total_cmp(&windows[q].cut));
        let Some(w) = worst else { break };
        if let Some(side) = widening(&windows, w, closed, (initial.len(), target.len())) {
            let merged = merged(initial, target, matched, &windows, w, side);
            let keep = merge(&mut windows, &mut hopeless, w, side, merged);
            hopeless[keep] = false;
            continue;
        }
        // No widening spares enough nodes: B has more nodes than A about w. A wider window
        // still leaves B's nodes out where its outline is flattest rather than at a corner,
        // when the partners keep B's order (crossing pairs walk B more than once, and no
        // window of them is B's outline in order).
        let thinned = if in_order {
            thinning(initial, target, matched, &windows, w, closed, tolerance)
        } else {
            None
        };
        let mut at = w;
        if let Some((sides, widened)) = thinned {
            // The windows merged one by one; the widened one, placed by `thinning` over the
            // same pairs, replaces their sum.
            for &side in &sides {
                at = absorb(&mut windows, &mut hopeless, at, side);
            }
            windows[at] = widened;
        }
        hopeless[at] = true;
    }
    windows
}

/// The window `w` merged with its neighbour on `side` (−1 before, +1 after).
fn merged(
    initial: &Shape,
    target: &Shape,
    matched: &[(usize, usize)],
    windows: &[Window],
    w: usize,
    side: isize,
) -> Window {
    let (lo, hi) = neighbours(windows.len(), w, side);
    window(
        initial,
        target,
        matched,
        windows[lo].first,
        windows[lo].len + windows[hi].len,
    )
}

/// The first and second of window `w` and its neighbour on `side`, in contour order.
fn neighbours(k: usize, w: usize, side: isize) -> (usize, usize) {
    if side < 0 {
        ((w + k - 1) % k, w)
    } else {
        (w, (w + 1) % k)
    }
}

/// Window `w` and its neighbour on `side` replaced by `merged`; the merged window's index.
fn merge(
    windows: &mut Vec<Window>,
    hopeless: &mut Vec<bool>,
    w: usize,
    side: isize,
    merged: Window,
) -> usize {
    let at = absorb(windows, hopeless, w, side);
    windows[at] = merged;
    at
}

/// Window `w` and its neighbour on `side` made one window of both pair steps, left unplaced
/// (its run, placement and cut still the first's, for the caller to replace); its index.
fn absorb(windows: &mut Vec<Window>, hopeless: &mut Vec<bool>, w: usize, side: isize) -> usize {
    let (lo, hi) = neighbours(windows.len(), w, side);
    let (keep, gone) = (lo.min(hi), lo.max(hi));
    windows[keep].first = windows[lo].first;
    windows[keep].len = windows[lo].len + windows[hi].len;
    windows.remove(gone);
    hopeless.remove(gone);
    keep
}

/// The merges of window `w`, one neighbour at a time on the side whose merged window is cut
/// least, that bring its cut within `tolerance`, or failing that the prefix of those merges
/// whose window is cut least, if that is under half its own cut; `None` otherwise. With the
/// sides, the widened window they make, placed. For a window
/// that no widening gives nodes to spare ([`widening`]): its placement (a < b) then chooses
/// which of B's nodes to leave out over the whole widened stretch. Its stretch stays within
/// [`super::runs::MAX_NODES`] nodes of B and short of the whole contour.
fn thinning(
    initial: &Shape,
    target: &Shape,
    matched: &[(usize, usize)],
    windows: &[Window],
    w: usize,
    closed: bool,
    tolerance: f64,
) -> Option<(Vec<isize>, Window)> {
    let k = windows.len();
    let (mut first, mut last) = (w, w);
    let mut sides = Vec::new();
    let (mut least, mut best) = (windows[w].cut * 0.5, None);
    while sides.len() + 2 < k.max(2) {
        let mut options = Vec::new();
        for side in [-1isize, 1] {
            let (from, to) = if side < 0 {
                ((first + k - 1) % k, last)
            } else {
                (first, (last + 1) % k)
            };
            if !closed && (side < 0 && first == 0 || side > 0 && last + 1 == k) {
                continue;
            }
            let len: usize = (0..=(to + k - from) % k)
                .map(|d| windows[(from + d) % k].len)
                .sum();
            let grown = window(initial, target, matched, windows[from].first, len);
            if grown.steps.1 <= super::runs::MAX_NODES {
                options.push((side, from, to, grown));
            }
        }
        let Some((side, from, to, grown)) = options
            .into_iter()
            .min_by(|p, q| p.3.cut.total_cmp(&q.3.cut))
        else {
            break;
        };
        sides.push(side);
        (first, last) = (from, to);
        let done = grown.cut <= tolerance;
        if grown.cut < least {
            least = grown.cut;
            best = Some((sides.len(), grown));
        }
        if done {
            break;
        }
    }
    best.map(|(count, widened)| {
        sides.truncate(count);
        (sides, widened)
    })
}

/// The side (−1 before, +1 after) towards which window `w` widens: the first step of the
/// fewest merges, on either side, after which it has nodes to spare (a ≥ b), the side whose
/// next window spares more when both are needed; `None` when no widening within the contour
/// gets there. `nodes` are the node counts of A and B.
fn widening(windows: &[Window], w: usize, closed: bool, nodes: (usize, usize)) -> Option<isize> {
    let k = windows.len();
    // Steps of A and B of w and its first d neighbours on one side, d = 0, 1, …, as far as
    // the contour goes (on a closed one, k − 1 neighbours at most on both sides together).
    let sums = |side: isize| -> Vec<(usize, usize)> {
        let mut out = vec![windows[w].steps];
        for d in 1..k {
            let at = w as isize + side * d as isize;
            let at = if closed {
                at.rem_euclid(k as isize)
            } else if (0..k as isize).contains(&at) {
                at
            } else {
                break;
            };
            let (sa, sb) = out[d - 1];
            let v = windows[at as usize].steps;
            out.push((sa + v.0, sb + v.1));
        }
        out
    };
    let (left, right) = (sums(-1), sums(1));
    let own = windows[w].steps;
    let fits = |before: usize, after: usize| -> bool {
        let (sa, sb) = (
            left[before].0 + right[after].0 - own.0,
            left[before].1 + right[after].1 - own.1,
        );
        // A window over the whole contour ends where it starts: B walked exactly once.
        let whole = closed && before + after + 1 == k;
        sa >= sb && sa <= nodes.0 && sb <= nodes.1 && (!whole || sb == nodes.1)
    };
    let (before, after) = (0..k)
        .flat_map(|total| (0..=total).map(move |before| (before, total - before)))
        .filter(|&(before, after)| before < left.len() && after < right.len())
        .filter(|&(before, after)| !closed || before + after < k)
        .find(|&(before, after)| fits(before, after))?;
    Some(match (before, after) {
        (0, _) => 1,
        (_, 0) => -1,
        _ => {
            let next = |side: isize| &windows[(w as isize + side).rem_euclid(k as isize) as usize];
            if next(-1).surplus() > next(1).surplus() {
                -1
            } else {
                1
            }
        }
    })
}

/// The window of `len` steps from matched pair `first`: its run placed ([`Window`]).
fn window(
    initial: &Shape,
    target: &Shape,
    matched: &[(usize, usize)],
    first: usize,
    len: usize,
) -> Window {
    let (x1, x2) = (&initial.nodes, &target.nodes);
    let (m, n) = (x1.len(), x2.len());
    let closed = initial.closed && target.closed;
    let count = matched.len();
    let (a, ap) = matched[first];
    let (c, cp) = matched[(first + len) % count];
    // The run: A's nodes strictly between a and c (all but a when the window is the whole
    // contour).
    let run: Vec<usize> = (1..m)
        .map(|k| (a + k) % m)
        .take_while(|&i| i != c)
        .collect();
    // B's steps: those of the window's matched steps added up (each from its partner to the
    // next one's, forward), so that a window walks B as its pairs do.
    let b_steps = |from: usize, to: usize, all: bool| -> usize {
        if closed {
            if from == to && all {
                n
            } else {
                (to + n - from) % n
            }
        } else {
            from.abs_diff(to)
        }
    };
    let steps_b: usize = (first..first + len)
        .map(|r| {
            let (i, p) = matched[r % count];
            let (j, q) = matched[(r + 1) % count];
            b_steps(p, q, i == j)
        })
        .sum();
    let steps = (run.len() + 1, steps_b);
    let share = |done: f64, all: f64| if all > 0.0 { done / all } else { 0.5 };
    let total = arc(x1, closed, a, c, a == c);
    // Each node's arc from A, summed edge by edge in the order `arc` sums them.
    let mut along = 0.0;
    let mut before = a;
    let shares: Vec<f64> = run
        .iter()
        .map(|&i| {
            along += x1[before].distance(x1[i]);
            before = i;
            share(along, total)
        })
        .collect();
    // The target's stretch from A' to C' the way A runs, its own nodes between.
    let stretch: Vec<Point> = if closed {
        (0..=steps_b.min(n)).map(|k| x2[(ap + k) % n]).collect()
    } else if ap <= cp {
        x2[ap..=cp].to_vec()
    } else {
        x2[cp..=ap].iter().rev().copied().collect()
    };
    // With no node of A between them, the pairs' edge is the chord across the stretch.
    let placed = super::runs::place(&shares, &stretch);
    let cut = super::runs::cut(&placed, &stretch);
    Window {
        first,
        len,
        steps,
        run,
        placed,
        cut,
    }
}

/// Target nodes strictly between `from` and `to` walking forward (the whole contour but
/// `from` when both neighbours are the same matched node, `loop_all`).
fn between(target: &Shape, from: usize, to: usize, loop_all: bool) -> Vec<usize> {
    let n = target.len();
    if target.closed {
        if from == to && !loop_all {
            return Vec::new();
        }
        let mut out = Vec::new();
        let mut j = (from + 1) % n;
        while j != to {
            out.push(j);
            j = (j + 1) % n;
        }
        out
    } else {
        let (lo, hi) = (from.min(to), from.max(to));
        (lo + 1..hi).collect()
    }
}

/// Weighted mean of the candidates with normalised weights w ∝ D_tot − D (method.md §5),
/// D the distance from `node`; `None` without candidates.
fn weighted(node: Point, candidates: &[Point]) -> Option<Point> {
    match candidates {
        [] => None,
        [only] => Some(*only),
        _ => {
            let d: Vec<f64> = candidates.iter().map(|&p| p.distance(node)).collect();
            let total: f64 = d.iter().sum();
            let raw: Vec<f64> = d.iter().map(|&di| total - di).collect();
            let sum: f64 = raw.iter().sum();
            let uniform = 1.0 / candidates.len() as f64;
            let mut t = Point::default();
            for (p, w) in candidates.iter().zip(&raw) {
                // sum = (count − 1) D_tot vanishes only if every candidate sits on the node.
                let w = if sum > 0.0 { w / sum } else { uniform };
                t += *p * w;
            }
            Some(t)
        }
    }
}

/// The attraction's nodal intensity k (T − X) on every node (eq. 20, and eq. 21 as read in the
/// module documentation): the nodal loads themselves with [`Loads::Nodal`], the body force
/// at the nodes whose consistent load vector is M̂ times this with [`Loads::Consistent`]. A
/// vector in the layout [R_x,1..R_x,m, R_y,1..R_y,m] (method.md §0); `targets` and `current`
/// are stacked the same way.
pub fn attraction(k: f64, targets: &DVector<f64>, current: &DVector<f64>) -> DVector<f64> {
    (targets - current) * k
}

/// Magnitude |R_i| of each node's load from a stacked load vector.
pub fn magnitudes(loads: &DVector<f64>) -> Vec<f64> {
    let m = loads.len() / 2;
    (0..m).map(|i| loads[i].hypot(loads[m + i])).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::polar;

    fn circle(r: f64, m: usize) -> Shape {
        Shape::new(polar(Point::new(0.0, 0.0), m, |_| r)).unwrap()
    }

    /// A square of 16 nodes, a flower of 40, and the square's four corners matched on it.
    fn square_onto_flower() -> (Shape, Shape, [(usize, usize); 4]) {
        let a = Shape::new(crate::examples::rounded_square(
            Point::new(0.0, 0.0),
            10.0,
            16,
        ))
        .unwrap();
        let b = Shape::new(crate::examples::flower(
            Point::new(3.0, 1.0),
            20.0,
            5,
            0.3,
            40,
        ))
        .unwrap();
        (a, b, [(0, 2), (4, 12), (8, 22), (12, 31)])
    }

    #[test]
    fn along_the_contour_unmatched_nodes_land_on_the_target_outline_in_order() {
        // A square of 16 nodes onto a flower of 40: four matched corners, the rest between.
        let (a, b, pairs) = square_onto_flower();
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        let on_outline = |p: Point| crate::geometry::distance_to_polyline(p, &b.nodes, true);
        // Every target on B's polygon, to rounding of the arc walk (1e-9 of a size of 20).
        for p in &t.points {
            assert!(on_outline(*p) < 1e-9, "{p:?}");
        }
        // In order: the targets walk B's contour once, forward, as A's nodes walk A's.
        let place = |p: Point| {
            let mut best = (f64::INFINITY, 0.0);
            let mut s = 0.0;
            for j in 0..40 {
                let (q, r) = (b.nodes[j], b.nodes[(j + 1) % 40]);
                let d = r - q;
                let f = ((p - q).dot(d) / d.norm2()).clamp(0.0, 1.0);
                let gap = p.distance(q + d * f);
                if gap < best.0 {
                    best = (gap, s + f * d.norm());
                }
                s += d.norm();
            }
            best.1
        };
        let perimeter = b.perimeter();
        let walked: f64 = (0..16)
            .map(|i| (place(t.points[(i + 1) % 16]) - place(t.points[i])).rem_euclid(perimeter))
            .sum();
        assert!(
            (walked - perimeter).abs() < 1e-6 * perimeter,
            "{walked} {perimeter}"
        );
        // Eq. 21's weighted means of several nodes lie inside B's convex stretches instead.
        let paper = Targets::new(&a, &b, &pairs, Unmatched::Paper, true).unwrap();
        assert!(paper.points.iter().any(|&p| on_outline(p) > 0.5));
        // A single matched node: the others spread round the whole outline.
        let one = Targets::new(&a, &b, &[(3, 7)], Unmatched::Contour, true).unwrap();
        assert_eq!(one.points[3], b.nodes[7]);
        assert!(one.points.iter().all(|&p| on_outline(p) < 1e-9));
    }

    #[test]
    fn along_the_contour_runs_land_on_the_target_s_own_nodes() {
        // Square (16) onto flower (40), four corners matched: runs of 3 nodes for stretches of
        // 9 flower nodes go onto 3 of those nodes (runs.rs, a < b), exactly.
        let (a, b, pairs) = square_onto_flower();
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        for (i, p) in t.points.iter().enumerate() {
            assert!(
                b.nodes.contains(p),
                "node {i}'s target {p:?} is not a flower node"
            );
        }
        // The other way round, a flower of 40 onto a square of 16 matched at four nodes: runs
        // of 9 for stretches of 3 cover every node of the square (a >= b).
        let pairs: Vec<(usize, usize)> = pairs.iter().map(|&(i, j)| (j, i)).collect();
        let t = Targets::new(&b, &a, &pairs, Unmatched::Contour, true).unwrap();
        for q in &a.nodes {
            assert!(
                t.points.contains(q),
                "square node {q:?} is no node's target"
            );
        }
    }

    /// A circle of 16 nodes of radius 10, against B: the same circle, or with nodes 5 and 6
    /// pushed out to radius 16 (a tooth), matched node for node except that A's 5 goes to
    /// B's 8 and A's 6-8 are left out (three of B's nodes skipped between A's 4 and 5, three
    /// of A's to spare before A's 9).
    fn skipped_tooth(tooth: bool) -> (Shape, Shape, Vec<(usize, usize)>) {
        let a = circle(10.0, 16);
        let radius = |j: usize| {
            if tooth && (j == 5 || j == 6) {
                16.0
            } else {
                10.0
            }
        };
        let node = |t: f64| (t * 16.0 / std::f64::consts::TAU).round() as usize;
        let b = Shape::new(polar(Point::new(0.0, 0.0), 16, |t| radius(node(t)))).unwrap();
        let mut pairs: Vec<(usize, usize)> = (0..5).map(|i| (i, i)).collect();
        pairs.push((5, 8));
        pairs.extend((9..16).map(|i| (i, i)));
        (a, b, pairs)
    }

    #[test]
    fn a_corner_skipped_by_matched_neighbours_takes_nodes_from_a_run_that_spares_them() {
        let (a, b, pairs) = skipped_tooth(true);
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        // Without the mend, A's 4 → 5 would be the chord from B's 4 to 8, leaving the tooth
        // (6 from the centre) off it. Widened over A's spare run, A's 5-8 take B's 5-8.
        for i in 5..9 {
            assert_eq!(t.points[i], b.nodes[i], "node {i}");
        }
        // The matched pairs outside the window keep their partners; A's 5 stays matched to
        // B's 8 in the correspondence itself.
        for &(i, j) in pairs.iter().filter(|&&(i, _)| i != 5) {
            assert_eq!(t.points[i], b.nodes[j], "node {i}");
        }
        assert_eq!(t.partner[5], Some(8));
        // Every node of B on the targets' polygon.
        for q in &b.nodes {
            assert!(crate::geometry::distance_to_polyline(*q, &t.points, true) < 1e-12);
        }
        // Pairs the user gave are kept: A's 5 goes to B's 8, and the tooth is left off.
        let kept = Targets::new(&a, &b, &pairs, Unmatched::Contour, false).unwrap();
        for &(i, j) in &pairs {
            assert_eq!(kept.points[i], b.nodes[j], "node {i}");
        }
        let tooth = crate::geometry::distance_to_polyline(b.nodes[5], &kept.points, true);
        assert!(tooth > 5.0, "{tooth}");
    }

    #[test]
    fn a_node_skipped_on_an_evenly_curved_stretch_leaves_the_matches_as_they_are() {
        // On the plain circle, A's 4 → 5 skips B's 5, 6 and 7: a chord across four spacings,
        // whose sagitta (10 (1 − cos 45°) = 2.9) is 0.75 of a spacing (3.9): mended.
        let (a, b, pairs) = skipped_tooth(false);
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        assert_eq!(t.points[5], b.nodes[5]);
        // One node skipped (A's 5 onto B's 6, A's 6 onto B's 7, A's 7 and 8 onto B's 8): the
        // sagitta across two spacings, 10 (1 − cos 22.5°) = 0.76, is under CUT × 3.9 = 0.98.
        let mut pairs: Vec<(usize, usize)> = (0..5).map(|i| (i, i)).collect();
        pairs.extend([(5, 6), (6, 7), (7, 8)]);
        pairs.extend((9..16).map(|i| (i, i)));
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        for &(i, j) in &pairs {
            assert_eq!(t.points[i], b.nodes[j], "node {i}");
        }
        // And the node A spares lands between B's 8 and 9.
        assert!(crate::geometry::distance_to_polyline(t.points[8], &b.nodes, true) < 1e-9);
    }

    /// A square of side 40 walked by 20 nodes 8 apart (its corners 0, 5, 10 and 15), with
    /// node 7, on its second side, pushed out by 10 (a tooth); a circle of 18 nodes, each
    /// matched in order to the square's nodes but the tooth and node 12 (on the third side):
    /// every node of A is matched, so no run has one to spare.
    fn tooth_with_no_node_to_spare() -> (Shape, Shape, Vec<(usize, usize)>) {
        let a = circle(20.0, 18);
        // Walked the way the circle turns.
        let side = |k: usize| -> Point {
            let (s, t) = (k / 5, (k % 5) as f64 * 8.0);
            match s {
                0 => Point::new(-20.0, -20.0 + t),
                1 => Point::new(-20.0 + t, 20.0),
                2 => Point::new(20.0, 20.0 - t),
                _ => Point::new(20.0 - t, -20.0),
            }
        };
        let mut nodes: Vec<Point> = (0..20).map(side).collect();
        nodes[7].y += 10.0;
        let b = Shape::new(nodes).unwrap();
        let partners = (0..20).filter(|&j| j != 7 && j != 12);
        (a, b, (0..18).zip(partners).collect())
    }

    #[test]
    fn a_corner_that_no_run_spares_nodes_for_takes_them_where_b_is_straight() {
        let (a, b, pairs) = tooth_with_no_node_to_spare();
        let tooth =
            |t: &Targets| crate::geometry::distance_to_polyline(b.nodes[7], &t.points, true);
        // Kept as matched, the tooth is the chord from B's 6 to 8: 10 off it.
        let kept = Targets::new(&a, &b, &pairs, Unmatched::Contour, false).unwrap();
        assert!((tooth(&kept) - 10.0).abs() < 1e-9, "{}", tooth(&kept));
        // Widened, the window about the tooth leaves out one of B's nodes on a straight side
        // instead (no distance lost there), and the tooth is a target.
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        assert!(t.points.contains(&b.nodes[7]), "{:?}", t.points);
        // Every node of B on the targets' polygon (each left out lies on a straight side),
        // every target one of B's nodes, and the pairs far from the tooth as matched.
        for q in &b.nodes {
            let off = crate::geometry::distance_to_polyline(*q, &t.points, true);
            assert!(off < 1e-9, "{q:?} is {off} off");
        }
        for p in &t.points {
            assert!(b.nodes.contains(p), "{p:?}");
        }
        for &(i, j) in pairs.iter().filter(|&&(_, j)| j >= 12) {
            assert_eq!(t.points[i], b.nodes[j], "node {i}");
        }
        // The correspondence itself is unchanged.
        for &(i, j) in &pairs {
            assert_eq!(t.partner[i], Some(j));
        }
    }

    #[test]
    fn a_cut_that_no_run_can_spare_nodes_for_stays() {
        // More nodes of B than of A: the square's four matched corners onto the flower leave
        // every run short, no widening gives one enough, and none halves a window's cut (each
        // petal needs more nodes than the square has for it): the targets stay as placed.
        let (a, b, pairs) = square_onto_flower();
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        for &(i, j) in &pairs {
            assert_eq!(t.points[i], b.nodes[j]);
        }
        let kept = Targets::new(&a, &b, &pairs, Unmatched::Contour, false).unwrap();
        assert_eq!(t.points, kept.points);
    }

    #[test]
    fn any_pairs_give_targets_on_the_target_outline() {
        // Pairs as a user may give them or `mutual` and `optimal` read them: any nodes, in any
        // order of B (crossing), B's nodes partnered twice, few or many, on closed and open
        // contours of different node counts. Every target lies on B's outline (to rounding of
        // the arc walks, 1e-9 of shapes of radius 20-40), mended or not.
        let mut rng = fastrand::Rng::with_seed(23);
        let mut mended = 0;
        for case in 0..400 {
            let (m, n) = (rng.usize(3..40), rng.usize(3..40));
            let closed = case % 4 != 0;
            let wobbly = |rng: &mut fastrand::Rng, count: usize| {
                let radii: Vec<f64> = (0..count).map(|_| rng.f64() * 20.0 + 20.0).collect();
                let node = |t: f64| (t * count as f64 / std::f64::consts::TAU).round() as usize;
                polar(Point::new(0.0, 0.0), count, |t| radii[node(t) % count])
            };
            let a = Shape::with_closed(wobbly(&mut rng, m), closed).unwrap();
            let b = Shape::with_closed(wobbly(&mut rng, n), closed).unwrap();
            let mut pairs: Vec<(usize, usize)> = Vec::new();
            for i in 0..m {
                if rng.f64() < [0.2, 0.6, 0.95][case % 3] {
                    pairs.push((i, rng.usize(0..n)));
                }
            }
            if pairs.is_empty() {
                pairs.push((rng.usize(0..m), rng.usize(0..n)));
            }
            let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
            for p in &t.points {
                let off = crate::geometry::distance_to_polyline(*p, &b.nodes, closed);
                assert!(off < 1e-9, "case {case}: {p:?} is {off} off B");
            }
            if pairs.iter().any(|&(i, j)| t.points[i] != b.nodes[j]) {
                mended += 1;
            }
        }
        // Widened windows were among them: a matched node sent elsewhere than its partner in
        // 82 of the 400 cases.
        assert!(mended > 40, "{mended}");
    }

    #[test]
    fn matched_nodes_target_their_partners() {
        let a = circle(10.0, 8);
        let b = circle(20.0, 8);
        let pairs: Vec<_> = (0..8).map(|i| (i, (i + 1) % 8)).collect();
        let t = Targets::new(&a, &b, &pairs, Unmatched::Paper, true).unwrap();
        for (i, p) in t.points.iter().enumerate() {
            assert_eq!(*p, b.nodes[(i + 1) % 8]);
        }
        assert_eq!(t.matched_count(), 8);
    }

    #[test]
    fn two_candidates_weigh_the_closer_one_more_and_sum_to_one() {
        // Nodes 1-3 of A are unmatched between A = 0 and C = 4 (partners 0 and 3 of B):
        // B' ∈ {1, 2}; for two candidates the normalised weights are D₂/D_tot and D₁/D_tot.
        let a = circle(10.0, 8);
        let b = circle(12.0, 6);
        let pairs = [(0, 0), (4, 3), (6, 4)];
        let t = Targets::new(&a, &b, &pairs, Unmatched::Paper, true).unwrap();
        for node in [1, 2, 3] {
            let (p1, p2) = (b.nodes[1], b.nodes[2]);
            let (d1, d2) = (a.nodes[node].distance(p1), a.nodes[node].distance(p2));
            let expect = p1 * (d2 / (d1 + d2)) + p2 * (d1 / (d1 + d2));
            assert!((t.points[node] - expect).norm() < 1e-12);
        }
        // Node 1 is nearer B'1 than B'2, so its target is nearer B'1 too.
        assert!(t.points[1].distance(b.nodes[1]) < t.points[1].distance(b.nodes[2]));
        // Node 5 (between 4 ↔ 3 and 6 ↔ 4, adjacent partners) lies on the segment, halfway
        // by arc length since the circle's nodes are evenly spaced.
        let mid = b.nodes[3].lerp(b.nodes[4], 0.5);
        assert!((t.points[5] - mid).norm() < 1e-12);
        // Node 7 wraps past node 0: between 6 ↔ 4 and 0 ↔ 0, the single candidate B'5.
        assert_eq!(t.points[7], b.nodes[5]);
    }

    #[test]
    fn many_candidates_give_a_convex_combination_of_them() {
        // One matched node on a closed contour: every other target node is a candidate and
        // the target of each unmatched node is a convex combination of them.
        let a = circle(10.0, 6);
        let b = Shape::new(polar(Point::new(3.0, 1.0), 9, |t| 15.0 + 3.0 * t.cos())).unwrap();
        let t = Targets::new(&a, &b, &[(2, 5)], Unmatched::Paper, true).unwrap();
        for (i, p) in t.points.iter().enumerate() {
            if i == 2 {
                assert_eq!(*p, b.nodes[5]);
                continue;
            }
            // A convex combination of the candidates lies inside their bounding box.
            let others: Vec<Point> = (0..9).filter(|&j| j != 5).map(|j| b.nodes[j]).collect();
            let (lo_x, hi_x) = others
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), q| (l.min(q.x), h.max(q.x)));
            let (lo_y, hi_y) = others
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), q| (l.min(q.y), h.max(q.y)));
            assert!(
                p.x >= lo_x && p.x <= hi_x && p.y >= lo_y && p.y <= hi_y,
                "{i}: {p:?}"
            );
        }
        // Weights sum to one: translating B translates every target by the same vector.
        let shift = Point::new(40.0, -7.0);
        let b2 = Shape::new(b.nodes.iter().map(|&p| p + shift).collect()).unwrap();
        let a2 = Shape::new(a.nodes.iter().map(|&p| p + shift).collect()).unwrap();
        let t2 = Targets::new(&a2, &b2, &[(2, 5)], Unmatched::Paper, true).unwrap();
        for (p, q) in t.points.iter().zip(&t2.points) {
            assert!((*q - *p - shift).norm() < 1e-10);
        }
    }

    #[test]
    fn open_contour_ends_follow_their_only_matched_neighbour() {
        let a = Shape::with_closed(circle(10.0, 8).nodes, false).unwrap();
        let b = Shape::with_closed(circle(14.0, 8).nodes, false).unwrap();
        let t = Targets::new(&a, &b, &[(1, 0), (5, 6)], Unmatched::Paper, true).unwrap();
        // Node 0 is before the first match, whose partner is B's first node: no candidate.
        assert_eq!(t.points[0], b.nodes[0]);
        // Node 7 is after the last match (partner 6): the single candidate is B's node 7.
        assert_eq!(t.points[7], b.nodes[7]);
        // Node 6 likewise.
        assert_eq!(t.points[6], b.nodes[7]);
    }

    #[test]
    fn an_open_contour_s_ends_go_to_the_other_s_ends() {
        // A: a straight polyline of 10 nodes 10 apart. B: an L of 16 nodes 10 apart, its
        // corner at node 9, the arm after it going up. A's node i matched with B's node i:
        // A's last node with B's corner, and the arm (B's 10-15) no node's partner.
        let a: Vec<Point> = (0..10)
            .map(|i| Point::new(10.0 * i as f64, 0.01 * (i * i) as f64))
            .collect();
        let a = Shape::with_closed(a, false).unwrap();
        let b: Vec<Point> = (0..16)
            .map(|j| {
                if j <= 9 {
                    Point::new(10.0 * j as f64, 0.0)
                } else {
                    Point::new(90.0, -10.0 * (j - 9) as f64)
                }
            })
            .collect();
        let b = Shape::with_closed(b, false).unwrap();
        let pairs: Vec<(usize, usize)> = (0..10).map(|i| (i, i)).collect();
        // As given, the arm is left off: A's last node ends on the corner.
        let kept = Targets::new(&a, &b, &pairs, Unmatched::Contour, false).unwrap();
        assert_eq!(kept.points[9], b.nodes[9]);
        // Computed, the ends go end to end, and the corner (B's 9) is still a target: the
        // nodes before it leave out B's nodes on the straight stretch.
        let t = Targets::new(&a, &b, &pairs, Unmatched::Contour, true).unwrap();
        assert_eq!(t.points[0], b.nodes[0]);
        assert_eq!(t.points[9], b.nodes[15]);
        assert!(t.points.contains(&b.nodes[9]), "{:?}", t.points);
        for q in &b.nodes {
            let off = crate::geometry::distance_to_polyline(*q, &t.points, false);
            assert!(off < 1e-9, "{q:?} is {off} off");
        }
        // The correspondence keeps A's last node with the corner.
        assert_eq!(t.partner[9], Some(9));
        // The other way round along B, the ends swap.
        let back: Vec<(usize, usize)> = (0..10).map(|i| (i, 15 - i)).collect();
        let t = Targets::new(&a, &b, &back, Unmatched::Contour, true).unwrap();
        assert_eq!((t.points[0], t.points[9]), (b.nodes[15], b.nodes[0]));
    }

    #[test]
    fn bad_pairs_are_refused() {
        let a = circle(10.0, 5);
        let b = circle(10.0, 4);
        assert_eq!(
            Targets::new(&a, &b, &[], Unmatched::Paper, true),
            Err(LoadError::NoMatches)
        );
        assert!(matches!(
            Targets::new(&a, &b, &[(0, 4)], Unmatched::Paper, true),
            Err(LoadError::OutOfRange {
                a: 0,
                b: 4,
                m: 5,
                n: 4
            })
        ));
        assert_eq!(
            Targets::new(&a, &b, &[(1, 0), (1, 2)], Unmatched::Paper, true),
            Err(LoadError::MatchedTwice(1))
        );
    }

    #[test]
    fn loads_are_k_times_the_remaining_way() {
        let t = DVector::from_vec(vec![1.0, 2.0, 3.0, 4.0]);
        let x = DVector::from_vec(vec![0.0, 2.0, 0.0, 0.0]);
        let r = attraction(2.0, &t, &x);
        assert_eq!(r.as_slice(), &[2.0, 0.0, 6.0, 8.0]);
        let mags = magnitudes(&r);
        assert!((mags[0] - 40f64.sqrt()).abs() < 1e-15 && (mags[1] - 8.0).abs() < 1e-15);
    }

    #[test]
    fn a_target_walked_the_other_way_round_gives_the_same_targets() {
        // The square onto the flower, against the same flower's node list reversed (its
        // partners renumbered): every target point the same, by either rule for the unmatched
        // nodes.
        let (a, b, pairs) = square_onto_flower();
        let r = b.reversed();
        let turned: Vec<(usize, usize)> = pairs
            .iter()
            .map(|&(i, j)| (i, crate::geometry::reversed_index(j, b.len())))
            .collect();
        for rule in [Unmatched::Contour, Unmatched::Paper] {
            let (x, y) = (
                Targets::new(&a, &b, &pairs, rule, true).unwrap(),
                Targets::new(&a, &r, &turned, rule, true).unwrap(),
            );
            for (p, q) in x.points.iter().zip(&y.points) {
                // The same arcs walked from the other end: rounding only.
                assert!(p.distance(*q) < 1e-9, "{rule:?}: {p:?} {q:?}");
            }
        }
    }
}
