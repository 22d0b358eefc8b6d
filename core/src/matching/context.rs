//! Shape contexts of contour nodes (Belongie, Malik & Puzicha, "Shape matching and object
//! recognition using shape contexts", PAMI 2002): a geometric descriptor that the `sequence`
//! method adds to the modal affinity (method.md §3).
//!
//! Node i's context is the histogram of where the rest of the contour lies as seen from it:
//! [`RINGS`] log-spaced rings of distance × [`SECTORS`] sectors of direction. Directions are
//! measured from the node's tangent, so the context does not change when the shape turns;
//! distances are in units of the shape's RMS radius about its centroid (method.md §0), so it
//! does not change when the shape is scaled; every other node counts with its share of the
//! contour's length, so two samplings of one curve give nearly the same histogram whatever
//! their node counts. The cost of pairing i with j is the χ² distance of their histograms.

use crate::geometry::{normalised, Point};
use nalgebra::DMatrix;
use std::f64::consts::TAU;

/// Rings of distance, Belongie et al.'s five log-spaced rings: boundaries at 1/8, 1/4, 1/2 and
/// 1 RMS radius, the last ring taking everything farther.
pub const RINGS: usize = 5;
/// Sectors of direction, 30° each (Belongie et al.'s twelve).
pub const SECTORS: usize = 12;
/// Inner radius of the first ring boundary, in RMS radii; each next boundary doubles it.
const INNER: f64 = 0.125;

/// The shape context of every node of a contour: m rows of RINGS × SECTORS weights, each row
/// summing to 1 (dimensionless).
pub fn contexts(nodes: &[Point], closed: bool) -> DMatrix<f64> {
    let m = nodes.len();
    let p = normalised(nodes);
    let weights = length_shares(&p, closed);
    let mut out = DMatrix::zeros(m, RINGS * SECTORS);
    for i in 0..m {
        let (prev, next) = if closed {
            (p[(i + m - 1) % m], p[(i + 1) % m])
        } else {
            (p[i.saturating_sub(1)], p[(i + 1).min(m - 1)])
        };
        let t = next - prev;
        let heading = t.y.atan2(t.x);
        let mut total = 0.0;
        for j in (0..m).filter(|&j| j != i) {
            let d = p[j] - p[i];
            let r = d.norm();
            if r <= 0.0 || !r.is_finite() {
                continue;
            }
            let ring = ((r / INNER).log2().floor().max(-1.0) + 1.0).min((RINGS - 1) as f64);
            let angle = (d.y.atan2(d.x) - heading).rem_euclid(TAU);
            let sector = ((angle / TAU * SECTORS as f64) as usize).min(SECTORS - 1);
            out[(i, ring as usize * SECTORS + sector)] += weights[j];
            total += weights[j];
        }
        if total > 0.0 {
            out.row_mut(i).iter_mut().for_each(|v| *v /= total);
        }
    }
    out
}

/// χ² distance ½ Σ_k (h_k − g_k)² / (h_k + g_k) between every row of `a` and every row of `b`
/// (m × n; 0 for equal histograms, at most 1 for histograms summing to 1).
pub fn chi_squared(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    // Column j of the result at once, bin by bin: for bin k, A's column k (its m histograms'
    // k-th weights, contiguous in the column-major matrix) against B's weight g = b[(j, k)].
    // Each entry still sums its bins in order k = 0, 1, …, so the result is the plain
    // per-pair loop's bit for bit (a bin empty in both adds +0.0, which changes no sum of
    // non-negative terms), but the m independent sums run in SIMD lanes: the per-pair loop
    // was one long chain of dependent additions, and most of the shape contexts' time.
    let (m, bins) = (a.nrows(), a.ncols());
    let mut out = DMatrix::zeros(m, b.nrows());
    for (j, mut column) in out.column_iter_mut().enumerate() {
        let sums = column.as_mut_slice();
        for k in 0..bins {
            let g = b[(j, k)];
            for (sum, &h) in sums.iter_mut().zip(a.column(k).as_slice()) {
                let total = h + g;
                let term = (h - g) * (h - g) / total;
                *sum += if total > 0.0 { term } else { 0.0 };
            }
        }
        sums.iter_mut().for_each(|s| *s *= 0.5);
    }
    out
}

/// Each node's share of the contour's length: half of each segment it ends (dimensionless,
/// summing to 1).
fn length_shares(p: &[Point], closed: bool) -> Vec<f64> {
    let m = p.len();
    let mut share = vec![0.0; m];
    let segments = if closed { m } else { m.saturating_sub(1) };
    for k in 0..segments {
        let (i, j) = (k, (k + 1) % m);
        let half = 0.5 * p[i].distance(p[j]);
        share[i] += half;
        share[j] += half;
    }
    let total: f64 = share.iter().sum();
    if total > 0.0 {
        share.iter_mut().for_each(|s| *s /= total);
    }
    share
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contexts_do_not_see_turns_scales_or_renumbering() {
        // The blob has no symmetry that would put a node on another's bin boundary.
        let a = crate::stretch::outline("blob", 47).unwrap().nodes;
        let turn = crate::rigid::Similarity {
            angle_rad: 0.9,
            scale: 0.6,
            translation: Point::new(-30.0, 12.0),
        };
        let shift = 7;
        let b: Vec<Point> = (0..a.len())
            .map(|i| turn.apply(a[(i + shift) % a.len()]))
            .collect();
        let (ha, hb) = (contexts(&a, true), contexts(&b, true));
        let cost = chi_squared(&ha, &hb);
        for i in 0..a.len() {
            let twin = (i + a.len() - shift) % a.len();
            // Each histogram sums to 1 and its χ² to its twin is rounding only.
            assert!((ha.row(i).sum() - 1.0).abs() < 1e-12);
            assert!(cost[(i, twin)] < 1e-12, "{}", cost[(i, twin)]);
        }
    }

    #[test]
    fn chi_squared_is_the_per_pair_formula_bit_for_bit() {
        // Histograms with empty bins on one side, both sides and neither, of two outlines of
        // different node counts: every entry equal to ½ Σ_k (h − g)² / (h + g) summed over
        // the non-empty bins in order, exactly (the SIMD form must not reorder the sums).
        let a = contexts(&crate::stretch::outline("blob", 37).unwrap().nodes, true);
        let b = contexts(&crate::stretch::outline("star", 29).unwrap().nodes, true);
        let fast = chi_squared(&a, &b);
        for i in 0..a.nrows() {
            for j in 0..b.nrows() {
                let mut sum = 0.0;
                for k in 0..a.ncols() {
                    let (h, g) = (a[(i, k)], b[(j, k)]);
                    if h + g > 0.0 {
                        sum += (h - g) * (h - g) / (h + g);
                    }
                }
                assert_eq!(fast[(i, j)].to_bits(), (0.5 * sum).to_bits(), "({i}, {j})");
            }
        }
        assert!(a.iter().any(|&v| v == 0.0) && b.iter().any(|&v| v == 0.0));
    }

    #[test]
    fn chi_squared_of_disjoint_histograms_is_one() {
        let a = DMatrix::from_row_slice(2, 3, &[1.0, 0.0, 0.0, 0.5, 0.5, 0.0]);
        let b = DMatrix::from_row_slice(1, 3, &[0.0, 0.0, 1.0]);
        let c = chi_squared(&a, &b);
        assert!((c[(0, 0)] - 1.0).abs() < 1e-15 && (c[(1, 0)] - 1.0).abs() < 1e-15);
        assert_eq!(chi_squared(&a, &a)[(1, 1)], 0.0);
    }
}
