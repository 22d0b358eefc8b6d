/**
 * The morph parameters as the page lists them: where each lives in the core's `MorphConfig`,
 * its range, and the tooltip that explains it with its equation number (the paper's, or
 * method.md's). The defaults are not here: the page reads them from the core.
 */

import type { MorphConfig } from './formats';

export interface NumberParam {
  readonly kind: 'number';
  /** Dotted path into `MorphConfig`, an index for array elements: "damping.0". */
  readonly path: string;
  readonly label: string;
  readonly help: string;
  readonly min: number;
  readonly max: number;
  /** Excludes `min` itself (a strictly positive quantity). */
  readonly minExclusive?: boolean;
  readonly step: number;
  readonly integer?: boolean;
  /** Allows an empty field, meaning `null` (a criterion switched off). */
  readonly optional?: boolean;
}

export interface ChoiceParam {
  readonly kind: 'choice';
  readonly path: string;
  readonly label: string;
  readonly help: string;
  readonly options: readonly (readonly [value: string, label: string])[];
}

export interface FlagParam {
  readonly kind: 'flag';
  readonly path: string;
  readonly label: string;
  readonly help: string;
  /** The flag acts only while the choice at `path` is `value`; its box is disabled otherwise. */
  readonly needs?: { readonly path: string; readonly value: string };
}

export type Param = NumberParam | ChoiceParam | FlagParam;

export interface Group {
  readonly title: string;
  readonly params: readonly Param[];
}

