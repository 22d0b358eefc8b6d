//! Refining a colour pick's region by a graph cut (issue #21), GrabCut-style (Rother,
//! Kolmogorov and Blake 2004; Boykov and Jolly 2001): see pick.rs for where it runs and
//! method.md §10 for what it measures.

use super::maxflow::FlowGraph;
use super::pick::neighbours;

/// Components of each Gaussian mixture.
const COMPONENTS: usize = 5;
/// Added to every covariance's diagonal, ΔE²: JPEG and sensor noise of about 1 ΔE, and a
/// floor that keeps a component of identical colours (flat synthetic pictures) invertible.
const COVARIANCE_FLOOR: f64 = 1.0;

/// Fewest colours a mixture is fitted to: 5 components of 10 parameters each (weight, mean,
/// covariance); below that (tiny images, a region of a few pixels) the flood is kept as it is.
const MIN_SAMPLES: usize = 50;

/// Most colours a mixture is fitted to (more are strided down to about this many).
const FIT_SAMPLES: usize = 20_000;

/// A Gaussian in L\*a\*b\*: weight, mean, inverse covariance, and −log of its normalisation
/// (½ log det Σ − log weight, the constant (3/2) log 2π dropped).
#[derive(Clone, Debug)]
struct Gaussian {
    mean: [f64; 3],
    inverse: [[f64; 3]; 3],
    offset: f64,
}

/// A Gaussian mixture model of colours.
#[derive(Clone, Debug)]
pub(crate) struct Mixture {
    parts: Vec<Gaussian>,
}

impl Mixture {
    /// Fit `COMPONENTS` Gaussians to `colours` (not empty) by k-means (Lloyd's, started from
    /// colours evenly spaced in the order of L\*, so deterministic), then one Gaussian per
    /// cluster.
    pub(crate) fn fit(colours: &[[f32; 3]]) -> Mixture {
        // At most FIT_SAMPLES colours, evenly strided: as good a fit, at a fraction of the cost.
        let step = colours.len().div_ceil(FIT_SAMPLES).max(1);
        let mut sorted: Vec<[f64; 3]> = colours
            .iter()
            .step_by(step)
            .map(|c| c.map(f64::from))
            .collect();
        sorted.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let k = COMPONENTS.min(sorted.len()).max(1);
        let mut centres: Vec<[f64; 3]> = (0..k)
            .map(|i| sorted[((2 * i + 1) * sorted.len()) / (2 * k)])
            .collect();
        let mut label = vec![0usize; sorted.len()];
        for _ in 0..8 {
            for (c, l) in sorted.iter().zip(label.iter_mut()) {
                *l = nearest(&centres, c);
            }
            let mut sum = vec![[0.0f64; 4]; k];
            for (c, &l) in sorted.iter().zip(&label) {
                for d in 0..3 {
                    sum[l][d] += c[d];
                }
                sum[l][3] += 1.0;
            }
            for (centre, s) in centres.iter_mut().zip(&sum) {
                if s[3] > 0.0 {
                    *centre = [s[0] / s[3], s[1] / s[3], s[2] / s[3]];
                }
            }
        }
        let n = sorted.len() as f64;
        let parts = (0..k)
            .filter_map(|j| {
                let members: Vec<&[f64; 3]> = sorted
                    .iter()
                    .zip(&label)
                    .filter(|(_, &l)| l == j)
                    .map(|(c, _)| c)
                    .collect();
                if members.is_empty() {
                    return None;
                }
                let m = members.len() as f64;
                let mut mean = [0.0; 3];
                for c in &members {
                    for d in 0..3 {
                        mean[d] += c[d] / m;
                    }
                }
                let mut cov = [[0.0; 3]; 3];
                for c in &members {
                    for a in 0..3 {
                        for b in 0..3 {
                            cov[a][b] += (c[a] - mean[a]) * (c[b] - mean[b]) / m;
                        }
                    }
                }
                for (d, row) in cov.iter_mut().enumerate() {
                    row[d] += COVARIANCE_FLOOR;
                }
                let (inverse, det) = invert(&cov);
                Some(Gaussian {
                    mean,
                    inverse,
                    offset: 0.5 * det.ln() - (m / n).ln(),
                })
            })
            .collect();
        Mixture { parts }
    }

