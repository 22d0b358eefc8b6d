/**
 * The morph parameters as the page lists them. Their bounds, defaults, units, equations and
 * help are the core's parameter schema (`physmorph::schema`, read through the wasm's
 * `defaults()`); this file adds only what the page shows: the groups, the labels, the words
 * beside each choice, and which switch depends on which choice.
 */

import type { MorphConfig } from './formats';

/** The values a number parameter takes, as the core's `schema::Range`. */
export interface Range {
  readonly min: number | null;
  readonly min_exclusive: boolean;
  readonly max: number | null;
  readonly max_exclusive: boolean;
  readonly integer: boolean;
}

interface EntryBase {
  /** Dotted path into `MorphConfig`, an index for array elements: "damping.0". */
  readonly name: string;
  readonly unit: string;
  readonly equation: string;
  readonly help: string;
  readonly default: unknown;
}

/** One entry of the core's parameter schema. */
export type SchemaEntry =
  | (EntryBase & {
      readonly kind: 'number';
      readonly range: Range;
      /** `null` accepted (a criterion switched off). */
      readonly optional: boolean;
      /** At least `factor` times the parameter `of`. */
      readonly at_least: { readonly of: string; readonly factor: number } | null;
    })
  | (EntryBase & { readonly kind: 'choice'; readonly options: readonly string[] })
  | (EntryBase & { readonly kind: 'flag' });

export type Schema = readonly SchemaEntry[];

/** A number field: the schema's entry and the page's label. */
export type NumberParam = Extract<SchemaEntry, { kind: 'number' }> & {
  readonly path: string;
  readonly label: string;
};

export type ChoiceParam = Extract<SchemaEntry, { kind: 'choice' }> & {
  readonly path: string;
  readonly label: string;
  /** The schema's options, each with the words the page shows for it. */
  readonly choices: readonly (readonly [value: string, label: string])[];
};

export type FlagParam = Extract<SchemaEntry, { kind: 'flag' }> & {
  readonly path: string;
  readonly label: string;
  /** The flag acts only while the choice at `path` is `value`; its box is disabled otherwise. */
  readonly needs?: { readonly path: string; readonly value: string };
};

export type Param = NumberParam | ChoiceParam | FlagParam;

export interface Group {
  readonly title: string;
  readonly params: readonly Param[];
}

/** How the page shows one parameter: the schema entry `path`, with a label. */
interface Shown {
  readonly path: string;
  readonly label: string;
  /** Words for a choice's options, by value. */
  readonly labels?: Readonly<Record<string, string>>;
  readonly needs?: { readonly path: string; readonly value: string };
}

const CONSISTENT = { path: 'loads', value: 'consistent' } as const;

/** The panel's groups, in order. */
export const LAYOUT: readonly { readonly title: string; readonly params: readonly Shown[] }[] = [
  {
    title: 'Material and element',
    params: [
      { path: 'material.E', label: 'Young’s modulus E (Pa)' },
      { path: 'material.nu', label: 'Poisson’s ratio ν' },
      { path: 'material.rho', label: 'Density ρ (kg/m³)' },
      { path: 'sigma.factor', label: 'σ (× node spacing)' },
      {
        path: 'rigid_modes',
        label: 'Rigid modes',
        labels: { exact: 'exact (ω² = 0)', element: 'the element’s own' },
      },
    ],
  },
  {
    title: 'Loads and dynamics',
    params: [
      { path: 'k', label: 'Load stiffness k' },
      {
        path: 'loads',
        label: 'Loads',
        labels: { consistent: 'consistent (body force)', nodal: 'nodal (paper)' },
      },
      {
        path: 'unmatched',
        label: 'Unmatched nodes',
        labels: { contour: 'along B’s contour', paper: 'eq. 21 (the paper’s)' },
      },
      { path: 'dt', label: 'Time step Δt' },
      { path: 'damping.0', label: 'Damping ξ₁ (lowest mode)' },
      { path: 'damping.1', label: 'Damping ξ₂ (highest mode)' },
      { path: 'newmark.alpha', label: 'Newmark α' },
      { path: 'newmark.delta', label: 'Newmark δ' },
      { path: 'modes_fraction', label: 'Modes kept (fraction)' },
      { path: 'cx', label: 'Initial displacement c_X' },
      { path: 'cv', label: 'Initial velocity c_V' },
      { path: 'implicit_loads', label: 'Implicit loads' },
      { path: 'settle', label: 'Settle onto B', needs: CONSISTENT },
      { path: 'self_contact', label: 'Self-contact', needs: CONSISTENT },
      {
        path: 'rigid',
        label: 'Rigid part',
        labels: {
          none: 'kept in the dynamics',
          remove: 'removed first',
          animate: 'animated apart',
        },
      },
    ],
  },
  {
    title: 'Matching',
    params: [
      {
        path: 'matching.method',
        label: 'Method',
        labels: { paper: 'paper (eq. 9)', mutual: 'mutual best' },
      },
      { path: 'matching.skip_low', label: 'Skip lowest modes' },
      { path: 'matching.count', label: 'Modes compared' },
    ],
  },
  {
    title: 'Stop criteria',
    params: [
      { path: 'stop_mean', label: 'Approach, mean (px)' },
      { path: 'stop_total', label: 'Approach, total (px)' },
      { path: 'equilibrium', label: 'Equilibrium (px)' },
      { path: 'max_steps', label: 'Step limit' },
    ],
  },
];

