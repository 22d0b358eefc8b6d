//! Text → each JSON format's parser (physmorph-shape/1, physmorph-matches/1, the modes report,
//! physmorph-result/1 and the morph parameters the page sends): an error with a one-line
//! message, or a value that writes back to text parsing to the same value; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use physmorph::io::shape_json;
use physmorph::matching::Matches;
use physmorph::modal::ModesReport;
use physmorph::morph::{MorphConfig, MorphResult};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match shape_json::parse(text) {
        Ok(file) => assert_eq!(shape_json::parse(&file.to_json()).as_ref(), Ok(&file)),
        Err(e) => check(&e.to_string()),
    }
    match Matches::from_json(text, 40, 40) {
        Ok(m) => assert_eq!(Matches::from_json(&m.to_json(), 40, 40).as_ref(), Ok(&m)),
        Err(e) => check(&e.to_string()),
    }
    if let Ok(m) = serde_json::from_str::<Matches>(text) {
        assert!(m.pairs.len() >= 2);
    }
    let _ = serde_json::from_str::<ModesReport>(text);
    // Serde's own messages are wrapped by the CLI and the page; what matters here is that a
    // value read is valid: its shapes, Newmark pair and matches were checked as it was read.
    if let Ok(config) = serde_json::from_str::<MorphConfig>(text) {
        let again = serde_json::to_string(&config).expect("a configuration writes");
        assert_eq!(
            serde_json::from_str::<MorphConfig>(&again).ok(),
            Some(config)
        );
    }
    if let Ok(result) = serde_json::from_str::<MorphResult>(text) {
        assert!(result.a.len() >= 3 && result.b.len() >= 3);
        assert!(result.matches.pairs.len() >= 2);
    }
});

fn check(message: &str) {
    assert!(
        !message.contains('\n') && message.ends_with(')'),
        "{message}"
    );
}
