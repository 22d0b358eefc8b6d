//! Morph frames: the initial and target nodes (a ring and a square), the match lines, the
//! intermediate shape(s) coloured by local strain energy, global strain energy or load
//! magnitude, a colour-bar legend with its unit, and optionally the image behind.
//!
//! One view is fitted to the whole trajectory (every step, both shapes and the image), so
//! successive frames of an animation line up. Frames are opaque, so tiny-skia's premultiplied
//! RGBA equals plain RGBA and the page can hand the pixmap's bytes to `putImageData` as they
//! are.

use super::colormap::Palette;
use super::draw::{self, Marker};
use super::legend::{self, Legend};
use super::trajectory::{ColorMode, Trajectory};
use super::view::{Bounds, PixelRect, View};
use super::{canvas, splat, text, RenderError};
use crate::geometry::Point;
use serde::{Deserialize, Serialize};
use tiny_skia::{FilterQuality, Pixmap, PixmapPaint, PixmapRef};

/// Which shapes a frame shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ViewMode {
    /// One intermediate shape (index into the steps), over faint outlines of both shapes.
    Step(usize),
    /// Every step at once, overlapping (the paper's figures 7, 8, 11 and 14).
    OnionSkin,
}

/// How a morph frame is drawn (shared by the PNG frames and the SVG export).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FrameStyle {
    /// Which shapes to show.
    pub view: ViewMode,
    /// What colours the shapes.
    pub color: ColorMode,
    /// The colour map.
    pub palette: Palette,
    /// Draw the initial (ring) and target (square) nodes.
    pub markers: bool,
    /// Draw a line between each matched pair.
    pub matches: bool,
    /// Draw the colour bar with its caption, and the marker key.
    pub legend: bool,
    /// Draw text at all: the step label, and with `legend` the key and the colour bar. The
    /// page sets it false and writes these in HTML, in the browser's own fonts
    /// ([`legend_info`] gives it the bar's caption, ticks and colours). Without the `font`
    /// feature (the wasm layer's build) no frame has text, whatever this says. Text takes at
    /// most half a frame's height: in a small frame the colour bar is left out first, then
    /// the header's text.
    pub labels: bool,
    /// Background RGBA; `None` takes the palette's own ([`Palette::background`]).
    pub background: Option<[u8; 4]>,
    /// Width of the contour lines in pixels, at text scale 1 (larger frames scale it).
    pub line_width: f32,
}

impl Default for FrameStyle {
    fn default() -> FrameStyle {
        FrameStyle {
            view: ViewMode::OnionSkin,
            color: ColorMode::EnergyLocal,
            palette: Palette::Viridis,
            markers: true,
            matches: true,
            legend: true,
            labels: true,
            background: None,
            line_width: 2.0,
        }
    }
}

/// An image drawn behind the shapes, its pixel (i, j) covering [i, i+1] × [j, j+1] of the
/// shapes' pixel coordinates.
#[derive(Clone, Copy, Debug)]
pub struct Backdrop<'a> {
    /// The image.
    pub image: PixmapRef<'a>,
    /// Its opacity, 0 (invisible) to 1.
    pub opacity: f32,
}

/// Colour of the target nodes' squares: an orange that reads on white and on near-black.
pub(crate) const TARGET: [u8; 4] = [230, 85, 13, 255];

/// Text and outline colour for a background: dark on light ones, light on dark ones.
pub(crate) fn ink_for(background: [u8; 4]) -> [u8; 4] {
    let [r, g, b, _] = background;
    if super::colormap::lightness([r, g, b]) > 50.0 {
        [34, 34, 34, 255]
    } else {
        [232, 232, 232, 255]
    }
}

/// A new `width`×`height` frame of `traj` drawn as `style` says.
pub fn frame(
    traj: &Trajectory,
    style: &FrameStyle,
    width: u32,
    height: u32,
    backdrop: Option<Backdrop>,
) -> Result<Pixmap, RenderError> {
    FrameRenderer::new(traj, style, width, height, backdrop)?.render(style.view)
}

/// One frame per step (`style.view` replaced by each step in turn), for an animation.
pub fn frame_sequence(
    traj: &Trajectory,
    style: &FrameStyle,
    width: u32,
    height: u32,
    backdrop: Option<Backdrop>,
) -> Result<Vec<Pixmap>, RenderError> {
    let r = FrameRenderer::new(traj, style, width, height, backdrop)?;
    (0..r.len()).map(|k| r.render(ViewMode::Step(k))).collect()
}

