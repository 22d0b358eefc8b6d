/**
 * What the page says of a finished morph: its steps and why it stopped, the step from which the
 * settling phase carried it and the one after which the self-contact let go (method.md §6), and
 * the damping used when the two ratios asked could not be honoured exactly (method.md §2).
 */

import type { DampingFit } from './formats';
import type { MorphSummary } from './protocol';

/** Three significant digits, ∞ for a ratio over zero. */
const short = (x: number): string => (Number.isFinite(x) ? String(Number(x.toPrecision(3))) : '∞');

/** Steps, stop and, when they happened, the settling phase's first step and the contact's
 * release. */
export function describeRun(
  s: Pick<MorphSummary, 'steps' | 'stop' | 'settledFrom' | 'contactReleased'>,
): string {
  const settled = typeof s.settledFrom === 'number' ? `, settled from step ${s.settledFrom}` : '';
  const released =
    typeof s.contactReleased === 'number'
      ? `, self-contact released after step ${s.contactReleased}`
      : '';
  const steps = s.steps - 1;
  return `${steps} step${steps === 1 ? '' : 's'}, stopped by ${s.stop.replace('_', ' ')}${settled}${released}`;
}

/**
 * Empty when the damping is the two ratios asked (or not known); otherwise what was used
 * instead, and why: the exact fit of ξ₁ at ω₁ and ξ₂ at ω₂ needs α̂ < 0 when ω₂/ω₁ < ξ₂/ξ₁,
 * β̂ < 0 when ω₂/ω₁ < ξ₁/ξ₂.
 */
export function describeDamping(d: DampingFit | null): string {
  if (!d || d.exact) return '';
  const [x1, x2] = d.ratios;
  const [w1, w2] = d.omegas;
  const { alpha, beta } = d.rayleigh;
  const ratio = (w: number) => alpha / (2 * w) + (beta * w) / 2;
  const low = x1 * w2 < x2 * w1;
  const why = low
    ? `α̂ < 0 on this spectrum (ω₂/ω₁ = ${short(w2 / w1)} < ξ₂/ξ₁ = ${short(x2 / x1)}), which would feed energy into the low modes`
    : `β̂ < 0 on this spectrum (ω₂/ω₁ = ${short(w2 / w1)} < ξ₁/ξ₂ = ${short(x1 / x2)}), which would feed energy into the high modes`;
  return (
    `Damping: ξ₁ = ${short(x1)} at ω₁ = ${short(w1)} and ξ₂ = ${short(x2)} at ω₂ = ${short(w2)} ` +
    `would need ${why}; used α̂ = ${short(alpha)}, β̂ = ${short(beta)} instead (eq. 5), ` +
    `so the kept modes from ω₁ to ω₂ are damped between ξ = ${short(ratio(w1))} and ${short(ratio(w2))}.`
  );
}
