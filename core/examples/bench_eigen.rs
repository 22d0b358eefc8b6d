//! Benchmark of the modal solve K Φ = M Φ Ω against `scipy.linalg.eigh(K, M)` (LAPACK dsygvd)
//! on the same matrices, side by side in one run.
//!
//! Builds M and K for a rounded-square contour of m = 200, 500, 1000 nodes (orders 2m = 400,
//! 1000, 2000; other node counts may be given as arguments), times `modal::solve` (median of
//! a few runs), writes the matrices to a temporary directory and runs
//! `scripts/bench_eigen_scipy.py` on them, once with one BLAS thread and once with the BLAS
//! default, then prints a table with the ratios ours / scipy. It also times the whole morph
//! of that contour into an ellipse of as many nodes (`morph::morph` with the defaults and the
//! result written as JSON) in this process, and the command line on the same pair, `physmorph
//! morph A.json B.json -q -o OUT` of the same build (the binary beside this example, so build
//! it first), process start and files included; with the default features A's and B's solves
//! run side by side (`physmorph::threads`). Each command-line run is followed by one
//! single-threaded scipy solve of the same order in a scipy process kept running
//! (`bench_eigen_scipy.py DIR serve`), 21 rounds (5 at order 2000), so that the two are timed
//! under the same load; both morphs are printed as multiples of those solves (issue #23's
//! goal, for the command line: ≤ 2.5×), median against median and least against least.
//!
//! Run: `cargo build --release -p physmorph --bin physmorph --example bench_eigen &&
//! target/release/examples/bench_eigen [200 500 1000]`, and with
//! `--features parallel` for multi-threaded kernels, `--features lapack` for the LAPACK backend
//! (the system's OpenBLAS, see `modal::BACKEND`).

use physmorph::examples;
use physmorph::fem::{Model, ModelParams};
use physmorph::geometry::{Point, Shape};
use physmorph::io::shape_json::ShapeFile;
use physmorph::modal;
use std::fs;
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

struct Timing {
    median: f64,
    min: f64,
    max: f64,
}

fn time<T>(repeats: usize, mut f: impl FnMut() -> T) -> (Timing, T) {
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats {
        let t0 = Instant::now();
        last = Some(f());
        times.push(t0.elapsed().as_secs_f64());
    }
    (timing(times), last.expect("at least one repeat"))
}

/// Median, least and greatest of `times` (not empty), seconds.
fn timing(mut times: Vec<f64>) -> Timing {
    times.sort_by(f64::total_cmp);
    Timing {
        median: times[times.len() / 2],
        min: times[0],
        max: times[times.len() - 1],
    }
}

/// Rounds of the whole-morph comparison: one command-line morph, then one single-threaded
/// scipy solve, so that each pair is timed under the same load (a shared machine's load moves
/// within seconds, and the two used to be timed a minute apart, 5 and 3 times).
fn rounds_for(order: usize) -> usize {
    if order >= 2000 {
        5
    } else {
        21
    }
}

/// `scripts/bench_eigen_scipy.py DIR serve 1 ORDER...`: a scipy process that times one solve
/// of an order for each order written to it ([`Server::solve`]).
struct Server {
    child: std::process::Child,
    output: std::io::BufReader<std::process::ChildStdout>,
    /// Its first line: numpy's, scipy's and the BLAS's versions.
    versions: serde_json::Value,
}

impl Server {
    fn start(dir: &Path, orders: &[usize]) -> Result<Server, String> {
        let mut child = Command::new("python3")
            .arg(script())
            .arg(dir)
            .args(["serve", "1"])
            .args(orders.iter().map(|o| o.to_string()))
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .map_err(|e| format!("cannot run python3: {e}"))?;
        let mut output = std::io::BufReader::new(child.stdout.take().ok_or("no standard output")?);
        let mut line = String::new();
        output
            .read_line(&mut line)
            .map_err(|e| format!("the scipy server: {e}"))?;
        let versions = serde_json::from_str(&line)
            .map_err(|e| format!("the scipy server's first line {line:?}: {e}"))?;
        Ok(Server {
            child,
            output,
            versions,
        })
    }

    /// One timed solve of `order`, seconds.
    fn solve(&mut self, order: usize) -> Result<f64, String> {
        let input = self.child.stdin.as_mut().ok_or("no standard input")?;
        writeln!(input, "{order}").map_err(|e| format!("the scipy server: {e}"))?;
        input
            .flush()
            .map_err(|e| format!("the scipy server: {e}"))?;
        let mut line = String::new();
        self.output
            .read_line(&mut line)
            .map_err(|e| format!("the scipy server: {e}"))?;
        line.trim()
            .parse()
            .map_err(|e| format!("the scipy server's answer {line:?}: {e}"))
    }

