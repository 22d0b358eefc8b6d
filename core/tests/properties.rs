//! Property tests (issue #9): over random valid shapes the model and its modes have the
//! properties method.md §1 and §3 promise; over random junk every stage answers with an error,
//! never a panic or a non-finite value.
//!
//! Case counts are modest (32 per property) so that the suite stays fast in debug builds;
//! `PROPTEST_CASES=1000 cargo test --release --test properties` runs a longer search.

use physmorph::contour;
use physmorph::dynamics::Stop;
use physmorph::fem::{Model, ModelParams};
use physmorph::io::shape_json;
use physmorph::matching::{self, MatchError, MatchParams, Matches, Method};
use physmorph::modal::Modes;
use physmorph::morph::{morph, MorphConfig};
use physmorph::{Point, Shape, ShapeError};
use proptest::prelude::*;
use std::f64::consts::TAU;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 32,
        // Failures are turned into regression tests by hand, beside the code they fix.
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A smooth star-shaped contour: r(θ) = R (1 + Σ a_k cos(kθ + φ_k)) with Σ|a_k| ≤ 0.45, so
/// that r stays in [0.55 R, 1.45 R]; `m` nodes at equal angles, then scaled by `size`,
/// turned, and shifted. Such contours are what tracing produces, and σ at one mean spacing
/// keeps G well conditioned on them (fem/model.rs), so the model must build.
fn star(m: usize, harmonics: &[(f64, f64)], size: f64, turn: f64, shift: (f64, f64)) -> Vec<Point> {
    let (s, c) = turn.sin_cos();
    (0..m)
        .map(|i| {
            let t = TAU * i as f64 / m as f64;
            let r = 1.0
                + harmonics
                    .iter()
                    .enumerate()
                    .map(|(k, &(a, phase))| a * ((k as f64 + 2.0) * t + phase).cos())
                    .sum::<f64>();
            let (x, y) = (r * t.cos(), -r * t.sin());
            Point::new(
                size * (c * x - s * y) + shift.0,
                size * (s * x + c * y) + shift.1,
            )
        })
        .collect()
}

prop_compose! {
    fn valid_shape(max_nodes: usize)(
        m in 8usize..=max_nodes,
        harmonics in prop::collection::vec((-0.15f64..0.15, 0.0..TAU), 0..=3),
        size in prop_oneof![0.5f64..5.0, 5.0f64..500.0, 500.0f64..5000.0],
        turn in 0.0..TAU,
        shift in (-2000.0f64..2000.0, -2000.0f64..2000.0),
    ) -> Shape {
        Shape::new(star(m, &harmonics, size, turn, shift)).expect("a smooth star is a valid shape")
    }
}

/// Largest |entry| of a − aᵀ relative to the largest |entry| of a.
fn asymmetry(a: &nalgebra::DMatrix<f64>) -> f64 {
    (a - a.transpose()).amax() / a.amax()
}

