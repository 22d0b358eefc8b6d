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
        // The object's traced outline, for the image morph, goes round it: its points about a
        // pixel apart, so more of them than nodes.
        let outline = file.outline.expect("the traced outline");
        assert!(
            outline.len() > 40,
            "{name}: {} outline points",
            outline.len()
        );
    }
}

#[test]
fn objects_the_tracing_leaves_out_are_said() {
    // Two discs, the larger on the left: the largest is traced and the other one said to be
    // left out, on standard error and in the source; one disc alone says nothing.
    let dir = Scratch::new("others");
    let disc = |img: &mut image::GrayImage, cx: f64, r: f64| {
        for (x, y, p) in img.enumerate_pixels_mut() {
            if (x as f64 + 0.5 - cx).hypot(y as f64 + 0.5 - 40.0) < r {
                *p = image::Luma([255]);
            }
        }
    };
    let mut two = image::GrayImage::new(160, 80);
    disc(&mut two, 40.0, 30.0);
    disc(&mut two, 120.0, 15.0);
    let mut one = image::GrayImage::new(160, 80);
    disc(&mut one, 40.0, 30.0);
    let (two_path, one_path) = (dir.path("two.png"), dir.path("one.png"));
    two.save(&two_path).unwrap();
    one.save(&one_path).unwrap();

    let out = physmorph(&["contour", &two_path]);
    assert!(out.status.success(), "{}", stderr(&out));
    let file = shape_json::parse(&stdout(&out)).unwrap();
    assert!(
        file.shape
            .centroid()
            .distance(physmorph::Point::new(40.0, 40.0))
            < 1.0
    );
    assert_eq!(file.source.unwrap().others, Some(1));
    let note = stderr(&out);
    assert!(
        note.starts_with("note: ")
            && note.contains("two.png: 1 other object")
            && note.contains("--object X,Y"),
        "{note}"
    );
    // Asked for the small one: the large one is now the one left out.
    let out = physmorph(&["contour", &two_path, "--object", "120,40"]);
    assert!(
        stderr(&out).contains("the one under --object is traced"),
        "{}",
        stderr(&out)
    );
    // The morph says it too; a lone object says nothing.
    let out = physmorph(&[
        "morph",
        &two_path,
        &one_path,
        "-q",
        "-o",
        &dir.path("r.json"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        stderr(&out).matches("note: ").count(),
        1,
        "{}",
        stderr(&out)
    );
    let out = physmorph(&["contour", &one_path]);
    assert!(out.stderr.is_empty(), "{}", stderr(&out));
    assert_eq!(
        shape_json::parse(&stdout(&out))
            .unwrap()
            .source
            .unwrap()
            .others,
        None
    );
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
fn contour_picks_an_object_by_colour() {
    // photo_like.jpg (tests/fixtures/README.md): an orange blob on a textured green ground.
    let image = fixture("photo_like.jpg");
    let text = ok(&[
        "contour",
        &image,
        "--pick",
        "100,70",
        "--tolerance",
        "25",
        "--blur",
        "1.5",
    ]);
    let file = shape_json::parse(&text).expect("a valid physmorph-shape/1 file");
    assert_eq!(file.shape.len(), 60);
    assert!(!file.shape.self_intersects());
    let source = file.source.expect("the pick's settings");
    let pick = source.pick.expect("the pick is recorded");
    assert_eq!((pick.at.x, pick.at.y, pick.tolerance), (100.0, 70.0, 25.0));
    assert_eq!((source.threshold, source.inverted), (None, None));
    // The blob of make_fixtures.rs: within 3 px of its boundary all along (the issue's target
    // is 95 % of the length; the core's own test measures 1 px on the uncompressed picture).
    let blob = physmorph::synth_photo::Blob {
        c: physmorph::Point::new(104.3, 76.6),
        r0: 48.0,
        a3: 0.12,
        a5: 0.06,
    };
    let share = physmorph::synth_photo::share_within(&file.shape.nodes, &blob.boundary(2000), 3.0);
    assert!(share >= 0.95, "{share}");
    // The tolerance's default applies without --tolerance.
    let text = ok(&["contour", &image, "--pick", "100,70", "--blur", "1.5"]);
    let source = shape_json::parse(&text).unwrap().source.unwrap();
    assert_eq!(
        source.pick.unwrap().tolerance,
        physmorph::contour::DEFAULT_TOLERANCE
    );
    // Bad picks are one line naming the image, exit status 1.
    for (args, says) in [
        (vec!["--pick", "500,70"], "not on the 200×150 image"),
        (
            vec!["--pick", "100,70", "--tolerance", "0"],
            "nothing is picked",
        ),
        (
            vec!["--pick", "100,70", "--tolerance", "250"],
            "whole image",
        ),
    ] {
        let mut all = vec!["contour", image.as_str()];
        all.extend(args);
        let line = fails(&all, 1);
        assert!(
            line.contains("photo_like.jpg") && line.contains(says),
            "{line}"
        );
    }
    // Bad usage, exit status 2: conflicts declared in the grammar, the core's bounds.
    for args in [
        vec!["--pick", "100,70", "--threshold", "100"],
        vec!["--pick", "100,70", "--object", "3,3"],
        vec!["--tolerance", "10"],
        vec!["--pick", "100"],
        vec!["--pick", "100,70", "--tolerance", "-1"],
        vec!["--pick", "100,70", "--tolerance", "nan"],
    ] {
        let mut all = vec!["contour", image.as_str()];
        all.extend(args);
        let line = fails(&all, 2);
        assert!(line.contains("--help"), "{line}");
    }
}

#[test]
fn morph_picks_each_image_at_its_own_pixel() {
    let image = fixture("photo_like.jpg");
    let dir = Scratch::new("two-picks");
    let out = dir.path("r.json");
    // Twice: the first pick is A's, the second B's. B's pixel is off the image, and the
    // error names B's pick, so the second value reached B's tracer only.
    let line = fails(
        &[
            "morph", &image, &image, "--pick", "100,70", "--pick", "500,70", "-o", &out,
        ],
        1,
    );
    assert!(line.contains("not on the 200×150 image"), "{line}");
    let line = fails(
        &[
            "morph", &image, &image, "--pick", "500,70", "--pick", "100,70", "-o", &out,
        ],
        1,
    );
    assert!(line.contains("not on the 200×150 image"), "{line}");
    // Both on the blob: the morph runs, and each shape records its own pick.
    ok(&[
        "morph", &image, &image, "--pick", "100,70", "--pick", "110,80", "--blur", "1.5", "-o",
        &out,
    ]);
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("physmorph-result/1"));
    // Three picks, or two on a command that reads one image: bad usage, exit status 2.
    let three = [
        "morph", &image, &image, "--pick", "1,1", "--pick", "2,2", "--pick", "3,3", "-o", &out,
    ];
    assert!(fails(&three, 2).contains("--pick is given 3 times"));
    let line = fails(&["contour", &image, "--pick", "1,1", "--pick", "2,2"], 2);
    assert!(line.contains("reads one image"), "{line}");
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
    for method in ["paper", "mutual", "optimal", "ordered", "sequence"] {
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
    // A folder where a file goes, and a file where the --frames folder goes.
    let folder = dir.path("");
    let line = fails(&["contour", &fixture("ellipse.png"), "-o", &folder], 1);
    assert!(
        line.contains("cannot write") && line.contains(&folder),
        "{line}"
    );
    let file = dir.path("frames.txt");
    std::fs::write(&file, "in the way").unwrap();
    let args = [
        "morph",
        "--example",
        "circle-to-ellipse",
        "--max-steps",
        "2",
    ];
    let line = fails(
        &[&args[..], &["-o", &dir.path("r.json"), "--frames", &file]].concat(),
        1,
    );
    assert!(
        line.contains("cannot write") && line.contains(&file),
        "{line}"
    );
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

#[test]
fn bench_writes_physmorph_bench_json() {
    // Every stage at 60 nodes, where the default morph takes about 15 steps; the cheap
    // stages at a second node count.
    let text = ok(&["bench", "--json", "--nodes", "60", "--repeats", "1", "-q"]);
    let more = ok(&[
        "bench",
        "--json",
        "--nodes",
        "12",
        "--repeats",
        "1",
        "--stages",
        "contour,element,modal_solve,matching",
    ]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["format"], "physmorph-bench/1");
    assert!(v["machine"]["cpus"].as_u64().unwrap() >= 1);
    let more: serde_json::Value = serde_json::from_str(&more).unwrap();
    let runs: Vec<&serde_json::Value> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .chain(more["runs"].as_array().unwrap())
        .collect();
    assert_eq!(
        more["runs"].as_array().unwrap().len(),
        4,
        "only the stages asked for"
    );
    for stage in [
        "contour",
        "element",
        "modal_solve",
        "matching",
        "integration",
        "render",
        "warp",
        "pipeline",
    ] {
        for m in [60u64, 12] {
            if m == 12 && !["contour", "element", "modal_solve", "matching"].contains(&stage) {
                continue;
            }
            let r = runs
                .iter()
                .find(|r| r["stage"] == stage && r["nodes"] == m)
                .unwrap_or_else(|| panic!("no {stage} at {m} nodes"));
            assert_eq!(r["dof"].as_u64(), Some(2 * m));
            let (lo, mid, hi) = (
                r["min_s"].as_f64().unwrap(),
                r["median_s"].as_f64().unwrap(),
                r["max_s"].as_f64().unwrap(),
            );
            assert!(0.0 < lo && lo <= mid && mid <= hi, "{r}");
        }
    }
    let table = ok(&["bench", "--nodes", "12", "--repeats", "1"]);
    assert!(
        table.contains("modal_solve") && table.contains("m = 12"),
        "{table}"
    );
}

/// Contours of the ellipse and star fixtures with few nodes, so that morphs are quick.
fn small_pair(dir: &Scratch) -> (String, String) {
    let (a, b) = (dir.path("ellipse.json"), dir.path("star.json"));
    ok(&[
        "contour",
        &fixture("ellipse.png"),
        "--nodes",
        "30",
        "-o",
        &a,
    ]);
    ok(&["contour", &fixture("star.png"), "--nodes", "30", "-o", &b]);
    (a, b)
}

/// The keys of physmorph-result/1 and of its steps (shared/cli.md).
fn assert_result_format(v: &serde_json::Value) {
    assert_eq!(v["format"], "physmorph-result/1");
    for key in [
        "parameters",
        "a",
        "b",
        "matches",
        "rigid",
        "stop",
        "steps",
        "energy_unit",
    ] {
        assert!(v.get(key).is_some(), "no {key}");
    }
    assert_eq!(v["a"]["format"], "physmorph-shape/1");
    assert_eq!(v["b"]["format"], "physmorph-shape/1");
    assert_eq!(v["matches"]["format"], "physmorph-matches/1");
    let stop = v["stop"].as_str().unwrap();
    assert!(
        ["approach", "equilibrium", "max_steps", "diverged"].contains(&stop),
        "{stop}"
    );
    let m = v["a"]["nodes"].as_array().unwrap().len();
    let steps = v["steps"].as_array().unwrap();
    // Step 0 is the initial shape, to the rounding of the normalised frame and back.
    let initial = steps[0]["nodes"].as_array().unwrap();
    for (p, q) in initial.iter().zip(v["a"]["nodes"].as_array().unwrap()) {
        for c in 0..2 {
            let d = p[c].as_f64().unwrap() - q[c].as_f64().unwrap();
            assert!(
                d.abs() < 1e-9,
                "step 0 is not the initial shape: {p} vs {q}"
            );
        }
    }
    for s in steps {
        for key in ["t", "energy_global", "total_distance", "mean_distance"] {
            assert!(s[key].as_f64().unwrap().is_finite(), "{key}");
        }
        for key in ["nodes", "energy_local", "charges"] {
            assert_eq!(s[key].as_array().unwrap().len(), m, "{key}");
        }
    }
    // Every parameter is written, defaults included.
    let defaults = serde_json::to_value(physmorph::morph::MorphConfig::default()).unwrap();
    for key in defaults.as_object().unwrap().keys() {
        assert!(
            v["parameters"].get(key).is_some(),
            "parameter {key} missing"
        );
    }
}

#[test]
fn morph_result_and_pictures_read_back() {
    let dir = Scratch::new("morph");
    let (a, b) = small_pair(&dir);
    let (result, gif, svg, frames) = (
        dir.path("result.json"),
        dir.path("morph.gif"),
        dir.path("morph.svg"),
        dir.path("frames"),
    );
    let args = [
        "morph",
        &a,
        &b,
        "--max-steps",
        "25",
        "--k",
        "0.8",
        "-o",
        &result,
        "--gif",
        &gif,
        "--svg",
        &svg,
        "--frames",
        &frames,
        "--color",
        "charges",
        "--size",
        "200x150",
        "-q",
    ];
    let out = physmorph(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        out.stdout.is_empty() && out.stderr.is_empty(),
        "-o and -q keep both quiet"
    );

    let text = std::fs::read_to_string(&result).unwrap();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_result_format(&value);
    let parsed: physmorph::morph::MorphResult = serde_json::from_str(&text).unwrap();
    assert_eq!(parsed.parameters.max_steps, 25);
    assert_eq!(parsed.parameters.k, 0.8);
    let count = parsed.steps.len();
    assert!((2..=26).contains(&count), "{count} steps");

    let gif_bytes = std::fs::read(&gif).unwrap();
    assert_eq!(&gif_bytes[..6], b"GIF89a");
    let names: Vec<String> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), count, "one PNG per step");
    assert!(names.contains(&"frame_000.png".to_string()), "{names:?}");
    let first = image::open(Path::new(&frames).join("frame_000.png")).unwrap();
    assert_eq!((first.width(), first.height()), (200, 150));
    roxmltree::Document::parse(&std::fs::read_to_string(&svg).unwrap()).expect("well-formed SVG");

    // The CLI reads its own result back and draws the very same animation.
    let again = dir.path("again.gif");
    let args = [
        "render", &result, "--gif", &again, "--color", "charges", "--size", "200x150",
    ];
    ok(&args);
    assert_eq!(std::fs::read(&again).unwrap(), gif_bytes);
}

#[test]
fn matches_written_by_match_drive_morph() {
    let dir = Scratch::new("morph-matches");
    let (a, b) = small_pair(&dir);
    let matches = dir.path("matches.json");
    ok(&["match", &a, &b, "--method", "ordered", "-o", &matches]);
    let text = ok(&[
        "morph",
        &a,
        &b,
        "--match",
        &matches,
        "--max-steps",
        "3",
        "-q",
    ]);
    let result: physmorph::morph::MorphResult = serde_json::from_str(&text).unwrap();
    let given = Matches::from_json(&std::fs::read_to_string(&matches).unwrap(), 30, 30).unwrap();
    assert_eq!(result.matches.pairs, given.pairs);
    assert_eq!(result.matches.method, "ordered");

    let bad = dir.path("bad-matches.json");
    std::fs::write(
        &bad,
        r#"{"format": "physmorph-matches/1", "pairs": [[0, 0], [99, 1]]}"#,
    )
    .unwrap();
    assert!(fails(&["morph", &a, &b, "--match", &bad], 1).contains("bad-matches.json"));
}

#[test]
fn morph_help_shows_the_library_defaults() {
    // Wrapped lines joined, so that a default split over two lines reads as one.
    let help = ok(&["morph", "--help"])
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    let default_of = |flag: &str| -> String {
        let at = help
            .find(&format!("--{flag} "))
            .unwrap_or_else(|| panic!("--{flag} is not in the help"));
        let rest = &help[at..];
        let d = rest.find("[default: ").expect("a default") + 10;
        rest[d..d + rest[d..].find(']').unwrap()].to_string()
    };
    let c = physmorph::morph::MorphConfig::default();
    let num = |flag: &str| default_of(flag).parse::<f64>().unwrap();
    assert_eq!(num("k"), c.k);
    assert_eq!(num("dt"), c.dt);
    assert_eq!(
        default_of("damping"),
        format!("{},{}", c.damping[0], c.damping[1])
    );
    assert_eq!(num("newmark-alpha"), c.newmark.alpha());
    assert_eq!(num("newmark-delta"), c.newmark.delta());
    assert_eq!(num("modes-fraction"), c.modes_fraction);
    assert_eq!(num("cx"), c.cx);
    assert_eq!(num("cv"), c.cv);
    let limit = |flag: &str| match default_of(flag).as_str() {
        "none" => None,
        v => Some(v.parse::<f64>().unwrap()),
    };
    assert_eq!(limit("stop-total"), c.stop_total);
    assert_eq!(limit("stop-mean"), c.stop_mean);
    assert_eq!(num("equilibrium"), c.equilibrium);
    assert_eq!(num("max-steps") as usize, c.max_steps);
    assert_eq!(num("divergence-steps") as usize, c.divergence_steps);
    // The switches turn on what the defaults leave off; the rigid part is animated apart
    // unless --rigid or --rigid-in-dynamics says otherwise.
    assert!(!c.implicit_loads);
    assert_eq!(c.rigid, physmorph::morph::RigidMode::Animate);
    assert_eq!(default_of("match"), c.matching.method.name());
    assert_eq!(num("skip-low") as usize, c.matching.skip_low);
    assert_eq!(default_of("material"), c.material.name);
    let physmorph::fem::Sigma::Factor(f) = c.sigma else {
        panic!("the default sigma is a factor of the node spacing");
    };
    assert_eq!(num("sigma-factor"), f);
    // Every parameter names its equation or section.
    for flag in [
        "k",
        "dt",
        "damping",
        "newmark-alpha",
        "modes-fraction",
        "cx",
        "cv",
        "sigma-factor",
    ] {
        let at = help.find(&format!("--{flag} ")).unwrap();
        let entry = &help[at..at + help[at..].find("[default").unwrap()];
        assert!(
            entry.contains("eq. "),
            "--{flag} does not cite its equation: {entry}"
        );
    }
}

#[test]
fn morph_examples_to_standard_output_and_warp_of_images() {
    let text = ok(&[
        "morph",
        "--example",
        "circle-to-ellipse",
        "--max-steps",
        "2",
        "-q",
    ]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_result_format(&v);
    let pair = examples::pair("circle-to-ellipse").unwrap();
    assert_eq!(v["a"]["nodes"].as_array().unwrap().len(), pair.a.len());

    let dir = Scratch::new("warp");
    let (frames, warp_gif) = (dir.path("frames"), dir.path("warp.gif"));
    let args = [
        "morph",
        &fixture("ellipse.png"),
        &fixture("star.png"),
        "--nodes",
        "30",
        "--max-steps",
        "3",
        "-o",
        &dir.path("r.json"),
        "--frames",
        &frames,
        "--warp",
        "--warp-gif",
        &warp_gif,
        "-q",
    ];
    ok(&args);
    let r: physmorph::morph::MorphResult =
        serde_json::from_str(&std::fs::read_to_string(dir.path("r.json")).unwrap()).unwrap();
    let warped = image::open(Path::new(&frames).join("warp_000.png")).unwrap();
    assert_eq!(
        (warped.width(), warped.height()),
        (160, 120),
        "the images' size"
    );
    let count = std::fs::read_dir(&frames).unwrap().count();
    assert_eq!(
        count,
        2 * r.steps.len(),
        "a shape frame and a warped frame per step"
    );
    // The warped GIF: one frame per step at the images' size.
    use image::AnimationDecoder;
    let file = std::io::BufReader::new(std::fs::File::open(&warp_gif).unwrap());
    let gif_frames = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(gif_frames.len(), r.steps.len());
    assert!(gif_frames
        .iter()
        .all(|f| f.buffer().dimensions() == (160, 120)));

    let line = fails(
        &[
            "morph",
            "--example",
            "circle-to-ellipse",
            "--warp-gif",
            &warp_gif,
        ],
        2,
    );
    assert!(line.contains("images"), "{line}");
}

#[test]
fn the_image_morph_of_traced_images_follows_their_edges_between_the_nodes() {
    // A white disc and a white ellipse on black at 12 nodes: the chords between the nodes cut
    // 2.4 px (disc) to 3.9 px (the ellipse's ends) off the objects. The warp maps each image
    // from its traced outline, so at the middle frame both objects fill the same outline and
    // only its own anti-aliased edge is grey (observed 1.3 % of the object's area; 4.4 % when
    // the images are mapped from the chords).
    let dir = Scratch::new("traced-warp");
    let draw = |name: &str, rx: f64, ry: f64| {
        // 4 × 4 samples a pixel: an anti-aliased edge, as a drawing program's.
        let img = image::GrayImage::from_fn(256, 256, |x, y| {
            let inside = (0..16)
                .filter(|k| {
                    let (sx, sy) = (f64::from(k % 4) + 0.5, f64::from(k / 4) + 0.5);
                    let (dx, dy) = (
                        (f64::from(x) + sx / 4.0 - 128.0) / rx,
                        (f64::from(y) + sy / 4.0 - 128.0) / ry,
                    );
                    dx * dx + dy * dy < 1.0
                })
                .count();
            image::Luma([(inside * 255 / 16) as u8])
        });
        let path = dir.path(name);
        img.save(&path).unwrap();
        (path, img)
    };
    let ((pa, ia), (pb, ib)) = (
        draw("disc.png", 70.0, 70.0),
        draw("ellipse.png", 95.0, 50.0),
    );
    let frames = dir.path("frames");
    ok(&[
        "morph",
        &pa,
        &pb,
        "--nodes",
        "12",
        "--warp",
        "--frames",
        &frames,
        "-q",
        "-o",
        &dir.path("r.json"),
    ]);
    let count = std::fs::read_dir(&frames)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("warp_")
        })
        .count();
    let frame = |k: usize| {
        image::open(Path::new(&frames).join(format!("warp_{k:03}.png")))
            .unwrap()
            .to_luma8()
    };
    let grey = |img: &image::GrayImage| img.pixels().filter(|p| (64..=191).contains(&p[0])).count();
    let area = |img: &image::GrayImage| img.pixels().filter(|p| p[0] > 127).count();
    let middle = frame(count / 2);
    let share = grey(&middle) as f64 / area(&middle) as f64;
    assert!(share <= 0.018, "grey {:.2} % of the object", 100.0 * share);
    // The ends are the images.
    let mean_difference = |x: &image::GrayImage, y: &image::GrayImage| {
        x.pixels()
            .zip(y.pixels())
            .map(|(p, q)| f64::from(p[0].abs_diff(q[0])))
            .sum::<f64>()
            / f64::from(x.width() * x.height())
    };
    assert!(mean_difference(&frame(0), &ia) <= 0.5);
    assert!(mean_difference(&frame(count - 1), &ib) <= 0.5);
}

#[test]
fn morph_writes_the_affinity_matrix_only_when_asked() {
    let dir = Scratch::new("affinity");
    let run = |extra: &[&str]| -> serde_json::Value {
        let out = dir.path("r.json");
        let mut args = vec!["morph", "--example", "circle-to-ellipse", "-q", "-o", &out];
        args.extend_from_slice(extra);
        ok(&args);
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap()
    };
    let plain = run(&[]);
    assert!(
        plain["matches"]["affinity"].is_null(),
        "left out by default"
    );
    let asked = run(&["--affinity"]);
    let (m, n) = (
        asked["a"]["nodes"].as_array().unwrap().len(),
        asked["b"]["nodes"].as_array().unwrap().len(),
    );
    let z = asked["matches"]["affinity"].as_array().expect("Z");
    assert_eq!(z.len(), m);
    assert!(z.iter().all(|row| row.as_array().unwrap().len() == n));
    // The rest of the result is the same.
    assert_eq!(plain["matches"]["pairs"], asked["matches"]["pairs"]);
    assert_eq!(plain["steps"], asked["steps"]);
}

#[test]
fn morph_writes_a_sheet_of_warped_images_side_by_side() {
    let dir = Scratch::new("sheet");
    let sheet = dir.path("sheet.png");
    let morph = |frames: &str| {
        vec![
            "morph".to_string(),
            fixture("ellipse.png"),
            fixture("star.png"),
            "--nodes".into(),
            "30".into(),
            "-o".into(),
            dir.path("r.json"),
            "--warp-sheet".into(),
            sheet.clone(),
            "--sheet-frames".into(),
            frames.into(),
            "-q".into(),
        ]
    };
    let args = morph("3");
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let picture = image::open(&sheet).unwrap().to_rgba8();
    // Three images of 160 × 120 side by side; the first is A's image itself (the first
    // warped frame is A, issue #21), so its pixels are the fixture's.
    assert_eq!(picture.dimensions(), (480, 120));
    let a = image::open(fixture("ellipse.png")).unwrap().to_rgba8();
    let differ = (0..160)
        .flat_map(|x| (0..120).map(move |y| (x, y)))
        .filter(|&(x, y)| picture.get_pixel(x, y)[0].abs_diff(a.get_pixel(x, y)[0]) > 2)
        .count();
    assert_eq!(differ, 0);
    // A count outside 2-12 is refused before the morph runs, with the range named.
    let args = morph("1");
    let line = fails(&args.iter().map(String::as_str).collect::<Vec<_>>(), 2);
    assert!(line.contains("2 to 12"), "{line}");
}

#[test]
fn morph_and_render_refuse_bad_usage_and_input() {
    let dir = Scratch::new("morph-bad");
    let (a, b) = small_pair(&dir);
    fails(&["morph", &a], 2);
    fails(&["morph", &a, &b, "--example", "circle-to-ellipse"], 2);
    fails(&["morph", &a, &b, "--newmark-alpha", "0.1"], 2);
    fails(&["morph", &a, &b, "--modes-fraction", "1.5"], 2);
    fails(&["morph", &a, &b, "--damping", "0.01"], 2);
    fails(&["morph", &a, &b, "--rigid", "--rigid-animate"], 2);
    let line = fails(&["morph", &a, &b, "--warp"], 2);
    assert!(line.contains("--frames <DIR>"), "{line}");
    fails(&["morph", &a, &b, "--stop-mean", "-3"], 2);
    let line = fails(
        &["morph", &a, &b, "--gif", &dir.path("no/such/dir/m.gif")],
        1,
    );
    assert!(line.contains("no/such/dir/m.gif"), "{line}");
    assert!(
        line.contains("folder") && line.contains("does not exist"),
        "{line}"
    );
    fails(&["render", &a], 2);
    let line = fails(&["render", &a, "--gif", &dir.path("x.gif")], 1);
    assert!(line.contains("physmorph-shape/1"), "{line}");
    // Limits on work (docs/limits.md): steps, and the memory of the frames drawn.
    let line = fails(&["morph", &a, &b, "--max-steps", "10001"], 2);
    assert!(
        line.contains("--max-steps") && line.contains("10000"),
        "{line}"
    );
}

#[test]
fn malformed_result_files_are_named_with_advice() {
    let dir = Scratch::new("bad-result");
    let (a, b) = small_pair(&dir);
    let result = dir.path("result.json");
    ok(&["morph", &a, &b, "--max-steps", "2", "-o", &result]);
    let good: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&result).unwrap()).unwrap();
    let gif = dir.path("m.gif");
    let mut short_step = good.clone();
    short_step["steps"][1]["nodes"] = serde_json::json!([[0, 0], [1, 0], [0, 1]]);
    let mut no_steps = good.clone();
    no_steps["steps"] = serde_json::json!([]);
    let mut no_format = good.clone();
    no_format.as_object_mut().unwrap().remove("format");
    for (name, text, says) in [
        (
            "truncated",
            good.to_string()[..200].to_string(),
            "not valid JSON",
        ),
        ("no-format", no_format.to_string(), "no \"format\""),
        ("no-steps", no_steps.to_string(), "no steps"),
        ("short-step", short_step.to_string(), "nodes"),
    ] {
        let path = dir.path(&format!("{name}.json"));
        std::fs::write(&path, text).unwrap();
        let line = fails(&["render", &path, "--gif", &gif], 1);
        assert!(line.contains(says), "{name}: {line}");
    }
    assert!(!Path::new(&gif).exists());
}

