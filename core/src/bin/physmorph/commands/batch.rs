//! `physmorph batch`: many morphs in one call, in parallel on every core (rayon), each
//! pair's outcome reported as it finishes and a failed pair not stopping the others.

use crate::args::BatchCommand;
use crate::commands::morph::{given_matches, run_morph, stop_name, summary};
use crate::failure::Failure;
use crate::input::{self, Loaded};
use crate::progress::Progress;
use crate::{output, pictures};
use physmorph::export;
use physmorph::morph::MorphConfig;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The `format` of the batch report, OUT/batch.json.
pub const FORMAT: &str = "physmorph-batch/1";

/// Extensions of the files `--dirs` pairs up: shape files and images.
const EXTENSIONS: [&str; 6] = ["json", "png", "jpg", "jpeg", "gif", "bmp"];

/// One pair to morph.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Name of its outputs, OUT/NAME.json.
    pub name: String,
    /// The initial shape (path or example).
    pub a: String,
    /// The target shape.
    pub b: String,
    /// Why it cannot run at all (a file without a partner).
    pub problem: Option<String>,
}

/// What became of one pair (an element of `pairs` in batch.json).
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    /// The pair's name.
    pub name: String,
    /// Its initial shape.
    pub a: String,
    /// Its target shape.
    pub b: String,
    /// "ok" or "failed".
    pub status: &'static str,
    /// The files written, relative to OUT.
    pub files: Vec<String>,
    /// The stop criterion that ended the morph.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop: Option<String>,
    /// Integration steps taken.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<usize>,
    /// Mean distance of the nodes to their targets at the end, pixels.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mean_distance: Option<f64>,
    /// How the morph went, in words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub summary: Option<String>,
    /// Why it failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

#[derive(Serialize)]
struct Report<'a> {
    format: &'static str,
    pairs: &'a [Outcome],
}

/// Morphs every pair and writes OUT/batch.json; fails (status 1) when any pair failed.
pub fn run(cmd: &BatchCommand, quiet: bool) -> Result<(), Failure> {
    let config = cmd.morph.config()?;
    let jobs = match (&cmd.list, &cmd.dirs) {
        (Some(list), _) => read_list(list)?,
        (None, Some(dirs)) if dirs.len() == 2 => pair_dirs(&dirs[0], &dirs[1])?,
        _ => {
            return Err(Failure::usage(
                "give a LIST file or --dirs A_DIR B_DIR (see `physmorph batch --help`)",
            ))
        }
    };
    output::create_dir(&cmd.out)?;
    let threads = cmd.jobs.unwrap_or(0);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| {
            Failure::new(format!(
                "cannot start {threads} threads: {e} (give a smaller --jobs)"
            ))
        })?;
    let progress = Progress::bar(jobs.len() as u64, "pairs", quiet);
    let outcomes: Vec<Outcome> = pool.install(|| {
        jobs.par_iter()
            .map(|job| {
                let outcome = run_job(job, cmd, &config);
                let line = match &outcome.error {
                    None => format!("ok      {}: {}", job.name, outcome_line(&outcome)),
                    Some(e) => format!("failed  {}: {e}", job.name),
                };
                progress.println(&line);
                progress.inc();
                outcome
            })
            .collect()
    });
    drop(progress);

    let report = export::json(&Report {
        format: FORMAT,
        pairs: &outcomes,
    })
    .map_err(|e| Failure::new(e.to_string()))?;
    let report_path = cmd.out.join("batch.json");
    output::write_file(&report_path, report.as_bytes())?;
    let failed = outcomes.iter().filter(|o| o.error.is_some()).count();
    if failed > 0 {
        return Err(Failure::new(format!(
            "{failed} of {} pairs failed (see the lines above and {})",
            outcomes.len(),
            report_path.display()
        )));
    }
    Ok(())
}

