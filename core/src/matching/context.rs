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
//! their node counts. The bins' edges are soft (`SOFT`): a point within a tenth of a bin of
//! an edge counts in both bins, so the histogram is continuous in the nodes and a turn of both
//! shapes changes no pair through rounding. The cost of pairing i with j is the χ² distance of
//! their histograms.

use crate::geometry::{neighbour_chord, normalised, Point};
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
    let headings: Vec<f64> = (0..m)
        .map(|i| {
            let t = neighbour_chord(&p, i, closed);
            t.y.atan2(t.x)
        })
        .collect();
    let mut out = DMatrix::zeros(m, RINGS * SECTORS);
    let mut totals = vec![0.0; m];
    // Each pair once: its distance and ring serve both nodes (|X_j − X_i| and |X_i − X_j| are
    // the same bits). Row i still adds its nodes j in increasing order, those below i from
    // the earlier rows' passes and those above from its own, so every sum is a loop over j's.
    for i in 0..m {
        for j in (i + 1)..m {
            let d = p[j] - p[i];
            let r = d.norm();
            if r <= 0.0 || !r.is_finite() {
                continue;
            }
            // Soft bin edges: within SOFT of a bin's edge (in bins of log₂ r and of angle)
            // the weight is shared linearly with the neighbouring bin, half and half on the
            // edge itself, so a node's histogram moves continuously with the contour. Hard
            // edges jump when a point crosses one, and block letters put many points exactly
            // on one (edges at multiples of 30° from a tangent): turning both shapes by any
            // angle then changed their pairs through rounding alone.
            let rings = soft_bin((r / INNER).log2() + 1.0, RINGS, false);
            for (from, to, gap) in [(i, j, d), (j, i, -d)] {
                let angle = sector(gap.y.atan2(gap.x) - headings[from]);
                let w = weights[to];
                for (rk, wr) in rings {
                    for (sk, ws) in soft_bin(angle, SECTORS, true) {
                        out[(from, rk * SECTORS + sk)] += w * wr * ws;
                    }
                }
                totals[from] += w;
            }
        }
    }
    for (i, &total) in totals.iter().enumerate() {
        if total > 0.0 {
            out.row_mut(i).iter_mut().for_each(|v| *v /= total);
        }
    }
    out
}

/// A direction relative to a heading, `turn` = direction − heading in [−2π, 2π] radians, in
/// sectors from the heading, in [0, SECTORS]: the bins of `turn.rem_euclid(TAU)` (whose fmod
/// returns a turn of magnitude below 2π unchanged) without fmod's cost.
fn sector(turn: f64) -> f64 {
    let turn = if turn < 0.0 { turn + TAU } else { turn };
    turn / TAU * SECTORS as f64
}

/// Half the width of a soft bin edge, in bins ([`soft_bin`]): a tenth of a bin on either side
/// keeps the histograms those of hard bins for points clear of an edge.
const SOFT: f64 = 0.1;

/// The two bins (index, share) that a point at `x` (in bins: bin k spans [k, k + 1)) counts
/// in, of `bins` bins: its own alone, or within [`SOFT`] of an edge shared linearly with the
/// bin across it (half and half on the edge). Cyclic bins wrap; otherwise the first and last
/// bins reach to −∞ and +∞.
fn soft_bin(x: f64, bins: usize, cyclic: bool) -> [(usize, f64); 2] {
    let k = x.floor();
    let f = x - k;
    let (other, share) = if f < SOFT {
        (k - 1.0, (SOFT - f) / (2.0 * SOFT))
    } else if f > 1.0 - SOFT {
        (k + 1.0, (f - 1.0 + SOFT) / (2.0 * SOFT))
    } else {
        (k, 0.0)
    };
    let index = |b: f64| {
        if cyclic {
            // b is at most one bin off [0, bins): a wrap, without an integer division.
            let (b, n) = (b as i64, bins as i64);
            (if b < 0 {
                b + n
            } else if b >= n {
                b - n
            } else {
                b
            }) as usize
        } else {
            b.clamp(0.0, (bins - 1) as f64) as usize
        }
    };
    [(index(k), 1.0 - share), (index(other), share)]
}

