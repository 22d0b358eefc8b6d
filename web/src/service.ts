/**
 * The worker's side of the protocol: turns one request into one reply by calling the core.
 * Kept apart from `worker.ts` so that it runs in tests against a fake core. An animated
 * export is encoded a frame at a time, the worker reading its messages between frames, so
 * that a `stopExport` request can end it. Image files are decoded, and PNG exports encoded,
 * by the browser's codecs (`codec.ts`): the core takes and gives pixels only.
 */

import type { Codec } from './codec';
import type { MatchesJson, ShapeJson } from './formats';
import type { MorphSummary } from './protocol';
import { pack } from './palette';
import type { VideoTrack, VideoWriter } from './video';
import {
  isAnimation,
  isRequest,
  type ChartInfo,
  type Defaults,
  type ExportKind,
  type ProgressReply,
  type Reply,
  type Request,
  type Rgba,
  type ExampleSummary,
  type ImageInput,
  type LegendInfo,
  type Picture,
} from './protocol';

/** A picture's pixels as the core returns them. */
type Pixels = Uint8ClampedArray<ArrayBuffer>;

/** A mode's caption and the mode view's colour bar (`ModalShape.info`). */
interface ModeInfo {
  readonly caption: string;
  readonly legend: LegendInfo;
}

/** A shape whose modes were solved once, drawn mode by mode. */
export interface ModalShape {
  readonly count: number;
  view(index: number, phase: number, amplitude: number, width: number, height: number): Pixels;
  /** Mode `index`'s caption and the view's colour bar: `{caption, legend}` JSON. */
  info(index: number, ticks: number): string;
  free(): void;
}

/** A finished morph held by the core (the wasm `Morph`). */
export interface MorphHandle {
  readonly steps: number;
  summary(): string;
  toJson(): string;
  frame(step: number, style: string, width: number, height: number): void;
  /** A view of wasm memory, valid until the next call into the core. */
  pixels(): Uint8ClampedArray;
  /** The energy chart's content, the core's `ChartInfo` JSON. */
  chartInfo(yTicks: number, xTicks: number): string;
  /** The colour bar of frames drawn with `style` (JSON), as the core's `LegendInfo` JSON. */
  legendInfo(style: string, ticks: number): string;
  /** The chart's content with `pinned`'s curves on the same axes. */
  chartInfoWith(pinned: MorphHandle, yTicks: number, xTicks: number): string;
  gifBegin(style: string, width: number, height: number, delayMs: number): number;
  warpGifBegin(delayMs: number): number;
  /** Draws or warps the next frame into the GIF begun; returns the frames encoded so far. */
  gifAdd(): number;
  gifEnd(): Uint8Array;
  /** Drops the GIF begun and what of it was encoded. */
  gifCancel(): void;
  svg(style: string): string;
  /** The images the shapes were traced on, as straight RGBA and each one's size. */
  setImages(
    a: Uint8Array,
    aWidth: number,
    aHeight: number,
    b: Uint8Array,
    bWidth: number,
    bHeight: number,
  ): void;
  warp(step: number): Uint8ClampedArray;
  warpSize(): Uint32Array;
  free(): void;
}

/** The operations of the wasm core the worker offers, JSON in and out. */
export interface Engine {
  examplePairs(): ExampleSummary[];
  exampleCanvasSide(): number;
  defaults(): string;
  drawExamplePair(name: string, width: number, height: number, colors: readonly Rgba[]): Pixels;
  examplePair(name: string): string;
  contourRgba(
    rgba: Uint8ClampedArray,
    width: number,
    height: number,
    name: string,
    params: string,
  ): string;
  shapeFromOutline(xy: Float64Array, nodes: number): string;
  matchShapes(a: string, b: string, model: string, params: string): string;
  givenMatches(pairs: Uint32Array, m: number, n: number): string;
  affinityHeatmap(matches: string, width: number, height: number): Pixels;
  /** The heat map's colour bar, the core's `LegendInfo` JSON. */
  affinityLegend(matches: string, ticks: number): string;
  /** The shape's model and modes; with `partner`, the other shape of the morph, the model the
   * morph uses (σ common to both, the core's `common_sigma`). */
  modalShape(shape: string, model: string, partner?: string): ModalShape;
  morph(
    a: string,
    b: string,
    matches: string,
    config: string,
    progress: (step: number, meanDistance: number) => boolean,
  ): MorphHandle;
  /** Modal solves made since the module was loaded (the core's counter). */
  solveCount(): number;
}