#[test]
fn a_gif_past_the_memory_limit_is_refused_before_drawing() {
    let dir = Scratch::new("frame-limit");
    let (a, b) = small_pair(&dir);
    let result = dir.path("result.json");
    ok(&["morph", &a, &b, "--max-steps", "3", "-o", &result]);
    // 70 frames of 4096×4096 make a GIF of about 1120 MiB, past the 1024 MiB allowed; the
    // refusal comes before any frame is drawn, so this test is quick.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&result).unwrap()).unwrap();
    let first = v["steps"][0].clone();
    v["steps"] = serde_json::Value::Array(vec![first; 70]);
    std::fs::write(&result, v.to_string()).unwrap();
    let gif = dir.path("m.gif");
    let line = fails(
        &["render", &result, "--gif", &gif, "--size", "4096x4096"],
        1,
    );
    assert!(
        line.contains("70 frames of 4096×4096") && line.contains("1120 MiB"),
        "{line}"
    );
    assert!(
        line.contains("--size") && line.contains("--max-steps"),
        "{line}"
    );
    assert!(!Path::new(&gif).exists());
    ok(&["render", &result, "--gif", &gif, "--size", "64x48"]);
    assert!(Path::new(&gif).exists());
}

#[test]
fn batch_reports_each_pair_and_survives_a_bad_one() {
    let dir = Scratch::new("batch");
    let (a, b) = small_pair(&dir);
    let list = dir.path("pairs.txt");
    let blank = dir.path("blank.png");
    std::fs::write(&blank, blank_png()).unwrap();
    std::fs::write(
        &list,
        format!(
            "# two good pairs, a missing file and an image without an object\n{a} {b} first\n\n\
             {b} {a} second\nmissing.png {b} third\n{blank} {b} fourth\n"
        ),
    )
    .unwrap();
    let out_dir = dir.path("out");
    let args = [
        "batch",
        &list,
        "--out",
        &out_dir,
        "--max-steps",
        "4",
        "--gif",
        "--jobs",
        "2",
    ];
    let out = physmorph(&args);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let report = stdout(&out);
    let status: Vec<&str> = report.lines().collect();
    assert_eq!(status.len(), 4, "{report}");
    assert_eq!(
        status.iter().filter(|l| l.starts_with("ok ")).count(),
        2,
        "{report}"
    );
    let failed: Vec<&&str> = status.iter().filter(|l| l.starts_with("failed ")).collect();
    assert_eq!(failed.len(), 2, "{report}");
    assert!(failed
        .iter()
        .any(|l| l.contains("third") && l.contains("missing.png")));
    assert!(failed
        .iter()
        .any(|l| l.contains("fourth") && l.contains("blank.png")));
    let err = stderr(&out);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: 2 of 4 pairs failed"), "{err}");

    for name in ["first", "second"] {
        let text =
            std::fs::read_to_string(Path::new(&out_dir).join(format!("{name}.json"))).unwrap();
        assert_result_format(&serde_json::from_str(&text).unwrap());
        assert!(Path::new(&out_dir).join(format!("{name}.gif")).is_file());
    }
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(Path::new(&out_dir).join("batch.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["format"], "physmorph-batch/1");
    let pairs = summary["pairs"].as_array().unwrap();
    let by_name = |n: &str| pairs.iter().find(|p| p["name"] == n).unwrap();
    assert_eq!(by_name("first")["status"], "ok");
    assert_eq!(by_name("second")["status"], "ok");
    assert_eq!(by_name("third")["status"], "failed");
    assert_eq!(by_name("fourth")["status"], "failed");
    assert!(!Path::new(&out_dir).join("fourth.json").exists());
    assert!(by_name("third")["error"]
        .as_str()
        .unwrap()
        .contains("missing.png"));
}

#[test]
fn batch_pairs_two_folders_by_name() {
    let dir = Scratch::new("batch-dirs");
    let (a_dir, b_dir, out_dir) = (dir.path("from"), dir.path("to"), dir.path("out"));
    std::fs::create_dir_all(&a_dir).unwrap();
    std::fs::create_dir_all(&b_dir).unwrap();
    std::fs::copy(fixture("ellipse.png"), Path::new(&a_dir).join("blob.png")).unwrap();
    std::fs::copy(fixture("star.png"), Path::new(&b_dir).join("blob.png")).unwrap();
    std::fs::copy(fixture("star.png"), Path::new(&a_dir).join("lonely.png")).unwrap();
    let args = [
        "batch",
        "--dirs",
        &a_dir,
        &b_dir,
        "--out",
        &out_dir,
        "--nodes",
        "30",
        "--max-steps",
        "3",
        "-q",
    ];
    let out = physmorph(&args);
    assert_eq!(out.status.code(), Some(1));
    let report = stdout(&out);
    assert!(
        report.lines().any(|l| l.starts_with("ok      blob:")),
        "{report}"
    );
    assert!(
        report
            .lines()
            .any(|l| l.starts_with("failed  lonely:") && l.contains("no file named")),
        "{report}"
    );
    assert!(Path::new(&out_dir).join("blob.json").is_file());
    fails(&["batch", "--out", &out_dir], 2);
    fails(&["batch", &dir.path("nope.txt"), "--out", &out_dir], 1);
}

/// The committed result fixture read by the page's unit test (web/src/cli-result.test.ts),
/// and the command that writes it, from the repository's root (tests/fixtures/README.md).
const RESULT_FIXTURE: &str = "result_ellipse_star.json";
const RESULT_FIXTURE_ARGS: [&str; 5] = [
    "morph",
    "tests/fixtures/ellipse.png",
    "tests/fixtures/star.png",
    "--nodes",
    "16",
];

/// Whether two JSON values agree: the same structure, keys, strings and integers, and floating
/// point numbers within `tol` of each other relative to max(1, |a|).
fn same_json(
    a: &serde_json::Value,
    b: &serde_json::Value,
    tol: f64,
    at: &str,
) -> Result<(), String> {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let (kx, ky): (Vec<_>, Vec<_>) = (x.keys().collect(), y.keys().collect());
            if kx != ky {
                return Err(format!("{at}: keys {kx:?} vs {ky:?}"));
            }
            x.iter()
                .try_for_each(|(k, v)| same_json(v, &y[k], tol, &format!("{at}.{k}")))
        }
        (Value::Array(x), Value::Array(y)) => {
            if x.len() != y.len() {
                return Err(format!("{at}: {} vs {} elements", x.len(), y.len()));
            }
            x.iter()
                .zip(y)
                .enumerate()
                .try_for_each(|(i, (v, w))| same_json(v, w, tol, &format!("{at}[{i}]")))
        }
        (Value::Number(x), Value::Number(y)) if x.is_f64() || y.is_f64() => {
            let (p, q) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            if (p - q).abs() <= tol * p.abs().max(1.0) {
                Ok(())
            } else {
                Err(format!("{at}: {p} vs {q}"))
            }
        }
        _ if a == b => Ok(()),
        _ => Err(format!("{at}: {a} vs {b}")),
    }
}

