// Numeric readouts and thruster bars from the newest telemetry message.

import { fixed, radToDegSigned, wrapDeg360 } from './format.js';

/** The text each id'd readout shows for a telemetry message (numbers only, units beside). */
export function readouts(t) {
  const pose = t.pose ?? {};
  const vel = t.velocity ?? {};
  const heading = Number.isFinite(t.heading_deg)
    ? wrapDeg360(t.heading_deg)
    : wrapDeg360((pose.yaw ?? NaN) * (180 / Math.PI));
  return {
    depth: fixed(t.depth_m, 2),
    // Rounding 359.96 must give 0.0, not 360.0.
    heading: fixed(wrapDeg360(Math.round(heading * 10) / 10), 1),
    roll: fixed(radToDegSigned(pose.roll), 1),
    pitch: fixed(radToDegSigned(pose.pitch), 1),
    'pos-x': t.position_valid === false ? '\u2014' : fixed(pose.x, 2),
    'pos-y': t.position_valid === false ? '\u2014' : fixed(pose.y, 2),
    'pos-z': fixed(pose.z, 2),
    'vel-u': fixed(vel.u, 2),
    'vel-v': fixed(vel.v, 2),
    'vel-w': fixed(vel.w, 2),
    'vel-r': fixed(Number.isFinite(vel.r) ? (vel.r * 180) / Math.PI : NaN, 1),
    voltage: fixed(t.power?.voltage_v, 1),
    current: fixed(t.power?.current_a, 1),
    'int-temp': fixed(t.internal?.temperature_c, 1),
    'int-press': fixed(Number.isFinite(t.internal?.pressure_pa) ? t.internal.pressure_pa / 100 : NaN, 0),
    'tel-seq': Number.isFinite(t.seq) ? String(t.seq) : '\u2014',
    // gain and setpoints are sent by scorpiond beyond the fields docs/protocol.md lists.
    gain: fixed(Number.isFinite(t.gain) ? t.gain * 100 : NaN, 0),
    // A captured depth setpoint is only acted on in depth_hold; manual uses no setpoints.
    'depth-sp':
      t.mode === 'depth_hold' && t.setpoints?.depth_held ? `${fixed(t.setpoints.depth_m, 2)} m` : 'off',
    'heading-sp':
      t.mode !== 'manual' && t.setpoints?.heading_held
      ? `${fixed(wrapDeg360(t.setpoints.heading_deg), 1)}\u00b0`
      : 'off',
  };
}

export class TelemetryView {
  constructor(doc, thrusterEl) {
    this.doc = doc;
    this.thrusterEl = thrusterEl;
    this.els = new Map();
    this.bars = [];
    this.last = null;
  }

  el(id) {
    if (!this.els.has(id)) this.els.set(id, this.doc.getElementById(id));
    return this.els.get(id);
  }

  render(t) {
    if (t === null || t === this.last) return;
    this.last = t;
    for (const [id, text] of Object.entries(readouts(t))) {
      const e = this.el(id);
      if (e !== null && e.textContent !== text) e.textContent = text;
    }
    // The sample's own time, so a test can tell how old the figures on screen are.
    const stamp = this.el('telemetry-stamp');
    if (stamp !== null) {
      stamp.dataset.tMonoNs = String(t.t_mono_ns ?? '');
      stamp.dataset.tUtcUs = String(t.t_utc_us ?? '');
    }
    const leak = this.el('leak');
    if (leak !== null) {
      leak.textContent = t.leak ? 'LEAK' : 'dry';
      leak.classList.toggle('bad', Boolean(t.leak));
    }
    this.renderThrusters(Array.isArray(t.thrusters) ? t.thrusters : []);
  }

  renderThrusters(thrusters) {
    if (this.thrusterEl === null) return;
    if (this.bars.length !== thrusters.length) this.buildBars(thrusters.length);
    thrusters.forEach((th, i) => {
      const pct = Number.isFinite(th.output_pct) ? Math.max(-100, Math.min(100, th.output_pct)) : 0;
      const bar = this.bars[i];
      // Bars grow from the centre: right for forward thrust, left for reverse.
      bar.fill.style.left = pct >= 0 ? '50%' : `${50 + pct / 2}%`;
      bar.fill.style.width = `${Math.abs(pct) / 2}%`;
      bar.fill.classList.toggle('rev', pct < 0);
      bar.fill.classList.toggle('sat', Math.abs(pct) >= 99.5);
      // Math.round(-0.3) is -0, which would print as "-0%".
      bar.value.textContent = `${fixed(Math.round(pct) + 0, 0)}%`;
      bar.row.title = `T${i + 1}: ${fixed(th.thrust_n, 1)} N`;
    });
  }

  buildBars(n) {
    const doc = this.doc;
    this.bars = [];
    const rows = [];
    for (let i = 0; i < n; i++) {
      const row = doc.createElement('div');
      row.className = 'thruster';
      const label = doc.createElement('span');
      label.className = 'th-label';
      label.textContent = `T${i + 1}`;
      const track = doc.createElement('div');
      track.className = 'th-track';
      const fill = doc.createElement('div');
      fill.className = 'th-fill';
      track.append(fill);
      const value = doc.createElement('span');
      value.className = 'th-value';
      row.append(label, track, value);
      rows.push(row);
      this.bars.push({ row, fill, value });
    }
    this.thrusterEl.replaceChildren(...rows);
  }
}
