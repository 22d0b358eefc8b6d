//! Sclaroff's Gaussian isoparametric element (eq. 1-4) and its mass and stiffness matrices in
//! closed form (method.md §1).
//!
//! Every node X_i carries a Gaussian g_i(X) = exp(−|X − X_i|² / (2σ²)) (eq. 1). The matrix
//! G_ij = g_j(X_i) (eq. 3) is symmetric positive definite; with A = G⁻¹ the interpolation
//! functions h_i(X) = Σ_k A_ik g_k(X) (eq. 2) are 1 at node i and 0 at the others, and the
//! displacement of any point of the plane is u(X) = Σ_i h_i(X) u_i, likewise v (eq. 4).
//!
//! G is never inverted blindly: it is factored by Cholesky, its condition number is estimated
//! from G and the factor's inverse by the Lanczos process, and the element is refused when that exceeds
//! [`MAX_CONDITION`]: past
//! it A has too few correct digits to be an interpolant. method.md §1
//! allows a ridge as a fallback; we refuse instead, because a ridge silently breaks
//! h_i(X_j) = δ_ij, and say which parameter to change.
//!
//! The integrals over the infinite plane (unit thickness), with d = X_i − X_j:
//! Γ_ij = ∫ g_i g_j = π σ² exp(−|d|² / (4σ²)),
//! Dxx_ij = ∫ ∂x g_i ∂x g_j = Γ_ij (1/(2σ²) − d_x²/(4σ⁴)), Dyy likewise,
//! Dxy_ij = ∫ ∂x g_i ∂y g_j = −Γ_ij d_x d_y / (4σ⁴) (symmetric, so Dyx = Dxyᵀ = Dxy).
//! They become the interpolation basis' integrals by the congruence X ↦ A X A.

use super::material::Material;
use super::FemError;
use crate::geometry::{Point, Shape};
use crate::linalg::{self, Cholesky};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// Largest condition number of G accepted. A = G⁻¹ carries about 16 − log10(cond) correct
/// digits, so past 1e12 fewer than four remain. M = ρ A Γ A loses digits about twice as fast
/// and may stop being positive definite earlier (from cond ≈ 1e9 in `examples/sigma_survey.rs`),
/// which [`crate::fem::Model::build`] checks separately.
pub const MAX_CONDITION: f64 = 1e12;

/// Sclaroff's isoparametric element over a set of nodes in normalised coordinates.
#[derive(Clone, Debug)]
pub struct Element {
    nodes: Vec<Point>,
    sigma: f64,
    coefficients: DMatrix<f64>,
    condition: f64,
}

/// The gradient integrals of the Gaussians over the plane (method.md §1), each m × m.
#[derive(Clone, Debug)]
pub struct GradientIntegrals {
    /// Dxx_ij = ∫ ∂x g_i ∂x g_j.
    pub xx: DMatrix<f64>,
    /// Dyy_ij = ∫ ∂y g_i ∂y g_j.
    pub yy: DMatrix<f64>,
    /// Dxy_ij = ∫ ∂x g_i ∂y g_j (symmetric).
    pub xy: DMatrix<f64>,
}

impl Element {
    /// The element over `nodes` (normalised coordinates) with Gaussian width `sigma` (same
    /// units). Errors: invalid nodes (fewer than 3, non-finite, coincident; nodes on a line
    /// are accepted, as a straight open curve's),
    /// σ not a positive finite number, or G too ill-conditioned for f64 (σ too large for the
    /// node spacing).
    pub fn new(nodes: &[Point], sigma: f64) -> Result<Element, FemError> {
        Shape::with_closed(nodes.to_vec(), false)?;
        if !(sigma.is_finite() && sigma > 0.0) {
            return Err(FemError::InvalidSigma(sigma));
        }
        let g = gaussian_matrix(nodes, sigma);
        let ill = |condition| FemError::IllConditioned { sigma, condition };
        // A Cholesky factor exists only for a positive definite G: one that fails is
        // ill-conditioned past any bound.
        let coefficients = Cholesky::new(&g).ok_or(ill(f64::INFINITY))?.inverse();
        let condition = largest_eigenvalue(&g) * largest_eigenvalue(&coefficients);
        if !(condition.is_finite() && condition <= MAX_CONDITION) {
            return Err(ill(condition));
        }
        Ok(Element {
            nodes: nodes.to_vec(),
            sigma,
            coefficients,
            condition,
        })
    }

