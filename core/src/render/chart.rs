//! A line chart of one or two quantities per morph step, each on its own vertical axis (left,
//! right): the paper's figure 9, "global strain energy and displacement evolution during
//! morphing", is [`energy_displacement_chart`].

use super::draw::{self, Marker};
use super::legend::{self, nice_ticks, Tick};
use super::trajectory::{ColorMode, Trajectory};
use super::{canvas, text, RenderError};
use serde::Serialize;
use tiny_skia::Pixmap;

/// One quantity to plot against the step number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Series<'a> {
    /// What it is, e.g. "global strain energy".
    pub label: &'a str,
    /// Its unit; empty for none.
    pub unit: &'a str,
    /// One value per step, step 0 first.
    pub values: &'a [f64],
}

/// Line colours of the first and second series: blue and vermillion of the Okabe-Ito palette,
/// distinguishable with every common colour-vision deficiency.
const COLORS: [[u8; 4]; 2] = [[0, 114, 178, 255], [213, 94, 0, 255]];
const BACKGROUND: [u8; 4] = [255, 255, 255, 255];
const INK: [u8; 4] = [34, 34, 34, 255];
const GRID: [u8; 4] = [225, 225, 225, 255];

/// An axis from `lo` to `hi` with its labelled ticks.
struct Axis {
    lo: f64,
    hi: f64,
    ticks: Vec<(f64, String)>,
}

impl Axis {
    /// An axis from 0 (or below, for negative values) to past the largest value, ending on
    /// round ticks.
    fn for_values(values: &[f64], count: usize) -> Axis {
        let lo = values.iter().copied().fold(0.0, f64::min);
        let mut hi = values.iter().copied().fold(0.0, f64::max);
        if hi - lo <= f64::MIN_POSITIVE || hi - lo <= 1e-12 * lo.abs().max(hi.abs()) {
            hi = lo + lo.abs().max(1.0);
        }
        let step = nice_ticks(lo, hi, count)
            .windows(2)
            .next()
            .map(|w| w[1].0 - w[0].0)
            .unwrap_or(hi - lo);
        let (lo, hi) = ((lo / step).floor() * step, (hi / step).ceil() * step);
        let ticks = nice_ticks(lo, hi, count);
        Axis { lo, hi, ticks }
    }

    fn widest_label(&self, ts: u32) -> u32 {
        self.ticks
            .iter()
            .map(|(_, l)| text::width(l, ts))
            .max()
            .unwrap_or(0)
    }
}

/// Checks the series of [`chart_with`]: one or two, the pinned run's as many or none, all
/// finite.
fn check(series: &[Series], pinned: &[Series]) -> Result<(), RenderError> {
    if series.is_empty() || series.len() > 2 || !(pinned.is_empty() || pinned.len() == series.len())
    {
        return Err(RenderError::SeriesCount(series.len()));
    }
    if series
        .iter()
        .chain(pinned)
        .any(|s| s.values.iter().any(|v| !v.is_finite()))
    {
        return Err(RenderError::NonFinite {
            what: "chart values",
        });
    }
    Ok(())
}

/// Steps along the horizontal axis: the longest series, at least 2.
fn step_count(series: &[Series], pinned: &[Series]) -> usize {
    series
        .iter()
        .chain(pinned)
        .map(|s| s.values.len())
        .max()
        .unwrap_or(0)
        .max(2)
}

/// Each series' axis, over its values and the pinned run's, about `count` ticks.
fn axes_of(series: &[Series], pinned: &[Series], count: usize) -> Vec<Axis> {
    series
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let both: Vec<f64> = s
                .values
                .iter()
                .chain(pinned.get(k).map_or(&[][..], |p| p.values))
                .copied()
                .collect();
            Axis::for_values(&both, count)
        })
        .collect()
}

/// A chart's content for a page that draws it itself, with the browser's text ([`chart_info`]):
/// the same axes, ticks, colours and captions as [`chart_with`] draws.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChartInfo {
    /// Steps along the horizontal axis, numbered 0 to `steps` − 1.
    pub steps: usize,
    /// Whole step numbers to label on the horizontal axis.
    pub step_ticks: Vec<Tick>,
    /// One or two series: the first on the left axis, the second on the right.
    pub series: Vec<SeriesInfo>,
    /// The key's entry for the pinned run's dashed curves, when there is one.
    pub pinned_caption: Option<String>,
}

