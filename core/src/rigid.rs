//! The similarity transform that best maps one set of matched nodes onto another (method.md §8,
//! paper §6.2): rotation about the origin, uniform scale, translation, never a reflection.
//!
//! The estimate is Horn's closed form, which in the plane coincides with Umeyama's: with the
//! centred points written as complex numbers, the best rotation and scale are the argument and
//! modulus of Σ conj(aᵢ) bᵢ / Σ |aᵢ|², and the translation maps the centroid of A onto that of B.
//! Restricting the fit to a rotation (no reflection) is what makes a mirrored input come out as
//! the best proper rotation rather than a flip.
//!
//! Angles follow the image convention of method.md §0: positive turns counter-clockwise *as the
//! image shows it* (y pointing down), as the angles of [`crate::examples`] do.

use crate::geometry::{centroid, Point, Turn};
use serde::{Deserialize, Serialize};

/// Why no similarity could be estimated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigidError {
    /// The two point lists differ in length.
    #[error("{from} source points but {to} target points (give one target per source point)")]
    LengthMismatch {
        /// Number of source points.
        from: usize,
        /// Number of target points.
        to: usize,
    },
    /// A similarity has four degrees of freedom: two pairs at least.
    #[error("a similarity needs at least 2 matched pairs, got {0} (match more nodes)")]
    TooFewPairs(usize),
    /// A coordinate is NaN or infinite.
    #[error(
        "matched point {0} has a non-finite coordinate (every coordinate must be a finite number)"
    )]
    NonFinite(usize),
    /// All source points coincide: rotation and scale are undetermined.
    #[error("the matched source points all coincide (match nodes spread over the shape)")]
    DegenerateSource,
    /// The best fit would shrink the shape to a point.
    #[error(
        "the matched target points all coincide or are unrelated to the source (check the matches)"
    )]
    DegenerateTarget,
}

/// A similarity transform p ↦ s R(θ) p + t of the image plane, in pixels (method.md §8).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Similarity {
    /// Rotation angle θ in radians, counter-clockwise as the image shows it.
    pub angle_rad: f64,
    /// Uniform scale factor s (> 0, dimensionless).
    pub scale: f64,
    /// Translation t in pixels, applied after rotation and scale.
    pub translation: Point,
}

impl Default for Similarity {
    fn default() -> Similarity {
        Similarity::identity()
    }
}

impl Similarity {
    /// The transform that leaves every point where it is.
    pub const fn identity() -> Similarity {
        Similarity {
            angle_rad: 0.0,
            scale: 1.0,
            translation: Point::new(0.0, 0.0),
        }
    }

    /// The image of `p`: s R(θ) p + t.
    pub fn apply(&self, p: Point) -> Point {
        self.linear(p) + self.translation
    }

    /// The images of several points.
    pub fn apply_all(&self, points: &[Point]) -> Vec<Point> {
        points.iter().map(|&p| self.apply(p)).collect()
    }

    /// s R(θ) p without the translation.
    fn linear(&self, p: Point) -> Point {
        self.turn().apply(p) * self.scale
    }

    /// Its rotation R(θ).
    pub fn turn(&self) -> Turn {
        Turn::new(self.angle_rad)
    }

    /// The fraction `t` of the way from the identity (t = 0) to `self` (t = 1): angle and
    /// log-scale interpolated linearly, translation linearly.
    pub fn interpolate(&self, t: f64) -> Similarity {
        Similarity {
            angle_rad: self.angle_rad * t,
            scale: self.scale.powf(t),
            translation: self.translation * t,
        }
    }

