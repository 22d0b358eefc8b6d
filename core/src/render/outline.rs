//! The simplest picture: closed polylines with node markers, one colour per shape.

use super::{canvas, RenderError};
use crate::geometry::Shape;
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Draws each shape as a closed polyline with a dot per node, in pixel coordinates, on a white
/// background. `colors` gives each shape's RGBA colour, cycling when shorter than `shapes`.
pub fn outline(
    shapes: &[&Shape],
    colors: &[[u8; 4]],
    width: u32,
    height: u32,
) -> Result<Pixmap, RenderError> {
    let mut pixmap = canvas(width, height, [255, 255, 255, 255])?;
    for (k, shape) in shapes.iter().enumerate() {
        let [r, g, b, a] = colors
            .get(k % colors.len().max(1))
            .copied()
            .unwrap_or([0, 0, 0, 255]);
        let mut paint = Paint::default();
        paint.set_color_rgba8(r, g, b, a);
        paint.anti_alias = true;
        let mut pb = PathBuilder::new();
        for (i, p) in shape.nodes.iter().enumerate() {
            if i == 0 {
                pb.move_to(p.x as f32, p.y as f32);
            } else {
                pb.line_to(p.x as f32, p.y as f32);
            }
        }
        if shape.closed {
            pb.close();
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 2.0,
                ..Stroke::default()
            };
            pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
        let mut dots = PathBuilder::new();
        for p in &shape.nodes {
            dots.push_circle(p.x as f32, p.y as f32, 3.0);
        }
        if let Some(path) = dots.finish() {
            pixmap.fill_path(
                &path,
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }
    Ok(pixmap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;

    #[test]
    fn draws_something_where_the_shape_is() {
        let pair = examples::pairs().remove(0);
        let pm = outline(
            &[&pair.a, &pair.b],
            &[[200, 0, 0, 255], [0, 0, 200, 255]],
            400,
            400,
        )
        .unwrap();
        let non_white = pm
            .pixels()
            .iter()
            .filter(|p| p.red() != 255 || p.green() != 255 || p.blue() != 255)
            .count();
        assert!(non_white > 1000, "{non_white}");
        // The centre of the circle is empty.
        let centre = pm.pixel(200, 200).unwrap();
        assert_eq!(
            (centre.red(), centre.green(), centre.blue()),
            (255, 255, 255)
        );
    }

    #[test]
    fn refuses_empty_canvas() {
        let pair = examples::pairs().remove(0);
        assert!(matches!(
            outline(&[&pair.a], &[], 0, 10),
            Err(RenderError::BadSize { .. })
        ));
    }
}
