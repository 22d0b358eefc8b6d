//! Labels in a real typeface: DejaVu Sans, cut to printable ASCII and the symbols our labels
//! and units use (`core/assets/DejaVuSans-labels.ttf`, 23 kB, written by
//! `scripts/font_subset.sh`; Bitstream Vera licence, `core/assets/DejaVuSans-LICENSE`),
//! rasterised with anti-aliasing by fontdue.
//!
//! tiny-skia draws no text. fontdue is a small, maintained, pure-Rust rasteriser (no system
//! libraries, builds for wasm32) that reads TrueType outlines and returns each glyph's coverage,
//! which is all a label needs: no shaping beyond left-to-right advances, no kerning, no
//! fallback fonts. Its arithmetic is plain `f32`, so a label draws the same on every platform.
//! A character the font lacks is drawn as `?`.
//!
//! The typeface and its rasteriser come with the `font` feature (on by default, and in the
//! CLI). The wasm layer leaves it out, since it would add 50 kB to the page's gzipped wasm:
//! there every picture is drawn as with `labels: false` ([`AVAILABLE`]), and the page writes
//! its text in the browser's own fonts.

use tiny_skia::Pixmap;
#[cfg(feature = "font")]
use {
    fontdue::{Font, FontSettings},
    std::sync::OnceLock,
    tiny_skia::PremultipliedColorU8,
};

/// Whether pictures can carry text (the `font` feature). Without it every picture is drawn
/// without labels, whatever its style asks, and [`width`], [`height`] and [`draw`] measure and
/// draw nothing.
pub(crate) const AVAILABLE: bool = cfg!(feature = "font");

/// The embedded typeface's file.
#[cfg(feature = "font")]
const TYPEFACE: &[u8] = include_bytes!("../../assets/DejaVuSans-labels.ttf");

/// Em size of the type at text scale 1, in pixels: as tall as the browser's small print, read
/// comfortably on a picture of a few hundred pixels.
#[cfg(feature = "font")]
const EM_PX: f32 = 12.0;

/// The typeface, parsed once.
#[cfg(feature = "font")]
fn typeface() -> &'static Font {
    static FONT: OnceLock<Font> = OnceLock::new();
    FONT.get_or_init(|| {
        let settings = FontSettings {
            scale: EM_PX,
            ..FontSettings::default()
        };
        // The bytes are compiled in; `the_typeface_has_every_symbol_of_our_labels` parses them.
        Font::from_bytes(TYPEFACE, settings).expect("the embedded typeface parses")
    })
}

/// The integer scale at which labels read well in a picture of this size: 1 up to about
/// 1000 px on the shorter side, 2 up to 2000 px, and so on.
pub(crate) fn scale_for(width: u32, height: u32) -> u32 {
    (width.min(height) / 1000 + 1).min(8)
}

/// Em size at `scale`, in pixels.
#[cfg(feature = "font")]
fn em(scale: u32) -> f32 {
    EM_PX * scale.max(1) as f32
}

/// `ch`, or `?` where the typeface has no glyph for it.
#[cfg(feature = "font")]
fn drawable(ch: char) -> char {
    if typeface().lookup_glyph_index(ch) == 0 {
        '?'
    } else {
        ch
    }
}

/// Width of `text` at `scale`, in pixels: the sum of its glyphs' advances, each rounded to the
/// pixel as [`draw`] steps its pen.
#[cfg(feature = "font")]
pub(crate) fn width(text: &str, scale: u32) -> u32 {
    let px = em(scale);
    let font = typeface();
    text.chars()
        .map(|ch| font.metrics(drawable(ch), px).advance_width.round() as u32)
        .sum()
}

/// `text` as drawn within `room` pixels at `scale`: whole when it fits, else cut and ended by
/// "..." (empty when not even that fits), so that no picture shows text cut at its edge.
pub(crate) fn fit(text: &str, room: f64, scale: u32) -> String {
    if width(text, scale) as f64 <= room {
        return text.to_string();
    }
    let mut cut = text.to_string();
    while !cut.is_empty() && width(&format!("{cut}..."), scale) as f64 > room {
        cut.pop();
    }
    if cut.is_empty() {
        String::new()
    } else {
        format!("{}...", cut.trim_end())
    }
}