/// One series of a [`ChartInfo`], on its own vertical axis.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeriesInfo {
    /// "quantity (unit)".
    pub caption: String,
    /// The caption with the unit's detail after its first ':' or ',' left out.
    pub short_caption: String,
    /// Its line and labels' colour, RGB.
    pub color: [u8; 3],
    /// The axis' ends: values at the bottom and the top of the plot.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// Labelled values on the axis.
    pub ticks: Vec<Tick>,
    /// One value per step, step 0 first.
    pub values: Vec<f64>,
    /// The pinned run's values, dashed on the same axis.
    pub pinned: Option<Vec<f64>>,
}

/// Ticks at `(value, label)` on an axis from `lo` to `hi`.
fn ticks_on(ticks: &[(f64, String)], lo: f64, hi: f64) -> Vec<Tick> {
    ticks
        .iter()
        .map(|(v, label)| Tick {
            t: (v - lo) / (hi - lo),
            value: *v,
            label: label.clone(),
        })
        .collect()
}

/// What [`chart_with`] would draw, as data: about `y_count` ticks on each vertical axis and
/// `x_count` on the step axis.
pub fn chart_info(
    series: &[Series],
    pinned: &[Series],
    y_count: usize,
    x_count: usize,
) -> Result<ChartInfo, RenderError> {
    check(series, pinned)?;
    let steps = step_count(series, pinned);
    let axes = axes_of(series, pinned, y_count.clamp(2, 8));
    let last = (steps - 1) as f64;
    let whole: Vec<(f64, String)> = nice_ticks(0.0, last, x_count.clamp(2, 10))
        .into_iter()
        .filter(|(v, _)| v.fract() == 0.0)
        .collect();
    Ok(ChartInfo {
        steps,
        step_ticks: ticks_on(&whole, 0.0, last),
        series: series
            .iter()
            .zip(&axes)
            .enumerate()
            .map(|(k, (sr, a))| SeriesInfo {
                caption: legend::caption(sr.label, sr.unit),
                short_caption: legend::short_caption(sr.label, sr.unit),
                color: [COLORS[k][0], COLORS[k][1], COLORS[k][2]],
                min: a.lo,
                max: a.hi,
                ticks: ticks_on(&a.ticks, a.lo, a.hi),
                values: sr.values.to_vec(),
                pinned: pinned.get(k).map(|p| p.values.to_vec()),
            })
            .collect(),
        pinned_caption: (!pinned.is_empty()).then(|| PINNED_CAPTION.to_string()),
    })
}

/// The key's entry for a pinned run.
const PINNED_CAPTION: &str = "dashed: pinned run";

/// Plots one or two series against the step number on a white background; the first uses the
/// left axis, the second the right one, each axis labelled in its series' colour.
pub fn chart(series: &[Series], width: u32, height: u32) -> Result<Pixmap, RenderError> {
    chart_with(series, &[], width, height)
}

