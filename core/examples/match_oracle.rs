//! Whether the stretched pairs' correspondence (issue #20) is one that the two outlines alone
//! single out: each pair is registered once from its *true* pairs and once from the default
//! matching's, and the table shows how many pairs are right afterwards and which start ends
//! at the lower registration energy.
//!
//! ```text
//! cargo run --release -p physmorph --example match_oracle > docs/bench/match_oracle.txt
//! ```
//!
//! A registration moves A's nodes by a smooth field until they lie on B's outline, as ICP does
//! with a prior. The field is fitted first to the start's pairs, then [`ROUNDS`] times to the
//! points of B's outline nearest to where A's nodes are. Two fields:
//! - *elastic*: u = Φ q in A's [`BASIS`] lowest modes (rigid ones included), the prior the
//!   strain energy μ Σ (ω_k² / ω_K²) q_k² of eq. 12 (μ = [`STIFFNESS`]);
//! - *smooth*: an affine map plus Gaussian radial functions of width β = [`BETA`] on A's
//!   nodes, the prior λ wᵀ G w of coherent point drift (λ = [`LAMBDA`]). Its energy E is the
//!   squared distances plus that prior, in normalised units.
//!
//! Both shapes are in their normalised frames (method.md §0), B turned back by the turn of the
//! start's pairs. After the registration each node of A is paired with B's node nearest to it.
//! A start that the registration keeps is a fixed point of it; where the wrong start keeps the
//! lower energy, no minimiser of that energy can reach the truth from anywhere.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use physmorph::fem::{Model, ModelParams};
use physmorph::geometry::{normalised, Point, Turn};
use physmorph::matching::{self, placement, MatchParams};
use physmorph::modal::Modes;
use physmorph::stretch::{self, Stretched};

/// A's lowest modes in the elastic field.
const BASIS: usize = 24;
/// Weight of the strain energy (normalised units).
const STIFFNESS: f64 = 0.05;
/// Width of the smooth field's radial functions (RMS radii).
const BETA: f64 = 1.0;
/// Weight of the smooth field's prior.
const LAMBDA: f64 = 0.1;
/// Rounds of nearest points and fit.
const ROUNDS: usize = 20;

type Pairs = Vec<(usize, usize)>;

/// A registration's end: its pairs, the RMS drift of A's moved nodes from where they land (B's
/// node spacings along B) and its energy (smooth field only).
struct End {
    pairs: Pairs,
    drift: f64,
    energy: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let stretched = stretch::stretched_pairs(&[45, 60, 75], 1);
    println!("# cargo run --release -p physmorph --example match_oracle");
    println!("# right %, drift in B's node spacings, E the smooth field's energy (module docs)");
    println!(
        "{:<13} {:>3}  {:>14}  {:>22}  {:>6}  {:>22}",
        "outline", "n", "elastic ← truth", "smooth ← truth", "default", "smooth ← default"
    );
    let mut sums = [0.0; 4];
    let mut lower_wrong = 0;
    for p in &stretched {
        let truth: Pairs = (0..p.a.len())
            .map(|i| {
                (
                    i,
                    (p.landing[i] * p.b.len() as f64).round() as usize % p.b.len(),
                )
            })
            .collect();
        let (sa, sb) = matching::common_sigma(&p.a, &p.b, &ModelParams::default());
        let ma = Modes::of(&Model::build(&p.a, &sa)?)?;
        let mb = Modes::of(&Model::build(&p.b, &sb)?)?;
        let default = matching::match_modes(&p.a, &ma, &p.b, &mb, &MatchParams::default())?.pairs;
        let elastic = register(p, &truth, Field::Elastic(&ma));
        let smooth = register(p, &truth, Field::Smooth);
        let from_default = register(p, &default, Field::Smooth);
        let right = [
            p.score(&elastic.pairs).right,
            p.score(&smooth.pairs).right,
            p.score(&default).right,
            p.score(&from_default.pairs).right,
        ];
        for (sum, r) in sums.iter_mut().zip(right) {
            *sum += r;
        }
        let wrong_lower = from_default.energy < smooth.energy && right[3] < right[1];
        lower_wrong += usize::from(wrong_lower);
        println!(
            "{:<13} {:>3}  {:>4.0} % {:>4.2} sp  {:>4.0} % {:>4.2} sp E {:.4}  {:>4.0} %  {:>4.0} % {:>4.2} sp E {:.4}{}",
            p.name,
            p.b.len(),
            100.0 * right[0],
            elastic.drift,
            100.0 * right[1],
            smooth.drift,
            smooth.energy,
            100.0 * right[2],
            100.0 * right[3],
            from_default.drift,
            from_default.energy,
            if wrong_lower { "  wrong start lower" } else { "" }
        );
    }
    let count = stretched.len() as f64;
    println!(
        "mean               {:>4.1} %           {:>4.1} %                    {:>4.1} %  {:>4.1} %",
        100.0 * sums[0] / count,
        100.0 * sums[1] / count,
        100.0 * sums[2] / count,
        100.0 * sums[3] / count
    );
    println!(
        "{lower_wrong} of {} pairs: the default's start ends less right than the truth's and at a lower energy",
        stretched.len()
    );
    Ok(())
}

/// The field a registration fits.
#[derive(Clone, Copy)]
enum Field<'a> {
    Elastic(&'a Modes),
    Smooth,
}

