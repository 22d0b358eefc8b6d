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
  // The pixels of a canvas, read from a copy made for reading (the page's own canvases are
  // drawn, not read, and Chromium warns about repeated reads of those).
  await page.addInitScript(() => {
    Object.assign(window, {
      pixelsOf: (/** @type {string} */ selector) => {
        const canvas = /** @type {HTMLCanvasElement} */ (document.querySelector(selector));
        const copy = document.createElement('canvas');
        [copy.width, copy.height] = [canvas.width, canvas.height];
        const c = /** @type {CanvasRenderingContext2D} */ (
          copy.getContext('2d', { willReadFrequently: true })
        );
        c.drawImage(canvas, 0, 0);
        return c.getImageData(0, 0, canvas.width, canvas.height);
      },
    });
  });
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
/**
 * Clicks `selector` and waits for the download it starts.
 * @param {string} selector
 * @returns {Promise<{ name: string, bytes: Buffer }>} the suggested file name and the bytes
 */
async function downloaded(selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return {
    name: download.suggestedFilename(),
    bytes: readFileSync(/** @type {string} */ (await download.path())),
  };
}

/**
 * Types each value into its parameter field and commits it, as a reader does.
 * @param {Record<string, string>} values field id → text
 */
async function setParams(values) {
  for (const [id, value] of Object.entries(values)) {
    await page.fill(`#${id}`, value);
    await page.dispatchEvent(`#${id}`, 'change');
  }
}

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
  // The teaching views are tabs under the morph; the mode animates while its tab is shown.
  await page.click('#tab-modes');
  for (const canvas of ['#preview-a', '#preview-b', '#matches', '#mode', '#heatmap']) {
    const c = await census(canvas);
    assert.ok(c.ink > 0.005 * c.pixels, `${canvas} is blank`);
  }
  assert.ok((await page.locator('#pair option').count()) >= 2, 'the menu lists the example pairs');
  // The mode view is animated: its picture changes by itself.
  const before = await census('#mode');
  await page.waitForTimeout(400);
  assert.notEqual((await census('#mode')).hash, before.hash, 'the mode does not move');
  // The views' text is the page's: the mode's caption and the colour bars of both views.
  assert.match((await page.textContent('#mode-caption')) ?? '', /^mode \d+ of \d+, ω² = \S+$/);
  assert.equal(await page.textContent('#mode-legend-caption'), 'share of the largest displacement');
  assert.match((await page.textContent('#affinity-legend-caption')) ?? '', /^affinity Z/);
  assert.ok((await page.locator('#affinity-legend-ticks span').count()) >= 2);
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

test('the browser decodes the fixtures into the pixels the CLI traces: the same shapes', async () => {
  // The wasm decodes no image: the worker hands it the pixels of Chromium's PNG decoder. The
  // committed result of `physmorph morph ellipse.png star.png --nodes 16` (the core's own
  // decoder, tests/fixtures/README.md) holds the shapes the CLI traced with the defaults.
  await page.goto(server.url);
  await ready();
  await page.setInputFiles('#file-a', `${FIXTURES}ellipse.png`);
  await page.setInputFiles('#file-b', `${FIXTURES}star.png`);
  for (const side of ['a', 'b']) {
    await page.waitForSelector(`#nodes-${side}:not([disabled])`);
    await page.fill(`#nodes-${side}`, '16');
    await page.dispatchEvent(`#nodes-${side}`, 'change');
  }
  await page.waitForFunction(() =>
    ['a', 'b'].every((s) => {
      const example = /** @type {HTMLSelectElement} */ (document.querySelector(`#example-${s}`));
      const info = document.querySelector(`#info-${s}`)?.textContent ?? '';
      return example.value === '' && info.startsWith('16 nodes');
    }),
  );
  await morph();
  const page_ = JSON.parse((await downloaded('button[data-export="json"]')).bytes.toString());
  const cli = JSON.parse(readFileSync(`${FIXTURES}result_ellipse_star.json`, 'utf8'));
  for (const side of ['a', 'b']) {
    /** @type {[number, number][]} */
    const ours = page_[side].nodes;
    /** @type {[number, number][]} */
    const theirs = cli[side].nodes;
    assert.equal(ours.length, 16);
    // The same pixels give the same arithmetic: the shapes agree to the last bits (1e-9 px
    // leaves room for the JSON's decimal round trip only).
    const worst = Math.max(
      ...ours.map(([x, y], i) =>
        Math.hypot(x - (theirs[i]?.[0] ?? NaN), y - (theirs[i]?.[1] ?? NaN)),
      ),
    );
    assert.ok(worst < 1e-9, `${side}: nodes differ by up to ${worst} px`);
  }
});

