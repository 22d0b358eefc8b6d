import { describe, expect, it } from 'vitest';
import type { MorphConfig } from './formats';
import {
  bind,
  crossCheck,
  describe as say,
  get,
  LAYOUT,
  parseNumber,
  set,
  shown,
  within,
  type NumberParam,
} from './params';
import { GROUPS, PARAMS, SCHEMA } from './test-schema';

const number = (path: string) => PARAMS.find((p) => p.path === path) as NumberParam;
const k = number('k');
const dt = number('dt');
const stop = number('stop_mean');
const steps = number('max_steps');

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
      expect(on?.kind === 'choice' && on.options.includes(value), p.path).toBe(true);
    }
  });

  it('are the core’s: every bound, default, option and help is the schema’s entry', () => {
    for (const p of PARAMS) {
      const entry = SCHEMA.find((e) => e.name === p.path);
      expect(entry, p.path).toBeDefined();
      const { path: _path, label: _label, help, ...own } = p as NumberParam;
      const { help: coreHelp, ...core } = entry as (typeof SCHEMA)[number];
      expect({ ...own, choices: undefined, needs: undefined }, p.path).toEqual({
        ...core,
        choices: undefined,
        needs: undefined,
      });
      expect(help.startsWith(coreHelp), p.path).toBe(true);
      if (p.kind === 'choice') expect(p.choices.map(([v]) => v)).toEqual(p.options);
    }
    // Every number's default lies within its bounds, as the core's own test says.
    for (const p of PARAMS)
      if (p.kind === 'number' && p.default !== null)
        expect(within(p.range, p.default as number), p.path).toBe(true);
  });

  it('refuse a page that shows a parameter the core does not list', () => {
    expect(() => bind(SCHEMA.filter((e) => e.name !== 'k'))).toThrow(/no parameter “k”/);
    expect(LAYOUT.flatMap((g) => g.params).length).toBe(PARAMS.length);
  });

  it('show a number in at most a field’s width where the exponent form is shorter, exactly', () => {
    expect(shown(1080000000)).toBe('1.08e+9');
    expect(shown(2.4e10)).toBe('2.4e+10');
    // Plain wherever it fits: the damping coefficients and small counts read as typed.
    for (const v of [0.005, 0.03, 1, 0.46, 959, 12345678, -0.25]) expect(shown(v)).toBe(String(v));
    // Too long either way: the plain digits, as exact as the exponent's.
    expect(shown(0.1 + 0.2)).toBe('0.30000000000000004');
    // Whatever is shown reads back as the same number, bit for bit (parseNumber reads by
    // Number), over 41 decades.
    let seed = 7;
    for (let n = 0; n < 2000; n++) {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      const v = (seed / 2147483648) * 10 ** ((n % 41) - 20) * (n % 2 ? 1 : -1);
      expect(Number(shown(v))).toBe(v);
    }
  });

  it('read numbers within the core’s bounds and say what is wrong otherwise', () => {
    expect(parseNumber(k, ' 2.5 ')).toEqual({ value: 2.5 });
    expect(parseNumber(k, '2000')).toEqual({ value: 2000 });
    expect(parseNumber(k, 'abc')).toHaveProperty('error');
    expect(parseNumber(k, '-1')).toEqual({
      error: 'Load stiffness k must be a number ≥ 0, got -1',
    });
    expect(parseNumber(dt, '0')).toHaveProperty('error');
    expect(parseNumber(dt, '1000')).toEqual({ value: 1000 });
    expect(parseNumber(steps, '2.5')).toHaveProperty('error');
    expect(parseNumber(steps, '10000')).toEqual({ value: 10000 });
    expect(parseNumber(steps, '10001')).toHaveProperty('error');
    expect(parseNumber(number('material.nu'), '0.4999')).toEqual({ value: 0.4999 });
    expect(parseNumber(number('material.nu'), '0.5')).toHaveProperty('error');
    expect(parseNumber(stop, '')).toEqual({ value: null });
    expect(parseNumber(k, '')).toHaveProperty('error');
  });

  it('say a range as the core does', () => {
    expect(say(number('material.nu').range)).toBe('a number > -1 and < 0.5');
    expect(say(number('modes_fraction').range)).toBe('a number > 0 and ≤ 1');
    expect(say(steps.range)).toBe('a whole number from 0 to 10000');
    expect(say(number('cx').range)).toBe('a number');
  });

  it('get and set dotted paths without touching the original', () => {
    const c = { a: { b: 1 }, d: [1, 2] };
    const d = set(c, 'd.1', 5);
    expect(d).toEqual({ a: { b: 1 }, d: [1, 5] });
    expect(Array.isArray(d.d)).toBe(true);
    expect(c.d[1]).toBe(2);
    expect(get(set(c, 'a.b', 3), 'a.b')).toBe(3);
  });

  it('check Newmark’s condition, the bound α takes from δ in the schema', () => {
    const base = { newmark: { alpha: 0.25, delta: 0.5 } } as MorphConfig;
    expect(crossCheck(base, PARAMS)).toBeNull();
    expect(crossCheck({ ...base, newmark: { alpha: 0.2, delta: 0.5 } }, PARAMS)).toMatch(
      /Newmark α must be at least 0.5 × Newmark δ = 0.25, got 0.2/,
    );
  });
});
