//! Contours from images (issue #6): the shape the physics needs, from a picture of the object.
//!
//! Pipeline, one private module per stage:
//! 1. `grey`: the grey-level field (luma, or alpha for images with transparency), optionally
//!    blurred by a Gaussian for noisy photos;
//! 2. `threshold`: Otsu's level (centred between the classes' median greys) or the user's, and
//!    which side is the object (the user's `invert`, or a guess: the border is background);
//! 3. `components`: the 8-connected components of the object pixels, and the one asked for
//!    (the largest enclosed area, or the one under a point); the others of at least
//!    [`OTHER_OBJECT_SHARE`] of its pixels, outside its outline, are counted as left out
//!    ([`Traced::others`], the shape file's `source.others`), so that the CLI and the page can
//!    say so;
//! 4. `trace`: its outer boundary at sub-pixel precision (marching squares on the grey field at
//!    the threshold), kept as [`Traced::outline`] for the image morph, which follows the
//!    object's edge between the nodes. **Holes are ignored**: only the outer boundary is
//!    traced, and a point picked inside a hole selects the component around it;
//! 5. `corners` and `smooth`: the boundary's corners found on it smoothed at the pixel's scale
//!    (a turn of 45° or more over half a node spacing h = L/N either side, and over h), then
//!    each stretch between two corners low-pass filtered along its arc length on its own, the
//!    corners kept (a twiced Gaussian of σ = h/2); where that leaves the nodes' chords more
//!    than 1.5 times uneven or the N-gon crossing itself, corners are let go one by one, and
//!    with none left the whole boundary is filtered as one, σ doubled while the resampled
//!    contour still crosses itself, up to 16 h/2; so that the pixel-scale jags of a photo's
//!    edge cannot make the N nodes' polygon cross itself, and a drawing's corners stay sharp;
//! 6. `resample`: N nodes, counter-clockwise as the image shows it (negative shoelace sum in
//!    raw coordinates), node 0 at "three o'clock" (the rightmost point of the contour at the
//!    height of its area centroid, or a kept corner within ¾ of a spacing of it), a node on
//!    every kept corner, evenly spaced between them (by arc length, then relaxed to equal
//!    chords so that sharp corners do not leave one short chord).
//!
//! Instead of steps 1-3, `pick` selects the object by colour from a seed pixel (a flood fill in
//! CIE L\*a\*b\* within a tolerance ΔE, holes filled, its boundary refined by a graph cut,
//! `refine` and `maxflow`): [`ContourParams::pick`].
//!
//! Coordinates are pixels, y down, pixel (i, j) covering [i, i+1] × [j, j+1] with its value at
//! its centre (method.md §0). [`interior_points`] optionally adds a grid of inner points.
//!
//! Images are decoded by [`crate::io::image::decode`] under its limits (8192×8192 pixels and
//! 512 MiB by default); tracing then needs 8 to 13 bytes a pixel (grey field, labels, blurred
//! copy, flood-fill marks).

mod components;
mod corners;
mod grey;
mod interior;
mod maxflow;
mod pick;
mod refine;
pub mod resample;
mod smooth;
mod threshold;
mod trace;

pub use components::OTHER_OBJECT_SHARE;
pub use grey::MAX_BLUR;
pub use interior::interior_points;
pub use pick::{delta_e, lab, ColourPick, Mask, DEFAULT_TOLERANCE, MAX_TOLERANCE};

use grey::GreyField;

use crate::geometry::{Point, Shape, ShapeError};
use crate::io::image::{decode, DecodeLimits};
use crate::io::shape_json::{ShapeFile, ShapeSource};
use ::image::DynamicImage;
use serde::{Deserialize, Serialize};

/// Default number of nodes (shared/cli.md).
pub const DEFAULT_NODES: usize = 60;

/// Most nodes a contour may have: the element's matrices are dense 2m × 2m (method.md §1), so
/// at 5000 nodes each takes 800 MB.
pub const MAX_NODES: usize = 5000;

/// Smallest spacing between nodes, in pixels: closer nodes would only sample the sub-pixel
/// noise of the traced boundary.
pub const MIN_SPACING: f64 = 0.5;

/// The smoothing's σ as a fraction of the node spacing h (smooth.rs: at h/2 a wiggle of
/// wavelength 2h, the finest N nodes can carry, keeps half its amplitude, one of h 1/70).
const SMOOTHING: f64 = 0.5;

/// Largest ratio of the longest chord between neighbouring nodes to the shortest with the
/// corners kept (corners.rs); beyond it corners are let go. Two corners a spacing and a half
/// apart leave the stretch between them one chord or two, half a spacing off the others:
/// the element's σ is a multiple of the mean spacing (method.md §0), which assumes the nodes
/// about evenly spaced.
const MAX_CHORD_RATIO: f64 = 1.5;

/// How often σ is doubled when the resampled contour still crosses itself (to 16 × h/2).
const SMOOTHING_DOUBLINGS: usize = 4;

/// The grey level that separates object from background.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Threshold {
    /// Otsu's split of the (blurred) grey histogram, the level then centred between the two
    /// classes' median greys.
    #[default]
    Otsu,
    /// A given level: the object is grey > level, or ≤ level when inverted.
    Level(u8),
}

/// Which connected component is the object.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ObjectPick {
    /// The one enclosing the largest area (holes counted as inside).
    #[default]
    Largest,
    /// The one under this point, in pixels (or around it, for a point in a hole).
    At(Point),
}

/// How to turn an image into a shape. `Default`: 60 nodes, Otsu, side guessed, largest
/// component, no blur, no colour pick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ContourParams {
    /// Number of nodes N, 3 to [`MAX_NODES`].
    pub nodes: usize,
    /// The grey level separating object and background.
    pub threshold: Threshold,
    /// `Some(true)`: the object is dark on a light background; `None`: guess from the border.
    pub invert: Option<bool>,
    /// Which component is the object.
    pub object: ObjectPick,
    /// Standard deviation of the Gaussian blur applied before thresholding (or to each colour
    /// channel before a pick), in pixels; 0 for none, at most [`MAX_BLUR`]. About 1 px tames
    /// the noise of a photo.
    pub blur: f32,
    /// Pick the object by colour from a seed pixel instead (pick.rs): `threshold`, `invert`
    /// and `object` are then not used.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pick: Option<ColourPick>,
}

impl Default for ContourParams {
    fn default() -> ContourParams {
        ContourParams {
            nodes: DEFAULT_NODES,
            threshold: Threshold::Otsu,
            invert: None,
            object: ObjectPick::Largest,
            blur: 0.0,
            pick: None,
        }
    }
}

