//! The moving shape of every animation frame, and the node markers: thick segments, discs and
//! rings drawn by their exact distance to each pixel centre, the colour of a segment running
//! linearly along it.
//!
//! Everything static is drawn with tiny-skia, once. This is for what is redrawn every frame:
//! measured on an 800×600 frame of 200 nodes, stroking the contour per node with tiny-skia
//! (one path per colour) took 1.25 ms and its node dots 1.0 ms, over the 2 ms budget of a
//! frame; by distance, each segment only touches the few dozen pixels of its bounding box and
//! the whole contour takes a few hundredths of a millisecond. Coverage is
//! clamp(w/2 + ½ − d, 0, 1) for a pixel centre at distance d from the segment (a one-pixel
//! anti-aliasing ramp), which also gives round caps and joins.

use super::draw::Px;
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// Blends opaque `color` over the pixel with coverage `cov` ∈ [0, 1].
#[inline]
fn blend(px: &mut PremultipliedColorU8, color: [f32; 3], cov: f32) {
    let k = 1.0 - cov;
    let mix = |d: u8, s: f32| (d as f32 * k + s * cov + 0.5) as u8;
    let a = (px.alpha() as f32 * k + 255.0 * cov + 0.5) as u8;
    let (r, g, b) = (
        mix(px.red(), color[0]),
        mix(px.green(), color[1]),
        mix(px.blue(), color[2]),
    );
    // Channels never exceed alpha: each is a convex mix of premultiplied values ≤ alpha.
    if let Some(c) = PremultipliedColorU8::from_rgba(r.min(a), g.min(a), b.min(a), a) {
        *px = c;
    }
}

fn rgb(c: [u8; 4]) -> [f32; 3] {
    [c[0] as f32, c[1] as f32, c[2] as f32]
}

/// Draws the segment a–b of `width` pixels, its colour running from `ca` at a to `cb` at b.
fn segment(pixmap: &mut Pixmap, a: Px, b: Px, ca: [u8; 4], cb: [u8; 4], width: f32) {
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let half = width / 2.0;
    let reach = half + 0.5;
    let reach2 = reach * reach;
    let x0 = ((a.0.min(b.0) - reach).floor() as i32).max(0);
    let x1 = ((a.0.max(b.0) + reach).ceil() as i32).min(w);
    let y0 = ((a.1.min(b.1) - reach).floor() as i32).max(0);
    let y1 = ((a.1.max(b.1) + reach).ceil() as i32).min(h);
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let inv = if len2 > 1e-12 { 1.0 / len2 } else { 0.0 };
    let (ca, cb) = (rgb(ca), rgb(cb));
    let pixels = pixmap.pixels_mut();
    for y in y0..y1 {
        let py = y as f32 + 0.5 - a.1;
        let row = (y * w) as usize;
        for x in x0..x1 {
            let px = x as f32 + 0.5 - a.0;
            let t = ((px * dx + py * dy) * inv).clamp(0.0, 1.0);
            let (ex, ey) = (px - t * dx, py - t * dy);
            let d2 = ex * ex + ey * ey;
            if d2 >= reach2 {
                continue;
            }
            let cov = reach - d2.sqrt();
            let c = [
                ca[0] + (cb[0] - ca[0]) * t,
                ca[1] + (cb[1] - ca[1]) * t,
                ca[2] + (cb[2] - ca[2]) * t,
            ];
            blend(&mut pixels[row + x as usize], c, cov.min(1.0));
        }
    }
}

/// A polyline whose colour runs from each node's colour to the next one's.
pub(crate) fn polyline(
    pixmap: &mut Pixmap,
    points: &[Px],
    colors: &[[u8; 4]],
    closed: bool,
    width: f32,
) {
    let m = points.len().min(colors.len());
    let segments = if closed && m > 2 {
        m
    } else {
        m.saturating_sub(1)
    };
    for i in 0..segments {
        let j = (i + 1) % m;
        segment(pixmap, points[i], points[j], colors[i], colors[j], width);
    }
}

/// A disc of radius `r` at each point, in its node's colour.
pub(crate) fn discs(pixmap: &mut Pixmap, points: &[Px], colors: &[[u8; 4]], r: f32) {
    for (&p, &c) in points.iter().zip(colors) {
        segment(pixmap, p, p, c, c, 2.0 * r);
    }
}

/// A ring of radius `r` (to the middle of its line) and line `width` at each point, in one
/// colour: coverage clamp(w/2 + ½ − |d − r|, 0, 1) for a pixel centre at distance d.
pub(crate) fn rings(pixmap: &mut Pixmap, points: &[Px], r: f32, width: f32, color: [u8; 4]) {
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let reach = width / 2.0 + 0.5;
    let outer = r + reach;
    let c = rgb(color);
    let pixels = pixmap.pixels_mut();
    for &(cx, cy) in points {
        let x0 = ((cx - outer).floor() as i32).max(0);
        let x1 = ((cx + outer).ceil() as i32).min(w);
        let y0 = ((cy - outer).floor() as i32).max(0);
        let y1 = ((cy + outer).ceil() as i32).min(h);
        for y in y0..y1 {
            let dy = y as f32 + 0.5 - cy;
            for x in x0..x1 {
                let dx = x as f32 + 0.5 - cx;
                let cov = reach - ((dx * dx + dy * dy).sqrt() - r).abs();
                if cov > 0.0 {
                    blend(&mut pixels[(y * w + x) as usize], c, cov.min(1.0));
                }
            }
        }
    }
}

