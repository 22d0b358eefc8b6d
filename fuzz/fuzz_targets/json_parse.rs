//! Text → each JSON format's parser: an error with a one-line message, or a value that writes
//! back to text parsing to the same value; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use physmorph::io::shape_json;
use physmorph::matching::Matches;
use physmorph::modal::ModesReport;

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
});

fn check(message: &str) {
    assert!(!message.contains('\n') && message.ends_with(')'), "{message}");
}
