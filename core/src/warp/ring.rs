//! The backward map outside the frame's contour: the contour's motion carried into the
//! background and faded to nothing (method.md §9).
//!
//! On the contour S_t the map takes each point to its source point, linearly along each
//! edge (as the mean-value map inside does). Outside, each edge k, from s_k to s_{k+1} in the
//! frame and from x_k to x_{k+1} in the source, carries the point p in its own frame, as the
//! lines of Beier & Neely's field morphing (1992) do: with u the share of the way along the
//! edge of p's foot and v its signed distance from the edge's line,
//! X_k(p) = x_k + u (x_{k+1} − x_k) + v n'_k, n'_k the source edge's unit normal. An offset
//! across the edge is turned with it, so a point just outside the frame's contour lands just
//! outside the source's, whichever way the edge turned (the mean-value coordinates of a
//! polygon seen from outside have weights that change sign and a sum that can vanish, and
//! displacements averaged without the turn throw the background into the object when the
//! contour slides along itself). The edges are averaged with the weights of a soft nearest
//! edge, w_k = exp(−(d_k − d)/τ), d_k the distance from p to edge k, d = min_k d_k and
//! τ = 0.1 d + 0.1 px: weights that fall off with the distance alone (1/d_k², say) let the many
//! far edges outvote the near ones, and the background would not follow the contour. The
//! weights are continuous in p, and on an edge that edge alone counts, so the map is
//! continuous onto the contour:
//!
//! ψ(p) = p + f(p) Σ_k w_k (X_k(p) − p) / Σ_k w_k.
//!
//! The fade f = h(d/L) · h(1 − b/B) brings the motion to nothing, with h(x) = 1 − 3x² + 2x³
//! (x ≤ 1, then 0) a smooth step (1 at 0, 0 at 1, h' = 0 at both):
//! - d is the distance from p to S_t and L = max(`falloff`, 2 max_k |x_k − s_k|), never less
//!   than twice the largest node displacement, so the fade alone (|∇h| ≤ 1.5 / L) cannot fold
//!   the background where the motion is a translation;
//! - b is the distance from p to the frame's border and B = min(L, g) (at least 1 px), g the
//!   least distance of a node of either contour from the border: the image's borders never
//!   move, and the motion is faded out between the objects and the border only.

use crate::geometry::Point;

/// The softness of the soft nearest edge, τ = SOFTNESS d + SOFTNESS_MIN (module
/// documentation): a tenth of the distance, so that far out the edges within a tenth of the
/// nearest one's distance share the point, and near the contour the edge under p alone.
const SOFTNESS: f64 = 0.1;
/// τ at the contour, pixels: small enough that within a pixel of a node the edge under p
/// carries it alone to a thousandth of a pixel (its neighbour weighs e^(−d/τ)).
const SOFTNESS_MIN: f64 = 0.1;

/// One edge of the contour in the frame and in the source.
#[derive(Clone, Debug)]
struct Edge {
    a: Point,
    /// Unit direction from a to b in the frame.
    dir: Point,
    len: f64,
    /// The source edge's start, its whole vector, and its unit normal (direction turned by
    /// +90°, as the frame's normal is taken).
    xa: Point,
    along: Point,
    normal: Point,
    /// The frame edge's unit normal (direction turned by +90°).
    frame_normal: Point,
}

/// ψ − identity outside one contour (module documentation).
#[derive(Clone, Debug)]
pub(crate) struct Ring {
    edges: Vec<Edge>,
    /// L, pixels.
    length: f64,
    /// B, pixels.
    border: f64,
    /// The frame's width and height, pixels.
    size: (f64, f64),
}

impl Ring {
    /// The ring of contour `frame` whose nodes go to `source` (same length), fading over at
    /// least `falloff` pixels inside a frame of `size` (width, height) pixels.
    pub(crate) fn new(frame: &[Point], source: &[Point], falloff: f64, size: (f64, f64)) -> Ring {
        let n = frame.len();
        let moved = frame
            .iter()
            .zip(source)
            .map(|(s, x)| s.distance(*x))
            .fold(0.0, f64::max);
        let turn = |v: Point| Point::new(-v.y, v.x);
        let edges = (0..n)
            .filter_map(|i| {
                let (a, b) = (frame[i], frame[(i + 1) % n]);
                let (xa, xb) = (source[i], source[(i + 1) % n]);
                let len = a.distance(b);
                let along = xb - xa;
                let slen = along.norm();
                // A source edge of no length keeps the frame edge's normal.
                let normal = if slen > 0.0 {
                    turn(along) * (1.0 / slen)
                } else {
                    turn(b - a) * (1.0 / len.max(f64::MIN_POSITIVE))
                };
                (len > 0.0).then(|| Edge {
                    a,
                    dir: (b - a) * (1.0 / len),
                    len,
                    xa,
                    along,
                    normal,
                    frame_normal: turn(b - a) * (1.0 / len),
                })
            })
            .collect();
        let length = falloff.max(2.0 * moved);
        let (w, h) = size;
        let gap = frame
            .iter()
            .chain(source)
            .map(|p| p.x.min(p.y).min(w - p.x).min(h - p.y))
            .fold(f64::INFINITY, f64::min);
        Ring {
            edges,
            length,
            border: length.min(gap).max(1.0),
            size,
        }
    }

