//! A morph result drawn: the animated GIF, PNG frames and SVG of `morph`, `batch` and
//! `render`, and the warped image frames of `morph --warp`.

use crate::args::{ExportArgs, PictureArgs};
use crate::failure::Failure;
use crate::output;
use physmorph::export::{self, ExportError, GifOptions, GifWriter};
use physmorph::morph::MorphResult;
use physmorph::render::{pixmap_from_rgba, FrameRenderer, FrameStyle, ViewMode};
use physmorph::warp::WarpOptions;
use physmorph::Point;
use std::path::Path;
use tiny_skia::Pixmap;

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

/// The frames of an animation, drawn one at a time as they are consumed: a GIF or a folder
/// of PNGs then holds one frame in memory, whatever the size and the number of steps.
pub struct Frames<'a> {
    count: usize,
    size: (u32, u32),
    /// What to make smaller when the GIF would be too large.
    advice: &'static str,
    draw: Box<dyn Fn(usize) -> Result<Pixmap, Failure> + 'a>,
}

impl Frames<'_> {
    /// Hands frame 0, 1, ... to `take`, each drawn just before.
    pub fn each(
        &self,
        mut take: impl FnMut(usize, &Pixmap) -> Result<(), Failure>,
    ) -> Result<(), Failure> {
        (0..self.count).try_for_each(|k| take(k, &(self.draw)(k)?))
    }

    /// The GIF's encoder; past the size limit the advice names the flags to change.
    fn gif_writer(&self, picture: &PictureArgs) -> Result<GifWriter, Failure> {
        let (w, h) = self.size;
        GifWriter::new(w, h, self.count, &gif_options(picture)).map_err(|e| match e {
            ExportError::GifTooLong {
                frames,
                width,
                height,
                mib,
                max_mib,
            } => Failure::new(format!(
                "a GIF of {frames} frames of {width}×{height} pixels would take about {mib} MiB, \
                 more than the {max_mib} MiB allowed ({})",
                self.advice
            )),
            e => failure(e),
        })
    }

    /// The animated GIF of the frames.
    pub fn gif(&self, picture: &PictureArgs) -> Result<Vec<u8>, Failure> {
        let mut writer = self.gif_writer(picture)?;
        self.each(|_, f| writer.push(f).map_err(failure))?;
        writer.finish().map_err(failure)
    }

    /// A contact sheet of `count` frames evenly spaced from the first to the last
    /// ([`export::sheet`]), each drawn just before it is placed.
    pub fn sheet(&self, count: usize) -> Result<Pixmap, Failure> {
        let steps = export::sheet_steps(self.count, count).map_err(failure)?;
        let frames = steps
            .into_iter()
            .map(|k| (self.draw)(k))
            .collect::<Result<Vec<_>, _>>()?;
        export::sheet(&frames).map_err(failure)
    }

    /// Writes the GIF to `gif` and each frame to `frames` as `DIR/<prefix>_NNN.png`, in one
    /// pass over the frames.
    pub fn write(
        &self,
        gif: Option<&Path>,
        frames: Option<(&Path, &str)>,
        picture: &PictureArgs,
    ) -> Result<(), Failure> {
        let mut writer = gif.map(|_| self.gif_writer(picture)).transpose()?;
        if let Some((dir, _)) = frames {
            output::create_dir(dir)?;
        }
        self.each(|k, f| {
            if let Some(w) = &mut writer {
                w.push(f).map_err(failure)?;
            }
            if let Some((dir, prefix)) = frames {
                let name = export::frame_file_name(k, self.count);
                let name = match name.strip_prefix("frame") {
                    Some(rest) => format!("{prefix}{rest}"),
                    None => name,
                };
                output::write_file(&dir.join(name), &export::png(f).map_err(failure)?)?;
            }
            Ok(())
        })?;
        if let (Some(path), Some(w)) = (gif, writer) {
            output::write_file(path, &w.finish().map_err(failure)?)?;
        }
        Ok(())
    }
}

fn failure(e: impl std::fmt::Display) -> Failure {
    Failure::new(e.to_string())
}

/// One frame per step, the moving shape over the onion skin of the others.
pub fn frames(result: &MorphResult, picture: &PictureArgs) -> Result<Frames<'static>, Failure> {
    let (w, h) = picture.size;
    let steps = result.step_data();
    let traj = result.trajectory(&steps, UNIT, UNIT);
    let renderer = FrameRenderer::new(&traj, &style(picture, ViewMode::OnionSkin), w, h, None)
        .map_err(failure)?;
    Ok(Frames {
        count: renderer.len(),
        size: (w, h),
        advice: "give a smaller --size, or fewer steps with --max-steps",
        draw: Box::new(move |k| renderer.render(ViewMode::Step(k)).map_err(failure)),
    })
}

/// The SVG of every step at once over both shapes.
pub fn svg(result: &MorphResult, picture: &PictureArgs) -> Result<String, Failure> {
    let steps = result.step_data();
    let traj = result.trajectory(&steps, UNIT, UNIT);
    export::svg(&traj, &style(picture, ViewMode::OnionSkin))
        .map_err(|e| Failure::new(e.to_string()))
}

/// Writes what `export` asks for: the GIF, the PNG frames and the SVG.
pub fn write_exports(result: &MorphResult, export: &ExportArgs) -> Result<(), Failure> {
    if export.gif.is_some() || export.frames.is_some() {
        frames(result, &export.picture)?.write(
            export.gif.as_deref(),
            export.frames.as_deref().map(|d| (d, "frame")),
            &export.picture,
        )?;
    }
    if let Some(path) = &export.svg {
        output::write_file(path, svg(result, &export.picture)?.as_bytes())?;
    }
    Ok(())
}

/// The warped, cross-dissolved image frames of a morph (method.md §9): image A warped to
/// each intermediate shape, image B warped back from the final shape, blended by the step's
/// share of the morph ([`MorphResult::warped_frame`]); each image with its traced object's
/// outline, when it was traced here ([`MorphResult::image_morph_along`]).
pub fn warped_frames<'a>(
    result: &'a MorphResult,
    (a, a_outline): (&image::DynamicImage, Option<&[Point]>),
    (b, b_outline): (&image::DynamicImage, Option<&[Point]>),
) -> Result<Frames<'a>, Failure> {
    let pixmap = |img: &image::DynamicImage| {
        let rgba = img.to_rgba8();
        pixmap_from_rgba(rgba.as_raw(), rgba.width(), rgba.height()).map_err(failure)
    };
    let (pa, pb) = (pixmap(a)?, pixmap(b)?);
    let morph = result
        .image_morph_along(
            pa.as_ref(),
            a_outline,
            pb.as_ref(),
            b_outline,
            WarpOptions::default(),
        )
        .map_err(failure)?;
    Ok(Frames {
        count: result.steps.len(),
        size: morph.size(),
        advice: "scale the images down, or give fewer steps with --max-steps",
        draw: Box::new(move |k| result.warped_frame(&morph, k).map_err(failure)),
    })
}
