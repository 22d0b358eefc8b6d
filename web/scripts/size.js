// Prints the shipped size of the built page (dist/): every file raw and gzipped, and the
// total of what the main page loads (HTML, JS, CSS, wasm), against issue #23's 600 kB goal.
// The video export's chunk (the muxer, imported by the worker on the first video export) is
// counted apart: the page never loads it otherwise.

import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const DIST = fileURLToPath(new URL('../dist/', import.meta.url));
const GOAL = 600 * 1000;

/** @param {string} dir @returns {string[]} */
function files(dir) {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? files(p) : [p];
  });
}

let total = 0;
let onDemand = 0;
for (const file of files(DIST).sort()) {
  const bytes = readFileSync(file);
  const gz = gzipSync(bytes, { level: 9 }).length;
  const name = file.slice(DIST.length);
  // Every asset but the other pages' own entry chunks (shared chunks count: index loads them).
  if (/^assets\/video-/.test(name)) onDemand += gz;
  else if (name === 'index.html' || /^assets\/(?!(bench|embed|demo)-)/.test(name)) total += gz;
  console.log(
    `${name.padEnd(48)} ${String(bytes.length).padStart(9)} B  ${String(gz).padStart(9)} B gzipped`,
  );
}
console.log(`main page, gzipped: ${(total / 1000).toFixed(1)} kB (goal ≤ ${GOAL / 1000} kB)`);
console.log(`loaded on the first video export: ${(onDemand / 1000).toFixed(1)} kB gzipped`);
process.exitCode = total <= GOAL ? 0 : 1;
