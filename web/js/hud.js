// The HUD drawn over the main video: pitch ladder and horizon, heading tape, depth with vertical
// speed and its trace, mode, armed state, gain, link latency and recording. The figures it draws
// are also on the canvas's data-* attributes, so a test can compare them with GET /state.

import { prepareCanvas } from './canvas-util.js';
import { ageLabel, fixed } from './format.js';
import { TRACE_S } from './hud-model.js';

const INK = 'rgba(240,248,255,0.95)';
const SHADOW = 'rgba(0,0,0,0.85)';
const MARK = '#ffcc33';
const WARN = '#ffb74d';
const BAD = '#ef5350';

export class HudView {
  constructor(canvas, model) {
    this.canvas = canvas;
    this.model = model;
  }

  draw(status, extra) {
    const v = this.model.view(status, extra);
    this.publish(v);
    const prepared = prepareCanvas(this.canvas);
    if (prepared === null) return;
    const { ctx, w, h } = prepared;
    // A hard 1 px shadow keeps the HUD legible on bright water; a blurred one is an extra
    // costly pass for Chromium's software renderer, which the tablets and tests may use.
    ctx.shadowColor = SHADOW;
    ctx.shadowBlur = 0;
    ctx.shadowOffsetX = 1;
    ctx.shadowOffsetY = 1;
    ctx.lineCap = 'round';
    const scale = Math.max(0.7, Math.min(1.4, h / 540));
    if (Number.isFinite(v.roll) && Number.isFinite(v.pitch)) this.drawLadder(ctx, w, h, v.roll, v.pitch, scale);
    if (Number.isFinite(v.heading)) this.drawHeadingTape(ctx, w, v.heading, scale);
    this.drawDepth(ctx, w, h, v, scale);
    this.drawStatus(ctx, w, h, v, scale);
  }

  publish(v) {
    const d = this.canvas.dataset;
    const set = (k, text) => {
      if (d[k] !== text) d[k] = text;
    };
    set('depth', fixed(v.depth, 2));
    set('heading', fixed(v.heading, 1));
    set('roll', fixed(v.roll, 1));
    set('pitch', fixed(v.pitch, 1));
    set('vspeed', fixed(v.vspeed, 2));
    set('mode', v.mode ?? '');
    set('armed', v.armed === null ? '' : String(v.armed));
    set('gain', fixed(v.gain, 0));
    set('latencyMs', Number.isFinite(v.latencyMs) ? String(Math.round(v.latencyMs)) : '');
    set('recording', String(v.recording));
    set('tMonoNs', v.tMonoNs === null ? '' : String(v.tMonoNs));
  }

  // Transparent ladder, as in an aircraft HUD: the video stays visible through it.
  drawLadder(ctx, w, h, rollDeg, pitchDeg, s) {
    const cx = w / 2;
    const cy = h / 2;
    const k = (h * 0.5) / 40; // 40 degrees of pitch over half the height
    ctx.save();
    ctx.translate(cx, cy);
    ctx.rotate((-rollDeg * Math.PI) / 180);
    ctx.strokeStyle = INK;
    ctx.fillStyle = INK;
    ctx.font = `${Math.round(11 * s)}px system-ui, sans-serif`;
    ctx.textBaseline = 'middle';
    const offset = pitchDeg * k;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(-w * 0.28, offset);
    ctx.lineTo(-w * 0.06, offset);
    ctx.moveTo(w * 0.06, offset);
    ctx.lineTo(w * 0.28, offset);
    ctx.stroke();
    ctx.lineWidth = 1;
    const first = Math.ceil((pitchDeg - 30) / 10) * 10;
    for (let p = first; p <= pitchDeg + 30; p += 10) {
      if (p === 0) continue;
      const y = offset - p * k;
      const half = w * 0.07;
      ctx.setLineDash(p < 0 ? [5, 4] : []);
      ctx.beginPath();
      ctx.moveTo(-half, y);
      ctx.lineTo(half, y);
      ctx.stroke();
      ctx.textAlign = 'left';
      ctx.fillText(String(p), half + 4, y);
    }
    ctx.setLineDash([]);
    ctx.restore();
    // The fixed vehicle symbol.
    ctx.strokeStyle = MARK;
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.moveTo(cx - 40 * s, cy);
    ctx.lineTo(cx - 12 * s, cy);
    ctx.lineTo(cx - 6 * s, cy + 6 * s);
    ctx.moveTo(cx + 40 * s, cy);
    ctx.lineTo(cx + 12 * s, cy);
    ctx.lineTo(cx + 6 * s, cy + 6 * s);
    ctx.stroke();
  }

