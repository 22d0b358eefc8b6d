// @ts-check
// The first thread through the stack: the built page, served on 127.0.0.1, loads the wasm core
// in a worker and shows what it drew, in Debian's Chromium, without any console error and
// without a request leaving 127.0.0.1.

import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import { after, afterEach, before, beforeEach, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from './serve.js';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARTIFACTS = fileURLToPath(new URL('./artifacts/', import.meta.url));
const FIXTURES = fileURLToPath(new URL('../fixtures/', import.meta.url));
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
  context = await browser.newContext({
    viewport: { width: 1280, height: 900 },
    acceptDownloads: true,
  });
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

/** Waits until the page says it is ready, or fails with what it shows instead. */
async function ready() {
  await page.waitForSelector('main[data-state="ready"], main[data-state="error"]', {
    timeout: 60_000,
  });
  const state = await page.getAttribute('main', 'data-state');
  assert.equal(state, 'ready', `the page shows an error: ${await page.textContent('#status')}`);
}

/** Saves a screenshot of the page as a test artifact. */
/** @param {string} name */
async function shot(name) {
  mkdirSync(ARTIFACTS, { recursive: true });
  await page.screenshot({ path: `${ARTIFACTS}${name}.png`, fullPage: true });
}

/** A hash and the count of non-white pixels of a canvas. */
/** @param {string} selector */
function census(selector) {
  return page.evaluate((sel) => {
    const canvas = /** @type {HTMLCanvasElement} */ (document.querySelector(sel));
    const copy = document.createElement('canvas');
    [copy.width, copy.height] = [canvas.width, canvas.height];
    const context = /** @type {CanvasRenderingContext2D} */ (
      copy.getContext('2d', { willReadFrequently: true })
    );
    context.drawImage(canvas, 0, 0);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    let ink = 0;
    let hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i] ?? 0, data[i + 1] ?? 0, data[i + 2] ?? 0];
      if (r < 250 || g < 250 || b < 250) ink++;
      hash = (hash * 31 + r + g * 7 + b * 13) >>> 0;
    }
    return { pixels: data.length / 4, ink, hash };
  }, selector);
}

/** The node count the pane reports. */
/** @param {string} side */
async function nodesOf(side) {
  const text = (await page.textContent(`#info-${side}`)) ?? '';
  return Number(text.split(' ')[0]);
}

