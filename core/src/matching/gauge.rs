//! Making the mode bases of two shapes agree before eq. 9 compares them (method.md §3).
//!
//! An eigenvector is defined up to its sign, and modes of (nearly) equal frequency only up to
//! a rotation within their common eigenspace: a circle's modes come in exactly degenerate
//! pairs (cos kθ, sin kθ), and under a mild deformation modes closer in frequency than the
//! deformation exchange shape. Eq. 9 on bases chosen independently for the two shapes would
//! compare unrelated vectors. So the band is cut into *clusters* — runs of consecutive modes
//! whose ω² lie within [`CLUSTER_TOLERANCE`] of the run's first on both shapes; a lone mode is a
//! cluster of one — and B's basis of each cluster is turned onto A's by an orthogonal matrix Q
//! (for a lone mode, Q = ±1: the sign).
//!
//! Q is found by orthogonal Procrustes (Q = U Vᵀ for the SVD U Σ Vᵀ of the cross-correlation
//! Bᵀ A of the cluster's signatures) given a rough correspondence, and the rough correspondence
//! of two closed contours is one number: where along B node 0 of A lies. Every offset is tried:
//! both shapes' signatures are resampled at the same N = max(m, n) even steps of arc length,
//! and the cross-correlation of every pair of a cluster's modes is a circular
//! cross-correlation over the offset, computed for all N offsets at once by FFT ([`rustfft`]).
//! The offset is kept whose best Procrustes fit is closest — the sum over clusters of the
//! nuclear norms ‖Bᵀ A‖_* (Σ of singular values), which is invariant to the very signs and
//! rotations being sought — and then refined to the node of B nearest in score. Open contours
//! are read end to end (offset 0). The offset only fixes the basis; the pairs are then read off
//! Z by the chosen criterion, so nodes still find partners away from the arc-length guess.

use super::signature::{twin_of_previous, Signatures};
use super::MatchError;
use crate::geometry::Point;
use nalgebra::{DMatrix, SVD};
use rustfft::algorithm::Radix4;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftDirection};
use std::f64::consts::TAU;
use std::ops::Range;

/// Relative width of a cluster of near-degenerate modes: a mode joins the run of the mode k it
/// follows while its ω² is within 10 % of ω²_k on both shapes. In a prototype on the synthetic
/// mild pairs of issue #4, 5 % to 20 % matched alike, while signs alone (0 %) left 5 % more
/// nodes without a mutual partner; a circle's pairs, degenerate only to rounding, need > 0.
pub const CLUSTER_TOLERANCE: f64 = 0.1;

/// Band modes used in the offset search at most, whole clusters from the lowest: the offset is
/// one number, which the smooth low modes fix as well as the whole band does, while high
/// bands gather into large clusters whose |cluster|³ nuclear norm per offset made the search
/// dominate the morph (135 s of 172 s at 1000 nodes). Bands of up to 64 modes (shapes of up
/// to 128 nodes at the default band fraction) are searched whole. 64 rather than 128: a
/// 200-node band's clusters of 26, 16 and 14 modes past its 39th made the search two thirds of
/// the matching (36 ms, 13 ms without them), and the offset they chose was no better, measured
/// (`examples/match_survey.rs nodes=240` and `nodes=480`, docs/bench/match_survey_240.txt and
/// _480.txt): sequence matching 24.5 % and 13.2 % of pairs right with 64 against 25.3 % and
/// 12.6 % with 128, 90.8-90.9 % matched either way, the other criteria within 1.2 points, all
/// 12 different-object morphs fold-free either way; the 56 different-object pairs at 200 and
/// at 400 nodes fold-free either way, in 669 / 666 and 671 / 678 steps. The surveys at 60 and
/// 120 nodes have bands below 64 and do not change.
const SEARCH_MODES: usize = 64;

/// Offsets scoring within 2 % of the best are tied, and the one that lays B's nodes
/// nearest to A's (in the standardised frame of [`Signatures::positions`]) is taken. Shapes of
/// different symmetry — a square into a five-petal flower — score nearly alike at every turn
/// (within 1.3 % there), and the largest score then picked a turn of 132°, which sends every
/// node across the shape; the nearest of the tied turns keeps a plain morph from spinning.
const OFFSET_TIE: f64 = 0.02;

/// Tied offsets of the score refined to B's best node near them, the nearest (in the
/// geometric misfit at the grid offset) first; the refined offset nearest of these wins. A
/// refinement moves an offset by at most one grid step, so the offset nearest at its grid
/// place is among the nearest after it unless several lie within a step's misfit.
const REFINED_OFFSETS: usize = 4;

