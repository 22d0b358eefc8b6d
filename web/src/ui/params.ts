/**
 * The parameters form: one labelled field per morph parameter, its tooltip naming the
 * equation, a message beside a field whose value is refused (the previous value stays), and
 * the method presets as buttons, the one in force pressed.
 */

import type { Material, MorphConfig } from '../formats';
import {
  crossCheck,
  flatten,
  get,
  parseNumber,
  set,
  shown,
  type Group,
  type Param,
} from '../params';
import { METHODS, methodOf, withMethod } from '../presets';
import { h, say } from './dom';

export class ParamsForm {
  private config: MorphConfig;
  private readonly fields = new Map<
    string,
    { input: HTMLInputElement | HTMLSelectElement; error: HTMLElement; param: Param }
  >();
  private readonly methods: { button: HTMLButtonElement; id: string }[] = [];
  private readonly methodHelp = h('span', { class: 'help', id: 'methods-help' });

  constructor(
    private readonly groups: readonly Group[],
    form: HTMLFormElement,
    private readonly preset: HTMLSelectElement,
    private readonly materials: readonly Material[],
    methods: HTMLElement,
    private readonly summary: HTMLElement,
    private readonly defaults: MorphConfig,
    config: MorphConfig,
    private readonly changed: (config: MorphConfig) => void,
  ) {
    this.config = config;
    for (const method of METHODS) {
      const button = h(
        'button',
        {
          type: 'button',
          id: `method-${method.id}`,
          title: method.help,
          'aria-pressed': 'false',
          'aria-describedby': 'methods-help',
        },
        method.label,
      );
      button.addEventListener('click', () => {
        for (const f of this.fields.values()) say(f.error, '');
        this.apply(withMethod(this.config, method, defaults));
      });
      methods.append(button);
      this.methods.push({ button, id: method.id });
    }
    methods.append(this.methodHelp);
    for (const group of groups) {
      const fieldset = h('fieldset', {}, h('legend', {}, group.title));
      for (const param of group.params) fieldset.append(this.field(param));
      form.append(fieldset);
    }
    for (const m of materials) preset.add(new Option(m.name, m.name));
    preset.add(new Option('custom', 'custom'));
    preset.addEventListener('change', () => {
      const m = materials.find((x) => x.name === preset.value);
      if (m) this.apply(set(this.config, 'material', m));
    });
    this.show();
  }

  get value(): MorphConfig {
    return this.config;
  }

  /** Replaces every value (defaults, or a session read back). */
  reset(config: MorphConfig): void {
    this.config = config;
    for (const f of this.fields.values()) say(f.error, '');
    say(this.summary, '');
    this.show();
  }

  private field(param: Param): HTMLElement {
    const id = `param-${param.path.replace(/\./g, '-')}`;
    const error = h('span', { class: 'error', id: `${id}-error`, role: 'alert', hidden: '' });
    const tip = h('span', { class: 'help', id: `${id}-help` }, param.help);
    let input: HTMLInputElement | HTMLSelectElement;
    if (param.kind === 'choice') {
      input = h('select', { id, name: param.path });
      for (const [value, label] of param.choices) input.add(new Option(label, value));
    } else if (param.kind === 'flag') {
      input = h('input', { id, name: param.path, type: 'checkbox' });
    } else {
      input = h('input', {
        id,
        name: param.path,
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
      });
    }
    input.title = param.help;
    input.setAttribute('aria-describedby', `${id}-help ${id}-error`);
    input.addEventListener('change', () => this.edit(param, input, error));
    this.fields.set(param.path, { input, error, param });
    return h(
      'div',
      { class: `field field-${param.kind}` },
      h('label', { for: id, title: param.help }, param.label),
      input,
      tip,
      error,
    );
  }

  private edit(
    param: Param,
    input: HTMLInputElement | HTMLSelectElement,
    error: HTMLElement,
  ): void {
    let value: unknown;
    if (param.kind === 'number') {
      const read = parseNumber(param, input.value);
      if ('error' in read) {
        say(error, read.error);
        return;
      }
      value = read.value;
    } else if (param.kind === 'flag') {
      value = (input as HTMLInputElement).checked;
    } else {
      value = input.value;
    }
    if (JSON.stringify(get(this.config, param.path)) === JSON.stringify(value)) {
      // The value in force typed again (as after undoing a refused edit): nothing changes.
      say(error, '');
      return;
    }
    let next = set(this.config, param.path, value);
    if (param.path.startsWith('material.')) next = set(next, 'material.name', 'custom');
    const problem = crossCheck(next, flatten(this.groups));
    if (problem) {
      say(error, problem);
      return;
    }
    say(error, '');
    this.apply(next);
  }

  private apply(next: MorphConfig): void {
    this.config = next;
    this.show();
    this.changed(next);
  }

  /** Shows the accepted values (this also undoes a refused edit once fixed elsewhere). */
  private show(): void {
    for (const { input, param } of this.fields.values()) {
      const v = get(this.config, param.path);
      if (param.kind === 'flag') {
        (input as HTMLInputElement).checked = v === true;
        if (param.needs) input.disabled = get(this.config, param.needs.path) !== param.needs.value;
      } else {
        input.value =
          v === null || v === undefined ? '' : typeof v === 'number' ? shown(v) : String(v);
      }
    }
    const name = this.config.material.name;
    this.preset.value = this.materials.some((m) => m.name === name) ? name : 'custom';
    const method = methodOf(this.config, this.defaults);
    for (const { button, id } of this.methods)
      button.setAttribute('aria-pressed', String(id === method?.id));
    this.methodHelp.textContent =
      method?.help ??
      'Custom: loads, rigid modes, settling, implicit loads and the rigid part as set below.';
  }
}
