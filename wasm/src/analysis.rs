//! The teaching views' data: a shape's vibration modes (method.md §2) and the modal matching
//! of two shapes with its affinity matrix (method.md §3, eq. 9).

use crate::error::{js, BindingError};
use crate::prepared::with_prepared;
use crate::straight_rgba;
use physmorph::fem::{Material, ModelParams, RigidModes, Sigma};
use physmorph::io::shape_json;
use physmorph::matching::{self, MatchParams, Matches};
use physmorph::modal::{ModesReport, PreparedShape};
use physmorph::render::{self, format_value, HeatMap, LegendInfo, ModeView, Palette};
use physmorph::{Error, Shape};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::Clamped;

pub(crate) fn shape(json: &str) -> Result<Shape, BindingError> {
    Ok(shape_json::parse(json)?.shape)
}

/// `ModelParams` with every field optional, as the page sends them (the core's type has no
/// field defaults of its own).
#[derive(Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ModelArgs {
    sigma: Sigma,
    material: Material,
    rigid_modes: RigidModes,
}

impl Default for ModelArgs {
    fn default() -> ModelArgs {
        let ModelParams {
            sigma,
            material,
            rigid_modes,
        } = ModelParams::default();
        ModelArgs {
            sigma,
            material,
            rigid_modes,
        }
    }
}

pub(crate) fn model_params(json: &str) -> Result<ModelParams, BindingError> {
    let args: ModelArgs =
        serde_json::from_str(json).map_err(|e| BindingError::json("model parameters", e))?;
    args.material.validate()?;
    Ok(ModelParams {
        sigma: args.sigma,
        material: args.material,
        rigid_modes: args.rigid_modes,
    })
}

/// A shape with its finite-element model and all its modes, solved once and then drawn mode
/// by mode and phase by phase for the animated mode view.
#[wasm_bindgen]
pub struct ModalShape {
    prepared: Arc<PreparedShape>,
}

#[wasm_bindgen]
impl ModalShape {
    /// Builds the model of the physmorph-shape/1 `shape` with `params` (the JSON of the
    /// core's `ModelParams`: `{"sigma": {"factor": 1}, "material": {...}}`, fields optional)
    /// and solves KΦ = MΦΩ (eq. 11). With `partner`, the other shape of a morph, the model is
    /// the one the morph uses, its σ common to both shapes (the core's `common_sigma`,
    /// method.md §0): the mode view then shows the very modes that match and carry the
    /// dynamics, and solves nothing the morph has solved.
    #[wasm_bindgen(constructor)]
    pub fn new_js(
        shape: &str,
        params: &str,
        partner: Option<String>,
    ) -> Result<ModalShape, JsError> {
        ModalShape::new(shape, params, partner.as_deref()).map_err(js)
    }

    /// Number of modes, 2m.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> usize {
        self.prepared.modes.len()
    }

    /// ω² of each mode, ascending (normalised units).
    pub fn eigenvalues(&self) -> Vec<f64> {
        self.prepared.modes.eigenvalues.clone()
    }

    /// The physmorph-modes/1 JSON of the shape (without the matrices).
    pub fn report(&self) -> String {
        let report = ModesReport::of(
            &self.prepared.shape.nodes,
            &self.prepared.model,
            &self.prepared.modes,
            false,
        );
        // A report holds only finite numbers and strings, which JSON always represents.
        physmorph::export::json(&report).unwrap_or_default()
    }

    /// Draws mode `index` at phase `phase` (radians), its node moving most displaced by
    /// `amplitude` pixels at phase 0, on a `width` × `height` picture (straight RGBA), without
    /// text: [`ModalShape::info_js`] gives its caption and colour bar.
    pub fn view(
        &self,
        index: usize,
        phase: f64,
        amplitude: f64,
        width: u32,
        height: u32,
    ) -> Result<Clamped<Vec<u8>>, JsError> {
        self.draw(index, phase, amplitude, width, height)
            .map(Clamped)
            .map_err(js)
    }

    /// Mode `index`'s caption and the view's colour bar, about `ticks` ticks, as JSON
    /// `{"caption": "mode 6 of 120, ω² = 0.0123", "legend": LegendInfo}`.
    #[wasm_bindgen(js_name = info)]
    pub fn info_js(&self, index: usize, ticks: usize) -> Result<String, JsError> {
        self.info(index, ticks).map_err(js)
    }
}

impl ModalShape {
    /// [`ModalShape::new_js`] with the binding's error.
    pub fn new(
        shape_json: &str,
        params: &str,
        partner: Option<&str>,
    ) -> Result<ModalShape, BindingError> {
        let (shape, mut params) = (shape(shape_json)?, model_params(params)?);
        if let Some(partner) = partner {
            params = matching::common_sigma(&shape, &self::shape(partner)?, &params).0;
        }
        let prepared = with_prepared(|kept| kept.get(&shape, &params)).map_err(Error::from)?;
        Ok(ModalShape { prepared })
    }