/// Draws a frame into an existing pixmap of any size, replacing its content.
pub fn draw_frame(
    target: &mut Pixmap,
    traj: &Trajectory,
    style: &FrameStyle,
    backdrop: Option<Backdrop>,
) -> Result<(), RenderError> {
    FrameRenderer::new(traj, style, target.width(), target.height(), backdrop)?
        .draw(target, style.view)
}

/// A trajectory prepared for drawing many frames of one size, as an animation does: every
/// layer that does not change from step to step (background, image, match lines, outlines,
/// markers, legend, key) is drawn once into a base picture, and each frame copies it and
/// draws the moving shape and its label on top. The colour scale spans every step.
pub struct FrameRenderer {
    base: Pixmap,
    steps: Vec<StepPicture>,
    closed: bool,
    ink: [u8; 4],
    ts: u32,
    line_width: f32,
    key_end: f32,
    labels: bool,
}

/// Stops of [`LegendInfo::colors`]: enough that a CSS gradient through them matches the
/// palette's own interpolation to a grey level.
pub const LEGEND_STOPS: usize = 32;

/// A frame's colour bar for a page to draw itself ([`FrameStyle::labels`] false): the same
/// caption, scale, ticks and colours as the bar the frame would draw.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LegendInfo {
    /// "quantity (unit)".
    pub caption: String,
    /// The caption with the unit's detail after its first ':' or ',' left out.
    pub short_caption: String,
    /// The values at the bar's two ends.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// About `count` labelled positions on the bar ([`Legend::ticks`]).
    pub ticks: Vec<super::legend::Tick>,
    /// [`LEGEND_STOPS`] RGB colours evenly along the bar, low end first.
    pub colors: Vec<[u8; 3]>,
}

/// The colour bar of `traj` drawn with `style`, about `count` ticks.
pub fn legend_info(
    traj: &Trajectory,
    style: &FrameStyle,
    count: usize,
) -> Result<LegendInfo, RenderError> {
    traj.validate(style.color)?;
    let legend = Legend {
        title: style.color.title(),
        unit: traj.unit(style.color),
        scale: traj.scale(style.color),
        palette: style.palette,
    };
    Ok(LegendInfo::of(&legend, count))
}

impl LegendInfo {
    /// The colour bar `legend` for a page to draw itself, about `count` ticks.
    pub fn of(legend: &Legend, count: usize) -> LegendInfo {
        let colors = (0..LEGEND_STOPS)
            .map(|k| {
                let [r, g, b, _] = legend.palette.color(k as f64 / (LEGEND_STOPS - 1) as f64);
                [r, g, b]
            })
            .collect();
        LegendInfo {
            caption: legend.caption(),
            short_caption: super::legend::short_caption(legend.title, legend.unit),
            min: legend.scale.min,
            max: legend.scale.max,
            ticks: legend.ticks(count),
            colors,
        }
    }
}

/// One step, in pixels and colour levels.
struct StepPicture {
    nodes: Vec<(f32, f32)>,
    colors: Vec<[u8; 4]>,
    label: String,
}

