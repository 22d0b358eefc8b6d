//! Image morphing through the FEM interpolation field (method.md §1, §9).
//!
//! Nodes X_i of a reference shape moved to Y_i define the displacement of every point of the
//! plane, u(X) = Σ_i h_i(X) U_i with U_i = Y_i − X_i and h(X) = A g(X) the interpolation
//! functions of Sclaroff's element (eq. 2-4, [`crate::fem::Element`]). Since A is symmetric,
//! u(X) = Σ_k g_k(X) w_k with w = A U: one Gaussian per node, and each Gaussian is negligible
//! beyond 4σ (exp(−8) ≈ 3·10⁻⁴), so only the nodes within 4σ of X are summed, found through a
//! grid of cells of side 4σ.
//!
//! **The affine part.** With σ about one node spacing (the model's default), the Gaussians
//! vanish a few spacings away from the contour, so u(X) is zero inside a large object: its
//! outline would move and its middle stay put, tearing the image. By default the field is
//! therefore split as thin-plate-spline warps do: the least-squares affine map T of the node
//! motion (Y_i ≈ T(X_i)) carries the whole plane, and the element interpolates only what T
//! leaves, φ(X) = T(X) + Σ_i h_i(X) (Y_i − T(X_i)). It still takes every node exactly to its
//! place (h_i(X_j) = δ_ij), and a pure translation, rotation or stretch of the shape moves the
//! image rigidly. [`WarpOptions::affine`] = false gives the paper's field alone.
//!
//! **Backward mapping.** Each output pixel p shows the source at the X with φ(X) = p, found by
//! Newton's method from X = T⁻¹(p) (a few iterations; method.md suggests fixed-point
//! iterations X ← p − u(X), which converge only while |∇u| < 1, so they serve as the
//! fallback where the Jacobian is singular), and by continuation where Newton alone fails. X is solved on a coarse grid of pixels
//! ([`WarpOptions::grid`], default every 8 px) and interpolated bilinearly in between; the
//! source is sampled bilinearly at X, and is transparent outside its own rectangle.
//!
//! **Images and frames.** Shapes are in their own image's pixel coordinates, and the morph
//! moves the initial nodes onto the target's coordinates, so both images share one pixel frame
//! with their top-left corners at the origin. An [`ImageMorph`] frame is as large as the larger
//! image in each direction; where an image does not reach, its share of the cross-dissolve is
//! transparent and the background shows.
//!
//! **Cross-dissolve.** frame(t) = (1 − t) · A warped to S_t + t · B warped to S_t. The target
//! side's reference shape is the morph's final shape S_T: it has the initial shape's node order
//! (so S_t's nodes have partners) and lies within the approach threshold of B's contour.

use crate::fem::{Element, FemError};
use crate::geometry::{Normalization, Point};
use crate::render::RenderError;
use nalgebra::DMatrix;
use tiny_skia::{Pixmap, PixmapRef};

/// Why an image could not be warped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WarpError {
    /// The reference shape gives no usable element (σ too large, nodes invalid).
    #[error(transparent)]
    Fem(#[from] FemError),
    /// The deformed shape has another number of nodes than the reference.
    #[error("the deformed shape has {got} nodes, the reference {expected} (warp with the same nodes in the same order)")]
    Length {
        /// Nodes of the reference.
        expected: usize,
        /// Nodes given.
        got: usize,
    },
    /// A coordinate, σ or t that is not a finite number.
    #[error("a warp input is not a finite number: {0} (check the shapes and parameters)")]
    NonFinite(&'static str),
    /// σ not positive.
    #[error("the warp's sigma must be positive, got {0} px (give the model's sigma)")]
    Sigma(f64),
    /// The output picture cannot be allocated.
    #[error(transparent)]
    Render(#[from] RenderError),
}

/// How images are warped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WarpOptions {
    /// Spacing of the grid on which the inverse map is solved, in pixels (1 = every pixel).
    pub grid: u32,
    /// Carry the plane by the least-squares affine map of the node motion, the element
    /// interpolating the rest (see the module documentation); false = the element alone.
    pub affine: bool,
    /// Colour where no image covers the frame (opaque RGBA).
    pub background: [u8; 4],
}

impl Default for WarpOptions {
    fn default() -> WarpOptions {
        WarpOptions {
            grid: 8,
            affine: true,
            background: [255, 255, 255, 255],
        }
    }
}

/// Gaussians are summed out to this many σ.
const CUTOFF_SIGMAS: f64 = 4.0;
/// Newton stops when φ(X) is this close to p, in pixels.
const TOLERANCE_PX: f64 = 1e-3;
const MAX_ITERATIONS: usize = 12;
/// Steps of the continuation that [`Field::inverse`] falls back on.
const CONTINUATION_STAGES: usize = 4;
/// Reference nodes closer than 0.05 σ are merged into one centre of the field. Two Gaussians
/// that close differ by under 0.2 % anywhere, while G gains an eigenvalue of about
/// d²/(2σ²) ≈ 1e-3 that makes it numerically singular as d → 0: a morph's last shape can
/// bring two nodes of A within a fraction of a pixel of the same node of B.
const MERGE_SIGMAS: f64 = 0.05;

/// A 2×2 matrix and a translation: p ↦ M p + c.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Affine {
    m: [[f64; 2]; 2],
    c: Point,
}

