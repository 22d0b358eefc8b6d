//! PNG export of a pixmap (feature `png`), encoded by `image`'s PNG codec: the one that also
//! decodes the input images (tiny-skia's own `png-format` would bring a second version of the
//! `png` crate). The wasm layer has neither: the page's worker encodes its PNG exports with the
//! browser's codec. The frames' file names are the CLI's in every build.

#[cfg(feature = "png")]
use super::ExportError;
#[cfg(feature = "png")]
use ::image::codecs::png::PngEncoder;
#[cfg(feature = "png")]
use ::image::{ExtendedColorType, ImageEncoder};
#[cfg(feature = "png")]
use tiny_skia::Pixmap;

/// The PNG file of a pixmap (8-bit RGBA, colours un-premultiplied as PNG stores them).
#[cfg(feature = "png")]
pub fn png(pixmap: &Pixmap) -> Result<Vec<u8>, ExportError> {
    let rgba = super::straight_rgba(pixmap);
    let mut out = Vec::new();
    PngEncoder::new(&mut out)
        .write_image(
            &rgba,
            pixmap.width(),
            pixmap.height(),
            ExtendedColorType::Rgba8,
        )
        .map_err(|e| ExportError::Png(crate::error::one_line(&e.to_string())))?;
    Ok(out)
}

/// The file name of frame `index` of `count`, zero-padded so that names sort in frame order:
/// `frame_007.png` (at least three digits).
pub fn frame_file_name(index: usize, count: usize) -> String {
    let digits = count.saturating_sub(1).max(1).to_string().len().max(3);
    format!("frame_{index:0digits$}.png")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[cfg(feature = "png")]
    fn png_decodes_to_the_same_pixels() {
        let mut p = Pixmap::new(7, 5).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(10, 200, 30, 255));
        let bytes = png(&p).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        let back = Pixmap::decode_png(&bytes).unwrap();
        assert_eq!(back.data(), p.data());
    }

    #[test]
    #[cfg(feature = "png")]
    fn translucent_pixels_are_stored_unpremultiplied() {
        let mut p = Pixmap::new(3, 2).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(200, 100, 50, 128));
        let back = ::image::load_from_memory(&png(&p).unwrap())
            .unwrap()
            .to_rgba8();
        assert_eq!((back.width(), back.height()), (3, 2));
        for px in back.pixels() {
            // Premultiplying by 128/255 and back loses at most one level to rounding.
            let expected = [200u8, 100, 50, 128];
            for (got, want) in px.0.iter().zip(expected) {
                assert!(got.abs_diff(want) <= 1, "{:?}", px.0);
            }
        }
    }

    #[test]
    fn frame_names_sort_in_order() {
        assert_eq!(frame_file_name(7, 10), "frame_007.png");
        assert_eq!(frame_file_name(12, 5000), "frame_0012.png");
        let names: Vec<String> = (0..1200).map(|k| frame_file_name(k, 1200)).collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(names, sorted);
    }
}
