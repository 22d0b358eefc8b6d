/**
 * The page: two input panes, the matches, the parameters, the morph and its player, the
 * teaching views and the exports, all computed by the wasm core in a worker.
 */

import { CancelledError, Core } from './core';
import type { MatchesJson, ModelParams, MorphConfig, ShapeJson } from './formats';
import { spawnWorker } from './spawn';
import { bind, flatten } from './params';
import { EXPERIMENTS } from './presets';
import { messageOf } from './service';
import {
  initialState,
  readSession,
  STORAGE_KEY,
  writeSession,
  togglePair,
  type SessionState,
  type Side,
} from './state';
import { element, paint, say } from './ui/dom';
import { legendParts, showLegend } from './ui/legend';
import { MatchesView } from './ui/matches';
import { ParamsForm } from './ui/params';
import { Pane } from './ui/pane';
import { Player } from './ui/player';
import { Tabs } from './ui/tabs';

const ui = {
  main: element('main', HTMLElement),
  status: element('#status', HTMLParagraphElement),
  pair: element('#pair', HTMLSelectElement),
  description: element('#description', HTMLElement),
  tabs: element('[role="tablist"]', HTMLElement),
  experiment: element('#experiment', HTMLSelectElement),
  experimentHelp: element('#experiment-help', HTMLElement),
  matches: element('#matches', HTMLCanvasElement),
  autoMatch: element('#auto-match', HTMLButtonElement),
  pairI: element('#pair-i', HTMLInputElement),
  pairJ: element('#pair-j', HTMLInputElement),
  pairAdd: element('#pair-add', HTMLButtonElement),
  matchInfo: element('#match-info', HTMLSpanElement),
  matchError: element('#match-error', HTMLParagraphElement),
  heatmap: element('#heatmap', HTMLCanvasElement),
  heatmapCaption: element('#heatmap-caption', HTMLElement),
  mode: element('#mode', HTMLCanvasElement),
  modeIndex: element('#mode-index', HTMLInputElement),
  modeCaption: element('#mode-caption', HTMLOutputElement),
  modeLegend: legendParts('mode-legend'),
  affinityLegend: legendParts('affinity-legend'),
  modePlay: element('#mode-play', HTMLButtonElement),
  modeError: element('#mode-error', HTMLSpanElement),
  form: element('#param-form', HTMLFormElement),
  preset: element('#preset', HTMLSelectElement),
  methods: element('#methods', HTMLDivElement),
  resetParams: element('#reset-params', HTMLButtonElement),
  paramError: element('#param-error', HTMLParagraphElement),
};

const core = new Core(spawnWorker);

/** The model a morph with `config` builds: matched and shown as its modes. */
const modelOf = (config: MorphConfig): ModelParams => ({
  sigma: config.sigma,
  material: config.material,
  rigid_modes: config.rigid_modes,
});

/** What the heatmap shows for matches made by `method` (method.md §3). */
function affinityCaption(method: string | undefined): string {
  const what =
    method === 'paper'
      ? 'Affinity Z of eq. 9 as written (unit modes, image axes)'
      : method === 'sequence'
        ? "Cost of the sequence method: eq. 9 in the contour frame plus shape contexts, each scaled to mean 1, plus the nodes' placement in their shapes"
        : method
          ? `Affinity Z of eq. 9 in the contour frame, modes aligned (read by ${method})`
          : 'The matrix the matching read its pairs off';
  return `${what}, between the nodes of A (rows) and B (columns); matched pairs ringed.`;
}

function report(thrown: unknown): void {
  if (thrown instanceof CancelledError) return;
  ui.status.textContent = messageOf(thrown);
  ui.status.dataset['error'] = '';
  ui.main.dataset['state'] = 'error';
  console.error(thrown);
}

