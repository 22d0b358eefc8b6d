// Times the colour pick (flood fill, graph-cut refinement, trace; core/src/contour/pick.rs) in
// the page's own wasm (web/pkg, `make wasm`) in node, on a generated 512 × 512 photo-like
// picture: a striped orange blob of radius ~170 px on a noisy, unevenly lit ground, its edge
// blended over 3 px. One click at tolerance 25, blur 1.5, 60 nodes, as the page's tolerance
// slider re-picks.
//
// Usage: node scripts/bench_pick_wasm.mjs
import { readFileSync } from 'node:fs';
const pkg = new URL('../web/pkg/', import.meta.url).pathname;
const m = await import(pkg + 'physmorph_wasm.js');
m.initSync({ module: readFileSync(pkg + 'physmorph_wasm_bg.wasm') });
// A photo-like 512 x 512 picture: a striped orange blob (radius 170) on a noisy, unevenly lit
// green-grey ground, its edge blended over 3 px.
const W = 512,
  H = 512;
let s = 12345;
const rnd = () => (s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32 - 0.5;
const rgba = new Uint8ClampedArray(W * H * 4);
for (let y = 0; y < H; y++)
  for (let x = 0; x < W; x++) {
    const dx = x - 256,
      dy = y - 250,
      a = Math.atan2(dy, dx);
    const r = 170 * (1 + 0.1 * Math.cos(3 * a) + 0.05 * Math.sin(5 * a));
    const d = Math.hypot(dx, dy) - r;
    const t = Math.min(1, Math.max(0, (d + 1.5) / 3));
    const stripes = 18 * Math.sin((x + 0.6 * y) / 3);
    const fg = [205 + stripes, 120 + stripes, 55 + stripes];
    const light = 20 * Math.sin(x / 90) * Math.cos(y / 70);
    const bg = [110 + light, 140 + light, 100 + light];
    for (let k = 0; k < 3; k++) rgba[(y * W + x) * 4 + k] = fg[k] * (1 - t) + bg[k] * t + 8 * rnd();
    rgba[(y * W + x) * 4 + 3] = 255;
  }
const params = JSON.stringify({ nodes: 60, blur: 1.5, pick: { at: [250, 240], tolerance: 25 } });
const times = [];
let out;
for (let i = 0; i < 7; i++) {
  const t0 = performance.now();
  out = m.contourRgba(rgba, W, H, 'photo-like', params);
  times.push(performance.now() - t0);
}
times.sort((p, q) => p - q);
console.log(
  `wasm (node ${process.version}): contourRgba of a 512 x 512 photo-like picture, colour pick at tolerance 25, blur 1.5, 60 nodes: median ${times[3].toFixed(1)} ms, min ${times[0].toFixed(1)} ms, max ${times[6].toFixed(1)} ms (7 runs); ${JSON.parse(out).nodes.length} nodes`,
);
