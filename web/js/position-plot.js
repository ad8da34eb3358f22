// Top-down track (NED x north up, y east right) and a depth-over-time strip, on canvases.

import { prepareCanvas } from './canvas-util.js';
import { fixed } from './format.js';

/** Keeps a decimated track: a point per 2 cm moved or per second, at most `maxPoints`. */
export class TrackHistory {
  constructor({ maxPoints = 5000, minStepM = 0.02, maxGapS = 1, depthWindowS = 120 } = {}) {
    this.maxPoints = maxPoints;
    this.minStepM = minStepM;
    this.maxGapS = maxGapS;
    this.depthWindowS = depthWindowS;
    this.clear();
  }

  clear() {
    this.points = []; // {t, x, y}
    this.depth = []; // {t, z}
    this.lastT = null;
  }

  /** Adds a sample taken at t seconds (server clock); a clock that jumps back starts afresh. */
  add(t, x, y, depth, positionValid = true) {
    if (!Number.isFinite(t)) return;
    if (this.lastT !== null && t < this.lastT - 1) this.clear();
    this.lastT = t;
    if (Number.isFinite(depth)) {
      const lastD = this.depth[this.depth.length - 1];
      if (lastD === undefined || t - lastD.t >= 0.1) this.depth.push({ t, z: depth });
      while (this.depth.length > 0 && this.depth[0].t < t - this.depthWindowS) this.depth.shift();
    }
    if (!positionValid || !Number.isFinite(x) || !Number.isFinite(y)) return;
    const last = this.points[this.points.length - 1];
    if (last !== undefined) {
      const moved = Math.hypot(x - last.x, y - last.y);
      if (moved < this.minStepM && t - last.t < this.maxGapS) return;
    }
    this.points.push({ t, x, y });
    if (this.points.length > this.maxPoints) this.points.splice(0, this.points.length - this.maxPoints);
  }

  /** {minX, maxX, minY, maxY} of the track, or null when it is empty. */
  bounds() {
    if (this.points.length === 0) return null;
    let minX = Infinity;
    let maxX = -Infinity;
    let minY = Infinity;
    let maxY = -Infinity;
    for (const p of this.points) {
      minX = Math.min(minX, p.x);
      maxX = Math.max(maxX, p.x);
      minY = Math.min(minY, p.y);
      maxY = Math.max(maxY, p.y);
    }
    return { minX, maxX, minY, maxY };
  }
}

/** A 1, 2 or 5 times a power of ten step giving about `target` grid lines across `span`. */
export function niceStep(span, target = 6) {
  const raw = span / target;
  const mag = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) if (m * mag >= raw) return m * mag;
  return 10 * mag;
}

/**
 * Square view (metres per pixel equal on both axes) holding every point with a margin, at
 * least `minSpanM` across: {cx, cy (metres, NED x/y of the centre), scale (px per metre)}.
 */
export function fitView(bounds, w, h, minSpanM = 4, margin = 0.15) {
  const b = bounds ?? { minX: 0, maxX: 0, minY: 0, maxY: 0 };
  const spanX = (b.maxX - b.minX) * (1 + 2 * margin);
  const spanY = (b.maxY - b.minY) * (1 + 2 * margin);
  // North runs up the screen (h), east across it (w).
  const scale = Math.min(h / Math.max(spanX, minSpanM), w / Math.max(spanY, minSpanM));
  return { cx: (b.minX + b.maxX) / 2, cy: (b.minY + b.maxY) / 2, scale };
}

export class PositionPlot {
  constructor(canvas, history) {
    this.canvas = canvas;
    this.history = history;
    this.current = null; // {x, y, yaw, valid}
  }

  set(x, y, yaw, valid) {
    this.current = { x, y, yaw, valid };
  }

  draw() {
    const prepared = prepareCanvas(this.canvas);
    if (prepared === null) return;
    const { ctx, w, h } = prepared;
    const bounds = this.history.bounds();
    const b = bounds === null ? null : { ...bounds };
    if (b !== null && this.current?.valid) {
      b.minX = Math.min(b.minX, this.current.x);
      b.maxX = Math.max(b.maxX, this.current.x);
      b.minY = Math.min(b.minY, this.current.y);
      b.maxY = Math.max(b.maxY, this.current.y);
    }
    const fallback =
      this.current?.valid && b === null
        ? { minX: this.current.x, maxX: this.current.x, minY: this.current.y, maxY: this.current.y }
        : b;
    const view = fitView(fallback, w, h);
    const toPx = (x, y) => [w / 2 + (y - view.cy) * view.scale, h / 2 - (x - view.cx) * view.scale];

    ctx.fillStyle = '#0f1a22';
    ctx.fillRect(0, 0, w, h);
    this.drawGrid(ctx, w, h, view, toPx);

    const pts = this.history.points;
    if (pts.length > 1) {
      ctx.strokeStyle = '#4fc3f7';
      ctx.lineWidth = 2;
      ctx.lineJoin = 'round';
      ctx.beginPath();
      pts.forEach((p, i) => {
        const [px, py] = toPx(p.x, p.y);
        if (i === 0) ctx.moveTo(px, py);
        else ctx.lineTo(px, py);
      });
      ctx.stroke();
    }
    const [ox, oy] = toPx(0, 0);
    ctx.strokeStyle = '#9aa5ad';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(ox, oy, 5, 0, 2 * Math.PI);
    ctx.stroke();

    if (this.current?.valid) {
      const [px, py] = toPx(this.current.x, this.current.y);
      this.drawVehicle(ctx, px, py, this.current.yaw);
    } else {
      ctx.fillStyle = '#ffb74d';
      ctx.font = '14px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.fillText('position not valid', w / 2, h / 2);
    }
    this.drawNorth(ctx, w);
  }

