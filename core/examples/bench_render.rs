//! Per-frame cost of the renderer and the image warp:
//! `cargo run --release -p physmorph --example bench_render`.
//!
//! Draws an 800×600 frame of a 200-node, 10-step morph (a circle easing into a flower, with
//! energies and loads that grow and shrink like a real morph's) into one reused pixmap, as
//! the page does while animating; then a 512×512 warped, cross-dissolved frame of a 200-node
//! morph of two images. Prints the median, min and max over many repeats.

use physmorph::examples::{ellipse, flower};
use physmorph::render::{
    draw_frame, ColorMode, FrameRenderer, FrameStyle, Palette, StepData, Trajectory, ViewMode,
};
use physmorph::warp::{ImageMorph, MorphImages, WarpOptions};
use physmorph::Point;
use std::time::Instant;
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// Nanoseconds this thread has run on a CPU (Linux), to set against wall time on a shared
/// machine where other processes take turns on the cores.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Wall-clock median, min and max of `repeats` runs of `f`, and the mean CPU time of a run
/// (the thread's on-CPU time over all runs, where the system reports it), in milliseconds.
fn time(repeats: usize, mut f: impl FnMut()) -> (f64, f64, f64, Option<f64>) {
    f();
    let cpu0 = cpu_ns();
    let mut t: Vec<f64> = (0..repeats)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    let cpu = cpu0
        .zip(cpu_ns())
        .map(|(a, b)| (b - a) as f64 / 1e6 / repeats as f64);
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[0], t[t.len() - 1], cpu)
}

/// One line of the report.
fn report(name: &str, (med, min, max, cpu): (f64, f64, f64, Option<f64>)) {
    let cpu = cpu.map_or("-".to_string(), |c| format!("{c:.3}"));
    println!("  {name:<32} {med:8.3} {min:8.3} {max:8.3} {cpu:>8}");
}

fn main() {
    let (m, steps) = (200, 10);
    let c = Point::new(400.0, 300.0);
    let a = ellipse(c, 180.0, 180.0, 0.0, m);
    let b = flower(c, 200.0, 5, 0.25, m);
    let mut nodes = Vec::new();
    let mut energy = Vec::new();
    let mut charges = Vec::new();
    for k in 0..steps {
        let s = k as f64 / (steps - 1) as f64;
        let n: Vec<Point> = a
            .iter()
            .zip(&b)
            .map(|(p, q)| p.lerp(*q, s * (2.0 - s)))
            .collect();
        energy.push(
            n.iter()
                .zip(&a)
                .map(|(p, q)| (*p - *q).norm2())
                .collect::<Vec<f64>>(),
        );
        charges.push(
            n.iter()
                .zip(&b)
                .map(|(p, q)| p.distance(*q))
                .collect::<Vec<f64>>(),
        );
        nodes.push(n);
    }
    let data: Vec<StepData> = (0..steps)
        .map(|k| StepData {
            nodes: &nodes[k],
            energy_local: &energy[k],
            energy_global: energy[k].iter().sum(),
            charges: &charges[k],
            mean_distance: charges[k].iter().sum::<f64>() / m as f64,
        })
        .collect();
    let pairs: Vec<(usize, usize)> = (0..m).map(|i| (i, i)).collect();
    let traj = Trajectory {
        a: &a,
        b: &b,
        pairs: &pairs,
        steps: &data,
        closed: true,
        energy_unit: "normalised",
        load_unit: "normalised",
    };
    let mut target = Pixmap::new(800, 600).expect("800×600 pixmap");
    println!("render, 800×600, {m} nodes, {steps} steps (ms: wall median, min, max; CPU mean)");
    for color in [ColorMode::EnergyLocal, ColorMode::EnergyGlobal] {
        let style = FrameStyle {
            color,
            palette: Palette::Viridis,
            ..FrameStyle::default()
        };
        let name = color.name();
        let renderer = FrameRenderer::new(&traj, &style, 800, 600, None).expect("renderer");
        let mut k = 0;
        let t = time(500, || {
            renderer
                .draw(&mut target, ViewMode::Step(k % steps))
                .expect("frame");
            k += 1;
        });
        report(&format!("animation frame, {name}"), t);
        let t = time(100, || {
            FrameRenderer::new(&traj, &style, 800, 600, None).expect("renderer");
        });
        report(&format!("renderer set-up, {name}"), t);
        for (view, what) in [
            (ViewMode::Step(5), "one-shot step"),
            (ViewMode::OnionSkin, "one-shot onion"),
        ] {
            let s = FrameStyle { view, ..style };
            let t = time(100, || {
                draw_frame(&mut target, &traj, &s, None).expect("frame");
            });
            report(&format!("{what}, {name}"), t);
        }
    }
    warp_frame();
}

/// A 512×512 picture: a gradient with a darker disc where the shape is.
fn picture(center: Point, r: f64) -> Pixmap {
    let mut p = Pixmap::new(512, 512).expect("512×512 pixmap");
    for (i, px) in p.pixels_mut().iter_mut().enumerate() {
        let q = Point::new((i % 512) as f64, (i / 512) as f64);
        let inside = q.distance(center) < r;
        let g = (q.x / 2.0) as u8;
        let c = if inside {
            [g / 3, 40, 120]
        } else {
            [g, (q.y / 2.0) as u8, 200]
        };
        *px = PremultipliedColorU8::from_rgba(c[0], c[1], c[2], 255).expect("opaque colour");
    }
    p
}

fn warp_frame() {
    let m = 200;
    let c = Point::new(256.0, 256.0);
    let a = ellipse(c, 150.0, 150.0, 0.0, m);
    let b = flower(c, 160.0, 5, 0.25, m);
    let mid: Vec<Point> = a.iter().zip(&b).map(|(p, q)| p.lerp(*q, 0.5)).collect();
    let (a_img, b_img) = (picture(c, 150.0), picture(c, 160.0));
    let images = MorphImages {
        a: a_img.as_ref(),
        a_nodes: &a,
        a_outline: None,
        b: b_img.as_ref(),
        b_nodes: &b,
        b_contour: &b,
    };
    let morph = ImageMorph::new(images, WarpOptions::default()).expect("image morph");
    println!("warp, 512×512, {m} nodes, grid 8 px (ms: wall median, min, max; CPU mean)");
    let t = time(50, || {
        morph.frame(&mid, 0.5).expect("warped frame");
    });
    report("cross-dissolved frame", t);
}
