//! Labels in a public-domain 8×8 bitmap font (the `font8x8` crate, after D. Hepper's
//! font8x8), drawn as pixel blocks at an integer scale.
//!
//! tiny-skia draws no text. A vector font with a rasteriser would add about a hundred
//! kilobytes to the wasm bundle for a few numbers and words; a bitmap font of printable ASCII
//! is a kilobyte, crisp at integer scales, and identical on every platform, which keeps the
//! reference-image tests exact. The symbols our labels use are spelt in ASCII ([`ascii`]:
//! `UᵀKU` as `U'KU`, `½` as `1/2`); any other character outside printable ASCII is drawn as
//! `?`.

use font8x8::legacy::BASIC_LEGACY;
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// Glyph cell side at scale 1, in pixels (the cell includes the spacing to the next glyph).
pub(crate) const CELL: u32 = 8;

/// The integer scale at which labels read well in a picture of this size: 1 up to about
/// 1000 px on the shorter side, 2 up to 2000 px, and so on.
pub(crate) fn scale_for(width: u32, height: u32) -> u32 {
    (width.min(height) / 1000 + 1).min(8)
}

/// ASCII spellings of the non-ASCII symbols in our labels (the equations of the energy and
/// load units), which the font lacks.
fn spelling(ch: char) -> Option<&'static str> {
    Some(match ch {
        'ᵀ' => "'",
        '½' => "1/2",
        '²' => "^2",
        '³' => "^3",
        '·' => ".",
        '×' => "x",
        '−' | '–' | '—' => "-",
        '≤' => "<=",
        '≥' => ">=",
        'σ' => "sigma",
        'ω' => "w",
        'Δ' => "d",
        'Σ' => "sum ",
        _ => return None,
    })
}

/// `text` with the symbols of [`spelling`] spelt out; other characters are kept (and drawn
/// as `?` when outside printable ASCII).
pub(crate) fn ascii(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match spelling(ch) {
            Some(s) => out.push_str(s),
            None => out.push(ch),
        }
    }
    out
}

/// Width of `text` at `scale`, in pixels.
pub(crate) fn width(text: &str, scale: u32) -> u32 {
    ascii(text).chars().count() as u32 * CELL * scale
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

/// Height of a line at `scale`, in pixels.
pub(crate) fn height(scale: u32) -> u32 {
    CELL * scale
}

/// Draws `text` with its top-left corner at (x, y), overwriting the covered pixels with the
/// opaque `color`; whatever falls outside the pixmap is clipped.
pub(crate) fn draw(pixmap: &mut Pixmap, x: i32, y: i32, text: &str, scale: u32, color: [u8; 4]) {
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let [r, g, b, _] = color;
    let Some(ink) = PremultipliedColorU8::from_rgba(r, g, b, 255) else {
        return;
    };
    let s = scale.max(1) as i32;
    let pixels = pixmap.pixels_mut();
    for (k, ch) in ascii(text).chars().enumerate() {
        let code = if (' '..='~').contains(&ch) {
            ch as usize
        } else {
            '?' as usize
        };
        let glyph = BASIC_LEGACY[code];
        let gx = x + k as i32 * CELL as i32 * s;
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8 {
                if bits & (1 << col) == 0 {
                    continue;
                }
                let px = gx + col * s;
                let py = y + row as i32 * s;
                for yy in py.max(0)..(py + s).min(h) {
                    for xx in px.max(0)..(px + s).min(w) {
                        pixels[(yy * w + xx) as usize] = ink;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {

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
    use super::*;

    #[test]
    fn symbols_are_spelt_in_ascii_and_measured_as_drawn() {
        let label = "E = UᵀKU (eq. 23, no factor ½), σ²";
        assert_eq!(ascii(label), "E = U'KU (eq. 23, no factor 1/2), sigma^2");
        assert_eq!(width(label, 1), width(&ascii(label), 1));
        let mut spelt = Pixmap::new(400, 8).unwrap();
        let mut plain = Pixmap::new(400, 8).unwrap();
        draw(&mut spelt, 0, 0, label, 1, [0, 0, 0, 255]);
        draw(&mut plain, 0, 0, &ascii(label), 1, [0, 0, 0, 255]);
        assert_eq!(spelt.data(), plain.data());
        assert!(!ascii(label).contains('?'));
    }

    fn inked(p: &Pixmap) -> Vec<(u32, u32)> {
        let w = p.width();
        p.pixels()
            .iter()
            .enumerate()
            .filter(|(_, c)| c.red() == 0)
            .map(|(i, _)| (i as u32 % w, i as u32 / w))
            .collect()
    }

    #[test]
    fn text_stays_in_its_cells_and_scales() {
        let mut p = Pixmap::new(64, 32).unwrap();
        p.fill(tiny_skia::Color::WHITE);
        draw(&mut p, 2, 3, "1.5", 1, [0, 0, 0, 255]);
        let px = inked(&p);
        assert!(!px.is_empty());
        assert!(px
            .iter()
            .all(|&(x, y)| (2..2 + width("1.5", 1)).contains(&x) && (3..11).contains(&y)));
        let mut q = Pixmap::new(64, 32).unwrap();
        q.fill(tiny_skia::Color::WHITE);
        draw(&mut q, 2, 3, "1.5", 2, [0, 0, 0, 255]);
        assert_eq!(inked(&q).len(), 4 * px.len());
    }

    #[test]
    fn clips_at_the_edges_and_replaces_unknown_characters() {
        let mut p = Pixmap::new(10, 10).unwrap();
        draw(&mut p, -4, -4, "Wσ", 3, [0, 0, 0, 255]);
        draw(&mut p, 8, 8, "σ", 1, [0, 0, 0, 255]);
        let mut q = Pixmap::new(10, 10).unwrap();
        draw(&mut q, -4, -4, "W?", 3, [0, 0, 0, 255]);
        draw(&mut q, 8, 8, "?", 1, [0, 0, 0, 255]);
        assert_eq!(p.data(), q.data());
        assert_eq!(scale_for(800, 600), 1);
        assert_eq!(scale_for(2400, 2400), 3);
    }
}
