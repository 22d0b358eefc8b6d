//! Picking the object by its colour from one pixel on it, the "magic wand" (issue #21): for
//! photographs, whose object and background differ in colour more reliably than in grey.
//!
//! 1. Colour: each pixel's stored sRGB values (alpha ignored), optionally blurred per channel
//!    by the contour's Gaussian `blur`, become CIE L\*a\*b\* under the D65 white: the sRGB
//!    transfer curve is undone (IEC 61966-2-1), the linear values turned into XYZ by the sRGB
//!    matrix, and XYZ / white into L\*, a\*, b\* (CIE 15:2004). L\* runs from 0 (black) to 100
//!    (white).
//! 2. Distance: ΔE\*ab, the CIE76 colour difference, the Euclidean distance in L\*a\*b\*, from
//!    the reference colour, the mean L\*a\*b\* of those of the 3 × 3 pixels around the seed
//!    that lie within the tolerance of the seed's colour (less noisy than the seed alone, and
//!    never off the object when the seed is on a thin part of it). A ΔE of 1 is about the smallest
//!    difference an observer sees side by side, 2-10 a difference at a glance. CIE76 rather
//!    than ΔE2000: the tolerance is a slider the user moves until the region looks right, so
//!    the 2000 formula's corrections (blue hues, near-greys, its Lab-dependent weights) would
//!    only change which slider value that is, and CIE76 is a metric, cheap, and the same every
//!    implementation computes.
//! 3. Fill: the region is the pixels 4-connected to the seed through pixels within the
//!    tolerance (4 rather than 8 neighbours: a one-pixel diagonal gap in the object's edge does
//!    not let the fill leak into a background of similar colour), united with the pixels drawn
//!    by hand if any, kept to the part 8-connected to the seed, with its holes filled: the mask
//!    is every pixel the image border cannot reach through 4-connected pixels outside the
//!    region, which is what the tracer's outer boundary encloses (trace.rs). A mask of the seed
//!    pixel alone is "nothing picked", one of every pixel "the whole image": both are refused.
//! 4. Refine: the flood's boundary is moved by a graph cut, GrabCut-style (refine.rs): within
//!    15 px of it on either side, each pixel goes to the object or the background by a minimum
//!    cut of the −log densities of its colour under two Gaussian mixtures (5 components in
//!    L\*a\*b\*; the object's fitted to the region, the background's to a 20 px ring around
//!    it) plus GrabCut's contrast-sensitive term between neighbours (γ = 50, weight
//!    γ exp(−β ‖Δc‖²)/distance, 8 neighbours), refitted to the cut and cut again up to 4 times.
//!    The flood fills only the part of a colour gradient within the tolerance; the cut moves
//!    the boundary to where the colours' distributions and the strongest edges separate. The
//!    seed and the pixels drawn by hand stay on the object; the result is kept to the part
//!    8-connected to the seed and its holes filled again. A region or ring of fewer than 50
//!    pixels (too few for the mixtures) keeps the flood as it was. The tolerance thus sets the
//!    region the object's colours are learnt from and the band the cut may move in, no longer
//!    the boundary itself.
//! 5. The field traced (marching squares, trace.rs) is the tolerance margin T − ΔE, clamped to
//!    at least +0.01 on the mask and at most −0.01 off it: the outline runs through the mask's
//!    boundary pixels at the sub-pixel place where the colour crosses the tolerance (where the
//!    cut moved the boundary, within a pixel of the mask's edge).

use super::grey::GreyField;
use super::ContourError;
use crate::geometry::Point;
use serde::{Deserialize, Serialize};

/// Largest tolerance ΔE accepted: beyond the largest CIE76 difference between two sRGB
/// colours (258.7, from blue to green), every pixel would be within it.
pub const MAX_TOLERANCE: f64 = 260.0;

/// The tolerance a pick starts with, ΔE (CIE76): a clearly different object on a moderately
/// textured background.
pub const DEFAULT_TOLERANCE: f64 = 15.0;

/// The margin given to the traced field on either side of the mask's boundary, in ΔE.
const MARGIN: f32 = 0.01;

