//! Node correspondence by modal matching (eq. 6-9, method.md §3, issue #4).
//!
//! Each shape's vibration modes describe how its nodes move together; nodes that move alike in
//! the same band of modes are likely partners. The pipeline: take the same band of modes on
//! both shapes ([`MatchParams`]), turn each node's row of the band into a signature
//! ([`signature`]), make B's mode basis agree with A's in sign and within near-degenerate
//! clusters ([`gauge`]), build the affinity matrix Z of eq. 9 and read pairs off it by one of
//! three criteria ([`criteria`]). Matches may also be given by the user ([`Matches::given`],
//! [`Matches::from_json`]).

pub mod criteria;
pub mod gauge;
mod matches;
pub mod signature;

pub use matches::{Matches, GIVEN, MATCHES_FORMAT};

use crate::geometry::Point;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Number of lowest modes skipped by default: the two translations and the rotation, which
/// carry the rigid part of a change and say nothing about which node is which (paper §3).
pub const DEFAULT_SKIP_LOW: usize = 3;

/// Default band size as a fraction of min(2m, 2n): a quarter of the spectrum above the rigid
/// modes. Higher modes are local wiggles dominated by noise and sampling (the paper discards
/// them for that reason); on the synthetic mild pairs of issue #4 fractions from 0.15 to 0.4
/// match equally well.
pub const DEFAULT_COUNT_FRACTION: f64 = 0.25;

/// How pairs are read off the affinity matrix.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The paper's criterion: Z_ij smallest in its row and its column. Some nodes stay
    /// unmatched.
    #[default]
    Mutual,
    /// The one-to-one assignment of min(m, n) pairs with the least total Z (Kuhn–Munkres).
    Optimal,
    /// The least-cost assignment that keeps the contour order, every node of the smaller shape
    /// matched (closed contours: any starting point).
    Ordered,
}

impl Method {
    /// The lowercase name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Method::Mutual => "mutual",
            Method::Optimal => "optimal",
            Method::Ordered => "ordered",
        }
    }

    /// The method named `name` ("mutual", "optimal" or "ordered").
    pub fn parse(name: &str) -> Result<Method, MatchError> {
        match name {
            "mutual" => Ok(Method::Mutual),
            "optimal" => Ok(Method::Optimal),
            "ordered" => Ok(Method::Ordered),
            other => Err(MatchError::UnknownMethod(other.to_string())),
        }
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
            Some(0) => Err(MatchError::EmptyBand),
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
    #[error("unknown matching method \"{0}\" (use mutual, optimal or ordered)")]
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

/// Modal matching of two shapes given their modes: band, signatures, alignment, Z (kept in
/// the result as `affinity`) and the criterion of `params`.
pub fn match_modal(
    a: ModalShape<'_>,
    b: ModalShape<'_>,
    params: &MatchParams,
) -> Result<Matches, MatchError> {
    let (m, n) = (a.nodes.len(), b.nodes.len());
    let available = a.vectors.ncols().min(b.vectors.ncols());
    let count = params.band(m, n, available)?;
    let sa = signature::Signatures::new(
        a.nodes,
        a.closed,
        a.eigenvalues,
        a.vectors,
        params.skip_low,
        count,
    )?;
    let sb = signature::Signatures::new(
        b.nodes,
        b.closed,
        b.eigenvalues,
        b.vectors,
        params.skip_low,
        count,
    )?;
    let aligned = gauge::align(&sa, &sb)?;
    let z = signature::affinity(&sa.rows, &aligned.rows);
    let mut out = criteria::assign(&z, params.method, a.closed && b.closed)?;
    out.affinity = Some(z.row_iter().map(|r| r.iter().copied().collect()).collect());
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_defaults_and_limits() {
        let p = MatchParams::default();
        assert_eq!(p.method, Method::Mutual);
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
        for m in [Method::Mutual, Method::Optimal, Method::Ordered] {
            assert_eq!(Method::parse(m.name()), Ok(m));
            assert_eq!(serde_json::to_value(m).unwrap(), m.name());
        }
        assert!(Method::parse("best")
            .unwrap_err()
            .to_string()
            .contains("use mutual"));
        let p: MatchParams = serde_json::from_str(r#"{"method": "ordered"}"#).unwrap();
        assert_eq!(
            p,
            MatchParams {
                method: Method::Ordered,
                ..Default::default()
            }
        );
    }
}
