//! The plain data the morph pictures draw: both shapes, their matches and the intermediate
//! shapes with their per-step quantities. Borrowed slices only, so the renderer does not
//! depend on the dynamics types; the caller builds it from a morph result.

use super::colormap::Scale;
use super::RenderError;
use crate::geometry::Point;
use crate::morph::MorphResult;
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// One intermediate shape of a morph and what was measured on it (method.md §7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepData<'a> {
    /// Node positions in pixels, in the initial shape's node order.
    pub nodes: &'a [Point],
    /// Local strain energy of each node, e_i (eq. 26); may be empty when not colouring by it.
    pub energy_local: &'a [f64],
    /// Global strain energy E = Uᵀ K U (eq. 25, without the ½, as the paper).
    pub energy_global: f64,
    /// Magnitude of the load on each node |R_i| (eq. 20-21); may be empty when not colouring
    /// by it.
    pub charges: &'a [f64],
    /// Mean distance of the nodes to their targets, in pixels.
    pub mean_distance: f64,
}

/// A whole morph as the renderer sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trajectory<'a> {
    /// Initial shape's nodes, in pixels (marked as "initial").
    pub a: &'a [Point],
    /// Target shape's nodes, in pixels (marked as "target").
    pub b: &'a [Point],
    /// Matched node pairs (index into `a`, index into `b`).
    pub pairs: &'a [(usize, usize)],
    /// The intermediate shapes; step 0 is the initial shape.
    pub steps: &'a [StepData<'a>],
    /// Whether the contours are closed (node m-1 adjacent to node 0).
    pub closed: bool,
    /// Unit of the strain energies, printed in legends.
    pub energy_unit: &'a str,
    /// Unit of the loads, printed in legends.
    pub load_unit: &'a str,
}

/// What colours an intermediate shape.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ColorMode {
    /// Each node by its local strain energy (the paper's figures 3 and 7).
    #[default]
    EnergyLocal,
    /// Each shape in one colour, by its global strain energy (figures 2 and 8).
    EnergyGlobal,
    /// Each node by the magnitude of the load on it (figures 11, 12, 14, 15).
    Charges,
}

impl ColorMode {
    /// Every mode, in the order a user interface lists them.
    pub const ALL: [ColorMode; 3] = [
        ColorMode::EnergyLocal,
        ColorMode::EnergyGlobal,
        ColorMode::Charges,
    ];

    /// The name used on the command line (`--color`), in JSON and in the page.
    pub fn name(self) -> &'static str {
        match self {
            ColorMode::EnergyLocal => "energy-local",
            ColorMode::EnergyGlobal => "energy-global",
            ColorMode::Charges => "charges",
        }
    }

    /// The quantity shown, as a legend names it.
    pub fn title(self) -> &'static str {
        match self {
            ColorMode::EnergyLocal => "local strain energy",
            ColorMode::EnergyGlobal => "global strain energy",
            ColorMode::Charges => "load magnitude",
        }
    }

    /// True when each node has its own value (false: one value per step).
    pub fn per_node(self) -> bool {
        !matches!(self, ColorMode::EnergyGlobal)
    }
}

impl FromStr for ColorMode {
    type Err = RenderError;

    fn from_str(s: &str) -> Result<ColorMode, RenderError> {
        ColorMode::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| RenderError::UnknownName {
                kind: "colour mode",
                name: crate::error::one_line(s),
                expected: "energy-local, energy-global or charges",
            })
    }
}

impl<'a> Trajectory<'a> {
    /// Checks what every picture relies on: at least one step, every step with as many nodes
    /// as the initial shape, the per-node values that `color` needs present and finite, and
    /// the pairs inside both shapes.
    pub fn validate(&self, color: ColorMode) -> Result<(), RenderError> {
        if self.steps.is_empty() {
            return Err(RenderError::NoSteps);
        }
        let m = self.a.len();
        finite_points("initial nodes", self.a)?;
        finite_points("target nodes", self.b)?;
        for (k, s) in self.steps.iter().enumerate() {
            length("nodes", k, m, s.nodes.len())?;
            finite_points("step nodes", s.nodes)?;
            match color {
                ColorMode::EnergyLocal => {
                    length("energy_local", k, m, s.energy_local.len())?;
                    finite_values("local strain energy", s.energy_local)?;
                }
                ColorMode::Charges => {
                    length("charges", k, m, s.charges.len())?;
                    finite_values("load magnitude", s.charges)?;
                }
                ColorMode::EnergyGlobal => {
                    finite_values("global strain energy", &[s.energy_global])?
                }
            }
        }
        if let Some(&(i, j)) = self
            .pairs
            .iter()
            .find(|&&(i, j)| i >= m || j >= self.b.len())
        {
            return Err(RenderError::PairOutOfRange {
                a: i,
                b: j,
                m,
                n: self.b.len(),
            });
        }
        Ok(())
    }