impl ContourParams {
    /// Check the parameters that do not depend on the image.
    pub fn validate(&self) -> Result<(), ContourError> {
        if self.nodes < 3 {
            return Err(ContourError::TooFewNodes(self.nodes));
        }
        if self.nodes > MAX_NODES {
            return Err(ContourError::TooManyNodes {
                nodes: self.nodes,
                max: MAX_NODES,
            });
        }
        if !(0.0..=MAX_BLUR).contains(&self.blur) {
            return Err(ContourError::InvalidBlur(self.blur));
        }
        match &self.pick {
            Some(pick) => pick.validate(),
            None => Ok(()),
        }
    }
}

/// A traced contour and what it was traced with.
#[derive(Clone, Debug, PartialEq)]
pub struct Traced {
    /// The N nodes, in pixels.
    pub shape: Shape,
    /// The threshold used (Otsu's or the given one); `None` for a colour pick.
    pub threshold: Option<u8>,
    /// Whether the object was the dark side; `None` for a colour pick.
    pub inverted: Option<bool>,
    /// The colour pick, and the region it picked (holes filled), for a pick.
    pub pick: Option<(ColourPick, Mask)>,
    /// Objects of the thresholded image left out: other components of at least
    /// [`OTHER_OBJECT_SHARE`] of the traced one's pixels, outside its outline; `None` for a
    /// colour pick, which takes one region by construction.
    pub others: Option<usize>,
    /// The object's traced outline before the smoothing (closed, its points about a pixel
    /// apart, pixels): the object's edge between the nodes, which the image morph follows
    /// (method.md §9). The nodes lie on it smoothed, a fraction of a pixel to a few pixels
    /// off it where the smoothing rounds it.
    pub outline: Vec<Point>,
    /// Image width, in pixels.
    pub width: u32,
    /// Image height, in pixels.
    pub height: u32,
}

impl Traced {
    /// The `source` record of the shape file.
    pub fn source(&self, image: Option<&str>) -> ShapeSource {
        ShapeSource {
            image: image.map(str::to_string),
            width: Some(self.width),
            height: Some(self.height),
            threshold: self.threshold,
            inverted: self.inverted,
            pick: self.pick.as_ref().map(|(p, _)| *p),
            others: self.others.filter(|&n| n > 0),
        }
    }

    /// The `physmorph-shape/1` file of the traced shape: its `source` naming `image` when
    /// given, and the object's outline for the image morph.
    pub fn into_shape_file(self, image: Option<&str>) -> ShapeFile {
        let source = self.source(image);
        ShapeFile {
            outline: Some(self.outline),
            ..ShapeFile::new(self.shape, Some(source))
        }
    }
}

/// Why no contour could be traced.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContourError {
    /// N < 3.
    #[error("asked for {0} nodes, but a contour needs at least 3 (ask for 3 or more)")]
    TooFewNodes(usize),
    /// N too large for the physics.
    #[error("asked for {nodes} nodes, more than the {max} a shape may have (ask for fewer)")]
    TooManyNodes {
        /// The request.
        nodes: usize,
        /// [`MAX_NODES`].
        max: usize,
    },
    /// Blur negative, NaN or too large.
    #[error("blur {0} px is not in 0..=20 (give a blur of 0 for none, about 1 for a noisy photo)")]
    InvalidBlur(f32),
    /// An RGBA buffer with no pixels.
    #[error("the image has no pixels ({width}×{height}) (give an image with content)")]
    EmptyImage {
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
    },
    /// An RGBA buffer of the wrong length.
    #[error("the RGBA buffer has {got} bytes, but {width}×{height} pixels need {expected} (pass 4 bytes a pixel, row after row)")]
    RgbaLength {
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
        /// 4 × width × height.
        expected: u64,
        /// The length given.
        got: usize,
    },
    /// Every pixel has the same grey level.
    #[error("the image is uniformly grey level {level}, so there is no object to separate from the background (use an image showing an object)")]
    UniformImage {
        /// The single grey level (0 black, 255 white).
        level: u8,
    },
    /// No pixel on the object's side of the threshold.
    #[error(
        "no pixel is {side} threshold {threshold} (choose another threshold, or switch --invert)"
    )]
    NoObject {
        /// The threshold used.
        threshold: u8,
        /// "above" or "at or below".
        side: &'static str,
    },
    /// Every pixel on the object's side: there is no background to trace against.
    #[error("every pixel is {side} threshold {threshold}, so there is no background (choose another threshold, or switch --invert)")]
    NoBackground {
        /// The threshold used.
        threshold: u8,
        /// "above" or "at or below".
        side: &'static str,
    },
    /// The drawn pixels of a pick are not one byte a pixel.
    #[error("the drawn mask has {got} bytes, but the image's pixels need {expected} (pass one byte a pixel, row after row)")]
    DrawnLength {
        /// width × height.
        expected: u64,
        /// The length given.
        got: usize,
    },
    /// The picking point is not on the image.
    #[error(
        "the point ({x}, {y}) is not on the {width}×{height} image (pick a point on the object)"
    )]
    PointOutside {
        /// Its x, in pixels.
        x: f64,
        /// Its y, in pixels.
        y: f64,
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
    },
    /// The picking point is on the background.
    #[error("there is no object at ({x}, {y}) with threshold {threshold} (pick a point on the object, or switch --invert)")]
    NoObjectAt {
        /// Its x, in pixels.
        x: f64,
        /// Its y, in pixels.
        y: f64,
        /// The threshold used.
        threshold: u8,
    },
    /// The contour is too short for N nodes at least [`MIN_SPACING`] apart.
    #[error("the object's contour is {perimeter:.1} px long, too short for {nodes} nodes at least 0.5 px apart (ask for at most {max_nodes} nodes, or use a larger image)")]
    ObjectTooSmall {
        /// Contour length in pixels.
        perimeter: f64,
        /// Nodes asked for.
        nodes: usize,
        /// Most nodes it can carry.
        max_nodes: usize,
    },
    /// The object is a speck that cannot carry even 3 nodes.
    #[error("the object is a speck whose contour is {perimeter:.1} px long (pick a larger object, or blur less)")]
    ObjectTooTiny {
        /// Contour length in pixels.
        perimeter: f64,
    },
    /// Interior grid spacing below [`MIN_SPACING`] or not a number.
    #[error("interior spacing {0} px is below 0.5 px (give a larger spacing)")]
    InvalidSpacing(f64),
    /// Too many interior points.
    #[error("interior spacing {spacing} px gives more than {max} points (give a larger spacing)")]
    TooManyInterior {
        /// The spacing asked for.
        spacing: f64,
        /// [`MAX_NODES`].
        max: usize,
    },
    /// Tolerance negative, not a number or too large.
    #[error("tolerance {0} is not in 0..=260 ΔE (give about 5 for a plain object on a plain background, 15-30 for a textured photo)")]
    InvalidTolerance(f64),
    /// The pick holds only the seed pixel.
    #[error("no pixel next to ({x}, {y}) is within tolerance {tolerance} ΔE of its colour, so nothing is picked (raise the tolerance, or click inside the object)")]
    NothingPicked {
        /// The seed's x, in pixels.
        x: f64,
        /// The seed's y, in pixels.
        y: f64,
        /// The tolerance used, ΔE.
        tolerance: f64,
    },
    /// The pick holds every pixel: there is no background to trace against.
    #[error("tolerance {tolerance} ΔE picks the whole image (lower the tolerance, or click on the object rather than the background)")]
    WholeImagePicked {
        /// The tolerance used, ΔE.
        tolerance: f64,
    },
    /// The contour still crossed itself at the strongest smoothing.
    #[error("the object's outline crosses itself at {nodes} nodes even smoothed (ask for more nodes, or blur the image)")]
    SelfCrossing {
        /// Nodes asked for.
        nodes: usize,
    },
    /// The resampled nodes do not make a shape.
    #[error(transparent)]
    Shape(#[from] ShapeError),
}

