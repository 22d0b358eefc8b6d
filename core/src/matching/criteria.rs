//! The ways of reading pairs off the affinity matrix Z (m × n, eq. 9; small is similar): the
//! paper's mutual best, a globally optimal one-to-one assignment, an order-preserving cyclic
//! assignment of every node of the smaller shape, and an order-preserving cyclic alignment that
//! may leave nodes of either shape out (method.md §3).

use super::{MatchError, Matches, Method};
use nalgebra::DMatrix;
use pathfinding::kuhn_munkres::kuhn_munkres_min;
use pathfinding::matrix::Matrix;

/// Pairs read off `z` by `method`, each with its cost Z_ij. `closed` tells whether both shapes
/// are closed contours (the ordered criterion then wraps around).
pub fn assign(z: &DMatrix<f64>, method: Method, closed: bool) -> Result<Matches, MatchError> {
    if z.nrows() == 0 || z.ncols() == 0 {
        return Err(MatchError::EmptyAffinity);
    }
    if z.iter().any(|v| !v.is_finite()) {
        return Err(MatchError::NonFiniteAffinity);
    }
    let pairs = match method {
        Method::Paper | Method::Mutual => mutual(z),
        Method::Optimal => optimal(z)?,
        Method::Ordered => ordered(z, closed),
        Method::Sequence => sequence(z, closed),
    };
    let scored = pairs.into_iter().map(|(i, j)| (i, j, z[(i, j)])).collect();
    Matches::computed(method.name(), scored, z.nrows(), z.ncols())
}

/// The paper's criterion (§3): (i, j) match when Z_ij is the smallest of its row and of its
/// column. Ties go to the lowest index.
pub fn mutual(z: &DMatrix<f64>) -> Vec<(usize, usize)> {
    let argmin = |values: &mut dyn Iterator<Item = f64>| {
        values
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |best, (k, v)| {
                    if v < best.1 {
                        (k, v)
                    } else {
                        best
                    }
                },
            )
            .0
    };
    let row_best: Vec<usize> = (0..z.nrows())
        .map(|i| argmin(&mut z.row(i).iter().copied()))
        .collect();
    let col_best: Vec<usize> = (0..z.ncols())
        .map(|j| argmin(&mut z.column(j).iter().copied()))
        .collect();
    (0..z.nrows())
        .filter(|&i| col_best[row_best[i]] == i)
        .map(|i| (i, row_best[i]))
        .collect()
}

/// Resolution of the integer costs handed to the assignment solver: Z is scaled so that its
/// largest entry becomes this. 2⁴⁰ keeps ~12 significant digits per entry while sums over
/// thousands of rows stay far below i64::MAX.
const INTEGER_SCALE: f64 = (1u64 << 40) as f64;

/// One-to-one assignment of min(m, n) pairs minimising Σ Z_ij (Kuhn–Munkres, O(max(m,n)³)).
/// The `pathfinding` solver works on integers; Z is scaled to 2⁴⁰ first.
pub fn optimal(z: &DMatrix<f64>) -> Result<Vec<(usize, usize)>, MatchError> {
    let transpose = z.nrows() > z.ncols();
    let (rows, cols) = if transpose {
        (z.ncols(), z.nrows())
    } else {
        (z.nrows(), z.ncols())
    };
    let largest = z.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
    let scale = if largest > 0.0 {
        INTEGER_SCALE / largest
    } else {
        1.0
    };
    let entry = |r: usize, c: usize| {
        let v = if transpose { z[(c, r)] } else { z[(r, c)] };
        (v * scale).round() as i64
    };
    let data: Vec<i64> = (0..rows)
        .flat_map(|r| (0..cols).map(move |c| (r, c)))
        .map(|(r, c)| entry(r, c))
        .collect();
    let weights = Matrix::from_vec(rows, cols, data).map_err(|_| MatchError::EmptyAffinity)?;
    let (_, assignment) = kuhn_munkres_min(&weights);
    Ok(assignment
        .into_iter()
        .enumerate()
        .map(|(r, c)| if transpose { (c, r) } else { (r, c) })
        .collect())
}