#[test]
fn committed_result_fixture_is_what_the_cli_writes() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = Command::new(env!("CARGO_BIN_EXE_physmorph"))
        .args(RESULT_FIXTURE_ARGS)
        .arg("-q")
        .current_dir(&root)
        .output()
        .expect("the physmorph binary runs");
    assert!(out.status.success(), "{}", stderr(&out));
    let fresh: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_result_format(&fresh);
    let committed: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fixture(RESULT_FIXTURE)).unwrap()).unwrap();
    // Ten Newmark steps from the same inputs: only the last bits of the dense kernels (which
    // SIMD path the CPU takes, debug or release) may differ, far below 1e-7 of a pixel.
    if let Err(diff) = same_json(&fresh, &committed, 1e-7, "result") {
        panic!(
            "tests/fixtures/{RESULT_FIXTURE} is not what the CLI writes now ({diff}); write it \
             again with `cargo run -p physmorph -- {} -o tests/fixtures/{RESULT_FIXTURE}`",
            RESULT_FIXTURE_ARGS.join(" ")
        );
    }
    // The CLI reads its own result back.
    let dir = Scratch::new("fixture");
    ok(&[
        "render",
        &fixture(RESULT_FIXTURE),
        "--svg",
        &dir.path("f.svg"),
    ]);
    assert!(Path::new(&dir.path("f.svg")).is_file());
}