async function start(): Promise<void> {
  const [{ examples }, { defaults }] = await Promise.all([
    core.call('examples', {}),
    core.call('defaults', {}),
  ]);
  const names = examples.map((e) => e.name);
  const first = names[0];
  if (first === undefined) throw new Error('the core offers no example pair');
  const fresh = initialState(first, defaults.contour, defaults.morph);
  let stored: unknown = null;
  try {
    stored = JSON.parse(localStorage.getItem(STORAGE_KEY) ?? 'null');
  } catch {
    stored = null;
  }
  const groups = bind(defaults.schema);
  const paramList = flatten(groups);
  let state: SessionState = readSession(stored, fresh, names, paramList) ?? fresh;

  const pairCache = new Map<string, Promise<{ a: ShapeJson; b: ShapeJson }>>();
  const examplePair = (name: string) => {
    let p = pairCache.get(name);
    if (!p) {
      p = core.call('examplePair', { name }).then(({ a, b }) => ({ a, b }));
      pairCache.set(name, p);
      p.catch(() => pairCache.delete(name));
    }
    return p;
  };

  let modal: MatchesJson | null = null;
  const save = () => {
    try {
      localStorage.setItem(STORAGE_KEY, JSON.stringify(writeSession(state)));
    } catch {
      // Storage full or disabled: the page works on, only without memory across reloads.
    }
  };
  const update = (next: Partial<SessionState>) => {
    state = { ...state, ...next };
    save();
  };

  const matchesView = new MatchesView(ui.matches, (pairs) => {
    void useGivenPairs(pairs);
  });
  const player = new Player(
    core,
    () => state,
    (color) => update({ color }),
  );

  const shapes = (): [ShapeJson, ShapeJson] | null => {
    const [a, b] = [panes.a.shape, panes.b.shape];
    return a && b ? [a, b] : null;
  };
  const shownPairs = () => state.pairs ?? modal?.pairs ?? [];
  const redrawMatches = () => {
    const s = shapes();
    matchesView.show(s?.[0] ?? null, s?.[1] ?? null, shownPairs());
    ui.pairI.max = String((s?.[0].nodes.length ?? 1) - 1);
    ui.pairJ.max = String((s?.[1].nodes.length ?? 1) - 1);
    const n = shownPairs().length;
    ui.matchInfo.textContent = s
      ? `${n} pairs, ${state.pairs ? 'edited by hand' : `modal matching by ${modal?.method ?? state.config.matching.method}`}`
      : '';
    ui.heatmapCaption.textContent = affinityCaption(modal?.method);
  };

  async function useGivenPairs(pairs: [number, number][]): Promise<void> {
    const s = shapes();
    if (!s) return;
    try {
      await core.call('givenMatches', { pairs, m: s[0].nodes.length, n: s[1].nodes.length });
      say(ui.matchError, '');
      update({ pairs });
    } catch (thrown) {
      // Fewer than two pairs: kept on screen, the morph uses them once valid.
      say(ui.matchError, messageOf(thrown));
      update({ pairs });
    }
    redrawMatches();
    player.changed();
  }

  let matchRun = 0;
  async function rematch(): Promise<void> {
    const s = shapes();
    if (!s) return;
    const run = ++matchRun;
    try {
      const { matches } = await core.call('match', {
        a: s[0],
        b: s[1],
        model: modelOf(state.config),
        params: state.config.matching,
      });
      if (run !== matchRun) return;
      modal = matches;
      say(ui.matchError, '');
      const { picture, legend } = await core.call('heatmap', {
        matches,
        width: ui.heatmap.width,
        height: ui.heatmap.height,
      });
      if (run === matchRun) {
        paint(ui.heatmap, picture);
        showLegend(ui.affinityLegend, legend);
      }
    } catch (thrown) {
      if (run !== matchRun) return;
      // A cancelled morph restarted the worker and dropped this request: ask again.
      if (thrown instanceof CancelledError) {
        void rematch();
        return;
      }
      modal = null;
      say(ui.matchError, messageOf(thrown));
    }
    redrawMatches();
  }

  const describe = () => {
    ui.description.textContent = examples.find((e) => e.name === ui.pair.value)?.description ?? '';
  };
  /** The pair menu names the example pair the panes hold, if they hold one. */
  const showPair = () => {
    const [a, b] = [state.a.input, state.b.input];
    const same =
      a.kind === 'example' && b.kind === 'example' && a.name === b.name && a.side !== b.side;
    ui.pair.value = same ? a.name : '';
    describe();
  };

  const modeView = new ModeAnimation(
    () => panes.a.shape,
    () => panes.b.shape,
    () => modelOf(state.config),
    () => tabs.selected === 'tab-modes',
  );
  // The mode animates only while its tab is shown: hidden, it would keep the worker busy.
  const tabs = new Tabs(ui.tabs, (id) => {
    if (id === 'tab-modes') modeView.restart();
  });
  const host = {
    core,
    examples: names,
    maxNodes: defaults.max_nodes,
    tolerance: { max: defaults.max_tolerance, initial: defaults.default_tolerance },
    examplePair,
    changed: (side: Side, pane: SessionState['a']) => {
      // New shapes: matches by hand no longer name the same nodes.
      update({ [side]: pane, pairs: null } as Partial<SessionState>);
      showPair();
      modal = null;
      player.changed();
      redrawMatches();
      void rematch();
      modeView.restart();
    },
  };
  const panes = {
    a: new Pane('a', element('.pane[data-side="a"]', HTMLElement), host, state.a),
    b: new Pane('b', element('.pane[data-side="b"]', HTMLElement), host, state.b),
  };
  const savedPairs = state.pairs;
  await Promise.all([panes.a.load(state.a), panes.b.load(state.b)]);
  if (savedPairs) await useGivenPairs(savedPairs.map(([i, j]) => [i, j]));

  const params = new ParamsForm(
    groups,
    ui.form,
    ui.preset,
    defaults.materials,
    ui.methods,
    ui.paramError,
    fresh.config,
    state.config,
    (config: MorphConfig) => {
      update({ config });
      player.changed();
      void rematch();
      modeView.restart();
    },
  );
  ui.resetParams.addEventListener('click', () => {
    params.reset(fresh.config);
    update({ config: fresh.config });
    player.changed();
    void rematch();
    modeView.restart();
  });
  ui.pairAdd.addEventListener('click', () => {
    const s = shapes();
    if (!s) return;
    const [i, j] = [Number(ui.pairI.value), Number(ui.pairJ.value)];
    const [m, n] = [s[0].nodes.length, s[1].nodes.length];
    if (ui.pairI.value === '' || !Number.isInteger(i) || i < 0 || i >= m) {
      say(ui.matchError, `the node of A must be a whole number from 0 to ${m - 1}`);
      return;
    }
    if (ui.pairJ.value === '' || !Number.isInteger(j) || j < 0 || j >= n) {
      say(ui.matchError, `the node of B must be a whole number from 0 to ${n - 1}`);
      return;
    }
    void useGivenPairs(togglePair(shownPairs(), i, j));
  });
  ui.autoMatch.addEventListener('click', () => {
    update({ pairs: null });
    say(ui.matchError, '');
    redrawMatches();
    player.changed();
  });

  ui.pair.add(new Option('— the panes’ own —', ''));
  for (const e of examples) ui.pair.add(new Option(e.name, e.name));
  showPair();
  ui.pair.disabled = false;
  ui.pair.addEventListener('change', () => {
    const name = ui.pair.value;
    if (name === '') return;
    describe();
    void panes.a.load({ ...panes.a.state, input: { kind: 'example', name, side: 'a' } });
    void panes.b.load({ ...panes.b.state, input: { kind: 'example', name, side: 'b' } });
  });

  player.attach({
    shapes,
    pairs: () => state.pairs,
    config: () => params.value,
    images: () => {
      const [a, b] = [panes.a.imageBytes(), panes.b.imageBytes()];
      return a && b ? { a, b } : null;
    },
    session: () => writeSession(state),
    // The image morph comes forward unless the reader chose another view than the first.
    imagesMorphed: () => {
      if (tabs.selected === 'tab-energy') tabs.show('tab-images');
    },
    restore: async (x: unknown) => {
      const read = readSession(x, fresh, names, paramList);
      if (!read)
        throw new Error(
          'this file is not a physmorph-session/1 file (open a session saved by this page)',
        );
      const [okA, okB] = await Promise.all([panes.a.load(read.a), panes.b.load(read.b)]);
      if (!okA || !okB)
        throw new Error('the session’s shapes could not be restored (see the panes)');
      params.reset(read.config);
      update({ config: read.config, color: read.color });
      if (read.pairs) await useGivenPairs(read.pairs.map(([i, j]) => [i, j]));
      player.showColor(read.color);
    },
  });
  // The paper's experiments: the pair, then each run; the first of two pinned beside the
  // second, which the chart and the status lines compare.
  for (const e of EXPERIMENTS) ui.experiment.add(new Option(e.label, e.id));
  ui.experiment.addEventListener('change', () => {
    const e = EXPERIMENTS.find((x) => x.id === ui.experiment.value);
    ui.experimentHelp.textContent = e?.help ?? '';
    if (!e) return;
    void (async () => {
      ui.experiment.disabled = true;
      try {
        ui.pair.value = e.pair;
        describe();
        await Promise.all([
          panes.a.load({ ...panes.a.state, input: { kind: 'example', name: e.pair, side: 'a' } }),
          panes.b.load({ ...panes.b.state, input: { kind: 'example', name: e.pair, side: 'b' } }),
        ]);
        await player.pin(false);
        const runs = e.runs(fresh.config);
        for (const [k, config] of runs.entries()) {
          params.reset(config);
          update({ config });
          await player.runNow();
          if (k < runs.length - 1) await player.pin(true);
        }
        void rematch();
      } finally {
        ui.experiment.disabled = false;
      }
    })();
  });
  player.showColor(state.color);
  ui.status.textContent = '';
  ui.main.dataset['state'] = 'ready';
  // The first screen shows a morph at once, as a teaching demo should.
  player.start();
}

