//! The progress bar on standard error (indicatif): shown only when standard error is a
//! terminal and `--quiet` was not given, so pipes, files and CI logs stay clean.

use indicatif::ProgressBar;
use std::io::IsTerminal;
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

    /// A spinner for work of unknown length, saying what is being done.
    pub fn spinner(message: &str, quiet: bool) -> Progress {
        let bar = Progress::visible(quiet).then(|| {
            let b = ProgressBar::new_spinner().with_message(message.to_string());
            b.enable_steady_tick(Duration::from_millis(120));
            b
        });
        Progress { bar }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
