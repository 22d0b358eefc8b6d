import { describe, expect, it } from 'vitest';
import type { Quality } from './formats';
import { describeQuality } from './quality';

const simple: Quality = {
  ends_simple: true,
  first_self_intersection: null,
  halfway_area: 9900,
  end_area_mean: 10000,
  halfway_area_ratio: 0.99,
  edge_distortion_max: 0.042,
  edge_distortion_mean: 0.01,
};

describe('describeQuality', () => {
  it('reads the half-way area, the folds and the edge distortion', () => {
    expect(describeQuality(simple)).toBe(
      'Half-way area 99.0 % of the ends’ mean · no in-between crosses itself · edges at most 4.2 % beyond their end lengths',
    );
  });

  it('names the first step that crosses itself, or an end that does', () => {
    expect(describeQuality({ ...simple, first_self_intersection: 7 })).toContain(
      'step 7 crosses itself',
    );
    expect(
      describeQuality({ ...simple, ends_simple: false, first_self_intersection: 7 }),
    ).toContain('an end shape crosses itself');
  });

  it('says nothing without measures', () => {
    expect(describeQuality(null)).toBe('');
  });
});