/// Trace the object of a decoded image.
pub fn from_image(img: &DynamicImage, params: &ContourParams) -> Result<Traced, ContourError> {
    params.validate()?;
    if img.width() == 0 || img.height() == 0 {
        return Err(ContourError::EmptyImage {
            width: img.width(),
            height: img.height(),
        });
    }
    match &params.pick {
        Some(pick) => {
            let rgb = img.to_rgb8();
            let colours = pick::LabField::from_samples(
                rgb.as_raw(),
                3,
                img.width(),
                img.height(),
                params.blur,
            );
            from_colours(&colours, pick, None, params)
        }
        None => from_grey(GreyField::from_image(img), params),
    }
}

/// Trace the object of an RGBA8 buffer (4 bytes a pixel, row-major: a canvas's `ImageData`).
pub fn from_rgba(
    rgba: &[u8],
    width: u32,
    height: u32,
    params: &ContourParams,
) -> Result<Traced, ContourError> {
    params.validate()?;
    check_rgba(rgba, width, height)?;
    match &params.pick {
        Some(pick) => pick_rgba(rgba, width, height, pick, None, params),
        None => from_grey(GreyField::from_rgba(rgba, width, height), params),
    }
}

/// Pick the object of an RGBA8 buffer by colour (pick.rs), with the pixels drawn by hand added
/// to the region: `drawn` holds one byte a pixel, row-major, non-zero where drawn. The contour
/// settings other than `nodes` and `blur` are not used.
pub fn pick_rgba(
    rgba: &[u8],
    width: u32,
    height: u32,
    pick: &ColourPick,
    drawn: Option<&[u8]>,
    params: &ContourParams,
) -> Result<Traced, ContourError> {
    params.validate()?;
    pick.validate()?;
    check_rgba(rgba, width, height)?;
    let drawn: Option<Vec<bool>> = match drawn {
        Some(d) if d.len() as u64 != u64::from(width) * u64::from(height) => {
            return Err(ContourError::DrawnLength {
                expected: u64::from(width) * u64::from(height),
                got: d.len(),
            })
        }
        Some(d) => Some(d.iter().map(|&b| b != 0).collect()),
        None => None,
    };
    let colours = pick::LabField::from_samples(rgba, 4, width, height, params.blur);
    from_colours(&colours, pick, drawn.as_deref(), params)
}

/// Refuse an empty RGBA buffer or one of the wrong length.
fn check_rgba(rgba: &[u8], width: u32, height: u32) -> Result<(), ContourError> {
    if width == 0 || height == 0 {
        return Err(ContourError::EmptyImage { width, height });
    }
    let expected = 4 * u64::from(width) * u64::from(height);
    if rgba.len() as u64 != expected {
        return Err(ContourError::RgbaLength {
            width,
            height,
            expected,
            got: rgba.len(),
        });
    }
    Ok(())
}

/// Trace the object picked by colour; `params` are validated.
fn from_colours(
    colours: &pick::LabField,
    pick: &ColourPick,
    drawn: Option<&[bool]>,
    params: &ContourParams,
) -> Result<Traced, ContourError> {
    let picked = pick::pick(colours, pick, drawn)?;
    let bin = threshold::Binarized::signed(&picked.field);
    let outline = trace::outer_boundary(&bin, picked.first);
    Ok(Traced {
        shape: outline_to_shape(
            &outline,
            params.nodes,
            picked.mask.width,
            picked.mask.height,
        )?,
        outline,
        threshold: None,
        inverted: None,
        width: picked.mask.width,
        height: picked.mask.height,
        pick: Some((*pick, picked.mask)),
        others: None,
    })
}

/// Decode image bytes and trace their object into the content of a `physmorph-shape/1` file,
/// its `source` naming `image_name` when given (what `physmorph contour` writes).
pub fn shape_file(
    bytes: &[u8],
    image_name: Option<&str>,
    params: &ContourParams,
    limits: &DecodeLimits,
) -> Result<ShapeFile, crate::Error> {
    params.validate()?;
    let img = decode(bytes, limits)?;
    Ok(from_image(&img, params)?.into_shape_file(image_name))
}

/// Trace the object of a grey field (steps 1-5 of the module documentation); `params` are
/// validated.
fn from_grey(field: GreyField, params: &ContourParams) -> Result<Traced, ContourError> {
    let (width, height) = (field.width, field.height);
    if let Some(level) = uniform_level(&field) {
        return Err(ContourError::UniformImage { level });
    }
    let field = if params.blur.is_normal() {
        field.blurred(params.blur)
    } else {
        field
    };
    let threshold = match params.threshold {
        Threshold::Level(t) => t,
        // Not uniform, so at least two histogram bins (unless the blur merged them all).
        Threshold::Otsu => threshold::otsu(&field).ok_or(ContourError::UniformImage {
            level: threshold::bin(field.data[0]) as u8,
        })?,
    };
    let inverted = params
        .invert
        .unwrap_or_else(|| threshold::guess_inverted(&field, threshold));
    let side = if inverted { "at or below" } else { "above" };
    let bin = threshold::Binarized::new(&field, threshold, inverted);
    let comps = components::label(&bin);
    if comps.stats.is_empty() {
        return Err(ContourError::NoObject { threshold, side });
    }
    if comps.stats[0].pixels == u64::from(width) * u64::from(height) {
        return Err(ContourError::NoBackground { threshold, side });
    }
    let (chosen, outline) = match params.object {
        ObjectPick::Largest => {
            components::largest(&bin, &comps).ok_or(ContourError::NoObject { threshold, side })?
        }
        ObjectPick::At(p) => {
            let outside = ContourError::PointOutside {
                x: p.x,
                y: p.y,
                width,
                height,
            };
            // Written so that NaN coordinates fail too.
            let on_image =
                p.x >= 0.0 && p.y >= 0.0 && p.x < f64::from(width) && p.y < f64::from(height);
            if !on_image {
                return Err(outside);
            }
            match components::at(&comps, p.x as u32, p.y as u32) {
                Ok(k) => (k, trace::outer_boundary(&bin, comps.stats[k].first)),
                Err(components::PickMiss::Outside) => return Err(outside),
                Err(components::PickMiss::Background) => {
                    return Err(ContourError::NoObjectAt {
                        x: p.x,
                        y: p.y,
                        threshold,
                    })
                }
            }
        }
    };
    let others = components::others(&comps, chosen, &outline);
    Ok(Traced {
        shape: outline_to_shape(&outline, params.nodes, width, height)?,
        outline,
        threshold: Some(threshold),
        inverted: Some(inverted),
        pick: None,
        others: Some(others),
        width,
        height,
    })
}

