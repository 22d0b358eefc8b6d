//! Measures how morphs of synthetic pairs end under a configuration: the figures behind the
//! defaults of `MorphConfig` and the material rule (fem/material.rs).
//!
//! ```text
//! cargo run --release -p physmorph --example morph_survey -- [pairs=N] [nodes=M]
//!     [severity=mild|moderate] [matches=truth|modal] [seed=S] [CONFIG_FIELD=JSON_VALUE ...]
//! ```
//!
//! Every other `key=value` is a `MorphConfig` field given as JSON (`k=2`, `rigid="remove"`,
//! `material="steel"` for a preset). Prints one line per stop reason and the distribution of
//! the number of steps of the morphs that reached the approach criterion.

use physmorph::fem::Material;
use physmorph::matching::Matches;
use physmorph::morph::{morph, MorphConfig};
use physmorph::synth::{pairs, PairSpec, Severity};
use serde_json::{Map, Value};
use std::collections::BTreeMap;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut count = 21;
    let mut nodes = 60;
    let mut seed = 1;
    let mut severity = Severity::Mild;
    let mut truth = true;
    let mut fields = Map::new();
    for arg in std::env::args().skip(1) {
        let (key, value) = arg.split_once('=').ok_or("arguments are key=value")?;
        match key {
            "pairs" => count = value.parse()?,
            "nodes" => nodes = value.parse()?,
            "seed" => seed = value.parse()?,
            "severity" => severity = serde_json::from_value(Value::String(value.into()))?,
            "matches" => truth = value == "truth",
            "material" => {
                let m = Material::preset(value.trim_matches('"'))?;
                fields.insert(key.into(), serde_json::to_value(m)?);
            }
            _ => {
                fields.insert(key.into(), serde_json::from_str(value)?);
            }
        }
    }
    let config: MorphConfig = serde_json::from_value(Value::Object(fields))?;
    let spec = PairSpec {
        nodes_a: nodes,
        nodes_b: nodes,
        severity,
    };
    let mut stops: BTreeMap<String, usize> = BTreeMap::new();
    let mut reached = Vec::new();
    for p in pairs(count, seed, &spec) {
        let given = if truth {
            Some(Matches::given(p.one_to_one_truth(), p.a.len(), p.b.len())?)
        } else {
            None
        };
        match morph(&p.a, &p.b, given.as_ref(), &config) {
            Ok(r) => {
                let stop = serde_json::to_value(r.stop)?
                    .as_str()
                    .unwrap_or("?")
                    .to_string();
                let last = r.steps.last().map(|s| s.mean_distance).unwrap_or(f64::NAN);
                let first = r.steps[0].mean_distance;
                println!(
                    "{:>10} after {:>3} steps, mean distance {:7.2} -> {:7.2} px",
                    stop,
                    r.steps.len() - 1,
                    first,
                    last
                );
                if stop == "approach" {
                    reached.push(r.steps.len() - 1);
                }
                *stops.entry(stop).or_default() += 1;
            }
            Err(e) => {
                println!("     error {e}");
                *stops.entry("error".into()).or_default() += 1;
            }
        }
    }
    reached.sort_unstable();
    println!("stops: {stops:?}");
    if !reached.is_empty() {
        println!(
            "approach on {}/{count}: steps min {} median {} max {}",
            reached.len(),
            reached[0],
            reached[reached.len() / 2],
            reached[reached.len() - 1]
        );
    }
    Ok(())
}