/** The message of anything thrown: the core throws `Error`s with its one-line message. */
export function messageOf(thrown: unknown): string {
  return thrown instanceof Error ? thrown.message : String(thrown);
}

/** State kept between requests: the last shape's modes, solved once for the animation, and
 * the last morph, which frames and exports are drawn from. */
export class Session {
  private modal: { key: string; shape: ModalShape } | null = null;
  morph: MorphHandle | null = null;
  /** A run kept for comparison (`pin`); it may be the last run itself. */
  pinned: MorphHandle | null = null;
  /** The animation being exported, and whether it was asked to stop. */
  exporting: { stop: boolean } | null = null;

  /** `video` begins the image morph's video export, `codec` decodes image files and encodes
   * the PNG exports; without them those requests are refused. */
  readonly video: VideoWriter | null;
  readonly codec: Codec | null;

  /** The end of the tracing and morph requests taken so far ({@link Session.inTurn}). */
  private turn: Promise<unknown> = Promise.resolve();

  /** Runs `task` once every task given before it has ended: the requests that decode images
   * (a tracing, a morph) are answered in the order they came, as every request was when the
   * core decoded them, though each waits for the browser's decoder. */
  inTurn<T>(task: () => Promise<T>): Promise<T> {
    const next = this.turn.then(task);
    this.turn = next.catch(() => {});
    return next;
  }

  constructor(
    readonly engine: Engine,
    browser: { readonly video?: VideoWriter; readonly codec?: Codec } = {},
  ) {
    this.video = browser.video ?? null;
    this.codec = browser.codec ?? null;
  }

  modalShape(shape: ShapeJson, model: object, partner?: ShapeJson): ModalShape {
    const key = JSON.stringify([shape, model, partner ?? null]);
    if (this.modal?.key !== key) {
      const fresh = this.engine.modalShape(
        JSON.stringify(shape),
        JSON.stringify(model),
        partner && JSON.stringify(partner),
      );
      this.modal?.shape.free();
      this.modal = { key, shape: fresh };
      this.modeInfo = null;
    }
    return this.modal.shape;
  }

  /** Mode `index`'s caption and colour bar, asked of the core once per mode, not per frame of
   * its animation. */
  modeCaption(modal: ModalShape, index: number): ModeInfo {
    if (this.modeInfo?.index !== index) {
      this.modeInfo = { index, info: JSON.parse(modal.info(index, 3)) as ModeInfo };
    }
    return this.modeInfo.info;
  }

  private modeInfo: { index: number; info: ModeInfo } | null = null;
}

const parse = <T>(json: string): T => JSON.parse(json) as T;

/**
 * Answers a message. A message that is not a request but has an id gets an error reply; one
 * without an id cannot be answered, so this throws and the worker reports an error event.
 */