/// The traced outline smoothed and resampled to `nodes` nodes (steps 5-6 of the module
/// documentation).
fn outline_to_shape(
    outline: &[Point],
    nodes: usize,
    width: u32,
    height: u32,
) -> Result<Shape, ContourError> {
    let perimeter = resample::perimeter(outline);
    let max_nodes = (perimeter / MIN_SPACING).floor() as usize;
    if max_nodes < 3 {
        return Err(ContourError::ObjectTooTiny { perimeter });
    }
    if nodes > max_nodes {
        return Err(ContourError::ObjectTooSmall {
            perimeter,
            nodes,
            max_nodes,
        });
    }
    // Twicing overshoots by a little where the outline follows the image's edge and turns away
    // from it: the smoothed outline is kept on the image.
    let (w, h) = (f64::from(width), f64::from(height));
    let on_image = |p: Point| Point::new(p.x.clamp(0.0, w), p.y.clamp(0.0, h));
    let spacing = perimeter / nodes as f64;
    let mut sigma = SMOOTHING * spacing;
    // First with the corners kept (corners.rs): the stretches between them smoothed on their
    // own and a node on each. Where that leaves chords too uneven (corners a stretch of one
    // and a half spacings apart) or crosses itself, the corner nearest the chord furthest from
    // the mean is let go, one at a time; with none left, the whole outline is smoothed as one.
    let light = smooth::smooth(outline, corners::LIGHT_SIGMA);
    let mut found = corners::find(&light, spacing);
    while !found.is_empty() {
        let smoothed: Vec<Point> = corners::smooth_between(&light, &found, sigma)
            .into_iter()
            .map(on_image)
            .collect();
        let kept: Vec<Point> = found.iter().map(|&i| smoothed[i]).collect();
        let resampled = resample::resample_keeping(&smoothed, nodes, &kept);
        if resample::spacing_ratio(&resampled) <= MAX_CHORD_RATIO
            && !crate::geometry::polyline_self_intersects(&resampled, true)
        {
            return Ok(Shape::new(resampled)?);
        }
        let n = resampled.len();
        let chord = |i: usize| resampled[i].distance(resampled[(i + 1) % n]);
        let mean = (0..n).map(chord).sum::<f64>() / n as f64;
        let worst = (0..n)
            .max_by(|&i, &j| {
                let off = |k: usize| (chord(k) / mean).ln().abs();
                off(i).total_cmp(&off(j))
            })
            .unwrap_or(0);
        let middle = resampled[worst].lerp(resampled[(worst + 1) % n], 0.5);
        let nearest = (0..found.len())
            .min_by(|&i, &j| {
                kept[i]
                    .distance(middle)
                    .total_cmp(&kept[j].distance(middle))
            })
            .unwrap_or(0);
        found.remove(nearest);
    }
    for _ in 0..=SMOOTHING_DOUBLINGS {
        let smoothed: Vec<Point> = smooth::smooth(outline, sigma)
            .into_iter()
            .map(on_image)
            .collect();
        let resampled = resample::resample(&smoothed, nodes);
        if !crate::geometry::polyline_self_intersects(&resampled, true) {
            return Ok(Shape::new(resampled)?);
        }
        sigma *= 2.0;
    }
    Err(ContourError::SelfCrossing { nodes })
}