/// Order-preserving assignment: every node of the smaller shape is matched, the partners keep
/// the contour order, and the surplus nodes of the larger shape are skipped where that costs
/// least. For closed contours the numbering of the larger shape may start anywhere (every
/// cyclic offset is tried); both are counter-clockwise (method.md §0), so no reversal. With
/// m = n this is the best cyclic shift of the numbering.
///
/// For a start s, rows i = 0..k of the smaller side take columns s + i + dᵢ with
/// 0 = d₀ ≤ d₁ ≤ … ≤ d_max = (larger − smaller): a DP over (i, dᵢ) with a running minimum,
/// O(k · (d_max + 1)) per start.
pub fn ordered(z: &DMatrix<f64>, closed: bool) -> Vec<(usize, usize)> {
    let transpose = z.nrows() > z.ncols();
    let (k, l) = if transpose {
        (z.ncols(), z.nrows())
    } else {
        (z.nrows(), z.ncols())
    };
    let cost = |r: usize, c: usize| if transpose { z[(c, r)] } else { z[(r, c)] };
    let slack = l - k;
    let starts = if closed { l } else { 1 };
    let mut best: Option<(f64, Vec<usize>)> = None;
    // For open contours the first row may also skip: d₀ ranges over 0..=slack.
    let first_free = !closed;
    let width = slack + 1;
    let mut acc = vec![0.0; k * width];
    let mut from = vec![0usize; k * width];
    for s in 0..starts {
        for (d, slot) in acc.iter_mut().take(width).enumerate() {
            *slot = if d == 0 || first_free {
                cost(0, (s + d) % l)
            } else {
                f64::INFINITY
            };
        }
        for i in 1..k {
            let (mut run, mut arg) = (f64::INFINITY, 0);
            for d in 0..width {
                let prev = acc[(i - 1) * width + d];
                if prev < run {
                    run = prev;
                    arg = d;
                }
                acc[i * width + d] = run + cost(i, (s + i + d) % l);
                from[i * width + d] = arg;
            }
        }
        let last = (k - 1) * width;
        let (d_end, total) = (0..width).fold((0, f64::INFINITY), |b, d| {
            if acc[last + d] < b.1 {
                (d, acc[last + d])
            } else {
                b
            }
        });
        if best.as_ref().is_none_or(|b| total < b.0) {
            let mut cols = vec![0; k];
            let mut d = d_end;
            for i in (0..k).rev() {
                cols[i] = (s + i + d) % l;
                if i > 0 {
                    d = from[i * width + d];
                }
            }
            best = Some((total, cols));
        }
    }
    let cols = best.map(|b| b.1).unwrap_or_default();
    cols.into_iter()
        .enumerate()
        .map(|(r, c)| if transpose { (c, r) } else { (r, c) })
        .collect()
}

/// Cost of leaving a node out of the `sequence` alignment, relative to the mean of Z: a pair
/// is kept where it costs less than leaving both its nodes out, 2 × GAP × mean. Measured by
/// `core/examples/match_survey.rs` (docs/bench/match_survey.txt; right % of matched % on the
/// stretched pairs, fold-free morphs of the 12 different-object pairs) at the context weight of
/// [`super::CONTEXT_WEIGHT`]: 75.1 % of 87.1 % and 11 at 0.25, 75.4 % of 89.0 % and 11 at 0.3,
/// 75.2 % of 90.2 % and 10 at 0.35, 75.5 % of 90.9 % and 8 at 0.5, 73.2 % of 91.2 % and 3 at 1.2:
/// a pair kept against the odds is what folds a morph between different objects.
pub const GAP: f64 = 0.3;

/// The gap is at least this share of the mean row minimum of Z: where Z is nearly flat (a
/// circle, whose nodes all have the same shape context) 2 × GAP × mean falls below most pairs'
/// cost and almost nothing is matched (at GAP 0.25 without it, one survey pair kept 0 pairs).
pub const LEAST_GAP: f64 = 0.6;

