//! The library-level catalogue of bad inputs (issue #9): every entry feeds one bad input to the
//! public API and checks that the error says what was wrong and what to change.
//!
//! Each message must be one line of the form "what was wrong (what to do)" (shared/cli.md); the
//! checks name the key words of both halves, the advice checked inside the last parenthesised
//! part, so a message that lost its advice or blamed the wrong thing fails.

use image::{DynamicImage, GrayImage, ImageFormat, Luma};
use physmorph::contour::{self, ContourParams, ObjectPick, Threshold};
use physmorph::dynamics::Newmark;
use physmorph::fem::{FemError, Material, Model, ModelParams, Rayleigh, Sigma};
use physmorph::io::image::{decode, DecodeLimits};
use physmorph::io::shape_json;
use physmorph::matching::{self, MatchParams, Matches, Method};
use physmorph::modal::{self, Modes};
use physmorph::morph::{morph, MorphConfig, MAX_NODE_STATES, MAX_STEPS};
use physmorph::{examples, rigid, Point, Shape};
use std::fmt::Display;
use std::io::Cursor;

/// Checks the message of `e`: one line, every word of `what` in it, and every word of `advice`
/// in its last parenthesised part.
fn says(e: impl Display, what: &[&str], advice: &[&str]) {
    let m = e.to_string();
    assert!(!m.contains('\n'), "not one line: {m}");
    assert!(m.ends_with(')'), "no advice in parentheses: {m}");
    let open = m.rfind('(').expect("an opening parenthesis");
    let (head, tail) = m.split_at(open);
    for w in what {
        assert!(m.contains(w), "{m:?} does not say {w:?}");
    }
    for w in advice {
        assert!(
            tail.contains(w),
            "advice of {m:?} ({tail}) does not say {w:?}"
        );
    }
    assert!(
        !head.trim().is_empty(),
        "nothing said about what was wrong: {m}"
    );
}

fn png(img: &GrayImage) -> Vec<u8> {
    let mut out = Cursor::new(Vec::new());
    DynamicImage::ImageLuma8(img.clone())
        .write_to(&mut out, ImageFormat::Png)
        .unwrap();
    out.into_inner()
}

#[cfg(feature = "all-formats")]
fn jpeg(img: &GrayImage) -> Vec<u8> {
    let mut out = Cursor::new(Vec::new());
    DynamicImage::ImageLuma8(img.clone())
        .write_to(&mut out, ImageFormat::Jpeg)
        .unwrap();
    out.into_inner()
}

/// A 64×48 picture of a bright disc of radius `r` on black.
fn disc(r: f64) -> GrayImage {
    GrayImage::from_fn(64, 48, |x, y| {
        let (dx, dy) = (f64::from(x) + 0.5 - 32.0, f64::from(y) + 0.5 - 24.0);
        Luma([if dx * dx + dy * dy < r * r { 230 } else { 20 }])
    })
}

fn trace(img: &GrayImage, params: &ContourParams) -> contour::ContourError {
    contour::from_image(&DynamicImage::ImageLuma8(img.clone()), params).unwrap_err()
}

fn square() -> Vec<Point> {
    vec![
        Point::new(0.0, 0.0),
        Point::new(0.0, 10.0),
        Point::new(10.0, 10.0),
        Point::new(10.0, 0.0),
    ]
}

fn circle(m: usize) -> Shape {
    Shape::new(examples::ellipse(
        Point::new(200.0, 200.0),
        100.0,
        100.0,
        0.0,
        m,
    ))
    .unwrap()
}

fn with_sigma(sigma: Sigma) -> ModelParams {
    ModelParams {
        sigma,
        ..ModelParams::default()
    }
}

fn with_material(young: f64, poisson: f64, density: f64) -> ModelParams {
    ModelParams {
        material: Material {
            name: "custom".into(),
            young,
            poisson,
            density,
        },
        ..ModelParams::default()
    }
}

// ---- images ------------------------------------------------------------------------------

#[test]
fn image_empty_file() {
    says(
        decode(&[], &DecodeLimits::default()).unwrap_err(),
        &["empty"],
        &["PNG", physmorph::io::image::FORMATS],
    );
}

#[test]
fn image_not_an_image() {
    says(
        decode(
            b"{\"format\": \"physmorph-shape/1\"}",
            &DecodeLimits::default(),
        )
        .unwrap_err(),
        &["not a PNG"],
        &["convert"],
    );
}

