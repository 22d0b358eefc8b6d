import { describe, expect, it } from 'vitest';
import { readEmbed } from './embed-config';
import type { MorphConfig } from './formats';

const defaults = {
  k: 1,
  damping: [0.005, 0.03],
  rigid: 'none',
  implicit_loads: false,
  max_steps: 200,
} as unknown as MorphConfig;

describe('readEmbed', () => {
  it('reads the example, the switches and the parameters from the query', () => {
    const e = readEmbed(
      '?example=star&autoplay=0&controls=0&color=charges&k=2.5&damping.1=0.1&rigid=remove&implicit_loads=1',
      defaults,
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

  it('defaults to playing with controls, and lists refused parameters', () => {
    const e = readEmbed('?k=-1&rigid=sideways&color=rainbow', defaults);
    expect(e).toMatchObject({
      example: null,
      autoplay: true,
      controls: true,
      color: 'energy-local',
    });
    expect(e.config.k).toBe(1);
    expect(e.problems).toHaveLength(2);
  });
});