impl FrameRenderer {
    /// Prepares `traj` for `width`×`height` frames drawn as `style` says (its `view` is chosen
    /// per frame). Errors: invalid trajectory, or a size no pixmap can have.
    pub fn new(
        traj: &Trajectory,
        style: &FrameStyle,
        width: u32,
        height: u32,
        backdrop: Option<Backdrop>,
    ) -> Result<FrameRenderer, RenderError> {
        traj.validate(style.color)?;
        let bg = style.background.unwrap_or(style.palette.background());
        let mut base = canvas(width, height, [bg[0], bg[1], bg[2], 255])?;
        let ts = text::scale_for(width, height);
        let s = ts as f32;
        let ink = ink_for(bg);
        let faint = draw::mix(ink, bg, 0.7);
        // The text's rows take what they need, but never more than half the picture: in a small
        // frame the colour bar goes first, then the header's text, so that the morph itself
        // stays visible (a 120 × 100 frame would keep 20 px for it with both).
        let half = height as f64 / 2.0;
        let header = (text::height(ts) + 8 * ts) as f64;
        let band = (legend::height(ts) + 8 * ts) as f64;
        let labels = style.labels && text::AVAILABLE && header <= half;
        let top = if labels { header } else { 8.0 * ts as f64 };
        let legend = style.legend && labels && header + band <= half;
        let bottom = if legend { band } else { 0.0 };
        let area = PixelRect {
            x: 0.0,
            y: top,
            width: width as f64,
            height: (height as f64 - top - bottom).max(1.0),
        };
        let view = View::fit(content_bounds(traj, backdrop), area, 12.0 * ts as f64);
        let px =
            |pts: &[Point]| -> Vec<(f32, f32)> { pts.iter().map(|&p| view.apply_f32(p)).collect() };

        if let Some(b) = backdrop {
            let paint = PixmapPaint {
                opacity: b.opacity.clamp(0.0, 1.0),
                quality: FilterQuality::Bilinear,
                ..PixmapPaint::default()
            };
            base.draw_pixmap(0, 0, b.image, &paint, view.transform(), None);
        }
        let (a_px, b_px) = (px(traj.a), px(traj.b));
        if style.matches {
            let lines: Vec<_> = traj
                .pairs
                .iter()
                .map(|&(i, j)| (a_px[i], b_px[j]))
                .collect();
            draw::segments(&mut base, &lines, faint, 0.75 * s);
        }
        let dash = Some((4.0 * s, 3.0 * s));
        draw::polyline(&mut base, &a_px, traj.closed, faint, 0.75 * s, dash);
        draw::polyline(&mut base, &b_px, traj.closed, faint, 0.75 * s, None);
        if style.markers {
            draw::markers(&mut base, &a_px, Marker::Ring, 3.5 * s, ink);
            draw::markers(&mut base, &b_px, Marker::Square, 2.5 * s, TARGET);
        }
        let key_end = if legend && style.markers {
            draw_key(&mut base, style.matches, ink, faint, ts)
        } else {
            0.0
        };
        let scale = traj.scale(style.color);
        if legend {
            let lg = Legend {
                title: style.color.title(),
                unit: traj.unit(style.color),
                scale,
                palette: style.palette,
            };
            let lh = legend::height(ts) as f64;
            let lw = (width as f64 * 0.6).clamp(1.0, 480.0 * ts as f64);
            let la = PixelRect {
                x: 12.0 * ts as f64,
                y: height as f64 - lh - 6.0 * ts as f64,
                width: lw.min(width as f64 - 24.0 * ts as f64).max(1.0),
                height: lh,
            };
            legend::draw(&mut base, &lg, la, ink, ts);
        }
        let last = traj.steps.len() - 1;
        let steps = traj
            .steps
            .iter()
            .enumerate()
            .map(|(k, st)| {
                let values = traj.values(k, style.color);
                let color = |v: f64| style.palette.color(scale.t(v));
                let colors = if style.color.per_node() {
                    values.iter().map(|&v| color(v)).collect()
                } else {
                    vec![color(values[0]); st.nodes.len()]
                };
                StepPicture {
                    nodes: px(st.nodes),
                    colors,
                    label: format!(
                        "step {k} of {last}, mean distance {:.1} px",
                        st.mean_distance
                    ),
                }
            })
            .collect();
        Ok(FrameRenderer {
            base,
            steps,
            closed: traj.closed,
            ink,
            ts,
            line_width: style.line_width.max(0.1) * s,
            key_end,
            labels,
        })
    }

