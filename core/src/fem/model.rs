//! The physical model of one shape: normalised nodes, σ, the element, the material in the
//! model's units, and M and K (method.md §0-1).

use super::element::Element;
use super::material::{Material, RULE};
use super::rigid_modes::{project_stiffness, RigidModes};
use super::FemError;
use crate::geometry::{Normalization, Point, Shape};
use crate::linalg::Cholesky;
use crate::schema;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Default σ as a multiple of the mean distance between neighbouring nodes.
///
/// Chosen by experiment (`examples/sigma_survey.rs`): at one spacing neighbouring Gaussians
/// overlap enough to couple the contour into one body (the prototype's choice, method.md §4)
/// while G stays well conditioned: cond(G) ≈ 7e1-2e2 for evenly spaced contours (circle,
/// rounded square) at 60-1000 nodes, up to ~1e5 where a parametric sampling bunches nodes
/// (flower, peanut at 200 nodes), so M and K keep at least ~10 correct digits. At 1.5
/// spacings cond(G) reaches 1e4-1e8, and at 2 spacings M is no longer positive definite for
/// some 200-node contours. Smaller factors decouple the nodes (0.5: G ≈ I).
pub const DEFAULT_SIGMA_FACTOR: f64 = 1.0;

/// How σ (eq. 1) is given.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Sigma {
    /// A multiple of the shape's mean neighbour spacing (`--sigma-factor`).
    Factor(f64),
    /// An absolute width in pixels (`--sigma`).
    Absolute(f64),
}

impl Default for Sigma {
    fn default() -> Sigma {
        Sigma::Factor(DEFAULT_SIGMA_FACTOR)
    }
}

impl Sigma {
    /// σ in pixels for a shape.
    pub fn pixels(&self, shape: &Shape) -> f64 {
        match *self {
            Sigma::Factor(f) => f * shape.mean_spacing(),
            Sigma::Absolute(px) => px,
        }
    }
}

/// What a model is built from besides the shape.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelParams {
    /// Gaussian width; default [`DEFAULT_SIGMA_FACTOR`] node spacings.
    pub sigma: Sigma,
    /// The virtual material in SI units; default polyethylene (the paper's).
    pub material: Material,
    /// Whether K is projected off the nodal rigid motions (method.md §1,
    /// [`super::rigid_modes`]); default exact.
    #[serde(default)]
    pub rigid_modes: RigidModes,
}

/// One shape's finite-element model, everything in normalised units (method.md §0).
#[derive(Clone, Debug)]
pub struct Model {
    /// The normalised frame: pixels = normalised · scale + centroid.
    pub frame: Normalization,
    /// The nodes in normalised coordinates.
    pub nodes: Vec<Point>,
    /// σ in normalised units.
    pub sigma: f64,
    /// Sclaroff's element over the nodes.
    pub element: Element,
    /// The material as the model uses it: [`Material::normalized`] scaled per model by part 2
    /// of [`crate::fem::material::NormalizationRule`], so that
    /// `mass == element.mass(material.density)` and `stiffness == element.stiffness(&material)`
    /// (to rounding) with [`RigidModes::Element`], or that stiffness projected off the rigid
    /// motions with [`RigidModes::Exact`].
    pub material: Material,
    /// Mass matrix M, 2m × 2m, layout [u…, v…].
    pub mass: DMatrix<f64>,
    /// Stiffness matrix K, 2m × 2m, layout [u…, v…] (projected off the rigid motions with
    /// [`RigidModes::Exact`]).
    pub stiffness: DMatrix<f64>,
    /// The Cholesky factor of M = diag(M_uu, M_uu), M_uu = L Lᵀ: made once, here, where it
    /// also shows M positive definite, and used by the modal solve's reduction
    /// ([`crate::modal::Modes::of`]).
    pub mass_factor: Cholesky,
}