test('a corrupt file is refused with what to do, and the previous shape stays', async () => {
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
  assert.match(
    message,
    /^the PNG image broken\.png is damaged or truncated: .+ \(re-export or re-download it\)$/,
  );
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

test('the method presets set their parameters in one click, by keyboard too, and go back', async () => {
  await page.goto(server.url);
  await ready();
  const saved = () =>
    page.evaluate(() => {
      const c = JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.config;
      return [c?.loads, c?.rigid_modes, c?.settle, c?.self_contact, c?.implicit_loads];
    });
  const pressed = (/** @type {string} */ id) => page.getAttribute(`#method-${id}`, 'aria-pressed');
  assert.equal(await pressed('physmorph'), 'true');
  assert.equal(await pressed('paper-literal'), 'false');
  // One setting changed by hand: neither preset is in force.
  await page.check('#param-implicit_loads');
  await page.waitForFunction(
    () => document.querySelector('#method-physmorph')?.getAttribute('aria-pressed') === 'false',
  );
  assert.deepEqual(await saved(), ['consistent', 'exact', true, true, true]);
  // By keyboard: the paper as printed.
  await page.focus('#method-paper-literal');
  await page.keyboard.press('Enter');
  await page.waitForFunction(
    () => document.querySelector('#method-paper-literal')?.getAttribute('aria-pressed') === 'true',
  );
  assert.deepEqual(await saved(), ['nodal', 'element', false, false, false]);
  assert.equal(await page.inputValue('#param-loads'), 'nodal');
  assert.equal(await page.inputValue('#param-rigid_modes'), 'element');
  assert.equal(await page.isChecked('#param-settle'), false);
  assert.equal(await page.isDisabled('#param-settle'), true, 'settling needs consistent loads');
  assert.equal(await page.isChecked('#param-self_contact'), false);
  assert.equal(await page.isChecked('#param-implicit_loads'), false);
  assert.match((await page.getAttribute('#param-loads', 'title')) ?? '', /method\.md §5/);
  await page.reload();
  await ready();
  assert.equal(await pressed('paper-literal'), 'true');
  await shot('05-paper-literal');
  await page.click('#method-physmorph');
  assert.deepEqual(await saved(), ['consistent', 'exact', true, true, false]);
  assert.equal(await page.isChecked('#param-settle'), true);
  assert.equal(await page.isDisabled('#param-settle'), false);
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
  // The page's own first run may be under way or done: wait for the run this click makes.
  const before = Number((await page.getAttribute('#view', 'data-run')) ?? 0);
  await page.click('#run');
  await page.waitForFunction(
    (n) => Number(document.querySelector('#view')?.getAttribute('data-run') ?? 0) > n,
    before,
    { timeout: 120_000 },
  );
  await page.waitForSelector('#view[data-step]', { timeout: 120_000 });
  // Run enabled again: no run follows the one shown (a live re-run of earlier changes that
  // started meanwhile would clear the status under the test's reads).
  await page.waitForFunction(
    () =>
      /steps?, stopped by/.test(document.querySelector('#run-info')?.textContent ?? '') &&
      !(/** @type {HTMLButtonElement} */ (document.querySelector('#run')).disabled),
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

test('the run status says when the settling phase was used and what damping replaced the ratios', async () => {
  await page.goto(server.url);
  await ready();
  // Explicit loads this stiff swing past B at once: the settling phase takes over.
  await setParams({ 'param-k': '1000', 'param-damping-0': '0.001', 'param-damping-1': '0.5' });
  await morph();
  const info = (await page.textContent('#run-info')) ?? '';
  assert.match(info, /, settled from step \d+$/);
  // ξ₂/ξ₁ = 500 is wider than any spectrum: the exact fit would need α̂ < 0.
  const damping = (await page.textContent('#damping-info')) ?? '';
  assert.match(damping, /ξ₁ = 0\.001 at ω₁ = .+ and ξ₂ = 0\.5 at ω₂ = /);
  assert.match(damping, /would need α̂ < 0 on this spectrum \(ω₂\/ω₁ = .+ < ξ₂\/ξ₁ = 500\)/);
  assert.match(damping, /used α̂ = 0, β̂ = [\d.e-]+ instead/);
  await shot('06b-settled');
  // The paper as printed: no settling phase; ratios it can honour: nothing said of the damping.
  await page.click('#method-paper-literal');
  await setParams({ 'param-k': '1', 'param-damping-0': '0.005', 'param-damping-1': '0.006' });
  await morph();
  assert.doesNotMatch((await page.textContent('#run-info')) ?? '', /settled/);
  assert.equal(await page.textContent('#damping-info'), '');
});

test('two image files morph, with the image-morph view', async () => {
  await page.goto(server.url);
  await ready();
  await page.setInputFiles('#file-a', `${FIXTURES}ellipse.png`);
  await page.setInputFiles('#file-b', `${FIXTURES}dark_blob_noisy.jpg`);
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
  assert.equal(await page.isVisible('#warp-error'), false);
  // Live re-runs came one after another while the images were decoded: none was left asking
  // for a warp of a run whose images had not arrived.
  assert.equal(
    await page.isVisible('#run-error'),
    false,
    (await page.textContent('#run-error')) ?? '',
  );
  await shot('07-images-morph');
  // The image morph exports: a GIF of every step at the images' size, and the step shown.
  const side = await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('#warp'));
    return [c.width, c.height];
  });
  const steps = Number(await page.getAttribute('#scrub', 'max')) + 1;
  const gif = await downloaded('button[data-export="warp-gif"]');
  assert.equal(gif.name, 'physmorph-images.gif');
  const frames = await page.evaluate(
    async (data) => {
      // WebCodecs' decoder of this Chromium reads the frames.
      const decoder = new ImageDecoder({ data: new Uint8Array(data), type: 'image/gif' });
      await decoder.tracks.ready;
      const track = decoder.tracks.selectedTrack;
      const { image } = await decoder.decode({ frameIndex: 0 });
      return [track?.frameCount ?? 0, image.displayWidth, image.displayHeight];
    },
    [...gif.bytes],
  );
  assert.deepEqual(frames, [steps, ...side]);
  assert.equal(await page.isHidden('#export-run'), true);
  const png = await downloaded('button[data-export="warp-png"]');
  assert.equal(png.name, 'physmorph-images.png');
  const frame = png.bytes;
  assert.deepEqual([frame.readUInt32BE(16), frame.readUInt32BE(20)], side);
  // The video: WebM (an EBML file of doc type "webm") of VP9 or VP8 frames, encoded by this
  // Chromium's WebCodecs in the worker, each step a frame, at the images' size (padded to even).
  const video = await downloaded('button[data-export="warp-webm"]');
  assert.equal(video.name, 'physmorph-images.webm');
  const bytes = video.bytes;
  assert.equal(bytes.readUInt32BE(0), 0x1a45dfa3, 'an EBML header');
  const text = bytes.toString('latin1');
  assert.ok(text.includes('webm'), 'doc type webm');
  assert.ok(/V_VP9|V_VP8/.test(text), 'a VP9 or VP8 track');
  // SimpleBlocks (element id 0xA3) hold the frames: at least one per step.
  const blocks = text.split('\xa3').length - 1;
  assert.ok(blocks >= steps, `${blocks} blocks for ${steps} steps`);
  // PixelWidth (id 0xB0) and PixelHeight (0xBA) of the track header, before any frame: an
  // unsigned integer of one or two bytes (size byte 0x81 or 0x82).
  const header = text.slice(0, text.indexOf('\x1f\x43\xb6\x75')); // the first Cluster
  const pixels = (/** @type {string} */ id) => {
    const at = header.search(new RegExp(`${id}[\\x81\\x82]`));
    assert.ok(at > 0, `element 0x${id.charCodeAt(0).toString(16)} in the track header`);
    return bytes.readUIntBE(at + 2, bytes[at + 1] - 0x80);
  };
  const even = (/** @type {number} */ n) => n + (n % 2);
  assert.deepEqual([pixels('\xb0'), pixels('\xba')], side.map(even));
  assert.equal(await page.isHidden('#export-run'), true);
});

test('a long GIF export shows its progress and stops on request, keeping the morph', async () => {
  await page.goto(server.url);
  await ready();
  // 200 steps of the default pair: 201 frames of 560 × 480, seconds of encoding. Without the
  // settling phase, which would land the shape on B and at rest in under 30, and without the
  // self-contact, whose contact steps can end where they began (an equilibrium even at 0 px).
  await setParams({ 'param-max_steps': '200', 'param-stop_mean': '', 'param-equilibrium': '0' });
  await page.uncheck('#param-settle');
  await page.uncheck('#param-self_contact');
  await morph();
  assert.equal(await page.isHidden('button[data-export="warp-gif"]'), true, 'no images here');
  let downloads = 0;
  const count = () => downloads++;
  page.on('download', count);
  await page.click('button[data-export="gif"]');
  await page.waitForFunction(() =>
    /^frame \d+ of 201$/.test(document.querySelector('#export-info')?.textContent ?? ''),
  );
  assert.equal(await page.isDisabled('button[data-export="gif"]'), true);
  assert.equal(await page.isDisabled('#run'), true);
  await shot('17-export-progress');
  await page.click('#stop-export');
  await page.waitForSelector('#export-run', { state: 'hidden' });
  const info = await page.textContent('#run-info');
  assert.match(info ?? '', /200 steps/, 'the morph is kept');
  assert.equal(await page.isEnabled('button[data-export="gif"]'), true);
  assert.equal(await page.textContent('#export-error'), '');
  // The morph is still there to export from.
  const svg = await downloaded('button[data-export="svg"]');
  assert.match(svg.bytes.toString('utf8'), /<\/svg>/);
  page.off('download', count);
  assert.equal(downloads, 1, 'the stopped GIF was downloaded');
});

test('the browser decodes what the wasm does not: a WebP is traced, a JPEG cut short refused', async () => {
  await page.goto(server.url);
  await ready();
  // A dark disc on white, encoded as WebP by this Chromium: the wasm decodes no file.
  const webp = await page.evaluate(async () => {
    const canvas = new OffscreenCanvas(160, 120);
    const context = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d'));
    context.fillStyle = '#fff';
    context.fillRect(0, 0, 160, 120);
    context.fillStyle = '#222';
    context.beginPath();
    context.ellipse(80, 60, 50, 35, 0, 0, 2 * Math.PI);
    context.fill();
    const blob = await canvas.convertToBlob({ type: 'image/webp' });
    return [...new Uint8Array(await blob.arrayBuffer())];
  });
  const before = await census('#preview-a');
  await page.setInputFiles('#file-a', {
    name: 'disc.webp',
    mimeType: 'image/webp',
    buffer: Buffer.from(webp),
  });
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-a')).value === '',
  );
  assert.equal(await page.isVisible('#error-a'), false, (await page.textContent('#error-a')) ?? '');
  assert.notEqual((await census('#preview-a')).hash, before.hash, 'the WebP was not traced');
  assert.ok((await nodesOf('a')) > 0);

  const nodes = await nodesOf('b');
  const kept = await census('#preview-b');
  const jpeg = readFileSync(`${FIXTURES}dark_blob_noisy.jpg`);
  await page.setInputFiles('#file-b', {
    name: 'cut.jpg',
    mimeType: 'image/jpeg',
    buffer: jpeg.subarray(0, jpeg.length - 100),
  });
  await page.waitForSelector('#error-b:not([hidden])');
  assert.match(
    (await page.textContent('#error-b')) ?? '',
    /^the JPEG image cut\.jpg is damaged or truncated: .+ \(re-export or re-download it\)$/,
  );
  assert.equal(await nodesOf('b'), nodes);
  assert.equal((await census('#preview-b')).hash, kept.hash, 'the preview changed');
  await shot('07b-browser-decoded');

  // Past the core's 8192-pixel side, as WebP or PNG (whose header is read before decoding),
  // and no image at all: refused the same way.
  const wide = (/** @type {string} */ type) =>
    page.evaluate(async (type) => {
      const canvas = new OffscreenCanvas(9000, 4);
      const context = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d'));
      context.fillRect(0, 0, 9, 4);
      const blob = await canvas.convertToBlob({ type });
      return [...new Uint8Array(await blob.arrayBuffer())];
    }, type);
  /** @type {[{ name: string, mimeType: string, buffer: Buffer }, RegExp][]} */
  const refusals = [
    [
      { name: 'wide.webp', mimeType: 'image/webp', buffer: Buffer.from(await wide('image/webp')) },
      /^the image is 9000×4 pixels, more than the 8192×8192 allowed \(scale it down\)$/,
    ],
    [
      { name: 'wide.png', mimeType: 'image/png', buffer: Buffer.from(await wide('image/png')) },
      /^the image is 9000×4 pixels, more than the 8192×8192 allowed \(scale it down\)$/,
    ],
    [
      { name: 'notes.jpg', mimeType: 'image/jpeg', buffer: Buffer.from('not an image at all') },
      /^notes\.jpg is not an image this browser can read \(open a PNG, JPEG, GIF, BMP or WebP file\)$/,
    ],
  ];
  for (const [file, message] of refusals) {
    await page.setInputFiles('#file-b', file);
    await page.waitForFunction(
      (source) => new RegExp(source).test(document.querySelector('#error-b')?.textContent ?? ''),
      message.source,
    );
    assert.equal(await nodesOf('b'), nodes);
    assert.equal((await census('#preview-b')).hash, kept.hash, 'the preview changed');
  }
});

test('a GIF export decodes as an image, a JSON export is a result', async () => {
  await page.goto(server.url);
  await ready();
  await morph();
  const gif = await downloaded('button[data-export="gif"]');
  const bytes = gif.bytes;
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
  const json = await downloaded('button[data-export="json"]');
  const result = JSON.parse(json.bytes.toString('utf8'));
  assert.equal(result.format, 'physmorph-result/1');
  assert.ok(result.steps.length >= 2);
  const png = await downloaded('button[data-export="png"]');
  const frame = png.bytes;
  assert.equal(frame.subarray(1, 4).toString('latin1'), 'PNG');
  const svg = await downloaded('button[data-export="svg"]');
  const drawing = svg.bytes.toString('utf8');
  assert.match(drawing, /<svg[\s\S]*<\/svg>\s*$/);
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
  const saved = await downloaded('#save-session');
  const session = saved.bytes.toString('utf8');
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
  // Controls hidden, no autoplay, a parameter set by the URL.
  await page.goto(`${server.url}embed.html?example=circle-to-ellipse&controls=0&autoplay=0&k=2`);
  await ready();
  await page.waitForSelector('#view[data-step="0"]');
  assert.equal(await page.isVisible('#controls'), false);
  await page.waitForTimeout(300);
  assert.equal(await page.getAttribute('#view', 'data-step'), '0', 'it played without autoplay');
  // A parameter out of range is said, not ignored.
  await page.goto(`${server.url}embed.html?example=circle-to-ellipse&k=-1`);
  await page.waitForSelector('main[data-state="error"]');
  assert.match((await page.textContent('#status')) ?? '', /k/);
  // The paper as printed, by its method settings (implicit loads are off by default).
  await page.goto(
    `${server.url}embed.html?example=circle-to-ellipse&loads=nodal&rigid_modes=element&settle=0&self_contact=0`,
  );
  await ready();
  assert.match((await page.textContent('#status')) ?? '', /^\d+ steps?, stopped by [a-z ]+$/);
  await page.goto(`${server.url}embed.html?example=circle-to-ellipse&settle=maybe`);
  await page.waitForSelector('main[data-state="error"]');
  assert.match((await page.textContent('#status')) ?? '', /Settle onto B cannot be “maybe”/);
});

test('the demo page shows the iframe and the custom element', async () => {
  await page.goto(`${server.url}demo.html`);
  for (const selector of ['#embed-frame', '#viewer']) {
    const frame =
      selector === '#viewer' ? page.frameLocator('#viewer >> iframe') : page.frameLocator(selector);
    await frame.locator('main[data-state="ready"]').waitFor({ timeout: 120_000 });
    await frame.locator('#view[data-step]').waitFor();
    // The status line lies whole inside the frame at the frame's default size (it was cut in
    // half), and the view above it keeps a usable height.
    const fits = await frame.locator('main').evaluate(() => {
      const status = /** @type {HTMLElement} */ (document.querySelector('#status'));
      const view = /** @type {HTMLElement} */ (document.querySelector('#view'));
      return {
        bottom: status.getBoundingClientRect().bottom,
        height: window.innerHeight,
        view: view.getBoundingClientRect().height,
      };
    });
    assert.ok(fits.bottom <= fits.height, `${selector}: ${JSON.stringify(fits)}`);
    assert.ok(fits.view >= 0.6 * fits.height, `${selector}: ${JSON.stringify(fits)}`);
    const inner =
      selector === '#viewer'
        ? page.frames().find((f) => f.url().includes('circle-to-ellipse') && f !== page.mainFrame())
        : page.frames().find((f) => f.url().includes('square-to-flower'));
    assert.ok(inner, `${selector}: no frame`);
    assert.deepEqual(await clippedText(inner), [], selector);
  }
  // Each example lies inside its own section, and the sections do not overlap (the studio's
  // columns once squeezed the iframe under the element's section).
  const boxes = await page.evaluate(() =>
    ['#embed-frame', '#viewer'].map((sel) => {
      const box = (/** @type {Element} */ e) => e.getBoundingClientRect().toJSON();
      const el = /** @type {HTMLElement} */ (document.querySelector(sel));
      return { el: box(el), section: box(/** @type {Element} */ (el.closest('section'))) };
    }),
  );
  for (const { el, section } of boxes) {
    assert.ok(el.left >= section.left && el.right <= section.right + 0.5, JSON.stringify(boxes));
  }
  assert.ok(
    await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth),
    'the demo page overflows horizontally',
  );
  const [first, second] = boxes.map((b) => b.section);
  assert.ok(
    first && second && (first.right <= second.left || first.bottom <= second.top),
    JSON.stringify(boxes),
  );
  await shot('09-demo');
});

