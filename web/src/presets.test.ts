import { describe, expect, it } from 'vitest';
import type { MorphConfig } from './formats';
import { PARAMS } from './test-schema';
import { EXPERIMENTS, METHODS, methodOf, withMethod } from './presets';

const defaults = {
  k: 1,
  dt: 1,
  implicit_loads: false,
  loads: 'consistent',
  rigid_modes: 'exact',
  settle: true,
  self_contact: true,
  unmatched: 'contour',
  rigid: 'animate',
} as unknown as MorphConfig;
const byId = (id: string) => {
  const m = METHODS.find((x) => x.id === id);
  if (!m) throw new Error(`no method ${id}`);
  return m;
};
const physmorph = byId('physmorph');
const paper = byId('paper-literal');

describe('method presets', () => {
  it('“paper, literal” sets the settings of the CLI’s paper-literal, and nothing else', () => {
    expect(paper.label).toBe('paper, literal');
    const edited = { ...defaults, k: 3, implicit_loads: true };
    const literal = withMethod(edited, paper, defaults);
    expect(literal).toEqual({
      ...edited,
      loads: 'nodal',
      rigid_modes: 'element',
      settle: false,
      self_contact: false,
      implicit_loads: false,
      unmatched: 'paper',
      rigid: 'none',
    });
    expect(methodOf(literal, defaults)).toBe(paper);
  });

  it('“physmorph defaults” takes them back to the core’s defaults', () => {
    expect(physmorph.label).toBe('physmorph defaults');
    const literal = {
      ...defaults,
      k: 3,
      loads: 'nodal',
      rigid_modes: 'element',
      settle: false,
      self_contact: false,
      unmatched: 'paper',
      rigid: 'none',
    };
    const back = withMethod(literal as MorphConfig, physmorph, defaults);
    expect(back).toEqual({ ...defaults, k: 3 });
    expect(methodOf(back, defaults)).toBe(physmorph);
    expect(methodOf({ ...defaults, loads: 'nodal' }, defaults)).toBeUndefined();
  });

  it('set only parameters the panel shows, each to a value it offers', () => {
    for (const m of METHODS)
      for (const [path, value] of Object.entries(m.settings(defaults))) {
        const p = PARAMS.find((q) => q.path === path);
        expect(p, path).toBeDefined();
        if (p?.kind === 'choice') expect(p.options).toContain(value);
        else expect(p?.kind, path).toBe('flag');
      }
  });
});

describe('the paper’s experiments', () => {
  it('replay its settings, and each comparison changes one parameter between its two runs', () => {
    const d = { ...defaults, k: 2, modes_fraction: 1, damping: [0.1, 0.1], stop_mean: null };
    const runs = new Map(EXPERIMENTS.map((e) => [e.id, e.runs(d as unknown as MorphConfig)]));
    const [first] = runs.get('figs-6-9') ?? [];
    expect(first).toMatchObject({ k: 1, dt: 1, damping: [0.005, 0.03], stop_mean: 3.7 });
    expect(methodOf(first as MorphConfig, d as unknown as MorphConfig)?.id).toBe('paper-literal');
    const changed = (a: MorphConfig, b: MorphConfig) =>
      Object.keys(a).filter(
        (k) =>
          JSON.stringify(a[k as keyof MorphConfig]) !== JSON.stringify(b[k as keyof MorphConfig]),
      );
    const [k30, k60] = runs.get('figs-11-12') ?? [];
    expect([k30?.k, k60?.k]).toEqual([30, 60]);
    expect(changed(k30 as MorphConfig, k60 as MorphConfig)).toEqual(['k']);
    const [twoThirds, all] = runs.get('figs-14-15') ?? [];
    expect([twoThirds?.modes_fraction, all?.modes_fraction]).toEqual([2 / 3, 1]);
    expect(changed(twoThirds as MorphConfig, all as MorphConfig)).toEqual(['modes_fraction']);
  });
});
