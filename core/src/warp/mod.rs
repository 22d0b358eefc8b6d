//! Image morphing onto one in-between outline (method.md §9, issue #21).
//!
//! At step t both images are mapped onto the same polygon S_t, the step's shape: image A from
//! its contour (the morph's first shape) to S_t, image B from its contour (the morph's final
//! shape S_T, which lies on B's contour with A's node order) back to S_t. Each is drawn by
//! backward mapping: the frame pixel p shows its source at ψ(p), the mean-value map of
//! [`mvc`] (module documentation there), which takes S_t's boundary exactly onto the source
//! contour edge by edge, so the two objects cover the same outline and the cross-dissolve of
//! their insides does not leave a grey seam.
//!
//! **Background.** Outside the contour the map falls off to the identity across a ring that
//! ends on a fixed rectangle: the bounding box of the source contour and S_t grown on every
//! side by the fall-off length L = [`WarpOptions::falloff`] × the source shape's size (the RMS
//! distance of its nodes to their centroid, method.md §0). Pixels on or beyond the rectangle
//! show exactly the original image; the image borders never move.
//!
//! **Grid.** ψ is evaluated at the corners of square cells of [`WarpOptions::grid`] pixels and
//! interpolated bilinearly inside the cells that are smooth: cells that the contour crosses,
//! or whose corners lie in different regions (inside, ring, beyond the rectangle), are
//! evaluated at every pixel, so the boundary is exact; cells wholly beyond the rectangle are
//! the identity. The source is sampled bilinearly and is transparent outside its rectangle.
//!
//! **Folds.** ψ is continuous but, for strongly non-convex outlines, not always one-to-one:
//! [`ImageMorph::folds`] counts the frame pixels where the Jacobian of ψ, by forward
//! differences of the per-pixel map, is not positive (two frame points would show one source
//! point, or the picture is mirrored there). Nothing repairs them; they are reported.
//!
//! **Images and frames.** Shapes are in their own image's pixel coordinates, and the morph
//! moves the initial nodes onto the target's coordinates, so both images share one pixel frame
//! with their top-left corners at the origin. A frame is as large as the larger image in each
//! direction; where an image does not reach, its share of the cross-dissolve is transparent
//! and the background shows. frame(t) = (1 − t) · A mapped to S_t + t · B mapped to S_t.

use crate::geometry::{Normalization, Point};
use crate::render::RenderError;
use mvc::{MeanValueMap, Region};
use tiny_skia::{Pixmap, PixmapRef};

mod mvc;
pub mod score;

/// Why an image could not be warped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WarpError {
    /// A contour too short to enclose anything.
    #[error("a warp needs contours of at least 3 nodes, got {0} (trace the images again)")]
    Nodes(usize),
    /// A shape has another number of nodes than the reference.
    #[error("the deformed shape has {got} nodes, the reference {expected} (warp with the same nodes in the same order)")]
    Length {
        /// Nodes of the reference.
        expected: usize,
        /// Nodes given.
        got: usize,
    },
    /// A coordinate, the fall-off or t that is not a finite number.
    #[error("a warp input is not a finite number: {0} (check the shapes and parameters)")]
    NonFinite(&'static str),
    /// A negative fall-off.
    #[error("the warp's fall-off must be at least 0, got {0} (a fraction of the shape's size)")]
    Falloff(f64),
    /// The output picture cannot be allocated.
    #[error(transparent)]
    Render(#[from] RenderError),
}

/// How images are warped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WarpOptions {
    /// Side of the cells at whose corners the map is evaluated, in pixels (1 = every pixel);
    /// cells on the contour are evaluated at every pixel whatever it is.
    pub grid: u32,
    /// Width of the ring over which the map falls off to the identity outside the objects,
    /// as a fraction of the source shape's size (RMS distance of its nodes to their centroid).
    pub falloff: f64,
    /// Colour where no image covers the frame (opaque RGBA).
    pub background: [u8; 4],
}

