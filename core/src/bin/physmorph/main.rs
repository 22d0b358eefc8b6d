//! The `physmorph` command line (contract: shared/cli.md).
//!
//! Exit status 0 on success, 1 on bad input or a failed computation, 2 on bad usage; every
//! error is one line on standard error, `error: <what was wrong> (<what to do>)`.

mod args;
mod commands;
mod failure;
mod input;
mod output;
mod pictures;
mod progress;

use args::{Cli, Command};
use clap::error::ErrorKind;
use clap::{CommandFactory, Parser};
use failure::Failure;
use std::process::ExitCode;

#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e),
    };
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {f}");
            ExitCode::from(f.code())
        }
    }
}

fn run(cli: &Cli) -> Result<(), Failure> {
    match &cli.command {
        Command::Contour(c) => commands::contour::run(c),
        Command::Modes(c) => commands::modes::run(c, cli.quiet),
        Command::Match(c) => commands::matching::run(c, cli.quiet),
        Command::Morph(c) => commands::morph::run(c, cli.quiet),
        Command::Batch(c) => commands::batch::run(c, cli.quiet),
        Command::Render(c) => commands::render::run(c, cli.quiet),
        Command::Examples(c) => commands::examples::run(c),
        Command::Params(c) => commands::params::run(c),
        Command::Bench(c) => commands::bench::run(c, cli.quiet),
    }
}

/// Prints clap's help or version as it is, and a usage error as one line ending with where
/// to look, then exits with clap's status (2 for bad usage).
fn usage_error(e: &clap::Error) -> ExitCode {
    let code = u8::try_from(e.exit_code()).unwrap_or(2);
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            // Ignore a closed pipe (`physmorph --help | head`).
            let _ = e.print();
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let commands: Vec<String> = Cli::command()
                .get_subcommands()
                .map(|c| c.get_name().to_string())
                .filter(|name| name != "help")
                .collect();
            eprintln!(
                "error: no command given (give one of {}; see `physmorph --help`)",
                commands.join(", ")
            );
        }
        _ => eprintln!("error: {}", one_line(&e.render().to_string())),
    }
    ExitCode::from(code)
}

/// clap's multi-line usage error as one line: its message with the lines that complete it
/// (the missing arguments, say), its tip, and which `--help` to read.
fn one_line(rendered: &str) -> String {
    let mut message = String::new();
    let mut details = Vec::new();
    let mut advice = Vec::new();
    let lines = rendered
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("For more information"));
    for line in lines {
        if let Some(m) = line.strip_prefix("error: ") {
            message = m.to_string();
        } else if let Some(tip) = line.strip_prefix("tip: ") {
            advice.push(tip.to_string());
        } else if let Some(usage) = line.strip_prefix("Usage: ") {
            let command: Vec<&str> = usage
                .split_whitespace()
                .take_while(|w| !w.starts_with(['[', '<', '-']))
                .collect();
            advice.push(format!("see `{} --help`", command.join(" ")));
        } else if advice.is_empty() {
            details.push(line.to_string());
        }
    }
    if !details.is_empty() {
        message = format!("{message} {}", details.join(", "));
    }
    if advice.is_empty() {
        advice.push("see `physmorph --help`".to_string());
    }
    format!("{message} ({})", advice.join("; "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn usage_errors_become_one_line() {
        let rendered = "error: unexpected argument '--nods' found\n\n  tip: a similar argument exists: '--nodes'\n\nUsage: physmorph contour --nodes <N> <IMAGE>\n\nFor more information, try '--help'.\n";
        assert_eq!(
            one_line(rendered),
            "unexpected argument '--nods' found (a similar argument exists: '--nodes'; see `physmorph contour --help`)"
        );
        let missing = "error: the following required arguments were not provided:\n  --frames <DIR>\n  --out <OUT>\n\nUsage: physmorph morph --frames <DIR> --warp [A] [B]\n\nFor more information, try '--help'.\n";
        assert_eq!(
            one_line(missing),
            "the following required arguments were not provided: --frames <DIR>, --out <OUT> (see `physmorph morph --help`)"
        );
    }
}
