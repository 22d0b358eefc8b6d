//! Virtual materials (method.md §1): presets as data, custom materials, the plane-stress
//! constitutive matrix and the one rule that maps physical units into the model's normalised
//! units.
//!
//! The paper models each object "as if made of a virtual material" (polyethylene in its
//! experiments). A material here is Young's modulus E (Pa), Poisson's ratio ν and density
//! ρ (kg/m³). The model lives in normalised coordinates (method.md §0), so physical values are
//! mapped by [`NormalizationRule`]; every constant of that mapping is in [`RULE`].

use super::FemError;
use crate::schema;
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// An isotropic linear-elastic material.
///
/// Serialised as `{"name", "E", "nu", "rho"}` (shared/cli.md). Physical presets are in SI
/// units (Pa, –, kg/m³); after [`Material::normalized`] the same fields hold normalised units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Name of the preset, or `"custom"`.
    pub name: String,
    /// Young's modulus E (Pa for a physical material).
    #[serde(rename = "E")]
    pub young: f64,
    /// Poisson's ratio ν, in (−1, 0.5).
    #[serde(rename = "nu")]
    pub poisson: f64,
    /// Density ρ (kg/m³ for a physical material).
    #[serde(rename = "rho")]
    pub density: f64,
}

/// One row of the preset table: a material and where its values come from.
struct Preset {
    name: &'static str,
    aliases: &'static [&'static str],
    young: f64,
    poisson: f64,
    density: f64,
}

/// The presets, as data. Sources:
/// - polyethylene: high-density polyethylene, the paper's virtual material (it does not say
///   which grade). Callister, *Materials Science and Engineering: An Introduction*, Appendix B:
///   E = 1.08 GPa (Table B.2), ν = 0.46 (Table B.3), ρ = 959 kg/m³ (Table B.1).
/// - rubber: natural rubber at small strain. Ashby & Jones, *Engineering Materials 1*,
///   Table 3.1: E = 0.01–0.1 GPa (we take 0.05 GPa); ν = 0.49 (nearly incompressible; plane
///   stress keeps the constitutive matrix finite as ν → 0.5); ρ = 920 kg/m³ (Callister B.1,
///   polyisoprene).
/// - aluminium: alloy 1100. Callister, Appendix B: E = 69 GPa, ν = 0.33, ρ = 2710 kg/m³.
/// - steel: plain carbon steel 1020. Callister, Appendix B: E = 207 GPa, ν = 0.30,
///   ρ = 7850 kg/m³.
const PRESETS: [Preset; 4] = [
    Preset {
        name: "polyethylene",
        aliases: &["pe", "hdpe"],
        young: 1.08e9,
        poisson: 0.46,
        density: 959.0,
    },
    Preset {
        name: "rubber",
        aliases: &[],
        young: 0.05e9,
        poisson: 0.49,
        density: 920.0,
    },
    Preset {
        name: "aluminium",
        aliases: &["aluminum"],
        young: 69e9,
        poisson: 0.33,
        density: 2710.0,
    },
    Preset {
        name: "steel",
        aliases: &[],
        young: 207e9,
        poisson: 0.30,
        density: 7850.0,
    },
];

