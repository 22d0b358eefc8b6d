/**
 * Tabs after the WAI-ARIA Authoring Practices' tabs pattern: one panel shown at a time, the
 * selected tab in the page's tab order and the others reached by the arrow keys, Home and End.
 */

export class Tabs {
  private readonly tabs: HTMLButtonElement[];

  constructor(
    list: HTMLElement,
    private readonly shown: (id: string) => void = () => undefined,
  ) {
    this.tabs = [...list.querySelectorAll<HTMLButtonElement>('[role="tab"]')];
    for (const tab of this.tabs) {
      tab.addEventListener('click', () => this.show(tab.id));
      tab.addEventListener('keydown', (e) => this.key(e, tab));
    }
    const first = this.tabs[0];
    if (first) this.show(first.id);
  }

  /** The selected tab's id. */
  get selected(): string {
    return this.tabs.find((t) => t.getAttribute('aria-selected') === 'true')?.id ?? '';
  }

  /** Selects the tab of id `id` and shows its panel. */
  show(id: string): void {
    for (const tab of this.tabs) {
      const on = tab.id === id;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
      const panel = document.getElementById(tab.getAttribute('aria-controls') ?? '');
      if (panel) panel.hidden = !on;
    }
    this.shown(id);
  }

  private key(e: KeyboardEvent, tab: HTMLButtonElement): void {
    const at = this.tabs.indexOf(tab);
    const n = this.tabs.length;
    const to =
      e.key === 'ArrowRight'
        ? (at + 1) % n
        : e.key === 'ArrowLeft'
          ? (at + n - 1) % n
          : e.key === 'Home'
            ? 0
            : e.key === 'End'
              ? n - 1
              : -1;
    const next = this.tabs[to];
    if (!next) return;
    e.preventDefault();
    this.show(next.id);
    next.focus();
  }
}
