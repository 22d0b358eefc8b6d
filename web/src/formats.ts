/**
 * The JSON formats of shared/cli.md as the page sees them. The core writes and validates them;
 * these types only say what the page reads.
 */

export type Point = readonly [number, number];

/** physmorph-shape/1. */
export interface ShapeJson {
  readonly format: 'physmorph-shape/1';
  readonly nodes: readonly Point[];
  readonly closed: boolean;
  readonly source?: {
    readonly image?: string;
    readonly width?: number;
    readonly height?: number;
    readonly threshold?: number;
    readonly inverted?: boolean;
  };
}

/** physmorph-matches/1. */
export interface MatchesJson {
  readonly format: 'physmorph-matches/1';
  readonly method?: string;
  readonly pairs: readonly (readonly [number, number])[];
  readonly unmatched_a: readonly number[];
  readonly unmatched_b: readonly number[];
  readonly affinity?: readonly (readonly number[])[];
}

/** The core's `ContourParams`. */
export interface ContourParams {
  readonly nodes: number;
  readonly threshold: 'otsu' | { readonly level: number };
  readonly invert: boolean | null;
  readonly object: 'largest' | { readonly at: Point };
  readonly blur: number;
}

/** The core's `Material`, SI units: Young's modulus E (Pa), Poisson's ratio ν, density ρ (kg/m³). */
export interface Material {
  readonly name: string;
  readonly E: number;
  readonly nu: number;
  readonly rho: number;
}

export type Sigma = { readonly factor: number } | { readonly absolute: number };

/** The core's `ModelParams`. */
export interface ModelParams {
  readonly sigma: Sigma;
  readonly material: Material;
}

/** The core's `MorphConfig` (the `"parameters"` of physmorph-result/1). */
export interface MorphConfig {
  readonly sigma: Sigma;
  readonly material: Material;
  readonly k: number;
  readonly dt: number;
  readonly damping: readonly [number, number];
  readonly newmark: { readonly alpha: number; readonly delta: number };
  readonly modes_fraction: number;
  readonly cx: number;
  readonly cv: number;
  readonly rigid: 'none' | 'remove' | 'animate';
  readonly matching: {
    readonly method: 'mutual' | 'optimal' | 'ordered';
    readonly skip_low: number;
    readonly count: number | null;
  };
  readonly stop_total: number | null;
  readonly stop_mean: number | null;
  readonly equilibrium: number;
  readonly max_steps: number;
  readonly divergence_steps: number;
  readonly implicit_loads: boolean;
}

/** The core's `Quality` of a morph's in-betweens (core/src/quality.rs). */
export interface Quality {
  readonly ends_simple: boolean;
  readonly first_self_intersection: number | null;
  readonly halfway_area: number;
  readonly end_area_mean: number;
  readonly halfway_area_ratio: number;
  readonly edge_distortion_max: number;
  readonly edge_distortion_mean: number;
}

export function isShapeJson(x: unknown): x is ShapeJson {
  if (typeof x !== 'object' || x === null) return false;
  const s = x as Record<string, unknown>;
  return (
    s['format'] === 'physmorph-shape/1' &&
    Array.isArray(s['nodes']) &&
    s['nodes'].every(
      (p: unknown) =>
        Array.isArray(p) && p.length === 2 && p.every((c: unknown) => Number.isFinite(c)),
    )
  );
}
