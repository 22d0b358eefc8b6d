/**
 * Run, progress and cancel; then play, pause, step, scrub and speed over the morph's frames,
 * the colour mode with its legend (drawn by the core into the frame), the energy and
 * displacement chart, the image-morph view, the exports and sessions.
 */

import { CancelledError, type Core } from '../core';
import type { MorphConfig, ShapeJson } from '../formats';
import {
  isAnimation,
  type ExportKind,
  type FrameStyle,
  type MorphSummary,
  type Picture,
} from '../protocol';
import { describeQuality } from '../quality';
import { describeDamping, describeRun } from '../run-status';
import { messageOf } from '../service';
import { advance, COLOR_MODES, type ColorMode, type SessionState } from '../state';
import { download, element, fitCanvas, paint, say, type Fitted } from './dom';
import { drawChart, tickCounts } from './chart';
import { legendParts, showLegend } from './legend';

export interface PlayerHost {
  shapes(): [ShapeJson, ShapeJson] | null;
  pairs(): readonly (readonly [number, number])[] | null;
  config(): MorphConfig;
  images(): { a: Uint8Array<ArrayBuffer>; b: Uint8Array<ArrayBuffer> } | null;
  session(): object;
  restore(session: unknown): Promise<void>;
  /** A run morphed the images too (the page shows them). */
  imagesMorphed(): void;
}

/** Size of the exported frames, pixels: fixed, whatever the window's size. */
const EXPORT_SIZE = { width: 560, height: 480 } as const;

/** Longest run, ms, after which a change re-runs the morph by itself (issue #22): quicker runs
 * answer a parameter at once, slower ones wait for Run. */
const LIVE_MS = 300;

/** The same bound for the page's first run, ms, which also compiles the wasm code it runs
 * through: 525 ms for the default pair whose later runs take 72 ms (Chromium, this machine). */
const LIVE_FIRST_MS = 1000;

/** Most memory the warped frames kept for playback may take, bytes: 256 frames of 512 × 512.
 * A longer or larger image morph keeps its first frames and warps the rest as they play. */
const WARP_CACHE_BYTES = 256 << 20;

/** Wait after the last change before a live run, ms: a slider dragged runs once it rests. */
const LIVE_DEBOUNCE_MS = 120;

const FILE_NAMES: Record<ExportKind, string> = {
  gif: 'physmorph.gif',
  png: 'physmorph.png',
  svg: 'physmorph.svg',
  json: 'physmorph.json',
  'warp-gif': 'physmorph-images.gif',
  'warp-png': 'physmorph-images.png',
  'warp-webm': 'physmorph-images.webm',
};

/** The exports of the image morph, offered when both panes held images. */
const isImageExport = (what: ExportKind): boolean => what.startsWith('warp-');