/// Extra cost, in gaps, of a node that [`sequence`] leaves out alone rather than beside one
/// of the other shape's: between two consecutive pairs a run of a nodes of A and b of B left
/// out costs (a + b + BALANCE |a − b|) gaps. An unbalanced run is where a morph goes wrong:
/// B's nodes left out opposite none of A's are a stretch of B's outline that no node of A is
/// pulled onto, so the morph ends on a chord across it (a T's foot cut off, an E's arms), and
/// A's left out opposite none of B's are pulled onto one edge of B and pile up there.
/// Measured on the different-object survey's 56 pairs (`examples/different_objects_survey.rs`)
/// at 60 / 120 nodes, with the approach criterion on every node (method.md §6): B's node
/// farthest from the last state's outline is over a tenth of B's RMS radius away on 25 / 19
/// pairs at 0, 14 / 11 at 0.25, 11 / 5 at 0.5 and 4 / 1 at 1, and the last state has edges
/// under a fifth of B's spacing on 28 / 44 pairs at 0 and 1 / 2 at 1; the stretched pairs of
/// `examples/match_survey.rs` are right on 75.3 %, 75.3 %, 74.8 % and 74.4 % of their pairs.
pub const BALANCE: f64 = 1.0;

/// Candidate starts of the cyclic alignment: the best few cyclic shifts of the even diagonal,
/// each tried with its neighbours within [`START_WINDOW`] of B's nodes.
const STARTS: usize = 3;
/// Half-width of the window of starts around each candidate, as a share of B's nodes: an
/// uneven stretch moves the best cut by a few per cent of the contour.
const START_WINDOW: f64 = 0.05;

/// Order-preserving alignment of the two contours (Needleman–Wunsch on Z): pairs (i, j) in
/// increasing order of both, each node in at most one pair, every node left out costing a gap
/// of max([`GAP`] × mean Z, [`LEAST_GAP`] × mean row minimum of Z), and (1 + [`BALANCE`])
/// gaps when no node of the other shape is left out beside it, and the total of the pairs' Z
/// and the gaps least. Unlike [`ordered`],
/// nodes of either shape may be left out, so a stretch of B with more nodes than the same stretch
/// of A (an uneven deformation, a different sampling) skips nodes where it has them. For closed
/// contours B's numbering may start anywhere: the starts tried are those around the best cyclic
/// shifts of the even diagonal Σ_i Z(i, ⌊i n / m⌋ + s), O(m n) each.
pub fn sequence(z: &DMatrix<f64>, closed: bool) -> Vec<(usize, usize)> {
    let (m, n) = z.shape();
    let starts: Vec<usize> = if !closed {
        vec![0]
    } else if m.max(n) > COARSE {
        // The best start on every k-th node first, then its neighbourhood in full: the full
        // alignment at every candidate start was three quarters of the matching's time at
        // 1000 nodes (303 starts of O(m n) each).
        let (coarse, _, rn) = subsample(z, COARSE);
        let (_, _, s) = best_alignment(&coarse, &candidate_starts(&coarse));
        let (centre, reach) = (s * rn, 2 * rn);
        (0..=2 * reach)
            .map(|d| (centre + n + d - reach) % n)
            .collect()
    } else {
        candidate_starts(z)
    };
    let (_, mut pairs, _) = best_alignment(z, &starts);
    pairs.sort_unstable();
    pairs
}

/// Largest node count of either shape at which [`sequence`] tries its candidate starts on
/// every node; above it they are tried on every k-th node of both ([`subsample`]) and only
/// the neighbourhood of the coarse winner, ± 2 k nodes, in full. Below it nothing changes (the
/// surveys' 60 and 120 nodes).
pub const COARSE: usize = 128;

/// Every k_A-th row and k_B-th column of `z`, k = ⌈nodes / `most`⌉ on each side, with the two
/// strides: the cost between every k-th node of A and of B.
pub fn subsample(z: &DMatrix<f64>, most: usize) -> (DMatrix<f64>, usize, usize) {
    let (m, n) = z.shape();
    let (rm, rn) = (m.div_ceil(most.max(1)), n.div_ceil(most.max(1)));
    let coarse = DMatrix::from_fn(m.div_ceil(rm), n.div_ceil(rn), |i, j| z[(i * rm, j * rn)]);
    (coarse, rm, rn)
}

