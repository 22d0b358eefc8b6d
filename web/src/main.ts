/**
 * The page: asks the worker for the example pairs, lets the reader pick one and shows it as the
 * core draws it.
 */

import { Client } from './client';
import { SHAPE_A, SHAPE_B, css } from './palette';
import type { ExampleSummary, Picture } from './protocol';
import { exampleFromHash, hashFor } from './selection';
import { messageOf } from './service';

function element<T extends HTMLElement>(selector: string, type: new () => T): T {
  const found = document.querySelector(selector);
  if (!(found instanceof type)) throw new Error(`the page lacks ${selector}`);
  return found;
}

const ui = {
  main: element('main', HTMLElement),
  canvas: element('#view', HTMLCanvasElement),
  select: element('#example', HTMLSelectElement),
  description: element('#description', HTMLParagraphElement),
  status: element('#status', HTMLParagraphElement),
};

element('.swatch[data-shape="a"]', HTMLSpanElement).style.background = css(SHAPE_A);
element('.swatch[data-shape="b"]', HTMLSpanElement).style.background = css(SHAPE_B);

const client = new Client(new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }));

function show(picture: Picture): void {
  const context = ui.canvas.getContext('2d');
  if (!context) throw new Error('this browser cannot draw on a canvas');
  ui.canvas.width = picture.width;
  ui.canvas.height = picture.height;
  context.putImageData(new ImageData(picture.rgba, picture.width, picture.height), 0, 0);
}

function report(thrown: unknown): void {
  const text = messageOf(thrown);
  ui.status.textContent = text;
  ui.status.dataset['error'] = '';
  ui.main.dataset['state'] = 'error';
  console.error(thrown);
}

async function draw(example: ExampleSummary, side: number): Promise<void> {
  ui.main.dataset['state'] = 'drawing';
  ui.description.textContent = example.description;
  const { picture } = await client.call('drawExample', {
    name: example.name,
    width: side,
    height: side,
    colors: [SHAPE_A, SHAPE_B],
  });
  // A later choice may have been made while this one was drawn.
  if (ui.select.value !== example.name) return;
  show(picture);
  ui.canvas.setAttribute('aria-label', `Example ${example.name}: ${example.description}`);
  ui.status.textContent = '';
  delete ui.status.dataset['error'];
  ui.main.dataset['state'] = 'ready';
}

async function start(): Promise<void> {
  const { examples, side } = await client.call('examples', {});
  const byName = new Map(examples.map((e) => [e.name, e]));
  for (const e of examples) ui.select.add(new Option(e.name, e.name));
  const chosen = () => byName.get(ui.select.value);
  const first = exampleFromHash(location.hash, [...byName.keys()]);
  if (first === undefined) throw new Error('the core offers no example pair');
  ui.select.value = first;
  ui.select.disabled = false;
  ui.select.addEventListener('change', () => {
    const example = chosen();
    if (!example) return;
    history.replaceState(null, '', hashFor(example.name));
    draw(example, side).catch(report);
  });
  const example = chosen();
  if (example) await draw(example, side);
}

start().catch(report);
