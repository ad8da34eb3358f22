// Keyboard fallback: keys held build the same axes a standard-mapping gamepad would send.

/** Axis indices of the default mapping (docs/protocol.md): the server turns them into motion. */
export const AXIS = Object.freeze({ YAW: 0, HEAVE: 1, SWAY: 2, SURGE: 3 });

export const KEY_BINDINGS = Object.freeze([
  { code: 'KeyW', axis: AXIS.SURGE, value: -1, key: 'W', help: 'forward' },
  { code: 'KeyS', axis: AXIS.SURGE, value: 1, key: 'S', help: 'back' },
  { code: 'KeyA', axis: AXIS.SWAY, value: -1, key: 'A', help: 'left' },
  { code: 'KeyD', axis: AXIS.SWAY, value: 1, key: 'D', help: 'right' },
  { code: 'KeyQ', axis: AXIS.YAW, value: -1, key: 'Q', help: 'yaw left' },
  { code: 'KeyE', axis: AXIS.YAW, value: 1, key: 'E', help: 'yaw right' },
  { code: 'KeyR', axis: AXIS.HEAVE, value: -1, key: 'R', help: 'up' },
  { code: 'KeyF', axis: AXIS.HEAVE, value: 1, key: 'F', help: 'down' },
]);

/** Keys held as gamepad buttons (the server's mapping acts on them like the pad's own). */
export const KEY_BUTTONS = Object.freeze([
  { code: 'KeyX', button: 3, key: 'X', help: 'zero held thrust' },
]);

/** Shift held gives half deflection, for fine positioning. */
export const FINE_SCALE = 0.5;

/** Four axes from the set of held key codes; opposite keys cancel. */
export function axesFromKeys(held, fine = false) {
  const axes = [0, 0, 0, 0];
  for (const b of KEY_BINDINGS) {
    if (held.has(b.code)) axes[b.axis] += b.value;
  }
  const scale = fine ? FINE_SCALE : 1;
  return axes.map((a) => Math.max(-1, Math.min(1, a)) * scale);
}

const BOUND = new Set([...KEY_BINDINGS, ...KEY_BUTTONS].map((b) => b.code));
const AXIS_CODES = new Set(KEY_BINDINGS.map((b) => b.code));

/** Keys typed into a field are text, not commands. */
export function typingInto(target) {
  const tag = target?.tagName;
  return tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || target?.isContentEditable;
}

export class KeyboardSource {
  constructor({ win = globalThis.window, doc = globalThis.document, onDisarm = null } = {}) {
    this.win = win;
    this.doc = doc;
    this.onDisarm = onDisarm;
    this.held = new Set();
    this.fine = false;
    this.handlers = {
      keydown: (e) => this.keydown(e),
      keyup: (e) => this.keyup(e),
      // A key released while the window had no focus never sends keyup: forget them all.
      blur: () => this.releaseAll(),
      visibilitychange: () => {
        if (this.doc.visibilityState === 'hidden') this.releaseAll();
      },
    };
  }

  attach() {
    this.win.addEventListener('keydown', this.handlers.keydown);
    this.win.addEventListener('keyup', this.handlers.keyup);
    this.win.addEventListener('blur', this.handlers.blur);
    this.doc.addEventListener('visibilitychange', this.handlers.visibilitychange);
  }

  detach() {
    this.win.removeEventListener('keydown', this.handlers.keydown);
    this.win.removeEventListener('keyup', this.handlers.keyup);
    this.win.removeEventListener('blur', this.handlers.blur);
    this.doc.removeEventListener('visibilitychange', this.handlers.visibilitychange);
    this.releaseAll();
  }

  keydown(e) {
    if (typingInto(e.target) || e.ctrlKey || e.metaKey || e.altKey) return;
    this.fine = e.shiftKey;
    if (e.code === 'Escape' && this.onDisarm) {
      this.onDisarm();
      e.preventDefault();
      return;
    }
    if (!BOUND.has(e.code)) return;
    this.held.add(e.code);
    e.preventDefault();
  }

  keyup(e) {
    this.fine = e.shiftKey;
    if (this.held.delete(e.code)) e.preventDefault();
  }

  releaseAll() {
    this.held.clear();
    this.fine = false;
  }

  /** Current axes, or null when no driving key is held. */
  axes() {
    for (const c of this.held) if (AXIS_CODES.has(c)) return axesFromKeys(this.held, this.fine);
    return null;
  }

  /** Indices of the buttons whose keys are held. */
  buttons() {
    return KEY_BUTTONS.filter((b) => this.held.has(b.code)).map((b) => b.button);
  }
}
