/**
 * The matches view: both shapes, a line between each matched pair, and clicks that pair a
 * node of A with a node of B or unpair a node of A.
 */

import { css, SHAPE_A, SHAPE_B } from '../palette';
import type { Point, ShapeJson } from '../formats';
import { removePairOf, togglePair } from '../state';

type Pairs = readonly (readonly [number, number])[];

export class MatchesView {
  private a: ShapeJson | null = null;
  private b: ShapeJson | null = null;
  private pairs: Pairs = [];
  private chosen: number | null = null;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    /** The reader changed the pairs. */
    private readonly edited: (pairs: [number, number][]) => void,
  ) {
    canvas.addEventListener('click', (e) => this.click(e));
  }

  show(a: ShapeJson | null, b: ShapeJson | null, pairs: Pairs): void {
    this.a = a;
    this.b = b;
    this.pairs = pairs;
    this.draw();
  }

  private fit(): { s: number; x: number; y: number } {
    const pts = [...(this.a?.nodes ?? []), ...(this.b?.nodes ?? [])];
    if (pts.length === 0) return { s: 1, x: 0, y: 0 };
    const xs = pts.map((p) => p[0]);
    const ys = pts.map((p) => p[1]);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const m = 16;
    const s = Math.min(
      (this.canvas.width - 2 * m) / Math.max(x1 - x0, 1),
      (this.canvas.height - 2 * m) / Math.max(y1 - y0, 1),
    );
    return {
      s,
      x: m - s * x0 + (this.canvas.width - 2 * m - s * (x1 - x0)) / 2,
      y: m - s * y0 + (this.canvas.height - 2 * m - s * (y1 - y0)) / 2,
    };
  }

  private draw(): void {
    const c = this.canvas.getContext('2d');
    if (!c) return;
    const { s, x, y } = this.fit();
    const at = (p: Point): Point => [x + s * p[0], y + s * p[1]];
    c.fillStyle = '#fff';
    c.fillRect(0, 0, this.canvas.width, this.canvas.height);
    const a = this.a?.nodes ?? [];
    const b = this.b?.nodes ?? [];
    c.strokeStyle = '#8a8a8a';
    c.lineWidth = 1;
    c.beginPath();
    for (const [i, j] of this.pairs) {
      const [p, q] = [a[i], b[j]];
      if (!p || !q) continue;
      c.moveTo(...at(p));
      c.lineTo(...at(q));
    }
    c.stroke();
    const outline = (nodes: readonly Point[], color: string) => {
      c.strokeStyle = color;
      c.fillStyle = color;
      c.lineWidth = 1.5;
      c.beginPath();
      nodes.forEach((p, i) => (i === 0 ? c.moveTo(...at(p)) : c.lineTo(...at(p))));
      c.closePath();
      c.stroke();
      for (const p of nodes) {
        const [u, v] = at(p);
        c.fillRect(u - 2.5, v - 2.5, 5, 5);
      }
    };
    outline(a, css(SHAPE_A));
    outline(b, css(SHAPE_B));
    const chosen = this.chosen === null ? undefined : a[this.chosen];
    if (chosen) {
      const [u, v] = at(chosen);
      c.strokeStyle = '#111';
      c.lineWidth = 2;
      c.beginPath();
      c.arc(u, v, 7, 0, 2 * Math.PI);
      c.stroke();
    }
  }

  /** The node of `nodes` nearest the click, within 10 canvas pixels. */
  private nearest(nodes: readonly Point[], cx: number, cy: number): number | null {
    const { s, x, y } = this.fit();
    let best: number | null = null;
    let bestD = 10;
    nodes.forEach((p, i) => {
      const d = Math.hypot(x + s * p[0] - cx, y + s * p[1] - cy);
      if (d < bestD) [best, bestD] = [i, d];
    });
    return best;
  }

  private click(e: MouseEvent): void {
    const r = this.canvas.getBoundingClientRect();
    const cx = ((e.clientX - r.left) * this.canvas.width) / r.width;
    const cy = ((e.clientY - r.top) * this.canvas.height) / r.height;
    const inA = this.nearest(this.a?.nodes ?? [], cx, cy);
    const inB = this.nearest(this.b?.nodes ?? [], cx, cy);
    if (this.chosen !== null && inB !== null) {
      this.edited(togglePair(this.pairs, this.chosen, inB));
      this.chosen = null;
    } else if (inA !== null && this.pairs.some(([i]) => i === inA) && this.chosen === inA) {
      this.edited(removePairOf(this.pairs, inA));
      this.chosen = null;
    } else {
      this.chosen = inA;
    }
    this.draw();
  }
}
