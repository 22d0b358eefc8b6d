//! The parameter schema: every parameter of a morph ([`MorphConfig`]) once, with its bounds,
//! unit, equation and help (issue #22).
//!
//! The bounds here are the ones the core enforces: [`Material::validate`](crate::fem::Material),
//! [`Newmark::new`](crate::dynamics::Newmark), the integration's checks, the stop criteria and
//! the morph's work limit all read them from this table, the command line parses its flags
//! with [`Range::parse`], and the page reads [`schema_json`] through the wasm layer for its
//! panel, the embed and the URL. The defaults are not repeated here either: [`schema`] reads
//! them off [`MorphConfig::default`].

use std::fmt;

use serde::Serialize;

use crate::morph::{MorphConfig, MAX_STEPS};

/// The values a number may take: finite, within `min` and `max` (each open or closed, or
/// absent for no bound), and whole when `integer`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Range {
    /// Lower bound, or `None` for none.
    pub min: Option<f64>,
    /// `min` itself is refused (a strictly positive quantity).
    pub min_exclusive: bool,
    /// Upper bound, or `None` for none.
    pub max: Option<f64>,
    /// `max` itself is refused.
    pub max_exclusive: bool,
    /// Only whole numbers.
    pub integer: bool,
}

impl Range {
    /// Every finite number.
    pub const FINITE: Range = Range {
        min: None,
        min_exclusive: false,
        max: None,
        max_exclusive: false,
        integer: false,
    };
    /// Finite numbers ≥ 0.
    pub const NON_NEGATIVE: Range = Range::FINITE.at_least(0.0);
    /// Finite numbers > 0.
    pub const POSITIVE: Range = Range::FINITE.greater_than(0.0);

    /// This range with the closed lower bound `min`.
    pub const fn at_least(self, min: f64) -> Range {
        Range {
            min: Some(min),
            min_exclusive: false,
            ..self
        }
    }

    /// This range with the open lower bound `min`.
    pub const fn greater_than(self, min: f64) -> Range {
        Range {
            min: Some(min),
            min_exclusive: true,
            ..self
        }
    }

    /// This range with the closed upper bound `max`.
    pub const fn at_most(self, max: f64) -> Range {
        Range {
            max: Some(max),
            max_exclusive: false,
            ..self
        }
    }

    /// This range with the open upper bound `max`.
    pub const fn less_than(self, max: f64) -> Range {
        Range {
            max: Some(max),
            max_exclusive: true,
            ..self
        }
    }

    /// This range, whole numbers only.
    pub const fn whole(self) -> Range {
        Range {
            integer: true,
            ..self
        }
    }

    /// Whether `v` lies in the range (NaN and infinities never do).
    pub fn contains(&self, v: f64) -> bool {
        let low = match self.min {
            Some(m) if self.min_exclusive => v > m,
            Some(m) => v >= m,
            None => true,
        };
        let high = match self.max {
            Some(m) if self.max_exclusive => v < m,
            Some(m) => v <= m,
            None => true,
        };
        v.is_finite() && low && high && (!self.integer || v.fract() == 0.0)
    }

    /// Reads `text` as a number of this range, or says what was wrong and what is accepted.
    pub fn parse(&self, text: &str) -> Result<f64, String> {
        match text.trim().parse::<f64>() {
            Ok(v) if self.contains(v) => Ok(v),
            Ok(v) if v.is_finite() => Err(format!("{v} is out of range (give {self})")),
            _ => Err(format!("'{text}' is not a finite number (give {self})")),
        }
    }
}

impl fmt::Display for Range {
    /// What the range accepts, as an error message says it: "a finite number > 0",
    /// "a number in (-1, 0.5)", "a whole number from 0 to 10000".
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.integer {
            "a whole number"
        } else {
            "a finite number"
        })?;
        match (self.min, self.max) {
            (None, None) => Ok(()),
            (Some(lo), None) => write!(f, " {} {lo}", if self.min_exclusive { ">" } else { "≥" }),
            (None, Some(hi)) => write!(f, " {} {hi}", if self.max_exclusive { "<" } else { "≤" }),
            (Some(lo), Some(hi)) if !self.min_exclusive && !self.max_exclusive => {
                write!(f, " from {lo} to {hi}")
            }
            (Some(lo), Some(hi)) => write!(
                f,
                " {} {lo} and {} {hi}",
                if self.min_exclusive { ">" } else { "≥" },
                if self.max_exclusive { "<" } else { "≤" }
            ),
        }
    }
}

