/**
 * Messages between the page (main thread) and the worker that runs the wasm core.
 *
 * Each request carries an id; the worker answers it with one reply of the same id: a result of
 * the same kind, or an error with the core's one-line message. A long request (the morph) may
 * be preceded by progress messages of its id. Messages cross a structured-clone boundary, so
 * both sides check what they receive; the core checks the content itself.
 */

import type {
  ContourParams,
  DampingFit,
  MatchesJson,
  Material,
  ModelParams,
  MorphConfig,
  Quality,
  ShapeJson,
} from './formats';
import type { Schema } from './params';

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

/** What a contour is traced from: encoded image bytes, or a canvas's pixels. */
export type ImageInput =
  | { readonly bytes: Uint8Array<ArrayBuffer> }
  | {
      readonly rgba: Uint8ClampedArray<ArrayBuffer>;
      readonly width: number;
      readonly height: number;
    };

/** How a morph frame is drawn (the core's `FrameStyle`, fields optional). */
export interface FrameStyle {
  readonly color?: 'energy-local' | 'energy-global' | 'charges';
  readonly markers?: boolean;
  readonly matches?: boolean;
  readonly legend?: boolean;
  /** Any text at all; the page writes its own (`legend` request), and its wasm, built without
   * the core's typeface, draws none. */
  readonly labels?: boolean;
}

/** A frame's colour bar as the core would draw it (the core's `LegendInfo`). */
export interface LegendInfo {
  readonly caption: string;
  readonly short_caption: string;
  readonly min: number;
  readonly max: number;
  readonly ticks: readonly Tick[];
  readonly colors: readonly (readonly [number, number, number])[];
}

/** A labelled position on an axis or a colour bar: `t` from 0 at its low end to 1. */
export interface Tick {
  readonly t: number;
  readonly value: number;
  readonly label: string;
}

/** A chart's content for the page to draw with the browser's text (the core's `ChartInfo`). */
export interface ChartInfo {
  readonly steps: number;
  readonly step_ticks: readonly Tick[];
  readonly series: readonly {
    readonly caption: string;
    readonly short_caption: string;
    readonly color: readonly [number, number, number];
    readonly min: number;
    readonly max: number;
    readonly ticks: readonly Tick[];
    readonly values: readonly number[];
    readonly pinned: readonly number[] | null;
  }[];
  readonly pinned_caption: string | null;
}

/** What the page needs to play a morph without holding its (large) result. */
export interface MorphSummary {
  readonly steps: number;
  readonly stop: string;
  readonly meanDistance: readonly number[];
  readonly energyGlobal: readonly number[];
  readonly energyUnit: string;
  readonly pairs: readonly (readonly [number, number])[];
  readonly quality: Quality | null;
  /** The step at which the settling phase began (method.md §6), `null` when it was not used. */
  readonly settledFrom: number | null;
  /** The step after which the self-contact was released (method.md §6), or `null`. */
  readonly contactReleased: number | null;
  readonly damping: DampingFit | null;
}

export type ExportKind = 'gif' | 'png' | 'svg' | 'json' | 'warp-gif' | 'warp-png' | 'warp-webm';

export const EXPORT_KINDS: readonly ExportKind[] = [
  'gif',
  'png',
  'svg',
  'json',
  'warp-gif',
  'warp-png',
  'warp-webm',
];

/** The exports encoded frame by frame, with progress, which a `stopExport` request stops. */
export function isAnimation(what: ExportKind): boolean {
  return what === 'gif' || what === 'warp-gif' || what === 'warp-webm';
}

/** The core's defaults, read from the wasm so that the page never repeats them. */
export interface Defaults {
  readonly contour: ContourParams;
  readonly morph: MorphConfig;
  readonly materials: readonly Material[];
  readonly max_nodes: number;
  /** The colour pick's largest and initial tolerance, ΔE. */
  readonly max_tolerance: number;
  readonly default_tolerance: number;
  /** Every morph parameter's bounds, default, unit, equation and help (`physmorph::schema`). */
  readonly schema: Schema;
}