  drawHeadingTape(ctx, w, heading, s) {
    const tw = Math.min(w * 0.5, 520);
    const x0 = (w - tw) / 2;
    const y = 8;
    const th = 24 * s;
    const pxPerDeg = tw / 90;
    const names = { 0: 'N', 45: 'NE', 90: 'E', 135: 'SE', 180: 'S', 225: 'SW', 270: 'W', 315: 'NW' };
    ctx.save();
    ctx.beginPath();
    ctx.rect(x0, y, tw, th + 20 * s);
    ctx.clip();
    ctx.strokeStyle = INK;
    ctx.fillStyle = INK;
    ctx.lineWidth = 1.5;
    ctx.font = `${Math.round(11 * s)}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    const start = Math.floor((heading - 50) / 5) * 5;
    for (let d = start; d <= heading + 50; d += 5) {
      const px = x0 + tw / 2 + (d - heading) * pxPerDeg;
      const dn = ((d % 360) + 360) % 360;
      ctx.beginPath();
      ctx.moveTo(px, y + th);
      ctx.lineTo(px, y + th - (dn % 15 === 0 ? 9 : 5) * s);
      ctx.stroke();
      if (dn % 45 === 0) ctx.fillText(names[dn], px, y);
      else if (dn % 15 === 0) ctx.fillText(String(dn), px, y);
    }
    ctx.restore();
    const label = `${fixed(Math.round(heading) % 360, 0).padStart(3, '0')}\u00b0`;
    this.box(ctx, w / 2, y + th + 12 * s, label, s, MARK);
  }

  drawDepth(ctx, w, h, v, s) {
    const x = w - 14 * s;
    const y = h * 0.3;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'alphabetic';
    ctx.fillStyle = INK;
    ctx.font = `${Math.round(11 * s)}px system-ui, sans-serif`;
    ctx.fillText('DEPTH', x, y);
    ctx.font = `600 ${Math.round(26 * s)}px ui-monospace, 'DejaVu Sans Mono', monospace`;
    ctx.fillText(`${fixed(v.depth, 2)} m`, x, y + 28 * s);
    const vs = v.vspeed;
    ctx.font = `${Math.round(13 * s)}px ui-monospace, 'DejaVu Sans Mono', monospace`;
    // Depth grows downwards: a positive rate is descending.
    const arrow = !Number.isFinite(vs) || Math.abs(vs) < 0.01 ? '\u2192' : vs > 0 ? '\u2193' : '\u2191';
    ctx.fillText(`${arrow} ${fixed(Number.isFinite(vs) ? Math.abs(vs) : NaN, 2)} m/s`, x, y + 48 * s);
    this.drawTrace(ctx, x - 120 * s, y + 58 * s, 120 * s, 60 * s);
  }

  // The last TRACE_S seconds, deeper lower, scaled to the range seen (at least a metre).
  drawTrace(ctx, x, y, w, h) {
    const tr = this.model.trace;
    ctx.save();
    ctx.shadowColor = 'transparent';
    ctx.fillStyle = 'rgba(0,0,0,0.35)';
    ctx.fillRect(x, y, w, h);
    if (tr.length >= 2) {
      let lo = Infinity;
      let hi = -Infinity;
      for (const p of tr) {
        lo = Math.min(lo, p.d);
        hi = Math.max(hi, p.d);
      }
      const mid = (lo + hi) / 2;
      const span = Math.max(1, hi - lo) * 1.1;
      const t1 = tr.at(-1).t;
      ctx.strokeStyle = '#4fc3f7';
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      tr.forEach((p, i) => {
        const px = x + w - ((t1 - p.t) / TRACE_S) * w;
        const py = y + h / 2 + ((p.d - mid) / span) * h;
        if (i === 0) ctx.moveTo(px, py);
        else ctx.lineTo(px, py);
      });
      ctx.stroke();
    }
    ctx.restore();
  }

  drawStatus(ctx, w, h, v, s) {
    const x = 12 * s;
    let y = 20 * s;
    const line = (text, colour = INK, size = 14) => {
      ctx.font = `600 ${Math.round(size * s)}px system-ui, sans-serif`;
      ctx.fillStyle = colour;
      ctx.fillText(text, x, y);
      y += (size + 6) * s;
    };
    ctx.textAlign = 'left';
    ctx.textBaseline = 'alphabetic';
    const armed = v.armed === null ? 'armed ?' : v.armed ? 'ARMED' : 'DISARMED';
    line(armed, v.armed ? WARN : INK, 16);
    line(v.mode ?? 'mode ?');
    line(`gain ${fixed(v.gain, 0)}%`);
    const lat = v.latencyMs;
    line(`link ${ageLabel(lat)}`, !Number.isFinite(lat) || lat >= 1000 ? BAD : lat >= 250 ? WARN : INK);
    if (Number.isFinite(v.videoLatencyMs)) line(`video ${ageLabel(v.videoLatencyMs)}`);
    if (v.recording) {
      ctx.fillStyle = BAD;
      ctx.beginPath();
      ctx.arc(x + 6 * s, y - 5 * s, 6 * s, 0, 2 * Math.PI);
      ctx.fill();
      ctx.font = `700 ${Math.round(14 * s)}px system-ui, sans-serif`;
      ctx.fillText('REC', x + 16 * s, y);
    }
  }

  box(ctx, cx, cy, text, s, colour) {
    ctx.font = `700 ${Math.round(14 * s)}px ui-monospace, 'DejaVu Sans Mono', monospace`;
    const tw = ctx.measureText(text).width + 10 * s;
    ctx.save();
    ctx.shadowColor = 'transparent';
    ctx.fillStyle = 'rgba(0,0,0,0.55)';
    ctx.fillRect(cx - tw / 2, cy - 9 * s, tw, 18 * s);
    ctx.restore();
    ctx.fillStyle = colour;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, cx, cy);
  }
}
