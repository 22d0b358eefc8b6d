//! Image morphing onto one in-between outline (method.md §9, issue #21).
//!
//! At step t both images are mapped onto the same outline F_t (`Outline`): the step's shape
//! S_t with B's contour points inserted on its edges along the `seam` of the morph's final
//! shape on B's contour, and A's along the seam of A's nodes on A's (a traced object's outline,
//! where the shape has one: [`MorphImages::a_outline`]), carried from A's contour by (1 − t)³
//! and onto B's by t³. Each image is mapped from its own contour, so the two objects cover the
//! same outline, the cross-dissolve of their insides leaves no grey seam, the first frame is A
//! and the last is B. Each is drawn by backward mapping: the frame pixel p shows its
//! source at ψ(p), the mean-value map of `mvc` inside F_t (exact on its boundary, edge by
//! edge) and the faded field of `ring` outside it.
//!
//! **Background.** Outside the outline the map falls off to the identity over the fall-off
//! length L = max([`WarpOptions::falloff`] × the source shape's size (the RMS distance of its
//! nodes to their centroid, method.md §0), twice the largest node displacement) and towards
//! the frame's border: pixels beyond L from the outline, and the border itself, show exactly
//! the original image.
//!
//! **Grid.** ψ is evaluated at the corners of square cells of [`WarpOptions::grid`] pixels and
//! interpolated bilinearly inside the cells that are smooth: cells that the contour crosses,
//! or whose corners lie on both sides of it, are evaluated at every pixel, so the boundary is
//! exact (outside, ψ is C¹ across the edge of the fall-off's box); cells wholly beyond the box
//! are the identity. The source is sampled by Catmull-Rom's cubic (`CUBIC_WEIGHTS`: exact at
//! pixel centres, sharper at edges than bilinear) and is transparent outside its rectangle.
//!
//! **Folds and repairs.** ψ is continuous but not always one-to-one. Where a pixel outside
//! the outline would show the inside of its source object, or a pixel inside it the outside,
//! or an image pixel would be fetched from beyond the image, `Side::map` repairs it
//! (method.md §9). [`ImageMorph::folds`] counts the repaired pixels and those where the
//! Jacobian of ψ, by forward differences of the per-pixel map, is not positive (two frame
//! points would show one source point, or the picture is mirrored there).
//!
//! **Edges.** The maps take each source polygon exactly onto the outline, but resampling
//! an object's anti-aliased edge where ψ stretches it widens it, and the two objects' widened
//! edges dissolve into a grey band wider than the outline's own. So each image's colour at a
//! frame pixel p is its sample at q = ψ(p) with the edge moved to the outline's:
//! I(q) + (c(p) − m(q)) (O − G), c the outline's anti-aliased coverage of p, m the source
//! polygon's of q (sampled as the image is), O and G the source pixels nearest to q wholly
//! inside and wholly outside the source polygon (`Side::shade`). It is the colour of a pixel
//! that mixes O and G by m, remixed by c: a white object on black then shows c exactly, and
//! where c = m (the first frame, the last, and wherever the map keeps the edge) the sample is
//! unchanged.
//!
//! **Images and frames.** Shapes are in their own image's pixel coordinates, and the morph
//! moves the initial nodes onto the target's coordinates, so both images share one pixel frame
//! with their top-left corners at the origin. A frame is as large as the larger image in each
//! direction; where an image does not reach, its share of the cross-dissolve is transparent
//! and the background shows. frame(t) = (1 − t) · A mapped to F_t + t · B mapped to F_t.

use crate::geometry::{Normalization, Point, Shape};
use crate::morph::MorphResult;
use crate::render::RenderError;
use crate::Error;
use mvc::{MeanValueMap, Region};
use seam::{Joint, Seam};
use tiny_skia::{Pixmap, PixmapRef};

