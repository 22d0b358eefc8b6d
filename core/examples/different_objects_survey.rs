//! Morphs between different objects (issue #19): every ordered pair of eight outlines, block
//! letters (L, T, C, E drawn as polygons), a cardioid, a blob, a superellipse and a star,
//! resampled evenly to N nodes, matched by modal matching, morphed with the defaults.
//!
//! ```text
//! cargo run --release -p physmorph --example different_objects_survey -- [nodes=60] \
//!     [to=N] [method=mutual|optimal|ordered] [font=FILE.ttf] [pair="A -> B" [dump=OUT.json]] \
//!     [CONFIG_FIELD=JSON_VALUE ...]
//! ```
//!
//! With `to=N`, each pair's B is resampled to N nodes instead (A keeps `nodes`): shapes of
//! different node counts, whose unmatched nodes the matching leaves (eq. 21, method.md §5).
//!
//! With `font=FILE` (e.g. Debian's fonts-dejavu-core,
//! `/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf`) the glyphs S, G, a, 3 and & of that
//! font, rasterised at 240 px and traced as images are (Otsu's threshold, the outer contour),
//! join the outlines.
//!
//! For each pair: steps, stop, the step settling began at and the one the self-contact was
//! released at (method.md §6), whether every in-between is simple (fold-free), and the same
//! for the node-wise linear blend (1 − t) a_i + t T_i of the same matches (T_i the target of
//! node i, method.md §5) at t = 0, 1/20, …, 1. The last lines count the pairs that arrive
//! within 60 steps, those whose self-contact was released to arrive, and the fold-free
//! pairs of each. The end gap is the distance from B's node farthest from the last state's
//! outline to that outline, in B's RMS radii: a stretch of B that no node reached (a T's foot
//! cut off by a chord) shows there, and the last line counts the pairs within a tenth.
//! `pair` runs that one pair only, and
//! `dump` writes its whole result there (the CLI's JSON), to look at one pair's steps.

use physmorph::contour::{from_rgba, ContourParams};
use physmorph::dynamics::Targets;
use physmorph::geometry::distance_to_polyline;
use physmorph::matching::Method;
use physmorph::morph::{morph, MorphConfig, MorphResult};
use physmorph::quality::{linear_blend, Quality};
use physmorph::synth::outlines;
use physmorph::Shape;
use serde_json::{Map, Value};