    /// The fraction `t` of the way from the identity (t = 0) to `self` (t = 1) turning and
    /// scaling about `pivot`: the pivot moves on the straight line to its image, and
    ///
    /// - the squared scale is interpolated linearly, s_t² = 1 + t (s² − 1), so that the area
    ///   of the shape it carries is the linear blend of the two end areas (issue #11: the
    ///   half-way area against the mean of the ends). Log-scale, s_t = s^t, would give their
    ///   geometric mean instead: half-way, 2s / (1 + s²) of the mean, 0.93 for a shape
    ///   shrinking to 46 % of its area;
    /// - the angle turns in step with the scale, θ_t = θ (s_t − 1) / (s − 1) (θ t when
    ///   s = 1). A node at r from the pivot sweeps s_t |r| dθ as the shape turns by dθ, and
    ///   ds_t/dt ∝ 1 / s_t, so the turn sweeps the same distance in every dt: the nodes keep
    ///   one speed and the shape has covered half its path when its area is half-way. Turned
    ///   linearly in t, a shape turning by 90° while its area halves has covered half its
    ///   path by t ≈ 0.46, where its area is still 2.5 % above the mean of the ends
    ///   (quality.rs takes the half-way state by path travelled, as one sees it).
    ///
    /// About the shape's centroid this is the motion one sees as "turning while moving";
    /// [`Similarity::interpolate`] turns about the image origin, which swings a shape far
    /// from it along an arc.
    pub fn interpolate_about(&self, pivot: Point, t: f64) -> Similarity {
        // s > 0, so 1 + t (s² − 1) lies between 1 and s² for t in [0, 1].
        let scale = (1.0 + t * (self.scale * self.scale - 1.0)).max(0.0).sqrt();
        // Below 1e-9 the quotient is rounding: s = 1 turns linearly, its limit.
        let turned = if (self.scale - 1.0).abs() > 1e-9 {
            (scale - 1.0) / (self.scale - 1.0)
        } else {
            t
        };
        let linear = Similarity {
            angle_rad: self.angle_rad * turned,
            scale,
            translation: Point::default(),
        };
        let moved = pivot.lerp(self.apply(pivot), t);
        Similarity {
            translation: moved - linear.apply(pivot),
            ..linear
        }
    }

    /// The transform undoing `self`: p = R(−θ) (q − t) / s.
    pub fn inverse(&self) -> Similarity {
        let rot = Similarity {
            angle_rad: -self.angle_rad,
            scale: 1.0 / self.scale,
            translation: Point::default(),
        };
        Similarity {
            translation: -rot.apply(self.translation),
            ..rot
        }
    }

    /// Root mean square distance in pixels between the images of `from` and `to`.
    pub fn rms_error(&self, from: &[Point], to: &[Point]) -> f64 {
        let n = from.len().min(to.len());
        if n == 0 {
            return 0.0;
        }
        let sum: f64 = from
            .iter()
            .zip(to)
            .map(|(&a, &b)| (self.apply(a) - b).norm2())
            .sum();
        (sum / n as f64).sqrt()
    }
}