#[test]
fn image_known_but_unsupported_format() {
    says(
        decode(b"II*\0\x08\0\0\0\0\0\0\0", &DecodeLimits::default()).unwrap_err(),
        &["TIFF", "not supported"],
        &["convert", "PNG"],
    );
}

#[test]
fn image_truncated_png() {
    let bytes = png(&disc(10.0));
    says(
        decode(&bytes[..bytes.len() / 2], &DecodeLimits::default()).unwrap_err(),
        &["PNG", "damaged or truncated"],
        &["re-export"],
    );
}

#[test]
#[cfg(feature = "all-formats")]
fn image_truncated_jpeg() {
    let bytes = jpeg(&disc(10.0));
    says(
        decode(&bytes[..bytes.len() - 2], &DecodeLimits::default()).unwrap_err(),
        &["JPG", "truncated"],
        &["re-export"],
    );
}

#[test]
fn image_corrupt_bytes_inside_png() {
    let mut bytes = png(&disc(10.0));
    // Damage the compressed pixel data (after the 33-byte signature + IHDR): the CRC fails.
    let mid = bytes.len() / 2;
    for b in &mut bytes[mid..mid + 8] {
        *b ^= 0x5a;
    }
    says(
        decode(&bytes, &DecodeLimits::default()).unwrap_err(),
        &["damaged"],
        &["re-export"],
    );
}

#[test]
fn image_larger_than_the_size_limit() {
    let bytes = png(&disc(10.0));
    let limits = DecodeLimits {
        max_width: 32,
        max_height: 32,
        ..DecodeLimits::default()
    };
    says(
        decode(&bytes, &limits).unwrap_err(),
        &["64×48", "32×32"],
        &["scale it down"],
    );
}

#[test]
fn image_over_the_memory_limit() {
    let bytes = png(&disc(10.0));
    let limits = DecodeLimits {
        max_bytes: 1000,
        ..DecodeLimits::default()
    };
    says(
        decode(&bytes, &limits).unwrap_err(),
        &["1000 bytes"],
        &["scale it down"],
    );
}

#[test]
fn image_blank() {
    let blank = GrayImage::from_pixel(40, 30, Luma([255]));
    says(
        trace(&blank, &ContourParams::default()),
        &["uniformly grey", "255"],
        &["showing an object"],
    );
}

#[test]
fn image_threshold_above_every_pixel() {
    let params = ContourParams {
        threshold: Threshold::Level(250),
        invert: Some(false),
        ..ContourParams::default()
    };
    says(
        trace(&disc(10.0), &params),
        &["no pixel", "250"],
        &["threshold", "--invert"],
    );
}

#[test]
fn image_threshold_below_every_pixel() {
    let params = ContourParams {
        threshold: Threshold::Level(5),
        invert: Some(false),
        ..ContourParams::default()
    };
    says(
        trace(&disc(10.0), &params),
        &["every pixel", "no background"],
        &["threshold", "--invert"],
    );
}

#[test]
fn image_pick_outside() {
    let params = ContourParams {
        object: ObjectPick::At(Point::new(100.0, 5.0)),
        ..ContourParams::default()
    };
    says(
        trace(&disc(10.0), &params),
        &["(100, 5)", "64×48"],
        &["pick a point"],
    );
}

#[test]
fn image_pick_not_a_number() {
    let params = ContourParams {
        object: ObjectPick::At(Point::new(f64::NAN, 5.0)),
        ..ContourParams::default()
    };
    says(
        trace(&disc(10.0), &params),
        &["NaN", "not on the"],
        &["pick a point"],
    );
}

#[test]
fn image_pick_on_background() {
    let params = ContourParams {
        object: ObjectPick::At(Point::new(2.0, 2.0)),
        ..ContourParams::default()
    };
    says(
        trace(&disc(10.0), &params),
        &["no object at (2, 2)"],
        &["pick a point on the object"],
    );
}

#[test]
fn image_speck() {
    // One pixel barely above the threshold: its traced contour is a ~0.1 px diamond.
    let mut img = GrayImage::from_pixel(40, 30, Luma([0]));
    img.put_pixel(20, 15, Luma([105]));
    let params = ContourParams {
        threshold: Threshold::Level(100),
        invert: Some(false),
        ..ContourParams::default()
    };
    says(trace(&img, &params), &["speck"], &["larger object"]);
}