/// [`chart`] with the same quantities of a second, pinned run (`pinned`, one per series or
/// none) drawn dashed on the same axes, so that two runs compare on one chart.
pub fn chart_with(
    series: &[Series],
    pinned: &[Series],
    width: u32,
    height: u32,
) -> Result<Pixmap, RenderError> {
    check(series, pinned)?;
    let mut p = canvas(width, height, BACKGROUND)?;
    let ts = text::scale_for(width, height);
    let s = ts as f64;
    let lh = text::height(ts) as f64;
    let steps = step_count(series, pinned);
    let y_count = ((height as f64 / (60.0 * s)) as usize).clamp(2, 8);
    let axes = axes_of(series, pinned, y_count);
    let left = axes[0].widest_label(ts) as f64 + 12.0 * s;
    let right = axes
        .get(1)
        .map_or(16.0 * s, |a| a.widest_label(ts) as f64 + 12.0 * s);
    let (x0, x1) = (left, (width as f64 - right).max(left + 1.0));
    let (y0, y1) = (
        lh + 14.0 * s,
        (height as f64 - 2.0 * lh - 14.0 * s).max(lh + 15.0 * s),
    );

    // Key: one swatch and caption per series (and one for the pinned run), each given an
    // equal share of the width; a caption too long for it loses its unit's detail after a
    // ':' or ',' (a legend's rule, legend.rs), then its unit, then is cut.
    let entries = series.len() + usize::from(!pinned.is_empty());
    let share = (width as f64 - x0 - 8.0 * s) / entries as f64 - 38.0 * s;
    let cy = (4.0 * s + lh / 2.0) as f32;
    // One key entry at x: a swatch of `colour` (dashed or not), then its caption.
    let entry = |p: &mut Pixmap, x: f64, caption: &str, colour, dash| {
        let swatch = [(x as f32, cy), ((x + 14.0 * s) as f32, cy)];
        draw::polyline(p, &swatch, false, colour, 2.0 * s as f32, dash);
        text::draw(p, (x + 18.0 * s) as i32, (4.0 * s) as i32, caption, ts, INK);
        x + 18.0 * s + text::width(caption, ts) as f64 + 20.0 * s
    };
    let mut kx = x0;
    for (k, sr) in series.iter().enumerate() {
        let room = share.min(width as f64 - kx - 24.0 * s);
        let caption = legend::caption_within(sr.label, sr.unit, room, ts);
        if caption.is_empty() {
            break;
        }
        kx = entry(&mut p, kx, &caption, COLORS[k], None);
    }
    if !pinned.is_empty() {
        let caption = text::fit(PINNED_CAPTION, width as f64 - kx - 24.0 * s, ts);
        if !caption.is_empty() {
            entry(
                &mut p,
                kx,
                &caption,
                INK,
                Some((4.0 * s as f32, 3.0 * s as f32)),
            );
        }
    }

    let x_of = |i: f64| x0 + (x1 - x0) * i / (steps - 1) as f64;
    let y_of = |a: &Axis, v: f64| y1 - (y1 - y0) * (v - a.lo) / (a.hi - a.lo);
    for (v, label) in &axes[0].ticks {
        let y = y_of(&axes[0], *v);
        draw::rect(&mut p, x0 as f32, y as f32, x1 as f32, y as f32 + 1.0, GRID);
        let lx = x0 - 6.0 * s - text::width(label, ts) as f64;
        text::draw(
            &mut p,
            lx as i32,
            (y - lh / 2.0) as i32,
            label,
            ts,
            COLORS[0],
        );
    }
    if let Some(a) = axes.get(1) {
        for (v, label) in &a.ticks {
            let y = y_of(a, *v);
            draw::rect(
                &mut p,
                x1 as f32,
                y as f32,
                (x1 + 4.0 * s) as f32,
                y as f32 + 1.0,
                INK,
            );
            let lx = x1 + 6.0 * s;
            text::draw(
                &mut p,
                lx as i32,
                (y - lh / 2.0) as i32,
                label,
                ts,
                COLORS[1],
            );
        }
    }
    let x_count = ((width as f64 / (60.0 * s)) as usize).clamp(2, 10);
    for (v, label) in nice_ticks(0.0, (steps - 1) as f64, x_count) {
        if v.fract() != 0.0 {
            continue;
        }
        let x = x_of(v);
        draw::rect(
            &mut p,
            x as f32,
            y1 as f32,
            x as f32 + 1.0,
            (y1 + 4.0 * s) as f32,
            INK,
        );
        let lx = x - text::width(&label, ts) as f64 / 2.0;
        text::draw(&mut p, lx as i32, (y1 + 6.0 * s) as i32, &label, ts, INK);
    }
    let caption = "step";
    let cx = (x0 + x1) / 2.0 - text::width(caption, ts) as f64 / 2.0;
    text::draw(
        &mut p,
        cx as i32,
        (y1 + 8.0 * s + lh) as i32,
        caption,
        ts,
        INK,
    );
    draw::rect(
        &mut p,
        x0 as f32,
        y0 as f32,
        x0 as f32 + 1.0,
        y1 as f32 + 1.0,
        INK,
    );
    draw::rect(
        &mut p,
        x0 as f32,
        y1 as f32,
        x1 as f32 + 1.0,
        y1 as f32 + 1.0,
        INK,
    );
    if axes.len() > 1 {
        draw::rect(
            &mut p,
            x1 as f32,
            y0 as f32,
            x1 as f32 + 1.0,
            y1 as f32 + 1.0,
            INK,
        );
    }

    // A series' points in the picture, on its axis.
    let points = |sr: &Series, a: &Axis| -> Vec<(f32, f32)> {
        sr.values
            .iter()
            .enumerate()
            .map(|(i, &v)| (x_of(i as f64) as f32, y_of(a, v) as f32))
            .collect()
    };
    for (k, (sr, a)) in pinned.iter().zip(&axes).enumerate() {
        let dash = Some((5.0 * s as f32, 3.0 * s as f32));
        draw::polyline(
            &mut p,
            &points(sr, a),
            false,
            COLORS[k],
            1.5 * s as f32,
            dash,
        );
    }
    for (k, (sr, a)) in series.iter().zip(&axes).enumerate() {
        let pts = points(sr, a);
        draw::polyline(&mut p, &pts, false, COLORS[k], 2.0 * s as f32, None);
        let marker = if k == 0 { Marker::Ring } else { Marker::Square };
        draw::markers(&mut p, &pts, marker, 3.0 * s as f32, COLORS[k]);
    }
    Ok(p)
}