export class Player {
  private summary: MorphSummary | null = null;
  private warped = false;
  private step = 0;
  private playing = false;
  private last = 0;
  private drawing = false;
  private pending = false;
  private exporting = false;
  private running = false;
  /** A change came while a run ran: run again once it ends, and show that run instead. */
  private again = false;
  /** How long the last finished run took, ms (Infinity before the first). */
  private lastMs = Number.POSITIVE_INFINITY;
  private liveTimer = 0;
  /** Runs finished, shown as the view's data-run (the browser tests read it). */
  private runs = 0;
  /** The warped frames of the run shown, by step, kept so that playback only paints them: a
   * 512 × 512 frame takes 25-45 ms to warp in wasm, more than a step lasts at 30 steps/s. */
  private warps: (Picture | undefined)[] = [];
  private warpBytes = 0;
  /** The step painted last while playing, and the steps playback skipped since Play, shown as
   * the view's data-dropped (the web benchmark reads it). */
  private painted: number | null = null;
  private dropped = 0;
  /** The step a run showed first: autoplay waits for the warped frames unless it moved. */
  private shownAt = 0;
  /** The configuration of the run shown. */
  private shownConfig: MorphConfig | null = null;
  /** The run pinned for comparison (kept by the worker), and its configuration. */
  private pinned: { summary: MorphSummary; config: MorphConfig } | null = null;
  private readonly pinnedSize: Fitted;
  private host: PlayerHost | null = null;
  private readonly viewSize: Fitted;
  private readonly ui = {
    run: element('#run', HTMLButtonElement),
    cancel: element('#cancel', HTMLButtonElement),
    progress: element('#progress', HTMLProgressElement),
    runInfo: element('#run-info', HTMLSpanElement),
    dampingInfo: element('#damping-info', HTMLParagraphElement),
    quality: element('#quality', HTMLParagraphElement),
    runError: element('#run-error', HTMLParagraphElement),
    view: element('#view', HTMLCanvasElement),
    chart: element('#chart', HTMLCanvasElement),
    warp: element('#warp', HTMLCanvasElement),
    warpError: element('#warp-error', HTMLParagraphElement),
    play: element('#play', HTMLButtonElement),
    back: element('#back', HTMLButtonElement),
    forward: element('#forward', HTMLButtonElement),
    scrub: element('#scrub', HTMLInputElement),
    stepLabel: element('#step-label', HTMLOutputElement),
    speed: element('#speed', HTMLSelectElement),
    color: element('#color', HTMLSelectElement),
    exportError: element('#export-error', HTMLParagraphElement),
    exportRun: element('#export-run', HTMLDivElement),
    exportProgress: element('#export-progress', HTMLProgressElement),
    exportInfo: element('#export-info', HTMLSpanElement),
    stopExport: element('#stop-export', HTMLButtonElement),
    exports: [...document.querySelectorAll<HTMLButtonElement>('button[data-export]')],
    live: element('#live', HTMLInputElement),
    pin: element('#pin', HTMLButtonElement),
    legend: legendParts(),
    stage: element('#stage', HTMLDivElement),
    pinnedFigure: element('#pinned-figure', HTMLElement),
    viewPinned: element('#view-pinned', HTMLCanvasElement),
    pinnedInfo: element('#pinned-info', HTMLElement),
    warpHint: element('#warp-hint', HTMLParagraphElement),
    save: element('#save-session', HTMLButtonElement),
    open: element('#open-session', HTMLInputElement),
  };

  constructor(
    private readonly core: Core,
    private readonly state: () => SessionState,
    private readonly colorChanged: (color: ColorMode) => void,
  ) {
    core.onRestart = () => {
      // A restarted worker keeps no run: the pinned one is gone with it.
      this.showPinned(null);
      this.invalidate();
    };
    this.viewSize = fitCanvas(this.ui.view, () => void this.draw());
    this.pinnedSize = fitCanvas(this.ui.viewPinned, () => void this.draw());
    fitCanvas(this.ui.chart, () => {
      if (this.summary) void this.chart();
    });
  }

  /**
   * The inputs changed (a parameter, a match, a shape): with Live on and a last run quicker
   * than [`LIVE_MS`], the morph runs again by itself once the changes rest, keeping the step's
   * place in t; otherwise the shown morph is dropped and Run offered.
   */
  changed(): void {
    const quick = this.lastMs < (this.runs === 1 ? LIVE_FIRST_MS : LIVE_MS);
    if (this.ui.live.checked && quick && this.summary) {
      clearTimeout(this.liveTimer);
      this.liveTimer = window.setTimeout(() => void this.run(true), LIVE_DEBOUNCE_MS);
      return;
    }
    this.invalidate();
  }

  /** Runs the morph now (the page's first run). */
  start(): void {
    void this.run();
  }

  /** Runs the morph now, once any run in progress is over, and resolves when it is shown. */
  async runNow(): Promise<void> {
    clearTimeout(this.liveTimer);
    await this.idle();
    this.again = false;
    await this.run();
  }

  /**
   * Pins the run shown (`on`), kept beside the next runs, both played at the same place in t
   * with their energy curves on one chart; or lets the pinned run go.
   */
  async pin(on: boolean): Promise<void> {
    await this.idle();
    const shown =
      this.summary && this.shownConfig ? { summary: this.summary, config: this.shownConfig } : null;
    if (on && !shown) return;
    try {
      await this.core.call('pin', { on });
      this.showPinned(on ? shown : null);
      if (this.summary) await this.chart();
      await this.draw();
    } catch (thrown) {
      if (!(thrown instanceof CancelledError)) say(this.ui.runError, messageOf(thrown));
    }
  }

