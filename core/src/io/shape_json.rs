//! The shape file, `physmorph-shape/1` (shared/cli.md): nodes in image pixels, y down, and
//! optionally where they came from.
//!
//! ```json
//! {"format": "physmorph-shape/1", "nodes": [[x, y], ...], "closed": true,
//!  "source": {"image": "cat.png", "width": 640, "height": 480, "threshold": 117, "inverted": true}}
//! ```
//!
//! Writing goes through `serde` ([`ShapeFile`] serialises to exactly this). Reading goes through
//! [`parse`], which validates the nodes ([`Shape::with_closed`]) and says what is wrong with a
//! file in one line; `closed` defaults to true and every `source` field is optional, so
//! hand-written files need only `format` and `nodes`. Unknown fields are ignored.

use crate::error::one_line;
use crate::geometry::{Point, Shape, ShapeError};
use serde::{Deserialize, Serialize};

/// The `format` tag of shape files written and read by this version.
pub const FORMAT: &str = "physmorph-shape/1";

/// Where a shape came from: the image and the settings of the contour tracer.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ShapeSource {
    /// File name of the image, when known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub image: Option<String>,
    /// Image width, in pixels.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<u32>,
    /// Image height, in pixels.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<u32>,
    /// Grey level (0-255) separating object from background: the object is brighter than it,
    /// or not brighter when `inverted`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub threshold: Option<u8>,
    /// True when the object was the dark side of the threshold.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inverted: Option<bool>,
    /// The colour pick (seed and tolerance ΔE) when the object was picked by colour instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pick: Option<crate::contour::ColourPick>,
    /// Other objects the threshold found and the tracing left out (each of at least
    /// [`crate::contour::OTHER_OBJECT_SHARE`] of the traced one's pixels, outside its
    /// outline); absent when there were none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub others: Option<usize>,
}

/// A validated shape with its optional source: the content of a `physmorph-shape/1` file.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(try_from = "RawShapeFile")]
pub struct ShapeFile {
    /// The nodes, validated.
    pub shape: Shape,
    /// Where they came from, when known.
    pub source: Option<ShapeSource>,
    /// The traced object's outline in its image ([`crate::contour::Traced::outline`]), which
    /// the image morph follows between the nodes (method.md §9); absent for other shapes.
    pub outline: Option<Vec<Point>>,
}

impl ShapeFile {
    /// A shape file for a shape, with or without a source.
    pub fn new(shape: Shape, source: Option<ShapeSource>) -> ShapeFile {
        ShapeFile {
            shape,
            source,
            outline: None,
        }
    }

    /// The file's text: pretty-printed JSON.
    pub fn to_json(&self) -> String {
        // Serialising plain numbers, strings and booleans into a String cannot fail, and every
        // coordinate of a validated Shape is finite.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

#[derive(Serialize)]
struct RawShapeFileOut<'a> {
    format: &'static str,
    nodes: &'a [Point],
    closed: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    source: Option<&'a ShapeSource>,
    #[serde(skip_serializing_if = "Option::is_none")]
    outline: Option<&'a [Point]>,
}

impl Serialize for ShapeFile {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        RawShapeFileOut {
            format: FORMAT,
            nodes: &self.shape.nodes,
            closed: self.shape.closed,
            source: self.source.as_ref(),
            outline: self.outline.as_deref(),
        }
        .serialize(serializer)
    }
}

#[derive(Deserialize)]
struct RawShapeFile {
    format: String,
    nodes: Vec<Point>,
    #[serde(default = "closed_by_default")]
    closed: bool,
    #[serde(default)]
    source: Option<ShapeSource>,
    #[serde(default)]
    outline: Option<Vec<Point>>,
}

fn closed_by_default() -> bool {
    true
}

impl TryFrom<RawShapeFile> for ShapeFile {
    type Error = ShapeJsonError;
    fn try_from(raw: RawShapeFile) -> Result<ShapeFile, ShapeJsonError> {
        check_format(&raw.format)?;
        let shape = Shape::with_closed(raw.nodes, raw.closed)?;
        // An outline is only a guide for the image morph: one with a non-finite point or
        // fewer than three is set aside rather than refused.
        let outline = raw
            .outline
            .filter(|o| o.len() >= 3 && o.iter().all(|p| p.is_finite()));
        Ok(ShapeFile {
            shape,
            source: raw.source,
            outline,
        })
    }
}

/// Why a text is not a usable shape file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShapeJsonError {
    /// Not JSON, or a field of the wrong type.
    #[error("the shape file is not valid: {message} at line {line}, column {column} (a shape file looks like {{\"format\": \"physmorph-shape/1\", \"nodes\": [[x, y], ...]}})")]
    Syntax {
        /// serde_json's description.
        message: String,
        /// 1-based line of the problem.
        line: usize,
        /// 1-based column of the problem.
        column: usize,
    },
    /// The top level is not an object with a `format` string.
    #[error("the file has no \"format\" string (a shape file starts with {{\"format\": \"physmorph-shape/1\", ...}})")]
    MissingFormat,
    /// Another physmorph file, or a foreign one.
    #[error("the file's format is \"{0}\", not a shape (give a physmorph-shape/1 file)")]
    WrongFormat(String),
    /// A shape file of a version this program does not read.
    #[error("the file's format is \"{0}\", which this version does not read (use physmorph-shape/1 or update physmorph)")]
    UnsupportedVersion(String),
    /// The nodes do not make a shape.
    #[error("the shape file's nodes are unusable: {0}")]
    Shape(#[from] ShapeError),
}

