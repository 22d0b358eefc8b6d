/**
 * A physmorph-result/1 file written by the command line (tests/fixtures/result_ellipse_star.json,
 * kept equal to what the CLI writes by core/tests/cli.rs) read by the page's readers: its shapes
 * and matches as the panes take them, its parameters as the parameter panel and the session
 * reader take them.
 */

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { isShapeJson, type ContourParams, type MorphConfig, type ResultJson } from './formats';
import { crossCheck, get, parseNumber } from './params';
import { initialState, readSession, SESSION_FORMAT } from './state';
import { PARAMS } from './test-schema';

interface ResultFile extends ResultJson {
  readonly steps: readonly {
    readonly nodes: readonly (readonly [number, number])[];
    readonly energy_local: readonly number[];
    readonly charges: readonly number[];
  }[];
}

const file = fileURLToPath(
  new URL('../../tests/fixtures/result_ellipse_star.json', import.meta.url),
);
const result = JSON.parse(readFileSync(file, 'utf8')) as ResultFile;

const contour: ContourParams = {
  nodes: 60,
  threshold: 'otsu',
  invert: null,
  object: 'largest',
  blur: 0,
};
/** Page defaults unlike every value the CLI wrote, so that a parameter not read shows. */
const other: MorphConfig = {
  sigma: { factor: 2 },
  material: { name: 'steel', E: 2e11, nu: 0.3, rho: 7850 },
  k: 9,
  dt: 0.5,
  damping: [0.1, 0.2],
  newmark: { alpha: 0.3, delta: 0.6 },
  modes_fraction: 0.5,
  cx: 0.5,
  cv: 0.5,
  rigid: 'animate',
  matching: { method: 'ordered', skip_low: 5, count: 7 },
  stop_total: 99,
  stop_mean: null,
  equilibrium: 1,
  max_steps: 3,
  divergence_steps: 2,
  implicit_loads: true,
  loads: 'nodal',
  rigid_modes: 'element',
  settle: false,
  self_contact: false,
  unmatched: 'paper',
};
/** The core's defaults of the parameters added after the first results were written. */
const later = {
  loads: 'consistent',
  rigid_modes: 'exact',
  settle: true,
  self_contact: true,
  unmatched: 'contour',
} as const;

/** The result's parameters as the page reads them, over page defaults `base`. */
const read = (parameters: unknown, base: MorphConfig) =>
  readSession(
    { format: SESSION_FORMAT, config: JSON.parse(JSON.stringify(parameters)) },
    initialState('circle', contour, base),
    ['circle'],
    PARAMS,
  )?.config;

describe('a result written by the command line', () => {
  it('has shapes the panes accept', () => {
    expect(result.format).toBe('physmorph-result/1');
    expect(isShapeJson(result.a)).toBe(true);
    expect(isShapeJson(result.b)).toBe(true);
  });

  it('has matches within both shapes, each node matched or listed unmatched', () => {
    const m = result.a.nodes.length;
    const n = result.b.nodes.length;
    expect(result.matches.format).toBe('physmorph-matches/1');
    expect(result.matches.pairs.length).toBeGreaterThan(0);
    const a = [...result.matches.pairs.map(([i]) => i), ...result.matches.unmatched_a].sort(
      (x, y) => x - y,
    );
    const b = [...result.matches.pairs.map(([, j]) => j), ...result.matches.unmatched_b].sort(
      (x, y) => x - y,
    );
    expect(a).toEqual([...Array(m).keys()]);
    expect(b).toEqual([...Array(n).keys()]);
  });

  it('has every parameter the panel shows, each within its range', () => {
    // A result written before the method settings takes the core's defaults for them.
    const parameters = { ...later, ...result.parameters };
    for (const p of PARAMS) {
      const v = get(parameters, p.path);
      expect(v, p.path).not.toBeUndefined();
      if (p.kind === 'number') {
        expect(parseNumber(p, v === null ? '' : String(v)), p.path).toEqual({ value: v });
      } else if (p.kind === 'choice') {
        expect(p.options, p.path).toContain(v);
      } else {
        expect(typeof v, p.path).toBe('boolean');
      }
    }
    expect(crossCheck(result.parameters, PARAMS)).toBeNull();
  });

  it('read as written before the method settings, takes the core’s defaults for them', () => {
    const {
      loads: _l,
      rigid_modes: _r,
      settle: _s,
      self_contact: _c,
      unmatched: _u,
      ...older
    } = result.parameters;
    expect(read(older, { ...other, ...later })).toEqual({ ...result.parameters, ...later });
  });

  it('restores as a session with every parameter, shape and match kept', () => {
    const session = {
      format: SESSION_FORMAT,
      a: { input: { kind: 'shape', name: 'ellipse.png', shape: result.a }, contour },
      b: { input: { kind: 'shape', name: 'star.png', shape: result.b }, contour },
      config: result.parameters,
      pairs: result.matches.pairs,
      color: 'charges',
    };
    const back = readSession(
      JSON.parse(JSON.stringify(session)),
      initialState('circle', contour, other),
      ['circle'],
      PARAMS,
    );
    expect(back).not.toBeNull();
    // A result written before the method settings keeps the page's own for them.
    expect(back?.config).toEqual({ ...other, ...result.parameters });
    expect(back?.a.input).toEqual(session.a.input);
    expect(back?.b.input).toEqual(session.b.input);
    expect(back?.pairs).toEqual(result.matches.pairs);
  });

  it('loads into the panel with k = 2000, valid in the core, and every other value kept', () => {
    const parameters = { ...result.parameters, k: 2000 };
    const config = read(parameters, other);
    expect(config?.k).toBe(2000);
    expect(config).toEqual(parameters);
    const k = PARAMS.find((p) => p.path === 'k');
    expect(k?.kind === 'number' && parseNumber(k, '2000')).toEqual({ value: 2000 });
    // A value the core refuses is not loaded: the page's default stands.
    expect(read({ ...result.parameters, k: -1 }, other)?.k).toBe(other.k);
  });

  it('has steps of the initial shape’s node count, starting from it', () => {
    const m = result.a.nodes.length;
    expect(result.steps.length).toBeGreaterThan(1);
    // Step 0 is shape A mapped to its normalised frame and back: equal to rounding.
    const first = result.steps[0]?.nodes ?? [];
    expect(first.length).toBe(m);
    first.forEach(([x, y], i) => {
      const [ax, ay] = result.a.nodes[i] ?? [NaN, NaN];
      expect(Math.hypot(x - ax, y - ay), `node ${i}`).toBeLessThan(1e-9);
    });
    for (const s of result.steps) {
      expect(s.nodes.length).toBe(m);
      expect(s.energy_local.length).toBe(m);
      expect(s.charges.length).toBe(m);
      expect(s.nodes.flat().every(Number.isFinite)).toBe(true);
    }
  });
});