  private showPinned(pinned: { summary: MorphSummary; config: MorphConfig } | null): void {
    this.pinned = pinned;
    const ui = this.ui;
    ui.pinnedFigure.hidden = pinned === null;
    ui.stage.classList.toggle('compare', pinned !== null);
    ui.pin.setAttribute('aria-pressed', String(pinned !== null));
    ui.pin.textContent = pinned ? 'Unpin' : 'Pin';
    this.describePinned();
  }

  /** The pinned run's status, and how its parameters differ from the run shown. */
  private describePinned(): void {
    const pinned = this.pinned;
    if (!pinned) {
      this.ui.pinnedInfo.textContent = '';
      return;
    }
    const now = this.shownConfig;
    const differs = Object.entries(pinned.config)
      .filter(([k, v]) => !now || JSON.stringify(v) !== JSON.stringify(now[k as keyof MorphConfig]))
      .map(
        ([k, v]) =>
          `${k} = ${typeof v === 'number' ? String(Number(v.toPrecision(4))) : JSON.stringify(v)}`,
      );
    const what = differs.length > 0 ? differs.join(', ') : 'the same parameters';
    this.ui.pinnedInfo.textContent = `Pinned: ${describeRun(pinned.summary)}; ${what}`;
  }

  attach(host: PlayerHost): void {
    this.host = host;
    const ui = this.ui;
    ui.run.addEventListener('click', () => void this.run());
    ui.pin.addEventListener('click', () => void this.pin(this.pinned === null));
    ui.cancel.addEventListener('click', () => {
      // Cancel stops the live re-runs waiting too: the worker is free again.
      this.again = false;
      clearTimeout(this.liveTimer);
      this.core.cancel();
    });
    ui.play.addEventListener('click', () => this.toggle());
    ui.back.addEventListener('click', () => this.go(Math.floor(this.step) - 1));
    ui.forward.addEventListener('click', () => this.go(Math.floor(this.step) + 1));
    ui.scrub.addEventListener('input', () => this.go(Number(ui.scrub.value)));
    ui.color.addEventListener('change', () => {
      const color = ui.color.value as ColorMode;
      if (!COLOR_MODES.includes(color)) return;
      this.colorChanged(color);
      void this.showLegend();
      void this.draw();
    });
    for (const b of ui.exports)
      b.addEventListener('click', () => void this.export(b.dataset['export'] as ExportKind));
    ui.stopExport.addEventListener('click', () => void this.core.call('stopExport', {}));
    ui.save.addEventListener('click', () => {
      download(
        JSON.stringify(host.session(), null, 2),
        'physmorph-session.json',
        'application/json',
      );
    });
    ui.open.addEventListener('change', () => {
      const file = ui.open.files?.[0];
      ui.open.value = '';
      if (file) void this.open(file);
    });
  }

  showColor(color: ColorMode): void {
    this.ui.color.value = color;
    void this.showLegend();
    void this.draw();
  }

  /** The shown morph no longer fits the inputs (or the worker was restarted). */
  invalidate(): void {
    this.summary = null;
    this.warped = false;
    this.warps = [];
    this.warpBytes = 0;
    this.ui.warp.hidden = true;
    this.ui.warpHint.hidden = false;
    say(this.ui.warpError, '');
    this.playing = false;
    this.enable(false);
    this.ui.runInfo.textContent = '';
    this.ui.dampingInfo.textContent = '';
    this.ui.quality.textContent = '';
    void this.showLegend();
  }

  /** The page's frames, shown and exported: no text, which the page writes itself
   * ({@link showLegend}). The page's wasm has no typeface (the core's `font` feature, 50 kB
   * gzipped), so its PNG and GIF exports carry none; the SVG export sets its legend in type. */
  private style(): FrameStyle {
    return { color: this.state().color, markers: true, matches: true, legend: true, labels: false };
  }

