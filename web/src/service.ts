/**
 * The worker's side of the protocol: turns one request into one reply by calling the core.
 * Kept apart from `worker.ts` so that it runs in tests against a fake core.
 */

import { pack } from './palette';
import { isRequest, type ExampleSummary, type Reply, type Rgba } from './protocol';

/** The operations of the wasm core the worker offers. */
export interface Engine {
  examplePairs(): ExampleSummary[];
  exampleCanvasSide(): number;
  drawExamplePair(
    name: string,
    width: number,
    height: number,
    colors: readonly Rgba[],
  ): Uint8ClampedArray<ArrayBuffer>;
}

/** The message of anything thrown: the core throws `Error`s with its one-line message. */
export function messageOf(thrown: unknown): string {
  return thrown instanceof Error ? thrown.message : String(thrown);
}

/**
 * Answers a message. A message that is not a request but has an id gets an error reply; one
 * without an id cannot be answered, so this throws and the worker reports an error event.
 */
export function answer(message: unknown, engine: Engine): Reply {
  if (!isRequest(message)) {
    const id = (message as { id?: unknown } | null)?.id;
    if (Number.isSafeInteger(id) && (id as number) >= 0) {
      return {
        id: id as number,
        kind: 'error',
        message: 'the page sent a malformed request (reload the page)',
      };
    }
    throw new Error('the page sent a message without a request id (reload the page)');
  }
  const { id } = message;
  try {
    switch (message.kind) {
      case 'examples':
        return {
          id,
          kind: 'examples',
          examples: engine.examplePairs(),
          side: engine.exampleCanvasSide(),
        };
      case 'drawExample': {
        const { name, width, height, colors } = message;
        const rgba = engine.drawExamplePair(name, width, height, colors);
        return { id, kind: 'drawExample', picture: { width, height, rgba } };
      }
    }
  } catch (thrown) {
    return { id, kind: 'error', message: messageOf(thrown) };
  }
}

/** Adapts the wasm-bindgen exports to an [`Engine`]. */
export function wasmEngine(core: {
  examplePairs(): { name: string; description: string; free(): void }[];
  exampleCanvasSide(): number;
  drawExamplePair(
    name: string,
    width: number,
    height: number,
    colors: Uint8Array,
  ): Uint8ClampedArray;
}): Engine {
  return {
    examplePairs: () =>
      core.examplePairs().map((info) => {
        const summary = { name: info.name, description: info.description };
        info.free();
        return summary;
      }),
    exampleCanvasSide: () => core.exampleCanvasSide(),
    drawExamplePair: (name, width, height, colors) =>
      owned(core.drawExamplePair(name, width, height, pack(colors))),
  };
}

/** The pixels in a buffer of their own: wasm-bindgen copies them out of wasm memory into one. */
function owned(pixels: Uint8ClampedArray): Uint8ClampedArray<ArrayBuffer> {
  return pixels.buffer instanceof ArrayBuffer
    ? (pixels as Uint8ClampedArray<ArrayBuffer>)
    : new Uint8ClampedArray(pixels);
}