impl Model {
    /// Builds the model of a shape: validates it, normalises it (centroid, RMS scale L),
    /// converts σ to normalised units, builds the element, maps the material by
    /// [`RULE`] and assembles M and K.
    ///
    /// Errors name the parameter to change: an invalid shape, σ not positive, an invalid
    /// material, or σ so large for the node spacing that G or M is too ill-conditioned for
    /// f64.
    pub fn build(shape: &Shape, params: &ModelParams) -> Result<Model, FemError> {
        let shape = Shape::with_closed(shape.nodes.clone(), shape.closed)?;
        params.material.validate()?;
        let (given, bounds) = match params.sigma {
            Sigma::Factor(f) => (f, schema::SIGMA_FACTOR),
            Sigma::Absolute(px) => (px, schema::SIGMA_ABSOLUTE),
        };
        if !bounds.accepts(given) {
            return Err(FemError::InvalidSigma(given));
        }
        let sigma_px = params.sigma.pixels(&shape);
        let frame = shape.normalization();
        let nodes = shape.normalized_nodes(&frame);
        let sigma = sigma_px / frame.scale;
        let element = Element::new(&nodes, sigma)?;

        let m = nodes.len();
        let unit_mass = element.mass(1.0);
        let relative = params.material.normalized();
        let unit = Material {
            young: 1.0,
            density: 1.0,
            ..relative.clone()
        };
        let unit_stiffness = element.stiffness(&unit);
        // Rule part 2. The mean diagonal of K is (C11 + C33)(tr Pxx + tr Pyy) / 2m with
        // P = A D A, so the reference ν's value follows from this material's by the ratio of
        // C11 + C33.
        let normal_shear = |nu: f64| 1.0 / (1.0 - nu * nu) + 1.0 / (2.0 * (1.0 + nu));
        let reference_stiffness = unit_stiffness.diagonal().mean()
            * normal_shear(RULE.reference_poisson)
            / normal_shear(relative.poisson);
        let material = Material {
            young: relative.young * RULE.stiffness_per_node / reference_stiffness,
            density: relative.density * RULE.mass_per_node
                / unit_mass.view((0, 0), (m, m)).diagonal().mean(),
            ..relative
        };
        // Scaled in place: each product by a scalar was a fresh 2m × 2m matrix.
        let mut mass = unit_mass;
        mass *= material.density;
        let mut stiffness = unit_stiffness;
        stiffness *= material.young;
        let mass_factor = Cholesky::block_diagonal(mass.view((0, 0), (m, m)).clone_owned(), 2)
            .ok_or(FemError::MassNotPositive { sigma })?;
        if params.rigid_modes == RigidModes::Exact {
            // The rule above is calibrated on the element's K; the projection only takes the
            // rigid motions' strain out (method.md §1).
            stiffness = project_stiffness(&mass, stiffness, &nodes)
                .ok_or(FemError::MassNotPositive { sigma })?;
        }
        Ok(Model {
            frame,
            nodes,
            sigma,
            element,
            material,
            mass,
            stiffness,
            mass_factor,
        })
    }