impl Affine {
    const IDENTITY: Affine = Affine {
        m: [[1.0, 0.0], [0.0, 1.0]],
        c: Point::new(0.0, 0.0),
    };

    fn apply(&self, p: Point) -> Point {
        Point::new(
            self.m[0][0] * p.x + self.m[0][1] * p.y,
            self.m[1][0] * p.x + self.m[1][1] * p.y,
        ) + self.c
    }

    fn det(&self) -> f64 {
        self.m[0][0] * self.m[1][1] - self.m[0][1] * self.m[1][0]
    }

    fn inverse(&self) -> Affine {
        let d = self.det();
        let m = [
            [self.m[1][1] / d, -self.m[0][1] / d],
            [-self.m[1][0] / d, self.m[0][0] / d],
        ];
        let inv = Affine {
            m,
            c: Point::new(0.0, 0.0),
        };
        Affine {
            m,
            c: -inv.apply(self.c),
        }
    }

    /// The least-squares affine map taking `from` onto `to`; a translation when the fit is
    /// degenerate or would mirror or flatten the plane (det M below 1 % of |M|²), so that it
    /// can always be inverted.
    fn fit(from: &[Point], to: &[Point]) -> Affine {
        let n = from.len().max(1) as f64;
        let (cf, ct) = (
            from.iter().fold(Point::default(), |s, &p| s + p) / n,
            to.iter().fold(Point::default(), |s, &p| s + p) / n,
        );
        let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
        let mut b = [[0.0; 2]; 2];
        for (&p, &q) in from.iter().zip(to) {
            let (d, e) = (p - cf, q - ct);
            sxx += d.x * d.x;
            sxy += d.x * d.y;
            syy += d.y * d.y;
            b[0][0] += e.x * d.x;
            b[0][1] += e.x * d.y;
            b[1][0] += e.y * d.x;
            b[1][1] += e.y * d.y;
        }
        let det_s = sxx * syy - sxy * sxy;
        let translation = Affine {
            c: ct - cf,
            ..Affine::IDENTITY
        };
        if det_s <= 1e-12 * (sxx + syy).powi(2) {
            return translation;
        }
        // M = B S⁻¹ with S the scatter of `from` and B the cross-scatter.
        let si = [[syy / det_s, -sxy / det_s], [-sxy / det_s, sxx / det_s]];
        let mut m = [[0.0; 2]; 2];
        for (r, row) in m.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = b[r][0] * si[0][c] + b[r][1] * si[1][c];
            }
        }
        let fit = Affine {
            m,
            c: Point::new(0.0, 0.0),
        };
        let norm2: f64 = m.iter().flatten().map(|v| v * v).sum();
        if !fit.det().is_finite() || fit.det() <= 0.01 * norm2 {
            return translation;
        }
        Affine {
            m,
            c: ct - fit.apply(cf),
        }
    }
}

/// A reference shape's interpolation functions h(X), in pixels, ready to build fields.
#[derive(Clone, Debug)]
pub struct Interpolator {
    /// The reference nodes as given.
    nodes: Vec<Point>,
    /// For each reference node, its centre in `centres`.
    centre_of: Vec<usize>,
    /// How many reference nodes each centre stands for.
    members: Vec<usize>,
    /// The centres of the Gaussians: the reference nodes, near-coincident ones merged.
    centres: Vec<Point>,
    sigma: f64,
    coefficients: DMatrix<f64>,
    cells: CellGrid,
}

/// The nodes bucketed into square cells of side 4σ, so a point's neighbours are in the 3×3
/// cells around it.
#[derive(Clone, Debug)]
struct CellGrid {
    origin: Point,
    side: f64,
    nx: usize,
    ny: usize,
    starts: Vec<usize>,
    members: Vec<usize>,
}

