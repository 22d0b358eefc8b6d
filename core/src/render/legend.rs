//! The legend of a colour-coded picture: a horizontal colour bar with its caption (quantity and
//! unit) above and "nice" tick values (1, 2 or 5 × 10ᵏ) below. The same ticks and caption are
//! public so the SVG export and the page can label it their own way.

use super::colormap::{Palette, Scale};
use super::view::PixelRect;
use super::{draw, text};
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// What a colour bar shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Legend<'a> {
    /// The quantity, e.g. "local strain energy".
    pub title: &'a str,
    /// Its unit, e.g. "normalised"; empty for none.
    pub unit: &'a str,
    /// The values at the two ends of the bar.
    pub scale: Scale,
    /// The colours of the bar.
    pub palette: Palette,
}

/// A labelled position on a colour bar or an axis.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Tick {
    /// Position along the bar, 0 at the low end, 1 at the high end.
    pub t: f64,
    /// The value there.
    pub value: f64,
    /// The value as printed.
    pub label: String,
}

impl Legend<'_> {
    /// "title (unit)", or the title alone without a unit.
    pub fn caption(&self) -> String {
        caption(self.title, self.unit)
    }

    /// The caption as long as fits in `width` pixels at text scale `ts` (the private `caption_within`).
    pub fn caption_within(&self, width: f64, ts: u32) -> String {
        caption_within(self.title, self.unit, width, ts)
    }

    /// About `count` nice ticks inside the bar's range; one tick at the middle for a range of
    /// a single value.
    pub fn ticks(&self, count: usize) -> Vec<Tick> {
        let s = self.scale;
        if s.is_degenerate() {
            return vec![Tick {
                t: 0.5,
                value: s.min,
                label: format_value(s.min, s.min.abs()),
            }];
        }
        nice_ticks(s.min, s.max, count)
            .into_iter()
            .map(|(value, label)| Tick {
                t: s.t(value),
                value,
                label,
            })
            .collect()
    }
}

/// "title (unit)" as long as fits in `width` pixels at text scale `ts`: whole, else with the
/// unit cut at its first ':' or ',' (its name without the detail), else the title alone, else
/// the title cut with "...", so that a picture never shows text cut at its edge.
pub(crate) fn caption_within(title: &str, unit: &str, width: f64, ts: u32) -> String {
    let fits = |t: &str| text::width(t, ts) as f64 <= width;
    let whole = if unit.is_empty() {
        title.to_string()
    } else {
        format!("{title} ({unit})")
    };
    if fits(&whole) {
        return whole;
    }
    let short = short_caption(title, unit);
    if short != whole && fits(&short) {
        return short;
    }
    text::fit(title, width, ts)
}

/// "title (unit)", or the title alone without a unit.
pub(crate) fn caption(title: &str, unit: &str) -> String {
    if unit.is_empty() {
        title.to_string()
    } else {
        format!("{title} ({unit})")
    }
}

/// "title (unit)" with the unit cut at its first ':' or ',': its name without the detail
/// ("local strain energy (normalised)"); the whole caption when the unit has neither.
pub(crate) fn short_caption(title: &str, unit: &str) -> String {
    match unit.find([':', ',']) {
        Some(cut) => format!("{title} ({})", unit[..cut].trim_end()),
        None if unit.is_empty() => title.to_string(),
        None => format!("{title} ({unit})"),
    }
}

/// Height of a drawn legend at text scale `ts`, in pixels.
pub(crate) fn height(ts: u32) -> u32 {
    2 * text::height(ts) + 19 * ts
}