fn outcome_line(o: &Outcome) -> String {
    format!(
        "{} -> {}",
        o.summary.as_deref().unwrap_or_default(),
        o.files.join(", ")
    )
}

/// One pair, start to finish; every failure becomes the outcome's `error`.
fn run_job(job: &Job, cmd: &BatchCommand, config: &MorphConfig) -> Outcome {
    let mut outcome = Outcome {
        name: job.name.clone(),
        a: job.a.clone(),
        b: job.b.clone(),
        status: "failed",
        files: Vec::new(),
        stop: None,
        steps: None,
        mean_distance: None,
        summary: None,
        error: job.problem.clone(),
    };
    if outcome.error.is_some() {
        return outcome;
    }
    if let Err(e) = morph_job(job, cmd, config, &mut outcome) {
        outcome.error = Some(e.to_string());
    } else {
        outcome.status = "ok";
    }
    outcome
}

fn morph_job(
    job: &Job,
    cmd: &BatchCommand,
    config: &MorphConfig,
    outcome: &mut Outcome,
) -> Result<(), Failure> {
    let (contour_a, contour_b) = cmd.contour.pair_params()?;
    let a: Loaded = input::load(&job.a, &contour_a)?;
    let b: Loaded = input::load(&job.b, &contour_b)?;
    let matches = given_matches(&cmd.morph, &a, &b)?;
    // Each pair is one unit of the batch's bar; its steps are not shown.
    let hidden = Progress::hidden();
    let result = run_morph(
        &a,
        &b,
        matches.as_ref(),
        config,
        &hidden,
        cmd.morph.affinity,
    )?;
    outcome.stop = Some(stop_name(result.stop));
    outcome.steps = Some(result.steps.len().saturating_sub(1));
    outcome.mean_distance = result.steps.last().map(|s| s.mean_distance);

    let mut write = |ext: &str, bytes: &[u8]| -> Result<(), Failure> {
        let file = format!("{}.{ext}", job.name);
        output::write_file(&cmd.out.join(&file), bytes)?;
        outcome.files.push(file);
        Ok(())
    };
    let text = export::json(&result).map_err(|e| Failure::new(e.to_string()))?;
    write("json", text.as_bytes())?;
    if cmd.gif {
        write(
            "gif",
            &pictures::frames(&result, &cmd.picture)?.gif(&cmd.picture)?,
        )?;
    }
    if cmd.svg {
        write("svg", pictures::svg(&result, &cmd.picture)?.as_bytes())?;
    }
    outcome.summary = Some(summary(&result));
    Ok(())
}

/// The pairs of a list file: `A B [NAME]` a line, tab-separated when a line holds a tab,
/// else separated by white space; `#` starts a comment line. Relative paths are relative to
/// the list's folder, so a list travels with its images.
pub fn read_list(path: &Path) -> Result<Vec<Job>, Failure> {
    let bytes = input::read(path)?;
    let text = String::from_utf8(bytes).map_err(|_| {
        Failure::about(
            path.display(),
            "the list is not UTF-8 text (write one pair a line: A B [NAME])",
        )
    })?;
    let base = path.parent().unwrap_or(Path::new(""));
    let mut jobs = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = if line.contains('\t') {
            line.split('\t')
                .map(str::trim)
                .filter(|f| !f.is_empty())
                .collect()
        } else {
            line.split_whitespace().collect()
        };
        let (a, b, name) = match fields.as_slice() {
            [a, b] => (*a, *b, None),
            [a, b, name] => (*a, *b, Some(*name)),
            _ => {
                return Err(Failure::about(
                    format!("{} line {}", path.display(), k + 1),
                    format!(
                        "{} fields (write `A B [NAME]`, tab-separated when a path has spaces)",
                        fields.len()
                    ),
                ))
            }
        };
        let resolve = |p: &str| -> String {
            if p.starts_with(input::EXAMPLE_PREFIX) || Path::new(p).is_absolute() {
                p.to_string()
            } else {
                base.join(p).to_string_lossy().into_owned()
            }
        };
        let name = name.map_or_else(|| format!("{}-{}", stem(a), stem(b)), safe_name);
        jobs.push(Job {
            name,
            a: resolve(a),
            b: resolve(b),
            problem: None,
        });
    }
    if jobs.is_empty() {
        return Err(Failure::about(
            path.display(),
            "the list holds no pair (write one pair a line: A B [NAME])",
        ));
    }
    unique_names(&jobs, path)?;
    Ok(jobs)
}