/// How B's modes were aligned with A's.
#[derive(Clone, Debug, PartialEq)]
pub struct Alignment {
    /// B's signature rows in A's basis (m_B × 2c).
    pub rows: DMatrix<f64>,
    /// Where along B (fraction of its length) node 0 of A lies in the rough correspondence.
    pub offset: f64,
    /// The clusters, as ranges of band indices.
    pub clusters: Vec<Range<usize>>,
    /// Each cluster's turn Q (|cluster| × |cluster|, orthogonal): B's rows in A's basis are
    /// B's rows times Q, in the tangential (or u) and the normal (or v) block alike.
    pub turns: Vec<DMatrix<f64>>,
}

/// Turns B's mode basis onto A's (signs and clusters of modes whose ω² lie within `tolerance`,
/// relative, on both shapes), see the module doc. `tolerance` 0 keeps only the exactly
/// degenerate runs together ([`super::signature::DEGENERATE`]): the sign fix and the
/// degenerate-pair handling of method.md §3, nothing more.
pub fn align(a: &Signatures, b: &Signatures, tolerance: f64) -> Result<Alignment, MatchError> {
    let c = a.modes();
    if b.modes() != c {
        return Err(MatchError::BandMismatch { a: c, b: b.modes() });
    }
    let clusters = clusters(&a.eigenvalues, &b.eigenvalues, tolerance);
    let closed = a.closed && b.closed;
    let offset = if closed {
        best_offset(a, b, leading_clusters(&clusters, SEARCH_MODES))?
    } else {
        0.0
    };
    let all: Vec<usize> = (0..a.len()).collect();
    let own = gather(a, &clusters, &all);
    let cross = cross_correlations(a, b, &own, &clusters, &all, offset, closed);
    let mut rows = b.rows.clone();
    let mut turns = Vec::with_capacity(clusters.len());
    for (range, m) in clusters.iter().zip(&cross) {
        let q = procrustes(m)?;
        for block in [0, c] {
            let cols = block + range.start..block + range.end;
            let turned = b.rows.columns(cols.start, cols.len()) * &q;
            rows.columns_mut(cols.start, cols.len()).copy_from(&turned);
        }
        turns.push(q);
    }
    Ok(Alignment {
        rows,
        offset,
        clusters,
        turns,
    })
}

/// The offset of two closed contours (module docs): the score Σ_clusters ‖Bᵀ A‖_* at every one
/// of N even offsets by FFT, the tied offsets and the best moved by A's and B's turn
/// symmetries ([`turn_symmetries`]) each refined to the node of B scoring best within one
/// step, and of those the one laying B nearest to A. When A or B is round (the same at every
/// turn), the offset laying B's nodes nearest to A's, the score unused.
fn best_offset(
    a: &Signatures,
    b: &Signatures,
    searched: &[Range<usize>],
) -> Result<f64, MatchError> {
    let steps = a.len().max(b.len());
    let all: Vec<usize> = (0..a.len()).collect();
    let (turns_a, turns_b) = (turn_symmetries(a, steps), turn_symmetries(b, steps));
    if turns_a.len() + 1 == steps || turns_b.len() + 1 == steps {
        // A round shape (a disc) looks the same at every turn, so every offset fits its modes
        // alike but for the pixel grid's small asymmetries, which the score turned the morph
        // by (a disc shrunk by 12°, pressed into a square by up to 42°): the offset is where
        // A's nodes lie nearest B's, node 0 of A on one of B's nodes.
        let nearest = b
            .arc
            .iter()
            .map(|&f| (misfit(a, b, &all, f, true), f))
            .min_by(|p, q| p.0.total_cmp(&q.0));
        return Ok(nearest.map_or(0.0, |(_, f)| f));
    }
    let scores = offset_scores(a, b, searched, steps)?;
    let best_at = (0..steps)
        .max_by(|&p, &q| scores[p].total_cmp(&scores[q]))
        .unwrap_or(0);
    let best = scores[best_at];
    let own = gather(a, searched, &all);
    let direct = |offset: f64| -> Result<f64, MatchError> {
        let cross = cross_correlations(a, b, &own, searched, &all, offset, true);
        cross.iter().map(nuclear_norm).sum()
    };
    // The tied offsets, nearest first at their grid offset: only the nearest few are refined
    // (each refinement evaluates the clusters' cross-correlations directly, O(m c²); a
    // circle's flat score has hundreds of offsets within the tie, which made this search 6 s
    // of the 1000-node matching of circle-to-ellipse). Every offset within the tie competes,
    // not only the score's peaks: the peaks of a nearly flat score (a nearly round shape's)
    // are where the pixel grid's small asymmetries put them, and the upright offset between
    // them was passed over.
    // To them are added the best offset moved by each turn under which A or B looks the same
    // ([`turn_symmetries`]): such a turn changes nothing but which of equally good offsets
    // the score happened to favour.
    let mut tied: Vec<usize> = (0..steps)
        .filter(|&s| scores[s] >= best * (1.0 - OFFSET_TIE))
        .collect();
    tied.extend(turns_a.into_iter().map(|k| (best_at + steps - k) % steps));
    tied.extend(turns_b.into_iter().map(|k| (best_at + k) % steps));
    tied.sort_unstable();
    tied.dedup();
    let mut nearest_first: Vec<(f64, usize)> = tied
        .into_iter()
        .map(|s| (misfit(a, b, &all, s as f64 / steps as f64, true), s))
        .collect();
    nearest_first.sort_by(|p, q| p.0.total_cmp(&q.0));
    let (mut offset, mut nearest) = (0.0, f64::INFINITY);
    for &(_, s) in nearest_first.iter().take(REFINED_OFFSETS) {
        // The nodes of B within one step of the offset, and the offset itself.
        let grid = s as f64 / steps as f64;
        let step = 1.0 / steps as f64;
        let mut refined = (grid, direct(grid)?);
        for &f in &b.arc {
            let d = (f - grid).rem_euclid(1.0);
            if d.min(1.0 - d) <= step {
                let score = direct(f)?;
                if score > refined.1 {
                    refined = (f, score);
                }
            }
        }
        let d = misfit(a, b, &all, refined.0, true);
        if d < nearest {
            (nearest, offset) = (d, refined.0);
        }
    }
    Ok(offset)
}

