//! Optional inner points: a square grid inside the contour (the paper notes the method also
//! works with interior nodes, method.md §9).
//!
//! The grid has the requested spacing s and passes through the contour's area centroid; a grid
//! point is kept when it lies inside the contour and at least s/2 from it, so interior nodes do
//! not crowd the boundary nodes.

use super::resample::area_centroid;
use super::{ContourError, MAX_NODES, MIN_SPACING};
use crate::geometry::{contains, distance_to_polyline, Point, Shape};

/// Grid points inside a closed shape, spaced `spacing` pixels apart (at least
/// [`MIN_SPACING`]), in rows from top to bottom, each left to right.
pub fn interior_points(shape: &Shape, spacing: f64) -> Result<Vec<Point>, ContourError> {
    if !spacing.is_finite() || spacing < MIN_SPACING {
        return Err(ContourError::InvalidSpacing(spacing));
    }
    let nodes = &shape.nodes;
    if shape.area() / (spacing * spacing) > MAX_NODES as f64 {
        return Err(ContourError::TooManyInterior {
            spacing,
            max: MAX_NODES,
        });
    }
    let c = area_centroid(nodes);
    let (mut lo, mut hi) = (c, c);
    for p in nodes {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let range = |a: f64, b: f64, o: f64| {
        ((a - o) / spacing).ceil() as i64..=((b - o) / spacing).floor() as i64
    };
    let mut out = Vec::new();
    for j in range(lo.y, hi.y, c.y) {
        for i in range(lo.x, hi.x, c.x) {
            let p = Point::new(c.x + i as f64 * spacing, c.y + j as f64 * spacing);
            if contains(nodes, p) && distance_to_polyline(p, nodes, true) >= 0.5 * spacing {
                out.push(p);
            }
        }
    }
    if out.len() > MAX_NODES {
        return Err(ContourError::TooManyInterior {
            spacing,
            max: MAX_NODES,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn disc(r: f64, m: usize) -> Shape {
        Shape::new(
            (0..m)
                .map(|k| {
                    let a = -2.0 * PI * k as f64 / m as f64;
                    Point::new(100.0 + r * a.cos(), 80.0 + r * a.sin())
                })
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn grid_inside_a_disc() {
        let s = disc(50.0, 200);
        let pts = interior_points(&s, 10.0).unwrap();
        // Points with |p − c| ≤ 45 on a grid of 10 through the centre: count them directly.
        let expected = (-5i32..=5)
            .flat_map(|j| (-5i32..=5).map(move |i| (i, j)))
            .filter(|&(i, j)| f64::from(i * i + j * j) * 100.0 <= 45.0f64.powi(2) - 1.0)
            .count();
        assert_eq!(pts.len(), expected);
        assert!(pts
            .iter()
            .any(|p| (*p - Point::new(100.0, 80.0)).norm() < 1e-9));
        for p in &pts {
            assert!((*p - Point::new(100.0, 80.0)).norm() <= 45.0 + 0.1);
        }
    }

    #[test]
    fn bad_spacing_is_refused() {
        let s = disc(50.0, 60);
        assert!(matches!(
            interior_points(&s, 0.1),
            Err(ContourError::InvalidSpacing(_))
        ));
        assert!(matches!(
            interior_points(&s, f64::NAN),
            Err(ContourError::InvalidSpacing(_))
        ));
        assert!(matches!(
            interior_points(&disc(2000.0, 600), 1.0),
            Err(ContourError::TooManyInterior { .. })
        ));
    }
}
