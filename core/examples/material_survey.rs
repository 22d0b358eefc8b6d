//! The measurement behind `fem::material::RULE.stiffness_per_node`: how far each preset lets
//! a shape go towards its target under the paper's loads, statically.
//!
//! With every node matched to the node of the same index and loads R = k (X₂ − X) (eq. 20),
//! the static equilibrium is (K + kI) U = k D with D = X₂ − X₁, so the residual
//! D − U = (K + kI)⁻¹ K D measures how much the material resists the morph, independently of
//! the time integration. Printed per pair, node count and material: the mean residual per
//! node in pixels and the fraction of the way reached. Polyethylene should get within the
//! paper's approach threshold (3.7 px per node) and stiffer presets visibly resist; the figures
//! should hardly change with the node count.
//!
//! Run: `cargo run -p physmorph --release --example material_survey`

use nalgebra::{DMatrix, DVector};
use physmorph::examples;
use physmorph::fem::{Material, Model, ModelParams};
use physmorph::geometry::{Point, Shape};

/// Load constant k of eq. 20, the paper's value.
const K_LOAD: f64 = 1.0;

fn pairs(m: usize) -> Vec<(&'static str, Vec<Point>, Vec<Point>)> {
    let c = Point::new(200.0, 200.0);
    vec![
        (
            "circle-to-ellipse",
            examples::ellipse(c, 110.0, 110.0, 0.0, m),
            examples::ellipse(c, 150.0, 80.0, 0.0, m),
        ),
        (
            "square-to-flower",
            examples::rounded_square(c, 100.0, m),
            examples::flower(c, 110.0, 5, 0.25, m),
        ),
        (
            "rotated-ellipse",
            examples::ellipse(c, 140.0, 70.0, 0.0, m),
            examples::ellipse(Point::new(210.0, 190.0), 140.0, 70.0, 50f64.to_radians(), m),
        ),
    ]
}

fn main() {
    println!("pair               m    material       residual_px  reached");
    for m in [60usize, 120, 240] {
        for (name, a, b) in pairs(m) {
            let shape = Shape::new(a.clone()).expect("example contours are valid");
            for material in Material::presets() {
                let params = ModelParams {
                    material: material.clone(),
                    ..ModelParams::default()
                };
                let model = match Model::build(&shape, &params) {
                    Ok(model) => model,
                    Err(e) => {
                        println!("{name:18} {m:4}  {:12}  error: {e}", material.name);
                        continue;
                    }
                };
                let l = model.frame.scale;
                let d = DVector::from_fn(2 * m, |i, _| {
                    let j = i % m;
                    let delta = b[j] - a[j];
                    (if i < m { delta.x } else { delta.y }) / l
                });
                let system = &model.stiffness + DMatrix::identity(2 * m, 2 * m) * K_LOAD;
                let Some(u) = system.cholesky().map(|c| c.solve(&(&d * K_LOAD))) else {
                    println!(
                        "{name:18} {m:4}  {:12}  K + kI not positive definite",
                        material.name
                    );
                    continue;
                };
                let r = &d - &u;
                let per_node = |v: &DVector<f64>| {
                    (0..m)
                        .map(|i| (v[i] * v[i] + v[m + i] * v[m + i]).sqrt())
                        .sum::<f64>()
                        / m as f64
                };
                println!(
                    "{name:18} {m:4}  {:12}  {:10.2}  {:7.3}",
                    material.name,
                    per_node(&r) * l,
                    1.0 - r.norm() / d.norm()
                );
            }
        }
    }
}
