//! `physmorph params`: the parameter schema of the core (`physmorph::schema`), the one table
//! of every morph parameter's bounds that the flags, the page's panel and the embed read.

use crate::args::ParamsCommand;
use crate::failure::Failure;
use crate::output;

/// Writes the schema as JSON.
pub fn run(cmd: &ParamsCommand) -> Result<(), Failure> {
    let mut text = physmorph::schema::schema_json();
    text.push('\n');
    output::write(cmd.output.as_deref(), text.as_bytes())
}
