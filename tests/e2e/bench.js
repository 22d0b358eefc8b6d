// @ts-check
// The web benchmark (not part of `make test`): serves the built page, runs bench.html in
// headless Chromium and prints its wasm timings, then the native CLI's on the same traced
// shapes and the ratio (issue #23), then the shipped size gzipped. `make bench-web`;
// NODES=60,200 picks the node counts, PHYSMORPH the CLI (default target/release/physmorph).

import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from './serve.js';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const NODES = process.env.NODES || '60,200,1000';
const SIZE = fileURLToPath(new URL('../../web/scripts/size.js', import.meta.url));
const CLI =
  process.env.PHYSMORPH ||
  fileURLToPath(new URL('../../target/release/physmorph', import.meta.url));
/** Issue #23: the page's morph within 2.5× of the native CLI's on the same pair. */
const RATIO_GOAL = 2.5;

const server = await startServer();
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-gpu',
    '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
  ],
});
let failed = false;
try {
  const page = await browser.newPage();
  await page.goto(`${server.url}bench.html?nodes=${encodeURIComponent(NODES)}`);
  await page.waitForSelector('main[data-state="ready"], main[data-state="error"]', {
    timeout: 30 * 60_000,
  });
  failed = (await page.getAttribute('main', 'data-state')) !== 'ready';
  console.log(`wasm in ${browser.version()}:`);
  console.log((await page.textContent('#out')) ?? '');
  if (!failed) {
    const json = JSON.parse((await page.getAttribute('#out', 'data-json')) ?? '{}');
    console.log(versusCli(json));
  }
  console.log(await playback(await browser.newPage()));
} finally {
  await browser.close();
  await server.stop();
}
console.log('\nshipped size (web/dist):');
const size = spawnSync(process.execPath, [SIZE], { stdio: 'inherit' });
process.exitCode = failed ? 1 : (size.status ?? 1);

/**
 * Plays a 512 × 512 image morph on the page at 30 steps/s for three passes and counts the steps
 * it passed over without painting them (issue #21's playback goal): a white disc on black into
 * a white rounded square, both drawn by the browser.
 * @param {import('playwright-core').Page} page
 */
async function playback(page) {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(server.url);
  await page.waitForSelector('main[data-state="ready"]', { timeout: 60_000 });
  const png = (/** @type {boolean} */ disc) =>
    page.evaluate(async (round) => {
      const canvas = new OffscreenCanvas(512, 512);
      const c = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d'));
      c.fillStyle = '#000';
      c.fillRect(0, 0, 512, 512);
      c.fillStyle = '#fff';
      c.beginPath();
      if (round) c.arc(256, 256, 150, 0, 2 * Math.PI);
      else c.roundRect(116, 136, 280, 240, 40);
      c.fill();
      const bytes = new Uint8Array(await (await canvas.convertToBlob()).arrayBuffer());
      return [...bytes];
    }, disc);
  for (const [side, disc] of /** @type {const} */ ([
    ['a', true],
    ['b', false],
  ])) {
    await page.setInputFiles(`#file-${side}`, {
      name: `${side}.png`,
      mimeType: 'image/png',
      buffer: Buffer.from(await png(disc)),
    });
    await page.waitForFunction(
      (s) =>
        /** @type {HTMLSelectElement} */ (document.querySelector(`#example-${s}`)).value === '',
      side,
    );
  }
  await page.selectOption('#speed', '30');
  await page.uncheck('#live');
  await page.click('#run');
  await page.waitForSelector('#warp[data-kept]', { timeout: 120_000 });
  const steps = Number(await page.getAttribute('#scrub', 'max')) + 1;
  const kept = Number(await page.getAttribute('#warp', 'data-kept'));
  // The run plays by itself once its frames are warped: three passes from the start.
  if ((await page.textContent('#play')) === 'Pause') await page.click('#play');
  await page.fill('#scrub', '0');
  await page.dispatchEvent('#scrub', 'input');
  await page.click('#play');
  await page.waitForTimeout((3000 * steps) / 30);
  await page.click('#play');
  const dropped = Number(await page.getAttribute('#view', 'data-dropped'));
  return (
    `\nimage-morph playback (512×512, ${steps} steps at 30 steps/s, ${kept} frames kept): ` +
    `${dropped} of about ${3 * steps} steps dropped in three passes`
  );
}

/**
 * Times `physmorph morph A.json B.json -q -o OUT` on the very shapes the page traced, as many
 * runs as the page made (median), and prints the page's cold morph of those shapes (both
 * solved) and its Run once they are loaded (matched at loading) against it.
 * @param {{ runs: { what: string, nodes: number, ms: number }[],
 *   shapes: { nodes: number, a: string, b: string }[] }} json
 */
function versusCli(json) {
  const dir = mkdtempSync(join(tmpdir(), 'physmorph-bench-'));
  const lines = [
    `\npage against the native CLI on the same shapes (${CLI}), goal ≤ ${RATIO_GOAL}×:`,
  ];
  lines.push('nodes   CLI ms   page cold ms  ratio   page Run, loaded ms  ratio');
  const page = (/** @type {number} */ nodes, /** @type {string} */ what) =>
    json.runs.find((r) => r.nodes === nodes && r.what === what)?.ms ?? NaN;
  try {
    for (const { nodes, a, b } of json.shapes) {
      const [fa, fb, out] = ['a.json', 'b.json', 'out.json'].map((f) => join(dir, f));
      writeFileSync(fa, a);
      writeFileSync(fb, b);
      const runs = nodes >= 1000 ? 1 : 5;
      const times = [];
      for (let r = 0; r < runs; r++) {
        const t0 = performance.now();
        const run = spawnSync(CLI, ['morph', fa, fb, '-q', '-o', out], { encoding: 'utf8' });
        times.push(performance.now() - t0);
        if (run.status !== 0) throw new Error(`${CLI} failed: ${run.stderr || run.error}`);
      }
      times.sort((x, y) => x - y);
      const cli = times[Math.floor(runs / 2)] ?? NaN;
      const [coldMs, loadedMs] = [
        page(nodes, 'morph of the shapes, cold'),
        page(nodes, 'Run, shapes loaded'),
      ];
      const cell = (/** @type {number} */ ms, /** @type {number} */ width) =>
        `${ms.toFixed(1).padStart(width)} ${(ms / cli).toFixed(2).padStart(6)}×`;
      lines.push(
        `${String(nodes).padStart(5)} ${cli.toFixed(1).padStart(8)} ${cell(coldMs, 13)} ${cell(loadedMs, 20)}`,
      );
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return lines.join('\n');
}
