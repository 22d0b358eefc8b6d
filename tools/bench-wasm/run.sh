#!/usr/bin/env bash
# Builds the wasm benchmark twice (baseline wasm32, and with the SIMD128 extension that every
# current browser runs) and prints the per-frame timings measured under Node.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here"
for flavour in baseline simd128; do
  flags=""
  [ "$flavour" = simd128 ] && flags="-C target-feature=+simd128"
  RUSTFLAGS="$flags" cargo build --quiet --release --target wasm32-unknown-unknown \
    --target-dir "$here/target/$flavour"
  wasm-bindgen --target nodejs --out-dir "$here/target/$flavour/pkg" \
    "$here/target/$flavour/wasm32-unknown-unknown/release/physmorph_bench_wasm.wasm"
  echo "== wasm ($flavour), node $(node --version)"
  node -e "console.log(require('$here/target/$flavour/pkg/physmorph_bench_wasm.js').run())"
done
