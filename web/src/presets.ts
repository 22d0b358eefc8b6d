/**
 * Method presets: the settings that choose between physmorph's dynamics (consistent loads,
 * exact rigid modes, the settling phase, self-contact, unmatched nodes along B's contour) and
 * the paper's as printed, which the
 * command line calls `--preset paper-literal`. The physmorph settings are the core's defaults.
 */

import type { MorphConfig } from './formats';

export type MethodSettings = Pick<
  MorphConfig,
  'loads' | 'rigid_modes' | 'settle' | 'self_contact' | 'implicit_loads' | 'unmatched'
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
});

export const METHODS: readonly Method[] = [
  {
    id: 'physmorph',
    label: 'physmorph defaults',
    help: 'The core’s defaults: consistent loads, exact rigid modes, the settling phase and self-contact, so that the shape lands on B without crossing itself (method.md §1, §5, §6).',
    settings: settingsOf,
  },
  {
    id: 'paper-literal',
    label: 'paper, literal',
    help: 'The paper as printed, to reproduce its figures: nodal loads, the element’s rigid-like modes, explicit loads (eq. 16), no settling phase, no self-contact, eq. 21 for unmatched nodes.',
    settings: () => ({
      loads: 'nodal',
      rigid_modes: 'element',
      settle: false,
      self_contact: false,
      implicit_loads: false,
      unmatched: 'paper',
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