#[test]
fn image_object_too_small_for_the_nodes() {
    let params = ContourParams {
        nodes: 500,
        ..ContourParams::default()
    };
    says(
        trace(&disc(6.0), &params),
        &["500 nodes", "too short"],
        &["at most", "larger image"],
    );
}

#[test]
fn contour_too_few_nodes() {
    let params = ContourParams {
        nodes: 2,
        ..ContourParams::default()
    };
    says(trace(&disc(10.0), &params), &["2 nodes"], &["3 or more"]);
}

#[test]
fn contour_too_many_nodes() {
    let params = ContourParams {
        nodes: contour::MAX_NODES + 1,
        ..ContourParams::default()
    };
    says(
        trace(&disc(10.0), &params),
        &["5001 nodes", "5000"],
        &["fewer"],
    );
}

#[test]
fn contour_blur_out_of_range() {
    for blur in [-1.0, f32::NAN, 21.0, f32::INFINITY] {
        let params = ContourParams {
            blur,
            ..ContourParams::default()
        };
        says(
            trace(&disc(10.0), &params),
            &["blur", "0..=20"],
            &["blur of 0"],
        );
    }
}

#[test]
fn rgba_buffer_of_the_wrong_length() {
    let e = contour::from_rgba(&[0; 10], 2, 2, &ContourParams::default()).unwrap_err();
    says(e, &["10 bytes", "16"], &["4 bytes a pixel"]);
}

#[test]
fn rgba_buffer_without_pixels() {
    let e = contour::from_rgba(&[], 0, 5, &ContourParams::default()).unwrap_err();
    says(e, &["no pixels", "0×5"], &["content"]);
}

#[test]
#[cfg(feature = "all-formats")]
fn shape_file_from_image_bytes_reports_the_decoder() {
    let e = contour::shape_file(
        b"GIF89a\x10\x00",
        Some("x.gif"),
        &ContourParams::default(),
        &DecodeLimits::default(),
    )
    .unwrap_err();
    says(e, &["GIF", "damaged or truncated"], &["re-export"]);
}

// ---- shapes ------------------------------------------------------------------------------

#[test]
fn shape_too_few_nodes() {
    for m in 0..3 {
        says(
            Shape::new(square()[..m].to_vec()).unwrap_err(),
            &["at least 3 nodes", &format!("got {m}")],
            &["more nodes"],
        );
    }
}

#[test]
fn shape_duplicate_nodes() {
    let mut nodes = square();
    nodes.push(nodes[1]);
    says(
        Shape::new(nodes).unwrap_err(),
        &["nodes 1 and 4 coincide"],
        &["remove duplicate", "resample"],
    );
}

#[test]
fn shape_all_nodes_at_one_point() {
    let nodes = vec![Point::new(7.0, 7.0); 5];
    says(
        Shape::new(nodes).unwrap_err(),
        &["coincide"],
        &["duplicate"],
    );
}

#[test]
fn shape_collinear_nodes() {
    let nodes = (0..6).map(|i| Point::new(i as f64, 3.0)).collect();
    says(
        Shape::new(nodes).unwrap_err(),
        &["one line"],
        &["two directions"],
    );
}

#[test]
fn morph_of_an_outline_that_crosses_itself() {
    // A bow tie (its second and third nodes swapped) is a valid node list, and is matched,
    // but no body has it as its outline: the morph refuses it, naming which shape.
    let bow = Shape::new(vec![
        Point::new(0.0, 0.0),
        Point::new(40.0, 40.0),
        Point::new(40.0, 0.0),
        Point::new(0.0, 40.0),
        Point::new(20.0, -10.0),
    ])
    .unwrap();
    assert!(bow.self_intersects());
    let ring = circle(5);
    for (a, b, which) in [(&bow, &ring, "shape A"), (&ring, &bow, "shape B")] {
        says(
            morph(a, b, None, &MorphConfig::default()).unwrap_err(),
            &[which, "crosses itself"],
            &["redraw"],
        );
    }
}

#[test]
fn shape_non_finite_nodes() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut nodes = square();
        nodes[2].x = bad;
        says(
            Shape::new(nodes).unwrap_err(),
            &["node 2", "non-finite"],
            &["finite number"],
        );
    }
}