    /// −log of the mixture's density at `c` (up to the constant (3/2) log 2π).
    pub(crate) fn cost(&self, c: [f32; 3]) -> f64 {
        let c = c.map(f64::from);
        // log-sum-exp of the components' log densities.
        let mut logs = [f64::NEG_INFINITY; COMPONENTS];
        for (l, g) in logs.iter_mut().zip(&self.parts) {
            *l = {
                let d = [c[0] - g.mean[0], c[1] - g.mean[1], c[2] - g.mean[2]];
                let mut q = 0.0;
                for a in 0..3 {
                    for b in 0..3 {
                        q += d[a] * g.inverse[a][b] * d[b];
                    }
                }
                -0.5 * q - g.offset
            };
        }
        let top = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        -(top + logs.iter().map(|l| (l - top).exp()).sum::<f64>().ln())
    }
}

fn nearest(centres: &[[f64; 3]], c: &[f64; 3]) -> usize {
    let mut best = (f64::INFINITY, 0);
    for (j, m) in centres.iter().enumerate() {
        let d = (c[0] - m[0]).powi(2) + (c[1] - m[1]).powi(2) + (c[2] - m[2]).powi(2);
        if d < best.0 {
            best = (d, j);
        }
    }
    best.1
}

/// Inverse and determinant of a symmetric positive definite 3 × 3 matrix.
fn invert(m: &[[f64; 3]; 3]) -> ([[f64; 3]; 3], f64) {
    let m = nalgebra::Matrix3::from_fn(|a, b| m[a][b]);
    // The floor added to the diagonal keeps the covariance invertible.
    let inv = m.try_inverse().unwrap_or_else(nalgebra::Matrix3::identity);
    (
        std::array::from_fn(|a| std::array::from_fn(|b| inv[(a, b)])),
        m.determinant(),
    )
}

/// Settings of the refinement.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Settings {
    /// Half-width of the band where the cut may move the boundary, in pixels.
    pub band: u32,
    /// Width of the ring outside the region whose colours are the background's, in pixels.
    pub ring: u32,
    /// Weight γ of the contrast term (GrabCut's 50).
    pub gamma: f64,
    /// Rounds of re-fitting the models to the cut and cutting again.
    pub rounds: usize,
}

/// The settings a pick uses (method.md §10: measured on the two photographs of
/// scripts/pick_photos.py, where half-widths of 10-20 px and γ of 25-100 score within a few
/// per cent of each other).
pub(crate) const SETTINGS: Settings = Settings {
    band: 15,
    ring: 20,
    gamma: 50.0,
    rounds: 4,
};

/// Distance in pixels (chessboard, 8-connected steps) of every pixel from the set `from`
/// (0 on it), capped at `cap`.
fn distance(w: usize, h: usize, from: &[bool], cap: u32) -> Vec<u32> {
    let mut d: Vec<u32> = from.iter().map(|&f| if f { 0 } else { cap }).collect();
    let mut queue: Vec<usize> = (0..w * h).filter(|&i| from[i]).collect();
    let mut q = 0;
    while q < queue.len() {
        let i = queue[q];
        q += 1;
        if d[i] + 1 >= cap {
            continue;
        }
        for n in neighbours(w, h, i, true) {
            if d[n] > d[i] + 1 {
                d[n] = d[i] + 1;
                queue.push(n);
            }
        }
    }
    d
}