test('the benchmark page prints the wasm timings', async () => {
  await page.goto(`${server.url}bench.html?nodes=30`);
  await page.waitForSelector('main[data-state="ready"], main[data-state="error"]', {
    timeout: 120_000,
  });
  const text = (await page.textContent('#out')) ?? '';
  assert.equal(await page.getAttribute('main', 'data-state'), 'ready', text);
  const lines = [
    'whole morph, cold',
    'morph of the shapes, cold',
    'Run, shapes loaded',
    'one frame',
    'one warped frame',
  ];
  for (const line of lines) assert.match(text, new RegExp(line));
  const json = JSON.parse((await page.getAttribute('#out', 'data-json')) ?? '{}');
  assert.equal(json.runs.length, lines.length);
  assert.ok(json.runs.every((/** @type {{ ms: number }} */ r) => r.ms > 0));
  // The traced pair, which make bench-web hands to the native CLI: two 30-node shape files.
  assert.equal(json.shapes.length, 1);
  for (const side of ['a', 'b']) assert.equal(JSON.parse(json.shapes[0][side]).nodes.length, 30);
});

/** The share of a canvas's pixels of colour `rgb` in its left and right halves. */
/** @param {string} selector @param {[number, number, number]} rgb */
function colourHalves(selector, rgb) {
  return page.evaluate(([sel, [r, g, b]]) => {
    const { data, width } = pixelsOf(sel);
    let [left, right] = [0, 0];
    for (let i = 0; i < data.length; i += 4) {
      const near =
        Math.abs((data[i] ?? 0) - r) + Math.abs((data[i + 1] ?? 0) - g) < 40 &&
        Math.abs((data[i + 2] ?? 0) - b) < 40;
      if (!near) continue;
      if ((i / 4) % width < width / 2) left++;
      else right++;
    }
    return { left, right };
  }, /** @type {[string, [number, number, number]]} */ ([selector, rgb]));
}