impl CellGrid {
    fn new(nodes: &[Point], side: f64) -> CellGrid {
        let min = nodes.iter().fold(Point::new(f64::MAX, f64::MAX), |m, p| {
            Point::new(m.x.min(p.x), m.y.min(p.y))
        });
        let max = nodes.iter().fold(Point::new(f64::MIN, f64::MIN), |m, p| {
            Point::new(m.x.max(p.x), m.y.max(p.y))
        });
        let nx = ((max.x - min.x) / side).floor() as usize + 1;
        let ny = ((max.y - min.y) / side).floor() as usize + 1;
        let cell_of = |p: &Point| {
            let cx = (((p.x - min.x) / side) as usize).min(nx - 1);
            let cy = (((p.y - min.y) / side) as usize).min(ny - 1);
            cy * nx + cx
        };
        let mut counts = vec![0usize; nx * ny + 1];
        for p in nodes {
            counts[cell_of(p) + 1] += 1;
        }
        for i in 1..counts.len() {
            counts[i] += counts[i - 1];
        }
        let mut fill = counts.clone();
        let mut members = vec![0; nodes.len()];
        for (k, p) in nodes.iter().enumerate() {
            let c = cell_of(p);
            members[fill[c]] = k;
            fill[c] += 1;
        }
        CellGrid {
            origin: min,
            side,
            nx,
            ny,
            starts: counts,
            members,
        }
    }

    /// Calls `f` with every node index in the 3×3 cells around `x`.
    fn near(&self, x: Point, mut f: impl FnMut(usize)) {
        let fx = ((x.x - self.origin.x) / self.side).floor();
        let fy = ((x.y - self.origin.y) / self.side).floor();
        if fx < -1.0 || fy < -1.0 || fx > self.nx as f64 || fy > self.ny as f64 {
            return;
        }
        let (cx, cy) = (fx as i64, fy as i64);
        for y in (cy - 1).max(0)..=(cy + 1).min(self.ny as i64 - 1) {
            for x in (cx - 1).max(0)..=(cx + 1).min(self.nx as i64 - 1) {
                let c = y as usize * self.nx + x as usize;
                for &k in &self.members[self.starts[c]..self.starts[c + 1]] {
                    f(k);
                }
            }
        }
    }
}

impl Interpolator {
    /// The interpolation functions of the element over `nodes` (pixels) with Gaussian width
    /// `sigma` pixels: the element is built in the nodes' normalised frame (method.md §0), as
    /// [`crate::fem::Model::build`] does, so its A is the model's. Nodes closer than
    /// 0.05 σ share one Gaussian, whose displacement is their mean.
    pub fn new(nodes: &[Point], sigma: f64) -> Result<Interpolator, WarpError> {
        if !sigma.is_finite() || nodes.iter().any(|p| !p.is_finite()) {
            return Err(WarpError::NonFinite("reference nodes or sigma"));
        }
        if sigma <= 0.0 {
            return Err(WarpError::Sigma(sigma));
        }
        let (centres, centre_of, members) = merge_near(nodes, MERGE_SIGMAS * sigma);
        let frame = Normalization::of(&centres);
        let normalized: Vec<Point> = centres.iter().map(|&p| frame.to_normalized(p)).collect();
        let element = Element::new(&normalized, sigma / frame.scale)?;
        Ok(Interpolator {
            nodes: nodes.to_vec(),
            centre_of,
            members,
            cells: CellGrid::new(&centres, CUTOFF_SIGMAS * sigma),
            centres,
            sigma,
            coefficients: element.coefficients().clone(),
        })
    }

    /// The reference nodes, in pixels.
    pub fn nodes(&self) -> &[Point] {
        &self.nodes
    }

    /// σ in pixels.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The field taking the reference nodes to `deformed` (pixels, same order).
    pub fn field(&self, deformed: &[Point], affine: bool) -> Result<Field<'_>, WarpError> {
        let m = self.nodes.len();
        if deformed.len() != m {
            return Err(WarpError::Length {
                expected: m,
                got: deformed.len(),
            });
        }
        if deformed.iter().any(|p| !p.is_finite()) {
            return Err(WarpError::NonFinite("deformed nodes"));
        }
        let t = if affine {
            Affine::fit(&self.nodes, deformed)
        } else {
            Affine::IDENTITY
        };
        let centres = self.centres.len();
        let mut residual = DMatrix::zeros(centres, 2);
        for (i, (&d, &r)) in deformed.iter().zip(&self.nodes).enumerate() {
            let k = self.centre_of[i];
            let share = (d - t.apply(r)) * (1.0 / self.members[k] as f64);
            residual[(k, 0)] += share.x;
            residual[(k, 1)] += share.y;
        }
        let w = &self.coefficients * residual;
        Ok(Field {
            interpolator: self,
            affine: t,
            inverse_affine: t.inverse(),
            weights: (0..centres)
                .map(|k| Point::new(w[(k, 0)], w[(k, 1)]))
                .collect(),
        })
    }
}

/// Merges nodes within `radius` of an earlier kept node: the kept centres, each node's centre
/// and how many nodes each centre stands for.
fn merge_near(nodes: &[Point], radius: f64) -> (Vec<Point>, Vec<usize>, Vec<usize>) {
    let r2 = radius * radius;
    let mut centres: Vec<Point> = Vec::with_capacity(nodes.len());
    let mut members: Vec<usize> = Vec::with_capacity(nodes.len());
    let mut centre_of = Vec::with_capacity(nodes.len());
    for &p in nodes {
        match centres.iter().position(|&c| (p - c).norm2() < r2) {
            Some(k) => {
                members[k] += 1;
                centre_of.push(k);
            }
            None => {
                centre_of.push(centres.len());
                centres.push(p);
                members.push(1);
            }
        }
    }
    (centres, centre_of, members)
}