/** What the page can ask, keyed by kind, with the reply payload each gets. */
export interface Calls {
  examples: {
    readonly args: Record<never, never>;
    readonly result: { readonly examples: readonly ExampleSummary[]; readonly side: number };
  };
  defaults: {
    readonly args: Record<never, never>;
    readonly result: { readonly defaults: Defaults };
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
  examplePair: {
    readonly args: { readonly name: string };
    readonly result: { readonly a: ShapeJson; readonly b: ShapeJson };
  };
  contour: {
    readonly args: {
      readonly image: ImageInput;
      readonly name: string;
      readonly params: ContourParams;
    };
    readonly result: { readonly shape: ShapeJson };
  };
  /** A shape of `nodes` nodes evenly along a closed outline (an SVG path the browser
   * sampled): x₀, y₀, x₁, y₁, … in pixels. */
  outline: {
    readonly args: { readonly xy: Float64Array<ArrayBuffer>; readonly nodes: number };
    readonly result: { readonly shape: ShapeJson };
  };
  match: {
    readonly args: {
      readonly a: ShapeJson;
      readonly b: ShapeJson;
      readonly model: ModelParams;
      readonly params: MorphConfig['matching'];
    };
    readonly result: { readonly matches: MatchesJson };
  };
  givenMatches: {
    readonly args: {
      readonly pairs: readonly (readonly [number, number])[];
      readonly m: number;
      readonly n: number;
    };
    readonly result: { readonly matches: MatchesJson };
  };
  heatmap: {
    readonly args: {
      readonly matches: MatchesJson;
      readonly width: number;
      readonly height: number;
    };
    /** The matrix without text, and its colour bar for the page to write. */
    readonly result: { readonly picture: Picture; readonly legend: LegendInfo };
  };
  modeView: {
    readonly args: {
      readonly shape: ShapeJson;
      readonly model: ModelParams;
      /** The other shape of the morph: the modes shown are then those the morph uses. */
      readonly partner?: ShapeJson;
      readonly index: number;
      readonly phase: number;
      readonly amplitude: number;
      readonly width: number;
      readonly height: number;
    };
    /** The mode without text; its caption and colour bar for the page to write. */
    readonly result: {
      readonly picture: Picture;
      readonly count: number;
      readonly caption: string;
      readonly legend: LegendInfo;
    };
  };
  morph: {
    readonly args: {
      readonly a: ShapeJson;
      readonly b: ShapeJson;
      readonly matches: MatchesJson | null;
      readonly config: MorphConfig;
      /** The encoded images the shapes were traced on, for the image morph. */
      readonly images: {
        readonly a: Uint8Array<ArrayBuffer>;
        readonly b: Uint8Array<ArrayBuffer>;
      } | null;
    };
    /** `warpError` says why the images could not be morphed; the shapes' morph stands.
     * `solves` counts the modal solves the worker has made since it started (issue #23: an
     * unchanged shape is never solved twice). */
    readonly result: {
      readonly summary: MorphSummary;
      readonly warpError: string | null;
      readonly solves: number;
    };
  };
  frame: {
    readonly args: {
      readonly step: number;
      readonly style: FrameStyle;
      readonly width: number;
      readonly height: number;
      /** Drawn from the pinned run instead of the last one. */
      readonly pinned?: boolean;
    };
    readonly result: { readonly picture: Picture };
  };
  /** The energy chart's content, about `yTicks` ticks on each vertical axis and `xTicks` on the
   * steps; `pinned`: with the pinned run's curves on the same axes. */
  chart: {
    readonly args: {
      readonly yTicks: number;
      readonly xTicks: number;
      readonly pinned?: boolean;
    };
    readonly result: { readonly chart: ChartInfo };
  };
  /** The colour bar of the last run's frames drawn with `style`, about `ticks` ticks. */
  legend: {
    readonly args: { readonly style: FrameStyle; readonly ticks: number };
    readonly result: { readonly legend: LegendInfo };
  };
  /** Pins the last run (`on`), kept beside the next ones for comparison, or lets it go. */
  pin: {
    readonly args: { readonly on: boolean };
    readonly result: { readonly pinned: boolean };
  };
  warp: {
    readonly args: { readonly step: number };
    readonly result: { readonly picture: Picture };
  };
  export: {
    readonly args: {
      readonly what: ExportKind;
      readonly step: number;
      readonly style: FrameStyle;
      readonly width: number;
      readonly height: number;
    };
    /** `stopped`: a `stopExport` request ended the animation first; `bytes` is then empty. */
    readonly result: {
      readonly bytes: Uint8Array<ArrayBuffer>;
      readonly mime: string;
      readonly stopped: boolean;
    };
  };
  /** Stops the animation being exported after its current frame. */
  stopExport: {
    readonly args: Record<string, never>;
    /** Whether an animation was being exported. */
    readonly result: { readonly stopping: boolean };
  };
}

export type Kind = keyof Calls;

export const KINDS: readonly Kind[] = [
  'examples',
  'defaults',
  'drawExample',
  'examplePair',
  'contour',
  'outline',
  'match',
  'givenMatches',
  'heatmap',
  'modeView',
  'morph',
  'frame',
  'chart',
  'legend',
  'pin',
  'warp',
  'export',
  'stopExport',
];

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

/** Sent during a morph after each recorded step, and during an animated export after each
 * frame. */
export interface ProgressReply {
  readonly id: number;
  readonly kind: 'progress';
  /** Steps recorded, or frames encoded. */
  readonly step: number;
  /** The morph's mean distance of the nodes to their targets (px); `null` for an export. */
  readonly meanDistance: number | null;
  /** The step limit, or the number of frames. */
  readonly maxSteps: number;
}

export type Reply = Result | ErrorReply | ProgressReply;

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

/** A number of ticks on an axis: a whole number from 2 to 20. */
function isTickCount(x: unknown): x is number {
  return Number.isSafeInteger(x) && (x as number) >= 2 && (x as number) <= 20;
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

function isKind(x: unknown): x is Kind {
  return typeof x === 'string' && (KINDS as readonly string[]).includes(x);
}

/** Checks the frame of a message received by the worker: the core checks the arguments. */
export function isRequest(x: unknown): x is Request {
  if (!isObject(x) || !isId(x['id']) || !isKind(x['kind'])) return false;
  switch (x['kind']) {
    case 'drawExample':
      return (
        typeof x['name'] === 'string' &&
        isSide(x['width']) &&
        isSide(x['height']) &&
        Array.isArray(x['colors']) &&
        x['colors'].every(isRgba)
      );
    case 'frame':
    case 'heatmap':
    case 'modeView':
      return isSide(x['width']) && isSide(x['height']);
    case 'chart':
      return isTickCount(x['yTicks']) && isTickCount(x['xTicks']);
    case 'export':
      return (
        (EXPORT_KINDS as readonly unknown[]).includes(x['what']) &&
        isSide(x['width']) &&
        isSide(x['height'])
      );
    default:
      return true;
  }
}

/** Checks a message received by the page. */
export function isReply(x: unknown): x is Reply {
  if (!isObject(x) || !isId(x['id'])) return false;
  switch (x['kind']) {
    case 'error':
      return typeof x['message'] === 'string';
    case 'progress':
      return (
        typeof x['step'] === 'number' &&
        (typeof x['meanDistance'] === 'number' || x['meanDistance'] === null)
      );
    case 'examples':
      return (
        Array.isArray(x['examples']) && x['examples'].every(isExampleSummary) && isSide(x['side'])
      );
    case 'drawExample':
    case 'frame':
    case 'warp':
      return isPicture(x['picture']);
    case 'heatmap':
      return isPicture(x['picture']) && isObject(x['legend']);
    case 'modeView':
      return isPicture(x['picture']) && typeof x['caption'] === 'string' && isObject(x['legend']);
    case 'chart':
      return isObject(x['chart']) && Array.isArray(x['chart']['series']);
    case 'defaults':
      return isObject(x['defaults']);
    case 'pin':
      return typeof x['pinned'] === 'boolean';
    case 'legend':
      return isObject(x['legend']);
    case 'examplePair':
      return isObject(x['a']) && isObject(x['b']);
    case 'contour':
    case 'outline':
      return isObject(x['shape']);
    case 'match':
    case 'givenMatches':
      return isObject(x['matches']);
    case 'morph':
      return (
        isObject(x['summary']) &&
        (x['warpError'] === null || typeof x['warpError'] === 'string') &&
        typeof x['solves'] === 'number'
      );
    case 'export':
      return (
        x['bytes'] instanceof Uint8Array &&
        typeof x['mime'] === 'string' &&
        typeof x['stopped'] === 'boolean'
      );
    case 'stopExport':
      return typeof x['stopping'] === 'boolean';
    default:
      return false;
  }
}

/** The buffers a reply can hand over without copying. */
export function transferables(reply: Reply): Transferable[] {
  if ('picture' in reply) return [reply.picture.rgba.buffer];
  if (reply.kind === 'export') return [reply.bytes.buffer];
  return [];
}
