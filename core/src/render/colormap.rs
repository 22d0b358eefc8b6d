//! Colour maps: a scalar, normalised to t ∈ [0, 1] by a [`Scale`], becomes an opaque sRGB
//! colour. Every palette here grows monotonically in CIELAB lightness L*, so "lighter" always
//! reads as "higher", as in the paper's figures 2, 3, 7 and 8.

use super::colormap_tables::{CIVIDIS, VIRIDIS};
use super::RenderError;
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// A colour map from t ∈ [0, 1] (0 = lowest value) to an opaque RGBA colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Palette {
    /// The paper's grey scale, lighter = higher (figures 2, 3, 7, 8): sRGB grey from 0.2 to 1.0,
    /// so that the lowest values still show on the dark background it is drawn on.
    Grey,
    /// viridis (van der Walt and Smith, 2015): perceptually uniform, readable in grey scale.
    #[default]
    Viridis,
    /// cividis (Nuñez et al., 2018): perceptually uniform and optimised for colour-vision
    /// deficiency.
    Cividis,
}

/// Lowest grey level of [`Palette::Grey`], as a fraction of white.
const GREY_LOW: f64 = 0.2;

impl Palette {
    /// Every palette, in the order a user interface lists them.
    pub const ALL: [Palette; 3] = [Palette::Grey, Palette::Viridis, Palette::Cividis];

    /// The colour of normalised value `t` (clamped to [0, 1]; NaN counts as 0). Table palettes
    /// interpolate linearly between their 256 published entries.
    pub fn color(self, t: f64) -> [u8; 4] {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        match self {
            Palette::Grey => {
                let g = to_byte(GREY_LOW + (1.0 - GREY_LOW) * t);
                [g, g, g, 255]
            }
            Palette::Viridis => from_table(&VIRIDIS, t),
            Palette::Cividis => from_table(&CIVIDIS, t),
        }
    }

    /// The background the palette is meant to be seen on (RGBA): near-black for the grey
    /// scale, whose highest values are white, and white for the others.
    pub fn background(self) -> [u8; 4] {
        match self {
            Palette::Grey => [16, 16, 16, 255],
            Palette::Viridis | Palette::Cividis => [255, 255, 255, 255],
        }
    }

    /// The name used on the command line, in JSON and in the page.
    pub fn name(self) -> &'static str {
        match self {
            Palette::Grey => "grey",
            Palette::Viridis => "viridis",
            Palette::Cividis => "cividis",
        }
    }
}

impl FromStr for Palette {
    type Err = RenderError;

    fn from_str(s: &str) -> Result<Palette, RenderError> {
        Palette::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| RenderError::UnknownName {
                kind: "palette",
                name: crate::error::one_line(s),
                expected: "grey, viridis or cividis",
            })
    }
}

