//! Per-frame cost of the renderer: `cargo run --release -p physmorph --example bench_render`.
//!
//! Draws an 800×600 frame of a 200-node, 10-step morph (a circle easing into a flower, with
//! energies and loads that grow and shrink like a real morph's) into one reused pixmap, as
//! the page does while animating, and prints the median, min and max over many repeats.

use physmorph::examples::{ellipse, flower};
use physmorph::render::{
    draw_frame, ColorMode, FrameRenderer, FrameStyle, Palette, StepData, Trajectory, ViewMode,
};
use physmorph::Point;
use std::time::Instant;
use tiny_skia::Pixmap;

/// Median, min and max of `repeats` timings of `f`, in milliseconds.
fn time(repeats: usize, mut f: impl FnMut()) -> (f64, f64, f64) {
    f();
    let mut t: Vec<f64> = (0..repeats)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[0], t[t.len() - 1])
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
    println!("render, 800×600, {m} nodes, {steps} steps (ms: median, min, max)");
    for color in [ColorMode::EnergyLocal, ColorMode::EnergyGlobal] {
        let style = FrameStyle {
            color,
            palette: Palette::Viridis,
            ..FrameStyle::default()
        };
        let name = color.name();
        let renderer = FrameRenderer::new(&traj, &style, 800, 600, None).expect("renderer");
        let mut k = 0;
        let (med, min, max) = time(500, || {
            renderer
                .draw(&mut target, ViewMode::Step(k % steps))
                .expect("frame");
            k += 1;
        });
        println!("  animation frame, {name:<14} {med:7.3} {min:7.3} {max:7.3}");
        let (med, min, max) = time(100, || {
            FrameRenderer::new(&traj, &style, 800, 600, None).expect("renderer");
        });
        println!("  renderer set-up, {name:<14} {med:7.3} {min:7.3} {max:7.3}");
        for (view, what) in [
            (ViewMode::Step(5), "one-shot step"),
            (ViewMode::OnionSkin, "one-shot onion"),
        ] {
            let s = FrameStyle { view, ..style };
            let (med, min, max) = time(100, || {
                draw_frame(&mut target, &traj, &s, None).expect("frame");
            });
            println!("  {what}, {name:<15} {med:7.3} {min:7.3} {max:7.3}");
        }
    }
}