/// Draws the legend into `area` (its height should be [`height`]), text in `ink`.
pub(crate) fn draw(pixmap: &mut Pixmap, legend: &Legend, area: PixelRect, ink: [u8; 4], ts: u32) {
    let s = ts as f64;
    // The caption may run past the bar, up to the picture's right margin.
    let room = pixmap.width() as f64 - area.x - 6.0 * s;
    let caption = legend.caption_within(room, ts);
    text::draw(pixmap, area.x as i32, area.y as i32, &caption, ts, ink);
    let bar_top = area.y + text::height(ts) as f64 + 4.0 * s;
    let bar_h = 10.0 * s;
    let (x0, x1) = (area.x, area.x + area.width);
    // The bar is written pixel by pixel: one column of one colour each.
    let (w, h) = (pixmap.width() as i64, pixmap.height() as i64);
    let (cx0, cx1) = ((x0.round() as i64).max(0), (x1.round() as i64).min(w));
    let (ry0, ry1) = (
        (bar_top.round() as i64).max(0),
        ((bar_top + bar_h).round() as i64).min(h),
    );
    let span = (cx1 - cx0 - 1).max(1) as f64;
    let pixels = pixmap.pixels_mut();
    for x in cx0..cx1 {
        let [r, g, b, _] = legend.palette.color((x - cx0) as f64 / span);
        if let Some(c) = PremultipliedColorU8::from_rgba(r, g, b, 255) {
            for y in ry0..ry1 {
                pixels[(y * w + x) as usize] = c;
            }
        }
    }
    let ticks = legend.ticks(((area.width / (70.0 * s)) as usize).clamp(2, 8));
    let label_y = bar_top + bar_h + 5.0 * s;
    let mut free_from = f64::NEG_INFINITY;
    for tick in &ticks {
        let x = x0 + tick.t * (x1 - x0 - 1.0);
        draw::rect(
            pixmap,
            x as f32,
            (bar_top + bar_h) as f32,
            (x + s) as f32,
            (bar_top + bar_h + 3.0 * s) as f32,
            ink,
        );
        let w = text::width(&tick.label, ts) as f64;
        let lx = (x - w / 2.0).clamp(x0, (x1 - w).max(x0));
        if lx >= free_from {
            text::draw(pixmap, lx as i32, label_y as i32, &tick.label, ts, ink);
            free_from = lx + w + 6.0 * s;
        }
    }
}

/// About `count` round values 1, 2 or 5 × 10ᵏ apart inside [min, max] (Heckbert, "Nice numbers
/// for graph labels", Graphics Gems, 1990), each with its label printed to the precision the
/// spacing needs.
pub fn nice_ticks(min: f64, max: f64, count: usize) -> Vec<(f64, String)> {
    if !(min.is_finite() && max.is_finite()) || max <= min {
        return Vec::new();
    }
    let step = nice_number((max - min) / count.max(2) as f64);
    let first = (min / step).ceil() as i64;
    let last = (max / step + 1e-9).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            (v, format_value(v, step))
        })
        .collect()
}

/// The round number (1, 2 or 5 × 10ᵏ) closest above `x`'s order of magnitude.
fn nice_number(x: f64) -> f64 {
    let e = x.log10().floor();
    let f = x / 10f64.powf(e);
    let nice = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * 10f64.powf(e)
}

