/**
 * Starts the worker from code inlined in the page (the single-file build, opened from disk,
 * where no other file can be loaded): Vite bundles the worker and its wasm into a Blob URL.
 */
import InlineWorker from './worker.ts?worker&inline';

export function spawnWorker(): Worker {
  return new InlineWorker();
}
