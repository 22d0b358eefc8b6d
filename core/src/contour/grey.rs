//! The grey-level field the contour is traced on: one `f32` per pixel, 0 (black) to 255 (white).
//!
//! Grey is Rec. 709 luma of the stored (gamma-encoded) values, Y = 0.2126 R + 0.7152 G +
//! 0.0722 B, the same weights as `image`'s `to_luma8`, but kept unrounded so that the page's
//! RGBA buffers and the CLI's decoded files give the same field.
//!
//! Transparency: when an image has real transparency (some pixel with alpha ≤ 127 and some with
//! alpha ≥ 128), the object is what is opaque, so the field is the alpha channel itself; colour
//! under transparent pixels is arbitrary (often black) and would otherwise decide the contour.

use ::image::{DynamicImage, ImageBuffer, Luma};

/// Rec. 709 luma weights for R, G, B, in ten-thousandths.
const LUMA: [u32; 3] = [2126, 7152, 722];

/// Largest accepted blur, in pixels (σ of the Gaussian): beyond it, objects smear into each other
/// and the filter's cost grows with σ.
pub const MAX_BLUR: f32 = 20.0;

/// A grey-level image, row-major, values in [0, 255].
#[derive(Clone, Debug, PartialEq)]
pub struct GreyField {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` values, row after row.
    pub data: Vec<f32>,
}

impl GreyField {
    /// The grey field of a decoded image.
    pub fn from_image(img: &DynamicImage) -> GreyField {
        let (width, height) = (img.width(), img.height());
        let data = match img {
            DynamicImage::ImageLuma8(b) => from_samples(b.as_raw(), 1),
            DynamicImage::ImageLumaA8(b) => from_samples(b.as_raw(), 2),
            DynamicImage::ImageRgb8(b) => from_samples(b.as_raw(), 3),
            DynamicImage::ImageRgba8(b) => from_samples(b.as_raw(), 4),
            other => from_samples(other.to_rgba8().as_raw(), 4),
        };
        GreyField {
            width,
            height,
            data,
        }
    }

    /// The grey field of an RGBA8 buffer (4 bytes a pixel, row-major, as a canvas's
    /// `getImageData` gives). The caller checks that the length is `4 × width × height`.
    pub(crate) fn from_rgba(rgba: &[u8], width: u32, height: u32) -> GreyField {
        GreyField {
            width,
            height,
            data: from_samples(rgba, 4),
        }
    }

    /// The field smoothed by a Gaussian of standard deviation `sigma` pixels (`image`'s
    /// separable filter, edges clamped). The caller checks that `sigma` is in (0, [`MAX_BLUR`]].
    pub(crate) fn blurred(&self, sigma: f32) -> GreyField {
        let buffer: Option<ImageBuffer<Luma<f32>, &[f32]>> =
            ImageBuffer::from_raw(self.width, self.height, &self.data[..]);
        match buffer {
            Some(b) => GreyField {
                width: self.width,
                height: self.height,
                data: ::image::imageops::blur(&b, sigma).into_raw(),
            },
            None => self.clone(),
        }
    }

    /// Value at pixel (x, y), which must be inside the image.
    pub fn at(&self, x: u32, y: u32) -> f32 {
        self.data[y as usize * self.width as usize + x as usize]
    }
}

/// Grey values from interleaved 8-bit samples with 1 (L), 2 (LA), 3 (RGB) or 4 (RGBA) channels.
fn from_samples(samples: &[u8], channels: usize) -> Vec<f32> {
    let alpha_channel = channels == 2 || channels == 4;
    if alpha_channel && has_transparency(samples, channels) {
        return samples
            .chunks_exact(channels)
            .map(|p| f32::from(p[channels - 1]))
            .collect();
    }
    match channels {
        1 | 2 => samples
            .chunks_exact(channels)
            .map(|p| f32::from(p[0]))
            .collect(),
        // Integer weights: exact sums, so a grey pixel (R = G = B) keeps its level exactly.
        _ => samples
            .chunks_exact(channels)
            .map(|p| {
                let y = LUMA[0] * u32::from(p[0])
                    + LUMA[1] * u32::from(p[1])
                    + LUMA[2] * u32::from(p[2]);
                y as f32 / 10_000.0
            })
            .collect(),
    }
}

fn has_transparency(samples: &[u8], channels: usize) -> bool {
    let (mut clear, mut opaque) = (false, false);
    for p in samples.chunks_exact(channels) {
        let a = p[channels - 1];
        clear |= a <= 127;
        opaque |= a >= 128;
        if clear && opaque {
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use ::image::{GrayImage, Rgb, RgbImage, RgbaImage};

    #[test]
    fn luma_weights_match_the_image_crate() {
        let rgb = RgbImage::from_fn(16, 16, |x, y| {
            Rgb([(x * 16) as u8, (y * 16) as u8, ((x + y) * 8) as u8])
        });
        let img = DynamicImage::ImageRgb8(rgb);
        let field = GreyField::from_image(&img);
        let reference = img.to_luma8();
        for (f, r) in field.data.iter().zip(reference.as_raw()) {
            // image rounds to an integer level; we keep the exact value.
            assert!((f - f32::from(*r)).abs() <= 0.5 + 1e-3, "{f} vs {r}");
        }
    }

    #[test]
    fn rgba_buffer_and_decoded_image_agree() {
        let rgba = RgbaImage::from_fn(9, 7, |x, y| {
            ::image::Rgba([(x * 20) as u8, (y * 30) as u8, 77, 255])
        });
        let a = GreyField::from_image(&DynamicImage::ImageRgba8(rgba.clone()));
        let b = GreyField::from_rgba(rgba.as_raw(), 9, 7);
        let c = GreyField::from_image(&DynamicImage::ImageRgb8(
            DynamicImage::ImageRgba8(rgba).to_rgb8(),
        ));
        assert_eq!(a, b);
        assert_eq!(a, c);
    }

    #[test]
    fn transparency_makes_alpha_the_field() {
        // Black object colour on transparent black: luma would see nothing.
        let rgba = RgbaImage::from_fn(8, 8, |x, _| {
            ::image::Rgba([0, 0, 0, if x < 4 { 0 } else { 255 }])
        });
        let f = GreyField::from_rgba(rgba.as_raw(), 8, 8);
        assert_eq!(f.at(0, 3), 0.0);
        assert_eq!(f.at(6, 3), 255.0);
        // Uniform partial opacity is not transparency: colour decides.
        let rgba = RgbaImage::from_fn(8, 8, |x, _| {
            let v = if x < 4 { 10 } else { 200 };
            ::image::Rgba([v, v, v, 200])
        });
        let f = GreyField::from_rgba(rgba.as_raw(), 8, 8);
        assert!((f.at(0, 0) - 10.0).abs() < 1e-3 && (f.at(7, 0) - 200.0).abs() < 1e-3);
    }

    #[test]
    fn blur_keeps_mean_and_smooths_a_step() {
        let img = GrayImage::from_fn(40, 40, |x, _| Luma([if x < 20 { 0 } else { 255 }]));
        let f = GreyField::from_image(&DynamicImage::ImageLuma8(img));
        let b = f.blurred(2.0);
        let mean = |g: &GreyField| g.data.iter().sum::<f32>() / g.data.len() as f32;
        // Clamped edges and a symmetric kernel preserve the mean of an antisymmetric step.
        assert!((mean(&f) - mean(&b)).abs() < 0.5);
        // The step now rises over several pixels, monotonically.
        let row: Vec<f32> = (0..40).map(|x| b.at(x, 20)).collect();
        assert!(row.windows(2).all(|w| w[1] >= w[0] - 1e-3));
        assert!(row[18] > 5.0 && row[18] < 127.5 && row[21] > 127.5 && row[21] < 250.0);
    }
}