/// The committed parameter schema read by the page's unit tests (web/src/params.test.ts).
const SCHEMA_FIXTURE: &str = "parameter_schema.json";

#[test]
fn committed_schema_fixture_is_what_the_cli_writes() {
    let fresh = ok(&["params"]);
    let committed = std::fs::read_to_string(fixture(SCHEMA_FIXTURE)).unwrap();
    assert!(
        fresh == committed,
        "tests/fixtures/{SCHEMA_FIXTURE} is not the core's parameter schema; write it again \
         with `cargo run -p physmorph -- params -o tests/fixtures/{SCHEMA_FIXTURE}`"
    );
}

/// The flags take the core's bounds: k has none above (the page's old 1000 did), the step
/// limit is the schema's, and a refusal says the range.
#[test]
fn flags_take_the_schemas_bounds() {
    let dir = Scratch::new("bounds");
    let (a, b) = small_pair(&dir);
    let out = ok(&["morph", &a, &b, "--k", "2000", "--max-steps", "3", "-q"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["parameters"]["k"], 2000.0);
    let line = fails(&["morph", &a, &b, "--max-steps", "10001"], 2);
    assert!(line.contains("a whole number from 0 to 10000"), "{line}");
    let line = fails(&["morph", &a, &b, "--newmark-delta", "0.4"], 2);
    assert!(line.contains("≥ 0.5"), "{line}");
}

/// SVG wherever a shape goes: a file's first closed path (its group's transform applied), a
/// path of a chosen id, a path string; a malformed SVG or one without the id says so.
#[test]
fn svg_files_and_path_strings_are_shapes() {
    let out = ok(&["contour", &fixture("drop.svg"), "--nodes", "40"]);
    let file = physmorph::io::shape_json::parse(&out).unwrap();
    assert_eq!(file.shape.len(), 40);
    // The drop's control points span y in [-30, 25] before the group's scale 1.5 and shift
    // 60: y in [15, 97.5]; its nodes lie within, the top one less than a node spacing below
    // the tip (evenly spaced nodes need not fall on it).
    let ys: Vec<f64> = file.shape.nodes.iter().map(|p| p.y).collect();
    let spacing = file.shape.mean_spacing();
    let top = ys.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(top >= 15.0 - 1e-3 && top < 15.0 + spacing, "top {top}");
    assert!(ys.iter().all(|&y| y <= 97.5 + 1e-3), "{ys:?}");
    let boxed = ok(&[
        "contour",
        &format!("{}#box", fixture("drop.svg")),
        "--nodes",
        "20",
    ]);
    let boxed = physmorph::io::shape_json::parse(&boxed).unwrap();
    assert!(boxed.shape.nodes.iter().all(|p| p.y > 75.0), "not the box");
    let dir = Scratch::new("svg");
    let out = ok(&[
        "morph",
        &fixture("drop.svg"),
        "path:M 40 30 L 120 30 L 120 90 L 40 90 Z",
        "--nodes",
        "30",
        "--max-steps",
        "5",
        "-q",
        "-o",
        &dir.path("r.json"),
    ]);
    assert!(out.is_empty());
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path("r.json")).unwrap()).unwrap();
    assert_eq!(r["a"]["nodes"].as_array().unwrap().len(), 30);
    assert_eq!(r["b"]["nodes"].as_array().unwrap().len(), 30);
    let bad = dir.path("bad.svg");
    std::fs::write(
        &bad,
        "<svg xmlns='http://www.w3.org/2000/svg'><path d='M 0 0 L 9 9'",
    )
    .unwrap();
    let line = fails(&["contour", &bad], 1);
    assert!(line.contains("the SVG cannot be read"), "{line}");
    let line = fails(&["contour", &format!("{}#nope", fixture("drop.svg"))], 1);
    assert!(line.contains("no path with id 'nope'"), "{line}");
    let line = fails(
        &["morph", "path:M 0 0 L 10 0", "example:circle-to-ellipse:b"],
        1,
    );
    assert!(line.contains("no closed path"), "{line}");
}
