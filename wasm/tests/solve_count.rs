//! Issue #23: the page's flow solves no unchanged shape twice, counted by the core's solve
//! counter (`solveCount` in the page). Its own test binary, so that no other test's solves
//! run in the same process while it counts.

use physmorph::fem::ModelParams;
use physmorph::io::shape_json;
use physmorph::matching::common_sigma;
use physmorph::morph::MorphConfig;
use physmorph_wasm::{example_pair, match_shapes, run_morph, solve_count, ModalShape};

/// The shapes of a built-in pair as the page holds them (physmorph-shape/1 JSON).
fn pair(name: &str) -> (String, String) {
    let v: serde_json::Value = serde_json::from_str(&example_pair(name).unwrap()).unwrap();
    (v["a"].to_string(), v["b"].to_string())
}

/// What the page does from loading a pair to exporting its morph, as the worker calls the
/// module: match, run, the mode view of A, rematch, run again with another k, run with edited
/// matches, both exports. Returns the solves it took.
fn page_flow(a: &str, b: &str) -> usize {
    let before = solve_count();
    // The page sends the model of its morph parameters (main.ts, modelOf).
    let model = &serde_json::to_string(&MorphConfig::default().model()).unwrap();
    let matches = match_shapes(a, b, model, "{}").unwrap();
    let mut morph = run_morph(a, b, &matches, "{}", &mut |_, _| true).unwrap();
    assert!(morph.steps() > 1);
    let view = ModalShape::new(a, model).unwrap();
    view.draw(5, 0.3, 10.0, 120, 100).unwrap();
    // Rematch, and live re-runs of the kind the page makes after an edit.
    assert_eq!(match_shapes(a, b, model, "{}").unwrap(), matches);
    run_morph(a, b, &matches, r#"{"k": 2}"#, &mut |_, _| true).unwrap();
    run_morph(a, b, "", r#"{"k": 0.5, "max_steps": 20}"#, &mut |_, _| true).unwrap();
    let v: serde_json::Value = serde_json::from_str(&matches).unwrap();
    let fewer = serde_json::json!({
        "format": "physmorph-matches/1",
        "pairs": v["pairs"].as_array().unwrap()[1..].to_vec(),
    });
    run_morph(a, b, &fewer.to_string(), "{}", &mut |_, _| true).unwrap();
    // The mode view of B, and the exports, which draw the kept result.
    ModalShape::new(b, model).unwrap();
    morph.gif_bytes(Some(("{}", 80, 60)), 50).unwrap();
    morph.draw(morph.steps() - 1, "{}", 120, 100).unwrap();
    solve_count() - before
}

#[test]
fn the_page_flow_solves_each_model_once_and_a_second_pass_solves_nothing() {
    for name in ["square-to-flower", "circle-to-ellipse"] {
        let (a, b) = pair(name);
        // The models the flow needs, counted independently: each shape with the σ matching
        // gives both (common_sigma; the dynamics takes A's) and with its own σ (the mode
        // view); two of them are one model when the σ agree to rounding.
        let (sa, sb) = (
            shape_json::parse(&a).unwrap().shape,
            shape_json::parse(&b).unwrap().shape,
        );
        let own = MorphConfig::default().model();
        let (ca, cb) = common_sigma(&sa, &sb, &own);
        let same = |s: &physmorph::Shape, p: &ModelParams, q: &ModelParams| {
            let (x, y) = (p.sigma.pixels(s), q.sigma.pixels(s));
            (x - y).abs() <= 1e-12 * y
        };
        let models = 4 - usize::from(same(&sa, &ca, &own)) - usize::from(same(&sb, &cb, &own));
        assert_eq!(page_flow(&a, &b), models, "{name}: first pass");
        assert_eq!(page_flow(&a, &b), 0, "{name}: second pass");
    }
}
