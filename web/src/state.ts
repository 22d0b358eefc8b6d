/**
 * What the reader has chosen, as one plain value: each pane's input and contour settings, the
 * morph parameters, the edited matches and the colour mode. It is saved in localStorage
 * (so that it survives a reload) and in session files (`physmorph-session/1`), and read back
 * with checks: a saved value that does not fit is dropped, never half-applied.
 */

import {
  isShapeJson,
  type ColourPick,
  type ContourParams,
  type MorphConfig,
  type ShapeJson,
} from './formats';
import { get, set, within, type NumberParam, type Param } from './params';

export type Side = 'a' | 'b';

/** Where a pane's shape comes from. */
export type PaneInput =
  | { readonly kind: 'example'; readonly name: string; readonly side: Side }
  /** An image file; `dataUrl` is kept only when small enough to store. */
  | { readonly kind: 'image'; readonly name: string; readonly dataUrl: string | null }
  /** A shape drawn by hand or read from a shape file. */
  | { readonly kind: 'shape'; readonly name: string; readonly shape: ShapeJson };

export interface PaneState {
  readonly input: PaneInput;
  readonly contour: ContourParams;
}

export type ColorMode = 'energy-local' | 'energy-global' | 'charges';
export const COLOR_MODES: readonly ColorMode[] = ['energy-local', 'energy-global', 'charges'];

export interface SessionState {
  readonly a: PaneState;
  readonly b: PaneState;
  readonly config: MorphConfig;
  /** User-edited matches; `null`: the core's modal matching. */
  readonly pairs: readonly (readonly [number, number])[] | null;
  readonly color: ColorMode;
}

export const SESSION_FORMAT = 'physmorph-session/1';
export const STORAGE_KEY = 'physmorph.session';
/** Largest image kept in storage as a data URL (localStorage holds about 5 MB). */
export const MAX_STORED_IMAGE = 1_500_000;

/** The starting state: the first example pair and the core's defaults. */
export function initialState(
  example: string,
  contour: ContourParams,
  config: MorphConfig,
): SessionState {
  return {
    a: { input: { kind: 'example', name: example, side: 'a' }, contour },
    b: { input: { kind: 'example', name: example, side: 'b' }, contour },
    config,
    pairs: null,
    color: 'energy-local',
  };
}

type Loose = Record<string, unknown>;
const isObject = (x: unknown): x is Loose =>
  typeof x === 'object' && x !== null && !Array.isArray(x);

function isInput(x: unknown, examples: readonly string[]): x is PaneInput {
  if (!isObject(x) || typeof x['name'] !== 'string') return false;
  switch (x['kind']) {
    case 'example':
      return examples.includes(x['name']) && (x['side'] === 'a' || x['side'] === 'b');
    case 'image':
      return (
        x['dataUrl'] === null ||
        (typeof x['dataUrl'] === 'string' && x['dataUrl'].startsWith('data:image/'))
      );
    case 'shape':
      return isShapeJson(x['shape']);
    default:
      return false;
  }
}

function isPairs(x: unknown): x is [number, number][] {
  return (
    Array.isArray(x) &&
    x.every(
      (p) =>
        Array.isArray(p) && p.length === 2 && p.every((i) => Number.isSafeInteger(i) && i >= 0),
    )
  );
}

/** Fills `value`'s missing or mistyped fields from `base`, recursively; extra fields dropped. */
export function merged<T>(base: T, value: unknown): T {
  if (Array.isArray(base)) {
    return (
      Array.isArray(value) && value.length === base.length
        ? base.map((b: unknown, i) => merged(b, value[i]))
        : base
    ) as T;
  }
  if (isObject(base)) {
    if (!isObject(value)) return base;
    const out: Loose = {};
    for (const [k, b] of Object.entries(base)) out[k] = k in value ? merged(b, value[k]) : b;
    return out as T;
  }
  if (base === null) return (value === null || typeof value === 'number' ? value : base) as T;
  return (
    typeof value === typeof base || (value === null && typeof base === 'number') ? value : base
  ) as T;
}

/** A colour pick (`{at: [x, y], tolerance}`, finite numbers), or null. */
function pickOf(x: unknown): ColourPick | null {
  if (!isObject(x) || !Array.isArray(x['at']) || x['at'].length !== 2) return null;
  const [px, py] = x['at'] as unknown[];
  const t = x['tolerance'];
  const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
  return finite(px) && finite(py) && finite(t) ? { at: [px, py], tolerance: t } : null;
}

