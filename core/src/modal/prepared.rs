//! Prepared shapes (issue #23): a shape's model and all its modes, built once for one σ and
//! material and reused by the matching, the morph, the teaching views and the exports.
//!
//! The dense modal solve of a shape (eq. 6-8) is most of a morph's time, and a page or a
//! session asks for the same shape's modes many times: to match, to run, to run again with
//! another k or other matches, to show a mode. [`PreparedShapes`] keeps the last few prepared
//! shapes, least recently used first out, within a memory budget, and solves a shape only
//! when no kept one has the same nodes and model.
//!
//! Two requests share a prepared shape when they would build the same model: the same nodes
//! (bit for bit), the same closure, σ in pixels equal to 1e-12 relative (a σ given as a factor
//! of the spacing and the same σ given in pixels build one model), the same material and the
//! same rigid-mode treatment.

use super::{ModalError, Modes};
use crate::fem::{FemError, Model, ModelParams};
use crate::geometry::Shape;
use std::sync::Arc;

/// Relative tolerance on σ in pixels under which two requests build the same model: σ given
/// as a factor is multiplied out by the shape's mean spacing, and the same σ reached by
/// another route (matching's common σ, method.md §3) differs from it by rounding only.
const SIGMA_TOLERANCE: f64 = 1e-12;