    /// The nodes X_i, normalised coordinates.
    pub fn nodes(&self) -> &[Point] {
        &self.nodes
    }

    /// Number of nodes m.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: an element has at least 3 nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Gaussian width σ (eq. 1), normalised units.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// Condition number λ_max / λ_min of G (2-norm), at most [`MAX_CONDITION`]: estimated as
    /// λ_max(G) · λ_max(G⁻¹) by Lanczos (the private `largest_eigenvalue`).
    pub fn condition_number(&self) -> f64 {
        self.condition
    }

    /// The Gaussian matrix G_ij = g_j(X_i) (eq. 3).
    pub fn gaussian_matrix(&self) -> DMatrix<f64> {
        gaussian_matrix(&self.nodes, self.sigma)
    }

    /// The interpolation coefficients A = G⁻¹ (eq. 2-3), symmetric.
    pub fn coefficients(&self) -> &DMatrix<f64> {
        &self.coefficients
    }

    /// The Gaussians g(X) = (g_1(X), …, g_m(X)) at a point (eq. 1).
    pub fn gaussians(&self, x: Point) -> DVector<f64> {
        let s2 = 2.0 * self.sigma * self.sigma;
        DVector::from_iterator(
            self.nodes.len(),
            self.nodes.iter().map(|&n| (-(x - n).norm2() / s2).exp()),
        )
    }

    /// The interpolation functions h(X) = A g(X) at a point of the plane (eq. 2-4), length m:
    /// the displacement there is Σ_i h_i(X) (u_i, v_i).
    pub fn interpolation(&self, x: Point) -> DVector<f64> {
        &self.coefficients * self.gaussians(x)
    }

    /// h at many points at once: row p is h(`points[p]`)ᵀ (a dense product, much faster than
    /// one [`Element::interpolation`] per point when warping images).
    pub fn interpolation_matrix(&self, points: &[Point]) -> DMatrix<f64> {
        let s2 = 2.0 * self.sigma * self.sigma;
        let g = DMatrix::from_fn(points.len(), self.nodes.len(), |p, k| {
            (-(points[p] - self.nodes[k]).norm2() / s2).exp()
        });
        linalg::product(&g, &self.coefficients)
    }

    /// Γ_ij = ∫ g_i g_j over the plane = π σ² exp(−|X_i − X_j|² / (4σ²)) (method.md §1).
    pub fn overlap(&self) -> DMatrix<f64> {
        let mut gamma = DMatrix::zeros(self.len(), self.len());
        self.each_pair(|i, j, d| {
            let g = self.gamma(d);
            gamma[(i, j)] = g;
            gamma[(j, i)] = g;
        });
        gamma
    }

    /// The gradient integrals Dxx, Dyy, Dxy over the plane (method.md §1).
    pub fn gradient_integrals(&self) -> GradientIntegrals {
        let s2 = self.sigma * self.sigma;
        let s4 = s2 * s2;
        let m = self.len();
        let mut d = GradientIntegrals {
            xx: DMatrix::zeros(m, m),
            yy: DMatrix::zeros(m, m),
            xy: DMatrix::zeros(m, m),
        };
        // Γ_ij once for all three (exp was a tenth of a 1000-node model's build).
        self.each_pair(|i, j, x| {
            let g = self.gamma(x);
            for (to, v) in [
                (&mut d.xx, g * (0.5 / s2 - x.x * x.x / (4.0 * s4))),
                (&mut d.yy, g * (0.5 / s2 - x.y * x.y / (4.0 * s4))),
                (&mut d.xy, -g * x.x * x.y / (4.0 * s4)),
            ] {
                to[(i, j)] = v;
                to[(j, i)] = v;
            }
        });
        d
    }

    /// Γ for the difference `d` = X_i − X_j (see [`Element::overlap`]).
    fn gamma(&self, d: Point) -> f64 {
        let s2 = self.sigma * self.sigma;
        PI * s2 * (-d.norm2() / (4.0 * s2)).exp()
    }