export function answer(
  message: unknown,
  session: Session,
  progress: (p: ProgressReply) => void = () => {},
): Reply | Promise<Reply> {
  if (!isRequest(message)) {
    const id = (message as { id?: unknown } | null)?.id;
    if (Number.isSafeInteger(id) && (id as number) >= 0) {
      return {
        id: id as number,
        kind: 'error',
        message: 'the page sent a malformed request (reload the page)',
      };
    }
    throw new Error('the page sent a message without a request id (reload the page)');
  }
  const { id } = message;
  const engine = session.engine;
  try {
    switch (message.kind) {
      case 'examples':
        return {
          id,
          kind: 'examples',
          examples: engine.examplePairs(),
          side: engine.exampleCanvasSide(),
        };
      case 'defaults':
        return { id, kind: 'defaults', defaults: parse<Defaults>(engine.defaults()) };
      case 'drawExample': {
        const { name, width, height, colors } = message;
        const rgba = engine.drawExamplePair(name, width, height, colors);
        return { id, kind: 'drawExample', picture: { width, height, rgba } };
      }
      case 'examplePair': {
        const pair = parse<{ a: ShapeJson; b: ShapeJson }>(engine.examplePair(message.name));
        return { id, kind: 'examplePair', a: pair.a, b: pair.b };
      }
      case 'contour':
        return session.inTurn(() => contour(id, session, message));
      case 'outline':
        return {
          id,
          kind: 'outline',
          shape: parse<ShapeJson>(engine.shapeFromOutline(message.xy, message.nodes)),
        };
      case 'match': {
        const { a, b, model, params } = message;
        const json = engine.matchShapes(
          JSON.stringify(a),
          JSON.stringify(b),
          JSON.stringify(model),
          JSON.stringify(params),
        );
        return { id, kind: 'match', matches: parse<MatchesJson>(json) };
      }
      case 'givenMatches': {
        const flat = Uint32Array.from(message.pairs.flat());
        const json = engine.givenMatches(flat, message.m, message.n);
        return { id, kind: 'givenMatches', matches: parse<MatchesJson>(json) };
      }
      case 'heatmap': {
        const { matches, width, height } = message;
        const json = JSON.stringify(matches);
        const rgba = engine.affinityHeatmap(json, width, height);
        const legend = parse<LegendInfo>(engine.affinityLegend(json, 4));
        return { id, kind: 'heatmap', picture: { width, height, rgba }, legend };
      }
      case 'modeView': {
        const { shape, model, partner, index, phase, amplitude, width, height } = message;
        const modal = session.modalShape(shape, model, partner);
        const rgba = modal.view(index, phase, amplitude, width, height);
        const { caption, legend } = session.modeCaption(modal, index);
        return {
          id,
          kind: 'modeView',
          picture: { width, height, rgba },
          count: modal.count,
          caption,
          legend,
        };
      }
      case 'morph':
        return session.inTurn(() => morph(id, session, message, progress));
      case 'frame': {
        const run = message.pinned ? pinnedRun(session) : ready(session);
        return { id, kind: 'frame', picture: frameOf(run, message, JSON.stringify(message.style)) };
      }
      case 'chart': {
        const { yTicks, xTicks } = message;
        const run = ready(session);
        const json = message.pinned
          ? run.chartInfoWith(pinnedRun(session), yTicks, xTicks)
          : run.chartInfo(yTicks, xTicks);
        return { id, kind: 'chart', chart: parse<ChartInfo>(json) };
      }
      case 'legend': {
        const json = ready(session).legendInfo(JSON.stringify(message.style), message.ticks);
        return { id, kind: 'legend', legend: parse<LegendInfo>(json) };
      }
      case 'pin': {
        if (session.pinned !== session.morph) session.pinned?.free();
        session.pinned = message.on ? ready(session) : null;
        return { id, kind: 'pin', pinned: session.pinned !== null };
      }
      case 'warp':
        return { id, kind: 'warp', picture: warpOf(ready(session), message.step) };
      case 'export': {
        const run = ready(session);
        if (isAnimation(message.what)) return animation(id, session, run, message, progress);
        return still(id, session, run, message.what, message);
      }
      case 'stopExport': {
        const running = session.exporting;
        if (running) running.stop = true;
        return { id, kind: 'stopExport', stopping: running !== null };
      }
    }
  } catch (thrown) {
    return { id, kind: 'error', message: refusal(thrown) };
  }
}

/**
 * The message of a failed call. The core refuses with an `Error`; a trap of the wasm itself
 * (`RuntimeError`, which a panic would be) is a fault of the core, said as such.
 */