test('drop and paste take images, a click picks the object, the threshold retraces live', async () => {
  await page.goto(server.url);
  await ready();
  // A picture of two objects: a large disc on the left, a smaller square on the right.
  await page.evaluate(async () => {
    const canvas = new OffscreenCanvas(320, 240);
    const c = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d'));
    c.fillStyle = '#fff';
    c.fillRect(0, 0, 320, 240);
    c.fillStyle = '#000';
    c.beginPath();
    c.arc(90, 120, 70, 0, 2 * Math.PI);
    c.fill();
    c.fillRect(230, 90, 60, 60);
    const blob = await canvas.convertToBlob({ type: 'image/png' });
    const data = new DataTransfer();
    data.items.add(new File([blob], 'two-objects.png', { type: 'image/png' }));
    document
      .querySelector('#preview-a')
      ?.dispatchEvent(
        new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }),
      );
  });
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-a')).value === '',
  );
  const red = /** @type {[number, number, number]} */ ([200, 45, 45]);
  const largest = await colourHalves('#preview-a', red);
  assert.ok(largest.left > 10 * largest.right, 'the largest object was not traced first');
  // The pane says that the square was left out, and how to trace it.
  assert.match(
    (await page.textContent('#info-a')) ?? '',
    /^\d+ nodes · 1 other object left out: click one to trace it$/,
  );
  // A click on the square picks it instead.
  const box = await page.locator('#preview-a').boundingBox();
  assert.ok(box);
  const scale = box.width / 320;
  await page.click('#preview-a', { position: { x: 260 * scale, y: 120 * scale } });
  await page.waitForFunction(
    ([sel]) => {
      const { data, width } = pixelsOf(sel);
      const p = data.subarray(4 * (90 * width + 260));
      return (p[0] ?? 0) > 150 && (p[1] ?? 255) < 100;
    },
    ['#preview-a'],
  );
  const picked = await colourHalves('#preview-a', red);
  assert.ok(picked.right > 10 * picked.left, 'the click did not pick the square');
  assert.match((await page.textContent('#info-a')) ?? '', /1 other object left out/);
  await shot('11-picked-object');

  // Paste into pane B, then move its threshold slider: each position is traced at once.
  const jpeg = [...readFileSync(`${FIXTURES}dark_blob_noisy.jpg`)];
  await page.evaluate((bytes) => {
    const data = new DataTransfer();
    data.items.add(new File([new Uint8Array(bytes)], 'blob.jpg', { type: 'image/jpeg' }));
    document
      .querySelector('#preview-b')
      ?.dispatchEvent(
        new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }),
      );
  }, jpeg);
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-b')).value === '',
  );
  await page.selectOption('#threshold-mode-b', 'level');
  await page.waitForFunction(
    () => !(/** @type {HTMLInputElement} */ (document.querySelector('#threshold-b')).disabled),
  );
  const otsu = await census('#preview-b');
  await page.locator('#threshold-b').fill('220');
  await page.waitForFunction((h) => {
    const { data } = pixelsOf('#preview-b');
    let hash = 0;
    for (let i = 0; i < data.length; i += 4)
      hash = (hash * 31 + (data[i] ?? 0) + (data[i + 1] ?? 0) * 7 + (data[i + 2] ?? 0) * 13) >>> 0;
    return hash !== h;
  }, otsu.hash);
  await shot('12-threshold');
});

test('a click with a tolerance picks a photo-like object by colour; a failed pick keeps the outline', async () => {
  await page.goto(server.url);
  await ready();
  // photo_like.jpg (tests/fixtures/README.md): 200 × 150, an orange blob of radius about 48 px
  // about (104.3, 76.6) on a textured green ground; the preview shows it at 1.6× (320 × 240).
  await page.setInputFiles('#file-a', `${FIXTURES}photo_like.jpg`);
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-a')).value === '',
  );
  await page.selectOption('#threshold-mode-a', 'pick');
  await page.waitForFunction(
    () => !(/** @type {HTMLInputElement} */ (document.querySelector('#tolerance-a')).disabled),
  );
  await page.locator('#tolerance-a').fill('25');
  /** @param {number} x @param {number} y canvas pixel */
  const pixel = (x, y) =>
    page.evaluate(
      ([x, y]) => [
        ...pixelsOf('#preview-a').data.subarray(4 * (y * 320 + x), 4 * (y * 320 + x) + 3),
      ],
      [x, y],
    );
  const centre = await pixel(167, 123);
  const corner = await pixel(12, 12);
  const before = await census('#preview-a');
  const box = await page.locator('#preview-a').boundingBox();
  assert.ok(box);
  const scale = box.width / 320;
  // Image pixel (100, 70), on the object.
  await page.click('#preview-a', { position: { x: 160 * scale, y: 112 * scale } });
  await page.waitForFunction((h) => {
    const { data } = pixelsOf('#preview-a');
    let hash = 0;
    for (let i = 0; i < data.length; i += 4)
      hash = (hash * 31 + (data[i] ?? 0) + (data[i + 1] ?? 0) * 7 + (data[i + 2] ?? 0) * 13) >>> 0;
    return hash !== h;
  }, before.hash);
  assert.equal(await page.isHidden('#error-a'), true, (await page.textContent('#error-a')) ?? '');
  assert.match((await page.textContent('#info-a')) ?? '', /^60 nodes/);
  // The picked region is shaded over the preview: the object's middle, not the background.
  const shaded = await pixel(167, 123);
  assert.ok(
    shaded.some((v, i) => Math.abs(v - (centre[i] ?? 0)) > 20),
    `the object is not shaded: ${centre} → ${shaded}`,
  );
  assert.deepEqual(await pixel(12, 12), corner, 'the background was shaded');
  await shot('13-colour-pick');

  // Tolerance 0 picks nothing: the error is said beside the pane and the outline stays.
  const picked = await census('#preview-a');
  await page.locator('#tolerance-a').fill('0');
  await page.waitForSelector('#error-a:not([hidden])');
  assert.match((await page.textContent('#error-a')) ?? '', /nothing is picked/);
  assert.equal((await census('#preview-a')).hash, picked.hash, 'the outline was lost');
});

/** The number of pairs the matches view reports. */
async function pairCount() {
  const text = (await page.textContent('#match-info')) ?? '';
  return Number(/(\d+) pairs/.exec(text)?.[1] ?? NaN);
}

/** Canvas coordinates of the centre of a node square of colour `rgb` in the matches view. */
/** @param {[number, number, number]} rgb */
function nodeAt(rgb) {
  return page.evaluate(([r, g, b]) => {
    const { data, width, height } = pixelsOf('#matches');
    const is = (/** @type {number} */ x, /** @type {number} */ y) => {
      const i = 4 * (y * width + x);
      const d =
        Math.abs((data[i] ?? 0) - r) +
        Math.abs((data[i + 1] ?? 0) - g) +
        Math.abs((data[i + 2] ?? 0) - b);
      return d < 30;
    };
    // A node is drawn as a filled 5 × 5 square, its edge pixels blended by antialiasing.
    for (let y = 1; y < height - 1; y++)
      for (let x = 1; x < width - 1; x++) {
        let full = true;
        for (let dy = -1; dy <= 1 && full; dy++)
          for (let dx = -1; dx <= 1 && full; dx++) full = is(x + dx, y + dy);
        if (full) return { x, y, width };
      }
    return null;
  }, rgb);
}

