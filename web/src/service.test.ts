import { describe, expect, it } from 'vitest';
import type { Codec } from './codec';
import { isReply } from './protocol';
import type { VideoWriter } from './video';
import { answer, Session, wasmEngine, type Engine, type WasmCore } from './service';

const shape = {
  format: 'physmorph-shape/1',
  nodes: [
    [0, 0],
    [1, 0],
    [0, 1],
  ],
  closed: true,
};
const refuse = (what: string) => () => {
  throw new Error(`${what} refused (fix it)`);
};

/** A fake of the browser's codec: a file of n bytes decodes to n × 1 pixels of the level of
 * its first byte, an empty one fails; a PNG is its signature's first two bytes, the size and
 * the first pixel's red. */
const codec: Codec = {
  decode: async (bytes, name) => {
    if (bytes.length === 0) throw new Error(`${name} could not be decoded (re-export it)`);
    const rgba = new Uint8ClampedArray(4 * bytes.length).fill(bytes[0] ?? 0);
    return { width: bytes.length, height: 1, rgba };
  },
  png: async ({ width, height, rgba }) => Uint8Array.of(137, 80, width, height, rgba[0] ?? 0),
};

function fake(overrides: Partial<Engine> = {}): Engine {
  return {
    examplePairs: () => [{ name: 'circle', description: 'round' }],
    exampleCanvasSide: () => 400,
    defaults: () => JSON.stringify({ contour: { nodes: 60 }, materials: [], max_nodes: 5000 }),
    drawExamplePair: (name, width, height) => {
      if (name !== 'circle')
        throw new Error(`there is no example pair named "${name}" (choose one of: circle)`);
      return new Uint8ClampedArray(width * height * 4).fill(255);
    },
    examplePair: () => JSON.stringify({ a: shape, b: shape }),
    contourRgba: (_rgba, width, height, name) =>
      JSON.stringify({ ...shape, source: { image: name, width, height } }),
    shapeFromOutline: refuse('outline'),
    matchShapes: refuse('match'),
    givenMatches: (pairs) =>
      JSON.stringify({ format: 'physmorph-matches/1', pairs: [[pairs[0], pairs[1]]] }),
    affinityHeatmap: (_m, w, h) => new Uint8ClampedArray(w * h * 4),
    affinityLegend: () => JSON.stringify({ caption: 'affinity Z (eq. 9)', ticks: [] }),
    modalShape: () => ({
      count: 6,
      view: (_i, _p, _a, w, h) => new Uint8ClampedArray(w * h * 4),
      info: (i) => JSON.stringify({ caption: `mode ${i} of 6`, legend: { ticks: [] } }),
      free: () => {},
    }),
    morph: (_a, _b, _m, _c, progress) => {
      for (let k = 0; k < 3 && progress(k, 10 - k); k++);
      let pixmap = new Uint8ClampedArray(0);
      return {
        steps: 3,
        summary: () => JSON.stringify({ steps: 3, stop: 'approach', meanDistance: [10, 9, 8] }),
        toJson: () => '{"format": "physmorph-result/1"}',
        frame: (step, _s, w, h) => {
          if (step >= 3) throw new Error('step 3 does not exist (pick another)');
          pixmap = new Uint8ClampedArray(w * h * 4).fill(step);
        },
        pixels: () => pixmap,
        chartInfo: () => JSON.stringify({ steps: 3, series: [{ values: [1, 2, 3] }] }),
        chartInfoWith: () =>
          JSON.stringify({ steps: 3, series: [{ values: [1, 2, 3], pinned: [3, 2, 1] }] }),
        legendInfo: () =>
          JSON.stringify({
            caption: 'load',
            short_caption: 'load',
            min: 0,
            max: 1,
            ticks: [],
            colors: [[0, 0, 0]],
          }),
        ...gifEncoder(3),
        svg: () => '<svg/>',
        setImages: () => {},
        warp: () => new Uint8ClampedArray(16).fill(9),
        warpSize: () => Uint32Array.of(2, 2),
        free: () => {},
      };
    },
    solveCount: () => 2,
    ...overrides,
  };
}

