// The instructor's panel (shown only when scorpiond runs its simulator): every fault of
// GET /api/v1/sim/faults with its parameters, Inject and Clear, and what is in force now.
// Injections go over /ws (set_fault / clear_fault), so they need the pilot's seat or an admin.

export function faultRows(status) {
  return Array.isArray(status?.faults) ? status.faults : [];
}

export class InstructorPanel {
  constructor(doc, client, fetchJson, cameras = () => []) {
    this.doc = doc;
    this.client = client;
    this.fetchJson = fetchJson;
    this.cameras = cameras;
    this.el = doc.createElement('div');
    this.el.className = 'panel-body instructor';
    this.note = doc.createElement('p');
    this.note.className = 'instructor-note';
    this.table = doc.createElement('table');
    this.table.className = 'faults';
    this.el.append(this.note, this.table);
    this.status = null;
  }

  /** Loads the catalogue; resolves with false when this server has no simulator. */
  async load() {
    try {
      this.status = await this.fetchJson('/api/v1/sim/faults');
    } catch {
      return false;
    }
    if (this.status?.available !== true) return false;
    this.render();
    return true;
  }

  async refresh() {
    // Answers can overtake each other: only the newest request's answer is shown.
    const n = (this.fetches = (this.fetches ?? 0) + 1);
    try {
      const status = await this.fetchJson('/api/v1/sim/faults');
      if (n !== this.fetches) return;
      this.status = status;
      this.render();
    } catch {
      // The next injection or the next connect tries again.
    }
  }

  say(text, level = 'info') {
    this.note.textContent = text;
    this.note.dataset.level = level;
  }

  render() {
    const doc = this.doc;
    const rows = faultRows(this.status).map((f) => {
      const tr = doc.createElement('tr');
      tr.dataset.fault = f.name;
      tr.classList.toggle('active', f.active === true);
      const name = doc.createElement('td');
      name.className = 'fault-name';
      name.textContent = f.name.replace(/_/g, ' ');
      name.title = f.description;
      const params = doc.createElement('td');
      const inputs = {};
      for (const p of f.params ?? []) {
        const label = doc.createElement('label');
        const input = doc.createElement('input');
        input.type = 'number';
        input.min = String(p.min);
        input.max = String(p.max);
        input.step = p.integer ? '1' : 'any';
        input.value = String(f.values?.[p.name] ?? p.default);
        input.dataset.param = p.name;
        inputs[p.name] = input;
        label.append(`${p.name.replace(/_/g, ' ')} `, input, ` ${p.unit}`);
        params.append(label);
      }
      let camera = null;
      if (f.scope === 'camera') {
        camera = doc.createElement('select');
        for (const id of this.cameras()) {
          const o = doc.createElement('option');
          o.value = id;
          o.textContent = id;
          camera.append(o);
        }
        if (f.camera) camera.value = f.camera;
        params.append(camera);
      }
      const actions = doc.createElement('td');
      const inject = doc.createElement('button');
      inject.type = 'button';
      inject.className = 'small fault-inject';
      inject.textContent = f.active ? 'Update' : 'Inject';
      inject.addEventListener('click', () => {
        const values = {};
        for (const [k, input] of Object.entries(inputs)) values[k] = Number(input.value);
        const fields = { fault: f.name, params: values };
        if (camera !== null) fields.camera = camera.value;
        this.run(`inject ${f.name}`, this.client.command('set_fault', fields));
      });
      const clear = doc.createElement('button');
      clear.type = 'button';
      clear.className = 'small fault-clear';
      clear.textContent = 'Clear';
      clear.disabled = f.active !== true;
      clear.addEventListener('click', () => this.run(`clear ${f.name}`, this.client.command('clear_fault', { fault: f.name })));
      actions.append(inject, clear);
      tr.append(name, params, actions);
      return tr;
    });
    this.table.replaceChildren(...rows);
    const active = faultRows(this.status).filter((f) => f.active).map((f) => f.name);
    if (!this.note.dataset.level || this.note.dataset.level === 'info') {
      this.say(active.length === 0 ? 'no fault injected' : `in force: ${active.join(', ')}`);
    }
  }

  run(label, promise) {
    this.say(`${label}\u2026`);
    return promise
      .then(() => {
        this.say(`${label}: done`, 'info');
        return this.refresh();
      })
      .catch((err) => this.say(`${label}: ${err.message ?? err}`, 'bad'));
  }
}
