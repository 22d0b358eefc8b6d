//! Drawing of shapes, morph frames and teaching pictures into RGBA pixmaps with tiny-skia.
//!
//! The renderer only draws what it is given: plain slices of points and values
//! ([`Trajectory`]), never the dynamics types. Every picture is opaque, so its premultiplied
//! bytes are also plain RGBA and the page can show a pixmap's memory as it is.
//!
//! - Morph frames: [`frame`], [`frame_sequence`], [`draw_frame`], and [`FrameRenderer`] for
//!   animations (static layers drawn once), styled by [`FrameStyle`] ([`ViewMode`],
//!   [`ColorMode`], [`Palette`]).
//! - Teaching pictures: [`mode_view`] (a vibration mode at an amplitude and phase),
//!   [`heatmap`] (the affinity matrix), [`chart`] and [`energy_displacement_chart`] (figure 9).
//! - Shared pieces: [`View`] fits content into a frame; [`Scale`] and [`Palette`] turn values
//!   into colours; [`Legend`] is a colour bar whose [`Tick`]s and caption are public so that
//!   the page and the SVG export can set them in real type. In pixmaps, labels are set in an
//!   embedded subset of DejaVu Sans, rasterised by fontdue (`text.rs`).

mod chart;
mod colormap;
mod colormap_tables;
mod draw;
mod frame;
mod heatmap;
mod legend;
mod mode_view;
mod outline;
mod splat;
mod text;
mod trajectory;
mod view;

#[cfg(test)]
pub(crate) mod test_support;

pub use chart::{
    chart, chart_info, chart_with, compared_energy_displacement_chart, energy_displacement_chart,
    energy_displacement_chart_info, ChartInfo, Series, SeriesInfo,
};
pub use colormap::{lightness, Palette, Scale};
pub(crate) use draw::mix;
pub(crate) use frame::{content_bounds, ink_for, TARGET};
pub use frame::{
    draw_frame, frame, frame_sequence, legend_info, Backdrop, FrameRenderer, FrameStyle,
    LegendInfo, ViewMode, LEGEND_STOPS,
};
pub use heatmap::{heatmap, heatmap_legend, HeatMap};
pub use legend::{format_value, nice_ticks, Legend, Tick};
pub use mode_view::{mode_legend, mode_view, ModeView};
pub use outline::outline;
pub use trajectory::{ColorMode, StepData, Trajectory};
pub use view::{Bounds, PixelRect, View};

use tiny_skia::{Color, Pixmap};

/// Why a picture could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// Width or height is zero or beyond what a pixmap can hold.
    #[error("cannot draw a {width}×{height} picture (width and height must be 1 to 16384 pixels)")]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// A morph without any step.
    #[error("the trajectory has no steps (run the morph first)")]
    NoSteps,
    /// A per-node list whose length is not the number of nodes.
    #[error("{what}: {got} values where {expected} are needed (step {step}; give one value per node, or width × height × 4 bytes)")]
    Length {
        /// Which list.
        what: &'static str,
        /// The step it belongs to.
        step: usize,
        /// Number of nodes.
        expected: usize,
        /// Its length.
        got: usize,
    },
    /// An RGBA buffer whose length is not 4 × width × height.
    #[error("the RGBA buffer has {got} bytes, but {width}×{height} pixels need {expected} (pass 4 bytes a pixel, row after row)")]
    RgbaLength {
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
        /// 4 × width × height.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A NaN or infinite coordinate or value.
    #[error(
        "the {what} contain a non-finite number (the computation diverged or the input is corrupt)"
    )]
    NonFinite {
        /// Which values.
        what: &'static str,
    },
    /// A step index past the end.
    #[error("step {step} does not exist, the morph has {count} steps (pick a step from 0 to {count} - 1)")]
    StepOutOfRange {
        /// Requested step.
        step: usize,
        /// Number of steps.
        count: usize,
    },
    /// A match naming a node that does not exist.
    #[error("match ({a}, {b}) names a node beyond the shapes' {m} and {n} nodes (check the matches file)")]
    PairOutOfRange {
        /// Node of the initial shape.
        a: usize,
        /// Node of the target shape.
        b: usize,
        /// Nodes of the initial shape.
        m: usize,
        /// Nodes of the target shape.
        n: usize,
    },
    /// A heat map of a matrix without rows or columns.
    #[error("the matrix is empty (give at least one row and one column)")]
    EmptyMatrix,
    /// A pixmap of another size than the renderer was prepared for.
    #[error("cannot draw into a {width}×{height} pixmap, the renderer draws {expected_width}×{expected_height} (make the renderer for that size)")]
    TargetSize {
        /// The pixmap's width.
        width: u32,
        /// The pixmap's height.
        height: u32,
        /// The renderer's width.
        expected_width: u32,
        /// The renderer's height.
        expected_height: u32,
    },
    /// A chart asked for no series or more than its two axes can show.
    #[error("a chart shows 1 or 2 series, got {0} (plot at most two quantities at once)")]
    SeriesCount(usize),
    /// A name (palette, colour mode) that is not known.
    #[error("unknown {kind} '{name}' (use {expected})")]
    UnknownName {
        /// What was named.
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names accepted.
        expected: &'static str,
    },
}

/// A pixmap from straight (not premultiplied) RGBA bytes, row by row, as decoders and the
/// browser's `ImageData` give them: the form the image backdrop and the warp take.
pub fn pixmap_from_rgba(rgba: &[u8], width: u32, height: u32) -> Result<Pixmap, RenderError> {
    let mut p = canvas(width, height, [0, 0, 0, 0])?;
    if rgba.len() != p.data().len() {
        return Err(RenderError::RgbaLength {
            width,
            height,
            expected: p.data().len(),
            got: rgba.len(),
        });
    }
    for (px, c) in p.pixels_mut().iter_mut().zip(rgba.chunks_exact(4)) {
        *px = tiny_skia::ColorU8::from_rgba(c[0], c[1], c[2], c[3]).premultiply();
    }
    Ok(p)
}

/// Largest side of a pixmap we allocate, in pixels.
pub const MAX_SIDE: u32 = 16384;

/// Allocates a pixmap filled with `background` (RGBA 0-255).
pub(crate) fn canvas(width: u32, height: u32, background: [u8; 4]) -> Result<Pixmap, RenderError> {
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(RenderError::BadSize { width, height });
    }
    let mut p = Pixmap::new(width, height).ok_or(RenderError::BadSize { width, height })?;
    let [r, g, b, a] = background;
    p.fill(Color::from_rgba8(r, g, b, a));
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba_bytes_become_premultiplied_pixels() {
        let rgba = [200, 100, 50, 255, 200, 100, 50, 128, 9, 9, 9, 0];
        let p = pixmap_from_rgba(&rgba, 3, 1).unwrap();
        let px = p.pixels();
        assert_eq!((px[0].red(), px[0].alpha()), (200, 255));
        // Half transparent: colour scaled by 128/255.
        assert_eq!((px[1].red(), px[1].green(), px[1].alpha()), (100, 50, 128));
        assert_eq!(px[2].red(), 0);
        let back = px[1].demultiply();
        assert!(back.red().abs_diff(200) <= 1);
        assert!(matches!(
            pixmap_from_rgba(&rgba[..8], 3, 1),
            Err(RenderError::RgbaLength {
                width: 3,
                height: 1,
                expected: 12,
                got: 8
            })
        ));
    }
}