/// A filled axis-aligned square of half side `r` at each point, in one colour: coverage
/// clamp(r + ½ − max(|dx|, |dy|), 0, 1).
pub(crate) fn squares(pixmap: &mut Pixmap, points: &[Px], r: f32, color: [u8; 4]) {
    let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
    let reach = r + 0.5;
    let c = rgb(color);
    let pixels = pixmap.pixels_mut();
    for &(cx, cy) in points {
        let x0 = ((cx - reach).floor() as i32).max(0);
        let x1 = ((cx + reach).ceil() as i32).min(w);
        let y0 = ((cy - reach).floor() as i32).max(0);
        let y1 = ((cy + reach).ceil() as i32).min(h);
        for y in y0..y1 {
            let dy = (y as f32 + 0.5 - cy).abs();
            for x in x0..x1 {
                let dx = (x as f32 + 0.5 - cx).abs();
                let cov = reach - dx.max(dy);
                if cov > 0.0 {
                    blend(&mut pixels[(y * w + x) as usize], c, cov.min(1.0));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn white(w: u32, h: u32) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        p.fill(tiny_skia::Color::WHITE);
        p
    }

    #[test]
    fn a_segment_covers_its_width_and_blends_its_colours() {
        let mut p = white(40, 20);
        polyline(
            &mut p,
            &[(5.0, 10.0), (35.0, 10.0)],
            &[[255, 0, 0, 255], [0, 0, 255, 255]],
            false,
            4.0,
        );
        // Rows 8-11 (centres 8.5-11.5, within 1.5 of y = 10) are fully covered, rows 6 and
        // 13 (2.5 and 3.5 px off, beyond the half width plus the ramp) untouched.
        for y in 8..12 {
            assert_eq!(p.pixel(20, y).unwrap().alpha(), 255);
            assert_eq!(p.pixel(20, y).unwrap().green(), 0);
        }
        assert_eq!(p.pixel(20, 6).unwrap().green(), 255);
        assert_eq!(p.pixel(20, 13).unwrap().green(), 255);
        // Red at the start, blue at the end, a mix in the middle.
        let (s, m, e) = (
            p.pixel(6, 10).unwrap(),
            p.pixel(20, 10).unwrap(),
            p.pixel(34, 10).unwrap(),
        );
        assert!(s.red() > 240 && s.blue() < 15);
        assert!(e.blue() > 240 && e.red() < 15);
        assert!(m.red().abs_diff(m.blue()) < 20);
    }

    #[test]
    fn disc_area_matches_its_radius() {
        let mut p = white(40, 40);
        discs(&mut p, &[(20.3, 19.6)], &[[0, 0, 0, 255]], 6.0);
        // Summed coverage approximates π r² to within the ramp's error (a fraction of the
        // circumference's pixels).
        let covered: f64 = p
            .pixels()
            .iter()
            .map(|c| (255 - c.red()) as f64 / 255.0)
            .sum();
        let area = std::f64::consts::PI * 36.0;
        assert!((covered - area).abs() < 0.03 * area, "{covered} vs {area}");
        // Clipped at the border without a panic.
        discs(&mut p, &[(-3.0, 39.5)], &[[0, 0, 0, 255]], 6.0);
    }

    #[test]
    fn square_covers_its_side_squared() {
        let mut p = white(20, 20);
        squares(&mut p, &[(10.3, 9.8)], 2.5, [0, 0, 0, 255]);
        assert_eq!(p.pixel(10, 9).unwrap().red(), 0);
        let covered: f64 = p
            .pixels()
            .iter()
            .map(|c| (255 - c.red()) as f64 / 255.0)
            .sum();
        assert!((covered - 25.0).abs() < 0.5, "{covered}");
    }

    #[test]
    fn ring_is_hollow_and_its_area_is_its_length_times_width() {
        let mut p = white(40, 40);
        rings(&mut p, &[(20.0, 20.0)], 8.0, 2.0, [0, 0, 0, 255]);
        assert_eq!(p.pixel(20, 20).unwrap().red(), 255);
        assert_eq!(p.pixel(27, 20).unwrap().red(), 0);
        let covered: f64 = p
            .pixels()
            .iter()
            .map(|c| (255 - c.red()) as f64 / 255.0)
            .sum();
        let area = 2.0 * std::f64::consts::PI * 8.0 * 2.0;
        assert!((covered - area).abs() < 0.03 * area, "{covered} vs {area}");
    }
}