/// Largest RMS distance (RMS radii) between a contour's nodes turned by 2π δ and the contour
/// δ further along it (δ a fraction of its length) at which it looks the same turned by δ.
/// Measured at 60 nodes: discs traced from pixels are within 0.0021, 0.0095 and 0.0125 at
/// every δ at radii of 60, 30 and 20 px (0.019 at 12 px, too rough a polygon to count as
/// round), a traced square within 1e-5 at its quarter turns; the smooth shapes of the mild
/// synthetic pairs (`synth::PairSpec`) are 0.030 and more off at one node's turn, where a
/// looser test took their real turn for a symmetry.
const LOOKS_THE_SAME: f64 = 0.015;

/// Nodes of a contour the turn test reads at most (every k-th): a turn symmetry is a property
/// of the whole outline, which a hundred nodes show as well as a thousand.
const SYMMETRY_NODES: usize = 128;

/// The grid shifts k (1 ≤ k < `steps`, of a turn by k / `steps` of the contour's length)
/// under which the closed contour of `s` looks the same turned by 2π k / `steps`, either way
/// round ([`LOOKS_THE_SAME`]). The standardised positions are compared, node i turned against
/// the contour interpolated at arc fraction fᵢ + k / `steps`; a turn symmetry carries each
/// point of the outline to one as far along it.
fn turn_symmetries(s: &Signatures, steps: usize) -> Vec<usize> {
    let stride = s.len().div_ceil(SYMMETRY_NODES).max(1);
    let nodes: Vec<usize> = (0..s.len()).step_by(stride).collect();
    let limit = LOOKS_THE_SAME * LOOKS_THE_SAME * nodes.len() as f64;
    (1..steps)
        .filter(|&k| {
            let d = k as f64 / steps as f64;
            let (cos, sin) = ((TAU * d).cos(), (TAU * d).sin());
            [sin, -sin].into_iter().any(|sin| {
                let mut sum = 0.0;
                for &i in &nodes {
                    let (j0, j1, w) = locate(&s.arc, (s.arc[i] + d).rem_euclid(1.0), true);
                    let q = s.positions[j0] * (1.0 - w) + s.positions[j1] * w;
                    let p = s.positions[i];
                    sum += (Point::new(cos * p.x - sin * p.y, sin * p.x + cos * p.y) - q).norm2();
                    if sum > limit {
                        return false;
                    }
                }
                true
            })
        })
        .collect()
}

