//! How well a warped frame of white objects on black lines up (issue #21): the measures that
//! `examples/warp_quality.rs` prints and the warp's tests assert.
//!
//! A frame's level is its red channel (the test pictures are grey); a pixel is *grey* when its
//! level is neither near-black (< 64) nor near-white (> 191), *object* when above 127.

use super::WarpError;
use crate::geometry::Point;
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Transform};

/// Levels below this are near-black.
const NEAR_BLACK: u8 = 64;
/// Levels above this are near-white.
const NEAR_WHITE: u8 = 191;

/// The closed polygon `nodes` (pixels) filled white, anti-aliased, on black, `width`×`height`.
pub fn filled_polygon(nodes: &[Point], width: u32, height: u32) -> Result<Pixmap, WarpError> {
    let mut p = crate::render::canvas(width, height, [0, 0, 0, 255])?;
    let mut pb = PathBuilder::new();
    for (i, q) in nodes.iter().enumerate() {
        if i == 0 {
            pb.move_to(q.x as f32, q.y as f32);
        } else {
            pb.line_to(q.x as f32, q.y as f32);
        }
    }
    pb.close();
    if let Some(path) = pb.finish() {
        let mut paint = Paint::default();
        paint.set_color_rgba8(255, 255, 255, 255);
        paint.anti_alias = true;
        p.fill_path(
            &path,
            &paint,
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
    Ok(p)
}

/// The measures of one in-between frame (module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameScore {
    /// Grey pixels of the frame, as a fraction of the in-between polygon's filled area.
    pub grey: f64,
    /// Intersection over union of the frame's object pixels with the filled in-between polygon.
    pub iou: f64,
    /// Pixels more than 6 px from the objects of both ends and from the in-between polygon
    /// whose level differs from black by more than 8, as a fraction of the frame.
    pub far: f64,
}

/// Scores `frame` against the pictures of both ends, `a` and `b` (white objects on black, of
/// the frame's size), and the in-between polygon `between` (pixels).
pub fn score(
    frame: &Pixmap,
    a: &Pixmap,
    b: &Pixmap,
    between: &[Point],
) -> Result<FrameScore, WarpError> {
    let (w, h) = (frame.width(), frame.height());
    let mid = filled_polygon(between, w, h)?;
    let level = |p: &Pixmap, i: usize| p.data()[4 * i];
    let n = (w * h) as usize;
    let (mut grey, mut inter, mut union, mut area) = (0usize, 0usize, 0usize, 0usize);
    let mut near = vec![false; n];
    for (i, close) in near.iter_mut().enumerate() {
        let v = level(frame, i);
        grey += usize::from((NEAR_BLACK..=NEAR_WHITE).contains(&v));
        let (f, m) = (v > 127, level(&mid, i) > 127);
        inter += usize::from(f && m);
        union += usize::from(f || m);
        area += usize::from(m);
        *close = level(a, i) > 0 || level(b, i) > 0 || level(&mid, i) > 0;
    }
    let near = dilate(&near, w as usize, h as usize, 6);
    let far = (0..n).filter(|&i| !near[i] && level(frame, i) > 8).count();
    Ok(FrameScore {
        grey: grey as f64 / area.max(1) as f64,
        iou: inter as f64 / union.max(1) as f64,
        far: far as f64 / n as f64,
    })
}

/// `mask` grown by a disc of radius `r` pixels: each pixel of the mask's edge (a set pixel
/// beside an unset one) stamps the disc, the inside being covered already.
fn dilate(mask: &[bool], w: usize, h: usize, r: i64) -> Vec<bool> {
    let mut out = mask.to_vec();
    let at = |x: i64, y: i64| {
        x < 0 || y < 0 || x >= w as i64 || y >= h as i64 || mask[y as usize * w + x as usize]
    };
    for (i, _) in mask.iter().enumerate().filter(|(_, &m)| m) {
        let (x, y) = ((i % w) as i64, (i / w) as i64);
        if at(x - 1, y) && at(x + 1, y) && at(x, y - 1) && at(x, y + 1) {
            continue;
        }
        for dy in -r..=r {
            for dx in -r..=r {
                let (u, v) = (x + dx, y + dy);
                if dx * dx + dy * dy <= r * r && u >= 0 && v >= 0 && u < w as i64 && v < h as i64 {
                    out[v as usize * w + u as usize] = true;
                }
            }
        }
    }
    out
}

/// The mean absolute difference of the levels of two pictures of one size, in levels.
pub fn mean_level_difference(p: &Pixmap, q: &Pixmap) -> f64 {
    let total: u64 = p
        .data()
        .chunks_exact(4)
        .zip(q.data().chunks_exact(4))
        .map(|(a, b)| u64::from(a[0].abs_diff(b[0])))
        .sum();
    total as f64 / (p.width() * p.height()).max(1) as f64
}
