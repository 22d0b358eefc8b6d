//! Contour benchmark: median time to trace a 1024×1024 image (issue #6 asks ≤ 20 ms native).
//!
//! Run with `cargo run -p physmorph --release --example bench_contour`. The image is a
//! photo-like scene: a dark, wavy blob (about 700 px across) on a light, unevenly lit
//! background with noise and a few dark specks. Printed for each stage, in milliseconds: the
//! median, min and max wall time over the repeats, and the mean CPU time of the process (on
//! Linux), which a machine shared with other jobs inflates less than wall time.

use physmorph::contour::{self, ContourParams};
use physmorph::io::image::{decode, DecodeLimits};
use std::f64::consts::PI;
use std::time::Instant;

const SIDE: u32 = 1024;
const REPEATS: usize = 41;

fn scene() -> image::GrayImage {
    let c = f64::from(SIDE) / 2.0;
    // A blob whose radius wobbles with the angle: r(θ) = 300 + 40 sin 5θ + 15 cos 11θ.
    let inside = |x: f64, y: f64| {
        let (dx, dy) = (x - c, y - c);
        let a = dy.atan2(dx);
        let r = 300.0 + 40.0 * (5.0 * a).sin() + 15.0 * (11.0 * a).cos();
        dx * dx + dy * dy < r * r
    };
    let specks = [(80.0, 90.0, 4.0), (950.0, 120.0, 6.0), (120.0, 940.0, 3.0)];
    let mut state = 0x2545_f491_4f6c_dd1du64;
    image::GrayImage::from_fn(SIDE, SIDE, |x, y| {
        let mut covered = 0;
        for j in 0..4 {
            for i in 0..4 {
                let (px, py) = (
                    f64::from(x) + (f64::from(i) + 0.5) / 4.0,
                    f64::from(y) + (f64::from(j) + 0.5) / 4.0,
                );
                let speck = specks
                    .iter()
                    .any(|&(sx, sy, r)| (px - sx).powi(2) + (py - sy).powi(2) < r * r);
                covered += u32::from(inside(px, py) || speck);
            }
        }
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let noise = (state >> 40) as f64 / f64::from(1u32 << 24) * 20.0 - 10.0;
        let light = 200.0 + 40.0 * (PI * f64::from(x) / f64::from(SIDE)).sin();
        let g = light + f64::from(covered) / 16.0 * (50.0 - light) + noise;
        image::Luma([g.round().clamp(0.0, 255.0) as u8])
    })
}

/// CPU time of this process so far, in seconds (Linux: utime + stime of /proc/self/stat, in
/// 10 ms ticks); `None` elsewhere. On a shared machine wall time includes waiting for a core.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are the 14th and 15th.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn time<T>(label: &str, mut f: impl FnMut() -> T) -> T {
    let mut out = f();
    let cpu_start = cpu_seconds();
    let mut ms: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let t = Instant::now();
            out = f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    let cpu = match (cpu_start, cpu_seconds()) {
        (Some(a), Some(b)) => format!("{:>7.2}", (b - a) * 1e3 / REPEATS as f64),
        _ => "    n/a".to_string(),
    };
    ms.sort_by(f64::total_cmp);
    println!(
        "{label:<44} median {:>7.2} ms   min {:>7.2}   max {:>7.2}   cpu mean {cpu}",
        ms[REPEATS / 2],
        ms[0],
        ms[REPEATS - 1]
    );
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let grey = scene();
    let img = image::DynamicImage::ImageLuma8(grey);
    let rgba = img.to_rgba8();
    let mut png = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)?;
    println!(
        "contour of a {SIDE}×{SIDE} image, {REPEATS} repeats (PNG {} KB)",
        png.len() / 1024
    );
    let params = ContourParams::default();
    let traced = time("from_image (grey L8, 60 nodes, Otsu, largest)", || {
        contour::from_image(&img, &params)
    })?;
    time("from_rgba (canvas RGBA, 60 nodes)", || {
        contour::from_rgba(rgba.as_raw(), SIDE, SIDE, &params)
    })?;
    let many = ContourParams {
        nodes: 1000,
        ..params
    };
    time("from_image, 1000 nodes", || {
        contour::from_image(&img, &many)
    })?;
    let blurred = ContourParams {
        blur: 1.0,
        ..params
    };
    time("from_image, blur 1 px", || {
        contour::from_image(&img, &blurred)
    })?;
    time("decode PNG", || decode(&png, &DecodeLimits::default()))?;
    println!(
        "traced: {} nodes, threshold {:?}, inverted {:?}, area {:.0} px², perimeter {:.1} px",
        traced.shape.len(),
        traced.threshold,
        traced.inverted,
        traced.shape.area(),
        traced.shape.perimeter()
    );
    Ok(())
}
