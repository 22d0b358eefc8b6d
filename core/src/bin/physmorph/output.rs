//! Where results go: the file of `-o`, or standard output (shared/cli.md).

use crate::failure::Failure;
use std::io::{ErrorKind, Write};
use std::path::Path;

/// Writes `bytes` to `path`, or to standard output when `path` is `None` or `-`.
///
/// A closed standard output (`physmorph ... | head`) is not an error: the reader has what it
/// wanted.
pub fn write(path: Option<&Path>, bytes: &[u8]) -> Result<(), Failure> {
    match path {
        Some(p) if p != Path::new("-") => write_file(p, bytes),
        _ => {
            let mut out = std::io::stdout().lock();
            match out.write_all(bytes).and_then(|()| out.flush()) {
                Err(e) if e.kind() != ErrorKind::BrokenPipe => {
                    Err(Failure::write(Path::new("<standard output>"), &e))
                }
                _ => Ok(()),
            }
        }
    }
}

/// Writes a whole file, naming it in the error.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    std::fs::write(path, bytes).map_err(|e| Failure::write(path, &e))
}