test('clicks and node numbers pair and unpair nodes in the matches view', async () => {
  await page.goto(server.url);
  await ready();
  await page.click('#tab-matches');
  await page.waitForFunction(() =>
    /\d+ pairs, modal/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
  // By keyboard: type the two node numbers and press the button. Node 0 of A with the node of
  // B half its contour away, which no modal matching pairs (node 0 of each may well be paired:
  // the first press would then unpair it).
  const opposite = Math.floor((Number(await page.getAttribute('#pair-j', 'max')) + 1) / 2);
  assert.ok(opposite > 0, 'B has no nodes to pair');
  await page.focus('#pair-i');
  await page.keyboard.type('0');
  await page.keyboard.press('Tab');
  await page.keyboard.type(String(opposite));
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() =>
    /edited by hand/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
  const paired = await pairCount();
  await page.keyboard.press('Enter');
  await page.waitForFunction(
    (n) => document.querySelector('#match-info')?.textContent?.startsWith(`${n - 1} pairs`),
    paired,
  );
  // A node out of range is refused beside the controls.
  await page.fill('#pair-i', '100000');
  await page.click('#pair-add');
  await page.waitForSelector('#match-error:not([hidden])');
  assert.match((await page.textContent('#match-error')) ?? '', /node of A must be/);
  assert.equal(await pairCount(), paired - 1);

  // By mouse: a node of A, then a node of B. Pairing two nodes that have partners already
  // replaces their pairs, so the count may stay as it was: what must change is the pairs.
  const savedPairs = () =>
    page.evaluate(() =>
      JSON.stringify(JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.pairs),
    );
  const before = await savedPairs();
  const a = await nodeAt([200, 45, 45]);
  const b = await nodeAt([30, 90, 200]);
  assert.ok(a && b, 'no node squares drawn');
  const box = await page.locator('#matches').boundingBox();
  assert.ok(box);
  const scale = box.width / a.width;
  await page.click('#matches', { position: { x: a.x * scale, y: a.y * scale } });
  await page.click('#matches', { position: { x: b.x * scale, y: b.y * scale } });
  await page.waitForFunction(
    (old) =>
      JSON.stringify(JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.pairs) !==
      old,
    before,
  );
  await shot('13-matches-edited');
  await page.click('#auto-match');
  await page.waitForFunction(() =>
    /pairs, modal/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
});

test('parameters out of range are refused beside their field and change nothing', async () => {
  await page.goto(server.url);
  await ready();
  const stored = () =>
    page.evaluate(() =>
      JSON.stringify(JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.config),
    );
  await page.fill('#param-k', '2');
  await page.dispatchEvent('#param-k', 'change');
  const config = await stored();
  assert.notEqual(config, undefined);
  const cases = [
    ['param-material-nu', '0.7'],
    ['param-material-E', '0'],
    ['param-sigma-factor', 'wide'],
    ['param-max_steps', '2.5'],
    ['param-k', '-1'],
    ['param-dt', ''],
  ];
  for (const [id, bad] of cases) {
    const good = await page.inputValue(`#${id}`);
    await page.fill(`#${id}`, bad);
    await page.dispatchEvent(`#${id}`, 'change');
    await page.waitForSelector(`#${id}-error:not([hidden])`);
    const message = (await page.textContent(`#${id}-error`)) ?? '';
    assert.ok(message.length > 10, `${id} = “${bad}”: no message`);
    assert.equal(await stored(), config, `${id} = “${bad}” changed the session`);
    await page.fill(`#${id}`, good);
    await page.dispatchEvent(`#${id}`, 'change');
    await page.waitForSelector(`#${id}-error[hidden]`, { state: 'attached' });
  }
  // A mode the shape does not have: the core's message beside the mode field.
  await page.click('#tab-modes');
  await page.fill('#mode-index', '100000');
  await page.dispatchEvent('#mode-index', 'change');
  await page.waitForFunction(() =>
    /mode/.test(document.querySelector('#mode-error')?.textContent ?? ''),
  );
  await shot('14-bad-parameters');
});

test('a long morph shows its progress and can be cancelled', async () => {
  await page.goto(server.url);
  await ready();
  // Images traced at 300 nodes and the step limit at its maximum, no settling phase to land
  // the shape early: each of the 10 000 steps superposes 600 modes, so the morph outlasts the
  // cancel by far on any machine.
  await page.setInputFiles('#file-a', `${FIXTURES}ellipse.png`);
  await page.setInputFiles('#file-b', `${FIXTURES}star.png`);
  for (const side of ['a', 'b']) {
    await page.waitForFunction(
      (s) =>
        /** @type {HTMLSelectElement} */ (document.querySelector(`#example-${s}`)).value === '',
      side,
    );
    await page.fill(`#nodes-${side}`, '300');
    await page.dispatchEvent(`#nodes-${side}`, 'change');
    await page.waitForFunction(
      (s) => document.querySelector(`#info-${s}`)?.textContent?.startsWith('300 nodes') ?? false,
      side,
    );
  }
  await page.waitForFunction(
    () => /\d+ pairs/.test(document.querySelector('#match-info')?.textContent ?? ''),
    undefined,
    { timeout: 60_000 },
  );
  await setParams({
    'param-max_steps': '10000',
    'param-stop_mean': '',
    'param-equilibrium': '0',
  });
  // Without the settling phase and without the self-contact, whose contact steps can end where
  // they began (an equilibrium even at 0 px: this pair's did after 25 steps with the former
  // step limit), so that the morph runs long enough to be cancelled.
  await page.uncheck('#param-settle');
  await page.uncheck('#param-self_contact');
  // The first morph of two images shows the Images tab; the mode's is the one watched here.
  await page.click('#tab-modes');
  await page.click('#run');
  await page.waitForFunction(
    () => /** @type {HTMLProgressElement} */ (document.querySelector('#progress')).value > 0,
    undefined,
    { timeout: 60_000 },
  );
  assert.match((await page.textContent('#run-info')) ?? '', /^step \d+/);
  await page.click('#cancel');
  await page.waitForFunction(
    () => document.querySelector('#run-info')?.textContent === 'cancelled',
  );
  assert.equal(await page.isEnabled('#run'), true);
  // The mode view, whose pending request the cancel dropped, moves on. The restarted worker
  // solves the 300-node shape's modes again first: seconds on a loaded machine.
  const mode = (await census('#mode')).hash;
  let moved = false;
  for (let i = 0; i < 100 && !moved; i++) {
    await page.waitForTimeout(200);
    moved = (await census('#mode')).hash !== mode;
  }
  assert.ok(moved, 'the mode view stopped after the cancel');
  // The restarted core serves the next morph.
  await page.fill('#param-max_steps', '5');
  await page.dispatchEvent('#param-max_steps', 'change');
  await morph();
  assert.match((await page.textContent('#run-info')) ?? '', /5 steps/);
});

test('controls are labelled, keyboard operable, readable; the CSP allows no remote origin', async () => {
  await page.goto(server.url);
  await ready();
  const unnamed = await page.evaluate(() =>
    [...document.querySelectorAll('input, select, button, textarea, [tabindex]')]
      .filter((e) => {
        const named =
          e.getAttribute('aria-label') ||
          e.getAttribute('aria-labelledby') ||
          (e.id && document.querySelector(`label[for="${e.id}"]`)) ||
          e.closest('label') ||
          (e.tagName === 'BUTTON' && e.textContent?.trim());
        return !named;
      })
      .map((e) => e.outerHTML.slice(0, 80)),
  );
  assert.deepEqual(unnamed, [], 'controls without a label');
  // WCAG contrast of every visible text against the background behind it.
  const faint = await page.evaluate(() => {
    const rgb = (/** @type {string} */ c) => (c.match(/[\d.]+/g) ?? []).map(Number);
    const lum = (/** @type {number[]} */ [r = 0, g = 0, b = 0]) => {
      const f = (/** @type {number} */ v) => {
        const s = v / 255;
        return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
      };
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const background = (/** @type {Element | null} */ e) => {
      for (; e; e = e.parentElement) {
        const c = rgb(getComputedStyle(e).backgroundColor);
        if (c.length === 3 || (c.length === 4 && (c[3] ?? 0) > 0.9)) return c;
      }
      return [255, 255, 255];
    };
    /** @type {string[]} */
    const bad = [];
    for (const e of document.querySelectorAll('body *')) {
      const text = [...e.childNodes].some((n) => n.nodeType === 3 && n.textContent?.trim());
      if (!text || !(/** @type {HTMLElement} */ (e).offsetParent)) continue;
      const style = getComputedStyle(e);
      const [l1, l2] = [lum(rgb(style.color)), lum(background(e))];
      const ratio = (Math.max(l1, l2) + 0.05) / (Math.min(l1, l2) + 0.05);
      const large = parseFloat(style.fontSize) >= 24;
      const disabled = /** @type {HTMLButtonElement} */ (e).disabled === true;
      if (!disabled && ratio < (large ? 3 : 4.5))
        bad.push(
          `${e.tagName}#${e.id} “${e.textContent?.trim().slice(0, 30)}” ${ratio.toFixed(2)}`,
        );
    }
    return bad;
  });
  assert.deepEqual(faint, [], 'text below the WCAG AA contrast');
  // Every option of every visible drop-down can be read whole: the box is at least as wide as
  // its longest label in the box's own font, plus the padding and the arrow (about 1.2 em).
  const clipped = await page.evaluate(() => {
    const ctx = document.createElement('canvas').getContext('2d');
    if (!ctx) return ['no 2D context'];
    return [...document.querySelectorAll('select')]
      .filter((s) => s.offsetParent)
      .flatMap((s) => {
        const style = getComputedStyle(s);
        ctx.font = style.font;
        const text = Math.max(...[...s.options].map((o) => ctx.measureText(o.text).width));
        const needed = text + parseFloat(style.fontSize) * 1.2;
        const width = s.getBoundingClientRect().width;
        return width + 0.5 < needed
          ? [`#${s.id} ${width.toFixed(0)} < ${needed.toFixed(0)} px`]
          : [];
      });
  });
  assert.deepEqual(clipped, [], 'drop-downs narrower than their options');
  // The policy names no origin but the page's own.
  const policy =
    (await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content')) ?? '';
  const sources = policy.split(';').flatMap((d) => d.trim().split(/\s+/).slice(1));
  const allowed = ["'self'", "'none'", "'wasm-unsafe-eval'", 'data:', 'blob:'];
  assert.deepEqual(
    sources.filter((s) => !allowed.includes(s)),
    [],
    `remote sources in ${policy}`,
  );
  assert.match(policy, /default-src 'self'/);
  // Keyboard alone: Tab to Run, Enter, then the arrow keys scrub the morph.
  for (let i = 0; i < 200; i++) {
    await page.keyboard.press('Tab');
    if ((await page.evaluate(() => document.activeElement?.id)) === 'run') break;
  }
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'run');
  await page.keyboard.press('Enter');
  await page.waitForSelector('#view[data-step]', { timeout: 120_000 });
  await page.waitForFunction(
    () => !(/** @type {HTMLButtonElement} */ (document.querySelector('#play')).disabled),
  );
  await page.focus('#play');
  await page.keyboard.press('Space');
  await page.focus('#scrub');
  await page.keyboard.press('Home');
  await page.waitForFunction(
    () => document.querySelector('#view')?.getAttribute('data-step') === '0',
  );
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(
    () => document.querySelector('#view')?.getAttribute('data-step') === '1',
  );
  await shot('15-keyboard');
});

test('a contour drawn by hand becomes the shape of its pane', async () => {
  await page.goto(server.url);
  await ready();
  await page.click('#draw-a');
  // Drawing is said by the pressed button and the hint under the preview; nothing is cut.
  assert.equal(await page.getAttribute('#draw-a', 'aria-pressed'), 'true');
  assert.match((await page.textContent('#hint-a')) ?? '', /Drag on the preview/);
  assert.deepEqual(await clippedText(), []);
  const box = await page.locator('#preview-a').boundingBox();
  assert.ok(box);
  const [cx, cy, r] = [box.x + box.width / 2, box.y + box.height / 2, box.height / 3];
  await page.mouse.move(cx + r, cy);
  await page.mouse.down();
  for (let k = 1; k <= 48; k++) {
    const t = (2 * Math.PI * k) / 48;
    await page.mouse.move(cx + r * Math.cos(t), cy + 0.6 * r * Math.sin(t));
  }
  await page.mouse.up();
  await page.waitForFunction(
    () => /** @type {HTMLSelectElement} */ (document.querySelector('#example-a')).value === '',
  );
  assert.equal(await page.isVisible('#error-a'), false);
  assert.equal(await nodesOf('a'), 60);
  await page.waitForFunction(() =>
    /\d+ pairs, modal/.test(document.querySelector('#match-info')?.textContent ?? ''),
  );
  await shot('16-drawn');
});

/**
 * The visible text elements of the page (or of `frame`) whose text is cut: wider or taller
 * than their box shows, or outside the section, panel or frame they belong to.
 * @param {import('playwright-core').Page | import('playwright-core').Frame} [frame]
 */
function clippedText(frame = page) {
  return frame.evaluate(() => {
    const out = [];
    const texts =
      'h1, h2, label, button, p, span, output, legend, summary, figcaption, option:checked';
    for (const e of /** @type {NodeListOf<HTMLElement>} */ (document.querySelectorAll(texts))) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.height === 0 || !e.textContent?.trim()) continue;
      if (e.closest('.visually-hidden, [hidden], details:not([open]) > :not(summary)')) continue;
      const name = `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''} “${e.textContent.trim().slice(0, 30)}”`;
      if (e.scrollWidth > e.clientWidth + 1 && getComputedStyle(e).overflowX !== 'visible')
        out.push(`${name}: ${e.scrollWidth} > ${e.clientWidth} px wide`);
      const box = (
        e.closest('main > section, main > aside, [role="tabpanel"], main') ?? document.body
      ).getBoundingClientRect();
      if (r.left < box.left - 0.5 || r.right > box.right + 0.5 || r.right > window.innerWidth + 0.5)
        out.push(
          `${name}: ${r.left.toFixed(0)}..${r.right.toFixed(0)} outside ${box.left.toFixed(0)}..${box.right.toFixed(0)}`,
        );
    }
    // A text field whose value is wider than the field shows it cut (Young's modulus had
    // shown 1080000 of 1080000000).
    for (const e of /** @type {NodeListOf<HTMLInputElement>} */ (
      document.querySelectorAll('input[type="text"], input:not([type])')
    )) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || !e.value || e.closest('.visually-hidden, [hidden], details:not([open])'))
        continue;
      if (e.scrollWidth > e.clientWidth + 1)
        out.push(`input#${e.id} “${e.value}”: ${e.scrollWidth} > ${e.clientWidth} px wide`);
    }
    return out;
  });
}

