import { describe, expect, it } from 'vitest';
import type { DampingFit } from './formats';
import { describeDamping, describeRun } from './run-status';

/** ξ(ω) = α̂ / (2ω) + β̂ω / 2 (eq. 5). */
const ratio = (d: DampingFit, w: number) => d.rayleigh.alpha / (2 * w) + (d.rayleigh.beta * w) / 2;

describe('the run status', () => {
  it('says the steps, the stop, the step the settling phase began at and the contact’s release', () => {
    const run = { steps: 13, stop: 'approach', settledFrom: null, contactReleased: null };
    expect(describeRun(run)).toBe('12 steps, stopped by approach');
    expect(describeRun({ ...run, settledFrom: 4 })).toBe(
      '12 steps, stopped by approach, settled from step 4',
    );
    expect(describeRun({ ...run, steps: 201, stop: 'max_steps', settledFrom: 0 })).toBe(
      '200 steps, stopped by max steps, settled from step 0',
    );
    expect(describeRun({ ...run, steps: 2 })).toBe('1 step, stopped by approach');
    expect(describeRun({ ...run, settledFrom: 4, contactReleased: 9 })).toBe(
      '12 steps, stopped by approach, settled from step 4, self-contact released after step 9',
    );
  });

  it('says nothing of a damping that honours both ratios, or of none known', () => {
    const exact: DampingFit = {
      ratios: [0.005, 0.03],
      omegas: [0.1, 2],
      rayleigh: { alpha: 0.0009, beta: 0.03 },
      exact: true,
    };
    expect(describeDamping(exact)).toBe('');
    expect(describeDamping(null)).toBe('');
  });

  it('says what damping replaced the two ratios, and why', () => {
    // ω₂/ω₁ = 5 < ξ₂/ξ₁ = 6: the exact fit needs α̂ < 0; β̂ = 2 √(ξ₁ξ₂ / (ω₁ω₂)).
    const [x1, x2, w1, w2] = [0.005, 0.03, 0.4, 2];
    const fit: DampingFit = {
      ratios: [x1, x2],
      omegas: [w1, w2],
      rayleigh: { alpha: 0, beta: 2 * Math.sqrt((x1 * x2) / (w1 * w2)) },
      exact: false,
    };
    const text = describeDamping(fit);
    expect(text).toContain('would need α̂ < 0 on this spectrum (ω₂/ω₁ = 5 < ξ₂/ξ₁ = 6)');
    expect(text).toContain(`used α̂ = 0, β̂ = ${Number(fit.rayleigh.beta.toPrecision(3))} instead`);
    expect(text).toContain(
      `between ξ = ${Number(ratio(fit, w1).toPrecision(3))} and ${Number(ratio(fit, w2).toPrecision(3))}`,
    );
    // ξ₁ far above ξ₂: the exact fit would need β̂ < 0 instead.
    const falling = { ...fit, ratios: [0.5, 0.01] as const };
    expect(describeDamping(falling)).toContain('would need β̂ < 0 on this spectrum');
  });
});