proptest! {
    #![proptest_config(config())]

    /// M symmetric positive definite, K symmetric, ΦᵀMΦ = I, eigenvalues finite, ascending and
    /// not negative (method.md §1, §3).
    #[test]
    fn model_and_modes_of_valid_shapes(shape in valid_shape(80)) {
        let model = Model::build(&shape, &ModelParams::default()).expect("model of a smooth star");
        let (mass, stiffness) = (&model.mass, &model.stiffness);
        prop_assert!(mass.iter().chain(stiffness.iter()).all(|v| v.is_finite()));
        // M = ρ A Γ A and K are formed by congruences that are symmetric to rounding; 1e-10
        // relative leaves a wide margin over the ~1e-14 expected at cond(G) ≤ 1e5.
        prop_assert!(asymmetry(mass) < 1e-10, "M asymmetry {}", asymmetry(mass));
        prop_assert!(asymmetry(stiffness) < 1e-10, "K asymmetry {}", asymmetry(stiffness));
        prop_assert!(nalgebra::Cholesky::new(mass.clone()).is_some(), "M is not positive definite");

        let modes = Modes::of(&model).expect("modes of a smooth star");
        let n = model.dof();
        prop_assert_eq!(modes.len(), n);
        prop_assert!(modes.eigenvalues.iter().all(|w| w.is_finite() && *w >= 0.0));
        prop_assert!(modes.eigenvalues.windows(2).all(|w| w[0] <= w[1]));
        let phi = &modes.vectors;
        prop_assert!(phi.iter().all(|v| v.is_finite()));
        let gram = phi.transpose() * mass * phi;
        let err = (gram - nalgebra::DMatrix::<f64>::identity(n, n)).amax();
        // The Cholesky reduction is backward stable: ‖ΦᵀMΦ − I‖ ~ n ε cond(M); 1e-8 is the
        // modal module's own tolerance with a margin.
        prop_assert!(err < 1e-8, "|PhiT M Phi - I| = {err:e}");
    }

    /// The model does not depend on where the shape is, how large, or how it is turned only
    /// through its normalised nodes: M's spectrum is the same at every size and position.
    #[test]
    fn model_is_invariant_to_position_and_size(
        m in 8usize..=40,
        harmonics in prop::collection::vec((-0.15f64..0.15, 0.0..TAU), 0..=3),
        size in 0.5f64..5000.0,
        shift in (-2000.0f64..2000.0, -2000.0f64..2000.0),
    ) {
        let a = Shape::new(star(m, &harmonics, 100.0, 0.0, (0.0, 0.0))).unwrap();
        let b = Shape::new(star(m, &harmonics, size, 0.0, shift)).unwrap();
        let ma = Model::build(&a, &ModelParams::default()).unwrap();
        let mb = Model::build(&b, &ModelParams::default()).unwrap();
        // Both see the same normalised nodes up to rounding of the scaling (~1e-13).
        let d = (&ma.mass - &mb.mass).amax() / ma.mass.amax();
        prop_assert!(d < 1e-8, "mass differs by {d:e}");
        let d = (&ma.stiffness - &mb.stiffness).amax() / ma.stiffness.amax();
        prop_assert!(d < 1e-8, "stiffness differs by {d:e}");
    }

    /// Modal matching of two random smooth shapes either gives valid matches or a clear
    /// error; pairs are in range and unique.
    #[test]
    fn matching_random_pairs_gives_valid_matches_or_errors(
        a in valid_shape(30),
        b in valid_shape(30),
        method in prop::sample::select(Method::ALL.to_vec()),
    ) {
        let params = MatchParams { method, ..MatchParams::default() };
        match matching::match_shapes(&a, &b, &ModelParams::default(), &params) {
            Ok(found) => {
                let again = Matches::given(found.pairs.clone(), a.len(), b.len());
                prop_assert!(again.is_ok(), "{:?}", again);
                prop_assert!(found.costs.iter().all(|c| c.is_finite()));
            }
            Err(e) => prop_assert!(e.to_string().ends_with(')'), "{e}"),
        }
    }
}

proptest! {
    #![proptest_config(config())]

    /// The default morph of two random smooth shapes (issue #19) arrives: it stops by the
    /// approach criterion, within the threshold, with finite steps only. The one error it may
    /// give is the one named here: mutual-best matching finding fewer than two pairs.
    #[test]
    fn the_default_morph_of_random_smooth_shapes_arrives(
        a in valid_shape(40),
        b in valid_shape(40),
    ) {
        let config = MorphConfig::default();
        match morph(&a, &b, None, &config) {
            Ok(r) => {
                prop_assert_eq!(r.stop, Stop::Approach, "{} steps", r.steps.len());
                let last = r.steps.last().unwrap();
                prop_assert!(last.mean_distance <= 3.7, "{}", last.mean_distance);
                prop_assert!(r.steps.iter().all(|s| s.nodes.iter().all(|p| p.is_finite())));
            }
            Err(e) => prop_assert!(
                matches!(e, physmorph::Error::Match(MatchError::TooFewMatched { .. })),
                "{e:?}"
            ),
        }
    }
}