/// The single grey level of a field whose values all round to it, if so.
fn uniform_level(field: &GreyField) -> Option<u8> {
    let first = threshold::bin(*field.data.first()?);
    field
        .data
        .iter()
        .all(|&g| threshold::bin(g) == first)
        .then_some(first as u8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{contains, distance_to_polyline, signed_area};
    use ::image::{GrayImage, Luma};
    use std::f64::consts::PI;

    /// Anti-aliased rendering: each pixel's grey is its covered fraction mixed between `bg` and
    /// `fg`. Pixels whose 5×5 probe grid is not unanimous are supersampled 16×16, so an edge is
    /// placed to ±1/32 px (features narrower than the probe spacing would be missed; the test
    /// shapes have none).
    fn render(w: u32, h: u32, bg: u8, fg: u8, inside: impl Fn(f64, f64) -> bool) -> GrayImage {
        let coverage = |x: f64, y: f64, s: u32| {
            let mut n = 0;
            for j in 0..s {
                for i in 0..s {
                    let d = |k: u32| (f64::from(k) + 0.5) / f64::from(s);
                    n += u32::from(inside(x + d(i), y + d(j)));
                }
            }
            f64::from(n) / f64::from(s * s)
        };
        GrayImage::from_fn(w, h, |x, y| {
            let (x, y) = (f64::from(x), f64::from(y));
            let mut c = coverage(x, y, 5);
            if c > 0.0 && c < 1.0 || inside(x, y) != inside(x + 1.0, y + 1.0) {
                c = coverage(x, y, 16);
            }
            Luma([(f64::from(bg) + c * (f64::from(fg) - f64::from(bg))).round() as u8])
        })
    }

    fn disc(cx: f64, cy: f64, r: f64) -> impl Fn(f64, f64) -> bool {
        move |x, y| (x - cx).powi(2) + (y - cy).powi(2) < r * r
    }

    fn polygon(poly: Vec<Point>) -> impl Fn(f64, f64) -> bool {
        move |x, y| contains(&poly, Point::new(x, y))
    }

    fn trace(img: GrayImage, params: &ContourParams) -> Result<Traced, ContourError> {
        from_image(&DynamicImage::ImageLuma8(img), params)
    }

    fn with_nodes(nodes: usize) -> ContourParams {
        ContourParams {
            nodes,
            ..ContourParams::default()
        }
    }

    /// The conventions every traced shape must meet: N nodes, counter-clockwise on screen,
    /// chords within a factor 1.5.
    fn check_conventions(t: &Traced, n: usize) {
        assert_eq!(t.shape.len(), n);
        assert!(t.shape.is_counter_clockwise());
        let ratio = resample::spacing_ratio(&t.shape.nodes);
        assert!(ratio <= 1.5, "spacing max/min {ratio}");
        // The traced outline kept for the image morph lies within half a node spacing of
        // every node (the smoothing moves them by less), which the image morph asks of it.
        let spacing = resample::perimeter(&t.shape.nodes) / n as f64;
        for p in &t.shape.nodes {
            let d = distance_to_polyline(*p, &t.outline, true);
            assert!(d <= 0.5 * spacing, "node {p:?} {d} px off the outline");
        }
    }

    #[test]
    fn discs_of_several_radii() {
        // Radius: every node within 0.5 px (the contract; observed ≤ 0.11 px).
        // Area: within 1 % of the N-gon inscribed in the true circle, the most that N nodes on
        // the contour can enclose (πr² less 0.73 % at N = 30, 0.18 % at N = 60); observed
        // ≤ 0.8 % at r = 6 px, ≤ 0.3 % from r = 10 px.
        for (r, n) in [(6.0, 30), (10.0, 60), (25.3, 60), (61.7, 120)] {
            let (cx, cy) = (70.3, 64.8);
            let t = trace(render(140, 130, 0, 255, disc(cx, cy, r)), &with_nodes(n)).unwrap();
            check_conventions(&t, n);
            let c = Point::new(cx, cy);
            let worst = t
                .shape
                .nodes
                .iter()
                .map(|p| (p.distance(c) - r).abs())
                .fold(0.0, f64::max);
            let inscribed = 0.5 * n as f64 * r * r * (2.0 * PI / n as f64).sin();
            let area_err = (t.shape.area() / inscribed - 1.0).abs();
            assert!(worst < 0.5, "r = {r}: radial error {worst}");
            assert!(area_err < 0.01, "r = {r}: area error {area_err}");
            // Three o'clock start, then upwards on screen.
            assert!(t.shape.nodes[0].distance(Point::new(cx + r, cy)) < 0.5);
            assert!(t.shape.nodes[1].y < t.shape.nodes[0].y);
            assert_eq!(t.inverted, Some(false));
        }
    }

    #[test]
    fn rotated_ellipse() {
        let (cx, cy, a, b, phi) = (80.4, 60.7, 50.0, 22.5, 0.5f64);
        let (cs, sn) = (phi.cos(), phi.sin());
        let to_frame = move |x: f64, y: f64| {
            let (dx, dy) = (x - cx, y - cy);
            (cs * dx + sn * dy, -sn * dx + cs * dy)
        };
        let img = render(160, 120, 10, 240, move |x, y| {
            let (u, v) = to_frame(x, y);
            (u / a).powi(2) + (v / b).powi(2) < 1.0
        });
        let t = trace(img, &with_nodes(80)).unwrap();
        check_conventions(&t, 80);
        for p in &t.shape.nodes {
            // Radial distance to the ellipse along the ray from its centre.
            let (u, v) = to_frame(p.x, p.y);
            let rho = u.hypot(v);
            let re = 1.0 / ((u / rho / a).powi(2) + (v / rho / b).powi(2)).sqrt();
            assert!((rho - re).abs() < 0.5, "{p:?}: {}", rho - re);
        }
        let area_err = (t.shape.area() / (PI * a * b) - 1.0).abs();
        assert!(area_err < 0.01, "area error {area_err}");
    }

    #[test]
    fn polygons() {
        let rotated_square: Vec<Point> = (0..4)
            .map(|k| {
                let a = 0.35 + PI / 2.0 * k as f64;
                Point::new(60.2 + 35.0 * a.cos(), 55.9 + 35.0 * a.sin())
            })
            .collect();
        let hexagon: Vec<Point> = (0..6)
            .map(|k| {
                let a = PI / 3.0 * k as f64;
                Point::new(60.5 + 40.0 * a.cos(), 55.5 + 40.0 * a.sin())
            })
            .collect();
        let triangle = vec![
            Point::new(20.3, 95.1),
            Point::new(100.7, 90.2),
            Point::new(55.5, 15.8),
        ];
        let l_shape = vec![
            Point::new(20.5, 20.5),
            Point::new(20.5, 95.5),
            Point::new(95.5, 95.5),
            Point::new(95.5, 70.5),
            Point::new(45.5, 70.5),
            Point::new(45.5, 20.5),
        ];
        for (name, poly) in [
            ("square", rotated_square),
            ("hexagon", hexagon),
            ("triangle", triangle),
            ("L", l_shape),
        ] {
            let truth = signed_area(&poly).abs();
            let t = trace(
                render(120, 115, 0, 255, polygon(poly.clone())),
                &with_nodes(60),
            )
            .unwrap();
            check_conventions(&t, 60);
            let area_err = (t.shape.area() / truth - 1.0).abs();
            // Nodes near a corner cut it (the chord between its neighbours), so the area is
            // checked against the contract only; every node lies on an edge within 0.5 px.
            assert!(area_err < 0.01, "{name}: area error {area_err}");
            for p in &t.shape.nodes {
                let d = distance_to_polyline(*p, &poly, true);
                assert!(d < 0.5, "{name}: node {p:?} is {d} px off");
            }
        }
    }

    #[test]
    fn annulus_hole_is_ignored() {
        let (cx, cy, r_out, r_in) = (50.5, 50.5, 40.0, 20.0);
        let img = render(101, 101, 0, 255, move |x, y| {
            let d2 = (x - cx).powi(2) + (y - cy).powi(2);
            d2 < r_out * r_out && d2 >= r_in * r_in
        });
        let t = trace(img.clone(), &with_nodes(60)).unwrap();
        check_conventions(&t, 60);
        let c = Point::new(cx, cy);
        assert!(t
            .shape
            .nodes
            .iter()
            .all(|p| (p.distance(c) - r_out).abs() < 0.5));
        assert!((t.shape.area() / (PI * r_out * r_out) - 1.0).abs() < 0.01);
        // A click in the hole picks the ring around it.
        let in_hole = ContourParams {
            object: ObjectPick::At(Point::new(cx + 3.0, cy - 2.0)),
            ..with_nodes(60)
        };
        assert_eq!(trace(img, &in_hole).unwrap().shape, t.shape);
    }

    #[test]
    fn shapes_touching_the_border() {
        // A disc cut by the left edge: its contour runs along x = 0 between the cut points.
        let (cx, cy, r) = (10.0, 50.3, 30.0);
        let t = trace(render(100, 100, 0, 255, disc(cx, cy, r)), &with_nodes(60)).unwrap();
        check_conventions(&t, 60);
        // Circle minus the cap beyond x = 0 at distance d = cx from the centre.
        let d: f64 = cx;
        let truth = PI * r * r - (r * r * (d / r).acos() - d * (r * r - d * d).sqrt());
        let area_err = (t.shape.area() / truth - 1.0).abs();
        assert!(area_err < 0.01, "area error {area_err}");
        // On the edge within 1e-3 px: the stretches between the cut's corners come from the
        // lightly smoothed outline (corners.rs), whose twicing overshoots by 1e-4 px beside them.
        let on_edge = t.shape.nodes.iter().filter(|p| p.x.abs() < 1e-3).count();
        assert!(on_edge >= 10, "{on_edge} nodes on the image edge");
        for p in &t.shape.nodes {
            assert!(p.x >= 0.0);
            if p.x > 1e-3 {
                assert!((p.distance(Point::new(cx, cy)) - r).abs() < 0.5, "{p:?}");
            }
        }
        // A square in the image's corner: the traced area is the visible part.
        let t = trace(
            render(60, 50, 255, 0, |x, y| x < 20.4 && y < 30.6),
            &with_nodes(40),
        )
        .unwrap();
        check_conventions(&t, 40);
        assert_eq!(t.inverted, Some(true));
        assert!((t.shape.area() / (20.4 * 30.6) - 1.0).abs() < 0.01);
    }

    /// A large disc on the left, a small square on the right.
    fn two_objects() -> GrayImage {
        let big = disc(40.0, 40.0, 25.0);
        render(120, 80, 0, 255, move |x, y| {
            big(x, y) || ((85.0..105.0).contains(&x) && (30.0..50.0).contains(&y))
        })
    }

    #[test]
    fn the_objects_left_out_are_counted_but_not_specks_or_islands() {
        // The disc and the square: one left out whichever is traced, and the source says so.
        let largest = trace(two_objects(), &with_nodes(40)).unwrap();
        assert_eq!(largest.others, Some(1));
        assert_eq!(largest.source(None).others, Some(1));
        let small = ContourParams {
            object: ObjectPick::At(Point::new(95.0, 40.0)),
            ..with_nodes(40)
        };
        assert_eq!(trace(two_objects(), &small).unwrap().others, Some(1));
        // A ring with a dot in its hole, and specks of 2 × 2 px (under 5 % of the ring's
        // pixels) beside it: nothing is left out, and the source says nothing.
        let ring = disc(40.0, 40.0, 30.0);
        let hole = disc(40.0, 40.0, 18.0);
        let dot = disc(40.0, 40.0, 6.0);
        let img = render(120, 80, 0, 255, move |x, y| {
            let speck = (x - 90.0).rem_euclid(8.0) < 2.0 && (y - 10.0).rem_euclid(8.0) < 2.0;
            (ring(x, y) && !hole(x, y)) || dot(x, y) || (x > 80.0 && speck)
        });
        let alone = trace(img, &with_nodes(40)).unwrap();
        assert_eq!(alone.others, Some(0));
        assert_eq!(alone.source(None).others, None);
        // A pick by colour takes one region by construction.
        assert!(Traced {
            others: None,
            ..alone
        }
        .source(None)
        .others
        .is_none());
    }

    #[test]
    fn two_objects_pick_the_asked_one() {
        let largest = trace(two_objects(), &with_nodes(40)).unwrap();
        assert!(largest.shape.centroid().distance(Point::new(40.0, 40.0)) < 0.5);
        let at = |x, y| ContourParams {
            object: ObjectPick::At(Point::new(x, y)),
            ..with_nodes(40)
        };
        let small = trace(two_objects(), &at(90.5, 41.0)).unwrap();
        assert!(small.shape.centroid().distance(Point::new(95.0, 40.0)) < 0.5);
        assert!((small.shape.area() / 400.0 - 1.0).abs() < 0.01);
        assert_eq!(
            trace(two_objects(), &at(70.0, 10.0)),
            Err(ContourError::NoObjectAt {
                x: 70.0,
                y: 10.0,
                threshold: largest.threshold.unwrap(),
            })
        );
        for (x, y) in [(-1.0, 5.0), (120.0, 5.0), (5.0, 80.0), (f64::NAN, 5.0)] {
            assert!(matches!(
                trace(two_objects(), &at(x, y)),
                Err(ContourError::PointOutside { .. })
            ));
        }
    }

    #[test]
    fn dark_on_light_is_guessed_and_matches_light_on_dark() {
        let light = trace(
            render(90, 90, 0, 255, disc(45.2, 44.7, 30.0)),
            &with_nodes(60),
        )
        .unwrap();
        let dark = trace(
            render(90, 90, 255, 0, disc(45.2, 44.7, 30.0)),
            &with_nodes(60),
        )
        .unwrap();
        assert_eq!((light.inverted, dark.inverted), (Some(false), Some(true)));
        for (p, q) in light.shape.nodes.iter().zip(&dark.shape.nodes) {
            // The two renderings differ only by rounding of the mixed grey levels.
            assert!(p.distance(*q) < 0.02, "{p:?} {q:?}");
        }
        // Forcing the wrong side traces the background's boundary, the image frame, which
        // holds the disc's hole: not the disc.
        let forced = ContourParams {
            invert: Some(false),
            ..with_nodes(60)
        };
        let frame = trace(render(90, 90, 255, 0, disc(45.2, 44.7, 30.0)), &forced).unwrap();
        assert!(frame.shape.area() > 8000.0);
    }

    #[test]
    fn manual_threshold_moves_the_contour() {
        // The right edge at x = 60.25 leaves pixel 59 white (255) and pixel 60 a quarter covered
        // (64): the contour crosses level T + ½ between their centres 59.5 and 60.5 by linear
        // interpolation, 0.285 px in at T = 200 and 0.668 px out at T = 127.
        let img = render(80, 80, 0, 255, |x, y| {
            (20.0..60.25).contains(&x) && (15.0..65.0).contains(&y)
        });
        for t in [200u8, 127] {
            let params = ContourParams {
                threshold: Threshold::Level(t),
                ..with_nodes(40)
            };
            let traced = trace(img.clone(), &params).unwrap();
            assert_eq!(traced.threshold, Some(t));
            // Node 0 is on the right edge, at the centroid's height.
            let x = traced.shape.nodes[0].x;
            let expected = 59.5 + (255.0 - (f64::from(t) + 0.5)) / (255.0 - 64.0);
            assert!((x - expected).abs() < 1e-9, "T = {t}: {x} vs {expected}");
        }
    }

    #[test]
    fn start_node_is_stable() {
        let a = trace(
            render(80, 80, 0, 255, disc(40.0, 40.0, 20.0)),
            &with_nodes(30),
        )
        .unwrap();
        let b = trace(
            render(80, 80, 0, 255, disc(40.3, 40.2, 20.0)),
            &with_nodes(30),
        )
        .unwrap();
        // Node k sits at arc length k·L/N from node 0, and L varies by a few tenths of a pixel
        // with the pixel phase, so nodes drift along the contour by up to that much, never by a
        // node spacing (4.2 px here) as a start on a flat top or side would.
        let shift = Point::new(0.3, 0.2);
        for (p, q) in a.shape.nodes.iter().zip(&b.shape.nodes) {
            assert!((*q - *p - shift).norm() < 0.3, "{p:?} {q:?}");
        }
        // The start moves with the centroid's height, which the boundary's pixel phase moves by
        // a few hundredths of a pixel (observed 0.106 px since the smoothing).
        let start_shift = (b.shape.nodes[0] - a.shape.nodes[0] - shift).norm();
        assert!(start_shift < 0.15, "{start_shift}");
    }

    #[test]
    fn rgba_and_decoded_image_agree() {
        let img = two_objects();
        let rgba = DynamicImage::ImageLuma8(img.clone()).to_rgba8();
        let a = from_rgba(rgba.as_raw(), 120, 80, &with_nodes(50)).unwrap();
        let b = trace(img, &with_nodes(50)).unwrap();
        assert_eq!(a, b);
        assert_eq!(
            from_rgba(&rgba.as_raw()[4..], 120, 80, &with_nodes(50)),
            Err(ContourError::RgbaLength {
                width: 120,
                height: 80,
                expected: 38400,
                got: 38396
            })
        );
        assert_eq!(
            from_rgba(&[], 0, 80, &with_nodes(50)),
            Err(ContourError::EmptyImage {
                width: 0,
                height: 80
            })
        );
    }

    #[test]
    #[cfg(feature = "all-formats")]
    fn noisy_jpeg_photo_of_a_dark_object() {
        // A dark ellipse (grey 60) on a light, unevenly lit background (190-235), Gaussian noise
        // σ = 12 levels, saved as JPEG quality 75 and decoded back.
        let (cx, cy, a, b) = (100.3, 80.6, 60.0, 40.0);
        let mut noise = crate::synth_photo::Noise(0x9e37_79b9_7f4a_7c15);
        let clean = render(200, 160, 255, 0, move |x, y| {
            ((x - cx) / a).powi(2) + ((y - cy) / b).powi(2) < 1.0
        });
        let photo = GrayImage::from_fn(200, 160, |x, y| {
            let cover = 1.0 - f64::from(clean.get_pixel(x, y).0[0]) / 255.0;
            let light = 190.0 + 45.0 * f64::from(x) / 200.0;
            let g = light + cover * (60.0 - light) + 12.0 * noise.normal();
            Luma([g.round().clamp(0.0, 255.0) as u8])
        });
        let mut bytes = Vec::new();
        ::image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 75)
            .encode_image(&photo)
            .unwrap();
        let img = decode(&bytes, &DecodeLimits::default()).unwrap();
        // The analytic shapes' bounds hold here too: observed radial error ≤ 0.26 px and area
        // error 0.17 % with and without blur (the noise is averaged along the contour; JPEG's
        // blocks and the lighting gradient move the edge by less than the interpolation error).
        for blur in [0.0, 1.0] {
            let (radial_tol, area_tol) = (0.5, 0.01);
            let params = ContourParams {
                blur,
                ..with_nodes(60)
            };
            let t = from_image(&img, &params).unwrap();
            check_conventions(&t, 60);
            assert_eq!(
                t.inverted,
                Some(true),
                "dark object guessed from the light border"
            );
            let area_err = (t.shape.area() / (PI * a * b) - 1.0).abs();
            let worst = t
                .shape
                .nodes
                .iter()
                .map(|p| {
                    let (u, v) = (p.x - cx, p.y - cy);
                    let rho = u.hypot(v);
                    let re = 1.0 / ((u / rho / a).powi(2) + (v / rho / b).powi(2)).sqrt();
                    (rho - re).abs()
                })
                .fold(0.0, f64::max);
            assert!(area_err < area_tol, "blur {blur}: area error {area_err}");
            assert!(worst < radial_tol, "blur {blur}: radial error {worst}");
        }
    }

    #[test]
    fn uniform_images_are_refused() {
        for level in [0u8, 255] {
            let img = GrayImage::from_pixel(30, 20, Luma([level]));
            assert_eq!(
                trace(img.clone(), &with_nodes(60)),
                Err(ContourError::UniformImage { level })
            );
            let manual = ContourParams {
                threshold: Threshold::Level(128),
                ..with_nodes(60)
            };
            assert_eq!(
                trace(img, &manual),
                Err(ContourError::UniformImage { level })
            );
        }
    }

    #[test]
    fn no_object_or_no_background() {
        let img = render(40, 40, 100, 200, disc(20.0, 20.0, 10.0));
        let above = |t, invert| ContourParams {
            threshold: Threshold::Level(t),
            invert: Some(invert),
            ..with_nodes(20)
        };
        assert_eq!(
            trace(img.clone(), &above(250, false)),
            Err(ContourError::NoObject {
                threshold: 250,
                side: "above"
            })
        );
        assert_eq!(
            trace(img.clone(), &above(50, false)),
            Err(ContourError::NoBackground {
                threshold: 50,
                side: "above"
            })
        );
        assert_eq!(
            trace(img, &above(50, true)),
            Err(ContourError::NoObject {
                threshold: 50,
                side: "at or below"
            })
        );
    }

    #[test]
    fn node_counts_are_checked() {
        let img = || render(60, 60, 0, 255, disc(30.0, 30.0, 5.0));
        assert_eq!(
            trace(img(), &with_nodes(2)),
            Err(ContourError::TooFewNodes(2))
        );
        assert_eq!(
            trace(img(), &with_nodes(1_000_000)),
            Err(ContourError::TooManyNodes {
                nodes: 1_000_000,
                max: MAX_NODES
            })
        );
        // Perimeter ≈ 2π·5 = 31.4 px carries at most 62 nodes 0.5 px apart.
        match trace(img(), &with_nodes(100)) {
            Err(ContourError::ObjectTooSmall {
                nodes: 100,
                max_nodes,
                perimeter,
            }) => {
                // The traced polyline is a little longer than the circle (pixel-scale wiggle).
                assert!(
                    (perimeter / (2.0 * PI * 5.0) - 1.0).abs() < 0.05,
                    "{perimeter}"
                );
                assert_eq!(max_nodes, (perimeter / MIN_SPACING) as usize);
            }
            other => panic!("{other:?}"),
        }
        // A lone pixel barely above the threshold is a speck a few hundredths of a pixel wide.
        let mut speck = GrayImage::new(20, 20);
        speck.put_pixel(10, 10, Luma([130]));
        let manual = ContourParams {
            threshold: Threshold::Level(127),
            ..with_nodes(3)
        };
        assert!(matches!(
            trace(speck, &manual),
            Err(ContourError::ObjectTooTiny { .. })
        ));
    }

    #[test]
    fn blur_is_checked() {
        for blur in [-1.0, f32::NAN, 20.5] {
            let params = ContourParams {
                blur,
                ..with_nodes(20)
            };
            assert!(matches!(
                trace(two_objects(), &params),
                Err(ContourError::InvalidBlur(_))
            ));
        }
        // A subnormal σ is no blur (the filter would refuse it).
        let tiny = ContourParams {
            blur: 1e-40,
            ..with_nodes(20)
        };
        assert_eq!(
            trace(two_objects(), &tiny),
            trace(two_objects(), &with_nodes(20))
        );
    }

    #[test]
    fn shape_file_from_bytes() {
        let mut bytes = Vec::new();
        DynamicImage::ImageLuma8(two_objects())
            .write_to(
                &mut std::io::Cursor::new(&mut bytes),
                ::image::ImageFormat::Png,
            )
            .unwrap();
        let limits = DecodeLimits::default();
        let file = shape_file(&bytes, Some("two.png"), &with_nodes(40), &limits).unwrap();
        let value: serde_json::Value = serde_json::from_str(&file.to_json()).unwrap();
        assert_eq!(value["format"], "physmorph-shape/1");
        assert_eq!(value["nodes"].as_array().unwrap().len(), 40);
        assert_eq!(value["closed"], true);
        let source = &value["source"];
        assert_eq!(source["image"], "two.png");
        assert_eq!(
            (source["width"].as_u64(), source["height"].as_u64()),
            (Some(120), Some(80))
        );
        assert_eq!(source["inverted"], false);
        assert!(source["threshold"].as_u64().is_some());
        assert!(value["outline"].as_array().is_some_and(|o| o.len() > 40));
        assert_eq!(crate::io::shape_json::parse(&file.to_json()).unwrap(), file);
        // Bad bytes and bad parameters become the crate's error, with a one-line message.
        let errors = [
            shape_file(&[], None, &with_nodes(40), &limits).unwrap_err(),
            shape_file(&bytes[..bytes.len() / 2], None, &with_nodes(40), &limits).unwrap_err(),
            shape_file(b"GIF89a", None, &with_nodes(40), &limits).unwrap_err(),
            shape_file(&bytes, None, &with_nodes(1), &limits).unwrap_err(),
        ];
        assert!(matches!(errors[0], crate::Error::Image(_)));
        assert!(matches!(errors[1], crate::Error::Image(_)));
        assert!(matches!(errors[2], crate::Error::Image(_)));
        assert!(matches!(errors[3], crate::Error::Contour(_)));
        for e in errors {
            let m = e.to_string();
            assert!(!m.contains('\n') && m.ends_with(')'), "{m}");
        }
    }

    #[test]
    fn params_serde() {
        let p = ContourParams {
            nodes: 80,
            threshold: Threshold::Level(90),
            invert: Some(true),
            object: ObjectPick::At(Point::new(3.0, 4.5)),
            blur: 1.0,
            pick: None,
        };
        let v = serde_json::to_value(p).unwrap();
        assert_eq!(
            v,
            serde_json::json!({"nodes": 80, "threshold": {"level": 90}, "invert": true,
                               "object": {"at": [3.0, 4.5]}, "blur": 1.0})
        );
        assert_eq!(serde_json::from_value::<ContourParams>(v).unwrap(), p);
        let d: ContourParams = serde_json::from_str(r#"{"nodes": 30}"#).unwrap();
        assert_eq!(d, with_nodes(30));
        assert_eq!(
            serde_json::to_value(ContourParams::default()).unwrap()["object"],
            "largest"
        );
    }
    /// The radial distance of p to the ellipse (centre c, semi-axes a, b, turned by phi
    /// clockwise on screen) along the ray from its centre.
    fn ellipse_radial_error(p: Point, c: Point, a: f64, b: f64, phi: f64) -> f64 {
        let d = p - c;
        let (u, v) = (
            phi.cos() * d.x + phi.sin() * d.y,
            -phi.sin() * d.x + phi.cos() * d.y,
        );
        let rho = u.hypot(v);
        rho - 1.0 / ((u / rho / a).powi(2) + (v / rho / b).powi(2)).sqrt()
    }

    #[test]
    fn committed_fixtures_trace_to_their_documented_shapes() {
        // tests/fixtures/README.md and examples/make_fixtures.rs give these values.
        let limits = DecodeLimits::default();
        let read = |bytes: &[u8]| decode(bytes, &limits).unwrap();
        let params = with_nodes(60);

        let ellipse = read(include_bytes!("../../../tests/fixtures/ellipse.png"));
        let t = from_image(&ellipse, &params).unwrap();
        check_conventions(&t, 60);
        let (c, phi) = (Point::new(80.5, 60.25), 20f64.to_radians());
        for p in &t.shape.nodes {
            assert!(
                ellipse_radial_error(*p, c, 50.0, 30.0, phi).abs() < 0.5,
                "{p:?}"
            );
        }
        assert!((t.shape.area() / (PI * 50.0 * 30.0) - 1.0).abs() < 0.01);

        let star = read(include_bytes!("../../../tests/fixtures/star.png"));
        let t = from_image(&star, &params).unwrap();
        check_conventions(&t, 60);
        let outline: Vec<Point> = (0..10)
            .map(|k| {
                let r = if k % 2 == 0 { 52.0 } else { 24.0 };
                let a = PI * f64::from(k) / 5.0;
                Point::new(80.0 + r * a.sin(), 62.0 - r * a.cos())
            })
            .collect();
        // The corners are kept (corners.rs), the sides between them smoothed on their own:
        // observed ≤ 0.54 px from the star within 6 px of a vertex, where the image's
        // anti-aliased edge itself rounds the 36° tips, ≤ 0.06 px elsewhere.
        for p in &t.shape.nodes {
            let near_vertex = outline.iter().any(|q| q.distance(*p) < 6.0);
            let tolerance = if near_vertex { 0.75 } else { 0.25 };
            assert!(
                distance_to_polyline(*p, &outline, true) < tolerance,
                "{p:?}"
            );
        }
        // A node on every corner: observed 0.27-0.39 px from the inner corners and 0.96-1.39 px
        // from the tips, whose half-level line falls short of the tip by up to 0.5 px / sin 18°
        // = 1.6 px; smoothed with the rest of the outline, the nodes missed the tips by
        // 2.2-2.7 px.
        for v in &outline {
            let d = t
                .shape
                .nodes
                .iter()
                .map(|p| p.distance(*v))
                .fold(f64::INFINITY, f64::min);
            assert!(d < 1.5, "vertex {v:?}: {d} px from the nearest node");
        }
        // The traced outline is as close to the star as the nodes are.
        for p in &t.outline {
            let near_vertex = outline.iter().any(|q| q.distance(*p) < 6.0);
            let tolerance = if near_vertex { 0.75 } else { 0.25 };
            assert!(
                distance_to_polyline(*p, &outline, true) < tolerance,
                "{p:?}"
            );
        }
        // Observed 0.3 %: the relaxed spacing puts nodes close to the tips.
        let area_err = (t.shape.area() / signed_area(&outline).abs() - 1.0).abs();
        assert!(area_err < 0.01, "star area error {area_err}");

        #[cfg(feature = "all-formats")]
        {
            let blob = read(include_bytes!(
                "../../../tests/fixtures/dark_blob_noisy.jpg"
            ));
            let t = from_image(&blob, &params).unwrap();
            check_conventions(&t, 60);
            assert_eq!(t.inverted, Some(true));
            let c = Point::new(100.5, 75.5);
            for p in &t.shape.nodes {
                assert!(
                    ellipse_radial_error(*p, c, 60.0, 42.0, 0.0).abs() < 0.5,
                    "{p:?}"
                );
            }
            assert!((t.shape.area() / (PI * 60.0 * 42.0) - 1.0).abs() < 0.01);
        }
    }
}
