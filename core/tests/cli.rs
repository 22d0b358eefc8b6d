//! The `physmorph` binary run as a user runs it (shared/cli.md): each subcommand on the image
//! fixtures and the built-in examples, the JSON it writes read back by the library's readers
//! and by the binary itself, and the exit status and one-line message of bad usage and bad
//! input.

use physmorph::examples;
use physmorph::io::shape_json;
use physmorph::matching::Matches;
use physmorph::modal::ModesReport;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary under test.
fn physmorph(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_physmorph"))
        .args(args)
        .output()
        .expect("the physmorph binary runs")
}

/// The repository's image fixtures (tests/fixtures/README.md).
fn fixture(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures")
        .join(name);
    p.to_str().expect("UTF-8 path").to_string()
}

/// A scratch folder removed when the test ends.
struct Scratch(PathBuf);

impl Scratch {
    fn new(test: &str) -> Scratch {
        let dir = std::env::temp_dir().join(format!("physmorph-cli-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch folder");
        Scratch(dir)
    }

    fn path(&self, name: &str) -> String {
        self.0.join(name).to_str().expect("UTF-8 path").to_string()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).expect("UTF-8 output")
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).expect("UTF-8 messages")
}

/// Runs a command that must succeed and returns its standard output.
fn ok(args: &[&str]) -> String {
    let out = physmorph(args);
    assert!(out.status.success(), "{args:?} failed: {}", stderr(&out));
    stdout(&out)
}

/// Runs a command that must fail with `code` and one line `error: ... (...)` on standard error;
/// returns that line.
fn fails(args: &[&str], code: i32) -> String {
    let out = physmorph(args);
    assert_eq!(out.status.code(), Some(code), "{args:?}: {}", stderr(&out));
    let err = stderr(&out);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: not one line: {err}");
    let line = lines[0];
    assert!(line.starts_with("error: "), "{line}");
    assert!(line.ends_with(')'), "no advice in parentheses: {line}");
    assert!(!line.contains("panicked"), "{line}");
    assert!(out.stdout.is_empty(), "{args:?} wrote a result");
    line.to_string()
}

#[test]
fn contour_traces_each_fixture() {
    for (name, inverted) in [
        ("ellipse.png", false),
        ("star.png", false),
        ("dark_blob_noisy.jpg", true),
    ] {
        let text = ok(&["contour", &fixture(name), "--nodes", "40", "--blur", "1"]);
        let file = shape_json::parse(&text).expect("a valid physmorph-shape/1 file");
        assert_eq!(file.shape.len(), 40, "{name}");
        assert!(file.shape.is_counter_clockwise(), "{name}");
        let source = file.source.expect("the tracer's settings");
        assert_eq!(source.image.as_deref(), Some(name));
        assert_eq!(source.inverted, Some(inverted), "{name}");
    }
}

