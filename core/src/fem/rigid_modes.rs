//! Exact rigid-body modes: the stiffness projected off the nodal rigid motions (method.md §1,
//! issue #19).
//!
//! On the infinite plane Sclaroff's element does not leave a uniform translation strain-free
//! (method.md §1): the Gaussians of the interpolation do not sum to one away from the nodes,
//! so K gives the two nodal translations and the rotation an ω² of about 70 % of that of the
//! first deformation mode. A shape that only moves then pays strain energy, K resists the
//! move, and the "rigid" modes skipped by the matching are not the rigid ones.
//!
//! [`RigidModes::Exact`] removes that: with R the 2m × 3 matrix of the nodal rigid motions
//! (x translation, y translation, the infinitesimal rotation (−y, x) about the centroid, in
//! the layout [u…, v…]) and
//!
//! ```text
//! P = I − R (Rᵀ M R)⁻¹ Rᵀ M        (the M-orthogonal projector off span R)
//! K ← Pᵀ K P
//! ```
//!
//! K then is symmetric, positive semi-definite, and K R = 0 exactly: the lowest three modes
//! have ω² = 0 (to rounding) and are rigid motions, the energy (eq. 23-26) of any rigid motion
//! is 0, and on every displacement M-orthogonal to the rigid motions (P u = u) the strain
//! energy is the element's own, uᵀ K u. The deformation modes are the element's restricted to
//! that complement. [`RigidModes::Element`] keeps the element's K as the paper builds it.

use nalgebra::{DMatrix, Matrix3};
use serde::{Deserialize, Serialize};

use crate::geometry::Point;
use crate::linalg;

/// Whether the model's lowest three modes are made exactly rigid (`--rigid-modes`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RigidModes {
    /// K projected off the nodal rigid motions (K ← Pᵀ K P): three exact zero-frequency rigid
    /// modes, and rigid motions cost no strain energy.
    #[default]
    Exact,
    /// The element's K as the paper has it: the three lowest modes are rigid-like, with a
    /// small but non-zero frequency.
    Element,
}

impl RigidModes {
    /// The lowercase name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            RigidModes::Exact => "exact",
            RigidModes::Element => "element",
        }
    }
}

/// The 2m × 3 nodal rigid motions of `nodes` (normalised units), layout [u…, v…]: unit
/// translations in x and y, and the infinitesimal rotation (−(y − ȳ), x − x̄) about the nodes'
/// centroid.
pub fn rigid_motions(nodes: &[Point]) -> DMatrix<f64> {
    let m = nodes.len();
    let c = nodes.iter().fold(Point::default(), |s, &p| s + p) * (1.0 / m.max(1) as f64);
    let mut r = DMatrix::zeros(2 * m, 3);
    for (i, &p) in nodes.iter().enumerate() {
        r[(i, 0)] = 1.0;
        r[(m + i, 1)] = 1.0;
        r[(i, 2)] = -(p.y - c.y);
        r[(m + i, 2)] = p.x - c.x;
    }
    r
}

