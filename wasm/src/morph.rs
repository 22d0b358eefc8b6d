//! The morph (method.md §0-8) and everything drawn or exported from its result: frames into
//! a pixmap that JavaScript views in place, the energy chart, GIF, SVG and JSON. PNG is the
//! page's to encode from the pixels (its worker has the browser's codec, web/src/codec.ts).

use crate::error::{js, BindingError};
use crate::prepared::with_prepared;
use crate::straight_rgba;
use physmorph::dynamics::Stop;
use physmorph::export::{self, GifOptions, GifWriter};
use physmorph::fem::damping::DampingFit;
use physmorph::io::shape_json;
use physmorph::matching::Matches;
use physmorph::morph::{self, MorphConfig, MorphResult};
use physmorph::quality::Quality;
use physmorph::render::{self, FrameRenderer, FrameStyle, RenderError, ViewMode};
use physmorph::warp::{ImageMorph, WarpOptions};
use serde::Serialize;
use tiny_skia::Pixmap;
use wasm_bindgen::prelude::*;
use wasm_bindgen::Clamped;

/// Largest GIF the module encodes, pixels over all frames (about as many bytes): a quarter of
/// the core's default, since a tab's wasm memory ends at 4 GiB and the GIF's buffer doubles
/// as it grows. 201 frames of 560×480 or 256 of 1024×1024 fit.
const MAX_GIF_PIXELS: u64 = 1 << 28;

/// Unit of the load magnitudes the legend prints (eq. 20-21 in normalised units).
const LOAD_UNIT: &str = "normalised force";

/// A finished morph, kept in wasm memory: the page asks for frames, charts and exports of it
/// without the (large) result ever crossing the boundary unless exported.
#[wasm_bindgen]
pub struct Morph {
    result: MorphResult,
    /// The traced objects' outlines of A and B, when their shape files had them: the image
    /// morph follows them between the nodes ([`MorphResult::image_morph_along`]).
    outlines: [Option<Vec<physmorph::Point>>; 2],
    renderer: Option<(String, u32, u32, FrameRenderer)>,
    pixmap: Option<Pixmap>,
    images: Option<ImageMorph>,
    gif: Option<GifInProgress>,
}

/// An animated GIF being encoded frame by frame ([`Morph::gif_begin`]), and what its frames
/// are: the shapes drawn with a style at a size, or the warped images.
struct GifInProgress {
    writer: GifWriter,
    frames: GifFrames,
}

enum GifFrames {
    Shapes {
        style: String,
        width: u32,
        height: u32,
    },
    Images,
}

/// What the page needs to play a morph: step count, why it stopped, per-step curves, the
/// quality of the in-betweens (physmorph::quality), the step the settling phase began at, the
/// one after which the self-contact was released, and the damping used, as in the result JSON.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Summary<'a> {
    steps: usize,
    stop: &'a Stop,
    mean_distance: Vec<f64>,
    energy_global: Vec<f64>,
    energy_unit: &'a str,
    pairs: &'a [(usize, usize)],
    quality: Option<&'a Quality>,
    settled_from: Option<usize>,
    contact_released: Option<usize>,
    damping: Option<&'a DampingFit>,
}

fn config(json: &str) -> Result<MorphConfig, BindingError> {
    serde_json::from_str(json).map_err(|e| BindingError::json("morph parameters", e))
}

fn frame_style(json: &str) -> Result<FrameStyle, BindingError> {
    serde_json::from_str(json).map_err(|e| BindingError::json("frame style", e))
}

/// Morphs the physmorph-shape/1 shape `a` into `b`. `matches` is physmorph-matches/1 JSON or
/// empty for modal matching; `config` the JSON of `MorphConfig` (missing fields take the
/// paper's defaults). `progress(step, meanDistance)` is called after every step; returning
/// `false` stops the morph, keeping the steps so far.
#[wasm_bindgen(js_name = morph)]
pub fn morph_js(
    a: &str,
    b: &str,
    matches: &str,
    config: &str,
    progress: &js_sys::Function,
) -> Result<Morph, JsError> {
    run(a, b, matches, config, &mut |step, mean| {
        progress
            .call2(
                &JsValue::NULL,
                &JsValue::from(step as f64),
                &JsValue::from(mean),
            )
            .map(|r| r.as_bool() != Some(false))
            // A callback that throws cannot be told apart from a wish to stop.
            .unwrap_or(false)
    })
    .map_err(js)
}