  drawGrid(ctx, w, h, view, toPx) {
    const spanM = Math.max(w, h) / view.scale;
    const step = niceStep(spanM);
    const halfW = w / 2 / view.scale;
    const halfH = h / 2 / view.scale;
    ctx.lineWidth = 1;
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillStyle = '#7b8a94';
    const digits = step < 1 ? 1 : 0;
    // Lines of constant east (y): vertical on screen.
    for (let y = Math.ceil((view.cy - halfW) / step) * step; y <= view.cy + halfW; y += step) {
      const [px] = toPx(0, y);
      ctx.strokeStyle = Math.abs(y) < step / 2 ? '#3b4d59' : '#1f2d36';
      ctx.beginPath();
      ctx.moveTo(px, 0);
      ctx.lineTo(px, h);
      ctx.stroke();
      ctx.textAlign = 'center';
      ctx.fillText(`${fixed(y, digits)}`, px, h - 4);
    }
    // Lines of constant north (x): horizontal on screen.
    for (let x = Math.ceil((view.cx - halfH) / step) * step; x <= view.cx + halfH; x += step) {
      const [, py] = toPx(x, 0);
      ctx.strokeStyle = Math.abs(x) < step / 2 ? '#3b4d59' : '#1f2d36';
      ctx.beginPath();
      ctx.moveTo(0, py);
      ctx.lineTo(w, py);
      ctx.stroke();
      ctx.textAlign = 'left';
      ctx.fillText(`${fixed(x, digits)}`, 3, py - 2);
    }
    ctx.textAlign = 'right';
    ctx.fillText(`grid ${step} m`, w - 6, 14);
  }

  drawVehicle(ctx, px, py, yaw) {
    ctx.save();
    ctx.translate(px, py);
    // Yaw is measured from north towards east, which is clockwise on this screen.
    ctx.rotate(Number.isFinite(yaw) ? yaw : 0);
    ctx.fillStyle = '#ffcc33';
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(0, -12);
    ctx.lineTo(7, 8);
    ctx.lineTo(0, 4);
    ctx.lineTo(-7, 8);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  drawNorth(ctx, w) {
    const x = w - 18;
    const y = 34;
    ctx.fillStyle = '#cfd8dc';
    ctx.beginPath();
    ctx.moveTo(x, y - 10);
    ctx.lineTo(x + 5, y + 4);
    ctx.lineTo(x - 5, y + 4);
    ctx.closePath();
    ctx.fill();
    ctx.font = '10px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText('N', x, y + 15);
  }
}

/** Depth against time over the history's window; deeper is lower on the screen. */
export class DepthStrip {
  constructor(canvas, history) {
    this.canvas = canvas;
    this.history = history;
  }

  draw() {
    const prepared = prepareCanvas(this.canvas);
    if (prepared === null) return;
    const { ctx, w, h } = prepared;
    ctx.fillStyle = '#0f1a22';
    ctx.fillRect(0, 0, w, h);
    const d = this.history.depth;
    const windowS = this.history.depthWindowS;
    const tEnd = d.length > 0 ? d[d.length - 1].t : 0;
    let zMax = 1;
    for (const s of d) zMax = Math.max(zMax, s.z);
    const step = niceStep(zMax, 4);
    zMax = Math.ceil(zMax / step) * step;
    const left = 30;
    const top = 6;
    const bottom = h - 14;
    const zToPx = (z) => top + (Math.max(0, z) / zMax) * (bottom - top);
    const tToPx = (t) => left + ((t - (tEnd - windowS)) / windowS) * (w - left - 4);

    ctx.font = '10px system-ui, sans-serif';
    ctx.lineWidth = 1;
    for (let z = 0; z <= zMax + 1e-9; z += step) {
      const y = zToPx(z);
      ctx.strokeStyle = '#1f2d36';
      ctx.beginPath();
      ctx.moveTo(left, y);
      ctx.lineTo(w, y);
      ctx.stroke();
      ctx.fillStyle = '#7b8a94';
      ctx.textAlign = 'right';
      ctx.textBaseline = 'middle';
      ctx.fillText(`${fixed(z, step < 1 ? 1 : 0)}`, left - 4, y);
    }
    ctx.textAlign = 'left';
    ctx.textBaseline = 'alphabetic';
    ctx.fillText(`depth (m), last ${windowS} s`, left + 4, h - 3);
    if (d.length > 1) {
      ctx.strokeStyle = '#81c784';
      ctx.lineWidth = 2;
      ctx.beginPath();
      d.forEach((s, i) => {
        const x = tToPx(s.t);
        const y = zToPx(s.z);
        if (i === 0) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      });
      ctx.stroke();
    }
  }
}