/// The mapping of physical material values into the model's normalised units (method.md §1).
///
/// Only the stiffness relative to the loads (k, per node) and the mass relative to k·Δt²
/// shape a morph (method.md §4), so the absolute SI values carry no meaning for the model.
/// The rule has two parts:
///
/// 1. **Relative to a reference** ([`NormalizationRule::apply`], [`Material::normalized`]).
///    The reference material (polyethylene, the paper's) maps to E_n = ρ_n = 1; any other
///    material to its ratios raised to `exponent`: E_n = (E / E_ref)^p, ρ_n = (ρ / ρ_ref)^p,
///    ν unchanged. p < 1 compresses the physical range (steel is 190× stiffer than
///    polyethylene, 14× with p = ½) so that every preset still morphs with the paper's k = 1
///    while the stiff ones visibly resist; p = 1 keeps the physical ratios.
/// 2. **Per node** ([`crate::fem::Model::build`]). A contour element's energy is dominated by
///    the decay of the displacement field across the Gaussians' width, so its frequencies
///    scale as E/(ρσ²) and its mass per node as ρσ·spacing: both change with the node count
///    and σ. The model therefore scales ρ_n by one factor and E_n by another, fixed per model
///    from its own matrices, so that the reference material has a mean diagonal entry of M
///    equal to `mass_per_node` and of K equal to `stiffness_per_node` (with the reference
///    ν). Then a contour of 60 or 600 nodes, at any σ, responds alike to the same per-node
///    loads, and materials differ only by part 1. Physically the two factors are a choice of
///    plate thickness and of time unit per model; the shape of the spectrum is untouched.
///
/// `mass_per_node` sets the pace: the shape reaches its target near the first quarter swing
/// of the attraction, at ω ≈ √(k / mass per node), so the steps scale as √(mass / k).
/// Measured with `examples/morph_survey.rs` (default `MorphConfig`: polyethylene, k = 1,
/// Δt = 1, damping 0.5-3 %, explicit loads, approach at 3.7 px a node; synthetic mild pairs
/// of 60 nodes, true matches; modal matches give the same figures):
///
/// | mass_per_node | pairs reaching the approach | median steps (min-max) | explicit k diverging from |
/// |---|---|---|---|
/// | 100 | 21/21 | 15 (13-15) | 100 |
/// | 60 | 60/60 (seed 7), 30/30 (seed 3), 21/21 (seed 1) | 12 (10-12) | 60 (2/21) |
/// | 55 | 60/60, 29/30, 21/21; modal matches 58/60 | 11 (10-11) | 60 (7/21) |
/// | 50 | 59/60 | 11 (10-11) | – |
/// | 40 | 57/60 | 9 (9-10) | 60 |
///
/// Lighter models are faster, but their first pass more often lands between two steps just
/// outside the threshold, and the lightly damped swing then needs many more steps; 55 keeps
/// ≥ 97 % of mild pairs reaching the target in 11 steps (the paper's 7-10 would need ~35).
/// With 55: k = 0.5, 3, 4 take 15, 7, 6 steps (a few pairs miss their first pass at k ≈ 2-4
/// and need ~100); rubber 11, aluminium 14, steel 19 steps; the prototype of method.md §4 had
/// 100 (14 steps).
///
/// `stiffness_per_node` puts K on the scale of k. Measured with `examples/material_survey.rs` (static equilibrium (K + kI) U = k D under all-matched
/// loads, k = 1, built-in pairs at 60-240 nodes): polyethylene gets within 0.8-2 px per node
/// of the target (95-99 % of the way, inside the paper's 3.7 px approach threshold), rubber
/// within 0.5 px, aluminium 4-12 px and steel 6-19 px (61-86 %), and the figures barely move
/// with the node count. Tune the constants here and nowhere else.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalizationRule {
    /// Name of the reference preset.
    pub reference: &'static str,
    /// Reference Young's modulus E_ref, Pa.
    pub reference_young: f64,
    /// Reference Poisson's ratio, used to fix the stiffness scale of part 2.
    pub reference_poisson: f64,
    /// Reference density ρ_ref, kg/m³.
    pub reference_density: f64,
    /// Compression exponent p applied to the ratios E/E_ref and ρ/ρ_ref.
    pub exponent: f64,
    /// Mean diagonal entry of M (mass per degree of freedom) of the reference material on
    /// every model.
    pub mass_per_node: f64,
    /// Mean diagonal entry of K (stiffness per degree of freedom, in units of the load
    /// constant k) of the reference material on every model.
    pub stiffness_per_node: f64,
}

