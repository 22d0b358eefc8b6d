/** One line on the quality of a morph's in-betweens (core/src/quality.rs), shown by the chart. */

import type { Quality } from './formats';

const percent = (x: number): string => `${(100 * x).toFixed(1)} %`;

/**
 * Half-way area against the mean of the end areas (half-way by distance covered), whether an
 * in-between crosses itself, and the worst edge-length distortion.
 */
export function describeQuality(q: Quality | null): string {
  if (!q) return '';
  const folds = !q.ends_simple
    ? 'an end shape crosses itself'
    : q.first_self_intersection === null
      ? 'no in-between crosses itself'
      : `step ${q.first_self_intersection} crosses itself`;
  return [
    `Half-way area ${percent(q.halfway_area_ratio)} of the ends’ mean`,
    folds,
    `edges at most ${percent(q.edge_distortion_max)} beyond their end lengths`,
  ].join(' · ');
}
