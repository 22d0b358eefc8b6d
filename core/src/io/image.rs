//! Decoding of image files (PNG with the feature `png`; JPEG, GIF and BMP with `all-formats`)
//! under explicit limits. A build without `png` (the wasm layer's) decodes no file: its callers
//! hand the core RGBA pixels that the browser decoded.
//!
//! Decoding is delegated to the `image` crate. What this module adds is the policy: the header is
//! read first and the pixel size checked against [`DecodeLimits`] before any pixel buffer is
//! allocated, so a 100000×100000 header costs nothing; the decoder's own allocation limit then
//! bounds memory; a JPEG cut short is refused; the Exif orientation is applied, as browsers do;
//! an animated GIF gives its first frame; and every failure becomes an [`ImageError`]
//! whose message says what to do.

use crate::error::one_line;
use ::image::error::{ImageFormatHint, LimitErrorKind};
use ::image::{DynamicImage, ImageDecoder, ImageFormat, ImageReader};
use std::io::Cursor;

/// The formats this build decodes, as the error messages name them.
#[cfg(feature = "all-formats")]
pub const FORMATS: &str = "PNG, JPEG, GIF or BMP";
/// The formats this build decodes, as the error messages name them (PNG only; without the
/// feature `png` none, and [`decode`] refuses every file with [`ImageError::NoDecoder`]).
#[cfg(not(feature = "all-formats"))]
pub const FORMATS: &str = "PNG";

/// Largest accepted width and height by default, in pixels.
pub const DEFAULT_MAX_SIDE: u32 = 8192;

/// Largest memory the decoder may allocate by default, in bytes (512 MiB: an 8192×8192 RGBA8
/// image takes 256 MiB).
pub const DEFAULT_MAX_BYTES: u64 = 512 * 1024 * 1024;

/// Bounds on what [`decode`] accepts. `Default`: 8192×8192 pixels, 512 MiB.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DecodeLimits {
    /// Largest accepted width, in pixels.
    pub max_width: u32,
    /// Largest accepted height, in pixels.
    pub max_height: u32,
    /// Largest memory the decoder may allocate, in bytes.
    pub max_bytes: u64,
}

impl Default for DecodeLimits {
    fn default() -> DecodeLimits {
        DecodeLimits {
            max_width: DEFAULT_MAX_SIDE,
            max_height: DEFAULT_MAX_SIDE,
            max_bytes: DEFAULT_MAX_BYTES,
        }
    }
}

/// Why an image file could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ImageError {
    /// This build decodes no image file (it was built without the feature `png`).
    #[error("this build of physmorph decodes no image files (give it the pixels as RGBA)")]
    NoDecoder,
    /// No bytes at all.
    #[error("the image file is empty (give a {formats} file)", formats = FORMATS)]
    Empty,
    /// The bytes start like no format we know.
    #[error("the file is not a {formats} image (convert it to one of these)", formats = FORMATS)]
    UnknownFormat,
    /// A known format that this build does not decode.
    #[error("{0} images are not supported here (convert the image to {formats})", formats = FORMATS)]
    UnsupportedFormat(String),
    /// The header announces more pixels than the limits allow.
    #[error("the image is {width}×{height} pixels, more than the {max_width}×{max_height} allowed (scale it down)")]
    TooLarge {
        /// Width claimed by the header.
        width: u32,
        /// Height claimed by the header.
        height: u32,
        /// Largest accepted width.
        max_width: u32,
        /// Largest accepted height.
        max_height: u32,
    },
    /// Decoding would need more memory than allowed.
    #[error("decoding the image needs more than {max_bytes} bytes of memory (scale it down)")]
    TooMuchMemory {
        /// The memory limit that was hit, in bytes.
        max_bytes: u64,
    },
    /// The header says the image has no pixels.
    #[error("the image has no pixels ({width}×{height}) (give an image with content)")]
    NoPixels {
        /// Width claimed by the header.
        width: u32,
        /// Height claimed by the header.
        height: u32,
    },
    /// The data is damaged or cut short.
    #[error("the {format} image is damaged or truncated: {detail} (re-export or re-download it)")]
    Corrupt {
        /// The format detected from the file's first bytes.
        format: String,
        /// The decoder's own description of the problem.
        detail: String,
    },
}

