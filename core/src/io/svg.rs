//! Shapes from SVG (issue #22): an SVG document's first closed path, or the one of a given
//! `id`, or a bare path string (`d`), with every transform applied, sampled evenly by arc
//! length to N nodes.
//!
//! The document is read by usvg, which resolves what a renderer would (nested groups and
//! their transforms, `<use>`, CSS, and `rect`, `circle`, `ellipse`, `polygon` turned into
//! paths), with its default features off so that no font or system code is built (the wasm
//! layer carries it). A path string is checked by svgtypes, usvg's own path parser, strictly:
//! usvg, following the SVG specification, keeps the valid start of a broken `d` and drops
//! the rest, which would turn a typing error into a different shape.
//!
//! A closed subpath (ended by `Z`) is flattened into chords, [`CURVE_CHORDS`] to each curved
//! segment, and the polyline resampled by [`outline::shape_from_outline`]: N nodes
//! counter-clockwise on screen from three o'clock, evenly spaced (method.md §0). Coordinates
//! are the document's user units after its transforms and viewBox, i.e. its pixels, y down.

use super::outline::{self, OutlineError};
use crate::contour::MAX_NODES;
use crate::geometry::{Point, Shape, ShapeError};
use tiny_skia::PathSegment;

/// Chords each curved segment is cut into before the resampling. For a quarter circle,
/// 64 chords fall short of its length by 1 − sinc(π/256) ≈ 2.5e-6 of it, far below a node
/// spacing's rounding, and a path of 10 000 curves stays at 640 000 points.
pub const CURVE_CHORDS: usize = 64;

/// Largest SVG text read, in bytes: beyond any icon or outline drawing, and a bound on the
/// parser's work.
pub const MAX_SVG_BYTES: usize = 8 << 20;

/// Why no shape came out of an SVG.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SvgError {
    /// The document is not SVG usvg can read.
    #[error("the SVG cannot be read: {0} (give a well-formed SVG document)")]
    Malformed(String),
    /// A path string with a syntax error.
    #[error("the path data is malformed: {0} (give SVG path data such as 'M 0 0 L 10 0 L 5 8 Z')")]
    BadPathData(String),
    /// The text is larger than [`MAX_SVG_BYTES`].
    #[error("the SVG is {bytes} bytes, more than the {max} read (give a smaller file)")]
    TooLarge {
        /// Its size.
        bytes: usize,
        /// [`MAX_SVG_BYTES`].
        max: usize,
    },
    /// No element with the id asked for is a path (or a shape usvg turns into one).
    #[error("the SVG has no path with id '{0}' (check the id, or give none to take the first closed path)")]
    NoSuchPath(String),
    /// No closed subpath anywhere (or in the path chosen).
    #[error("the SVG has no closed path (close an outline with 'Z', or draw it with rect, circle, ellipse or polygon)")]
    NoClosedPath,
    /// The closed path encloses no area (it runs along a line, or is a point).
    #[error("the closed path encloses no area (give an outline around a region)")]
    NoArea,
    /// A node count outside 3..=[`MAX_NODES`].
    #[error("{0} nodes asked for; give 3 to {MAX_NODES}")]
    Nodes(usize),
    /// The sampled nodes do not make a valid shape.
    #[error(transparent)]
    Shape(#[from] ShapeError),
}

/// The shape of the closed path of the SVG document `text` whose `id` is given, or of its
/// first closed path (in document order) without one, sampled to `nodes` nodes.
pub fn shape_from_svg(text: &str, id: Option<&str>, nodes: usize) -> Result<Shape, SvgError> {
    check_nodes(nodes)?;
    if text.len() > MAX_SVG_BYTES {
        return Err(SvgError::TooLarge {
            bytes: text.len(),
            max: MAX_SVG_BYTES,
        });
    }
    let tree = usvg::Tree::from_str(text, &usvg::Options::default())
        .map_err(|e| SvgError::Malformed(crate::error::one_line(&e.to_string())))?;
    let mut paths = Vec::new();
    collect_paths(tree.root(), &mut paths);
    let ring = match id {
        Some(id) => {
            let path = paths
                .iter()
                .find(|p| p.id() == id)
                .ok_or_else(|| SvgError::NoSuchPath(crate::error::one_line(id)))?;
            first_closed(path).ok_or(SvgError::NoClosedPath)?
        }
        None => paths
            .iter()
            .find_map(|p| first_closed(p))
            .ok_or(SvgError::NoClosedPath)?,
    };
    sample(&ring, nodes)
}

