import { describe, expect, it } from 'vitest';
import type { MorphConfig } from './formats';
import { PARAMS } from './test-schema';
import { METHODS, methodOf, withMethod } from './presets';

const defaults = {
  k: 1,
  dt: 1,
  implicit_loads: false,
  loads: 'consistent',
  rigid_modes: 'exact',
  settle: true,
  self_contact: true,
  unmatched: 'contour',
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