/// A bound on one parameter set by another: this value ≥ `factor` × the value of `of`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct AtLeast {
    /// The other parameter's name.
    pub of: &'static str,
    /// Its multiple.
    pub factor: f64,
}

/// What kind of value a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Kind {
    /// A number in `range`; `null` too when `optional` (a criterion switched off, a count
    /// left to its rule), and at least `at_least` when given.
    Number {
        /// The numbers accepted.
        range: Range,
        /// `null` is accepted.
        optional: bool,
        /// A bound relative to another parameter.
        at_least: Option<AtLeast>,
    },
    /// One of these names (the serde names of the configuration's enum).
    Choice {
        /// The names accepted.
        options: &'static [&'static str],
    },
    /// true or false.
    Flag,
}

/// One parameter of [`MorphConfig`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Parameter {
    /// Where it lives in the JSON of `MorphConfig` (physmorph-result/1's `"parameters"`),
    /// dotted, an index for array elements: `"damping.0"`.
    pub name: &'static str,
    /// Its values.
    #[serde(flatten)]
    pub kind: Kind,
    /// Its unit, or "" for a dimensionless one.
    pub unit: &'static str,
    /// The equation or section it enters: the paper's (eq. N, §N) or method.md's.
    pub equation: &'static str,
    /// What it does, one or two sentences.
    pub help: &'static str,
}

impl Parameter {
    /// The range of a number parameter ([`Range::FINITE`] for any other, which never calls it).
    pub const fn range(&self) -> Range {
        match self.kind {
            Kind::Number { range, .. } => range,
            _ => Range::FINITE,
        }
    }

    /// Whether `v` is accepted: within the range (what a caller checks before anything
    /// relative to another parameter).
    pub fn accepts(&self, v: f64) -> bool {
        self.range().contains(v)
    }

    /// The bound relative to another parameter, if any.
    pub const fn at_least(&self) -> Option<AtLeast> {
        match self.kind {
            Kind::Number { at_least, .. } => at_least,
            _ => None,
        }
    }
}

const fn number(
    name: &'static str,
    range: Range,
    unit: &'static str,
    equation: &'static str,
    help: &'static str,
) -> Parameter {
    Parameter {
        name,
        kind: Kind::Number {
            range,
            optional: false,
            at_least: None,
        },
        unit,
        equation,
        help,
    }
}

const fn optional(p: Parameter) -> Parameter {
    match p.kind {
        Kind::Number {
            range, at_least, ..
        } => Parameter {
            kind: Kind::Number {
                range,
                optional: true,
                at_least,
            },
            ..p
        },
        _ => p,
    }
}

const fn choice(
    name: &'static str,
    options: &'static [&'static str],
    equation: &'static str,
    help: &'static str,
) -> Parameter {
    Parameter {
        name,
        kind: Kind::Choice { options },
        unit: "",
        equation,
        help,
    }
}

const fn flag(name: &'static str, equation: &'static str, help: &'static str) -> Parameter {
    Parameter {
        name,
        kind: Kind::Flag,
        unit: "",
        equation,
        help,
    }
}

