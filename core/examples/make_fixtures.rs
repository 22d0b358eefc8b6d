//! Writes the image fixtures of `tests/fixtures/` (see the README there for what each holds).
//!
//! Run with `cargo run -p physmorph --example make_fixtures`; the output is deterministic, so a
//! rerun leaves the committed files unchanged. Shapes are filled anti-aliased by tiny-skia:
//! - `ellipse.png`: 160×120 grey, a white ellipse on black, centre (80.5, 60.25), semi-axes
//!   50 and 30 px, rotated 20° (clockwise on screen);
//! - `star.png`: 160×120 grey, a white five-pointed star on black, centre (80, 62), outer
//!   radius 52 px, inner radius 24 px, a tip pointing up;
//! - `dark_blob_noisy.jpg`: 200×150 grey JPEG (quality 80), a dark ellipse (grey 50) on a
//!   light background lit unevenly from 180 (left) to 230 (right), centre (100.5, 75.5),
//!   semi-axes 60 and 42 px, with noise of standard deviation 10 grey levels;
//! - `photo_like.jpg`: 200×150 colour JPEG (quality 85), [`PHOTO_BLOB`] in orange on a
//!   textured green background (`physmorph::synth_photo::picture`, seed 21).

use physmorph::synth_photo::{self, Blob};
use physmorph::Point;
use std::f32::consts::PI;
use std::path::Path;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Transform};

fn paint(grey: u8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(grey, grey, grey, 255));
    p.anti_alias = true;
    p
}

fn canvas(w: u32, h: u32, grey: u8) -> Result<Pixmap, String> {
    let mut p = Pixmap::new(w, h).ok_or("cannot allocate the pixmap")?;
    p.fill(Color::from_rgba8(grey, grey, grey, 255));
    Ok(p)
}

/// The red channel of an opaque grey pixmap.
fn to_grey(p: &Pixmap) -> image::GrayImage {
    let data: Vec<u8> = p.data().chunks_exact(4).map(|px| px[0]).collect();
    image::GrayImage::from_raw(p.width(), p.height(), data).unwrap_or_default()
}

fn ellipse() -> Result<image::GrayImage, String> {
    let mut p = canvas(160, 120, 0)?;
    let (cx, cy, a, b) = (80.5f32, 60.25f32, 50.0f32, 30.0f32);
    let oval = Rect::from_xywh(cx - a, cy - b, 2.0 * a, 2.0 * b).ok_or("bad oval")?;
    let path = PathBuilder::from_oval(oval).ok_or("bad oval")?;
    let turn = Transform::from_rotate_at(20.0, cx, cy);
    p.fill_path(&path, &paint(255), FillRule::Winding, turn, None);
    Ok(to_grey(&p))
}

fn star() -> Result<image::GrayImage, String> {
    let mut p = canvas(160, 120, 0)?;
    let (cx, cy) = (80.0f32, 62.0f32);
    let mut pb = PathBuilder::new();
    for k in 0..10 {
        let r = if k % 2 == 0 { 52.0 } else { 24.0 };
        let a = PI * k as f32 / 5.0;
        let (x, y) = (cx + r * a.sin(), cy - r * a.cos());
        if k == 0 {
            pb.move_to(x, y);
        } else {
            pb.line_to(x, y);
        }
    }
    pb.close();
    let path = pb.finish().ok_or("bad star")?;
    p.fill_path(
        &path,
        &paint(255),
        FillRule::Winding,
        Transform::identity(),
        None,
    );
    Ok(to_grey(&p))
}

fn dark_blob_noisy() -> Result<image::GrayImage, String> {
    let (w, h) = (200u32, 150u32);
    // The blob's coverage, drawn white on black, then mixed into the lit background.
    let mut cover = canvas(w, h, 0)?;
    let (cx, cy, a, b) = (100.5f32, 75.5f32, 60.0f32, 42.0f32);
    let oval = Rect::from_xywh(cx - a, cy - b, 2.0 * a, 2.0 * b).ok_or("bad oval")?;
    let path = PathBuilder::from_oval(oval).ok_or("bad oval")?;
    cover.fill_path(
        &path,
        &paint(255),
        FillRule::Winding,
        Transform::identity(),
        None,
    );
    let cover = to_grey(&cover);
    // xorshift64*: deterministic noise; a sum of four uniforms is close enough to normal.
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut uniform = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    };
    Ok(image::GrayImage::from_fn(w, h, |x, y| {
        let c = f64::from(cover.get_pixel(x, y).0[0]) / 255.0;
        let light = 180.0 + 50.0 * f64::from(x) / f64::from(w - 1);
        let normal = ((0..4).map(|_| uniform()).sum::<f64>() - 2.0) * 3f64.sqrt();
        let g = light + c * (50.0 - light) + 10.0 * normal;
        image::Luma([g.round().clamp(0.0, 255.0) as u8])
    }))
}

/// The object of `photo_like.jpg` (tests/fixtures/README.md; core/tests/cli.rs and the page's
/// end-to-end test pick it).
const PHOTO_BLOB: Blob = Blob {
    c: Point { x: 104.3, y: 76.6 },
    r0: 48.0,
    a3: 0.12,
    a5: 0.06,
};

fn photo_like() -> Result<image::RgbImage, String> {
    let rgba = synth_photo::picture(200, 150, PHOTO_BLOB, [205.0, 120.0, 55.0], 21);
    let rgb: Vec<u8> = rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    image::RgbImage::from_raw(200, 150, rgb).ok_or_else(|| "photo buffer size".to_string())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures");
    std::fs::create_dir_all(&dir)?;
    ellipse()?.save(dir.join("ellipse.png"))?;
    star()?.save(dir.join("star.png"))?;
    let mut jpeg = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpeg, 80)
        .encode_image(&dark_blob_noisy()?)?;
    std::fs::write(dir.join("dark_blob_noisy.jpg"), jpeg)?;
    let mut jpeg = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpeg, 85)
        .encode_image(&photo_like()?)?;
    std::fs::write(dir.join("photo_like.jpg"), jpeg)?;
    for name in [
        "ellipse.png",
        "star.png",
        "dark_blob_noisy.jpg",
        "photo_like.jpg",
    ] {
        let size = std::fs::metadata(dir.join(name))?.len();
        println!("{name}: {size} bytes");
    }
    Ok(())
}
