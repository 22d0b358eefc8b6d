//! A contact sheet: a few frames of a morph side by side in one picture, for a page or a
//! print where an animation cannot play (the README's pictures of a morph).

use super::ExportError;
use tiny_skia::{Pixmap, PixmapPaint, Transform};

/// The fewest and the most frames a sheet holds: the two ends at least, and few enough that
/// each stays large enough to see.
pub const SHEET_FRAMES: std::ops::RangeInclusive<usize> = 2..=12;

/// The widest sheet, pixels: twelve frames of 2730 px, past what any viewer shows whole.
pub const MAX_SHEET_WIDTH: u32 = 32_768;

/// The steps a sheet of `frames` pictures shows out of `count` steps: evenly spaced from the
/// first to the last, both included (each step once when there are fewer steps than
/// frames). Refused outside [`SHEET_FRAMES`].
pub fn sheet_steps(count: usize, frames: usize) -> Result<Vec<usize>, ExportError> {
    if !SHEET_FRAMES.contains(&frames) {
        return Err(ExportError::SheetFrames {
            frames,
            least: *SHEET_FRAMES.start(),
            most: *SHEET_FRAMES.end(),
        });
    }
    if count == 0 {
        return Err(ExportError::NoFrames);
    }
    let last = count - 1;
    let mut steps: Vec<usize> = (0..frames)
        .map(|k| ((k * last) as f64 / (frames - 1) as f64).round() as usize)
        .collect();
    steps.dedup();
    Ok(steps)
}

/// The frames side by side, left to right, in one picture as high as they are and as wide
/// as all of them. Every frame must have the first one's size.
pub fn sheet(frames: &[Pixmap]) -> Result<Pixmap, ExportError> {
    let first = frames.first().ok_or(ExportError::NoFrames)?;
    let (w, h) = (first.width(), first.height());
    for (index, f) in frames.iter().enumerate() {
        if (f.width(), f.height()) != (w, h) {
            return Err(ExportError::FrameSize {
                index,
                width: f.width(),
                height: f.height(),
                first_width: w,
                first_height: h,
            });
        }
    }
    let width = w
        .checked_mul(frames.len() as u32)
        .filter(|&t| t <= MAX_SHEET_WIDTH)
        .ok_or(ExportError::SheetTooWide {
            frames: frames.len(),
            width: w,
        })?;
    let mut out = Pixmap::new(width, h).ok_or(ExportError::SheetTooWide {
        frames: frames.len(),
        width: w,
    })?;
    for (k, f) in frames.iter().enumerate() {
        out.draw_pixmap(
            (k as u32 * w) as i32,
            0,
            f.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use tiny_skia::Color;

    #[test]
    fn the_steps_run_evenly_from_the_first_to_the_last() {
        assert_eq!(sheet_steps(13, 5).unwrap(), vec![0, 3, 6, 9, 12]);
        assert_eq!(sheet_steps(2, 2).unwrap(), vec![0, 1]);
        // Fewer steps than frames: each step once.
        assert_eq!(sheet_steps(3, 5).unwrap(), vec![0, 1, 2]);
        assert!(matches!(
            sheet_steps(13, 1),
            Err(ExportError::SheetFrames { frames: 1, .. })
        ));
        assert!(sheet_steps(13, 13).is_err());
        assert!(matches!(sheet_steps(0, 5), Err(ExportError::NoFrames)));
    }

    #[test]
    fn frames_are_placed_left_to_right_at_their_size() {
        let frame = |v: u8| {
            let mut p = Pixmap::new(4, 3).unwrap();
            p.fill(Color::from_rgba8(v, v, v, 255));
            p
        };
        let s = sheet(&[frame(10), frame(20), frame(30)]).unwrap();
        assert_eq!((s.width(), s.height()), (12, 3));
        for (x, v) in [(0, 10), (3, 10), (4, 20), (7, 20), (8, 30), (11, 30)] {
            assert_eq!(s.pixel(x, 2).unwrap().red(), v, "x = {x}");
        }
        let odd = Pixmap::new(5, 3).unwrap();
        assert!(matches!(
            sheet(&[frame(1), odd]),
            Err(ExportError::FrameSize { index: 1, .. })
        ));
        assert!(matches!(sheet(&[]), Err(ExportError::NoFrames)));
    }
}