    /// Calls `f(i, j, X_i − X_j)` for every pair i ≥ j. Every integral here is even in
    /// X_i − X_j (X_j − X_i is its exact negation, and each formula takes squares or the
    /// product of both components), so (j, i) takes the value of (i, j) bit for bit.
    fn each_pair(&self, mut f: impl FnMut(usize, usize, Point)) {
        let n = &self.nodes;
        for j in 0..n.len() {
            for i in j..n.len() {
                f(i, j, n[i] - n[j]);
            }
        }
    }

    /// Mass matrix M = [[ρ A Γ A, 0], [0, ρ A Γ A]] (2m × 2m, layout [u…, v…]; method.md §1),
    /// for density ρ per unit area of the (unit-thickness) plate.
    pub fn mass(&self, density: f64) -> DMatrix<f64> {
        let muu = linalg::congruence(&self.coefficients, &self.overlap()) * density;
        let m = self.len();
        let mut mass = DMatrix::zeros(2 * m, 2 * m);
        mass.view_mut((0, 0), (m, m)).copy_from(&muu);
        mass.view_mut((m, m), (m, m)).copy_from(&muu);
        mass
    }

    /// Stiffness matrix of a plane-stress isotropic plate of unit thickness (method.md §1),
    /// 2m × 2m, layout [u…, v…]:
    /// K_uu = A (C11 Dxx + C33 Dyy) A, K_vv = A (C22 Dyy + C33 Dxx) A,
    /// K_uv = A (C12 Dxy + C33 Dyx) A = K_vuᵀ.
    pub fn stiffness(&self, material: &Material) -> DMatrix<f64> {
        let c = material.plane_stress();
        let d = self.gradient_integrals();
        let a = &self.coefficients;
        let (pxx, pyy) = (linalg::congruence(a, &d.xx), linalg::congruence(a, &d.yy));
        // Dyx = Dxyᵀ = Dxy, so K_uv = (C12 + C33) A Dxy A, itself symmetric.
        let kuv = linalg::congruence(a, &d.xy) * (c.c12 + c.c33);
        let m = self.len();
        let mut k = DMatrix::zeros(2 * m, 2 * m);
        // Written into K's blocks directly, without an m × m temporary per term.
        for j in 0..m {
            for i in 0..m {
                let (xx, yy) = (pxx[(i, j)], pyy[(i, j)]);
                k[(i, j)] = xx * c.c11 + yy * c.c33;
                k[(m + i, m + j)] = yy * c.c11 + xx * c.c33;
            }
        }
        k.view_mut((0, m), (m, m)).copy_from(&kuv);
        k.view_mut((m, 0), (m, m)).copy_from(&kuv);
        k
    }
}

/// Lanczos steps of [`largest_eigenvalue`] at most.
const LANCZOS_STEPS: usize = 40;

/// Relative change of the largest Ritz value from one Lanczos step to the next below which
/// [`largest_eigenvalue`] stops: the estimate only judges G against [`MAX_CONDITION`] and is
/// reported to a few digits, and a change this small is within a few thousand ulps.
const LANCZOS_SETTLED: f64 = 1e-12;