#[test]
fn contour_flags_reach_the_tracer() {
    let dir = Scratch::new("contour-flags");
    let out = dir.path("star.json");
    let args = [
        "contour",
        &fixture("star.png"),
        "--threshold",
        "100",
        "--no-invert",
        "--object",
        "80,62",
        "-o",
        &out,
    ];
    assert_eq!(ok(&args), "", "with -o nothing goes to standard output");
    let file = shape_json::parse(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let source = file.source.unwrap();
    assert_eq!(source.threshold, Some(100));
    assert_eq!(source.inverted, Some(false));
    assert_eq!(file.shape.len(), 60, "the default node count");
    // The point is off the 160-pixel-wide image.
    let line = fails(&["contour", &fixture("star.png"), "--object", "500,62"], 1);
    assert!(line.contains("star.png"), "{line}");
}

#[test]
fn modes_of_a_traced_shape_read_back() {
    let dir = Scratch::new("modes");
    let shape = dir.path("ellipse.json");
    ok(&[
        "contour",
        &fixture("ellipse.png"),
        "--nodes",
        "30",
        "-o",
        &shape,
    ]);
    let text = ok(&["modes", &shape, "--dump-matrices", "--material", "rubber"]);
    let report: ModesReport = serde_json::from_str(&text).expect("physmorph-modes/1");
    assert_eq!(report.format, "physmorph-modes/1");
    assert_eq!(report.nodes.len(), 30);
    assert_eq!(report.modes.len(), 60);
    assert!(report.modes.iter().all(|m| m.len() == 60));
    assert!(report.eigenvalues.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!(report.material.name, "rubber");
    let mass = report.mass.expect("--dump-matrices writes M");
    let stiffness = report.stiffness.expect("--dump-matrices writes K");
    assert_eq!((mass.len(), mass[0].len()), (60, 60));
    assert_eq!((stiffness.len(), stiffness[0].len()), (60, 60));
    // The same shape given as an image gives the same modes.
    let direct = ok(&[
        "modes",
        &fixture("ellipse.png"),
        "--nodes",
        "30",
        "--material",
        "rubber",
    ]);
    let direct: ModesReport = serde_json::from_str(&direct).unwrap();
    assert_eq!(direct.eigenvalues, report.eigenvalues);
    assert!(direct.mass.is_none());
}

#[test]
fn match_writes_matches_the_library_reads() {
    let dir = Scratch::new("match");
    let (a, b) = (dir.path("a.json"), dir.path("b.json"));
    ok(&[
        "contour",
        &fixture("ellipse.png"),
        "--nodes",
        "40",
        "-o",
        &a,
    ]);
    ok(&["contour", &fixture("star.png"), "--nodes", "50", "-o", &b]);
    for method in ["mutual", "optimal", "ordered"] {
        let text = ok(&["match", &a, &b, "--method", method]);
        let m = Matches::from_json(&text, 40, 50).expect("physmorph-matches/1 for these shapes");
        assert_eq!(m.method, method);
        assert!(m.affinity.is_none(), "affinity only on request");
        assert_eq!(m.pairs.len() + m.unmatched_a.len(), 40);
        assert_eq!(m.pairs.len() + m.unmatched_b.len(), 50);
    }
    let text = ok(&["match", &a, &b, "--affinity", "--modes", "12"]);
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    let z = value["affinity"].as_array().expect("the affinity matrix");
    assert_eq!(z.len(), 40);
    assert!(z.iter().all(|row| row.as_array().unwrap().len() == 50));
}

#[test]
fn examples_are_listed_and_usable_as_inputs() {
    let list = ok(&["examples"]);
    for p in examples::pairs() {
        assert!(list.contains(p.name), "{} missing from {list}", p.name);
        let text = ok(&["examples", p.name, "--side", "b"]);
        assert_eq!(shape_json::parse(&text).unwrap().shape, p.b);
    }
    let a = "example:different-counts:a";
    let b = "example:different-counts:b";
    let m = Matches::from_json(&ok(&["match", a, b, "--method", "optimal"]), 48, 60).unwrap();
    assert_eq!(
        m.pairs.len(),
        48,
        "optimal matches every node of the smaller shape"
    );
    fails(&["modes", "example:nope:a"], 1);
    fails(&["modes", "example:circle-to-ellipse"], 1);
}

#[test]
fn bad_usage_exits_2_with_one_line() {
    for args in [
        vec![],
        vec!["frobnicate"],
        vec!["contour"],
        vec!["contour", "x.png", "--nodes", "2"],
        vec!["contour", "x.png", "--nodes", "many"],
        vec!["contour", "x.png", "--threshold", "300"],
        vec!["contour", "x.png", "--threshold", "9", "--otsu"],
        vec!["contour", "x.png", "--object", "left"],
        vec!["modes", "s.json", "--sigma-factor", "-1"],
        vec!["modes", "s.json", "--material", "unobtainium"],
        vec!["match", "a.json", "b.json", "--method", "best"],
        vec!["match", "a.json"],
    ] {
        let line = fails(&args, 2);
        assert!(line.contains("--help"), "{line}");
    }
    assert!(physmorph(&["--help"]).status.success());
    assert!(physmorph(&["--version"]).status.success());
}

#[test]
fn bad_input_exits_1_naming_it() {
    let dir = Scratch::new("bad-input");
    let missing = dir.path("missing.png");
    assert!(fails(&["contour", &missing], 1).contains("missing.png"));

    let truncated = dir.path("truncated.png");
    let png = std::fs::read(fixture("ellipse.png")).unwrap();
    std::fs::write(&truncated, &png[..png.len() / 2]).unwrap();
    assert!(fails(&["contour", &truncated], 1).contains("truncated.png"));

    let text = dir.path("notes.txt");
    std::fs::write(&text, "not an image").unwrap();
    assert!(fails(&["modes", &text], 1).contains("notes.txt"));

    let wrong = dir.path("wrong.json");
    std::fs::write(&wrong, r#"{"format": "physmorph-matches/1", "pairs": []}"#).unwrap();
    assert!(fails(&["modes", &wrong], 1).contains("wrong.json"));
    assert!(fails(&["contour", &wrong], 1).contains("not an image"));

    let collinear = dir.path("line.json");
    std::fs::write(
        &collinear,
        r#"{"format": "physmorph-shape/1", "nodes": [[0, 0], [1, 1], [2, 2], [3, 3]]}"#,
    )
    .unwrap();
    assert!(fails(&["modes", &collinear], 1).contains("line.json"));

    let blank = dir.path("blank.png");
    std::fs::write(&blank, blank_png()).unwrap();
    assert!(fails(&["contour", &blank], 1).contains("uniformly grey"));
}

#[test]
fn unwritable_output_is_named() {
    let dir = Scratch::new("unwritable");
    let target = dir.path("no/such/folder/shape.json");
    let line = fails(&["contour", &fixture("ellipse.png"), "-o", &target], 1);
    assert!(line.contains(&target), "{line}");
}

/// A valid 4×4 PNG of one grey.
fn blank_png() -> Vec<u8> {
    let mut bytes = Vec::new();
    let img = image::GrayImage::from_pixel(4, 4, image::Luma([128]));
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .expect("PNG encoding");
    bytes
}