/// A jagged mask in a 160 × 160 picture. The star-shaped region about (80, 80) whose edge
/// lies at r = R (1 + Σ a_k cos(kθ + φ_k)) + ρ, every pixel drawing its own ρ uniformly in
/// [−j, j] px (a ragged edge of specks and notches); `spikes` tufts sticking out of the edge,
/// one or two pixels wide, up to 40 px long, leaning up to 75° off the radial direction and
/// curling by up to 0.2 rad/px (the edge overhangs, as fur does; a star-shaped edge alone
/// never makes evenly spaced nodes cross); and `inlets` cuts into it, two pixels wide and up
/// to half the local radius deep (the centre stays on the object). Without the smoothing,
/// these masks' contours at 120 nodes cross themselves within a hundred cases. With `colour`,
/// object and background are a red and a green, each with noise of ±20 levels a channel,
/// picked by colour at the centre; otherwise white on black, thresholded.
fn jagged_picture(
    radius: f64,
    harmonics: &[(f64, f64)],
    jag: f64,
    spikes: usize,
    inlets: usize,
    seed: u64,
    colour: bool,
) -> image::RgbImage {
    let mut state = seed | 1;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let edge = |t: f64| {
        radius
            * (1.0
                + harmonics
                    .iter()
                    .enumerate()
                    .map(|(k, &(a, phase))| a * ((k as f64 + 2.0) * t + phase).cos())
                    .sum::<f64>())
    };
    let (w, h) = (160u32, 160u32);
    let mut inside = vec![false; (w * h) as usize];
    for y in 0..h {
        for x in 0..w {
            let (dx, dy) = (f64::from(x) + 0.5 - 80.0, f64::from(y) + 0.5 - 80.0);
            let rho = jag * (2.0 * uniform() - 1.0);
            inside[(y * w + x) as usize] = dx.hypot(dy) < edge(dy.atan2(dx)) + rho;
        }
    }
    for k in 0..spikes + inlets {
        let inlet = k >= spikes;
        let t = TAU * uniform();
        let length = if inlet { 0.5 * edge(t) } else { 40.0 } * uniform();
        let mut lean = t + 75f64.to_radians() * (2.0 * uniform() - 1.0);
        let curl = 0.2 * (2.0 * uniform() - 1.0);
        let thick = uniform() < 0.5;
        let (r0, dir) = if inlet {
            (edge(t) + 2.0, -1.0)
        } else {
            (edge(t) - 1.0, 1.0)
        };
        let (mut x, mut y) = (80.0 + r0 * t.cos(), 80.0 + r0 * t.sin());
        let mut s = 0.0;
        while s < length {
            x += dir * 0.5 * lean.cos();
            y += dir * 0.5 * lean.sin();
            lean += 0.5 * curl;
            // Tufts one or two pixels thick; inlets two, or the object's 8-connected pixels
            // would join across a diagonal cut.
            let width = if inlet { 4 } else { 1 + usize::from(thick) };
            for (dx, dy) in [(0.0, 0.0), (0.7, 0.7), (1.0, 0.0), (0.0, 1.0)]
                .iter()
                .take(width)
            {
                let (x, y) = (x + dx, y + dy);
                if (0.0..f64::from(w)).contains(&x) && (0.0..f64::from(h)).contains(&y) {
                    inside[y as usize * w as usize + x as usize] = !inlet;
                }
            }
            s += 0.5;
        }
    }
    image::RgbImage::from_fn(w, h, |x, y| {
        let on = inside[(y * w + x) as usize];
        if colour {
            let base = if on {
                [200.0, 40.0, 40.0]
            } else {
                [40.0, 150.0, 60.0]
            };
            image::Rgb(base.map(|c: f64| (c + 40.0 * (uniform() - 0.5)) as u8))
        } else {
            image::Rgb([if on { 255 } else { 0 }; 3])
        }
    })
}

proptest! {
    #![proptest_config(config())]

    /// Issue #21: the traced outline is smoothed before it is resampled, so that however
    /// jagged the object's edge, its contour at 30, 60 or 120 nodes does not cross itself, by
    /// threshold and by colour pick alike.
    #[test]
    fn contours_of_jagged_masks_never_cross_themselves(
        radius in 18.0f64..60.0,
        harmonics in prop::collection::vec((-0.12f64..0.12, 0.0..TAU), 0..=3),
        jag in 0.0f64..4.0,
        spikes in 0usize..40,
        inlets in 0usize..8,
        seed in any::<u64>(),
        colour in any::<bool>(),
    ) {
        let picture = jagged_picture(radius, &harmonics, jag, spikes, inlets, seed, colour);
        let img = image::DynamicImage::ImageRgb8(picture);
        for nodes in [30, 60, 120] {
            let params = contour::ContourParams {
                nodes,
                pick: colour.then_some(contour::ColourPick {
                    at: Point::new(80.0, 80.0),
                    tolerance: 40.0,
                }),
                ..Default::default()
            };
            let traced = contour::from_image(&img, &params);
            prop_assert!(traced.is_ok(), "{nodes} nodes: {traced:?}");
            let shape = traced.unwrap().shape;
            prop_assert_eq!(shape.len(), nodes);
            prop_assert!(!shape.self_intersects(), "{} nodes cross", nodes);
        }
    }
}