/// The end gap (B's node farthest from the last state's outline, in B's RMS radii) up to
/// which a morph counts as ending on B's whole outline: a tenth of the radius, more than the
/// approach criterion's 3.7 px a node leaves on these 75-101 px objects.
const END_GAP: f64 = 0.1;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut nodes = 60;
    let mut to = None;
    let mut fields = Map::new();
    let mut method = Method::Mutual;
    let mut font = None;
    let (mut only, mut dump) = (None, None);
    for arg in std::env::args().skip(1) {
        let (key, value) = arg.split_once('=').ok_or("arguments are key=value")?;
        match key {
            "nodes" => nodes = value.parse()?,
            "to" => to = Some(value.parse()?),
            "method" => method = Method::parse(value)?,
            "font" => font = Some(value.to_string()),
            "pair" => only = Some(value.to_string()),
            "dump" => dump = Some(value.to_string()),
            _ => {
                fields.insert(key.into(), serde_json::from_str(value)?);
            }
        }
    }
    let mut config: MorphConfig = serde_json::from_value(Value::Object(fields))?;
    config.matching.method = method;
    let to = to.unwrap_or(nodes);
    let mut shapes = outlines(nodes);
    let mut targets = outlines(to);
    if let Some(path) = font {
        shapes.extend(glyphs(&path, nodes)?);
        targets.extend(glyphs(&path, to)?);
    }
    println!(
        "{} objects at {nodes} nodes{}, matching {}: {}",
        shapes.len(),
        if to == nodes {
            String::new()
        } else {
            format!(" into {to}")
        },
        method.name(),
        shapes.iter().map(|s| s.0).collect::<Vec<_>>().join(", ")
    );
    println!(
        "{:<26} {:>5} {:<12} {:>8} {:>8} {:>9} {:>8} {:>7}",
        "pair", "steps", "stop", "settled", "released", "fold-free", "blend", "end gap"
    );
    let (mut total, mut arrived, mut free, mut blend_free, mut released) = (0, 0, 0, 0, 0);
    let mut gaps = Vec::new();
    let mut all_steps = Vec::new();
    for (na, a) in &shapes {
        for (nb, b) in &targets {
            let name = format!("{na} -> {nb}");
            if na == nb || only.as_ref().is_some_and(|o| *o != name) {
                continue;
            }
            total += 1;
            let r: MorphResult = match morph(a, b, None, &config) {
                Ok(r) => r,
                Err(e) => {
                    println!("{:<26} failed: {e}", name);
                    continue;
                }
            };
            if let Some(path) = &dump {
                std::fs::write(path, serde_json::to_string(&r)?)?;
            }
            let steps = r.steps.len() - 1;
            all_steps.push(steps);
            let ok = format!("{:?}", r.stop) == "Approach" && steps <= 60;
            arrived += usize::from(ok);
            let q = r.quality.ok_or("a morph without quality")?;
            let fold_free = q.first_self_intersection.is_none();
            free += usize::from(fold_free);
            released += usize::from(r.contact_released.is_some());
            let computed = r.matches.method != physmorph::matching::GIVEN;
            let targets = Targets::new(a, b, &r.matches.pairs, config.unmatched, computed)?;
            let (states, t) = linear_blend(&a.nodes, &targets.points, 20);
            let bq = Quality::of_trajectory(&states, &t, true).ok_or("blend states disagree")?;
            let blend_ok = bq.first_self_intersection.is_none();
            blend_free += usize::from(blend_ok);
            // B's node farthest from the last state's outline, in B's RMS radii.
            let last = &r.steps[steps].nodes;
            let gap = b
                .nodes
                .iter()
                .map(|&q| distance_to_polyline(q, last, b.closed))
                .fold(0.0, f64::max)
                / b.normalization().scale;
            gaps.push(gap);
            println!(
                "{:<26} {steps:>5} {:<12} {:>8} {:>8} {:>9} {:>8} {gap:>7.3}",
                name,
                format!("{:?}", r.stop),
                r.settled_from.map_or("-".to_string(), |s| s.to_string()),
                r.contact_released
                    .map_or("-".to_string(), |s| s.to_string()),
                if fold_free { "yes" } else { "no" },
                if blend_ok { "yes" } else { "no" },
            );
        }
    }
    all_steps.sort_unstable();
    let median = all_steps.get(all_steps.len() / 2).copied().unwrap_or(0);
    println!(
        "steps: total {}, median {median}",
        all_steps.iter().sum::<usize>()
    );
    println!("arrive within 60 steps: {arrived} of {total}");
    println!("self-contact released to arrive: {released} of {total}");
    println!("fold-free: physmorph {free} of {total}, node-wise linear blend of the same matches {blend_free} of {total}");
    gaps.sort_by(f64::total_cmp);
    let on_b = gaps.iter().filter(|&&g| g <= END_GAP).count();
    println!(
        "end on B's whole outline (every node of B within {END_GAP} of B's RMS radius of the last state's outline): {on_b} of {total}, end gap median {:.3}, largest {:.3}",
        gaps.get(gaps.len() / 2).copied().unwrap_or(0.0),
        gaps.last().copied().unwrap_or(0.0)
    );
    Ok(())
}

/// The glyphs S, G, a, 3 and & of the font at `path`, each rasterised at 240 px onto a
/// black 320 × 320 canvas, white, and traced to `nodes` nodes as any image is.
fn glyphs(
    path: &str,
    nodes: usize,
) -> Result<Vec<(&'static str, Shape)>, Box<dyn std::error::Error>> {
    let bytes = std::fs::read(path)?;
    let font = fontdue::Font::from_bytes(bytes, fontdue::FontSettings::default())?;
    let mut out = Vec::new();
    for (name, c) in [
        ("glyph S", 'S'),
        ("glyph G", 'G'),
        ("glyph a", 'a'),
        ("glyph 3", '3'),
        ("glyph &", '&'),
    ] {
        let (metrics, coverage) = font.rasterize(c, 240.0);
        let (w, h) = (320usize, 320usize);
        let (x0, y0) = ((w - metrics.width) / 2, (h - metrics.height) / 2);
        let mut rgba = vec![0u8; 4 * w * h];
        for y in 0..metrics.height {
            for x in 0..metrics.width {
                let v = coverage[y * metrics.width + x];
                let i = 4 * ((y0 + y) * w + x0 + x);
                rgba[i..i + 3].fill(v);
            }
        }
        for px in rgba.chunks_mut(4) {
            px[3] = 255;
        }
        let params = ContourParams {
            nodes,
            ..ContourParams::default()
        };
        let traced = from_rgba(&rgba, w as u32, h as u32, &params)?;
        if !traced.shape.self_intersects() {
            out.push((name, traced.shape));
        }
    }
    Ok(out)
}