/// The shape of the path data `d` (an SVG path's `d` attribute), its first closed subpath
/// sampled to `nodes` nodes.
pub fn shape_from_path_data(d: &str, nodes: usize) -> Result<Shape, SvgError> {
    check_nodes(nodes)?;
    if d.len() > MAX_SVG_BYTES {
        return Err(SvgError::TooLarge {
            bytes: d.len(),
            max: MAX_SVG_BYTES,
        });
    }
    for segment in svgtypes::PathParser::from(d) {
        segment.map_err(|e| SvgError::BadPathData(e.to_string()))?;
    }
    let escaped = d
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;");
    let doc = format!(r#"<svg xmlns="http://www.w3.org/2000/svg"><path d="{escaped}"/></svg>"#);
    shape_from_svg(&doc, None, nodes)
}

fn check_nodes(nodes: usize) -> Result<(), SvgError> {
    if (3..=MAX_NODES).contains(&nodes) {
        Ok(())
    } else {
        Err(SvgError::Nodes(nodes))
    }
}

/// Every path of the group and its descendants, in document order.
fn collect_paths<'a>(group: &'a usvg::Group, out: &mut Vec<&'a usvg::Path>) {
    for node in group.children() {
        match node {
            usvg::Node::Path(p) => out.push(&**p),
            usvg::Node::Group(g) => collect_paths(g, out),
            _ => {}
        }
    }
}

/// The first closed subpath of `path` as a polyline in the document's pixels (its absolute
/// transform applied), curves cut into [`CURVE_CHORDS`] chords.
fn first_closed(path: &usvg::Path) -> Option<Vec<Point>> {
    let t = path.abs_transform();
    // The transform is affine, so it maps a Bézier curve to the curve of its mapped control
    // points: the points are mapped first, the curves evaluated after, in f64.
    let at = |p: tiny_skia::Point| {
        let (x, y) = (f64::from(p.x), f64::from(p.y));
        Point::new(
            f64::from(t.sx) * x + f64::from(t.kx) * y + f64::from(t.tx),
            f64::from(t.ky) * x + f64::from(t.sy) * y + f64::from(t.ty),
        )
    };
    let chords = |ring: &mut Vec<Point>, curve: &dyn Fn(f64) -> Point| {
        ring.extend((1..=CURVE_CHORDS).map(|i| curve(i as f64 / CURVE_CHORDS as f64)));
    };
    let mut ring: Vec<Point> = Vec::new();
    let mut last = Point::default();
    for segment in path.data().segments() {
        match segment {
            PathSegment::MoveTo(p) => {
                last = at(p);
                ring = vec![last];
            }
            PathSegment::LineTo(p) => {
                last = at(p);
                ring.push(last);
            }
            PathSegment::QuadTo(c, p) => {
                let (a, c, p) = (last, at(c), at(p));
                chords(&mut ring, &|s| {
                    let u = 1.0 - s;
                    a * (u * u) + c * (2.0 * u * s) + p * (s * s)
                });
                last = p;
            }
            PathSegment::CubicTo(c1, c2, p) => {
                let (a, c1, c2, p) = (last, at(c1), at(c2), at(p));
                chords(&mut ring, &|s| {
                    let u = 1.0 - s;
                    a * (u * u * u)
                        + c1 * (3.0 * u * u * s)
                        + c2 * (3.0 * u * s * s)
                        + p * (s * s * s)
                });
                last = p;
            }
            PathSegment::Close => {
                let mut points = std::mem::take(&mut ring);
                // The closing point repeats the start when the path returns there itself.
                if points.len() > 1 && points[0].distance(points[points.len() - 1]) == 0.0 {
                    points.pop();
                }
                points.dedup();
                if points.len() >= 3 {
                    return Some(points);
                }
            }
        }
    }
    None
}