/// Σ_clusters ‖Bᵀ A‖_* at each offset s / `steps` (s = 0 … steps − 1), both shapes' signatures
/// resampled at `steps` even arc fractions: for a pair of modes (k_B, k_A), the circular
/// cross-correlation Σ_t b_k_B(t + s) a_k_A(t). It is computed as IFFT(FFT(y) · conj FFT(x))
/// at lags 0 … steps − 1, with x = a zero-padded and y = b written twice, both to the power of
/// two L ≥ 2 · steps, so that no lag wraps (rustfft's radix-4 FFT, which takes powers of two).
fn offset_scores(
    a: &Signatures,
    b: &Signatures,
    searched: &[Range<usize>],
    steps: usize,
) -> Result<Vec<f64>, MatchError> {
    let c = a.modes();
    let width = searched.last().map_or(0, |r| r.end);
    let len = (2 * steps).next_power_of_two();
    let forward = Radix4::new(len, FftDirection::Forward);
    let inverse = Radix4::new(len, FftDirection::Inverse);
    // Spectra of each searched mode's two components on the even grid, B's written twice.
    let spectra = |s: &Signatures, copies: usize| -> Vec<Vec<Complex<f64>>> {
        [0, c]
            .into_iter()
            .flat_map(|block| (0..width).map(move |k| block + k))
            .map(|column| {
                let from = s.rows.column(column);
                let mut samples = vec![Complex::new(0.0, 0.0); len];
                for t in 0..steps {
                    let (j0, j1, w) = locate(&s.arc, t as f64 / steps as f64, true);
                    let v = (1.0 - w) * from[j0] + w * from[j1];
                    for copy in 0..copies {
                        samples[copy * steps + t] = Complex::new(v, 0.0);
                    }
                }
                forward.process(&mut samples);
                samples
            })
            .collect()
    };
    let (fa, fb) = (spectra(a, 1), spectra(b, 2));
    // Rescale to the node sums of the direct evaluation: `steps` samples stand for A's m nodes,
    // and rustfft's inverse is not normalised.
    let norm = a.len() as f64 / (steps as f64 * len as f64);
    let mut scores = vec![0.0; steps];
    for range in searched {
        let size = range.len();
        // corr[p * size + q][s] = Σ_t b_(start+p)(t + s) a_(start+q)(t), both halves summed.
        let mut corr = Vec::with_capacity(size * size);
        for p in 0..size {
            for q in 0..size {
                let (kb, ka) = (range.start + p, range.start + q);
                let mut product: Vec<Complex<f64>> = (0..len)
                    .map(|f| {
                        fb[kb][f] * fa[ka][f].conj() + fb[width + kb][f] * fa[width + ka][f].conj()
                    })
                    .collect();
                inverse.process(&mut product);
                corr.push(
                    product[..steps]
                        .iter()
                        .map(|v| v.re * norm)
                        .collect::<Vec<f64>>(),
                );
            }
        }
        // Each offset's score adds its clusters in the same order whichever thread takes it,
        // so the two halves side by side (crate::threads) give the serial loop's scores bit
        // for bit; a lone mode's 1 × 1 norms are not worth a second thread.
        let add = |scores: &mut [f64], first: usize| -> Result<(), MatchError> {
            for (t, score) in scores.iter_mut().enumerate() {
                let m = DMatrix::from_fn(size, size, |p, q| corr[p * size + q][first + t]);
                *score += nuclear_norm(&m)?;
            }
            Ok(())
        };
        if size > 1 {
            let half = steps / 2;
            let (early, late) = scores.split_at_mut(half);
            let (early, late) = crate::threads::join(|| add(early, 0), || add(late, half));
            early?;
            late?;
        } else {
            add(&mut scores, 0)?;
        }
    }
    Ok(scores)
}

/// Runs of consecutive band modes whose ω² stay within `tol` (relative) of the run's first on
/// both shapes, or degenerate ([`super::signature::DEGENERATE`]) on either: one shape's degenerate pair (a circle's)
/// stays whole against the other's split, its basis being arbitrary. Eigenvalues near zero
/// are measured against 1e-9 of the band's largest so that rigid-like modes do not all merge.
pub fn clusters(wa: &[f64], wb: &[f64], tol: f64) -> Vec<Range<usize>> {
    let c = wa.len().min(wb.len());
    let floor = |w: &[f64]| 1e-9 * w.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
    let (fa, fb) = (floor(wa), floor(wb));
    let mut out = Vec::new();
    let mut start = 0;
    while start < c {
        let mut end = start + 1;
        let near = |w: &[f64], floor: f64, end: usize| {
            w[end] - w[start] <= tol * w[start].abs().max(floor)
        };
        // A twin of the mode before it, which the run already holds, joins it.
        while end < c
            && ((near(wa, fa, end) && near(wb, fb, end))
                || twin_of_previous(wa, end)
                || twin_of_previous(wb, end))
        {
            end += 1;
        }
        out.push(start..end);
        start = end;
    }
    out
}

/// The leading clusters holding at most `modes` modes in all (at least the first cluster).
fn leading_clusters(clusters: &[Range<usize>], modes: usize) -> &[Range<usize>] {
    let within = clusters.iter().take_while(|r| r.end <= modes).count();
    &clusters[..within.max(1).min(clusters.len())]
}