#[test]
fn shape_coordinates_too_large() {
    let nodes = square().into_iter().map(|p| p * 1e300).collect();
    says(
        Shape::new(nodes).unwrap_err(),
        &["node 1", "too far"],
        &["pixel coordinates", "1e9"],
    );
}

// ---- finite-element parameters -------------------------------------------------------------

#[test]
fn sigma_not_positive() {
    for f in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        says(
            Model::build(&circle(20), &with_sigma(Sigma::Factor(f))).unwrap_err(),
            &["sigma"],
            &["--sigma-factor"],
        );
        says(
            Model::build(&circle(20), &with_sigma(Sigma::Absolute(f))).unwrap_err(),
            &["sigma"],
            &["--sigma"],
        );
    }
}

#[test]
fn sigma_too_large_for_the_spacing() {
    let e = Model::build(&circle(60), &with_sigma(Sigma::Factor(6.0))).unwrap_err();
    assert!(
        matches!(
            e,
            FemError::IllConditioned { .. } | FemError::MassNotPositive { .. }
        ),
        "{e:?}"
    );
    says(e, &["sigma"], &["smaller --sigma-factor"]);
}

#[test]
fn material_unknown() {
    says(
        Material::preset("jelly").unwrap_err(),
        &["unknown material 'jelly'"],
        &["polyethylene", "rubber", "steel", "E,nu,rho"],
    );
}

#[test]
fn material_young_not_positive() {
    for e in [0.0, -5.0, f64::NAN] {
        says(
            Model::build(&circle(20), &with_material(e, 0.3, 1000.0)).unwrap_err(),
            &["Young's modulus"],
            &["E as a finite number > 0"],
        );
    }
}

#[test]
fn material_poisson_out_of_range() {
    for nu in [0.5, -1.0, 0.7, f64::NAN] {
        says(
            Model::build(&circle(20), &with_material(1e9, nu, 1000.0)).unwrap_err(),
            &["Poisson's ratio"],
            &["nu as a finite number > -1 and < 0.5"],
        );
    }
}

#[test]
fn material_density_not_positive() {
    for rho in [0.0, -1.0, f64::INFINITY] {
        says(
            Model::build(&circle(20), &with_material(1e9, 0.3, rho)).unwrap_err(),
            &["density"],
            &["rho as a finite number > 0"],
        );
    }
}

#[test]
fn damping_ratio_negative_or_not_finite() {
    for xi in [-0.01, f64::NAN] {
        says(
            Rayleigh::from_ratios(xi, 0.1, 0.03, 1.0).unwrap_err(),
            &["damping ratio"],
            &["0.005,0.03"],
        );
    }
}

#[test]
fn damping_frequency_zero() {
    says(
        Rayleigh::from_ratios(0.005, 0.0, 0.03, 1.0).unwrap_err(),
        &["frequencies", "got 0"],
        &["rigid modes"],
    );
}

#[test]
fn damping_at_one_frequency() {
    says(
        Rayleigh::from_ratios(0.005, 1.0, 0.03, 1.0).unwrap_err(),
        &["same frequency"],
        &["two distinct modes"],
    );
}

#[test]
fn damping_needing_a_negative_coefficient() {
    says(
        Rayleigh::from_ratios(0.001, 0.1, 0.5, 1.0).unwrap_err(),
        &["negative Rayleigh coefficient"],
        &["closer together"],
    );
}

// ---- modal problem -----------------------------------------------------------------------

#[test]
fn modal_matrices_of_different_sizes() {
    let m = nalgebra::DMatrix::<f64>::identity(4, 4);
    let k = nalgebra::DMatrix::<f64>::identity(6, 6);
    says(
        modal::solve(&m, &k).unwrap_err(),
        &["(4, 4)", "(6, 6)"],
        &["one model"],
    );
}

#[test]
fn modal_matrix_not_finite() {
    let m = nalgebra::DMatrix::<f64>::identity(4, 4);
    let mut k = m.clone();
    k[(1, 2)] = f64::NAN;
    says(
        modal::solve(&m, &k).unwrap_err(),
        &["non-finite"],
        &["material", "sigma"],
    );
}

#[test]
fn modal_mass_not_positive_definite() {
    let mut m = nalgebra::DMatrix::<f64>::identity(4, 4);
    m[(3, 3)] = -1.0;
    let k = nalgebra::DMatrix::<f64>::identity(4, 4);
    says(
        modal::solve(&m, &k).unwrap_err(),
        &["mass matrix", "not positive definite"],
        &["--sigma-factor"],
    );
}

