//! Built-in example shapes and pairs, parametric contours in pixels on a 400 × 400 canvas.
//!
//! They serve the page's example menu, the CLI's `--example` inputs, the README picture and the
//! tests. Every contour is sampled evenly in its parameter and stored counter-clockwise as the
//! image shows it (method.md §0).

use crate::geometry::{Point, Shape};
use std::f64::consts::TAU;

/// Side of the square canvas the examples are drawn for, in pixels.
pub const CANVAS: f64 = 400.0;

/// A named pair of shapes to morph, with what it shows.
#[derive(Clone, Debug)]
pub struct ExamplePair {
    /// Stable identifier (used in URLs and on the command line).
    pub name: &'static str,
    /// One line saying what the pair demonstrates.
    pub description: &'static str,
    /// Source shape.
    pub a: Shape,
    /// Target shape.
    pub b: Shape,
}

/// Samples a closed curve r(θ) given in polar form around `center`, `m` nodes, starting at
/// θ = 0 (to the right of the centre) and turning counter-clockwise on screen.
pub fn polar(center: Point, m: usize, radius: impl Fn(f64) -> f64) -> Vec<Point> {
    (0..m)
        .map(|i| {
            let t = TAU * i as f64 / m as f64;
            let r = radius(t);
            // y down: counter-clockwise on screen means y decreasing first.
            Point::new(center.x + r * t.cos(), center.y - r * t.sin())
        })
        .collect()
}

/// An ellipse with half-axes `a` (x) and `b` (y) turned by `angle` radians (counter-clockwise
/// on screen), `m` nodes.
pub fn ellipse(center: Point, a: f64, b: f64, angle: f64, m: usize) -> Vec<Point> {
    let (s, c) = angle.sin_cos();
    (0..m)
        .map(|i| {
            let t = TAU * i as f64 / m as f64;
            let (x, y) = (a * t.cos(), b * t.sin());
            Point::new(center.x + c * x - s * y, center.y - (s * x + c * y))
        })
        .collect()
}

/// A rounded square ("superellipse" |x|⁴ + |y|⁴ = h⁴) of half-side `h`, `m` nodes.
pub fn rounded_square(center: Point, h: f64, m: usize) -> Vec<Point> {
    polar(center, m, |t| {
        h / (t.cos().abs().powi(4) + t.sin().abs().powi(4)).powf(0.25)
    })
}

/// A star-like flower with `petals` lobes of relative depth `depth`.
pub fn flower(center: Point, r: f64, petals: u32, depth: f64, m: usize) -> Vec<Point> {
    polar(center, m, |t| r * (1.0 + depth * (petals as f64 * t).cos()))
}

fn shape(nodes: Vec<Point>) -> Shape {
    // Parametric examples are valid by construction: distinct, finite, not collinear.
    Shape {
        nodes,
        closed: true,
    }
}

/// Every built-in pair, the first being the default.
pub fn pairs() -> Vec<ExamplePair> {
    let c = Point::new(CANVAS / 2.0, CANVAS / 2.0);
    vec![
        ExamplePair {
            name: "circle-to-ellipse",
            description: "A circle stretched into an ellipse: nearly every node matches.",
            a: shape(ellipse(c, 110.0, 110.0, 0.0, 60)),
            b: shape(ellipse(c, 150.0, 80.0, 0.0, 60)),
        },
        ExamplePair {
            name: "square-to-flower",
            description: "A rounded square turns into a five-petal flower: large local strain.",
            a: shape(rounded_square(c, 100.0, 60)),
            b: shape(flower(c, 110.0, 5, 0.25, 60)),
        },
        ExamplePair {
            name: "rotated-ellipse",
            description:
                "The same ellipse turned by 50 degrees: the rigid part dominates (paper §6.2).",
            a: shape(ellipse(c, 140.0, 70.0, 0.0, 60)),
            b: shape(ellipse(
                Point::new(210.0, 190.0),
                140.0,
                70.0,
                50f64.to_radians(),
                60,
            )),
        },
        ExamplePair {
            name: "different-counts",
            description:
                "An ellipse of 48 nodes into a flower of 60: some nodes stay unmatched (eq. 21).",
            a: shape(ellipse(c, 120.0, 90.0, 0.0, 48)),
            b: shape(flower(c, 115.0, 4, 0.18, 60)),
        },
    ]
}

/// The pair with the given name.
pub fn pair(name: &str) -> Option<ExamplePair> {
    pairs().into_iter().find(|p| p.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn examples_are_valid_counter_clockwise_shapes() {
        for p in pairs() {
            for s in [&p.a, &p.b] {
                let checked = Shape::new(s.nodes.clone()).unwrap();
                assert!(checked.is_counter_clockwise(), "{}", p.name);
                assert!(!checked.self_intersects(), "{}", p.name);
            }
        }
        assert!(pair("square-to-flower").is_some());
        assert!(pair("nope").is_none());
    }
}
