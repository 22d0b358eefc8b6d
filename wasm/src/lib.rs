//! Thin wasm-bindgen layer over the `physmorph` core: translates types and errors, nothing else.
