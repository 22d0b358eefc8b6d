//! The `physmorph-modes/1` document (shared/cli.md): a shape, its model and its modes as one
//! serialisable value, so that `physmorph modes` and the page print the same thing.

use super::Modes;
use crate::fem::{Material, Model, ModelParams};
use crate::geometry::{Point, Shape};
use crate::Error;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Value of the `format` field.
pub const MODES_FORMAT: &str = "physmorph-modes/1";

/// The normalised frame and nodes of a model (method.md §0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalizedNodes {
    /// Centroid of the nodes, pixels.
    pub centroid: Point,
    /// Length scale L, pixels (RMS distance of the nodes to the centroid).
    pub scale: f64,
    /// The nodes in normalised units: (pixel − centroid) / L.
    pub nodes: Vec<Point>,
}

/// The modes of one shape as `physmorph modes` writes them (format `physmorph-modes/1`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModesReport {
    /// Always [`MODES_FORMAT`].
    pub format: String,
    /// The shape's nodes, pixels.
    pub nodes: Vec<Point>,
    /// The normalised frame and nodes.
    pub normalized: NormalizedNodes,
    /// σ, normalised units.
    pub sigma: f64,
    /// The material as the model used it (normalised units, see [`Model::material`]).
    pub material: Material,
    /// Eigenvalues ω², ascending.
    pub eigenvalues: Vec<f64>,
    /// Mode shapes, one array of 2m numbers per mode, mass-normalised, layout [u…, v…].
    pub modes: Vec<Vec<f64>>,
    /// M as 2m rows (with `--dump-matrices`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<Vec<Vec<f64>>>,
    /// K as 2m rows (with `--dump-matrices`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffness: Option<Vec<Vec<f64>>>,
}

impl ModesReport {
    /// Builds the model of `shape`, solves its modes and reports them; with `dump_matrices`
    /// M and K are included.
    pub fn build(
        shape: &Shape,
        params: &ModelParams,
        dump_matrices: bool,
    ) -> Result<ModesReport, Error> {
        let model = Model::build(shape, params)?;
        let modes = Modes::of(&model)?;
        Ok(ModesReport::of(&shape.nodes, &model, &modes, dump_matrices))
    }

    /// The report of a model already built from the pixel nodes `pixels` and its modes.
    pub fn of(pixels: &[Point], model: &Model, modes: &Modes, dump_matrices: bool) -> ModesReport {
        ModesReport {
            format: MODES_FORMAT.to_string(),
            nodes: pixels.to_vec(),
            normalized: NormalizedNodes {
                centroid: model.frame.centroid,
                scale: model.frame.scale,
                nodes: model.nodes.clone(),
            },
            sigma: model.sigma,
            material: model.material.clone(),
            eigenvalues: modes.eigenvalues.clone(),
            modes: modes
                .vectors
                .column_iter()
                .map(|c| c.iter().copied().collect())
                .collect(),
            mass: dump_matrices.then(|| rows(&model.mass)),
            stiffness: dump_matrices.then(|| rows(&model.stiffness)),
        }
    }
}

fn rows(a: &DMatrix<f64>) -> Vec<Vec<f64>> {
    a.row_iter().map(|r| r.iter().copied().collect()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;

    #[test]
    fn report_has_the_documented_fields_and_round_trips() {
        let shape = examples::pair("square-to-flower").unwrap().a;
        let params = ModelParams::default();
        let report = ModesReport::build(&shape, &params, false).unwrap();
        let json = serde_json::to_value(&report).unwrap();
        let keys: Vec<&str> = json
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        for k in [
            "format",
            "nodes",
            "normalized",
            "sigma",
            "material",
            "eigenvalues",
            "modes",
        ] {
            assert!(keys.contains(&k), "missing {k}");
        }
        assert!(!keys.contains(&"mass") && !keys.contains(&"stiffness"));
        assert_eq!(json["format"], MODES_FORMAT);
        assert_eq!(json["normalized"]["centroid"].as_array().unwrap().len(), 2);
        for k in ["name", "E", "nu", "rho"] {
            assert!(json["material"].get(k).is_some(), "material.{k}");
        }
        let m = shape.len();
        assert_eq!(report.modes.len(), 2 * m);
        assert!(report.modes.iter().all(|v| v.len() == 2 * m));
        let back: ModesReport = serde_json::from_value(json).unwrap();
        assert_eq!(back, report);
    }

    #[test]
    fn dumped_matrices_are_row_major_and_match_the_model() {
        let shape = examples::pair("circle-to-ellipse").unwrap().b;
        let params = ModelParams::default();
        let report = ModesReport::build(&shape, &params, true).unwrap();
        let model = Model::build(&shape, &params).unwrap();
        let mass = report.mass.unwrap();
        let stiffness = report.stiffness.unwrap();
        assert_eq!(mass.len(), 2 * shape.len());
        // Row 0, column m is M_uv = 0; K's off-diagonal block is not.
        let m = shape.len();
        assert_eq!(mass[0][m], 0.0);
        assert_eq!(stiffness[1][m + 3], model.stiffness[(1, m + 3)]);
        assert_eq!(stiffness[m + 3][1], model.stiffness[(m + 3, 1)]);
    }

    #[test]
    fn errors_come_back_as_values() {
        let shape = examples::pair("circle-to-ellipse").unwrap().a;
        let params = ModelParams {
            material: Material {
                young: -1.0,
                ..Material::default()
            },
            ..ModelParams::default()
        };
        let e = ModesReport::build(&shape, &params, false).unwrap_err();
        assert!(e.to_string().contains("Young"));
    }
}