/// `nodes` nodes evenly along the closed polyline `ring` ([`outline::shape_from_outline`]).
fn sample(ring: &[Point], nodes: usize) -> Result<Shape, SvgError> {
    outline::shape_from_outline(ring, nodes).map_err(|e| match e {
        OutlineError::NoArea => SvgError::NoArea,
        OutlineError::Nodes(n) => SvgError::Nodes(n),
        OutlineError::Shape(e) => SvgError::Shape(e),
        // usvg's points are finite, and a closed subpath here has three distinct ones.
        other => SvgError::Malformed(other.to_string()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contour::resample::{perimeter, spacing_ratio};
    use crate::geometry::signed_area;

    fn svg(body: &str) -> String {
        format!(r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200">{body}</svg>"#)
    }

    /// tests/fixtures/drop_svg_60.json, which the page's SVG reading is checked against, is
    /// what this reader gives for tests/fixtures/drop.svg (to the JSON's printed digits).
    #[test]
    fn the_drop_fixture_is_this_readers_shape() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/");
        let svg = std::fs::read_to_string(format!("{dir}drop.svg")).unwrap();
        let json = std::fs::read_to_string(format!("{dir}drop_svg_60.json")).unwrap();
        let want = crate::io::shape_json::parse(&json).unwrap().shape;
        let got = shape_from_svg(&svg, None, 60).unwrap();
        assert_eq!(got.len(), want.len());
        for (p, q) in got.nodes.iter().zip(&want.nodes) {
            assert!(p.distance(*q) < 1e-9, "{p:?} against {q:?}");
        }
    }

    /// A circle of radius 40 about (100, 80): every node on it, within the f32 of usvg's
    /// coordinates and the 4-cubic approximation of a circle (2.7e-4 of the radius, 0.011
    /// px), and the spacing even.
    #[test]
    fn a_circle_becomes_nodes_on_it() {
        let s = shape_from_svg(&svg(r#"<circle cx="100" cy="80" r="40"/>"#), None, 48).unwrap();
        assert_eq!(s.len(), 48);
        for p in &s.nodes {
            let r = p.distance(Point::new(100.0, 80.0));
            assert!((r - 40.0).abs() < 0.02, "{p:?} at r = {r}");
        }
        // Equal chords of a circle: their ratio is 1 to the resampling's rounding.
        assert!(
            spacing_ratio(&s.nodes) < 1.001,
            "{}",
            spacing_ratio(&s.nodes)
        );
        // Counter-clockwise on screen: negative shoelace sum in y-down coordinates.
        assert!(signed_area(&s.nodes) < 0.0);
    }

    /// A rect turned and moved by its own and its group's transforms: the corners are where
    /// the transforms put them (to the f32 of usvg's coordinates, 1e-3 px at 200 px).
    #[test]
    fn transforms_are_applied() {
        let body = r#"<g transform="translate(50 20)"><rect id="box" x="0" y="0" width="60" height="30" transform="rotate(90)"/></g>"#;
        let s = shape_from_svg(&svg(body), Some("box"), 36).unwrap();
        // rotate(90) maps (x, y) to (−y, x): the rect spans x in [−30, 0], y in [0, 60],
        // then moved by (50, 20).
        let (xs, ys): (Vec<f64>, Vec<f64>) = s.nodes.iter().map(|p| (p.x, p.y)).unzip();
        let min = |v: &[f64]| v.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        for (got, want) in [
            (min(&xs), 20.0),
            (max(&xs), 50.0),
            (min(&ys), 20.0),
            (max(&ys), 80.0),
        ] {
            assert!((got - want).abs() < 1e-3, "{got} against {want}");
        }
        // 36 nodes on a 180 px perimeter: 5 px arcs; every node on the rectangle's border.
        for p in &s.nodes {
            let border = (p.x - 20.0)
                .abs()
                .min((p.x - 50.0).abs())
                .min((p.y - 20.0).abs())
                .min((p.y - 80.0).abs());
            assert!(border < 1e-3, "{p:?} off the border");
        }
    }

    /// A closed cubic path: the nodes are evenly spaced along it. The resampling ends with
    /// equal chords; on a curve whose radius of curvature stays above 20 spacings the chord
    /// and the arc differ by under 1/(24·20²) ≈ 1e-4, so equal arcs agree with equal chords
    /// well within the 1 % asked here, which leaves room for the chords' own rounding.
    #[test]
    fn a_cubic_path_is_sampled_evenly_by_arc_length() {
        let d = "M 10 50 C 10 0, 90 0, 90 50 C 90 100, 10 100, 10 50 Z";
        let s = shape_from_path_data(d, 60).unwrap();
        assert_eq!(s.len(), 60);
        let ratio = spacing_ratio(&s.nodes);
        assert!(ratio < 1.01, "largest over smallest spacing {ratio}");
        // And the nodes' polygon is as long as the curve, to the chords' shortfall.
        let curve = perimeter(&first_closed_of(d));
        let polygon = perimeter(&s.nodes);
        assert!(
            (polygon / curve - 1.0).abs() < 2e-3,
            "{polygon} against {curve}"
        );
    }

    fn first_closed_of(d: &str) -> Vec<Point> {
        let doc = svg(&format!(r#"<path d="{d}"/>"#));
        let tree = usvg::Tree::from_str(&doc, &usvg::Options::default()).unwrap();
        let mut paths = Vec::new();
        collect_paths(tree.root(), &mut paths);
        first_closed(paths[0]).unwrap()
    }

    #[test]
    fn the_first_closed_path_is_taken_and_open_ones_skipped() {
        let body = r#"<path d="M 0 0 L 50 0 L 50 50"/><rect x="100" y="100" width="40" height="40"/><circle cx="20" cy="20" r="5"/>"#;
        let s = shape_from_svg(&svg(body), None, 20).unwrap();
        assert!(s
            .nodes
            .iter()
            .all(|p| p.x >= 100.0 - 1e-3 && p.y >= 100.0 - 1e-3));
    }

    #[test]
    fn bad_input_gets_a_specific_error() {
        assert!(matches!(
            shape_from_svg("<svg><path d='M 0 0 L 1 1 Z'", None, 20),
            Err(SvgError::Malformed(_))
        ));
        assert!(matches!(
            shape_from_svg("not svg at all", None, 20),
            Err(SvgError::Malformed(_))
        ));
        assert_eq!(
            shape_from_svg(&svg(r#"<path d="M 0 0 L 50 0 L 50 50"/>"#), None, 20),
            Err(SvgError::NoClosedPath)
        );
        assert_eq!(
            shape_from_svg(
                &svg(r#"<rect id="a" width="5" height="5"/>"#),
                Some("b"),
                20
            ),
            Err(SvgError::NoSuchPath("b".into()))
        );
        assert!(matches!(
            shape_from_path_data("M 0 0 L 10 0 L foo Z", 20),
            Err(SvgError::BadPathData(_))
        ));
        assert_eq!(
            shape_from_path_data("M 0 0 L 10 0 L 20 0 Z", 20),
            Err(SvgError::NoArea)
        );
        assert_eq!(
            shape_from_path_data("M 0 0 L 10 0 L 5 8 Z", 2),
            Err(SvgError::Nodes(2))
        );
        for e in [
            SvgError::NoClosedPath,
            SvgError::NoSuchPath("x".into()),
            SvgError::Malformed("y".into()),
        ] {
            let text = e.to_string();
            assert!(text.ends_with(')'), "no advice: {text}");
        }
    }
}