    /// The JSON of [`ModalShape::info_js`].
    pub fn info(&self, index: usize, ticks: usize) -> Result<String, BindingError> {
        let count = self.prepared.modes.len();
        let omega2 = *self
            .prepared
            .modes
            .eigenvalues
            .get(index)
            .ok_or(BindingError::ModeOutOfRange { index, count })?;
        #[derive(Serialize)]
        struct Info {
            caption: String,
            legend: LegendInfo,
        }
        let info = Info {
            caption: format!(
                "mode {index} of {count}, ω² = {}",
                // Four significant digits.
                format_value(omega2, omega2.abs() * 1e-3)
            ),
            legend: LegendInfo::of(&render::mode_legend(Palette::Viridis), ticks),
        };
        Ok(physmorph::export::json(&info)?)
    }

    /// The pixels of [`ModalShape::view`].
    pub fn draw(
        &self,
        index: usize,
        phase: f64,
        amplitude: f64,
        width: u32,
        height: u32,
    ) -> Result<Vec<u8>, BindingError> {
        let count = self.prepared.modes.len();
        if index >= count {
            return Err(BindingError::ModeOutOfRange { index, count });
        }
        let mode: Vec<f64> = self
            .prepared
            .modes
            .vectors
            .column(index)
            .iter()
            .copied()
            .collect();
        // No text: the page writes the caption and the colour bar (ModalShape::info).
        let view = ModeView {
            nodes: &self.prepared.shape.nodes,
            closed: self.prepared.shape.closed,
            mode: &mode,
            amplitude,
            phase,
            label: "",
            labels: false,
        };
        Ok(straight_rgba(&render::mode_view(
            &view,
            Palette::Viridis,
            width,
            height,
        )?))
    }
}

/// Modal matching (method.md §3) of the physmorph-shape/1 shapes `a` and `b`, each modelled
/// with `model` (JSON of `ModelParams`), by `params` (JSON of `MatchParams`: `{"method":
/// "sequence", "skip_low": 3, "count": null}`). Returns physmorph-matches/1 JSON with the
/// matrix the method read its pairs off (eq. 9 for `paper`, see
/// `physmorph::matching::modal_affinity`) and the method's name.
#[wasm_bindgen(js_name = matchShapes)]
pub fn match_shapes_js(a: &str, b: &str, model: &str, params: &str) -> Result<String, JsError> {
    match_shapes(a, b, model, params).map_err(js)
}

/// The JSON of `match_shapes_js`.
pub fn match_shapes(a: &str, b: &str, model: &str, params: &str) -> Result<String, BindingError> {
    let params: MatchParams =
        serde_json::from_str(params).map_err(|e| BindingError::json("matching parameters", e))?;
    let model = model_params(model)?;
    let (a, b) = (shape(a)?, shape(b)?);
    let matches = with_prepared(|kept| matching::match_shapes_in(kept, &a, &b, &model, &params))?;
    Ok(matches.to_json())
}

/// Validated user matches: the physmorph-matches/1 JSON of `pairs` (a flat list i0, j0, i1,
/// j1, ...) for shapes of `m` and `n` nodes. Errors say which pair is wrong.
#[wasm_bindgen(js_name = givenMatches)]
pub fn given_matches_js(pairs: &[u32], m: usize, n: usize) -> Result<String, JsError> {
    given_matches(pairs, m, n).map_err(js)
}

/// The JSON of `given_matches_js`.
pub fn given_matches(pairs: &[u32], m: usize, n: usize) -> Result<String, BindingError> {
    let pairs = pairs
        .chunks_exact(2)
        .map(|p| (p[0] as usize, p[1] as usize))
        .collect();
    Ok(Matches::given(pairs, m, n)?.to_json())
}

/// The affinity matrix Z of physmorph-matches/1 `matches` as a heat map with the matched
/// pairs ringed, `width` × `height` straight RGBA.
#[wasm_bindgen(js_name = affinityHeatmap)]
pub fn affinity_heatmap_js(
    matches: &str,
    width: u32,
    height: u32,
) -> Result<Clamped<Vec<u8>>, JsError> {
    affinity_heatmap(matches, width, height)
        .map(Clamped)
        .map_err(js)
}

/// The pixels of `affinity_heatmap_js`.
pub fn affinity_heatmap(matches: &str, width: u32, height: u32) -> Result<Vec<u8>, BindingError> {
    let matches: Matches =
        serde_json::from_str(matches).map_err(|e| BindingError::json("matches", e))?;
    let values = matches.affinity.as_ref().ok_or(BindingError::NoAffinity)?;
    // No text: the page writes the caption and the colour bar (affinity_legend).
    Ok(straight_rgba(&render::heatmap(
        &affinity_map(&matches, values),
        Palette::Viridis,
        width,
        height,
    )?))
}

/// The heat map of `matches`' affinity matrix `values`, drawn without text.
fn affinity_map<'a>(matches: &'a Matches, values: &'a [Vec<f64>]) -> HeatMap<'a> {
    HeatMap {
        values,
        marks: &matches.pairs,
        title: "affinity Z (eq. 9)",
        unit: "",
        labels: false,
    }
}