/// The registration of `p` from `start` (module docs).
fn register(p: &Stretched, start: &Pairs, field: Field<'_>) -> End {
    let (m, n) = (p.a.len(), p.b.len());
    let pa = normalised(&p.a.nodes);
    let turn = placement::turn_of(&p.a.nodes, &p.b.nodes, start);
    let back = Turn {
        cos: turn.cos,
        sin: -turn.sin,
    };
    let pb: Vec<Point> = normalised(&p.b.nodes)
        .iter()
        .map(|&q| back.apply(q))
        .collect();
    let mut targets = pa.clone();
    let mut weight = vec![0.0; m];
    for &(i, j) in start {
        targets[i] = pb[j];
        weight[i] = 1.0;
    }
    let fit = |targets: &[Point], weight: &[f64]| match field {
        Field::Elastic(modes) => (fit_elastic(&pa, targets, weight, modes), 0.0),
        Field::Smooth => fit_smooth(&pa, targets, weight),
    };
    let (mut moved, mut energy) = fit(&targets, &weight);
    let every = vec![1.0; m];
    for _ in 0..ROUNDS {
        let targets: Vec<Point> = moved.iter().map(|&x| nearest_on(&pb, x).0).collect();
        (moved, energy) = fit(&targets, &every);
    }
    let mut drift = 0.0;
    let pairs = (0..m)
        .map(|i| {
            let along = nearest_on(&pb, moved[i]).1;
            let d = (along / n as f64 - p.landing[i]).rem_euclid(1.0);
            drift += (d.min(1.0 - d) * n as f64).powi(2);
            (i, along.round() as usize % n)
        })
        .collect();
    End {
        pairs,
        drift: (drift / m as f64).sqrt(),
        energy,
    }
}

/// q = argmin Σ_i w_i ‖â_i + Φ_i q − t_i‖² + μ Σ_k (ω_k² / ω_K²) q_k²; the moved nodes.
fn fit_elastic(pa: &[Point], t: &[Point], w: &[f64], modes: &Modes) -> Vec<Point> {
    let m = pa.len();
    let k = BASIS.min(modes.len());
    let phi = modes.vectors.columns(0, k);
    let weights = DVector::from_fn(2 * m, |r, _| w[r % m]);
    let d = DVector::from_fn(2 * m, |r, _| {
        let i = r % m;
        if r < m {
            t[i].x - pa[i].x
        } else {
            t[i].y - pa[i].y
        }
    });
    let weighted = DMatrix::from_fn(2 * m, k, |r, c| weights[r] * phi[(r, c)]);
    let mut normal = phi.transpose() * &weighted;
    let top = modes.eigenvalues[k - 1];
    for c in 0..k {
        normal[(c, c)] += STIFFNESS * modes.eigenvalues[c].max(0.0) / top;
    }
    let q = normal
        .cholesky()
        .expect("a positive definite system")
        .solve(&(weighted.transpose() * d));
    let u = phi * q;
    (0..m).map(|i| pa[i] + Point::new(u[i], u[i + m])).collect()
}

/// The weighted affine map of the targets, then the radial weights v of
/// (diag(w) G + λ I) v = diag(w) (t − affine), G_ik = exp(−‖â_i − â_k‖² / 2β²); the moved
/// nodes and the energy Σ w_i ‖moved_i − t_i‖² + λ vᵀ G v.
fn fit_smooth(pa: &[Point], t: &[Point], w: &[f64]) -> (Vec<Point>, f64) {
    let m = pa.len();
    let mut ata = Matrix3::<f64>::zeros();
    let (mut atx, mut aty) = (Vector3::<f64>::zeros(), Vector3::<f64>::zeros());
    for i in 0..m {
        let r = Vector3::new(pa[i].x, pa[i].y, 1.0);
        ata += r * r.transpose() * w[i];
        atx += r * t[i].x * w[i];
        aty += r * t[i].y * w[i];
    }
    let inv = ata.try_inverse().expect("nodes not on one line");
    let (cx, cy) = (inv * atx, inv * aty);
    let affine = |q: Point| {
        Point::new(
            cx[0] * q.x + cx[1] * q.y + cx[2],
            cy[0] * q.x + cy[1] * q.y + cy[2],
        )
    };
    let g = DMatrix::from_fn(m, m, |i, k| {
        (-(pa[i] - pa[k]).norm2() / (2.0 * BETA * BETA)).exp()
    });
    let mut system = DMatrix::from_fn(m, m, |i, k| w[i] * g[(i, k)]);
    for i in 0..m {
        system[(i, i)] += LAMBDA;
    }
    let lu = system.lu();
    let solve = |r: DVector<f64>| lu.solve(&r).expect("a regular system");
    let vx = solve(DVector::from_fn(m, |i, _| {
        w[i] * (t[i].x - affine(pa[i]).x)
    }));
    let vy = solve(DVector::from_fn(m, |i, _| {
        w[i] * (t[i].y - affine(pa[i]).y)
    }));
    let (ux, uy) = (&g * &vx, &g * &vy);
    let moved: Vec<Point> = (0..m)
        .map(|i| affine(pa[i]) + Point::new(ux[i], uy[i]))
        .collect();
    let prior = LAMBDA * (vx.dot(&ux) + vy.dot(&uy));
    let fit: f64 = (0..m).map(|i| w[i] * (moved[i] - t[i]).norm2()).sum();
    (moved, fit + prior)
}

/// The point of the closed polyline `b` nearest to `x`, and where it is along b in node
/// positions (j + s on the segment from node j to j + 1).
fn nearest_on(b: &[Point], x: Point) -> (Point, f64) {
    let n = b.len();
    let mut best = (b[0], 0.0, f64::INFINITY);
    for j in 0..n {
        let (p, r) = (b[j], b[(j + 1) % n]);
        let d = r - p;
        let s = ((x - p).dot(d) / d.norm2().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        let c = p + d * s;
        let e = (x - c).norm2();
        if e < best.2 {
            best = (c, j as f64 + s, e);
        }
    }
    (best.0, best.1)
}
