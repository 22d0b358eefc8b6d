//! Modal signatures of a shape's nodes and the affinity matrix Z (eq. 8-9, method.md §3).
//!
//! Row i of the modal matrix Φ restricted to a band of modes is node i's signature: how node i
//! moves in each mode. Two choices make signatures of different shapes comparable:
//!
//! [`Frame::Image`] is eq. 8 as written (method.md §3): each kept mode vector normalised to unit
//! length, node i's row (u_i…, v_i…) in the image axes of the shape's normalised frame. The
//! paper's matching (`--method paper`) compares these. [`Frame::Contour`] makes two changes,
//! which every other method uses:
//!
//! - **Per-node scale.** Each kept mode is scaled to unit mean square displacement per node,
//!   φ_k ← φ_k √m / |φ_k|. A unit-length vector over 2m entries gives entries of size
//!   1/√(2m), so shapes of different node counts differ in scale by √(m/n); with the
//!   per-node scale a node's signature has the same size whatever m is.
//! - **Contour frame.** A node's displacement (u, v) is expressed in the node's own frame, the
//!   tangential and normal components along the contour, instead of the image axes. Modes are
//!   built in each shape's normalised frame (method.md §0), which removes position and size but
//!   not orientation; a turn of B by 30° turns every displacement of its modes by 30°, which
//!   eq. 9 in image axes reads as dissimilarity. In the contour frame Z is invariant to
//!   rotation. It is *not* eq. 9 even for unturned shapes: wherever the tangents of nodes i
//!   and j differ, the turn into each node's own frame changes |d_i − d_j|², which is nearly
//!   every entry of Z.

use super::MatchError;
use crate::geometry::{neighbour_chord, normalised, Point};
use nalgebra::DMatrix;

/// Relative ω² gap below which modes are degenerate to rounding, their basis within the
/// eigenspace the eigensolver's arbitrary choice: a circle's pairs (cos kθ, sin kθ) are
/// degenerate to ~1e-15, and the native and the wasm builds return them in different bases.
/// The matching keeps such runs whole, in the band ([`super::modal_affinity`]) and in the
/// alignment's clusters ([`super::gauge::clusters`]).
pub const DEGENERATE: f64 = 1e-6;

/// Whether mode k (ω² ascending in `w`) is degenerate with mode k − 1 (false for k = 0 and
/// past the end).
pub fn twin_of_previous(w: &[f64], k: usize) -> bool {
    k > 0 && k < w.len() && w[k] - w[k - 1] <= DEGENERATE * w[k].abs()
}

/// In which frame, and at which scale, a node's displacement enters its signature (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// Eq. 8 as written: unit-length mode vectors, image axes (u, v).
    Image,
    /// Unit mean square per node, tangential and normal components (τ, ν).
    Contour,
}

/// The modal signatures of one shape's nodes in a band of modes.
#[derive(Clone, Debug, PartialEq)]
pub struct Signatures {
    /// m × 2c: row i = [τ_i,1 … τ_i,c, ν_i,1 … ν_i,c], node i's tangential (τ) and normal (ν)
    /// displacement in each of the c modes of the band, modes scaled to unit mean square per
    /// node ([`Frame::Contour`]); or [u_i,1 … u_i,c, v_i,1 … v_i,c] of unit-length modes
    /// ([`Frame::Image`], eq. 8). Dimensionless.
    pub rows: DMatrix<f64>,
    /// ω² of the band's modes, ascending (normalised units).
    pub eigenvalues: Vec<f64>,
    /// Position of each node along the contour as a fraction of its length, in [0, 1).
    pub arc: Vec<f64>,
    /// Whether the contour is closed.
    pub closed: bool,
    /// Node positions about the centroid divided by their root-mean-square distance to it
    /// (dimensionless): where on the shape each node lies, for the offset search's tie-break
    /// ([`super::gauge`]).
    pub positions: Vec<Point>,
}

