//! Shapes from the page: the built-in example pairs, and contours traced from images.

use crate::error::{js, BindingError};
use crate::straight_rgba;
use physmorph::contour::{self, ContourParams};
use physmorph::examples;
use physmorph::fem::Material;
use physmorph::io::shape_json::ShapeFile;
use physmorph::morph::MorphConfig;
use physmorph::render;
use physmorph::schema;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::Clamped;

/// A built-in example pair as the page lists it: its stable name and what it shows.
#[wasm_bindgen(getter_with_clone)]
#[derive(Clone, Debug, PartialEq)]
pub struct ExampleInfo {
    /// Stable identifier, passed back to `examplePair` and `drawExamplePair`.
    pub name: String,
    /// One line saying what the pair demonstrates.
    pub description: String,
}

/// Every built-in example pair, the default first.
#[wasm_bindgen(js_name = examplePairs)]
pub fn example_pairs() -> Vec<ExampleInfo> {
    examples::pairs()
        .into_iter()
        .map(|p| ExampleInfo {
            name: p.name.to_owned(),
            description: p.description.to_owned(),
        })
        .collect()
}

/// Side of the square canvas the examples are laid out on, in pixels.
#[wasm_bindgen(js_name = exampleCanvasSide)]
pub fn example_canvas_side() -> u32 {
    examples::CANVAS as u32
}

