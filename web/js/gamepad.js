// Gamepad API polling: picks a pad and turns it into the protocol's snapshot of numbers,
// through the mapping saved for that controller (gamepad-mapping.js).

import { applyMapping, defaultMapping } from './gamepad-mapping.js';

export const MAX_AXES = 16;
export const MAX_BUTTONS = 32;

/** The pad to drive with: the first connected one in the W3C standard mapping, else any. */
export function pickGamepad(pads) {
  const connected = Array.from(pads ?? []).filter((p) => p && p.connected !== false);
  return connected.find((p) => p.mapping === 'standard') ?? connected[0] ?? null;
}

function finiteIn(value, lo, hi) {
  // A disconnected or odd driver can report NaN; the protocol only takes numbers in range.
  if (!Number.isFinite(value)) return 0;
  return Math.min(hi, Math.max(lo, value));
}

/** {axes, buttons} in the protocol's ranges ([-1, 1] and [0, 1]) and sizes (16 and 32). */
export function snapshotFromGamepad(pad) {
  const axes = Array.from(pad.axes ?? [])
    .slice(0, MAX_AXES)
    .map((a) => finiteIn(a, -1, 1));
  const buttons = Array.from(pad.buttons ?? [])
    .slice(0, MAX_BUTTONS)
    .map((b) => {
      if (typeof b === 'number') return finiteIn(b, 0, 1);
      const v = Number.isFinite(b?.value) ? b.value : b?.pressed ? 1 : 0;
      return finiteIn(b?.pressed && v === 0 ? 1 : v, 0, 1);
    });
  return { axes, buttons };
}

export class GamepadSource {
  /** mappings: a MappingStore (null: the standard mapping for every pad). */
  constructor(nav = globalThis.navigator, mappings = null) {
    this.nav = nav;
    this.mappings = mappings;
    this.mapping = defaultMapping();
    this.mappingFor = null; // the pad id `mapping` was loaded for
    this.pad = null;
    this.raw = null; // the pad's own snapshot before the mapping, for the mapping editor
    this.lost = null; // id of the pad that went away, until another one is seen
  }

  /** Uses `mapping` for the current pad from now on (the editor saves it). */
  setMapping(mapping) {
    this.mapping = mapping;
  }

  get available() {
    return typeof this.nav?.getGamepads === 'function';
  }

  /** Reads the pads now; returns null when none is connected. */
  poll() {
    if (!this.available) return null;
    let pads;
    try {
      pads = this.nav.getGamepads();
    } catch {
      // A permissions policy can forbid the API; the keyboard still works.
      return null;
    }
    const pad = pickGamepad(pads);
    if (pad === null) {
      if (this.pad !== null) this.lost = this.pad.id;
      this.pad = null;
      this.raw = null;
      return null;
    }
    this.lost = null;
    this.pad = { id: pad.id, index: pad.index, mapping: pad.mapping };
    if (this.mappingFor !== pad.id) {
      this.mappingFor = pad.id;
      this.mapping = this.mappings?.load(pad.id) ?? defaultMapping();
    }
    this.raw = snapshotFromGamepad(pad);
    return applyMapping(this.raw, this.mapping);
  }
}