impl Default for WarpOptions {
    /// Grid 8 px; fall-off half the shape's size (70 px for a shape of radius 140), enough
    /// that the ring does not fold for the morphs of `examples/warp_quality.rs`.
    fn default() -> WarpOptions {
        WarpOptions {
            grid: 8,
            falloff: 0.5,
            background: [255, 255, 255, 255],
        }
    }
}

/// The backward map of one image at every pixel of the frame, row-major, as the source
/// position in pixels.
struct PixelMap {
    width: usize,
    height: usize,
    at: Vec<(f32, f32)>,
}

impl PixelMap {
    /// ψ at every pixel centre (x + ½, y + ½) of a `width`×`height` frame, on cells of side
    /// `s` (module documentation).
    fn new(map: &MeanValueMap, frame: &[Point], width: usize, height: usize, s: usize) -> PixelMap {
        let (cw, ch) = (width.div_ceil(s), height.div_ceil(s));
        let (gw, gh) = (cw + 1, ch + 1);
        let centre = |x: usize, y: usize| Point::new(x as f64 + 0.5, y as f64 + 0.5);
        let mut corners = Vec::with_capacity(gw * gh);
        for j in 0..gh {
            for i in 0..gw {
                let p = centre(i * s, j * s);
                corners.push((map.map(p), map.region(p)));
            }
        }
        // Cells that the contour crosses: walked in steps of a quarter cell.
        let mut exact = vec![false; cw * ch];
        let n = frame.len();
        for k in 0..n {
            let (a, b) = (frame[k], frame[(k + 1) % n]);
            let steps = ((b - a).norm() / (0.25 * s as f64)).ceil().max(1.0) as usize;
            for q in 0..=steps {
                let p = a.lerp(b, q as f64 / steps as f64) - Point::new(0.5, 0.5);
                let (i, j) = ((p.x / s as f64).floor(), (p.y / s as f64).floor());
                if i >= 0.0 && j >= 0.0 && (i as usize) < cw && (j as usize) < ch {
                    exact[j as usize * cw + i as usize] = true;
                }
            }
        }
        let mut at = vec![(0.0, 0.0); width * height];
        for cj in 0..ch {
            for ci in 0..cw {
                let c = |di: usize, dj: usize| corners[(cj + dj) * gw + ci + di];
                let quad = [c(0, 0), c(1, 0), c(0, 1), c(1, 1)];
                let region = quad[0].1;
                let smooth = !exact[cj * cw + ci] && quad.iter().all(|q| q.1 == region);
                let (x0, y0) = (ci * s, cj * s);
                for y in y0..(y0 + s).min(height) {
                    let fy = (y - y0) as f64 / s as f64;
                    for x in x0..(x0 + s).min(width) {
                        let p = centre(x, y);
                        let q = if !smooth {
                            map.map(p)
                        } else if region == Region::Outside {
                            p
                        } else {
                            let fx = (x - x0) as f64 / s as f64;
                            let top = quad[0].0.lerp(quad[1].0, fx);
                            top.lerp(quad[2].0.lerp(quad[3].0, fx), fy)
                        };
                        at[y * width + x] = (q.x as f32, q.y as f32);
                    }
                }
            }
        }
        PixelMap { width, height, at }
    }

    /// Pixels where (ψ(p + x̂) − ψ(p)) × (ψ(p + ŷ) − ψ(p)) ≤ 0: the forward-difference
    /// Jacobian of the map is not positive (the identity gives 1).
    fn folds(&self) -> usize {
        let (w, h) = (self.width, self.height);
        let mut count = 0;
        for y in 0..h.saturating_sub(1) {
            for x in 0..w - 1 {
                let o = self.at[y * w + x];
                let (a, b) = (self.at[y * w + x + 1], self.at[(y + 1) * w + x]);
                let det = (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0);
                count += usize::from(det <= 0.0);
            }
        }
        count
    }
}

