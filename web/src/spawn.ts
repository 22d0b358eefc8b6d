/** Starts the worker that runs the wasm core, from its own module file on the page's origin. */
export function spawnWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}
