// Gamepad API polling: picks a pad and turns it into the protocol's snapshot of numbers.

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
  constructor(nav = globalThis.navigator) {
    this.nav = nav;
    this.pad = null;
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
    this.pad = pad === null ? null : { id: pad.id, index: pad.index, mapping: pad.mapping };
    return pad === null ? null : snapshotFromGamepad(pad);
  }
}
