// The caliper's steps on one frozen frame, without the DOM: two clicks on a reference, its
// length typed in, then pairs of clicks on targets, each measured by the server on that very
// frame (POST /api/v1/measure with frame_seq). Pure, so every step is tested in node.

/** "0.5", "0,5", "50 cm", "500mm", "0.5 m" -> {m}; anything else -> {error} saying what to type. */
export function parseLength(text) {
  const t = String(text ?? '').trim().toLowerCase().replace(',', '.');
  const m = /^(\d+(?:\.\d*)?|\.\d+)\s*(mm|cm|m)?$/.exec(t);
  if (!m) return { error: 'type the reference\'s length, e.g. 0.50 (metres), 50 cm or 500 mm' };
  const scale = { mm: 1e-3, cm: 1e-2, m: 1 }[m[2] ?? 'm'];
  const v = Number(m[1]) * scale;
  if (!(v >= 1e-3 && v <= 100)) return { error: 'the reference\'s length must be between 1 mm and 100 m' };
  return { m: v };
}

/** A length and its one-sigma uncertainty as a person reads them: cm under a metre. */
export function formatLength(m, sigma) {
  if (m < 1) {
    const s = sigma === undefined ? '' : ` ± ${(sigma * 100).toFixed(1)}`;
    return `${(m * 100).toFixed(1)}${s} cm`;
  }
  const s = sigma === undefined ? '' : ` ± ${sigma.toFixed(3)}`;
  return `${m.toFixed(3)}${s} m`;
}

/** A point on the shown picture (client coordinates, its box) in the frame's own pixels. */
export function toPicture(clientX, clientY, box, width, height) {
  const x = ((clientX - box.left) / box.width) * width;
  const y = ((clientY - box.top) / box.height) * height;
  return [Math.min(Math.max(x, 0), width - 1), Math.min(Math.max(y, 0), height - 1)];
}

/** File name for the frozen frame `seq` of `camera` with its measurements, saved at `date`. */
export function measuredName(camera, seq, date) {
  const stamp = date.toISOString().replace(/[:]/g, '-').replace(/\.\d+Z$/, 'Z');
  return `scorpion-${camera}-${seq}-measured-${stamp}.jpg`;
}

/** What a refused request says to the operator: the server's message, or the status. */
export function errorText(status, body) {
  const e = body?.error;
  if (e?.message) return e.message;
  return `the server answered ${status}`;
}

const MIN_REF_PX = 5; // the server's own floor (MeasureRequest::kMinReferencePx)

export class CaliperSession {
  /** frame: {camera, seq, width, height, captureUs} of the frozen picture. */
  constructor(frame) {
    this.frame = frame;
    this.refClicks = [];
    this.refLength = null;
    this.refMeasured = null; // the reference's refined ends from the first answer
    this.pending = null; // a target's first click
    this.results = []; // {clicks, state: 'measuring' | 'done' | 'failed', answer, error}
  }

  /** 'reference' (clicking its ends), 'length' (typing it), 'targets' (clicking pairs). */
  get step() {
    if (this.refClicks.length < 2) return 'reference';
    if (this.refLength === null) return 'length';
    return 'targets';
  }

  /** What the operator is asked to do now. */
  prompt() {
    switch (this.step) {
      case 'reference':
        return this.refClicks.length === 0
          ? 'click one end of a reference of known length'
          : 'click the reference\'s other end';
      case 'length':
        return 'type the reference\'s length';
      default:
        return this.pending === null
          ? 'click the first point of a length to measure'
          : 'click its second point';
    }
  }

  /**
   * A click at [x, y] in the frame's pixels. Returns {measure: index} when it completes a
   * target (then send request(index)), {error} when the click cannot be taken, else {}.
   */
  click(p) {
    switch (this.step) {
      case 'reference': {
        if (this.refClicks.length === 1 && Math.hypot(p[0] - this.refClicks[0][0], p[1] - this.refClicks[0][1]) < MIN_REF_PX) {
          return { error: `the reference's ends must be at least ${MIN_REF_PX} px apart: click its other end` };
        }
        this.refClicks.push(p);
        return {};
      }
      case 'length':
        return { error: 'type the reference\'s length first' };
      default:
        if (this.pending === null) {
          this.pending = p;
          return {};
        }
        this.results.push({ clicks: [this.pending, p], state: 'measuring', answer: null, error: null });
        this.pending = null;
        return { measure: this.results.length - 1 };
    }
  }

  /** The reference's length from what was typed; {error} when it is not a length. */
  setLength(text) {
    if (this.step !== 'length') return { error: 'click the reference\'s two ends first' };
    const r = parseLength(text);
    if (r.error) return r;
    this.refLength = r.m;
    return {};
  }

  /** The body of POST /api/v1/measure for result index, on the frozen frame. */
  request(index) {
    return {
      camera: this.frame.camera,
      frame_seq: this.frame.seq,
      ref: { points: this.refClicks, length_m: this.refLength },
      targets: [this.results[index].clicks],
    };
  }

  resolve(index, answer) {
    const r = this.results[index];
    if (!r) return;
    r.state = 'done';
    r.answer = answer;
    this.refMeasured ??= [answer.reference.a.refined, answer.reference.b.refined];
  }

  reject(index, message) {
    const r = this.results[index];
    if (!r) return;
    r.state = 'failed';
    r.error = message;
  }

  /** Forgets the targets (the reference stays). */
  clearTargets() {
    this.results = [];
    this.pending = null;
  }

  /** Starts over with a new reference (and no targets). */
  newReference() {
    this.refClicks = [];
    this.refLength = null;
    this.refMeasured = null;
    this.clearTargets();
  }

  /**
   * What to draw, in frame pixels: the reference (refined once measured) and each target (its
   * refined ends and label once measured, its clicks while measuring or after a failure).
   */
  marks() {
    const out = [];
    const ref = this.refMeasured ?? this.refClicks;
    if (ref.length > 0) {
      out.push({
        kind: 'reference',
        points: ref,
        label: this.refLength === null ? 'reference' : `ref ${formatLength(this.refLength)}`,
      });
    }
    this.results.forEach((r, i) => {
      const t = r.answer?.targets?.[0];
      out.push({
        kind: r.state === 'done' ? 'target' : r.state,
        index: i,
        points: t ? [t.a.refined, t.b.refined] : r.clicks,
        label: t ? `${i + 1}: ${formatLength(t.length_m, t.sigma_m)}` : r.state === 'failed' ? `${i + 1}: failed` : `${i + 1}: …`,
      });
    });
    if (this.pending !== null) out.push({ kind: 'pending', points: [this.pending], label: '' });
    return out;
  }
}
