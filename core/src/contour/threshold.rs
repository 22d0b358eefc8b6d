//! Separating object from background: the grey level (Otsu's or the user's), which side of it
//! the object is on (the user's choice, or a guess from the image border), and the signed field
//! that the labelling and the contour tracer read.
//!
//! Convention (that of OpenCV's `THRESH_BINARY`): with threshold T the object is the pixels with
//! grey g > T, or g ≤ T when inverted. The contour is the iso-line g = T + ½, which lies exactly
//! between the two classes of integer levels.

use super::grey::GreyField;

/// Otsu's threshold of the field, refined to sit halfway between the object's and the
/// background's grey; `None` when the field has a single grey level.
///
/// Otsu (1979): the level maximising the between-class variance ω₀ω₁(μ₀ − μ₁)² of the 256-bin
/// histogram. It decides which pixels are object and which background, but not precisely
/// where between their greys the iso-line should run: drawings have spiky histograms that give
/// Otsu a plateau of equally good levels, and the many half-covered edge pixels drag class
/// means and the choice off-centre. A blurred or anti-aliased edge is at 50 % of the way from
/// background to object grey, so the level is then moved, as in Ridler & Calvard's isodata
/// iteration but with class medians (which edge pixels barely move) instead of means, to the
/// midpoint of the two classes' medians, iterated until the classes no longer change.
pub fn otsu(field: &GreyField) -> Option<u8> {
    let mut hist = [0u64; 256];
    for &g in &field.data {
        hist[bin(g)] += 1;
    }
    let mut t = otsu_of_histogram(&hist)?;
    // Usually one or two steps; 64 bound a cycle between two levels.
    for _ in 0..64 {
        let next = median_midpoint(&hist, t);
        if next == t {
            break;
        }
        t = next;
    }
    Some(t)
}

fn otsu_of_histogram(hist: &[u64; 256]) -> Option<u8> {
    let total: f64 = hist.iter().map(|&n| n as f64).sum();
    let sum: f64 = hist
        .iter()
        .enumerate()
        .map(|(i, &n)| i as f64 * n as f64)
        .sum();
    let (mut w0, mut m0) = (0.0f64, 0.0f64);
    let mut best: Option<(u8, f64)> = None;
    for (t, &n) in hist.iter().enumerate().take(255) {
        w0 += n as f64;
        m0 += t as f64 * n as f64;
        let w1 = total - w0;
        if w0 > 0.0 && w1 > 0.0 {
            // ω₀ω₁(μ₀ − μ₁)² up to the constant factor 1/total².
            let d = m0 / w0 - (sum - m0) / w1;
            let between = w0 * w1 * d * d;
            if best.is_none_or(|(_, b)| between > b) {
                best = Some((t as u8, between));
            }
        }
    }
    best.map(|(t, _)| t)
}

/// The level T' whose iso-line T' + ½ is nearest the midpoint of the medians of the classes
/// ≤ T and > T (T' = ⌊(m₀ + m₁)/2⌋); T itself if a class is empty.
fn median_midpoint(hist: &[u64; 256], t: u8) -> u8 {
    let median = |range: std::ops::RangeInclusive<usize>| {
        let n: u64 = hist[range.clone()].iter().sum();
        let mut seen = 0;
        range.into_iter().find(|&i| {
            seen += hist[i];
            2 * seen >= n && n > 0
        })
    };
    match (median(0..=t as usize), median(t as usize + 1..=255)) {
        (Some(m0), Some(m1)) => ((m0 + m1) / 2).min(254) as u8,
        _ => t,
    }
}

/// The histogram bin of a grey value: the nearest level (values are in [0, 255]; the float to
/// integer cast saturates, so anything else lands in bin 0 or 255).
pub fn bin(g: f32) -> usize {
    ((g + 0.5) as usize).min(255)
}

/// Guess whether the object is dark on a light background: true when most pixels of the image
/// border are brighter than the threshold (the border is usually background, even when the
/// object touches it).
pub fn guess_inverted(field: &GreyField, threshold: u8) -> bool {
    let level = f32::from(threshold) + 0.5;
    let (w, h) = (field.width, field.height);
    let mut border = Vec::with_capacity(2 * (w as usize + h as usize));
    for x in 0..w {
        border.push((x, 0));
        if h > 1 {
            border.push((x, h - 1));
        }
    }
    for y in 1..h.saturating_sub(1) {
        border.push((0, y));
        if w > 1 {
            border.push((w - 1, y));
        }
    }
    let bright = border
        .iter()
        .filter(|&&(x, y)| field.at(x, y) > level)
        .count();
    2 * bright > border.len()
}

/// The grey field seen through a threshold: h = ±(g − (T + ½)), positive on the object.
#[derive(Clone, Copy, Debug)]
pub struct Binarized<'a> {
    field: &'a GreyField,
    level: f32,
    sign: f32,
}

