/**
 * Method presets: the settings that choose between physmorph's dynamics (consistent loads,
 * exact rigid modes, the settling phase, self-contact, unmatched nodes along B's contour, the
 * rigid part animated apart) and the paper's as printed, which the
 * command line calls `--preset paper-literal`. The physmorph settings are the core's defaults.
 */

import type { MorphConfig } from './formats';

export type MethodSettings = Pick<
  MorphConfig,
  'loads' | 'rigid_modes' | 'settle' | 'self_contact' | 'implicit_loads' | 'unmatched' | 'rigid'
>;

export interface Method {
  readonly id: 'physmorph' | 'paper-literal';
  readonly label: string;
  readonly help: string;
  /** The settings, given the core's defaults. */
  settings(defaults: MorphConfig): MethodSettings;
}

/** The method settings of `config`, in one order. */
const settingsOf = (config: MethodSettings): MethodSettings => ({
  loads: config.loads,
  rigid_modes: config.rigid_modes,
  settle: config.settle,
  self_contact: config.self_contact,
  implicit_loads: config.implicit_loads,
  unmatched: config.unmatched,
  rigid: config.rigid,
});

export const METHODS: readonly Method[] = [
  {
    id: 'physmorph',
    label: 'physmorph defaults',
    help: 'The core’s defaults: consistent loads, exact rigid modes, the settling phase and self-contact, so that the shape lands on B without crossing itself, and the rigid part animated apart, so that a turn does not shrink the shape (method.md §1, §5, §6, §8).',
    settings: settingsOf,
  },
  {
    id: 'paper-literal',
    label: 'paper, literal',
    help: 'The paper as printed, to reproduce its figures: nodal loads, the element’s rigid-like modes, explicit loads (eq. 16), no settling phase, no self-contact, eq. 21 for unmatched nodes, the rigid part left to the dynamics.',
    settings: () => ({
      loads: 'nodal',
      rigid_modes: 'element',
      settle: false,
      self_contact: false,
      implicit_loads: false,
      unmatched: 'paper',
      rigid: 'none',
    }),
  },
];

/** `config` with the settings of `method`. */
export function withMethod(
  config: MorphConfig,
  method: Method,
  defaults: MorphConfig,
): MorphConfig {
  return { ...config, ...method.settings(defaults) };
}

/** The method whose settings `config` has, if any. */
export function methodOf(config: MorphConfig, defaults: MorphConfig): Method | undefined {
  const own = JSON.stringify(settingsOf(config));
  return METHODS.find((m) => JSON.stringify(settingsOf(m.settings(defaults))) === own);
}

/** One of the paper's experiments (§7) as the page replays it: a built-in pair and one or two
 * runs; with two, the first is pinned and the second runs beside it. */
export interface Experiment {
  readonly id: string;
  /** A short name, for the menu. */
  readonly label: string;
  /** What it replays. */
  readonly help: string;
  /** The built-in pair it runs on. */
  readonly pair: string;
  /** The configurations, from the core's defaults and materials; the first pinned. */
  runs(defaults: MorphConfig): MorphConfig[];
}

/** The settings of the paper's first experiment (figs. 6-9): the paper's method as printed,
 * polyethylene, k = 1, Δt = 1, critical damping 0.5 % to 3 %, and the approach criterion at
 * the mean distance of its last experiment, 3.7 px (220 px over 59 nodes). */
function paperSettings(defaults: MorphConfig): MorphConfig {
  const literal = METHODS.find((m) => m.id === 'paper-literal');
  const base = literal ? withMethod(defaults, literal, defaults) : defaults;
  return { ...base, k: 1, dt: 1, damping: [0.005, 0.03], stop_mean: 3.7 };
}

/** The paper's experiments, on the built-in pair that deforms most. The paper's own contours
 * (pedobarography) are not shipped; its settings are. */
export const EXPERIMENTS: readonly Experiment[] = [
  {
    id: 'figs-6-9',
    label: 'Figs. 6-9: settings',
    help: 'The paper’s first experiment: its method as printed, polyethylene, k = 1, Δt = 1, critical damping 0.5-3 %, stopped at a mean approach of 3.7 px.',
    pair: 'square-to-flower',
    runs: (d) => [paperSettings(d)],
  },
  {
    id: 'figs-11-12',
    label: 'Figs. 11-12: k',
    help: 'The paper’s second experiment: the same settings with k = 30 (pinned, left) against k = 60 (right); a stronger pull arrives in fewer steps.',
    pair: 'square-to-flower',
    runs: (d) => [
      { ...paperSettings(d), k: 30 },
      { ...paperSettings(d), k: 60 },
    ],
  },
  {
    id: 'figs-14-15',
    label: 'Figs. 14-15: modes',
    help: 'The paper’s third experiment: the same settings with 2/3 of the modes (pinned, left) against all of them (right); fewer modes take more steps.',
    pair: 'square-to-flower',
    runs: (d) => [
      { ...paperSettings(d), modes_fraction: 2 / 3 },
      { ...paperSettings(d), modes_fraction: 1 },
    ],
  },
];