/// The starts of [`sequence`]'s doc: the [`STARTS`] best cyclic shifts of the even diagonal,
/// each with its neighbours within [`START_WINDOW`].
fn candidate_starts(z: &DMatrix<f64>) -> Vec<usize> {
    let (m, n) = z.shape();
    let diagonal: Vec<f64> = (0..n)
        .map(|s| (0..m).map(|i| z[(i, (i * n / m + s) % n)]).sum())
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&p, &q| diagonal[p].total_cmp(&diagonal[q]));
    let reach = (START_WINDOW * n as f64).ceil() as usize;
    let mut starts = Vec::new();
    for &centre in order.iter().take(STARTS) {
        for d in 0..=2 * reach {
            let s = (centre + n + d - reach) % n;
            if !starts.contains(&s) {
                starts.push(s);
            }
        }
    }
    starts
}

/// An alignment: its cost, its pairs and its start on B.
type Alignment = (f64, Vec<(usize, usize)>, usize);

/// The least-cost alignment of `z` over `starts` (its gap from `z` itself, [`sequence`]'s
/// doc).
fn best_alignment(z: &DMatrix<f64>, starts: &[usize]) -> Alignment {
    let (m, n) = z.shape();
    let mean = z.iter().sum::<f64>() / (m * n) as f64;
    let least = z.row_iter().map(|r| r.min()).sum::<f64>() / m as f64;
    let gap = (GAP * mean).max(LEAST_GAP * least).max(f64::MIN_POSITIVE);
    // Zᵀ, so that the alignments read each row of Z as one contiguous run.
    let rows = z.transpose();
    // The first least cost in the order of `starts`; the two halves of `starts` side by side
    // (crate::threads), the later half's best taken only when strictly less, pick the very
    // alignment the serial scan picks.
    let first_least = |starts: &[usize]| {
        let mut best: Option<Alignment> = None;
        for &s in starts {
            let (total, pairs) = align_from(&rows, s, gap);
            if best.as_ref().is_none_or(|b| total < b.0) {
                best = Some((total, pairs, s));
            }
        }
        best
    };
    let (early, late) = starts.split_at(starts.len() / 2);
    let best = match crate::threads::join(|| first_least(early), || first_least(late)) {
        (Some(e), Some(l)) => Some(if l.0 < e.0 { l } else { e }),
        (e, l) => e.or(l),
    };
    best.unwrap_or((0.0, Vec::new(), 0))
}