/// σ as a multiple of the mean node spacing.
pub const SIGMA_FACTOR: Parameter = number(
    "sigma.factor",
    Range::POSITIVE,
    "node spacings",
    "eq. 1",
    "Width σ of the Gaussian interpolants of the element, as a multiple of the mean node spacing.",
);
/// σ in pixels, instead of [`SIGMA_FACTOR`].
pub const SIGMA_ABSOLUTE: Parameter = number(
    "sigma.absolute",
    Range::POSITIVE,
    "px",
    "eq. 1",
    "Width σ of the Gaussian interpolants of the element in pixels, instead of a multiple of the node spacing.",
);
/// Young's modulus E.
pub const YOUNG: Parameter = number(
    "material.E",
    Range::POSITIVE,
    "Pa",
    "eq. 3, method.md §1",
    "Stiffness of the virtual material in the plane-stress law; mapped to normalised units (method.md §1).",
);
/// Poisson's ratio ν: the plane-stress matrix is positive definite for −1 < ν < ½.
pub const POISSON: Parameter = number(
    "material.nu",
    Range::FINITE.greater_than(-1.0).less_than(0.5),
    "",
    "eq. 3",
    "Lateral contraction of the material; the plane-stress law is positive definite only strictly between −1 and 0.5.",
);
/// Density ρ.
pub const DENSITY: Parameter = number(
    "material.rho",
    Range::POSITIVE,
    "kg/m³",
    "eq. 14",
    "Mass density of the material in the mass matrix M.",
);
/// The stiffness constant k of the loads; no upper bound (a large k diverges with explicit
/// loads, which the morph reports as a stop).
pub const K: Parameter = number(
    "k",
    Range::NON_NEGATIVE,
    "normalised force per normalised length",
    "eq. 20-21",
    "Spring constant of the attraction pulling matched nodes to their partners: R = k M̂ (X₂ − X) with consistent loads, k (X₂ − X) with nodal ones.",
);
/// The time step Δt.
pub const DT: Parameter = number(
    "dt",
    Range::POSITIVE,
    "normalised time",
    "eq. 15-16",
    "Step of the Newmark integration.",
);
/// Critical damping ratio ξ₁ at the lowest non-rigid mode.
pub const DAMPING_LOW: Parameter = number(
    "damping.0",
    Range::NON_NEGATIVE,
    "",
    "eq. 5, method.md §2",
    "Critical damping ratio at the lowest non-rigid mode, fixing Rayleigh's C = α̂M + β̂K; the paper uses 0.5 % to 3 %.",
);
/// Critical damping ratio ξ₂ at the highest kept mode.
pub const DAMPING_HIGH: Parameter = number(
    "damping.1",
    Range::NON_NEGATIVE,
    "",
    "eq. 5, method.md §2",
    "Critical damping ratio at the highest kept mode.",
);
/// Newmark's α: unconditionally stable for 2α ≥ δ.
pub const NEWMARK_ALPHA: Parameter = Parameter {
    kind: Kind::Number {
        range: Range::FINITE,
        optional: false,
        at_least: Some(AtLeast {
            of: "newmark.delta",
            factor: 0.5,
        }),
    },
    ..number(
        "newmark.alpha",
        Range::FINITE,
        "",
        "eq. 15-17",
        "Newmark's α; ¼ with δ = ½ is the average-acceleration rule. Unconditionally stable for 2α ≥ δ.",
    )
};
/// Newmark's δ: below ½ the scheme amplifies every mode.
pub const NEWMARK_DELTA: Parameter = number(
    "newmark.delta",
    Range::FINITE.at_least(0.5),
    "",
    "eq. 15-17",
    "Newmark's δ, at least ½ (½ adds no numerical damping).",
);
/// Fraction of the modes kept in the superposition.
pub const MODES_FRACTION: Parameter = number(
    "modes_fraction",
    Range::FINITE.greater_than(0.0).at_most(1.0),
    "",
    "eq. 12-13",
    "Fraction of the 2m modes kept in the superposition U = ΦX, lowest first: 1 = all, 0.667 = two thirds.",
);
/// c_X of the initial displacement.
pub const CX: Parameter = number(
    "cx",
    Range::FINITE,
    "",
    "eq. 18, 22",
    "Start part of the way: U⁰ = c_X (X₂ − X₁).",
);
/// c_V of the initial modal velocity.
pub const CV: Parameter = number(
    "cv",
    Range::FINITE,
    "per unit time",
    "eq. 19",
    "Initial modal velocity Ẋ⁰ = c_V X⁰; acts only with c_X ≠ 0.",
);
/// Lowest modes left out of the matching's signatures.
pub const SKIP_LOW: Parameter = number(
    "matching.skip_low",
    Range::NON_NEGATIVE.whole(),
    "modes",
    "eq. 8, method.md §3",
    "Modes left out of the signatures: the lowest are rigid-like.",
);
/// Modes in the matching's signatures.
pub const MATCH_COUNT: Parameter = optional(number(
    "matching.count",
    Range::FINITE.at_least(1.0).whole(),
    "modes",
    "eq. 8-9, method.md §3",
    "Modes in the signatures compared by eq. 9; empty: a quarter of min(2m, 2n).",
));
/// The approach criterion on the summed distance.
pub const STOP_TOTAL: Parameter = optional(number(
    "stop_total",
    Range::NON_NEGATIVE,
    "px",
    "§7, method.md §6",
    "Stop when the summed distance of the nodes to their targets (matched: the partner; unmatched: a point of B) is at most this (the paper: 220 px over 59 nodes; for a target under 50 px RMS radius, this times its radius / 50 px). Empty: off.",
));
/// The approach criterion on the mean distance.
pub const STOP_MEAN: Parameter = optional(number(
    "stop_mean",
    Range::NON_NEGATIVE,
    "px",
    "§7, method.md §6",
    "Stop when the nodes are this close to their targets on average (matched: the partner; unmatched: a point of B) (the paper's 220 px over 59 nodes ≈ 3.7 px; for a target under 50 px RMS radius, this times its radius / 50 px); a settling morph on all of A's modes also waits until no node is farther than twice this. Empty: off.",
));
/// The equilibrium criterion.
pub const EQUILIBRIUM: Parameter = number(
    "equilibrium",
    Range::NON_NEGATIVE,
    "px",
    "eq. 10, method.md §6",
    "Stop when no node moves more than this in one step: dynamic equilibrium reached (for a target under 50 px RMS radius, this times its radius / 50 px).",
);
/// The step limit, at most [`MAX_STEPS`] (docs/limits.md).
pub const MAX_STEPS_PARAM: Parameter = number(
    "max_steps",
    Range::NON_NEGATIVE.at_most(MAX_STEPS as f64).whole(),
    "steps",
    "eq. 15, method.md §6",
    "Stop after this many Newmark steps at most (and at most 5 million node states: steps + 1 times the nodes of A).",
);
/// The divergence criterion.
pub const DIVERGENCE_STEPS: Parameter = number(
    "divergence_steps",
    Range::FINITE.at_least(1.0).whole(),
    "steps",
    "method.md §4",
    "Stop when the summed distance to the targets has reached a new high above its start this many times.",
);