impl<'a> Binarized<'a> {
    /// The object is g > T, or g ≤ T (for integer levels) when `inverted`.
    pub fn new(field: &'a GreyField, threshold: u8, inverted: bool) -> Binarized<'a> {
        Binarized {
            field,
            level: f32::from(threshold) + 0.5,
            sign: if inverted { -1.0 } else { 1.0 },
        }
    }

    /// A field that is already signed, positive on the object (the colour pick's tolerance
    /// margin, pick.rs).
    pub fn signed(field: &'a GreyField) -> Binarized<'a> {
        Binarized {
            field,
            level: 0.0,
            sign: 1.0,
        }
    }

    /// Image width in pixels.
    pub fn width(&self) -> u32 {
        self.field.width
    }

    /// Image height in pixels.
    pub fn height(&self) -> u32 {
        self.field.height
    }

    /// h at a pixel index (row-major); positive on the object.
    pub fn value(&self, index: usize) -> f32 {
        self.sign * (self.field.data[index] - self.level)
    }

    /// Whether the pixel at a row-major index is on the object's side.
    pub fn inside(&self, index: usize) -> bool {
        self.value(index) > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field(w: u32, h: u32, f: impl Fn(u32, u32) -> f32) -> GreyField {
        let data = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| f(x, y));
        GreyField {
            width: w,
            height: h,
            data: data.collect(),
        }
    }

    #[test]
    fn otsu_of_two_spikes_is_their_midpoint() {
        let f = field(10, 10, |x, _| if x < 3 { 40.0 } else { 200.0 });
        // Every level in 40..=199 separates the spikes equally well; the iso-line T + ½ is put
        // nearest the midpoint 120.
        assert_eq!(otsu(&f), Some(120));
    }

    #[test]
    fn otsu_ignores_half_covered_edge_pixels() {
        // Background 0, object 255, and many edge pixels half covered (128) plus a few quarter
        // (64) and three-quarter (191) covered corners: the iso-line must stay at mid-grey,
        // at 127.5, halfway from 0 to 255 (the class means, 0.5 and 218.4, would put it at 109.5
        // and move every half-covered edge 0.15 px outwards).
        let mut data = vec![0.0f32; 500];
        data.extend(vec![255.0f32; 300]);
        data.extend(vec![128.0f32; 120]);
        data.extend(vec![64.0f32; 4]);
        data.extend(vec![191.0f32; 4]);
        let f = GreyField {
            width: data.len() as u32,
            height: 1,
            data,
        };
        assert_eq!(otsu(&f), Some(127));
    }

    #[test]
    fn otsu_separates_two_noisy_classes() {
        // Two boxcar classes, 60 ± 20 (40 %) and 180 ± 20 (60 %): Otsu's level lies between them
        // and classifies every pixel correctly.
        let f = field(100, 41, |x, y| {
            let jitter = (y as f32) - 20.0;
            if x < 40 {
                60.0 + jitter
            } else {
                180.0 + jitter
            }
        });
        let t = otsu(&f).unwrap();
        assert!((80..160).contains(&t), "{t}");
    }

    #[test]
    fn otsu_matches_brute_force_within_class_variance() {
        // Otsu's level also minimises the weighted within-class variance; check on a lopsided,
        // three-level field against brute force over all levels.
        let values = [12.0, 90.0, 91.0, 150.0, 230.0];
        let counts = [50usize, 7, 3, 20, 30];
        let mut data = Vec::new();
        for (v, n) in values.iter().zip(counts) {
            data.extend(std::iter::repeat_n(*v as f32, n));
        }
        let f = GreyField {
            width: data.len() as u32,
            height: 1,
            data: data.clone(),
        };
        let within = |t: f64| {
            let (lo, hi): (Vec<f64>, Vec<f64>) =
                data.iter().map(|&v| f64::from(v)).partition(|&v| v <= t);
            let var = |c: &[f64]| {
                let m = c.iter().sum::<f64>() / c.len() as f64;
                c.iter().map(|v| (v - m).powi(2)).sum::<f64>()
            };
            var(&lo) + var(&hi)
        };
        let t = f64::from(otsu(&f).unwrap());
        for cut in [12.0, 91.0, 150.0] {
            assert!(within(t) <= within(cut) + 1e-9, "{t} vs {cut}");
        }
    }

    #[test]
    fn otsu_of_a_uniform_field_is_none() {
        assert_eq!(otsu(&field(5, 5, |_, _| 0.0)), None);
        assert_eq!(otsu(&field(5, 5, |_, _| 255.0)), None);
    }

    #[test]
    fn border_decides_the_side() {
        let disc = |bg: f32, fg: f32| {
            field(20, 20, move |x, y| {
                let (dx, dy) = (x as f32 - 9.5, y as f32 - 9.5);
                if dx * dx + dy * dy < 36.0 {
                    fg
                } else {
                    bg
                }
            })
        };
        assert!(!guess_inverted(&disc(0.0, 255.0), 127));
        assert!(guess_inverted(&disc(255.0, 0.0), 127));
        // An object covering a third of the border does not fool it.
        let touching = field(30, 30, |x, _| if x < 10 { 0.0 } else { 250.0 });
        assert!(guess_inverted(&touching, 127));
    }

    #[test]
    fn binarized_sides() {
        let f = field(3, 1, |x, _| [100.0, 127.0, 128.0][x as usize]);
        let light = Binarized::new(&f, 127, false);
        assert_eq!(
            (0..3).map(|i| light.inside(i)).collect::<Vec<_>>(),
            [false, false, true]
        );
        let dark = Binarized::new(&f, 127, true);
        assert_eq!(
            (0..3).map(|i| dark.inside(i)).collect::<Vec<_>>(),
            [true, true, false]
        );
        assert_eq!(light.value(2), 0.5);
    }
}
