//! Smoothing of the traced boundary along its arc length, before it is resampled to N nodes.
//!
//! The traced polyline follows the pixels: on a photo its edge is jagged by noise and texture at
//! the scale of a pixel or a few, and resampling it at N nodes a spacing h apart samples those
//! wiggles too coarsely: a node on a spike and the next one beside it give chords that cut
//! across each other, and the contour crosses itself. So the boundary is low-pass filtered
//! first, at a width σ tied to h (contour/mod.rs: σ = h/2, doubled while the resampled contour
//! still crosses itself).
//!
//! The filter acts on the closed curve z(s) = x(s) + i y(s) as a periodic signal of the arc
//! length s ∈ [0, L): z is sampled at M equal steps of s (M a power of two, steps of at most
//! ½ px), and its Fourier coefficient of frequency k cycles per L is multiplied by
//! 1 − (1 − g_k)², with g_k = exp(−2π² σ² k² / L²) the response of a Gaussian of standard
//! deviation σ (in px of arc length). That is Tukey's "twicing" of the Gaussian, G + G(I − G):
//! the Gaussian alone shrinks a circle of radius r by σ²/(2r²) of its radius (every curved
//! stretch moves inwards by about σ²κ/2), twicing by the square of that, while wiggles much
//! shorter than σ are still removed (response ≈ 2 g_k). At σ = h/2 a wiggle of wavelength 2h
//! (the finest N nodes can carry) keeps half its amplitude, one of wavelength h a seventieth,
//! and the outline's own shape (wavelengths of many h) all of it.

use crate::geometry::Point;
use rustfft::algorithm::Radix4;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftDirection};

/// Longest step between the samples of the boundary, in px of arc length.
const MAX_STEP: f64 = 0.5;

/// Fewest and most samples M. The upper bound keeps the FFT at a few milliseconds: 2¹⁸ half-pixel
/// steps are a boundary of 131 072 px, longer than that of any image under the decoder's limits
/// that is not all texture.
const MIN_SAMPLES: usize = 64;
const MAX_SAMPLES: usize = 1 << 18;

/// The closed polyline `points` (at least 2 distinct points) smoothed along its arc length by
/// the twiced Gaussian of standard deviation `sigma` px, as M evenly spaced points of the same
/// orientation (M a power of two, steps of at most ½ px where the length allows). `sigma` ≤ 0
/// returns the even samples unfiltered.
pub fn smooth(points: &[Point], sigma: f64) -> Vec<Point> {
    let (samples, length) = even_samples(points);
    if sigma.is_nan() || sigma <= 0.0 || length <= 0.0 {
        return samples;
    }
    let m = samples.len();
    let mut z: Vec<Complex<f64>> = samples.iter().map(|p| Complex::new(p.x, p.y)).collect();
    Radix4::new(m, FftDirection::Forward).process(&mut z);
    for (j, c) in z.iter_mut().enumerate() {
        // Frequency of bin j in cycles per length: j, or j − M for the upper half (negative).
        let k = if j <= m / 2 {
            j as f64
        } else {
            j as f64 - m as f64
        };
        let g = (-2.0 * std::f64::consts::PI.powi(2) * (sigma * k / length).powi(2)).exp();
        // rustfft's inverse is not normalised: divide by M here.
        *c *= (1.0 - (1.0 - g).powi(2)) / m as f64;
    }
    Radix4::new(m, FftDirection::Inverse).process(&mut z);
    z.into_iter().map(|c| Point::new(c.re, c.im)).collect()
}

/// The closed polyline at M evenly spaced arc lengths kL/M from its first point, and its length
/// L.
fn even_samples(points: &[Point]) -> (Vec<Point>, f64) {
    let n = points.len();
    let mut arc = Vec::with_capacity(n + 1);
    let mut s = 0.0;
    arc.push(0.0);
    for i in 0..n {
        s += points[i].distance(points[(i + 1) % n]);
        arc.push(s);
    }
    let length = s;
    let wanted = (length / MAX_STEP).ceil() as usize;
    let m = wanted
        .clamp(MIN_SAMPLES, MAX_SAMPLES)
        .next_power_of_two()
        .min(MAX_SAMPLES);
    let mut out = Vec::with_capacity(m);
    let mut j = 0;
    for k in 0..m {
        let t = length * k as f64 / m as f64;
        while j + 1 < n && arc[j + 1] <= t {
            j += 1;
        }
        let seg = arc[j + 1] - arc[j];
        let f = if seg > 0.0 { (t - arc[j]) / seg } else { 0.0 };
        out.push(points[j].lerp(points[(j + 1) % n], f.clamp(0.0, 1.0)));
    }
    (out, length)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::signed_area;
    use std::f64::consts::PI;

    fn circle(r: f64, m: usize) -> Vec<Point> {
        (0..m)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / m as f64;
                Point::new(50.0 + r * a.cos(), 40.0 + r * a.sin())
            })
            .collect()
    }

    #[test]
    fn circle_keeps_its_radius() {
        // σ = r/3 would shrink a circle by σ²/(2r²) = 5.6 % under the Gaussian alone; twicing
        // leaves the square of that, 0.3 % (0.06 px of 20).
        let r = 20.0;
        let s = smooth(&circle(r, 2000), r / 3.0);
        let c = Point::new(50.0, 40.0);
        for p in &s {
            let e = (p.distance(c) - r).abs();
            assert!(e < 0.08, "{p:?}: {e}");
        }
        assert!(s.len().is_power_of_two() && s.len() >= 251);
    }

    #[test]
    fn short_wiggles_are_removed_and_orientation_kept() {
        // A circle of radius 30 with a radial wiggle of amplitude 0.5 px and wavelength 2π·30/40
        // = 4.7 px: at σ = 3 px its response 2 g ≈ 2 exp(−2π²·9/4.7²) = 6e-4 vanishes.
        let (r, m) = (30.0, 3000);
        let bumpy: Vec<Point> = (0..m)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / m as f64;
                let rr = r + 0.5 * (40.0 * a).sin();
                Point::new(rr * a.cos(), rr * a.sin())
            })
            .collect();
        let s = smooth(&bumpy, 3.0);
        for p in &s {
            // The wiggle's mean radius is r; what is left is its second-order bias (a²/(4r)).
            assert!((p.norm() - r).abs() < 0.1, "{p:?}");
        }
        assert!(signed_area(&s) > 0.0 && signed_area(&bumpy) > 0.0);
        let reversed: Vec<Point> = bumpy.iter().rev().copied().collect();
        assert!(signed_area(&smooth(&reversed, 3.0)) < 0.0);
    }

    #[test]
    fn no_sigma_is_even_resampling() {
        let square = [
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
        ];
        let s = smooth(&square, 0.0);
        // 40 px at ½ px steps is 80 samples: 128, a step of 0.3125 px.
        assert_eq!(s.len(), 128);
        assert_eq!(s[0], Point::new(0.0, 0.0));
        assert!((s[32] - Point::new(10.0, 0.0)).norm() < 1e-12);
        assert!((signed_area(&s) - 100.0).abs() < 1e-9);
    }
}