/** A morph request of the fake shapes that carries the image files `a` and `b`. */
const morphOfImages = (id: number, a: Uint8Array<ArrayBuffer>, b: Uint8Array<ArrayBuffer>) =>
  ({
    id,
    kind: 'morph',
    a: shape,
    b: shape,
    matches: null,
    config: { max_steps: 3 } as never,
    images: { a, b },
  }) as const;

/** GIFs dropped by `gifCancel`, over every fake morph. */
let gifCancels = 0;

/** A fake of the core's frame-by-frame GIF encoder over `frames` frames. */
function gifEncoder(frames: number) {
  let added = -1;
  const open = () => {
    if (added < 0) throw new Error('no GIF is being encoded');
  };
  return {
    gifBegin: () => ((added = 0), frames),
    warpGifBegin: () => ((added = 0), frames),
    gifAdd: () => (open(), ++added),
    gifEnd: () => {
      open();
      if (added !== frames) throw new Error(`begun for ${frames} frames and given ${added}`);
      added = -1;
      return new Uint8Array([71, 73, 70]);
    },
    gifCancel: () => {
      added = -1;
      gifCancels++;
    },
  };
}

/** A fake engine's modes of a shape: six modes, blank views; `free` counts its release. */
const modalOfSix = (free: () => void) => ({
  count: 6,
  view: (_i: number, _p: number, _a: number, w: number, h: number) =>
    new Uint8ClampedArray(w * h * 4),
  info: () => JSON.stringify({ caption: 'mode', legend: {} }),
  free,
});

/** A mode-view request for the first mode of `shape`, 1 × 1 px. */
const modeView = (shape: object) => ({
  id: 1,
  kind: 'modeView',
  shape,
  model: {},
  index: 0,
  phase: 0,
  amplitude: 1,
  width: 1,
  height: 1,
});

describe('answer', () => {
  it('answers each request with a valid reply of the same id and kind', async () => {
    const session = new Session(fake(), { codec });
    const replies = [
      await answer({ id: 4, kind: 'examples' }, session),
      await answer(
        { id: 5, kind: 'drawExample', name: 'circle', width: 3, height: 2, colors: [] },
        session,
      ),
      await answer({ id: 6, kind: 'examplePair', name: 'circle' }, session),
      await answer(
        { id: 7, kind: 'contour', image: { bytes: new Uint8Array(3) }, name: 'x', params: {} },
        session,
      ),
      await answer({ id: 8, kind: 'givenMatches', pairs: [[1, 2]], m: 3, n: 3 }, session),
      await answer({ ...modeView(shape), id: 9, width: 2, height: 2 }, session),
      await answer({ id: 10, kind: 'defaults' }, session),
    ];
    replies.forEach((r, i) => {
      expect(isReply(r), JSON.stringify(r)).toBe(true);
      expect(r.id).toBe(i + 4);
      expect(r.kind).not.toBe('error');
    });
    expect(replies[4]).toMatchObject({ matches: { pairs: [[1, 2]] } });
  });

  it('traces an image file on the pixels the browser decoded, or says why it cannot', async () => {
    const ask = (bytes: Uint8Array<ArrayBuffer>, session = new Session(fake(), { codec })) =>
      answer({ id: 1, kind: 'contour', image: { bytes }, name: 'x.png', params: {} }, session);
    // The core was handed the decoded 3 × 1 pixels.
    expect(await ask(new Uint8Array(3))).toMatchObject({
      kind: 'contour',
      shape: { source: { image: 'x.png', width: 3, height: 1 } },
    });
    expect(await ask(new Uint8Array(0))).toEqual({
      id: 1,
      kind: 'error',
      message: 'x.png could not be decoded (re-export it)',
    });
    expect(await ask(new Uint8Array(3), new Session(fake()))).toMatchObject({
      kind: 'error',
      message: /images cannot be read or written here/,
    });
    // Asked at once, the tracings are answered in order, the first image decoding the longest.
    const slow: Codec = {
      ...codec,
      decode: async (bytes, name) => {
        await new Promise((resolve) => setTimeout(resolve, 10 * bytes.length));
        return codec.decode(bytes, name);
      },
    };
    const session = new Session(fake(), { codec: slow });
    const done: number[] = [];
    const traced = async (n: number) => {
      await ask(new Uint8Array(n), session);
      done.push(n);
    };
    await Promise.all([traced(3), traced(1)]);
    expect(done).toEqual([3, 1]);
  });

  it('turns what the core throws into an error reply carrying its message', async () => {
    const reply = await answer(
      {
        id: 6,
        kind: 'contour',
        image: { rgba: new Uint8ClampedArray(4), width: 1, height: 1 },
        name: 'x',
        params: {},
      },
      new Session(fake({ contourRgba: refuse('rgba') })),
    );
    expect(reply).toEqual({ id: 6, kind: 'error', message: 'rgba refused (fix it)' });
  });

  it('answers a malformed request that has an id, and throws for one without', async () => {
    const session = new Session(fake());
    expect(await answer({ id: 8, kind: 'drawExample', name: 'circle' }, session)).toMatchObject({
      id: 8,
      kind: 'error',
    });
    expect(() => answer('hello', session)).toThrow(/without a request id/);
  });

  it('solves the modes of a shape once for many frames of its animation', async () => {
    let built = 0;
    let freed = 0;
    const session = new Session(
      fake({
        modalShape: () => {
          built++;
          return modalOfSix(() => freed++);
        },
      }),
    );
    const ask = (s: object) => answer(modeView(s), session);
    ask(shape);
    ask(shape);
    expect(built).toBe(1);
    ask({ ...shape, closed: false });
    expect([built, freed]).toEqual([2, 1]);
  });

  it('asks for the modes the morph uses when the other shape is given', async () => {
    const partners: (string | undefined)[] = [];
    const session = new Session(
      fake({
        modalShape: (_s, _m, partner) => {
          partners.push(partner);
          return modalOfSix(() => {});
        },
      }),
    );
    const ask = (partner?: object) =>
      answer({ ...modeView(shape), ...(partner ? { partner } : {}) }, session);
    const other = { ...shape, closed: false };
    ask(other);
    ask(other);
    ask();
    // The partner reaches the engine as JSON, and a mode view without one is another model.
    expect(partners).toEqual([JSON.stringify(other), undefined]);
  });
});

