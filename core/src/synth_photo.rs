//! Photo-like synthetic pictures with a known object (issue #21): a textured, noisy, unevenly
//! lit background and on it an object of another colour with a texture of its own and a soft
//! edge, whose true boundary is known in closed form. The colour pick's tests, the test
//! fixture `tests/fixtures/photo_like.jpg` and the page's end-to-end test use them. Seeded, so a
//! seed always gives the same picture on every platform.

use crate::geometry::{distance_to_polyline, Point};

/// A deterministic noise source (xorshift64*), uniform in [0, 1).
pub(crate) struct Noise(pub(crate) u64);

impl Noise {
    pub(crate) fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Approximately normal, standard deviation 1 (sum of 4 uniforms).
    pub(crate) fn normal(&mut self) -> f64 {
        ((0..4).map(|_| self.uniform()).sum::<f64>() - 2.0) * 3f64.sqrt()
    }
}

/// The object's boundary: r(θ) = r₀ (1 + a₃ sin 3θ + a₅ cos 5θ) about the centre c, in pixels
/// (θ measured from the x axis towards y, i.e. clockwise on screen).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blob {
    /// Centre, in pixels.
    pub c: Point,
    /// Mean radius r₀, in pixels.
    pub r0: f64,
    /// Relative amplitude of the three-lobed term.
    pub a3: f64,
    /// Relative amplitude of the five-lobed term.
    pub a5: f64,
}

impl Blob {
    /// The boundary's distance from the centre at angle θ, in pixels.
    pub fn radius(&self, theta: f64) -> f64 {
        self.r0 * (1.0 + self.a3 * (3.0 * theta).sin() + self.a5 * (5.0 * theta).cos())
    }

    /// Signed radial distance of p outside the boundary, in pixels (negative inside).
    pub fn outside(&self, p: Point) -> f64 {
        let d = p - self.c;
        d.norm() - self.radius(d.y.atan2(d.x))
    }

    /// The background's share of the colour at `p` where the edge is blended over 3 px: a
    /// smoothstep of the signed distance [`Blob::outside`] from −1.5 (0, the object) to +1.5 px
    /// (1, the background), half-way on the true boundary.
    pub fn edge(&self, p: Point) -> f64 {
        let t = ((self.outside(p) + 1.5) / 3.0).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    }

    /// The boundary as a closed polygon of `m` points at equal angles.
    pub fn boundary(&self, m: usize) -> Vec<Point> {
        (0..m)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / m as f64;
                self.c + Point::new(t.cos(), t.sin()) * self.radius(t)
            })
            .collect()
    }
}

/// A `w` × `h` straight-alpha RGBA picture, opaque, row after row: a greenish background lit
/// from 85 % (left) to 115 % (right), with a texture of blotches (±14 levels) and per-pixel
/// noise (σ = 8 levels a channel), and on it the blob in `colour` (sRGB levels), striped like
/// fur (±18 levels) and noisy too, its edge blended over 3 px ([`Blob::edge`]).
pub fn picture(w: u32, h: u32, blob: Blob, colour: [f64; 3], seed: u64) -> Vec<u8> {
    let mut noise = Noise(seed | 1);
    let mut rgba = Vec::with_capacity(4 * w as usize * h as usize);
    for y in 0..h {
        for x in 0..w {
            let (fx, fy) = (f64::from(x), f64::from(y));
            let p = Point::new(fx + 0.5, fy + 0.5);
            let light = 0.85 + 0.3 * fx / f64::from(w);
            let blotch = 14.0 * ((fx / 9.0).sin() * (fy / 7.0).cos());
            let bg = [95.0, 125.0, 85.0].map(|c| c * light + blotch);
            let stripes = 18.0 * ((fx + 0.6 * fy) / 3.0).sin();
            let fg = colour.map(|c| c + stripes);
            let inside = 1.0 - blob.edge(p);
            for k in 0..3 {
                let v = bg[k] + inside * (fg[k] - bg[k]) + 8.0 * noise.normal();
                rgba.push(v.round().clamp(0.0, 255.0) as u8);
            }
            rgba.push(255);
        }
    }
    rgba
}

/// The share of the closed polygon `a`'s length that lies within `within` px of the closed
/// polygon `b` (a's edges sampled every 0.1 px, each sample's distance to b's edges): how much
/// of an outline follows a true boundary.
pub fn share_within(a: &[Point], b: &[Point], within: f64) -> f64 {
    let (mut near, mut total) = (0.0, 0.0);
    for i in 0..a.len() {
        let (u, v) = (a[i], a[(i + 1) % a.len()]);
        let len = u.distance(v);
        let steps = (len / 0.1).ceil().max(1.0) as usize;
        for k in 0..steps {
            let q = u.lerp(v, (k as f64 + 0.5) / steps as f64);
            total += len / steps as f64;
            if distance_to_polyline(q, b, true) <= within {
                near += len / steps as f64;
            }
        }
    }
    if total > 0.0 {
        near / total
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn share_within_of_two_squares() {
        let square = |s: f64| {
            vec![
                Point::new(0.0, 0.0),
                Point::new(s, 0.0),
                Point::new(s, s),
                Point::new(0.0, s),
            ]
        };
        assert_eq!(share_within(&square(10.0), &square(10.0), 0.01), 1.0);
        // The 12-square lies on the 10-square's lines along two sides, 11 of their 12 px within
        // 1 px of it, and 2 px off along the other two: 22 of 48 px.
        let big = square(12.0);
        let share = share_within(&big, &square(10.0), 1.0);
        assert!((share - 22.0 / 48.0).abs() < 0.01, "{share}");
    }

    #[test]
    fn picture_is_opaque_and_coloured_inside() {
        let blob = Blob {
            c: Point::new(20.0, 20.0),
            r0: 10.0,
            a3: 0.0,
            a5: 0.0,
        };
        let rgba = picture(40, 40, blob, [220.0, 60.0, 40.0], 7);
        assert_eq!(rgba.len(), 40 * 40 * 4);
        assert!(rgba.chunks_exact(4).all(|p| p[3] == 255));
        let at = |x: usize, y: usize| &rgba[4 * (y * 40 + x)..4 * (y * 40 + x) + 3];
        assert!(at(20, 20)[0] > at(20, 20)[1] + 60, "{:?}", at(20, 20));
        assert!(at(2, 2)[1] > at(2, 2)[0], "{:?}", at(2, 2));
    }
}