/// A displacement field of the plane, φ(X) = T(X) + Σ_k g_k(X) w_k (module documentation).
#[derive(Clone, Debug)]
pub struct Field<'a> {
    interpolator: &'a Interpolator,
    affine: Affine,
    inverse_affine: Affine,
    weights: Vec<Point>,
}

impl Field<'_> {
    /// The interpolated part Σ_k g_k(X) w_k and its Jacobian (rows: x, y of the result).
    fn residual(&self, x: Point) -> (Point, [[f64; 2]; 2]) {
        let ip = self.interpolator;
        let reach2 = (CUTOFF_SIGMAS * ip.sigma).powi(2);
        let a = 0.5 / (ip.sigma * ip.sigma);
        let mut r = Point::default();
        let mut j = [[0.0; 2]; 2];
        ip.cells.near(x, |k| {
            let d = x - ip.centres[k];
            let d2 = d.norm2();
            if d2 >= reach2 {
                return;
            }
            let g = (-a * d2).exp();
            let w = self.weights[k];
            r += w * g;
            // ∇g_k = −2a (X − X_k) g_k
            let (gx, gy) = (-2.0 * a * d.x * g, -2.0 * a * d.y * g);
            j[0][0] += w.x * gx;
            j[0][1] += w.x * gy;
            j[1][0] += w.y * gx;
            j[1][1] += w.y * gy;
        });
        (r, j)
    }

    /// Where the field takes the point `x`: φ(X) = X + u(X), pixels.
    pub fn map(&self, x: Point) -> Point {
        self.affine.apply(x) + self.residual(x).0
    }

    /// The displacement u(X) = φ(X) − X, pixels.
    pub fn displacement(&self, x: Point) -> Point {
        self.map(x) - x
    }

    /// A point X with φ(X) = p (the backward map), by Newton's method from T⁻¹(p). Where
    /// that does not converge (a large interpolated motion next to the contour), by
    /// continuation: T(X) + s Σ_k g_k(X) w_k = p solved for s = ¼, ½, ¾, 1 in turn, each from
    /// the last solution. Where the map folds and no X fits, the best iterate.
    pub fn inverse(&self, p: Point) -> Point {
        let start = self.inverse_affine.apply(p);
        let direct = self.newton(p, start, 1.0);
        if direct.1 < TOLERANCE_PX {
            return direct.0;
        }
        let mut x = start;
        let mut last = direct;
        for stage in 1..=CONTINUATION_STAGES {
            last = self.newton(p, x, stage as f64 / CONTINUATION_STAGES as f64);
            x = last.0;
        }
        if last.1 < direct.1 {
            last.0
        } else {
            direct.0
        }
    }

    /// Newton's method on T(X) + s r(X) = p from `x`, with a fixed-point step where the
    /// Jacobian is singular; the best iterate and its distance to p.
    fn newton(&self, p: Point, mut x: Point, s: f64) -> (Point, f64) {
        let mut best = (x, f64::INFINITY);
        let m = self.affine.m;
        for _ in 0..MAX_ITERATIONS {
            let (r, jr) = self.residual(x);
            let f = self.affine.apply(x) + r * s - p;
            let err = f.norm();
            if err < best.1 {
                best = (x, err);
            }
            if err < TOLERANCE_PX {
                break;
            }
            let j = [
                [m[0][0] + s * jr[0][0], m[0][1] + s * jr[0][1]],
                [m[1][0] + s * jr[1][0], m[1][1] + s * jr[1][1]],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            x = if det.abs() > 1e-9 {
                x - Point::new(
                    (j[1][1] * f.x - j[0][1] * f.y) / det,
                    (-j[1][0] * f.x + j[0][0] * f.y) / det,
                )
            } else {
                self.inverse_affine.apply(p - r * s)
            };
            if !x.is_finite() {
                break;
            }
        }
        best
    }
}

/// One source of a warped frame: an image and the field that moves it.
#[derive(Clone, Copy, Debug)]
pub struct Source<'a> {
    /// The image, in the pixel frame of its shape.
    pub image: PixmapRef<'a>,
    /// The field taking the image's shape to the frame's shape.
    pub field: &'a Field<'a>,
}