impl Signatures {
    /// Signatures in `frame` of the nodes of a contour (any frame of nodes: the contour frame
    /// does not depend on position or scale) from its modes: `eigenvalues` ascending and
    /// `vectors` 2m × K in the layout [u…, v…] (eq. 8), keeping modes `skip .. skip + count`.
    pub fn new(
        nodes: &[Point],
        closed: bool,
        eigenvalues: &[f64],
        vectors: &DMatrix<f64>,
        band: std::ops::Range<usize>,
        frame: Frame,
    ) -> Result<Signatures, MatchError> {
        let (skip, count) = (band.start, band.len());
        let m = nodes.len();
        if vectors.nrows() != 2 * m || eigenvalues.len() != vectors.ncols() {
            return Err(MatchError::ModeShape {
                rows: vectors.nrows(),
                columns: vectors.ncols(),
                eigenvalues: eigenvalues.len(),
                nodes: m,
            });
        }
        if count == 0 {
            return Err(MatchError::EmptyBand);
        }
        if skip + count > vectors.ncols() {
            return Err(MatchError::BandOutOfRange {
                skip,
                count,
                available: vectors.ncols(),
            });
        }
        let frames = contour_frames(nodes, closed);
        let mut rows = DMatrix::zeros(m, 2 * count);
        for q in 0..count {
            let k = skip + q;
            let column = vectors.column(k);
            let norm = column.norm();
            if !norm.is_finite() || norm == 0.0 || !eigenvalues[k].is_finite() {
                return Err(MatchError::NonFiniteMode(k));
            }
            let scale = match frame {
                Frame::Image => 1.0 / norm,
                Frame::Contour => (m as f64).sqrt() / norm,
            };
            for (i, &(t, n)) in frames.iter().enumerate() {
                let d = Point::new(column[i], column[m + i]) * scale;
                let (along, across) = match frame {
                    Frame::Image => (d.x, d.y),
                    Frame::Contour => (d.dot(t), d.dot(n)),
                };
                rows[(i, q)] = along;
                rows[(i, count + q)] = across;
            }
        }
        Ok(Signatures {
            rows,
            eigenvalues: eigenvalues[skip..skip + count].to_vec(),
            arc: arc_fractions(nodes, closed),
            closed,
            positions: normalised(nodes),
        })
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.rows.nrows()
    }

    /// True when there are no nodes.
    pub fn is_empty(&self) -> bool {
        self.rows.nrows() == 0
    }

    /// Number of modes in the band.
    pub fn modes(&self) -> usize {
        self.rows.ncols() / 2
    }
}

/// Z_ij = |s_i − s'_j|² between the signature rows of two shapes (eq. 9): m × n, zero for
/// identical signatures, growing as they differ.
pub fn affinity(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let cross = a * b.transpose();
    let na: Vec<f64> = a.row_iter().map(|r| r.norm_squared()).collect();
    let nb: Vec<f64> = b.row_iter().map(|r| r.norm_squared()).collect();
    // |x − y|² = |x|² + |y|² − 2 x·y, clamped: rounding can leave −1e-16 for equal rows.
    DMatrix::from_fn(a.nrows(), b.nrows(), |i, j| {
        (na[i] + nb[j] - 2.0 * cross[(i, j)]).max(0.0)
    })
}

/// Unit tangent (direction of increasing node index) and unit normal of the contour at each
/// node. The tangent is the chord between the two neighbours, one-sided at the ends of an open
/// contour; validated shapes have no coincident neighbours, and a degenerate chord falls back
/// to the x axis.
fn contour_frames(nodes: &[Point], closed: bool) -> Vec<(Point, Point)> {
    let m = nodes.len();
    (0..m)
        .map(|i| {
            let chord = neighbour_chord(nodes, i, closed);
            let len = chord.norm();
            let t = if len > 0.0 && len.is_finite() {
                chord / len
            } else {
                Point::new(1.0, 0.0)
            };
            (t, Point::new(t.y, -t.x))
        })
        .collect()
}

