//! Animated GIF export of a frame sequence (the `gif` crate). Frames of at most 256 colours
//! keep their exact colours; richer ones (warped images) are quantised per frame with NeuQuant
//! (the `color_quant` crate).

use super::ExportError;
use ::gif::{Encoder, Frame, Repeat};
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

/// How often an animation plays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GifLoop {
    /// Over and over.
    Forever,
    /// This many times in all (0 and 1 both mean once, without looping).
    Plays(u16),
}

/// Timing of an animated GIF.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct GifOptions {
    /// Time each frame shows, in milliseconds. GIF counts in hundredths of a second, so it is
    /// rounded to 10 ms, and raised to 20 ms because browsers show shorter delays as 100 ms.
    pub delay_ms: u32,
    /// Time the last frame shows before the animation loops, in milliseconds (same rounding);
    /// `None` for `delay_ms`.
    pub last_delay_ms: Option<u32>,
    /// How often the animation plays.
    pub repeat: GifLoop,
}

impl Default for GifOptions {
    /// 200 ms a frame, so the paper's 7-10 step morphs last about two seconds, with a one
    /// second pause on the final shape, looping forever.
    fn default() -> GifOptions {
        GifOptions {
            delay_ms: 200,
            last_delay_ms: Some(1000),
            repeat: GifLoop::Forever,
        }
    }
}

/// NeuQuant sampling factor: 1 is best and slowest, 30 fastest; 10 is the usual trade-off.
const NEUQUANT_SPEED: i32 = 10;

fn centiseconds(ms: u32) -> u16 {
    (ms.div_ceil(10).max(2)).min(u16::MAX as u32) as u16
}

/// The GIF file of an animation of `frames`, all of the same size.
pub fn gif(frames: &[Pixmap], options: &GifOptions) -> Result<Vec<u8>, ExportError> {
    let first = frames.first().ok_or(ExportError::NoFrames)?;
    let (w, h) = (first.width(), first.height());
    if let Some((index, f)) = frames
        .iter()
        .enumerate()
        .find(|(_, f)| (f.width(), f.height()) != (w, h))
    {
        return Err(ExportError::FrameSize {
            index,
            width: f.width(),
            height: f.height(),
            first_width: w,
            first_height: h,
        });
    }
    let (Ok(gw), Ok(gh)) = (u16::try_from(w), u16::try_from(h)) else {
        return Err(ExportError::GifTooLarge {
            width: w,
            height: h,
        });
    };
    let err = |e: ::gif::EncodingError| ExportError::Gif(crate::error::one_line(&e.to_string()));
    let mut out = Vec::new();
    {
        let mut enc = Encoder::new(&mut out, gw, gh, &[]).map_err(err)?;
        match options.repeat {
            GifLoop::Forever => enc.set_repeat(Repeat::Infinite).map_err(err)?,
            GifLoop::Plays(n) if n > 1 => enc.set_repeat(Repeat::Finite(n - 1)).map_err(err)?,
            GifLoop::Plays(_) => {}
        }
        let last = frames.len() - 1;
        for (k, f) in frames.iter().enumerate() {
            let mut rgba = super::straight_rgba(f);
            let mut frame = Frame::from_rgba_speed(gw, gh, &mut rgba, NEUQUANT_SPEED);
            let ms = if k == last {
                options.last_delay_ms.unwrap_or(options.delay_ms)
            } else {
                options.delay_ms
            };
            frame.delay = centiseconds(ms);
            enc.write_frame(&frame).map_err(err)?;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::test_support::circle_to_flower;
    use crate::render::{frame_sequence, FrameStyle};

    #[test]
    fn gif_decodes_with_one_frame_per_step_and_its_timing() {
        let o = circle_to_flower(30, 5);
        let steps = o.steps();
        let frames = frame_sequence(
            &o.trajectory(&steps),
            &FrameStyle::default(),
            160,
            120,
            None,
        )
        .unwrap();
        let options = GifOptions {
            delay_ms: 150,
            last_delay_ms: None,
            repeat: GifLoop::Plays(3),
        };
        let bytes = gif(&frames, &options).unwrap();
        let mut opts = ::gif::DecodeOptions::new();
        opts.set_color_output(::gif::ColorOutput::RGBA);
        let mut dec = opts.read_info(bytes.as_slice()).unwrap();
        let mut decoded = Vec::new();
        while let Some(f) = dec.read_next_frame().unwrap() {
            assert_eq!(f.delay, 15);
            assert_eq!((f.width, f.height), (160, 120));
            decoded.push(f.buffer.to_vec());
        }
        assert_eq!(decoded.len(), 5);
        assert_eq!(dec.repeat(), Repeat::Finite(2));
        // Quantisation to 256 colours moves a channel by a few levels at most on anti-aliased
        // edges, and the frames are mostly background: under 3 levels on average.
        for (d, f) in decoded.iter().zip(&frames) {
            let diff: u64 = d
                .iter()
                .zip(f.data())
                .map(|(a, b)| a.abs_diff(*b) as u64)
                .sum();
            assert!((diff as f64 / d.len() as f64) < 3.0);
        }
    }

    #[test]
    fn refuses_empty_and_mismatched_sequences() {
        assert_eq!(
            gif(&[], &GifOptions::default()).unwrap_err(),
            ExportError::NoFrames
        );
        let frames = [Pixmap::new(4, 4).unwrap(), Pixmap::new(4, 5).unwrap()];
        assert!(matches!(
            gif(&frames, &GifOptions::default()),
            Err(ExportError::FrameSize { index: 1, .. })
        ));
        assert_eq!(centiseconds(0), 2);
        assert_eq!(centiseconds(1000), 100);
    }
}
