/**
 * Messages between the page (main thread) and the worker that runs the wasm core.
 *
 * Every request carries an `id`; the worker answers each with exactly one reply of the same
 * `id`: the result for that request's kind, or an error with the core's one-line message.
 * Messages cross a structured-clone boundary, so both sides check what they receive.
 */

/** An RGBA colour, each channel 0–255. */
export type Rgba = readonly [number, number, number, number];

/** A built-in example pair as listed in the page's menu. */
export interface ExampleSummary {
  /** Stable identifier. */
  readonly name: string;
  /** One line saying what the pair demonstrates. */
  readonly description: string;
}

/** A picture drawn by the core: straight-alpha RGBA rows, top row first. */
export interface Picture {
  readonly width: number;
  readonly height: number;
  /** Owns its (non-shared) buffer, so that it can be transferred and wrapped in `ImageData`. */
  readonly rgba: Uint8ClampedArray<ArrayBuffer>;
}

/** What the page can ask, keyed by kind, with the reply payload each gets. */
export interface Calls {
  examples: {
    readonly args: Record<never, never>;
    readonly result: { readonly examples: readonly ExampleSummary[]; readonly side: number };
  };
  drawExample: {
    readonly args: {
      readonly name: string;
      readonly width: number;
      readonly height: number;
      readonly colors: readonly Rgba[];
    };
    readonly result: { readonly picture: Picture };
  };
}

export type Kind = keyof Calls;

export type Request<K extends Kind = Kind> = K extends Kind
  ? { readonly id: number; readonly kind: K } & Calls[K]['args']
  : never;

export type Result<K extends Kind = Kind> = K extends Kind
  ? { readonly id: number; readonly kind: K } & Calls[K]['result']
  : never;

export interface ErrorReply {
  readonly id: number;
  readonly kind: 'error';
  readonly message: string;
}

export type Reply = Result | ErrorReply;

type Loose = Record<string, unknown>;

function isObject(x: unknown): x is Loose {
  return typeof x === 'object' && x !== null;
}

function isId(x: unknown): x is number {
  return Number.isSafeInteger(x) && (x as number) >= 0;
}

function isSide(x: unknown): x is number {
  return Number.isSafeInteger(x) && (x as number) > 0;
}

function isByte(x: unknown): x is number {
  return Number.isInteger(x) && (x as number) >= 0 && (x as number) <= 255;
}

export function isRgba(x: unknown): x is Rgba {
  return Array.isArray(x) && x.length === 4 && x.every(isByte);
}

function isExampleSummary(x: unknown): x is ExampleSummary {
  return isObject(x) && typeof x['name'] === 'string' && typeof x['description'] === 'string';
}

/** A picture whose buffer holds exactly `width × height` RGBA pixels. */
export function isPicture(x: unknown): x is Picture {
  return (
    isObject(x) &&
    isSide(x['width']) &&
    isSide(x['height']) &&
    x['rgba'] instanceof Uint8ClampedArray &&
    x['rgba'].buffer instanceof ArrayBuffer &&
    x['rgba'].length === x['width'] * x['height'] * 4
  );
}

/** Checks a message received by the worker. */
export function isRequest(x: unknown): x is Request {
  if (!isObject(x) || !isId(x['id'])) return false;
  switch (x['kind']) {
    case 'examples':
      return true;
    case 'drawExample':
      return (
        typeof x['name'] === 'string' &&
        isSide(x['width']) &&
        isSide(x['height']) &&
        Array.isArray(x['colors']) &&
        x['colors'].every(isRgba)
      );
    default:
      return false;
  }
}

/** Checks a message received by the page. */
export function isReply(x: unknown): x is Reply {
  if (!isObject(x) || !isId(x['id'])) return false;
  switch (x['kind']) {
    case 'error':
      return typeof x['message'] === 'string';
    case 'examples':
      return (
        Array.isArray(x['examples']) && x['examples'].every(isExampleSummary) && isSide(x['side'])
      );
    case 'drawExample':
      return isPicture(x['picture']);
    default:
      return false;
  }
}

/** The buffers a reply can hand over without copying. */
export function transferables(reply: Reply): Transferable[] {
  return reply.kind === 'drawExample' ? [reply.picture.rgba.buffer] : [];
}
