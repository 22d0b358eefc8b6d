/**
 * One input pane (source A or target B): an example shape, an image (file picker, drag and
 * drop, paste), a shape file or a drawing, with the contour settings and a live preview of
 * the traced nodes. A click on an image picks the object: the component under it, or with
 * "colour pick" the region of similar colour around it (method.md §10), shown shaded over the
 * preview. Whatever fails is said next to the control and leaves the pane as it was.
 */

import type { Core } from '../core';
import { css, SHAPE_A, SHAPE_B } from '../palette';
import { isShapeJson, type ContourParams, type Point, type ShapeJson } from '../formats';
import { readImage, type ReadImage } from '../image-file';
import type { ImageInput } from '../protocol';
import { messageOf } from '../service';
import { outlineOfPath, outlineOfSvg, svgKind } from '../svg-shape';
import { MAX_STORED_IMAGE, type PaneInput, type PaneState, type Side } from '../state';
import { bytesOfDataUrl, element, h, say } from './dom';

/** What a pane needs from the page. */
export interface PaneHost {
  readonly core: Core;
  readonly examples: readonly string[];
  readonly maxNodes: number;
  /** The colour pick's tolerance slider: its largest and initial value, ΔE. */
  readonly tolerance: { readonly max: number; readonly initial: number };
  examplePair(name: string): Promise<{ a: ShapeJson; b: ShapeJson }>;
  /** A new state and shape were taken. */
  changed(side: Side, state: PaneState, shape: ShapeJson): void;
}

const SIDE_NAME = { a: 'Source A', b: 'Target B' } as const;
const PREVIEW = { width: 320, height: 240 } as const;
/** The line under a pane's preview: how to give it a shape, and while drawing, how to draw. */
const HINT = {
  idle: 'Drop or paste (Ctrl+V) an image or SVG here.',
  drawing: 'Drag on the preview to draw the outline; press Draw again to stop.',
} as const;

/**
 * What the pane's line says of the objects a threshold found and the tracing left out (a word's
 * other letters): nothing when there are none, else how many and that a click traces another.
 */
function leftOut(shape: ShapeJson | null): string {
  const others = shape?.source?.others ?? 0;
  if (others === 0) return '';
  return ` · ${others} other object${others === 1 ? '' : 's'} left out: click one to trace it`;
}

/** The traced pixels behind a pane's shape, kept to trace again when a setting changes. */
type Traceable = { image: ImageInput; name: string; bitmap: ImageBitmap | null };

export class Pane {
  state: PaneState;
  shape: ShapeJson | null = null;
  private traceable: Traceable | null = null;
  private drawing: Point[] | null = null;
  private drawMode = false;
  /** "colour pick" chosen, the click that picks not yet made. */
  private pickMode = false;
  private tracing = false;
  private wasTunable = false;
  private queued: Partial<ContourParams> | null = null;
  private readonly ui;