  /** The colour bar of the run shown, in HTML: caption, gradient and ticks. */
  private async showLegend(): Promise<void> {
    if (!this.summary) {
      showLegend(this.ui.legend, null);
      return;
    }
    try {
      const { legend } = await this.core.call('legend', { style: this.style(), ticks: 5 });
      showLegend(this.ui.legend, legend);
    } catch (thrown) {
      if (!(thrown instanceof CancelledError)) say(this.ui.runError, messageOf(thrown));
    }
  }

  private enable(on: boolean): void {
    const ui = this.ui;
    for (const c of [ui.play, ui.back, ui.forward, ui.scrub]) c.disabled = !on;
    ui.pin.disabled = !on && this.pinned === null;
    for (const b of ui.exports) {
      b.disabled = !on || this.exporting;
      if (isImageExport(b.dataset['export'] as ExportKind)) b.hidden = !this.warped;
    }
    ui.play.textContent = this.playing ? 'Pause' : 'Play';
    ui.play.setAttribute('aria-pressed', String(this.playing));
  }

  /** Runs the morph; `live`: a re-run after a change, which keeps the shown step's place in t
   * and the play state. */
  private async run(live = false): Promise<void> {
    // A run reads the inputs as they are now: a live re-run still waiting for them would
    // repeat it (and, started after this one is shown, wipe its status).
    clearTimeout(this.liveTimer);
    if (this.running) {
      this.again = true;
      return;
    }
    const host = this.host;
    const shapes = host?.shapes();
    if (!host || !shapes) {
      say(this.ui.runError, 'both panes need a shape first (pick an example or open an image)');
      return;
    }
    const ui = this.ui;
    const config = host.config();
    const pairs = host.pairs();
    const place = this.summary ? this.step / Math.max(1, this.summary.steps - 1) : 0;
    const wasPlaying = this.playing;
    const began = performance.now();
    this.running = true;
    ui.run.disabled = true;
    ui.cancel.disabled = false;
    ui.progress.value = 0;
    say(ui.runError, '');
    ui.dampingInfo.textContent = '';
    ui.runInfo.textContent = 'matching and solving the modes…';
    try {
      const matches = pairs
        ? (
            await this.core.call('givenMatches', {
              pairs,
              m: shapes[0].nodes.length,
              n: shapes[1].nodes.length,
            })
          ).matches
        : null;
      // Copies: the panes keep their own bytes.
      const images = host.images();
      const copies = images ? { a: images.a.slice(), b: images.b.slice() } : null;
      const { summary, warpError, solves } = await this.core.call(
        'morph',
        { a: shapes[0], b: shapes[1], matches, config, images: copies },
        (p) => {
          ui.progress.value = Math.min(1, p.step / Math.max(1, p.maxSteps));
          ui.runInfo.textContent = `step ${p.step}, mean distance ${(p.meanDistance ?? 0).toFixed(1)} px`;
        },
      );
      if (this.again) return;
      this.lastMs = performance.now() - began;
      this.summary = summary;
      this.shownConfig = config;
      this.describePinned();
      this.warps = [];
      this.warpBytes = 0;
      const newlyWarped = !this.warped && copies !== null && warpError === null;
      this.warped = copies !== null && warpError === null;
      ui.warp.hidden = !this.warped;
      ui.warpHint.hidden = this.warped;
      say(ui.warpError, warpError === null ? '' : `The images cannot be morphed: ${warpError}`);
      ui.progress.value = 1;
      ui.runInfo.textContent = describeRun(summary);
      ui.dampingInfo.textContent = describeDamping(summary.damping);
      ui.quality.textContent = describeQuality(summary.quality);
      ui.scrub.max = String(summary.steps - 1);
      ++this.runs;
      // The worker's modal solves so far: the browser tests show none is repeated.
      ui.view.dataset['solves'] = String(solves);
      this.step = live ? Math.round(place * (summary.steps - 1)) : 0;
      this.enable(true);
      await this.chart();
      await this.showLegend();
      await this.draw();
      this.shownAt = Math.floor(this.step);
      if (newlyWarped) host.imagesMorphed();
      // The image frames are warped after the run, Run free meanwhile; the morph plays once
      // they are, unless the user took the player over or ran again.
      const run = this.runs;
      const warming = this.warped ? this.warpAll(run) : Promise.resolve();
      // Counted once shown, with its autoplay under way: a click that follows meets the
      // player as the run left it.
      ui.view.dataset['run'] = String(run);
      if (live && !wasPlaying) return;
      void warming.then(() => {
        if (run !== this.runs || this.playing || Math.floor(this.step) !== this.shownAt) return;
        this.playing = true;
        this.painted = null;
        this.dropped = 0;
        this.enable(true);
        this.last = performance.now();
        requestAnimationFrame((t) => this.tick(t));
      });
    } catch (thrown) {
      if (thrown instanceof CancelledError) {
        this.again = false;
        ui.runInfo.textContent = 'cancelled';
        ui.progress.value = 0;
      } else {
        say(ui.runError, messageOf(thrown));
        ui.runInfo.textContent = '';
      }
    } finally {
      this.running = false;
      ui.run.disabled = false;
      ui.cancel.disabled = true;
      if (this.again) {
        this.again = false;
        void this.run(true);
      }
    }
  }

