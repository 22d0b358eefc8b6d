// Times physmorph's whole morph pipeline compiled to WebAssembly
// (core/examples/wasm_morph_bench.rs) in node.
//
// Usage: node scripts/bench_morph_wasm.mjs [WASM] [NODES...]
// WASM defaults to target/wasm32-unknown-unknown/release/examples/wasm_morph_bench.wasm,
// NODES to 60 200 1000. Prints the median, min and max of a few runs per node count.
import { readFile } from "node:fs/promises";
import { performance } from "node:perf_hooks";

const args = process.argv.slice(2);
const wasmPath = args[0] && args[0].endsWith(".wasm")
  ? args.shift()
  : new URL("../target/wasm32-unknown-unknown/release/examples/wasm_morph_bench.wasm", import.meta.url);
const counts = args.length ? args.map(Number) : [60, 200, 1000];

const { instance } = await WebAssembly.instantiate(await readFile(wasmPath), {});
const { prepare, run } = instance.exports;

console.log(`node ${process.version}, ${wasmPath}`);
console.log("nodes  median_s  min_s   max_s   repeats  steps");
for (const m of counts) {
  if (prepare(m) === 0) {
    console.log(`${m}: pair could not be made`);
    continue;
  }
  const repeats = m >= 1000 ? 3 : m >= 200 ? 7 : 21;
  const times = [];
  let steps = NaN;
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    steps = run();
    times.push((performance.now() - t0) / 1000);
    if (!Number.isFinite(steps)) throw new Error(`morph failed at ${m} nodes`);
  }
  times.sort((a, b) => a - b);
  const f = (x) => x.toFixed(4).padStart(8);
  console.log(`${String(m).padStart(5)} ${f(times[repeats >> 1])} ${f(times[0])} ${f(times[repeats - 1])}   ${String(repeats).padStart(4)}  ${steps}`);
}
