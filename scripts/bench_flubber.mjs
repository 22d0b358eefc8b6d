// Scores the npm package flubber (interpolate(a, b)) on the pairs that
// core/examples/inbetween_quality.rs wrote, with the measures of core/src/quality.rs, and
// prints the one table of physmorph's rigid modes, the linear blend and flubber.
//
// Usage (dev-only, not part of make test):
//   cargo run --release -p physmorph --example inbetween_quality
//   (cd scripts && npm ci) && node scripts/bench_flubber.mjs [target/inbetween_quality.json]
//
// flubber resamples both rings to one point count and picks the start point that brings them
// closest, then blends point by point; its states at t = 0, 1/20, ..., 1 form the trajectory,
// progress t, the ends being its t = 0 and t = 1 rings (A and B with points added on long
// edges). Measures as quality.rs: area at t = 1/2 against the mean end area; a fold when both
// ends are simple and some in-between crosses itself; worst edge-length excess beyond the
// range of the edge's end lengths.
import { readFile } from "node:fs/promises";
import flubber from "flubber";

const path = process.argv[2] ?? new URL("../target/inbetween_quality.json", import.meta.url);
const bench = JSON.parse(await readFile(path, "utf8"));
const STATES = 20;

const area = (p) => {
  let s = 0;
  for (let i = 0; i < p.length; i++) {
    const [x0, y0] = p[i];
    const [x1, y1] = p[(i + 1) % p.length];
    s += x0 * y1 - x1 * y0;
  }
  return Math.abs(s / 2);
};

// The proper-crossing test of geometry.rs on every pair of non-adjacent edges of a ring.
const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
const segmentsCross = (a, b, c, d) =>
  cross(a, b, c) * cross(a, b, d) < 0 && cross(c, d, a) * cross(c, d, b) < 0;
const selfIntersects = (p) => {
  const m = p.length;
  for (let i = 0; i < m; i++) {
    for (let j = i + 2; j < m; j++) {
      if (i === 0 && j === m - 1) continue;
      if (segmentsCross(p[i], p[(i + 1) % m], p[j], p[(j + 1) % m])) return true;
    }
  }
  return false;
};

const edges = (p) => p.map((q, i) => Math.hypot(p[(i + 1) % p.length][0] - q[0], p[(i + 1) % p.length][1] - q[1]));
const excess = (l, lo, hi) => (l > hi ? l / hi - 1 : l < lo ? lo / l - 1 : 0);

function flubberQuality(a, b) {
  const at = flubber.interpolate(a, b, { string: false });
  const states = Array.from({ length: STATES + 1 }, (_, n) => at(n / STATES));
  const [first, last] = [states[0], states[STATES]];
  const endsSimple = !selfIntersects(first) && !selfIntersects(last);
  const inner = states.slice(1, STATES);
  const fold = inner.findIndex(selfIntersects);
  const [e0, e1] = [edges(first), edges(last)];
  let worst = 0;
  for (const s of inner) {
    edges(s).forEach((l, i) => {
      worst = Math.max(worst, excess(l, Math.min(e0[i], e1[i]), Math.max(e0[i], e1[i])));
    });
  }
  return {
    ends_simple: endsSimple,
    first_self_intersection: fold < 0 ? null : fold + 1,
    halfway_area_ratio: area(at(0.5)) / (0.5 * (area(first) + area(last))),
    edge_distortion_max: worst,
  };
}

for (const row of bench.pairs) row.quality.push(flubberQuality(row.a, row.b));
const methods = [...bench.methods, "flubber"];

const perAngle = bench.pairs.filter((r) => r.angle_deg === 0).length;
console.log(
  `half-way area / mean end area (min–max), pairs folding (simple ends, an in-between crossing itself), worst edge-length distortion; ${perAngle} pairs per |angle|`,
);
console.log(["angle", ...methods.map((m) => m.padStart(14 + m.length / 2).padEnd(27))].join(" | "));
const angles = [...new Set(bench.pairs.map((r) => Math.abs(r.angle_deg)))].sort((x, y) => x - y);
for (const angle of angles) {
  const group = bench.pairs.filter((r) => Math.abs(r.angle_deg) === angle);
  const cells = methods.map((_, k) => {
    const q = group.map((r) => r.quality[k]);
    const ratios = q.map((x) => x.halfway_area_ratio);
    const folds = q.filter((x) => x.ends_simple && x.first_self_intersection !== null).length;
    const edge = Math.max(...q.map((x) => x.edge_distortion_max));
    return `${Math.min(...ratios).toFixed(3)}–${Math.max(...ratios).toFixed(3)} ${String(folds).padStart(2)} fold ${edge.toFixed(2).padStart(5)}`;
  });
  console.log([`${String(angle).padStart(4)}°`, ...cells].join(" | "));
}