fn find_pair(name: &str) -> Result<examples::ExamplePair, BindingError> {
    examples::pair(name).ok_or_else(|| BindingError::UnknownExample {
        name: name.to_owned(),
        known: examples::pairs()
            .iter()
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// Both shapes of the example pair `name`, as `{"a": shape, "b": shape}` with each a
/// physmorph-shape/1 value.
#[wasm_bindgen(js_name = examplePair)]
pub fn example_pair_js(name: &str) -> Result<String, JsError> {
    example_pair(name).map_err(js)
}

/// The JSON of `example_pair_js`.
pub fn example_pair(name: &str) -> Result<String, BindingError> {
    let pair = find_pair(name)?;
    #[derive(Serialize)]
    struct Pair {
        a: ShapeFile,
        b: ShapeFile,
    }
    let pair = Pair {
        a: ShapeFile::new(pair.a, None),
        b: ShapeFile::new(pair.b, None),
    };
    Ok(physmorph::export::json(&pair)?)
}

/// Draws both contours of the example pair `name` as outlines on a white `width` × `height`
/// picture, shape A in `colors[0..4]` and shape B in `colors[4..8]` (RGBA bytes, cycling when
/// fewer are given). Returns straight-alpha RGBA rows, top row first, copied out of wasm
/// memory into a buffer the worker can transfer to the page.
#[wasm_bindgen(js_name = drawExamplePair)]
pub fn draw_example_pair_js(
    name: &str,
    width: u32,
    height: u32,
    colors: &[u8],
) -> Result<Clamped<Vec<u8>>, JsError> {
    draw_example_pair(name, width, height, colors)
        .map(Clamped)
        .map_err(js)
}

/// The pixels of `draw_example_pair_js`.
pub fn draw_example_pair(
    name: &str,
    width: u32,
    height: u32,
    colors: &[u8],
) -> Result<Vec<u8>, BindingError> {
    let pair = find_pair(name)?;
    let palette = rgba_quadruples(colors)?;
    let pixmap = render::outline(&[&pair.a, &pair.b], &palette, width, height)?;
    Ok(straight_rgba(&pixmap))
}

fn rgba_quadruples(bytes: &[u8]) -> Result<Vec<[u8; 4]>, BindingError> {
    if bytes.len() % 4 != 0 {
        return Err(BindingError::Colors { len: bytes.len() });
    }
    Ok(bytes
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect())
}

fn contour_params(json: &str) -> Result<ContourParams, BindingError> {
    let params: ContourParams =
        serde_json::from_str(json).map_err(|e| BindingError::json("contour parameters", e))?;
    params.validate()?;
    Ok(params)
}

/// Traces the object of a `width` × `height` straight RGBA buffer (a canvas's `ImageData`: an
/// image file the browser decoded, or a drawing made by hand) into a physmorph-shape/1 JSON
/// value whose `source` names `image_name` and records the image size and threshold. The module
/// decodes no image file: the browser's codecs do (web/src/codec.ts), which keeps theirs out of
/// the wasm. `params` is the JSON of the core's `ContourParams`, e.g. `{"nodes": 60,
/// "threshold": "otsu", "object": {"at": [x, y]}}`; missing fields take their defaults.
#[wasm_bindgen(js_name = contourRgba)]
pub fn contour_rgba_js(
    rgba: &[u8],
    width: u32,
    height: u32,
    image_name: &str,
    params: &str,
) -> Result<String, JsError> {
    contour_rgba(rgba, width, height, image_name, params).map_err(js)
}

/// The JSON of `contour_rgba_js`.
pub fn contour_rgba(
    rgba: &[u8],
    width: u32,
    height: u32,
    image_name: &str,
    params: &str,
) -> Result<String, BindingError> {
    let params = contour_params(params)?;
    Ok(contour::from_rgba(rgba, width, height, &params)?
        .into_shape_file(Some(image_name))
        .to_json())
}

/// A physmorph-shape/1 JSON value of `nodes` nodes evenly along the closed outline `xy`
/// (x₀, y₀, x₁, y₁, … in pixels, y down): the page's SVG shapes, which the browser's SVG
/// engine samples densely along the path with its transforms applied
/// ([`physmorph::io::outline::shape_from_outline`]).
#[wasm_bindgen(js_name = shapeFromOutline)]
pub fn shape_from_outline_js(xy: &[f64], nodes: usize) -> Result<String, JsError> {
    shape_from_outline(xy, nodes).map_err(js)
}

/// The JSON of `shape_from_outline_js`.
pub fn shape_from_outline(xy: &[f64], nodes: usize) -> Result<String, BindingError> {
    if xy.len() % 2 != 0 {
        return Err(BindingError::Coordinates { len: xy.len() });
    }
    let points: Vec<physmorph::Point> = xy
        .chunks_exact(2)
        .map(|p| physmorph::Point::new(p[0], p[1]))
        .collect();
    let shape = physmorph::io::outline::shape_from_outline(&points, nodes)?;
    Ok(ShapeFile::new(shape, None).to_json())
}

/// The core's defaults, so that the page never repeats them: `{"contour": ContourParams,
/// "morph": MorphConfig, "materials": [Material, ...], "max_nodes": N, "max_tolerance": ΔE,
/// "default_tolerance": ΔE, "schema": [...]}`: the colour pick's bounds (contour/pick.rs) and
/// the parameter schema (every morph parameter's bounds, unit, equation and help, the core's
/// `schema::schema`).
#[wasm_bindgen]
pub fn defaults() -> String {
    #[derive(Serialize)]
    struct Defaults {
        contour: ContourParams,
        morph: MorphConfig,
        materials: Vec<Material>,
        max_nodes: usize,
        max_tolerance: f64,
        default_tolerance: f64,
        schema: Vec<schema::Entry>,
    }
    let d = Defaults {
        contour: ContourParams::default(),
        morph: MorphConfig::default(),
        materials: Material::presets(),
        max_nodes: contour::MAX_NODES,
        max_tolerance: contour::MAX_TOLERANCE,
        default_tolerance: contour::DEFAULT_TOLERANCE,
        schema: schema::schema(),
    };
    serde_json::to_string(&d).unwrap_or_default()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    #[test]
    fn an_outline_becomes_a_shape_and_bad_outlines_are_refused() {
        let square = [0.0, 0.0, 40.0, 0.0, 40.0, 40.0, 0.0, 40.0];
        let file = shape_json::parse(&shape_from_outline(&square, 16).unwrap()).unwrap();
        assert_eq!(file.shape.len(), 16);
        let odd = shape_from_outline(&square[..7], 16)
            .unwrap_err()
            .to_string();
        assert!(odd.contains("7 outline coordinates"), "{odd}");
        let flat = shape_from_outline(&[0.0, 0.0, 1.0, 1.0, 2.0, 2.0], 16).unwrap_err();
        assert!(flat.to_string().contains("no area"), "{flat}");
    }
    use physmorph::io::shape_json;

    const RED_BLUE: [u8; 8] = [200, 0, 0, 255, 0, 0, 200, 255];

    fn fixture(name: &str) -> Vec<u8> {
        let path = format!("{}/../tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
        std::fs::read(path).unwrap()
    }

    /// A fixture's straight RGBA pixels, width and height, as the browser decodes them.
    pub(crate) fn fixture_rgba(name: &str) -> (Vec<u8>, u32, u32) {
        let img = image::load_from_memory(&fixture(name)).unwrap().to_rgba8();
        let (w, h) = img.dimensions();
        (img.into_raw(), w, h)
    }

    #[test]
    fn lists_every_core_example_in_order() {
        let names: Vec<_> = example_pairs().into_iter().map(|e| e.name).collect();
        let core: Vec<_> = examples::pairs()
            .iter()
            .map(|p| p.name.to_owned())
            .collect();
        assert_eq!(names, core);
    }

    #[test]
    fn example_pair_json_reads_back_as_the_core_shapes() {
        let value: serde_json::Value =
            serde_json::from_str(&example_pair("circle-to-ellipse").unwrap()).unwrap();
        let pair = examples::pair("circle-to-ellipse").unwrap();
        let a = shape_json::parse(&value["a"].to_string()).unwrap();
        let b = shape_json::parse(&value["b"].to_string()).unwrap();
        assert_eq!(a.shape, pair.a);
        assert_eq!(b.shape, pair.b);
    }

    #[test]
    fn draws_both_shapes_in_their_colours() {
        let (w, h) = (example_canvas_side(), example_canvas_side());
        let rgba = draw_example_pair("circle-to-ellipse", w, h, &RED_BLUE).unwrap();
        assert_eq!(rgba.len(), (w * h * 4) as usize);
        let px: Vec<&[u8]> = rgba.chunks_exact(4).collect();
        // Fully red or fully blue pixels exist only if each shape got its own colour; exact
        // equality holds on the solid node dots, away from anti-aliased edges.
        assert!(px.iter().any(|p| *p == [200, 0, 0, 255]));
        assert!(px.iter().any(|p| *p == [0, 0, 200, 255]));
        let centre = ((h / 2) * w + w / 2) as usize;
        assert_eq!(px[centre], [255, 255, 255, 255]);
    }

    #[test]
    fn unknown_name_lists_the_known_ones() {
        let msg = example_pair("nope").unwrap_err().to_string();
        assert!(msg.contains("\"nope\""), "{msg}");
        assert!(msg.contains("circle-to-ellipse"), "{msg}");
    }

    #[test]
    fn refuses_ragged_colours_and_bad_sizes() {
        assert!(matches!(
            draw_example_pair("circle-to-ellipse", 10, 10, &[1, 2, 3]),
            Err(BindingError::Colors { len: 3 })
        ));
        assert!(matches!(
            draw_example_pair("circle-to-ellipse", 0, 10, &RED_BLUE),
            Err(BindingError::Core(_))
        ));
    }

    #[test]
    fn traces_the_fixture_with_the_nodes_asked_for() {
        let (rgba, w, h) = fixture_rgba("ellipse.png");
        let json = contour_rgba(&rgba, w, h, "ellipse.png", r#"{"nodes": 40}"#);
        let file = shape_json::parse(&json.unwrap()).unwrap();
        assert_eq!(file.shape.len(), 40);
        let source = file.source.unwrap();
        assert_eq!(source.image.as_deref(), Some("ellipse.png"));
        assert_eq!((source.width, source.height), (Some(160), Some(120)));
        // The fixture's ellipse has semi-axes 50 and 30 px: area π·50·30 ≈ 4712 px²; the
        // 40-gon inscribed in it loses about 0.4 %, so 2 % is room for the tracing.
        assert!((file.shape.area() - 4712.0).abs() < 0.02 * 4712.0);
    }

    #[test]
    fn rgba_tracing_agrees_with_the_core_tracing_the_file() {
        // The native core decodes the PNG itself; the page hands the module the pixels that
        // the browser decoded. The same pixels give the same shape file, byte for byte.
        let (rgba, w, h) = fixture_rgba("star.png");
        let from_rgba = contour_rgba(&rgba, w, h, "star", "{}").unwrap();
        let params = ContourParams::default();
        let limits = physmorph::io::image::DecodeLimits::default();
        let from_png = contour::shape_file(&fixture("star.png"), Some("star"), &params, &limits);
        assert_eq!(from_rgba, from_png.unwrap().to_json());
    }

    #[test]
    fn bad_images_and_parameters_give_the_core_messages() {
        let (rgba, w, h) = fixture_rgba("star.png");
        let short = contour_rgba(&rgba[..rgba.len() - 4], w, h, "x.png", "{}").unwrap_err();
        assert!(short.to_string().contains("4 bytes a pixel"), "{short}");
        let uniform = contour_rgba(&[7; 4 * 16], 4, 4, "grey", "{}").unwrap_err();
        assert!(uniform.to_string().contains("uniformly grey"), "{uniform}");
        let nodes = contour_rgba(&rgba, w, h, "s", r#"{"nodes": 2}"#).unwrap_err();
        assert!(nodes.to_string().contains("at least 3"), "{nodes}");
        let garbled = contour_rgba(&rgba, w, h, "s", r#"{"nodes": "many"}"#);
        let msg = garbled.unwrap_err().to_string();
        assert!(
            msg.starts_with("the contour parameters are not valid"),
            "{msg}"
        );
    }

    #[test]
    fn defaults_are_the_core_defaults() {
        let d: serde_json::Value = serde_json::from_str(&defaults()).unwrap();
        let contour: ContourParams = serde_json::from_value(d["contour"].clone()).unwrap();
        assert_eq!(contour, ContourParams::default());
        let morph: MorphConfig = serde_json::from_value(d["morph"].clone()).unwrap();
        assert_eq!(morph, MorphConfig::default());
        assert_eq!(
            d["materials"].as_array().unwrap().len(),
            Material::presets().len()
        );
        let table: serde_json::Value = serde_json::from_str(&schema::schema_json()).unwrap();
        assert_eq!(d["schema"], table);
    }
}