/** The page-space box of `selector`, or fails. @param {string} selector */
async function boxOf(selector) {
  const box = await page.locator(selector).boundingBox();
  assert.ok(box, `${selector} has no box`);
  return box;
}

test('at 1280 × 800 the first screen holds both inputs, a large morph, its controls and status', async () => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(server.url);
  await ready();
  // The page runs the morph by itself at once.
  await page.waitForSelector('#view[data-step]', { timeout: 60_000 });
  const inside = async (/** @type {string} */ selector) => {
    const b = await boxOf(selector);
    assert.ok(b.y >= 0 && b.y + b.height <= 800, `${selector} is off the first screen: ${b.y}`);
    assert.ok(b.x >= 0 && b.x + b.width <= 1280, `${selector} is off the first screen: ${b.x}`);
    return b;
  };
  for (const s of ['#preview-a', '#preview-b', '#run', '#run-info', '#play', '#scrub', '#view'])
    await inside(s);
  const view = await inside('#view');
  assert.ok(view.width >= 0.6 * 1280, `the morph view is ${view.width} px wide`);
  // Playing by itself: the step shown moves without a click.
  const shown = await page.getAttribute('#view', 'data-step');
  await page.waitForFunction(
    (s) => document.querySelector('#view')?.getAttribute('data-step') !== s,
    shown,
  );
  assert.deepEqual(await clippedText(), []);
  assert.match((await page.textContent('#run-info')) ?? '', /steps?, stopped by/);
  // The teaching views are tabs beside the morph: one click away, no scrolling down the page.
  for (const [tab, panel] of [
    ['#tab-energy', '#chart'],
    ['#tab-matches', '#matches'],
    ['#tab-modes', '#mode'],
    ['#tab-affinity', '#heatmap'],
  ]) {
    await page.click(tab);
    assert.equal(await page.isVisible(panel), true, `${tab} does not show ${panel}`);
  }
  // The tabs answer the arrow keys, Home and End.
  await page.focus('#tab-energy');
  await page.click('#tab-energy');
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.getAttribute('#tab-images', 'aria-selected'), 'true');
  await page.keyboard.press('End');
  assert.equal(await page.getAttribute('#tab-affinity', 'aria-selected'), 'true');
  await page.keyboard.press('Home');
  assert.equal(await page.getAttribute('#tab-energy', 'aria-selected'), 'true');
  assert.equal(await page.isVisible('#panel-affinity'), false);
  await shot('20-studio-1280x800');
});

