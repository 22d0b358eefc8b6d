//! Corners of the traced outline, kept sharp through its smoothing (step 5 of contour/mod.rs).
//!
//! The smoothing at σ = h/2 (smooth.rs) low-passes the whole outline, corners included: a
//! star's tips came out 14 px short on a 512 px image at 60 nodes, a cross's corners 10 px,
//! and evenly spaced nodes straddled what was left of them. So the outline's corners are found
//! first, on the outline smoothed only at the pixel's scale ([`LIGHT_SIGMA`]): the samples
//! where the direction turns by at least [`CORNER_TURN`] between the chords to the points h/2
//! behind and h/2 ahead (h the node spacing), the sharpest within h on either side. A circle of
//! N nodes turns by 360°/N over h, a photo's fur jagged by a few pixels by a few degrees over
//! the same chords, a square's corner by 90°. Then each stretch between two corners is smoothed
//! on its own, as an open curve whose ends stay where they are ([`smooth_between`]), and the
//! resampling puts a node on every corner (resample.rs).

use crate::geometry::Point;

/// The light smoothing's σ, px of arc length: the marching squares' sub-pixel steps, not the
/// outline's shape.
pub const LIGHT_SIGMA: f64 = 1.0;

/// Least turn of the outline, radians, between the chords h/2 behind and h/2 ahead of a
/// sample, and between those h behind and h ahead, for it to be a corner (45°).
pub const CORNER_TURN: f64 = std::f64::consts::FRAC_PI_4;

/// Most corners, as a share of the nodes: a node on every corner and the rest spread between
/// them, so that some stretches keep their even spacing.
const MOST_CORNERS: f64 = 0.5;

/// The corners of the closed, evenly sampled outline `samples` (indices, ascending) for nodes
/// `h` px of arc apart: [`CORNER_TURN`] or more over ± h/2, the sharpest within h, at most
/// [`MOST_CORNERS`] of the nodes (the sharpest kept).
pub fn find(samples: &[Point], h: f64) -> Vec<usize> {
    let m = samples.len();
    let length = super::resample::perimeter(samples);
    if m < 8 || length.is_nan() || length <= 0.0 || h.is_nan() || h <= 0.0 {
        return Vec::new();
    }
    let step = length / m as f64;
    let w = ((0.5 * h / step).round() as usize).clamp(1, m / 8);
    let turn_over = |i: usize, w: usize| {
        let back = samples[i] - samples[(i + m - w) % m];
        let ahead = samples[(i + w) % m] - samples[i];
        back.cross(ahead).atan2(back.dot(ahead)).abs()
    };
    let turn: Vec<f64> = (0..m).map(|i| turn_over(i, w)).collect();
    // The sharpest within ± 2w samples (± h); of equal turns, the first. A corner turns as much
    // over ± h as over ± h/2 (straight sides), jags shorter than h far less.
    let mut corners: Vec<usize> = (0..m)
        .filter(|&i| {
            turn[i] >= CORNER_TURN
                && turn_over(i, 2 * w) >= CORNER_TURN
                && (1..=2 * w).all(|d| {
                    let (before, after) = (turn[(i + m - d) % m], turn[(i + d) % m]);
                    turn[i] > before && turn[i] >= after
                })
        })
        .collect();
    let most = (MOST_CORNERS * length / h).floor() as usize;
    if corners.len() > most {
        corners.sort_by(|&a, &b| turn[b].total_cmp(&turn[a]).then(a.cmp(&b)));
        corners.truncate(most);
        corners.sort_unstable();
    }
    corners
}

/// The closed, evenly sampled outline `samples` with each stretch between consecutive
/// `corners` (sample indices, ascending; none: the outline is returned as it is) smoothed on its
/// own by the twiced Gaussian of `sigma` px (smooth.rs), as an open curve: beyond its ends it is
/// continued by its point reflection through them, 2 z(end) − z(end ∓ s), so that the ends stay
/// fixed and a straight side stays straight up to its corner. The corners are kept exactly;
/// the samples keep their indices.
pub fn smooth_between(samples: &[Point], corners: &[usize], sigma: f64) -> Vec<Point> {
    let m = samples.len();
    if corners.is_empty() || m < 2 || sigma.is_nan() || sigma <= 0.0 {
        return samples.to_vec();
    }
    let length = super::resample::perimeter(samples);
    let s = sigma / (length / m as f64);
    let reach = (4.0 * s).ceil() as isize;
    let kernel: Vec<f64> = (-reach..=reach)
        .map(|d| (-0.5 * (d as f64 / s).powi(2)).exp())
        .collect();
    let total: f64 = kernel.iter().sum();
    let kernel: Vec<f64> = kernel.iter().map(|k| k / total).collect();
    let mut out = samples.to_vec();
    for (k, &first) in corners.iter().enumerate() {
        let last = corners[(k + 1) % corners.len()];
        let len = if last > first {
            last - first
        } else {
            last + m - first
        };
        let arc: Vec<Point> = (0..=len).map(|j| samples[(first + j) % m]).collect();
        let once = gaussian_open(&arc, &kernel);
        let twice = gaussian_open(&once, &kernel);
        // Twicing, G + G(I − G) = 2G − G²: the Gaussian's shrinking of curved stretches
        // squared, as smooth.rs.
        for j in 1..len {
            out[(first + j) % m] = once[j] * 2.0 - twice[j];
        }
    }
    out
}