export const GROUPS: readonly Group[] = [
  {
    title: 'Material and element',
    params: [
      {
        kind: 'number',
        path: 'material.E',
        label: 'Young’s modulus E (Pa)',
        help: 'Stiffness of the virtual material in the plane-stress law (eq. 3); mapped to normalised units (method.md §1).',
        min: 0,
        minExclusive: true,
        max: 1e13,
        step: 1e6,
      },
      {
        kind: 'number',
        path: 'material.nu',
        label: 'Poisson’s ratio ν',
        help: 'Lateral contraction of the material (eq. 3), between −1 and 0.5.',
        min: -0.999,
        max: 0.499,
        step: 0.01,
      },
      {
        kind: 'number',
        path: 'material.rho',
        label: 'Density ρ (kg/m³)',
        help: 'Mass density of the material in the mass matrix M (eq. 14).',
        min: 0,
        minExclusive: true,
        max: 1e6,
        step: 10,
      },
      {
        kind: 'number',
        path: 'sigma.factor',
        label: 'σ (× node spacing)',
        help: 'Width σ of the Gaussian interpolants of the element (eq. 1), as a multiple of the mean node spacing.',
        min: 0,
        minExclusive: true,
        max: 20,
        step: 0.1,
      },
      {
        kind: 'choice',
        path: 'rigid_modes',
        label: 'Rigid modes',
        help: 'Exact: K projected off the nodal translations and rotation, so the lowest three modes have ω² = 0 and a rigid motion costs no strain energy; element: the paper’s, only rigid-like (method.md §1).',
        options: [
          ['exact', 'exact (ω² = 0)'],
          ['element', 'the element’s own'],
        ],
      },
    ],
  },
  {
    title: 'Loads and dynamics',
    params: [
      {
        kind: 'number',
        path: 'k',
        label: 'Load stiffness k',
        help: 'Spring constant of the attraction pulling matched nodes to their partners (eq. 20–21): R = k M̂ (X₂ − X) with consistent loads, k (X₂ − X) with nodal ones.',
        min: 0,
        max: 1000,
        step: 0.1,
      },
      {
        kind: 'choice',
        path: 'loads',
        label: 'Loads',
        help: 'Consistent: the attraction of eq. 20–21 read as a body force interpolated like the displacement, M̂ = M / mean diag(M); nodal: the paper’s literal force on each node (method.md §5).',
        options: [
          ['consistent', 'consistent (body force)'],
          ['nodal', 'nodal (the paper’s)'],
        ],
      },
      {
        kind: 'number',
        path: 'dt',
        label: 'Time step Δt',
        help: 'Step of the Newmark integration (eq. 15), normalised time.',
        min: 0,
        minExclusive: true,
        max: 100,
        step: 0.1,
      },
      {
        kind: 'number',
        path: 'damping.0',
        label: 'Damping ξ₁ (lowest mode)',
        help: 'Critical damping ratio at the lowest non-rigid mode, fixing Rayleigh’s C = αM + βK (eq. 5).',
        min: 0,
        max: 1,
        step: 0.001,
      },
      {
        kind: 'number',
        path: 'damping.1',
        label: 'Damping ξ₂ (highest mode)',
        help: 'Critical damping ratio at the highest kept mode (eq. 5).',
        min: 0,
        max: 1,
        step: 0.001,
      },
      {
        kind: 'number',
        path: 'newmark.alpha',
        label: 'Newmark α',
        help: 'Newmark’s α (eq. 15–17); ¼ with δ = ½ is the average acceleration rule. Needs 2α ≥ δ.',
        min: 0,
        max: 1,
        step: 0.01,
      },
      {
        kind: 'number',
        path: 'newmark.delta',
        label: 'Newmark δ',
        help: 'Newmark’s δ (eq. 15–17), at least ½.',
        min: 0.5,
        max: 1,
        step: 0.01,
      },
      {
        kind: 'number',
        path: 'modes_fraction',
        label: 'Modes kept (fraction)',
        help: 'Fraction of the 2m modes kept in the superposition (eq. 12), lowest first: 1 = all, 0.667 = two thirds.',
        min: 0,
        minExclusive: true,
        max: 1,
        step: 0.01,
      },
      {
        kind: 'number',
        path: 'cx',
        label: 'Initial displacement c_X',
        help: 'Start part of the way: U⁰ = c_X (X₂ − X₁) (eq. 18, 22).',
        min: -1,
        max: 1,
        step: 0.05,
      },
      {
        kind: 'number',
        path: 'cv',
        label: 'Initial velocity c_V',
        help: 'Initial modal velocity Ẋ⁰ = c_V X⁰ (eq. 19); acts only with c_X ≠ 0.',
        min: -10,
        max: 10,
        step: 0.05,
      },
      {
        kind: 'flag',
        path: 'implicit_loads',
        label: 'Implicit loads',
        help: 'Treat the attraction implicitly, stable for any k (beyond the paper; the paper uses explicit loads R^t, eq. 16).',
      },
      {
        kind: 'flag',
        path: 'settle',
        label: 'Settle onto B',
        help: 'When the free dynamics has had its first swing without arriving, raise and critically damp the attraction until the shape lands on B (method.md §6; consistent loads only).',
        needs: { path: 'loads', value: 'consistent' },
      },
      {
        kind: 'flag',
        path: 'self_contact',
        label: 'Self-contact',
        help: 'Keep the in-betweens from crossing themselves: a barrier between non-adjacent parts of the contour and a step limit, released if it holds the shape short of B (method.md §6; consistent loads only).',
        needs: { path: 'loads', value: 'consistent' },
      },
      {
        kind: 'choice',
        path: 'rigid',
        label: 'Rigid part',
        help: 'Remove the similarity between the shapes first (paper §6.2, method.md §8), or animate it as a turn and a scaling beside the dynamics.',
        options: [
          ['none', 'kept in the dynamics'],
          ['remove', 'removed first'],
          ['animate', 'animated apart'],
        ],
      },
    ],
  },
  {
    title: 'Matching',
    params: [
      {
        kind: 'choice',
        path: 'matching.method',
        label: 'Method',
        help: 'How the pairs are found (method.md §3): the paper’s eq. 9 as written (image axes, mutual best); eq. 9 in the contour frame read by mutual best, an optimal one-to-one assignment, or one that keeps the contour order; or sequence (the default): the contour order kept, nodes of either shape left out where cheaper, on Z plus shape contexts.',
        options: [
          ['sequence', 'sequence'],
          ['paper', 'paper (eq. 9)'],
          ['mutual', 'mutual best'],
          ['optimal', 'optimal'],
          ['ordered', 'ordered'],
        ],
      },
      {
        kind: 'number',
        path: 'matching.skip_low',
        label: 'Skip lowest modes',
        help: 'Modes left out of the signatures (method.md §3): the lowest are rigid-like.',
        min: 0,
        max: 100,
        step: 1,
        integer: true,
      },
      {
        kind: 'number',
        path: 'matching.count',
        label: 'Modes compared',
        help: 'Modes in the signatures compared by eq. 9; empty: a quarter of 2m.',
        min: 1,
        max: 10000,
        step: 1,
        integer: true,
        optional: true,
      },
    ],
  },
  {
    title: 'Stop criteria',
    params: [
      {
        kind: 'number',
        path: 'stop_mean',
        label: 'Approach, mean (px)',
        help: 'Stop when the matched nodes are this close to their partners on average (the paper’s approach criterion, §7: 220 px over 59 nodes ≈ 3.7 px; method.md §6). Empty: off.',
        min: 0,
        max: 1000,
        step: 0.1,
        optional: true,
      },
      {
        kind: 'number',
        path: 'stop_total',
        label: 'Approach, total (px)',
        help: 'Stop when the summed distance of the matched nodes to their partners is below this (the paper’s approach criterion, §7; method.md §6). Empty: off.',
        min: 0,
        max: 1e6,
        step: 1,
        optional: true,
      },
      {
        kind: 'number',
        path: 'equilibrium',
        label: 'Equilibrium (px)',
        help: 'Stop when no node moves more than this in one step: dynamic equilibrium of eq. 10 reached (method.md §6).',
        min: 0,
        max: 100,
        step: 0.001,
      },
      {
        kind: 'number',
        path: 'max_steps',
        label: 'Step limit',
        help: 'Stop after this many Newmark steps (eq. 15) at most (method.md §6).',
        min: 1,
        max: 100000,
        step: 1,
        integer: true,
      },
    ],
  },
];

