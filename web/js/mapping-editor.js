// The gamepad mapping editor panel: per protocol axis the pad axis, inversion, dead zone and
// expo, per protocol button the pad button; saved per controller id as soon as a field changes.

import { element } from './dom.js';
import { AXIS_NAMES, defaultMapping, validateMapping } from './gamepad-mapping.js';
import { BUTTON_NAMES } from './sticks.js';
import { fixed } from './format.js';

export class MappingEditor {
  /** root: the panel body; gamepad: the GamepadSource; store: its MappingStore. */
  constructor(root, gamepad, store) {
    this.root = root;
    this.gamepad = gamepad;
    this.store = store;
    this.padId = undefined;
    const doc = root.ownerDocument;
    this.doc = doc;
    this.title = element(doc, 'p', 'map-pad', 'no gamepad: press one of its buttons');
    this.title.id = 'map-pad';
    this.table = element(doc, 'table', 'map-table');
    this.table.id = 'map-axes';
    this.buttons = element(doc, 'details', 'map-buttons');
    this.status = element(doc, 'div', 'map-status');
    this.status.id = 'map-status';
    this.status.setAttribute('aria-live', 'polite');
    this.reset = element(doc, 'button', 'small', 'standard mapping');
    this.reset.id = 'map-reset';
    this.reset.type = 'button';
    this.reset.addEventListener('click', () => this.resetMapping());
    root.id = 'mapping-editor';
    root.append(this.title, this.table, this.buttons, this.reset, this.status);
  }

  /** Rebuilds the form when another pad is in use; refreshes the live values otherwise. */
  tick() {
    const id = this.gamepad.pad?.id ?? null;
    if (id !== this.padId) {
      this.padId = id;
      this.build();
    }
    if (id === null) return;
    const raw = this.gamepad.raw;
    const mapping = this.gamepad.mapping;
    for (const tr of this.table.querySelectorAll('tr.map-axis')) {
      const i = Number(tr.dataset.axis);
      const src = raw?.axes[mapping.axes[i].source];
      const text = fixed(src, 2);
      const cell = tr.querySelector('.map-value');
      if (cell.textContent !== text) cell.textContent = text;
    }
  }

  build() {
    const doc = this.doc;
    this.table.replaceChildren();
    this.buttons.replaceChildren();
    this.reset.hidden = this.padId === null;
    if (this.padId === null) {
      this.title.textContent = 'no gamepad: press one of its buttons';
      return;
    }
    const pad = this.gamepad.pad;
    this.title.textContent = `${pad.id}${pad.mapping === 'standard' ? '' : ' (not standard mapping: map it here)'}`;
    if (this.store.problem) this.say(this.store.problem, 'bad');
    const m = this.gamepad.mapping;
    const nAxes = Math.max(4, this.gamepad.raw?.axes.length ?? 4);
    const nButtons = Math.max(17, this.gamepad.raw?.buttons.length ?? 17);
    const head = doc.createElement('tr');
    for (const h of ['', 'pad axis', 'invert', 'dead zone', 'expo', 'raw']) head.append(element(doc, 'th', '', h));
    this.table.append(head);
    AXIS_NAMES.forEach((name, i) => {
      const a = m.axes[i];
      const tr = element(doc, 'tr', 'map-axis');
      tr.dataset.axis = String(i);
      tr.append(element(doc, 'th', '', name));
      const src = element(doc, 'select', 'map-source');
      for (let k = 0; k < nAxes; k++) src.append(new Option(`axis ${k}`, String(k)));
      src.value = String(a.source);
      const inv = element(doc, 'input', 'map-invert');
      inv.type = 'checkbox';
      inv.checked = a.invert;
      const dz = numberInput(doc, 'map-deadzone', a.deadzone, 0, 0.9);
      const ex = numberInput(doc, 'map-expo', a.expo, 0, 1);
      for (const c of [src, inv, dz, ex]) {
        c.setAttribute('aria-label', `${name} ${c.className.replace('map-', '')}`);
        const td = doc.createElement('td');
        td.append(c);
        tr.append(td);
      }
      tr.append(element(doc, 'td', 'map-value mono', '\u2014'));
      this.table.append(tr);
    });
    this.buttons.append(element(doc, 'summary', '', 'buttons'));
    const grid = element(doc, 'div', 'map-button-grid');
    m.buttons.forEach((source, i) => {
      const label = element(doc, 'label', 'map-button', `${BUTTON_NAMES[i] ?? `#${i}`} `);
      label.dataset.button = String(i);
      const sel = element(doc, 'select', 'map-bsource');
      sel.append(new Option('none', ''));
      for (let k = 0; k < nButtons; k++) sel.append(new Option(`button ${k}`, String(k)));
      sel.value = source === null ? '' : String(source);
      label.append(sel);
      grid.append(label);
    });
    this.buttons.append(grid);
    for (const c of this.root.querySelectorAll('select, input')) c.addEventListener('change', () => this.save());
  }

  read() {
    const axes = [...this.table.querySelectorAll('tr.map-axis')].map((tr) => ({
      source: Number(tr.querySelector('.map-source').value),
      invert: tr.querySelector('.map-invert').checked,
      deadzone: Number(tr.querySelector('.map-deadzone').value),
      expo: Number(tr.querySelector('.map-expo').value),
    }));
    const buttons = [...this.buttons.querySelectorAll('.map-bsource')].map((s) => (s.value === '' ? null : Number(s.value)));
    return { axes, buttons };
  }

  save() {
    let m;
    try {
      m = validateMapping(this.read());
    } catch (err) {
      this.say(`not saved: ${err.message}`, 'bad');
      return;
    }
    this.store.save(this.padId, m);
    this.gamepad.setMapping(m);
    this.say(`saved for ${this.padId}`, 'ok');
  }

  resetMapping() {
    this.store.reset(this.padId);
    this.gamepad.setMapping(defaultMapping());
    this.build();
    this.say('standard mapping restored', 'ok');
  }

  say(text, level) {
    this.status.textContent = text;
    this.status.dataset.level = level;
  }
}

function numberInput(doc, className, value, min, max) {
  const i = element(doc, 'input', className);
  i.type = 'number';
  i.step = '0.01';
  i.min = String(min);
  i.max = String(max);
  i.value = String(value);
  return i;
}