#[test]
fn modal_stiffness_indefinite() {
    let m = nalgebra::DMatrix::<f64>::identity(4, 4);
    let k =
        nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![-1.0, 1.0, 2.0, 3.0]));
    says(
        modal::solve(&m, &k).unwrap_err(),
        &["indefinite"],
        &["--sigma-factor"],
    );
}

// ---- matching ----------------------------------------------------------------------------

fn modes_of(shape: &Shape) -> Modes {
    Modes::of(&Model::build(shape, &ModelParams::default()).unwrap()).unwrap()
}

#[test]
fn matching_unknown_method() {
    says(
        Method::parse("nearest").unwrap_err(),
        &["\"nearest\""],
        &["paper", "mutual", "optimal", "ordered", "sequence"],
    );
}

#[test]
fn matching_empty_band() {
    let (a, b) = (circle(12), circle(14));
    let params = MatchParams {
        count: Some(0),
        ..MatchParams::default()
    };
    let e = matching::match_modes(&a, &modes_of(&a), &b, &modes_of(&b), &params).unwrap_err();
    says(e, &["empty"], &["--modes"]);
}

#[test]
fn matching_band_past_the_modes() {
    let (a, b) = (circle(12), circle(14));
    for params in [
        MatchParams {
            count: Some(40),
            ..MatchParams::default()
        },
        MatchParams {
            skip_low: 30,
            ..MatchParams::default()
        },
    ] {
        let e = matching::match_modes(&a, &modes_of(&a), &b, &modes_of(&b), &params).unwrap_err();
        says(e, &["only 24 exist"], &["--skip-low", "--modes"]);
    }
}

#[test]
fn matching_modes_of_another_shape() {
    let (a, b) = (circle(12), circle(14));
    let e = matching::match_modes(
        &a,
        &modes_of(&b),
        &b,
        &modes_of(&b),
        &MatchParams::default(),
    )
    .unwrap_err();
    says(e, &["12 nodes"], &["modes of this shape"]);
}

#[test]
fn given_match_out_of_range() {
    says(
        Matches::given(vec![(0, 0), (3, 9)], 5, 8).unwrap_err(),
        &["pair 1", "node 9 of B", "8 nodes"],
        &["start at 0"],
    );
}

#[test]
fn given_match_uses_a_node_twice() {
    says(
        Matches::given(vec![(0, 0), (1, 2), (4, 2)], 5, 8).unwrap_err(),
        &["node 2 of B", "pairs 1 and 2"],
        &["at most once"],
    );
}

#[test]
fn given_matches_too_few() {
    says(
        Matches::given(vec![(0, 0)], 5, 8).unwrap_err(),
        &["1 matched pair"],
        &["at least 2"],
    );
}

#[test]
fn similarity_from_coincident_matches() {
    let from = vec![Point::new(3.0, 3.0); 4];
    let to = square();
    says(
        rigid::estimate(&from, &to).unwrap_err(),
        &["coincide"],
        &["spread over the shape"],
    );
}

// ---- JSON: shapes ------------------------------------------------------------------------

#[test]
fn shape_json_not_json() {
    says(
        shape_json::parse("nodes: [[0, 0]]").unwrap_err(),
        &["not valid", "line 1"],
        &["physmorph-shape/1", "nodes"],
    );
}

#[test]
fn shape_json_empty_text() {
    says(
        shape_json::parse("").unwrap_err(),
        &["not valid", "EOF"],
        &["physmorph-shape/1"],
    );
}

