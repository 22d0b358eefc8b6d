import { describe, expect, it } from 'vitest';
import type { ContourParams, MorphConfig } from './formats';
import { PARAMS } from './test-schema';
import {
  advance,
  initialState,
  merged,
  MAX_STORED_IMAGE,
  readSession,
  removePairOf,
  togglePair,
  writeSession,
} from './state';

const contour: ContourParams = {
  nodes: 60,
  threshold: 'otsu',
  invert: null,
  object: 'largest',
  blur: 0,
};
const config = {
  sigma: { factor: 1 },
  material: { name: 'polyethylene', E: 1e9, nu: 0.4, rho: 950 },
  k: 1,
  dt: 1,
  damping: [0.005, 0.03],
  newmark: { alpha: 0.25, delta: 0.5 },
  modes_fraction: 1,
  cx: 0,
  cv: 0,
  rigid: 'none',
  matching: { method: 'mutual', skip_low: 3, count: null },
  stop_total: null,
  stop_mean: 3.7,
  equilibrium: 0.01,
  max_steps: 200,
  divergence_steps: 5,
  implicit_loads: false,
  loads: 'consistent',
  rigid_modes: 'exact',
  settle: true,
  self_contact: true,
  unmatched: 'contour',
} as const satisfies MorphConfig;
const fresh = initialState('circle', contour, config);
const names = ['circle', 'star'];

describe('sessions', () => {
  it('round-trip through JSON', () => {
    const s = {
      ...fresh,
      pairs: [
        [0, 1],
        [2, 3],
      ] as [number, number][],
      color: 'charges' as const,
    };
    const back = readSession(JSON.parse(JSON.stringify(writeSession(s))), fresh, names, PARAMS);
    expect(back).toEqual(s);
  });

  it('keep a colour pick and drop a malformed one', () => {
    const pick = { at: [12.5, 30] as const, tolerance: 20 };
    const s = { ...fresh, a: { ...fresh.a, contour: { ...contour, pick } } };
    const saved = JSON.parse(JSON.stringify(writeSession(s)));
    expect(readSession(saved, fresh, names, PARAMS)?.a.contour.pick).toEqual(pick);
    saved.a.contour.pick = { at: [1], tolerance: 'x' };
    expect(readSession(saved, fresh, names, PARAMS)?.a.contour).toEqual(contour);
  });

  it('refuse what is not a session and drop invalid parts', () => {
    expect(readSession({ format: 'other' }, fresh, names, PARAMS)).toBeNull();
    expect(readSession('x', fresh, names, PARAMS)).toBeNull();
    const odd = readSession(
      {
        format: 'physmorph-session/1',
        a: { input: { kind: 'example', name: 'gone', side: 'a' } },
        b: { input: { kind: 'example', name: 'star', side: 'b' }, contour: { nodes: 'many' } },
        config: { k: 'stiff', dt: 0.5, stop_mean: null, matching: { count: 12 } },
        pairs: [[0, -1]],
        color: 'rainbow',
      },
      fresh,
      names,
      PARAMS,
    );
    expect(odd?.a).toEqual(fresh.a);
    expect(odd?.b.input).toEqual({ kind: 'example', name: 'star', side: 'b' });
    expect(odd?.b.contour).toEqual(contour);
    expect(odd?.config.k).toBe(1);
    expect(odd?.config.dt).toBe(0.5);
    expect(odd?.config.stop_mean).toBeNull();
    expect(odd?.config.matching).toEqual({ method: 'mutual', skip_low: 3, count: 12 });
    expect(odd?.pairs).toBeNull();
    expect(odd?.color).toBe('energy-local');
  });

  it('keep the method settings through a round trip', () => {
    const s = {
      ...fresh,
      config: {
        ...config,
        loads: 'nodal' as const,
        rigid_modes: 'element' as const,
        settle: false,
        self_contact: false,
        implicit_loads: true,
      },
    };
    const back = readSession(JSON.parse(JSON.stringify(writeSession(s))), fresh, names, PARAMS);
    expect(back?.config).toEqual(s.config);
  });

  it('give a session saved before the method settings their defaults, and refuse unknown choices', () => {
    const {
      loads: _l,
      rigid_modes: _r,
      settle: _s,
      self_contact: _c,
      ...older
    } = {
      ...config,
      k: 2,
    };
    const back = readSession(
      { format: 'physmorph-session/1', config: older, color: 'charges' },
      fresh,
      names,
      PARAMS,
    );
    expect(back?.config).toEqual({ ...config, k: 2 });
    const odd = readSession(
      {
        format: 'physmorph-session/1',
        config: { ...config, loads: 'magnetic', rigid_modes: 'element', rigid: 'sideways' },
      },
      fresh,
      names,
      PARAMS,
    );
    expect(odd?.config).toEqual({ ...config, rigid_modes: 'element' });
  });

  it('leave large images out of storage', () => {
    const big = 'data:image/png;base64,' + 'A'.repeat(MAX_STORED_IMAGE + 1);
    const s = {
      ...fresh,
      a: { ...fresh.a, input: { kind: 'image' as const, name: 'big.png', dataUrl: big } },
    };
    expect((writeSession(s)['a'] as { input: { dataUrl: unknown } }).input.dataUrl).toBeNull();
  });
});

describe('merged', () => {
  it('keeps the base shape, taking values of the same type', () => {
    expect(merged({ a: 1, b: [1, 2], c: { d: 'x' } }, { a: 2, b: [3], c: { d: 4 }, e: 5 })).toEqual(
      {
        a: 2,
        b: [1, 2],
        c: { d: 'x' },
      },
    );
  });
});

describe('pairs', () => {
  it('toggle a pair, replacing pairs that reuse either node', () => {
    expect(
      togglePair(
        [
          [0, 0],
          [2, 2],
        ],
        1,
        1,
      ),
    ).toEqual([
      [0, 0],
      [1, 1],
      [2, 2],
    ]);
    expect(
      togglePair(
        [
          [0, 0],
          [2, 2],
        ],
        0,
        0,
      ),
    ).toEqual([[2, 2]]);
    expect(
      togglePair(
        [
          [0, 0],
          [2, 2],
        ],
        0,
        2,
      ),
    ).toEqual([[0, 2]]);
    expect(
      removePairOf(
        [
          [0, 0],
          [2, 2],
        ],
        2,
      ),
    ).toEqual([[0, 0]]);
  });
});

describe('advance', () => {
  it('moves at the speed and loops', () => {
    expect(advance(0, 10, 500, 4)).toBe(2);
    expect(advance(9.5, 10, 500, 4)).toBe(0);
    expect(advance(3, 1, 500, 4)).toBe(0);
    expect(advance(0, 10, -16, 4)).toBe(0);
  });
});