/// χ² distance ½ Σ_k (h_k − g_k)² / (h_k + g_k) between every row of `a` and every row of `b`
/// (m × n; 0 for equal histograms, at most 1 for histograms summing to 1).
pub fn chi_squared(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    // Two halves of B's nodes side by side (crate::threads): each column is a sum of its own.
    let (m, n) = (a.nrows(), b.nrows());
    let half = n / 2;
    let (early, late) = crate::threads::join(
        || chi_squared_columns(a, b, 0..half),
        || chi_squared_columns(a, b, half..n),
    );
    DMatrix::from_vec(m, n, [early, late].concat())
}

/// The columns `columns` of [`chi_squared`], column-major.
fn chi_squared_columns(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    columns: std::ops::Range<usize>,
) -> Vec<f64> {
    // Column j at once, bin by bin: for bin k, A's column k (its m histograms' k-th weights,
    // contiguous in the column-major matrix) against B's weight g = b[(j, k)]. Each entry
    // still sums its bins in order k = 0, 1, …, so the result is the plain per-pair loop's
    // bit for bit (a bin empty in both adds +0.0, which changes no sum of non-negative
    // terms), but the m independent sums run in SIMD lanes: the per-pair loop was one long
    // chain of dependent additions, and most of the shape contexts' time.
    let (m, bins) = (a.nrows(), a.ncols());
    let mut out = vec![0.0; m * columns.len()];
    for (j, sums) in columns.zip(out.chunks_exact_mut(m.max(1))) {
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
    fn soft_bins_share_weight_continuously_across_edges() {
        for (bins, cyclic) in [(SECTORS, true), (RINGS, false)] {
            for x in [
                -3.0,
                0.0,
                0.95,
                1.0,
                2.5,
                3.04,
                (bins - 1) as f64,
                bins as f64 + 2.0,
            ] {
                let share = |x: f64| {
                    let mut h = vec![0.0; bins];
                    for (k, w) in soft_bin(x, bins, cyclic) {
                        h[k] += w;
                    }
                    h
                };
                let (below, at, above) = (share(x - 1e-12), share(x), share(x + 1e-12));
                // Shares sum to 1, and a step of 1e-12 moves them by 1e-12 / (2 SOFT) at most.
                assert!((at.iter().sum::<f64>() - 1.0).abs() < 1e-15);
                for k in 0..bins {
                    assert!((below[k] - at[k]).abs() < 1e-10 && (above[k] - at[k]).abs() < 1e-10);
                }
            }
        }
        // Half and half on an edge, one bin alone clear of one, wrapping round the sectors.
        assert_eq!(soft_bin(2.0, SECTORS, true), [(2, 0.5), (1, 0.5)]);
        assert_eq!(soft_bin(2.5, SECTORS, true)[0], (2, 1.0));
        assert_eq!(soft_bin(0.0, SECTORS, true)[1], (SECTORS - 1, 0.5));
    }

    #[test]
    fn contexts_do_not_see_turns_scales_or_renumbering() {
        // The blob has no symmetry that would put a node on another's bin edge; the letter
        // puts many on one (edges along and across its straight sides), which the soft
        // edges must make harmless.
        for name in ["blob", "letter-l"] {
            turned_scaled_renumbered(&crate::stretch::outline(name, 47).unwrap().nodes);
        }
    }

    fn turned_scaled_renumbered(a: &[Point]) {
        let turn = crate::rigid::Similarity {
            angle_rad: 0.9,
            scale: 0.6,
            translation: Point::new(-30.0, 12.0),
        };
        let shift = 7;
        let b: Vec<Point> = (0..a.len())
            .map(|i| turn.apply(a[(i + shift) % a.len()]))
            .collect();
        let (ha, hb) = (contexts(a, true), contexts(&b, true));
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
