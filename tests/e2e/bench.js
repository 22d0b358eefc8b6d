// @ts-check
// The web benchmark (not part of `make test`): serves the built page, runs bench.html in
// headless Chromium and prints its wasm timings, then the shipped size gzipped. `make
// bench-web`; NODES=60,200 picks the node counts.

import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from './serve.js';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const NODES = process.env.NODES || '60,200,1000';
const SIZE = fileURLToPath(new URL('../../web/scripts/size.js', import.meta.url));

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
} finally {
  await browser.close();
  await server.stop();
}
console.log('\nshipped size (web/dist):');
const size = spawnSync(process.execPath, [SIZE], { stdio: 'inherit' });
process.exitCode = failed ? 1 : (size.status ?? 1);
