//! One vibration mode drawn on its shape: node i at X_i + a cos(φ) φ_i, with φ_i the mode's
//! (u_i, v_i) scaled so that the node moving most moves by a pixels. Stepping φ through a
//! period animates the mode (method.md §9, teaching views).

use super::colormap::{Palette, Scale};
use super::draw::{self, Marker};
use super::frame::ink_for;
use super::legend::{self, Legend};
use super::view::{Bounds, PixelRect, View};
use super::{canvas, splat, text, RenderError};
use crate::geometry::Point;
use tiny_skia::Pixmap;

/// A mode shape to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeView<'a> {
    /// The shape at rest, in pixels.
    pub nodes: &'a [Point],
    /// Whether the contour is closed.
    pub closed: bool,
    /// The mode vector, layout [u_1..u_m, v_1..v_m] (method.md §0), any scale.
    pub mode: &'a [f64],
    /// Largest node displacement, in pixels, at phase 0.
    pub amplitude: f64,
    /// Phase φ in radians; the displacement is amplitude · cos φ.
    pub phase: f64,
    /// A line describing the mode (e.g. "mode 7, ω² = 0.12"), printed at the top.
    pub label: &'a str,
    /// Whether to draw any text: the label and the colour bar ([`mode_legend`]). Without, the
    /// mode takes the whole picture and a page writes both itself. Without the `font` feature
    /// no picture has text, whatever this says.
    pub labels: bool,
}

/// The colour bar of a mode view: each node's share of the largest displacement, 0 to 1.
pub fn mode_legend(palette: Palette) -> Legend<'static> {
    Legend {
        title: "share of the largest displacement",
        unit: "",
        scale: Scale { min: 0.0, max: 1.0 },
        palette,
    }
}