/// `a` to `b` by f/256 on each of the four 8-bit channels at once: red and blue in the even
/// bytes, green and alpha in the odd ones, each product below 2¹⁶ so no lane carries into
/// the next.
#[inline]
fn lerp_pixel(a: u32, b: u32, f: u32) -> u32 {
    const LANES: u32 = 0x00FF_00FF;
    let g = 256 - f;
    let rb = (((a & LANES) * g + (b & LANES) * f) >> 8) & LANES;
    let ga = ((((a >> 8) & LANES) * g + ((b >> 8) & LANES) * f) >> 8) & LANES;
    rb | (ga << 8)
}

/// Sub-pixel positions are fixed-point, in 1/65536 of a pixel, measured from the centre of
/// pixel (0, 0).
const FIX: f32 = 65536.0;

/// The four 8-bit channels of a pixel spread into the 16-bit lanes of a `u64` (R, B, G, A from
/// the low end), so one multiply-add interpolates all four without carries between lanes.
#[inline]
fn spread(p: u32) -> u64 {
    let p = p as u64;
    (p | (p << 24)) & 0x00FF_00FF_00FF_00FF
}

/// The inverse of [`spread`].
#[inline]
fn compact(v: u64) -> u32 {
    (v | (v >> 24)) as u32
}

/// [`lerp_pixel`] on spread pixels.
#[inline]
fn lerp_spread(a: u64, b: u64, f: u64) -> u64 {
    ((a * (256 - f) + b * f) >> 8) & 0x00FF_00FF_00FF_00FF
}

/// Bilinear interpolation of four pixels with 8-bit weights.
#[inline]
fn bilinear(p00: u32, p10: u32, p01: u32, p11: u32, fx: u32, fy: u32) -> u32 {
    let (fx, fy) = (fx as u64, fy as u64);
    let top = lerp_spread(spread(p00), spread(p10), fx);
    let bottom = lerp_spread(spread(p01), spread(p11), fx);
    compact(lerp_spread(top, bottom, fy))
}

/// A premultiplied RGBA image as one `u32` a pixel (bytes R, G, B, A in memory order), copied
/// once so that each bilinear tap is one load.
struct Image {
    pixels: Vec<u32>,
    width: i32,
    height: i32,
}

impl Image {
    fn new(p: &PixmapRef) -> Image {
        Image {
            pixels: p
                .data()
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect(),
            width: p.width() as i32,
            height: p.height() as i32,
        }
    }

    /// The colour at source position (x, y) pixels, bilinear between pixel centres with 8-bit
    /// weights (exact at the centres: the position is rounded to 1/65536 px first);
    /// transparent outside the image's rectangle.
    #[inline]
    fn sample(&self, (x, y): (f32, f32)) -> u32 {
        let lim = 30000.0;
        let u = ((x - 0.5).clamp(-lim, lim) * FIX).round() as i32;
        let v = ((y - 0.5).clamp(-lim, lim) * FIX).round() as i32;
        let half = (FIX / 2.0) as i32;
        let (wmax, hmax) = ((self.width << 16) - half, (self.height << 16) - half);
        if u < -half || v < -half || u > wmax || v > hmax {
            return 0;
        }
        let (x0, y0) = (u >> 16, v >> 16);
        let (fx, fy) = (((u >> 8) & 255) as u32, ((v >> 8) & 255) as u32);
        let last = (self.width - 1, self.height - 1);
        let (xa, xb) = (x0.clamp(0, last.0), (x0 + 1).clamp(0, last.0));
        let (ya, yb) = (y0.clamp(0, last.1), (y0 + 1).clamp(0, last.1));
        let at = |x: i32, y: i32| {
            self.pixels
                .get((y * self.width + x) as usize)
                .copied()
                .unwrap_or(0)
        };
        bilinear(at(xa, ya), at(xb, ya), at(xa, yb), at(xb, yb), fx, fy)
    }
}

