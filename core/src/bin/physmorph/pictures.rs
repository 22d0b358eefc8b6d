//! A morph result drawn: the animated GIF, PNG frames and SVG of `morph`, `batch` and
//! `render`, and the warped image frames of `morph --warp`.

use crate::args::{ExportArgs, PictureArgs};
use crate::failure::Failure;
use crate::output;
use physmorph::export::{self, GifOptions};
use physmorph::morph::MorphResult;
use physmorph::render::{pixmap_from_rgba, FrameRenderer, FrameStyle, ViewMode};
use physmorph::warp::WarpOptions;
use std::path::Path;
use tiny_skia::Pixmap;

/// Largest memory the frames of one export may take, bytes: every frame is drawn (RGBA, 4 bytes
/// a pixel) before the GIF is encoded or the PNGs written. 1 GiB holds 873 frames of the default
/// 640×480, 16 of the largest --size 4096×4096.
pub const MAX_FRAME_BYTES: u64 = 1 << 30;

/// Refuses to draw `count` frames of `width`×`height` pixels past [`MAX_FRAME_BYTES`];
/// `advice` says what to make smaller.
fn check_frames(count: usize, width: u32, height: u32, advice: &str) -> Result<(), Failure> {
    let bytes = (count as u64)
        .saturating_mul(u64::from(width) * u64::from(height))
        .saturating_mul(4);
    if bytes > MAX_FRAME_BYTES {
        return Err(Failure::new(format!(
            "{count} frames of {width}×{height} pixels need {} MiB, more than the {} MiB allowed \
             ({advice})",
            bytes.div_ceil(1 << 20),
            MAX_FRAME_BYTES >> 20
        )));
    }
    Ok(())
}

/// Unit printed in the legends. The result file states the energy's definition in full
/// (`energy_unit`); a colour bar has room for a word.
const UNIT: &str = "normalised";

fn style(picture: &PictureArgs, view: ViewMode) -> FrameStyle {
    FrameStyle {
        view,
        color: picture.color,
        ..FrameStyle::default()
    }
}

fn gif_options(picture: &PictureArgs) -> GifOptions {
    GifOptions {
        delay_ms: picture.delay,
        ..GifOptions::default()
    }
}

/// Whether any picture of the steps was asked for.
pub fn wanted(e: &ExportArgs) -> bool {
    e.gif.is_some() || e.frames.is_some() || e.svg.is_some()
}

/// One frame per step.
pub fn frames(result: &MorphResult, picture: &PictureArgs) -> Result<Vec<Pixmap>, Failure> {
    let (w, h) = picture.size;
    check_frames(
        result.steps.len(),
        w,
        h,
        "give a smaller --size, or fewer steps with --max-steps",
    )?;
    let steps = result.step_data();
    let traj = result.trajectory(&steps, UNIT, UNIT);
    let renderer = FrameRenderer::new(&traj, &style(picture, ViewMode::OnionSkin), w, h, None)
        .map_err(|e| Failure::new(e.to_string()))?;
    (0..renderer.len())
        .map(|k| {
            renderer
                .render(ViewMode::Step(k))
                .map_err(|e| Failure::new(e.to_string()))
        })
        .collect()
}

/// The animated GIF of frames.
pub fn gif(frames: &[Pixmap], picture: &PictureArgs) -> Result<Vec<u8>, Failure> {
    export::gif(frames, &gif_options(picture)).map_err(|e| Failure::new(e.to_string()))
}

/// The SVG of every step at once over both shapes.
pub fn svg(result: &MorphResult, picture: &PictureArgs) -> Result<String, Failure> {
    let steps = result.step_data();
    let traj = result.trajectory(&steps, UNIT, UNIT);
    export::svg(&traj, &style(picture, ViewMode::OnionSkin))
        .map_err(|e| Failure::new(e.to_string()))
}

/// Writes each frame as `DIR/<prefix>_NNN.png`.
pub fn write_frames(dir: &Path, prefix: &str, frames: &[Pixmap]) -> Result<(), Failure> {
    output::create_dir(dir)?;
    for (k, f) in frames.iter().enumerate() {
        let name = export::frame_file_name(k, frames.len());
        let name = match name.strip_prefix("frame") {
            Some(rest) => format!("{prefix}{rest}"),
            None => name,
        };
        let png = export::png(f).map_err(|e| Failure::new(e.to_string()))?;
        output::write_file(&dir.join(name), &png)?;
    }
    Ok(())
}

/// Writes what `export` asks for: the GIF, the PNG frames and the SVG.
pub fn write_exports(result: &MorphResult, export: &ExportArgs) -> Result<(), Failure> {
    if export.gif.is_some() || export.frames.is_some() {
        let frames = frames(result, &export.picture)?;
        if let Some(path) = &export.gif {
            output::write_file(path, &gif(&frames, &export.picture)?)?;
        }
        if let Some(dir) = &export.frames {
            write_frames(dir, "frame", &frames)?;
        }
    }
    if let Some(path) = &export.svg {
        output::write_file(path, svg(result, &export.picture)?.as_bytes())?;
    }
    Ok(())
}

/// The warped, cross-dissolved image frames of a morph (method.md §9): image A warped to
/// each intermediate shape, image B warped back from the final shape, blended by the step's
/// share of the morph.
pub fn warped_frames(
    result: &MorphResult,
    a: &image::DynamicImage,
    b: &image::DynamicImage,
) -> Result<Vec<Pixmap>, Failure> {
    let pixmap = |img: &image::DynamicImage| {
        let rgba = img.to_rgba8();
        pixmap_from_rgba(rgba.as_raw(), rgba.width(), rgba.height())
            .map_err(|e| Failure::new(e.to_string()))
    };
    check_frames(
        result.steps.len(),
        a.width(),
        a.height(),
        "scale image A down, or give fewer steps with --max-steps",
    )?;
    let (pa, pb) = (pixmap(a)?, pixmap(b)?);
    let morph = result
        .image_morph(pa.as_ref(), pb.as_ref(), WarpOptions::default())
        .map_err(|e| Failure::new(e.to_string()))?;
    let steps = result.step_data();
    morph
        .frames(&result.trajectory(&steps, UNIT, UNIT))
        .map_err(|e| Failure::new(e.to_string()))
}