/// Draws the mode: the rest shape dashed and faint, a faint line from each node at rest to
/// where the mode moves it, and the displaced shape coloured by each node's share of the
/// largest displacement (constant over the phase, so an animation does not flicker). The view
/// holds both extremes of the motion, so every phase is drawn at the same scale.
pub fn mode_view(
    mv: &ModeView,
    palette: Palette,
    width: u32,
    height: u32,
) -> Result<Pixmap, RenderError> {
    let m = mv.nodes.len();
    if mv.mode.len() != 2 * m {
        return Err(RenderError::Length {
            what: "mode",
            step: 0,
            expected: 2 * m,
            got: mv.mode.len(),
        });
    }
    let finite = mv.nodes.iter().all(|p| p.is_finite())
        && mv.mode.iter().all(|v| v.is_finite())
        && mv.amplitude.is_finite()
        && mv.phase.is_finite();
    if !finite {
        return Err(RenderError::NonFinite { what: "mode view" });
    }
    let dirs: Vec<Point> = (0..m)
        .map(|i| Point::new(mv.mode[i], mv.mode[m + i]))
        .collect();
    let largest = dirs.iter().map(|d| d.norm()).fold(0.0, f64::max);
    let unit = if largest > 0.0 { 1.0 / largest } else { 0.0 };
    let extreme = |sign: f64| -> Vec<Point> {
        mv.nodes
            .iter()
            .zip(&dirs)
            .map(|(&p, &d)| p + d * (sign * mv.amplitude * unit))
            .collect()
    };
    let content = Bounds::of(
        mv.nodes
            .iter()
            .copied()
            .chain(extreme(1.0))
            .chain(extreme(-1.0)),
    )
    .unwrap_or(Bounds::of_image(1, 1));

    let bg = palette.background();
    let (ink, faint) = (ink_for(bg), draw::mix(ink_for(bg), bg, 0.7));
    let mut p = canvas(width, height, bg)?;
    let ts = text::scale_for(width, height);
    let s = ts as f32;
    let (header, band) = (
        (text::height(ts) + 8 * ts) as f64,
        legend::height(ts) as f64 + 8.0 * s as f64,
    );
    // The label and the colour bar take at most half the picture, else neither is drawn: the
    // mode itself stays visible in a small view.
    let labels = mv.labels && text::AVAILABLE && header + band <= height as f64 / 2.0;
    let (top, lh) = if labels { (header, band) } else { (0.0, 0.0) };
    let area = PixelRect {
        x: 0.0,
        y: top,
        width: width as f64,
        height: (height as f64 - top - lh).max(1.0),
    };
    let view = View::fit(content, area, 12.0 * ts as f64);
    let px =
        |pts: &[Point]| -> Vec<(f32, f32)> { pts.iter().map(|&q| view.apply_f32(q)).collect() };
    let rest = px(mv.nodes);
    let moved = px(&extreme(mv.phase.cos()));
    draw::polyline(&mut p, &rest, mv.closed, faint, s, Some((4.0 * s, 3.0 * s)));
    let spokes: Vec<_> = rest.iter().copied().zip(moved.iter().copied()).collect();
    draw::segments(&mut p, &spokes, faint, 0.75 * s);
    let share: Vec<f64> = dirs.iter().map(|d| d.norm() * unit).collect();
    let colors: Vec<[u8; 4]> = share.iter().map(|&t| palette.color(t)).collect();
    splat::polyline(&mut p, &moved, &colors, mv.closed, 2.0 * s);
    splat::discs(&mut p, &moved, &colors, 2.0 * s);
    draw::markers(&mut p, &rest, Marker::Ring, 2.0 * s, faint);
    if !labels {
        return Ok(p);
    }
    text::draw(&mut p, (10 * ts) as i32, (4 * ts) as i32, mv.label, ts, ink);
    let bar = legend::height(ts) as f64;
    let la = PixelRect {
        x: 12.0 * ts as f64,
        y: height as f64 - bar - 6.0 * ts as f64,
        width: (width as f64 * 0.6).clamp(1.0, 480.0 * ts as f64),
        height: bar,
    };
    legend::draw(&mut p, &mode_legend(palette), la, ink, ts);
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::ellipse;
    use crate::render::test_support::changed_pixels;

    // Compares labelled pictures: the typeface is needed.
    #[cfg(feature = "font")]
    #[test]
    fn without_labels_the_mode_takes_the_whole_picture() {
        // A tall ellipse, so that the picture's height sets the scale.
        let nodes = ellipse(Point::new(100.0, 100.0), 30.0, 50.0, 0.0, 24);
        let mode: Vec<f64> = nodes
            .iter()
            .map(|p| p.x - 100.0)
            .chain(nodes.iter().map(|p| p.y - 100.0))
            .collect();
        let draw = |labels| {
            let mv = ModeView {
                nodes: &nodes,
                closed: true,
                mode: &mode,
                amplitude: 10.0,
                phase: 0.0,
                labels,
                label: "a label",
            };
            mode_view(&mv, Palette::Viridis, 200, 200).unwrap()
        };
        // Rows with any ink: with the label above and the colour bar below, the first and
        // the last rows are text; without, only the shape is drawn, and it spans the height
        // but for the view's 12 px margins (less the nodes' discs).
        let inked = |p: &Pixmap| -> Vec<u32> {
            (0..200)
                .filter(|&y| {
                    (0..200).any(|x| {
                        let q = p.pixel(x, y).unwrap();
                        q.red().min(q.green()).min(q.blue()) < 240
                    })
                })
                .collect()
        };
        let (with, without) = (inked(&draw(true)), inked(&draw(false)));
        assert!(with[0] < 8 && *with.last().unwrap() > 185, "{with:?}");
        let (top, bottom) = (without[0], *without.last().unwrap());
        assert!(
            top >= 8 && bottom <= 192 && bottom - top >= 170,
            "{top} {bottom}"
        );
        assert_eq!(mode_legend(Palette::Viridis).scale.max, 1.0);
    }

    #[test]
    fn phase_moves_the_shape_and_half_a_period_mirrors_it() {
        let nodes = ellipse(Point::new(100.0, 100.0), 50.0, 50.0, 0.0, 24);
        // A pure horizontal stretch: u_i = x_i − 100, v_i = 0.
        let mut mode: Vec<f64> = nodes.iter().map(|p| p.x - 100.0).collect();
        mode.extend(std::iter::repeat_n(0.0, 24));
        let at = |phase: f64| {
            let mv = ModeView {
                nodes: &nodes,
                closed: true,
                mode: &mode,
                amplitude: 20.0,
                phase,
                labels: true,
                label: "stretch",
            };
            mode_view(&mv, Palette::Viridis, 200, 200).unwrap()
        };
        let (p0, p_quarter, p_half) = (
            at(0.0),
            at(std::f64::consts::FRAC_PI_2),
            at(std::f64::consts::PI),
        );
        assert!(changed_pixels(&p0, &p_quarter, 32) > 200);
        assert!(changed_pixels(&p0, &p_half, 32) > 200);
        // At phase 0 the shape is stretched sideways: the coloured line reaches further left
        // than at phase π, where it is squeezed. Viridis colours have blue < 160, unlike the
        // white background and the faint grey (189) of the rest shape; rows 30-140 avoid the
        // label and the legend.
        let leftmost = |p: &Pixmap| {
            (0..200)
                .find(|&x| (30..140).any(|y| p.pixel(x, y).unwrap().blue() < 160))
                .unwrap()
        };
        assert!(leftmost(&p0) + 10 < leftmost(&p_half));
    }

    #[test]
    fn refuses_a_mode_of_the_wrong_length() {
        let nodes = ellipse(Point::new(0.0, 0.0), 5.0, 5.0, 0.0, 6);
        let mv = ModeView {
            nodes: &nodes,
            closed: true,
            mode: &[0.0; 6],
            amplitude: 1.0,
            phase: 0.0,
            labels: true,
            label: "",
        };
        assert!(matches!(
            mode_view(&mv, Palette::Grey, 50, 50),
            Err(RenderError::Length {
                expected: 12,
                got: 6,
                ..
            })
        ));
    }
}
