// Numeric readouts from the newest telemetry message (the thrusters have their own panel).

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
    // A captured depth setpoint is only acted on in depth_hold and station_keep.
    'depth-sp':
      HOLDS_DEPTH.has(t.mode) && t.setpoints?.depth_held ? `${fixed(t.setpoints.depth_m, 2)} m` : 'off',
    'heading-sp':
      t.mode !== 'manual' && t.setpoints?.heading_held
      ? `${fixed(wrapDeg360(t.setpoints.heading_deg), 1)}\u00b0`
      : 'off',
    'mode-setpoint': setpointLabel(t),
  };
}

const HOLDS_DEPTH = new Set(['depth_hold', 'station_keep']);
const HOLDS_HEADING = new Set(['stabilize', 'depth_hold', 'station_keep']);

/** What the active mode is holding, for the mode selector: position, depth, heading or thrust. */
export function setpointLabel(t) {
  const sp = t.setpoints ?? {};
  const parts = [];
  if (t.mode === 'station_keep') {
    parts.push(
      sp.position_held
        ? `pos N ${fixed(sp.north_m, 2)} E ${fixed(sp.east_m, 2)} m \u00b1${fixed(sp.nav_sigma_m, 2)}`
        : 'pos: no estimate',
    );
  }
  if (HOLDS_DEPTH.has(t.mode)) parts.push(sp.depth_held ? `depth ${fixed(sp.depth_m, 2)} m` : 'depth: moving');
  if (HOLDS_HEADING.has(t.mode)) {
    parts.push(sp.heading_held ? `hdg ${fixed(wrapDeg360(sp.heading_deg), 1)}\u00b0` : 'hdg: turning');
    if (t.mode === 'station_keep' && sp.weathervane) parts.push('weathervane: bow into the current');
  }
  if (t.mode === 'incremental_thrust') {
    const h = Array.isArray(t.wrench?.incremental_held) ? t.wrench.incremental_held : [];
    const named = [['X', 0], ['Y', 1], ['Z', 2], ['N', 5]]
      .filter(([, k]) => Number.isFinite(h[k]) && Math.abs(h[k]) >= 0.05)
      .map(([a, k]) => `${a} ${fixed(h[k], 1)}`);
    parts.push(named.length > 0 ? `holding ${named.join(' ')}` : 'holding nothing');
  }
  if (t.mode === 'constant_thrust') parts.push('thrust follows the sticks');
  if (t.mode === 'manual') parts.push('raw sticks');
  if (t.wrench?.blending) parts.push('blending');
  return parts.join(' \u00b7 ');
}

export class TelemetryView {
  constructor(doc) {
    this.doc = doc;
    this.els = new Map();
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
  }
}
