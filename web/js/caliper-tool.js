// The caliper on the video: the measure tool freezes the main view on the frame it shows (the
// server keeps the last seconds of raw frames, GET /video/<camera>/frame.jpg?seq=N), the
// operator clicks a reference's two ends and types its length, then clicks pairs of points;
// the server measures each pair on that very frame (POST /api/v1/measure with frame_seq) and
// the length with its +/- sigma is drawn on the frozen picture. Esc or "live" returns to the
// video; "save" downloads the frozen frame with the measurements drawn as a JPEG. Works for
// pilot and observer (measuring moves nothing). Steps in caliper-session.js.
import { CaliperSession, errorText, measuredName, toPicture } from './caliper-session.js';

const COLOURS = { reference: '#ffd54f', target: '#4dd0e1', measuring: '#b0bec5', failed: '#ef5350', pending: '#4dd0e1' };

export class CaliperTool {
  /** view: the main VideoView (its el, camera and seq); say(text, level) for notes elsewhere. */
  constructor(doc, view, { say = () => {}, fetchImpl = (...a) => fetch(...a) } = {}) {
    this.doc = doc;
    this.view = view;
    this.say = say;
    this.fetch = fetchImpl;
    this.session = null;
    this.button = null;
    this.objectUrl = null;
    this.el = doc.createElement('div');
    this.el.className = 'caliper';
    this.el.hidden = true;
    this.el.innerHTML = `
      <div class="caliper-picture">
        <img class="caliper-frame" alt="the frozen frame being measured">
        <canvas class="caliper-marks" aria-hidden="true"></canvas>
      </div>
      <div class="caliper-bar">
        <span class="caliper-frame-label"></span>
        <span class="caliper-step" aria-live="polite"></span>
        <form class="caliper-length" hidden>
          <label>reference length <input class="caliper-length-input" inputmode="decimal" autocomplete="off" placeholder="0.50 m" size="7"></label>
          <button type="submit">set</button>
        </form>
        <span class="caliper-actions">
          <button type="button" class="caliper-new-ref" title="forget the reference and its results, click a new one">new reference</button>
          <button type="button" class="caliper-clear" title="forget the results, keep the reference">clear</button>
          <button type="button" class="caliper-save" title="save the frozen frame with the measurements drawn on it as a JPEG">▣ save</button>
          <button type="button" class="caliper-live" title="back to the live video (Esc)">▶ live</button>
        </span>
      </div>
      <div class="caliper-error" role="alert" hidden></div>
      <ol class="caliper-results" aria-label="measurements"></ol>`;
    this.img = this.el.querySelector('.caliper-frame');
    this.canvas = this.el.querySelector('.caliper-marks');
    this.stepEl = this.el.querySelector('.caliper-step');
    this.frameLabel = this.el.querySelector('.caliper-frame-label');
    this.lengthForm = this.el.querySelector('.caliper-length');
    this.lengthInput = this.el.querySelector('.caliper-length-input');
    this.errorEl = this.el.querySelector('.caliper-error');
    this.resultsEl = this.el.querySelector('.caliper-results');
    view.el.append(this.el);

    this.canvas.addEventListener('click', (e) => this.onClick(e));
    this.lengthForm.addEventListener('submit', (e) => {
      e.preventDefault();
      this.onLength();
    });
    this.el.querySelector('.caliper-live').addEventListener('click', () => this.close());
    this.el.querySelector('.caliper-save').addEventListener('click', () => this.save());
    this.el.querySelector('.caliper-clear').addEventListener('click', () => {
      this.session?.clearTargets();
      this.render();
    });
    this.el.querySelector('.caliper-new-ref').addEventListener('click', () => {
      this.session?.newReference();
      this.showError(null);
      this.render();
    });
    // Esc leaves the caliper. Caught before the pilot's keyboard (keyboard.js, where Esc
    // disarms) and kept from it: leaving the caliper must not disarm; a second Esc does.
    doc.defaultView.addEventListener('keydown', (e) => {
      if (e.key !== 'Escape' || !this.active) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      this.close();
    }, { capture: true });
  }

  get active() {
    return this.session !== null || this.el.dataset.state === 'freezing';
  }

  /** The tool bar's button: pressed while the picture is frozen. */
  attach(button) {
    this.button = button;
    button.setAttribute('aria-pressed', 'false');
  }

