// @ts-check
// The wasm package's promise at its boundary (issue #10): every refusal reaches JavaScript as
// an `Error` carrying the core's one-line message, "what was wrong (what to do)", and no input
// reaches a panic — which in wasm is a `WebAssembly.RuntimeError` ("unreachable") that leaves
// the module unusable. Runs the built module (web/pkg) in Node: no browser needed.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { before, test } from 'node:test';

const PKG = new URL('../../web/pkg/', import.meta.url);

/** @type {typeof import('../../web/pkg/physmorph_wasm.js')} */
let core;

before(async () => {
  core = await import(new URL('physmorph_wasm.js', PKG).href);
  await core.default({ module_or_path: readFileSync(new URL('physmorph_wasm_bg.wasm', PKG)) });
});

/**
 * Calls `f`, which must throw the core's kind of error.
 * @param {string} what @param {() => unknown} f
 */
function refused(what, f) {
  let thrown;
  try {
    f();
  } catch (e) {
    thrown = e;
  }
  assert.ok(thrown !== undefined, `${what}: accepted`);
  assert.ok(!(thrown instanceof WebAssembly.RuntimeError), `${what}: the wasm trapped: ${thrown}`);
  assert.ok(thrown instanceof Error, `${what}: threw a ${typeof thrown}, not an Error`);
  assert.match(
    thrown.message,
    /^[^\n]+ \(.+\)$/s,
    `${what}: not "what (what to do)": ${thrown.message}`,
  );
  assert.doesNotMatch(thrown.message, /\n/, `${what}: more than one line`);
}

