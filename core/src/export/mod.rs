//! Exports, each a one-liner for the CLI and the page: PNG bytes of a pixmap, an animated GIF
//! of a frame sequence, a contact sheet of a few frames side by side, an SVG of the contours
//! and nodes, and JSON of any result value.

mod gif;
mod png;
mod sheet;
mod svg;

pub use self::gif::{gif, GifLoop, GifOptions, GifWriter, MAX_GIF_PIXELS};
pub use self::png::frame_file_name;
#[cfg(feature = "png")]
pub use self::png::png;
pub use self::sheet::{sheet, sheet_steps, SHEET_FRAMES};
pub use self::svg::svg;

use crate::render::RenderError;
use tiny_skia::Pixmap;

/// The pixels of a pixmap as straight-alpha 8-bit RGBA, row by row: what PNG, GIF and a
/// canvas's ImageData hold. tiny-skia stores premultiplied alpha, which equals straight alpha
/// where a pixel is opaque, as every core picture is but for the rare translucent pixel.
pub fn straight_rgba(pixmap: &Pixmap) -> Vec<u8> {
    pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect()
}

/// Why an export could not be written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExportError {
    /// The PNG encoder failed.
    #[error("could not encode the PNG: {0} (report this as a bug)")]
    Png(String),
    /// The GIF encoder failed.
    #[error("could not encode the GIF: {0} (report this as a bug)")]
    Gif(String),
    /// An animation without frames.
    #[error("no frames to animate (the morph produced no steps)")]
    NoFrames,
    /// Frames of different sizes in one animation.
    #[error("frame {index} is {width}×{height}, frame 0 is {first_width}×{first_height} (draw every frame at the same size)")]
    FrameSize {
        /// The offending frame.
        index: usize,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// Width of frame 0.
        first_width: u32,
        /// Height of frame 0.
        first_height: u32,
    },
    /// A frame-by-frame GIF given another number of frames than it was begun with.
    #[error("the GIF was begun for {expected} frames and given {given} (add exactly {expected}, one per step)")]
    FrameCount {
        /// Frames announced to [`GifWriter::new`].
        expected: usize,
        /// Frames given.
        given: usize,
    },
    /// A picture larger than the GIF format can describe.
    #[error("a GIF cannot be {width}×{height} (use at most 65535 pixels a side)")]
    GifTooLarge {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
    },
    /// An animation past [`GifOptions::max_pixels`].
    #[error("a GIF of {frames} frames of {width}×{height} pixels would take about {mib} MiB, more than the {max_mib} MiB allowed (draw the frames smaller, or stop the morph in fewer steps)")]
    GifTooLong {
        /// Frames asked for.
        frames: usize,
        /// Their width.
        width: u32,
        /// Their height.
        height: u32,
        /// The GIF's size at a byte a pixel, MiB.
        mib: u64,
        /// The limit, MiB.
        max_mib: u64,
    },
    /// Serialisation to JSON failed.
    /// A contact sheet of a number of frames outside [`SHEET_FRAMES`].
    #[error("a sheet holds {least} to {most} frames, not {frames} (give a count in that range)")]
    SheetFrames {
        /// The count asked for.
        frames: usize,
        /// The fewest allowed.
        least: usize,
        /// The most allowed.
        most: usize,
    },
    /// A contact sheet wider than a picture may be.
    #[error("a sheet of {frames} frames {width} pixels wide is too wide (draw the frames smaller, or show fewer)")]
    SheetTooWide {
        /// Frames on the sheet.
        frames: usize,
        /// The width of one frame, pixels.
        width: u32,
    },
    #[error("could not write the JSON: {0} (report this as a bug)")]
    Json(String),
    /// The data to export could not be drawn.
    #[error(transparent)]
    Render(#[from] RenderError),
}

/// A value (a morph result, a shape, matches...) as pretty-printed JSON ending in a newline,
/// the form the CLI writes and the page offers for download (shared/cli.md).
pub fn json<T: serde::Serialize + ?Sized>(value: &T) -> Result<String, ExportError> {
    let mut s = serde_json::to_string_pretty(value)
        .map_err(|e| ExportError::Json(crate::error::one_line(&e.to_string())))?;
    s.push('\n');
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Point, Shape};

    #[test]
    fn json_round_trips_a_value() {
        let s = Shape::new(vec![
            Point::new(0.0, 0.0),
            Point::new(0.0, 10.5),
            Point::new(10.0, 10.0),
        ])
        .unwrap();
        let text = json(&s).unwrap();
        assert!(text.ends_with("}\n"));
        let back: Shape = serde_json::from_str(&text).unwrap();
        assert_eq!(back, s);
    }
}
