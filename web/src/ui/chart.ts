/**
 * The energy chart (the paper's figure 9) drawn by the browser from the core's `ChartInfo`:
 * the core chooses the axes, ticks, captions and colours; this draws them with canvas 2D and
 * the page's font, so that its text scales with the page and is never a bitmap.
 */

import type { ChartInfo } from '../protocol';

const INK = '#222';
const GRID = '#e1e1e1';
/** Text size in CSS pixels. */
const FONT_PX = 12;
/** Padding and gaps in CSS pixels. */
const PAD = 6;

/** About how many ticks the chart's axes get at a size in CSS pixels. */
export function tickCounts(cssWidth: number, cssHeight: number): { y: number; x: number } {
  return {
    y: Math.min(8, Math.max(2, Math.floor(cssHeight / 45))),
    x: Math.min(10, Math.max(2, Math.floor(cssWidth / 60))),
  };
}

/** Draws `info` over the whole of `canvas`, whose bitmap is its CSS box times `ratio`. */
export function drawChart(canvas: HTMLCanvasElement, info: ChartInfo, ratio: number): void {
  const c = canvas.getContext('2d');
  if (!c) return;
  const [w, h] = [canvas.width / ratio, canvas.height / ratio];
  c.setTransform(ratio, 0, 0, ratio, 0, 0);
  c.fillStyle = '#fff';
  c.fillRect(0, 0, w, h);
  c.font = `${FONT_PX}px system-ui, sans-serif`;
  c.textBaseline = 'middle';
  const rgb = ([r, g, b]: readonly number[]) => `rgb(${r} ${g} ${b})`;
  const widest = (labels: readonly { label: string }[]) =>
    Math.max(0, ...labels.map((t) => c.measureText(t.label).width));
  const [first, second] = info.series;
  if (!first) return;

  // The key: a swatch and caption per series and one for the pinned run, wrapped onto as many
  // rows as the width needs.
  const entries = info.series.map((s) => ({
    caption: s.short_caption,
    color: rgb(s.color),
    dashed: false,
  }));
  if (info.pinned_caption) entries.push({ caption: info.pinned_caption, color: INK, dashed: true });
  const row = FONT_PX + 4;
  let [kx, ky] = [PAD, PAD + row / 2];
  const placed = entries.map((e) => {
    const width = 18 + c.measureText(e.caption).width;
    if (kx > PAD && kx + width > w - PAD) [kx, ky] = [PAD, ky + row];
    const at = { ...e, x: kx, y: ky };
    kx += width + 16;
    return at;
  });
  for (const e of placed) {
    c.strokeStyle = e.color;
    c.lineWidth = 2;
    c.setLineDash(e.dashed ? [4, 3] : []);
    c.beginPath();
    c.moveTo(e.x, e.y);
    c.lineTo(e.x + 14, e.y);
    c.stroke();
    c.fillStyle = INK;
    c.textAlign = 'left';
    c.fillText(e.caption, e.x + 18, e.y, Math.max(1, w - e.x - 18 - PAD));
  }
  c.setLineDash([]);

  const x0 = PAD + widest(first.ticks) + PAD;
  const x1 = Math.max(x0 + 1, w - PAD - (second ? widest(second.ticks) + PAD + 4 : 10));
  const y0 = ky + row / 2 + PAD + FONT_PX / 2;
  const y1 = Math.max(y0 + 1, h - PAD - 2 * row);
  const xOf = (step: number) => x0 + ((x1 - x0) * step) / Math.max(1, info.steps - 1);
  const yOf = (t: number) => y1 - (y1 - y0) * t;

  // The left axis' ticks as grid lines, labelled in its series' colour; the right axis' as
  // marks.
  c.textAlign = 'right';
  for (const t of first.ticks) {
    const y = Math.round(yOf(t.t)) + 0.5;
    c.fillStyle = GRID;
    c.fillRect(x0, y - 0.5, x1 - x0, 1);
    c.fillStyle = rgb(first.color);
    c.fillText(t.label, x0 - PAD, y);
  }
  if (second) {
    c.textAlign = 'left';
    for (const t of second.ticks) {
      const y = Math.round(yOf(t.t)) + 0.5;
      c.fillStyle = INK;
      c.fillRect(x1, y - 0.5, 4, 1);
      c.fillStyle = rgb(second.color);
      c.fillText(t.label, x1 + 4 + PAD / 2, y);
    }
  }
  c.textAlign = 'center';
  c.fillStyle = INK;
  for (const t of info.step_ticks) {
    const x = Math.round(xOf(t.value)) + 0.5;
    c.fillRect(x - 0.5, y1, 1, 4);
    c.fillText(t.label, x, y1 + 4 + row / 2);
  }
  c.fillText('step', (x0 + x1) / 2, y1 + 4 + (3 * row) / 2);
  c.fillRect(x0, y0, 1, y1 - y0 + 1);
  c.fillRect(x0, y1, x1 - x0 + 1, 1);
  if (second) c.fillRect(x1, y0, 1, y1 - y0 + 1);

  // The curves: the pinned run's dashed under the current run's.
  const curve = (values: readonly number[], min: number, max: number, dashed: boolean) => {
    c.setLineDash(dashed ? [4, 3] : []);
    c.beginPath();
    values.forEach((v, i) => {
      const [x, y] = [xOf(i), yOf((v - min) / (max - min))];
      if (i === 0) c.moveTo(x, y);
      else c.lineTo(x, y);
    });
    c.stroke();
  };
  c.lineWidth = 2;
  for (const s of info.series) {
    c.strokeStyle = rgb(s.color);
    if (s.pinned) curve(s.pinned, s.min, s.max, true);
    curve(s.values, s.min, s.max, false);
  }
  c.setLineDash([]);
}
