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
use super::{canvas, text, RenderError};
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
    let mut pixmap = canvas(width, height, [0, 0, 0, 0])?;
    draw_frame(&mut pixmap, traj, style, backdrop)?;
    Ok(pixmap)
}

/// One frame per step (`style.view` replaced by each step in turn), for an animation.
pub fn frame_sequence(
    traj: &Trajectory,
    style: &FrameStyle,
    width: u32,
    height: u32,
    backdrop: Option<Backdrop>,
) -> Result<Vec<Pixmap>, RenderError> {
    (0..traj.steps.len())
        .map(|k| {
            let s = FrameStyle {
                view: ViewMode::Step(k),
                ..*style
            };
            frame(traj, &s, width, height, backdrop)
        })
        .collect()
}

/// Draws a frame into an existing pixmap, replacing its content (the page redraws into one
/// pixmap per animation).
pub fn draw_frame(
    target: &mut Pixmap,
    traj: &Trajectory,
    style: &FrameStyle,
    backdrop: Option<Backdrop>,
) -> Result<(), RenderError> {
    traj.validate(style.color)?;
    let count = traj.steps.len();
    if let ViewMode::Step(k) = style.view {
        if k >= count {
            return Err(RenderError::StepOutOfRange { step: k, count });
        }
    }
    let (w, h) = (target.width(), target.height());
    let ts = text::scale_for(w, h);
    let s = ts as f32;
    let bg = style.background.unwrap_or(style.palette.background());
    let ink = ink_for(bg);
    let faint = draw::mix(ink, bg, 0.7);
    target.fill(tiny_skia::Color::from_rgba8(bg[0], bg[1], bg[2], 255));

    let top = (text::height(ts) + 8 * ts) as f64;
    let bottom = if style.legend {
        (legend::height(ts) + 8 * ts) as f64
    } else {
        0.0
    };
    let area = PixelRect {
        x: 0.0,
        y: top,
        width: w as f64,
        height: (h as f64 - top - bottom).max(1.0),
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
        target.draw_pixmap(0, 0, b.image, &paint, view.transform(), None);
    }
    let (a_px, b_px) = (px(traj.a), px(traj.b));
    if style.matches {
        let lines: Vec<_> = traj
            .pairs
            .iter()
            .map(|&(i, j)| (a_px[i], b_px[j]))
            .collect();
        draw::segments(target, &lines, faint, 0.75 * s);
    }
    let scale = traj.scale(style.color);
    let colors_of = |k: usize| -> Vec<[u8; 4]> {
        let v = traj.values(k, style.color);
        let c: Vec<[u8; 4]> = v.iter().map(|&x| style.palette.color(scale.t(x))).collect();
        if style.color.per_node() {
            c
        } else {
            vec![c[0]; traj.a.len()]
        }
    };
    let lw = style.line_width.max(0.1) * s;
    match style.view {
        ViewMode::Step(k) => {
            draw::polyline(
                target,
                &a_px,
                traj.closed,
                faint,
                0.75 * s,
                Some((4.0 * s, 3.0 * s)),
            );
            draw::polyline(target, &b_px, traj.closed, faint, 0.75 * s, None);
            let nodes = px(traj.steps[k].nodes);
            let colors = colors_of(k);
            draw::polyline_per_node(target, &nodes, &colors, traj.closed, lw);
            draw::dots_per_node(target, &nodes, &colors, lw * 0.9);
        }
        ViewMode::OnionSkin => {
            for k in 0..count {
                let nodes = px(traj.steps[k].nodes);
                draw::polyline_per_node(target, &nodes, &colors_of(k), traj.closed, lw * 0.75);
            }
        }
    }
    if style.markers {
        draw::markers(target, &a_px, Marker::Ring, 3.5 * s, ink);
        draw::markers(target, &b_px, Marker::Square, 2.5 * s, TARGET);
    }
    draw_header(target, traj, style, ink, faint, ts);
    if style.legend {
        let lg = Legend {
            title: style.color.title(),
            unit: traj.unit(style.color),
            scale,
            palette: style.palette,
        };
        let lh = legend::height(ts) as f64;
        let lw = (w as f64 * 0.6).clamp(1.0, 480.0 * ts as f64);
        let la = PixelRect {
            x: 12.0 * ts as f64,
            y: h as f64 - lh - 6.0 * ts as f64,
            width: lw.min(w as f64 - 24.0 * ts as f64).max(1.0),
            height: lh,
        };
        legend::draw(target, &lg, la, ink, ts);
    }
    Ok(())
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

/// The top line: the marker key on the left, what is shown on the right.
fn draw_header(
    target: &mut Pixmap,
    traj: &Trajectory,
    style: &FrameStyle,
    ink: [u8; 4],
    faint: [u8; 4],
    ts: u32,
) {
    let s = ts as f32;
    let y = (4 * ts) as i32;
    let cy = y as f32 + 3.5 * s;
    let mut x = 10.0 * s;
    if style.legend && style.markers {
        draw::markers(target, &[(x, cy)], Marker::Ring, 3.5 * s, ink);
        text::draw(target, (x + 8.0 * s) as i32, y, "initial", ts, ink);
        x += 8.0 * s + text::width("initial", ts) as f32 + 14.0 * s;
        draw::markers(target, &[(x, cy)], Marker::Square, 2.5 * s, TARGET);
        text::draw(target, (x + 8.0 * s) as i32, y, "target", ts, ink);
        x += 8.0 * s + text::width("target", ts) as f32 + 14.0 * s;
        if style.matches {
            draw::segments(target, &[((x - 4.0 * s, cy), (x + 8.0 * s, cy))], faint, s);
            text::draw(target, (x + 12.0 * s) as i32, y, "match", ts, ink);
        }
    }
    let n = traj.steps.len();
    let label = match style.view {
        ViewMode::Step(k) => format!(
            "step {k} of {}, mean distance {:.1} px",
            n - 1,
            traj.steps[k].mean_distance
        ),
        ViewMode::OnionSkin => format!("steps 0 to {}", n - 1),
    };
    let lx = target.width() as i32 - text::width(&label, ts) as i32 - (10 * ts) as i32;
    if lx as f32 > x + 60.0 * s || !(style.legend && style.markers) {
        text::draw(target, lx.max(0), y, &label, ts, ink);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::test_support::{
        changed_pixels, circle_to_flower, mean_abs_difference, Owned,
    };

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
    fn assert_like_reference(p: &Pixmap, name: &str) {
        let path = format!("{}/src/render/testdata/{name}", env!("CARGO_MANIFEST_DIR"));
        if std::env::var_os("PHYSMORPH_BLESS").is_some() {
            p.save_png(&path).unwrap();
        }
        let reference = Pixmap::load_png(&path).unwrap();
        let mean = mean_abs_difference(p, &reference);
        let off = changed_pixels(p, &reference, 48);
        let allowed = (p.width() * p.height()) as usize / 200;
        assert!(
            mean < 1.0 && off <= allowed,
            "{name}: mean {mean}, {off} pixels off"
        );
    }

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
        // The image fills the fitted view; far from every contour it shows through.
        let c = p.pixel(100, 30).unwrap();
        assert_eq!((c.red(), c.green(), c.blue()), (200, 30, 30));
    }
}
