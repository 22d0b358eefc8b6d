/**
 * The benchmark page: times the wasm core on this thread (the page freezes while it runs,
 * which only a benchmark may do) and prints one line per measurement, then the whole table
 * as JSON in `#out[data-json]`.
 */

import init, * as core from '../pkg/physmorph_wasm.js';
import wasmUrl from '../pkg/physmorph_wasm_bg.wasm?url';

const out = document.querySelector('#out') as HTMLPreElement;
const main = document.querySelector('main') as HTMLElement;
const lines: string[] = [];
const rows: { what: string; nodes: number; ms: number }[] = [];
/** Timed runs of the page's Run with the shapes loaded, at every size: a Run is well under a
 * second even at 1000 nodes, and one sample on these shared machines moved by a third from
 * run to run. */
const LOADED_RUNS = 5;
/** The traced pair at each node count, for timing the native CLI on the very same shapes. */
const shapes: { nodes: number; a: string; b: string }[] = [];

function print(what: string, nodes: number, ms: number): void {
  rows.push({ what, nodes, ms });
  lines.push(
    `${what.padEnd(27)} ${String(nodes).padStart(5)} nodes  ${ms.toFixed(1).padStart(9)} ms`,
  );
  out.textContent = lines.join('\n');
}

/** An ellipse or a five-petal flower drawn filled on a canvas: its RGBA. */
function picture(kind: 'ellipse' | 'flower', side: number): { rgba: Uint8Array } {
  const canvas = new OffscreenCanvas(side, side);
  const c = canvas.getContext('2d') as OffscreenCanvasRenderingContext2D;
  c.fillStyle = '#fff';
  c.fillRect(0, 0, side, side);
  c.fillStyle = '#000';
  c.beginPath();
  for (let i = 0; i <= 720; i++) {
    const t = (i / 720) * 2 * Math.PI;
    const r = kind === 'ellipse' ? 1 : 1 + 0.25 * Math.cos(5 * t);
    const [x, y] =
      kind === 'ellipse'
        ? [0.4 * Math.cos(t), 0.25 * Math.sin(t)]
        : [0.3 * r * Math.cos(t), 0.3 * r * Math.sin(t)];
    c.lineTo(side * (0.5 + x), side * (0.5 + y));
  }
  c.fill();
  const data = c.getImageData(0, 0, side, side).data;
  return { rgba: new Uint8Array(data.buffer, data.byteOffset, data.length) };
}

function time<T>(f: () => T): [T, number] {
  const t0 = performance.now();
  const r = f();
  return [r, performance.now() - t0];
}

/** The median time of `runs` calls of `f`, ms (a frame is short: one call is noise). */
function median(f: () => void, runs = 5): number {
  const ms = Array.from({ length: runs }, () => time(f)[1]).sort((x, y) => x - y);
  return ms[Math.floor(runs / 2)] ?? NaN;
}

/** The frame the figure is for: 800 × 600, as a large embed would show. */
const FRAME = { width: 800, height: 600 } as const;

async function run(): Promise<void> {
  await init({ module_or_path: wasmUrl });
  const asked = new URLSearchParams(location.search).get('nodes');
  const counts = (asked ?? '60,200,1000')
    .split(',')
    .map(Number)
    .filter((n) => Number.isInteger(n) && n >= 3);
  // The warped frame is of the images' size; 512 px still spaces 1000 nodes by more than the
  // contour's minimum 0.5 px.
  const side = 512;
  const [ea, fb] = [picture('ellipse', side), picture('flower', side)];
  const trace = (nodes: number) => {
    const params = JSON.stringify({ nodes });
    return {
      a: core.contourRgba(ea.rgba, side, side, 'ellipse', params),
      b: core.contourRgba(fb.rgba, side, side, 'flower', params),
    };
  };
  // The module keeps each shape's model and modes (issue #23): a morph of shapes met before
  // solves nothing. The cold figures move both shapes by another whole pixel each run, the
  // same work on other nodes, so that every run solves them as a first Run would.
  let shift = 0;
  const moved = (json: string) => {
    const shape = JSON.parse(json) as { nodes: [number, number][] };
    return JSON.stringify({ ...shape, nodes: shape.nodes.map(([x, y]) => [x + shift, y]) });
  };
  const cold = (a: string, b: string) => {
    shift += 1;
    return core.morph(moved(a), moved(b), '', '{}', () => true);
  };
  const wholeMorph = (nodes: number) =>
    time(() => {
      const { a, b } = trace(nodes);
      return cold(a, b);
    });
  const medianOf = (times: number[]) =>
    times.sort((x, y) => x - y)[Math.floor(times.length / 2)] ?? NaN;
  // Chromium first runs wasm in its baseline compiler and moves hot functions to the
  // optimising one as they run: a first, unmeasured morph lets the figures be those a
  // visitor's second and later morphs see (the first at 60 nodes took 10× longer).
  wholeMorph(60)[0].free();
  for (const nodes of counts) {
    // The median of a few morphs (one at 1000 nodes and more, which take seconds).
    const runs = nodes >= 1000 ? 1 : 5;
    const times: number[] = [];
    let [morph, ms] = wholeMorph(nodes);
    times.push(ms);
    for (let r = 1; r < runs; r++) {
      morph.free();
      [morph, ms] = wholeMorph(nodes);
      times.push(ms);
    }
    print('whole morph, cold', nodes, medianOf(times));
    // What `physmorph morph A.json B.json` does, on the traced shapes: matching and dynamics,
    // both shapes solved.
    const pair = trace(nodes);
    shapes.push({ nodes, ...pair });
    const given: number[] = [];
    for (let r = 0; r < runs; r++) {
      const [m, ms] = time(() => cold(pair.a, pair.b));
      m.free();
      given.push(ms);
    }
    print('morph of the shapes, cold', nodes, medianOf(given));
    // The page's Run once both shapes are loaded: loading matched them (solving both), and
    // Run morphs with those matches.
    const matches = core.matchShapes(pair.a, pair.b, '{}', '{}');
    const loaded: number[] = [];
    for (let r = 0; r < LOADED_RUNS; r++) {
      const [m, ms] = time(() => core.morph(pair.a, pair.b, matches, '{}', () => true));
      m.free();
      loaded.push(ms);
    }
    print('Run, shapes loaded', nodes, medianOf(loaded));
    const last = morph.steps - 1;
    const { width, height } = FRAME;
    morph.frame(0, '{}', width, height);
    print(
      `one frame (${width}×${height})`,
      nodes,
      median(() => morph.frame(last, '{}', width, height)),
    );
    const warped = `one warped frame (${side}×${side})`;
    try {
      morph.setImages(ea.rgba, side, side, fb.rgba, side, side);
      morph.warp(0);
      print(
        warped,
        nodes,
        median(() => morph.warp(last)),
      );
    } catch (thrown) {
      // Said, not fatal: the other figures stand.
      lines.push(
        `${warped.padEnd(27)} ${String(nodes).padStart(5)} nodes  not measured: ${
          thrown instanceof Error ? thrown.message : String(thrown)
        }`,
      );
      out.textContent = lines.join('\n');
    }
    morph.free();
  }
  out.dataset['json'] = JSON.stringify({ format: 'physmorph-bench-web/1', runs: rows, shapes });
  main.dataset['state'] = 'ready';
}

run().catch((thrown: unknown) => {
  out.textContent = `error: ${thrown instanceof Error ? thrown.message : String(thrown)}`;
  main.dataset['state'] = 'error';
});
