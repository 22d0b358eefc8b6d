//! `physmorph morph A B`: the whole pipeline (method.md §0-8) and its exports.

use crate::args::{MatchSource, MorphArgs, MorphCommand};
use crate::failure::Failure;
use crate::input::{self, Loaded};
use crate::progress::Progress;
use crate::{output, pictures};
use physmorph::dynamics::Stop;
use physmorph::export;
use physmorph::matching::Matches;
use physmorph::morph::{self, MorphConfig, MorphResult};
use std::path::Path;

/// Morphs A into B, writes the physmorph-result/1 file and the pictures asked for.
pub fn run(cmd: &MorphCommand, quiet: bool) -> Result<(), Failure> {
    let config = cmd.morph.config()?;
    let (a, b) = inputs(cmd)?;
    if cmd.warp_sheet.is_some() {
        // The count is checked before the morph runs, not after.
        export::sheet_steps(2, cmd.sheet_frames).map_err(|e| Failure::usage(e.to_string()))?;
    }
    let images = if cmd.warp || cmd.warp_gif.is_some() || cmd.warp_sheet.is_some() {
        Some(warp_images(&a, &b)?)
    } else {
        None
    };
    for path in [
        &cmd.output,
        &cmd.export.gif,
        &cmd.export.svg,
        &cmd.warp_gif,
        &cmd.warp_sheet,
    ]
    .into_iter()
    .flatten()
    {
        check_folder(path)?;
    }
    let matches = given_matches(&cmd.morph, &a, &b)?;
    let progress = Progress::bar(config.max_steps as u64, "steps", quiet);
    progress.message("matching, modes");
    let result = run_morph(
        &a,
        &b,
        matches.as_ref(),
        &config,
        &progress,
        cmd.morph.affinity,
    )?;
    drop(progress);

    let text = export::json(&result).map_err(|e| Failure::new(e.to_string()))?;
    output::write(cmd.output.as_deref(), text.as_bytes())?;
    let drawing = Progress::spinner(
        &format!("drawing {} steps", result.steps.len()),
        quiet || !(pictures::wanted(&cmd.export) || images.is_some()),
    );
    pictures::write_exports(&result, &cmd.export)?;
    if let Some((ia, ib)) = &images {
        drawing.message(format!("warping {} steps", result.steps.len()));
        let pngs = cmd.export.frames.as_deref().filter(|_| cmd.warp);
        let outlines = [a.file.outline.as_deref(), b.file.outline.as_deref()];
        let warped = pictures::warped_frames(&result, (ia, outlines[0]), (ib, outlines[1]))?;
        if cmd.warp_gif.is_some() || pngs.is_some() {
            warped.write(
                cmd.warp_gif.as_deref(),
                pngs.map(|dir| (dir, "warp")),
                &cmd.export.picture,
            )?;
        }
        if let Some(path) = &cmd.warp_sheet {
            let sheet = warped.sheet(cmd.sheet_frames)?;
            output::write_file(
                path,
                &export::png(&sheet).map_err(|e| Failure::new(e.to_string()))?,
            )?;
        }
    }
    drop(drawing);
    if !quiet {
        eprintln!("{}", summary(&result));
    }
    Ok(())
}

/// A and B from the arguments or the --example pair.
fn inputs(cmd: &MorphCommand) -> Result<(Loaded, Loaded), Failure> {
    if let Some(name) = &cmd.example {
        let pair = input::pair(name)?;
        return Ok((
            Loaded::example(pair.a, &format!("example:{name}:a")),
            Loaded::example(pair.b, &format!("example:{name}:b")),
        ));
    }
    let (contour_a, contour_b) = cmd.contour.pair_params()?;
    match (&cmd.a, &cmd.b) {
        (Some(a), Some(b)) => Ok((input::load(a, &contour_a)?, input::load(b, &contour_b)?)),
        _ => Err(Failure::usage(
            "give two shapes A and B, or --example NAME (see `physmorph morph --help`)",
        )),
    }
}