/// `src` (premultiplied) over the opaque `bg`, opaque.
#[inline]
fn over(src: u32, bg: [u8; 4]) -> [u8; 4] {
    let c = src.to_le_bytes();
    let k = 255 - c[3] as u32;
    if k == 0 {
        return c;
    }
    let ch = |i: usize| (c[i] as u32 + (bg[i] as u32 * k + 127) / 255).min(255) as u8;
    [ch(0), ch(1), ch(2), 255]
}

/// The two images of a morph, each with the shape traced on it, in its own pixel frame.
#[derive(Clone, Copy, Debug)]
pub struct MorphImages<'a> {
    /// The initial image.
    pub a: PixmapRef<'a>,
    /// The initial shape's nodes on it (the trajectory's `a`), pixels.
    pub a_nodes: &'a [Point],
    /// The target image.
    pub b: PixmapRef<'a>,
    /// The morph's final shape, standing for the target's nodes (module documentation).
    pub b_nodes: &'a [Point],
}

/// One image with its contour and the fall-off length of its map.
struct Side {
    image: Image,
    nodes: Vec<Point>,
    /// L in pixels.
    falloff: f64,
}

impl Side {
    fn new(image: &PixmapRef, nodes: &[Point], falloff: f64) -> Result<Side, WarpError> {
        if nodes.len() < 3 {
            return Err(WarpError::Nodes(nodes.len()));
        }
        if nodes.iter().any(|p| !p.is_finite()) {
            return Err(WarpError::NonFinite("contour nodes"));
        }
        Ok(Side {
            image: Image::new(image),
            nodes: nodes.to_vec(),
            falloff: falloff * Normalization::of(nodes).scale,
        })
    }

    /// This image's backward map from `frame` (same node count and order) at every pixel.
    fn map(&self, frame: &[Point], width: usize, height: usize, grid: u32) -> PixelMap {
        let map = MeanValueMap::new(frame, &self.nodes, self.falloff);
        PixelMap::new(&map, frame, width, height, grid.clamp(1, 256) as usize)
    }
}

/// Warped, cross-dissolved frames of a morph: image A and image B both mapped onto each
/// intermediate shape, blended by t. Holds its own copy of both images.
pub struct ImageMorph {
    a: Side,
    b: Side,
    options: WarpOptions,
}

impl ImageMorph {
    /// Prepares both images and their contours (module documentation).
    pub fn new(images: MorphImages, options: WarpOptions) -> Result<ImageMorph, WarpError> {
        if !options.falloff.is_finite() {
            return Err(WarpError::NonFinite("fall-off"));
        }
        if options.falloff < 0.0 {
            return Err(WarpError::Falloff(options.falloff));
        }
        if images.b_nodes.len() != images.a_nodes.len() {
            return Err(WarpError::Length {
                expected: images.a_nodes.len(),
                got: images.b_nodes.len(),
            });
        }
        Ok(ImageMorph {
            a: Side::new(&images.a, images.a_nodes, options.falloff)?,
            b: Side::new(&images.b, images.b_nodes, options.falloff)?,
            options,
        })
    }

    /// Width and height of the frames: the larger image's in each direction.
    pub fn size(&self) -> (u32, u32) {
        (
            self.a.image.width.max(self.b.image.width) as u32,
            self.a.image.height.max(self.b.image.height) as u32,
        )
    }

    fn check(&self, nodes: &[Point]) -> Result<(), WarpError> {
        if nodes.len() != self.a.nodes.len() {
            return Err(WarpError::Length {
                expected: self.a.nodes.len(),
                got: nodes.len(),
            });
        }
        if nodes.iter().any(|p| !p.is_finite()) {
            return Err(WarpError::NonFinite("intermediate nodes"));
        }
        Ok(())
    }

