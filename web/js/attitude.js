// Artificial horizon (roll, pitch) with a heading tape, drawn on a canvas.

import { prepareCanvas } from './canvas-util.js';
import { RAD_TO_DEG, wrapDeg360 } from './format.js';

const SKY = '#2f6d9e';
const GROUND = '#7a5230';
const INK = '#f2f2f2';
const MARK = '#ffcc33';

/** Pixels per degree of pitch for a horizon of the given radius (+-30 deg fill the face). */
export function pitchScale(radius) {
  return radius / 30;
}

export class AttitudeIndicator {
  constructor(canvas) {
    this.canvas = canvas;
    this.value = null; // {roll, pitch, yaw} in radians
  }

  set(roll, pitch, yaw) {
    this.value = { roll, pitch, yaw };
  }

  draw() {
    const prepared = prepareCanvas(this.canvas);
    if (prepared === null) return;
    const { ctx, w, h } = prepared;
    const tapeH = 28;
    const size = Math.min(w, h - tapeH - 6);
    const r = size / 2 - 4;
    const cx = w / 2;
    const cy = r + 4;
    if (this.value === null || r <= 10) {
      ctx.fillStyle = '#333';
      ctx.beginPath();
      ctx.arc(cx, cy, Math.max(r, 1), 0, 2 * Math.PI);
      ctx.fill();
      ctx.fillStyle = INK;
      ctx.font = '14px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.fillText('no attitude', cx, cy);
      return;
    }
    const rollDeg = this.value.roll * RAD_TO_DEG;
    const pitchDeg = this.value.pitch * RAD_TO_DEG;
    this.drawHorizon(ctx, cx, cy, r, rollDeg, pitchDeg);
    this.drawRollScale(ctx, cx, cy, r, rollDeg);
    this.drawHeadingTape(ctx, 4, cy + r + 8, w - 8, tapeH, wrapDeg360(this.value.yaw * RAD_TO_DEG));
  }

  drawHorizon(ctx, cx, cy, r, rollDeg, pitchDeg) {
    const k = pitchScale(r);
    ctx.save();
    ctx.beginPath();
    ctx.arc(cx, cy, r, 0, 2 * Math.PI);
    ctx.clip();
    ctx.translate(cx, cy);
    // The world turns the other way from the vehicle: roll right tilts the horizon left.
    ctx.rotate((-rollDeg * Math.PI) / 180);
    // Nose up moves the horizon down the face.
    const offset = pitchDeg * k;
    ctx.fillStyle = SKY;
    ctx.fillRect(-2 * r, -4 * r + offset, 4 * r, 4 * r);
    ctx.fillStyle = GROUND;
    ctx.fillRect(-2 * r, offset, 4 * r, 4 * r);
    ctx.strokeStyle = INK;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(-2 * r, offset);
    ctx.lineTo(2 * r, offset);
    ctx.stroke();
    // Pitch ladder every 10 degrees, labelled, with 5 degree ticks between.
    ctx.lineWidth = 1;
    ctx.fillStyle = INK;
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    const first = Math.ceil((pitchDeg - 40) / 5) * 5;
    for (let p = first; p <= pitchDeg + 40; p += 5) {
      if (p === 0) continue;
      const y = offset - p * k;
      const half = p % 10 === 0 ? r * 0.28 : r * 0.12;
      ctx.beginPath();
      ctx.moveTo(-half, y);
      ctx.lineTo(half, y);
      ctx.stroke();
      if (p % 10 === 0) {
        ctx.textAlign = 'left';
        ctx.fillText(String(Math.abs(p)), half + 4, y);
        ctx.textAlign = 'right';
        ctx.fillText(String(Math.abs(p)), -half - 4, y);
      }
    }
    ctx.restore();

    // The fixed vehicle symbol.
    ctx.strokeStyle = MARK;
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.moveTo(cx - r * 0.5, cy);
    ctx.lineTo(cx - r * 0.15, cy);
    ctx.lineTo(cx - r * 0.07, cy + r * 0.08);
    ctx.moveTo(cx + r * 0.5, cy);
    ctx.lineTo(cx + r * 0.15, cy);
    ctx.lineTo(cx + r * 0.07, cy + r * 0.08);
    ctx.stroke();
    ctx.fillStyle = MARK;
    ctx.beginPath();
    ctx.arc(cx, cy, 3, 0, 2 * Math.PI);
    ctx.fill();

    ctx.strokeStyle = '#111';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(cx, cy, r, 0, 2 * Math.PI);
    ctx.stroke();
  }

  drawRollScale(ctx, cx, cy, r, rollDeg) {
    ctx.save();
    ctx.translate(cx, cy);
    ctx.strokeStyle = INK;
    ctx.lineWidth = 1.5;
    for (const a of [-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60]) {
      const t = ((a - 90) * Math.PI) / 180;
      const len = a % 30 === 0 ? 10 : 6;
      ctx.beginPath();
      ctx.moveTo(Math.cos(t) * (r - 1), Math.sin(t) * (r - 1));
      ctx.lineTo(Math.cos(t) * (r - 1 - len), Math.sin(t) * (r - 1 - len));
      ctx.stroke();
    }
    // The pointer turns with the vehicle against the fixed scale.
    ctx.rotate((rollDeg * Math.PI) / 180);
    ctx.fillStyle = MARK;
    ctx.beginPath();
    ctx.moveTo(0, -r + 12);
    ctx.lineTo(-6, -r + 22);
    ctx.lineTo(6, -r + 22);
    ctx.closePath();
    ctx.fill();
    ctx.restore();
  }

  drawHeadingTape(ctx, x, y, w, h, headingDeg) {
    ctx.save();
    ctx.fillStyle = '#1b1f24';
    ctx.fillRect(x, y, w, h);
    ctx.beginPath();
    ctx.rect(x, y, w, h);
    ctx.clip();
    const pxPerDeg = w / 90; // 90 degrees visible
    const mid = x + w / 2;
    ctx.strokeStyle = INK;
    ctx.fillStyle = INK;
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    const names = { 0: 'N', 45: 'NE', 90: 'E', 135: 'SE', 180: 'S', 225: 'SW', 270: 'W', 315: 'NW' };
    const start = Math.floor((headingDeg - 50) / 5) * 5;
    for (let d = start; d <= headingDeg + 50; d += 5) {
      const px = mid + (d - headingDeg) * pxPerDeg;
      const dn = wrapDeg360(d);
      const major = dn % 15 === 0;
      ctx.beginPath();
      ctx.moveTo(px, y + h);
      ctx.lineTo(px, y + h - (major ? 9 : 5));
      ctx.stroke();
      if (dn % 45 === 0) ctx.fillText(names[dn], px, y + 2);
      else if (dn % 15 === 0) ctx.fillText(String(dn), px, y + 2);
    }
    ctx.restore();
    ctx.fillStyle = MARK;
    ctx.beginPath();
    ctx.moveTo(mid, y + h - 10);
    ctx.lineTo(mid - 6, y + h + 2);
    ctx.lineTo(mid + 6, y + h + 2);
    ctx.closePath();
    ctx.fill();
  }
}