/**
 * The panel's groups over the core's `schema`: each shown parameter with the schema's bounds,
 * default and help (its equation added). Throws when the page shows a parameter the core
 * does not list (a page built against another core).
 */
export function bind(schema: Schema): readonly Group[] {
  return LAYOUT.map(({ title, params }) => ({
    title,
    params: params.map((shown): Param => {
      const entry = schema.find((e) => e.name === shown.path);
      if (!entry) throw new Error(`the core has no parameter “${shown.path}” (rebuild the page)`);
      const help = entry.equation ? `${entry.help} (${entry.equation})` : entry.help;
      const common = { path: shown.path, label: shown.label, help };
      if (entry.kind === 'choice')
        return {
          ...entry,
          ...common,
          choices: entry.options.map((v) => [v, shown.labels?.[v] ?? v] as const),
        };
      if (entry.kind === 'flag')
        return shown.needs ? { ...entry, ...common, needs: shown.needs } : { ...entry, ...common };
      return { ...entry, ...common };
    }),
  }));
}

/** Every parameter of `groups`, in order. */
export function flatten(groups: readonly Group[]): readonly Param[] {
  return groups.flatMap((g) => g.params);
}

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

/** What a range accepts, in words, as the core's `Range` says it: "a number > -1 and < 0.5". */
export function describe(r: Range): string {
  const what = r.integer ? 'a whole number' : 'a number';
  const low = r.min === null ? null : `${r.min_exclusive ? '>' : '≥'} ${r.min}`;
  const high = r.max === null ? null : `${r.max_exclusive ? '<' : '≤'} ${r.max}`;
  if (r.min !== null && r.max !== null && !r.min_exclusive && !r.max_exclusive)
    return `${what} from ${r.min} to ${r.max}`;
  if (low !== null && high !== null) return `${what} ${low} and ${high}`;
  return low !== null ? `${what} ${low}` : high !== null ? `${what} ${high}` : what;
}

/** Whether `v` lies in `r`, as the core's `Range::contains`. */
export function within(r: Range, v: number): boolean {
  if (!Number.isFinite(v) || (r.integer && !Number.isInteger(v))) return false;
  if (r.min !== null && (r.min_exclusive ? v <= r.min : v < r.min)) return false;
  if (r.max !== null && (r.max_exclusive ? v >= r.max : v > r.max)) return false;
  return true;
}

/** Characters a number field (5 rem wide) shows whole. */
const FIELD_CHARACTERS = 8;

/**
 * The text a number field shows for `v`: its plain form, or when that is longer than the
 * field holds and the exponent form shorter, the exponent form (Young's modulus 1080000000 as
 * 1.08e+9). Both are the shortest digits that read back as `v` exactly (ECMAScript's
 * Number::toString and toExponential()), so showing a value and reading it back changes
 * nothing.
 */
export function shown(v: number): string {
  const plain = String(v);
  const exponent = v.toExponential();
  return plain.length > FIELD_CHARACTERS && exponent.length < plain.length ? exponent : plain;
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
  if (!within(p.range, v)) return { error: `${p.label} must be ${describe(p.range)}, got ${v}` };
  return { value: v };
}

/**
 * The bounds one parameter sets on another (the schema's `at_least`: Newmark's 2α ≥ δ), which
 * the fields alone cannot check: a message, or null when `config` keeps them.
 */
export function crossCheck(config: MorphConfig, params: readonly Param[]): string | null {
  for (const p of params) {
    if (p.kind !== 'number' || !p.at_least) continue;
    const { of, factor } = p.at_least;
    const v = get(config, p.path);
    const other = get(config, of);
    if (typeof v !== 'number' || typeof other !== 'number' || v >= factor * other) continue;
    const label = params.find((q) => q.path === of)?.label ?? of;
    return `${p.label} must be at least ${factor} × ${label} = ${factor * other}, got ${v} (raise it or lower ${label})`;
  }
  return null;
}