/// The largest eigenvalue of a symmetric positive definite matrix by the Lanczos process from
/// a deterministic start, with full reorthogonalisation: the largest Ritz value, a lower bound
/// that converges much faster than power iteration's (Kaniel-Paige), after at most
/// [`LANCZOS_STEPS`] steps, or once it changes by less than [`LANCZOS_SETTLED`] from one step
/// to the next; in O(steps · m²) where the eigenvalues themselves cost O(m³). The element's
/// condition number needs it only to judge G against [`MAX_CONDITION`]. On bench_eigen's
/// 200-node pair it stops after 23-25 steps on G and 10-11 on G⁻¹; at 1000 nodes G takes all
/// 40 and G⁻¹ 17-18.
///
/// A near-double top eigenvalue (a circle's or an ellipse's) can show its second copy only
/// after the first has settled: the estimate then stops low by the pair's gap, 1e-8 relative
/// on a 200-node ellipse's G⁻¹.
fn largest_eigenvalue(a: &DMatrix<f64>) -> f64 {
    let n = a.nrows();
    let steps = LANCZOS_STEPS.min(n);
    // Not orthogonal to the top eigenvector: irregular entries, all positive (G's top
    // eigenvector is positive by Perron-Frobenius).
    let start = DVector::from_fn(n, |i, _| 1.0 + 0.5 * ((i as f64 * 0.754_877).fract() - 0.5));
    let mut basis: Vec<DVector<f64>> = vec![start.normalize()];
    let (mut alpha, mut beta) = (Vec::new(), Vec::new());
    let mut ritz = f64::NEG_INFINITY;
    for k in 0..steps {
        let mut w = linalg::apply(a, &basis[k]);
        alpha.push(basis[k].dot(&w));
        let before = ritz;
        ritz = largest_tridiagonal_eigenvalue(&alpha, &beta);
        if (ritz - before).abs() <= LANCZOS_SETTLED * ritz.abs() {
            break;
        }
        // Full reorthogonalisation against the whole basis (twice is enough, Kahan).
        for _ in 0..2 {
            for q in &basis {
                let c = q.dot(&w);
                w.axpy(-c, q, 1.0);
            }
        }
        let b = w.norm();
        if !b.is_finite() || b <= 1e-14 * alpha[k].abs() || k + 1 == steps {
            break;
        }
        beta.push(b);
        basis.push(w / b);
    }
    ritz
}

