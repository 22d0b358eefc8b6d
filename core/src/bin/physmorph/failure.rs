//! The one error type of the binary: a line of text, `<what was wrong> (<what to do>)`, that
//! `main` prints after `error: ` before exiting with status 1 (shared/cli.md).

use std::fmt;
use std::path::Path;

/// Why a command failed: bad input or a failed computation (exit status 1).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure(String);

impl Failure {
    /// A failure described by one line, which should end with what to do in parentheses.
    pub fn new(message: impl Into<String>) -> Failure {
        Failure(message.into().replace('\n', " "))
    }

    /// A failure about one input or output, its name first: `a.png: <message>`.
    pub fn about(name: impl fmt::Display, message: impl fmt::Display) -> Failure {
        Failure::new(format!("{name}: {message}"))
    }

    /// A file that could not be read.
    pub fn read(path: &Path, err: &std::io::Error) -> Failure {
        Failure::new(format!(
            "cannot read '{}': {} (check the path and its permissions)",
            path.display(),
            io_reason(err)
        ))
    }

    /// A file or folder that could not be written.
    pub fn write(path: &Path, err: &std::io::Error) -> Failure {
        Failure::new(format!(
            "cannot write '{}': {} (check that its folder exists and is writable)",
            path.display(),
            io_reason(err)
        ))
    }
}

/// The system's description of an I/O error without Rust's "(os error N)" suffix, which would
/// be confused with our own parenthesised advice.
fn io_reason(err: &std::io::Error) -> String {
    let text = err.to_string();
    match text.find(" (os error") {
        Some(k) => text[..k].to_string(),
        None => text,
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<physmorph::Error> for Failure {
    fn from(e: physmorph::Error) -> Failure {
        Failure::new(e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_one_line_and_name_the_file() {
        let err = std::io::Error::from_raw_os_error(2);
        let f = Failure::write(Path::new("out/x.json"), &err);
        let text = f.to_string();
        assert!(text.starts_with("cannot write 'out/x.json': "), "{text}");
        assert!(!text.contains("os error"), "{text}");
        assert!(text.ends_with("writable)"), "{text}");
        assert_eq!(Failure::new("a\nb").to_string(), "a b");
    }
}
