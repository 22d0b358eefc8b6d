//! Node correspondence by modal matching (eq. 6-9, method.md §3, issues #4 and #20).
//!
//! Each shape's vibration modes describe how its nodes move together; nodes that move alike in
//! the same band of modes are likely partners. The pipeline: take the same band of modes on
//! both shapes ([`MatchParams`]), turn each node's row of the band into a signature
//! ([`signature`]), make B's mode basis agree with A's in sign and within (near-)degenerate
//! clusters ([`gauge`]), build the affinity matrix Z of eq. 9 and read pairs off it
//! ([`criteria`]). Matches may also be given by the user ([`Matches::given`],
//! [`Matches::from_json`]).
//!
//! [`Method::Paper`] is eq. 8-9 as written (image axes, unit-length modes, signs and exactly
//! degenerate runs fixed, mutual best). Every other method differs from it, as method.md §3
//! lists: signatures in the contour frame at a per-node scale, clusters of modes within 10 % in
//! ω² aligned, and its own criterion; [`Method::Sequence`], the default, adds the shape contexts
//! of [`context`] to Z and keeps the contour order.

pub mod context;
pub mod criteria;
pub mod gauge;
mod matches;
pub mod placement;
pub mod signature;

pub use matches::{Matches, GIVEN, MATCHES_FORMAT};

use crate::fem::{FemError, ModelParams, Sigma};
use crate::geometry::{opposite_turns, reversed_index, Point, Shape};
use crate::modal::{ModalError, Modes, PrepareError, PreparedShape, PreparedShapes};
use crate::schema;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Number of lowest modes skipped by default: the two translations and the rotation, which
/// carry the rigid part of a change and say nothing about which node is which (paper §3).
pub const DEFAULT_SKIP_LOW: usize = 3;

/// Default band size as a fraction of min(2m, 2n): a quarter of the spectrum above the rigid
/// modes. Higher modes are local wiggles dominated by noise and sampling (the paper discards
/// them for that reason). In a prototype on the synthetic mild pairs of issue #4, fractions
/// from 0.15 to 0.4 matched equally well (0.15 left 1 % of the nodes without a mutual
/// partner).
pub const DEFAULT_COUNT_FRACTION: f64 = 0.25;

/// Weight of the shape contexts in the `sequence` method's cost, (1 − w) Z / mean Z +
/// w χ² / mean χ² ([`modal_affinity`]). Measured by `core/examples/match_survey.rs`
/// (docs/bench/match_survey.txt, right % on the stretched pairs): with the earlier gap of 0.5,
/// 61.6 % with Z alone (w = 0), 72.8 % at w = 0.5, 76.5 % at 0.8, 62.8 % with the contexts
/// alone (w = 1); at the gap of [`criteria::GAP`] (no [`criteria::LEAST_GAP`] yet), 75.4 % at
/// 0.7 and at 0.8, all 12 different-object morphs fold-free at 0.7 and one folding at 0.8.
pub const CONTEXT_WEIGHT: f64 = 0.7;

/// Least mean χ² the shape contexts are scaled by in the `sequence` cost
/// ([`modal_affinity`]): χ² / max(mean χ², 0.05). Two round shapes have every context alike,
/// their χ² the tracer's noise (two traced discs: mean 0.004, spread 0.003), and scaled to
/// mean 1 that noise outweighed Z and turned a disc shrunk by 12°. 0.05 lies below the mean χ²
/// of every pair the surveys match (0.065 the least, among the match survey's stretched pairs;
/// 0.16 and more between different objects and between turned copies), whose costs it leaves
/// as they were.
pub const CONTEXT_SCALE_FLOOR: f64 = 0.05;

/// Weight of the placement cost ([`placement`], RMS radii squared) added to the `sequence`
/// method's unit-mean cost of Z and the shape contexts. Measured by
/// `core/examples/different_objects_survey.rs` (156 pairs of outlines and glyphs, fold-free
/// morphs at 60 / 120 nodes) and `core/examples/match_survey.rs` (right % of matched % on the
/// stretched pairs): without it 135 / 128 and 75.4 % of 89.0 %; at 0.25, 155 / 153 and 74.8 % of
/// 90.8 %; at 0.5, 155 / 155 and 74.5 % of 91.0 %; at 0.75, 154 / 154; at 1, 154 / 153 and 73.4 %.
pub const PLACEMENT_WEIGHT: f64 = 0.5;

/// How the pairs are found: which affinity is built and how pairs are read off it (method.md
/// §3, where every way the methods differ from the paper's is listed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Eq. 8-9 as written: Z_ij = ‖φ_i − φ_j‖² over the band of unit-length modes in image
    /// axes ([`signature::Frame::Image`]), B's mode signs (and exactly degenerate runs) fixed to
    /// A's, and (i, j) matched when Z_ij is smallest in its row and its column.
    Paper,
    /// The mutual best of Z in the contour frame, B's basis aligned with A's in clusters of
    /// near-degenerate modes ([`gauge`]). Some nodes stay unmatched.
    Mutual,
    /// The one-to-one assignment of min(m, n) pairs with the least total Z (Kuhn–Munkres), Z
    /// as for `Mutual`.
    Optimal,
    /// The least-cost assignment that keeps the contour order, every node of the smaller shape
    /// matched (closed contours: any starting point), Z as for `Mutual`.
    Ordered,
    /// The least-cost order-preserving alignment of the two contours, nodes of either left out
    /// where that costs less ([`criteria::sequence`]), on Z as for `Mutual` plus the χ²
    /// distance of the nodes' shape contexts ([`context`]), each scaled to mean 1 (the contexts
    /// by no less than [`CONTEXT_SCALE_FLOOR`]) and weighted by [`CONTEXT_WEIGHT`], plus the
    /// placement cost ([`placement`]) weighted by [`PLACEMENT_WEIGHT`].
    #[default]
    Sequence,
}

impl Method {
    /// Every method, the paper's first.
    pub const ALL: [Method; 5] = [
        Method::Paper,
        Method::Mutual,
        Method::Optimal,
        Method::Ordered,
        Method::Sequence,
    ];

    /// The lowercase name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Method::Paper => "paper",
            Method::Mutual => "mutual",
            Method::Optimal => "optimal",
            Method::Ordered => "ordered",
            Method::Sequence => "sequence",
        }
    }

    /// The method named `name` ("paper", "mutual", "optimal", "ordered" or "sequence").
    pub fn parse(name: &str) -> Result<Method, MatchError> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| MatchError::UnknownMethod(crate::error::one_line(name)))
    }
}