  constructor(
    readonly side: Side,
    private readonly root: HTMLElement,
    private readonly host: PaneHost,
    initial: PaneState,
  ) {
    this.state = initial;
    const id = (name: string) => `${name}-${side}`;
    const options = host.examples.flatMap((e) => [
      h('option', { value: `${e}:a` }, `${e}: A`),
      h('option', { value: `${e}:b` }, `${e}: B`),
    ]);
    root.append(
      h(
        'div',
        { class: 'row pane-head' },
        h('h2', { id: id('title') }, SIDE_NAME[side]),
        h('label', { class: 'file-button', for: id('file') }, 'Open…'),
        h('input', {
          id: id('file'),
          type: 'file',
          accept: 'image/*,.json,.svg',
          class: 'visually-hidden',
          'aria-label': `${SIDE_NAME[side]}: open an image or a shape file`,
        }),
        h('button', { id: id('draw'), type: 'button', 'aria-pressed': 'false' }, 'Draw'),
      ),
      h(
        'div',
        { class: 'row' },
        h('label', { for: id('example'), class: 'visually-hidden' }, `${SIDE_NAME[side]} example`),
        h(
          'select',
          { id: id('example') },
          h('option', { value: '' }, '— image or drawing —'),
          ...options,
        ),
      ),
      h('canvas', {
        id: id('preview'),
        class: 'preview',
        width: String(PREVIEW.width),
        height: String(PREVIEW.height),
        tabindex: '0',
        role: 'img',
        'aria-label': `${SIDE_NAME[side]} preview: drop or paste an image here; click an object to pick it`,
      }),
      h('p', { class: 'hint', id: id('hint'), 'aria-live': 'polite' }, HINT.idle),
      h(
        'details',
        { class: 'tracing', id: id('tracing') },
        h('summary', {}, 'Tracing'),
        h(
          'div',
          { class: 'row' },
          h(
            'label',
            {
              for: id('nodes'),
              title: 'Number of contour nodes N: the element is 2N × 2N (method.md §1)',
            },
            'Nodes',
          ),
          h('input', {
            id: id('nodes'),
            type: 'number',
            min: '3',
            max: String(host.maxNodes),
            step: '1',
            inputmode: 'numeric',
          }),
          h(
            'label',
            {
              for: id('threshold-mode'),
              title:
                'Grey level separating object and background; Otsu picks it from the histogram',
            },
            'Threshold',
          ),
          h(
            'select',
            { id: id('threshold-mode') },
            h('option', { value: 'otsu' }, 'Otsu'),
            h('option', { value: 'level' }, 'level'),
            h('option', { value: 'pick' }, 'colour pick'),
          ),
          h('input', {
            id: id('threshold'),
            type: 'range',
            min: '0',
            max: '255',
            value: '128',
            'aria-label': `${SIDE_NAME[side]} threshold level`,
          }),
          h('label', { for: id('invert') }, 'Object'),
          h(
            'select',
            { id: id('invert') },
            h('option', { value: 'auto' }, 'guess'),
            h('option', { value: 'light' }, 'light on dark'),
            h('option', { value: 'dark' }, 'dark on light'),
          ),
        ),
        h(
          'div',
          { class: 'row' },
          h(
            'label',
            {
              for: id('tolerance'),
              title:
                'Colour pick: how far in colour (ΔE, CIE76) the object may stray from the pixel clicked',
            },
            'Tolerance ΔE',
          ),
          h('input', {
            id: id('tolerance'),
            type: 'range',
            min: '0',
            max: String(host.tolerance.max),
            step: '0.5',
            value: String(host.tolerance.initial),
          }),
          h('output', { id: id('tolerance-value'), for: id('tolerance') }),
        ),
      ),
      h('p', { class: 'error', id: id('error'), role: 'alert', hidden: '' }),
      h('p', { class: 'pane-info', id: id('info'), 'aria-live': 'polite' }),
    );
    this.ui = {
      example: element(`#${id('example')}`, HTMLSelectElement, root),
      file: element(`#${id('file')}`, HTMLInputElement, root),
      draw: element(`#${id('draw')}`, HTMLButtonElement, root),
      hint: element(`#${id('hint')}`, HTMLParagraphElement, root),
      preview: element(`#${id('preview')}`, HTMLCanvasElement, root),
      nodes: element(`#${id('nodes')}`, HTMLInputElement, root),
      thresholdMode: element(`#${id('threshold-mode')}`, HTMLSelectElement, root),
      threshold: element(`#${id('threshold')}`, HTMLInputElement, root),
      invert: element(`#${id('invert')}`, HTMLSelectElement, root),
      tolerance: element(`#${id('tolerance')}`, HTMLInputElement, root),
      toleranceValue: element(`#${id('tolerance-value')}`, HTMLOutputElement, root),
      error: element(`#${id('error')}`, HTMLParagraphElement, root),
      info: element(`#${id('info')}`, HTMLParagraphElement, root),
      tracing: element(`#${id('tracing')}`, HTMLDetailsElement, root),
    };
    this.listen();
    this.showControls();
  }