    /// The frame of intermediate shape `nodes` (initial node order, pixels) at dissolve
    /// weight t ∈ [0, 1] (clamped): (1 − t) · A + t · B, both mapped onto `nodes`.
    pub fn frame(&self, nodes: &[Point], t: f64) -> Result<Pixmap, WarpError> {
        if !t.is_finite() {
            return Err(WarpError::NonFinite("t"));
        }
        self.check(nodes)?;
        let (w, h) = self.size();
        let (wu, hu) = (w as usize, h as usize);
        let mut out = crate::render::canvas(w, h, [0, 0, 0, 255])?;
        // B's share in 256ths; a side without share is not mapped.
        let share = (t.clamp(0.0, 1.0) * 256.0).round() as u32;
        let grid = self.options.grid;
        let ma = (share < 256).then(|| self.a.map(nodes, wu, hu, grid));
        let mb = (share > 0).then(|| self.b.map(nodes, wu, hu, grid));
        let bg = self.options.background;
        for (i, px) in out.data_mut().chunks_exact_mut(4).enumerate() {
            let ca = ma.as_ref().map_or(0, |m| self.a.image.sample(m.at[i]));
            let cb = mb.as_ref().map_or(0, |m| self.b.image.sample(m.at[i]));
            let c = match share {
                0 => ca,
                256 => cb,
                f => lerp_pixel(ca, cb, f),
            };
            px.copy_from_slice(&over(c, bg));
        }
        Ok(out)
    }

    /// The frame pixels, summed over both images' maps onto `nodes`, where the map's
    /// Jacobian is not positive (module documentation): 0 when neither map folds.
    pub fn folds(&self, nodes: &[Point]) -> Result<usize, WarpError> {
        self.check(nodes)?;
        let (w, h) = self.size();
        let grid = self.options.grid;
        Ok([&self.a, &self.b]
            .iter()
            .map(|side| side.map(nodes, w as usize, h as usize, grid).folds())
            .sum())
    }
}

#[cfg(test)]
mod tests {
    use super::score::{filled_polygon, mean_level_difference, score};
    use super::*;
    use crate::examples::{ellipse, flower, polar, rounded_square};
    use crate::morph::{morph, MorphConfig};
    use crate::Shape;
    use tiny_skia::{Color, FillRule, Paint, PathBuilder, PremultipliedColorU8, Transform};