/// Parameters of modal matching.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MatchParams {
    /// Criterion reading pairs off Z.
    pub method: Method,
    /// Lowest modes left out of the band (default [`DEFAULT_SKIP_LOW`]).
    pub skip_low: usize,
    /// Modes in the band; `None` = [`DEFAULT_COUNT_FRACTION`] of min(2m, 2n), at least one,
    /// and no more than both shapes have above `skip_low`.
    pub count: Option<usize>,
}

impl Default for MatchParams {
    fn default() -> MatchParams {
        MatchParams {
            method: Method::default(),
            skip_low: DEFAULT_SKIP_LOW,
            count: None,
        }
    }
}

impl MatchParams {
    /// The band size for shapes of `m` and `n` nodes with `available` modes each (the smaller
    /// of the two shapes' mode counts).
    pub fn band(&self, m: usize, n: usize, available: usize) -> Result<usize, MatchError> {
        let above = available.saturating_sub(self.skip_low);
        match self.count {
            Some(c) if !schema::MATCH_COUNT.accepts(c as f64) => Err(MatchError::EmptyBand),
            Some(c) if c > above => Err(MatchError::BandOutOfRange {
                skip: self.skip_low,
                count: c,
                available,
            }),
            Some(c) => Ok(c),
            None if above == 0 => Err(MatchError::BandOutOfRange {
                skip: self.skip_low,
                count: 1,
                available,
            }),
            None => {
                let c = (DEFAULT_COUNT_FRACTION * 2.0 * m.min(n) as f64).floor() as usize;
                Ok(c.clamp(1, above))
            }
        }
    }
}

/// Why matching failed or matches were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MatchError {
    /// A pair names a node the shape does not have.
    #[error("pair {pair} names node {index} of {side}, which has only {nodes} nodes (indices start at 0)")]
    IndexOutOfRange {
        /// Position of the pair in the list.
        pair: usize,
        /// 'A' or 'B'.
        side: char,
        /// The offending index.
        index: usize,
        /// Nodes of that shape.
        nodes: usize,
    },
    /// A node appears in two pairs.
    #[error(
        "node {index} of {side} is in pairs {first} and {second} (match each node at most once)"
    )]
    NodeUsedTwice {
        /// 'A' or 'B'.
        side: char,
        /// The node.
        index: usize,
        /// First pair using it.
        first: usize,
        /// Second pair using it.
        second: usize,
    },
    /// Fewer than two pairs.
    #[error("{0} matched pair(s) are too few (give at least 2 pairs)")]
    TooFewPairs(usize),
    /// A criterion found fewer than two pairs.
    #[error(
        "{method} matching found only {pairs} pair(s) (use --method ordered, or give matches)"
    )]
    TooFewMatched {
        /// The criterion.
        method: String,
        /// Pairs found.
        pairs: usize,
    },
    /// `costs` does not have one entry per pair.
    #[error("{costs} costs for {pairs} pairs (give one cost per pair or none)")]
    CostCount {
        /// Entries in `costs`.
        costs: usize,
        /// Pairs.
        pairs: usize,
    },
    /// A cost is NaN or infinite.
    #[error("cost {0} is not a finite number (costs must be finite)")]
    NonFiniteCost(usize),
    /// The file is not a matches file.
    #[error("format is \"{0}\", expected \"physmorph-matches/1\" (give a matches file)")]
    Format(String),
    /// The file is not valid JSON of the expected shape.
    #[error("matches file unreadable: {0} (see shared/cli.md for the physmorph-matches/1 format)")]
    Json(String),
    /// An unknown criterion name.
    #[error("unknown matching method \"{0}\" (use paper, mutual, optimal, ordered or sequence)")]
    UnknownMethod(String),
    /// Z has no rows or columns.
    #[error("the affinity matrix is empty (both shapes need nodes)")]
    EmptyAffinity,
    /// Z has a NaN or infinite entry.
    #[error("the affinity matrix has a non-finite entry (check the modes)")]
    NonFiniteAffinity,
    /// Zero modes requested.
    #[error("the band of modes is empty (give --modes of at least 1)")]
    EmptyBand,
    /// The band reaches past the available modes.
    #[error("modes {skip}..{} requested but only {available} exist (lower --skip-low or --modes)", skip + count)]
    BandOutOfRange {
        /// Modes skipped.
        skip: usize,
        /// Modes kept.
        count: usize,
        /// Modes available.
        available: usize,
    },
    /// The two shapes' bands differ in size.
    #[error("band of {a} modes on A but {b} on B (use the same band on both shapes)")]
    BandMismatch {
        /// Band size on A.
        a: usize,
        /// Band size on B.
        b: usize,
    },
    /// Mode matrix and nodes disagree.
    #[error("modes of {rows} × {columns} with {eigenvalues} eigenvalues do not fit a shape of {nodes} nodes (compute the modes of this shape)")]
    ModeShape {
        /// Rows of Φ.
        rows: usize,
        /// Columns of Φ.
        columns: usize,
        /// Eigenvalues given.
        eigenvalues: usize,
        /// Nodes of the shape.
        nodes: usize,
    },
    /// A mode vector is zero or not finite.
    #[error("mode {0} is zero or not finite (recompute the modes)")]
    NonFiniteMode(usize),
    /// An SVD did not converge.
    #[error("the mode alignment did not converge (try fewer --modes)")]
    NoConvergence,
    /// A shape's model could not be built.
    #[error(transparent)]
    Fem(#[from] FemError),
    /// A shape's modes could not be computed.
    #[error(transparent)]
    Modal(#[from] ModalError),
}

impl From<PrepareError> for MatchError {
    fn from(e: PrepareError) -> MatchError {
        match e {
            PrepareError::Fem(e) => MatchError::Fem(e),
            PrepareError::Modal(e) => MatchError::Modal(e),
        }
    }
}

/// One shape as modal matching sees it: its nodes, whether closed, and its modes.
#[derive(Clone, Copy, Debug)]
pub struct ModalShape<'a> {
    /// Nodes, in any frame (pixels or normalised).
    pub nodes: &'a [Point],
    /// Whether node m-1 is adjacent to node 0.
    pub closed: bool,
    /// ω² ascending.
    pub eigenvalues: &'a [f64],
    /// 2m × K mode shapes, layout [u…, v…].
    pub vectors: &'a DMatrix<f64>,
}

impl<'a> ModalShape<'a> {
    /// A shape with its modes.
    pub fn new(shape: &'a Shape, modes: &'a Modes) -> ModalShape<'a> {
        ModalShape {
            nodes: &shape.nodes,
            closed: shape.closed,
            eigenvalues: &modes.eigenvalues,
            vectors: &modes.vectors,
        }
    }
}