/// Decode an image file's bytes (format guessed from its first bytes, not from a file name).
pub fn decode(bytes: &[u8], limits: &DecodeLimits) -> Result<DynamicImage, ImageError> {
    if !cfg!(feature = "png") {
        return Err(ImageError::NoDecoder);
    }
    if bytes.is_empty() {
        return Err(ImageError::Empty);
    }
    let format = ::image::guess_format(bytes).map_err(|_| ImageError::UnknownFormat)?;
    let name = format_name(format);
    if !format.reading_enabled() {
        return Err(ImageError::UnsupportedFormat(name));
    }
    if format == ImageFormat::Jpeg && !jpeg_is_complete(bytes) {
        return Err(ImageError::Corrupt {
            format: name,
            detail: "the data stops before the end-of-image marker".to_string(),
        });
    }
    let corrupt = |e| from_image_error(e, &name, limits);
    // The header is parsed without size limits so that an oversized image is reported with its
    // size; only then do the limits go to the decoder.
    let mut reader = ImageReader::with_format(Cursor::new(bytes), format);
    reader.no_limits();
    let mut decoder = reader.into_decoder().map_err(corrupt)?;
    let (width, height) = decoder.dimensions();
    if width > limits.max_width || height > limits.max_height {
        return Err(ImageError::TooLarge {
            width,
            height,
            max_width: limits.max_width,
            max_height: limits.max_height,
        });
    }
    if width == 0 || height == 0 {
        return Err(ImageError::NoPixels { width, height });
    }
    if decoder.total_bytes() > limits.max_bytes {
        return Err(ImageError::TooMuchMemory {
            max_bytes: limits.max_bytes,
        });
    }
    let mut decoder_limits = ::image::Limits::default();
    decoder_limits.max_image_width = Some(limits.max_width);
    decoder_limits.max_image_height = Some(limits.max_height);
    decoder_limits.max_alloc = Some(limits.max_bytes);
    decoder.set_limits(decoder_limits).map_err(corrupt)?;
    // Browsers draw photos upright by their Exif orientation; so does the CLI, or a phone
    // picture would give the page and the command line different contours.
    let orientation = decoder.orientation().map_err(corrupt)?;
    let mut img = DynamicImage::from_decoder(decoder).map_err(corrupt)?;
    img.apply_orientation(orientation);
    Ok(img)
}

/// Whether a JPEG's last scan is followed by the end-of-image marker (FF D9). The JPEG decoder,
/// like browsers, shows a file cut short as far as its data goes, filling the rest; a traced
/// contour would then follow the cut, so a missing end is an error here. Entropy-coded data
/// stuffs every FF byte with 00, so FF DA (start of scan) and FF D9 occur only as markers.
fn jpeg_is_complete(bytes: &[u8]) -> bool {
    let last_scan = bytes.windows(2).rposition(|w| w == [0xFF, 0xDA]);
    match last_scan {
        Some(i) => bytes[i..].windows(2).any(|w| w == [0xFF, 0xD9]),
        None => false,
    }
}

fn format_name(format: ImageFormat) -> String {
    format
        .extensions_str()
        .first()
        .map_or_else(|| format!("{format:?}"), |e| e.to_uppercase())
}

fn from_image_error(e: ::image::ImageError, format: &str, limits: &DecodeLimits) -> ImageError {
    use ::image::ImageError as E;
    match e {
        E::Limits(l) => match l.kind() {
            LimitErrorKind::InsufficientMemory => ImageError::TooMuchMemory {
                max_bytes: limits.max_bytes,
            },
            _ => ImageError::Corrupt {
                format: format.to_string(),
                detail: one_line(&l.to_string()),
            },
        },
        E::Unsupported(u) => match u.format_hint() {
            ImageFormatHint::Unknown => ImageError::UnknownFormat,
            _ => ImageError::Corrupt {
                format: format.to_string(),
                detail: one_line(&u.to_string()),
            },
        },
        other => ImageError::Corrupt {
            format: format.to_string(),
            detail: one_line(&other.to_string()),
        },
    }
}

#[cfg(all(test, feature = "png"))]
mod tests {
    use super::*;
    use ::image::{GrayImage, Luma};

    fn sample() -> GrayImage {
        GrayImage::from_fn(40, 30, |x, y| Luma([(x * 4 + y * 2) as u8]))
    }