    /// Ends the process (its input closed) and gives back its versions line.
    fn stop(mut self) -> serde_json::Value {
        drop(self.child.stdin.take());
        let _ = self.child.wait();
        self.versions
    }
}

fn write_f64(path: &Path, values: impl Iterator<Item = f64>) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(fs::File::create(path)?);
    for v in values {
        out.write_all(&v.to_le_bytes())?;
    }
    out.flush()
}

fn repeats_for(order: usize) -> usize {
    if order >= 2000 {
        3
    } else {
        5
    }
}

/// `scripts/bench_eigen_scipy.py`, beside this crate.
fn script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/bench_eigen_scipy.py")
}

fn scipy(dir: &Path, threads: usize, orders: &[usize]) -> Result<serde_json::Value, String> {
    let repeats = repeats_for(*orders.iter().max().unwrap_or(&0));
    let output = Command::new("python3")
        .arg(script())
        .arg(dir)
        .arg(repeats.to_string())
        .arg(threads.to_string())
        .args(orders.iter().map(|o| o.to_string()))
        .output()
        .map_err(|e| format!("cannot run python3: {e}"))?;
    if !output.status.success() {
        return Err(String::from_utf8_lossy(&output.stderr).into_owned());
    }
    serde_json::from_slice(&output.stdout).map_err(|e| format!("bad output from the script: {e}"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut counts: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    if counts.is_empty() {
        counts = vec![200, 500, 1000];
    }
    let dir: PathBuf =
        std::env::temp_dir().join(format!("physmorph-bench-eigen-{}", std::process::id()));
    fs::create_dir_all(&dir)?;
    let parallel = cfg!(feature = "parallel");
    println!(
        "physmorph modal::solve ({}, {}) vs scipy.linalg.eigh(K, M)",
        modal::BACKEND,
        if parallel { "threads" } else { "one thread" }
    );

    // The command-line binary of the same build, beside this example (target/<profile>/).
    let physmorph_cli = std::env::current_exe()?
        .parent()
        .and_then(Path::parent)
        .map(|d| d.join(format!("physmorph{}", std::env::consts::EXE_SUFFIX)))
        .filter(|p| p.exists())
        .ok_or(
            "build the command line first: cargo build --release -p physmorph --bin physmorph",
        )?;
    let mut ours = Vec::new();
    for &m in &counts {
        let shape = Shape::new(examples::rounded_square(Point::new(200.0, 200.0), 100.0, m))?;
        let (build, model) = time(1, || Model::build(&shape, &ModelParams::default()));
        let model = model?;
        let order = model.dof();
        let (solve, modes) = time(repeats_for(order), || {
            modal::solve(&model.mass, &model.stiffness)
        });
        let modes = modes?;
        write_f64(
            &dir.join(format!("mass_{order}.f64")),
            model.mass.iter().copied(),
        )?;
        write_f64(
            &dir.join(format!("stiffness_{order}.f64")),
            model.stiffness.iter().copied(),
        )?;
        write_f64(
            &dir.join(format!("eigenvalues_{order}.f64")),
            modes.eigenvalues.iter().copied(),
        )?;
        eprintln!(
            "order {order}: model built in {:.3} s (cond(G) = {:.1e}), solve median {:.3} s",
            build.median,
            model.element.condition_number(),
            solve.median
        );
        let b = Shape::new(examples::ellipse(
            Point::new(210.0, 190.0),
            120.0,
            80.0,
            0.3,
            m,
        ))?;
        let (whole, result) = time(repeats_for(order).min(3), || {
            physmorph::morph::morph(&shape, &b, None, &physmorph::morph::MorphConfig::default())
                .map(|mut r| {
                    // As the command line writes it: the affinity matrix only when asked.
                    r.matches.affinity = None;
                    serde_json::to_vec(&r).map(|json| (r.steps.len(), json.len()))
                })
        });
        let (steps, bytes) = result??;
        eprintln!(
            "m = {m}: whole morph in process median {:.3} s ({} steps, {bytes} bytes of JSON)",
            whole.median,
            steps - 1
        );
        // The command line itself on the same pair, process start and file I/O included: run
        // below, interleaved with scipy's solves.
        let (pa, pb) = (
            dir.join(format!("a_{m}.json")),
            dir.join(format!("b_{m}.json")),
        );
        fs::write(&pa, ShapeFile::new(shape.clone(), None).to_json())?;
        fs::write(&pb, ShapeFile::new(b.clone(), None).to_json())?;
        ours.push((order, solve, (m, whole)));
    }

    let orders: Vec<usize> = ours.iter().map(|(o, _, _)| *o).collect();
    let mut server = Server::start(&dir, &orders)?;
    let mut interleaved = Vec::new();
    for &(order, _, (m, _)) in &ours {
        let (pa, pb, out) = (
            dir.join(format!("a_{m}.json")),
            dir.join(format!("b_{m}.json")),
            dir.join(format!("result_{m}.json")),
        );
        let (mut cli, mut solves) = (Vec::new(), Vec::new());
        for _ in 0..rounds_for(order) {
            let t0 = Instant::now();
            let status = Command::new(&physmorph_cli)
                .args(["morph".as_ref(), pa.as_os_str(), pb.as_os_str()])
                .args(["-q".as_ref(), "-o".as_ref(), out.as_os_str()])
                .status()?;
            cli.push(t0.elapsed().as_secs_f64());
            if !status.success() {
                return Err(format!("{} morph failed", physmorph_cli.display()).into());
            }
            solves.push(server.solve(order)?);
        }
        let (cli, solves) = (timing(cli), timing(solves));
        eprintln!(
            "m = {m}: physmorph morph median {:.3} s, scipy beside it {:.3} s",
            cli.median, solves.median
        );
        interleaved.push((cli, solves));
    }
    let versions = server.stop();
    let runs = [1usize, 0].map(|threads| scipy(&dir, threads, &orders));
    fs::remove_dir_all(&dir)?;

    let median_of = |run: &Result<serde_json::Value, String>, order: usize| -> Option<(f64, f64)> {
        let v = run.as_ref().ok()?;
        let r = v["runs"].as_array()?.iter().find(|r| r["order"] == order)?;
        Some((
            r["median_s"].as_f64()?,
            r["max_rel_eigenvalue_diff"].as_f64()?,
        ))
    };
    println!(
        "scipy {} numpy {} BLAS {}",
        versions["scipy"], versions["numpy"], versions["blas"]
    );
    println!(
        "{:>6} {:>11} {:>9} {:>9} {:>14} {:>8} {:>16} {:>8} {:>12}",
        "order",
        "ours_med_s",
        "min_s",
        "max_s",
        "scipy_1thr_s",
        "ratio",
        "scipy_default_s",
        "ratio",
        "max_rel_dλ",
    );
    for (order, t, _) in &ours {
        let one = median_of(&runs[0], *order);
        let all = median_of(&runs[1], *order);
        let cell = |x: Option<(f64, f64)>| match x {
            Some((s, _)) => (format!("{s:.3}"), format!("{:.2}x", t.median / s)),
            None => ("n/a".into(), "n/a".into()),
        };
        let (s1, r1) = cell(one);
        let (s0, r0) = cell(all);
        let diff = one
            .or(all)
            .map_or("n/a".into(), |(_, d)| format!("{d:.1e}"));
        println!(
            "{order:>6} {:>11.3} {:>9.3} {:>9.3} {s1:>14} {r1:>8} {s0:>16} {r0:>8} {diff:>12}",
            t.median, t.min, t.max
        );
    }
    println!(
        "whole morph, the rounded square into the ellipse: `physmorph morph A.json B.json -q -o OUT` (defaults, process start and files included; A's and B's solves side by side: {}), each run followed by one single-threaded scipy solve of the order, {} and {} rounds; and morph::morph in this process with the JSON made",
        cfg!(feature = "threads"),
        rounds_for(0),
        rounds_for(2000),
    );
    // Medians against medians, and the least against the least: the machines are shared, and
    // other jobs only ever add time (issue #23 took the least of scipy's solves). The last
    // column is against the single-threaded solves of the table above, timed one after the
    // other with the matrices hot in cache, as this table's scipy column was until the
    // rounds were interleaved.
    println!(
        "{:>6} {:>9} {:>9} {:>9} {:>14} {:>12} {:>12} {:>17} {:>15} {:>15} {:>13}",
        "order",
        "cli_med_s",
        "min_s",
        "max_s",
        "scipy_1thr_s",
        "cli / scipy",
        "scipy_min_s",
        "cli_min / s_min",
        "in_process_s",
        "in_proc / scipy",
        "cli / batch"
    );
    for ((order, _, (_, whole)), (cli, solves)) in ours.iter().zip(&interleaved) {
        let batch = median_of(&runs[0], *order)
            .map_or("n/a".into(), |(s, _)| format!("{:.2}x", cli.median / s));
        println!(
            "{order:>6} {:>9.3} {:>9.3} {:>9.3} {:>14.3} {:>12} {:>12.3} {:>17} {:>15.3} {:>15} {batch:>13}",
            cli.median,
            cli.min,
            cli.max,
            solves.median,
            format!("{:.2}x", cli.median / solves.median),
            solves.min,
            format!("{:.2}x", cli.min / solves.min),
            whole.median,
            format!("{:.2}x", whole.median / solves.median),
        );
    }
    for run in &runs {
        if let Err(e) = run {
            eprintln!("scipy run failed: {e}");
        }
    }
    Ok(())
}
