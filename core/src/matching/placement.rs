//! Where a node sits in its shape: the placement cost that the `sequence` method adds to the
//! modal affinity and the shape contexts (method.md §3, issue #20).
//!
//! Eq. 9 and the shape contexts are blind to the shape's turn: both compare each node with its
//! own neighbourhood, so two outlines can be paired a half turn apart (the top of an L with the
//! foot of a T) at no cost. Between different objects such a pairing asks the morph to turn
//! the body inside out through its own middle, and the in-betweens fold. The placement cost is
//! what flubber's offset search minimises: the squared distance between node i of A and node j
//! of B, both in their shape's normalised frame (centroid at 0, RMS radius 1, method.md §0),
//! P_ij = ‖R â_i − b̂_j‖². R is the turn that carries A's pairs onto B's, found as in one round
//! of ICP ([`turn_for`]): the least-squares turn of the pairs that the cost under a first guess
//! gives. The first guess is the identity (the image's up stays up, as a user morphing one
//! object into another expects), unless the two outlines are the same up to a similarity
//! ([`SAME_SHAPE`]): then it is the turn of the pairs made without placement, so that a shape
//! against its own turned copy is paired with its twins whatever the turn.

use super::criteria;
use crate::geometry::{normalised, Point, Turn};
use nalgebra::DMatrix;

/// Largest [`misfit`] (RMS radii) of the pairs made without placement at which two outlines
/// count as one shape up to a similarity, and their turn is the first guess. Measured on
/// the surveys' pairs: outlines against their own turned, scaled, renumbered copies 0.000;
/// the stretched pairs of [`crate::stretch`] (the same outline under a 20-30 % uneven stretch)
/// 0.05-0.17 (0.46-0.63 where those pairs are wrong); different objects (the 156 pairs of
/// `examples/different_objects_survey.rs`) 0.117 and more.
pub const SAME_SHAPE: f64 = 0.1;

/// The turn R of the placement cost (module docs) for A's nodes `a` and B's `b`, given the
/// pairing cost without placement `local` (m × n), read by the `sequence` criterion
/// ([`criteria::sequence`], `closed` when both contours are).
pub fn turn_for(a: &[Point], b: &[Point], local: &DMatrix<f64>, closed: bool) -> Turn {
    // A turn is a whole-shape quantity: every k-th node of each (at most criteria::COARSE)
    // fixes it as well as all of them, at a fraction of the alignments' cost.
    let (coarse, rm, rn) = criteria::subsample(local, criteria::COARSE);
    let a: Vec<Point> = a.iter().step_by(rm).copied().collect();
    let b: Vec<Point> = b.iter().step_by(rn).copied().collect();
    let own = criteria::sequence(&coarse, closed);
    let own_turn = turn_of(&a, &b, &own);
    let guess = if misfit(&a, &b, &own, own_turn) < SAME_SHAPE {
        own_turn
    } else {
        Turn::new(0.0)
    };
    let total = coarse + cost(&a, &b, guess) * super::PLACEMENT_WEIGHT;
    turn_of(&a, &b, &criteria::sequence(&total, closed))
}

/// The placement cost P (m × n, dimensionless: RMS radii squared) of A's nodes `a` against B's
/// `b` with A turned by `turn` (module docs).
pub fn cost(a: &[Point], b: &[Point], turn: Turn) -> DMatrix<f64> {
    let (pa, pb) = (normalised(a), normalised(b));
    DMatrix::from_fn(pa.len(), pb.len(), |i, j| {
        (turn.apply(pa[i]) - pb[j]).norm2()
    })
}

/// The least-squares turn R (about the centroids, after normalising the scale) that carries
/// A's nodes of `pairs` onto B's: R = argmin Σ ‖R â_i − b̂_j‖², of angle atan2(Σ â_i × b̂_j,
/// Σ â_i · b̂_j) in raw coordinates. The identity when the pairs do not fix a turn (none, or all at the centroid).
pub fn turn_of(a: &[Point], b: &[Point], pairs: &[(usize, usize)]) -> Turn {
    let (pa, pb) = (normalised(a), normalised(b));
    let (mut dot, mut cross) = (0.0, 0.0);
    for &(i, j) in pairs {
        dot += pa[i].dot(pb[j]);
        cross += pa[i].cross(pb[j]);
    }
    if dot == 0.0 && cross == 0.0 || !(dot.is_finite() && cross.is_finite()) {
        return Turn::new(0.0);
    }
    // Turn::new(θ) turns by −θ in raw y-down coordinates (geometry::Turn).
    Turn::new(-cross.atan2(dot))
}

/// The RMS distance (RMS radii) between A's nodes of `pairs`, turned by `turn`, and their
/// partners, both normalised: 0 for a turned, scaled and moved copy paired with its twins.
/// Infinite without pairs.
pub fn misfit(a: &[Point], b: &[Point], pairs: &[(usize, usize)], turn: Turn) -> f64 {
    if pairs.is_empty() {
        return f64::INFINITY;
    }
    let (pa, pb) = (normalised(a), normalised(b));
    let sum: f64 = pairs
        .iter()
        .map(|&(i, j)| (turn.apply(pa[i]) - pb[j]).norm2())
        .sum();
    (sum / pairs.len() as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth;

    #[test]
    fn the_turn_of_a_turned_copy_is_recovered_and_its_twins_cost_nothing() {
        // A star (no turn symmetry below 72°) turned by 0.4 rad, scaled and moved: the pairs
        // (i, i) give back the turn, and with it node i's cost against its twin is rounding.
        let (_, star) = synth::outlines(40)
            .into_iter()
            .find(|(name, _)| *name == "star")
            .expect("the star outline");
        let a = star.nodes;
        let b: Vec<Point> = a
            .iter()
            .map(|&p| Turn::new(0.4).apply(p) * 1.7 + Point::new(30.0, -12.0))
            .collect();
        let pairs: Vec<(usize, usize)> = (0..a.len()).map(|i| (i, i)).collect();
        let turn = turn_of(&a, &b, &pairs);
        let want = Turn::new(0.4);
        assert!((turn.cos - want.cos).abs() < 1e-12 && (turn.sin - want.sin).abs() < 1e-12);
        let p = cost(&a, &b, turn);
        for i in 0..a.len() {
            // 1e-20: squared rounding of unit-size coordinates.
            assert!(p[(i, i)] < 1e-20, "{}", p[(i, i)]);
            assert!(p[(i, (i + 10) % a.len())] > 0.1);
        }
        // Without the turn the twins are apart by 2 sin(0.2) RMS radii on average.
        assert!(cost(&a, &b, Turn::new(0.0))[(0, 0)] > 1e-3);
    }

    #[test]
    fn pairs_that_fix_no_turn_give_the_identity() {
        let a = [Point::new(1.0, 0.0), Point::new(-1.0, 0.0)];
        let turn = turn_of(&a, &a, &[]);
        assert_eq!(turn.apply(Point::new(0.3, 0.4)), Point::new(0.3, 0.4));
    }
}