  /** The encoded image behind the shape, when it is an image file (for the image morph). */
  imageBytes(): Uint8Array<ArrayBuffer> | null {
    const image = this.traceable?.image;
    return image && 'bytes' in image ? image.bytes : null;
  }

  /** Loads the pane's state (at start, or from a session); on failure keeps the old one. */
  async load(state: PaneState): Promise<boolean> {
    const input = state.input;
    try {
      if (input.kind === 'example') {
        const pair = await this.host.examplePair(input.name);
        this.traceable = null;
        this.commit(state, pair[input.side]);
      } else if (input.kind === 'shape') {
        this.traceable = null;
        this.commit(state, input.shape);
      } else if (input.dataUrl) {
        await this.traceFile(bytesOfDataUrl(input.dataUrl), input.name, state);
      } else {
        this.fail(
          `the image “${input.name}” was too large to keep across a reload (open it again)`,
        );
        return false;
      }
      return true;
    } catch (thrown) {
      this.fail(messageOf(thrown));
      return false;
    }
  }

  /** Takes an image, SVG or shape file. */
  async open(file: Blob, name: string): Promise<void> {
    const bytes = new Uint8Array(await file.arrayBuffer());
    if (name.toLowerCase().endsWith('.svg') || file.type === 'image/svg+xml') {
      await this.fromSvg(new TextDecoder().decode(bytes), name);
      return;
    }
    if (name.toLowerCase().endsWith('.json') || file.type === 'application/json') {
      let shape: unknown;
      try {
        shape = JSON.parse(new TextDecoder().decode(bytes));
      } catch {
        this.fail(`${name} is not JSON (open a physmorph-shape/1 file or an image)`);
        return;
      }
      if (!isShapeJson(shape)) {
        this.fail(`${name} is not a physmorph-shape/1 file (open a shape file or an image)`);
        return;
      }
      this.traceable = null;
      this.commit({ ...this.state, input: { kind: 'shape', name, shape } }, shape);
      return;
    }
    const dataUrl = bytes.length * 1.4 < MAX_STORED_IMAGE ? await dataUrlOf(file) : null;
    // A colour pick's seed belongs to the old picture: the new one waits for its own click.
    const contour = { ...this.state.contour, pick: null };
    await this.traceFile(bytes, name, { contour, input: { kind: 'image', name, dataUrl } });
  }

  /** An SVG document or path data as the pane's shape: its first closed outline (or the
   * path given) at the pane's node count ({@link outlineOfSvg}). */
  private async fromSvg(text: string, name: string): Promise<void> {
    try {
      const xy = svgKind(text) === 'path' ? outlineOfPath(text) : outlineOfSvg(text);
      const { shape } = await this.host.core.call('outline', {
        xy,
        nodes: this.state.contour.nodes,
      });
      this.traceable = null;
      this.commit({ ...this.state, input: { kind: 'shape', name, shape } }, shape);
    } catch (thrown) {
      this.fail(`${name}: ${messageOf(thrown)}`);
    }
  }

  /** Traces an image file's bytes, read for the core by {@link readImage}. */
  private async traceFile(
    bytes: Uint8Array<ArrayBuffer>,
    name: string,
    state: PaneState,
  ): Promise<boolean> {
    let image: ReadImage;
    try {
      image = await readImage(bytes, name);
    } catch (thrown) {
      this.fail(messageOf(thrown));
      return false;
    }
    return this.trace({ image: { bytes: image.png }, name, bitmap: image.bitmap }, state);
  }

  private async trace(source: Traceable, state: PaneState): Promise<boolean> {
    try {
      const { shape } = await this.host.core.call('contour', {
        image: source.image,
        name: source.name,
        params: state.contour,
      });
      this.traceable = source;
      // A drawing is saved as its traced shape, which follows the settings.
      const input = state.input.kind === 'shape' ? { ...state.input, shape } : state.input;
      this.commit({ ...state, input }, shape);
      return true;
    } catch (thrown) {
      this.fail(messageOf(thrown));
      return false;
    }
  }