    fn encode(img: &GrayImage, format: ImageFormat) -> Vec<u8> {
        let mut out = Cursor::new(Vec::new());
        let grey = DynamicImage::ImageLuma8(img.clone());
        // The GIF encoder takes colour only.
        let img = match format {
            ImageFormat::Gif => DynamicImage::ImageRgba8(grey.to_rgba8()),
            _ => grey,
        };
        img.write_to(&mut out, format).unwrap();
        out.into_inner()
    }

    /// The formats this build decodes.
    fn accepted() -> Vec<ImageFormat> {
        let mut formats = vec![ImageFormat::Png];
        if cfg!(feature = "all-formats") {
            formats.extend([ImageFormat::Jpeg, ImageFormat::Gif, ImageFormat::Bmp]);
        }
        formats
    }

    #[test]
    fn decodes_every_accepted_format() {
        let img = sample();
        for format in accepted() {
            let bytes = encode(&img, format);
            let decoded = decode(&bytes, &DecodeLimits::default())
                .unwrap_or_else(|e| panic!("{format:?}: {e}"));
            assert_eq!((decoded.width(), decoded.height()), (40, 30), "{format:?}");
            let grey = decoded.to_luma8();
            // Lossless formats give the pixels back exactly; JPEG within its quantisation error
            // (a smooth ramp at the default quality stays within a few levels; 1 observed).
            let tolerance = if format == ImageFormat::Jpeg { 3 } else { 0 };
            let worst = grey
                .pixels()
                .zip(img.pixels())
                .map(|(a, b)| a.0[0].abs_diff(b.0[0]))
                .max()
                .unwrap();
            assert!(worst <= tolerance, "{format:?}: max difference {worst}");
        }
    }

    #[test]
    fn empty_and_unknown() {
        let limits = DecodeLimits::default();
        assert_eq!(decode(&[], &limits), Err(ImageError::Empty));
        assert_eq!(
            decode(b"hello, this is not an image", &limits),
            Err(ImageError::UnknownFormat)
        );
    }

    #[test]
    fn known_but_disabled_format() {
        // A TIFF header: recognised by its magic bytes, but not decoded by this build.
        let tiff = b"II*\0\x08\0\0\0\0\0\0\0";
        assert_eq!(
            decode(tiff, &DecodeLimits::default()),
            Err(ImageError::UnsupportedFormat("TIFF".to_string()))
        );
        // WebP is recognised too, and refused with a message saying what to convert it to.
        let webp = b"RIFF\x1a\0\0\0WEBPVP8L";
        let err = decode(webp, &DecodeLimits::default()).unwrap_err();
        assert_eq!(err, ImageError::UnsupportedFormat("WEBP".to_string()));
        assert!(
            err.to_string().contains("convert the image to PNG"),
            "{err}"
        );
    }

    #[test]
    fn truncated_files_are_errors() {
        let img = sample();
        for format in accepted() {
            let bytes = encode(&img, format);
            // Cuts in the header, in the middle and in the last pixel data.
            for cut in [12, bytes.len() / 2, bytes.len() - 20] {
                let r = decode(&bytes[..cut], &DecodeLimits::default());
                assert!(
                    matches!(r, Err(ImageError::Corrupt { .. })),
                    "{format:?} cut at {cut}: {r:?}"
                );
            }
        }
    }

    /// A valid PNG signature, an IHDR chunk claiming 100000×100000 pixels, an empty IDAT and
    /// IEND: a 57-byte file whose pixels would take 10 GB.
    fn huge_png_header() -> Vec<u8> {
        let mut ihdr = Vec::new();
        ihdr.extend_from_slice(&100_000u32.to_be_bytes());
        ihdr.extend_from_slice(&100_000u32.to_be_bytes());
        ihdr.extend_from_slice(&[8, 0, 0, 0, 0]);
        let mut bytes = b"\x89PNG\r\n\x1a\n".to_vec();
        for (kind, data) in [(b"IHDR", &ihdr[..]), (b"IDAT", &[]), (b"IEND", &[])] {
            bytes.extend_from_slice(&(data.len() as u32).to_be_bytes());
            let mut body = kind.to_vec();
            body.extend_from_slice(data);
            bytes.extend_from_slice(&body);
            bytes.extend_from_slice(&crc32(&body).to_be_bytes());
        }
        bytes
    }