  /**
   * Warps every step of run `run` for playback, in order, while it is the run shown and the
   * frames fit in [`WARP_CACHE_BYTES`], saying how far it got. Draws asked for meanwhile go
   * between these requests.
   */
  private async warpAll(run: number): Promise<void> {
    const steps = this.summary?.steps ?? 0;
    for (let step = 0; step < steps; step++) {
      if (run !== this.runs || !this.warped) return;
      this.ui.runInfo.dataset['warping'] = `${step} / ${steps}`;
      try {
        await this.warpOf(step);
      } catch (thrown) {
        if (!(thrown instanceof CancelledError)) say(this.ui.warpError, messageOf(thrown));
        break;
      }
      if (run !== this.runs) return;
      // Past the memory allowed the rest are warped as they play.
      if (!this.warps[step]) break;
    }
    delete this.ui.runInfo.dataset['warping'];
    this.ui.warp.dataset['kept'] = String(this.warps.filter(Boolean).length);
  }

  /** Step `step`'s warped frame: the one kept, else warped now and kept while the frames fit
   * in [`WARP_CACHE_BYTES`], so that no step is warped twice. */
  private async warpOf(step: number): Promise<Picture> {
    const kept = this.warps[step];
    if (kept) return kept;
    const run = this.runs;
    const { picture } = await this.core.call('warp', { step });
    const fits = this.warpBytes + picture.rgba.byteLength <= WARP_CACHE_BYTES;
    if (run === this.runs && this.warped && fits) {
      this.warps[step] = picture;
      this.warpBytes += picture.rgba.byteLength;
    }
    return picture;
  }

  /** Resolves once no run is in progress. */
  private async idle(): Promise<void> {
    while (this.running) await new Promise((r) => setTimeout(r, 50));
  }

  private toggle(): void {
    if (!this.summary) return;
    this.playing = !this.playing;
    this.painted = null;
    this.dropped = 0;
    this.enable(true);
    if (this.playing) {
      this.last = performance.now();
      requestAnimationFrame((t) => this.tick(t));
    }
  }

  private tick(now: number): void {
    if (!this.playing || !this.summary) return;
    const previous = Math.floor(this.step);
    this.step = advance(
      this.step,
      this.summary.steps,
      now - this.last,
      Number(this.ui.speed.value),
    );
    this.last = now;
    if (Math.floor(this.step) !== previous) void this.draw();
    requestAnimationFrame((t) => this.tick(t));
  }

  private go(step: number): void {
    if (!this.summary) return;
    this.playing = false;
    this.enable(true);
    this.step = Math.max(0, Math.min(this.summary.steps - 1, step));
    void this.draw();
  }