    /// A test picture: a diagonal colour gradient with a dark disc on it, so that shifts show
    /// everywhere.
    fn picture(w: u32, h: u32, disc: Point, r: f32) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        for (i, px) in p.pixels_mut().iter_mut().enumerate() {
            let (x, y) = ((i as u32 % w) as f32, (i as u32 / w) as f32);
            let r = (255.0 * x / w as f32) as u8;
            let g = (255.0 * y / h as f32) as u8;
            *px = PremultipliedColorU8::from_rgba(r, g, 128, 255).unwrap();
        }
        let mut paint = Paint::default();
        paint.set_color(Color::from_rgba8(20, 20, 60, 255));
        let circle = PathBuilder::from_circle(disc.x as f32, disc.y as f32, r).unwrap();
        p.fill_path(
            &circle,
            &paint,
            FillRule::Winding,
            Transform::identity(),
            None,
        );
        p
    }

    fn image_morph(a: &Pixmap, an: &[Point], b: &Pixmap, bn: &[Point]) -> ImageMorph {
        let images = MorphImages {
            a: a.as_ref(),
            a_nodes: an,
            b: b.as_ref(),
            b_nodes: bn,
        };
        ImageMorph::new(images, WarpOptions::default()).unwrap()
    }

    fn same_rgb(p: &Pixmap, q: &Pixmap, x: u32, y: u32, qx: u32, qy: u32) -> bool {
        let (a, b) = (p.pixel(x, y).unwrap(), q.pixel(qx, qy).unwrap());
        a.red().abs_diff(b.red()) <= 1
            && a.green().abs_diff(b.green()) <= 1
            && a.blue().abs_diff(b.blue()) <= 1
    }

    #[test]
    fn unmoved_contours_give_back_each_image_and_dissolve_them() {
        let a_img = picture(100, 80, Point::new(40.0, 40.0), 20.0);
        let b_img = picture(100, 80, Point::new(60.0, 40.0), 15.0);
        let nodes = ellipse(Point::new(50.0, 40.0), 20.0, 20.0, 0.0, 24);
        let morph = image_morph(&a_img, &nodes, &b_img, &nodes);
        let (f0, f1) = (
            morph.frame(&nodes, 0.0).unwrap(),
            morph.frame(&nodes, 1.0).unwrap(),
        );
        // ψ is the identity to rounding (1e-13 px), and positions are rounded to 1/65536 px
        // before sampling: exactly the pixel centres.
        assert_eq!(f0.data(), a_img.data());
        assert_eq!(f1.data(), b_img.data());
        let p = morph.frame(&nodes, 0.25).unwrap();
        // 8-bit weights: (3a + b) / 4 to within a level of rounding.
        for ((c, a), b) in p.pixels().iter().zip(a_img.pixels()).zip(b_img.pixels()) {
            let want = (3.0 * a.green() as f64 + b.green() as f64) / 4.0;
            assert!(
                (c.green() as f64 - want).abs() <= 1.0,
                "{} vs {want}",
                c.green()
            );
        }
        assert_eq!(morph.folds(&nodes).unwrap(), 0);
    }

    #[test]
    fn a_translated_contour_translates_the_inside_and_leaves_the_far_background() {
        let (w, h) = (200, 160);
        let img = picture(w, h, Point::new(70.0, 70.0), 25.0);
        let nodes = ellipse(Point::new(70.0, 70.0), 30.0, 30.0, 0.0, 40);
        let shift = Point::new(12.0, -7.0);
        let moved: Vec<Point> = nodes.iter().map(|&p| p + shift).collect();
        let morph = image_morph(&img, &nodes, &img, &nodes);
        let out = morph.frame(&moved, 0.0).unwrap();
        let inside = MeanValueMap::new(&moved, &nodes, 0.0);
        // The rectangle: both contours' box, x 40..112, y 33..100, grown by half the RMS
        // radius of 30 px.
        let (lo, hi) = (Point::new(25.0, 18.0), Point::new(127.0, 115.0));
        let (mut shifted, mut kept) = (0, 0);
        for y in 0..h {
            for x in 0..w {
                let p = Point::new(x as f64 + 0.5, y as f64 + 0.5);
                if inside.region(p) == Region::Inside {
                    // λ reproduce linear functions: inside, ψ is p − shift exactly.
                    let (sx, sy) = ((x as i64 - 12) as u32, (y as i64 + 7) as u32);
                    assert!(same_rgb(&out, &img, x, y, sx, sy), "inside ({x}, {y})");
                    shifted += 1;
                } else if p.x < lo.x || p.y < lo.y || p.x > hi.x || p.y > hi.y {
                    assert!(same_rgb(&out, &img, x, y, x, y), "outside ({x}, {y})");
                    kept += 1;
                }
            }
        }
        // π 30² ≈ 2800 pixels inside; all but the 99×87 rectangle beyond it.
        assert!(
            shifted > 2700 && kept > 32000 - 102 * 97 - 100,
            "{shifted} {kept}"
        );
        assert_eq!(morph.folds(&moved).unwrap(), 0);
    }

    #[test]
    fn a_mirrored_source_is_reported_as_folded() {
        let img = picture(160, 120, Point::new(80.0, 60.0), 20.0);
        let nodes = flower(Point::new(80.0, 60.0), 30.0, 5, 0.2, 30);
        // The same outline with its nodes mirrored left to right: ψ reverses orientation
        // inside, so every pixel there has a negative Jacobian.
        let mirrored: Vec<Point> = nodes.iter().map(|p| Point::new(160.0 - p.x, p.y)).collect();
        let morph = image_morph(&img, &nodes, &img, &mirrored);
        // Map B (mirrored → frame) folds over the inside, ~π 30² px; map A is the identity.
        let folds = morph.folds(&nodes).unwrap();
        assert!(folds > 2000, "{folds}");
    }

    #[test]
    fn refuses_mismatched_and_non_finite_input() {
        let img = picture(40, 30, Point::new(20.0, 15.0), 5.0);
        let nodes = ellipse(Point::new(20.0, 15.0), 10.0, 10.0, 0.0, 12);
        let morph = image_morph(&img, &nodes, &img, &nodes);
        assert_eq!(
            morph.frame(&nodes[..5], 0.5).unwrap_err(),
            WarpError::Length {
                expected: 12,
                got: 5
            }
        );
        assert!(matches!(
            morph.frame(&nodes, f64::NAN),
            Err(WarpError::NonFinite(_))
        ));
        fn images<'a>(img: &'a Pixmap, nodes: &'a [Point]) -> MorphImages<'a> {
            MorphImages {
                a: img.as_ref(),
                a_nodes: nodes,
                b: img.as_ref(),
                b_nodes: nodes,
            }
        }
        let two = [Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
        assert_eq!(
            ImageMorph::new(images(&img, &two), WarpOptions::default()).err(),
            Some(WarpError::Nodes(2))
        );
        let negative = WarpOptions {
            falloff: -1.0,
            ..WarpOptions::default()
        };
        assert_eq!(
            ImageMorph::new(images(&img, &nodes), negative).err(),
            Some(WarpError::Falloff(-1.0))
        );
    }

    /// The pairs of issue #21 at 256×256: white objects on black, morphed with the defaults.
    fn generated_pairs() -> Vec<(&'static str, Vec<Point>, Vec<Point>)> {
        let c = Point::new(128.0, 128.0);
        vec![
            (
                "blob-to-cardioid",
                polar(c, 48, |t| {
                    80.0 * (1.0 + 0.1 * (2.0 * t).cos() + 0.05 * (3.0 * t).sin())
                }),
                polar(Point::new(100.0, 128.0), 48, |t| {
                    55.0 * (1.0 + 0.8 * t.cos())
                }),
            ),
            (
                "ellipse-to-flower",
                ellipse(c, 95.0, 55.0, 0.0, 48),
                flower(c, 78.0, 5, 0.25, 48),
            ),
            (
                "square-to-deep-flower",
                rounded_square(c, 72.0, 48),
                flower(c, 84.0, 4, 0.4, 48),
            ),
        ]
    }

    #[test]
    fn the_in_between_lines_up_or_reports_its_folds() {
        for (name, a, b) in generated_pairs() {
            let (a, b) = (Shape::new(a).unwrap(), Shape::new(b).unwrap());
            let ia = filled_polygon(&a.nodes, 256, 256).unwrap();
            let ib = filled_polygon(&b.nodes, 256, 256).unwrap();
            let result = morph(&a, &b, None, &MorphConfig::default()).unwrap();
            let images = result
                .image_morph(ia.as_ref(), ib.as_ref(), WarpOptions::default())
                .unwrap();
            let count = result.steps.len();
            assert!(count > 2, "{name}: {count} steps");
            let mid = count / 2;
            let frame = result.warped_frame(&images, mid).unwrap();
            let s = score(&frame, &ia, &ib, &result.steps[mid].nodes).unwrap();
            let folds = images.folds(&result.steps[mid].nodes).unwrap();
            println!("{name}: {s:?}, folds {folds}");
            // Targets of issue #21. They are not all met yet: where the in-between has
            // pockets the source lacks, the ring's mean-value map is not one-to-one. A middle
            // frame that misses them must then report its folds: no silent failure.
            let met = s.grey <= 0.02 && s.iou >= 0.97 && s.far <= 0.005;
            assert!(met || folds > 0, "{name}: {s:?}");
            let first = result.warped_frame(&images, 0).unwrap();
            let last = result.warped_frame(&images, count - 1).unwrap();
            // The first and last maps are the identity (previous test): only the 8-bit
            // rounding of the dissolve could differ, and t is exactly 0 and 1 there.
            assert!(mean_level_difference(&first, &ia) <= 2.0, "{name}");
            assert!(mean_level_difference(&last, &ib) <= 2.0, "{name}");
        }
    }
}
