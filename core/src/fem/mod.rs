//! The physical model: Sclaroff's Gaussian isoparametric element, virtual materials and
//! Rayleigh damping (method.md §1-2).
//!
//! [`Model::build`] composes the pieces: a [`Shape`](crate::Shape) is normalised, its
//! [`Element`] built with σ from [`Sigma`], the [`Material`] mapped into normalised units by
//! [`material::RULE`], and the mass and stiffness matrices assembled. [`Rayleigh`] turns two
//! critical damping ratios into the coefficients of C = α̂ M + β̂ K.

pub mod damping;
pub mod element;
pub mod material;
pub mod model;
pub mod rigid_modes;

pub use damping::Rayleigh;
pub use element::{Element, GradientIntegrals, MAX_CONDITION};
pub use material::{Material, NormalizationRule, PlaneStress, RULE};
pub use model::{Model, ModelParams, Sigma, DEFAULT_SIGMA_FACTOR};
pub use rigid_modes::RigidModes;

use crate::geometry::ShapeError;

/// Why a model could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FemError {
    /// The nodes do not form a valid shape.
    #[error(transparent)]
    Shape(#[from] ShapeError),
    /// σ is zero, negative or not finite.
    #[error("sigma must be {range}, got {0} (give a positive --sigma-factor or --sigma)", range = crate::schema::SIGMA_FACTOR.range())]
    InvalidSigma(f64),
    /// G is too close to singular for f64 (eq. 3, method.md §1).
    #[error(
        "the Gaussian matrix G is numerically singular at sigma = {sigma:.4} (normalised units): \
         cond(G) = {condition:.2e} exceeds {max:.0e} (use a smaller --sigma-factor, or resample \
         the contour so that no two nodes are much closer than sigma)",
        max = MAX_CONDITION
    )]
    IllConditioned {
        /// σ in normalised units.
        sigma: f64,
        /// cond(G), infinite when G is not numerically positive definite.
        condition: f64,
    },
    /// M = ρ A Γ A lost positive definiteness to rounding (method.md §1).
    #[error(
        "the mass matrix is not numerically positive definite at sigma = {sigma:.4} (normalised \
         units) (use a smaller --sigma-factor)"
    )]
    MassNotPositive {
        /// σ in normalised units.
        sigma: f64,
    },
    /// No preset has this name.
    #[error("unknown material '{name}' (choose one of {known}, or give E,nu,rho in SI units)")]
    UnknownMaterial {
        /// The name asked for.
        name: String,
        /// The preset names.
        known: String,
    },
    /// Young's modulus is not positive and finite.
    #[error("Young's modulus E = {0} Pa is out of bounds (give E as {range}, in pascals)", range = crate::schema::YOUNG.range())]
    InvalidYoung(f64),
    /// Poisson's ratio outside (−1, 0.5).
    #[error("Poisson's ratio nu = {0} is out of bounds, where the plane-stress law is not positive definite (give nu as {range})", range = crate::schema::POISSON.range())]
    InvalidPoisson(f64),
    /// Density is not positive and finite.
    #[error("density rho = {0} kg/m^3 is out of bounds (give rho as {range}, in kg/m^3)", range = crate::schema::DENSITY.range())]
    InvalidDensity(f64),
    /// A critical damping ratio is negative or not finite.
    #[error(
        "a critical damping ratio must be {range}, got {0} (give e.g. 0.005,0.03)",
        range = crate::schema::DAMPING_LOW.range()
    )]
    InvalidDampingRatio(f64),
    /// A frequency for the damping ratios is not positive and finite.
    #[error("damping frequencies must be positive finite numbers, got {0} (skip the rigid modes, whose frequency is ~0)")]
    InvalidFrequency(f64),
    /// Both damping ratios are given at the same frequency.
    #[error("the two damping ratios are given at the same frequency {0} (use two distinct modes)")]
    EqualFrequencies(f64),
    /// The ratios would need a negative α̂ or β̂.
    #[error(
        "damping ratios {xi1} at omega {omega1} and {xi2} at omega {omega2} need a negative \
         Rayleigh coefficient, which would feed energy into some modes (bring the two ratios \
         closer together)"
    )]
    NegativeDamping {
        /// Ratio at the first frequency.
        xi1: f64,
        /// First frequency.
        omega1: f64,
        /// Ratio at the second frequency.
        xi2: f64,
        /// Second frequency.
        omega2: f64,
    },
}