test('at 390 px wide everything stacks and nothing overflows', async () => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(server.url);
  await ready();
  await page.waitForSelector('#view[data-step]', { timeout: 60_000 });
  const wide = await page.evaluate(() => {
    const out = [];
    for (const e of document.querySelectorAll('body *')) {
      const r = e.getBoundingClientRect();
      if (r.width > 0 && (r.right > window.innerWidth + 0.5 || r.left < -0.5))
        out.push(`${e.tagName.toLowerCase()}#${e.id} ${r.left.toFixed(0)}..${r.right.toFixed(0)}`);
    }
    return { out, scroll: document.documentElement.scrollWidth };
  });
  assert.ok(wide.scroll <= 390, `the page scrolls sideways: ${wide.scroll} px`);
  assert.deepEqual(wide.out, []);
  assert.deepEqual(await clippedText(), []);
  // Stacked: the shapes, then the morph, then the parameters.
  const [inputs, run, params] = [
    await boxOf('.inputs'),
    await boxOf('.run'),
    await boxOf('.params'),
  ];
  assert.ok(inputs.y < run.y && run.y < params.y);
  await shot('21-phone-390');
});

test('a changed parameter re-runs a quick morph by itself, keeping the step’s place in t', async () => {
  await page.goto(server.url);
  await ready();
  // The page's own first run, counted on the view.
  await page.waitForSelector('#view[data-run="1"]', { timeout: 60_000 });
  await page.click('#play'); // pause the autoplay
  const steps = Number(await page.getAttribute('#scrub', 'max'));
  const half = Math.round(steps / 2);
  await page.fill('#scrub', String(half));
  await page.dispatchEvent('#scrub', 'input');
  await page.waitForSelector(`#view[data-step="${half}"]`);
  // k four times larger, and no click on Run: the morph runs again once the change rests.
  const status = await page.textContent('#run-info');
  await page.fill('#param-k', String(4 * Number(await page.inputValue('#param-k'))));
  await page.dispatchEvent('#param-k', 'change');
  await page.waitForSelector('#view[data-run="2"]', { timeout: 30_000 });
  assert.notEqual(await page.textContent('#run-info'), status, 'the stop status did not change');
  const after = Number(await page.getAttribute('#scrub', 'max'));
  await page.waitForSelector(`#view[data-step="${Math.round((half / steps) * after)}"]`);
  assert.equal(await page.textContent('#play'), 'Play', 'a paused morph stays paused');
  assert.match((await page.textContent('#run-info')) ?? '', /steps?, stopped by/);
  // With Live off, a change drops the morph and waits for Run.
  await page.uncheck('#live');
  await page.fill('#param-k', String(Number(await page.inputValue('#param-k')) / 4));
  await page.dispatchEvent('#param-k', 'change');
  await page.waitForFunction(() => document.querySelector('#run-info')?.textContent === '');
  assert.equal(await page.isDisabled('#play'), true);
  assert.equal(await page.getAttribute('#view', 'data-run'), '2');
});

test('no unchanged shape is solved twice: rematch, re-runs, the mode view and an export', async () => {
  await page.goto(server.url);
  await ready();
  await page.waitForSelector('#view[data-run="1"]', { timeout: 60_000 });
  // Loading solved A and B for the matching, whose model of A the run takes (one σ for both).
  const loaded = Number(await page.getAttribute('#view', 'data-solves'));
  assert.equal(loaded, 2, `${loaded} solves to load`);
  // The mode view of A, drawn from the modes the run prepared (A's model beside B).
  await page.click('#tab-modes');
  for (let tries = 0; ; tries++) {
    const c = await census('#mode');
    if (c.ink > 0.005 * c.pixels) break;
    assert.ok(tries < 100, 'the mode view stays blank');
    await page.waitForTimeout(100);
  }
  // Another matching method: a rematch and a live re-run.
  await page.selectOption('#param-matching-method', 'optimal');
  await page.waitForSelector('#view[data-run="2"]', { timeout: 30_000 });
  // Another k: a live re-run.
  await page.fill('#param-k', String(2 * Number(await page.inputValue('#param-k'))));
  await page.dispatchEvent('#param-k', 'change');
  await page.waitForSelector('#view[data-run="3"]', { timeout: 30_000 });
  await downloaded('button[data-export="gif"]');
  await page.click('#run');
  await page.waitForSelector('#view[data-run="4"]', { timeout: 30_000 });
  assert.equal(Number(await page.getAttribute('#view', 'data-solves')), loaded);
});

test('the views draw at the device pixel ratio', async () => {
  await page.goto(server.url);
  await ready();
  const dense = await browser.newContext({
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 2,
  });
  try {
    const p = await dense.newPage();
    await p.goto(server.url);
    await p.waitForSelector('#view[data-step]', { timeout: 60_000 });
    const sizes = await p.evaluate(() =>
      ['#view', '#chart'].map((s) => {
        const c = /** @type {HTMLCanvasElement} */ (document.querySelector(s));
        const r = c.getBoundingClientRect();
        return { s, bitmap: [c.width, c.height], css: [r.width, r.height] };
      }),
    );
    for (const { s, bitmap, css } of sizes) {
      assert.ok(Math.abs(bitmap[0] - 2 * css[0]) <= 1, `${s}: ${JSON.stringify({ bitmap, css })}`);
      assert.ok(Math.abs(bitmap[1] - 2 * css[1]) <= 1, `${s}: ${JSON.stringify({ bitmap, css })}`);
    }
  } finally {
    await dense.close();
  }
});

/** axe-core's source, run in the page by the DevTools protocol (the page's CSP refuses inline
 * scripts, rightly). */
const AXE = readFileSync(fileURLToPath(import.meta.resolve('axe-core/axe.min.js')), 'utf8');