  private commit(state: PaneState, shape: ShapeJson): void {
    this.state = state;
    this.shape = shape;
    say(this.ui.error, '');
    this.showControls();
    this.preview();
    this.host.changed(this.side, state, shape);
  }

  private fail(message: string): void {
    say(this.ui.error, message);
    this.showControls();
  }

  /** Sets the controls to the state, which undoes a change that failed. */
  private showControls(): void {
    const { input, contour } = this.state;
    this.ui.example.value = input.kind === 'example' ? `${input.name}:${input.side}` : '';
    this.ui.nodes.value = String(contour.nodes);
    const picking = Boolean(contour.pick) || this.pickMode;
    const level = typeof contour.threshold === 'object';
    this.ui.thresholdMode.value = picking ? 'pick' : level ? 'level' : 'otsu';
    if (typeof contour.threshold === 'object')
      this.ui.threshold.value = String(contour.threshold.level);
    this.ui.invert.value = contour.invert === null ? 'auto' : contour.invert ? 'dark' : 'light';
    if (contour.pick) this.ui.tolerance.value = String(contour.pick.tolerance);
    this.ui.toleranceValue.textContent = this.ui.tolerance.value;
    const tunable = this.traceable !== null;
    // An image's tracing settings matter: they open when one is loaded (an example has none).
    if (tunable && !this.wasTunable) this.ui.tracing.open = true;
    this.wasTunable = tunable;
    for (const c of [this.ui.nodes, this.ui.thresholdMode]) c.disabled = !tunable;
    this.ui.threshold.disabled = !tunable || picking || !level;
    this.ui.invert.disabled = !tunable || picking;
    this.ui.tolerance.disabled = !tunable || !picking;
    const n = this.shape?.nodes.length;
    this.ui.info.textContent = n === undefined ? '' : `${n} nodes${leftOut(this.shape)}`;
  }

  /**
   * Traces again with changed contour settings, or says why not and restores them. Changes
   * made while a trace runs (a threshold slider dragged) are merged and traced once it is done.
   */
  private async retune(contour: Partial<ContourParams>): Promise<void> {
    if (!this.traceable) return;
    if (this.tracing) {
      this.queued = { ...this.queued, ...contour };
      return;
    }
    this.tracing = true;
    try {
      await this.trace(this.traceable, {
        ...this.state,
        contour: { ...this.state.contour, ...contour },
      });
    } finally {
      this.tracing = false;
    }
    const next = this.queued;
    this.queued = null;
    if (next) await this.retune(next);
  }

