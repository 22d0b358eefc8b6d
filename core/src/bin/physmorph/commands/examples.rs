//! `physmorph examples [NAME]`: the built-in pairs, usable anywhere a shape goes as
//! `example:NAME:a` and `example:NAME:b`.

use crate::args::ExamplesCommand;
use crate::failure::Failure;
use crate::{input, output};
use physmorph::examples;
use physmorph::io::shape_json::ShapeFile;

/// Lists the pairs, or writes one shape of a pair as a physmorph-shape/1 file.
pub fn run(cmd: &ExamplesCommand) -> Result<(), Failure> {
    let Some(name) = &cmd.name else {
        let pairs = examples::pairs();
        let width = pairs.iter().map(|p| p.name.len()).max().unwrap_or(0);
        let mut text = String::new();
        for p in &pairs {
            text.push_str(&format!(
                "{:width$}  {:>2} -> {:>2} nodes  {}\n",
                p.name,
                p.a.len(),
                p.b.len(),
                p.description
            ));
        }
        text.push_str("\nUse them as example:NAME:a and example:NAME:b wherever a shape goes.\n");
        return output::write(None, text.as_bytes());
    };
    let pair = input::pair(name)?;
    let shape = if cmd.side == "b" { pair.b } else { pair.a };
    let mut text = ShapeFile::new(shape, None).to_json();
    text.push('\n');
    output::write(cmd.output.as_deref(), text.as_bytes())
}
