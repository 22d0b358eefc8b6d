/// <reference lib="webworker" />
/**
 * Module Web Worker that owns the wasm core, so that long computations never block the page.
 */

import init, * as core from '../pkg/physmorph_wasm.js';
// An explicit URL: in the single-file build it is a data URL, the worker having no file of its own.
import wasmUrl from '../pkg/physmorph_wasm_bg.wasm?url';
import { browserCodec } from './codec';
import { transferables, type Reply } from './protocol';
import { answer, messageOf, Session, wasmEngine } from './service';
import type { VideoWriter } from './video';

declare const self: DedicatedWorkerGlobalScope;

const session: Promise<Session> = init({ module_or_path: wasmUrl }).then(
  () => new Session(wasmEngine(core), { video, codec: browserCodec }),
);

/** The video writer, loaded with its muxer only when a video is first exported. */
const video: VideoWriter = async (width, height) =>
  (await import('./video')).webmWriter(width, height);

async function reply(message: unknown): Promise<Reply> {
  let ready: Session;
  try {
    ready = await session;
  } catch (thrown) {
    const id = (message as { id?: unknown } | null)?.id;
    const text = `the physics core could not be loaded: ${messageOf(thrown)} (reload the page)`;
    if (typeof id !== 'number') throw new Error(text);
    return { id, kind: 'error', message: text };
  }
  return answer(message, ready, (p) => self.postMessage(p));
}

self.addEventListener('message', (event: MessageEvent<unknown>) => {
  reply(event.data).then(
    (r) => self.postMessage(r, transferables(r)),
    // Reaches the page as the worker's `error` event, which fails every pending request.
    (thrown: unknown) => self.reportError(thrown),
  );
});