/** Whether `v` is a value of the number parameter `p`: in its range, or null if optional. */
function fits(p: NumberParam, v: unknown): boolean {
  return v === null ? p.optional : typeof v === 'number' && within(p.range, v);
}

/**
 * Reads a saved session against the defaults: the panes and pairs only when valid, every
 * parameter merged over the defaults (a parameter missing, as in a session saved before it
 * existed, a choice the core does not offer or a number out of the core's bounds, as `params`
 * give them, takes its default). Returns `null` when `x` is not a session at all.
 */
export function readSession(
  x: unknown,
  defaults: SessionState,
  examples: readonly string[],
  params: readonly Param[],
): SessionState | null {
  if (!isObject(x) || x['format'] !== SESSION_FORMAT) return null;
  const pane = (p: unknown, d: PaneState): PaneState => {
    if (!isObject(p) || !isInput(p['input'], examples)) return d;
    const contour = merged(d.contour, p['contour']);
    // The defaults hold no colour pick to merge over: a valid one is taken as it is.
    const pick = isObject(p['contour']) ? pickOf(p['contour']['pick']) : null;
    return { input: p['input'], contour: pick ? { ...contour, pick } : contour };
  };
  // Nullable parameters take a number or null whatever their default.
  const nullable = (k: 'stop_mean' | 'stop_total'): number | null => {
    const v = isObject(x['config']) ? x['config'][k] : undefined;
    return v === null || typeof v === 'number' ? v : defaults.config[k];
  };
  const count =
    isObject(x['config']) && isObject(x['config']['matching'])
      ? x['config']['matching']['count']
      : undefined;
  const read = merged(defaults.config, x['config']);
  const config = params.reduce(
    (c, p) =>
      (p.kind === 'choice' && !p.options.includes(String(get(c, p.path)))) ||
      (p.kind === 'number' && !fits(p, get(c, p.path)))
        ? set(c, p.path, get(defaults.config, p.path))
        : c,
    {
      ...read,
      stop_mean: nullable('stop_mean'),
      stop_total: nullable('stop_total'),
      matching: {
        ...read.matching,
        count: count === null || typeof count === 'number' ? count : defaults.config.matching.count,
      },
    },
  );
  return {
    a: pane(x['a'], defaults.a),
    b: pane(x['b'], defaults.b),
    config,
    pairs: isPairs(x['pairs']) ? x['pairs'] : null,
    color: COLOR_MODES.includes(x['color'] as ColorMode)
      ? (x['color'] as ColorMode)
      : defaults.color,
  };
}

/** The session as saved: a `physmorph-session/1` value. Large images are left out. */
export function writeSession(s: SessionState): Loose {
  const slim = (p: PaneState): PaneState =>
    p.input.kind === 'image' && (p.input.dataUrl?.length ?? 0) > MAX_STORED_IMAGE
      ? { ...p, input: { ...p.input, dataUrl: null } }
      : p;
  return {
    format: SESSION_FORMAT,
    a: slim(s.a),
    b: slim(s.b),
    config: s.config,
    pairs: s.pairs,
    color: s.color,
  };
}

/** Adds the pair (i, j), replacing any pair that already uses node i of A or node j of B. */
export function togglePair(
  pairs: readonly (readonly [number, number])[],
  i: number,
  j: number,
): [number, number][] {
  const exact = pairs.some(([p, q]) => p === i && q === j);
  const rest = pairs
    .filter(([p, q]) => p !== i && q !== j)
    .map(([p, q]) => [p, q] as [number, number]);
  return exact ? rest : [...rest, [i, j] as [number, number]].sort((x, y) => x[0] - y[0]);
}

/** Removes the pair using node i of A. */
export function removePairOf(
  pairs: readonly (readonly [number, number])[],
  i: number,
): [number, number][] {
  return pairs.filter(([p]) => p !== i).map(([p, q]) => [p, q] as [number, number]);
}

/**
 * Playback: the step shown after `elapsed` ms at `speed` steps a second, looping to 0. A
 * negative time (an animation frame stamped before the clock was read) does not step back.
 */
export function advance(step: number, count: number, elapsedMs: number, speed: number): number {
  if (count <= 1) return 0;
  const next = Math.max(0, step) + (Math.max(0, elapsedMs) / 1000) * speed;
  return next >= count ? 0 : next;
}
