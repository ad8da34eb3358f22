// The photosphere in the console: the tool on the video opens its panel, where the pilot
// starts a sweep (rate and step) or aborts it; every console sees the sweep's and the stitch's
// progress (in the panel and as a strip over the video) and the past photospheres
// (GET /api/v1/photospheres), each opened in the viewer. The server does the work
// (server/photosphere); this only asks and shows.
import { photosphereStatus } from './photosphere-status.js';
import { PhotosphereViewer } from './photosphere-viewer.js';

export class PhotospherePanel {
  /** client: ConsoleClient; canCommand(): whether this console is the pilot's seat. */
  constructor(doc, client, { canCommand, strip, observer = false }) {
    this.doc = doc;
    this.client = client;
    this.canCommand = canCommand;
    this.strip = strip;
    this.viewer = new PhotosphereViewer(doc);
    this.el = doc.createElement('div');
    this.el.className = 'sphere-panel';
    this.el.innerHTML = `
      <div class="sphere-controls pilot-only">
        <label>rate <select class="sphere-rate" aria-label="turn rate">
          <option value="5" selected>5°/s</option><option value="10">10°/s</option><option value="20">20°/s</option>
        </select></label>
        <label>frame every <select class="sphere-step" aria-label="frame step">
          <option value="10" selected>10°</option><option value="15">15°</option><option value="20">20°</option>
        </select></label>
        <button type="button" class="sphere-start">◎ Start sweep</button>
        <button type="button" class="sphere-abort" disabled>■ Abort</button>
      </div>
      <p class="sphere-note">The vehicle holds its position (station keeping) and turns once on the spot;
        moving the sticks ends the sweep.</p>
      <div class="sphere-status" aria-live="polite">no sweep yet</div>
      <progress class="sphere-progress" max="1" value="0"></progress>
      <button type="button" class="sphere-latest" hidden>◎ View the new photosphere</button>
      <h3>Photospheres</h3>
      <ul class="sphere-list"><li class="empty">none yet</li></ul>`;
    if (observer) this.el.querySelector('.sphere-controls')?.remove();
    this.startBtn = this.el.querySelector('.sphere-start');
    this.abortBtn = this.el.querySelector('.sphere-abort');
    this.startBtn?.addEventListener('click', () => this.start());
    this.abortBtn?.addEventListener('click', () => this.abort());
    this.latest = this.el.querySelector('.sphere-latest');
    this.latest.addEventListener('click', () => {
      if (this.last?.state === 'done') this.viewer.open(this.last.photosphere);
    });
    this.last = null;
    client.addEventListener('photosphere', (e) => this.show(e.detail));
    client.addEventListener('welcome', () => {
      this.refresh();
      fetch('/api/v1/photosphere', { cache: 'no-store' })
        .then((r) => (r.ok ? r.json() : null))
        .then((m) => m && this.show(m))
        .catch(() => {});
    });
  }

  start() {
    const rate = Number(this.el.querySelector('.sphere-rate').value);
    const step = Number(this.el.querySelector('.sphere-step').value);
    this.startBtn.disabled = true;
    this.setStatus('photosphere: asking for the sweep…');
    this.client.command('start_photosphere', { camera: 'front', rate_deg_s: rate, step_deg: step })
      .catch((e) => {
        this.setStatus(`photosphere refused: ${e.message}`, 'bad');
        this.render();
      });
  }

  abort() {
    this.client.command('abort_photosphere').catch((e) => this.setStatus(`abort refused: ${e.message}`, 'bad'));
  }

  show(msg) {
    this.last = msg;
    const s = photosphereStatus(msg);
    this.el.dataset.state = msg.state;
    if (s !== null) {
      this.setStatus(s.text, msg.state === 'failed' || msg.state === 'aborted' ? 'bad' : s.done ? 'ok' : '');
      this.el.querySelector('.sphere-progress').value = s.fraction;
    }
    if (this.strip) {
      this.strip.hidden = s === null || !s.busy;
      if (s !== null && s.busy) {
        this.strip.querySelector('.sphere-strip-text').textContent = s.text;
        this.strip.querySelector('progress').value = s.fraction;
      }
    }
    this.latest.hidden = msg.state !== 'done' || !msg.photosphere?.url;
    if (msg.state === 'done') this.refresh();
    this.render();
  }

  setStatus(text, level = '') {
    const st = this.el.querySelector('.sphere-status');
    st.textContent = text;
    st.dataset.level = level;
  }

  render() {
    const busy = this.last !== null && ['starting', 'sweeping', 'stitching'].includes(this.last.state);
    const can = this.canCommand();
    if (this.startBtn) this.startBtn.disabled = !can || busy;
    if (this.abortBtn) this.abortBtn.disabled = !can || this.last?.state !== 'sweeping';
  }

  async refresh() {
    try {
      const r = await fetch('/api/v1/photospheres', { cache: 'no-store' });
      if (!r.ok) return;
      this.list((await r.json()).photospheres ?? []);
    } catch {
      // The list comes back with the next welcome.
    }
  }

  list(spheres) {
    const ul = this.el.querySelector('.sphere-list');
    ul.replaceChildren();
    if (spheres.length === 0) {
      const li = this.doc.createElement('li');
      li.className = 'empty';
      li.textContent = 'none yet';
      ul.append(li);
      return;
    }
    for (const p of spheres) {
      const li = this.doc.createElement('li');
      const b = this.doc.createElement('button');
      b.type = 'button';
      b.className = 'sphere-open';
      b.dataset.id = p.id;
      b.textContent = `◎ ${p.id}`;
      b.addEventListener('click', () => this.viewer.open(p));
      const info = this.doc.createElement('span');
      info.className = 'sphere-info';
      info.textContent = `${p.camera ?? ''} · ${p.placed ?? '?'}/${p.frames ?? '?'} frames${p.loop_closed ? ' · loop closed' : ''}`;
      li.append(b, info);
      ul.append(li);
    }
  }
}