/// Refine `region` (the flood's mask, holes filled) on the colours `lab` of a w × h image: the
/// pixels within `band` px of its boundary are relabelled by a minimum cut of
/// Σ_p D(p) + Σ_{p~q} γ/|p−q| exp(−β ‖c_p − c_q‖²) [labels differ], D the −log density of the
/// pixel's colour under the object's or the background's Gaussian mixture, fitted to the
/// region and to a ring of `ring` px around it, and refitted to each cut. Pixels with `fixed`
/// set stay on the object. Returns the new region (not yet hole-filled), or `None` when there
/// is too little of either side to fit a model to.
pub(crate) fn refine(
    w: usize,
    h: usize,
    lab: &[[f32; 3]],
    region: &[bool],
    fixed: &[bool],
    s: &Settings,
) -> Option<Vec<bool>> {
    let outside: Vec<bool> = region.iter().map(|&r| !r).collect();
    let from_out = distance(w, h, &outside, s.band.max(s.ring) + 2);
    let from_in = distance(w, h, region, s.band.max(s.ring) + 2);
    // Band: within `band` of the boundary on either side (distances count from the nearest
    // pixel of the other side, so a boundary pixel is at 1).
    let in_band: Vec<bool> = (0..w * h)
        .map(|i| !fixed[i] && if region[i] { from_out[i] } else { from_in[i] } <= s.band)
        .collect();
    let mut label = region.to_vec();
    // β from the mean squared colour difference of neighbours in the band (GrabCut).
    const STEPS: [(i64, i64, f64); 4] = [
        (1, 0, 1.0),
        (0, 1, 1.0),
        (1, 1, std::f64::consts::FRAC_1_SQRT_2),
        (-1, 1, std::f64::consts::FRAC_1_SQRT_2),
    ];
    // The neighbours of pixel i one step along each of STEPS (sign 1) or against it (−1), with
    // the step's length factor: each pair of neighbours is met once going forward.
    let pairs = |i: usize, sign: i64| {
        let (x, y) = ((i % w) as i64, (i / w) as i64);
        STEPS.iter().filter_map(move |&(dx, dy, f)| {
            let (nx, ny) = (x + sign * dx, y + sign * dy);
            (nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64)
                .then(|| (ny as usize * w + nx as usize, f))
        })
    };
    let sq =
        |a: [f32; 3], b: [f32; 3]| -> f64 { (0..3).map(|k| f64::from(a[k] - b[k]).powi(2)).sum() };
    let (mut sum, mut count) = (0.0, 0.0);
    for i in (0..w * h).filter(|&i| in_band[i]) {
        for (n, _) in pairs(i, 1) {
            sum += sq(lab[i], lab[n]);
            count += 1.0;
        }
    }
    if count == 0.0 {
        return None;
    }
    let beta = if sum > 0.0 { count / (2.0 * sum) } else { 0.0 };
    // Node numbers of the band's pixels.
    let mut node = vec![usize::MAX; w * h];
    let mut band_pixels = Vec::new();
    for i in (0..w * h).filter(|&i| in_band[i]) {
        node[i] = band_pixels.len();
        band_pixels.push(i);
    }
    // The contrast term's links, (band node, neighbour, weight): the colours alone set them, so
    // they are weighed once for every round. Forward to every neighbour, and back to the
    // neighbours outside the band (above and to the left), which no forward step reaches.
    let links: Vec<(usize, usize, f64)> = band_pixels
        .iter()
        .enumerate()
        .flat_map(|(k, &i)| {
            pairs(i, 1)
                .chain(pairs(i, -1).filter(|&(n, _)| !in_band[n]))
                .map(move |(n, f)| (k, n, s.gamma * f * (-beta * sq(lab[i], lab[n])).exp()))
        })
        .collect();
    for _ in 0..s.rounds {
        let fg: Vec<[f32; 3]> = (0..w * h).filter(|&i| label[i]).map(|i| lab[i]).collect();
        let bg: Vec<[f32; 3]> = (0..w * h)
            .filter(|&i| !label[i] && from_in[i] <= s.ring)
            .map(|i| lab[i])
            .collect();
        if fg.len() < MIN_SAMPLES || bg.len() < MIN_SAMPLES {
            return None;
        }
        let (object, ground) = (Mixture::fit(&fg), Mixture::fit(&bg));
        let mut g = FlowGraph::new(band_pixels.len());
        for (k, &i) in band_pixels.iter().enumerate() {
            // From the source: paid when p is cut to the background; to the sink: paid when p
            // stays on the object.
            g.terminal(k, ground.cost(lab[i]), object.cost(lab[i]));
        }
        for &(k, n, weight) in &links {
            if in_band[n] {
                g.add(k, node[n], weight, weight);
            } else if label[n] {
                g.terminal(k, weight, 0.0);
            } else {
                g.terminal(k, 0.0, weight);
            }
        }
        let (_, side) = g.max_flow();
        let mut changed = 0;
        for (k, &i) in band_pixels.iter().enumerate() {
            if label[i] != side[k] {
                label[i] = side[k];
                changed += 1;
            }
        }
        // Settled: refitting to a cut that moved a pixel in a thousand of the band would
        // change the models by about as little.
        if changed * 1000 <= band_pixels.len() {
            break;
        }
    }
    Some(label)
}