export const PARAMS: readonly Param[] = GROUPS.flatMap((g) => g.params);

/** The value at a dotted path. */
export function get(config: unknown, path: string): unknown {
  return path
    .split('.')
    .reduce<unknown>(
      (v, key) =>
        v === null || typeof v !== 'object' ? undefined : (v as Record<string, unknown>)[key],
      config,
    );
}

/** A copy of `config` with the value at `path` replaced (arrays stay arrays). */
export function set<T>(config: T, path: string, value: unknown): T {
  const [head, ...rest] = path.split('.');
  if (head === undefined) return config;
  const node = (config ?? {}) as Record<string, unknown>;
  const copy: Record<string, unknown> | unknown[] = Array.isArray(node) ? [...node] : { ...node };
  (copy as Record<string, unknown>)[head] =
    rest.length === 0 ? value : set(node[head], rest.join('.'), value);
  return copy as T;
}

/** Reads the text of a number field: the value, or a message saying what is wrong. */
export function parseNumber(
  p: NumberParam,
  text: string,
): { value: number | null } | { error: string } {
  const t = text.trim();
  if (t === '')
    return p.optional ? { value: null } : { error: `${p.label} is needed (give a number)` };
  const v = Number(t);
  if (!Number.isFinite(v)) return { error: `“${t}” is not a number (give a number)` };
  if (p.integer && !Number.isInteger(v)) return { error: `${p.label} must be a whole number` };
  const low = p.minExclusive ? v <= p.min : v < p.min;
  if (low || v > p.max) {
    const from = p.minExclusive ? `more than ${p.min}` : `${p.min}`;
    return { error: `${p.label} must be from ${from} to ${p.max}, got ${v}` };
  }
  return { value: v };
}

/** Cross-parameter rules the fields alone cannot check (Newmark's stability condition). */
export function crossCheck(config: MorphConfig): string | null {
  const { alpha, delta } = config.newmark;
  if (2 * alpha < delta)
    return `Newmark needs 2α ≥ δ, got α = ${alpha}, δ = ${delta} (raise α or lower δ)`;
  return null;
}
