/**
 * The embed page: one morph configured by the URL (see `embed-config.ts`), played in a
 * canvas, with optional controls. For iframes and the `<physmorph-viewer>` element.
 */

import { Core } from './core';
import { readEmbed } from './embed-config';
import type { ShapeJson } from './formats';
import { readImage } from './image-file';
import { bind, flatten, type Param } from './params';
import type { MorphSummary } from './protocol';
import { describeRun } from './run-status';
import { messageOf } from './service';
import { spawnWorker } from './spawn';
import { outlineOfPath } from './svg-shape';
import { advance, readSession, initialState, COLOR_MODES, type ColorMode } from './state';
import { bytesOfDataUrl, element, fitCanvas, paint } from './ui/dom';
import { legendParts, showLegend } from './ui/legend';

const ui = {
  main: element('main', HTMLElement),
  view: element('#view', HTMLCanvasElement),
  controls: element('#controls', HTMLDivElement),
  play: element('#play', HTMLButtonElement),
  scrub: element('#scrub', HTMLInputElement),
  color: element('#color', HTMLSelectElement),
  status: element('#status', HTMLParagraphElement),
  legend: legendParts(),
};

const core = new Core(spawnWorker);

async function shapesOf(
  example: string | null,
  data: string | null,
  paths: { readonly a: string; readonly b: string } | null,
  nodes: number,
  names: readonly string[],
  fresh: ReturnType<typeof initialState>,
  params: readonly Param[],
) {
  if (data !== null) {
    const url = new URL(data, location.href);
    if (url.origin !== location.origin)
      throw new Error('data must be a file of this site (give a relative URL)');
    const session = readSession(await (await fetch(url)).json(), fresh, names, params);
    if (!session)
      throw new Error(
        `${data} is not a physmorph-session/1 file (save one from the physmorph page)`,
      );
    const side = async (pane: typeof session.a): Promise<ShapeJson> => {
      if (pane.input.kind === 'shape') return pane.input.shape;
      if (pane.input.kind === 'example')
        return (await core.call('examplePair', { name: pane.input.name }))[pane.input.side];
      if (!pane.input.dataUrl)
        throw new Error(
          `the session's image ${pane.input.name} is not stored in it (save the session with a smaller image)`,
        );
      const { png, bitmap } = await readImage(bytesOfDataUrl(pane.input.dataUrl), pane.input.name);
      bitmap.close();
      return (
        await core.call('contour', {
          image: { bytes: png },
          name: pane.input.name,
          params: pane.contour,
        })
      ).shape;
    };
    return { a: await side(session.a), b: await side(session.b), session };
  }
  if (paths !== null) {
    const shape = async (d: string, side: string) => {
      try {
        return (await core.call('outline', { xy: outlineOfPath(d), nodes })).shape;
      } catch (thrown) {
        throw new Error(`shape-${side}: ${messageOf(thrown)}`);
      }
    };
    return { a: await shape(paths.a, 'a'), b: await shape(paths.b, 'b'), session: null };
  }
  const name = example ?? names[0];
  if (name === undefined || !names.includes(name))
    throw new Error(`there is no example “${name}” (choose one of: ${names.join(', ')})`);
  const pair = await core.call('examplePair', { name });
  return { a: pair.a, b: pair.b, session: null };
}

async function start(): Promise<void> {
  const [{ examples }, { defaults }] = await Promise.all([
    core.call('examples', {}),
    core.call('defaults', {}),
  ]);
  const names = examples.map((e) => e.name);
  const params = flatten(bind(defaults.schema));
  const embed = readEmbed(
    location.search,
    defaults.morph,
    params,
    defaults.contour.nodes,
    defaults.max_nodes,
  );
  if (embed.problems.length > 0) throw new Error(embed.problems.join('; '));
  const fresh = initialState(names[0] ?? '', defaults.contour, defaults.morph);
  const { a, b, session } = await shapesOf(
    embed.example,
    embed.data,
    embed.paths,
    embed.nodes,
    names,
    fresh,
    params,
  );
  const config = session?.config ?? embed.config;
  const matches = session?.pairs
    ? (
        await core.call('givenMatches', {
          pairs: session.pairs,
          m: a.nodes.length,
          n: b.nodes.length,
        })
      ).matches
    : null;
  const { summary } = await core.call('morph', { a, b, matches, config, images: null }, (p) => {
    ui.status.textContent = `step ${p.step}…`;
  });
  play(summary, session?.color ?? embed.color, embed.autoplay, embed.controls);
}

function play(
  summary: MorphSummary,
  initialColor: ColorMode,
  autoplay: boolean,
  controls: boolean,
): void {
  let step = 0;
  let playing = autoplay;
  let last = performance.now();
  let busy = false;
  let color = initialColor;
  ui.controls.hidden = !controls;
  ui.scrub.max = String(summary.steps - 1);
  ui.color.value = color;
  // Frames without text: the colour bar's caption and ticks are the browser's.
  const style = () => ({ color, legend: true, markers: true, matches: true, labels: false });
  const legend = () =>
    core.call('legend', { style: style(), ticks: 4 }).then(
      (reply) => showLegend(ui.legend, reply.legend),
      (thrown: unknown) => {
        ui.status.textContent = messageOf(thrown);
      },
    );
  // A draw asked for while one is under way (a resize clears the canvas) follows it.
  let again = false;
  const draw = async () => {
    if (busy) {
      again = true;
      return;
    }
    busy = true;
    try {
      const { picture } = await core.call('frame', {
        step: Math.floor(step),
        style: style(),
        width: ui.view.width,
        height: ui.view.height,
      });
      paint(ui.view, picture);
      ui.scrub.value = String(Math.floor(step));
      ui.view.dataset['step'] = String(Math.floor(step));
    } finally {
      busy = false;
      if (again) {
        again = false;
        void draw();
      }
    }
  };
  const label = () => {
    ui.play.textContent = playing ? 'Pause' : 'Play';
    ui.play.setAttribute('aria-pressed', String(playing));
  };
  const tick = (now: number) => {
    if (!playing) return;
    const before = Math.floor(step);
    step = advance(step, summary.steps, now - last, 15);
    last = now;
    if (Math.floor(step) !== before) void draw();
    requestAnimationFrame(tick);
  };
  ui.play.addEventListener('click', () => {
    playing = !playing;
    label();
    last = performance.now();
    if (playing) requestAnimationFrame(tick);
  });
  ui.scrub.addEventListener('input', () => {
    playing = false;
    label();
    step = Number(ui.scrub.value);
    void draw();
  });
  ui.color.addEventListener('change', () => {
    if (COLOR_MODES.includes(ui.color.value as ColorMode)) color = ui.color.value as ColorMode;
    void draw();
    void legend();
  });
  label();
  ui.status.textContent = describeRun(summary);
  ui.main.dataset['state'] = 'ready';
  // The frame is drawn at the view's size in device pixels, and again when it changes.
  fitCanvas(ui.view, () => void draw());
  void draw();
  void legend();
  if (playing) requestAnimationFrame(tick);
}

start().catch((thrown: unknown) => {
  ui.status.textContent = messageOf(thrown);
  ui.status.dataset['error'] = '';
  ui.main.dataset['state'] = 'error';
});