/** Calls `f`, which may succeed or refuse, but must not trap. @param {string} what @param {() => unknown} f */
function survives(what, f) {
  try {
    f();
  } catch (e) {
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: the wasm trapped: ${e}`);
    assert.ok(e instanceof Error, `${what}: threw a ${typeof e}, not an Error`);
  }
}

/**
 * A dark disc on white, 64 × 48, as straight RGBA: what the page's worker hands the module
 * once the browser decoded an image file (the module decodes none, web/src/codec.ts).
 */
function disc() {
  const [width, height] = [64, 48];
  const rgba = new Uint8Array(4 * width * height).fill(255);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if ((x - 32) ** 2 + (y - 24) ** 2 < 15 ** 2)
        rgba.fill(20, 4 * (y * width + x), 4 * (y * width + x) + 3);
    }
  }
  return { rgba, width, height };
}
/** Traces the disc with the contour settings `params` (JSON). @param {string} params */
const traceDisc = (params) => {
  const { rgba, width, height } = disc();
  return core.contourRgba(rgba, width, height, 'disc', params);
};
const pair = () =>
  /** @type {{ a: object, b: object }} */ (JSON.parse(core.examplePair('circle-to-ellipse')));

test('shapes: unknown examples, broken images and bad contour settings are refused', () => {
  refused('unknown example', () => core.examplePair('no-such-pair'));
  // The module decodes no image file: the page has the browser decode every one.
  assert.equal('contourImage' in core, false);
  assert.equal(JSON.parse(traceDisc('{"nodes": 24}')).nodes.length, 24);
  refused('empty image', () => core.contourRgba(new Uint8Array(0), 0, 0, 'x.png', '{}'));
  refused('parameters not JSON', () => traceDisc('{nodes'));
  survives('unknown parameter', () => traceDisc('{"noodles": 3}'));
  refused('too few nodes', () => traceDisc('{"nodes": 1}'));
  refused('too many nodes', () => traceDisc('{"nodes": 1000000000}'));
  refused('no object there', () => traceDisc('{"object": {"at": [1e9, 1e9]}}'));
  refused('blank picture', () =>
    core.contourRgba(new Uint8Array(4 * 16 * 16).fill(255), 16, 16, 'blank', '{}'),
  );
  refused('RGBA of the wrong length', () =>
    core.contourRgba(new Uint8Array(10), 16, 16, 'x', '{}'),
  );
  refused('zero-size RGBA', () => core.contourRgba(new Uint8Array(0), 0, 0, 'x', '{}'));
  refused('RGBA size overflowing', () =>
    core.contourRgba(new Uint8Array(16), 0xffffffff, 0xffffffff, 'x', '{}'),
  );
  refused('colours not RGBA', () =>
    core.drawExamplePair('circle-to-ellipse', 10, 10, new Uint8Array(3)),
  );
  refused('picture of zero size', () =>
    core.drawExamplePair('circle-to-ellipse', 0, 0, new Uint8Array(8)),
  );
  refused('picture too large', () =>
    core.drawExamplePair('circle-to-ellipse', 100000, 100000, new Uint8Array(8)),
  );
});

test('modes and matching: bad shapes, parameters, indices and pairs are refused', () => {
  const { a, b } = pair();
  const [sa, sb] = [JSON.stringify(a), JSON.stringify(b)];
  refused('shape not JSON', () => new core.ModalShape('shape', '{}'));
  refused('not a shape', () => new core.ModalShape('{"format": "physmorph-shape/1"}', '{}'));
  refused(
    'two nodes',
    () => new core.ModalShape('{"format": "physmorph-shape/1", "nodes": [[0, 0], [1, 1]]}', '{}'),
  );
  refused(
    'repeated nodes',
    () =>
      new core.ModalShape(
        '{"format": "physmorph-shape/1", "nodes": [[0, 0], [0, 0], [0, 0], [0, 0]]}',
        '{}',
      ),
  );
  refused(
    'negative E',
    () => new core.ModalShape(sa, '{"material": {"name": "x", "E": -1, "nu": 0.3, "rho": 1}}'),
  );
  refused(
    'nu of 0.5',
    () => new core.ModalShape(sa, '{"material": {"name": "x", "E": 1, "nu": 0.5, "rho": 1}}'),
  );
  refused('sigma of 0', () => new core.ModalShape(sa, '{"sigma": {"factor": 0}}'));
  refused('unknown rigid modes', () => new core.ModalShape(sa, '{"rigid_modes": "loose"}'));
  const modal = new core.ModalShape(sa, '{}');
  refused('mode out of range', () => modal.view(modal.count, 0, 10, 50, 50));
  refused('mode view of zero size', () => modal.view(0, 0, 10, 0, 0));
  survives('non-finite phase and amplitude', () => modal.view(6, NaN, Infinity, 50, 50));
  refused('caption of a mode out of range', () => modal.info(modal.count, 3));
  modal.free();
  refused('unknown criterion', () => core.matchShapes(sa, sb, '{}', '{"method": "best"}'));
  refused('matching parameters not JSON', () => core.matchShapes(sa, sb, '{}', '['));
  refused('pair beyond the shape', () => core.givenMatches(Uint32Array.of(0, 0, 99, 1), 10, 10));
  refused('one pair', () => core.givenMatches(Uint32Array.of(0, 0), 10, 10));
  refused('matches without affinity', () =>
    core.affinityHeatmap(core.givenMatches(Uint32Array.of(0, 0, 1, 1), 10, 10), 40, 40),
  );
  refused('matches not JSON', () => core.affinityHeatmap('{', 40, 40));
  refused('colour bar of matches without affinity', () =>
    core.affinityLegend(core.givenMatches(Uint32Array.of(0, 0, 1, 1), 10, 10), 4),
  );
  refused('affinity of the wrong shape', () =>
    core.affinityHeatmap(
      '{"format": "physmorph-matches/1", "pairs": [[5, 5]], "affinity": [[1, 2], [3]]}',
      40,
      40,
    ),
  );
});

test('the morph: bad matches and parameters are refused; its frames and exports check their arguments', () => {
  const { a, b } = pair();
  const [sa, sb] = [JSON.stringify(a), JSON.stringify(b)];
  const go = () => true;
  refused('matches beyond the shapes', () =>
    core.morph(sa, sb, '{"format": "physmorph-matches/1", "pairs": [[0, 0], [9999, 1]]}', '{}', go),
  );
  refused('negative time step', () => core.morph(sa, sb, '', '{"dt": -1}', go));
  survives('no step allowed', () => core.morph(sa, sb, '', '{"max_steps": 0}', go));
  refused('damping of three values', () => core.morph(sa, sb, '', '{"damping": [1, 2, 3]}', go));
  refused('modes fraction above 1', () => core.morph(sa, sb, '', '{"modes_fraction": 2}', go));
  refused('unknown parameter', () => core.morph(sa, sb, '', '{"speed": 2}', go));
  refused('unknown loads', () => core.morph(sa, sb, '', '{"loads": "magnetic"}', go));
  refused('settle not a switch', () => core.morph(sa, sb, '', '{"settle": 1}', go));
  // A progress callback that throws stops the morph; it does not break the module.
  survives('throwing progress', () =>
    core.morph(sa, sb, '', '{}', () => {
      throw new Error('stop');
    }),
  );
  const run = core.morph(sa, sb, '', '{"max_steps": 4}', go);
  // The summary the page plays from says whether the settling phase was used, whether the
  // self-contact was released, and the damping.
  const summary = JSON.parse(run.summary());
  assert.ok(summary.settledFrom === null || Number.isInteger(summary.settledFrom));
  assert.ok(summary.contactReleased === null || Number.isInteger(summary.contactReleased));
  assert.equal(typeof summary.damping?.exact, 'boolean');
  assert.equal(summary.damping.ratios.length, 2);
  refused('step beyond the morph', () => run.frame(run.steps, '{}', 40, 40));
  refused('style not JSON', () => run.frame(0, 'red', 40, 40));
  refused('unknown colour mode', () => run.frame(0, '{"color": "rainbow"}', 40, 40));
  refused('frame of zero size', () => run.frame(0, '{}', 0, 0));
  refused('frame too large', () => run.frame(0, '{}', 100000, 100000));
  refused('GIF of zero size', () => run.gif('{}', 0, 0, 50));
  refused('SVG style not JSON', () => run.svg('['));
  refused('warp before the images', () => run.warp(0));
  refused('images GIF before the images', () => run.warpGifBegin(50));
  refused('GIF frame with no GIF begun', () => run.gifAdd());
  refused('GIF end with no GIF begun', () => run.gifEnd());
  refused('GIF begun with a bad style', () => run.gifBegin('{"color": 1}', 40, 40, 50));
  run.gifBegin('{}', 40, 40, 50);
  run.gifAdd();
  refused('GIF ended before its last frame', () => run.gifEnd());
  const { rgba, width, height } = disc();
  refused('images not RGBA of their size', () =>
    run.setImages(new Uint8Array(5), 4, 4, rgba, width, height),
  );
  refused('images of no pixels', () => run.setImages(rgba, 0, 0, rgba, width, height));
  run.setImages(rgba, width, height, rgba, width, height);
  assert.deepEqual([...run.warpSize()], [width, height]);
  refused('warp of a step beyond the morph', () => run.warp(999));
  const frames = run.warpGifBegin(50);
  for (let k = 0; k < frames; k++) run.gifAdd();
  refused('GIF frame past the last', () => run.gifAdd());
  assert.equal(new TextDecoder().decode(run.warpGif(50).subarray(0, 6)), 'GIF89a');
  // The module still works after all of the above.
  run.frame(run.steps - 1, '{}', 40, 40);
  assert.equal(run.pixels().length, 40 * 40 * 4);
  run.free();
});