/// Pᵀ K P with P = I − R (Rᵀ M R)⁻¹ Rᵀ M, R = [`rigid_motions`] of `nodes` (module docs),
/// computed in the place of `stiffness`.
///
/// Returns `None` when Rᵀ M R is singular (fewer than two distinct nodes, which no valid shape
/// has). Costs O(m²): P is never formed. With a = K R, W = (Rᵀ M R)⁻¹ Rᵀ M and T = Rᵀ K R,
/// Pᵀ K P = K − a W − (a W)ᵀ + Wᵀ T W, a rank-6 correction of K written into its lower
/// triangle in one pass and mirrored, so the result is exactly symmetric. (The 2m × 2m
/// temporaries of the two corrections, and their products by nalgebra's generic kernels, were
/// a quarter of a 200-node model's build.)
pub fn project_stiffness(
    mass: &DMatrix<f64>,
    mut stiffness: DMatrix<f64>,
    nodes: &[Point],
) -> Option<DMatrix<f64>> {
    let r = rigid_motions(nodes);
    let mr = linalg::product(mass, &r); // M R, 2m × 3
    let s: Matrix3<f64> = Matrix3::from_iterator(r.tr_mul(&mr).iter().copied());
    let s_inv = s.try_inverse()?;
    // Wᵀ = M R S⁻ᵀ = M R S⁻¹ (S is symmetric), 2m × 3.
    let wt = &mr * DMatrix::from_iterator(3, 3, s_inv.iter().copied());
    let a = linalg::product(&stiffness, &r); // K R, 2m × 3
    let t = r.tr_mul(&a); // Rᵀ K R, 3 × 3
    let v = &wt * t; // (T W)ᵀ = Wᵀ T, 2m × 3 (T is symmetric)
    let n = stiffness.nrows();
    // The three columns of a and of Wᵀ, each contiguous in the column-major storage.
    let a_cols: Vec<&[f64]> = a.as_slice().chunks_exact(n).collect();
    let w_cols: Vec<&[f64]> = wt.as_slice().chunks_exact(n).collect();
    for j in 0..n {
        // Entry (i, j) loses Σ_k a_ik W_kj + W_ki (a_jk − (T W)_kj).
        let c1 = [0, 1, 2].map(|k| w_cols[k][j]);
        let c2 = [0, 1, 2].map(|k| a_cols[k][j] - v[(j, k)]);
        let (a0, a1, a2) = (&a_cols[0][j..], &a_cols[1][j..], &a_cols[2][j..]);
        let (w0, w1, w2) = (&w_cols[0][j..], &w_cols[1][j..], &w_cols[2][j..]);
        let column = &mut stiffness.as_mut_slice()[j * n + j..(j + 1) * n];
        // Slices of one length, zipped: no bounds checks, so the loop vectorises; each entry
        // sums its terms in the order k = 0, 1, 2 as before, so the bits are the same.
        for (i, out) in column.iter_mut().enumerate() {
            let mut d = 0.0;
            d += a0[i] * c1[0] + w0[i] * c2[0];
            d += a1[i] * c1[1] + w1[i] * c2[1];
            d += a2[i] * c1[2] + w2[i] * c2[2];
            *out -= d;
        }
    }
    stiffness.fill_upper_triangle_with_lower_triangle();
    Some(stiffness)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;
    use crate::fem::{Model, ModelParams};
    use crate::geometry::Shape;
    use crate::modal::Modes;

    fn shapes() -> Vec<Shape> {
        let c = Point::new(200.0, 150.0);
        vec![
            Shape::new(examples::ellipse(c, 110.0, 60.0, 0.3, 60)).unwrap(),
            Shape::new(examples::flower(c, 100.0, 5, 0.3, 80)).unwrap(),
            Shape::new(examples::rounded_square(c, 90.0, 48)).unwrap(),
        ]
    }

    fn params(rigid_modes: RigidModes) -> ModelParams {
        ModelParams {
            rigid_modes,
            ..ModelParams::default()
        }
    }

    #[test]
    fn exact_rigid_modes_have_zero_frequency_and_cost_no_energy() {
        for shape in shapes() {
            let model = Model::build(&shape, &params(RigidModes::Exact)).unwrap();
            let k = &model.stiffness;
            assert_eq!(k, &k.transpose());
            let modes = Modes::of(&model).unwrap();
            let top = *modes.eigenvalues.last().unwrap();
            // Rounding of an O(m) sum of entries of size |K| (about 1e-16 relative each):
            // issue #19 asks ≤ 1e-12 of the largest ω².
            for j in 0..3 {
                assert!(modes.eigenvalues[j].abs() <= 1e-12 * top, "{j}: {modes:?}");
            }
            // The fourth is a deformation: well above rounding.
            assert!(modes.eigenvalues[3] > 1e-4 * top);
            // Every rigid motion, also the finite-angle part of a small turn, costs nothing.
            let r = rigid_motions(&model.nodes);
            let energy = r.tr_mul(&(k * &r));
            assert!(
                energy.amax() <= 1e-12 * k.amax() * r.norm_squared(),
                "{energy}"
            );
            // Mass-orthonormal modes (ΦᵀMΦ = I): the eigensolver's contract, checked here on
            // the projected K, whose zero eigenvalues are triple.
            let phi = &modes.vectors;
            let gram = phi.tr_mul(&(&model.mass * phi));
            let n = gram.nrows();
            assert!((gram - DMatrix::<f64>::identity(n, n)).amax() < 1e-9);
            // The lowest three span the rigid motions: R lies in their M-span.
            let low = phi.columns(0, 3);
            let coeff = low.tr_mul(&(&model.mass * &r));
            let rebuilt = low * coeff;
            assert!((rebuilt - &r).amax() < 1e-8 * r.amax());
        }
    }

    #[test]
    fn the_element_s_rigid_like_modes_are_not_rigid() {
        // The paper's element: the three lowest ω² are a good fraction of the fourth (about
        // 70 %, method.md §1), far from zero. This is what the projection removes.
        for shape in shapes() {
            let model = Model::build(&shape, &params(RigidModes::Element)).unwrap();
            let modes = Modes::of(&model).unwrap();
            assert!(
                modes.eigenvalues[0] > 0.1 * modes.eigenvalues[3],
                "{modes:?}"
            );
        }
    }

    #[test]
    fn deformations_m_orthogonal_to_the_rigid_motions_keep_the_element_s_energy() {
        // P u = u when Rᵀ M u = 0, so uᵀ (Pᵀ K P) u = uᵀ K u: the projection changes nothing
        // but the rigid part.
        let shape = &shapes()[1];
        let elem = Model::build(shape, &params(RigidModes::Element)).unwrap();
        let exact = Model::build(shape, &params(RigidModes::Exact)).unwrap();
        assert_eq!(elem.mass, exact.mass);
        let dofs = elem.dof();
        let r = rigid_motions(&elem.nodes);
        let mr = &elem.mass * &r;
        let u0 = nalgebra::DVector::from_fn(dofs, |i, _| ((i * 37 % 11) as f64 - 5.0) * 0.01);
        // Remove the rigid part M-orthogonally: u = u0 − R (RᵀMR)⁻¹ Rᵀ M u0.
        let s = r.tr_mul(&mr).try_inverse().unwrap();
        let u = &u0 - &r * (s * mr.tr_mul(&u0));
        assert!(mr.tr_mul(&u).amax() < 1e-12);
        let e_elem = u.dot(&(&elem.stiffness * &u));
        let e_exact = u.dot(&(&exact.stiffness * &u));
        // Two evaluations of the same quadratic form, different rounding.
        assert!(
            (e_elem - e_exact).abs() < 1e-10 * e_elem,
            "{e_elem} {e_exact}"
        );
    }
}