/// One coordinate of junk: ordinary, non-finite, huge, tiny or subnormal.
fn junk_coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1000.0f64..1000.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => prop_oneof![Just(1e300), Just(-1e300), Just(f64::MAX), Just(f64::MIN)],
        1 => prop_oneof![Just(1e-300), Just(-1e-300), Just(f64::MIN_POSITIVE), Just(5e-324)],
        1 => Just(0.0),
    ]
}

prop_compose! {
    fn junk_nodes()(
        points in prop::collection::vec((junk_coordinate(), junk_coordinate()), 0..40),
        repeat in prop::option::of(0usize..40),
        scale in prop_oneof![Just(1.0), Just(1e-300), Just(1e300), Just(1e-160)],
    ) -> Vec<Point> {
        let mut nodes: Vec<Point> = points.into_iter().map(|(x, y)| Point::new(x * scale, y * scale)).collect();
        if let Some(k) = repeat {
            if !nodes.is_empty() {
                let p = nodes[k % nodes.len()];
                nodes.push(p);
            }
        }
        nodes
    }
}

proptest! {
    #![proptest_config(config())]

    /// Junk nodes: `Shape::new` refuses whatever is non-finite, duplicated or out of range; what
    /// it accepts builds into a finite model, or an error; nothing panics.
    #[test]
    fn junk_nodes_are_errors_never_panics(nodes in junk_nodes()) {
        let non_finite = nodes.iter().any(|p| !p.is_finite());
        let duplicated = nodes.iter().enumerate().any(|(i, p)| nodes[..i].contains(p));
        match Shape::new(nodes.clone()) {
            Err(e) => {
                let m = e.to_string();
                prop_assert!(!m.contains('\n') && m.ends_with(')'), "{m}");
                if non_finite && nodes.len() >= 3 {
                    prop_assert!(matches!(e, ShapeError::NonFinite { .. }), "{e:?}");
                }
            }
            Ok(shape) => {
                prop_assert!(!non_finite && !duplicated, "accepted {nodes:?}");
                prop_assert!(shape.nodes.iter().all(|p| p.x.abs() <= 1e9 && p.y.abs() <= 1e9));
                if let Ok(model) = Model::build(&shape, &ModelParams::default()) {
                    prop_assert!(model.mass.iter().chain(model.stiffness.iter()).all(|v| v.is_finite()));
                    if let Ok(modes) = Modes::of(&model) {
                        prop_assert!(modes.eigenvalues.iter().all(|w| w.is_finite()));
                        prop_assert!(modes.vectors.iter().all(|v| v.is_finite()));
                    }
                }
            }
        }
    }

    /// Junk text: the shape and matches parsers give an error, never a panic.
    #[test]
    fn junk_json_is_an_error_never_a_panic(text in junk_json()) {
        if let Err(e) = shape_json::parse(&text) {
            prop_assert!(e.to_string().ends_with(')'), "{e}");
        }
        if let Err(e) = Matches::from_json(&text, 50, 50) {
            prop_assert!(e.to_string().ends_with(')'), "{e}");
        }
        let _ = serde_json::from_str::<Matches>(&text);
    }
}

/// Text near the formats: random JSON values under the right tags, and random strings.
fn junk_json() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        Just("null".to_string()),
        Just("true".to_string()),
        any::<i64>().prop_map(|v| v.to_string()),
        any::<u64>().prop_map(|v| v.to_string()),
        any::<f64>().prop_map(|v| format!("{v:e}")),
        "[a-z\"\\\\]{0,8}".prop_map(|s| format!("{s:?}")),
    ];
    let value = leaf.prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(|v| format!("[{}]", v.join(","))),
            prop::collection::vec(
                (
                    prop_oneof![Just("nodes"), Just("pairs"), Just("closed"), Just("costs")],
                    inner
                ),
                0..4
            )
            .prop_map(|kv| {
                let body: Vec<String> = kv.iter().map(|(k, v)| format!("\"{k}\":{v}")).collect();
                format!("{{{}}}", body.join(","))
            }),
        ]
    });
    prop_oneof![
        (
            prop_oneof![
                Just("physmorph-shape/1"),
                Just("physmorph-matches/1"),
                Just("x")
            ],
            prop_oneof![Just("nodes"), Just("pairs")],
            value.clone()
        )
            .prop_map(|(f, k, v)| format!("{{\"format\":\"{f}\",\"{k}\":{v}}}")),
        value,
        ".{0,40}",
    ]
}
