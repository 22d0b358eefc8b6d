//! SVG export of a morph: the same layers as a PNG frame ([`FrameStyle`]) as vector shapes in
//! the shapes' own pixel coordinates (one user unit = one image pixel, y down), so the file can
//! be laid over the image. Each step is a `<g class="step" data-step="k">`; the per-node colour
//! of a segment is the colour of its two nodes' mean value (SVG has no gradient along a path),
//! while the nodes themselves carry their exact colours.

use super::ExportError;
use crate::geometry::Point;
use crate::render::{
    content_bounds, ink_for, mix, FrameStyle, Legend, RenderError, Trajectory, ViewMode, TARGET,
};
use std::fmt::Write;

fn hex(c: [u8; 4]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn points_attr(pts: &[Point]) -> String {
    pts.iter()
        .map(|p| format!("{:.2},{:.2}", p.x, p.y))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The SVG document of `traj` drawn as `style` says (its `view`, colour mode, palette and
/// layers; the sizes of the PNG frame do not apply).
pub fn svg(traj: &Trajectory, style: &FrameStyle) -> Result<String, ExportError> {
    traj.validate(style.color)?;
    let count = traj.steps.len();
    if let ViewMode::Step(k) = style.view {
        if k >= count {
            return Err(RenderError::StepOutOfRange { step: k, count }.into());
        }
    }
    let bounds = content_bounds(traj, None);
    let side = bounds.width().max(bounds.height()).max(1.0);
    let margin = 0.05 * side + 10.0;
    let font = (side / 45.0).max(8.0);
    let legend_h = if style.legend { 4.2 * font } else { 0.0 };
    let (x0, y0) = (bounds.min.x - margin, bounds.min.y - margin);
    let (w, h) = (
        bounds.width() + 2.0 * margin,
        bounds.height() + 2.0 * margin + legend_h,
    );
    let bg = style.background.unwrap_or(style.palette.background());
    let ink = ink_for(bg);
    let faint = mix(ink, bg, 0.7);
    let lw = style.line_width.max(0.1) as f64;
    let close = if traj.closed { "polygon" } else { "polyline" };

    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="{x0:.2} {y0:.2} {w:.2} {h:.2}" width="{w:.0}" height="{h:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(
        s,
        r#"<rect x="{x0:.2}" y="{y0:.2}" width="{w:.2}" height="{h:.2}" fill="{}"/>"#,
        hex(bg)
    );
    if style.matches {
        let _ = writeln!(
            s,
            r#"<g id="matches" stroke="{}" stroke-width="0.75">"#,
            hex(faint)
        );
        for &(i, j) in traj.pairs {
            let (a, b) = (traj.a[i], traj.b[j]);
            let _ = writeln!(
                s,
                r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}"/>"#,
                a.x, a.y, b.x, b.y
            );
        }
        s.push_str("</g>\n");
    }
    let scale = traj.scale(style.color);
    let color_of = |v: f64| style.palette.color(scale.t(v));
    let steps: Vec<usize> = match style.view {
        ViewMode::Step(k) => {
            for (id, pts, dash) in [
                ("initial-outline", traj.a, r#" stroke-dasharray="4 3""#),
                ("target-outline", traj.b, ""),
            ] {
                let _ = writeln!(
                    s,
                    r#"<{close} id="{id}" points="{}" fill="none" stroke="{}" stroke-width="0.75"{dash}/>"#,
                    points_attr(pts),
                    hex(faint)
                );
            }
            vec![k]
        }
        ViewMode::OnionSkin => (0..count).collect(),
    };
    let node_r = if matches!(style.view, ViewMode::Step(_)) {
        lw * 0.9
    } else {
        0.0
    };
    for k in steps {
        let nodes = traj.steps[k].nodes;
        let values = traj.values(k, style.color);
        let _ = writeln!(
            s,
            r#"<g class="step" data-step="{k}" stroke-width="{lw:.2}" stroke-linecap="round" fill="none">"#
        );
        if style.color.per_node() {
            let m = nodes.len();
            let segments = if traj.closed { m } else { m - 1 };
            for i in 0..segments {
                let j = (i + 1) % m;
                let c = color_of((values[i] + values[j]) / 2.0);
                let _ = writeln!(
                    s,
                    r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}"/>"#,
                    nodes[i].x,
                    nodes[i].y,
                    nodes[j].x,
                    nodes[j].y,
                    hex(c)
                );
            }
            if node_r > 0.0 {
                for (p, &v) in nodes.iter().zip(values) {
                    let _ = writeln!(
                        s,
                        r#"<circle cx="{:.2}" cy="{:.2}" r="{node_r:.2}" fill="{}" stroke="none"/>"#,
                        p.x,
                        p.y,
                        hex(color_of(v))
                    );
                }
            }
        } else {
            let _ = writeln!(
                s,
                r#"<{close} points="{}" stroke="{}"/>"#,
                points_attr(nodes),
                hex(color_of(values[0]))
            );
        }
        s.push_str("</g>\n");
    }
    if style.markers {
        let _ = writeln!(
            s,
            r#"<g id="initial" fill="none" stroke="{}" stroke-width="2">"#,
            hex(ink)
        );
        for p in traj.a {
            let _ = writeln!(s, r#"<circle cx="{:.2}" cy="{:.2}" r="3.5"/>"#, p.x, p.y);
        }
        s.push_str("</g>\n");
        let _ = writeln!(s, r#"<g id="target" fill="{}">"#, hex(TARGET));
        for p in traj.b {
            let _ = writeln!(
                s,
                r#"<rect x="{:.2}" y="{:.2}" width="5" height="5"/>"#,
                p.x - 2.5,
                p.y - 2.5
            );
        }
        s.push_str("</g>\n");
    }
    if style.legend {
        legend(
            &mut s,
            traj,
            style,
            (x0 + margin, y0 + h - legend_h),
            (w - 2.0 * margin) * 0.6,
            font,
            ink,
        );
    }
    s.push_str("</svg>\n");
    Ok(s)
}

/// The colour bar: a gradient of 17 stops, its caption above and the tick labels below.
fn legend(
    s: &mut String,
    traj: &Trajectory,
    style: &FrameStyle,
    (x, y): (f64, f64),
    width: f64,
    font: f64,
    ink: [u8; 4],
) {
    let lg = Legend {
        title: style.color.title(),
        unit: traj.unit(style.color),
        scale: traj.scale(style.color),
        palette: style.palette,
    };
    let stops = 16;
    let _ = writeln!(
        s,
        r#"<g id="legend" font-size="{font:.2}" fill="{}">"#,
        hex(ink)
    );
    let _ = writeln!(s, r#"<defs><linearGradient id="colorbar">"#);
    for k in 0..=stops {
        let t = k as f64 / stops as f64;
        let _ = writeln!(
            s,
            r#"<stop offset="{t:.4}" stop-color="{}"/>"#,
            hex(style.palette.color(t))
        );
    }
    s.push_str("</linearGradient></defs>\n");
    let _ = writeln!(
        s,
        r#"<text x="{x:.2}" y="{:.2}">{}</text>"#,
        y + font,
        escape(&lg.caption())
    );
    let bar_y = y + 1.4 * font;
    let _ = writeln!(
        s,
        r#"<rect x="{x:.2}" y="{bar_y:.2}" width="{width:.2}" height="{:.2}" fill="url(#colorbar)"/>"#,
        0.9 * font
    );
    for tick in lg.ticks(4) {
        let tx = x + tick.t * width;
        let _ = writeln!(
            s,
            r#"<text x="{tx:.2}" y="{:.2}" text-anchor="middle">{}</text>"#,
            bar_y + 2.0 * font,
            escape(&tick.label)
        );
    }
    s.push_str("</g>\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::test_support::circle_to_flower;
    use crate::render::ColorMode;

    #[test]
    fn svg_parses_with_one_group_per_step_and_every_node() {
        let o = circle_to_flower(30, 5);
        let steps = o.steps();
        let t = o.trajectory(&steps);
        for color in ColorMode::ALL {
            let style = FrameStyle {
                color,
                ..FrameStyle::default()
            };
            let text = svg(&t, &style).unwrap();
            let doc = roxmltree::Document::parse(&text).unwrap();
            let groups: Vec<_> = doc
                .descendants()
                .filter(|n| n.attribute("class") == Some("step"))
                .collect();
            assert_eq!(groups.len(), 5);
            let by_id = |id: &str| {
                doc.descendants()
                    .find(|n| n.attribute("id") == Some(id))
                    .unwrap()
            };
            assert_eq!(
                by_id("initial")
                    .children()
                    .filter(|n| n.has_tag_name("circle"))
                    .count(),
                30
            );
            assert_eq!(
                by_id("target")
                    .children()
                    .filter(|n| n.has_tag_name("rect"))
                    .count(),
                30
            );
            assert_eq!(
                by_id("matches")
                    .children()
                    .filter(|n| n.has_tag_name("line"))
                    .count(),
                30
            );
            let ticks = by_id("legend")
                .children()
                .filter(|n| n.has_tag_name("text"))
                .count();
            assert!(ticks >= 3, "{ticks}");
        }
        let step = FrameStyle {
            view: ViewMode::Step(2),
            ..FrameStyle::default()
        };
        let doc_text = svg(&t, &step).unwrap();
        let doc = roxmltree::Document::parse(&doc_text).unwrap();
        let g = doc
            .descendants()
            .find(|n| n.attribute("class") == Some("step"))
            .unwrap();
        assert_eq!(g.attribute("data-step"), Some("2"));
        assert_eq!(g.children().filter(|n| n.has_tag_name("line")).count(), 30);
        assert_eq!(
            g.children().filter(|n| n.has_tag_name("circle")).count(),
            30
        );
    }

    #[test]
    fn units_are_escaped() {
        let o = circle_to_flower(10, 2);
        let steps = o.steps();
        let t = Trajectory {
            energy_unit: "<J & co>",
            ..o.trajectory(&steps)
        };
        let text = svg(&t, &FrameStyle::default()).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        assert!(doc
            .descendants()
            .any(|n| n.text() == Some("local strain energy (<J & co>)")));
    }
}