/// A's rows at the chosen nodes for the modes of `clusters`: |nodes| × 2·width (width the
/// last cluster's end), tangential columns then normal ones, each mode's column contiguous.
/// It does not depend on the offset, so the search gathers it once.
fn gather(a: &Signatures, clusters: &[Range<usize>], nodes: &[usize]) -> DMatrix<f64> {
    let (c, width) = (a.modes(), clusters.last().map_or(0, |r| r.end));
    DMatrix::from_fn(nodes.len(), 2 * width, |r, column| {
        let block = if column < width { 0 } else { c - width };
        a.rows[(nodes[r], block + column)]
    })
}

/// The two nodes of B around where node i of A lies at `offset`, and the second's weight.
fn place(
    a: &Signatures,
    b: &Signatures,
    i: usize,
    offset: f64,
    closed: bool,
) -> (usize, usize, f64) {
    let f = a.arc[i] + offset;
    locate(&b.arc, if closed { f.rem_euclid(1.0) } else { f }, closed)
}

/// For each cluster, Σ_i b(fᵢ + offset)ᵀ aᵢ over the chosen nodes i of A, where b(f) is B's
/// signature interpolated linearly at arc fraction f and both components (tangential, normal)
/// are summed: a |cluster| × |cluster| matrix, rows B's modes, columns A's. `own` is
/// [`gather`] of the same clusters and nodes.
fn cross_correlations(
    a: &Signatures,
    b: &Signatures,
    own: &DMatrix<f64>,
    clusters: &[Range<usize>],
    nodes: &[usize],
    offset: f64,
    closed: bool,
) -> Vec<DMatrix<f64>> {
    let c = a.modes();
    let width = clusters.last().map_or(0, |r| r.end);
    // B read at A's chosen nodes, laid out as `own`, so that every cluster's sum is one small
    // product of whole columns.
    let places: Vec<(usize, usize, f64)> = nodes
        .iter()
        .map(|&i| place(a, b, i, offset, closed))
        .collect();
    let mut read = DMatrix::zeros(nodes.len(), 2 * width);
    for (half, block) in [0, c].into_iter().enumerate() {
        for k in 0..width {
            let from = b.rows.column(block + k);
            for (r, &(j0, j1, w)) in read.column_mut(half * width + k).iter_mut().zip(&places) {
                *r = (1.0 - w) * from[j0] + w * from[j1];
            }
        }
    }
    clusters
        .iter()
        .map(|range| {
            DMatrix::from_fn(range.len(), range.len(), |p, q| {
                let (kb, ka) = (range.start + p, range.start + q);
                read.column(kb).dot(&own.column(ka))
                    + read.column(width + kb).dot(&own.column(width + ka))
            })
        })
        .collect()
}

/// Mean squared distance Σ_i |a_i − b(f_i + offset)|² / |nodes| of the standardised positions
/// of A's chosen nodes to B's at the arc-length guess (dimensionless).
fn misfit(a: &Signatures, b: &Signatures, nodes: &[usize], offset: f64, closed: bool) -> f64 {
    let mut sum = 0.0;
    for &i in nodes {
        let (j0, j1, w) = place(a, b, i, offset, closed);
        let p = b.positions[j0] * (1.0 - w) + b.positions[j1] * w;
        sum += (a.positions[i] - p).norm2();
    }
    sum / nodes.len().max(1) as f64
}

