//! Issue #23: the page's flow solves no unchanged shape twice, counted by the core's solve
//! counter (`solveCount` in the page). Its own test binary, so that no other test's solves
//! run in the same process while it counts.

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
    let view = ModalShape::new(a, model, Some(b)).unwrap();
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
    ModalShape::new(b, model, Some(a)).unwrap();
    morph.gif_bytes(Some(("{}", 80, 60)), 50).unwrap();
    morph.draw(morph.steps() - 1, "{}", 120, 100).unwrap();
    solve_count() - before
}

// One test function: the solve counter is the process's, and tests of one binary run side by
// side.
#[test]
fn the_page_flow_solves_each_shape_once_and_a_lone_mode_view_its_own_model() {
    // Pairs whose shapes have equal and different node spacing relative to their size: the
    // matching, the dynamics and the mode views all take the σ common to the pair
    // (common_sigma), so each shape is one model, solved once.
    for name in ["square-to-flower", "circle-to-ellipse", "different-counts"] {
        let (a, b) = pair(name);
        assert_eq!(page_flow(&a, &b), 2, "{name}: first pass");
        assert_eq!(page_flow(&a, &b), 0, "{name}: second pass");
    }
    // Without a partner the mode view models the shape at its own σ. different-counts'
    // ellipse of 48 nodes and flower of 60 differ in spacing, so A alone and A beside B are
    // two models, each solved once.
    let (a, b) = pair("different-counts");
    let model = &serde_json::to_string(&MorphConfig::default().model()).unwrap();
    let (sa, sb) = (
        shape_json::parse(&a).unwrap().shape,
        shape_json::parse(&b).unwrap().shape,
    );
    let own = MorphConfig::default().model();
    let (ca, _) = common_sigma(&sa, &sb, &own);
    let (alone, beside) = (own.sigma.pixels(&sa), ca.sigma.pixels(&sa));
    assert!((alone - beside).abs() > 1e-6 * alone, "{alone} {beside}");
    let before = solve_count();
    ModalShape::new(&a, model, None).unwrap();
    ModalShape::new(&a, model, Some(&b)).unwrap();
    ModalShape::new(&a, model, None).unwrap();
    assert_eq!(
        solve_count() - before,
        1,
        "A beside B was solved by the flow above"
    );
}
