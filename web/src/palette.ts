/** The colours the page draws with, shared by the canvas and its legend. */

import type { Rgba } from './protocol';

/** Source shape A. */
export const SHAPE_A: Rgba = [200, 45, 45, 255];
/** Target shape B. */
export const SHAPE_B: Rgba = [30, 90, 200, 255];

/** CSS notation of a colour, for the legend. */
export function css([r, g, b, a]: Rgba): string {
  return `rgb(${r} ${g} ${b} / ${a / 255})`;
}

/** Colours laid end to end as the core takes them: 4 bytes per shape. */
export function pack(colors: readonly Rgba[]): Uint8Array {
  const bytes = new Uint8Array(colors.length * 4);
  colors.forEach((c, i) => bytes.set(c, i * 4));
  return bytes;
}