  toggle() {
    if (this.active) this.close();
    else this.open();
  }

  /** Freezes the main view on the frame it shows (the newest kept one when that is gone). */
  async open() {
    const camera = this.view.camera;
    if (!camera) {
      this.say('measure: no camera on the main view', 'bad');
      return;
    }
    this.el.hidden = false;
    this.el.dataset.state = 'freezing';
    this.el.dataset.camera = camera.id;
    this.button?.setAttribute('aria-pressed', 'true');
    this.view.el.parentElement?.classList.add('measuring');
    this.showError(null);
    this.stepEl.textContent = 'freezing the picture…';
    const shown = this.view.seq;
    let res = shown > 0 ? await this.get(`/video/${encodeURIComponent(camera.id)}/frame.jpg?seq=${shown}`) : null;
    let note = null;
    if (res !== null && !res.ok && res.status !== 410 && res.status !== 404) {
      this.fail(errorText(res.status, await res.json().catch(() => null)));
      return;
    }
    if (res === null || !res.ok) {
      // The frame shown is no longer kept (or its seq is unknown, as on WebRTC without
      // detections): the newest kept frame, said so.
      note = shown > 0 ? `frame ${shown} is no longer kept; froze the newest` : 'froze the newest frame';
      res = await this.get(`/video/${encodeURIComponent(camera.id)}/frame.jpg`);
      if (res === null || !res.ok) {
        this.fail(res === null ? 'the server cannot be reached' : errorText(res.status, await res.json().catch(() => null)));
        return;
      }
    }
    if (this.el.dataset.state !== 'freezing') return; // closed meanwhile
    const seq = Number(res.headers.get('x-frame-seq'));
    const blob = await res.blob();
    if (this.objectUrl) URL.revokeObjectURL(this.objectUrl);
    this.objectUrl = URL.createObjectURL(blob);
    this.img.src = this.objectUrl;
    try {
      await this.img.decode();
    } catch {
      this.fail('the frozen frame could not be decoded');
      return;
    }
    if (this.el.dataset.state !== 'freezing') return;
    const width = this.img.naturalWidth;
    const height = this.img.naturalHeight;
    this.canvas.width = width;
    this.canvas.height = height;
    this.session = new CaliperSession({
      camera: camera.id,
      seq,
      width,
      height,
      captureUs: Number(res.headers.get('x-capture-time-us')),
    });
    this.el.dataset.seq = String(seq);
    this.el.dataset.state = 'reference';
    this.frameLabel.textContent = `${camera.id} frame ${seq} (frozen)`;
    if (note) this.showError(note, 'note');
    this.render();
  }

  /** The frozen frame with what is drawn on it, downloaded as a JPEG named after its frame. */
  save() {
    const s = this.session;
    if (s === null) return;
    const c = this.doc.createElement('canvas');
    c.width = s.frame.width;
    c.height = s.frame.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(this.img, 0, 0, c.width, c.height);
    ctx.drawImage(this.canvas, 0, 0, c.width, c.height);
    const name = measuredName(s.frame.camera, s.frame.seq, new Date());
    c.toBlob((blob) => {
      if (blob === null) {
        this.showError('the browser could not encode the JPEG');
        return;
      }
      const a = this.doc.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = name;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
      this.el.dataset.saved = name;
      this.say(`measurements saved as ${name}`, 'ok');
    }, 'image/jpeg', 0.92);
  }

  async get(url) {
    try {
      return await this.fetch(url, { cache: 'no-store' });
    } catch {
      return null;
    }
  }

  fail(message) {
    this.el.dataset.state = 'failed';
    this.stepEl.textContent = 'cannot freeze the picture';
    this.showError(message);
  }

  close() {
    this.session = null;
    this.el.hidden = true;
    this.el.dataset.state = 'live';
    delete this.el.dataset.seq;
    this.resultsEl.replaceChildren();
    this.button?.setAttribute('aria-pressed', 'false');
    this.view.el.parentElement?.classList.remove('measuring');
    if (this.objectUrl) URL.revokeObjectURL(this.objectUrl);
    this.objectUrl = null;
    this.img.removeAttribute('src');
  }

