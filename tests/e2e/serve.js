// @ts-check
// Starts the page's own server (web/scripts/serve.js, the one `make run` uses) on a free port
// and resolves with its URL once it prints it.

import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { createInterface } from 'node:readline';

const SCRIPT = fileURLToPath(new URL('../../web/scripts/serve.js', import.meta.url));
const URL_LINE = /^http:\/\/127\.0\.0\.1:\d+\/$/;

/**
 * @param {number} timeoutMs
 * @returns {Promise<{ url: string, stop: () => Promise<void> }>}
 */
export function startServer(timeoutMs = 30_000) {
  const child = spawn(process.execPath, [SCRIPT], {
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const stop = () =>
    new Promise((resolve) => {
      if (child.exitCode !== null) return resolve(undefined);
      child.once('exit', () => resolve(undefined));
      child.kill('SIGTERM');
    }).then(() => undefined);
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      void stop();
      reject(new Error(`the page server printed no URL within ${timeoutMs} ms`));
    }, timeoutMs);
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`the page server exited with status ${code} before printing its URL`));
    });
    createInterface({ input: /** @type {import('node:stream').Readable} */ (child.stdout) }).on(
      'line',
      (line) => {
        if (URL_LINE.test(line)) {
          clearTimeout(timer);
          resolve({ url: line, stop });
        }
      },
    );
  });
}