/// The open polyline `arc` convolved with the normalised `kernel` (odd length, centred), the
/// polyline continued beyond each end by its point reflection through that end.
fn gaussian_open(arc: &[Point], kernel: &[f64]) -> Vec<Point> {
    let n = arc.len() as isize;
    let reach = (kernel.len() / 2) as isize;
    let at = |j: isize| -> Point {
        // Reflected as often as a kernel wider than the arc needs: z(−s) = 2 z(0) − z(s) and
        // z(L + s) = 2 z(L) − z(L − s).
        let (mut j, mut base, mut sign) = (j, Point::default(), 1.0);
        loop {
            if j < 0 {
                base += arc[0] * (2.0 * sign);
                sign = -sign;
                j = -j;
            } else if j >= n {
                base += arc[(n - 1) as usize] * (2.0 * sign);
                sign = -sign;
                j = 2 * (n - 1) - j;
            } else {
                return base + arc[j as usize] * sign;
            }
        }
    };
    (0..n)
        .map(|j| {
            kernel
                .iter()
                .enumerate()
                .fold(Point::default(), |acc, (d, &k)| {
                    acc + at(j + d as isize - reach) * k
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The closed polygon `vertices` sampled every `step` px of arc.
    fn sampled(vertices: &[Point], step: f64) -> Vec<Point> {
        let mut out = Vec::new();
        for i in 0..vertices.len() {
            let (a, b) = (vertices[i], vertices[(i + 1) % vertices.len()]);
            let n = (a.distance(b) / step).round().max(1.0) as usize;
            out.extend((0..n).map(|k| a.lerp(b, k as f64 / n as f64)));
        }
        out
    }

    #[test]
    fn a_square_has_its_four_corners_and_a_circle_none() {
        let square = [
            Point::new(0.0, 0.0),
            Point::new(100.0, 0.0),
            Point::new(100.0, 100.0),
            Point::new(0.0, 100.0),
        ];
        let s = sampled(&square, 0.5);
        let found = find(&s, 400.0 / 60.0);
        let at: Vec<Point> = found.iter().map(|&i| s[i]).collect();
        assert_eq!(at, square.to_vec());
        // A circle's turn over h is 360°/N; a regular 30-gon's corners 12° each.
        let circle: Vec<Point> = (0..2000)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / 2000.0;
                Point::new(50.0 * a.cos(), 50.0 * a.sin())
            })
            .collect();
        assert!(find(&circle, 2.0 * PI * 50.0 / 60.0).is_empty());
        let gon: Vec<Point> = (0..30)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / 30.0;
                Point::new(50.0 * a.cos(), 50.0 * a.sin())
            })
            .collect();
        assert!(find(&sampled(&gon, 0.5), 2.0 * PI * 50.0 / 60.0).is_empty());
    }

    #[test]
    fn jags_of_a_few_pixels_are_not_corners() {
        // A circle of radius 100 whose radius jumps by ±1.5 px every 4 px of arc, as fur traced
        // at a threshold: over chords of h/2 = 5 px and more its direction barely turns.
        let m = 4000;
        let jagged: Vec<Point> = (0..m)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / m as f64;
                let r = 100.0 + if (k / 25) % 2 == 0 { 1.5 } else { -1.5 };
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect();
        let h = 2.0 * PI * 100.0 / 60.0;
        let light = crate::contour::smooth::smooth(&jagged, LIGHT_SIGMA);
        assert!(find(&light, h).is_empty());
    }

    #[test]
    fn smoothing_between_corners_keeps_them_and_straight_sides() {
        // A triangle with a 1 px wiggle on its sides: the corners stay, the sides come back
        // straight, and the wiggle is gone.
        let tri = [
            Point::new(0.0, 0.0),
            Point::new(200.0, 0.0),
            Point::new(100.0, 170.0),
        ];
        let mut s = sampled(&tri, 0.5);
        let corners = find(&s, 570.0 / 60.0);
        assert_eq!(corners.len(), 3);
        for (k, p) in s.iter_mut().enumerate() {
            if !corners.contains(&k) {
                p.y += (k as f64 * 0.9).sin();
            }
        }
        let smooth = smooth_between(&s, &corners, 5.0);
        for &c in &corners {
            assert_eq!(smooth[c], s[c]);
        }
        // The base y = 0 from (0, 0) to (200, 0), away from its ends by more than σ.
        for p in smooth
            .iter()
            .filter(|p| p.y.abs() < 3.0 && p.x > 10.0 && p.x < 190.0)
        {
            assert!(p.y.abs() < 0.05, "{p:?}");
        }
        assert!(smooth_between(&s, &[], 5.0) == s);
    }
}
