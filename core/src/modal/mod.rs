//! Modal analysis: the generalised eigenproblem K Φ = M Φ Ω (eq. 6-8, method.md §3), bands of
//! modes, and the `physmorph modes` report.
//!
//! Columns of Φ are the mode shapes in the layout [u_1..u_m, v_1..v_m] (eq. 8), mass-normalised
//! (ΦᵀMΦ = I, ΦᵀKΦ = Ω, eq. 14), eigenvalues ω² ascending. On the infinite plane the three
//! lowest ("rigid") modes have small but non-zero frequencies (method.md §1).

pub mod eigen;
pub mod prepared;
pub mod report;

/// The dense kernels the solve runs on: "faer", or "LAPACK (OpenBLAS)" with the `lapack` feature.
pub use crate::linalg::BACKEND;
pub use prepared::{PrepareError, PreparedShape, PreparedShapes};
pub use report::{ModesReport, NormalizedNodes, MODES_FORMAT};

use crate::fem::Model;
use nalgebra::DMatrix;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Why the modal problem could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// M and K are not square matrices of one size.
    #[error("mass {mass:?} and stiffness {stiffness:?} must be square matrices of the same size (build both from one model)")]
    Dimensions {
        /// Shape of M.
        mass: (usize, usize),
        /// Shape of K.
        stiffness: (usize, usize),
    },
    /// Zero degrees of freedom.
    #[error("the model has no degrees of freedom (give a shape with at least 3 nodes)")]
    Empty,
    /// A matrix entry is NaN or infinite.
    #[error("the mass or stiffness matrix has a non-finite entry (check the material and sigma)")]
    NonFinite,
    /// Cholesky of M failed.
    #[error("the mass matrix is not positive definite (use a smaller --sigma-factor)")]
    MassNotPositiveDefinite,
    /// K has a clearly negative eigenvalue.
    #[error("the stiffness matrix is indefinite: eigenvalue {eigenvalue:.3e} against a largest of {largest:.3e} (use a smaller --sigma-factor)")]
    StiffnessIndefinite {
        /// The most negative eigenvalue.
        eigenvalue: f64,
        /// The largest |eigenvalue|.
        largest: f64,
    },
    /// The symmetric eigensolver did not converge.
    #[error("the eigensolver did not converge (use a smaller --sigma-factor or fewer nodes)")]
    NoConvergence,
}

/// Vibration modes of a model: eigenvalues and mass-normalised mode shapes (method.md §3).
#[derive(Clone, Debug, PartialEq)]
pub struct Modes {
    /// Eigenvalues ω_j² (squared circular frequencies), ascending.
    pub eigenvalues: Vec<f64>,
    /// 2m × n, column j = mode j, layout [u…, v…], ΦᵀMΦ = I.
    pub vectors: DMatrix<f64>,
}

/// Modal solves begun in this process, by every caller on every thread ([`solve`]).
static SOLVES: AtomicUsize = AtomicUsize::new(0);

/// The number of modal solves ([`solve`]) begun in this process so far: the counter by which
/// a test shows that a flow of requests solves no unchanged shape twice (issue #23).
pub fn solves() -> usize {
    SOLVES.load(Ordering::Relaxed)
}

