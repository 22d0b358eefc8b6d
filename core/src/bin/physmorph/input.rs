//! The SHAPE, A and B inputs (shared/cli.md): an image file, whose contour is traced with the
//! contour flags; an SVG file (`FILE.svg`, or `FILE.svg#ID` for the path of that id), whose
//! first closed path is sampled to `--nodes` nodes; a path string `path:D` (an SVG path's
//! `d`); a physmorph-shape/1 file; or a built-in example shape, `example:NAME:a|b`.

use crate::failure::Failure;
use physmorph::contour::{self, ContourParams, ObjectPick};
use physmorph::examples;
use physmorph::io::image::DecodeLimits;
use physmorph::io::shape_json::{self, ShapeFile, ShapeSource};
use physmorph::io::svg;
use physmorph::Shape;
use std::path::{Path, PathBuf};

/// Prefix of a built-in example shape.
pub const EXAMPLE_PREFIX: &str = "example:";

/// Prefix of an SVG path string.
pub const PATH_PREFIX: &str = "path:";

/// A shape read from an input, with what it came from.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The shape (and the tracer's settings, for an image).
    pub file: ShapeFile,
    /// How the input was given, for messages.
    pub name: String,
    /// The image file it was traced from, if any.
    pub image: Option<PathBuf>,
}

impl Loaded {
    /// A built-in example shape, named `name`.
    pub fn example(shape: Shape, name: &str) -> Loaded {
        Loaded {
            file: ShapeFile::new(shape, None),
            name: name.to_string(),
            image: None,
        }
    }

    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.file.shape
    }
}

/// What kind of file an input is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A physmorph JSON file.
    Json,
    /// An SVG document.
    Svg,
    /// Anything else: decoded as an image, whose decoder says when it is none.
    Image,
}

/// The kind of a file from its extension, or else from its first bytes: JSON starts with `{`
/// (after white space), image formats with their magic numbers.
pub fn kind(path: &Path, bytes: &[u8]) -> Kind {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("json") => Kind::Json,
        Some("svg") => Kind::Svg,
        Some("png" | "jpg" | "jpeg" | "gif" | "bmp" | "webp") => Kind::Image,
        _ => match bytes.iter().find(|b| !b.is_ascii_whitespace()) {
            Some(b'{') => Kind::Json,
            Some(b'<') => Kind::Svg,
            _ => Kind::Image,
        },
    }
}

/// Reads a whole input file.
pub fn read(path: &Path) -> Result<Vec<u8>, Failure> {
    std::fs::read(path).map_err(|e| Failure::read(path, &e))
}

/// The shape an input names: `example:NAME:a|b`, `path:D`, an SVG file (`FILE.svg#ID` for
/// one path), an image (traced with `params`) or a shape file.
pub fn load(input: &str, params: &ContourParams) -> Result<Loaded, Failure> {
    if let Some(rest) = input.strip_prefix(EXAMPLE_PREFIX) {
        return example(rest).map(|shape| Loaded::example(shape, input));
    }
    if let Some(d) = input.strip_prefix(PATH_PREFIX) {
        let shape = svg::shape_from_path_data(d, params.nodes)
            .map_err(|e| Failure::about("the path string", e))?;
        return Ok(Loaded::example(shape, input));
    }
    let (file_name, id) = svg_id(input);
    let path = Path::new(file_name);
    let bytes = read(path)?;
    let (file, image) = match kind(path, &bytes) {
        Kind::Json => (parse_shape(path, &bytes)?, None),
        Kind::Svg => (outline(path, &bytes, id, params.nodes)?, None),
        Kind::Image => (trace(path, &bytes, params)?, Some(path.to_path_buf())),
    };
    Ok(Loaded {
        file,
        name: input.to_string(),
        image,
    })
}

/// A shape file's content.
fn parse_shape(path: &Path, bytes: &[u8]) -> Result<ShapeFile, Failure> {
    let text = std::str::from_utf8(bytes).map_err(|_| {
        Failure::about(
            path.display(),
            "the file is not UTF-8 text (give a physmorph-shape/1 JSON file or an image)",
        )
    })?;
    shape_json::parse(text).map_err(|e| Failure::about(path.display(), e))
}

/// `FILE.svg#ID` split into the file and the id of the path asked for; any other input whole
/// (so is a file whose own name holds '#').
pub fn svg_id(input: &str) -> (&str, Option<&str>) {
    match input.rsplit_once('#') {
        Some((f, id)) if f.to_ascii_lowercase().ends_with(".svg") && !Path::new(input).exists() => {
            (f, Some(id))
        }
        _ => (input, None),
    }
}

