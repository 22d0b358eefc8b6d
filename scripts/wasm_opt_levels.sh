#!/usr/bin/env bash
# The page's wasm at rustc's opt-levels 3, s and z: its size after wasm-bindgen and wasm-opt -O
# as the page ships it (gzip -9), and the speed of the whole morph pipeline compiled the same
# way (core/examples/wasm_morph_bench.rs, timed in node by scripts/bench_morph_wasm.mjs).
# Issue #23's size goal (600 kB) against its speed goal: raw output in
# docs/bench/wasm_opt_levels.txt.
#
# Usage: scripts/wasm_opt_levels.sh [NODES...]   (default 60 200 1000; needs `make wasm-tools`)
# Each level builds into target/opt-levels/LEVEL, so a rerun rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/web/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
nodes=("$@")
[[ ${#nodes[@]} -gt 0 ]] || nodes=(60 200 1000)

# The Rust sources measured: the commit, and whether they differ from it.
rust=(core wasm Cargo.toml Cargo.lock .cargo)
git diff --quiet HEAD -- "${rust[@]}" && state="" || state=" with uncommitted Rust changes"
echo "commit $(git rev-parse --short HEAD)$state, $(rustc --version), node $(node --version)"
for level in 3 s z; do
  [[ $level == 3 ]] && value=3 || value="\"$level\""
  target="target/opt-levels/$level"
  config=(--config "profile.wasm-release.opt-level=$value")
  CARGO_TARGET_DIR=$target cargo build -q -p physmorph-wasm --lib \
    --target wasm32-unknown-unknown --profile wasm-release "${config[@]}"
  wasm-bindgen --target web --out-dir "$target/pkg" \
    "$target/wasm32-unknown-unknown/wasm-release/physmorph_wasm.wasm"
  wasm-opt -O "$target/pkg/physmorph_wasm_bg.wasm" -o "$target/pkg/shipped.wasm"
  raw=$(stat -c %s "$target/pkg/shipped.wasm")
  gz=$(gzip -9 -c "$target/pkg/shipped.wasm" | wc -c)
  echo
  echo "opt-level $level: page wasm $raw bytes, $gz gzipped"
  CARGO_TARGET_DIR=$target cargo build -q -p physmorph --no-default-features \
    --target wasm32-unknown-unknown --example wasm_morph_bench --profile wasm-release \
    "${config[@]}"
  node scripts/bench_morph_wasm.mjs \
    "$target/wasm32-unknown-unknown/wasm-release/examples/wasm_morph_bench.wasm" "${nodes[@]}"
done
