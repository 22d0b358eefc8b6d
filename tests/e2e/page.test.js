// @ts-check
// The first thread through the stack: the built page, served on 127.0.0.1, loads the wasm core
// in a worker and shows what it drew, in Debian's Chromium, without any console error and
// without a request leaving 127.0.0.1.

import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { after, afterEach, before, beforeEach, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from './serve.js';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARTIFACTS = fileURLToPath(new URL('./artifacts/', import.meta.url));
// Playwright gives each launch a fresh, temporary profile (--user-data-dir) of its own.
const ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  // Belt and braces: no host but the loopback address even resolves.
  '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
];

/** @type {import('playwright-core').Browser} */
let browser;
/** @type {{ url: string, stop: () => Promise<void> }} */
let server;
/** @type {import('playwright-core').BrowserContext} */
let context;
/** @type {import('playwright-core').Page} */
let page;
/** @type {string[]} */
let problems;
/** @type {URL[]} */
let requests;

before(async () => {
  server = await startServer();
  browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS, timeout: 60_000 });
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

beforeEach(async () => {
  problems = [];
  requests = [];
  context = await browser.newContext({ viewport: { width: 900, height: 620 } });
  context.on('request', (r) => requests.push(new URL(r.url())));
  page = await context.newPage();
  /** @param {import('playwright-core').ConsoleMessage} m */
  const onConsole = (m) => {
    if (m.type() === 'error' || m.type() === 'warning')
      problems.push(`console ${m.type()}: ${m.text()}`);
  };
  page.on('console', onConsole);
  page.on('worker', (w) => w.on('console', onConsole));
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  page.on('requestfailed', (r) =>
    problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`),
  );
});

afterEach(async () => {
  await context.close();
  assert.deepEqual(problems, [], 'the page logged problems');
  const away = requests.filter((u) => u.protocol !== 'data:' && u.hostname !== '127.0.0.1');
  assert.deepEqual(away.map(String), [], 'requests left 127.0.0.1');
  // The worker's fetch of the wasm module is among the requests seen, so none can hide there.
  assert.ok(
    requests.some((u) => u.pathname.endsWith('.wasm')),
    'the wasm module was not requested',
  );
});

/** Waits until the page says it has drawn, or fails with what it shows instead. */
async function drawn() {
  await page.waitForSelector('main[data-state="ready"], main[data-state="error"]', {
    timeout: 30_000,
  });
  const state = await page.getAttribute('main', 'data-state');
  assert.equal(state, 'ready', `the page shows an error: ${await page.textContent('#status')}`);
}

/** Counts the canvas' pixels: those not white, and those exactly of each legend colour. */
function census() {
  return page.evaluate(() => {
    const canvas = /** @type {HTMLCanvasElement} */ (document.querySelector('#view'));
    // Read a copy, so that repeated reads do not make the page's own canvas a slow one.
    const copy = document.createElement('canvas');
    [copy.width, copy.height] = [canvas.width, canvas.height];
    const context = /** @type {CanvasRenderingContext2D} */ (
      copy.getContext('2d', { willReadFrequently: true })
    );
    context.drawImage(canvas, 0, 0);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    /** @param {string} shape */
    const legend = (shape) => {
      const swatch = /** @type {HTMLElement} */ (
        document.querySelector(`.swatch[data-shape="${shape}"]`)
      );
      return (getComputedStyle(swatch).backgroundColor.match(/\d+/g) ?? []).slice(0, 3).map(Number);
    };
    const [a, b] = [legend('a'), legend('b')];
    let ink = 0;
    let inA = 0;
    let inB = 0;
    let hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, bl] = [data[i], data[i + 1], data[i + 2]];
      if (r !== 255 || g !== 255 || bl !== 255) ink++;
      if (r === a[0] && g === a[1] && bl === a[2]) inA++;
      if (r === b[0] && g === b[1] && bl === b[2]) inB++;
      hash = (hash * 31 + (r ?? 0) + (g ?? 0) * 7 + (bl ?? 0) * 13) >>> 0;
    }
    return {
      pixels: data.length / 4,
      ink,
      inA,
      inB,
      hash,
      width: canvas.width,
      height: canvas.height,
    };
  });
}

test('the page draws the default example pair computed by the core', async () => {
  await page.goto(server.url);
  await drawn();
  const c = await census();
  // Two outlines with node dots cover a few percent of the canvas: far from blank, far from
  // a filled or garbled picture.
  assert.ok(c.ink > 0.005 * c.pixels && c.ink < 0.3 * c.pixels, `ink ${c.ink} of ${c.pixels}`);
  // Each shape is drawn in its legend colour (solid on its node dots).
  assert.ok(c.inA > 100 && c.inB > 100, `A ${c.inA}, B ${c.inB}`);
  assert.ok(
    (await page.locator('#example option').count()) >= 2,
    'the menu lists the example pairs',
  );
  assert.notEqual((await page.textContent('#description'))?.trim(), '');
  mkdirSync(ARTIFACTS, { recursive: true });
  await page.screenshot({ path: `${ARTIFACTS}page.png` });
});

test('choosing another example redraws the canvas and names it in the URL', async () => {
  await page.goto(server.url);
  await drawn();
  const before = await census();
  const second = await page.locator('#example option').nth(1).getAttribute('value');
  assert.ok(second);
  await page.selectOption('#example', second);
  await page.waitForFunction(
    (name) =>
      location.hash === `#example=${name}` &&
      document.querySelector('main')?.dataset['state'] === 'ready',
    second,
  );
  const afterChange = await census();
  assert.notEqual(afterChange.hash, before.hash, 'the picture did not change');
  assert.ok(afterChange.inA > 100 && afterChange.inB > 100);
});

test('a link to an example opens on it', async () => {
  await page.goto(server.url);
  await drawn();
  const last = await page.locator('#example option').last().getAttribute('value');
  assert.ok(last);
  await page.goto(`${server.url}#example=${encodeURIComponent(last)}`);
  await page.reload();
  await drawn();
  assert.equal(await page.inputValue('#example'), last);
});
