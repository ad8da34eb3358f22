// The panel system: named panels in the dock beside the video that open and close, remembered
// per browser in localStorage, so any module can add its own panel without touching the layout.
// The dock shows as many open panels as fit at a usable size; the others wait in its tray as
// buttons, so the video keeps its size however many are open (DockPlan).

import { DockPlan, dockCapacity } from './dock-plan.js';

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
    this.panels = new Map(); // id -> {el, box, defaultOpen, title}
    this.plan = new DockPlan();
    const doc = dock.ownerDocument;
    this.tray = doc.createElement('div');
    this.tray.className = 'dock-tray';
    this.tray.id = 'dock-tray';
    this.tray.setAttribute('aria-label', 'more open panels');
    dock.append(this.tray);
    doc.defaultView?.addEventListener('resize', () => this.relayout());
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

    this.panels.set(id, { el: section, box, defaultOpen, title });
    this.apply(id, this.state.isOpen(id, defaultOpen));
    return section;
  }

  /** Open (shown in full or waiting in the tray). */
  isOpen(id) {
    return this.panels.has(id) && this.plan.order.includes(id);
  }

  /** Shown in full in the dock. */
  isShown(id) {
    const p = this.panels.get(id);
    return p !== undefined && !p.el.hidden;
  }

  /** Brings an open panel from the tray into the dock (the least recently used one leaves). */
  bringForward(id) {
    if (!this.isOpen(id)) return;
    this.plan.bringForward(id);
    this.relayout();
  }

  set(id, open) {
    if (!this.panels.has(id)) return;
    this.state.set(id, open);
    this.apply(id, open);
  }

  // The tool bar's button: opens a closed panel, brings one from the tray, closes a shown one.
  toggle(id) {
    if (this.isOpen(id) && !this.isShown(id)) {
      this.bringForward(id);
    } else {
      this.set(id, !this.isOpen(id));
    }
  }

  apply(id, open) {
    const p = this.panels.get(id);
    p.box.checked = open;
    if (open) {
      this.plan.bringForward(id);
    } else {
      this.plan.close(id);
    }
    this.relayout();
  }

  // Which open panels the dock has room for, from its size now; the rest go to the tray.
  relayout() {
    const dock = this.dock;
    const open = this.plan.order.length;
    dock.dataset.open = String(open);
    dock.hidden = open === 0;
    const view = dock.ownerDocument.defaultView;
    const columns = Number(view?.getComputedStyle(dock).getPropertyValue('--dock-columns')) || 1;
    // Hidden (the H shortcut, or nothing open before): the window's height is the best guess.
    const height = dock.clientHeight > 0 ? dock.clientHeight : (view?.innerHeight ?? 768) - 60;
    const { shown, tray } = this.plan.split([...this.panels.keys()], dockCapacity({ height, columns }));
    const forward = new Set(shown);
    for (const [id, p] of this.panels) {
      const hide = !forward.has(id);
      if (p.el.hidden !== hide) p.el.hidden = hide;
      p.el.dataset.tray = String(tray.includes(id));
    }
    dock.dataset.shown = String(shown.length);
    const cols = Math.min(columns, Math.max(1, shown.length));
    const rows = Math.max(1, Math.ceil(shown.length / cols));
    dock.style.gridTemplateRows = `repeat(${rows}, minmax(0, 1fr))${tray.length > 0 ? ' auto' : ''}`;
    this.tray.hidden = tray.length === 0;
    const chips = tray.map((id) => {
      const b = dock.ownerDocument.createElement('button');
      b.type = 'button';
      b.className = 'small tray-chip';
      b.dataset.panel = id;
      b.textContent = this.panels.get(id).title;
      b.title = `show ${this.panels.get(id).title} in the dock`;
      b.addEventListener('click', () => this.bringForward(id));
      return b;
    });
    this.tray.replaceChildren(...chips);
  }
}