/// The normalisation rule in force: the only place its constants live.
pub const RULE: NormalizationRule = NormalizationRule {
    reference: "polyethylene",
    reference_young: 1.08e9,
    reference_poisson: 0.46,
    reference_density: 959.0,
    exponent: 0.5,
    mass_per_node: 55.0,
    stiffness_per_node: 0.2,
};

impl NormalizationRule {
    /// Maps a physical material to its values relative to the reference (part 1 of the rule):
    /// E_n = (E/E_ref)^p, ν, ρ_n = (ρ/ρ_ref)^p.
    pub fn apply(&self, m: &Material) -> Material {
        Material {
            name: m.name.clone(),
            young: (m.young / self.reference_young).powf(self.exponent),
            poisson: m.poisson,
            density: (m.density / self.reference_density).powf(self.exponent),
        }
    }
}

/// Plane-stress constitutive constants of an isotropic material (method.md §1):
/// C11 = C22 = E/(1−ν²), C12 = νE/(1−ν²), C33 = E/(2(1+ν)) (the shear modulus).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneStress {
    /// C11 = C22, the normal stiffness.
    pub c11: f64,
    /// C12, the Poisson coupling.
    pub c12: f64,
    /// C33, the shear modulus.
    pub c33: f64,
}

impl Material {
    /// The preset called `name` (case-insensitive; "aluminum" and "pe" are accepted too).
    pub fn preset(name: &str) -> Result<Material, FemError> {
        let wanted = name.trim().to_ascii_lowercase();
        PRESETS
            .iter()
            .find(|p| p.name == wanted || p.aliases.contains(&wanted.as_str()))
            .map(Preset::material)
            .ok_or_else(|| FemError::UnknownMaterial {
                name: crate::error::one_line(name),
                known: PRESETS
                    .iter()
                    .map(|p| p.name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// Every preset, in the order of the table.
    pub fn presets() -> Vec<Material> {
        PRESETS.iter().map(Preset::material).collect()
    }

    /// A material of your own: E in Pa, ν in (−1, 0.5), ρ in kg/m³, named `"custom"`.
    pub fn custom(young: f64, poisson: f64, density: f64) -> Result<Material, FemError> {
        let m = Material {
            name: "custom".to_string(),
            young,
            poisson,
            density,
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks E, ν and ρ against their bounds in [`schema`]: E > 0, ρ > 0 (both finite) and
    /// −1 < ν < 0.5, the range in which the plane-stress matrix is positive definite.
    pub fn validate(&self) -> Result<(), FemError> {
        if !schema::YOUNG.accepts(self.young) {
            return Err(FemError::InvalidYoung(self.young));
        }
        if !schema::POISSON.accepts(self.poisson) {
            return Err(FemError::InvalidPoisson(self.poisson));
        }
        if !schema::DENSITY.accepts(self.density) {
            return Err(FemError::InvalidDensity(self.density));
        }
        Ok(())
    }

    /// This physical material relative to the reference, by part 1 of [`RULE`]
    /// (method.md §1). Apply it once, to SI values; [`crate::fem::Model::build`] applies
    /// part 2.
    pub fn normalized(&self) -> Material {
        RULE.apply(self)
    }

    /// The plane-stress constitutive constants (method.md §1).
    pub fn plane_stress(&self) -> PlaneStress {
        let (e, nu) = (self.young, self.poisson);
        let d = e / (1.0 - nu * nu);
        PlaneStress {
            c11: d,
            c12: nu * d,
            c33: e / (2.0 * (1.0 + nu)),
        }
    }
}

impl Default for Material {
    /// Polyethylene, the paper's virtual material.
    fn default() -> Material {
        PRESETS[0].material()
    }
}

impl FromStr for Material {
    type Err = FemError;

    /// A preset name, or `E,nu,rho` (SI units) for a custom material.
    fn from_str(s: &str) -> Result<Material, FemError> {
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        if parts.len() == 3 {
            let values: Option<Vec<f64>> = parts.iter().map(|p| p.parse().ok()).collect();
            if let Some(v) = values {
                return Material::custom(v[0], v[1], v[2]);
            }
        }
        Material::preset(s)
    }
}

impl Preset {
    fn material(&self) -> Material {
        Material {
            name: self.name.to_string(),
            young: self.young,
            poisson: self.poisson,
            density: self.density,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_found_by_name() {
        for m in Material::presets() {
            m.validate().unwrap();
            assert_eq!(Material::preset(&m.name).unwrap(), m);
            assert_eq!(Material::preset(&m.name.to_uppercase()).unwrap(), m);
        }
        assert_eq!(Material::preset("aluminum").unwrap().name, "aluminium");
        assert_eq!(Material::default().name, RULE.reference);
    }

    #[test]
    fn unknown_and_invalid_materials_are_errors() {
        let e = Material::preset("unobtainium").unwrap_err();
        assert!(matches!(e, FemError::UnknownMaterial { .. }));
        assert!(e.to_string().contains("polyethylene"));
        for nu in [0.5, -1.0, 0.7, f64::NAN] {
            assert!(matches!(
                Material::custom(1e9, nu, 1000.0),
                Err(FemError::InvalidPoisson(_))
            ));
        }
        assert!(matches!(
            Material::custom(0.0, 0.3, 1000.0),
            Err(FemError::InvalidYoung(_))
        ));
        assert!(matches!(
            Material::custom(1e9, 0.3, -1.0),
            Err(FemError::InvalidDensity(_))
        ));
        assert!(Material::custom(1e9, -0.99, 1.0).is_ok());
    }

    #[test]
    fn parses_names_and_custom_triples() {
        assert_eq!("steel".parse::<Material>().unwrap().young, 207e9);
        let c: Material = "2e9, 0.35, 1200".parse().unwrap();
        assert_eq!((c.young, c.poisson, c.density), (2e9, 0.35, 1200.0));
        assert!("1e9,0.6,1000".parse::<Material>().is_err());
        assert!("glass".parse::<Material>().is_err());
    }

    #[test]
    fn serialises_with_the_documented_field_names() {
        let json = serde_json::to_value(Material::default()).unwrap();
        assert_eq!(json["name"], "polyethylene");
        assert_eq!(json["E"], 1.08e9);
        assert_eq!(json["nu"], 0.46);
        assert_eq!(json["rho"], 959.0);
        let back: Material = serde_json::from_value(json).unwrap();
        assert_eq!(back, Material::default());
    }

    #[test]
    fn normalisation_maps_the_reference_and_orders_the_rest() {
        let pe = Material::default().normalized();
        assert_eq!(
            (pe.young, pe.poisson, pe.density),
            (1.0, RULE.reference_poisson, 1.0)
        );
        let n: Vec<Material> = ["rubber", "polyethylene", "aluminium", "steel"]
            .iter()
            .map(|s| Material::preset(s).unwrap().normalized())
            .collect();
        // The rule is monotone: the physical stiffness order survives normalisation.
        assert!(n.windows(2).all(|w| w[0].young < w[1].young));
        let steel = &n[3];
        let expected = (207e9 / 1.08e9f64).powf(RULE.exponent);
        assert!((steel.young - expected).abs() < 1e-12 * expected);
        assert_eq!(steel.poisson, 0.30);
    }

    #[test]
    fn plane_stress_constants() {
        let c = Material::custom(2.0, 0.25, 1.0).unwrap().plane_stress();
        // E/(1-ν²) = 2/0.9375, νE/(1-ν²), E/(2(1+ν)) = 0.8.
        assert!((c.c11 - 2.0 / 0.9375).abs() < 1e-15);
        assert!((c.c12 - 0.25 * 2.0 / 0.9375).abs() < 1e-15);
        assert!((c.c33 - 0.8).abs() < 1e-15);
    }
}