function refusal(thrown: unknown): string {
  if (typeof WebAssembly !== 'undefined' && thrown instanceof WebAssembly.RuntimeError) {
    return `the physics core failed internally: ${thrown.message} (reload the page; please report what you did)`;
  }
  return messageOf(thrown);
}

function ready(session: Session): MorphHandle {
  if (!session.morph) throw new Error('there is no morph yet (run the morph first)');
  return session.morph;
}

function pinnedRun(session: Session): MorphHandle {
  if (!session.pinned) throw new Error('no run is pinned (pin a run first)');
  return session.pinned;
}

const MIME: Record<ExportKind, string> = {
  gif: 'image/gif',
  png: 'image/png',
  svg: 'image/svg+xml',
  json: 'application/json',
  'warp-gif': 'image/gif',
  'warp-png': 'image/png',
  'warp-webm': 'video/webm',
};

/** Time each frame of an exported animation shows, ms (the last one shows for a second). */
const FRAME_MS = 70;
const LAST_FRAME_MS = 1000;

/** Lets the worker read the messages that came in meanwhile (a `stopExport`). */
const nextTask = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

/**
 * The GIF of the drawn shapes (`gif`) or of the warped images (`warp-gif`), one frame per
 * step. It stops, with nothing to download, when asked to or when another morph replaced
 * this one meanwhile.
 */
async function animation(
  id: number,
  session: Session,
  run: MorphHandle,
  at: { what: ExportKind; style: object; width: number; height: number },
  progress: (p: ProgressReply) => void,
): Promise<Reply> {
  if (at.what === 'warp-webm') return video(id, session, run, progress);
  const mime = MIME[at.what];
  const frames =
    at.what === 'gif'
      ? run.gifBegin(JSON.stringify(at.style), at.width, at.height, FRAME_MS)
      : run.warpGifBegin(FRAME_MS);
  const running = { stop: false };
  session.exporting = running;
  try {
    for (let done = 0; done < frames;) {
      done = run.gifAdd();
      progress({ id, kind: 'progress', step: done, meanDistance: null, maxSteps: frames });
      await nextTask();
      // A morph run meanwhile has freed this one; a stopped one drops its GIF.
      const replaced = session.morph !== run;
      if (replaced || running.stop) {
        if (!replaced) run.gifCancel();
        return { id, kind: 'export', bytes: new Uint8Array(0), mime, stopped: true };
      }
    }
    return { id, kind: 'export', bytes: new Uint8Array(run.gifEnd()), mime, stopped: false };
  } catch (thrown) {
    return { id, kind: 'error', message: refusal(thrown) };
  } finally {
    if (session.exporting === running) session.exporting = null;
  }
}

/**
 * The WebM video of the warped images, one frame per step encoded as it is warped, with the
 * GIF's timing. Stopped, or replaced by another morph, it drops what it encoded.
 */
async function video(
  id: number,
  session: Session,
  run: MorphHandle,
  progress: (p: ProgressReply) => void,
): Promise<Reply> {
  const mime = MIME['warp-webm'];
  const running = { stop: false };
  session.exporting = running;
  let track: VideoTrack | null = null;
  try {
    if (!session.video) throw new Error('video export is not available here (export a GIF)');
    const [width = 0, height = 0] = run.warpSize();
    track = await session.video(width, height);
    const frames = run.steps;
    for (let step = 0; step < frames; step++) {
      const last = step + 1 === frames;
      await track.add(owned(run.warp(step)), (last ? LAST_FRAME_MS : FRAME_MS) / 1000);
      progress({ id, kind: 'progress', step: step + 1, meanDistance: null, maxSteps: frames });
      await nextTask();
      if (session.morph !== run || running.stop) {
        await track.cancel();
        return { id, kind: 'export', bytes: new Uint8Array(0), mime, stopped: true };
      }
    }
    return { id, kind: 'export', bytes: await track.finish(), mime, stopped: false };
  } catch (thrown) {
    await track?.cancel().catch(() => {});
    return { id, kind: 'error', message: refusal(thrown) };
  } finally {
    if (session.exporting === running) session.exporting = null;
  }
}