    fn crc32(data: &[u8]) -> u32 {
        let mut crc = 0xffff_ffffu32;
        for &b in data {
            crc ^= u32::from(b);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xedb8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }

    #[test]
    fn huge_header_is_refused_before_allocation() {
        assert_eq!(
            decode(&huge_png_header(), &DecodeLimits::default()),
            Err(ImageError::TooLarge {
                width: 100_000,
                height: 100_000,
                max_width: DEFAULT_MAX_SIDE,
                max_height: DEFAULT_MAX_SIDE,
            })
        );
    }

    #[test]
    fn limits_are_the_callers() {
        let bytes = encode(&sample(), ImageFormat::Png);
        let small = DecodeLimits {
            max_width: 39,
            ..DecodeLimits::default()
        };
        assert!(matches!(
            decode(&bytes, &small),
            Err(ImageError::TooLarge { width: 40, .. })
        ));
        let stingy = DecodeLimits {
            max_bytes: 100,
            ..DecodeLimits::default()
        };
        assert_eq!(
            decode(&bytes, &stingy),
            Err(ImageError::TooMuchMemory { max_bytes: 100 })
        );
    }

    #[test]
    fn messages_are_one_line_with_advice() {
        let errors = [
            ImageError::Empty,
            ImageError::UnknownFormat,
            decode(&huge_png_header(), &DecodeLimits::default()).unwrap_err(),
            decode(
                &encode(&sample(), ImageFormat::Png)[..30],
                &DecodeLimits::default(),
            )
            .unwrap_err(),
        ];
        for e in errors {
            let m = e.to_string();
            assert!(!m.contains('\n') && m.ends_with(')'), "{m}");
        }
    }
    #[test]
    #[cfg(feature = "all-formats")]
    fn decoder_messages_over_several_lines_become_one() {
        // Fuzz finding image_contour/crash-88d21f01: a JPEG whose scan data runs out; the
        // decoder's message ends in a newline, which came through into ours.
        let bytes =
            include_bytes!("../../../tests/fixtures/regressions/image_contour-88d21f01.jpg");
        let e = decode(bytes, &DecodeLimits::default()).unwrap_err();
        assert!(matches!(e, ImageError::Corrupt { .. }), "{e:?}");
        let m = e.to_string();
        assert!(
            !m.contains('\n') && m.ends_with(" (re-export or re-download it)"),
            "{m}"
        );
    }

    #[test]
    #[cfg(feature = "all-formats")]
    fn exif_orientation_is_applied() {
        // 40×30, white on its left quarter; Exif orientation 6 says "rotate 90° clockwise to
        // display", which puts the white part on top of a 30×40 picture.
        use ::image::ImageEncoder;
        let img = GrayImage::from_fn(40, 30, |x, _| Luma([if x < 10 { 255 } else { 0 }]));
        let mut exif = b"MM\0\x2a\0\0\0\x08\0\x01".to_vec();
        exif.extend_from_slice(&[0x01, 0x12, 0, 3, 0, 0, 0, 1, 0, 6, 0, 0, 0, 0, 0, 0]);
        let mut bytes = Vec::new();
        let mut encoder = ::image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 95);
        encoder.set_exif_metadata(exif).unwrap();
        encoder
            .write_image(img.as_raw(), 40, 30, ::image::ExtendedColorType::L8)
            .unwrap();
        let shown = decode(&bytes, &DecodeLimits::default()).unwrap().to_luma8();
        assert_eq!(shown.dimensions(), (30, 40));
        assert!(shown.get_pixel(15, 3).0[0] > 200);
        assert!(shown.get_pixel(15, 30).0[0] < 50);
    }
}

#[cfg(all(test, not(feature = "png")))]
mod without_png {
    use super::*;

    #[test]
    fn every_file_is_refused_with_what_to_do() {
        // A PNG signature and an empty file alike: nothing is read, whatever the bytes.
        for bytes in [&b"\x89PNG\r\n\x1a\n"[..], &[]] {
            let e = decode(bytes, &DecodeLimits::default()).unwrap_err();
            assert_eq!(e, ImageError::NoDecoder);
            assert!(
                e.to_string().ends_with("(give it the pixels as RGBA)"),
                "{e}"
            );
        }
    }
}