mod mvc;
mod ring;
pub mod score;
mod seam;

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
    /// Pixels whose leak was repaired ([`Side::map`]).
    repaired: usize,
    /// Pixels beyond the source image's rectangle whose source was off the image too: they
    /// show the image's border extended ([`Side::map`]), a constant map that is no fold.
    extended: Vec<bool>,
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
                // Off the contour ψ is smooth across the edge of the fall-off's box too (the
                // fade is C¹ and the identity beyond), so only the inside must not mix.
                let inside = |q: &(Point, Region)| q.1 == Region::Inside;
                let smooth =
                    !exact[cj * cw + ci] && quad.iter().all(|q| inside(q) == inside(&quad[0]));
                let (x0, y0) = (ci * s, cj * s);
                for y in y0..(y0 + s).min(height) {
                    let fy = (y - y0) as f64 / s as f64;
                    for x in x0..(x0 + s).min(width) {
                        let p = centre(x, y);
                        let q = if !smooth {
                            map.map(p)
                        } else if quad.iter().all(|q| q.1 == Region::Outside) {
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
        PixelMap {
            width,
            height,
            at,
            repaired: 0,
            extended: vec![false; width * height],
        }
    }

    /// Pixels where (ψ(p + x̂) − ψ(p)) × (ψ(p + ŷ) − ψ(p)) ≤ 0: the forward-difference
    /// Jacobian of the map is not positive (the identity gives 1); the border's extension
    /// (`extended`) left out.
    fn folds(&self) -> usize {
        let (w, h) = (self.width, self.height);
        let mut count = 0;
        for y in 0..h.saturating_sub(1) {
            for x in 0..w - 1 {
                let (i, right, below) = (y * w + x, y * w + x + 1, (y + 1) * w + x);
                if self.extended[i] || self.extended[right] || self.extended[below] {
                    continue;
                }
                let o = self.at[i];
                let (a, b) = (self.at[right], self.at[below]);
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

/// The weights of the four taps x₀ − 1 … x₀ + 2 at the fraction t = k / 256 past x₀ of
/// Catmull-Rom's cubic (Keys' cubic convolution with a = −½; R. Keys, IEEE Trans. ASSP 29,
/// 1981), in 1/[`WEIGHT_ONE`]: ((−t³ + 2t² − t), (3t³ − 5t² + 2), (−3t³ + 4t² + t), (t³ − t²))
/// / 2. They sum to one exactly, are (0, 1, 0, 0) at t = 0, so the sample at a pixel centre
/// is that pixel, and reproduce quadratics. Against bilinear interpolation's triangle an edge
/// keeps its width: on issue #21's 56 outline pairs the middle frame's grey band was 10-30 %
/// narrower (docs/bench/warp_quality_outlines.txt).
const CUBIC_WEIGHTS: [[i32; 4]; 256] = {
    let mut table = [[0i32; 4]; 256];
    let mut k = 0;
    while k < 256 {
        // In units of 1/256³ of t³: the numerators over 2 · 256³, scaled by 1024 = 2¹⁰,
        // are divided by 2¹⁵ with rounding to nearest.
        let (k1, t1) = (k as i64, 256i64);
        let (k2, k3, t2) = (k1 * k1, k1 * k1 * k1, t1 * t1);
        let w0 = rounded_weight(-k3 + 2 * k2 * t1 - k1 * t2);
        let w2 = rounded_weight(-3 * k3 + 4 * k2 * t1 + k1 * t2);
        let w3 = rounded_weight(k3 - k2 * t1);
        table[k] = [w0, WEIGHT_ONE - w0 - w2 - w3, w2, w3];
        k += 1;
    }
    table
};

/// n / 2¹⁵ rounded to the nearest integer (for [`CUBIC_WEIGHTS`]).
const fn rounded_weight(n: i64) -> i32 {
    (n + (1 << 14)).div_euclid(1 << 15) as i32
}

/// The sampler's weights are fixed-point, in 1/1024: a channel's sum over 16 taps stays below
/// 2³¹ (|Σ w| ≤ 1.25 · 1024 per direction, 255 · 1.25² · 1024² ≈ 4.2e8).
const WEIGHT_ONE: i32 = 1024;

/// A premultiplied RGBA image as one `u32` a pixel (bytes R, G, B, A in memory order), copied
/// once so that each tap of the sampler is one load.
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

    /// The colour at source position (x, y) pixels, Catmull-Rom between pixel centres
    /// ([`CUBIC_WEIGHTS`], the border pixels repeated past the edge; exact at the centres: the
    /// position is rounded to 1/65536 px first, the weights taken at 1/256 px); transparent
    /// outside the image's rectangle.
    /// The overshoot of the cubic next to an edge is clamped, each colour channel to [0, α]
    /// (premultiplied), α to [0, 255].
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
        let (fx, fy) = (((u >> 8) & 255) as usize, ((v >> 8) & 255) as usize);
        // At a pixel centre the weights are (0, 1, 0, 0) both ways: the pixel itself, as the
        // cubic would give bit for bit (and x0, y0 lie on the image, u and v being ≥ 0 there).
        // The identity beyond the fall-off samples only there.
        if fx == 0 && fy == 0 {
            return self.pixels[(y0 * self.width + x0) as usize];
        }
        let last = (self.width - 1, self.height - 1);
        // Clamped to the image, so every tap is one of its pixels.
        let mut taps = [0u32; 16];
        for (j, row) in taps.chunks_exact_mut(4).enumerate() {
            let yy = (y0 - 1 + j as i32).clamp(0, last.1);
            for (i, tap) in row.iter_mut().enumerate() {
                let xx = (x0 - 1 + i as i32).clamp(0, last.0);
                *tap = self.pixels[(yy * self.width + xx) as usize];
            }
        }
        // A flat neighbourhood (most of a picture's background) is its own sample.
        if taps.iter().all(|&t| t == taps[0]) {
            return taps[0];
        }
        let (wx, wy) = (CUBIC_WEIGHTS[fx], CUBIC_WEIGHTS[fy]);
        let mut acc = [0i32; 4];
        for (row, &w) in taps.chunks_exact(4).zip(&wy) {
            let mut across = [0i32; 4];
            for (&tap, &k) in row.iter().zip(&wx) {
                for (sum, c) in across.iter_mut().zip(tap.to_le_bytes()) {
                    *sum += k * c as i32;
                }
            }
            for (sum, c) in acc.iter_mut().zip(across) {
                *sum += w * c;
            }
        }
        // Rounded to the nearest level: + ½ of the scale 1024² before the shift.
        let level = |c: i32| (c + (1 << 19)) >> 20;
        let alpha = level(acc[3]).clamp(0, 255);
        let channel = |c: i32| level(c).clamp(0, alpha) as u8;
        u32::from_le_bytes([
            channel(acc[0]),
            channel(acc[1]),
            channel(acc[2]),
            alpha as u8,
        ])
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
    /// The object's own outline in image A, about A's nodes (the traced outline,
    /// [`crate::contour::Traced::outline`]), pixels: A is mapped from it instead of the chords
    /// between the nodes, so the object's edge between them lines up too (`seam`).
    pub a_outline: Option<&'a [Point]>,
    /// The target image.
    pub b: PixmapRef<'a>,
    /// The morph's final shape: A's nodes where the morph took them on B, pixels.
    pub b_nodes: &'a [Point],
    /// The target's own contour, pixels (its nodes, or the object's outline about them):
    /// the outline image B is mapped from wherever the final shape goes once round it
    /// (`seam`, module documentation).
    pub b_contour: &'a [Point],
}

/// One image, the polygon it is mapped from, and the fall-off length of its map.
struct Side {
    image: Image,
    /// The source polygon, in the order of the frame's outline.
    source: Vec<Point>,
    /// Which source pixels lie inside the source polygon, row-major over the image.
    inside: Vec<bool>,
    /// L in pixels.
    falloff: f64,
    /// The source polygon's centroid, pixels.
    centroid: (f32, f32),
    /// Per source pixel, the index of the nearest pixel wholly inside the source polygon
    /// ([`nearest_seed`]).
    nearest_inside: Vec<u32>,
    /// Per source pixel, the index of the nearest pixel wholly outside the source polygon
    /// ([`nearest_seed`]).
    nearest_outside: Vec<u32>,
    /// The source polygon's anti-aliased coverage of each source pixel, 0-255 in every channel
    /// (opaque), sampled as the image is ([`Side::shade`]).
    coverage: Image,
    /// Per source pixel, whether the coverage changes within 2 pixels of it (or the image's
    /// border does): elsewhere the sampled coverage is the pixel's own, the sampler's taps
    /// all lying within 2 pixels.
    coverage_varies: Vec<bool>,
}

/// Per pixel of a `width` × `height` row-major grid of `levels`, whether a level different
/// from its own, or the grid's border, lies within 2 pixels in both directions (the 5 × 5
/// square around it).
fn varies_nearby(levels: &[u8], width: usize, height: usize) -> Vec<bool> {
    let at = |x: usize, y: usize| levels[y * width + x];
    let mut step = vec![false; levels.len()];
    for y in 0..height {
        for x in 0..width {
            let i = y * width + x;
            let border = x < 2 || y < 2 || x + 2 >= width || y + 2 >= height;
            if border {
                step[i] = true;
            }
            if x + 1 < width && at(x, y) != at(x + 1, y) {
                step[i] = true;
                step[i + 1] = true;
            }
            if y + 1 < height && at(x, y) != at(x, y + 1) {
                step[i] = true;
                step[i + width] = true;
            }
        }
    }
    // Grown by 2 pixels each way, along the rows and then along the columns.
    let mut rows = step.clone();
    for y in 0..height {
        for x in (0..width).filter(|&x| step[y * width + x]) {
            for xx in x.saturating_sub(2)..(x + 3).min(width) {
                rows[y * width + xx] = true;
            }
        }
    }
    let mut out = rows.clone();
    for y in 0..height {
        for x in (0..width).filter(|&x| rows[y * width + x]) {
            for yy in y.saturating_sub(2)..(y + 3).min(height) {
                out[yy * width + x] = true;
            }
        }
    }
    out
}

/// `seeds` when any pixel is one, else `fallback()`'s.
fn seeds_or(seeds: Vec<bool>, fallback: impl FnOnce() -> Vec<bool>) -> Vec<bool> {
    if seeds.contains(&true) {
        seeds
    } else {
        fallback()
    }
}

/// For every pixel of a `width` × `height` mask (row-major), the index of the nearest pixel
/// where `seeds` holds (the pixels wholly inside a source polygon, or wholly outside it), by a
/// breadth-first sweep from all of them at once over the 8-neighbourhood, each pixel taking
/// the nearer (Euclidean) of its neighbours' seeds: within a pixel or so of the exact nearest
/// (dead reckoning, Grevera 2004), in O(pixels). Every index is itself when no pixel is a
/// seed.
fn nearest_seed(seeds: &[bool], width: usize, height: usize) -> Vec<u32> {
    let n = width * height;
    let mut seed: Vec<u32> = (0..n as u32).collect();
    let mut reached: Vec<bool> = seeds.to_vec();
    let mut queue: std::collections::VecDeque<usize> = (0..n).filter(|&i| seeds[i]).collect();
    let d2 = |a: usize, b: usize| {
        let (dx, dy) = (
            (a % width) as i64 - (b % width) as i64,
            (a / width) as i64 - (b / width) as i64,
        );
        dx * dx + dy * dy
    };
    while let Some(i) = queue.pop_front() {
        let (x, y) = ((i % width) as i64, (i / width) as i64);
        for (dx, dy) in [
            (-1, -1),
            (0, -1),
            (1, -1),
            (-1, 0),
            (1, 0),
            (-1, 1),
            (0, 1),
            (1, 1),
        ] {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx >= width as i64 || ny >= height as i64 {
                continue;
            }
            let j = ny as usize * width + nx as usize;
            let s = seed[i] as usize;
            if !reached[j] {
                reached[j] = true;
                seed[j] = s as u32;
                queue.push_back(j);
            } else if !seeds[j] && d2(j, s) < d2(j, seed[j] as usize) {
                seed[j] = s as u32;
            }
        }
    }
    seed
}

impl Side {
    fn new(image: &PixmapRef, source: Vec<Point>, falloff: f64) -> Result<Side, WarpError> {
        let (w, h) = (image.width(), image.height());
        let mask = score::filled_polygon(&source, w, h)?;
        let levels: Vec<u8> = mask.data().chunks_exact(4).map(|c| c[0]).collect();
        let inside: Vec<bool> = levels.iter().map(|&c| c > 127).collect();
        // The repair's pixels are taken wholly inside the polygon, off its anti-aliased edge
        // (whose pixels mix the object with the background), unless none is; the shading's
        // background pixels wholly outside it, unless none is.
        let at_level = |level: u8| levels.iter().map(|&c| c == level).collect::<Vec<bool>>();
        let deep = seeds_or(at_level(255), || inside.clone());
        let clear = seeds_or(at_level(0), || inside.iter().map(|&i| !i).collect());
        let (wu, hu) = (w as usize, h as usize);
        Ok(Side {
            image: Image::new(image),
            nearest_inside: nearest_seed(&deep, wu, hu),
            nearest_outside: nearest_seed(&clear, wu, hu),
            coverage: Image::new(&mask.as_ref()),
            coverage_varies: varies_nearby(&levels, wu, hu),
            inside,
            falloff: falloff * Normalization::of(&source).scale,
            centroid: {
                let c = crate::geometry::centroid(&source);
                (c.x as f32, c.y as f32)
            },
            source,
        })
    }

    /// Whether source position `q` (pixels) lies inside the source polygon.
    fn covers(&self, q: (f32, f32)) -> bool {
        let (x, y) = (q.0.floor(), q.1.floor());
        if x < 0.0 || y < 0.0 || x >= self.image.width as f32 || y >= self.image.height as f32 {
            return false;
        }
        self.inside[y as usize * self.image.width as usize + x as usize]
    }

    /// This image's backward map from the frame's outline `frame` (the source polygon's
    /// length and order) at every pixel, with its leaks repaired (module documentation);
    /// `cover` is the outline's anti-aliased coverage of each frame pixel ([`outline_cover`]).
    fn map(
        &self,
        frame: &[Point],
        cover: &[u8],
        width: usize,
        height: usize,
        grid: u32,
    ) -> PixelMap {
        let size = (width as f64, height as f64);
        let map = MeanValueMap::new(frame, &self.source, self.falloff, size);
        let mut pixels = PixelMap::new(&map, frame, width, height, grid.clamp(1, 256) as usize);
        // The outline's pixels: wholly outside (level 0) and wholly inside (255); the
        // anti-aliased edge between is left to the map, exact there.
        let outside = |i: usize| cover.get(i) == Some(&0);
        let inside_outline = |i: usize| cover.get(i) == Some(&255);
        let (iw, ih) = (self.image.width as f32, self.image.height as f32);
        for (i, q) in pixels.at.iter_mut().enumerate() {
            let (x, y) = ((i % width) as f32 + 0.5, (i / width) as f32 + 0.5);
            // A pixel whose source falls off the image shows the nearest pixel of the image's
            // edge: within the image's own rectangle that is a repair (the motion outran the
            // fade at the border); beyond it (the other image is larger, and the frame takes
            // the larger size) the image's border is so extended over the frame, instead of
            // showing a blank canvas that the cross-dissolve would turn grey.
            if q.0 < 0.5 || q.1 < 0.5 || q.0 > iw - 0.5 || q.1 > ih - 0.5 {
                *q = (q.0.clamp(0.5, iw - 0.5), q.1.clamp(0.5, ih - 0.5));
                if x < iw && y < ih {
                    pixels.repaired += 1;
                } else {
                    pixels.extended[i] = true;
                }
            }
            let out_of_outline = outside(i);
            if !out_of_outline && !self.covers(*q) && inside_outline(i) {
                // A pixel well inside the outline that would show the outside of the source
                // (the mean-value map is not one-to-one in a deep pocket): it shows the
                // nearest pixel inside the source instead. (Drawing it towards the source's
                // centroid fails where that lies outside, as in a C.)
                let w = self.image.width as usize;
                let at = q.1 as usize * w + q.0 as usize;
                if let Some(&k) = self.nearest_inside.get(at) {
                    let k = k as usize;
                    if self.inside[k] {
                        *q = ((k % w) as f32 + 0.5, (k / w) as f32 + 0.5);
                        pixels.repaired += 1;
                    }
                }
                continue;
            }
            if !out_of_outline || !self.covers(*q) {
                continue;
            }
            // A pixel outside the outline that would show the inside of the source: the map
            // is drawn back towards the identity until it shows the outside, or, where the
            // identity is inside too, pushed out from the source's centroid past its outline.
            let p = (x, y);
            *q = if self.covers(p) {
                let (c, q0) = (self.centroid, *q);
                let out = (q0.0 - c.0, q0.1 - c.1);
                (1..=64)
                    .map(|k| k as f32 / 32.0)
                    .map(|s| (q0.0 + s * out.0, q0.1 + s * out.1))
                    .find(|&r| !self.covers(r))
                    .unwrap_or(q0)
            } else {
                let (mut lo, mut hi) = (0.0f32, 1.0f32);
                for _ in 0..8 {
                    let mid = 0.5 * (lo + hi);
                    let r = (p.0 + mid * (q.0 - p.0), p.1 + mid * (q.1 - p.1));
                    if self.covers(r) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                (p.0 + lo * (q.0 - p.0), p.1 + lo * (q.1 - p.1))
            };
            pixels.repaired += 1;
        }
        pixels
    }

    /// The colour this image shows at a frame pixel whose source is `q` and which the frame's
    /// outline covers by `cover` (0-255): the source sampled at q, its edge moved from the
    /// source polygon's coverage there, m, to the outline's (module documentation):
    /// I(q) + (cover − m)/255 · (O − G), with O and G the nearest source pixels wholly
    /// inside and wholly outside the source polygon. Where cover = m, as everywhere when the
    /// outline is the source polygon and the map the identity, that is I(q) itself.
    #[inline]
    fn shade(&self, q: (f32, f32), cover: u8) -> u32 {
        let c = self.image.sample(q);
        let (w, h) = (self.image.width, self.image.height);
        let x = (q.0.floor() as i32).clamp(0, w - 1);
        let y = (q.1.floor() as i32).clamp(0, h - 1);
        let at = (y * w + x) as usize;
        // Away from the polygon's edge and the image's border the sampled coverage is the
        // pixel's own (every tap the same level), without the sixteen taps.
        let m = if self.coverage_varies[at] {
            self.coverage.sample(q) & 0xFF
        } else {
            self.coverage.pixels[at] & 0xFF
        } as i32;
        let d = i32::from(cover) - m;
        if d == 0 {
            return c;
        }
        let object = self.image.pixels[self.nearest_inside[at] as usize].to_le_bytes();
        let ground = self.image.pixels[self.nearest_outside[at] as usize].to_le_bytes();
        let base = c.to_le_bytes();
        // Rounded to the nearest level (d · Δ / 255 in i32: |d · Δ| ≤ 255²).
        let moved = |k: usize| {
            let v = d * (i32::from(object[k]) - i32::from(ground[k]));
            i32::from(base[k]) + (v + v.signum() * 127) / 255
        };
        let alpha = moved(3).clamp(0, 255);
        let channel = |k: usize| moved(k).clamp(0, alpha) as u8;
        u32::from_le_bytes([channel(0), channel(1), channel(2), alpha as u8])
    }
}

/// The anti-aliased coverage (0-255) of each pixel of a `width` × `height` frame by the
/// outline `frame`, row-major: the level of the outline filled white on black.
fn outline_cover(frame: &[Point], width: u32, height: u32) -> Result<Vec<u8>, WarpError> {
    Ok(score::filled_polygon(frame, width, height)?
        .data()
        .chunks_exact(4)
        .map(|c| c[0])
        .collect())
}

/// The frame's outline at each step: the step's shape, with A's and B's contour points
/// inserted on its edges ([`seam`]), carried from A's contour by (1 − t)³ of the gap between
/// them and onto B's by t³. B's gap is what the morph left when it stopped (within its
/// approach criterion) and the arcs of B between the final shape's nodes, A's the arcs of A's
/// outline between its nodes; the cubes keep the outline on the morph's own in-betweens (an
/// eighth of each gap at t = ½) and close the gaps at the ends, so the first frame is A and
/// the last is B.
struct Outline {
    joint: Joint,
    /// Per vertex of the refined outline: A's contour point minus A's refined shape's.
    rest_a: Vec<Point>,
    /// Per vertex of the refined outline: B's contour point minus the final shape's.
    rest_b: Vec<Point>,
}

impl Outline {
    fn at(&self, nodes: &[Point], t: f64) -> Vec<Point> {
        let (ta, tb) = ((1.0 - t).powi(3), t * t * t);
        self.joint
            .refine(nodes)
            .into_iter()
            .zip(self.rest_a.iter().zip(&self.rest_b))
            .map(|(p, (ra, rb))| p + *ra * ta + *rb * tb)
            .collect()
    }
}

/// How far a shape's node may lie off the outline given with its image for the outline to be
/// taken ([`MorphResult::image_morph_along`]), as a share of the mean distance between
/// neighbouring nodes: the smoothing of a traced outline moves the nodes by a fraction of
/// that, a user's drag of a node usually by more.
pub const ON_OUTLINE: f64 = 0.5;

/// Warped, cross-dissolved frames of a morph: image A and image B both mapped onto each
/// intermediate outline, blended by t. Holds its own copy of both images.
pub struct ImageMorph {
    a: Side,
    b: Side,
    outline: Outline,
    options: WarpOptions,
    /// The node count of the morph's shapes.
    nodes: usize,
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
        let n = images.a_nodes.len();
        if images.b_nodes.len() != n {
            return Err(WarpError::Length {
                expected: n,
                got: images.b_nodes.len(),
            });
        }
        for points in [images.a_nodes, images.b_nodes, images.b_contour] {
            if points.len() < 3 {
                return Err(WarpError::Nodes(points.len()));
            }
            if points.iter().any(|p| !p.is_finite()) {
                return Err(WarpError::NonFinite("contour nodes"));
            }
        }
        let a_seam = images
            .a_outline
            .filter(|outline| outline.len() >= 3 && outline.iter().all(|p| p.is_finite()))
            .and_then(|outline| Seam::new(images.a_nodes, outline))
            .unwrap_or_else(|| Seam::chords(images.a_nodes));
        let b_seam = Seam::new(images.b_nodes, images.b_contour)
            .unwrap_or_else(|| Seam::chords(images.b_nodes));
        let joint = Joint::new(&a_seam, &b_seam);
        let gap = |source: &[Point], nodes: &[Point]| -> Vec<Point> {
            source
                .iter()
                .zip(joint.refine(nodes))
                .map(|(x, p)| *x - p)
                .collect()
        };
        let (rest_a, rest_b) = (gap(&joint.a, images.a_nodes), gap(&joint.b, images.b_nodes));
        Ok(ImageMorph {
            a: Side::new(&images.a, joint.a.clone(), options.falloff)?,
            b: Side::new(&images.b, joint.b.clone(), options.falloff)?,
            outline: Outline {
                joint,
                rest_a,
                rest_b,
            },
            options,
            nodes: n,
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
        if nodes.len() != self.nodes {
            return Err(WarpError::Length {
                expected: self.nodes,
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
        let outline = self.outline.at(nodes, t.clamp(0.0, 1.0));
        let cover = outline_cover(&outline, w, h)?;
        let ma = (share < 256).then(|| self.a.map(&outline, &cover, wu, hu, grid));
        let mb = (share > 0).then(|| self.b.map(&outline, &cover, wu, hu, grid));
        let bg = self.options.background;
        for (i, px) in out.data_mut().chunks_exact_mut(4).enumerate() {
            let ca = ma.as_ref().map_or(0, |m| self.a.shade(m.at[i], cover[i]));
            let cb = mb.as_ref().map_or(0, |m| self.b.shade(m.at[i], cover[i]));
            let c = match share {
                0 => ca,
                256 => cb,
                f => lerp_pixel(ca, cb, f),
            };
            px.copy_from_slice(&over(c, bg));
        }
        Ok(out)
    }

    /// The frame pixels of [`ImageMorph::frame`]`(nodes, t)`, summed over both images' maps,
    /// where the map's Jacobian is not positive or a leak was repaired (module documentation):
    /// 0 when neither map folds.
    pub fn folds(&self, nodes: &[Point], t: f64) -> Result<usize, WarpError> {
        if !t.is_finite() {
            return Err(WarpError::NonFinite("t"));
        }
        self.check(nodes)?;
        let (w, h) = self.size();
        let grid = self.options.grid;
        let outline = self.outline.at(nodes, t.clamp(0.0, 1.0));
        let cover = outline_cover(&outline, w, h)?;
        Ok([&self.a, &self.b]
            .iter()
            .map(|side| {
                let map = side.map(&outline, &cover, w as usize, h as usize, grid);
                map.folds() + map.repaired
            })
            .sum())
    }
}

/// The image morph of a morph's result (method.md §9).
impl MorphResult {
    /// The image morph of this result: image `a` mapped from shape A onto each step, image `b`
    /// from the last step onto it (method.md §9).
    pub fn image_morph(
        &self,
        a: PixmapRef<'_>,
        b: PixmapRef<'_>,
        options: WarpOptions,
    ) -> Result<ImageMorph, Error> {
        self.image_morph_along(a, None, b, None, options)
    }

    /// [`MorphResult::image_morph`] with each object's outline in its image, about its
    /// shape's nodes (the traced outline, [`crate::contour::Traced::outline`], pixels): both
    /// images are then mapped from their objects' own edges, not only the chords between the
    /// nodes (method.md §9). An outline that some node of its shape is farther from than
    /// [`ON_OUTLINE`] of the mean distance between neighbouring nodes (the nodes were edited,
    /// or the outline is another shape's) is passed over.
    pub fn image_morph_along(
        &self,
        a: PixmapRef<'_>,
        a_outline: Option<&[Point]>,
        b: PixmapRef<'_>,
        b_outline: Option<&[Point]>,
        options: WarpOptions,
    ) -> Result<ImageMorph, Error> {
        let last = self.steps.last().ok_or(RenderError::NoSteps)?;
        fn through<'o>(outline: Option<&'o [Point]>, shape: &Shape) -> Option<&'o [Point]> {
            let spacing = shape.mean_spacing();
            outline.filter(|o| {
                o.len() >= 3
                    && shape.nodes.iter().all(|&p| {
                        crate::geometry::distance_to_polyline(p, o, true) <= ON_OUTLINE * spacing
                    })
            })
        }
        let images = MorphImages {
            a,
            a_nodes: &self.a.nodes,
            a_outline: through(a_outline, &self.a),
            b,
            b_nodes: &last.nodes,
            b_contour: through(b_outline, &self.b).unwrap_or(&self.b.nodes),
        };
        Ok(ImageMorph::new(images, options)?)
    }

    /// Step `step` of the image morph `images` (from [`MorphResult::image_morph`]): images A
    /// and B both mapped onto the step's shape, cross-dissolved at
    /// t = step / (steps − 1) (method.md §9).
    pub fn warped_frame(&self, images: &ImageMorph, step: usize) -> Result<Pixmap, Error> {
        let count = self.steps.len();
        let s = self
            .steps
            .get(step)
            .ok_or(RenderError::StepOutOfRange { step, count })?;
        let t = step as f64 / (count - 1).max(1) as f64;
        Ok(images.frame(&s.nodes, t)?)
    }
}

#[cfg(test)]
mod tests {
    use super::score::{filled_polygon, mean_level_difference, score, FrameScore};
    use super::*;
    use crate::examples::{ellipse, flower, polar, rounded_square};
    use crate::morph::{morph, MorphConfig};
    use crate::Shape;
    use tiny_skia::{Color, FillRule, Paint, PathBuilder, PremultipliedColorU8, Transform};

    /// A grey picture `w` × 1 of the given levels, opaque.
    fn row_image(levels: &[u8]) -> Image {
        let mut p = Pixmap::new(levels.len() as u32, 1).unwrap();
        for (px, &l) in p.pixels_mut().iter_mut().zip(levels) {
            *px = PremultipliedColorU8::from_rgba(l, l, l, 255).unwrap();
        }
        Image::new(&p.as_ref())
    }

    fn red(c: u32) -> f64 {
        f64::from(c.to_le_bytes()[0])
    }

    #[test]
    fn the_cubic_sampler_is_exact_at_centres_reproduces_a_quadratic_and_keeps_an_edge_sharp() {
        // Its weights: one in sum at every fraction, and the centre tap alone at t = 0.
        assert!(CUBIC_WEIGHTS
            .iter()
            .all(|w| w.iter().sum::<i32>() == WEIGHT_ONE));
        assert_eq!(CUBIC_WEIGHTS[0], [0, WEIGHT_ONE, 0, 0]);
        // A quadratic ramp q(x) = 20 + 0.5 (x − ½)² over pixel centres x = i + ½, sampled
        // between them: Keys' cubic is exact on quadratics; the weights in 1/1024 and the
        // position in 1/256 px leave at most half a level besides the final rounding.
        let q = |x: f64| 20.0 + 0.5 * (x - 0.5).powi(2);
        let levels: Vec<u8> = (0..16).map(|i| q(i as f64 + 0.5).round() as u8).collect();
        let ramp = row_image(&levels);
        for (i, &level) in levels.iter().enumerate() {
            assert_eq!(red(ramp.sample((i as f32 + 0.5, 0.5))), f64::from(level));
        }
        for x in [2.6f32, 5.0, 7.3, 9.85, 12.125] {
            let got = red(ramp.sample((x, 0.5)));
            assert!(
                (got - q(f64::from(x))).abs() <= 1.0,
                "{x}: {got} vs {}",
                q(f64::from(x))
            );
        }
        // A step from 0 to 255 between pixels 3 and 4 (the edge at x = 4): half-way at the
        // edge, no level outside [0, 255] (the overshoot clamped), and a quarter pixel from
        // the edge 52 and 203 where bilinear interpolation gives 64 and 191.
        let step = row_image(&[0, 0, 0, 0, 255, 255, 255, 255]);
        assert!((red(step.sample((4.0, 0.5))) - 127.5).abs() <= 1.0);
        let (near_dark, near_light) =
            (red(step.sample((3.75, 0.5))), red(step.sample((4.25, 0.5))));
        assert!((near_dark - 52.0).abs() <= 1.0 && (near_light - 203.0).abs() <= 1.0);
        for k in 0..=64 {
            let c = step.sample((2.5 + k as f32 / 16.0, 0.5)).to_le_bytes();
            assert!(c[0] <= c[3] && c[3] == 255, "{k}: {c:?}");
        }
        // Outside the picture's rectangle: transparent.
        assert_eq!(step.sample((-1.0, 0.5)), 0);
    }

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
            a_outline: None,
            b: b.as_ref(),
            b_nodes: bn,
            b_contour: bn,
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
        assert_eq!(morph.folds(&nodes, 0.5).unwrap(), 0);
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
        let inside = MeanValueMap::new(&moved, &nodes, 0.0, (w as f64, h as f64));
        // The fall-off: L = max(½ · 30, 2 |shift|) = 27.8 px from the moved contour (a
        // 40-gon within 0.1 px of its circle, so 1 px of margin).
        let centre = Point::new(82.0, 63.0);
        let reach = 30.0 + 2.0 * shift.norm() + 1.0;
        let (mut shifted, mut kept, mut faded) = (0, 0, 0);
        for y in 0..h {
            for x in 0..w {
                let p = Point::new(x as f64 + 0.5, y as f64 + 0.5);
                if inside.region(p) == Region::Inside {
                    // λ reproduce linear functions: inside, ψ is p − shift exactly.
                    let (sx, sy) = ((x as i64 - 12) as u32, (y as i64 + 7) as u32);
                    assert!(same_rgb(&out, &img, x, y, sx, sy), "inside ({x}, {y})");
                    shifted += 1;
                } else if p.distance(centre) > reach {
                    assert!(same_rgb(&out, &img, x, y, x, y), "outside ({x}, {y})");
                    kept += 1;
                } else {
                    // In the ring every edge carries p by the shift, faded (ring.rs): ψ moves
                    // p by at most the shift, straight along it.
                    faded += 1;
                }
            }
        }
        // π 30² ≈ 2800 pixels inside, π (58.8² − 30²) ≈ 8000 in the ring, the rest beyond.
        assert!(shifted > 2700 && faded < 8300, "{shifted} {faded}");
        assert_eq!(shifted + kept + faded, 32000);
        assert_eq!(morph.folds(&moved, 0.0).unwrap(), 0);
    }

    #[test]
    fn a_smaller_image_is_extended_by_its_border_over_the_larger_frame() {
        // A is 120 × 90, B 200 × 160: the frame is B's size. Beyond A's rectangle A's side
        // shows A's nearest border pixel (a blank canvas there dissolved into B's picture
        // made a grey band across the in-betweens).
        let a_img = picture(120, 90, Point::new(60.0, 45.0), 20.0);
        let b_img = picture(200, 160, Point::new(100.0, 80.0), 25.0);
        let an = ellipse(Point::new(60.0, 45.0), 20.0, 20.0, 0.0, 32);
        let bn = ellipse(Point::new(100.0, 80.0), 25.0, 25.0, 0.0, 32);
        let morph = image_morph(&a_img, &an, &b_img, &bn);
        assert_eq!(morph.size(), (200, 160));
        let first = morph.frame(&an, 0.0).unwrap();
        // Far from both shapes (the fall-off reaches 2 × 40 px from the contours), below and
        // right of A's rectangle: A's corner pixel (119, 89), and A's bottom row below it.
        assert!(same_rgb(&first, &a_img, 195, 155, 119, 89));
        assert!(same_rgb(&first, &a_img, 10, 150, 10, 89));
        assert!(same_rgb(&first, &a_img, 190, 10, 119, 10));
        // The same as giving A at B's size, its border pixels repeated: every frame alike, and
        // no more folds (the padded picture counts its own border's repairs too).
        let mut padded = Pixmap::new(200, 160).unwrap();
        for (i, px) in padded.pixels_mut().iter_mut().enumerate() {
            let (x, y) = ((i % 200).min(119) as u32, (i / 200).min(89) as u32);
            *px = a_img.pixel(x, y).unwrap();
        }
        let same = image_morph(&padded, &an, &b_img, &bn);
        let mid: Vec<Point> = an.iter().zip(&bn).map(|(&p, &q)| p.lerp(q, 0.5)).collect();
        for (nodes, t) in [(&an, 0.0), (&mid, 0.5)] {
            assert_eq!(
                morph.frame(nodes, t).unwrap().data(),
                same.frame(nodes, t).unwrap().data()
            );
            let (folds, padded_folds) = (
                morph.folds(nodes, t).unwrap(),
                same.folds(nodes, t).unwrap(),
            );
            assert!(folds <= padded_folds, "{folds} > {padded_folds}");
        }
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
        let folds = morph.folds(&nodes, 0.5).unwrap();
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
                a_outline: None,
                b: img.as_ref(),
                b_nodes: nodes,
                b_contour: nodes,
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

    /// A morph of two shapes with the defaults, and its image morph of the two shapes filled
    /// white on black at 512×512.
    struct Morphed {
        result: MorphResult,
        images: ImageMorph,
        ia: Pixmap,
        ib: Pixmap,
    }

    impl Morphed {
        fn of(a: &Shape, b: &Shape) -> Morphed {
            let ia = filled_polygon(&a.nodes, 512, 512).unwrap();
            let ib = filled_polygon(&b.nodes, 512, 512).unwrap();
            let result = morph(a, b, None, &MorphConfig::default()).unwrap();
            let images = result
                .image_morph(ia.as_ref(), ib.as_ref(), WarpOptions::default())
                .unwrap();
            Morphed {
                result,
                images,
                ia,
                ib,
            }
        }

        /// The score of the middle step's frame ([`score`]).
        fn middle(&self) -> FrameScore {
            let mid = self.result.steps.len() / 2;
            let frame = self.result.warped_frame(&self.images, mid).unwrap();
            score(&frame, &self.ia, &self.ib, &self.result.steps[mid].nodes).unwrap()
        }
    }

    /// The pairs of issue #21 in a 256×256 frame: white objects on black.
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
    fn the_in_between_lines_up_with_both_images_and_the_ends_are_exact() {
        for (name, a, b) in generated_pairs() {
            // At 512×512, the size of the measures: the anti-aliased edge alone is
            // ~0.7 % of these objects' areas there (twice that at 256×256).
            let twice = |v: Vec<Point>| Shape::new(v.into_iter().map(|p| p * 2.0).collect());
            let morphed = Morphed::of(&twice(a).unwrap(), &twice(b).unwrap());
            let count = morphed.result.steps.len();
            assert!(count > 2, "{name}: {count} steps");
            let s = morphed.middle();
            println!("{name}: {s:?}");
            let (result, images, ia, ib) =
                (&morphed.result, &morphed.images, &morphed.ia, &morphed.ib);
            // The targets of issue #21: the two objects cover the same outline (grey only on
            // the anti-aliased edge, ~1 % of the area here), the frame's object is the
            // in-between's, and nothing of either object shows far from them.
            assert!(
                s.grey <= 0.02 && s.iou >= 0.97 && s.far <= 0.005,
                "{name}: {s:?}"
            );
            let first = result.warped_frame(images, 0).unwrap();
            let last = result.warped_frame(images, count - 1).unwrap();
            // The first and last maps are the identity (previous test): only the 8-bit
            // rounding of the dissolve could differ, and t is exactly 0 and 1 there.
            assert!(mean_level_difference(&first, ia) <= 2.0, "{name}");
            assert!(mean_level_difference(&last, ib) <= 2.0, "{name}");
        }
    }

    /// The different-object survey's outline `name` (60 nodes), 1.2 times its size about the
    /// middle of a 512 × 512 picture, as warp_quality's `outlines` places it.
    fn placed(name: &str) -> Shape {
        let shapes = crate::synth::outlines(60);
        let (_, s) = shapes.iter().find(|(n, _)| *n == name).unwrap();
        let c = Point::new(200.0, 200.0);
        Shape::new(
            s.nodes
                .iter()
                .map(|&p| Point::new(256.0, 256.0) + (p - c) * 1.2)
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn a_deep_pocket_shows_the_object_not_the_background() {
        // A blob into the block letter C: half-way the outline is a fat C whose middle the
        // mean-value map of the thin C sends into the C's mouth, outside it, and the C's
        // centroid lies in the mouth too. Measured before the nearest-inside repair: IoU
        // 0.706, grey 31.8 %; after: 0.996, 1.62 %.
        let s = Morphed::of(&placed("blob"), &placed("C")).middle();
        // Issue #21's targets, as in the test above.
        assert!(s.grey <= 0.02 && s.iou >= 0.97 && s.far <= 0.005, "{s:?}");
    }

    #[test]
    fn both_objects_take_the_outline_s_own_edge() {
        // Where the maps stretch an object's anti-aliased edge (the star's points into the C,
        // the C's mouth into the star) the resampled edge was wider than the outline's own
        // raster: the middle frames' grey was 2.6 and 2.8 % of the area, the in-between
        // polygon's own 1.6 and 1.8 %. With the edge moved to the outline's coverage, a white
        // on black frame is that coverage itself, but for rounding.
        for (from, to) in [("star", "C"), ("C", "star")] {
            let m = Morphed::of(&placed(from), &placed(to));
            let mid = m.result.steps.len() / 2;
            let t = mid as f64 / (m.result.steps.len() - 1) as f64;
            let frame = m.result.warped_frame(&m.images, mid).unwrap();
            let outline = m.images.outline.at(&m.result.steps[mid].nodes, t);
            let cover = outline_cover(&outline, 512, 512).unwrap();
            let levels = frame.data().chunks_exact(4).map(|c| c[0]);
            let (mut off, mut edge, mut off_edge, mut inside) = (0usize, 0usize, 0usize, 0usize);
            for (v, &c) in levels.zip(&cover) {
                let on_edge = c > 0 && c < 255;
                edge += usize::from(on_edge);
                inside += usize::from(c == 255);
                off += usize::from(v.abs_diff(c) > 16);
                off_edge += usize::from(on_edge && v.abs_diff(c) > 16);
            }
            println!("{from} to {to}: {off} pixels off the outline's coverage, {off_edge} of them on its edge of {edge}, inside {inside}");
            // Measured: 3 and 14 pixels more than 16 levels off, against 778 and 758 pixels
            // of the outline's edge; 1208 and 1149 before the correction (a band about as
            // long as the edge and one and a half pixels wide). Since the alignment balances
            // what it leaves out (matching::criteria::BALANCE) the star reaches into the C's
            // mouth, and the star's map folds at the mouth's concave corners: two short
            // seams inside, 20-30 levels below white (off the edge: 93 pixels, 0.4 % of the
            // inside, star to C), while the edge itself keeps to the outline's (14 of 759).
            assert!(
                off_edge * 100 <= 3 * edge,
                "{from} to {to}: {off_edge} of {edge}"
            );
            assert!(
                (off - off_edge) * 100 <= inside,
                "{from} to {to}: {off} off, {inside} in"
            );
        }
    }

    #[test]
    fn the_objects_edges_between_the_nodes_line_up_when_their_outlines_are_given() {
        // White objects on black, each shape 8 nodes on its object's edge: A a disc, whose
        // edge bulges 4.6 px out of the chords between the nodes (1 − cos 22.5° of r = 60),
        // B a scalloped disc, r(θ) = 70 − 14 |sin 4θ|, whose edge dips 8.7 px into them.
        // Mapped from the chords, A's bulges and B's dips fall on either side of the
        // in-between octagon and dissolve into grey; mapped from the objects' own outlines
        // (as traced), both objects fill the frame's outline.
        let outline = |c: Point, r: &dyn Fn(f64) -> f64, n: usize| -> Vec<Point> {
            (0..n)
                .map(|k| {
                    let a = -std::f64::consts::TAU * k as f64 / n as f64;
                    c + Point::new(a.cos(), a.sin()) * r(a)
                })
                .collect()
        };
        let (ca, cb) = (Point::new(100.0, 110.0), Point::new(150.0, 130.0));
        let disc = |_: f64| 60.0;
        let scallops = |a: f64| 70.0 - 14.0 * (4.0 * a).sin().abs();
        let (oa, ob) = (outline(ca, &disc, 720), outline(cb, &scallops, 720));
        let (ia, ib) = (
            score::filled_polygon(&oa, 256, 256).unwrap(),
            score::filled_polygon(&ob, 256, 256).unwrap(),
        );
        let (an, bn) = (outline(ca, &disc, 8), outline(cb, &scallops, 8));
        let middle: Vec<Point> = an.iter().zip(&bn).map(|(p, q)| p.lerp(*q, 0.5)).collect();
        let morph = |outlines: bool| {
            let images = MorphImages {
                a: ia.as_ref(),
                a_nodes: &an,
                a_outline: outlines.then_some(oa.as_slice()),
                b: ib.as_ref(),
                b_nodes: &bn,
                b_contour: if outlines { &ob } else { &bn },
            };
            ImageMorph::new(images, WarpOptions::default()).unwrap()
        };
        let (along, chords) = (morph(true), morph(false));
        let own = score::score(
            &score::filled_polygon(&middle, 256, 256).unwrap(),
            &ia,
            &ib,
            &middle,
        )
        .unwrap();
        let mid = |m: &ImageMorph| {
            score::score(&m.frame(&middle, 0.5).unwrap(), &ia, &ib, &middle).unwrap()
        };
        let (s_along, s_chords) = (mid(&along), mid(&chords));
        // The frame's outline is the in-between octagon with an eighth of A's bulges and of
        // B's dips at t = ½ (module documentation): observed grey 1.56 % (the octagon's own
        // anti-aliased edge 1.62 %) and IoU 0.993 with it; from the chords 25.7 % and 0.874.
        assert!(
            s_along.grey <= own.grey + 0.005,
            "grey {} against the octagon's own {}",
            s_along.grey,
            own.grey
        );
        assert!(s_along.iou >= 0.97, "IoU {}", s_along.iou);
        assert!(
            s_chords.grey >= s_along.grey + 0.01,
            "{} {}",
            s_chords.grey,
            s_along.grey
        );
        // The ends are the images, to the rounding of the sampler.
        let first = score::mean_level_difference(&along.frame(&an, 0.0).unwrap(), &ia);
        let last = score::mean_level_difference(&along.frame(&bn, 1.0).unwrap(), &ib);
        assert!(first <= 0.05 && last <= 0.05, "{first} {last}");
    }

    #[test]
    fn the_nearest_seed_is_nearest_to_within_a_pixel() {
        // A ring-shaped mask (inside between radii 10 and 20 about (32, 32)) on 64 × 64,
        // against brute force: dead reckoning's seeds are within about a pixel of the
        // nearest (Grevera 2004), and exact on the inside itself.
        let (w, h) = (64usize, 64usize);
        let inside: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as f64 - 32.0, (i / w) as f64 - 32.0);
                (10.0..20.0).contains(&(x * x + y * y).sqrt())
            })
            .collect();
        let seeds = nearest_seed(&inside, w, h);
        let d = |a: usize, b: usize| {
            let (dx, dy) = (
                (a % w) as f64 - (b % w) as f64,
                (a / w) as f64 - (b / w) as f64,
            );
            (dx * dx + dy * dy).sqrt()
        };
        for i in 0..w * h {
            let k = seeds[i] as usize;
            assert!(inside[k], "{i}");
            if inside[i] {
                assert_eq!(k, i);
            }
            let best = (0..w * h)
                .filter(|&j| inside[j])
                .map(|j| d(i, j))
                .fold(f64::MAX, f64::min);
            assert!(d(i, k) <= best + 1.0, "{i}: {} vs {best}", d(i, k));
        }
    }
}