/// The largest eigenvalue of the symmetric tridiagonal matrix of diagonal `alpha` (k > 0
/// entries) and off-diagonal `beta` (k − 1), by bisection on Sturm counts (as LAPACK's
/// dstebz): the negative pivots of the LDLᵀ factors of T − x I count the eigenvalues below x.
/// Halved from [largest diagonal entry, Gershgorin's bound] down to a few ulps, O(k) a halving.
fn largest_tridiagonal_eigenvalue(alpha: &[f64], beta: &[f64]) -> f64 {
    let k = alpha.len();
    let off = |i: usize| beta.get(i).map_or(0.0, |b| b.abs());
    let mut lo = alpha.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut hi = (0..k)
        .map(|i| alpha[i] + off(i) + i.checked_sub(1).map_or(0.0, off))
        .fold(f64::NEG_INFINITY, f64::max);
    let all_below = |x: f64| {
        let mut d = 1.0;
        (0..k).all(|i| {
            let b2 = i.checked_sub(1).map_or(0.0, |j| beta[j] * beta[j]);
            d = alpha[i] - x - b2 / d;
            if d == 0.0 {
                // A zero pivot, nudged as dstebz does so that the next one is defined.
                d = -f64::EPSILON * (x.abs() + f64::MIN_POSITIVE);
            }
            d < 0.0
        })
    };
    while hi - lo > 4.0 * f64::EPSILON * hi.abs() {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if all_below(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

fn gaussian_matrix(nodes: &[Point], sigma: f64) -> DMatrix<f64> {
    let s2 = 2.0 * sigma * sigma;
    let m = nodes.len();
    let mut g = DMatrix::zeros(m, m);
    // One exp per pair: |X_i − X_j|² and |X_j − X_i|² are the same bits (see each_pair).
    for j in 0..m {
        for i in j..m {
            let v = (-(nodes[i] - nodes[j]).norm2() / s2).exp();
            g[(i, j)] = v;
            g[(j, i)] = v;
        }
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::ShapeError;

    #[test]
    fn the_condition_estimate_agrees_with_the_eigenvalues() {
        // Against the ratio of G's extreme eigenvalues from a full symmetric eigensolve, on
        // irregular and symmetric contours (a circle's eigenvalues come in pairs) and σ from
        // the node spacing to four times it (condition 1e1 to 1e11).
        let circle = |m: usize| -> Vec<Point> {
            (0..m)
                .map(|i| {
                    let t = std::f64::consts::TAU * i as f64 / m as f64;
                    Point::new(t.cos(), t.sin())
                })
                .collect()
        };
        let mut worst: f64 = 0.0;
        for nodes in [blob(12), blob(60), blob(200), circle(40), circle(150)] {
            for factor in [1.0, 2.0, 4.0] {
                let sigma = factor * spacing(&nodes);
                let Ok(e) = Element::new(&nodes, sigma) else {
                    continue;
                };
                let ev = linalg::symmetric_eigenvalues(&e.gaussian_matrix()).unwrap();
                let exact = ev[ev.len() - 1] / ev[0];
                let error = (e.condition_number() / exact - 1.0).abs();
                worst = worst.max(error);
            }
        }
        // Measured 6.6e-9 at worst: the Lanczos steps converge on both ends (power iteration,
        // tried first, was 1 % off after 60 products where G's two smallest are close).
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn the_tridiagonal_bisection_finds_the_largest_eigenvalue() {
        // Against nalgebra's symmetric eigensolver on tridiagonals of 1 to 40 rows with
        // irregular entries of both signs, zero couplings (a split matrix) and a repeated top.
        for k in 1..=40usize {
            for kind in 0..3 {
                let alpha: Vec<f64> = (0..k)
                    .map(|i| match kind {
                        2 => 1.0,
                        _ => ((i as f64 * 0.618_034).fract() - 0.3) * 10.0,
                    })
                    .collect();
                let beta: Vec<f64> = (0..k.saturating_sub(1))
                    .map(|i| match kind {
                        1 if i % 3 == 0 => 0.0,
                        2 => 0.0,
                        _ => ((i as f64 * 0.414_214).fract() - 0.5) * 4.0,
                    })
                    .collect();
                let t = DMatrix::from_fn(k, k, |i, j| match i.abs_diff(j) {
                    0 => alpha[i],
                    1 => beta[i.min(j)],
                    _ => 0.0,
                });
                let exact = t.symmetric_eigenvalues().max();
                let found = largest_tridiagonal_eigenvalue(&alpha, &beta);
                // Both are backward stable: a few ulps of the matrix's norm apart.
                let scale = t.iter().fold(1.0f64, |s, v| s.max(v.abs()));
                assert!(
                    (found - exact).abs() <= 1e-13 * scale,
                    "k {k} kind {kind}: {found} vs {exact}"
                );
            }
        }
    }

    /// An irregular closed contour of `m` nodes around the origin, RMS radius ≈ 1.
    fn blob(m: usize) -> Vec<Point> {
        (0..m)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / m as f64;
                let r = 1.0 + 0.25 * (3.0 * t).cos() + 0.1 * (5.0 * t + 0.3).sin();
                Point::new(1.3 * r * t.cos(), r * t.sin())
            })
            .collect()
    }

    fn spacing(nodes: &[Point]) -> f64 {
        let m = nodes.len();
        (0..m)
            .map(|i| nodes[i].distance(nodes[(i + 1) % m]))
            .sum::<f64>()
            / m as f64
    }

    /// A uniform grid covering every node's Gaussian to ±8σ (beyond which g_i g_j <
    /// e^-64 relative), spacing σ/3. For Gaussian integrands the trapezoidal rule converges
    /// spectrally: the aliasing error is about exp(−π²σ²/h²) = exp(−9π²) ≈ 1e-39, so the
    /// sums are exact to rounding (≈ 1e-14 relative over ~1e4 terms).
    fn grid(nodes: &[Point], sigma: f64) -> (Vec<Point>, f64) {
        let h = sigma / 3.0;
        let pad = 8.0 * sigma;
        let (mut lo, mut hi) = (nodes[0], nodes[0]);
        for p in nodes {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        let nx = ((hi.x - lo.x + 2.0 * pad) / h).ceil() as usize + 1;
        let ny = ((hi.y - lo.y + 2.0 * pad) / h).ceil() as usize + 1;
        let mut pts = Vec::with_capacity(nx * ny);
        for a in 0..nx {
            for b in 0..ny {
                pts.push(Point::new(
                    lo.x - pad + a as f64 * h,
                    lo.y - pad + b as f64 * h,
                ));
            }
        }
        (pts, h * h)
    }

    fn rel_err(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
        (a - b).amax() / b.amax()
    }

    #[test]
    fn the_mirrored_integrals_are_their_formulas_at_every_entry_bit_for_bit() {
        // Each (j, i) is copied from (i, j): exactly what the closed form gives at (j, i),
        // so M and K are those of filling every entry by its formula.
        let nodes = blob(37);
        let e = Element::new(&nodes, spacing(&nodes)).unwrap();
        let (s2, s4) = (e.sigma * e.sigma, e.sigma.powi(4));
        let every = |f: &dyn Fn(Point) -> f64| {
            DMatrix::from_fn(nodes.len(), nodes.len(), |i, j| f(nodes[i] - nodes[j]))
        };
        let gamma = |d: Point| PI * s2 * (-d.norm2() / (4.0 * s2)).exp();
        let d = e.gradient_integrals();
        assert_eq!(e.overlap(), every(&gamma));
        assert_eq!(
            d.xx,
            every(&|d| gamma(d) * (0.5 / s2 - d.x * d.x / (4.0 * s4)))
        );
        assert_eq!(
            d.yy,
            every(&|d| gamma(d) * (0.5 / s2 - d.y * d.y / (4.0 * s4)))
        );
        assert_eq!(d.xy, every(&|d| -gamma(d) * d.x * d.y / (4.0 * s4)));
    }

    #[test]
    fn closed_forms_agree_with_quadrature() {
        // Few irregular nodes within ~3σ of each other, so every entry is significant.
        let nodes = [
            Point::new(0.0, 0.0),
            Point::new(0.31, 0.12),
            Point::new(-0.22, 0.40),
            Point::new(0.45, -0.37),
            Point::new(-0.5, -0.2),
            Point::new(0.1, 0.7),
        ];
        let sigma = 0.3;
        let e = Element::new(&nodes, sigma).unwrap();
        let (pts, w) = grid(&nodes, sigma);
        let m = nodes.len();
        let (mut gamma, mut dxx, mut dyy, mut dxy) = (
            DMatrix::zeros(m, m),
            DMatrix::zeros(m, m),
            DMatrix::zeros(m, m),
            DMatrix::zeros(m, m),
        );
        for &p in &pts {
            let g = e.gaussians(p);
            let gx = DVector::from_fn(m, |k, _| -(p.x - nodes[k].x) / (sigma * sigma) * g[k]);
            let gy = DVector::from_fn(m, |k, _| -(p.y - nodes[k].y) / (sigma * sigma) * g[k]);
            gamma += &g * g.transpose() * w;
            dxx += &gx * gx.transpose() * w;
            dyy += &gy * gy.transpose() * w;
            dxy += &gx * gy.transpose() * w;
        }
        let d = e.gradient_integrals();
        assert!(rel_err(&e.overlap(), &gamma) < 1e-8);
        assert!(rel_err(&d.xx, &dxx) < 1e-8);
        assert!(rel_err(&d.yy, &dyy) < 1e-8);
        assert!(rel_err(&d.xy, &dxy) < 1e-8);
    }

    #[test]
    fn mass_and_strain_energy_agree_with_quadrature() {
        // Checks the assembly (layout [u…, v…], placement of C11/C12/C33) through the
        // energies UᵀMU = ρ∫|u|² and UᵀKU = ∫ εᵀ C ε of an arbitrary displacement field.
        let nodes = blob(12);
        let sigma = spacing(&nodes);
        let e = Element::new(&nodes, sigma).unwrap();
        let mat = Material::custom(3.0, 0.3, 2.0).unwrap();
        let c = mat.plane_stress();
        let m = nodes.len();
        let u = DVector::from_fn(2 * m, |i, _| (1.7 * i as f64).sin() + 0.2);
        let (cu, cv) = (
            e.coefficients() * u.rows(0, m),
            e.coefficients() * u.rows(m, m),
        );
        let (pts, w) = grid(&nodes, sigma);
        let (mut kinetic, mut strain) = (0.0, 0.0);
        let s2 = sigma * sigma;
        for &p in &pts {
            let g = e.gaussians(p);
            let (mut uu, mut vv, mut ux, mut uy, mut vx, mut vy) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            for k in 0..m {
                let (dx, dy) = (
                    -(p.x - nodes[k].x) / s2 * g[k],
                    -(p.y - nodes[k].y) / s2 * g[k],
                );
                uu += cu[k] * g[k];
                vv += cv[k] * g[k];
                ux += cu[k] * dx;
                uy += cu[k] * dy;
                vx += cv[k] * dx;
                vy += cv[k] * dy;
            }
            kinetic += (uu * uu + vv * vv) * w;
            let gxy = uy + vx;
            strain += (c.c11 * (ux * ux + vy * vy) + 2.0 * c.c12 * ux * vy + c.c33 * gxy * gxy) * w;
        }
        let mu = (u.transpose() * e.mass(mat.density) * &u)[0];
        let ku = (u.transpose() * e.stiffness(&mat) * &u)[0];
        // A = G⁻¹ (cond ≈ 1e2 here) costs a few digits; 1e-8 leaves ample room.
        assert!((mu - mat.density * kinetic).abs() < 1e-8 * mu.abs());
        assert!((ku - strain).abs() < 1e-8 * ku.abs());
    }

    #[test]
    fn interpolation_is_one_at_its_node_and_zero_at_the_others() {
        let nodes = blob(40);
        let e = Element::new(&nodes, spacing(&nodes)).unwrap();
        // Rounding in A = G⁻¹ is amplified by cond(G) (reported, ≈ 1e2 here): 1e-10 is safe.
        assert!(e.condition_number() < 1e4);
        for (j, &x) in nodes.iter().enumerate() {
            let h = e.interpolation(x);
            for i in 0..nodes.len() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((h[i] - want).abs() < 1e-10, "h_{i}(X_{j}) = {}", h[i]);
            }
        }
        let pts = [nodes[3], Point::new(0.1, -0.2), Point::new(3.0, 3.0)];
        let hm = e.interpolation_matrix(&pts);
        for (p, &x) in pts.iter().enumerate() {
            let h = e.interpolation(x);
            assert!((hm.row(p).transpose() - h).amax() < 1e-12);
        }
    }

    #[test]
    fn mass_is_spd_and_stiffness_is_psd() {
        let nodes = blob(50);
        let e = Element::new(&nodes, spacing(&nodes)).unwrap();
        let mass = e.mass(1.5);
        let k = e.stiffness(&Material::default().normalized());
        assert_eq!(mass, mass.transpose());
        assert_eq!(k, k.transpose());
        assert!(Cholesky::new(&mass).is_some());
        let mass_ev = linalg::symmetric_eigenvalues(&mass).unwrap();
        assert!(mass_ev[0] > 0.0);
        // K is PSD in exact arithmetic; rounding may leave eigenvalues of order ε‖K‖·cond(G)
        // on either side of zero.
        let k_ev = linalg::symmetric_eigenvalues(&k).unwrap();
        let top = k_ev[k_ev.len() - 1];
        assert!(k_ev[0] > -1e-10 * top, "{} vs {}", k_ev[0], top);
        // Off-diagonal mass blocks are exactly zero (method.md §1).
        let m = nodes.len();
        assert_eq!(mass.view((0, m), (m, m)).amax(), 0.0);
    }

    #[test]
    fn invalid_input_is_an_error() {
        let nodes = blob(10);
        assert!(matches!(
            Element::new(&nodes[..2], 0.1),
            Err(FemError::Shape(ShapeError::TooFewNodes(2)))
        ));
        let mut dup = nodes.clone();
        dup[4] = dup[1];
        assert!(matches!(
            Element::new(&dup, 0.1),
            Err(FemError::Shape(ShapeError::Duplicate { .. }))
        ));
        let mut nan = nodes.clone();
        nan[0].x = f64::INFINITY;
        assert!(matches!(
            Element::new(&nan, 0.1),
            Err(FemError::Shape(ShapeError::NonFinite { .. }))
        ));
        for s in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                Element::new(&nodes, s),
                Err(FemError::InvalidSigma(_))
            ));
        }
    }

    #[test]
    fn sigma_too_large_for_the_spacing_is_refused_naming_sigma() {
        let nodes = blob(60);
        let s = spacing(&nodes);
        let err = Element::new(&nodes, 8.0 * s).unwrap_err();
        match &err {
            FemError::IllConditioned { sigma, condition } => {
                assert_eq!(*sigma, 8.0 * s);
                assert!(*condition > MAX_CONDITION);
            }
            other => panic!("unexpected {other:?}"),
        }
        assert!(err.to_string().contains("sigma"));
    }
}