/** The animated vibration mode of shape A (method.md §9). */
class ModeAnimation {
  private phase = 0;
  private playing = true;
  private busy = false;
  private timer = 0;

  constructor(
    private readonly shape: () => ShapeJson | null,
    /** The other shape of the morph, when there is one: the modes shown are the morph's. */
    private readonly partner: () => ShapeJson | null,
    private readonly model: () => ModelParams,
    private readonly visible: () => boolean,
  ) {
    ui.modePlay.addEventListener('click', () => {
      this.playing = !this.playing;
      ui.modePlay.textContent = this.playing ? 'Pause' : 'Play';
      ui.modePlay.setAttribute('aria-pressed', String(this.playing));
      this.restart();
    });
    ui.modeIndex.addEventListener('change', () => this.restart());
  }

  restart(): void {
    clearTimeout(this.timer);
    void this.frame();
  }

  private async frame(): Promise<void> {
    const shape = this.shape();
    const index = Number(ui.modeIndex.value);
    if (!shape || this.busy || !this.visible()) return;
    if (!Number.isInteger(index) || index < 0) {
      say(
        ui.modeError,
        `the mode number must be a whole number from 0 to ${2 * shape.nodes.length - 1}`,
      );
      return;
    }
    this.busy = true;
    try {
      const partner = this.partner();
      const { picture, count, caption, legend } = await core.call('modeView', {
        shape,
        ...(partner ? { partner } : {}),
        model: this.model(),
        index,
        phase: this.phase,
        amplitude: 20,
        width: ui.mode.width,
        height: ui.mode.height,
      });
      ui.modeIndex.max = String(count - 1);
      paint(ui.mode, picture);
      ui.modeCaption.textContent = caption;
      showLegend(ui.modeLegend, legend);
      say(ui.modeError, '');
      this.phase = (this.phase + Math.PI / 12) % (2 * Math.PI);
      if (this.playing) this.timer = window.setTimeout(() => void this.frame(), 60);
    } catch (thrown) {
      // A cancelled morph restarts the worker and drops this request: the animation goes on.
      if (thrown instanceof CancelledError) {
        if (this.playing) this.timer = window.setTimeout(() => void this.frame(), 60);
      } else {
        say(ui.modeError, messageOf(thrown));
      }
    } finally {
      this.busy = false;
    }
  }
}

start().catch(report);