    /// The values `color` shows on step `k`: one per node, or one for the whole shape.
    pub fn values(&self, k: usize, color: ColorMode) -> &'a [f64] {
        let s = &self.steps[k];
        match color {
            ColorMode::EnergyLocal => s.energy_local,
            ColorMode::Charges => s.charges,
            ColorMode::EnergyGlobal => std::slice::from_ref(&s.energy_global),
        }
    }

    /// The range of `color`'s values over every step, so that one colour means one value
    /// throughout an animation or an onion skin.
    pub fn scale(&self, color: ColorMode) -> Scale {
        let all = (0..self.steps.len()).flat_map(|k| self.values(k, color).iter().copied());
        Scale::of(all).unwrap_or(Scale { min: 0.0, max: 0.0 })
    }

    /// The unit of `color`'s values.
    pub fn unit(&self, color: ColorMode) -> &'a str {
        match color {
            ColorMode::EnergyLocal | ColorMode::EnergyGlobal => self.energy_unit,
            ColorMode::Charges => self.load_unit,
        }
    }

    /// Mean distance each node moved since the previous step, in pixels (0 for step 0): the
    /// "displacement" of the paper's figure 9.
    pub fn step_displacements(&self) -> Vec<f64> {
        let mut out = vec![0.0];
        for w in self.steps.windows(2) {
            let n = w[1].nodes.len().max(1) as f64;
            let sum: f64 = w[0]
                .nodes
                .iter()
                .zip(w[1].nodes)
                .map(|(p, q)| p.distance(*q))
                .sum();
            out.push(sum / n);
        }
        out.truncate(self.steps.len());
        out
    }
}

fn length(what: &'static str, step: usize, expected: usize, got: usize) -> Result<(), RenderError> {
    if expected == got {
        Ok(())
    } else {
        Err(RenderError::Length {
            what,
            step,
            expected,
            got,
        })
    }
}

fn finite_points(what: &'static str, points: &[Point]) -> Result<(), RenderError> {
    if points.iter().all(|p| p.is_finite()) {
        Ok(())
    } else {
        Err(RenderError::NonFinite { what })
    }
}

fn finite_values(what: &'static str, values: &[f64]) -> Result<(), RenderError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(RenderError::NonFinite { what })
    }
}

/// The renderer's view of a morph's result (method.md §9's frames are drawn from these).
impl MorphResult {
    /// The steps as the renderer takes them ([`StepData`], borrowing this result).
    pub fn step_data(&self) -> Vec<StepData<'_>> {
        self.steps
            .iter()
            .map(|s| StepData {
                nodes: &s.nodes,
                energy_local: &s.energy_local,
                energy_global: s.energy_global,
                charges: &s.charges,
                mean_distance: s.mean_distance,
            })
            .collect()
    }

    /// The whole morph as the renderer takes it: `steps` from [`MorphResult::step_data`], and
    /// the units the legends print.
    pub fn trajectory<'a>(
        &'a self,
        steps: &'a [StepData<'a>],
        energy_unit: &'a str,
        load_unit: &'a str,
    ) -> Trajectory<'a> {
        Trajectory {
            a: &self.a.nodes,
            b: &self.b.nodes,
            pairs: &self.matches.pairs,
            steps,
            closed: self.a.closed,
            energy_unit,
            load_unit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_what_is_wrong() {
        let a = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
        ];
        let e = [0.0, 1.0, 2.0];
        let short = [1.0];
        let steps = [
            StepData {
                nodes: &a,
                energy_local: &e,
                energy_global: 3.0,
                charges: &short,
                mean_distance: 1.0,
            },
            StepData {
                nodes: &a,
                energy_local: &e,
                energy_global: f64::NAN,
                charges: &e,
                mean_distance: 0.5,
            },
        ];
        let t = Trajectory {
            a: &a,
            b: &a,
            pairs: &[(0, 0), (2, 2)],
            steps: &steps,
            closed: true,
            energy_unit: "normalised",
            load_unit: "normalised",
        };
        assert!(t.validate(ColorMode::EnergyLocal).is_ok());
        assert_eq!(
            t.validate(ColorMode::Charges),
            Err(RenderError::Length {
                what: "charges",
                step: 0,
                expected: 3,
                got: 1
            })
        );
        assert!(matches!(
            t.validate(ColorMode::EnergyGlobal),
            Err(RenderError::NonFinite { .. })
        ));
        let bad_pairs = Trajectory {
            pairs: &[(0, 3)],
            ..t
        };
        assert!(matches!(
            bad_pairs.validate(ColorMode::EnergyLocal),
            Err(RenderError::PairOutOfRange { b: 3, .. })
        ));
        let no_steps = Trajectory { steps: &[], ..t };
        assert_eq!(
            no_steps.validate(ColorMode::EnergyLocal),
            Err(RenderError::NoSteps)
        );
        let s = t.scale(ColorMode::EnergyLocal);
        assert_eq!((s.min, s.max), (0.0, 2.0));
    }

    #[test]
    fn step_displacement_is_the_mean_node_motion() {
        let a = [
            Point::new(0.0, 0.0),
            Point::new(4.0, 0.0),
            Point::new(0.0, 4.0),
        ];
        let b = [
            Point::new(3.0, 4.0),
            Point::new(4.0, 0.0),
            Point::new(0.0, 4.0),
        ];
        let step = |nodes| StepData {
            nodes,
            energy_local: &[],
            energy_global: 0.0,
            charges: &[],
            mean_distance: 0.0,
        };
        let steps = [step(&a), step(&b)];
        let t = Trajectory {
            a: &a,
            b: &b,
            pairs: &[],
            steps: &steps,
            closed: true,
            energy_unit: "",
            load_unit: "",
        };
        // Node 0 moves by the 3-4-5 triangle's hypotenuse, the others stay.
        assert_eq!(t.step_displacements(), vec![0.0, 5.0 / 3.0]);
        for c in ColorMode::ALL {
            assert_eq!(c.name().parse::<ColorMode>().unwrap(), c);
        }
    }
}