/** The image codec, or the refusal of a request that needs one. */
function codecOf(session: Session): Codec {
  if (!session.codec) throw new Error('images cannot be read or written here (use the page)');
  return session.codec;
}

/** Traces an image: a file's bytes are decoded by the browser first. */
async function contour(
  id: number,
  session: Session,
  { image, name, params }: { image: ImageInput; name: string; params: object },
): Promise<Reply> {
  try {
    const picture = 'bytes' in image ? await codecOf(session).decode(image.bytes, name) : image;
    const { rgba, width, height } = picture;
    const json = session.engine.contourRgba(rgba, width, height, name, JSON.stringify(params));
    return { id, kind: 'contour', shape: parse<ShapeJson>(json) };
  } catch (thrown) {
    return { id, kind: 'error', message: refusal(thrown) };
  }
}

/**
 * Runs a morph and gives it the images its shapes were traced on. They are decoded first, so
 * that the morph and its images arrive together: a frame or a warp asked for meanwhile is
 * drawn from the previous run, which has its images. An image that cannot be decoded or
 * warped is said in `warpError`; the shapes' morph stands.
 */
async function morph(
  id: number,
  session: Session,
  { a, b, matches, config, images }: Request<'morph'>,
  progress: (p: ProgressReply) => void,
): Promise<Reply> {
  let pictures: readonly [Picture, Picture] | null = null;
  let warpError: string | null = null;
  try {
    if (images) {
      const codec = codecOf(session);
      pictures = await Promise.all([
        codec.decode(images.a, 'image A'),
        codec.decode(images.b, 'image B'),
      ]);
    }
  } catch (thrown) {
    warpError = messageOf(thrown);
  }
  try {
    const engine = session.engine;
    if (session.morph !== session.pinned) session.morph?.free();
    session.morph = null;
    const run = engine.morph(
      JSON.stringify(a),
      JSON.stringify(b),
      matches ? JSON.stringify(matches) : '',
      JSON.stringify(config),
      (step, meanDistance) => {
        progress({ id, kind: 'progress', step, meanDistance, maxSteps: config.max_steps });
        return true;
      },
    );
    session.morph = run;
    if (pictures) {
      const [pa, pb] = pictures;
      try {
        run.setImages(bytesOf(pa.rgba), pa.width, pa.height, bytesOf(pb.rgba), pb.width, pb.height);
      } catch (thrown) {
        warpError = messageOf(thrown);
      }
    }
    const summary = parse<MorphSummary>(run.summary());
    return { id, kind: 'morph', summary, warpError, solves: engine.solveCount() };
  } catch (thrown) {
    return { id, kind: 'error', message: refusal(thrown) };
  }
}

/** A one-file export: the PNG of a step's frame or of its warped images, the SVG, the JSON. */
async function still(
  id: number,
  session: Session,
  run: MorphHandle,
  what: ExportKind,
  at: { step: number; style: object; width: number; height: number },
): Promise<Reply> {
  try {
    const style = JSON.stringify(at.style);
    const text = (s: string) => new TextEncoder().encode(s);
    let bytes: Uint8Array<ArrayBuffer>;
    if (what === 'png' || what === 'warp-png') {
      // The pixels are copied out of wasm memory before the encoder's await.
      const picture = what === 'png' ? frameOf(run, at, style) : warpOf(run, at.step);
      bytes = await codecOf(session).png(picture);
    } else {
      bytes = what === 'svg' ? text(run.svg(style)) : text(run.toJson());
    }
    return { id, kind: 'export', bytes, mime: MIME[what], stopped: false };
  } catch (thrown) {
    return { id, kind: 'error', message: refusal(thrown) };
  }
}

/** Step `step` of the morph drawn with `style` (JSON), in a buffer of its own. */
function frameOf(
  run: MorphHandle,
  { step, width, height }: { step: number; width: number; height: number },
  style: string,
): Picture {
  run.frame(step, style, width, height);
  // Copied at once: the view into wasm memory dies with the next allocation.
  return { width, height, rgba: new Uint8ClampedArray(run.pixels()) };
}

