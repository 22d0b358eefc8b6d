/**
 * The colour bar of a morph view in HTML, under the frame the core draws without text: its
 * caption, gradient and ticks from the core's `LegendInfo`. The page's player and the embed
 * both show it, so that their text is the browser's and scales with the page.
 */

import type { LegendInfo } from '../protocol';
import { element, h } from './dom';
import './legend.css';

/** The elements of a colour bar: `#P-caption`, `#P-bar`, `#P-ticks` for a prefix P. */
export interface LegendParts {
  readonly caption: HTMLElement;
  readonly bar: HTMLDivElement;
  readonly ticks: HTMLDivElement;
}

/** The elements of this page's colour bar `prefix` (`legend`, the morph view's, by default). */
export function legendParts(prefix = 'legend'): LegendParts {
  return {
    caption: element(`#${prefix}-caption`, HTMLElement),
    bar: element(`#${prefix}-bar`, HTMLDivElement),
    ticks: element(`#${prefix}-ticks`, HTMLDivElement),
  };
}

/** Shows `legend`, or empties the bar when there is none. */
export function showLegend(parts: LegendParts, legend: LegendInfo | null): void {
  if (!legend) {
    parts.caption.textContent = '';
    parts.caption.title = '';
    parts.bar.style.background = '';
    parts.ticks.replaceChildren();
    return;
  }
  // The quantity and its unit's name; what the unit means is a hover away.
  parts.caption.textContent = legend.short_caption;
  parts.caption.title = legend.caption;
  const n = Math.max(1, legend.colors.length - 1);
  const stops = legend.colors.map(([r, g, b], k) => `rgb(${r} ${g} ${b}) ${(100 * k) / n}%`);
  parts.bar.style.background = `linear-gradient(to right, ${stops.join(', ')})`;
  parts.ticks.replaceChildren(
    ...legend.ticks.map((tick) => {
      const label = h('span', {}, tick.label);
      label.style.left = `${100 * tick.t}%`;
      // The end labels stay inside the bar's width.
      const shift = tick.t < 0.08 ? 0 : tick.t > 0.92 ? -100 : -50;
      label.style.transform = `translateX(${shift}%)`;
      return label;
    }),
  );
}