/// A pick by colour: the seed pixel and how far in colour the object may stray from it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColourPick {
    /// The seed, in pixels (x to the right, y down): the pixel (⌊x⌋, ⌊y⌋) is on the object.
    pub at: Point,
    /// The tolerance, ΔE\*ab (CIE76), 0 to [`MAX_TOLERANCE`]: a pixel joins the flood's region
    /// when its colour lies within it of the reference colour; the graph cut then moves that
    /// region's boundary by up to 15 px (module documentation, step 4).
    pub tolerance: f64,
}

impl ColourPick {
    /// Check the tolerance (the seed is checked against the image).
    pub fn validate(&self) -> Result<(), ContourError> {
        if (0.0..=MAX_TOLERANCE).contains(&self.tolerance) {
            Ok(())
        } else {
            Err(ContourError::InvalidTolerance(self.tolerance))
        }
    }
}

/// The picked region: one flag a pixel, row after row.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` flags, true on the object.
    pub data: Vec<bool>,
}

impl Mask {
    /// Number of pixels on the object.
    pub fn count(&self) -> usize {
        self.data.iter().filter(|&&m| m).count()
    }
}

/// The L\*a\*b\* colour of every pixel.
pub(crate) struct LabField {
    width: u32,
    height: u32,
    lab: Vec<[f32; 3]>,
}

impl LabField {
    /// From interleaved 8-bit samples with 3 (RGB) or 4 (RGBA) channels, each channel blurred
    /// by a Gaussian of `blur` px first (0 for none; the caller checks its range).
    pub(crate) fn from_samples(
        samples: &[u8],
        channels: usize,
        width: u32,
        height: u32,
        blur: f32,
    ) -> LabField {
        let channel = |c: usize| {
            let field = GreyField {
                width,
                height,
                data: samples
                    .chunks_exact(channels)
                    .map(|p| f32::from(p[c]))
                    .collect(),
            };
            if blur.is_normal() {
                field.blurred(blur)
            } else {
                field
            }
        };
        let (r, g, b) = (channel(0), channel(1), channel(2));
        let decode = srgb_decode_table();
        let lab = (0..r.data.len())
            .map(|i| lab_of_linear([r.data[i], g.data[i], b.data[i]].map(|v| linear(&decode, v))))
            .collect();
        LabField { width, height, lab }
    }
}

/// The sRGB transfer curve undone at the 256 stored levels (IEC 61966-2-1).
fn srgb_decode_table() -> [f32; 256] {
    std::array::from_fn(|v| {
        let c = v as f64 / 255.0;
        let lin = if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        };
        lin as f32
    })
}

/// The linear value of a stored level in [0, 255], interpolated between the table's levels
/// (blurred channels are fractional).
fn linear(table: &[f32; 256], v: f32) -> f32 {
    let v = v.clamp(0.0, 255.0);
    let i = (v as usize).min(254);
    let t = v - i as f32;
    table[i] + t * (table[i + 1] - table[i])
}