describe('the morph', () => {
  it('reports progress, then draws frames and exports from the morph it keeps', async () => {
    const session = new Session(fake());
    const progress: number[] = [];
    const config = { max_steps: 3 } as never;
    const run = await answer(
      { id: 1, kind: 'morph', a: shape, b: shape, matches: null, config, images: null },
      session,
      (p) => progress.push(p.step),
    );
    // The reply carries the worker's modal solves so far.
    expect(run).toMatchObject({ kind: 'morph', summary: { steps: 3 }, solves: 2 });
    expect(progress).toEqual([0, 1, 2]);
    const frame = await answer(
      { id: 2, kind: 'frame', step: 2, style: {}, width: 2, height: 1 },
      session,
    );
    expect(frame).toMatchObject({ kind: 'frame', picture: { width: 2, height: 1 } });
    expect(frame.kind === 'frame' && [...frame.picture.rgba]).toEqual([2, 2, 2, 2, 2, 2, 2, 2]);
    expect(
      await answer({ id: 3, kind: 'frame', step: 3, style: {}, width: 2, height: 1 }, session),
    ).toMatchObject({
      kind: 'error',
      message: 'step 3 does not exist (pick another)',
    });
    const gif = await answer(
      { id: 4, kind: 'export', what: 'gif', step: 0, style: {}, width: 2, height: 2 },
      session,
    );
    expect(gif).toMatchObject({ kind: 'export', mime: 'image/gif' });
    const svg = await answer(
      { id: 5, kind: 'export', what: 'svg', step: 0, style: {}, width: 2, height: 2 },
      session,
    );
    expect(svg.kind === 'export' && new TextDecoder().decode(svg.bytes)).toBe('<svg/>');
    expect(await answer({ id: 6, kind: 'warp', step: 1 }, session)).toMatchObject({
      picture: { width: 2, height: 2 },
    });
  });

  it('encodes the PNG exports from the pixels of the step asked for', async () => {
    const session = new Session(fake(), { codec });
    const morph = { kind: 'morph', a: shape, b: shape, matches: null, config: {} } as const;
    await answer({ id: 1, ...morph, config: { max_steps: 3 } as never, images: null }, session);
    const request = { kind: 'export', style: {}, width: 4, height: 3 } as const;
    // The fake frame of step k is filled with k; the fake warp is 2 × 2 of 9.
    expect(await answer({ id: 2, what: 'png', step: 2, ...request }, session)).toMatchObject({
      kind: 'export',
      mime: 'image/png',
      bytes: Uint8Array.of(137, 80, 4, 3, 2),
    });
    expect(await answer({ id: 3, what: 'warp-png', step: 1, ...request }, session)).toMatchObject({
      kind: 'export',
      mime: 'image/png',
      bytes: Uint8Array.of(137, 80, 2, 2, 9),
    });
    expect(await answer({ id: 4, what: 'png', step: 3, ...request }, session)).toMatchObject({
      kind: 'error',
      message: 'step 3 does not exist (pick another)',
    });
  });

  it('encodes an animation frame by frame with progress; a stop request ends it', async () => {
    const session = new Session(fake(), { codec });
    const morph = {
      kind: 'morph',
      a: shape,
      b: shape,
      matches: null,
      config: { max_steps: 3 } as never,
      images: null,
    } as const;
    await answer({ id: 1, ...morph }, session);
    const frames: (readonly [number, number, number | null])[] = [];
    const request = { kind: 'export', step: 0, style: {}, width: 2, height: 2 } as const;
    const whole = await answer({ id: 2, what: 'warp-gif', ...request }, session, (p) =>
      frames.push([p.step, p.maxSteps, p.meanDistance]),
    );
    expect(isReply(whole)).toBe(true);
    expect(whole).toMatchObject({ kind: 'export', mime: 'image/gif', stopped: false });
    expect(whole.kind === 'export' && [...whole.bytes]).toEqual([71, 73, 70]);
    expect(frames).toEqual([
      [1, 3, null],
      [2, 3, null],
      [3, 3, null],
    ]);
    expect(session.exporting).toBeNull();
    // Stopped after its first frame: the worker reads the stop between two frames.
    const stopped = answer({ id: 3, what: 'gif', ...request }, session, () => {
      void answer({ id: 4, kind: 'stopExport' }, session);
    });
    const cancels = gifCancels;
    expect(await stopped).toMatchObject({ kind: 'export', stopped: true, bytes: new Uint8Array() });
    expect(gifCancels).toBe(cancels + 1);
    expect(await answer({ id: 5, kind: 'stopExport' }, session)).toEqual({
      id: 5,
      kind: 'stopExport',
      stopping: false,
    });
    // A morph run meanwhile replaces the one being exported, which then stops.
    const replaced = answer({ id: 6, what: 'gif', ...request }, session, () => {
      void answer({ id: 7, ...morph }, session);
    });
    expect(await replaced).toMatchObject({ kind: 'export', stopped: true });
    // The replaced morph was freed: nothing is asked of it anymore.
    expect(gifCancels).toBe(cancels + 1);
    expect(await answer({ id: 8, what: 'warp-png', ...request }, session)).toMatchObject({
      kind: 'export',
      mime: 'image/png',
      bytes: Uint8Array.of(137, 80, 2, 2, 9),
    });
    expect(await answer({ id: 9, what: 'mp4', ...request } as never, session)).toMatchObject({
      kind: 'error',
      message: /malformed/,
    });
  });

  it('encodes the warped images into a video frame by frame, and drops it when stopped', async () => {
    // A fake writer: records each frame's first byte and duration, and whether it was kept.
    const log: string[] = [];
    const writer: VideoWriter = async (width, height) => {
      log.push(`begin ${width}x${height}`);
      return {
        add: async (rgba, seconds) => void log.push(`frame ${rgba.length} ${seconds}`),
        finish: async () => (log.push('finish'), new Uint8Array([0x1a, 0x45, 0xdf, 0xa3])),
        cancel: async () => void log.push('cancel'),
      };
    };
    const session = new Session(fake(), { video: writer });
    const morph = { kind: 'morph', a: shape, b: shape, matches: null, config: {}, images: null };
    await answer({ id: 1, ...morph } as never, session);
    const request = { kind: 'export', step: 0, style: {}, width: 2, height: 2 } as const;
    const steps: number[] = [];
    const whole = await answer({ id: 2, what: 'warp-webm', ...request }, session, (p) =>
      steps.push(p.step),
    );
    expect(isReply(whole)).toBe(true);
    expect(whole).toMatchObject({ kind: 'export', mime: 'video/webm', stopped: false });
    expect(whole.kind === 'export' && [...whole.bytes]).toEqual([0x1a, 0x45, 0xdf, 0xa3]);
    // The warp's size (2 × 2), every step's frame with the GIF's timing, the last held 1 s.
    expect(log).toEqual(['begin 2x2', 'frame 16 0.07', 'frame 16 0.07', 'frame 16 1', 'finish']);
    expect(steps).toEqual([1, 2, 3]);
    log.length = 0;
    const stopped = answer({ id: 3, what: 'warp-webm', ...request }, session, () => {
      void answer({ id: 4, kind: 'stopExport' }, session);
    });
    expect(await stopped).toMatchObject({ kind: 'export', stopped: true, bytes: new Uint8Array() });
    expect(log).toEqual(['begin 2x2', 'frame 16 0.07', 'cancel']);
    expect(session.exporting).toBeNull();
    // Without a writer (no WebCodecs), a clear refusal.
    const bare = new Session(fake());
    await answer({ id: 5, ...morph } as never, bare);
    expect(await answer({ id: 6, what: 'warp-webm', ...request }, bare)).toMatchObject({
      kind: 'error',
      message: /video export is not available/,
    });
  });

  it('keeps the morph when its images cannot be warped, and says why', async () => {
    const plain = fake().morph;
    const session = new Session(
      fake({
        morph: (...args) => ({
          ...plain(...args),
          setImages: refuse('warp'),
        }),
      }),
      { codec },
    );
    const morph = (id: number, a: Uint8Array<ArrayBuffer>) =>
      answer(morphOfImages(id, a, new Uint8Array(4)), session);
    const run = await morph(1, new Uint8Array(4));
    expect(isReply(run)).toBe(true);
    expect(run).toMatchObject({ kind: 'morph', warpError: 'warp refused (fix it)' });
    expect(
      await answer({ id: 2, kind: 'frame', step: 1, style: {}, width: 1, height: 1 }, session),
    ).toMatchObject({ kind: 'frame' });
    // An image the browser cannot decode: the decoder's message, and the morph stands.
    expect(await morph(3, new Uint8Array(0))).toMatchObject({
      kind: 'morph',
      warpError: 'image A could not be decoded (re-export it)',
    });
  });

  it('runs morphs in the order they came, each with its images, the last one kept', async () => {
    const given: string[] = [];
    const plain = fake().morph;
    let made = 0;
    const session = new Session(
      fake({
        morph: (...args) => {
          const n = made++;
          let images = false;
          return {
            ...plain(...args),
            setImages: (a, aw, ah, b, bw, bh) => {
              images = true;
              given.push(`run ${n}: ${a[0]} ${aw}x${ah}, ${b[0]} ${bw}x${bh}`);
            },
            warp: () => {
              if (!images) throw new Error('the morph has no images to warp (give both images)');
              return new Uint8ClampedArray(16).fill(n);
            },
          };
        },
      }),
      { codec },
    );
    const morph = (id: number, a: Uint8Array<ArrayBuffer>) =>
      answer(morphOfImages(id, a, Uint8Array.of(5, 5, 5)), session);
    expect(await morph(1, Uint8Array.of(7, 7))).toMatchObject({ kind: 'morph', warpError: null });
    // A warp asked for while the next morph's images are being decoded is drawn from the run
    // that has its images, not from one without them.
    const next = morph(2, Uint8Array.of(8));
    const meanwhile = await answer({ id: 3, kind: 'warp', step: 0 }, session);
    expect(meanwhile).toMatchObject({ kind: 'warp' });
    expect(meanwhile.kind === 'warp' && meanwhile.picture.rgba[0]).toBe(0);
    // Two asked at once run one after the other, in order.
    const [second, third] = await Promise.all([next, morph(4, Uint8Array.of(9))]);
    expect([second, third]).toMatchObject([
      { kind: 'morph', warpError: null },
      { kind: 'morph', warpError: null },
    ]);
    expect(given).toEqual(['run 0: 7 2x1, 5 3x1', 'run 1: 8 1x1, 5 3x1', 'run 2: 9 1x1, 5 3x1']);
    const last = await answer({ id: 5, kind: 'warp', step: 0 }, session);
    expect(last.kind === 'warp' && last.picture.rgba[0]).toBe(2);
  });

  it('says a trap of the wasm is an internal failure, not the reader’s', async () => {
    const session = new Session(
      fake({
        examplePair: () => {
          throw new WebAssembly.RuntimeError('unreachable');
        },
      }),
    );
    const reply = await answer({ id: 1, kind: 'examplePair', name: 'circle' }, session);
    expect(reply).toMatchObject({ kind: 'error' });
    expect(reply.kind === 'error' && reply.message).toMatch(
      /^the physics core failed internally: unreachable \(reload the page/,
    );
  });

  it('keeps a pinned run beside the next ones, draws from it, and frees it once let go', async () => {
    const freed: number[] = [];
    let made = 0;
    const base = fake();
    const session = new Session(
      fake({
        morph: (...args) => {
          const run = base.morph(...args);
          const n = made++;
          return { ...run, frame: (...f) => run.frame(...f), free: () => freed.push(n) };
        },
      }),
    );
    const morph = {
      kind: 'morph',
      a: {},
      b: {},
      matches: null,
      config: { max_steps: 3 },
      images: null,
    };
    expect(await answer({ id: 1, kind: 'pin', on: true }, session)).toMatchObject({
      kind: 'error',
      message: expect.stringMatching(/no morph yet/),
    });
    await answer({ id: 2, ...morph }, session);
    expect(await answer({ id: 3, kind: 'pin', on: true }, session)).toMatchObject({ pinned: true });
    await answer({ id: 4, ...morph }, session);
    expect(freed).toEqual([]); // the pinned run 0 was not freed by run 1
    const pinnedFrame = await answer(
      { id: 5, kind: 'frame', step: 1, style: {}, width: 2, height: 1, pinned: true },
      session,
    );
    expect(pinnedFrame).toMatchObject({ kind: 'frame' });
    const chart = await answer(
      { id: 6, kind: 'chart', yTicks: 5, xTicks: 6, pinned: true },
      session,
    );
    expect(chart.kind === 'chart' && chart.chart.series[0]?.pinned).toEqual([3, 2, 1]);
    await answer({ id: 7, ...morph }, session);
    expect(freed).toEqual([1]);
    await answer({ id: 8, kind: 'pin', on: false }, session);
    expect(freed).toEqual([1, 0]);
    expect(
      await answer(
        { id: 9, kind: 'frame', step: 0, style: {}, width: 1, height: 1, pinned: true },
        session,
      ),
    ).toMatchObject({ kind: 'error', message: expect.stringMatching(/no run is pinned/) });
  });

  it('says to run the morph before asking for frames', async () => {
    const reply = await answer({ id: 1, kind: 'chart', yTicks: 5, xTicks: 6 }, new Session(fake()));
    expect(reply).toMatchObject({
      kind: 'error',
      message: 'there is no morph yet (run the morph first)',
    });
  });
});

describe('wasmEngine', () => {
  it('copies and frees the wasm objects, and packs colours as bytes', async () => {
    const freed: string[] = [];
    let packed: Uint8Array | undefined;
    const core = {
      examplePairs: () => [{ name: 'n', description: 'd', free: () => freed.push('n') }],
      drawExamplePair: (_name: string, _w: number, _h: number, colors: Uint8Array) => {
        packed = colors;
        return new Uint8ClampedArray(4);
      },
    } as unknown as WasmCore;
    const engine = wasmEngine(core);
    expect(engine.examplePairs()).toEqual([{ name: 'n', description: 'd' }]);
    expect(freed).toEqual(['n']);
    engine.drawExamplePair('n', 1, 1, [
      [1, 2, 3, 4],
      [5, 6, 7, 8],
    ]);
    expect([...(packed ?? [])]).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
  });
});
