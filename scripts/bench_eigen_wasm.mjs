// Times physmorph's modal solve compiled to WebAssembly (core/examples/wasm_bench.rs) in node.
//
// Usage: node scripts/bench_eigen_wasm.mjs [WASM] [NODES...]
// WASM defaults to target/wasm32-unknown-unknown/release/examples/wasm_bench.wasm, NODES to
// 200 500 1000 (orders 400, 1000, 2000). Prints the median, min and max of a few solves per
// order.
import { readFile } from "node:fs/promises";
import { performance } from "node:perf_hooks";

const args = process.argv.slice(2);
const wasmPath = args[0] && args[0].endsWith(".wasm")
  ? args.shift()
  : new URL("../target/wasm32-unknown-unknown/release/examples/wasm_bench.wasm", import.meta.url);
const counts = args.length ? args.map(Number) : [200, 500, 1000];

const { instance } = await WebAssembly.instantiate(await readFile(wasmPath), {});
const { prepare, solve } = instance.exports;

console.log(`node ${process.version}, ${wasmPath}`);
console.log("order  median_s  min_s   max_s   repeats");
for (const m of counts) {
  const order = prepare(m);
  if (order === 0) {
    console.log(`${2 * m}: model could not be built`);
    continue;
  }
  const repeats = order >= 2000 ? 3 : 5;
  const times = [];
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    const check = solve();
    times.push((performance.now() - t0) / 1000);
    if (!Number.isFinite(check)) throw new Error(`solve failed at order ${order}`);
  }
  times.sort((a, b) => a - b);
  const f = (x) => x.toFixed(3).padStart(7);
  console.log(`${String(order).padStart(5)} ${f(times[repeats >> 1])} ${f(times[0])} ${f(times[repeats - 1])}   ${repeats}`);
}