test('the page loads both example shapes, their matches and the teaching views', async () => {
  await page.goto(server.url);
  await ready();
  assert.ok((await nodesOf('a')) > 10 && (await nodesOf('b')) > 10);
  await page.waitForFunction(() =>
    /\d+ pairs/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
  for (const canvas of ['#preview-a', '#preview-b', '#matches', '#mode', '#heatmap']) {
    const c = await census(canvas);
    assert.ok(c.ink > 0.005 * c.pixels, `${canvas} is blank`);
  }
  assert.ok((await page.locator('#pair option').count()) >= 2, 'the menu lists the example pairs');
  // The mode view is animated: its picture changes by itself.
  const before = await census('#mode');
  await page.waitForTimeout(400);
  assert.notEqual((await census('#mode')).hash, before.hash, 'the mode does not move');
  await shot('01-loaded');
});

test('an image file in each pane is traced with the node count asked for', async () => {
  await page.goto(server.url);
  await ready();
  const exampleValue = (/** @type {string} */ side) => page.inputValue(`#example-${side}`);
  await page.setInputFiles('#file-a', `${FIXTURES}ellipse.png`);
  await page.setInputFiles('#file-b', `${FIXTURES}star.png`);
  await page.waitForFunction(() =>
    ['a', 'b'].every(
      (s) =>
        /** @type {HTMLSelectElement} */ (document.querySelector(`#example-${s}`)).value === '',
    ),
  );
  assert.equal(await exampleValue('a'), '');
  // A new node count traces the image again.
  await page.fill('#nodes-a', '40');
  await page.dispatchEvent('#nodes-a', 'change');
  await page.waitForFunction(
    () => document.querySelector('#info-a')?.textContent?.startsWith('40 nodes') ?? false,
  );
  await page.waitForFunction(() =>
    /\d+ pairs/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
  await shot('02-images');
  // A node count out of range is refused beside its control, the shape stays.
  await page.fill('#nodes-a', '1');
  await page.dispatchEvent('#nodes-a', 'change');
  await page.waitForSelector('#error-a:not([hidden])');
  assert.match((await page.textContent('#error-a')) ?? '', /from 3 to/);
  assert.equal(await nodesOf('a'), 40);
  assert.equal(await page.inputValue('#nodes-a'), '40');
});

test('a corrupt file shows the core’s error and the previous shape stays', async () => {
  await page.goto(server.url);
  await ready();
  const before = await census('#preview-a');
  const nodes = await nodesOf('a');
  await page.setInputFiles('#file-a', {
    name: 'broken.png',
    mimeType: 'image/png',
    buffer: Buffer.concat([
      readFileSync(`${FIXTURES}star.png`).subarray(0, 60),
      Buffer.from('garbage'),
    ]),
  });
  await page.waitForSelector('#error-a:not([hidden])');
  const message = (await page.textContent('#error-a')) ?? '';
  assert.match(message, /\(.+\)/, `not a "what (what to do)" message: ${message}`);
  assert.equal(await nodesOf('a'), nodes);
  assert.equal((await census('#preview-a')).hash, before.hash, 'the preview changed');
  assert.notEqual(await page.inputValue('#example-a'), '', 'the example choice was lost');
  await shot('03-corrupt-file');
});

test('a parameter out of range is refused beside its field', async () => {
  await page.goto(server.url);
  await ready();
  await page.fill('#param-dt', '-3');
  await page.dispatchEvent('#param-dt', 'change');
  await page.waitForSelector('#param-dt-error:not([hidden])');
  assert.match((await page.textContent('#param-dt-error')) ?? '', /Δt/);
  // The tooltip names the equation.
  assert.match((await page.getAttribute('#param-dt', 'title')) ?? '', /eq\. 15/);
  // Every field shows the core's default.
  for (const field of await page.locator('#param-form input[type="text"]').all()) {
    const id = await field.getAttribute('id');
    if (id === 'param-matching-count' || id === 'param-stop_total') continue;
    assert.notEqual(await field.inputValue(), '', `${id} is empty`);
  }
  await shot('04-bad-parameter');
});

test('inputs and parameters survive a reload', async () => {
  await page.goto(server.url);
  await ready();
  await page.fill('#param-k', '2.5');
  await page.dispatchEvent('#param-k', 'change');
  await page.setInputFiles('#file-b', `${FIXTURES}star.png`);
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-b')).value === '',
  );
  const nodes = await nodesOf('b');
  await page.reload();
  await ready();
  assert.equal(await page.inputValue('#param-k'), '2.5');
  assert.equal(await page.inputValue('#example-b'), '');
  await page.waitForFunction(
    (n) => document.querySelector('#info-b')?.textContent?.startsWith(`${n} nodes`) ?? false,
    nodes,
  );
});

/** Runs the morph and waits for its first frame. */
async function morph() {
  await page.click('#run');
  await page.waitForSelector('#view[data-step]', { timeout: 120_000 });
  await page.waitForFunction(() =>
    /steps, stopped by/.test(document.querySelector('#run-info')?.textContent ?? ''),
  );
}

test('running the default example draws the morph; scrub, step and colour change it', async () => {
  await page.goto(server.url);
  await ready();
  const blank = await census('#view');
  await morph();
  await page.click('#play'); // pause the autoplay
  const steps = Number(await page.getAttribute('#scrub', 'max'));
  assert.ok(steps >= 2, `only ${steps} steps`);
  await page.fill('#scrub', '0');
  await page.dispatchEvent('#scrub', 'input');
  await page.waitForFunction(
    () => document.querySelector('#view')?.getAttribute('data-step') === '0',
  );
  const first = await census('#view');
  assert.notEqual(first.hash, blank.hash, 'the canvas did not change');
  assert.ok(first.ink > 0.01 * first.pixels);
  await page.fill('#scrub', String(steps));
  await page.dispatchEvent('#scrub', 'input');
  await page.waitForFunction(
    (s) => document.querySelector('#view')?.getAttribute('data-step') === String(s),
    steps,
  );
  const last = await census('#view');
  assert.notEqual(last.hash, first.hash, 'scrubbing did not change the frame');
  await page.click('#back');
  await page.waitForFunction(
    (s) => document.querySelector('#view')?.getAttribute('data-step') === String(s - 1),
    steps,
  );
  const charted = await census('#chart');
  assert.ok(charted.ink > 0.01 * charted.pixels, 'the chart is blank');
  await page.selectOption('#color', 'charges');
  await page.waitForTimeout(300);
  const charges = await census('#view');
  await page.selectOption('#color', 'energy-global');
  await page.waitForTimeout(300);
  const global = await census('#view');
  assert.notEqual(charges.hash, global.hash, 'the colour mode did not change the frame');
  await shot('06-morph');
});

test('two image files morph, with the image-morph view', async () => {
  await page.goto(server.url);
  await ready();
  await page.setInputFiles('#file-a', `${FIXTURES}ellipse.png`);
  await page.setInputFiles('#file-b', `${FIXTURES}star.png`);
  await page.waitForFunction(() =>
    ['a', 'b'].every(
      (s) =>
        /** @type {HTMLSelectElement} */ (document.querySelector(`#example-${s}`)).value === '',
    ),
  );
  await page.waitForFunction(() =>
    /\d+ pairs/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
  await morph();
  await page.waitForSelector('#warp:not([hidden])');
  await page.waitForTimeout(300);
  const warp = await census('#warp');
  assert.ok(warp.ink > 0.05 * warp.pixels, 'the warped image is blank');
  await shot('07-images-morph');
});

test('a GIF export decodes as an image, a JSON export is a result', async () => {
  await page.goto(server.url);
  await ready();
  await morph();
  const [gif] = await Promise.all([
    page.waitForEvent('download'),
    page.click('button[data-export="gif"]'),
  ]);
  const bytes = readFileSync(/** @type {string} */ (await gif.path()));
  assert.equal(bytes.subarray(0, 6).toString('latin1'), 'GIF89a');
  // Decoded by the browser's own GIF decoder.
  const size = await page.evaluate(
    async (data) => {
      const bitmap = await createImageBitmap(
        new Blob([new Uint8Array(data)], { type: 'image/gif' }),
      );
      return [bitmap.width, bitmap.height];
    },
    [...bytes],
  );
  assert.deepEqual(size, [560, 480]);
  const [json] = await Promise.all([
    page.waitForEvent('download'),
    page.click('button[data-export="json"]'),
  ]);
  const result = JSON.parse(readFileSync(/** @type {string} */ (await json.path()), 'utf8'));
  assert.equal(result.format, 'physmorph-result/1');
  assert.ok(result.steps.length >= 2);
});

test('a saved session opened again restores the inputs and parameters', async () => {
  await page.goto(server.url);
  await ready();
  await page.fill('#param-k', '1.5');
  await page.dispatchEvent('#param-k', 'change');
  await page.setInputFiles('#file-b', `${FIXTURES}star.png`);
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-b')).value === '',
  );
  const [saved] = await Promise.all([page.waitForEvent('download'), page.click('#save-session')]);
  const session = readFileSync(/** @type {string} */ (await saved.path()), 'utf8');
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  await ready();
  assert.equal(await page.inputValue('#param-k'), '1');
  await page.setInputFiles('#open-session', {
    name: 'session.json',
    mimeType: 'application/json',
    buffer: Buffer.from(session),
  });
  await page.waitForFunction(
    () => /** @type {HTMLInputElement} */ (document.querySelector('#param-k')).value === '1.5',
  );
  assert.equal(await page.inputValue('#example-b'), '');
});

test('the embed page plays the example its URL names', async () => {
  await page.goto(`${server.url}embed.html?example=square-to-flower&controls=1&color=charges`);
  await ready();
  await page.waitForSelector('#view[data-step]');
  const c = await census('#view');
  assert.ok(c.ink > 0.01 * c.pixels);
  assert.equal(await page.isVisible('#controls'), true);
  await shot('08-embed');
});

test('the demo page shows the iframe and the custom element', async () => {
  await page.goto(`${server.url}demo.html`);
  for (const selector of ['#embed-frame', '#viewer']) {
    const frame =
      selector === '#viewer' ? page.frameLocator('#viewer >> iframe') : page.frameLocator(selector);
    await frame.locator('main[data-state="ready"]').waitFor({ timeout: 120_000 });
    await frame.locator('#view[data-step]').waitFor();
  }
  await shot('09-demo');
});

test('the benchmark page prints the wasm timings', async () => {
  await page.goto(`${server.url}bench.html?nodes=30`);
  await page.waitForSelector('main[data-state="ready"], main[data-state="error"]', {
    timeout: 120_000,
  });
  const text = (await page.textContent('#out')) ?? '';
  assert.equal(await page.getAttribute('main', 'data-state'), 'ready', text);
  for (const line of ['whole morph', 'one frame', 'one warped frame'])
    assert.match(text, new RegExp(line));
  const json = JSON.parse((await page.getAttribute('#out', 'data-json')) ?? '{}');
  assert.equal(json.runs.length, 3);
  assert.ok(json.runs.every((/** @type {{ ms: number }} */ r) => r.ms > 0));
});