  showError(text, level = 'bad') {
    this.errorEl.hidden = text === null;
    this.errorEl.textContent = text ?? '';
    this.errorEl.dataset.level = level;
  }

  onClick(e) {
    const s = this.session;
    if (s === null) return;
    const box = this.canvas.getBoundingClientRect();
    const p = toPicture(e.clientX, e.clientY, box, s.frame.width, s.frame.height);
    const r = s.click(p);
    if (r.error) this.showError(r.error);
    else this.showError(null);
    if (r.measure !== undefined) this.measure(r.measure);
    this.render();
    if (s.step === 'length') this.lengthInput.focus();
  }

  onLength() {
    const s = this.session;
    if (s === null) return;
    const r = s.setLength(this.lengthInput.value);
    if (r.error) {
      this.showError(r.error);
      return;
    }
    this.showError(null);
    this.lengthInput.blur();
    this.render();
  }

  async measure(index) {
    const s = this.session;
    let res = null;
    let body = null;
    try {
      res = await this.fetch('/api/v1/measure', {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify(s.request(index)),
      });
      body = await res.json().catch(() => null);
    } catch {
      res = null;
    }
    if (this.session !== s) return; // closed or started over meanwhile
    if (res !== null && res.ok && body !== null) {
      s.resolve(index, body);
    } else {
      const why = res === null ? 'the server cannot be reached' : errorText(res.status, body);
      s.reject(index, why);
      this.showError(`measurement ${index + 1}: ${why}`);
    }
    this.render();
  }

  render() {
    const s = this.session;
    if (s === null) return;
    this.el.dataset.state = s.step;
    this.stepEl.textContent = s.prompt();
    this.lengthForm.hidden = s.step !== 'length';
    this.el.dataset.results = String(s.results.filter((r) => r.state === 'done').length);
    this.draw(s.marks());
    this.resultsEl.replaceChildren(...s.results.map((r, i) => {
      const li = this.doc.createElement('li');
      li.dataset.state = r.state;
      const t = r.answer?.targets?.[0];
      if (t) {
        li.dataset.lengthM = String(t.length_m);
        li.dataset.sigmaM = String(t.sigma_m);
        li.dataset.frameSeq = String(r.answer.frame_seq);
      }
      li.textContent = s.marks().find((m) => m.index === i)?.label ?? '';
      if (r.error) li.title = r.error;
      return li;
    }));
  }

  draw(marks) {
    const c = this.canvas;
    const ctx = c.getContext('2d');
    ctx.clearRect(0, 0, c.width, c.height);
    const u = Math.max(1, c.width / 640); // line and text sizes follow the picture
    ctx.lineWidth = 1.5 * u;
    ctx.font = `${Math.round(13 * u)}px system-ui, sans-serif`;
    ctx.textBaseline = 'bottom';
    for (const m of marks) {
      const colour = COLOURS[m.kind] ?? COLOURS.target;
      ctx.strokeStyle = colour;
      ctx.fillStyle = colour;
      for (const [x, y] of m.points) {
        ctx.beginPath();
        ctx.moveTo(x - 5 * u, y);
        ctx.lineTo(x + 5 * u, y);
        ctx.moveTo(x, y - 5 * u);
        ctx.lineTo(x, y + 5 * u);
        ctx.stroke();
      }
      if (m.points.length === 2) {
        const [[x0, y0], [x1, y1]] = m.points;
        ctx.setLineDash(m.kind === 'measuring' || m.kind === 'failed' ? [4 * u, 3 * u] : []);
        ctx.beginPath();
        ctx.moveTo(x0, y0);
        ctx.lineTo(x1, y1);
        ctx.stroke();
        ctx.setLineDash([]);
        if (m.label) {
          // The reference's label under its line, the targets' above theirs, so a target
          // measured along the reference does not hide it.
          const tx = (x0 + x1) / 2 + 6 * u;
          const ty = (y0 + y1) / 2 + (m.kind === 'reference' ? 20 : -4) * u;
          const w = ctx.measureText(m.label).width;
          ctx.fillStyle = 'rgba(0, 0, 0, 0.65)';
          ctx.fillRect(tx - 3 * u, ty - 16 * u, w + 6 * u, 18 * u);
          ctx.fillStyle = colour;
          ctx.fillText(m.label, tx, ty);
        }
      }
    }
  }
}