/// The least-cost alignment of A's nodes 0…m−1 with B's nodes s, s + 1, … (cyclically), and
/// its cost; `rows` is Zᵀ (n × m).
fn align_from(rows: &DMatrix<f64>, s: usize, gap: f64) -> (f64, Vec<(usize, usize)>) {
    let (n, m) = rows.shape();
    let width = n + 1;
    // acc[i * width + j]: least cost of aligning A's first i nodes with B's first j (from s);
    // step: 0 pair, 1 A left out, 2 B left out, 3 both left out.
    let mut acc = vec![0.0; (m + 1) * width];
    let mut step = vec![0u8; (m + 1) * width];
    // A node left out beside one of the other shape's (step 3, both left out) costs a gap;
    // one left out alone costs (1 + BALANCE) gaps.
    let (both, one) = (2.0 * gap, gap * (1.0 + BALANCE));
    for j in 1..=n {
        acc[j] = j as f64 * one;
        step[j] = 2;
    }
    for i in 1..=m {
        // Z's row i − 1 from B's node s on, wrapping: column j − 1 of it is B's (s + j − 1) % n,
        // read as two plain runs, and the rows of `acc` as slices rather than indexed per cell.
        let row = &rows.as_slice()[(i - 1) * n..i * n];
        let (above, here) = acc.split_at_mut(i * width);
        let above = &above[(i - 1) * width..];
        let here = &mut here[..width];
        let how = &mut step[i * width..(i + 1) * width];
        here[0] = i as f64 * one;
        how[0] = 1;
        let mut left = here[0];
        for (before, part) in [(0, &row[s..]), (n - s, &row[..s])] {
            for (k, &z) in part.iter().enumerate() {
                let j = before + k + 1;
                let pair = above[j - 1] + z;
                let skip_a = above[j] + one;
                let skip_b = left + one;
                // The pair when it is at most both skips, else the lesser skip, A's on a tie.
                let (mut skip, mut skipped) = if skip_a <= skip_b {
                    (skip_a, 1)
                } else {
                    (skip_b, 2)
                };
                if above[j - 1] + both < skip {
                    (skip, skipped) = (above[j - 1] + both, 3);
                }
                let (cost, way) = if pair <= skip {
                    (pair, 0)
                } else {
                    (skip, skipped)
                };
                here[j] = cost;
                how[j] = way;
                left = cost;
            }
        }
    }
    let mut pairs = Vec::new();
    let (mut i, mut j) = (m, n);
    while i > 0 || j > 0 {
        match step[i * width + j] {
            0 => {
                pairs.push((i - 1, (s + j - 1) % n));
                i -= 1;
                j -= 1;
            }
            1 => i -= 1,
            2 => j -= 1,
            _ => {
                i -= 1;
                j -= 1;
            }
        }
    }
    (acc[m * width + n], pairs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Z for a hidden correspondence: small along `truth`, growing with the cyclic distance.
    fn planted(m: usize, n: usize, truth: &dyn Fn(usize) -> usize) -> DMatrix<f64> {
        DMatrix::from_fn(m, n, |i, j| {
            let d = (j + n - truth(i)) % n;
            let d = d.min(n - d) as f64;
            d * d + 0.01 * ((i * 7 + j * 3) % 5) as f64
        })
    }

    fn brute_force_min(z: &DMatrix<f64>) -> f64 {
        fn go(z: &DMatrix<f64>, i: usize, used: &mut Vec<bool>) -> f64 {
            if i == z.nrows() {
                return 0.0;
            }
            let mut best = f64::INFINITY;
            for j in 0..z.ncols() {
                if !used[j] {
                    used[j] = true;
                    best = best.min(z[(i, j)] + go(z, i + 1, used));
                    used[j] = false;
                }
            }
            best
        }
        go(z, 0, &mut vec![false; z.ncols()])
    }

    #[test]
    fn every_criterion_recovers_a_planted_shift() {
        let z = planted(12, 12, &|i| (i + 5) % 12);
        for method in [Method::Mutual, Method::Optimal, Method::Ordered] {
            let m = assign(&z, method, true).unwrap();
            assert_eq!(m.method, method.name());
            assert_eq!(m.pairs.len(), 12, "{method:?}");
            assert!(m.pairs.iter().all(|&(i, j)| j == (i + 5) % 12));
            assert!(m.unmatched_a.is_empty() && m.unmatched_b.is_empty());
            assert_eq!(m.costs.len(), 12);
            assert!(m
                .costs
                .iter()
                .zip(&m.pairs)
                .all(|(&c, &(i, j))| c == z[(i, j)]));
        }
    }

    #[test]
    fn sequence_follows_a_planted_correspondence_across_the_numbering_s_wrap() {
        // B's numbering starts 5 nodes later, so the alignment wraps from B's last node to its
        // first; A of 12 nodes spread over B's 15, so three of B's are left out.
        for (m, n) in [(12, 12), (12, 15)] {
            let truth = |i: usize| (5 + i * n / m) % n;
            let pairs = sequence(&planted(m, n, &truth), true);
            assert_eq!(pairs, (0..m).map(|i| (i, truth(i))).collect::<Vec<_>>());
        }
        // Open contours do not wrap.
        let open = sequence(&planted(6, 6, &|i| i), false);
        assert_eq!(open, (0..6).map(|i| (i, i)).collect::<Vec<_>>());
    }

    /// The cost [`sequence`]'s doc gives an alignment `pairs` (increasing) of m and n nodes:
    /// the pairs' Z, and each run of a of A's and b of B's nodes left out between two pairs
    /// (or before the first, after the last) (a + b + BALANCE |a − b|) gaps.
    fn documented_cost(z: &DMatrix<f64>, pairs: &[(usize, usize)], gap: f64) -> f64 {
        let (m, n) = z.shape();
        let mut ends = vec![(-1i64, -1i64)];
        ends.extend(pairs.iter().map(|&(i, j)| (i as i64, j as i64)));
        ends.push((m as i64, n as i64));
        let runs: f64 = ends
            .windows(2)
            .map(|w| {
                let (a, b) = ((w[1].0 - w[0].0 - 1) as f64, (w[1].1 - w[0].1 - 1) as f64);
                a + b + BALANCE * (a - b).abs()
            })
            .sum();
        pairs.iter().map(|&(i, j)| z[(i, j)]).sum::<f64>() + runs * gap
    }

    #[test]
    fn the_alignment_is_the_least_of_the_documented_cost_over_every_alignment() {
        // Every order-keeping set of pairs of 5 × 6 nodes (from B's first node on), costed as
        // the doc says, against the dynamic programme's least cost and its own pairs' cost.
        fn every(
            i: usize,
            j: usize,
            m: usize,
            n: usize,
            so_far: &mut Vec<(usize, usize)>,
            out: &mut Vec<Vec<(usize, usize)>>,
        ) {
            out.push(so_far.clone());
            for a in i..m {
                for b in j..n {
                    so_far.push((a, b));
                    every(a + 1, b + 1, m, n, so_far, out);
                    so_far.pop();
                }
            }
        }
        let (m, n) = (5, 6);
        let mut all = Vec::new();
        every(0, 0, m, n, &mut Vec::new(), &mut all);
        for seed in 0..20u64 {
            let z = DMatrix::from_fn(m, n, |i, j| {
                let h = (i as u64 * 31 + j as u64 * 17 + seed * 101) % 23;
                h as f64 / 23.0
            });
            let gap = 0.15 + 0.02 * seed as f64;
            let least = all
                .iter()
                .map(|p| documented_cost(&z, p, gap))
                .fold(f64::INFINITY, f64::min);
            let (cost, mut pairs) = align_from(&z.transpose(), 0, gap);
            pairs.sort_unstable();
            // Sums of a dozen terms in another order: equal to a few ulps.
            assert!(
                (cost - least).abs() < 1e-12,
                "seed {seed}: {cost} vs {least}"
            );
            assert!(
                (documented_cost(&z, &pairs, gap) - least).abs() < 1e-12,
                "seed {seed}"
            );
        }
    }

    #[test]
    fn the_best_alignment_is_the_first_least_in_the_order_of_the_starts() {
        // Z of period n / 2 along B: the alignments from s and s + n / 2 read the same costs
        // and tie bit for bit. Whichever half of the starts each lies in (the halves run side
        // by side with the feature `threads`), the first in the list wins, as in a serial scan.
        let (m, n) = (10, 12);
        let z = DMatrix::from_fn(m, n, |i, j| {
            let d = (j + n - i % (n / 2)) % (n / 2);
            (d * d) as f64 + 0.3 * ((i * 5 + j) % 3) as f64
        });
        let serial = |starts: &[usize]| {
            let mean = z.iter().sum::<f64>() / (m * n) as f64;
            let least = z.row_iter().map(|r| r.min()).sum::<f64>() / m as f64;
            let gap = (GAP * mean).max(LEAST_GAP * least).max(f64::MIN_POSITIVE);
            let rows = z.transpose();
            let totals: Vec<f64> = starts
                .iter()
                .map(|&s| align_from(&rows, s, gap).0)
                .collect();
            let least = totals.iter().copied().fold(f64::INFINITY, f64::min);
            starts[totals.iter().position(|&t| t == least).unwrap()]
        };
        for starts in [
            vec![1, 7],
            vec![7, 1],
            vec![3, 9, 4, 10, 0],
            vec![10, 4, 2, 8, 11, 5],
            (0..n).collect(),
            (0..n).rev().collect(),
        ] {
            let (_, _, s) = best_alignment(&z, &starts);
            assert_eq!(s, serial(&starts), "{starts:?}");
        }
        let rows = z.transpose();
        assert_eq!(align_from(&rows, 1, 1.0).0, align_from(&rows, 7, 1.0).0);
    }

    #[test]
    fn mutual_leaves_contested_nodes_unmatched() {
        // Rows 0 and 1 both prefer column 0; only row 0 is column 0's best.
        let z = DMatrix::from_row_slice(3, 3, &[0.0, 5.0, 5.0, 1.0, 2.0, 5.0, 5.0, 5.0, 0.0]);
        assert_eq!(mutual(&z), vec![(0, 0), (2, 2)]);
        let m = assign(&z, Method::Mutual, true).unwrap();
        assert_eq!(m.unmatched_a, vec![1]);
        assert_eq!(m.unmatched_b, vec![1]);
    }

    #[test]
    fn optimal_is_the_minimum_cost_assignment() {
        for (m, n) in [(6, 6), (5, 7), (7, 5)] {
            let z = DMatrix::from_fn(m, n, |i, j| (((i * 31 + j * 17) % 11) as f64).sqrt());
            let pairs = optimal(&z).unwrap();
            assert_eq!(pairs.len(), m.min(n));
            let total: f64 = pairs.iter().map(|&(i, j)| z[(i, j)]).sum();
            let best = if m <= n {
                brute_force_min(&z)
            } else {
                brute_force_min(&z.transpose())
            };
            // The integer scaling rounds each entry to 2⁻⁴⁰ of the largest.
            assert!((total - best).abs() < 1e-9, "{m}x{n}: {total} vs {best}");
        }
    }

    #[test]
    fn ordered_keeps_the_order_and_matches_the_smaller_shape() {
        // A of 8 nodes into B of 11: truth spreads A evenly over B, starting at 4.
        let truth = |i: usize| (4 + (i * 11) / 8) % 11;
        let z = planted(8, 11, &truth);
        let pairs = ordered(&z, true);
        assert_eq!(pairs.len(), 8);
        assert!(pairs.iter().all(|&(i, j)| j == truth(i)), "{pairs:?}");
        // Cyclically increasing, winding once.
        let steps: usize = (0..8)
            .map(|i| (pairs[(i + 1) % 8].1 + 11 - pairs[i].1) % 11)
            .sum();
        assert_eq!(steps, 11);
        // Transposed: B's 8 nodes into A's 11.
        let zt = z.transpose();
        let back = ordered(&zt, true);
        assert_eq!(back.len(), 8);
        assert!(back.iter().all(|&(i, j)| i == truth(j)));
        // It is the cheapest order-preserving choice: brute force over starts and skips for a
        // small case.
        let small = DMatrix::from_fn(4, 6, |i, j| (((i * 5 + j * 7) % 9) as f64) + 0.1 * j as f64);
        let got: f64 = ordered(&small, true)
            .iter()
            .map(|&(i, j)| small[(i, j)])
            .sum();
        let mut best = f64::INFINITY;
        for s in 0..6 {
            for mask in 0u32..(1 << 5) {
                // choose 3 more columns among the 5 after s, in order
                if mask.count_ones() != 3 {
                    continue;
                }
                let cols: Vec<usize> = std::iter::once(s)
                    .chain(
                        (1..6)
                            .filter(|b| mask & (1 << (b - 1)) != 0)
                            .map(|b| (s + b) % 6),
                    )
                    .collect();
                let c: f64 = cols.iter().enumerate().map(|(i, &j)| small[(i, j)]).sum();
                best = best.min(c);
            }
        }
        assert!((got - best).abs() < 1e-12, "{got} vs {best}");
    }

    #[test]
    fn ordered_open_contours_do_not_wrap() {
        let z = planted(5, 5, &|i| (i + 2) % 5);
        let pairs = ordered(&z, false);
        // Without wrapping the only order-preserving map of 5 onto 5 is the identity.
        assert_eq!(pairs, (0..5).map(|i| (i, i)).collect::<Vec<_>>());
    }

    #[test]
    fn rejects_unusable_affinities() {
        let mut z = DMatrix::from_element(3, 3, 1.0);
        z[(1, 1)] = f64::NAN;
        assert_eq!(
            assign(&z, Method::Optimal, true),
            Err(MatchError::NonFiniteAffinity)
        );
        assert_eq!(
            assign(&DMatrix::zeros(0, 3), Method::Mutual, true),
            Err(MatchError::EmptyAffinity)
        );
    }
}