/// Why a shape could not be prepared: its model, or its modes.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PrepareError {
    /// The finite-element model could not be built.
    #[error(transparent)]
    Fem(#[from] FemError),
    /// The modal problem could not be solved.
    #[error(transparent)]
    Modal(#[from] ModalError),
}

/// A shape with its model under `params` and all 2m of its modes (eq. 6-8).
#[derive(Clone, Debug)]
pub struct PreparedShape {
    /// The shape, in pixels.
    pub shape: Shape,
    /// What the model was built with besides the shape.
    pub params: ModelParams,
    /// σ in pixels that `params` gives for this shape.
    pub sigma_px: f64,
    /// The model (normalised frame, M, K).
    pub model: Model,
    /// All its modes, ω² ascending.
    pub modes: Modes,
}

impl PreparedShape {
    /// Builds the model of `shape` under `params` and solves its modes (one modal solve).
    pub fn new(shape: &Shape, params: &ModelParams) -> Result<PreparedShape, PrepareError> {
        let model = Model::build(shape, params)?;
        let modes = Modes::of(&model)?;
        Ok(PreparedShape {
            shape: shape.clone(),
            params: params.clone(),
            sigma_px: params.sigma.pixels(shape),
            model,
            modes,
        })
    }

    /// True when `shape` under `params` builds this very model.
    pub fn is_for(&self, shape: &Shape, params: &ModelParams) -> bool {
        let sigma = params.sigma.pixels(shape);
        self.shape.closed == shape.closed
            && self.shape.nodes.len() == shape.nodes.len()
            && self
                .shape
                .nodes
                .iter()
                .zip(&shape.nodes)
                .all(|(p, q)| p.x.to_bits() == q.x.to_bits() && p.y.to_bits() == q.y.to_bits())
            && (self.sigma_px - sigma).abs() <= SIGMA_TOLERANCE * sigma.abs()
            && self.params.material == params.material
            && self.params.rigid_modes == params.rigid_modes
    }

    /// Bytes held by its matrices (element coefficients and M's factor m² each, M and K
    /// (2m)² each, modes (2m)²), f64 each: what the budget of [`PreparedShapes`] counts.
    pub fn bytes(&self) -> usize {
        let m = self.shape.nodes.len();
        8 * (2 * m * m + 3 * (2 * m) * (2 * m))
    }
}

/// The last prepared shapes, most recently used last, within a budget of bytes.
#[derive(Debug)]
pub struct PreparedShapes {
    kept: Vec<Arc<PreparedShape>>,
    budget: usize,
    solves: usize,
}

impl PreparedShapes {
    /// An empty set that keeps prepared shapes of at most `budget` bytes in all
    /// ([`PreparedShape::bytes`]); the one last used is kept whatever its size.
    pub fn new(budget: usize) -> PreparedShapes {
        PreparedShapes {
            kept: Vec::new(),
            budget,
            solves: 0,
        }
    }

    /// Modal solves this set has made: one per shape it had to prepare.
    pub fn solves(&self) -> usize {
        self.solves
    }

    /// `shape` prepared under `params`: a kept one when there is one, else solved now.
    pub fn get(
        &mut self,
        shape: &Shape,
        params: &ModelParams,
    ) -> Result<Arc<PreparedShape>, PrepareError> {
        if let Some(kept) = self.find(shape, params) {
            return Ok(kept);
        }
        let fresh = Arc::new(PreparedShape::new(shape, params)?);
        self.solves += 1;
        self.keep(fresh.clone());
        Ok(fresh)
    }

    /// Two shapes prepared, each as by [`PreparedShapes::get`]; when neither is kept, both are
    /// solved side by side ([`crate::threads::join`]).
    pub fn pair(
        &mut self,
        (a, pa): (&Shape, &ModelParams),
        (b, pb): (&Shape, &ModelParams),
    ) -> Result<(Arc<PreparedShape>, Arc<PreparedShape>), PrepareError> {
        match (self.find(a, pa), self.find(b, pb)) {
            (None, None) => {
                let (ka, kb) = crate::threads::join(
                    || PreparedShape::new(a, pa),
                    || PreparedShape::new(b, pb),
                );
                let (ka, kb) = (Arc::new(ka?), Arc::new(kb?));
                self.solves += 2;
                self.keep(ka.clone());
                self.keep(kb.clone());
                Ok((ka, kb))
            }
            (ka, kb) => {
                let ka = match ka {
                    Some(k) => k,
                    None => self.get(a, pa)?,
                };
                let kb = match kb {
                    Some(k) => k,
                    None => self.get(b, pb)?,
                };
                Ok((ka, kb))
            }
        }
    }

    /// The kept prepared shape for `shape` under `params`, moved to most recently used.
    fn find(&mut self, shape: &Shape, params: &ModelParams) -> Option<Arc<PreparedShape>> {
        let at = self.kept.iter().position(|k| k.is_for(shape, params))?;
        let found = self.kept.remove(at);
        self.kept.push(found.clone());
        Some(found)
    }

    /// Keeps `fresh` as most recently used, then lets the least recently used go while over
    /// budget.
    fn keep(&mut self, fresh: Arc<PreparedShape>) {
        self.kept.push(fresh);
        while self.kept.len() > 1
            && self.kept.iter().map(|k| k.bytes()).sum::<usize>() > self.budget
        {
            self.kept.remove(0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples;
    use crate::fem::Sigma;
    use crate::geometry::Point;

    fn square(m: usize, shift: f64) -> Shape {
        Shape::new(examples::rounded_square(
            Point::new(100.0 + shift, 100.0),
            50.0,
            m,
        ))
        .unwrap()
    }

    #[test]
    fn an_unchanged_shape_is_solved_once_and_its_modes_are_those_of_a_fresh_solve() {
        let mut kept = PreparedShapes::new(usize::MAX);
        let (a, p) = (square(24, 0.0), ModelParams::default());
        let first = kept.get(&a, &p).unwrap();
        let again = kept.get(&a, &p).unwrap();
        assert!(Arc::ptr_eq(&first, &again));
        assert_eq!(kept.solves(), 1);
        // The same σ in pixels instead of as a factor builds the same model: no second solve.
        let px = ModelParams {
            sigma: Sigma::Absolute(p.sigma.pixels(&a)),
            ..p.clone()
        };
        assert!(Arc::ptr_eq(&first, &kept.get(&a, &px).unwrap()));
        assert_eq!(kept.solves(), 1);
        // What is kept is what a fresh solve gives, exactly: the same computation.
        let fresh = Modes::of(&Model::build(&a, &p).unwrap()).unwrap();
        assert_eq!(first.modes, fresh);
    }

    #[test]
    fn a_moved_node_another_sigma_or_material_is_another_model() {
        let mut kept = PreparedShapes::new(usize::MAX);
        let (a, p) = (square(24, 0.0), ModelParams::default());
        kept.get(&a, &p).unwrap();
        let mut nudged = a.nodes.clone();
        nudged[3].x += 1e-9;
        kept.get(&Shape::new(nudged).unwrap(), &p).unwrap();
        let wider = ModelParams {
            sigma: Sigma::Factor(1.2),
            ..p.clone()
        };
        kept.get(&a, &wider).unwrap();
        let rubber = ModelParams {
            material: crate::fem::Material::preset("rubber").unwrap(),
            ..p.clone()
        };
        kept.get(&a, &rubber).unwrap();
        assert_eq!(kept.solves(), 4);
        // All four are kept: asking again solves nothing.
        kept.get(&a, &p).unwrap();
        kept.get(&a, &rubber).unwrap();
        assert_eq!(kept.solves(), 4);
    }

    #[test]
    fn the_budget_lets_the_least_recently_used_go() {
        let (a, b, c) = (square(20, 0.0), square(20, 5.0), square(20, 9.0));
        let p = ModelParams::default();
        let one = PreparedShape::new(&a, &p).unwrap().bytes();
        // Room for two 20-node shapes.
        let mut kept = PreparedShapes::new(2 * one);
        kept.pair((&a, &p), (&b, &p)).unwrap();
        kept.get(&a, &p).unwrap(); // a is now the most recent
        kept.get(&c, &p).unwrap(); // b goes
        assert_eq!(kept.solves(), 3);
        kept.get(&a, &p).unwrap();
        kept.get(&c, &p).unwrap();
        assert_eq!(kept.solves(), 3);
        kept.get(&b, &p).unwrap();
        assert_eq!(kept.solves(), 4);
        // A budget below one shape still keeps the last one used.
        let mut tight = PreparedShapes::new(0);
        tight.get(&a, &p).unwrap();
        tight.get(&a, &p).unwrap();
        assert_eq!(tight.solves(), 1);
    }

    #[test]
    fn a_shape_that_cannot_be_modelled_is_an_error_and_nothing_is_kept() {
        let mut kept = PreparedShapes::new(usize::MAX);
        let a = square(24, 0.0);
        let bad = ModelParams {
            sigma: Sigma::Factor(-1.0),
            ..ModelParams::default()
        };
        assert!(matches!(kept.get(&a, &bad), Err(PrepareError::Fem(_))));
        assert_eq!(kept.solves(), 0);
        assert!(kept.kept.is_empty());
    }
}