/// The ascent and the height of a line at `scale`, in pixels: from the top of the tallest
/// glyph to the bottom of the deepest (the typeface's ascender and descender), rounded up.
#[cfg(feature = "font")]
fn line(scale: u32) -> (i32, u32) {
    let px = em(scale);
    match typeface().horizontal_line_metrics(px) {
        Some(m) => (
            m.ascent.ceil() as i32,
            (m.ascent.ceil() - m.descent.floor()) as u32,
        ),
        // DejaVu Sans has an `hhea` table; this is its ascender and descender as a fallback.
        None => ((0.93 * px).ceil() as i32, (1.17 * px).ceil() as u32),
    }
}

/// Height of a line at `scale`, in pixels.
#[cfg(feature = "font")]
pub(crate) fn height(scale: u32) -> u32 {
    line(scale).1
}

/// Draws `text` with the top-left corner of its line at (x, y), blending the opaque `color`
/// over the pixmap by each glyph's coverage; whatever falls outside the pixmap is clipped.
#[cfg(feature = "font")]
pub(crate) fn draw(pixmap: &mut Pixmap, x: i32, y: i32, text: &str, scale: u32, color: [u8; 4]) {
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let [r, g, b, _] = color;
    let ink = [r, g, b, 255].map(u32::from);
    let px = em(scale);
    let baseline = y + line(scale).0;
    let font = typeface();
    let pixels = pixmap.pixels_mut();
    let mut pen = x;
    for ch in text.chars() {
        let (m, coverage) = font.rasterize(drawable(ch), px);
        // fontdue's ymin is the bitmap's bottom edge above the baseline.
        let top = baseline - m.ymin - m.height as i32;
        let left = pen + m.xmin;
        for row in 0..m.height as i32 {
            let py = top + row;
            if !(0..h).contains(&py) {
                continue;
            }
            for col in 0..m.width as i32 {
                let pxl = left + col;
                let a = u32::from(coverage[(row * m.width as i32 + col) as usize]);
                if a == 0 || !(0..w).contains(&pxl) {
                    continue;
                }
                let dst = &mut pixels[(py * w + pxl) as usize];
                let old = [dst.red(), dst.green(), dst.blue(), dst.alpha()].map(u32::from);
                // Source over, premultiplied: ink·a + dst·(1 − a), rounded.
                let mix = |k: usize| ((ink[k] * a + old[k] * (255 - a) + 127) / 255) as u8;
                if let Some(c) = PremultipliedColorU8::from_rgba(mix(0), mix(1), mix(2), mix(3)) {
                    *dst = c;
                }
            }
        }
        pen += m.advance_width.round() as i32;
    }
}

/// Without a typeface, text has no size and draws nothing ([`AVAILABLE`]).
#[cfg(not(feature = "font"))]
pub(crate) fn width(_text: &str, _scale: u32) -> u32 {
    0
}

/// Without a typeface, text has no size and draws nothing ([`AVAILABLE`]).
#[cfg(not(feature = "font"))]
pub(crate) fn height(_scale: u32) -> u32 {
    0
}

/// Without a typeface, text has no size and draws nothing ([`AVAILABLE`]).
#[cfg(not(feature = "font"))]
pub(crate) fn draw(_: &mut Pixmap, _x: i32, _y: i32, _text: &str, _scale: u32, _color: [u8; 4]) {}

#[cfg(all(test, feature = "font"))]
mod tests {
    use super::*;

    #[test]
    fn fit_keeps_what_fits_and_cuts_the_rest_within_its_room() {
        let t = "rows: initial nodes, columns: target nodes";
        assert_eq!(fit(t, 1e6, 1), t);
        for room in [0.0, 10.0, 30.0, 100.0, 200.0] {
            let f = fit(t, room, 2);
            assert!(width(&f, 2) as f64 <= room, "{room}: {f}");
            assert!(f.is_empty() || f.ends_with("..."), "{f}");
            assert!(t.starts_with(f.trim_end_matches("...")), "{f}");
        }
    }