/// The pairs of two folders: each shape or image file of `a_dir` with the file of `b_dir` of
/// the same name up to the extension. A file without a partner is a failed pair.
pub fn pair_dirs(a_dir: &Path, b_dir: &Path) -> Result<Vec<Job>, Failure> {
    let a = files_by_stem(a_dir)?;
    let b = files_by_stem(b_dir)?;
    let mut jobs = Vec::new();
    let stems: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    for stem in stems {
        let side = |files: Option<&Vec<PathBuf>>, dir: &Path| -> Result<String, String> {
            match files.map(Vec::as_slice) {
                Some([one]) => Ok(one.to_string_lossy().into_owned()),
                Some(many) => Err(format!(
                    "{} files are named {stem} in {} (keep one per name)",
                    many.len(),
                    dir.display()
                )),
                None => Err(format!(
                    "no file named {stem}.* in {} (add its partner, or remove it)",
                    dir.display()
                )),
            }
        };
        let (pa, pb) = (side(a.get(stem), a_dir), side(b.get(stem), b_dir));
        let problem = pa.as_ref().err().or(pb.as_ref().err()).cloned();
        jobs.push(Job {
            name: safe_name(stem),
            a: pa.unwrap_or_default(),
            b: pb.unwrap_or_default(),
            problem,
        });
    }
    if jobs.is_empty() {
        return Err(Failure::new(format!(
            "no shape or image files in {} or {} (put files with the same names in both)",
            a_dir.display(),
            b_dir.display()
        )));
    }
    Ok(jobs)
}

fn files_by_stem(dir: &Path) -> Result<BTreeMap<String, Vec<PathBuf>>, Failure> {
    let entries = std::fs::read_dir(dir).map_err(|e| Failure::read(dir, &e))?;
    let mut out: BTreeMap<String, Vec<PathBuf>> = BTreeMap::new();
    for entry in entries {
        let path = entry.map_err(|e| Failure::read(dir, &e))?.path();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        if path.is_file() && ext.is_some_and(|e| EXTENSIONS.contains(&e.as_str())) {
            out.entry(stem(&path.to_string_lossy()))
                .or_default()
                .push(path);
        }
    }
    Ok(out)
}

/// A file's name without folder and extension (or an example's pair and side).
fn stem(input: &str) -> String {
    let name = match input.strip_prefix(input::EXAMPLE_PREFIX) {
        Some(rest) => rest.to_string(),
        None => Path::new(input)
            .file_stem()
            .map_or_else(|| input.to_string(), |s| s.to_string_lossy().into_owned()),
    };
    safe_name(&name)
}

/// A name usable as a file name everywhere: letters, digits, `-`, `_` and `.` kept, the rest
/// replaced by `_`.
fn safe_name(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn unique_names(jobs: &[Job], list: &Path) -> Result<(), Failure> {
    let mut seen = std::collections::HashSet::new();
    for j in jobs {
        if !seen.insert(j.name.as_str()) {
            return Err(Failure::about(
                list.display(),
                format!(
                    "two pairs are named '{}' (give them distinct NAMEs in the third column)",
                    j.name
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_safe_and_stems_drop_folders() {
        assert_eq!(stem("imgs/cat 1.png"), "cat_1");
        assert_eq!(stem("example:circle-to-ellipse:a"), "circle-to-ellipse_a");
        assert_eq!(safe_name("a/b:c"), "a_b_c");
    }
}