fn check_format(format: &str) -> Result<(), ShapeJsonError> {
    if format == FORMAT {
        Ok(())
    } else if format.starts_with("physmorph-shape/") {
        Err(ShapeJsonError::UnsupportedVersion(one_line(format)))
    } else {
        Err(ShapeJsonError::WrongFormat(one_line(format)))
    }
}

/// Read a `physmorph-shape/1` file's text into a validated [`ShapeFile`].
pub fn parse(text: &str) -> Result<ShapeFile, ShapeJsonError> {
    // First as untyped JSON, so that the format tag is checked before field errors that would
    // only confuse when the file is of another kind altogether.
    let value: serde_json::Value = serde_json::from_str(text).map_err(syntax)?;
    match value.get("format").and_then(serde_json::Value::as_str) {
        None => return Err(ShapeJsonError::MissingFormat),
        Some(format) => check_format(format)?,
    }
    let raw: RawShapeFile = serde_json::from_str(text).map_err(syntax)?;
    ShapeFile::try_from(raw)
}

fn syntax(e: serde_json::Error) -> ShapeJsonError {
    ShapeJsonError::Syntax {
        message: one_line(&strip_position(&e.to_string())),
        line: e.line(),
        column: e.column(),
    }
}

/// serde_json appends " at line L column C" to its messages; the error reports them itself.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Shape {
        Shape::new(vec![
            Point::new(0.0, 0.0),
            Point::new(0.0, 10.5),
            Point::new(10.0, 10.0),
            Point::new(10.25, 0.0),
        ])
        .unwrap()
    }

    #[test]
    fn round_trip_with_source() {
        let file = ShapeFile::new(
            square(),
            Some(ShapeSource {
                image: Some("square.png".into()),
                width: Some(64),
                height: Some(48),
                threshold: Some(127),
                inverted: Some(false),
                pick: None,
                others: Some(2),
            }),
        );
        let text = file.to_json();
        let value: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(value["format"], FORMAT);
        assert_eq!(value["closed"], true);
        assert_eq!(value["nodes"][1], serde_json::json!([0.0, 10.5]));
        assert_eq!(value["source"]["threshold"], 127);
        assert_eq!(parse(&text).unwrap(), file);
    }

    #[test]
    fn minimal_file_and_no_source() {
        let text =
            r#"{"format": "physmorph-shape/1", "nodes": [[0,0],[0,10],[10,10]], "extra": 1}"#;
        let file = parse(text).unwrap();
        assert!(file.shape.closed);
        assert_eq!(file.source, None);
        assert_eq!(file.shape.len(), 3);
        let out: serde_json::Value = serde_json::from_str(&file.to_json()).unwrap();
        assert!(out.get("source").is_none());
    }

    #[test]
    fn deserialize_validates_too() {
        let bad = r#"{"format": "physmorph-shape/1", "nodes": [[0,0],[1,1]]}"#;
        assert!(serde_json::from_str::<ShapeFile>(bad).is_err());
    }

    #[test]
    fn clear_errors() {
        let e =
            parse("{\"format\": \"physmorph-shape/1\",\n \"nodes\": [[0, 0], [1]]}").unwrap_err();
        match &e {
            ShapeJsonError::Syntax { line, .. } => assert_eq!(*line, 2),
            other => panic!("{other:?}"),
        }
        assert_eq!(
            parse("{\"format\": \"physmorph-shape/1\",").unwrap_err(),
            ShapeJsonError::Syntax {
                message: "EOF while parsing a value".into(),
                line: 1,
                column: 31
            }
        );
        assert_eq!(parse("[1, 2]").unwrap_err(), ShapeJsonError::MissingFormat);
        assert_eq!(
            parse(r#"{"nodes": [[0,0],[0,1],[1,1]]}"#).unwrap_err(),
            ShapeJsonError::MissingFormat
        );
        assert_eq!(
            parse(r#"{"format": "physmorph-matches/1", "pairs": []}"#).unwrap_err(),
            ShapeJsonError::WrongFormat("physmorph-matches/1".into())
        );
        assert_eq!(
            parse(r#"{"format": "physmorph-shape/2", "nodes": {}}"#).unwrap_err(),
            ShapeJsonError::UnsupportedVersion("physmorph-shape/2".into())
        );
        assert_eq!(
            parse(r#"{"format": "physmorph-shape/1", "nodes": [[0,0],[0,1]]}"#).unwrap_err(),
            ShapeJsonError::Shape(ShapeError::TooFewNodes(2))
        );
        for e in [
            e,
            parse("").unwrap_err(),
            parse(r#"{"format": "physmorph-shape/1", "nodes": [[0,0],[1,1],[2,2]]}"#).unwrap_err(),
            parse(r#"{"format": "physmorph-\nshape/9"}"#).unwrap_err(),
            parse(r#"{"format": "physmorph-shape/1", "no\ndes": []}"#).unwrap_err(),
        ] {
            let m = e.to_string();
            assert!(!m.contains('\n') && m.ends_with(')'), "{m}");
        }
    }
}
