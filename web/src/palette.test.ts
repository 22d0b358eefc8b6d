import { describe, expect, it } from 'vitest';
import { SHAPE_A, SHAPE_B, css, pack } from './palette';

describe('palette', () => {
  it('writes CSS colours with alpha as a fraction', () => {
    expect(css([255, 0, 10, 255])).toBe('rgb(255 0 10 / 1)');
    expect(css([0, 0, 0, 0])).toBe('rgb(0 0 0 / 0)');
  });

  it('packs colours end to end, 4 bytes each', () => {
    expect([...pack([SHAPE_A, SHAPE_B])]).toEqual([...SHAPE_A, ...SHAPE_B]);
    expect(pack([]).length).toBe(0);
  });

  it('keeps the two shapes apart', () => {
    expect(SHAPE_A).not.toEqual(SHAPE_B);
  });
});
