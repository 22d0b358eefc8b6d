//! The experiment behind `fem::DEFAULT_SIGMA_FACTOR`: for the built-in example contours
//! resampled at several node counts and for several σ factors, prints cond(G), whether M is
//! positive definite, the spread of the spectrum, and how much of the rigid subspace
//! (translations and the rotation about the centroid) the three lowest modes capture.
//!
//! Run: `cargo run -p physmorph --release --example sigma_survey`

use nalgebra::DMatrix;
use physmorph::examples;
use physmorph::fem::{Model, ModelParams, Sigma};
use physmorph::geometry::{Point, Shape};
use physmorph::modal::Modes;

fn contours(m: usize) -> Vec<(&'static str, Vec<Point>)> {
    let c = Point::new(200.0, 200.0);
    vec![
        ("circle", examples::ellipse(c, 110.0, 110.0, 0.0, m)),
        ("ellipse", examples::ellipse(c, 150.0, 80.0, 0.0, m)),
        ("square", examples::rounded_square(c, 100.0, m)),
        ("flower", examples::flower(c, 110.0, 5, 0.25, m)),
        (
            "peanut",
            examples::polar(c, m, |t| 110.0 * (1.0 - 0.55 * (2.0 * t).cos().powi(2))),
        ),
    ]
}

/// Fraction (0..3) of the M-orthonormalised rigid subspace captured by modes 0..3.
fn rigid_capture(model: &Model, modes: &Modes) -> f64 {
    let m = model.len();
    let mut r = DMatrix::zeros(2 * m, 3);
    for (i, p) in model.nodes.iter().enumerate() {
        r[(i, 0)] = 1.0;
        r[(m + i, 1)] = 1.0;
        r[(i, 2)] = -p.y;
        r[(m + i, 2)] = p.x;
    }
    // Gram-Schmidt in the M inner product.
    for j in 0..3 {
        for k in 0..j {
            let (a, b) = (r.column(j).clone_owned(), r.column(k).clone_owned());
            let d = (a.transpose() * &model.mass * &b)[0];
            r.set_column(j, &(a - b * d));
        }
        let a = r.column(j).clone_owned();
        let n = (a.transpose() * &model.mass * &a)[0].sqrt();
        r.set_column(j, &(a / n));
    }
    let low = modes.vectors.columns(0, 3);
    let proj = r.transpose() * &model.mass * low;
    proj.norm_squared()
}

fn main() {
    let counts: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let counts = if counts.is_empty() {
        vec![60, 200, 500, 1000]
    } else {
        counts
    };
    println!("shape    m     factor  cond(G)    w2[0]/w2[3]  w2[3]/w2[max]  rigid(0..3)/3");
    for &m in &counts {
        for (name, nodes) in contours(m) {
            let shape = Shape::new(nodes).expect("example contours are valid");
            for &f in &[0.5, 0.75, 1.0, 1.25, 1.5, 2.0] {
                if m > 200 && f != 1.0 && f != 1.5 {
                    continue;
                }
                let params = ModelParams {
                    sigma: Sigma::Factor(f),
                    ..ModelParams::default()
                };
                match Model::build(&shape, &params) {
                    Err(e) => println!("{name:8} {m:5} {f:6.2}  error: {e}"),
                    Ok(model) => {
                        let cond = model.element.condition_number();
                        match Modes::of(&model) {
                            Err(e) => {
                                println!("{name:8} {m:5} {f:6.2}  {cond:9.2e}  modal error: {e}")
                            }
                            Ok(modes) => {
                                let w = &modes.eigenvalues;
                                println!(
                                    "{name:8} {m:5} {f:6.2}  {cond:9.2e}  {:10.4}  {:12.3e}  {:8.3}",
                                    w[0] / w[3],
                                    w[3] / w[w.len() - 1],
                                    rigid_capture(&model, &modes) / 3.0
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
