//! The renderer's and the warp's per-frame cost in WebAssembly: the scenarios of
//! `core/examples/bench_render.rs` (an 800×600 frame of a 200-node, 10-step morph; a 512×512
//! cross-dissolved warp of a 200-node morph), timed with the host's `performance.now()`, and
//! with Node's `process.cpuUsage()` for the CPU time on a shared machine.

use physmorph::examples::{ellipse, flower};
use physmorph::render::{
    draw_frame, ColorMode, FrameRenderer, FrameStyle, StepData, Trajectory, ViewMode,
};
use physmorph::warp::{ImageMorph, MorphImages, WarpOptions};
use physmorph::Point;
use std::fmt::Write;
use tiny_skia::{Pixmap, PremultipliedColorU8};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = performance)]
    fn now() -> f64;
}

#[wasm_bindgen(inline_js = "export function cpu_ms() { return process.cpuUsage().user / 1000; }")]
extern "C" {
    fn cpu_ms() -> f64;
}

/// Wall-clock median, min and max of `repeats` runs of `f`, and the mean CPU (user) time of a
/// run, in milliseconds.
fn time(repeats: usize, mut f: impl FnMut()) -> (f64, f64, f64, f64) {
    f();
    let cpu0 = cpu_ms();
    let mut t: Vec<f64> = (0..repeats)
        .map(|_| {
            let start = now();
            f();
            now() - start
        })
        .collect();
    let cpu = (cpu_ms() - cpu0) / repeats as f64;
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[0], t[t.len() - 1], cpu)
}

fn line(out: &mut String, name: &str, (med, min, max, cpu): (f64, f64, f64, f64)) {
    let _ = writeln!(out, "  {name:<24} {med:8.3} {min:8.3} {max:8.3} {cpu:8.3}");
}

/// Runs every measurement and returns the report, one line each.
#[wasm_bindgen]
pub fn run() -> String {
    let (m, steps) = (200, 10);
    let c = Point::new(400.0, 300.0);
    let a = ellipse(c, 180.0, 180.0, 0.0, m);
    let b = flower(c, 200.0, 5, 0.25, m);
    let mut nodes = Vec::new();
    let mut energy = Vec::new();
    let mut charges = Vec::new();
    for k in 0..steps {
        let s = k as f64 / (steps - 1) as f64;
        let n: Vec<Point> = a.iter().zip(&b).map(|(p, q)| p.lerp(*q, s * (2.0 - s))).collect();
        energy.push(n.iter().zip(&a).map(|(p, q)| (*p - *q).norm2()).collect::<Vec<f64>>());
        charges.push(n.iter().zip(&b).map(|(p, q)| p.distance(*q)).collect::<Vec<f64>>());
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
    let mut out = String::new();
    let _ = writeln!(
        out,
        "render, 800×600, {m} nodes, {steps} steps (ms: wall median, min, max; CPU mean)"
    );
    let mut target = Pixmap::new(800, 600).expect("800×600 pixmap");
    let style = FrameStyle {
        color: ColorMode::EnergyLocal,
        ..FrameStyle::default()
    };
    let renderer = FrameRenderer::new(&traj, &style, 800, 600, None).expect("renderer");
    let mut k = 0;
    let t = time(300, || {
        renderer
            .draw(&mut target, ViewMode::Step(k % steps))
            .expect("frame");
        k += 1;
    });
    line(&mut out, "animation frame", t);
    let t = time(50, || {
        FrameRenderer::new(&traj, &style, 800, 600, None).expect("renderer");
    });
    line(&mut out, "renderer set-up", t);
    for (view, what) in [
        (ViewMode::Step(5), "one-shot step"),
        (ViewMode::OnionSkin, "one-shot onion skin"),
    ] {
        let s = FrameStyle { view, ..style };
        let t = time(50, || {
            draw_frame(&mut target, &traj, &s, None).expect("frame");
        });
        line(&mut out, what, t);
    }
    warp(&mut out);
    out
}

/// A 512×512 picture: a gradient with a darker disc where the shape is.
fn picture(center: Point, r: f64) -> Pixmap {
    let mut p = Pixmap::new(512, 512).expect("512×512 pixmap");
    for (i, px) in p.pixels_mut().iter_mut().enumerate() {
        let q = Point::new((i % 512) as f64, (i / 512) as f64);
        let inside = q.distance(center) < r;
        let g = (q.x / 2.0) as u8;
        let c = if inside { [g / 3, 40, 120] } else { [g, (q.y / 2.0) as u8, 200] };
        *px = PremultipliedColorU8::from_rgba(c[0], c[1], c[2], 255).expect("opaque colour");
    }
    p
}

fn warp(out: &mut String) {
    let m = 200;
    let c = Point::new(256.0, 256.0);
    let a = ellipse(c, 150.0, 150.0, 0.0, m);
    let b = flower(c, 160.0, 5, 0.25, m);
    let mid: Vec<Point> = a.iter().zip(&b).map(|(p, q)| p.lerp(*q, 0.5)).collect();
    let (a_img, b_img) = (picture(c, 150.0), picture(c, 160.0));
    let images = MorphImages {
        a: a_img.as_ref(),
        a_nodes: &a,
        b: b_img.as_ref(),
        b_nodes: &b,
        b_contour: &b,
    };
    let morph = ImageMorph::new(images, WarpOptions::default()).expect("image morph");
    let _ = writeln!(out, "warp, 512×512, {m} nodes, grid 8 px (ms: wall median, min, max; CPU mean)");
    let t = time(30, || {
        morph.frame(&mid, 0.5).expect("warped frame");
    });
    line(out, "cross-dissolved frame", t);
}
