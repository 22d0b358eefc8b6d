//! Thin wasm-bindgen layer over the `physmorph` core: translates types and errors, nothing else.
//!
//! The page runs this module inside a Web Worker. Each exported function is a plain-Rust
//! function (tested natively below) wrapped so that its error becomes a JavaScript `Error`
//! carrying the one-line message of the core.

use physmorph::examples;
use physmorph::render;
use wasm_bindgen::prelude::*;
use wasm_bindgen::Clamped;

/// Why a call from JavaScript could not be served.
#[derive(Debug, thiserror::Error)]
pub enum BindingError {
    /// No built-in example pair has this name.
    #[error("there is no example pair named \"{name}\" (choose one of: {known})")]
    UnknownExample {
        /// The name asked for.
        name: String,
        /// The names that exist, comma-separated.
        known: String,
    },
    /// The colour buffer is not a whole number of RGBA quadruples.
    #[error("{len} colour bytes cannot be split into RGBA colours (pass 4 bytes per shape)")]
    Colors {
        /// Length of the buffer given.
        len: usize,
    },
    /// The core refused the request.
    #[error(transparent)]
    Core(#[from] physmorph::Error),
}

impl From<render::RenderError> for BindingError {
    fn from(e: render::RenderError) -> Self {
        BindingError::Core(e.into())
    }
}

/// A built-in example pair as the page lists it: its stable name and what it shows.
#[wasm_bindgen(getter_with_clone)]
#[derive(Clone, Debug, PartialEq)]
pub struct ExampleInfo {
    /// Stable identifier, passed back to `drawExamplePair`.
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

/// Draws both contours of the example pair `name` as outlines on a white `width` × `height`
/// picture, shape A in `colors[0..4]` and shape B in `colors[4..8]` (RGBA bytes, cycling when
/// fewer are given).
///
/// Returns straight-alpha RGBA rows, top row first, ready for `new ImageData(rgba, width)`. The
/// bytes are copied out of wasm memory once: the worker transfers them to the page's thread,
/// which a view into wasm memory could not cross.
#[wasm_bindgen(js_name = drawExamplePair)]
pub fn draw_example_pair(
    name: &str,
    width: u32,
    height: u32,
    colors: &[u8],
) -> Result<Clamped<Vec<u8>>, JsError> {
    example_pair_rgba(name, width, height, colors)
        .map(Clamped)
        .map_err(|e| JsError::new(&e.to_string()))
}

/// The pixels of [`draw_example_pair`], or why they cannot be drawn.
pub fn example_pair_rgba(
    name: &str,
    width: u32,
    height: u32,
    colors: &[u8],
) -> Result<Vec<u8>, BindingError> {
    let pair = examples::pair(name).ok_or_else(|| BindingError::UnknownExample {
        name: name.to_owned(),
        known: examples::pairs()
            .iter()
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", "),
    })?;
    let palette = rgba_quadruples(colors)?;
    let pixmap = render::outline(&[&pair.a, &pair.b], &palette, width, height)?;
    // tiny-skia stores premultiplied alpha; canvas `ImageData` wants it straight.
    Ok(pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect())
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

#[cfg(test)]
mod tests {
    use super::*;

    const RED_BLUE: [u8; 8] = [200, 0, 0, 255, 0, 0, 200, 255];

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
    fn every_example_fits_on_the_canvas_side() {
        let side = f64::from(example_canvas_side());
        for p in examples::pairs() {
            for n in p.a.nodes.iter().chain(&p.b.nodes) {
                assert!(
                    (0.0..side).contains(&n.x) && (0.0..side).contains(&n.y),
                    "{}",
                    p.name
                );
            }
        }
    }

    #[test]
    fn draws_both_shapes_in_their_colours() {
        let (w, h) = (example_canvas_side(), example_canvas_side());
        let rgba = example_pair_rgba("circle-to-ellipse", w, h, &RED_BLUE).unwrap();
        assert_eq!(rgba.len(), (w * h * 4) as usize);
        let px: Vec<&[u8]> = rgba.chunks_exact(4).collect();
        // Fully red or fully blue pixels exist only if each shape got its own colour; exact
        // equality holds on the solid node dots, away from anti-aliased edges.
        assert!(px.iter().any(|p| *p == [200, 0, 0, 255]));
        assert!(px.iter().any(|p| *p == [0, 0, 200, 255]));
        // The background stays opaque white at the centre of the circle.
        let centre = ((h / 2) * w + w / 2) as usize;
        assert_eq!(px[centre], [255, 255, 255, 255]);
    }

    #[test]
    fn unknown_name_lists_the_known_ones() {
        let err = example_pair_rgba("nope", 10, 10, &RED_BLUE).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("\"nope\""), "{msg}");
        assert!(msg.contains("circle-to-ellipse"), "{msg}");
    }

    #[test]
    fn refuses_ragged_colours_and_bad_sizes() {
        assert!(matches!(
            example_pair_rgba("circle-to-ellipse", 10, 10, &[1, 2, 3]),
            Err(BindingError::Colors { len: 3 })
        ));
        assert!(matches!(
            example_pair_rgba("circle-to-ellipse", 0, 10, &RED_BLUE),
            Err(BindingError::Core(_))
        ));
    }
}
