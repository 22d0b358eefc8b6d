//! PNG export of a pixmap (tiny-skia's encoder, which un-premultiplies the colours).

use super::ExportError;
use tiny_skia::Pixmap;

/// The PNG file of a pixmap (8-bit RGBA).
pub fn png(pixmap: &Pixmap) -> Result<Vec<u8>, ExportError> {
    pixmap
        .encode_png()
        .map_err(|e| ExportError::Png(crate::error::one_line(&e.to_string())))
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
    fn png_decodes_to_the_same_pixels() {
        let mut p = Pixmap::new(7, 5).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(10, 200, 30, 255));
        let bytes = png(&p).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        let back = Pixmap::decode_png(&bytes).unwrap();
        assert_eq!(back.data(), p.data());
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