fn to_byte(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

fn from_table(table: &[[f32; 3]; 256], t: f64) -> [u8; 4] {
    let x = t * 255.0;
    let i = (x.floor() as usize).min(254);
    let f = x - i as f64;
    let (lo, hi) = (table[i], table[i + 1]);
    let c = |k: usize| to_byte(lo[k] as f64 + (hi[k] as f64 - lo[k] as f64) * f);
    [c(0), c(1), c(2), 255]
}

/// CIELAB lightness L* (0 = black, 100 = white) of an sRGB colour, D65 white point: the sRGB
/// transfer curve is undone (IEC 61966-2-1), the relative luminance Y formed with the Rec. 709
/// primaries, and L* = 116 f(Y) − 16 with f the CIE cube root (linear below (6/29)³).
pub fn lightness(rgb: [u8; 3]) -> f64 {
    let lin = |c: u8| {
        let c = c as f64 / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let y = 0.2126 * lin(rgb[0]) + 0.7152 * lin(rgb[1]) + 0.0722 * lin(rgb[2]);
    let delta: f64 = 6.0 / 29.0;
    let f = if y > delta.powi(3) {
        y.cbrt()
    } else {
        y / (3.0 * delta * delta) + 4.0 / 29.0
    };
    116.0 * f - 16.0
}

/// The linear map of a value range onto t ∈ [0, 1] that a palette colours: t = (v − min) /
/// (max − min). A range of a single value maps it to the middle of the palette.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scale {
    /// Value shown with the palette's first colour.
    pub min: f64,
    /// Value shown with the palette's last colour.
    pub max: f64,
}

impl Scale {
    /// The smallest range holding every finite value; `None` when there is none.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Scale> {
        values
            .into_iter()
            .filter(|v| v.is_finite())
            .fold(None, |s: Option<Scale>, v| {
                Some(match s {
                    None => Scale { min: v, max: v },
                    Some(s) => Scale {
                        min: s.min.min(v),
                        max: s.max.max(v),
                    },
                })
            })
    }

    /// True when min and max are (numerically) the same value.
    pub fn is_degenerate(&self) -> bool {
        let span = self.max - self.min;
        span <= 1e-12 * self.min.abs().max(self.max.abs()) || span <= f64::MIN_POSITIVE
    }

    /// Normalised position of `v` in the range, clamped to [0, 1].
    pub fn t(&self, v: f64) -> f64 {
        if self.is_degenerate() {
            0.5
        } else {
            ((v - self.min) / (self.max - self.min)).clamp(0.0, 1.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_palette_is_monotone_in_lightness() {
        // Sampled finer than the table (1024 > 256 entries) so interpolation is covered too.
        // L* must never fall by more than the rounding to bytes can cause (one grey level is
        // at most 0.4 L* at the dark end); the total rise must be substantial.
        for p in Palette::ALL {
            let l: Vec<f64> = (0..=1024)
                .map(|k| {
                    let [r, g, b, _] = p.color(k as f64 / 1024.0);
                    lightness([r, g, b])
                })
                .collect();
            for w in l.windows(2) {
                assert!(w[1] >= w[0] - 0.4, "{p:?}: {} then {}", w[0], w[1]);
            }
            assert!(l[1024] - l[0] > 60.0, "{p:?}: {} to {}", l[0], l[1024]);
        }
    }

    #[test]
    fn lightness_of_reference_colours() {
        // CIELAB of sRGB primaries and greys (D65), known to 0.01.
        assert!(lightness([0, 0, 0]).abs() < 1e-9);
        assert!((lightness([255, 255, 255]) - 100.0).abs() < 1e-9);
        assert!((lightness([255, 0, 0]) - 53.24).abs() < 0.01);
        assert!((lightness([0, 255, 0]) - 87.73).abs() < 0.01);
        assert!((lightness([119, 119, 119]) - 50.03).abs() < 0.01);
    }

    #[test]
    fn table_ends_are_the_published_entries() {
        // viridis runs from dark purple #440154 to yellow #fde725; cividis from #00224e
        // to #fee838 (the hex codes matplotlib documents).
        assert_eq!(Palette::Viridis.color(0.0), [0x44, 0x01, 0x54, 255]);
        assert_eq!(Palette::Viridis.color(1.0), [0xfd, 0xe7, 0x25, 255]);
        assert_eq!(Palette::Cividis.color(0.0), [0x00, 0x22, 0x4e, 255]);
        assert_eq!(Palette::Cividis.color(1.0), [0xfe, 0xe8, 0x38, 255]);
        assert_eq!(Palette::Grey.color(f64::NAN), Palette::Grey.color(0.0));
    }

    #[test]
    fn scale_maps_the_range_onto_the_unit_interval() {
        let s = Scale::of([3.0, -1.0, f64::NAN, 7.0]).unwrap();
        assert_eq!((s.min, s.max), (-1.0, 7.0));
        assert_eq!(s.t(-1.0), 0.0);
        assert_eq!(s.t(3.0), 0.5);
        assert_eq!(s.t(100.0), 1.0);
        assert_eq!(Scale::of([2.0, 2.0]).unwrap().t(2.0), 0.5);
        assert!(Scale::of([f64::INFINITY]).is_none());
    }

    #[test]
    fn names_round_trip() {
        for p in Palette::ALL {
            assert_eq!(p.name().parse::<Palette>().unwrap(), p);
        }
        assert!(matches!(
            "jet".parse::<Palette>(),
            Err(RenderError::UnknownName { .. })
        ));
    }
}