/// Modal matching of two shapes (method.md §3): each shape's model is built in its own
/// normalised frame, its modes solved, and the modes compared by [`match_modes`].
///
/// Both elements get the same σ relative to their shape's size ([`common_sigma`]): with σ tied
/// to each shape's own node spacing, a shape with fewer nodes would get wider Gaussians and
/// smoother modes than its partner, and eq. 9 would compare unlike things.
pub fn match_shapes(
    a: &Shape,
    b: &Shape,
    model: &ModelParams,
    params: &MatchParams,
) -> Result<Matches, MatchError> {
    match_shapes_in(&mut PreparedShapes::new(usize::MAX), a, b, model, params)
}

/// [`match_shapes`] with the shapes' models and modes taken from `kept` when it has them, and
/// kept there when solved (issue #23: a rematch solves nothing).
pub fn match_shapes_in(
    kept: &mut PreparedShapes,
    a: &Shape,
    b: &Shape,
    model: &ModelParams,
    params: &MatchParams,
) -> Result<Matches, MatchError> {
    let (ka, kb) = prepared_for_matching(kept, a, b, model)?;
    match_modes(a, &ka.modes, b, &kb.modes, params)
}

/// A and B prepared as the matching models them, with one σ relative to their size
/// ([`common_sigma`]), from `kept` when it has them.
pub fn prepared_for_matching(
    kept: &mut PreparedShapes,
    a: &Shape,
    b: &Shape,
    model: &ModelParams,
) -> Result<(Arc<PreparedShape>, Arc<PreparedShape>), PrepareError> {
    let (pa, pb) = common_sigma(a, b, model);
    kept.pair((a, &pa), (b, &pb))
}

/// Model parameters for A and B with one σ in normalised units (σ / L, L the RMS radius of
/// method.md §0): the smaller of the two that `model.sigma` gives, so that the shape with the
/// denser nodes keeps its σ and its G stays as well-conditioned as `model` makes it, but not
/// below half a shape's own. Equal node spacing relative to size leaves `model`
/// unchanged.
pub fn common_sigma(a: &Shape, b: &Shape, model: &ModelParams) -> (ModelParams, ModelParams) {
    let relative = |s: &Shape| model.sigma.pixels(s) / s.normalization().scale;
    let (ra, rb) = (relative(a), relative(b));
    if !(ra.is_finite() && rb.is_finite()) {
        // Model::build reports the invalid σ or shape.
        return (model.clone(), model.clone());
    }
    let common = ra.min(rb);
    // Not below half a shape's own σ: with nodes far sparser than the other's (a triangle of 3
    // nodes into a circle of 60), the common σ / L is a small fraction of its spacing, its
    // Gaussians barely overlap, and its nodes become separate blobs whose deformation modes
    // share one frequency (the damping then had no two frequencies to fit and the morph was
    // refused).
    let with = |s: &Shape, own: f64| ModelParams {
        sigma: Sigma::Absolute(common.max(SPARSE_SIGMA * own) * s.normalization().scale),
        ..model.clone()
    };
    (with(a, ra), with(b, rb))
}

/// The least share of a shape's own σ that [`common_sigma`] gives it: where one shape's nodes
/// are more than twice as sparse as the other's (relative to their sizes), the sparser keeps
/// half its own σ instead of the denser shape's.
const SPARSE_SIGMA: f64 = 0.5;

/// Modal matching of two shapes whose modes are known (`modes_a` of `a`, `modes_b` of `b`,
/// each in its own normalised frame). The affinity matrix Z is kept in the result.
pub fn match_modes(
    a: &Shape,
    modes_a: &Modes,
    b: &Shape,
    modes_b: &Modes,
    params: &MatchParams,
) -> Result<Matches, MatchError> {
    match_modal(
        ModalShape::new(a, modes_a),
        ModalShape::new(b, modes_b),
        params,
    )
}

/// Modal matching from plain node lists and mode matrices: [`modal_affinity`], then the
/// criterion of `params`; Z is kept in the result as `affinity`.
pub fn match_modal(
    a: ModalShape<'_>,
    b: ModalShape<'_>,
    params: &MatchParams,
) -> Result<Matches, MatchError> {
    // Closed contours that run round in opposite directions (a clockwise path, a drawing or a
    // point list against a traced outline): the contour frame's tangents, the shape contexts'
    // directions and the order-keeping criteria all read B's node order, and would pair B
    // walked backwards (a shape against its own reversed node list: 22 of 60 nodes matched,
    // none to its twin). B's nodes and mode rows are taken the other way round from the same
    // first node, and the pairs, B's unmatched nodes and Z given back in B's own numbering.
    if a.closed && b.closed && opposite_turns(a.nodes, b.nodes) {
        let n = b.nodes.len();
        return match_walked_back(a, b, params, |k| reversed_index(k, n));
    }
    if !a.closed && !b.closed {
        // Two open curves have no turning to compare: either end of B may be A's start. Both
        // ways are matched and the one pairing more nodes kept (as many: the lower summed
        // affinity; as low to rounding, as for a line against an arc, each its own mirror
        // image end for end: B as given). Walked against each other, the order-keeping
        // criteria pair few nodes: an arc against a spiral given from its inner end paired 3
        // of 40, and the morph diverged.
        // A way that pairs too few nodes for its criterion is an error of its own, and the
        // other way then stands.
        let n = b.nodes.len();
        let forward = match_in_order(a, b, params);
        let backward = match_walked_back(a, b, params, |k| n - 1 - k);
        let cost = |m: &Matches| m.costs.iter().sum::<f64>();
        return match (forward, backward) {
            (Ok(f), Ok(w)) => {
                let (cw, cf) = (cost(&w), cost(&f));
                let lower = cw < cf - 1e-9 * cw.abs().max(cf.abs());
                let better =
                    w.pairs.len() > f.pairs.len() || (w.pairs.len() == f.pairs.len() && lower);
                Ok(if better { w } else { f })
            }
            (Err(_), Ok(w)) => Ok(w),
            (forward, _) => forward,
        };
    }
    match_in_order(a, b, params)
}

/// [`match_in_order`] with B's nodes and mode rows taken in the order `back` (its own inverse:
/// node k of the walk is B's node `back(k)`), and the pairs, B's unmatched nodes and Z given
/// back in B's own numbering.
fn match_walked_back(
    a: ModalShape<'_>,
    b: ModalShape<'_>,
    params: &MatchParams,
    back: impl Fn(usize) -> usize,
) -> Result<Matches, MatchError> {
    let n = b.nodes.len();
    let nodes: Vec<Point> = (0..n).map(|k| b.nodes[back(k)]).collect();
    let vectors = DMatrix::from_fn(b.vectors.nrows(), b.vectors.ncols(), |r, c| {
        b.vectors[((r / n) * n + back(r % n), c)]
    });
    let turned = ModalShape {
        nodes: &nodes,
        vectors: &vectors,
        ..b
    };
    let mut out = match_in_order(a, turned, params)?;
    out.pairs.iter_mut().for_each(|p| p.1 = back(p.1));
    out.unmatched_b = out.unmatched_b.iter().map(|&j| back(j)).collect();
    out.unmatched_b.sort_unstable();
    if let Some(z) = out.affinity.as_mut() {
        for row in z.iter_mut() {
            *row = (0..n).map(|j| row[back(j)]).collect();
        }
    }
    Ok(out)
}

