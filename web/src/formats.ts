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
    readonly pick?: ColourPick;
    /** Objects the threshold found and the tracing left out (absent when none). */
    readonly others?: number;
  };
  /** A traced object's outline in its image, which the image morph follows between the nodes. */
  readonly outline?: readonly Point[];
}

/** The core's `ColourPick`: the seed pixel and the tolerance ΔE (CIE76) of a pick by colour. */
export interface ColourPick {
  readonly at: Point;
  readonly tolerance: number;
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
  /** Pick the object by colour instead of the threshold (absent or null: threshold). */
  readonly pick?: ColourPick | null;
}

/** The core's `Material`, SI units: Young's modulus E (Pa), Poisson's ratio ν, density ρ (kg/m³). */
export interface Material {
  readonly name: string;
  readonly E: number;
  readonly nu: number;
  readonly rho: number;
}

export type Sigma = { readonly factor: number } | { readonly absolute: number };

/** How the attraction of eq. 20–21 becomes forces (the core's `Loads`, method.md §5). */
export type Loads = 'consistent' | 'nodal';

/** Whether the model's three lowest modes are made exactly rigid (the core's `RigidModes`,
 * method.md §1). */
export type RigidModes = 'exact' | 'element';

/** The core's `ModelParams`. */
export interface ModelParams {
  readonly sigma: Sigma;
  readonly material: Material;
  readonly rigid_modes: RigidModes;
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
    readonly method: 'paper' | 'mutual' | 'optimal' | 'ordered' | 'sequence';
    readonly skip_low: number;
    readonly count: number | null;
  };
  readonly stop_total: number | null;
  readonly stop_mean: number | null;
  readonly equilibrium: number;
  readonly max_steps: number;
  readonly divergence_steps: number;
  readonly implicit_loads: boolean;
  readonly loads: Loads;
  readonly rigid_modes: RigidModes;
  readonly settle: boolean;
  readonly self_contact: boolean;
  readonly unmatched: 'contour' | 'paper';
}

/** The Rayleigh damping a morph used for the ratios asked (the core's `DampingFit`, method.md §2). */
export interface DampingFit {
  /** The ratios asked for, [ξ₁, ξ₂]. */
  readonly ratios: readonly [number, number];
  /** ω₁ (lowest non-rigid kept mode) and ω₂ (highest kept mode). */
  readonly omegas: readonly [number, number];
  /** α̂ and β̂ as used: C = α̂M + β̂K (eq. 5). */
  readonly rayleigh: { readonly alpha: number; readonly beta: number };
  /** False when the exact two-ratio fit would need a negative coefficient, and the
   * stiffness-proportional α̂ = 0, β̂ = 2 √(ξ₁ξ₂ / (ω₁ω₂)) was used instead. */
  readonly exact: boolean;
}

/** physmorph-result/1, the fields the page reads; `damping`, `settled_from` and
 * `contact_released` are absent in files written before them. */
export interface ResultJson {
  readonly format: 'physmorph-result/1';
  readonly parameters: MorphConfig;
  readonly a: ShapeJson;
  readonly b: ShapeJson;
  readonly matches: MatchesJson;
  readonly damping?: DampingFit;
  /** The step at which the settling phase began (method.md §6), `null` when it was not used. */
  readonly settled_from?: number | null;
  /** The step after which the self-contact was released (method.md §6), or `null`. */
  readonly contact_released?: number | null;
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
