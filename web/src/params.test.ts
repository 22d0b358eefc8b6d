import { describe, expect, it } from 'vitest';
import { crossCheck, get, GROUPS, PARAMS, parseNumber, set, type NumberParam } from './params';
import type { MorphConfig } from './formats';

const k = PARAMS.find((p) => p.path === 'k') as NumberParam;
const dt = PARAMS.find((p) => p.path === 'dt') as NumberParam;
const stop = PARAMS.find((p) => p.path === 'stop_mean') as NumberParam;
const steps = PARAMS.find((p) => p.path === 'max_steps') as NumberParam;

describe('parameters', () => {
  it('each names an equation or a section in its tooltip and has a unique path', () => {
    for (const p of PARAMS) expect(p.help, p.path).toMatch(/eq\.|§|paper|stop|Stop|modes|beyond/i);
    expect(new Set(PARAMS.map((p) => p.path)).size).toBe(PARAMS.length);
  });

  it('list the method settings in their groups, a switch depending on a choice it offers', () => {
    const group = (path: string) => GROUPS.find((g) => g.params.some((p) => p.path === path));
    expect(group('rigid_modes')?.title).toBe('Material and element');
    expect(group('loads')?.title).toBe('Loads and dynamics');
    expect(group('settle')?.title).toBe('Loads and dynamics');
    for (const p of PARAMS) {
      if (p.kind !== 'flag' || !p.needs) continue;
      const { path, value } = p.needs;
      const on = PARAMS.find((q) => q.path === path);
      expect(on?.kind === 'choice' && on.options.some(([v]) => v === value), p.path).toBe(true);
    }
  });

  it('read numbers in range and say what is wrong otherwise', () => {
    expect(parseNumber(k, ' 2.5 ')).toEqual({ value: 2.5 });
    expect(parseNumber(k, 'abc')).toHaveProperty('error');
    expect(parseNumber(k, '-1')).toHaveProperty('error');
    expect(parseNumber(dt, '0')).toHaveProperty('error');
    expect(parseNumber(steps, '2.5')).toHaveProperty('error');
    expect(parseNumber(stop, '')).toEqual({ value: null });
    expect(parseNumber(k, '')).toHaveProperty('error');
  });

  it('get and set dotted paths without touching the original', () => {
    const c = { a: { b: 1 }, d: [1, 2] };
    const d = set(c, 'd.1', 5);
    expect(d).toEqual({ a: { b: 1 }, d: [1, 5] });
    expect(Array.isArray(d.d)).toBe(true);
    expect(c.d[1]).toBe(2);
    expect(get(set(c, 'a.b', 3), 'a.b')).toBe(3);
  });

  it('check Newmark’s condition', () => {
    const base = { newmark: { alpha: 0.25, delta: 0.5 } } as MorphConfig;
    expect(crossCheck(base)).toBeNull();
    expect(crossCheck({ ...base, newmark: { alpha: 0.2, delta: 0.5 } })).toMatch(/2α ≥ δ/);
  });
});