/// The decoded images of A and B, which --warp needs.
fn warp_images(
    a: &Loaded,
    b: &Loaded,
) -> Result<(image::DynamicImage, image::DynamicImage), Failure> {
    match (&a.image, &b.image) {
        (Some(pa), Some(pb)) => Ok((input::decode_image(pa)?, input::decode_image(pb)?)),
        _ => Err(Failure::usage(format!(
            "--warp, --warp-gif and --warp-sheet need A and B to be images, got {} and {} (give two image files)",
            a.name, b.name
        ))),
    }
}

/// Fails early, before a long computation, when an output's folder does not exist.
pub fn check_folder(path: &Path) -> Result<(), Failure> {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() && path != Path::new("-") => {
            let missing = std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!("the folder '{}' does not exist", dir.display()),
            );
            Err(Failure::write(path, &missing))
        }
        _ => Ok(()),
    }
}

/// The matches of `--match FILE`, validated against the two shapes.
pub fn given_matches(args: &MorphArgs, a: &Loaded, b: &Loaded) -> Result<Option<Matches>, Failure> {
    let MatchSource::File(path) = &args.matches else {
        return Ok(None);
    };
    let bytes = input::read(path)?;
    let text = String::from_utf8_lossy(&bytes);
    Matches::from_json(&text, a.shape().len(), b.shape().len())
        .map(Some)
        .map_err(|e| Failure::about(path.display(), e))
}

/// The morph, its progress on the bar; the affinity matrix kept in the result only when
/// `affinity` (`--affinity`: it is m × n numbers).
pub fn run_morph(
    a: &Loaded,
    b: &Loaded,
    matches: Option<&Matches>,
    config: &MorphConfig,
    progress: &Progress,
    affinity: bool,
) -> Result<MorphResult, Failure> {
    let mut report = |step: usize, mean: f64| {
        progress.set(step as u64);
        progress.message(format!("mean distance {mean:.1} px"));
        true
    };
    let mut result = morph::morph_with_progress(a.shape(), b.shape(), matches, config, &mut report)
        .map_err(|e| Failure::about(format!("morphing {} into {}", a.name, b.name), e))?;
    if !affinity {
        result.matches.affinity = None;
    }
    Ok(result)
}

/// One line on how the morph went, with advice when it did not reach the target.
pub fn summary(result: &MorphResult) -> String {
    let steps = result.steps.len().saturating_sub(1);
    let mean = result.steps.last().map_or(0.0, |s| s.mean_distance);
    let m = result.a.len();
    let advice = match result.stop {
        Stop::Approach => "",
        Stop::Equilibrium => " (the loads balance the stiffness short of the target: lower the material's stiffness or raise --k)",
        Stop::MaxSteps => " (raise --max-steps, or --k to pull harder)",
        Stop::Diverged => " (lower --k or --dt, or use --implicit-loads)",
        Stop::Cancelled => "",
    };
    let settled = result
        .settled_from
        .map_or(String::new(), |s| format!(", settled from step {s}"));
    // Say when the damping ratios could not be honoured exactly, and what was used.
    let damping = match result.damping {
        Some(fit) if !fit.exact => {
            let [x1, x2] = fit.ratios_used();
            format!(
                "; damping ξ = {:.4},{:.4} needs α̂ < 0 on this spectrum, used α̂ = 0, β̂ = {:.4} (ξ = {x1:.4} to {x2:.4})",
                fit.ratios[0], fit.ratios[1], fit.rayleigh.beta
            )
        }
        _ => String::new(),
    };
    format!(
        "{steps} steps, stop: {}{settled}, mean distance {mean:.2} px, {} of {m} nodes matched ({}){advice}{damping}",
        stop_name(result.stop),
        result.matches.pairs.len(),
        result.matches.method,
    )
}

/// The stop criterion as the result file spells it.
pub fn stop_name(stop: Stop) -> String {
    serde_json::to_value(stop)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_else(|| format!("{stop:?}"))
}