/// `image` warped by `field` into a `width`×`height` frame (backward mapping on the grid of
/// `options`), composited over the background.
pub fn warp(
    source: Source,
    width: u32,
    height: u32,
    options: &WarpOptions,
) -> Result<Pixmap, WarpError> {
    let mut out = crate::render::canvas(width, height, [0, 0, 0, 255])?;
    let image = Image::new(&source.image);
    let layer = Layer {
        image: &image,
        field: source.field,
    };
    render(&mut out, &[layer], 0.0, options);
    Ok(out)
}

/// (1 − t) · `a` warped + t · `b` warped, composited over the background (t clamped to
/// [0, 1]).
pub fn cross_dissolve(
    a: Source,
    b: Source,
    t: f64,
    width: u32,
    height: u32,
    options: &WarpOptions,
) -> Result<Pixmap, WarpError> {
    if !t.is_finite() {
        return Err(WarpError::NonFinite("t"));
    }
    let mut out = crate::render::canvas(width, height, [0, 0, 0, 255])?;
    let (ia, ib) = (Image::new(&a.image), Image::new(&b.image));
    let layers = [
        Layer {
            image: &ia,
            field: a.field,
        },
        Layer {
            image: &ib,
            field: b.field,
        },
    ];
    render(&mut out, &layers, t, options);
    Ok(out)
}