/// `morph_js` with a Rust progress callback.
pub fn run(
    a: &str,
    b: &str,
    matches: &str,
    config_json: &str,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<Morph, BindingError> {
    let (a, b) = (shape_json::parse(a)?, shape_json::parse(b)?);
    let outlines = [a.outline, b.outline];
    let (a, b) = (a.shape, b.shape);
    let config = config(config_json)?;
    let matches = if matches.trim().is_empty() {
        None
    } else {
        Some(Matches::from_json(matches, a.len(), b.len())?)
    };
    let result =
        with_prepared(|kept| morph::morph_in(kept, &a, &b, matches.as_ref(), &config, progress))?;
    Ok(Morph {
        result,
        outlines,
        renderer: None,
        pixmap: None,
        images: None,
        gif: None,
    })
}

#[wasm_bindgen]
impl Morph {
    /// Number of recorded steps (step 0 is the initial shape).
    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> usize {
        self.result.steps.len()
    }

    /// The summary the page plays from, as JSON.
    pub fn summary(&self) -> String {
        let r = &self.result;
        let s = Summary {
            steps: r.steps.len(),
            stop: &r.stop,
            mean_distance: r.steps.iter().map(|s| s.mean_distance).collect(),
            energy_global: r.steps.iter().map(|s| s.energy_global).collect(),
            energy_unit: &r.energy_unit,
            pairs: &r.matches.pairs,
            quality: r.quality.as_ref(),
            settled_from: r.settled_from,
            contact_released: r.contact_released,
            damping: r.damping.as_ref(),
        };
        serde_json::to_string(&s).unwrap_or_default()
    }

    /// The whole physmorph-result/1 JSON.
    #[wasm_bindgen(js_name = toJson)]
    pub fn to_json(&self) -> Result<String, JsError> {
        export::json(&self.result).map_err(|e| js(e.into()))
    }

    /// Draws step `step` with `style` (JSON of `FrameStyle`) into this morph's `width` ×
    /// `height` pixmap, which [`Morph::pixels`] then shows.
    pub fn frame(
        &mut self,
        step: usize,
        style: &str,
        width: u32,
        height: u32,
    ) -> Result<(), JsError> {
        self.draw(step, style, width, height).map_err(js)?;
        Ok(())
    }

    /// The pixmap last drawn by [`Morph::frame`], straight RGBA (frames are opaque), as a view
    /// into wasm memory: valid until the next call into the module, so copy it before
    /// anything else runs.
    pub fn pixels(&self) -> js_sys::Uint8ClampedArray {
        let data: &[u8] = self.pixmap.as_ref().map_or(&[], |p| p.data());
        // SAFETY: the view is read by the caller at once, before any allocation in this
        // module could grow (and so move) wasm memory; the docs above say so.
        unsafe { js_sys::Uint8ClampedArray::view(data) }
    }

    /// The colour bar that [`Morph::frame`] draws for `style` (JSON of `FrameStyle`), for the
    /// page to draw in HTML when it asks for frames without labels: `{"caption", "min",
    /// "max", "ticks": [{"t", "value", "label"}], "colors": [[r, g, b], ...]}`, about `ticks`
    /// ticks.
    #[wasm_bindgen(js_name = legendInfo)]
    pub fn legend_info(&self, style: &str, ticks: usize) -> Result<String, JsError> {
        let style = frame_style(style).map_err(js)?;
        let steps = self.result.step_data();
        let traj = self
            .result
            .trajectory(&steps, &self.result.energy_unit, LOAD_UNIT);
        let info = render::legend_info(&traj, &style, ticks).map_err(|e| js(e.into()))?;
        serde_json::to_string(&info).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The energy and displacement chart (the paper's figure 9) as the JSON of the core's
    /// `ChartInfo`, for the page to draw with the browser's text: about `y_ticks` ticks on
    /// each vertical axis and `x_ticks` on the steps.
    #[wasm_bindgen(js_name = chartInfo)]
    pub fn chart_info_js(&self, y_ticks: usize, x_ticks: usize) -> Result<String, JsError> {
        self.chart_info(None, y_ticks, x_ticks).map_err(js)
    }

    /// [`Morph::chart_info_js`] with the curves of `pinned`, another morph, on the same axes:
    /// two runs compared on one chart.
    #[wasm_bindgen(js_name = chartInfoWith)]
    pub fn chart_info_with_js(
        &self,
        pinned: &Morph,
        y_ticks: usize,
        x_ticks: usize,
    ) -> Result<String, JsError> {
        self.chart_info(Some(pinned), y_ticks, x_ticks).map_err(js)
    }

    /// An animated GIF of every step drawn with `style` at `width` × `height`, `delay_ms`
    /// between frames.
    pub fn gif(
        &mut self,
        style: &str,
        width: u32,
        height: u32,
        delay_ms: u32,
    ) -> Result<Vec<u8>, JsError> {
        self.gif_bytes(Some((style, width, height)), delay_ms)
            .map_err(js)
    }

    /// An animated GIF of the warped, cross-dissolved images (method.md §9) at every step,
    /// of the images' size ([`Morph::warp_size`]), `delay_ms` between frames.
    #[wasm_bindgen(js_name = warpGif)]
    pub fn warp_gif(&mut self, delay_ms: u32) -> Result<Vec<u8>, JsError> {
        self.gif_bytes(None, delay_ms).map_err(js)
    }

    /// Begins the GIF of [`Morph::gif`] to be encoded one frame at a time, so that a caller
    /// can report progress and stop between frames: then [`Morph::gif_add`] once per step and
    /// [`Morph::gif_end`]. Returns the number of frames.
    #[wasm_bindgen(js_name = gifBegin)]
    pub fn gif_begin(
        &mut self,
        style: &str,
        width: u32,
        height: u32,
        delay_ms: u32,
    ) -> Result<usize, JsError> {
        self.begin_gif(Some((style, width, height)), delay_ms)
            .map_err(js)
    }

    /// Begins the GIF of [`Morph::warp_gif`] frame by frame, as [`Morph::gif_begin`] does.
    #[wasm_bindgen(js_name = warpGifBegin)]
    pub fn warp_gif_begin(&mut self, delay_ms: u32) -> Result<usize, JsError> {
        self.begin_gif(None, delay_ms).map_err(js)
    }

    /// Draws or warps the next step into the GIF begun; returns the frames encoded so far.
    #[wasm_bindgen(js_name = gifAdd)]
    pub fn gif_add(&mut self) -> Result<usize, JsError> {
        self.add_gif_frame().map_err(js)
    }

    /// The GIF begun, once every frame is in.
    #[wasm_bindgen(js_name = gifEnd)]
    pub fn gif_end(&mut self) -> Result<Vec<u8>, JsError> {
        self.end_gif().map_err(js)
    }

    /// Drops the GIF begun, if any, and what of it was encoded.
    #[wasm_bindgen(js_name = gifCancel)]
    pub fn gif_cancel(&mut self) {
        self.gif = None;
    }

    /// Takes the images the two shapes were traced on, for [`Morph::warp`]: straight RGBA
    /// bytes, row by row (a canvas's `ImageData`), `a_width` × `a_height` and `b_width` ×
    /// `b_height` pixels.
    #[wasm_bindgen(js_name = setImages)]
    pub fn set_images(
        &mut self,
        a: &[u8],
        a_width: u32,
        a_height: u32,
        b: &[u8],
        b_width: u32,
        b_height: u32,
    ) -> Result<(), JsError> {
        self.prepare_images((a, a_width, a_height), (b, b_width, b_height))
            .map_err(js)
    }

    /// Image A warped to step `step`'s shape, cross-dissolved with image B warped back from
    /// the final shape (method.md §9); straight RGBA of the larger image's size, given by
    /// [`Morph::warp_size`].
    pub fn warp(&self, step: usize) -> Result<Clamped<Vec<u8>>, JsError> {
        self.warp_frame(step).map(Clamped).map_err(js)
    }

    /// Width and height of the warped frames, `[0, 0]` before [`Morph::set_images`].
    #[wasm_bindgen(js_name = warpSize)]
    pub fn warp_size(&self) -> Vec<u32> {
        let (w, h) = self.images.as_ref().map_or((0, 0), |m| m.size());
        vec![w, h]
    }

    /// An SVG of the morph drawn with `style`.
    pub fn svg(&self, style: &str) -> Result<String, JsError> {
        let style = frame_style(style).map_err(js)?;
        let steps = self.result.step_data();
        export::svg(
            &self
                .result
                .trajectory(&steps, &self.result.energy_unit, LOAD_UNIT),
            &style,
        )
        .map_err(|e| js(e.into()))
    }
}

impl Morph {
    /// The JSON of [`Morph::chart_info_js`], with `pinned`'s curves when given.
    pub fn chart_info(
        &self,
        pinned: Option<&Morph>,
        y_ticks: usize,
        x_ticks: usize,
    ) -> Result<String, BindingError> {
        let steps = self.result.step_data();
        let traj = self
            .result
            .trajectory(&steps, &self.result.energy_unit, LOAD_UNIT);
        let other = pinned.map(|p| p.result.step_data());
        let pinned_traj = pinned
            .zip(other.as_ref())
            .map(|(p, steps)| p.result.trajectory(steps, &p.result.energy_unit, LOAD_UNIT));
        let info =
            render::energy_displacement_chart_info(&traj, pinned_traj.as_ref(), y_ticks, x_ticks)?;
        Ok(physmorph::export::json(&info)?)
    }

    /// The result.
    pub fn result(&self) -> &MorphResult {
        &self.result
    }

    /// Draws into the pixmap, preparing a renderer when the style or size changed; returns
    /// the pixmap drawn.
    pub fn draw(
        &mut self,
        step: usize,
        style_json: &str,
        width: u32,
        height: u32,
    ) -> Result<&Pixmap, BindingError> {
        let renderer = match self.renderer.take() {
            Some(r) if r.0 == style_json && (r.1, r.2) == (width, height) => r,
            _ => {
                let style = frame_style(style_json)?;
                let steps = self.result.step_data();
                let traj = self
                    .result
                    .trajectory(&steps, &self.result.energy_unit, LOAD_UNIT);
                let r = FrameRenderer::new(&traj, &style, width, height, None)?;
                (style_json.to_owned(), width, height, r)
            }
        };
        let mut pixmap = match self.pixmap.take() {
            Some(p) if (p.width(), p.height()) == (width, height) => p,
            _ => Pixmap::new(width, height).ok_or(RenderError::BadSize { width, height })?,
        };
        let drawn = renderer.3.draw(&mut pixmap, ViewMode::Step(step));
        self.renderer = Some(renderer);
        drawn?;
        Ok(self.pixmap.insert(pixmap))
    }

    /// [`Morph::set_images`] with the binding's error: each image as its straight RGBA bytes,
    /// width and height.
    pub fn prepare_images(
        &mut self,
        (a, a_width, a_height): (&[u8], u32, u32),
        (b, b_width, b_height): (&[u8], u32, u32),
    ) -> Result<(), BindingError> {
        let pa = render::pixmap_from_rgba(a, a_width, a_height)?;
        let pb = render::pixmap_from_rgba(b, b_width, b_height)?;
        let [oa, ob] = &self.outlines;
        self.images = Some(self.result.image_morph_along(
            pa.as_ref(),
            oa.as_deref(),
            pb.as_ref(),
            ob.as_deref(),
            WarpOptions::default(),
        )?);
        Ok(())
    }

    /// The pixels of [`Morph::warp`].
    pub fn warp_frame(&self, step: usize) -> Result<Vec<u8>, BindingError> {
        Ok(straight_rgba(&self.warped(step)?))
    }

    /// The warped images at step `step`, dissolved by the step's share of the morph.
    fn warped(&self, step: usize) -> Result<Pixmap, BindingError> {
        let images = self.images.as_ref().ok_or(BindingError::NoImages)?;
        Ok(self.result.warped_frame(images, step)?)
    }

    /// The bytes of [`Morph::gif`] (`shapes`: style JSON, width, height) or, with `None`, of
    /// [`Morph::warp_gif`].
    pub fn gif_bytes(
        &mut self,
        shapes: Option<(&str, u32, u32)>,
        delay_ms: u32,
    ) -> Result<Vec<u8>, BindingError> {
        let frames = self.begin_gif(shapes, delay_ms)?;
        for _ in 0..frames {
            self.add_gif_frame()?;
        }
        self.end_gif()
    }

    /// [`Morph::gif_begin`] (`shapes`: style JSON, width, height) or, with `None`,
    /// [`Morph::warp_gif_begin`]. A GIF begun before and not ended is dropped.
    pub fn begin_gif(
        &mut self,
        shapes: Option<(&str, u32, u32)>,
        delay_ms: u32,
    ) -> Result<usize, BindingError> {
        self.gif = None;
        let (frames, (width, height)) = match shapes {
            Some((style, width, height)) => {
                frame_style(style)?;
                let frames = GifFrames::Shapes {
                    style: style.to_owned(),
                    width,
                    height,
                };
                (frames, (width, height))
            }
            None => {
                let images = self.images.as_ref().ok_or(BindingError::NoImages)?;
                (GifFrames::Images, images.size())
            }
        };
        let options = GifOptions {
            delay_ms,
            max_pixels: MAX_GIF_PIXELS,
            ..GifOptions::default()
        };
        let count = self.result.steps.len();
        let writer = GifWriter::new(width, height, count, &options)?;
        self.gif = Some(GifInProgress { writer, frames });
        Ok(count)
    }

    /// [`Morph::gif_add`]. An error ends the GIF: it has to be begun again.
    pub fn add_gif_frame(&mut self) -> Result<usize, BindingError> {
        let mut gif = self.gif.take().ok_or(BindingError::NoGif)?;
        let step = gif.writer.written();
        match &gif.frames {
            GifFrames::Shapes {
                style,
                width,
                height,
            } => gif.writer.push(self.draw(step, style, *width, *height)?)?,
            GifFrames::Images => gif.writer.push(&self.warped(step)?)?,
        }
        let written = gif.writer.written();
        self.gif = Some(gif);
        Ok(written)
    }

    /// [`Morph::gif_end`].
    pub fn end_gif(&mut self) -> Result<Vec<u8>, BindingError> {
        let gif = self.gif.take().ok_or(BindingError::NoGif)?;
        Ok(gif.writer.finish()?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::shape;
    use crate::shapes::example_pair;

    fn pair() -> (String, String) {
        let v: serde_json::Value =
            serde_json::from_str(&example_pair("circle-to-ellipse").unwrap()).unwrap();
        (v["a"].to_string(), v["b"].to_string())
    }

    #[test]
    fn morphs_an_example_reporting_every_step() {
        let (a, b) = pair();
        let mut seen = Vec::new();
        let m = run(&a, &b, "", r#"{"max_steps": 40}"#, &mut |k, d| {
            seen.push((k, d));
            true
        })
        .unwrap();
        assert_eq!(seen.len(), m.steps());
        assert!(seen.windows(2).all(|w| w[1].0 == w[0].0 + 1));
        let summary: serde_json::Value = serde_json::from_str(&m.summary()).unwrap();
        assert_eq!(summary["steps"], m.steps());
        assert_eq!(summary["meanDistance"].as_array().unwrap().len(), m.steps());
        // The matched nodes approach their partners: the last mean distance is below the first.
        let d = summary["meanDistance"].as_array().unwrap();
        assert!(d.last().unwrap().as_f64() < d[0].as_f64());
        // The quality of the in-betweens, as the result JSON has it.
        let q = &summary["quality"];
        assert!(q["halfway_area_ratio"].as_f64().unwrap() > 0.0);
        assert_eq!(q, &serde_json::to_value(&m.result().quality).unwrap());
    }

    #[test]
    fn the_chart_comes_as_data_for_the_page_with_a_pinned_run_on_the_same_axes() {
        let (a, b) = pair();
        let long = run(&a, &b, "", r#"{"max_steps": 12}"#, &mut |_, _| true).unwrap();
        let short = run(&a, &b, "", r#"{"max_steps": 4}"#, &mut |_, _| true).unwrap();
        let info: serde_json::Value =
            serde_json::from_str(&short.chart_info(Some(&long), 5, 6).unwrap()).unwrap();
        // The step axis spans the longer run; each series has its run's values and the other's.
        assert_eq!(info["steps"], long.steps().max(short.steps()));
        let series = info["series"].as_array().unwrap();
        assert_eq!(series.len(), 2);
        for s in series {
            assert_eq!(s["values"].as_array().unwrap().len(), short.steps());
            assert_eq!(s["pinned"].as_array().unwrap().len(), long.steps());
        }
        assert!(series[0]["caption"]
            .as_str()
            .unwrap()
            .starts_with("global strain energy"));
        let alone: serde_json::Value =
            serde_json::from_str(&short.chart_info(None, 5, 6).unwrap()).unwrap();
        assert!(alone["pinned_caption"].is_null() && alone["series"][0]["pinned"].is_null());
    }

    #[test]
    fn a_false_progress_cancels_keeping_the_steps_so_far() {
        let (a, b) = pair();
        let m = run(&a, &b, "", "{}", &mut |k, _| k < 3).unwrap();
        assert_eq!(m.result().stop, Stop::Cancelled);
        assert_eq!(m.steps(), 4);
    }

    #[test]
    fn frames_exports_and_errors() {
        let (a, b) = pair();
        let mut m = run(&a, &b, "", r#"{"max_steps": 12}"#, &mut |_, _| true).unwrap();
        m.draw(0, "{}", 120, 100).unwrap();
        let first = m.pixmap.as_ref().unwrap().data().to_vec();
        m.draw(m.steps() - 1, "{}", 120, 100).unwrap();
        assert_eq!(first.len(), 120 * 100 * 4);
        assert_ne!(first, m.pixmap.as_ref().unwrap().data());
        let gif = m
            .gif_bytes(Some((r#"{"color": "charges"}"#, 80, 60)), 50)
            .unwrap();
        assert_eq!(&gif[..6], b"GIF89a");
        let bad = m.draw(m.steps(), "{}", 120, 100).unwrap_err();
        assert!(bad.to_string().contains("does not exist"), "{bad}");
        let style = m.draw(0, r#"{"color": "rainbow"}"#, 120, 100).unwrap_err();
        assert!(style.to_string().starts_with("the frame style"), "{style}");
        let k = run(&a, &b, "", r#"{"k": "stiff"}"#, &mut |_, _| true)
            .err()
            .unwrap();
        assert!(k.to_string().starts_with("the morph parameters"), "{k}");
    }

    /// A fixture's straight RGBA pixels, width and height, as the browser decodes them.
    type Rgba = (Vec<u8>, u32, u32);

    /// The 6-step morph of the traced fixtures ellipse.png → star.png, with their pixels.
    fn fixture_morph() -> (Morph, Rgba, Rgba) {
        use crate::shapes::tests::fixture_rgba;
        let (ea, sb) = (fixture_rgba("ellipse.png"), fixture_rgba("star.png"));
        let trace = |(rgba, w, h): &Rgba, name| {
            crate::shapes::contour_rgba(rgba, *w, *h, name, r#"{"nodes": 30}"#).unwrap()
        };
        let (a, b) = (trace(&ea, "ellipse.png"), trace(&sb, "star.png"));
        let m = run(&a, &b, "", r#"{"max_steps": 6}"#, &mut |_, _| true).unwrap();
        (m, ea, sb)
    }

    fn both<'a>(a: &'a Rgba, b: &'a Rgba) -> [(&'a [u8], u32, u32); 2] {
        [(&a.0, a.1, a.2), (&b.0, b.1, b.2)]
    }

    #[test]
    fn warps_the_fixture_images_along_the_morph() {
        let (mut m, ea, sb) = fixture_morph();
        assert!(matches!(m.warp_frame(0), Err(BindingError::NoImages)));
        let [a, b] = both(&ea, &sb);
        m.prepare_images(a, b).unwrap();
        assert_eq!(m.warp_size(), vec![160, 120]);
        let first = m.warp_frame(0).unwrap();
        let last = m.warp_frame(m.steps() - 1).unwrap();
        assert_eq!(first.len(), 160 * 120 * 4);
        assert_ne!(first, last);
        // The traced shapes bring their objects' outlines, which the warp follows, and the
        // ends are the images (observed: 0.0 levels on average).
        assert!(m.outlines.iter().all(Option::is_some));
        let mean_difference = |x: &[u8], y: &[u8]| {
            x.iter()
                .zip(y)
                .map(|(p, q)| f64::from(p.abs_diff(*q)))
                .sum::<f64>()
                / x.len() as f64
        };
        assert!(mean_difference(&first, &ea.0) <= 0.5);
        assert!(mean_difference(&last, &sb.0) <= 0.5);
        // Pixels that are not width × height × 4 bytes are refused with what they should be.
        let short = m.prepare_images((&ea.0[..40], 160, 120), b).unwrap_err();
        assert!(
            short.to_string().contains("but 160×120 pixels need 76800"),
            "{short}"
        );
        let empty = m.prepare_images((&[], 0, 120), b).unwrap_err();
        assert!(empty.to_string().contains("1 to 16384 pixels"), "{empty}");
    }

    /// Every frame of a GIF: (width, height, delay in centiseconds, RGBA).
    fn gif_frames(bytes: &[u8]) -> Vec<(u16, u16, u16, Vec<u8>)> {
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(bytes).unwrap();
        let mut frames = Vec::new();
        while let Some(f) = decoder.read_next_frame().unwrap() {
            frames.push((f.width, f.height, f.delay, f.buffer.to_vec()));
        }
        frames
    }

    #[test]
    fn the_warped_images_export_as_a_gif_of_every_step() {
        let (mut m, ea, sb) = fixture_morph();
        assert!(matches!(
            m.begin_gif(None, 100),
            Err(BindingError::NoImages)
        ));
        let [a, b] = both(&ea, &sb);
        m.prepare_images(a, b).unwrap();
        let frames = gif_frames(&m.gif_bytes(None, 100).unwrap());
        assert_eq!(frames.len(), m.steps());
        assert!(frames.iter().all(|f| (f.0, f.1) == (160, 120)));
        assert_eq!(frames[0].2, 10);
        // NeuQuant keeps a photograph within a few levels per channel: the first and last
        // frames are the warped images themselves, which differ far more than that.
        let mean_diff = |x: &[u8], y: &[u8]| {
            x.iter()
                .zip(y)
                .map(|(p, q)| p.abs_diff(*q) as f64)
                .sum::<f64>()
                / x.len() as f64
        };
        let (first, last) = (
            m.warp_frame(0).unwrap(),
            m.warp_frame(m.steps() - 1).unwrap(),
        );
        assert!(mean_diff(&frames[0].3, &first) < 4.0);
        assert!(mean_diff(&frames[m.steps() - 1].3, &last) < 4.0);
        assert!(
            mean_diff(&first, &last) > 8.0,
            "{}",
            mean_diff(&first, &last)
        );
    }

    #[test]
    fn a_gif_encoded_frame_by_frame_refuses_a_frame_too_many_or_an_early_end() {
        let (a, b) = pair();
        let mut m = run(&a, &b, "", r#"{"max_steps": 5}"#, &mut |_, _| true).unwrap();
        let style = r#"{"color": "energy-local"}"#;
        let whole = m.gif_bytes(Some((style, 64, 48)), 80).unwrap();
        let count = m.begin_gif(Some((style, 64, 48)), 80).unwrap();
        assert_eq!(count, m.steps());
        for k in 1..=count {
            assert_eq!(m.add_gif_frame().unwrap(), k);
        }
        // A frame past the last is refused, and the GIF that refused it is gone.
        assert!(m.add_gif_frame().is_err());
        assert!(matches!(m.end_gif(), Err(BindingError::NoGif)));
        m.begin_gif(Some((style, 64, 48)), 80).unwrap();
        for _ in 0..count {
            m.add_gif_frame().unwrap();
        }
        assert_eq!(m.end_gif().unwrap(), whole);
        let frames = gif_frames(&whole);
        assert_eq!(frames.len(), count);
        assert!(frames.iter().all(|f| (f.0, f.1) == (64, 48)));
        // A GIF cancelled is gone.
        m.begin_gif(Some((style, 64, 48)), 80).unwrap();
        m.gif_cancel();
        assert!(matches!(m.add_gif_frame(), Err(BindingError::NoGif)));
        // Ended early, the GIF says how many frames it lacks.
        m.begin_gif(Some((style, 64, 48)), 80).unwrap();
        m.add_gif_frame().unwrap();
        let short = m.end_gif().unwrap_err().to_string();
        assert!(
            short.contains(&format!("begun for {count} frames and given 1")),
            "{short}"
        );
        assert!(m.begin_gif(Some(("{\"color\": 1}", 64, 48)), 80).is_err());
        // Past 2²⁸ pixels in all (at least 5 frames of 8000 × 8000), refused before drawing.
        let long = m.begin_gif(Some((style, 8000, 8000)), 80).unwrap_err();
        assert!(
            long.to_string().contains("more than the 256 MiB allowed"),
            "{long}"
        );
    }

    #[test]
    fn given_matches_drive_the_morph() {
        let (a, b) = pair();
        let n = shape(&a).unwrap().len();
        let pairs: Vec<u32> = (0..n as u32).step_by(5).flat_map(|i| [i, i]).collect();
        let matches = crate::analysis::given_matches(&pairs, n, shape(&b).unwrap().len()).unwrap();
        let m = run(&a, &b, &matches, r#"{"max_steps": 5}"#, &mut |_, _| true).unwrap();
        assert_eq!(m.result().matches.pairs.len(), pairs.len() / 2);
    }
}
