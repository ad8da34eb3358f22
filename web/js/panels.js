// The panel system: named panels in the dock beside the video that open and close, remembered
// per browser in localStorage, so any module can add its own panel without touching the layout.

export const PANELS_KEY = 'scorpion.console.panels';

/** Which panels are open: the defaults, overridden by what this browser remembered. */
export class PanelState {
  constructor(storage = null) {
    this.storage = storage;
    this.saved = {};
    try {
      const parsed = JSON.parse(storage?.getItem(PANELS_KEY) ?? '{}');
      if (parsed && typeof parsed === 'object' && !Array.isArray(parsed)) {
        for (const [id, open] of Object.entries(parsed)) if (typeof open === 'boolean') this.saved[id] = open;
      }
    } catch {
      // A damaged entry: the defaults.
    }
  }

  isOpen(id, defaultOpen) {
    return this.saved[id] ?? defaultOpen;
  }

  set(id, open) {
    this.saved[id] = open;
    try {
      this.storage?.setItem(PANELS_KEY, JSON.stringify(this.saved));
    } catch {
      // Not remembered: the choice holds for this page only.
    }
  }
}

export class PanelSystem {
  /**
   * @param {HTMLElement} dock where the panels live (a column beside the video)
   * @param {HTMLElement} menu where each panel's open/close switch goes
   * @param {PanelState} state
   */
  constructor(dock, menu, state) {
    this.dock = dock;
    this.menu = menu;
    this.state = state;
    this.panels = new Map(); // id -> {el, box, defaultOpen}
  }

  /**
   * Adds a panel: `element` is moved into a dock section with a title bar and a close button.
   * Returns the section (id `panel-<id>`, data-panel=<id>).
   */
  add({ id, title, element = null, defaultOpen = false }) {
    if (this.panels.has(id)) throw new Error(`panel "${id}" is added twice: give the second one another id`);
    const doc = this.dock.ownerDocument;
    let section = doc.getElementById(`panel-${id}`);
    if (section === null) {
      section = doc.createElement('section');
      section.id = `panel-${id}`;
      section.className = 'panel dock-panel';
      const head = doc.createElement('h2');
      head.textContent = title;
      section.append(head);
      if (element !== null) section.append(element);
      this.dock.append(section);
    }
    section.dataset.panel = id;
    const close = doc.createElement('button');
    close.type = 'button';
    close.className = 'small panel-close';
    close.textContent = '\u00d7';
    close.title = `close ${title}`;
    close.setAttribute('aria-label', `close ${title}`);
    close.addEventListener('click', () => this.set(id, false));
    section.querySelector('h2')?.append(close);

    const label = doc.createElement('label');
    label.className = 'panel-switch';
    const box = doc.createElement('input');
    box.type = 'checkbox';
    box.dataset.panel = id;
    box.addEventListener('change', () => this.set(id, box.checked));
    label.append(box, ` ${title}`);
    this.menu.append(label);

    this.panels.set(id, { el: section, box, defaultOpen });
    this.apply(id, this.state.isOpen(id, defaultOpen));
    return section;
  }

  isOpen(id) {
    const p = this.panels.get(id);
    return p !== undefined && !p.el.hidden;
  }

  set(id, open) {
    if (!this.panels.has(id)) return;
    this.state.set(id, open);
    this.apply(id, open);
  }

  toggle(id) {
    this.set(id, !this.isOpen(id));
  }

  apply(id, open) {
    const p = this.panels.get(id);
    p.el.hidden = !open;
    p.box.checked = open;
    const anyOpen = [...this.panels.values()].some((q) => !q.el.hidden);
    this.dock.dataset.open = String([...this.panels.entries()].filter(([, q]) => !q.el.hidden).length);
    this.dock.hidden = !anyOpen;
  }
}