/** The warped images at step `step`. */
function warpOf(run: MorphHandle, step: number): Picture {
  const [width = 0, height = 0] = run.warpSize();
  return { width, height, rgba: owned(run.warp(step)) };
}

/** The wasm-bindgen exports the worker uses (`pkg/physmorph_wasm.js`). */
export interface WasmCore {
  examplePairs(): { name: string; description: string; free(): void }[];
  exampleCanvasSide(): number;
  defaults(): string;
  drawExamplePair(
    name: string,
    width: number,
    height: number,
    colors: Uint8Array,
  ): Uint8ClampedArray;
  examplePair(name: string): string;
  contourRgba(
    rgba: Uint8Array,
    width: number,
    height: number,
    name: string,
    params: string,
  ): string;
  shapeFromOutline(xy: Float64Array, nodes: number): string;
  matchShapes(a: string, b: string, model: string, params: string): string;
  givenMatches(pairs: Uint32Array, m: number, n: number): string;
  affinityHeatmap(matches: string, width: number, height: number): Uint8ClampedArray;
  affinityLegend(matches: string, ticks: number): string;
  ModalShape: new (
    shape: string,
    params: string,
    partner?: string,
  ) => {
    readonly count: number;
    view(
      index: number,
      phase: number,
      amplitude: number,
      width: number,
      height: number,
    ): Uint8ClampedArray;
    info(index: number, ticks: number): string;
    free(): void;
  };
  morph(
    a: string,
    b: string,
    matches: string,
    config: string,
    progress: (step: number, mean: number) => boolean,
  ): MorphHandle;
  solveCount(): number;
}

/** Adapts the wasm-bindgen exports to an [`Engine`]. */
export function wasmEngine(core: WasmCore): Engine {
  return {
    examplePairs: () =>
      core.examplePairs().map((info) => {
        const summary = { name: info.name, description: info.description };
        info.free();
        return summary;
      }),
    exampleCanvasSide: () => core.exampleCanvasSide(),
    defaults: () => core.defaults(),
    drawExamplePair: (name, width, height, colors) =>
      owned(core.drawExamplePair(name, width, height, pack(colors))),
    examplePair: (name) => core.examplePair(name),
    contourRgba: (rgba, width, height, name, params) =>
      core.contourRgba(bytesOf(rgba), width, height, name, params),
    shapeFromOutline: (xy, nodes) => core.shapeFromOutline(xy, nodes),
    matchShapes: (a, b, model, params) => core.matchShapes(a, b, model, params),
    givenMatches: (pairs, m, n) => core.givenMatches(pairs, m, n),
    affinityHeatmap: (matches, width, height) =>
      owned(core.affinityHeatmap(matches, width, height)),
    affinityLegend: (matches, ticks) => core.affinityLegend(matches, ticks),
    modalShape: (shape, model, partner) => {
      const modal = new core.ModalShape(shape, model, partner);
      return {
        get count() {
          return modal.count;
        },
        view: (index, phase, amplitude, width, height) =>
          owned(modal.view(index, phase, amplitude, width, height)),
        info: (index, ticks) => modal.info(index, ticks),
        free: () => modal.free(),
      };
    },
    morph: (a, b, matches, config, progress) => core.morph(a, b, matches, config, progress),
    solveCount: () => core.solveCount(),
  };
}

/** The same bytes as the `Uint8Array` that wasm-bindgen's signatures name. */
function bytesOf(rgba: Uint8ClampedArray): Uint8Array {
  return new Uint8Array(rgba.buffer, rgba.byteOffset, rgba.length);
}

/** The pixels in a buffer of their own: wasm-bindgen copies them out of wasm memory into one. */
export function owned(pixels: Uint8ClampedArray): Pixels {
  return pixels.buffer instanceof ArrayBuffer ? (pixels as Pixels) : new Uint8ClampedArray(pixels);
}
