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
    /// Largest animation encoded, in pixels over all its frames (frames × width × height):
    /// the file is built in memory at about a byte a pixel. [`MAX_GIF_PIXELS`] by default.
    pub max_pixels: u64,
}

/// Default of [`GifOptions::max_pixels`]: 2³⁰ pixels, a GIF of about 1 GiB (3495 frames of
/// 640×480, 64 of 4096×4096).
pub const MAX_GIF_PIXELS: u64 = 1 << 30;

impl Default for GifOptions {
    /// 200 ms a frame, so the paper's 7-10 step morphs last about two seconds, with a one
    /// second pause on the final shape, looping forever.
    fn default() -> GifOptions {
        GifOptions {
            delay_ms: 200,
            last_delay_ms: Some(1000),
            repeat: GifLoop::Forever,
            max_pixels: MAX_GIF_PIXELS,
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
    let mut writer = GifWriter::new(first.width(), first.height(), frames.len(), options)?;
    for f in frames {
        writer.push(f)?;
    }
    writer.finish()
}

/// An animated GIF encoded one frame at a time, so that a long animation (the warped images
/// of a 200-step morph) never holds more than one frame in memory. The number of frames is
/// fixed up front: the last one shows for [`GifOptions::last_delay_ms`].
pub struct GifWriter {
    encoder: Encoder<Vec<u8>>,
    width: u32,
    height: u32,
    frames: usize,
    written: usize,
    options: GifOptions,
}

fn encoding(e: ::gif::EncodingError) -> ExportError {
    ExportError::Gif(crate::error::one_line(&e.to_string()))
}

impl GifWriter {
    /// A GIF of `frames` frames of `width` × `height` pixels, header written.
    pub fn new(
        width: u32,
        height: u32,
        frames: usize,
        options: &GifOptions,
    ) -> Result<GifWriter, ExportError> {
        if frames == 0 {
            return Err(ExportError::NoFrames);
        }
        let (Ok(gw), Ok(gh)) = (u16::try_from(width), u16::try_from(height)) else {
            return Err(ExportError::GifTooLarge { width, height });
        };
        let pixels = (frames as u64).saturating_mul(u64::from(width) * u64::from(height));
        if pixels > options.max_pixels {
            return Err(ExportError::GifTooLong {
                frames,
                width,
                height,
                mib: pixels.div_ceil(1 << 20),
                max_mib: options.max_pixels >> 20,
            });
        }
        let mut encoder = Encoder::new(Vec::new(), gw, gh, &[]).map_err(encoding)?;
        match options.repeat {
            GifLoop::Forever => encoder.set_repeat(Repeat::Infinite).map_err(encoding)?,
            GifLoop::Plays(n) if n > 1 => encoder
                .set_repeat(Repeat::Finite(n - 1))
                .map_err(encoding)?,
            GifLoop::Plays(_) => {}
        }
        Ok(GifWriter {
            encoder,
            width,
            height,
            frames,
            written: 0,
            options: *options,
        })
    }

    /// Number of frames the animation was begun with.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Number of frames encoded so far.
    pub fn written(&self) -> usize {
        self.written
    }

    /// Encodes the next frame: its own palette, quantised with NeuQuant past 256 colours.
    pub fn push(&mut self, frame: &Pixmap) -> Result<(), ExportError> {
        if self.written == self.frames {
            return Err(ExportError::FrameCount {
                expected: self.frames,
                given: self.written + 1,
            });
        }
        if (frame.width(), frame.height()) != (self.width, self.height) {
            return Err(ExportError::FrameSize {
                index: self.written,
                width: frame.width(),
                height: frame.height(),
                first_width: self.width,
                first_height: self.height,
            });
        }
        // Both sides fit u16: checked in `new`.
        let (gw, gh) = (self.width as u16, self.height as u16);
        let mut rgba = super::straight_rgba(frame);
        let mut f = Frame::from_rgba_speed(gw, gh, &mut rgba, NEUQUANT_SPEED);
        let ms = if self.written + 1 == self.frames {
            self.options.last_delay_ms.unwrap_or(self.options.delay_ms)
        } else {
            self.options.delay_ms
        };
        f.delay = centiseconds(ms);
        self.encoder.write_frame(&f).map_err(encoding)?;
        self.written += 1;
        Ok(())
    }

    /// The GIF file, once every frame is in.
    pub fn finish(self) -> Result<Vec<u8>, ExportError> {
        if self.written != self.frames {
            return Err(ExportError::FrameCount {
                expected: self.frames,
                given: self.written,
            });
        }
        self.encoder.into_inner().map_err(encoding)
    }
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
            ..GifOptions::default()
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
        assert!(matches!(
            GifWriter::new(70_000, 4, 1, &GifOptions::default()),
            Err(ExportError::GifTooLarge { width: 70_000, .. })
        ));
        // 65 frames of 4096×4096 are one frame past 2³⁰ pixels; 64 fit.
        assert_eq!(
            GifWriter::new(4096, 4096, 65, &GifOptions::default()).err(),
            Some(ExportError::GifTooLong {
                frames: 65,
                width: 4096,
                height: 4096,
                mib: 1040,
                max_mib: 1024
            })
        );
        assert!(GifWriter::new(4096, 4096, 64, &GifOptions::default()).is_ok());
        assert_eq!(centiseconds(0), 2);
        assert_eq!(centiseconds(1000), 100);
    }

    #[test]
    fn a_gif_written_frame_by_frame_holds_the_last_frame_longer_and_loops() {
        let o = circle_to_flower(30, 5);
        let frames = frame_sequence(
            &o.trajectory(&o.steps()),
            &FrameStyle::default(),
            96,
            72,
            None,
        )
        .unwrap();
        let mut writer = GifWriter::new(96, 72, frames.len(), &GifOptions::default()).unwrap();
        for (k, f) in frames.iter().enumerate() {
            assert_eq!(writer.written(), k);
            writer.push(f).unwrap();
        }
        assert_eq!(writer.frames(), frames.len());
        let bytes = writer.finish().unwrap();
        let mut dec = ::gif::DecodeOptions::new()
            .read_info(bytes.as_slice())
            .unwrap();
        let mut delays = Vec::new();
        while let Some(f) = dec.read_next_frame().unwrap() {
            delays.push(f.delay);
        }
        // The defaults: 200 ms a frame, one second on the final shape, looping forever.
        assert_eq!(delays, [20, 20, 20, 20, 100]);
        assert_eq!(dec.repeat(), Repeat::Infinite);
    }

    #[test]
    fn a_frame_writer_refuses_a_frame_too_many_or_too_few() {
        let frame = Pixmap::new(4, 4).unwrap();
        let mut writer = GifWriter::new(4, 4, 1, &GifOptions::default()).unwrap();
        writer.push(&frame).unwrap();
        assert_eq!(
            writer.push(&frame).unwrap_err(),
            ExportError::FrameCount {
                expected: 1,
                given: 2
            }
        );
        let short = GifWriter::new(4, 4, 2, &GifOptions::default()).unwrap();
        assert_eq!(
            short.finish().unwrap_err(),
            ExportError::FrameCount {
                expected: 2,
                given: 0
            }
        );
        assert_eq!(
            GifWriter::new(4, 4, 0, &GifOptions::default()).err(),
            Some(ExportError::NoFrames)
        );
    }
}
