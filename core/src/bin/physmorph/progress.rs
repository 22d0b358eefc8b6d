//! The progress bar on standard error (indicatif): shown only when standard error is a
//! terminal and `--quiet` was not given, so pipes, files and CI logs stay clean.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::time::Duration;

/// A progress bar, or nothing when it must stay silent.
pub struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    /// Whether a bar may be drawn at all.
    fn visible(quiet: bool) -> bool {
        !quiet && std::io::stderr().is_terminal()
    }

    /// A bar counting `len` units of work (`unit`: "steps", "pairs", ...).
    pub fn bar(len: u64, unit: &str, quiet: bool) -> Progress {
        let bar = Progress::visible(quiet).then(|| {
            let style = ProgressStyle::with_template(&format!(
                "{{spinner}} {{msg}} [{{bar:30}}] {{pos}}/{{len}} {unit} ({{elapsed}})"
            ))
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> ");
            let b = ProgressBar::new(len).with_style(style);
            b.enable_steady_tick(Duration::from_millis(120));
            b
        });
        Progress { bar }
    }

    /// No bar at all.
    pub fn hidden() -> Progress {
        Progress { bar: None }
    }

    /// A spinner for work of unknown length, saying what is being done.
    pub fn spinner(message: &str, quiet: bool) -> Progress {
        let bar = Progress::visible(quiet).then(|| {
            let b = ProgressBar::new_spinner().with_message(message.to_string());
            b.enable_steady_tick(Duration::from_millis(120));
            b
        });
        Progress { bar }
    }

    /// Says what is being done now.
    pub fn message(&self, message: impl Into<String>) {
        if let Some(b) = &self.bar {
            b.set_message(message.into());
        }
    }

    /// Moves to `pos` units done.
    pub fn set(&self, pos: u64) {
        if let Some(b) = &self.bar {
            b.set_position(pos);
        }
    }

    /// One more unit done.
    pub fn inc(&self) {
        if let Some(b) = &self.bar {
            b.inc(1);
        }
    }

    /// Prints a line on standard output, the bar cleared meanwhile so they do not mix. A
    /// closed standard output is ignored: the work goes on and its files are written.
    pub fn println(&self, line: &str) {
        let print = || {
            let _ = writeln!(std::io::stdout().lock(), "{line}");
        };
        match &self.bar {
            Some(b) => b.suspend(print),
            None => print(),
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
