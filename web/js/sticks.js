// Stick deflection display: both sticks of the snapshot being sent, with the pressed buttons.

import { prepareCanvas } from './canvas-util.js';
import { fixed } from './format.js';

/** Button names of the W3C standard mapping, for the pressed-buttons line. */
export const BUTTON_NAMES = [
  'A', 'B', 'X', 'Y', 'LB', 'RB', 'LT', 'RT', 'Back', 'Start', 'LS', 'RS',
  'Up', 'Down', 'Left', 'Right', 'Home',
];

export function pressedNames(buttons, threshold = 0.5) {
  const out = [];
  buttons.forEach((v, i) => {
    if (v >= threshold) out.push(BUTTON_NAMES[i] ?? `#${i}`);
  });
  return out;
}

export class StickView {
  constructor(canvas, textEl) {
    this.canvas = canvas;
    this.textEl = textEl;
    this.snapshot = null;
    this.source = 'none';
  }

  set(snapshot, source) {
    this.snapshot = snapshot;
    this.source = source;
  }

  draw() {
    const prepared = prepareCanvas(this.canvas);
    if (prepared !== null && this.snapshot !== null) {
      const { ctx, w, h } = prepared;
      const a = this.snapshot.axes;
      const size = Math.min(w / 2 - 12, h - 20);
      // Labels follow the default mapping in docs/protocol.md.
      this.drawStick(ctx, w / 4, 4 + size / 2, size, a[0], a[1], 'yaw', 'heave');
      this.drawStick(ctx, (3 * w) / 4, 4 + size / 2, size, a[2], a[3], 'sway', 'surge');
    }
    if (this.textEl && this.snapshot !== null) {
      const pressed = pressedNames(this.snapshot.buttons);
      const a = this.snapshot.axes;
      this.textEl.textContent =
        `${this.source} \u00b7 axes ${a.slice(0, 4).map((v) => fixed(v, 2)).join(' ')}` +
        (pressed.length > 0 ? ` \u00b7 ${pressed.join(' ')}` : '');
    }
  }

  drawStick(ctx, cx, cy, size, ax, ay, xLabel, yLabel) {
    const half = size / 2;
    ctx.strokeStyle = '#3b4d59';
    ctx.lineWidth = 1;
    ctx.strokeRect(cx - half, cy - half, size, size);
    ctx.beginPath();
    ctx.moveTo(cx - half, cy);
    ctx.lineTo(cx + half, cy);
    ctx.moveTo(cx, cy - half);
    ctx.lineTo(cx, cy + half);
    ctx.stroke();
    const x = cx + (Number.isFinite(ax) ? ax : 0) * half;
    const y = cy + (Number.isFinite(ay) ? ay : 0) * half;
    ctx.strokeStyle = '#4fc3f7';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(x, y);
    ctx.stroke();
    ctx.fillStyle = '#ffcc33';
    ctx.beginPath();
    ctx.arc(x, y, 5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = '#7b8a94';
    ctx.font = '10px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText(`${xLabel} / ${yLabel}`, cx, cy + half + 12);
  }
}
