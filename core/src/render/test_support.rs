//! Synthetic morphs for the renderer's tests: a circle easing into a flower, with energies
//! that grow with the displacement and loads that shrink with the distance left, as in a
//! real morph, but known in closed form.

use super::trajectory::{StepData, Trajectory};
use crate::examples::{ellipse, flower};
use crate::geometry::Point;
use tiny_skia::Pixmap;

/// Owned storage of a trajectory.
#[derive(Clone, Debug)]
pub(crate) struct Owned {
    pub a: Vec<Point>,
    pub b: Vec<Point>,
    pub pairs: Vec<(usize, usize)>,
    pub nodes: Vec<Vec<Point>>,
    pub energy_local: Vec<Vec<f64>>,
    pub energy_global: Vec<f64>,
    pub charges: Vec<Vec<f64>>,
    pub mean_distance: Vec<f64>,
}

impl Owned {
    pub fn steps(&self) -> Vec<StepData<'_>> {
        (0..self.nodes.len())
            .map(|k| StepData {
                nodes: &self.nodes[k],
                energy_local: &self.energy_local[k],
                energy_global: self.energy_global[k],
                charges: &self.charges[k],
                mean_distance: self.mean_distance[k],
            })
            .collect()
    }

    pub fn trajectory<'a>(&'a self, steps: &'a [StepData<'a>]) -> Trajectory<'a> {
        Trajectory {
            a: &self.a,
            b: &self.b,
            pairs: &self.pairs,
            steps,
            closed: true,
            energy_unit: "normalised",
            load_unit: "px",
        }
    }
}

/// A circle of radius 70 at (150, 150) moving into a five-petal flower in `steps` steps
/// (step 0 = the circle), `m` nodes, every node matched.
pub(crate) fn circle_to_flower(m: usize, steps: usize) -> Owned {
    let c = Point::new(150.0, 150.0);
    let a = ellipse(c, 70.0, 70.0, 0.0, m);
    let b = flower(c, 80.0, 5, 0.3, m);
    let mut o = Owned {
        pairs: (0..m).map(|i| (i, i)).collect(),
        nodes: Vec::new(),
        energy_local: Vec::new(),
        energy_global: Vec::new(),
        charges: Vec::new(),
        mean_distance: Vec::new(),
        a,
        b,
    };
    for k in 0..steps {
        let s = k as f64 / (steps - 1).max(1) as f64;
        let s = s * (2.0 - s);
        let nodes: Vec<Point> = o.a.iter().zip(&o.b).map(|(p, q)| p.lerp(*q, s)).collect();
        let e: Vec<f64> = nodes
            .iter()
            .zip(&o.a)
            .map(|(p, q)| (*p - *q).norm2())
            .collect();
        let left: Vec<f64> = nodes
            .iter()
            .zip(&o.b)
            .map(|(p, q)| p.distance(*q))
            .collect();
        o.energy_global.push(e.iter().sum());
        o.mean_distance.push(left.iter().sum::<f64>() / m as f64);
        o.energy_local.push(e);
        o.charges.push(left);
        o.nodes.push(nodes);
    }
    o
}

/// Number of pixels whose colour differs by more than `tol` grey levels in some channel.
pub(crate) fn changed_pixels(p: &Pixmap, q: &Pixmap, tol: u8) -> usize {
    assert_eq!((p.width(), p.height()), (q.width(), q.height()));
    p.data()
        .chunks_exact(4)
        .zip(q.data().chunks_exact(4))
        .filter(|(a, b)| (0..3).any(|k| a[k].abs_diff(b[k]) > tol))
        .count()
}

/// Mean absolute difference of two same-size pixmaps over all RGB channels, in grey levels
/// (for the reference-image comparisons, whose pictures carry text: `font` feature).
#[cfg(feature = "font")]
pub(crate) fn mean_abs_difference(p: &Pixmap, q: &Pixmap) -> f64 {
    assert_eq!((p.width(), p.height()), (q.width(), q.height()));
    let sum: u64 = p
        .data()
        .chunks_exact(4)
        .zip(q.data().chunks_exact(4))
        .map(|(a, b)| (0..3).map(|k| a[k].abs_diff(b[k]) as u64).sum::<u64>())
        .sum();
    sum as f64 / (3 * p.width() as u64 * p.height() as u64) as f64
}