/// Every parameter of [`MorphConfig`], in the order of the README's table.
pub const PARAMETERS: &[Parameter] = &[
    SIGMA_FACTOR,
    SIGMA_ABSOLUTE,
    YOUNG,
    POISSON,
    DENSITY,
    choice(
        "rigid_modes",
        &["exact", "element"],
        "eq. 6-8, method.md §1",
        "Exact: K projected off the nodal translations and rotation, so the lowest three modes have ω² = 0 and a rigid motion costs no strain energy; element: the paper's, only rigid-like.",
    ),
    K,
    choice(
        "loads",
        &["consistent", "nodal"],
        "eq. 20-21, method.md §5",
        "Consistent: the attraction read as a body force interpolated like the displacement, M̂ = M / mean diag(M); nodal: the paper's literal force on each node.",
    ),
    choice(
        "unmatched",
        &["contour", "paper"],
        "eq. 21, method.md §5",
        "Where unmatched nodes are pulled: contour puts the nodes between two matched neighbours on B's outline between their partners, on B's own nodes there first (its corners when they are fewer), the rest at their shares of the arc, so the morph ends on B's outline; paper is eq. 21, a weighted mean of B's nodes between the partners.",
    ),
    DT,
    DAMPING_LOW,
    DAMPING_HIGH,
    NEWMARK_ALPHA,
    NEWMARK_DELTA,
    MODES_FRACTION,
    CX,
    CV,
    flag(
        "implicit_loads",
        "eq. 16 (beyond the paper)",
        "Treat the attraction implicitly, stable for any k (the paper uses explicit loads R^t).",
    ),
    flag(
        "settle",
        "method.md §6",
        "When the free dynamics has had its first swing without arriving, raise and critically damp the attraction until the shape lands on B (consistent loads only).",
    ),
    flag(
        "self_contact",
        "method.md §6",
        "Keep the in-betweens from crossing themselves: a barrier between non-adjacent parts of the contour, taken implicitly with each step ending simple, released if it holds the shape short of B (consistent loads only).",
    ),
    choice(
        "rigid",
        &["none", "remove", "animate"],
        "§6.2, method.md §8",
        "Remove the similarity between the shapes first, or animate it as a turn and a scaling beside the dynamics.",
    ),
    choice(
        "matching.method",
        &["sequence", "paper", "mutual", "optimal", "ordered"],
        "eq. 9, method.md §3",
        "How the pairs are found: the paper's eq. 9 as written (image axes, mutual best); eq. 9 in the contour frame read by mutual best, an optimal one-to-one assignment, or one that keeps the contour order; or sequence (the default): the contour order kept, nodes of either shape left out where cheaper, on Z plus shape contexts and where each node sits in its shape.",
    ),
    SKIP_LOW,
    MATCH_COUNT,
    STOP_MEAN,
    STOP_TOTAL,
    EQUILIBRIUM,
    MAX_STEPS_PARAM,
    DIVERGENCE_STEPS,
];