  private listen(): void {
    const ui = this.ui;
    ui.example.addEventListener('change', () => {
      const [name, side] = ui.example.value.split(':');
      if (!name || (side !== 'a' && side !== 'b')) return;
      const input: PaneInput = { kind: 'example', name, side };
      void this.load({ ...this.state, input });
    });
    ui.file.addEventListener('change', () => {
      const file = ui.file.files?.[0];
      if (file) void this.open(file, file.name);
      ui.file.value = '';
    });
    // The whole pane takes a dropped file, and a pasted one while any of its controls has
    // the focus (a pasted text, with no file, is left to the field it goes to).
    this.root.addEventListener('dragover', (e) => {
      e.preventDefault();
      ui.preview.classList.add('drop');
    });
    this.root.addEventListener('dragleave', () => ui.preview.classList.remove('drop'));
    this.root.addEventListener('drop', (e) => {
      e.preventDefault();
      ui.preview.classList.remove('drop');
      const file = e.dataTransfer?.files[0];
      if (file) void this.open(file, file.name);
    });
    this.root.addEventListener('paste', (e) => {
      const file = [...(e.clipboardData?.files ?? [])][0];
      if (file) {
        e.preventDefault();
        void this.open(file, file.name || 'pasted image');
        return;
      }
      // SVG markup or path data pasted outside a text field is a shape.
      const text = e.clipboardData?.getData('text/plain') ?? '';
      const field = e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
      const kind = svgKind(text);
      if (!field && kind) {
        e.preventDefault();
        void this.fromSvg(text, kind === 'path' ? 'pasted path' : 'pasted SVG');
      }
    });
    ui.nodes.addEventListener('change', () => {
      const n = Number(ui.nodes.value);
      if (!Number.isInteger(n) || n < 3 || n > this.host.maxNodes) {
        this.fail(
          `the node count must be a whole number from 3 to ${this.host.maxNodes}, got “${ui.nodes.value}”`,
        );
        return;
      }
      void this.retune({ nodes: n });
    });
    const threshold = () =>
      void this.retune({
        threshold:
          ui.thresholdMode.value === 'otsu' ? 'otsu' : { level: Number(ui.threshold.value) },
        pick: null,
      });
    ui.thresholdMode.addEventListener('change', () => {
      // Choosing the colour pick waits for the click on the object.
      this.pickMode = ui.thresholdMode.value === 'pick';
      if (this.pickMode) {
        say(this.ui.error, '');
        this.showControls();
        this.ui.info.textContent = 'Click the object in the preview to pick it by its colour.';
      } else threshold();
    });
    // The preview follows the slider as it moves.
    ui.threshold.addEventListener('input', threshold);
    ui.tolerance.addEventListener('input', () => {
      ui.toleranceValue.textContent = ui.tolerance.value;
      const pick = this.state.contour.pick;
      if (pick) void this.retune({ pick: { at: pick.at, tolerance: Number(ui.tolerance.value) } });
    });
    ui.invert.addEventListener(
      'change',
      () =>
        void this.retune({
          invert: ui.invert.value === 'auto' ? null : ui.invert.value === 'dark',
        }),
    );
    ui.draw.addEventListener('click', () => {
      this.drawMode = !this.drawMode;
      // A toggle keeps its label and says its state by aria-pressed (WAI-ARIA's button
      // pattern); what to do next is the hint's, under the preview, where the column has room.
      ui.draw.setAttribute('aria-pressed', String(this.drawMode));
      ui.hint.textContent = this.drawMode ? HINT.drawing : HINT.idle;
    });
    ui.preview.addEventListener('pointerdown', (e) => {
      if (!this.drawMode) return;
      ui.preview.setPointerCapture(e.pointerId);
      this.drawing = [this.canvasPoint(e)];
    });
    ui.preview.addEventListener('pointermove', (e) => {
      if (!this.drawing) return;
      this.drawing.push(this.canvasPoint(e));
      this.sketch(this.drawing);
    });
    ui.preview.addEventListener('pointerup', () => {
      const drawn = this.drawing;
      this.drawing = null;
      if (drawn) void this.fromDrawing(drawn);
    });
    ui.preview.addEventListener('click', (e) => {
      if (this.drawMode || !this.traceable) return;
      const at = this.imagePoint(this.canvasPoint(e));
      if (!at) return;
      if (this.pickMode || this.state.contour.pick)
        void this.retune({ pick: { at, tolerance: Number(ui.tolerance.value) } });
      else void this.retune({ object: { at } });
    });
  }

  private canvasPoint(e: MouseEvent): Point {
    const r = this.ui.preview.getBoundingClientRect();
    return [
      ((e.clientX - r.left) * this.ui.preview.width) / r.width,
      ((e.clientY - r.top) * this.ui.preview.height) / r.height,
    ];
  }

  /** The image size a shape was traced on, or the example canvas. */
  private frameSize(): { width: number; height: number } {
    const s = this.traceable;
    if (s && 'width' in s.image) return { width: s.image.width, height: s.image.height };
    if (s?.bitmap) return { width: s.bitmap.width, height: s.bitmap.height };
    const src = this.shape?.source;
    if (src?.width && src.height) return { width: src.width, height: src.height };
    const xs = this.shape?.nodes.map((p) => Math.max(p[0], p[1])) ?? [400];
    return { width: Math.max(400, ...xs), height: Math.max(400, ...xs) };
  }