/// The inverse map of `field` at the grid points (i·s + ½, j·s + ½), row-major, covering the
/// frame and one grid step beyond.
fn inverse_grid(field: &Field, width: u32, height: u32, s: u32) -> (usize, Vec<(f32, f32)>) {
    let gw = (width.max(1) - 1) / s + 2;
    let gh = (height.max(1) - 1) / s + 2;
    let mut g = Vec::with_capacity((gw * gh) as usize);
    for j in 0..gh {
        for i in 0..gw {
            let p = Point::new((i * s) as f64 + 0.5, (j * s) as f64 + 0.5);
            let x = field.inverse(p);
            g.push((x.x as f32, x.y as f32));
        }
    }
    (gw as usize, g)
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

    /// A position (x, y) in pixels as the fixed-point offset from the first pixel centre,
    /// saturated far outside any image.
    #[inline]
    fn fixed(x: f32, y: f32) -> (i32, i32) {
        let lim = 30000.0;
        (
            ((x - 0.5).clamp(-lim, lim) * FIX) as i32,
            ((y - 0.5).clamp(-lim, lim) * FIX) as i32,
        )
    }

    /// The colour at fixed-point offset (u, v), bilinear between pixel centres with 8-bit
    /// weights (exact at the centres); transparent outside the image's rectangle.
    #[inline]
    fn sample(&self, u: i32, v: i32) -> u32 {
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

    /// True when every offset on the segment from `a` to `b` samples four taps inside the
    /// image, so [`Image::sample_inside`] applies.
    #[inline]
    fn holds(&self, a: (i32, i32), b: (i32, i32)) -> bool {
        let (wmax, hmax) = ((self.width - 1) << 16, (self.height - 1) << 16);
        a.0.min(b.0) >= 0 && a.1.min(b.1) >= 0 && a.0.max(b.0) < wmax && a.1.max(b.1) < hmax
    }

    /// [`Image::sample`] where all four taps are inside the image.
    #[inline]
    fn sample_inside(&self, u: i32, v: i32) -> u32 {
        let w = self.width as usize;
        let i = (v >> 16) as usize * w + (u >> 16) as usize;
        let (fx, fy) = (((u >> 8) & 255) as u32, ((v >> 8) & 255) as u32);
        match self.pixels.get(i..i + w + 2) {
            Some(p) => bilinear(p[0], p[1], p[w], p[w + 1], fx, fy),
            None => 0,
        }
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

/// An image and the field that warps it, ready to sample.
struct Layer<'a> {
    image: &'a Image,
    field: &'a Field<'a>,
}

/// Fills `out` with the first layer warped, dissolved by t ∈ [0, 1] into the second (when
/// there is one), over the background.
fn render(out: &mut Pixmap, layers: &[Layer], t: f64, options: &WarpOptions) {
    let (w, h) = (out.width() as usize, out.height() as usize);
    let s = options.grid.clamp(1, 256);
    let su = s as usize;
    let grids: Vec<(usize, Vec<(f32, f32)>)> = layers
        .iter()
        .map(|l| inverse_grid(l.field, w as u32, h as u32, s))
        .collect();
    // The second layer's share of the dissolve, in 256ths; a layer without share is skipped.
    let share = if layers.len() > 1 {
        (t.clamp(0.0, 1.0) * 256.0).round() as u32
    } else {
        0
    };
    let needed = |k: usize| if k == 0 { share < 256 } else { share > 0 };
    let inv_s = 1.0 / s as f32;
    let bg = options.background;
    let data = out.data_mut();
    let mut rows: Vec<Vec<(f32, f32)>> =
        grids.iter().map(|(gw, _)| vec![(0.0, 0.0); *gw]).collect();
    let mut line = vec![[0u32; 2]; w];
    for y in 0..h {
        let (j, fy) = (y / su, (y % su) as f32 * inv_s);
        for (k, ((gw, g), row)) in grids.iter().zip(rows.iter_mut()).enumerate() {
            if !needed(k) {
                continue;
            }
            // The grid interpolated down to this row, then along it cell by cell.
            for (i, r) in row.iter_mut().enumerate() {
                let (a, b) = (g[j * gw + i], g[(j + 1) * gw + i]);
                *r = (a.0 + (b.0 - a.0) * fy, a.1 + (b.1 - a.1) * fy);
            }
            let image = layers[k].image;
            for (i, pair) in row.windows(2).enumerate() {
                let a = Image::fixed(pair[0].0, pair[0].1);
                let b = Image::fixed(pair[1].0, pair[1].1);
                let step = ((b.0 - a.0) / s as i32, (b.1 - a.1) / s as i32);
                let mut p = a;
                let span = line.iter_mut().take(((i + 1) * su).min(w)).skip(i * su);
                if image.holds(a, b) {
                    for px in span {
                        px[k] = image.sample_inside(p.0, p.1);
                        p = (p.0 + step.0, p.1 + step.1);
                    }
                } else {
                    for px in span {
                        px[k] = image.sample(p.0, p.1);
                        p = (p.0 + step.0, p.1 + step.1);
                    }
                }
            }
        }
        let out_row = &mut data[y * w * 4..(y + 1) * w * 4];
        for (px, c) in out_row.chunks_exact_mut(4).zip(&line) {
            let v = match share {
                0 => c[0],
                256 => c[1],
                f => lerp_pixel(c[0], c[1], f),
            };
            px.copy_from_slice(&over(v, bg));
        }
    }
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

/// Warped, cross-dissolved frames of a morph: image A warped to each intermediate shape, image
/// B warped back from the final shape to it, blended by t. Holds its own copy of both images.
pub struct ImageMorph {
    a_image: Image,
    b_image: Image,
    a: Interpolator,
    b: Interpolator,
    options: WarpOptions,
}

impl ImageMorph {
    /// Prepares both images and elements, with Gaussian width `sigma` pixels (the morph
    /// model's σ: `model.sigma * model.frame.scale`).
    pub fn new(
        images: MorphImages,
        sigma: f64,
        options: WarpOptions,
    ) -> Result<ImageMorph, WarpError> {
        Ok(ImageMorph {
            a: Interpolator::new(images.a_nodes, sigma)?,
            b: Interpolator::new(images.b_nodes, sigma)?,
            a_image: Image::new(&images.a),
            b_image: Image::new(&images.b),
            options,
        })
    }

    /// Width and height of the frames: the larger image's in each direction.
    pub fn size(&self) -> (u32, u32) {
        (
            self.a_image.width.max(self.b_image.width) as u32,
            self.a_image.height.max(self.b_image.height) as u32,
        )
    }

    /// The frame of intermediate shape `nodes` (initial node order) at dissolve weight t.
    pub fn frame(&self, nodes: &[Point], t: f64) -> Result<Pixmap, WarpError> {
        if !t.is_finite() {
            return Err(WarpError::NonFinite("t"));
        }
        let fa = self.a.field(nodes, self.options.affine)?;
        let fb = self.b.field(nodes, self.options.affine)?;
        let (w, h) = self.size();
        let mut out = crate::render::canvas(w, h, [0, 0, 0, 255])?;
        let layers = [
            Layer {
                image: &self.a_image,
                field: &fa,
            },
            Layer {
                image: &self.b_image,
                field: &fb,
            },
        ];
        render(&mut out, &layers, t, &self.options);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{ellipse, flower};
    use crate::render::test_support::{changed_pixels, mean_abs_difference};
    use tiny_skia::{Color, FillRule, Paint, PathBuilder, PremultipliedColorU8, Transform};

    /// A 160×120 test picture: a diagonal colour gradient with a dark disc on it, so that
    /// shifts show everywhere.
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

    fn spacing(nodes: &[Point]) -> f64 {
        nodes[0].distance(nodes[1])
    }

    #[test]
    fn zero_displacement_returns_the_image() {
        let img = picture(160, 120, Point::new(80.0, 60.0), 30.0);
        let nodes = ellipse(Point::new(80.0, 60.0), 30.0, 30.0, 0.0, 40);
        for affine in [true, false] {
            let ip = Interpolator::new(&nodes, spacing(&nodes)).unwrap();
            let field = ip.field(&nodes, affine).unwrap();
            let src = Source {
                image: img.as_ref(),
                field: &field,
            };
            let out = warp(src, 160, 120, &WarpOptions::default()).unwrap();
            // Exactly the pixel centres are sampled: at most a rounding level apart.
            assert_eq!(changed_pixels(&out, &img, 1), 0);
        }
    }

    #[test]
    fn a_translated_shape_translates_the_image() {
        let img = picture(160, 120, Point::new(70.0, 60.0), 25.0);
        let nodes = ellipse(Point::new(70.0, 60.0), 25.0, 25.0, 0.0, 40);
        let shift = Point::new(12.0, -7.0);
        let moved: Vec<Point> = nodes.iter().map(|&p| p + shift).collect();
        let ip = Interpolator::new(&nodes, spacing(&nodes)).unwrap();
        let field = ip.field(&moved, true).unwrap();
        let out = warp(
            Source {
                image: img.as_ref(),
                field: &field,
            },
            160,
            120,
            &WarpOptions::default(),
        )
        .unwrap();
        // Wherever the shifted source pixel exists, it is the output pixel.
        for y in 0..120u32 {
            for x in 0..160u32 {
                let (sx, sy) = (x as i64 - 12, y as i64 + 7);
                if sx < 0 || sy < 0 || sx >= 160 || sy >= 120 {
                    continue;
                }
                let (a, b) = (
                    out.pixel(x, y).unwrap(),
                    img.pixel(sx as u32, sy as u32).unwrap(),
                );
                assert!(
                    a.red().abs_diff(b.red()) <= 1 && a.green().abs_diff(b.green()) <= 1,
                    "({x}, {y})"
                );
            }
        }
    }

    #[test]
    fn nodes_go_exactly_where_they_are_sent_and_come_back() {
        let nodes = ellipse(Point::new(100.0, 90.0), 60.0, 40.0, 0.2, 36);
        let ip = Interpolator::new(&nodes, spacing(&nodes)).unwrap();
        // With the affine part, a large change of shape; without, the element alone folds
        // the plane when nodes move by more than about σ (two points then share an image),
        // so it gets a motion of a third of σ.
        let far = flower(Point::new(105.0, 95.0), 55.0, 4, 0.15, 36);
        let s = spacing(&nodes) / 3.0;
        let near: Vec<Point> = nodes
            .iter()
            .enumerate()
            .map(|(i, &p)| p + Point::new((i as f64).cos(), (2.0 * i as f64).sin()) * s)
            .collect();
        for (affine, target) in [(true, &far), (false, &near)] {
            let field = ip.field(target, affine).unwrap();
            for (x, y) in nodes.iter().zip(target) {
                // h_i(X_j) = δ_ij to the element's accuracy (cond(G) ~ 1e2, so ~1e-12
                // relative), and the cut-off Gaussians beyond 4σ weigh at most 3e-4 of a
                // weight: well under a hundredth of a pixel.
                assert!((field.map(*x) - *y).norm() < 1e-2, "{affine}");
                let back = field.inverse(*y);
                assert!(
                    (back - *x).norm() < 1e-2,
                    "{affine}: {x:?} -> {y:?} -> {back:?}"
                );
            }
        }
    }

    #[test]
    fn near_coincident_reference_nodes_share_a_gaussian() {
        // A morph's last shape can bring two nodes within a fraction of a pixel (ellipse.png
        // to star.png at 60 nodes put two 0.06 px apart): G is then numerically singular.
        let mut nodes = ellipse(Point::new(100.0, 90.0), 60.0, 40.0, 0.2, 36);
        let sigma = spacing(&nodes);
        nodes.insert(11, nodes[10] + Point::new(0.06, 0.0));
        let ip = Interpolator::new(&nodes, sigma).unwrap();
        assert_eq!((ip.nodes().len(), ip.centres.len()), (37, 36));
        let target: Vec<Point> = nodes
            .iter()
            .enumerate()
            .map(|(i, &p)| p + Point::new(0.1 * i as f64, 2.0))
            .collect();
        let field = ip.field(&target, true).unwrap();
        for (i, (x, y)) in nodes.iter().zip(&target).enumerate() {
            // Every other node is interpolated as before (see the test above). The merged
            // pair goes to the mean of its two targets give or take half the affine image of
            // their 0.06 px separation: within 0.1 px.
            let (want, tolerance) = if i == 10 || i == 11 {
                ((target[10] + target[11]) * 0.5, 0.1)
            } else {
                (*y, 1e-2)
            };
            assert!((field.map(*x) - want).norm() < tolerance, "node {i}");
        }
    }

    #[test]
    fn the_coarse_grid_is_close_to_solving_every_pixel() {
        let img = picture(160, 120, Point::new(80.0, 60.0), 35.0);
        let a = ellipse(Point::new(80.0, 60.0), 35.0, 35.0, 0.0, 48);
        let b = flower(Point::new(82.0, 58.0), 38.0, 5, 0.2, 48);
        let ip = Interpolator::new(&a, 1.5 * spacing(&a)).unwrap();
        let field = ip.field(&b, true).unwrap();
        let src = Source {
            image: img.as_ref(),
            field: &field,
        };
        let exact = warp(
            src,
            160,
            120,
            &WarpOptions {
                grid: 1,
                ..WarpOptions::default()
            },
        )
        .unwrap();
        let coarse = warp(src, 160, 120, &WarpOptions::default()).unwrap();
        // Bilinear interpolation of a smooth map between grid points 8 px apart: off by a
        // fraction of a pixel near the contour, which moves the dark edge a little.
        let d = mean_abs_difference(&exact, &coarse);
        assert!(d < 2.0, "{d}");
    }

    #[test]
    fn the_middle_of_a_morph_differs_from_both_ends() {
        let ca = Point::new(70.0, 60.0);
        let cb = Point::new(95.0, 65.0);
        let a_img = picture(160, 120, ca, 30.0);
        let b_img = picture(180, 110, cb, 20.0);
        let a = ellipse(ca, 30.0, 30.0, 0.0, 40);
        let b = ellipse(cb, 20.0, 20.0, 0.0, 40);
        let mid: Vec<Point> = a.iter().zip(&b).map(|(p, q)| p.lerp(*q, 0.5)).collect();
        let morph = ImageMorph::new(
            MorphImages {
                a: a_img.as_ref(),
                a_nodes: &a,
                b: b_img.as_ref(),
                b_nodes: &b,
            },
            spacing(&a),
            WarpOptions::default(),
        )
        .unwrap();
        assert_eq!(morph.size(), (180, 120));
        let (f0, f_mid, f1) = (
            morph.frame(&a, 0.0).unwrap(),
            morph.frame(&mid, 0.5).unwrap(),
            morph.frame(&b, 1.0).unwrap(),
        );
        // Each end shows its own image where that image is, background elsewhere.
        let crop = |p: &Pixmap, w, h| {
            p.clone_rect(tiny_skia::IntRect::from_xywh(0, 0, w, h).unwrap())
                .unwrap()
        };
        assert_eq!(changed_pixels(&crop(&f0, 160, 120), &a_img, 1), 0);
        assert_eq!(changed_pixels(&crop(&f1, 180, 110), &b_img, 1), 0);
        assert!(changed_pixels(&f_mid, &f0, 16) > 2000);
        assert!(changed_pixels(&f_mid, &f1, 16) > 2000);
        // The disc of the middle frame sits between the two discs: dark at the midpoint.
        let c = f_mid.pixel(82, 62).unwrap();
        assert!(c.red() < 60 && c.green() < 60, "{c:?}");
    }

    #[test]
    fn dissolving_unmoved_images_averages_them() {
        let a_img = picture(100, 80, Point::new(40.0, 40.0), 20.0);
        let b_img = picture(100, 80, Point::new(60.0, 40.0), 15.0);
        let nodes = ellipse(Point::new(50.0, 40.0), 20.0, 20.0, 0.0, 24);
        let ip = Interpolator::new(&nodes, spacing(&nodes)).unwrap();
        let field = ip.field(&nodes, true).unwrap();
        fn src<'a>(image: &'a Pixmap, field: &'a Field<'a>) -> Source<'a> {
            Source {
                image: image.as_ref(),
                field,
            }
        }
        let options = WarpOptions::default();
        let p = cross_dissolve(
            src(&a_img, &field),
            src(&b_img, &field),
            0.25,
            100,
            80,
            &options,
        )
        .unwrap();
        // 8-bit weights: (3a + b) / 4 to within a level of rounding.
        for ((c, a), b) in p.pixels().iter().zip(a_img.pixels()).zip(b_img.pixels()) {
            let want = (3.0 * a.green() as f64 + b.green() as f64) / 4.0;
            assert!(
                (c.green() as f64 - want).abs() <= 1.0,
                "{} vs {want}",
                c.green()
            );
        }
        assert!(matches!(
            cross_dissolve(
                src(&a_img, &field),
                src(&b_img, &field),
                f64::NAN,
                100,
                80,
                &options
            ),
            Err(WarpError::NonFinite(_))
        ));
    }

    #[test]
    fn refuses_mismatched_and_non_finite_input() {
        let nodes = ellipse(Point::new(0.0, 0.0), 10.0, 10.0, 0.0, 12);
        let ip = Interpolator::new(&nodes, 3.0).unwrap();
        assert_eq!(
            ip.field(&nodes[..5], true).unwrap_err(),
            WarpError::Length {
                expected: 12,
                got: 5
            }
        );
        assert!(matches!(
            Interpolator::new(&nodes, -1.0),
            Err(WarpError::Sigma(_))
        ));
        assert!(matches!(
            Interpolator::new(&nodes, f64::NAN),
            Err(WarpError::NonFinite(_))
        ));
        // σ far beyond the spacing: G is singular and the element says so.
        assert!(matches!(
            Interpolator::new(&nodes, 500.0),
            Err(WarpError::Fem(_))
        ));
    }
}
