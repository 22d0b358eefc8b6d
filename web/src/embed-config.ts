/**
 * What the embed page shows, read from its URL: `example=NAME`, `data=URL` (a same-origin
 * physmorph-session/1 file) or `shape-a=D&shape-b=D` (two SVG paths' `d`, sampled at
 * `nodes=N` nodes, 60 by default), `color`, `autoplay=1`, `controls=0|1`, and any morph parameter
 * by its `MorphConfig` name: numbers (`k=2`, `max_steps=80`, `damping.0=0.01`), choices
 * (`loads=nodal`, `rigid_modes=element`) and switches as 1 or 0 (`settle=0`).
 */

import type { MorphConfig } from './formats';
import { parseNumber, set, type Param } from './params';
import { COLOR_MODES, type ColorMode } from './state';

export interface EmbedConfig {
  readonly example: string | null;
  readonly data: string | null;
  /** The two SVG paths' `d`, when the shapes are given so. */
  readonly paths: { readonly a: string; readonly b: string } | null;
  /** Nodes of the shapes made from paths. */
  readonly nodes: number;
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

/** The embed's settings from its URL `search`, each parameter read by `params` (the schema's),
 * a path's node count `defaultNodes` unless given, at most `maxNodes` (the core's). */
export function readEmbed(
  search: string,
  defaults: MorphConfig,
  params: readonly Param[],
  defaultNodes: number,
  maxNodes: number,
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
  const [pathA, pathB] = [q.get('shape-a'), q.get('shape-b')];
  if ((pathA === null) !== (pathB === null))
    problems.push('give both shape-a and shape-b (two SVG path strings), or neither');
  const nodesText = q.get('nodes');
  const nodes = nodesText === null ? defaultNodes : Number(nodesText);
  if (!Number.isInteger(nodes) || nodes < 3 || nodes > maxNodes)
    problems.push(`nodes must be a whole number from 3 to ${maxNodes}, got “${nodesText}”`);
  return {
    example: q.get('example'),
    data: q.get('data'),
    paths: pathA !== null && pathB !== null ? { a: pathA, b: pathB } : null,
    nodes,
    color: COLOR_MODES.includes(color as ColorMode) ? (color as ColorMode) : 'energy-local',
    autoplay: q.get('autoplay') !== '0',
    controls: q.get('controls') !== '0',
    config,
    problems,
  };
}