/// The paper's figure 9: global strain energy (left axis) and the mean displacement of the
/// nodes since the previous step (right axis, pixels) against the step number.
pub fn energy_displacement_chart(
    traj: &Trajectory,
    width: u32,
    height: u32,
) -> Result<Pixmap, RenderError> {
    compared_energy_displacement_chart(traj, None, width, height)
}

/// [`energy_displacement_chart`] with a pinned run's curves drawn dashed on the same axes.
pub fn compared_energy_displacement_chart(
    traj: &Trajectory,
    pinned: Option<&Trajectory>,
    width: u32,
    height: u32,
) -> Result<Pixmap, RenderError> {
    with_energy_displacement(traj, pinned, |current, pinned| {
        chart_with(current, pinned, width, height)
    })
}

/// What [`compared_energy_displacement_chart`] would draw, as data ([`chart_info`]), for a
/// page that draws the chart with the browser's text.
pub fn energy_displacement_chart_info(
    traj: &Trajectory,
    pinned: Option<&Trajectory>,
    y_count: usize,
    x_count: usize,
) -> Result<ChartInfo, RenderError> {
    with_energy_displacement(traj, pinned, |current, pinned| {
        chart_info(current, pinned, y_count, x_count)
    })
}

/// Calls `f` with the global strain energy and the displacement per step of `traj`, and of
/// `pinned` when given (else no pinned series).
fn with_energy_displacement<T>(
    traj: &Trajectory,
    pinned: Option<&Trajectory>,
    f: impl FnOnce(&[Series], &[Series]) -> Result<T, RenderError>,
) -> Result<T, RenderError> {
    let curves = |t: &Trajectory| -> Result<(Vec<f64>, Vec<f64>), RenderError> {
        t.validate(ColorMode::EnergyGlobal)?;
        let energy = t.steps.iter().map(|s| s.energy_global).collect();
        Ok((energy, t.step_displacements()))
    };
    let (energy, displacement) = curves(traj)?;
    fn series<'a>(energy: &'a [f64], displacement: &'a [f64], unit: &'a str) -> [Series<'a>; 2] {
        [
            Series {
                label: "global strain energy",
                unit,
                values: energy,
            },
            Series {
                label: "displacement per step",
                unit: "px",
                values: displacement,
            },
        ]
    }
    let current = series(&energy, &displacement, traj.energy_unit);
    match pinned {
        Some(t) => {
            let (pe, pd) = curves(t)?;
            f(&current, &series(&pe, &pd, t.energy_unit))
        }
        None => f(&current, &[]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::test_support::circle_to_flower;

    /// Topmost row in column `x` whose colour is close to `c`.
    fn top_of(p: &Pixmap, x: u32, c: [u8; 4]) -> Option<u32> {
        (0..p.height()).find(|&y| {
            let q = p.pixel(x, y).unwrap();
            q.red().abs_diff(c[0]) < 40
                && q.green().abs_diff(c[1]) < 40
                && q.blue().abs_diff(c[2]) < 40
        })
    }

    #[test]
    fn a_rising_series_is_drawn_rising() {
        let up = [0.0, 1.0, 2.0, 3.0, 4.0];
        let down = [8.0, 6.0, 4.0, 2.0, 0.0];
        let p = chart(
            &[
                Series {
                    label: "up",
                    unit: "",
                    values: &up,
                },
                Series {
                    label: "down",
                    unit: "px",
                    values: &down,
                },
            ],
            400,
            300,
        )
        .unwrap();
        // Sample near the left and right ends of the plot area (inside the axes).
        let (l, r) = (90, 330);
        let (up_l, up_r) = (
            top_of(&p, l, COLORS[0]).unwrap(),
            top_of(&p, r, COLORS[0]).unwrap(),
        );
        let (dn_l, dn_r) = (
            top_of(&p, l, COLORS[1]).unwrap(),
            top_of(&p, r, COLORS[1]).unwrap(),
        );
        // y grows downwards: a rising line is higher (smaller y) on the right.
        assert!(up_r + 50 < up_l, "{up_l} {up_r}");
        assert!(dn_l + 50 < dn_r, "{dn_l} {dn_r}");
    }

    #[test]
    fn a_pinned_run_shares_the_axes() {
        let up = [0.0, 1.0, 2.0, 3.0, 4.0];
        let twice = [0.0, 2.0, 4.0, 6.0, 8.0];
        let one = |values| Series {
            label: "up",
            unit: "",
            values,
        };
        let alone = chart(&[one(&up)], 400, 300).unwrap();
        let compared = chart_with(&[one(&up)], &[one(&twice)], 400, 300).unwrap();
        // The axis now reaches 8: the current run's line (the lower of the two, the pinned
        // one dashed above it) sits at about half the height it had.
        let bottom_of = |p: &Pixmap| {
            (0..p.height()).rev().find(|&y| {
                let q = p.pixel(330, y).unwrap();
                let c = COLORS[0];
                q.red().abs_diff(c[0]) < 40
                    && q.green().abs_diff(c[1]) < 40
                    && q.blue().abs_diff(c[2]) < 40
            })
        };
        let (high, low) = (bottom_of(&alone).unwrap(), bottom_of(&compared).unwrap());
        assert!(low > high + 60, "{high} {low}");
        assert!(chart_with(&[one(&up)], &[one(&up), one(&up)], 400, 300).is_err());
    }

    #[test]
    fn the_chart_as_data_has_the_drawn_axes_ticks_and_key() {
        let up = [0.0, 1.0, 2.5, 3.0, 4.2];
        let twice = [0.0, 2.0, 4.0, 6.0, 8.0, 9.1];
        let down = [5.0, 4.0, 3.0, 2.0, 1.0];
        let series = |label, unit, values| Series {
            label,
            unit,
            values,
        };
        let current = [series("up", "m", &up[..]), series("down", "", &down[..])];
        let pinned = [series("up", "m", &twice[..]), series("down", "", &down[..])];
        let info = chart_info(&current, &pinned, 5, 6).unwrap();
        // The steps of the longest series, whole step ticks inside them.
        assert_eq!(info.steps, 6);
        assert!(info
            .step_ticks
            .iter()
            .all(|t| t.value.fract() == 0.0 && (0.0..=1.0).contains(&t.t) && t.value <= 5.0));
        assert_eq!(info.pinned_caption.as_deref(), Some(PINNED_CAPTION));
        // Each axis is the one the drawn chart uses: its values and the pinned run's inside.
        for (k, sr) in info.series.iter().enumerate() {
            let axis = &axes_of(&current, &pinned, 5)[k];
            assert_eq!((sr.min, sr.max), (axis.lo, axis.hi));
            assert_eq!(sr.values, current[k].values);
            assert_eq!(sr.pinned.as_deref(), Some(pinned[k].values));
            let all = sr.values.iter().chain(sr.pinned.iter().flatten());
            assert!(all.into_iter().all(|v| (sr.min..=sr.max).contains(v)));
            assert!(sr.ticks.iter().all(|t| (0.0..=1.0).contains(&t.t)
                && (t.value - (sr.min + t.t * (sr.max - sr.min))).abs() < 1e-12));
            assert_eq!(sr.color, [COLORS[k][0], COLORS[k][1], COLORS[k][2]]);
        }
        assert_eq!(info.series[0].caption, "up (m)");
        assert_eq!(info.series[1].caption, "down");
        // Without a pinned run, no pinned curves and no key entry for them; the same errors
        // as the drawn chart.
        let alone = chart_info(&current, &[], 5, 6).unwrap();
        assert!(alone.pinned_caption.is_none() && alone.series.iter().all(|s| s.pinned.is_none()));
        assert_eq!(
            chart_info(&[], &[], 5, 6).unwrap_err(),
            RenderError::SeriesCount(0)
        );
        let bad = [f64::INFINITY];
        assert!(chart_info(&[series("x", "", &bad[..])], &[], 5, 6).is_err());
    }

    #[test]
    fn figure_9_plots_energy_and_displacement() {
        let o = circle_to_flower(40, 7);
        let steps = o.steps();
        let p = energy_displacement_chart(&o.trajectory(&steps), 480, 320).unwrap();
        for c in COLORS {
            let n = p
                .pixels()
                .iter()
                .filter(|q| q.red() == c[0] && q.green() == c[1] && q.blue() == c[2])
                .count();
            assert!(n > 200, "{c:?}: {n}");
        }
        assert_eq!(
            chart(&[], 100, 100).unwrap_err(),
            RenderError::SeriesCount(0)
        );
        let bad = [1.0, f64::NAN];
        assert!(matches!(
            chart(
                &[Series {
                    label: "x",
                    unit: "",
                    values: &bad
                }],
                100,
                100
            ),
            Err(RenderError::NonFinite { .. })
        ));
    }
}