    /// L, pixels: beyond this distance from the contour the map is the identity.
    pub(crate) fn length(&self) -> f64 {
        self.length
    }

    /// ψ(p) − p at a point `p` off the contour (module documentation): zero from L on and on
    /// the frame's border.
    pub(crate) fn displacement(&self, p: Point) -> Point {
        let step = |x: f64| {
            if x >= 1.0 {
                0.0
            } else if x <= 0.0 {
                1.0
            } else {
                1.0 - x * x * (3.0 - 2.0 * x)
            }
        };
        let border = p.x.min(p.y).min(self.size.0 - p.x).min(self.size.1 - p.y);
        let edge_fade = step(1.0 - border / self.border);
        if edge_fade == 0.0 {
            return Point::default();
        }
        // Each edge's distance from p, and p's place along it and across it.
        let place = |e: &Edge| {
            let r = p - e.a;
            let along = r.dot(e.dir);
            let v = e.dir.cross(r);
            let gap = if along < 0.0 {
                r.norm()
            } else if along > e.len {
                (p - (e.a + e.dir * e.len)).norm()
            } else {
                v.abs()
            };
            (gap, along / e.len, v)
        };
        let places: Vec<(f64, f64, f64)> = self.edges.iter().map(place).collect();
        let nearest = places.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let x = nearest / self.length;
        let keep = step(x);
        if keep == 0.0 {
            return Point::default();
        }
        let tau = SOFTNESS * nearest + SOFTNESS_MIN;
        let (mut sum, mut weight) = (Point::default(), 0.0);
        for (e, &(gap, u, v)) in self.edges.iter().zip(&places) {
            // e^(−28) < 1e-12: such an edge adds nothing.
            if gap - nearest > 28.0 * tau {
                continue;
            }
            let w = (-(gap - nearest) / tau).exp();
            let normal = e.frame_normal + (e.normal - e.frame_normal) * keep;
            sum += (e.xa + e.along * u + normal * v - p) * w;
            weight += w;
        }
        let fade = keep * edge_fade;
        if fade == 0.0 || weight.is_nan() || weight <= 0.0 {
            return Point::default();
        }
        sum * (fade / weight)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{ellipse, flower};

    #[test]
    fn the_contour_moves_exactly_and_the_far_background_not_at_all() {
        let s = flower(Point::new(100.0, 100.0), 50.0, 5, 0.3, 40);
        let x: Vec<Point> = ellipse(Point::new(110.0, 95.0), 55.0, 45.0, 0.2, 40);
        let ring = Ring::new(&s, &x, 30.0, (1000.0, 1000.0));
        let n = s.len();
        for i in 0..n {
            let (a, b) = (s[i], s[(i + 1) % n]);
            let normal = Point::new(b.y - a.y, a.x - b.x) * (1.0 / (b - a).norm());
            for f in [0.1, 0.5, 0.9] {
                let want = (x[i] - a).lerp(x[(i + 1) % n] - b, f);
                let y = a.lerp(b, f);
                // 1e-7 px off the edge: its weight is 1e14, the others' at most ~1/ℓ_min² each,
                // and its own point is 1e-7 px (turned) from the edge's value.
                for q in [y + normal * 1e-7, y - normal * 1e-7] {
                    let d = ring.displacement(q);
                    assert!((d - want).norm() < 1e-3, "edge {i} at {f}: {d:?} {want:?}");
                }
            }
        }
        // From L on: the identity.
        let far = Point::new(100.0, 100.0 + 80.0 + ring.length());
        assert_eq!(ring.displacement(far), Point::default());
        // L is at least twice the largest node displacement.
        let moved = s
            .iter()
            .zip(&x)
            .map(|(p, q)| p.distance(*q))
            .fold(0.0, f64::max);
        assert!(ring.length() >= 2.0 * moved && ring.length() >= 30.0);
    }

    #[test]
    fn a_translation_fades_without_folding() {
        let s = ellipse(Point::new(500.0, 500.0), 40.0, 30.0, 0.0, 32);
        let shift = Point::new(25.0, -10.0);
        let x: Vec<Point> = s.iter().map(|&p| p + shift).collect();
        let ring = Ring::new(&s, &x, 10.0, (1000.0, 1000.0));
        // Every edge carries p by the shift itself: the shift, faded.
        let psi = |p: Point| p + ring.displacement(p);
        for k in 0..200 {
            let angle = k as f64 * 0.0314;
            for step in 0..40 {
                let r = 42.0 + step as f64 * 2.5;
                let p = Point::new(500.0 + r * angle.cos(), 500.0 + 0.8 * r * angle.sin());
                let d = ring.displacement(p);
                assert!(d.norm() <= shift.norm() * (1.0 + 1e-12));
                assert!((d.cross(shift)).abs() < 1e-9 * shift.norm2(), "{p:?}");
                // The Jacobian by central differences stays positive (det ≥ 1 − ¾).
                let h = 1e-4;
                let (dx, dy) = (Point::new(h, 0.0), Point::new(0.0, h));
                let jx = (psi(p + dx) - psi(p - dx)) * (0.5 / h);
                let jy = (psi(p + dy) - psi(p - dy)) * (0.5 / h);
                assert!(jx.cross(jy) > 0.2, "{p:?}: {}", jx.cross(jy));
            }
        }
    }
}
