// Gamepad mapping: which pad axis and button feeds each of the protocol's, with dead zone,
// expo and inversion per axis; saved per controller id. Pure, except for the storage it is given.

import { STANDARD_AXES, STANDARD_BUTTONS } from './input-loop.js';

export const MAPPING_KEY_PREFIX = 'scorpion.console.padmap.';
export const AXIS_NAMES = ['yaw', 'heave', 'sway', 'surge'];

/**
 * The W3C standard mapping as the protocol expects it: every axis and button to itself, no dead
 * zone, no expo (the server applies control.expo), nothing inverted.
 */
export function defaultMapping() {
  return {
    axes: Array.from({ length: STANDARD_AXES }, (_, i) => ({ source: i, invert: false, deadzone: 0, expo: 0 })),
    buttons: Array.from({ length: STANDARD_BUTTONS }, (_, i) => i),
  };
}

/** Dead zone (rescaled so the output still reaches 1) then expo (cubic blend). */
export function shapeAxis(v, { invert = false, deadzone = 0, expo = 0 }) {
  if (!Number.isFinite(v)) return 0;
  const x = Math.max(-1, Math.min(1, invert ? -v : v));
  const a = Math.abs(x);
  if (a <= deadzone) return 0;
  const d = deadzone >= 1 ? 0 : (a - deadzone) / (1 - deadzone);
  const shaped = (1 - expo) * d + expo * d * d * d;
  return Math.sign(x) * shaped;
}

/** The snapshot the protocol gets from a pad's raw snapshot under `mapping`. */
export function applyMapping(snap, mapping) {
  const axes = snap.axes.slice();
  while (axes.length < STANDARD_AXES) axes.push(0);
  mapping.axes.forEach((m, i) => {
    axes[i] = shapeAxis(snap.axes[m.source] ?? 0, m);
  });
  const buttons = snap.buttons.slice();
  while (buttons.length < STANDARD_BUTTONS) buttons.push(0);
  mapping.buttons.forEach((source, i) => {
    buttons[i] = source === null ? 0 : snap.buttons[source] ?? 0;
  });
  return { axes, buttons };
}

const inRange = (v, lo, hi) => typeof v === 'number' && Number.isFinite(v) && v >= lo && v <= hi;

/** A mapping checked field by field; throws an Error naming the first bad field. */
export function validateMapping(m) {
  if (!m || !Array.isArray(m.axes) || m.axes.length !== STANDARD_AXES) {
    throw new Error(`mapping.axes must list ${STANDARD_AXES} axes`);
  }
  m.axes.forEach((a, i) => {
    const name = `mapping.axes[${i}] (${AXIS_NAMES[i]})`;
    if (!Number.isInteger(a?.source) || a.source < 0 || a.source >= 16) throw new Error(`${name}.source must be a pad axis 0-15`);
    if (typeof a.invert !== 'boolean') throw new Error(`${name}.invert must be true or false`);
    if (!inRange(a.deadzone, 0, 0.9)) throw new Error(`${name}.deadzone must be 0 to 0.9`);
    if (!inRange(a.expo, 0, 1)) throw new Error(`${name}.expo must be 0 to 1`);
  });
  if (!Array.isArray(m.buttons) || m.buttons.length !== STANDARD_BUTTONS) {
    throw new Error(`mapping.buttons must list ${STANDARD_BUTTONS} buttons`);
  }
  m.buttons.forEach((b, i) => {
    if (b !== null && (!Number.isInteger(b) || b < 0 || b >= 32)) {
      throw new Error(`mapping.buttons[${i}] must be a pad button 0-31 or null`);
    }
  });
  return m;
}

/** Mappings per controller id, in localStorage (or nothing, when storage is null). */
export class MappingStore {
  constructor(storage = null) {
    this.storage = storage;
    this.problem = null; // why a saved mapping was not used
  }

  load(padId) {
    this.problem = null;
    let text = null;
    try {
      text = this.storage?.getItem(MAPPING_KEY_PREFIX + padId) ?? null;
    } catch {
      return defaultMapping();
    }
    if (text === null) return defaultMapping();
    try {
      return validateMapping(JSON.parse(text));
    } catch (err) {
      this.problem = `saved mapping for "${padId}" ignored (${err.message}): using the standard mapping`;
      return defaultMapping();
    }
  }

  save(padId, mapping) {
    validateMapping(mapping);
    try {
      this.storage?.setItem(MAPPING_KEY_PREFIX + padId, JSON.stringify(mapping));
    } catch {
      // Not remembered: the mapping holds for this page only.
    }
  }

  reset(padId) {
    try {
      this.storage?.removeItem(MAPPING_KEY_PREFIX + padId);
    } catch {
      // Nothing saved to forget.
    }
  }
}
