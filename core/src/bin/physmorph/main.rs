//! The `physmorph` command line (contract: shared/cli.md).

fn main() {
    println!("physmorph {}", env!("CARGO_PKG_VERSION"));
}