    /// Number of nodes m.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: a model has at least 3 nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Number of degrees of freedom, 2m.
    pub fn dof(&self) -> usize {
        2 * self.nodes.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;
    use crate::geometry::{ShapeError, Turn};

    fn circle(m: usize) -> Shape {
        Shape::new(examples::ellipse(
            Point::new(200.0, 200.0),
            110.0,
            110.0,
            0.0,
            m,
        ))
        .unwrap()
    }

    /// 𝓡 X: every column of `x` (rows in the layout [u…, v…], one (u_i, v_i) per node) with each
    /// node's displacement turned, u' = cos θ u + sin θ v, v' = −sin θ u + cos θ v.
    fn turn_displacements(x: &DMatrix<f64>, turn: Turn) -> DMatrix<f64> {
        let m = x.nrows() / 2;
        let (u, v) = (x.rows(0, m), x.rows(m, m));
        let mut out = DMatrix::zeros(x.nrows(), x.ncols());
        out.rows_mut(0, m).copy_from(&(u * turn.cos + v * turn.sin));
        out.rows_mut(m, m).copy_from(&(v * turn.cos - u * turn.sin));
        out
    }

    /// The largest entry of |x − y| relative to the largest of |y|.
    fn relative_gap(x: &DMatrix<f64>, y: &DMatrix<f64>) -> f64 {
        (x - y).amax() / y.amax()
    }

    #[test]
    fn the_model_of_a_moved_shape_is_the_turned_model() {
        // What the dynamics relies on to run a similar shape in A's orientation (morph.rs,
        // Prepared::solved): the moved shape's model has A's nodes turned, A's G, A and M,
        // A's material, and 𝓡K𝓡ᵀ.
        // A flower's nodes bunch where its petals bend, so cond(G) is far from 1 and the test
        // sees the rounding of A = G⁻¹, not just of the turn.
        let shape = Shape::new(examples::flower(
            Point::new(200.0, 200.0),
            110.0,
            5,
            0.25,
            80,
        ))
        .unwrap();
        let params = ModelParams::default();
        let model = Model::build(&shape, &params).unwrap();
        let (turn, scale, shift) = (Turn::new(0.7), 1.8, Point::new(30.0, -12.0));
        let moved = Shape::new(
            shape
                .nodes
                .iter()
                .map(|&p| turn.apply(p) * scale + shift)
                .collect(),
        )
        .unwrap();
        let built = Model::build(&moved, &params).unwrap();
        let turned_k = turn_displacements(
            &turn_displacements(&model.stiffness, turn).transpose(),
            turn,
        );

        for (a, b) in model.nodes.iter().zip(&built.nodes) {
            assert!((turn.apply(*a) - *b).norm() < 1e-12, "{a:?} {b:?}");
        }
        assert!((model.sigma / built.sigma - 1.0).abs() < 1e-12);
        // The built model inverts G of distances that differ from the original ones by a few
        // ulps; A, M and K then differ by about cond(G)·ε relative (cond(G) ≈ 4e2 here; the
        // gaps seen are 0.2-2 cond(G)·ε).
        let tolerance = 1e2 * model.element.condition_number() * f64::EPSILON;
        let gaps = [
            relative_gap(model.element.coefficients(), built.element.coefficients()),
            relative_gap(&model.mass, &built.mass),
            relative_gap(&turned_k, &built.stiffness),
            (model.material.young / built.material.young - 1.0).abs(),
            (model.material.density / built.material.density - 1.0).abs(),
        ];
        assert!(
            gaps.iter().all(|&g| g < tolerance),
            "{gaps:?} ≥ {tolerance}"
        );
        // And the turn did move K: the original is far from the moved shape's.
        assert!(relative_gap(&model.stiffness, &built.stiffness) > 0.1);
    }

    #[test]
    fn builds_in_normalised_units_with_the_rule_s_per_node_scales() {
        let shape = circle(60);
        let params = ModelParams {
            rigid_modes: RigidModes::Element,
            ..ModelParams::default()
        };
        let model = Model::build(&shape, &params).unwrap();
        assert_eq!(model.dof(), 120);
        assert!((model.frame.scale - 110.0).abs() < 1e-9);
        let rms = (model.nodes.iter().map(|p| p.norm2()).sum::<f64>() / 60.0).sqrt();
        assert!((rms - 1.0).abs() < 1e-12);
        // σ = one spacing: 2 r sin(π/m) / r in normalised units.
        let spacing = 2.0 * (std::f64::consts::PI / 60.0).sin();
        assert!((model.sigma - spacing).abs() < 1e-12);
        // Polyethylene is the reference: mean diagonals of M and K are the rule's.
        assert!((model.mass.diagonal().mean() - RULE.mass_per_node).abs() < 1e-9);
        let k_mean = model.stiffness.diagonal().mean();
        assert!((k_mean - RULE.stiffness_per_node).abs() < 1e-12);
        assert_eq!(model.mass, model.element.mass(model.material.density));
        let k = model.element.stiffness(&model.material);
        assert!((k - &model.stiffness).amax() < 1e-12 * model.stiffness.amax());
    }

    #[test]
    fn per_node_scales_do_not_depend_on_node_count_or_sigma() {
        let steel = Material::preset("steel").unwrap();
        let n = steel.normalized();
        // Steel's ν differs from the reference's: its K scale is the reference's times
        // E_n (C11 + C33)(ν) / (C11 + C33)(ν_ref).
        let ns = |nu: f64| 1.0 / (1.0 - nu * nu) + 1.0 / (2.0 * (1.0 + nu));
        let want_k = RULE.stiffness_per_node * n.young * ns(n.poisson) / ns(RULE.reference_poisson);
        let want_m = RULE.mass_per_node * n.density;
        for (m, f) in [(40, 1.0), (150, 1.0), (80, 0.7), (80, 1.4)] {
            let p = ModelParams {
                sigma: Sigma::Factor(f),
                material: steel.clone(),
                rigid_modes: RigidModes::Element,
            };
            let model = Model::build(&circle(m), &p).unwrap();
            assert!((model.mass.diagonal().mean() - want_m).abs() < 1e-9 * want_m);
            let k = model.stiffness.diagonal().mean();
            assert!((k - want_k).abs() < 1e-9 * want_k);
        }
    }

    #[test]
    fn absolute_sigma_is_in_pixels() {
        let shape = circle(60);
        let p = ModelParams {
            sigma: Sigma::Absolute(11.0),
            ..ModelParams::default()
        };
        let model = Model::build(&shape, &p).unwrap();
        assert!((model.sigma - 0.1).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_are_errors_naming_what_to_change() {
        let shape = circle(60);
        for s in [
            Sigma::Factor(0.0),
            Sigma::Factor(-1.0),
            Sigma::Absolute(f64::NAN),
        ] {
            let p = ModelParams {
                sigma: s,
                ..ModelParams::default()
            };
            let e = Model::build(&shape, &p).unwrap_err();
            assert!(matches!(e, FemError::InvalidSigma(_)), "{e:?}");
        }
        let p = ModelParams {
            sigma: Sigma::Factor(6.0),
            ..ModelParams::default()
        };
        let e = Model::build(&shape, &p).unwrap_err();
        assert!(
            matches!(
                e,
                FemError::IllConditioned { .. } | FemError::MassNotPositive { .. }
            ),
            "{e:?}"
        );
        assert!(e.to_string().contains("--sigma-factor"));
        let p = ModelParams {
            material: Material {
                poisson: 0.5,
                ..Material::default()
            },
            ..ModelParams::default()
        };
        assert!(matches!(
            Model::build(&shape, &p),
            Err(FemError::InvalidPoisson(_))
        ));
        let unvalidated = Shape {
            nodes: vec![Point::new(0.0, 0.0), Point::new(1.0, 1.0)],
            closed: true,
        };
        assert!(matches!(
            Model::build(&unvalidated, &ModelParams::default()),
            Err(FemError::Shape(ShapeError::TooFewNodes(2)))
        ));
    }
}
