//! Image bytes → decode under small limits → contour: every input gives a shape or an error
//! whose message is one line ending in advice, never a panic, a hang or a huge allocation.
#![no_main]

use libfuzzer_sys::fuzz_target;
use physmorph::contour::{self, ContourParams, Threshold};
use physmorph::io::image::{decode, DecodeLimits};

fuzz_target!(|data: &[u8]| {
    // Small limits keep each run fast; the policy checked is the same at any size.
    let limits = DecodeLimits {
        max_width: 256,
        max_height: 256,
        max_bytes: 4 << 20,
    };
    let img = match decode(data, &limits) {
        Ok(img) => img,
        Err(e) => return check(&e.to_string()),
    };
    // The last byte picks the threshold: Otsu's or a level.
    let threshold = match data.last() {
        Some(&b) if b % 2 == 1 => Threshold::Level(b),
        _ => Threshold::Otsu,
    };
    let params = ContourParams {
        nodes: 24,
        threshold,
        ..ContourParams::default()
    };
    match contour::from_image(&img, &params) {
        Ok(traced) => assert!(traced.shape.nodes.iter().all(|p| p.is_finite())),
        Err(e) => check(&e.to_string()),
    }
});

fn check(message: &str) {
    assert!(
        !message.contains('\n') && message.ends_with(')'),
        "{message}"
    );
}
