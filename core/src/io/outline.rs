//! Shapes from a closed outline given point by point: N nodes evenly along it,
//! counter-clockwise on screen from three o'clock (method.md §0), as the contour tracer and the
//! SVG reader ([`super::svg`]) give them.
//!
//! The page reads SVG with the browser's own SVG engine: it samples the chosen path densely
//! along its length, transforms applied, and hands the points here, so that its shapes follow
//! the same conventions as the CLI's without carrying usvg in the wasm.

use crate::contour::resample::resample;
use crate::contour::MAX_NODES;
use crate::geometry::{signed_area, Point, Shape, ShapeError};

/// Most outline points read: a path sampled at a point per 0.01 px of a 10 000 px outline.
pub const MAX_OUTLINE_POINTS: usize = 1 << 20;

/// Why no shape came out of an outline.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OutlineError {
    /// Fewer than three points.
    #[error("the outline has {0} points (give at least 3 around a region)")]
    TooFew(usize),
    /// More than [`MAX_OUTLINE_POINTS`].
    #[error("the outline has {given} points, more than the {max} read (sample it more coarsely)")]
    TooMany {
        /// Points given.
        given: usize,
        /// [`MAX_OUTLINE_POINTS`].
        max: usize,
    },
    /// A coordinate that is not a finite number.
    #[error("point {0} of the outline is not a finite number (give finite coordinates)")]
    NotFinite(usize),
    /// The outline encloses no area (it runs along a line, or is a point).
    #[error("the closed path encloses no area (give an outline around a region)")]
    NoArea,
    /// A node count outside 3..=[`MAX_NODES`].
    #[error("{0} nodes asked for; give 3 to {MAX_NODES}")]
    Nodes(usize),
    /// The sampled nodes do not make a valid shape.
    #[error(transparent)]
    Shape(#[from] ShapeError),
}

/// `nodes` nodes evenly along the closed polyline `points` (pixels, y down, either
/// orientation; the last point may repeat the first), counter-clockwise on screen, starting
/// at three o'clock.
pub fn shape_from_outline(points: &[Point], nodes: usize) -> Result<Shape, OutlineError> {
    if !(3..=MAX_NODES).contains(&nodes) {
        return Err(OutlineError::Nodes(nodes));
    }
    if points.len() > MAX_OUTLINE_POINTS {
        return Err(OutlineError::TooMany {
            given: points.len(),
            max: MAX_OUTLINE_POINTS,
        });
    }
    if let Some(i) = points.iter().position(|p| !p.is_finite()) {
        return Err(OutlineError::NotFinite(i));
    }
    let mut ring = points.to_vec();
    // The closing point repeats the start when the path returns there itself.
    if ring.len() > 1 && ring[0] == ring[ring.len() - 1] {
        ring.pop();
    }
    ring.dedup();
    if ring.len() < 3 {
        return Err(OutlineError::TooFew(ring.len()));
    }
    let scale = ring.iter().map(|p| p.distance(ring[0])).fold(0.0, f64::max);
    // No area: below rounding of the coordinates' own size (NaN counts as none).
    let area = signed_area(&ring).abs();
    if area.is_nan() || area <= 1e-12 * scale * scale {
        return Err(OutlineError::NoArea);
    }
    Ok(Shape::new(resample(&ring, nodes))?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contour::resample::spacing_ratio;
    use std::f64::consts::TAU;

    /// A clockwise circle of 2000 points with its start repeated at the end: 48 nodes on it,
    /// evenly spaced, counter-clockwise on screen, the first at three o'clock.
    #[test]
    fn a_dense_circle_becomes_even_nodes_on_it() {
        let c = Point::new(100.0, 80.0);
        let mut points: Vec<Point> = (0..=2000)
            .map(|k| {
                let t = TAU * k as f64 / 2000.0;
                c + Point::new(40.0 * t.cos(), 40.0 * t.sin())
            })
            .collect();
        points.reverse();
        let s = shape_from_outline(&points, 48).unwrap();
        assert_eq!(s.len(), 48);
        for p in &s.nodes {
            // The chords of a 2000-gon lie within 40 (1 − cos(π/2000)) = 5e-5 px of the circle.
            assert!((p.distance(c) - 40.0).abs() < 1e-4, "{p:?}");
        }
        assert!(spacing_ratio(&s.nodes) < 1.001);
        assert!(
            signed_area(&s.nodes) < 0.0,
            "not counter-clockwise on screen"
        );
        assert!(
            (s.nodes[0] - (c + Point::new(40.0, 0.0))).norm() < 0.5,
            "{:?}",
            s.nodes[0]
        );
    }

    #[test]
    fn outlines_that_give_no_shape_are_refused() {
        let p = |x, y| Point::new(x, y);
        let square = [p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0), p(0.0, 10.0)];
        assert_eq!(shape_from_outline(&square, 2), Err(OutlineError::Nodes(2)));
        assert_eq!(
            shape_from_outline(&[p(0.0, 0.0), p(1.0, 1.0), p(0.0, 0.0)], 10),
            Err(OutlineError::TooFew(2))
        );
        assert_eq!(
            shape_from_outline(&[p(0.0, 0.0), p(1.0, 1.0), p(2.0, 2.0)], 10),
            Err(OutlineError::NoArea)
        );
        let mut bad = square.to_vec();
        bad[2] = p(f64::NAN, 1.0);
        assert_eq!(
            shape_from_outline(&bad, 10),
            Err(OutlineError::NotFinite(2))
        );
        assert!(shape_from_outline(&square, 12).is_ok());
    }
}