/** The serious and critical accessibility violations axe-core finds in the page as shown. */
async function axeViolations() {
  await page.evaluate(AXE);
  return page.evaluate(async () => {
    // @ts-expect-error: axe is the global the source above defines.
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return /** @type {{ id: string, impact: string, nodes: { target: string[] }[] }[]} */ (
      result.violations
    )
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}

test('axe-core finds no serious or critical violation on the page, its tabs and the embed', async () => {
  await page.goto(server.url);
  await ready();
  await page.waitForSelector('#view[data-run="1"]', { timeout: 60_000 });
  const found = [];
  for (const tab of ['#tab-energy', '#tab-images', '#tab-matches', '#tab-modes', '#tab-affinity']) {
    await page.click(tab);
    found.push(...(await axeViolations()).map((v) => `${tab}: ${v}`));
  }
  await page.goto(`${server.url}embed.html?example=circle-to-ellipse&controls=1`);
  await page.waitForSelector('main[data-state="ready"]', { timeout: 60_000 });
  found.push(...(await axeViolations()).map((v) => `embed: ${v}`));
  await page.goto(`${server.url}demo.html`);
  await page.frameLocator('#viewer >> iframe').locator('main[data-state="ready"]').waitFor({
    timeout: 60_000,
  });
  found.push(...(await axeViolations()).map((v) => `demo: ${v}`));
  assert.deepEqual(found, []);
});

/** The nodes of pane `side`'s shape as the session keeps it. @param {string} side */
function sessionNodes(side) {
  return page.evaluate((s) => {
    const session = JSON.parse(localStorage.getItem('physmorph.session') ?? 'null');
    return /** @type {[number, number][]} */ (session?.[s]?.input?.shape?.nodes ?? []);
  }, side);
}

/** The bounding box of `nodes`. @param {[number, number][]} nodes */
function bounds(nodes) {
  const xs = nodes.map((p) => p[0]);
  const ys = nodes.map((p) => p[1]);
  return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
}

test('an SVG file, a pasted path and a pasted SVG become shapes; an SVG without an outline is refused', async () => {
  await page.goto(server.url);
  await ready();
  // drop.svg: an open stem (passed over), then a drop drawn with two cubics about the origin,
  // moved to (80, 60) and scaled 1.5 by its group: from y = 60 − 1.5·30 to 60 + 1.5·25.
  await page.setInputFiles('#file-a', `${FIXTURES}drop.svg`);
  await page.waitForFunction(
    () =>
      JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.a?.input?.name ===
      'drop.svg',
  );
  let nodes = await sessionNodes('a');
  // Node by node where the command line puts them (usvg): within 0.05 px, for usvg's f32
  // coordinates and its 64 chords a cubic against the browser's 4096 samples (0.007 measured).
  const cli = JSON.parse(readFileSync(`${FIXTURES}drop_svg_60.json`, 'utf8')).nodes;
  assert.equal(nodes.length, cli.length);
  nodes.forEach(([x, y], i) => {
    const [u, v] = cli[i];
    assert.ok(Math.hypot(x - u, y - v) < 0.05, `node ${i}: ${[x, y]} against ${[u, v]}`);
  });
  // Path data pasted on the preview: a 40 × 20 rectangle at (100, 50).
  const paste = (/** @type {string} */ text) =>
    page.evaluate((t) => {
      const data = new DataTransfer();
      data.setData('text/plain', t);
      const target = /** @type {HTMLElement} */ (document.querySelector('#preview-b'));
      target.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
    }, text);
  await paste('M 100 50 h 40 v 20 h -40 z');
  await page.waitForFunction(
    () =>
      JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.b?.input?.name ===
      'pasted path',
  );
  nodes = await sessionNodes('b');
  assert.deepEqual(
    bounds(nodes).map((v) => Math.round(v)),
    [100, 50, 140, 70],
  );
  // Both panes now hold SVG shapes: they morph.
  await morph();
  // A pasted SVG document, its circle under a viewBox that doubles it.
  await paste(
    '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200" viewBox="0 0 100 100"><circle cx="50" cy="50" r="20"/></svg>',
  );
  await page.waitForFunction(
    () =>
      JSON.parse(localStorage.getItem('physmorph.session') ?? 'null')?.b?.input?.name ===
      'pasted SVG',
  );
  nodes = await sessionNodes('b');
  for (const [x, y] of nodes) assert.ok(Math.abs(Math.hypot(x - 100, y - 100) - 40) < 0.05);
  // Nothing closed to take: said, and the pane keeps its shape.
  await page.setInputFiles('#file-b', {
    name: 'line.svg',
    mimeType: 'image/svg+xml',
    buffer: Buffer.from('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L 9 9"/></svg>'),
  });
  await page.waitForSelector('#error-b:not([hidden])');
  assert.match((await page.textContent('#error-b')) ?? '', /line\.svg: .*no closed path/);
  assert.equal((await sessionNodes('b')).length, nodes.length);
  // Chromium's XML parser reports a broken document as a <parsererror> with inline styles of
  // its own, which the page's CSP refuses on the console: expected here, and only here.
  const seen = problems.length;
  await page.setInputFiles('#file-b', {
    name: 'broken.svg',
    mimeType: 'image/svg+xml',
    buffer: Buffer.from('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L 9 9 Z"'),
  });
  await page.waitForFunction(() =>
    /broken\.svg: the SVG cannot be read/.test(
      document.querySelector('#error-b')?.textContent ?? '',
    ),
  );
  problems = [
    ...problems.slice(0, seen),
    ...problems.slice(seen).filter((p) => !/Applying inline style violates/.test(p)),
  ];
});

test('the embed morphs two SVG paths given by the URL and by the element’s attributes', async () => {
  const a = encodeURIComponent('M 0 0 H 120 V 80 H 0 Z');
  const b = encodeURIComponent('M 60 -20 L 130 90 L -10 90 Z');
  await page.goto(`${server.url}embed.html?shape-a=${a}&shape-b=${b}&nodes=40`);
  await page.waitForSelector('main[data-state="ready"]', { timeout: 60_000 });
  await page.waitForSelector('#view[data-step]');
  assert.match((await page.textContent('#status')) ?? '', /steps?, stopped by/);
  // One path alone, or a broken one: said on the status line.
  await page.goto(`${server.url}embed.html?shape-a=${a}`);
  await page.waitForSelector('main[data-state="error"]');
  assert.match((await page.textContent('#status')) ?? '', /both shape-a and shape-b/);
  await page.goto(`${server.url}embed.html?shape-a=${a}&shape-b=M0,0L5`);
  await page.waitForSelector('main[data-state="error"]');
  assert.match((await page.textContent('#status')) ?? '', /shape-b: .*closed path/);
  // Chromium's own report of the malformed path data on the console, expected here.
  problems = problems.filter((p) => !/<path> attribute d: .*"M0,0L5"/.test(p));
  // The custom element passes its attributes on.
  await page.goto(`${server.url}demo.html`);
  await page.evaluate(
    ([pa, pb]) => {
      const v = document.createElement('physmorph-viewer');
      v.id = 'paths';
      v.setAttribute('shape-a', pa);
      v.setAttribute('shape-b', pb);
      v.setAttribute('nodes', '30');
      document.body.append(v);
    },
    [decodeURIComponent(a), decodeURIComponent(b)],
  );
  const frame = page.frameLocator('#paths >> iframe');
  await frame.locator('main[data-state="ready"]').waitFor({ timeout: 60_000 });
  await frame.locator('#view[data-step]').waitFor();
});

test('a pinned run plays beside the next one; the paper’s experiments replay as comparisons', async () => {
  await page.goto(server.url);
  await ready();
  await page.waitForSelector('#view[data-run="1"]', { timeout: 60_000 });
  const k = await page.inputValue('#param-k');
  await page.click('#pin');
  await page.waitForSelector('#pinned-figure:not([hidden])');
  assert.equal(await page.getAttribute('#pin', 'aria-pressed'), 'true');
  assert.match(
    (await page.textContent('#pinned-info')) ?? '',
    /^Pinned: \d+ steps?, stopped by .*the same parameters/,
  );
  // A changed parameter runs again beside the pinned run, which says how it differs.
  await page.fill('#param-k', String(2 * Number(k)));
  await page.dispatchEvent('#param-k', 'change');
  await page.waitForSelector('#view[data-run="2"]', { timeout: 30_000 });
  await page.waitForFunction(
    (old) => (document.querySelector('#pinned-info')?.textContent ?? '').includes(`k = ${old}`),
    k,
  );
  const pinned = await census('#view-pinned');
  assert.ok(pinned.ink > 0.005 * pinned.pixels, 'the pinned run is not drawn');
  const [view, other] = [await boxOf('#view'), await boxOf('#view-pinned')];
  assert.ok(other.x + other.width <= view.x + 1, 'the pinned run is not beside the current one');
  await shot('22-compare');
  await page.click('#pin');
  await page.waitForSelector('#pinned-figure', { state: 'hidden' });
  // The paper's figs. 11-12: k = 30 pinned against k = 60, on the square into the flower.
  await page.selectOption('#experiment', 'figs-11-12');
  await page.waitForFunction(
    () => (document.querySelector('#pinned-info')?.textContent ?? '').includes('k = 30'),
    undefined,
    { timeout: 60_000 },
  );
  await page.waitForFunction(
    () => !(/** @type {HTMLSelectElement} */ (document.querySelector('#experiment')).disabled),
  );
  assert.equal(await page.inputValue('#param-k'), '60');
  assert.equal(await page.inputValue('#pair'), 'square-to-flower');
  const current = /^(\d+) steps?, stopped by/.exec((await page.textContent('#run-info')) ?? '');
  const before = /^Pinned: (\d+) steps?/.exec((await page.textContent('#pinned-info')) ?? '');
  assert.ok(current && before, 'no step counts shown');
  assert.notEqual(current[1], before[1], 'k = 30 and k = 60 took as many steps');
  assert.deepEqual(await clippedText(), []);
  await shot('23-figs-11-12');
});
