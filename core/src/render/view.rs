//! The world → pixel map every picture shares: the content's bounding box, in image pixels,
//! scaled uniformly and centred into a rectangle of the pixmap with a margin.

use crate::geometry::Point;

/// An axis-aligned box of the plane, in the content's own units (image pixels for shapes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Corner with the smallest coordinates.
    pub min: Point,
    /// Corner with the largest coordinates.
    pub max: Point,
}

impl Bounds {
    /// The smallest box holding every finite point; `None` when there is none.
    pub fn of(points: impl IntoIterator<Item = Point>) -> Option<Bounds> {
        points
            .into_iter()
            .filter(|p| p.is_finite())
            .fold(None, |b: Option<Bounds>, p| {
                Some(match b {
                    None => Bounds { min: p, max: p },
                    Some(b) => b.including(p),
                })
            })
    }

    /// The box `[0, width] × [0, height]` of an image.
    pub fn of_image(width: u32, height: u32) -> Bounds {
        Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(width as f64, height as f64),
        }
    }

    /// The box grown to hold `p`.
    pub fn including(self, p: Point) -> Bounds {
        Bounds {
            min: Point::new(self.min.x.min(p.x), self.min.y.min(p.y)),
            max: Point::new(self.max.x.max(p.x), self.max.y.max(p.y)),
        }
    }

    /// The smallest box holding both.
    pub fn union(self, o: Bounds) -> Bounds {
        self.including(o.min).including(o.max)
    }

    /// The box grown by `d` on every side.
    pub fn expanded(self, d: f64) -> Bounds {
        Bounds {
            min: self.min - Point::new(d, d),
            max: self.max + Point::new(d, d),
        }
    }

    /// Horizontal extent.
    pub fn width(&self) -> f64 {
        self.max.x - self.min.x
    }

    /// Vertical extent.
    pub fn height(&self) -> f64 {
        self.max.y - self.min.y
    }

    /// Centre of the box.
    pub fn center(&self) -> Point {
        self.min.lerp(self.max, 0.5)
    }
}

/// A rectangle of the pixmap, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelRect {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width (≥ 0).
    pub width: f64,
    /// Height (≥ 0).
    pub height: f64,
}

impl PixelRect {
    /// The rectangle shrunk by `d` on every side (never below zero size).
    pub fn inset(self, d: f64) -> PixelRect {
        let dx = d.min(self.width / 2.0);
        let dy = d.min(self.height / 2.0);
        PixelRect {
            x: self.x + dx,
            y: self.y + dy,
            width: self.width - 2.0 * dx,
            height: self.height - 2.0 * dy,
        }
    }
}

/// A uniform scaling and translation: pixel = world · scale + offset. The y axis keeps the
/// image convention (down), so shapes are never mirrored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Pixels per world unit (> 0).
    pub scale: f64,
    /// Pixel position of the world origin.
    pub offset: Point,
}

impl View {
    /// The largest view showing all of `content` inside `area` shrunk by `margin` pixels,
    /// centred. A content box without extent (one point) is shown at scale 1.
    pub fn fit(content: Bounds, area: PixelRect, margin: f64) -> View {
        let inner = area.inset(margin);
        let (w, h) = (content.width(), content.height());
        let sx = if w > 0.0 {
            inner.width / w
        } else {
            f64::INFINITY
        };
        let sy = if h > 0.0 {
            inner.height / h
        } else {
            f64::INFINITY
        };
        let mut scale = sx.min(sy);
        if !scale.is_finite() || scale <= 0.0 {
            scale = 1.0;
        }
        let target = Point::new(inner.x + inner.width / 2.0, inner.y + inner.height / 2.0);
        View {
            scale,
            offset: target - content.center() * scale,
        }
    }

    /// The pixel position of a world point.
    pub fn apply(&self, p: Point) -> Point {
        p * self.scale + self.offset
    }

    /// The pixel position of a world point, as tiny-skia takes it.
    pub fn apply_f32(&self, p: Point) -> (f32, f32) {
        let q = self.apply(p);
        (q.x as f32, q.y as f32)
    }

    /// The same map as a tiny-skia transform (for drawing images in world coordinates).
    pub fn transform(&self) -> tiny_skia::Transform {
        tiny_skia::Transform::from_row(
            self.scale as f32,
            0.0,
            0.0,
            self.scale as f32,
            self.offset.x as f32,
            self.offset.y as f32,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_keeps_content_inside_the_margin_and_centred() {
        let content = Bounds::of([Point::new(10.0, 20.0), Point::new(110.0, 70.0)]).unwrap();
        let area = PixelRect {
            x: 0.0,
            y: 0.0,
            width: 400.0,
            height: 300.0,
        };
        let v = View::fit(content, area, 20.0);
        // Width-limited: 100 world units into 360 px.
        assert!((v.scale - 3.6).abs() < 1e-12);
        let a = v.apply(content.min);
        let b = v.apply(content.max);
        assert!((a.x - 20.0).abs() < 1e-9 && (b.x - 380.0).abs() < 1e-9);
        assert!(((a.y + b.y) / 2.0 - 150.0).abs() < 1e-9);
        let mut t = tiny_skia::Point::from_xy(110.0, 70.0);
        v.transform().map_point(&mut t);
        assert!((t.x as f64 - b.x).abs() < 1e-3 && (t.y as f64 - b.y).abs() < 1e-3);
    }

    #[test]
    fn degenerate_content_is_centred_at_scale_one() {
        let content = Bounds::of([Point::new(5.0, 5.0)]).unwrap();
        let area = PixelRect {
            x: 0.0,
            y: 0.0,
            width: 100.0,
            height: 100.0,
        };
        let v = View::fit(content, area, 10.0);
        assert_eq!(v.scale, 1.0);
        assert_eq!(v.apply(Point::new(5.0, 5.0)), Point::new(50.0, 50.0));
        assert!(Bounds::of([Point::new(f64::NAN, 0.0)]).is_none());
    }
}