/// The colour bar of `affinity_heatmap_js` as the JSON of the core's `LegendInfo`, about
/// `ticks` ticks, for the page to write.
#[wasm_bindgen(js_name = affinityLegend)]
pub fn affinity_legend_js(matches: &str, ticks: usize) -> Result<String, JsError> {
    affinity_legend(matches, ticks).map_err(js)
}

/// The JSON of `affinity_legend_js`.
pub fn affinity_legend(matches: &str, ticks: usize) -> Result<String, BindingError> {
    let matches: Matches =
        serde_json::from_str(matches).map_err(|e| BindingError::json("matches", e))?;
    let values = matches.affinity.as_ref().ok_or(BindingError::NoAffinity)?;
    let legend = render::heatmap_legend(&affinity_map(&matches, values), Palette::Viridis);
    Ok(physmorph::export::json(&LegendInfo::of(&legend, ticks))?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::example_pair;

    fn pair(name: &str) -> (String, String) {
        let v: serde_json::Value = serde_json::from_str(&example_pair(name).unwrap()).unwrap();
        (v["a"].to_string(), v["b"].to_string())
    }

    #[test]
    fn modes_come_ascending_and_the_report_reads_back() {
        let (a, _) = pair("circle-to-ellipse");
        let modal = ModalShape::new(&a, "{}", None).unwrap();
        let m = shape(&a).unwrap().len();
        assert_eq!(modal.count(), 2 * m);
        let w = modal.eigenvalues();
        assert!(w.windows(2).all(|p| p[0] <= p[1]));
        let report: ModesReport = serde_json::from_str(&modal.report()).unwrap();
        assert_eq!(report.eigenvalues, w);
        assert_eq!(report.modes.len(), 2 * m);
    }

    #[test]
    fn the_mode_view_moves_with_the_phase_and_refuses_missing_modes() {
        let (a, _) = pair("circle-to-ellipse");
        let modal = ModalShape::new(&a, "{}", None).unwrap();
        let still = modal.draw(6, 0.0, 20.0, 200, 200).unwrap();
        let turned = modal.draw(6, std::f64::consts::PI, 20.0, 200, 200).unwrap();
        assert_eq!(still.len(), 200 * 200 * 4);
        assert_ne!(still, turned);
        let err = modal.draw(modal.count(), 0.0, 1.0, 10, 10).unwrap_err();
        assert!(matches!(err, BindingError::ModeOutOfRange { .. }), "{err}");
        // The caption and colour bar the page writes beside the view.
        let info: serde_json::Value = serde_json::from_str(&modal.info(6, 3).unwrap()).unwrap();
        let caption = info["caption"].as_str().unwrap();
        assert!(
            caption.starts_with(&format!("mode 6 of {}, ω² = ", modal.count())),
            "{caption}"
        );
        assert_eq!(info["legend"]["max"], 1.0);
        assert!(modal.info(modal.count(), 3).is_err());
    }

    #[test]
    fn matching_an_example_pair_gives_pairs_and_the_affinity() {
        let (a, b) = pair("circle-to-ellipse");
        let json = match_shapes(&a, &b, "{}", "{}").unwrap();
        let matches: Matches = serde_json::from_str(&json).unwrap();
        let (m, n) = (shape(&a).unwrap().len(), shape(&b).unwrap().len());
        assert!(matches.len() >= 2);
        let z = matches.affinity.as_ref().unwrap();
        assert_eq!((z.len(), z[0].len()), (m, n));
        let picture = affinity_heatmap(&json, 300, 320).unwrap();
        assert_eq!(picture.len(), 300 * 320 * 4);
        // Its colour bar spans Z's values.
        let legend: serde_json::Value =
            serde_json::from_str(&affinity_legend(&json, 4).unwrap()).unwrap();
        let (lo, hi) = z
            .iter()
            .flatten()
            .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
        assert_eq!(
            (legend["min"].as_f64(), legend["max"].as_f64()),
            (Some(lo), Some(hi))
        );
    }

    #[test]
    fn user_matches_are_validated_by_the_core() {
        let json = given_matches(&[0, 0, 5, 7], 10, 10).unwrap();
        let matches: Matches = serde_json::from_str(&json).unwrap();
        assert_eq!(matches.pairs, vec![(0, 0), (5, 7)]);
        assert!(given_matches(&[0, 0, 0, 7], 10, 10).is_err());
        assert!(given_matches(&[0, 0, 12, 7], 10, 10).is_err());
        let no_z = affinity_heatmap(&json, 100, 100).unwrap_err();
        assert!(matches!(no_z, BindingError::NoAffinity));
    }

    #[test]
    fn bad_json_names_the_argument() {
        let msg = match_shapes("{}", "{}", "{}", "{}")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("format"), "{msg}");
        let (a, b) = pair("circle-to-ellipse");
        let msg = match_shapes(&a, &b, "{}", r#"{"method": "best"}"#)
            .unwrap_err()
            .to_string();
        assert!(
            msg.starts_with("the matching parameters are not valid"),
            "{msg}"
        );
    }
}
