//! Drawing primitives shared by the pictures: polylines in one colour or coloured per node,
//! node markers, rectangles. Coordinates are pixels; line widths are pixels whatever the
//! view's scale.

use tiny_skia::{
    LineCap, LineJoin, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform,
};

/// A pixel position (x right, y down), as tiny-skia takes it.
pub(crate) type Px = (f32, f32);

/// An anti-aliased solid paint of an RGBA colour.
pub(crate) fn paint(color: [u8; 4]) -> Paint<'static> {
    let [r, g, b, a] = color;
    let mut p = Paint::default();
    p.set_color_rgba8(r, g, b, a);
    p.anti_alias = true;
    p
}

/// `a` moved towards `b` by fraction `t` (per channel).
pub(crate) fn mix(a: [u8; 4], b: [u8; 4], t: f64) -> [u8; 4] {
    let c = |k: usize| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8;
    [c(0), c(1), c(2), c(3)]
}

fn stroke(width: f32) -> Stroke {
    Stroke {
        width,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    }
}

/// Strokes a polyline in one colour; `dash` gives (on, off) lengths in pixels.
pub(crate) fn polyline(
    pixmap: &mut Pixmap,
    points: &[Px],
    closed: bool,
    color: [u8; 4],
    width: f32,
    dash: Option<Px>,
) {
    let mut pb = PathBuilder::new();
    for (i, &(x, y)) in points.iter().enumerate() {
        if i == 0 {
            pb.move_to(x, y);
        } else {
            pb.line_to(x, y);
        }
    }
    if closed && points.len() > 2 {
        pb.close();
    }
    let Some(path) = pb.finish() else { return };
    let mut s = stroke(width);
    s.dash = dash.and_then(|(on, off)| StrokeDash::new(vec![on, off], 0.0));
    pixmap.stroke_path(&path, &paint(color), &s, Transform::identity(), None);
}

/// Straight segments between point pairs, in one colour.
pub(crate) fn segments(pixmap: &mut Pixmap, pairs: &[(Px, Px)], color: [u8; 4], width: f32) {
    let mut pb = PathBuilder::new();
    for &(a, b) in pairs {
        pb.move_to(a.0, a.1);
        pb.line_to(b.0, b.1);
    }
    if let Some(path) = pb.finish() {
        pixmap.stroke_path(
            &path,
            &paint(color),
            &stroke(width),
            Transform::identity(),
            None,
        );
    }
}

/// The marker drawn at a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Marker {
    /// A ring.
    Ring,
    /// A filled square.
    Square,
}

/// Draws `marker` of radius `r` pixels (half side for a square) at every point.
pub(crate) fn markers(pixmap: &mut Pixmap, points: &[Px], marker: Marker, r: f32, color: [u8; 4]) {
    match marker {
        Marker::Ring => super::splat::rings(pixmap, points, r, r * 0.6, color),
        Marker::Square => super::splat::squares(pixmap, points, r, color),
    }
}

/// Fills an axis-aligned rectangle given by its corners (in any order), snapped to whole
/// pixels: bars, ticks and cells are pixel-aligned, and tiny-skia's anti-aliased rectangle
/// fill trips on rectangles narrower than a pixel.
pub(crate) fn rect(pixmap: &mut Pixmap, x0: f32, y0: f32, x1: f32, y1: f32, color: [u8; 4]) {
    let (l, r) = (x0.min(x1).round(), x0.max(x1).round());
    let (t, b) = (y0.min(y1).round(), y0.max(y1).round());
    if let Some(rect) = Rect::from_ltrb(l, t, r.max(l + 1.0), b.max(t + 1.0)) {
        let mut p = paint(color);
        p.anti_alias = false;
        pixmap.fill_rect(rect, &p, Transform::identity(), None);
    }
}