/// The closed path of an SVG file (that of `id`, or the first), sampled to `nodes` nodes.
pub fn outline(
    path: &Path,
    bytes: &[u8],
    id: Option<&str>,
    nodes: usize,
) -> Result<ShapeFile, Failure> {
    let text = std::str::from_utf8(bytes).map_err(|_| {
        Failure::about(
            path.display(),
            "the SVG is not UTF-8 text (save it as UTF-8)",
        )
    })?;
    let shape =
        svg::shape_from_svg(text, id, nodes).map_err(|e| Failure::about(path.display(), e))?;
    let source = ShapeSource {
        image: path
            .file_name()
            .and_then(|n| n.to_str())
            .map(str::to_string),
        ..ShapeSource::default()
    };
    Ok(ShapeFile::new(shape, Some(source)))
}

/// The traced contour of an image file. Objects the tracing left out are said on standard
/// error: a word's other letters, a second coin, which a user would otherwise not know were
/// passed over.
pub fn trace(path: &Path, bytes: &[u8], params: &ContourParams) -> Result<ShapeFile, Failure> {
    let name = path.file_name().and_then(|n| n.to_str());
    let file = contour::shape_file(bytes, name, params, &DecodeLimits::default())
        .map_err(|e| Failure::about(path.display(), e))?;
    if let Some(n) = file.source.as_ref().and_then(|s| s.others) {
        let traced = match params.object {
            ObjectPick::Largest => "the largest is traced; trace another with --object X,Y",
            ObjectPick::At(_) => "the one under --object is traced",
        };
        eprintln!(
            "note: {}: {n} other object{} of at least {:.0} % of the traced one's pixels left out ({traced})",
            path.display(),
            if n == 1 { "" } else { "s" },
            100.0 * contour::OTHER_OBJECT_SHARE
        );
    }
    Ok(file)
}

/// An image file decoded (for the warp).
pub fn decode_image(path: &Path) -> Result<image::DynamicImage, Failure> {
    let bytes = read(path)?;
    physmorph::io::image::decode(&bytes, &DecodeLimits::default())
        .map_err(|e| Failure::about(path.display(), e))
}

/// The example pair called `name`.
pub fn pair(name: &str) -> Result<examples::ExamplePair, Failure> {
    examples::pair(name).ok_or_else(|| {
        Failure::new(format!(
            "there is no example called '{name}' (choose one of {}; see `physmorph examples`)",
            example_names()
        ))
    })
}

/// `NAME:a` or `NAME:b` of an `example:` input.
fn example(rest: &str) -> Result<Shape, Failure> {
    let (name, side) = rest.rsplit_once(':').ok_or_else(|| {
        Failure::new(format!(
            "'{EXAMPLE_PREFIX}{rest}' does not say which shape of the pair (write {EXAMPLE_PREFIX}{rest}:a or {EXAMPLE_PREFIX}{rest}:b)"
        ))
    })?;
    let p = pair(name)?;
    match side {
        "a" | "A" => Ok(p.a),
        "b" | "B" => Ok(p.b),
        other => Err(Failure::new(format!(
            "'{other}' is not a side of example '{name}' (write {EXAMPLE_PREFIX}{name}:a or {EXAMPLE_PREFIX}{name}:b)"
        ))),
    }
}

/// The names of the built-in pairs, comma-separated.
pub fn example_names() -> String {
    examples::pairs()
        .iter()
        .map(|p| p.name)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kind_by_extension_then_by_content() {
        assert_eq!(kind(Path::new("a.JSON"), b"\x89PNG"), Kind::Json);
        assert_eq!(kind(Path::new("a.png"), b"{"), Kind::Image);
        assert_eq!(kind(Path::new("shape"), b"  \n{\"format\""), Kind::Json);
        assert_eq!(kind(Path::new("picture"), b"\x89PNG\r\n"), Kind::Image);
        assert_eq!(kind(Path::new("icon.SVG"), b"{"), Kind::Svg);
        assert_eq!(kind(Path::new("drawing"), b"<?xml version"), Kind::Svg);
    }

    #[test]
    fn examples_by_name_and_side() {
        let p = ContourParams::default();
        let a = load("example:circle-to-ellipse:a", &p).unwrap();
        let b = load("example:circle-to-ellipse:b", &p).unwrap();
        let pair = examples::pair("circle-to-ellipse").unwrap();
        assert_eq!(a.shape(), &pair.a);
        assert_eq!(b.shape(), &pair.b);
        for bad in [
            "example:circle-to-ellipse",
            "example:circle-to-ellipse:c",
            "example:nope:a",
        ] {
            let e = load(bad, &p).unwrap_err().to_string();
            assert!(e.ends_with(')'), "{e}");
        }
    }
}