  /** Scale and offset that fit the frame into the preview. */
  private fit(): { s: number; x: number; y: number } {
    const { width, height } = this.frameSize();
    const s = Math.min(PREVIEW.width / width, PREVIEW.height / height);
    return { s, x: (PREVIEW.width - s * width) / 2, y: (PREVIEW.height - s * height) / 2 };
  }

  private imagePoint([cx, cy]: Point): Point | null {
    const { s, x, y } = this.fit();
    const { width, height } = this.frameSize();
    const p: Point = [(cx - x) / s, (cy - y) / s];
    return p[0] >= 0 && p[1] >= 0 && p[0] < width && p[1] < height ? p : null;
  }

  private preview(): void {
    const context = this.ui.preview.getContext('2d');
    if (!context) return;
    const { s, x, y } = this.fit();
    context.fillStyle = '#fff';
    context.fillRect(0, 0, PREVIEW.width, PREVIEW.height);
    const bitmap = this.traceable?.bitmap;
    const frame = this.frameSize();
    if (bitmap) context.drawImage(bitmap, x, y, frame.width * s, frame.height * s);
    const nodes = this.shape?.nodes ?? [];
    context.strokeStyle = this.side === 'a' ? css(SHAPE_A) : css(SHAPE_B);
    context.fillStyle = context.strokeStyle;
    context.lineWidth = 2;
    context.beginPath();
    nodes.forEach(([px, py], i) =>
      i === 0 ? context.moveTo(x + px * s, y + py * s) : context.lineTo(x + px * s, y + py * s),
    );
    context.closePath();
    // A colour pick's region (the outline's inside, holes filled) shaded over the image.
    if (this.state.contour.pick && bitmap) {
      context.globalAlpha = 0.35;
      context.fill();
      context.globalAlpha = 1;
    }
    context.stroke();
    for (const [px, py] of nodes) context.fillRect(x + px * s - 2, y + py * s - 2, 4, 4);
  }

  private sketch(points: Point[]): void {
    const context = this.ui.preview.getContext('2d');
    if (!context) return;
    context.fillStyle = '#fff';
    context.fillRect(0, 0, PREVIEW.width, PREVIEW.height);
    context.strokeStyle = '#222';
    context.lineWidth = 2;
    context.beginPath();
    points.forEach(([px, py], i) => (i === 0 ? context.moveTo(px, py) : context.lineTo(px, py)));
    context.stroke();
  }

  /** Fills the drawn loop on a white picture and traces it as any image. */
  private async fromDrawing(points: Point[]): Promise<void> {
    if (points.length < 3) {
      this.fail('the drawing is too short (drag around the shape you want)');
      return;
    }
    const canvas = new OffscreenCanvas(PREVIEW.width, PREVIEW.height);
    const context = canvas.getContext('2d');
    if (!context) return;
    context.fillStyle = '#fff';
    context.fillRect(0, 0, PREVIEW.width, PREVIEW.height);
    context.fillStyle = '#000';
    context.beginPath();
    points.forEach(([px, py], i) => (i === 0 ? context.moveTo(px, py) : context.lineTo(px, py)));
    context.closePath();
    context.fill();
    const data = context.getImageData(0, 0, PREVIEW.width, PREVIEW.height).data;
    const image: ImageInput = {
      rgba: new Uint8ClampedArray(data),
      width: PREVIEW.width,
      height: PREVIEW.height,
    };
    const placeholder: ShapeJson = { format: 'physmorph-shape/1', nodes: [], closed: true };
    this.pickMode = false;
    await this.trace(
      { image, name: 'drawing', bitmap: null },
      {
        input: { kind: 'shape', name: 'drawing', shape: placeholder },
        contour: {
          ...this.state.contour,
          object: 'largest',
          threshold: 'otsu',
          invert: null,
          pick: null,
        },
      },
    );
  }
}

function dataUrlOf(file: Blob): Promise<string> {
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(String(reader.result));
    reader.onerror = () => reject(new Error('the file could not be read (try again)'));
    reader.readAsDataURL(file);
  });
}