    /// Every character the core writes into a picture's labels: the units of energy and load,
    /// the equations' symbols, the axes.
    const SYMBOLS: &str = "§°±²³µ·¼½×ΔΣΦΩαβδλνξσφωᵀ–—‖…⁰₁₂→−∞≈≠≤≥";

    #[test]
    fn the_typeface_has_every_symbol_of_our_labels() {
        let font = Font::from_bytes(TYPEFACE, FontSettings::default()).unwrap();
        for ch in (' '..='~').chain(SYMBOLS.chars()) {
            assert_ne!(font.lookup_glyph_index(ch), 0, "{ch:?} is missing");
        }
        // And one it lacks is drawn, and measured, as '?'.
        assert_eq!(drawable('\u{4e2d}'), '?');
        assert_eq!(width("a\u{4e2d}", 1), width("a?", 1));
    }

    fn inked(p: &Pixmap) -> Vec<(u32, u32)> {
        let w = p.width();
        p.pixels()
            .iter()
            .enumerate()
            .filter(|(_, c)| c.red() < 255)
            .map(|(i, _)| (i as u32 % w, i as u32 / w))
            .collect()
    }

    /// The ink of a label lies inside the box that `width` and `height` give it, which is what
    /// the layouts rely on to keep text inside its picture. Glyphs may overhang their advance
    /// by a pixel of anti-aliasing (italic-free DejaVu: 1 px at most), hence the one-pixel
    /// allowance on the right.
    #[test]
    fn text_stays_in_its_box_and_scales() {
        for (label, scale) in [
            ("1.5", 1),
            ("E = UᵀKU (eq. 23), σ²", 1),
            ("Wgjy|", 2),
            ("…", 3),
        ] {
            let (bw, bh) = (width(label, scale), height(scale));
            let mut p = Pixmap::new(bw + 20, bh + 20).unwrap();
            p.fill(tiny_skia::Color::WHITE);
            draw(&mut p, 5, 7, label, scale, [0, 0, 0, 255]);
            let px = inked(&p);
            assert!(!px.is_empty(), "{label}");
            for &(x, y) in &px {
                assert!(
                    (5..5 + bw + 1).contains(&x),
                    "{label}: x {x} outside 5..{}",
                    5 + bw
                );
                assert!(
                    (7..7 + bh).contains(&y),
                    "{label}: y {y} outside 7..{}",
                    7 + bh
                );
            }
        }
        // Twice the scale, twice the size, to the rounding of each glyph's advance.
        let (one, two) = (width("physmorph 0.25", 1), width("physmorph 0.25", 2));
        assert!((two as i32 - 2 * one as i32).abs() <= 14, "{one} {two}");
        assert!(height(2) >= 2 * height(1) - 1);
    }

    /// Coverage blends: a glyph's edge pixels are grey between the ink and the ground, its
    /// stems full ink, and drawing onto a transparent pixmap keeps valid premultiplied colour.
    #[test]
    fn glyphs_are_anti_aliased_and_premultiplied() {
        let mut p = Pixmap::new(60, 30).unwrap();
        p.fill(tiny_skia::Color::WHITE);
        draw(&mut p, 2, 2, "Os", 2, [0, 0, 0, 255]);
        let reds: Vec<u8> = p.pixels().iter().map(|c| c.red()).collect();
        assert!(reds.contains(&0));
        assert!(reds.iter().any(|&r| r > 40 && r < 215));
        let mut q = Pixmap::new(60, 30).unwrap();
        draw(&mut q, 2, 2, "Os", 2, [200, 100, 0, 255]);
        assert!(q
            .pixels()
            .iter()
            .all(|c| c.red() <= c.alpha() && c.green() <= c.alpha()));
    }

    #[test]
    fn clips_at_the_edges() {
        let mut p = Pixmap::new(10, 10).unwrap();
        draw(&mut p, -40, -4, "Wσ wide text", 3, [0, 0, 0, 255]);
        draw(&mut p, 8, 8, "σ", 1, [0, 0, 0, 255]);
        draw(&mut p, i32::MIN / 2, i32::MAX / 2, "x", 1, [0, 0, 0, 255]);
        assert_eq!(scale_for(800, 600), 1);
        assert_eq!(scale_for(2400, 2400), 3);
    }
}