    /// Number of steps.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Always false: a renderer is only made from a trajectory with steps.
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Width and height of the frames, in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.base.width(), self.base.height())
    }

    /// A new pixmap holding the frame of `view`.
    pub fn render(&self, view: ViewMode) -> Result<Pixmap, RenderError> {
        let mut p = self.base.clone();
        self.draw(&mut p, view)?;
        Ok(p)
    }

    /// Draws the frame of `view` into `target`, which must have the renderer's size.
    pub fn draw(&self, target: &mut Pixmap, view: ViewMode) -> Result<(), RenderError> {
        let (w, h) = self.size();
        if (target.width(), target.height()) != (w, h) {
            return Err(RenderError::TargetSize {
                width: target.width(),
                height: target.height(),
                expected_width: w,
                expected_height: h,
            });
        }
        let count = self.steps.len();
        target.data_mut().copy_from_slice(self.base.data());
        let label = match view {
            ViewMode::Step(k) => {
                let st = self
                    .steps
                    .get(k)
                    .ok_or(RenderError::StepOutOfRange { step: k, count })?;
                let lw = self.line_width;
                splat::polyline(target, &st.nodes, &st.colors, self.closed, lw);
                splat::discs(target, &st.nodes, &st.colors, lw * 0.9);
                st.label.clone()
            }
            ViewMode::OnionSkin => {
                for st in &self.steps {
                    let lw = self.line_width * 0.75;
                    splat::polyline(target, &st.nodes, &st.colors, self.closed, lw);
                }
                format!("steps 0 to {}", count - 1)
            }
        };
        let ts = self.ts;
        let lx = w as i32 - text::width(&label, ts) as i32 - (10 * ts) as i32;
        if self.labels && lx as f32 > self.key_end + 20.0 * ts as f32 {
            text::draw(target, lx, (4 * ts) as i32, &label, ts, self.ink);
        }
        Ok(())
    }
}

/// Everything a frame of `traj` must show: every step, both shapes and the backdrop image.
pub(crate) fn content_bounds(traj: &Trajectory, backdrop: Option<Backdrop>) -> Bounds {
    let pts = traj
        .a
        .iter()
        .chain(traj.b)
        .chain(traj.steps.iter().flat_map(|s| s.nodes))
        .copied();
    let shapes = Bounds::of(pts).unwrap_or(Bounds::of_image(1, 1));
    match backdrop {
        Some(b) => shapes.union(Bounds::of_image(b.image.width(), b.image.height())),
        None => shapes,
    }
}