/// [`match_modal`] for contours that run round the same way (or are open).
fn match_in_order(
    a: ModalShape<'_>,
    b: ModalShape<'_>,
    params: &MatchParams,
) -> Result<Matches, MatchError> {
    let z = modal_affinity(a, b, params)?;
    let mut out = criteria::assign(&z, params.method, a.closed && b.closed)?;
    out.affinity = Some(z.row_iter().map(|r| r.iter().copied().collect()).collect());
    Ok(out)
}

/// The matrix (m × n, small is similar) that `params.method` reads its pairs off
/// ([`criteria::assign`]): for `Paper`, eq. 9 on the band in image axes with B's signs and
/// degenerate runs fixed to A's ([`gauge::align`] with tolerance 0); for `Mutual`, `Optimal`
/// and `Ordered`, eq. 9 on signatures in the contour frame with B's basis aligned in clusters of
/// near-degenerate modes ([`gauge::CLUSTER_TOLERANCE`]); for `Sequence`, that Z and the χ²
/// distance of the shape contexts ([`context`]), each scaled to mean 1 (the contexts by no less
/// than [`CONTEXT_SCALE_FLOOR`]), weighted by [`CONTEXT_WEIGHT`], plus the placement cost
/// ([`placement`]) weighted by [`PLACEMENT_WEIGHT`].
pub fn modal_affinity(
    a: ModalShape<'_>,
    b: ModalShape<'_>,
    params: &MatchParams,
) -> Result<DMatrix<f64>, MatchError> {
    let (frame, tolerance) = match params.method {
        Method::Paper => (signature::Frame::Image, 0.0),
        _ => (signature::Frame::Contour, gauge::CLUSTER_TOLERANCE),
    };
    let z = || eq_9(a, b, params, frame, tolerance);
    Ok(match params.method {
        Method::Sequence => {
            // The contexts do not depend on the modes: side by side with eq. 9 on the second
            // thread (crate::threads), which eq. 9's offset search and the alignment share.
            // Each shape's contexts, and χ² by halves of B's nodes, are tasks of their own: a
            // thread done with its share takes one of the other's (rayon's work stealing).
            let (z, shape) = crate::threads::join(z, || {
                let (ca, cb) = crate::threads::join(
                    || context::contexts(a.nodes, a.closed),
                    || context::contexts(b.nodes, b.closed),
                );
                context::chi_squared(&ca, &cb)
            });
            let shape_scale = shape.mean().max(CONTEXT_SCALE_FLOOR);
            let local =
                unit_mean(z?) * (1.0 - CONTEXT_WEIGHT) + shape * (CONTEXT_WEIGHT / shape_scale);
            let turn = placement::turn_for(a.nodes, b.nodes, &local, a.closed && b.closed);
            local + placement::cost(a.nodes, b.nodes, turn) * PLACEMENT_WEIGHT
        }
        _ => z()?,
    })
}

/// Eq. 9 between the signatures in `frame` of the band of `params` on both shapes, B's basis
/// aligned with A's in clusters of relative width `tolerance` ([`gauge::align`]).
pub fn eq_9(
    a: ModalShape<'_>,
    b: ModalShape<'_>,
    params: &MatchParams,
    frame: signature::Frame,
    tolerance: f64,
) -> Result<DMatrix<f64>, MatchError> {
    let (m, n) = (a.nodes.len(), b.nodes.len());
    let available = a.vectors.ncols().min(b.vectors.ncols());
    let count = params.band(m, n, available)?;
    let band = whole_runs(a.eigenvalues, b.eigenvalues, params.skip_low, count);
    let signatures = |s: ModalShape<'_>| {
        signature::Signatures::new(
            s.nodes,
            s.closed,
            s.eigenvalues,
            s.vectors,
            band.clone(),
            frame,
        )
    };
    let (sa, sb) = (signatures(a)?, signatures(b)?);
    let aligned = gauge::align(&sa, &sb, tolerance)?;
    Ok(signature::affinity(&sa.rows, &aligned.rows))
}

/// `z` divided by the mean of its entries (unchanged when that is not positive).
fn unit_mean(z: DMatrix<f64>) -> DMatrix<f64> {
    let mean = z.mean();
    if mean > 0.0 && mean.is_finite() {
        z / mean
    } else {
        z
    }
}