#[test]
fn shape_json_without_format() {
    says(
        shape_json::parse(r#"{"nodes": [[0, 0], [0, 1], [1, 1]]}"#).unwrap_err(),
        &["no \"format\""],
        &["physmorph-shape/1"],
    );
}

#[test]
fn shape_json_of_another_kind() {
    says(
        shape_json::parse(r#"{"format": "physmorph-matches/1", "pairs": []}"#).unwrap_err(),
        &["physmorph-matches/1", "not a shape"],
        &["physmorph-shape/1"],
    );
}

#[test]
fn shape_json_of_a_future_version() {
    says(
        shape_json::parse(r#"{"format": "physmorph-shape/2", "nodes": []}"#).unwrap_err(),
        &["physmorph-shape/2"],
        &["physmorph-shape/1", "update physmorph"],
    );
}

#[test]
fn shape_json_nodes_of_the_wrong_type() {
    for nodes in [
        r#""many""#,
        r#"[[0, 0], [1]]"#,
        r#"[[0, "a"]]"#,
        r#"[[0, null]]"#,
    ] {
        let text = format!(r#"{{"format": "physmorph-shape/1", "nodes": {nodes}}}"#);
        says(
            shape_json::parse(&text).unwrap_err(),
            &["not valid", "column"],
            &["[[x, y], ...]"],
        );
    }
}

#[test]
fn shape_json_number_out_of_range() {
    let text = r#"{"format": "physmorph-shape/1", "nodes": [[0, 0], [1e999, 1], [1, 0]]}"#;
    says(
        shape_json::parse(text).unwrap_err(),
        &["not valid", "number out of range"],
        &["[[x, y], ...]"],
    );
}

#[test]
fn shape_json_degenerate_nodes() {
    let text = r#"{"format": "physmorph-shape/1", "nodes": [[0, 0], [1, 1], [2, 2], [3, 3]]}"#;
    says(
        shape_json::parse(text).unwrap_err(),
        &["nodes are unusable", "one line"],
        &["two directions"],
    );
}

// ---- JSON: matches -----------------------------------------------------------------------

#[test]
fn matches_json_not_json() {
    says(
        Matches::from_json("pairs = [[0, 1]]", 5, 5).unwrap_err(),
        &["unreadable"],
        &["physmorph-matches/1"],
    );
}

#[test]
fn matches_json_of_another_kind() {
    let text = r#"{"format": "physmorph-shape/1", "pairs": [[0, 0], [1, 1]]}"#;
    says(
        Matches::from_json(text, 5, 5).unwrap_err(),
        &["physmorph-shape/1"],
        &["matches file"],
    );
}

#[test]
fn matches_json_negative_or_fractional_index() {
    for pairs in ["[[0, 0], [-1, 2]]", "[[0, 0], [1.5, 2]]", "[[0, 0, 0]]"] {
        let text = format!(r#"{{"format": "physmorph-matches/1", "pairs": {pairs}}}"#);
        says(
            Matches::from_json(&text, 5, 5).unwrap_err(),
            &["unreadable"],
            &["physmorph-matches/1"],
        );
    }
}

#[test]
fn matches_json_unknown_field() {
    let text = r#"{"format": "physmorph-matches/1", "pairs": [[0, 0], [1, 1]], "pair": []}"#;
    says(
        Matches::from_json(text, 5, 5).unwrap_err(),
        &["unknown field `pair`"],
        &["physmorph-matches/1"],
    );
}

#[test]
fn matches_json_index_past_the_shape() {
    let text = r#"{"format": "physmorph-matches/1", "pairs": [[0, 0], [7, 1]]}"#;
    says(
        Matches::from_json(text, 5, 5).unwrap_err(),
        &["node 7 of A", "5 nodes"],
        &["start at 0"],
    );
}

#[test]
fn matches_json_with_a_huge_index_read_without_shapes() {
    // Deserialising without the node counts sizes its bookkeeping by the largest index.
    let text = format!(
        r#"{{"format": "physmorph-matches/1", "pairs": [[0, 0], [{}, 1]]}}"#,
        u64::MAX
    );
    let e = serde_json::from_str::<Matches>(&text).unwrap_err();
    let m = e.to_string();
    assert!(m.contains("18446744073709551615"), "{m}");
    assert!(m.contains("indices start at 0"), "{m}");
}

// ---- morph parameters --------------------------------------------------------------------

/// A 24-node circle and a 24-node ellipse, matched node to node.
fn morph_pair() -> (Shape, Shape, Matches) {
    let b = Shape::new(examples::ellipse(
        Point::new(210.0, 200.0),
        120.0,
        80.0,
        0.3,
        24,
    ))
    .unwrap();
    let pairs = (0..24).map(|i| (i, i)).collect();
    (circle(24), b, Matches::given(pairs, 24, 24).unwrap())
}

fn morph_error(config: MorphConfig) -> physmorph::Error {
    let (a, b, m) = morph_pair();
    morph(&a, &b, Some(&m), &config).unwrap_err()
}

#[test]
fn morph_k_negative_or_not_finite() {
    for k in [-1.0, f64::NAN, f64::INFINITY] {
        says(
            morph_error(MorphConfig {
                k,
                ..MorphConfig::default()
            }),
            &["k = ", "is invalid"],
            &["≥ 0"],
        );
    }
}

#[test]
fn morph_time_step_not_positive() {
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        says(
            morph_error(MorphConfig {
                dt,
                ..MorphConfig::default()
            }),
            &["time step Δt"],
            &["Δt > 0"],
        );
    }
}

#[test]
fn newmark_alpha_below_half_delta() {
    says(
        Newmark::new(0.1, 0.5).unwrap_err(),
        // The advice holds a parenthesis of its own; `says` checks the part after it.
        &["α = 0.1", "conditionally stable", "use α ≥ δ/2"],
        &["eq. 17"],
    );
}

#[test]
fn newmark_delta_below_half() {
    says(
        Newmark::new(0.25, 0.4).unwrap_err(),
        &["δ = 0.4", "unstable"],
        &["δ ≥ 0.5"],
    );
}

#[test]
fn newmark_not_finite() {
    says(
        Newmark::new(f64::NAN, 0.5).unwrap_err(),
        &["finite", "α = NaN"],
        &["α = 0.25, δ = 0.5"],
    );
}

#[test]
fn newmark_out_of_range_in_a_configuration_file() {
    // A configuration read from JSON (the page's parameters, a result's "parameters") is
    // validated as it is read.
    let text = r#"{"newmark": {"alpha": 0.1, "delta": 0.5}}"#;
    let e = serde_json::from_str::<MorphConfig>(text).unwrap_err();
    assert!(e.to_string().contains("α ≥ δ/2"), "{e}");
}

#[test]
fn morph_damping_ratio_out_of_range() {
    for damping in [[-0.01, 0.03], [0.005, f64::NAN], [f64::INFINITY, 0.03]] {
        says(
            morph_error(MorphConfig {
                damping,
                ..MorphConfig::default()
            }),
            &["damping ratio"],
            &["0.005,0.03"],
        );
    }
}

#[test]
fn morph_modes_fraction_out_of_range() {
    for modes_fraction in [0.0, -0.5, 1.5, f64::NAN] {
        says(
            morph_error(MorphConfig {
                modes_fraction,
                ..MorphConfig::default()
            }),
            &["modes_fraction = "],
            &["> 0 and ≤ 1"],
        );
    }
}

#[test]
fn morph_initial_displacement_not_finite() {
    says(
        morph_error(MorphConfig {
            cx: f64::NAN,
            ..MorphConfig::default()
        }),
        &["cx = NaN"],
        &["finite"],
    );
}

#[test]
fn morph_stop_thresholds_out_of_range() {
    says(
        morph_error(MorphConfig {
            equilibrium: -1.0,
            ..MorphConfig::default()
        }),
        &["equilibrium = -1"],
        &["a finite number ≥ 0"],
    );
    says(
        morph_error(MorphConfig {
            divergence_steps: 0,
            ..MorphConfig::default()
        }),
        &["divergence_steps = 0"],
        &["a whole number ≥ 1"],
    );
}

#[test]
fn morph_max_steps_past_the_limit() {
    says(
        morph_error(MorphConfig {
            max_steps: MAX_STEPS + 1,
            ..MorphConfig::default()
        }),
        &["max_steps = 10001"],
        &["from 0 to 10000"],
    );
}

#[test]
fn morph_recording_too_many_node_states() {
    // 1000 nodes × 5001 states is past MAX_NODE_STATES; refused before any model is built.
    let a = circle(1000);
    let e = morph(
        &a,
        &a,
        None,
        &MorphConfig {
            max_steps: 5000,
            ..MorphConfig::default()
        },
    )
    .unwrap_err();
    says(
        e,
        &[
            "max_steps = 5000",
            "1000 nodes",
            &MAX_NODE_STATES.to_string(),
        ],
        &["smaller max_steps", "fewer nodes"],
    );
}

#[test]
fn morph_matches_past_the_shapes() {
    let (a, b, _) = morph_pair();
    let other = Matches::given(vec![(0, 0), (200, 1)], 300, 300).unwrap();
    says(
        morph(&a, &b, Some(&other), &MorphConfig::default()).unwrap_err(),
        &["(200, 1)", "missing node", "24 and 24 nodes"],
        &["below the node counts"],
    );
}