/// The two nodes of B around arc fraction `f` and the weight of the second.
fn locate(arc: &[f64], f: f64, closed: bool) -> (usize, usize, f64) {
    let n = arc.len();
    let k = arc.partition_point(|&s| s <= f).max(1) - 1;
    let (next, end) = if k + 1 < n {
        (k + 1, arc[k + 1])
    } else if closed {
        (0, 1.0)
    } else {
        return (k, k, 0.0);
    };
    let span = end - arc[k];
    let w = if span > 0.0 {
        ((f - arc[k]) / span).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (k, next, w)
}

/// The SVD of `m`, with U and Vᵀ only when `vectors` (the nuclear norm needs the values alone).
fn svd(
    m: &DMatrix<f64>,
    vectors: bool,
) -> Result<SVD<f64, nalgebra::Dyn, nalgebra::Dyn>, MatchError> {
    SVD::try_new(
        m.clone(),
        vectors,
        vectors,
        f64::EPSILON,
        100 * (m.nrows() + 1),
    )
    .ok_or(MatchError::NoConvergence)
}

/// Σ of singular values: max over orthogonal Q of trace(Qᵀ M).
fn nuclear_norm(m: &DMatrix<f64>) -> Result<f64, MatchError> {
    Ok(match m.nrows() {
        1 => m[(0, 0)].abs(),
        // (σ₁ + σ₂)² = ‖M‖²_F + 2 |det M| for 2 × 2.
        2 => (m.norm_squared() + 2.0 * m.determinant().abs()).sqrt(),
        k if k <= JACOBI_ORDER && m.is_square() => jacobi_nuclear_norm(m)?,
        _ => svd(m, false)?.singular_values.sum(),
    })
}

/// Largest order whose nuclear norm [`jacobi_nuclear_norm`] takes on the stack: the offset
/// search's clusters of degenerate modes are a few modes each (4-7 at 200 nodes).
const JACOBI_ORDER: usize = 8;

/// Sweeps of [`jacobi_nuclear_norm`] at most. It converges quadratically: 2-5 sweeps, the last
/// rotating nothing, for a 200-node morph's norms, and at most 9 on its test's 6000 matrices.
const JACOBI_SWEEPS: usize = 60;

/// Σ σ_i of a square matrix of order at most [`JACOBI_ORDER`] by Hestenes' one-sided Jacobi
/// method: plane rotations of pairs of columns until every pair is orthogonal to rounding,
/// when the columns' lengths are the singular values (to high relative accuracy, Demmel and
/// Veselić 1992). No allocation and about 3k³ flops a sweep, where nalgebra's SVD allocates
/// and bidiagonalises: the offset search takes thousands of these norms a morph.
fn jacobi_nuclear_norm(m: &DMatrix<f64>) -> Result<f64, MatchError> {
    let k = m.nrows();
    // Column-major: a[j] is column j.
    let mut a = [[0.0f64; JACOBI_ORDER]; JACOBI_ORDER];
    for (j, column) in m.column_iter().enumerate() {
        a[j][..k].copy_from_slice(column.as_slice());
    }
    for _ in 0..JACOBI_SWEEPS {
        let mut rotated = false;
        for p in 0..k {
            for q in p + 1..k {
                let (before, from_q) = a.split_at_mut(q);
                let (cp, cq) = (&mut before[p][..k], &mut from_q[0][..k]);
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for (&x, &y) in cp.iter().zip(cq.iter()) {
                    alpha += x * x;
                    beta += y * y;
                    gamma += x * y;
                }
                // Orthogonal to rounding: γ itself is a sum of k products, exact only to about
                // k ε √(αβ) (the test of LAPACK's dgesvj, which takes √k ε).
                if gamma.abs() <= k as f64 * f64::EPSILON * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                // The rotation that makes columns p and q orthogonal: t = tan θ, the root of
                // t² + 2ζt − 1 = 0 of least magnitude.
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for (x, y) in cp.iter_mut().zip(cq.iter_mut()) {
                    (*x, *y) = (c * *x - s * *y, s * *x + c * *y);
                }
            }
        }
        if !rotated {
            return Ok(a[..k]
                .iter()
                .map(|column| column[..k].iter().map(|v| v * v).sum::<f64>().sqrt())
                .sum());
        }
    }
    Err(MatchError::NoConvergence)
}

/// The orthogonal Q maximising trace(Qᵀ M), i.e. minimising ‖A − B Q‖ when M = Bᵀ A.
fn procrustes(m: &DMatrix<f64>) -> Result<DMatrix<f64>, MatchError> {
    if m.nrows() == 1 {
        let sign = if m[(0, 0)] < 0.0 { -1.0 } else { 1.0 };
        return Ok(DMatrix::from_element(1, 1, sign));
    }
    let d = svd(m, true)?;
    match (d.u, d.v_t) {
        (Some(u), Some(v_t)) => Ok(u * v_t),
        _ => Err(MatchError::NoConvergence),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;
    use crate::geometry::Point;
    use crate::matching::criteria;
    use crate::matching::signature::{affinity, Frame};

    /// Smooth, distinct "mode" fields over an irregular contour, with chosen eigenvalues.
    fn shape_and_modes(m: usize) -> (Vec<Point>, Vec<f64>, DMatrix<f64>) {
        let nodes = examples::polar(Point::new(0.0, 0.0), m, |t| {
            1.0 + 0.2 * (2.0 * t).cos() + 0.1 * (3.0 * t + 1.0).sin()
        });
        // Eigenvalues: a degenerate pair (2, 2) among simple ones.
        let w = vec![1.0, 2.0, 2.0, 3.0, 4.5, 6.0];
        let raw = DMatrix::from_fn(2 * m, w.len(), |r, k| {
            let t = std::f64::consts::TAU * (r % m) as f64 / m as f64;
            let f = (k + 1) as f64;
            if r < m {
                (f * t + 0.3 * k as f64).cos() + 0.4 * (t + k as f64).sin()
            } else {
                (f * t).sin() * (1.0 + 0.3 * t.cos()) - 0.2 * k as f64
            }
        });
        // Orthonormal columns, as mass-normalised modes are in the mass inner product: a turn
        // within an eigenspace then keeps every mode's length.
        (nodes, w, raw.qr().q())
    }

    #[test]
    fn clusters_group_near_degenerate_runs_only() {
        let wa = [0.01, 0.011, 1.0, 1.05, 1.3, 2.0, 2.001, 2.002, 4.0];
        let wb = [0.01, 0.0105, 1.0, 1.02, 1.4, 2.0, 2.0, 2.1, 4.0];
        let c = clusters(&wa, &wb, 0.1);
        // 0.011 vs 0.01 is 10 % on A, 5 % on B: joined. 2.1 is within 10 % of 2.0.
        assert_eq!(c, vec![0..2, 2..4, 4..5, 5..8, 8..9]);
        // Without tolerance only B's exact pair (2.0, 2.0) stays together.
        assert_eq!(
            clusters(&wa, &wb, 0.0),
            vec![0..1, 1..2, 2..3, 3..4, 4..5, 5..7, 7..8, 8..9]
        );
        // A circle's exact pair against an ellipse's split by 30 %: still one cluster, the
        // circle's basis in it being arbitrary.
        let circle = [1.0, 3.0, 3.0 * (1.0 + 1e-12), 7.0];
        let ellipse = [1.0, 2.6, 3.4, 7.0];
        assert_eq!(clusters(&circle, &ellipse, 0.1), vec![0..1, 1..3, 3..4]);
    }

    #[test]
    fn undoes_signs_degenerate_rotations_and_renumbering() {
        let m = 40;
        let (nodes, w, phi) = shape_and_modes(m);
        let a = Signatures::new(&nodes, true, &w, &phi, 0..6, Frame::Contour).unwrap();
        // B: the same shape numbered from node 13, mode 0 and 4 flipped, the degenerate pair
        // (modes 1, 2) turned by 50° within its plane.
        let shift = 13;
        let renumber = |v: &DMatrix<f64>| {
            DMatrix::from_fn(2 * m, v.ncols(), |r, k| {
                let (block, i) = (r / m, r % m);
                v[(block * m + (i + shift) % m, k)]
            })
        };
        let mut phi_b = renumber(&phi);
        for k in [0, 4] {
            phi_b.column_mut(k).neg_mut();
        }
        let (s, co) = 50f64.to_radians().sin_cos();
        let (c1, c2) = (phi_b.column(1).clone_owned(), phi_b.column(2).clone_owned());
        phi_b.set_column(1, &(&c1 * co + &c2 * s));
        phi_b.set_column(2, &(&c2 * co - &c1 * s));
        let nodes_b: Vec<Point> = (0..m).map(|i| nodes[(i + shift) % m]).collect();
        let b = Signatures::new(&nodes_b, true, &w, &phi_b, 0..6, Frame::Contour).unwrap();

        let al = align(&a, &b, CLUSTER_TOLERANCE).unwrap();
        assert!(al.clusters.contains(&(1..3)));
        // Node 0 of A is node m − shift of B, at that arc fraction of B.
        assert!((al.offset - b.arc[m - shift]).abs() < 1e-12);
        let z = affinity(&a.rows, &al.rows);
        let truth = |i: usize| (i + m - shift) % m;
        for i in 0..m {
            // Exact data: the aligned signatures (rows of squared length ~6) coincide up to
            // rounding, and Z's |x|² + |y|² − 2 x·y leaves ~1e-15 of that.
            assert!(z[(i, truth(i))] < 1e-12, "{}", z[(i, truth(i))]);
        }
        let pairs = criteria::mutual(&z);
        assert_eq!(pairs.len(), m);
        assert!(pairs.iter().all(|&(i, j)| j == truth(i)));
        // Without the alignment the flipped and turned modes scramble the mutual best.
        let raw = affinity(&a.rows, &b.rows);
        let unaligned = criteria::mutual(&raw);
        let right = unaligned.iter().filter(|&&(i, j)| j == truth(i)).count();
        assert!(right < m / 2, "{right}");
    }

    /// On evenly spaced nodes the FFT's grid is the nodes themselves, so its score at every
    /// offset must be the direct sum over A's nodes at that offset (rounding of an FFT of 36
    /// points on O(1) sums: ~1e-14).
    #[test]
    fn the_fft_scores_every_offset_exactly() {
        let m = 36;
        let nodes = examples::ellipse(Point::new(0.0, 0.0), 1.0, 1.0, 0.0, m);
        let (_, w, phi) = shape_and_modes(m);
        let a = Signatures::new(&nodes, true, &w, &phi, 0..6, Frame::Contour).unwrap();
        let renumbered: Vec<Point> = (0..m).map(|i| nodes[(i + 5) % m]).collect();
        let b = Signatures::new(&renumbered, true, &w, &phi, 0..6, Frame::Contour).unwrap();
        let clusters = clusters(&w, &w, CLUSTER_TOLERANCE);
        assert!(clusters.iter().any(|r| r.len() > 1));
        let scores = offset_scores(&a, &b, &clusters, m).unwrap();
        let all: Vec<usize> = (0..m).collect();
        let own = gather(&a, &clusters, &all);
        for (s, &score) in scores.iter().enumerate() {
            let offset = s as f64 / m as f64;
            let cross = cross_correlations(&a, &b, &own, &clusters, &all, offset, true);
            let direct: f64 = cross.iter().map(|c| nuclear_norm(c).unwrap()).sum();
            assert!(
                (score - direct).abs() < 1e-9 * direct.max(1.0),
                "{s}: {score} {direct}"
            );
        }
    }

    #[test]
    fn the_offset_search_takes_whole_leading_clusters() {
        let c = [0..2, 2..5, 5..9, 9..10];
        assert_eq!(leading_clusters(&c, 5), &c[..2]);
        assert_eq!(leading_clusters(&c, 64), &c[..]);
        // A first cluster larger than the cap is still searched.
        assert_eq!(leading_clusters(&c[2..], 3), &c[2..3]);
    }

    #[test]
    fn the_jacobi_nuclear_norm_agrees_with_the_svd() {
        // Full rank, rank deficient (two equal columns), degenerate (a rotation: every σ = 1)
        // and of mixed scales, orders 3 to 8: the SVD's sum and Jacobi's agree to rounding
        // (1e-13 of the norm; both are backward stable to ~k ε).
        for k in 3..=JACOBI_ORDER {
            let full = DMatrix::from_fn(k, k, |i, j| ((i * 7 + j * 3) as f64 * 0.37).sin());
            let mut deficient = full.clone();
            let first = deficient.column(0).clone_owned();
            deficient.set_column(1, &first);
            let turn = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 0.7);
            let mut rotation = DMatrix::identity(k, k);
            rotation.view_mut((0, 0), (3, 3)).copy_from(turn.matrix());
            let scaled = DMatrix::from_fn(k, k, |i, j| full[(i, j)] * 10f64.powi(j as i32 - 4));
            for m in [full, deficient, rotation, scaled] {
                let s = svd(&m, false).unwrap().singular_values.sum();
                let jacobi = jacobi_nuclear_norm(&m).unwrap();
                assert!((jacobi - s).abs() < 1e-13 * s, "order {k}: {jacobi} {s}");
            }
        }
        assert_eq!(jacobi_nuclear_norm(&DMatrix::zeros(5, 5)).unwrap(), 0.0);
        // Many pseudo-random matrices (a linear congruential generator): every one converges,
        // the random ones and those of the offset search's kind, 2 × 2 blocks of turns of
        // equal scale (a degenerate pair of modes against its twin) and a little noise. With
        // the orthogonality test at ε instead of k ε, rounding in γ kept those rotating.
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for k in 3..=JACOBI_ORDER {
            for trial in 0..1000 {
                let mut m = DMatrix::from_fn(k, k, |_, _| next());
                if trial % 2 == 1 {
                    m *= 0.5;
                    for b in 0..k / 2 {
                        let (angle, scale) = (7.0 * next(), 600.0 + next());
                        let (sin, cos) = angle.sin_cos();
                        let i = 2 * b;
                        m[(i, i)] += scale * cos;
                        m[(i + 1, i + 1)] += scale * cos;
                        m[(i, i + 1)] -= scale * sin;
                        m[(i + 1, i)] += scale * sin;
                    }
                }
                let s = svd(&m, false).unwrap().singular_values.sum();
                let jacobi = jacobi_nuclear_norm(&m).unwrap();
                assert!((jacobi - s).abs() < 1e-13 * s, "order {k}: {jacobi} {s}");
            }
        }
    }

    #[test]
    fn helpers_agree_with_the_svd() {
        let m = DMatrix::from_row_slice(2, 2, &[0.3, -1.2, 0.8, 0.5]);
        let s = svd(&m, true).unwrap().singular_values.sum();
        assert!((nuclear_norm(&m).unwrap() - s).abs() < 1e-12);
        let q = procrustes(&m).unwrap();
        assert!((q.transpose() * &q - DMatrix::identity(2, 2)).abs().max() < 1e-12);
        assert!(((q.transpose() * &m).trace() - s).abs() < 1e-12);
        let flip = procrustes(&DMatrix::from_element(1, 1, -0.2)).unwrap();
        assert_eq!(flip[(0, 0)], -1.0);
        assert_eq!(locate(&[0.0, 0.5], 0.75, true), (1, 0, 0.5));
        assert_eq!(locate(&[0.0, 0.5, 1.0], 1.0, false), (2, 2, 0.0));
    }
}