/// The band `skip .. skip + count` widened so that neither end cuts a degenerate run of
/// either shape ([`signature::DEGENERATE`]): a run's basis is the eigensolver's choice, and a
/// band holding only part of it holds an arbitrary part. A circle's band of 30 modes ended
/// inside its pair (cos 16θ, sin 16θ); turning that pair's basis moved the offset search's
/// best turn of circle-to-ellipse.
fn whole_runs(wa: &[f64], wb: &[f64], skip: usize, count: usize) -> std::ops::Range<usize> {
    let cut = |k: usize| signature::twin_of_previous(wa, k) || signature::twin_of_previous(wb, k);
    let available = wa.len().min(wb.len());
    let (mut start, mut end) = (skip, skip + count);
    while start > 0 && cut(start) {
        start -= 1;
    }
    while end < available && cut(end) {
        end += 1;
    }
    start..end
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fem::Model;
    use crate::synth;
    use std::f64::consts::TAU;

    /// A closed curve sampled at `m` nodes starting at parameter `start`, with smooth
    /// displacement fields of the curve parameter standing in for modes (distinct
    /// eigenvalues, so only signs are ambiguous).
    fn sampled(m: usize, start: f64, flip: &[usize]) -> (Vec<Point>, Vec<f64>, DMatrix<f64>) {
        let curve = |t: f64| 1.0 + 0.25 * (2.0 * t).cos() + 0.12 * (3.0 * t + 0.5).sin();
        let nodes: Vec<Point> = (0..m)
            .map(|i| {
                let t = start + TAU * i as f64 / m as f64;
                let r = curve(t);
                Point::new(100.0 * r * t.cos(), -100.0 * r * t.sin())
            })
            .collect();
        let modes = 8;
        let w: Vec<f64> = (0..modes).map(|k| 1.0 + k as f64).collect();
        let phi = DMatrix::from_fn(2 * m, modes, |r, k| {
            let t = start + TAU * (r % m) as f64 / m as f64;
            let f = 1.0 + k as f64;
            let sign = if flip.contains(&k) { -1.0 } else { 1.0 };
            sign * if r < m {
                (f * t + 0.7 * k as f64).cos() + 0.3 * (t - 1.0).sin()
            } else {
                (f * t).sin() * (1.2 + 0.5 * (2.0 * t).cos())
            }
        });
        (nodes, w, phi)
    }

    #[test]
    fn matches_differently_sampled_shapes_through_the_whole_pipeline() {
        let (m, n) = (40, 50);
        let (na, wa, pa) = sampled(m, 0.0, &[]);
        // B starts 17 of its nodes later along the curve and has modes 1 and 5 flipped.
        let (nb, wb, pb) = sampled(n, TAU * 17.0 / n as f64, &[1, 5]);
        let a = ModalShape {
            nodes: &na,
            closed: true,
            eigenvalues: &wa,
            vectors: &pa,
        };
        let b = ModalShape {
            nodes: &nb,
            closed: true,
            eigenvalues: &wb,
            vectors: &pb,
        };
        // Node i of A sits at parameter fraction i/m; B's node j at j/n + 17/n.
        let truth = |i: usize| {
            ((i as f64 * n as f64 / m as f64 - 17.0).rem_euclid(n as f64)).round() as usize % n
        };
        for method in [Method::Mutual, Method::Optimal, Method::Ordered] {
            let params = MatchParams {
                method,
                skip_low: 0,
                count: Some(8),
            };
            let found = match_modal(a, b, &params).unwrap();
            let z = found.affinity.as_ref().unwrap();
            assert_eq!((z.len(), z[0].len()), (m, n));
            let near = found.pairs.iter().filter(|&&(i, j)| {
                let d = (j + n - truth(i)) % n;
                d.min(n - d) <= 1
            });
            assert_eq!(
                near.count(),
                found.pairs.len(),
                "{method:?}: {:?}",
                found.pairs
            );
            if method == Method::Mutual {
                assert!(found.pairs.len() >= m * 4 / 5, "{}", found.pairs.len());
            } else {
                assert_eq!(found.pairs.len(), m);
                assert_eq!(found.unmatched_b.len(), n - m);
            }
        }
        // Counter-clockwise on screen, as every shape is (method.md §0).
        assert!(crate::geometry::signed_area(&na) < 0.0);
    }

    /// Mean share of reported pairs within one node of the truth, mean share of A's nodes
    /// matched, and the worst pair's share correct, per method of `methods`, over synthetic
    /// pairs whose modes are solved.
    fn measure(cases: &[(synth::Pair, Modes, Modes)], methods: &[Method]) -> Vec<(f64, f64, f64)> {
        let mut sums = vec![(0.0, 0.0, 1.0f64); methods.len()];
        for (p, ma, mb) in cases {
            for (k, &method) in methods.iter().enumerate() {
                let params = MatchParams {
                    method,
                    ..Default::default()
                };
                let found = match_modes(&p.a, ma, &p.b, mb, &params).unwrap();
                let s = p.score(&found.pairs, 1);
                sums[k].0 += s.correct;
                sums[k].1 += s.matched;
                sums[k].2 = sums[k].2.min(s.correct);
            }
        }
        let k = cases.len() as f64;
        sums.into_iter()
            .map(|(c, m, w)| (c / k, m / k, w))
            .collect()
    }

    fn solved(spec: &synth::PairSpec, count: usize, seed: u64) -> Vec<(synth::Pair, Modes, Modes)> {
        synth::pairs(count, seed, spec)
            .into_iter()
            .map(|p| {
                let (pa, pb) = common_sigma(&p.a, &p.b, &ModelParams::default());
                let ma = Modes::of(&Model::build(&p.a, &pa).unwrap()).unwrap();
                let mb = Modes::of(&Model::build(&p.b, &pb).unwrap()).unwrap();
                (p, ma, mb)
            })
            .collect()
    }

    /// Issue #4's measurement: 20 mild synthetic pairs of 60 nodes (`--nocapture` prints the
    /// table). Goals: mutual best ≥ 90 % correct of ≥ 80 % matched (the paper matched 82-97 %);
    /// ordered ≥ 95 % correct with every node matched.
    #[test]
    fn recovers_known_correspondences_on_mild_synthetic_pairs() {
        let cases = solved(&synth::PairSpec::default(), 20, 2024);
        let figures = measure(&cases, &[Method::Mutual, Method::Optimal, Method::Ordered]);
        println!("criterion  correct(±1 node)  matched  worst pair");
        for (method, (c, m, w)) in ["mutual", "optimal", "ordered"].iter().zip(&figures) {
            println!(
                "{method:<9} {:>8.1} % {:>12.1} % {:>8.1} %",
                100.0 * c,
                100.0 * m,
                100.0 * w
            );
        }
        // The rigid part estimated from the ordered matches (method.md §8) is the one the true
        // correspondence gives, to within what a slip of one node along the contour can turn
        // it (2π/60 rad; measured up to 0.07) and 3 % in scale.
        for (p, ma, mb) in &cases {
            let ordered = MatchParams {
                method: Method::Ordered,
                ..Default::default()
            };
            let found = match_modes(&p.a, ma, &p.b, mb, &ordered).unwrap();
            let fit = |pairs: &[(usize, usize)]| {
                let from: Vec<Point> = pairs.iter().map(|&(i, _)| p.a.nodes[i]).collect();
                let to: Vec<Point> = pairs.iter().map(|&(_, j)| p.b.nodes[j]).collect();
                crate::rigid::estimate(&from, &to).unwrap()
            };
            let truth: Vec<(usize, usize)> = p.truth.iter().copied().enumerate().collect();
            let (got, want) = (fit(&found.pairs), fit(&truth));
            let one_node = std::f64::consts::TAU / p.a.len() as f64;
            assert!(
                (got.angle_rad - want.angle_rad).abs() < one_node,
                "{got:?} {want:?}"
            );
            assert!(
                (got.scale / want.scale - 1.0).abs() < 0.03,
                "{got:?} {want:?}"
            );
        }
        assert!(
            figures[0].0 >= 0.90 && figures[0].1 >= 0.80,
            "mutual {:?}",
            figures[0]
        );
        assert!(
            figures[1].0 >= 0.90 && figures[1].1 == 1.0,
            "optimal {:?}",
            figures[1]
        );
        assert!(
            figures[2].0 >= 0.95 && figures[2].1 == 1.0,
            "ordered {:?}",
            figures[2]
        );
    }

    /// Shapes of different node counts (48 into 60, mild): the band, the per-node scale and
    /// the common σ make their modes comparable. Measured 96.8 % correct (within one node of
    /// B) for every criterion; the floor leaves room for one poor pair.
    #[test]
    fn recovers_correspondences_between_different_node_counts() {
        let spec = synth::PairSpec {
            nodes_a: 48,
            nodes_b: 60,
            severity: synth::Severity::Mild,
        };
        let figures = measure(
            &solved(&spec, 20, 2024),
            &[Method::Mutual, Method::Optimal, Method::Ordered],
        );
        println!("48 → 60: {figures:?}");
        for (c, _, _) in &figures {
            assert!(*c >= 0.9, "{figures:?}");
        }
        assert!(figures[0].1 >= 0.8 && figures[1].1 == 1.0 && figures[2].1 == 1.0);
    }

    /// The built-in circle-to-ellipse pair and the modes of its shapes (default model).
    fn circle_to_ellipse() -> (crate::examples::ExamplePair, Modes, Modes) {
        let p = crate::examples::pair("circle-to-ellipse").unwrap();
        let model = ModelParams::default();
        let modes_a = Modes::of(&Model::build(&p.a, &model).unwrap()).unwrap();
        let modes_b = Modes::of(&Model::build(&p.b, &model).unwrap()).unwrap();
        (p, modes_a, modes_b)
    }

    /// A circle's modes come in exactly degenerate pairs whose basis the eigensolver picks
    /// arbitrarily; unaligned, they scramble eq. 9. Circle to ellipse: every criterion must
    /// give one coherent turn of the numbering, up to the slip that the ellipse's uneven
    /// stretch causes (3 nodes of 60). Which turn is not determined: the circle looks the same
    /// turned, so any turn is a right answer.
    #[test]
    fn circle_like_shapes_do_not_scramble() {
        let (p, modes_a, modes_b) = circle_to_ellipse();
        // The circle really is degenerate: its first band modes pair up to rounding.
        let w = &modes_a.eigenvalues;
        assert!((w[4] - w[3]).abs() < 1e-9 * w[4] || (w[5] - w[4]).abs() < 1e-9 * w[5]);
        let n = p.b.len();
        for method in Method::ALL {
            let params = MatchParams {
                method,
                ..Default::default()
            };
            let found = match_modes(&p.a, &modes_a, &p.b, &modes_b, &params).unwrap();
            // `sequence` leaves most nodes out here (measured 24 of 60): every node of a circle
            // has the same shape context, so few pairs cost less than leaving both nodes out.
            let floor = if method == Method::Sequence {
                n / 3
            } else {
                4 * n / 5
            };
            assert!(
                found.pairs.len() >= floor,
                "{method:?} {}",
                found.pairs.len()
            );
            // The largest share of pairs that one turn of the numbering explains to ±3 nodes.
            let coherent = (0..n)
                .map(|turn| {
                    let near = |&&(i, j): &&(usize, usize)| {
                        let d = (j + 2 * n - i - turn) % n;
                        d.min(n - d) <= 3
                    };
                    found.pairs.iter().filter(near).count()
                })
                .max()
                .unwrap_or(0);
            // `optimal` assigns one to one over a Z whose rows are nearly alike on a circle:
            // on the LAPACK backend's basis of the degenerate modes it swaps 4 of 60 pairs
            // (measured), 93 % coherent; the other methods keep 95 %.
            let share = if method == Method::Optimal { 0.9 } else { 0.95 };
            assert!(
                coherent as f64 >= share * found.pairs.len() as f64,
                "{method:?}: {:?}",
                found.pairs
            );
        }
    }

    /// The basis of an exactly degenerate eigenspace is the eigensolver's choice (the native
    /// and the wasm builds choose differently): turning each of the circle's degenerate pairs
    /// within its plane must leave the matches of circle-to-ellipse as they are.
    #[test]
    fn matches_do_not_depend_on_the_basis_of_degenerate_modes() {
        let (p, modes_a, modes_b) = circle_to_ellipse();
        let params = MatchParams::default();
        let found = match_modes(&p.a, &modes_a, &p.b, &modes_b, &params).unwrap();
        let mut turned = modes_a.clone();
        let w = &modes_a.eigenvalues;
        let mut k = 3;
        let mut pairs_turned = 0;
        while k + 1 < w.len() {
            if (w[k + 1] - w[k]).abs() <= 1e-9 * w[k + 1] {
                let angle = 0.7 + 0.3 * k as f64;
                let (s, c) = f64::sin_cos(angle);
                let (x, y) = (
                    modes_a.vectors.column(k).clone_owned(),
                    modes_a.vectors.column(k + 1).clone_owned(),
                );
                turned.vectors.set_column(k, &(&x * c + &y * s));
                turned.vectors.set_column(k + 1, &(&y * c - &x * s));
                pairs_turned += 1;
                k += 2;
            } else {
                k += 1;
            }
        }
        assert!(pairs_turned >= 10, "{pairs_turned} degenerate pairs");
        let again = match_modes(&p.a, &turned, &p.b, &modes_b, &params).unwrap();
        // Each cluster's scores and fits are invariant to orthogonal turns within it, so the
        // pairs are the same to rounding. Before degenerate pairs were kept whole, in the band
        // and in the clusters, the wasm build's basis moved the offset score's peaks by 45°
        // and matched this pair with a turn of 8 nodes.
        assert_eq!(again.pairs, found.pairs);
    }

    /// The modes of `shape` with the default model.
    fn modes_of(shape: &Shape) -> Modes {
        Modes::of(&Model::build(shape, &ModelParams::default()).unwrap()).unwrap()
    }

    /// `paper` is eq. 8-9 as written: Z_ij = Σ_k (u_A,ik − s_k u_B,jk)² + (v_A,ik − s_k v_B,jk)²
    /// over the band, each mode divided by its length, in image axes, s_k = ±1 the sign fix.
    #[test]
    fn paper_computes_eq_9_literally() {
        let p = crate::stretch::stretched("letter-f", 52, 3).unwrap();
        let (ma, mb) = (modes_of(&p.a), modes_of(&p.b));
        let params = MatchParams {
            method: Method::Paper,
            ..Default::default()
        };
        let found = match_modes(&p.a, &ma, &p.b, &mb, &params).unwrap();
        assert_eq!(found.method, "paper");
        let z = found.affinity.unwrap();
        let (m, n) = (p.a.len(), p.b.len());
        let count = params.band(m, n, 2 * m.min(n)).unwrap();
        let band = whole_runs(&ma.eigenvalues, &mb.eigenvalues, 3, count);
        // The signs the alignment chose: this letter has no degenerate modes, so every cluster
        // is one mode and its turn is ±1.
        let signatures = |s: &Shape, modes: &Modes| {
            signature::Signatures::new(
                &s.nodes,
                true,
                &modes.eigenvalues,
                &modes.vectors,
                band.clone(),
                signature::Frame::Image,
            )
            .unwrap()
        };
        let aligned = gauge::align(&signatures(&p.a, &ma), &signatures(&p.b, &mb), 0.0).unwrap();
        assert_eq!(aligned.clusters.len(), band.len());
        let signs: Vec<f64> = aligned.turns.iter().map(|q| q[(0, 0)]).collect();
        assert!(signs.iter().all(|s| s.abs() == 1.0));
        for i in 0..m {
            for j in 0..n {
                let mut direct = 0.0;
                for (q, k) in band.clone().enumerate() {
                    let (fa, fb) = (ma.vectors.column(k), mb.vectors.column(k));
                    let (la, lb) = (fa.norm(), fb.norm());
                    let du = fa[i] / la - signs[q] * fb[j] / lb;
                    let dv = fa[m + i] / la - signs[q] * fb[n + j] / lb;
                    direct += du * du + dv * dv;
                }
                // Entries of unit vectors, squared and summed over ~50 modes: rounding ~1e-16.
                assert!((z[i][j] - direct).abs() < 1e-12, "{i} {j}");
            }
        }
    }

    /// Issue #20's regression floors on the 21 stretched pairs of `stretch` (truth not index
    /// order). Measured (docs/bench/match_survey.txt, matched / right): paper 66.9 / 56.9,
    /// mutual 79.5 / 64.4, optimal 91.7 / 61.2, ordered 91.7 / 56.2, sequence 89.0 / 75.4. Each
    /// floor is about 7 points lower: one pair of 21 going wholly wrong moves a mean by 4.8.
    #[test]
    fn every_method_keeps_its_floor_on_stretched_pairs() {
        let floors = [
            (Method::Paper, 0.60, 0.50),
            (Method::Mutual, 0.72, 0.57),
            (Method::Optimal, 0.91, 0.54),
            (Method::Ordered, 0.91, 0.49),
            (Method::Sequence, 0.82, 0.68),
        ];
        let pairs = crate::stretch::stretched_pairs(&[45, 60, 75], 1);
        let mut sums = [(0.0, 0.0); 5];
        for p in &pairs {
            let (pa, pb) = common_sigma(&p.a, &p.b, &ModelParams::default());
            let ma = Modes::of(&Model::build(&p.a, &pa).unwrap()).unwrap();
            let mb = Modes::of(&Model::build(&p.b, &pb).unwrap()).unwrap();
            for (k, &(method, _, _)) in floors.iter().enumerate() {
                let params = MatchParams {
                    method,
                    ..Default::default()
                };
                let found = match_modes(&p.a, &ma, &p.b, &mb, &params).unwrap();
                let s = p.score(&found.pairs);
                sums[k].0 += s.matched / pairs.len() as f64;
                sums[k].1 += s.right / pairs.len() as f64;
            }
        }
        println!("{sums:?}");
        for (&(method, matched, right), &(got_matched, got_right)) in floors.iter().zip(&sums) {
            assert!(
                got_matched >= matched && got_right >= right,
                "{method:?}: matched {got_matched:.3}, right {got_right:.3}"
            );
        }
    }

    /// A shape against itself numbered from k nodes later: every method pairs every node with
    /// its twin, at 60 nodes and at 600 (where the offset search once subsampled).
    #[test]
    fn every_method_finds_the_twins_of_a_renumbered_shape() {
        for (m, k) in [(60, 17), (600, 211)] {
            let a = crate::stretch::outline("blob", m).unwrap();
            let b = Shape::new((0..m).map(|i| a.nodes[(i + k) % m]).collect()).unwrap();
            let (ma, mb) = (modes_of(&a), modes_of(&b));
            for method in Method::ALL {
                let params = MatchParams {
                    method,
                    ..Default::default()
                };
                let found = match_modes(&a, &ma, &b, &mb, &params).unwrap();
                let twins = found
                    .pairs
                    .iter()
                    .filter(|&&(i, j)| j == (i + m - k) % m)
                    .count();
                assert_eq!((twins, found.pairs.len()), (m, m), "{method:?} at {m}");
            }
        }
    }

    /// The default matching of `a` and `b`, each with its own modes.
    fn default_matches(a: &Shape, b: &Shape) -> Matches {
        match_modes(a, &modes_of(a), b, &modes_of(b), &MatchParams::default()).unwrap()
    }

    #[test]
    fn sequence_finds_the_twins_of_a_turned_scaled_moved_copy_at_any_turn() {
        // The placement cost must not hold the image's up when B is A itself turned: the
        // turn of the pairs made without it is taken first (placement::SAME_SHAPE). The
        // blob and the letter L have no turn symmetry, so their twins are the only answer.
        let m = 60;
        for name in ["blob", "letter-l"] {
            let a = crate::stretch::outline(name, m).unwrap();
            let c = a.centroid();
            for degrees in [0.0, 25.0, 90.0, 180.0, 250.0] {
                let turn = crate::geometry::Turn::new(f64::to_radians(degrees));
                let b = Shape::new(
                    (0..m)
                        .map(|i| {
                            turn.apply(a.nodes[(i + 13) % m] - c) * 1.4
                                + c
                                + Point::new(50.0, -20.0)
                        })
                        .collect(),
                )
                .unwrap();
                let found = default_matches(&a, &b);
                let twins = found
                    .pairs
                    .iter()
                    .filter(|&&(i, j)| j == (i + m - 13) % m)
                    .count();
                assert_eq!(
                    (twins, found.pairs.len()),
                    (m, m),
                    "{name} turned {degrees}°"
                );
            }
        }
    }

    #[test]
    fn a_traced_disc_is_paired_without_a_turn() {
        // A disc has no orientation, so nothing but the image's up tells its turn against
        // another object, and the least-motion pairs turn it by nothing. Traced from pixels it
        // is not quite round, and the offset search scored the grid's small asymmetries
        // against B's modes, while the shape contexts, all alike on a disc, were scaled up to
        // mean 1 from noise: a disc shrunk turned by 12°, one pressed into a square by up to
        // 42° (gauge::turn_symmetries, CONTEXT_SCALE_FLOOR). The targets here are turned too
        // (0°, 20°, 35°): a disc's pairs must not follow them.
        let size = 200;
        let traced = |nodes: Vec<Point>| {
            let pixmap = crate::warp::score::filled_polygon(&nodes, size, size).unwrap();
            let rgba = crate::export::straight_rgba(&pixmap);
            crate::contour::from_rgba(&rgba, size, size, &Default::default())
                .unwrap()
                .shape
        };
        let c = Point::new(100.0, 100.0);
        let polygon = |corners: &[Point], degrees: f64| -> Vec<Point> {
            let turn = crate::geometry::Turn::new(f64::to_radians(degrees));
            corners.iter().map(|&p| turn.apply(p) + c).collect()
        };
        let round = |r: f64, ry: f64| -> Vec<Point> {
            (0..400)
                .map(|k| {
                    let t = TAU * k as f64 / 400.0;
                    Point::new(r * t.cos(), ry * t.sin())
                })
                .collect()
        };
        let box_of = |w: f64, h: f64| {
            vec![
                Point::new(-w, -h),
                Point::new(w, -h),
                Point::new(w, h),
                Point::new(-w, h),
            ]
        };
        let triangle = vec![
            Point::new(0.0, -70.0),
            Point::new(70.0, 60.0),
            Point::new(-70.0, 60.0),
        ];
        let disc = traced(polygon(&round(50.0, 50.0), 0.0));
        for degrees in [0.0, 20.0, 35.0] {
            for (name, corners) in [
                ("square", box_of(50.0, 50.0)),
                ("tall rectangle", box_of(30.0, 70.0)),
                ("wide rectangle", box_of(70.0, 30.0)),
                ("ellipse", round(70.0, 40.0)),
                ("triangle", triangle.clone()),
                ("smaller disc", round(40.0, 40.0)),
            ] {
                let b = traced(polygon(&corners, degrees));
                let found = default_matches(&disc, &b);
                let turn = placement::turn_of(&disc.nodes, &b.nodes, &found.pairs);
                let angle = turn.sin.atan2(turn.cos).abs().to_degrees();
                // 6°, one node spacing of the 60-node disc: the offset lands on one of B's
                // nodes, and B's nodes are not where the disc's are.
                assert!(
                    angle <= 6.0,
                    "disc -> {name} at {degrees}°: turned by {angle:.1}°"
                );
            }
        }
    }

    #[test]
    fn sequence_keeps_the_image_up_between_different_objects() {
        // Z and the shape contexts alone paired L with T half a turn apart (the blend of those
        // pairs passes through a point); with the placement cost the pairs' own turn stays
        // well short of that on every different-object pair of the stretch module. Measured:
        // 170° (L → T) without placement; with it 37° (blob → L) at most before the alignment
        // balanced what it leaves out (criteria::BALANCE), and since then 46.5° (L → T and
        // T → L, 21-22° before: more of the L is now pulled onto the T's bar), 21° the next.
        // 60° is a third of the half turn this guards against.
        for (na, nb) in crate::stretch::DIFFERENT {
            let a = crate::stretch::outline(na, 60).unwrap();
            let b = crate::stretch::outline(nb, 60).unwrap();
            let found = default_matches(&a, &b);
            let turn = placement::turn_of(&a.nodes, &b.nodes, &found.pairs);
            let angle = turn.sin.atan2(turn.cos).abs().to_degrees();
            assert!(angle < 60.0, "{na} -> {nb}: pairs turned by {angle:.0}°");
        }
    }

    #[test]
    fn the_band_takes_degenerate_runs_whole() {
        let w = [0.0, 0.0, 1e-9, 2.0, 2.0, 3.0, 5.0, 5.0, 6.0];
        let plain = [0.0, 0.1, 0.2, 1.9, 2.1, 3.0, 4.9, 5.1, 6.0];
        // 3 .. 7 would hold one of the pair (5, 5): widened to take both.
        assert_eq!(whole_runs(&w, &plain, 3, 4), 3..8);
        // 4 .. 6 starts inside the pair (2, 2), on either shape's side.
        assert_eq!(whole_runs(&plain, &w, 4, 2), 3..6);
        assert_eq!(whole_runs(&plain, &plain, 4, 2), 4..6);
    }

    #[test]
    fn band_defaults_and_limits() {
        let p = MatchParams::default();
        assert_eq!(p.method, Method::Sequence);
        assert_eq!(p.band(60, 48, 96), Ok(24));
        assert_eq!(p.band(4, 4, 8), Ok(2));
        assert_eq!(
            p.band(3, 3, 3),
            Err(MatchError::BandOutOfRange {
                skip: 3,
                count: 1,
                available: 3
            })
        );
        let fixed = MatchParams {
            count: Some(10),
            ..p
        };
        assert_eq!(fixed.band(60, 60, 120), Ok(10));
        assert!(fixed.band(5, 5, 10).is_err());
        assert_eq!(
            MatchParams {
                count: Some(0),
                ..p
            }
            .band(9, 9, 18),
            Err(MatchError::EmptyBand)
        );
    }

    #[test]
    fn method_names_round_trip() {
        for m in Method::ALL {
            assert_eq!(Method::parse(m.name()), Ok(m));
            assert_eq!(serde_json::to_value(m).unwrap(), m.name());
        }
        assert!(Method::parse("best")
            .unwrap_err()
            .to_string()
            .contains("use paper, mutual"));
        let p: MatchParams = serde_json::from_str(r#"{"method": "ordered"}"#).unwrap();
        assert_eq!(
            p,
            MatchParams {
                method: Method::Ordered,
                ..Default::default()
            }
        );
    }

    #[test]
    fn the_default_pairs_do_not_change_when_both_shapes_are_moved_alike() {
        // Block letters put many nodes exactly on a shape context's bin edges (straight edges
        // at multiples of 30° from a tangent, on a grid), where hard bins turned rounding
        // into other pairs: turned by 1 rad together, 35 of the 56 pairs of these outlines
        // were paired differently. Each pair's matches under a common turn, scale and shift
        // must be the unmoved pair's, node for node (the methods are invariant to a
        // similarity of both shapes in exact arithmetic, so any difference is rounding
        // turned into a jump).
        let shapes = synth::outlines(60);
        let moves = [
            crate::rigid::Similarity {
                angle_rad: 1.0,
                scale: 1.0,
                translation: Point::new(0.0, 0.0),
            },
            crate::rigid::Similarity {
                angle_rad: -2.5,
                scale: 0.37,
                translation: Point::new(311.0, -47.0),
            },
        ];
        let model = ModelParams::default();
        let params = MatchParams::default();
        for (na, a) in &shapes {
            for (nb, b) in shapes
                .iter()
                .filter(|(nb, _)| ["L", "E", "star"].contains(nb))
            {
                if na == nb {
                    continue;
                }
                let base = match_shapes(a, b, &model, &params).unwrap();
                for s in &moves {
                    let moved = |x: &Shape| Shape::new(s.apply_all(&x.nodes));
                    let found =
                        match_shapes(&moved(a).unwrap(), &moved(b).unwrap(), &model, &params)
                            .unwrap();
                    assert_eq!(found.pairs, base.pairs, "{na} → {nb} moved by {s:?}");
                }
            }
        }
    }
}