  /** Draws the current step; a request made while one is drawn is served once it is done. */
  private async draw(): Promise<void> {
    if (!this.summary) return;
    if (this.drawing) {
      this.pending = true;
      return;
    }
    this.drawing = true;
    const step = Math.floor(this.step);
    try {
      const { picture } = await this.core.call('frame', {
        step,
        style: this.style(),
        ...this.viewSize.size(),
      });
      paint(this.ui.view, picture);
      const pinned = this.pinned;
      if (pinned) {
        const t = step / Math.max(1, this.summary.steps - 1);
        const other = await this.core.call('frame', {
          step: Math.round(t * (pinned.summary.steps - 1)),
          style: this.style(),
          ...this.pinnedSize.size(),
          pinned: true,
        });
        paint(this.ui.viewPinned, other.picture);
      }
      if (this.warped) paint(this.ui.warp, await this.warpOf(step));
      if (this.playing) this.count(step);
      this.ui.scrub.value = String(step);
      const mean = this.summary.meanDistance[step];
      this.ui.stepLabel.textContent =
        `${step} / ${this.summary.steps - 1}` +
        (mean === undefined ? '' : ` · mean distance ${mean.toFixed(1)} px`);
      this.ui.view.dataset['step'] = String(step);
    } catch (thrown) {
      if (!(thrown instanceof CancelledError)) say(this.ui.runError, messageOf(thrown));
    } finally {
      this.drawing = false;
    }
    if (this.pending) {
      this.pending = false;
      void this.draw();
    }
  }

  /** Counts the steps playback passed over without painting them before `step`. */
  private count(step: number): void {
    const steps = this.summary?.steps ?? 0;
    const last = this.painted;
    if (last !== null && step !== last) {
      // Playback loops: from the last step it goes on at step 0.
      const gap = step > last ? step - last : steps - last + step;
      this.dropped += gap - 1;
    }
    this.painted = step;
    this.ui.view.dataset['dropped'] = String(this.dropped);
  }

  /** The energy chart, drawn by the browser from the core's content at the canvas's size. */
  private async chart(): Promise<void> {
    const canvas = this.ui.chart;
    const box = canvas.getBoundingClientRect();
    // A hidden tab's canvas has no box: its bitmap is drawn at 1:1 until it is shown.
    const ratio = box.width > 0 ? canvas.width / box.width : 1;
    const ticks = tickCounts(canvas.width / ratio, canvas.height / ratio);
    const { chart } = await this.core.call('chart', {
      yTicks: ticks.y,
      xTicks: ticks.x,
      pinned: this.pinned !== null,
    });
    drawChart(canvas, chart, ratio);
  }

  /** Exports; an animation is encoded frame by frame in the worker, with its progress shown
   * and a button that stops it (the morph stays). */
  private async export(what: ExportKind): Promise<void> {
    const ui = this.ui;
    const animated = isAnimation(what);
    if (animated) {
      this.exporting = true;
      this.enable(true);
      ui.run.disabled = true;
      ui.exportProgress.value = 0;
      ui.exportInfo.textContent = 'encoding the GIF…';
      ui.exportRun.hidden = false;
    }
    try {
      const { bytes, mime, stopped } = await this.core.call(
        'export',
        {
          what,
          step: Math.floor(this.step),
          style: this.style(),
          ...EXPORT_SIZE,
        },
        (p) => {
          ui.exportProgress.value = p.step / Math.max(1, p.maxSteps);
          ui.exportInfo.textContent = `frame ${p.step} of ${p.maxSteps}`;
        },
      );
      say(ui.exportError, '');
      if (!stopped) download(bytes, FILE_NAMES[what], mime);
    } catch (thrown) {
      if (!(thrown instanceof CancelledError)) say(ui.exportError, messageOf(thrown));
    } finally {
      if (animated) {
        this.exporting = false;
        ui.exportRun.hidden = true;
        ui.run.disabled = false;
        this.enable(this.summary !== null);
      }
    }
  }

  private async open(file: Blob): Promise<void> {
    try {
      const text = await file.text();
      let value: unknown;
      try {
        value = JSON.parse(text);
      } catch {
        throw new Error('the file is not JSON (open a session saved by this page)');
      }
      await this.host?.restore(value);
      say(this.ui.exportError, '');
      this.invalidate();
    } catch (thrown) {
      say(this.ui.exportError, messageOf(thrown));
    }
  }
}