/// CIE L\*a\*b\* (D65) of linear sRGB values in [0, 1].
fn lab_of_linear([r, g, b]: [f32; 3]) -> [f32; 3] {
    // The sRGB primaries' matrix to XYZ (IEC 61966-2-1), each row divided by the D65 white's
    // X, Y, Z (0.95047, 1, 1.08883), so that white maps to (1, 1, 1).
    let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    let f = |t: f32| {
        // CIE's cube root with its linear toe below (6/29)³.
        const D: f32 = 6.0 / 29.0;
        if t > D * D * D {
            t.cbrt()
        } else {
            t / (3.0 * D * D) + 4.0 / 29.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIE L\*a\*b\* of a stored sRGB colour.
pub fn lab(rgb: [u8; 3]) -> [f32; 3] {
    let table = srgb_decode_table();
    lab_of_linear(rgb.map(|v| table[v as usize]))
}

/// ΔE\*ab (CIE76) between two L\*a\*b\* colours.
pub fn delta_e(p: [f32; 3], q: [f32; 3]) -> f32 {
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

/// What a pick gives the tracer: the mask, and the signed field whose positive part it is.
pub(crate) struct Picked {
    /// The region, holes filled.
    pub mask: Mask,
    /// T − ΔE, clamped to ≥ +0.01 on the mask and ≤ −0.01 off it (a field for
    /// `Binarized::signed`).
    pub field: GreyField,
    /// Row-major index of the mask's first pixel in raster order (where tracing starts).
    pub first: usize,
}

/// Pick the region of `pick` on `colours` (steps 2-5 of the module documentation), with the
/// pixels flagged in `drawn` (one a pixel, row-major) added. The tolerance is validated.
pub(crate) fn pick(
    colours: &LabField,
    pick: &ColourPick,
    drawn: Option<&[bool]>,
) -> Result<Picked, ContourError> {
    pick_with(colours, pick, drawn, true)
}

/// [`pick`], with the graph cut's refinement of the flood (step 4) or without it.
fn pick_with(
    colours: &LabField,
    pick: &ColourPick,
    drawn: Option<&[bool]>,
    refine: bool,
) -> Result<Picked, ContourError> {
    let (w, h) = (colours.width as usize, colours.height as usize);
    let p = pick.at;
    // Written so that NaN coordinates fail too.
    let on_image = p.x >= 0.0 && p.y >= 0.0 && p.x < w as f64 && p.y < h as f64;
    if !on_image {
        return Err(ContourError::PointOutside {
            x: p.x,
            y: p.y,
            width: colours.width,
            height: colours.height,
        });
    }
    let (sx, sy) = (p.x as usize, p.y as usize);
    let seed = sy * w + sx;
    // The reference: the mean of the 3 × 3 pixels around the seed whose colours lie within the
    // tolerance of the seed's (a ball about it, so the seed lies within the tolerance of it).
    let tolerance = pick.tolerance as f32;
    let mut reference = [0.0f32; 3];
    let mut count = 0.0f32;
    for y in sy.saturating_sub(1)..(sy + 2).min(h) {
        for x in sx.saturating_sub(1)..(sx + 2).min(w) {
            let c = colours.lab[y * w + x];
            if delta_e(c, colours.lab[seed]) <= tolerance {
                for k in 0..3 {
                    reference[k] += c[k];
                }
                count += 1.0;
            }
        }
    }
    let reference = reference.map(|v| v / count);
    let margin: Vec<f32> = colours
        .lab
        .iter()
        .map(|&c| tolerance - delta_e(c, reference))
        .collect();
    let within = |i: usize| margin[i] >= 0.0;
    let mut region = flood(w, h, seed, &within, false);
    if let Some(drawn) = drawn {
        for (r, &d) in region.iter_mut().zip(drawn) {
            *r |= d;
        }
        region = flood(w, h, seed, &|i| region[i], true);
    }
    let mut data = fill_holes(w, h, &region);
    if refine {
        let mut fixed = vec![false; w * h];
        fixed[seed] = true;
        if let Some(drawn) = drawn {
            for (f, &d) in fixed.iter_mut().zip(drawn) {
                *f |= d;
            }
        }
        if let Some(refined) =
            super::refine::refine(w, h, &colours.lab, &data, &fixed, &super::refine::SETTINGS)
        {
            let kept = flood(w, h, seed, &|i| refined[i], true);
            data = fill_holes(w, h, &kept);
        }
    }
    let mask = Mask {
        width: colours.width,
        height: colours.height,
        data,
    };
    match mask.count() {
        1 => {
            return Err(ContourError::NothingPicked {
                x: p.x,
                y: p.y,
                tolerance: pick.tolerance,
            })
        }
        n if n == w * h => {
            return Err(ContourError::WholeImagePicked {
                tolerance: pick.tolerance,
            })
        }
        _ => {}
    }
    let first = mask.data.iter().position(|&m| m).unwrap_or(seed);
    let signed = margin
        .iter()
        .zip(&mask.data)
        .map(|(&m, &on)| if on { m.max(MARGIN) } else { m.min(-MARGIN) })
        .collect();
    Ok(Picked {
        field: GreyField {
            width: colours.width,
            height: colours.height,
            data: signed,
        },
        mask,
        first,
    })
}

/// The region with its holes filled: every pixel the image border cannot reach through
/// 4-connected pixels off the region.
fn fill_holes(w: usize, h: usize, region: &[bool]) -> Vec<bool> {
    let mut outside = vec![false; w * h];
    let mut stack: Vec<usize> = (0..w * h)
        .filter(|&i| {
            let (x, y) = (i % w, i / w);
            (x == 0 || y == 0 || x + 1 == w || y + 1 == h) && !region[i]
        })
        .collect();
    for &i in &stack {
        outside[i] = true;
    }
    while let Some(i) = stack.pop() {
        for n in neighbours(w, h, i, false) {
            if !region[n] && !outside[n] {
                outside[n] = true;
                stack.push(n);
            }
        }
    }
    outside.iter().map(|&o| !o).collect()
}

/// The pixels connected to `seed` through pixels where `inside` holds (4- or 8-connected).
fn flood(
    w: usize,
    h: usize,
    seed: usize,
    inside: &dyn Fn(usize) -> bool,
    eight: bool,
) -> Vec<bool> {
    let mut seen = vec![false; w * h];
    seen[seed] = true;
    let mut stack = vec![seed];
    while let Some(i) = stack.pop() {
        for n in neighbours(w, h, i, eight) {
            if !seen[n] && inside(n) {
                seen[n] = true;
                stack.push(n);
            }
        }
    }
    seen
}

/// The 4 (or 8) neighbours of pixel i that lie on the w × h image.
pub(super) fn neighbours(w: usize, h: usize, i: usize, eight: bool) -> impl Iterator<Item = usize> {
    let (x, y) = ((i % w) as i64, (i / w) as i64);
    const STEPS: [(i64, i64); 8] = [
        (1, 0),
        (-1, 0),
        (0, 1),
        (0, -1),
        (1, 1),
        (-1, 1),
        (1, -1),
        (-1, -1),
    ];
    STEPS[..if eight { 8 } else { 4 }]
        .iter()
        .map(move |&(dx, dy)| (x + dx, y + dy))
        .filter(move |&(nx, ny)| nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64)
        .map(move |(nx, ny)| ny as usize * w + nx as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lab_of_reference_colours() {
        // Values from Bruce Lindbloom's calculator (sRGB, D65, no adaptation), to the 0.05 that
        // f32 and the four-digit matrix carry.
        let cases = [
            ([255, 255, 255], [100.0, 0.0, 0.0]),
            ([0, 0, 0], [0.0, 0.0, 0.0]),
            ([255, 0, 0], [53.24, 80.09, 67.20]),
            ([0, 255, 0], [87.73, -86.18, 83.18]),
            ([0, 0, 255], [32.30, 79.19, -107.86]),
            ([128, 128, 128], [53.59, 0.0, 0.0]),
        ];
        for (rgb, expected) in cases {
            let got = lab(rgb);
            for k in 0..3 {
                assert!((got[k] - expected[k]).abs() < 0.05, "{rgb:?}: {got:?}");
            }
        }
        // The largest difference in the gamut, blue to green, lies under MAX_TOLERANCE.
        let d = delta_e(lab([0, 0, 255]), lab([0, 255, 0]));
        assert!(
            (d - 258.7).abs() < 0.1 && f64::from(d) < MAX_TOLERANCE,
            "{d}"
        );
    }

    fn field(rows: &[&str]) -> LabField {
        let samples: Vec<u8> = rows
            .iter()
            .flat_map(|r| {
                r.chars().flat_map(|c| match c {
                    '#' => [200, 30, 30],
                    'o' => [190, 40, 35],
                    _ => [30, 120, 40],
                })
            })
            .collect();
        LabField::from_samples(&samples, 3, rows[0].len() as u32, rows.len() as u32, 0.0)
    }

    fn at(x: f64, y: f64, tolerance: f64) -> ColourPick {
        ColourPick {
            at: Point::new(x, y),
            tolerance,
        }
    }

    fn rows(mask: &Mask) -> Vec<String> {
        mask.data
            .chunks(mask.width as usize)
            .map(|r| r.iter().map(|&m| if m { '#' } else { '.' }).collect())
            .collect()
    }

    #[test]
    fn fill_is_four_connected_and_fills_holes() {
        // A ring of red with a green hole and a red island in it, a near-red pixel (o, ΔE ≈ 8)
        // on its edge, and a red pixel touching it only diagonally.
        let f = field(&[
            "........", ".####o..", ".#...#..", ".#.#.#..", ".#...#..", ".#####..", "......#.",
        ]);
        let p = pick(&f, &at(1.5, 1.5, 15.0), None).unwrap();
        assert_eq!(
            rows(&p.mask),
            ["........", ".#####..", ".#####..", ".#####..", ".#####..", ".#####..", "........"]
        );
        assert_eq!(p.first, 9);
        // At a tight tolerance the near-red pixel is left out; the fill goes round it.
        let tight = pick(&f, &at(1.5, 1.5, 3.0), None).unwrap();
        assert!(!tight.mask.data[8 + 5] && tight.mask.data[2 * 8 + 5]);
        // The field is positive exactly on the mask.
        for (v, m) in p.field.data.iter().zip(&p.mask.data) {
            assert_eq!(*v > 0.0, *m);
        }
    }

    #[test]
    fn drawn_pixels_join_and_bad_picks_are_refused() {
        let f = field(&["....", ".#..", "....", "...."]);
        let mut drawn = vec![false; 16];
        drawn[2 * 4 + 2] = true; // diagonal to the red pixel: joined (8-connected)
        drawn[3] = true; // apart: left out
        let p = pick(&f, &at(1.0, 1.0, 10.0), Some(&drawn)).unwrap();
        assert_eq!(rows(&p.mask), ["....", ".#..", "..#.", "...."]);
        // Without the drawn pixel the red pixel is alone in its colour: nothing is picked.
        assert_eq!(
            pick(&f, &at(1.2, 1.9, 10.0), None).err(),
            Some(ContourError::NothingPicked {
                x: 1.2,
                y: 1.9,
                tolerance: 10.0
            })
        );
        assert_eq!(
            pick(&f, &at(0.0, 3.0, 250.0), None).err(),
            Some(ContourError::WholeImagePicked { tolerance: 250.0 })
        );
        for (x, y) in [(-0.5, 1.0), (4.0, 1.0), (1.0, f64::NAN)] {
            assert!(matches!(
                pick(&f, &at(x, y, 10.0), None),
                Err(ContourError::PointOutside { .. })
            ));
        }
        for t in [-1.0, f64::NAN, f64::INFINITY, 261.0] {
            assert_eq!(
                at(1.0, 1.0, t).validate().map_err(|e| e.to_string()),
                Err(ContourError::InvalidTolerance(t).to_string())
            );
        }
    }

    use crate::synth_photo::{picture as photo, share_within, Blob};

    fn picked(rgba: &[u8], w: u32, h: u32, seed: Point, tolerance: f64) -> crate::contour::Traced {
        let params = crate::contour::ContourParams {
            blur: 1.5,
            ..Default::default()
        };
        let pick = ColourPick {
            at: seed,
            tolerance,
        };
        crate::contour::pick_rgba(rgba, w, h, &pick, None, &params).unwrap()
    }

    #[test]
    fn photo_like_object_is_picked_by_one_click() {
        let (w, h) = (220, 180);
        let blob = Blob {
            c: Point::new(112.3, 88.6),
            r0: 55.0,
            a3: 0.12,
            a5: 0.06,
        };
        let rgba = photo(w, h, blob, [205.0, 120.0, 55.0], 0x9e37_79b9_7f4a_7c15);
        // One click off-centre on the object; tolerance 25 ΔE: the stripes and noise spread the
        // object's colours (blurred by 1.5 px) over about ±12 ΔE, the background lies ~60 away.
        let traced = picked(&rgba, w, h, Point::new(100.0, 80.0), 25.0);
        let truth = blob.boundary(2000);
        let nodes = &traced.shape.nodes;
        assert_eq!(nodes.len(), 60);
        assert!(!traced.shape.self_intersects());
        // The target: within 3 px of the true boundary over ≥ 95 % of the outline's
        // length, and the other way round (observed: all of it within 1 px, both ways).
        let out = share_within(nodes, &truth, 3.0);
        let back = share_within(&truth, nodes, 3.0);
        assert!(out >= 0.95 && back >= 0.95, "{out} {back}");
        let (pick, mask) = traced.pick.as_ref().unwrap();
        assert_eq!(pick.tolerance, 25.0);
        // The mask is the blob, holes filled: its area within 3 % of the true one (the edge is
        // blended over 3 px and the tolerance cuts it a little inside; observed 0.984).
        let area = 0.5
            * (0..truth.len())
                .map(|i| truth[i].cross(truth[(i + 1) % truth.len()]))
                .sum::<f64>();
        let ratio = mask.count() as f64 / area;
        assert!((ratio - 1.0).abs() < 0.03, "{ratio}");
    }

    /// A striped, noisy object (the blob) on an out-of-focus background whose colour near the
    /// object lies within the tolerance of the object's and drifts away from it with the
    /// distance d from the boundary (smoothly, as a blurred wall behind a cat does).
    fn leaky_picture(w: u32, h: u32, blob: Blob) -> Vec<u8> {
        let mut noise = crate::synth_photo::Noise(0x2545_f491);
        let mut rgba = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let p = Point::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                let d = blob.outside(p);
                let stripes = 18.0 * ((f64::from(x) + 0.6 * f64::from(y)) / 3.0).sin();
                let fg = [205.0, 120.0, 55.0].map(|c| c + stripes + 4.0 * noise.normal());
                let drift = (d / 30.0).clamp(0.0, 1.0);
                let bg = [
                    210.0 - 20.0 * drift,
                    135.0 - 10.0 * drift,
                    85.0 + 70.0 * drift,
                ]
                .map(|c| c + 1.5 * noise.normal());
                let t = blob.edge(p);
                for k in 0..3 {
                    rgba.push((fg[k] * (1.0 - t) + bg[k] * t).round().clamp(0.0, 255.0) as u8);
                }
                rgba.push(255);
            }
        }
        rgba
    }

    #[test]
    fn refinement_recovers_the_boundary_where_the_flood_leaks() {
        let (w, h) = (200, 170);
        let blob = Blob {
            c: Point::new(101.4, 86.2),
            r0: 50.0,
            a3: 0.1,
            a5: 0.05,
        };
        let rgba = leaky_picture(w, h, blob);
        let colours = LabField::from_samples(&rgba, 4, w, h, 0.0);
        let click = at(95.0, 80.0, 25.0);
        let area = |m: &Mask| m.count() as f64 / (std::f64::consts::PI * 50.0 * 50.0);
        let plain = pick_with(&colours, &click, None, false).unwrap().mask;
        let params = crate::contour::ContourParams::default();
        let traced = crate::contour::pick_rgba(&rgba, w, h, &click, None, &params).unwrap();
        let truth = blob.boundary(2000);
        let nodes = &traced.shape.nodes;
        let out = share_within(nodes, &truth, 1.0);
        let back = share_within(&truth, nodes, 1.0);
        let refined = &traced.pick.as_ref().unwrap().1;
        // The flood at 25 ΔE leaks some 10 px into the background all round (the background
        // at the edge is 11.7 ΔE from the object's mean colour and drifts away by about 1.3 ΔE
        // a px, reaching 25 at 10 px): observed 1.40 times the blob's area.
        assert!(area(&plain) > 1.3, "{}", area(&plain));
        // The cut puts the outline back on the edge: within 1 px of the true boundary all along
        // both ways (observed 100 %; 1 px is a third of the edge's 3 px blend), the area
        // within 2 % (observed +0.5 %).
        assert!(out >= 0.95 && back >= 0.95, "{out} {back}");
        assert!((area(refined) - 1.0).abs() < 0.02, "{}", area(refined));
        // Deterministic: the same picture gives the same mask.
        let again = crate::contour::pick_rgba(&rgba, w, h, &click, None, &params).unwrap();
        assert_eq!(&again.pick.unwrap().1, refined);
    }

    #[test]
    fn morph_between_two_picked_objects_arrives() {
        let (w, h) = (220, 180);
        let a = Blob {
            c: Point::new(110.0, 90.0),
            r0: 50.0,
            a3: 0.12,
            a5: 0.0,
        };
        let b = Blob {
            c: Point::new(105.0, 92.0),
            r0: 58.0,
            a3: 0.0,
            a5: 0.1,
        };
        let img_a = photo(w, h, a, [205.0, 120.0, 55.0], 1);
        let img_b = photo(w, h, b, [60.0, 70.0, 170.0], 2);
        let sa = picked(&img_a, w, h, a.c, 25.0).shape;
        let sb = picked(&img_b, w, h, b.c, 25.0).shape;
        let result =
            crate::morph::morph(&sa, &sb, None, &crate::morph::MorphConfig::default()).unwrap();
        assert_eq!(result.stop, crate::dynamics::Stop::Approach);
    }
}
