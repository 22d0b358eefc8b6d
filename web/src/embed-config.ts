/**
 * What the embed page shows, read from its URL: `example=NAME` or `data=URL` (a same-origin
 * physmorph-session/1 file), `color`, `autoplay=1`, `controls=0|1`, and any morph parameter
 * by its `MorphConfig` name: numbers (`k=2`, `max_steps=80`, `damping.0=0.01`), choices
 * (`loads=nodal`, `rigid_modes=element`) and switches as 1 or 0 (`settle=0`).
 */

import type { MorphConfig } from './formats';
import { parseNumber, set, type Param } from './params';
import { COLOR_MODES, type ColorMode } from './state';

export interface EmbedConfig {
  readonly example: string | null;
  readonly data: string | null;
  readonly color: ColorMode;
  readonly autoplay: boolean;
  readonly controls: boolean;
  readonly config: MorphConfig;
  /** Parameters that were refused, with why. */
  readonly problems: readonly string[];
}

const FLAG_TEXTS = new Map([
  ['1', true],
  ['true', true],
  ['0', false],
  ['false', false],
]);

/** The embed's settings from its URL `search`, each parameter read by `params` (the schema's). */
export function readEmbed(
  search: string,
  defaults: MorphConfig,
  params: readonly Param[],
): EmbedConfig {
  const q = new URLSearchParams(search);
  const color = q.get('color');
  let config = defaults;
  const problems: string[] = [];
  for (const p of params) {
    const text = q.get(p.path);
    if (text === null) continue;
    if (p.kind === 'number') {
      const read = parseNumber(p, text);
      if ('error' in read) problems.push(read.error);
      else config = set(config, p.path, read.value);
    } else if (p.kind === 'flag') {
      if (FLAG_TEXTS.has(text)) config = set(config, p.path, FLAG_TEXTS.get(text));
      else problems.push(`${p.label} cannot be “${text}” (use 1 or 0)`);
    } else if (p.options.includes(text)) {
      config = set(config, p.path, text);
    } else {
      problems.push(`${p.label} cannot be “${text}” (use ${p.options.join(', ')})`);
    }
  }
  return {
    example: q.get('example'),
    data: q.get('data'),
    color: COLOR_MODES.includes(color as ColorMode) ? (color as ColorMode) : 'energy-local',
    autoplay: q.get('autoplay') !== '0',
    controls: q.get('controls') !== '0',
    config,
    problems,
  };
}