/// Arc-length position of each node as a fraction of the contour's length (including the
/// closing segment when closed); node 0 at 0.
pub fn arc_fractions(nodes: &[Point], closed: bool) -> Vec<f64> {
    let m = nodes.len();
    let mut arc = Vec::with_capacity(m);
    let mut s = 0.0;
    for i in 0..m {
        arc.push(s);
        if i + 1 < m {
            s += nodes[i].distance(nodes[i + 1]);
        }
    }
    let total = if closed && m > 0 {
        s + nodes[m - 1].distance(nodes[0])
    } else {
        s
    };
    if total > 0.0 {
        arc.iter_mut().for_each(|a| *a /= total);
    }
    arc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;

    /// Fake "modes": smooth displacement fields of the nodes, column k a field.
    fn fields(nodes: &[Point], count: usize) -> DMatrix<f64> {
        let m = nodes.len();
        let c = crate::geometry::centroid(nodes);
        DMatrix::from_fn(2 * m, count, |r, k| {
            let p = nodes[r % m] - c;
            let (kx, ky) = (0.01 * (k + 1) as f64, 0.013 * (k as f64 - 1.0));
            if r < m {
                (kx * p.x + ky * p.y).sin()
            } else {
                (ky * p.x - kx * p.y + 0.5).cos()
            }
        })
    }

    #[test]
    fn signatures_are_invariant_to_turning_and_sizing_the_shape() {
        let a = examples::flower(Point::new(200.0, 200.0), 90.0, 4, 0.2, 24);
        let phi = fields(&a, 6);
        let w: Vec<f64> = (0..6).map(|k| k as f64).collect();
        let sa = Signatures::new(&a, true, &w, &phi, 1..5, Frame::Contour).unwrap();
        // Turn and scale the shape; a mode of the turned shape is the turned field.
        let rot = crate::rigid::Similarity {
            angle_rad: 0.6,
            scale: 1.7,
            translation: Point::new(40.0, -10.0),
        };
        let b: Vec<Point> = rot.apply_all(&a);
        let m = a.len();
        let turn = crate::rigid::Similarity {
            scale: 1.0,
            translation: Point::default(),
            ..rot
        };
        let mut phi_b = phi.clone() * 3.0;
        for k in 0..6 {
            for i in 0..m {
                let d = turn.apply(Point::new(phi[(i, k)], phi[(m + i, k)]));
                phi_b[(i, k)] = 3.0 * d.x;
                phi_b[(m + i, k)] = 3.0 * d.y;
            }
        }
        let sb = Signatures::new(&b, true, &w, &phi_b, 1..5, Frame::Contour).unwrap();
        // Same arithmetic up to rounding: 1e-12 on O(1) entries.
        assert!((&sa.rows - &sb.rows).abs().max() < 1e-12);
        assert_eq!(sa.eigenvalues, vec![1.0, 2.0, 3.0, 4.0]);
        // Per-node scale: each mode has mean square 1 per node.
        for q in 0..4 {
            let ms = (sa.rows.column(q).norm_squared() + sa.rows.column(4 + q).norm_squared())
                / m as f64;
            assert!((ms - 1.0).abs() < 1e-12);
        }
        let z = affinity(&sa.rows, &sb.rows);
        // Z from |x|² + |y|² − 2 x·y on rows of squared length ~4: rounding of 1e-15 each.
        for i in 0..m {
            assert!(z[(i, i)] < 1e-12);
        }
        assert!(z.iter().all(|&v| v >= 0.0));
    }

    #[test]
    fn affinity_is_eq_9() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 0.0, -1.0]);
        let b = DMatrix::from_row_slice(3, 2, &[1.0, 2.0, 3.0, 0.0, -1.0, 1.0]);
        let z = affinity(&a, &b);
        assert_eq!(z.shape(), (2, 3));
        assert!((z[(0, 0)]).abs() < 1e-15);
        assert!((z[(0, 1)] - (4.0 + 4.0)).abs() < 1e-12);
        assert!((z[(1, 2)] - (1.0 + 4.0)).abs() < 1e-12);
    }

    #[test]
    fn rejects_inconsistent_modes() {
        let a = examples::ellipse(Point::new(0.0, 0.0), 2.0, 1.0, 0.0, 8);
        let phi = fields(&a, 5);
        let w = vec![0.0; 5];
        assert!(matches!(
            Signatures::new(&a[..7], true, &w, &phi, 0..2, Frame::Contour),
            Err(MatchError::ModeShape { nodes: 7, .. })
        ));
        assert_eq!(
            Signatures::new(&a, true, &w, &phi, 3..6, Frame::Contour),
            Err(MatchError::BandOutOfRange {
                skip: 3,
                count: 3,
                available: 5
            })
        );
        assert_eq!(
            Signatures::new(&a, true, &w, &phi, 3..3, Frame::Image),
            Err(MatchError::EmptyBand)
        );
        let mut zero = phi.clone();
        zero.column_mut(4).fill(0.0);
        assert_eq!(
            Signatures::new(&a, true, &w, &zero, 3..5, Frame::Image),
            Err(MatchError::NonFiniteMode(4))
        );
    }

    #[test]
    fn arc_fractions_of_a_square() {
        let sq = [
            Point::new(0.0, 0.0),
            Point::new(0.0, 2.0),
            Point::new(2.0, 2.0),
            Point::new(2.0, 0.0),
        ];
        assert_eq!(arc_fractions(&sq, true), vec![0.0, 0.25, 0.5, 0.75]);
        let open = arc_fractions(&sq, false);
        assert!((open[3] - 1.0).abs() < 1e-15 && (open[1] - 1.0 / 3.0).abs() < 1e-15);
    }
}