/// One parameter with its default, as [`schema_json`] lists it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Entry {
    /// The parameter.
    #[serde(flatten)]
    pub parameter: Parameter,
    /// Its value in [`MorphConfig::default`], `null` where it has none (σ in pixels, when the
    /// default σ is a factor; a criterion off).
    pub default: serde_json::Value,
}

/// Every parameter with its default read off [`MorphConfig::default`].
pub fn schema() -> Vec<Entry> {
    let defaults = serde_json::to_value(MorphConfig::default()).unwrap_or_default();
    PARAMETERS
        .iter()
        .map(|&parameter| Entry {
            parameter,
            default: defaults
                .pointer(&format!("/{}", parameter.name.replace('.', "/")))
                .cloned()
                .unwrap_or(serde_json::Value::Null),
        })
        .collect()
}

/// [`schema`] as JSON: `[{name, kind, range | options, optional, at_least, unit, equation,
/// help, default}, …]`, what the wasm layer hands the page.
pub fn schema_json() -> String {
    serde_json::to_string_pretty(&schema()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::morph::morph;
    use crate::Shape;

    /// Relative step just past a bound: far above f64 rounding of the bounds (all ≤ 1e4) and
    /// far below any bound's own size.
    const EPS: f64 = 1e-9;

    #[test]
    fn every_parameter_is_listed_once_and_every_default_lies_in_its_bounds() {
        let entries = schema();
        for (i, e) in entries.iter().enumerate() {
            assert!(
                entries[..i]
                    .iter()
                    .all(|o| o.parameter.name != e.parameter.name),
                "{} listed twice",
                e.parameter.name
            );
            match (e.parameter.kind, &e.default) {
                (Kind::Number { range, .. }, serde_json::Value::Number(v)) => {
                    assert!(range.contains(v.as_f64().unwrap()), "{}", e.parameter.name)
                }
                (Kind::Number { optional, .. }, serde_json::Value::Null) => assert!(
                    optional || e.parameter.name == "sigma.absolute",
                    "{} has no default",
                    e.parameter.name
                ),
                (Kind::Choice { options }, serde_json::Value::String(s)) => {
                    assert!(options.contains(&s.as_str()), "{}", e.parameter.name)
                }
                (Kind::Flag, serde_json::Value::Bool(_)) => {}
                (k, d) => panic!("{}: {k:?} with default {d}", e.parameter.name),
            }
        }
        // Every field of the configuration's JSON is in the table (sigma's two forms apart).
        let defaults = serde_json::to_value(MorphConfig::default()).unwrap();
        let mut leaves = Vec::new();
        fn walk(v: &serde_json::Value, at: String, out: &mut Vec<String>) {
            match v {
                serde_json::Value::Object(m) if !at.ends_with("material") => {
                    for (k, x) in m {
                        walk(x, [at.as_str(), k].join("."), out)
                    }
                }
                serde_json::Value::Array(a) => {
                    for (i, x) in a.iter().enumerate() {
                        walk(x, format!("{at}.{i}"), out)
                    }
                }
                serde_json::Value::Object(m) => {
                    for k in m.keys().filter(|k| *k != "name") {
                        out.push(format!("{at}.{k}")[1..].to_string())
                    }
                }
                _ => out.push(at[1..].to_string()),
            }
        }
        walk(&defaults, String::new(), &mut leaves);
        for leaf in leaves {
            assert!(
                PARAMETERS.iter().any(|p| p.name == leaf),
                "{leaf} missing from the schema"
            );
        }
    }

    #[test]
    fn every_choice_is_a_value_the_configuration_reads() {
        let defaults = serde_json::to_value(MorphConfig::default()).unwrap();
        for p in PARAMETERS {
            let Kind::Choice { options } = p.kind else {
                continue;
            };
            for option in options.iter().chain(["no-such-option"].iter()) {
                let mut config = defaults.clone();
                *config
                    .pointer_mut(&format!("/{}", p.name.replace('.', "/")))
                    .unwrap() = serde_json::Value::from(*option);
                let read = serde_json::from_value::<MorphConfig>(config);
                assert_eq!(
                    read.is_ok(),
                    *option != "no-such-option",
                    "{}={option}",
                    p.name
                );
            }
        }
    }

    fn square() -> Shape {
        let n = 12;
        let nodes = (0..n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                crate::Point::new(100.0 + 40.0 * t.cos(), 100.0 - 40.0 * t.sin())
            })
            .collect();
        Shape::new(nodes).unwrap()
    }

    /// Whether the morph refused `e` for a parameter out of its bounds (as against a
    /// numerical failure, such as a σ too small for the element to be of use).
    fn out_of_bounds(e: &crate::Error) -> bool {
        use crate::dynamics::DynamicsError;
        use crate::fem::FemError;
        use crate::matching::MatchError;
        matches!(
            e,
            crate::Error::Dynamics(DynamicsError::Parameter { .. })
                | crate::Error::Dynamics(DynamicsError::Newmark(_))
                | crate::Error::Fem(
                    FemError::InvalidSigma(_)
                        | FemError::InvalidYoung(_)
                        | FemError::InvalidPoisson(_)
                        | FemError::InvalidDensity(_)
                        | FemError::InvalidDampingRatio(_)
                )
                | crate::Error::Match(MatchError::EmptyBand)
        )
    }

    /// For each bounded number, the morph does not refuse the bound's inside for its bounds,
    /// and refuses its outside: the table is the validation, not a description of it.
    #[test]
    fn the_morph_accepts_each_bound_and_refuses_just_past_it() {
        let (a, b) = (square(), square());
        let defaults = serde_json::to_value(MorphConfig::default()).unwrap();
        // A configuration that does not parse (a negative count of modes) counts as refused.
        let refused = |name: &str, v: f64| -> bool {
            // Whole values as JSON integers, which the counts (usize) read.
            let v = if v.fract() == 0.0 {
                serde_json::json!(v as i64)
            } else {
                serde_json::json!(v)
            };
            let mut config = defaults.clone();
            if name == "sigma.absolute" {
                config["sigma"] = serde_json::json!({ "absolute": v });
            } else {
                *config
                    .pointer_mut(&format!("/{}", name.replace('.', "/")))
                    .unwrap() = v.clone();
            }
            if name == "newmark.delta" {
                // α follows δ so that only δ's own bound is tested.
                config["newmark"]["alpha"] = v.clone();
            }
            if name == "matching.count" || name == "matching.skip_low" {
                if name == "matching.skip_low" {
                    config["matching"]["count"] = serde_json::json!(1);
                }
                config["matching"]["method"] = serde_json::json!("optimal");
            }
            if name != "max_steps" {
                config["max_steps"] = serde_json::json!(2);
            }
            let Ok(config) = serde_json::from_value::<MorphConfig>(config) else {
                return true;
            };
            morph(&a, &b, None, &config).is_err_and(|e| out_of_bounds(&e))
        };
        for p in PARAMETERS {
            let Kind::Number { range, .. } = p.kind else {
                continue;
            };
            for (bound, exclusive, outward) in [
                (range.min, range.min_exclusive, -1.0),
                (range.max, range.max_exclusive, 1.0),
            ] {
                let Some(bound) = bound else { continue };
                let step = if range.integer {
                    1.0
                } else {
                    EPS * bound.abs().max(1.0)
                };
                let inside = if exclusive {
                    bound - outward * step
                } else {
                    bound
                };
                let outside = if exclusive {
                    bound
                } else {
                    bound + outward * step
                };
                assert!(!refused(p.name, inside), "{} = {inside} refused", p.name);
                assert!(refused(p.name, outside), "{} = {outside} accepted", p.name);
            }
        }
        assert!(refused("newmark.alpha", 0.249), "2α < δ accepted");
        assert!(!refused("newmark.alpha", 0.25), "2α = δ refused");
    }

    #[test]
    fn ranges_say_what_they_accept() {
        assert_eq!(
            POISSON.range().to_string(),
            "a finite number > -1 and < 0.5"
        );
        assert_eq!(K.range().to_string(), "a finite number ≥ 0");
        assert_eq!(
            MAX_STEPS_PARAM.range().to_string(),
            "a whole number from 0 to 10000"
        );
        assert_eq!(K.range().parse(" 2000 "), Ok(2000.0));
        assert!(K.range().parse("-1").unwrap_err().contains("≥ 0"));
        assert!(DT
            .range()
            .parse("x")
            .unwrap_err()
            .contains("not a finite number"));
    }
}