/// `v` printed with as many decimals as a spacing of `step` needs: fixed notation between
/// 10⁻³ and 10⁵, scientific outside; values below a millionth of the step print as "0".
pub fn format_value(v: f64, step: f64) -> String {
    if !v.is_finite() {
        return "?".to_string();
    }
    let step = if step > 0.0 && step.is_finite() {
        step
    } else {
        v.abs().max(1.0)
    };
    if v.abs() < step * 1e-6 {
        return "0".to_string();
    }
    let mag = v.abs().max(step);
    if (1e-3..1e5).contains(&mag) {
        let decimals = (-step.log10().floor()).max(0.0) as usize;
        format!("{v:.decimals$}")
    } else {
        let digits = (v.abs().log10().floor() - step.log10().floor()).clamp(0.0, 6.0) as usize;
        format!("{v:.digits$e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ticks_are_round_evenly_spaced_and_inside() {
        for (min, max) in [(0.0, 1.0), (-3.7, 12.2), (1e-7, 4.2e-6), (250.0, 251.0)] {
            let ticks = nice_ticks(min, max, 5);
            assert!(
                ticks.len() >= 2 && ticks.len() <= 11,
                "{min} {max} {ticks:?}"
            );
            let step = ticks[1].0 - ticks[0].0;
            let mantissa = step / 10f64.powf(step.log10().floor());
            assert!(
                [1.0, 2.0, 5.0, 10.0]
                    .iter()
                    .any(|m| (mantissa - m).abs() < 1e-6),
                "{step}"
            );
            for w in ticks.windows(2) {
                assert!(((w[1].0 - w[0].0) - step).abs() < 1e-9 * step.abs().max(1.0));
            }
            assert!(ticks
                .iter()
                .all(|t| t.0 >= min && t.0 <= max * (1.0 + 1e-9)));
        }
        assert!(nice_ticks(1.0, 1.0, 5).is_empty());
    }

    #[test]
    fn labels_carry_the_precision_of_the_spacing() {
        assert_eq!(format_value(0.5, 0.1), "0.5");
        assert_eq!(format_value(12.0, 2.0), "12");
        assert_eq!(format_value(0.25, 0.05), "0.25");
        assert_eq!(format_value(2e-6, 1e-6), "2e-6");
        assert_eq!(format_value(2.5e-6, 5e-7), "2.5e-6");
        assert_eq!(format_value(1e-17, 0.2), "0");
        assert_eq!(format_value(350000.0, 50000.0), "3.5e5");
    }

    // Compares labelled pictures: the typeface is needed.
    #[cfg(feature = "font")]
    #[test]
    fn a_caption_too_long_for_its_picture_is_shortened_not_cut() {
        let legend = Legend {
            title: "local strain energy",
            unit: "normalised: E = U'KU (eq. 23), U in units of the shape's size",
            scale: Scale { min: 0.0, max: 1.0 },
            palette: Palette::Viridis,
        };
        let whole = legend.caption();
        let at = |w: f64| legend.caption_within(w, 1);
        assert_eq!(at(10_000.0), whole);
        assert_eq!(
            at(text::width("local strain energy (normalised)", 1) as f64),
            "local strain energy (normalised)"
        );
        assert_eq!(
            at(text::width("local strain energy", 1) as f64),
            "local strain energy"
        );
        let cut = at(text::width("local strain", 1) as f64 + 1.0);
        assert!(cut.ends_with("...") && "local strain energy".starts_with(&cut[..cut.len() - 3]));
        for w in [0.0, 5.0, 40.0, 100.0, 200.0, 400.0] {
            assert!(text::width(&at(w), 1) as f64 <= w, "{w}: {}", at(w));
        }
    }

    #[test]
    fn legend_draws_its_colours_in_order() {
        let legend = Legend {
            title: "energy",
            unit: "J",
            scale: Scale { min: 0.0, max: 2.0 },
            palette: Palette::Grey,
        };
        assert_eq!(legend.caption(), "energy (J)");
        let labels: Vec<String> = legend.ticks(4).into_iter().map(|t| t.label).collect();
        assert_eq!(labels, ["0", "0.5", "1.0", "1.5", "2.0"]);
        let mut p = Pixmap::new(200, height(1)).unwrap();
        let area = PixelRect {
            x: 10.0,
            y: 0.0,
            width: 180.0,
            height: height(1) as f64,
        };
        draw(&mut p, &legend, area, [255, 0, 0, 255], 1);
        // Along the middle of the bar (below the caption's line) the grey grows from left to
        // right.
        let middle = text::height(1) + 4 + 5;
        let row: Vec<u8> = (10..190)
            .map(|x| p.pixel(x, middle).unwrap().green())
            .collect();
        assert!(row.windows(2).all(|w| w[1] >= w[0]));
        assert!(row[0] < 60 && row[179] > 250);
    }
}
