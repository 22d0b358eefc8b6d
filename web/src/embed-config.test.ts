import { describe, expect, it } from 'vitest';
import { readEmbed } from './embed-config';
import type { MorphConfig } from './formats';
import { get } from './params';
import { PARAMS } from './test-schema';

const defaults = {
  k: 1,
  damping: [0.005, 0.03],
  rigid: 'none',
  implicit_loads: false,
  max_steps: 200,
} as unknown as MorphConfig;

/** The core's defaults, every field. */
const full: MorphConfig = {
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
};

describe('readEmbed', () => {
  it('reads the example, the switches and the parameters from the query', () => {
    const e = readEmbed(
      '?example=star&autoplay=0&controls=0&color=charges&k=2.5&damping.1=0.1&rigid=remove&implicit_loads=1',
      defaults,
      PARAMS,
      60,
      5000,
    );
    expect(e).toMatchObject({
      example: 'star',
      autoplay: false,
      controls: false,
      color: 'charges',
      problems: [],
    });
    expect(e.config).toMatchObject({
      k: 2.5,
      damping: [0.005, 0.1],
      rigid: 'remove',
      implicit_loads: true,
      max_steps: 200,
    });
  });

  it('reads two SVG paths and their node count, and refuses one path alone', () => {
    const square = 'M 0 0 H 40 V 40 H 0 Z';
    const e = readEmbed(
      `?shape-a=${encodeURIComponent(square)}&shape-b=M0,0L9,0L4,7z&nodes=24`,
      defaults,
      PARAMS,
      60,
      5000,
    );
    expect(e.paths).toEqual({ a: square, b: 'M0,0L9,0L4,7z' });
    expect(e.nodes).toBe(24);
    expect(e.problems).toEqual([]);
    expect(readEmbed('', defaults, PARAMS, 60, 5000)).toMatchObject({ paths: null, nodes: 60 });
    const one = readEmbed(`?shape-a=${square}&nodes=2`, defaults, PARAMS, 60, 5000);
    expect(one.paths).toBeNull();
    expect(one.problems).toEqual([
      'give both shape-a and shape-b (two SVG path strings), or neither',
      'nodes must be a whole number from 3 to 5000, got “2”',
    ]);
  });

  it('defaults to playing with controls, and lists refused parameters', () => {
    const e = readEmbed('?k=-1&rigid=sideways&color=rainbow', defaults, PARAMS, 60, 5000);
    expect(e).toMatchObject({
      example: null,
      autoplay: true,
      controls: true,
      color: 'energy-local',
    });
    expect(e.config.k).toBe(1);
    expect(e.problems).toHaveLength(2);
  });

  it('takes the core’s bounds: k = 2000 (past the page’s old 1000), not ν = 0.5', () => {
    const e = readEmbed('?k=2000&material.nu=0.5', full, PARAMS, 60, 5000);
    expect(e.config.k).toBe(2000);
    expect(e.config.material.nu).toBe(full.material.nu);
    expect(e.problems).toEqual(['Poisson’s ratio ν must be a number > -1 and < 0.5, got 0.5']);
  });

  it('reads the method settings, and refuses a choice or a switch it does not know', () => {
    const e = readEmbed(
      '?loads=nodal&rigid_modes=element&settle=0&self_contact=0',
      full,
      PARAMS,
      60,
      5000,
    );
    expect(e.problems).toEqual([]);
    expect(e.config).toEqual({
      ...full,
      loads: 'nodal',
      rigid_modes: 'element',
      settle: false,
      self_contact: false,
    });
    expect(readEmbed('?settle=1', { ...full, settle: false }, PARAMS, 60, 5000).config.settle).toBe(
      true,
    );
    const bad = readEmbed('?loads=magnetic&settle=maybe', full, PARAMS, 60, 5000);
    expect(bad.config).toEqual(full);
    expect(bad.problems).toEqual([
      'Loads cannot be “magnetic” (use consistent, nodal)',
      'Settle onto B cannot be “maybe” (use 1 or 0)',
    ]);
  });

  it('reads back every parameter written into a URL as it names them', () => {
    const config: MorphConfig = {
      ...full,
      sigma: { factor: 1.5 },
      material: { ...full.material, E: 2e9, nu: 0.3, rho: 1200 },
      k: 2,
      damping: [0.01, 0.02],
      rigid: 'animate',
      matching: { method: 'ordered', skip_low: 4, count: 12 },
      stop_mean: null,
      stop_total: 50,
      implicit_loads: true,
      loads: 'nodal',
      rigid_modes: 'element',
      settle: false,
      self_contact: false,
      unmatched: 'paper',
    };
    const query = new URLSearchParams();
    for (const p of PARAMS) {
      const v = get(config, p.path);
      query.set(p.path, p.kind === 'flag' ? (v ? '1' : '0') : v === null ? '' : String(v));
    }
    expect(query.toString()).toMatch(/(^|&)loads=nodal&/);
    expect(query.toString()).toMatch(/(^|&)rigid_modes=element&/);
    expect(query.toString()).toMatch(/(^|&)settle=0&/);
    expect(query.toString()).toMatch(/(^|&)self_contact=0(&|$)/);
    const back = readEmbed(`?${query}`, full, PARAMS, 60, 5000);
    expect(back.problems).toEqual([]);
    expect(back.config).toEqual(config);
  });
});