/// The similarity minimising Σ |s R aᵢ + t − bᵢ|² over the pairs (aᵢ, bᵢ) = (`from[i]`, `to[i]`)
/// (Horn 1987 / Umeyama 1991 in the plane, method.md §8). Never returns a reflection.
pub fn estimate(from: &[Point], to: &[Point]) -> Result<Similarity, RigidError> {
    if from.len() != to.len() {
        return Err(RigidError::LengthMismatch {
            from: from.len(),
            to: to.len(),
        });
    }
    if from.len() < 2 {
        return Err(RigidError::TooFewPairs(from.len()));
    }
    if let Some(i) = (0..from.len()).find(|&i| !from[i].is_finite() || !to[i].is_finite()) {
        return Err(RigidError::NonFinite(i));
    }
    let (ca, cb) = (centroid(from), centroid(to));
    // Σ a·b and Σ b×a over centred points: the real and imaginary parts of Σ conj(a) b in the
    // on-screen counter-clockwise convention.
    let (mut dot, mut cross, mut norm_a, mut norm_b) = (0.0, 0.0, 0.0, 0.0);
    for (&a, &b) in from.iter().zip(to) {
        let (a, b) = (a - ca, b - cb);
        dot += a.dot(b);
        cross += b.cross(a);
        norm_a += a.norm2();
        norm_b += b.norm2();
    }
    let extent = ca.norm2().max(cb.norm2()).max(1.0);
    // Below this the centred coordinates are rounding noise of the centroid.
    let negligible = 1e-24 * extent * from.len() as f64;
    if norm_a <= negligible {
        return Err(RigidError::DegenerateSource);
    }
    let modulus = dot.hypot(cross);
    if norm_b <= negligible || modulus <= 1e-12 * (norm_a * norm_b).sqrt() {
        return Err(RigidError::DegenerateTarget);
    }
    let mut s = Similarity {
        angle_rad: cross.atan2(dot),
        scale: modulus / norm_a,
        translation: Point::default(),
    };
    s.translation = cb - s.linear(ca);
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;

    fn contour() -> Vec<Point> {
        examples::flower(Point::new(200.0, 180.0), 90.0, 5, 0.2, 40)
    }

    fn known() -> Similarity {
        Similarity {
            angle_rad: 25f64.to_radians(),
            scale: 1.18,
            translation: Point::new(-31.0, 12.5),
        }
    }

    #[test]
    fn recovers_a_known_similarity_exactly() {
        let a = contour();
        let truth = known();
        let b = truth.apply_all(&a);
        let s = estimate(&a, &b).unwrap();
        // Coordinates are O(300 px); a closed form in f64 is exact to ~1e-13 relative.
        assert!((s.angle_rad - truth.angle_rad).abs() <= 1e-9);
        assert!((s.scale - truth.scale).abs() <= 1e-9);
        assert!((s.translation - truth.translation).norm() <= 1e-9);
        assert!(s.rms_error(&a, &b) <= 1e-9);
    }

    #[test]
    fn angle_follows_the_on_screen_convention() {
        // The rotated-ellipse example turns its ellipse 50° counter-clockwise on screen.
        let p = examples::pair("rotated-ellipse").unwrap();
        let s = estimate(&p.a.nodes, &p.b.nodes).unwrap();
        assert!((s.angle_rad.to_degrees() - 50.0).abs() < 1e-9);
        assert!((s.scale - 1.0).abs() < 1e-12);
    }

    #[test]
    fn degrades_gracefully_with_noise() {
        let a = contour();
        let truth = known();
        let clean = truth.apply_all(&a);
        let mut previous = 0.0;
        for amplitude in [0.5, 2.0, 8.0] {
            // Deterministic pseudo-noise, bounded by `amplitude` pixels.
            let b: Vec<Point> = clean
                .iter()
                .enumerate()
                .map(|(i, &p)| {
                    let t = i as f64;
                    p + Point::new((1.7 * t).sin(), (2.3 * t + 1.0).cos()) * amplitude
                })
                .collect();
            let s = estimate(&a, &b).unwrap();
            let error = (s.angle_rad - truth.angle_rad).abs()
                + (s.scale / truth.scale).ln().abs()
                + (s.translation - truth.translation).norm() / 100.0;
            // Noise of amplitude e on a contour of radius ~100 px moves the estimate by about
            // e/(100 √m); allow a factor of a few.
            assert!(
                error < 0.05 * amplitude / 100.0 * 10.0,
                "{amplitude}: {error}"
            );
            assert!(error > previous * 0.5, "error should grow with the noise");
            previous = error;
            // The fit is the least-squares optimum: no nearby transform does better.
            let base = s.rms_error(&a, &b);
            for d in [1e-4, -1e-4] {
                let turned = Similarity {
                    angle_rad: s.angle_rad + d,
                    ..s
                };
                let scaled = Similarity {
                    scale: s.scale * (1.0 + d),
                    ..s
                };
                assert!(turned.rms_error(&a, &b) >= base);
                assert!(scaled.rms_error(&a, &b) >= base);
            }
        }
    }

    #[test]
    fn a_shape_turning_about_its_centre_is_half_way_by_path_when_its_area_is() {
        // 90° while the area halves (and doubles), pivot fixed: measured as quality.rs does,
        // half-way by the path travelled. Turning linearly in t it read 1.025 of the mean end
        // area both ways; turning in step with the scale, 0.9987: the nodes keep one speed
        // but for the scaling's own radial motion.
        let a = examples::ellipse(Point::new(180.0, 200.0), 120.0, 60.0, 0.35, 48);
        let c = crate::geometry::centroid(&a);
        for area in [0.5, 2.0] {
            let scale = f64::sqrt(area);
            let turn = Similarity {
                angle_rad: std::f64::consts::FRAC_PI_2,
                scale,
                translation: Point::default(),
            };
            // The translation that keeps the centroid in place.
            let s = Similarity {
                translation: c - turn.apply(c),
                ..turn
            };
            let states: Vec<Vec<Point>> = (0..=400)
                .map(|k| s.interpolate_about(c, k as f64 / 400.0).apply_all(&a))
                .collect();
            let progress = crate::quality::progress_by_path(&states);
            let q = crate::quality::Quality::of_trajectory(&states, &progress, true).unwrap();
            assert!(
                (q.halfway_area_ratio - 1.0).abs() < 0.005,
                "area × {area}: {}",
                q.halfway_area_ratio
            );
        }
    }

    #[test]
    fn a_mirror_image_is_not_fitted_by_a_reflection() {
        let a = examples::ellipse(Point::new(180.0, 200.0), 120.0, 60.0, 0.35, 40);
        let mirrored: Vec<Point> = a.iter().map(|p| Point::new(400.0 - p.x, p.y)).collect();
        let s = estimate(&a, &mirrored).unwrap();
        assert!(s.scale > 0.0 && s.scale.is_finite());
        // A proper similarity keeps the orientation: the image of a counter-clockwise contour
        // is still counter-clockwise.
        let image = s.apply_all(&a);
        assert!(crate::geometry::signed_area(&image) < 0.0);
        assert!(crate::geometry::signed_area(&a) < 0.0);
        // And it cannot explain a reflection: the residual is of the size of the shape.
        assert!(s.rms_error(&a, &mirrored) > 10.0);
        // A mirror-symmetric shape has no proper similarity to its mirror image but the
        // collapse to a point: refused rather than returned.
        let flower = contour();
        let flipped: Vec<Point> = flower.iter().map(|p| Point::new(-p.x, p.y)).collect();
        assert_eq!(
            estimate(&flower, &flipped),
            Err(RigidError::DegenerateTarget)
        );
    }

    #[test]
    fn interpolate_and_inverse() {
        let s = known();
        let id = s.interpolate(0.0);
        let p = Point::new(13.0, -7.0);
        assert!((id.apply(p) - p).norm() < 1e-12);
        let full = s.interpolate(1.0);
        assert!((full.apply(p) - s.apply(p)).norm() < 1e-12);
        let half = s.interpolate(0.5);
        assert!((half.scale * half.scale - s.scale).abs() < 1e-12);
        assert!((half.angle_rad * 2.0 - s.angle_rad).abs() < 1e-15);
        // About a pivot: the same ends, the pivot half-way on the straight line at t = ½,
        // and the same turn and scale as about the origin.
        let c = Point::new(200.0, 180.0);
        assert!((s.interpolate_about(c, 0.0).apply(p) - p).norm() < 1e-12);
        assert!((s.interpolate_about(c, 1.0).apply(p) - s.apply(p)).norm() < 1e-9);
        let about = s.interpolate_about(c, 0.5);
        assert!((about.apply(c) - c.lerp(s.apply(c), 0.5)).norm() < 1e-9);
        // The turn keeps step with the scale: the same fraction of each.
        assert!(
            ((about.angle_rad / s.angle_rad) - (about.scale - 1.0) / (s.scale - 1.0)).abs() < 1e-12
        );
        // About a pivot the area (∝ scale²) blends linearly: half-way, the mean of 1 and s².
        for t in [0.25, 0.5, 0.75] {
            let st = s.interpolate_about(c, t).scale;
            let blend = 1.0 + t * (s.scale * s.scale - 1.0);
            assert!((st * st - blend).abs() < 1e-12, "t = {t}");
        }
        let back = s.inverse().apply(s.apply(p));
        assert!((back - p).norm() < 1e-12);
        let json = serde_json::to_value(s).unwrap();
        assert_eq!(json["translation"], serde_json::json!([-31.0, 12.5]));
        assert!(json["angle_rad"].is_f64() && json["scale"].is_f64());
    }

    #[test]
    fn rejects_unusable_pairs() {
        let p = [Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
        assert_eq!(
            estimate(&p, &p[..1]),
            Err(RigidError::LengthMismatch { from: 2, to: 1 })
        );
        assert_eq!(estimate(&p[..1], &p[..1]), Err(RigidError::TooFewPairs(1)));
        let same = [Point::new(3.0, 3.0); 3];
        assert_eq!(
            estimate(&same, &[p[0], p[1], p[0]]),
            Err(RigidError::DegenerateSource)
        );
        assert_eq!(
            estimate(&[p[0], p[1], p[0]], &same),
            Err(RigidError::DegenerateTarget)
        );
        let nan = [Point::new(f64::NAN, 0.0), p[1]];
        assert_eq!(estimate(&nan, &p), Err(RigidError::NonFinite(0)));
    }
}
