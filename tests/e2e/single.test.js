// @ts-check
// The single-file build (web/dist-single/index.html) opened straight from disk: the page,
// its worker and the wasm all come from that one file, and nothing else is requested.

import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { after, before, test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARTIFACTS = fileURLToPath(new URL('./artifacts/', import.meta.url));
const PAGE = pathToFileURL(
  fileURLToPath(new URL('../../web/dist-single/index.html', import.meta.url)),
);

/** @type {import('playwright-core').Browser} */
let browser;

before(async () => {
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--host-resolver-rules=MAP * ~NOTFOUND'],
    timeout: 60_000,
  });
});

after(async () => {
  await browser?.close();
});

test('the single-file build works from a file:// URL', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  /** @type {string[]} */
  const problems = [];
  /** @type {string[]} */
  const requests = [];
  context.on('request', (r) => requests.push(r.url()));
  const page = await context.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning')
      problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  await page.goto(PAGE.href);
  await page.waitForSelector('main[data-state="ready"], main[data-state="error"]', {
    timeout: 60_000,
  });
  assert.equal(
    await page.getAttribute('main', 'data-state'),
    'ready',
    (await page.textContent('#status')) ?? '',
  );
  await page.click('#run');
  await page.waitForSelector('#view[data-step]', { timeout: 120_000 });
  mkdirSync(ARTIFACTS, { recursive: true });
  await page.screenshot({ path: `${ARTIFACTS}10-single-file.png`, fullPage: true });
  await context.close();
  assert.deepEqual(problems, []);
  const away = requests.filter(
    (u) => !u.startsWith('data:') && !u.startsWith('blob:') && u !== PAGE.href,
  );
  assert.deepEqual(away, [], 'the single file requested other files');
});