/// Solves K Φ = M Φ Ω for all 2m modes (see [`eigen::generalized_eigen`]).
pub fn solve(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<Modes, ModalError> {
    counted(|| eigen::generalized_eigen(mass, stiffness))
}

/// A modal solve, counted in [`solves`].
fn counted(
    solve: impl FnOnce() -> Result<(Vec<f64>, DMatrix<f64>), ModalError>,
) -> Result<Modes, ModalError> {
    SOLVES.fetch_add(1, Ordering::Relaxed);
    let (eigenvalues, vectors) = solve()?;
    Ok(Modes {
        eigenvalues,
        vectors,
    })
}

impl Modes {
    /// All modes of a model, its M reduced by the factor the model already holds
    /// ([`eigen::factored_eigen`]; M_uu is factored once per model), counted as [`solve`] is.
    pub fn of(model: &Model) -> Result<Modes, ModalError> {
        counted(|| eigen::factored_eigen(&model.mass_factor, &model.stiffness))
    }

    /// Number of modes.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }

    /// True when there are no modes.
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }

    /// Number of nodes m the mode shapes describe (rows / 2).
    pub fn nodes(&self) -> usize {
        self.vectors.nrows() / 2
    }

    /// Circular frequencies ω_j = √(ω_j²).
    pub fn frequencies(&self) -> Vec<f64> {
        self.eigenvalues.iter().map(|w2| w2.sqrt()).collect()
    }

    /// The band of `count` modes after the first `skip` (method.md §3), clamped to the modes
    /// there are: modes skip..min(skip + count, len).
    pub fn band(&self, skip: usize, count: usize) -> Modes {
        let start = skip.min(self.len());
        let end = skip.saturating_add(count).min(self.len());
        Modes {
            eigenvalues: self.eigenvalues[start..end].to_vec(),
            vectors: self.vectors.columns(start, end - start).clone_owned(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;
    use crate::fem::{Material, ModelParams, RigidModes};
    use crate::geometry::{Point, Shape};

    fn model(nodes: Vec<Point>) -> Model {
        Model::build(&Shape::new(nodes).unwrap(), &ModelParams::default()).unwrap()
    }

    fn flower(m: usize) -> Vec<Point> {
        examples::flower(Point::new(200.0, 200.0), 110.0, 5, 0.25, m)
    }

    #[test]
    fn a_model_s_own_factor_gives_the_solve_from_its_matrices_bit_for_bit() {
        // Modes::of reduces by the factor Model::build made; modal::solve factors M again.
        // Both factor the same M_uu with the same kernel, so nothing may differ.
        for nodes in [
            flower(48),
            examples::rounded_square(Point::new(0.0, 0.0), 50.0, 40),
        ] {
            let model = model(nodes);
            let own = Modes::of(&model).unwrap();
            assert_eq!(own, solve(&model.mass, &model.stiffness).unwrap());
            let k = DMatrix::<f64>::zeros(3, 3);
            assert!(matches!(
                eigen::factored_eigen(&model.mass_factor, &k),
                Err(ModalError::Dimensions { .. })
            ));
        }
    }

    #[test]
    fn modes_are_mass_normalised_and_diagonalise_k() {
        let model = model(flower(60));
        let modes = Modes::of(&model).unwrap();
        assert_eq!(modes.len(), 120);
        assert!(modes.eigenvalues.windows(2).all(|w| w[0] <= w[1]));
        let phi = &modes.vectors;
        let mm = phi.transpose() * &model.mass * phi;
        let kk = phi.transpose() * &model.stiffness * phi;
        let omega = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(modes.eigenvalues.clone()));
        // The reduction is backward stable; 1e-9 (relative to ‖I‖ and ‖Ω‖) leaves a
        // margin of ~1e4 over the ~1e-13 observed.
        assert!((mm - DMatrix::identity(120, 120)).amax() < 1e-9);
        let top = modes.eigenvalues[119];
        assert!((kk - omega).amax() < 1e-9 * top);
        // Each column solves K φ = ω² M φ.
        for j in [0, 3, 60, 119] {
            let col = phi.column(j);
            let r = &model.stiffness * col - &model.mass * col * modes.eigenvalues[j];
            assert!(r.amax() < 1e-9 * top * col.amax() * model.mass.amax());
        }
    }

    #[test]
    fn a_mass_without_the_element_s_block_structure_is_solved_too() {
        // Couple the u and v blocks of M: the solver must take its dense path and still
        // return M-orthonormal eigenvectors of the pair.
        let model = model(flower(30));
        let n = model.dof();
        let mut mass = model.mass.clone();
        for i in 0..n / 2 {
            let c = 0.1 * mass[(i, i)];
            mass[(i, i + n / 2)] = c;
            mass[(i + n / 2, i)] = c;
        }
        let modes = solve(&mass, &model.stiffness).unwrap();
        let phi = &modes.vectors;
        assert!((phi.transpose() * &mass * phi - DMatrix::identity(n, n)).amax() < 1e-9);
        let omega = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(modes.eigenvalues.clone()));
        let top = modes.eigenvalues[n - 1];
        assert!((phi.transpose() * &model.stiffness * phi - omega).amax() < 1e-9 * top);
    }

    #[test]
    fn translation_is_not_strain_free_on_the_infinite_plane() {
        // method.md §1: with the element's own K (RigidModes::Element), the field Σ h_i(X) of
        // a unit translation decays off the contour, so translating costs strain energy
        // (RigidModes::Exact projects that away, fem::rigid_modes). With contour nodes and σ ≈ one spacing that decay
        // dominates every mode's energy: the translation's Rayleigh quotient is comparable
        // to the lowest deformation eigenvalues, not far below them. By Courant-Fischer it
        // lies within the spectrum.
        let params = ModelParams {
            rigid_modes: RigidModes::Element,
            ..ModelParams::default()
        };
        let model = Model::build(&Shape::new(flower(60)).unwrap(), &params).unwrap();
        let modes = Modes::of(&model).unwrap();
        let w = &modes.eigenvalues;
        let m = model.len();
        let t = nalgebra::DVector::from_fn(2 * m, |i, _| if i < m { 1.0 } else { 0.0 });
        let rayleigh =
            (t.transpose() * &model.stiffness * &t)[0] / (t.transpose() * &model.mass * &t)[0];
        assert!(rayleigh >= w[0] * (1.0 - 1e-9) && rayleigh <= w[w.len() - 1]);
        assert!(rayleigh > 0.5 * w[3], "{rayleigh} vs {:?}", &w[..4]);
    }

    fn eigen_rel_diff(a: &Modes, b: &Modes) -> f64 {
        let top = a.eigenvalues[a.len() - 1];
        a.eigenvalues
            .iter()
            .zip(&b.eigenvalues)
            .map(|(x, y)| (x - y).abs() / top)
            .fold(0.0, f64::max)
    }

    #[test]
    fn eigenvalues_are_invariant_to_translation_rotation_and_scale() {
        let base = flower(48);
        let reference = Modes::of(&model(base.clone())).unwrap();
        let (s, c) = 0.7f64.sin_cos();
        let moved: Vec<Point> = base
            .iter()
            .map(|p| {
                let q = *p - Point::new(200.0, 200.0);
                Point::new(c * q.x - s * q.y, s * q.x + c * q.y) * 2.5 + Point::new(-40.0, 310.0)
            })
            .collect();
        let other = Modes::of(&model(moved)).unwrap();
        // Same model up to rounding in the node coordinates (~1e-16 relative) amplified by
        // cond(G) ~ 1e2 and the solver's backward error: 1e-9 relative to the top is ample.
        assert!(eigen_rel_diff(&reference, &other) < 1e-9);
    }

    #[test]
    fn a_circle_s_modes_come_in_degenerate_pairs() {
        // A circle's symmetry group (dihedral) has 2-D irreducible representations: every
        // non-axisymmetric deformation has a twin turned by a quarter wavelength.
        let m = 40;
        let circle = examples::ellipse(Point::new(0.0, 0.0), 50.0, 50.0, 0.0, m);
        let modes = Modes::of(&model(circle)).unwrap();
        let w = &modes.eigenvalues;
        let top = w[w.len() - 1];
        // Twins differ only by rounding of the node coordinates (~1e-16), amplified by
        // cond(G) ~ 1e2 and the solver: 1e-7 relative is a wide margin, and far below the
        // gaps between distinct wave numbers.
        let close = |a: f64, b: f64| (a - b).abs() < 1e-7 * a.max(b) + 1e-13 * top;
        let paired = |i: usize| {
            (i > 0 && close(w[i], w[i - 1])) || (i + 1 < w.len() && close(w[i], w[i + 1]))
        };
        // For m even the dihedral group D_m has four 1-D representations (breathing,
        // rotation and the two wave-number-m/2 modes); every other mode has a twin. With
        // exact rigid modes (the default) the rotation's ω² is 0, as are the translations',
        // so it is no longer alone: three singles remain.
        let single = (0..w.len()).filter(|&i| !paired(i)).count();
        assert_eq!(single, 3, "{w:?}");
        assert!(w[..3].iter().all(|&x| x.abs() <= 1e-12 * top));
    }

    #[test]
    fn bands_select_and_clamp() {
        let modes = Modes::of(&model(flower(20))).unwrap();
        let b = modes.band(3, 10);
        assert_eq!(b.len(), 10);
        assert_eq!(b.eigenvalues[0], modes.eigenvalues[3]);
        assert_eq!(b.vectors.column(9), modes.vectors.column(12));
        assert_eq!(modes.band(35, 10).len(), 5);
        assert!(modes.band(50, 10).is_empty());
        assert_eq!(modes.nodes(), 20);
    }

    #[test]
    fn stiffer_material_raises_every_deformation_frequency() {
        let shape = Shape::new(flower(40)).unwrap();
        let build = |name: &str| {
            let p = ModelParams {
                material: Material::preset(name).unwrap(),
                ..ModelParams::default()
            };
            Modes::of(&Model::build(&shape, &p).unwrap()).unwrap()
        };
        let (pe, steel) = (build("polyethylene"), build("steel"));
        for j in 3..80 {
            assert!(steel.eigenvalues[j] > pe.eigenvalues[j]);
        }
    }

    #[test]
    fn bad_matrices_are_errors() {
        let i = DMatrix::<f64>::identity(4, 4);
        assert!(matches!(
            solve(&i, &DMatrix::identity(3, 3)),
            Err(ModalError::Dimensions { .. })
        ));
        assert!(matches!(
            solve(&DMatrix::zeros(0, 0), &DMatrix::zeros(0, 0)),
            Err(ModalError::Empty)
        ));
        let mut not_pd = i.clone();
        not_pd[(2, 2)] = -1.0;
        assert!(matches!(
            solve(&not_pd, &i),
            Err(ModalError::MassNotPositiveDefinite)
        ));
        let mut nan = i.clone();
        nan[(0, 1)] = f64::NAN;
        assert!(matches!(solve(&i, &nan), Err(ModalError::NonFinite)));
        assert!(matches!(
            solve(&i, &-i.clone()),
            Err(ModalError::StiffnessIndefinite { .. })
        ));
    }
}