/// The marker key at the top left, as much of it as fits in the picture's width: "initial" and
/// "target", then "match"; returns where it ends (x, pixels; 0 when nothing fits).
fn draw_key(target: &mut Pixmap, matches: bool, ink: [u8; 4], faint: [u8; 4], ts: u32) -> f32 {
    let s = ts as f32;
    let y = (4 * ts) as i32;
    let cy = y as f32 + text::height(ts) as f32 / 2.0;
    let x0 = 10.0 * s;
    let x_target = x0 + 8.0 * s + text::width("initial", ts) as f32 + 14.0 * s;
    let end_target = x_target + 8.0 * s + text::width("target", ts) as f32;
    let x_match = end_target + 14.0 * s;
    let end_match = x_match + 12.0 * s + text::width("match", ts) as f32;
    let room = target.width() as f32 - 10.0 * s;
    if end_target > room {
        return 0.0;
    }
    draw::markers(target, &[(x0, cy)], Marker::Ring, 3.5 * s, ink);
    text::draw(target, (x0 + 8.0 * s) as i32, y, "initial", ts, ink);
    draw::markers(target, &[(x_target, cy)], Marker::Square, 2.5 * s, TARGET);
    text::draw(target, (x_target + 8.0 * s) as i32, y, "target", ts, ink);
    if !matches || end_match > room {
        return end_target;
    }
    let segment = ((x_match - 4.0 * s, cy), (x_match + 8.0 * s, cy));
    draw::segments(target, &[segment], faint, s);
    text::draw(target, (x_match + 12.0 * s) as i32, y, "match", ts, ink);
    end_match
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::test_support::{changed_pixels, circle_to_flower, Owned};

    #[test]
    fn successive_frames_differ() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let frames = frame_sequence(&t, &FrameStyle::default(), 240, 180, None).unwrap();
        assert_eq!(frames.len(), 6);
        for w in frames.windows(2) {
            // Below the header (whose step label changes anyway), the last and smallest move,
            // under a pixel at this size, still shifts far more than 100 anti-aliased pixels.
            let body = tiny_skia::IntRect::from_xywh(0, 20, 240, 160).unwrap();
            let (p, q) = (
                w[0].clone_rect(body).unwrap(),
                w[1].clone_rect(body).unwrap(),
            );
            let n = changed_pixels(&p, &q, 16);
            assert!(n > 100, "{n}");
        }
    }

    /// A frame's text stays inside it: with a unit as long as the page's, at any width, no ink
    /// (the text's dark grey) reaches the frame's last columns, where a cut caption ended.
    #[test]
    fn no_text_runs_off_the_frame() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let mut t = o.trajectory(&steps);
        t.energy_unit =
            "normalised: E = U'KU (eq. 23, no factor 1/2), U in units of the shape's size";
        let ink = |p: &Pixmap, x: u32, y: u32| {
            let c = p.pixel(x, y).unwrap();
            c.red() < 90 && c.red() == c.green() && c.green() == c.blue()
        };
        for width in [120, 160, 240, 320, 480, 640] {
            for height in [120, 200, 480] {
                let p = frame(&t, &FrameStyle::default(), width, height, None).unwrap();
                let right = (width - 3..width).any(|x| (0..height).any(|y| ink(&p, x, y)));
                assert!(!right, "text reaches the right edge at {width} x {height}");
                let bottom = (height - 2..height).any(|y| (0..width).any(|x| ink(&p, x, y)));
                assert!(
                    !bottom,
                    "text reaches the bottom edge at {width} x {height}"
                );
            }
        }
    }

    /// Without labels a frame has no text: its header rows, where the key and the step label
    /// go, are background, and no colour bar is drawn; legend_info describes the bar instead.
    // Compares labelled pictures: the typeface is needed.
    #[cfg(feature = "font")]
    #[test]
    fn without_labels_the_page_gets_the_bar_to_draw_itself() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let style = FrameStyle {
            labels: false,
            view: ViewMode::Step(3),
            ..FrameStyle::default()
        };
        let bare = frame(&t, &style, 320, 240, None).unwrap();
        let bg = Palette::Viridis.background();
        for y in 0..6 {
            for x in 0..320 {
                let c = bare.pixel(x, y).unwrap();
                assert_eq!(
                    [c.red(), c.green(), c.blue()],
                    [bg[0], bg[1], bg[2]],
                    "({x}, {y})"
                );
            }
        }
        let labelled = frame(
            &t,
            &FrameStyle {
                labels: true,
                ..style
            },
            320,
            240,
            None,
        )
        .unwrap();
        assert_ne!(bare.data(), labelled.data());
        let info = legend_info(&t, &style, 5).unwrap();
        let scale = t.scale(style.color);
        assert_eq!((info.min, info.max), (scale.min, scale.max));
        assert!(info.caption.starts_with("local strain energy"));
        assert!(info
            .caption
            .starts_with(&info.short_caption[..info.short_caption.len() - 1]));
        assert_eq!(info.colors.len(), LEGEND_STOPS);
        let [r, g, b, _] = Palette::Viridis.color(0.0);
        assert_eq!(info.colors[0], [r, g, b]);
        assert!(!info.ticks.is_empty() && info.ticks.iter().all(|k| (0.0..=1.0).contains(&k.t)));
    }

    #[test]
    fn colour_mode_changes_the_picture() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let pics: Vec<Pixmap> = ColorMode::ALL
            .iter()
            .map(|&color| {
                let style = FrameStyle {
                    color,
                    ..FrameStyle::default()
                };
                frame(&t, &style, 240, 180, None).unwrap()
            })
            .collect();
        // Same geometry, different colours: most of the drawn contour pixels change.
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let n = changed_pixels(&pics[i], &pics[j], 16);
            assert!(n > 500, "{i} {j}: {n}");
        }
    }

    #[test]
    fn frames_are_opaque_and_show_the_palette() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let style = FrameStyle {
            view: ViewMode::Step(5),
            ..FrameStyle::default()
        };
        let p = frame(&t, &style, 240, 180, None).unwrap();
        assert!(p.pixels().iter().all(|c| c.alpha() == 255));
        // The highest local energy is at the last step: viridis' yellow end must appear.
        let yellow = p
            .pixels()
            .iter()
            .filter(|c| c.red() > 200 && c.green() > 180 && c.blue() < 90)
            .count();
        assert!(yellow > 10, "{yellow}");
    }

    /// Compares with a reference PNG in `src/render/testdata` (regenerate with
    /// `PHYSMORPH_BLESS=1 cargo test`, then look at it). The tolerance absorbs anti-aliasing
    /// differences between tiny-skia's SIMD and scalar pipelines: on average under one grey
    /// level, and at most 0.5 % of the pixels off by more than 48 levels.
    #[cfg(feature = "font")]
    fn assert_like_reference(p: &Pixmap, name: &str) {
        let path = format!("{}/src/render/testdata/{name}", env!("CARGO_MANIFEST_DIR"));
        if std::env::var_os("PHYSMORPH_BLESS").is_some() {
            p.save_png(&path).unwrap();
        }
        let reference = Pixmap::load_png(&path).unwrap();
        let mean = crate::render::test_support::mean_abs_difference(p, &reference);
        let off = changed_pixels(p, &reference, 48);
        let allowed = (p.width() * p.height()) as usize / 200;
        assert!(
            mean < 1.0 && off <= allowed,
            "{name}: mean {mean}, {off} pixels off"
        );
    }

    // Compares labelled pictures: the typeface is needed.
    #[cfg(feature = "font")]
    #[test]
    fn onion_skin_matches_its_reference_image() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let style = FrameStyle {
            palette: Palette::Grey,
            ..FrameStyle::default()
        };
        assert_like_reference(
            &frame(&t, &style, 240, 200, None).unwrap(),
            "onion_grey.png",
        );
        let style = FrameStyle {
            view: ViewMode::Step(3),
            color: ColorMode::Charges,
            ..FrameStyle::default()
        };
        assert_like_reference(
            &frame(&t, &style, 240, 200, None).unwrap(),
            "step3_charges.png",
        );
    }

    #[test]
    fn bad_input_is_refused() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let style = FrameStyle {
            view: ViewMode::Step(6),
            ..FrameStyle::default()
        };
        assert_eq!(
            frame(&t, &style, 240, 180, None).unwrap_err(),
            RenderError::StepOutOfRange { step: 6, count: 6 }
        );
        let owned = Owned {
            charges: vec![vec![1.0]; 6],
            ..o.clone()
        };
        let style = FrameStyle {
            color: ColorMode::Charges,
            ..FrameStyle::default()
        };
        let owned_steps = owned.steps();
        assert!(matches!(
            frame(&owned.trajectory(&owned_steps), &style, 240, 180, None),
            Err(RenderError::Length { .. })
        ));
    }

    /// Without the typeface (the wasm layer's build) a frame that asks for labels is drawn as
    /// one that does not, pixel for pixel: no room kept for text that will not come.
    #[cfg(not(feature = "font"))]
    #[test]
    fn without_the_typeface_labels_change_nothing() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let with = FrameStyle::default();
        let without = FrameStyle {
            labels: false,
            ..FrameStyle::default()
        };
        let (a, b) = (
            frame(&t, &with, 320, 240, None).unwrap(),
            frame(&t, &without, 320, 240, None).unwrap(),
        );
        assert_eq!(a.data(), b.data());
    }

    /// A frame too small for its text rows leaves out the colour bar (then the header) rather
    /// than squeeze the morph: at 120 × 100 the labelled frame is the one without a legend,
    /// and its first and last steps differ.
    #[cfg(feature = "font")]
    #[test]
    fn a_small_frame_keeps_room_for_the_morph() {
        let o = circle_to_flower(40, 6);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let at = |step, legend| {
            let style = FrameStyle {
                view: ViewMode::Step(step),
                legend,
                ..FrameStyle::default()
            };
            frame(&t, &style, 120, 100, None).unwrap()
        };
        assert_eq!(at(0, true).data(), at(0, false).data());
        assert!(changed_pixels(&at(0, true), &at(5, true), 16) > 100);
        // A large frame keeps both.
        let big = |legend| {
            let style = FrameStyle {
                legend,
                ..FrameStyle::default()
            };
            frame(&t, &style, 640, 480, None).unwrap()
        };
        assert_ne!(big(true).data(), big(false).data());
    }

    #[test]
    fn backdrop_shows_behind_the_shapes() {
        let o = circle_to_flower(40, 3);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        let mut img = Pixmap::new(300, 300).unwrap();
        img.fill(tiny_skia::Color::from_rgba8(200, 30, 30, 255));
        let backdrop = Backdrop {
            image: img.as_ref(),
            opacity: 1.0,
        };
        let style = FrameStyle {
            legend: false,
            ..FrameStyle::default()
        };
        let p = frame(&t, &style, 200, 200, Some(backdrop)).unwrap();
        // The image fills the fitted view; far from every contour (below the header's row of
        // text, above the circle) it shows through.
        let c = p.pixel(100, 45).unwrap();
        assert_eq!((c.red(), c.green(), c.blue()), (200, 30, 30));
    }
}
