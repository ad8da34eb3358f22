// Merges gamepad and keyboard into one snapshot and sends it at >= 20 Hz and on every change.

/** Standard mapping sizes, so a keyboard-only snapshot looks like a real pad to the server. */
export const STANDARD_AXES = 4;
export const STANDARD_BUTTONS = 17;

/**
 * Heartbeat period. A send waits for the first tick after it is due, so the real period is
 * about this plus half a tick (TICK_MS): 30 + 5 ms gives about 28 Hz, a margin above the
 * protocol's 20 Hz for a busy machine whose timers run late.
 */
export const HEARTBEAT_MS = 30;
/** Timer tick that polls the pad when rAF is slow or stopped. */
export const TICK_MS = 10;
/** Changes are sent at once but no closer together than this, to bound the message rate. */
export const MIN_GAP_MS = 10;
/** Analog noise smaller than this is not a change worth an extra message. */
export const CHANGE_EPS = 0.002;

/** A held key wins on its axis; the gamepad provides the rest; a key's button adds to the pad's. */
export function mergeSnapshot(pad, keyAxes, keyButtons = []) {
  const axes = pad ? pad.axes.slice() : [];
  while (axes.length < STANDARD_AXES) axes.push(0);
  const buttons = pad ? pad.buttons.slice() : [];
  while (buttons.length < STANDARD_BUTTONS) buttons.push(0);
  if (keyAxes) {
    keyAxes.forEach((v, i) => {
      if (v !== 0) axes[i] = v;
    });
  }
  for (const b of keyButtons) buttons[b] = 1;
  return { axes, buttons };
}

export function neutralSnapshot() {
  return mergeSnapshot(null, null);
}

export function snapshotsDiffer(a, b, eps = CHANGE_EPS) {
  if (a === null || b === null) return a !== b;
  if (a.axes.length !== b.axes.length || a.buttons.length !== b.buttons.length) return true;
  for (let i = 0; i < a.axes.length; i++) if (Math.abs(a.axes[i] - b.axes[i]) > eps) return true;
  for (let i = 0; i < a.buttons.length; i++) if (a.buttons[i] !== b.buttons[i]) return true;
  return false;
}

/**
 * Decides, for a snapshot read at `now`, whether it goes out: on change (after MIN_GAP_MS)
 * or when the heartbeat is due. Pure state machine, so the timing rules are testable.
 */
export class SendPolicy {
  constructor({ heartbeatMs = HEARTBEAT_MS, minGapMs = MIN_GAP_MS } = {}) {
    this.heartbeatMs = heartbeatMs;
    this.minGapMs = minGapMs;
    this.lastSent = null;
    this.lastSentMs = -Infinity;
  }

  shouldSend(snapshot, now) {
    const since = now - this.lastSentMs;
    if (since >= this.heartbeatMs) return true;
    return since >= this.minGapMs && snapshotsDiffer(snapshot, this.lastSent);
  }

  sent(snapshot, now) {
    this.lastSent = snapshot;
    this.lastSentMs = now;
  }

  reset() {
    this.lastSent = null;
    this.lastSentMs = -Infinity;
  }
}

export class InputLoop {
  /**
   * @param {object} o
   * @param {{poll(): ({axes:number[],buttons:number[]}|null)}} o.gamepad
   * @param {{axes(): (number[]|null)}} o.keyboard
   * @param {(axes:number[], buttons:number[]) => boolean} o.send returns true when sent
   * @param {(snap:object, source:string) => void} [o.onSnapshot] for the stick display
   */
  constructor({ gamepad, keyboard, send, onSnapshot = () => {}, doc = globalThis.document, win = globalThis.window }) {
    this.gamepad = gamepad;
    this.win = win;
    // Why input is held neutral (null while it flows): set on blur, cleared on focus or a press.
    this.paused = null;
    this.handlers = {
      blur: () => {
        this.paused = 'the console window lost focus: input neutral until you click or press a key in it';
      },
      resume: () => {
        this.paused = null;
      },
    };
    this.keyboard = keyboard;
    this.sendFn = send;
    this.onSnapshot = onSnapshot;
    this.doc = doc;
    this.policy = new SendPolicy();
    this.source = 'none';
    this.current = neutralSnapshot();
    this.sentCount = 0;
    this.rafId = null;
    this.timerId = null;
  }

  start() {
    this.win?.addEventListener('blur', this.handlers.blur);
    for (const ev of ['focus', 'pointerdown', 'keydown']) this.win?.addEventListener(ev, this.handlers.resume);
    const frame = () => {
      this.tick(performance.now());
      this.rafId = requestAnimationFrame(frame);
    };
    this.rafId = requestAnimationFrame(frame);
    // rAF stops in hidden tabs and may run slower than 20 Hz; the timer keeps the heartbeat.
    this.timerId = setInterval(() => this.tick(performance.now()), TICK_MS);
  }

  stop() {
    this.win?.removeEventListener('blur', this.handlers.blur);
    for (const ev of ['focus', 'pointerdown', 'keydown']) this.win?.removeEventListener(ev, this.handlers.resume);
    cancelAnimationFrame(this.rafId);
    clearInterval(this.timerId);
  }

  read() {
    // A hidden page must not keep driving on a pad state nobody is watching.
    if (this.doc?.visibilityState === 'hidden') {
      this.source = 'hidden';
      return neutralSnapshot();
    }
    if (this.paused !== null) {
      this.source = 'paused';
      return neutralSnapshot();
    }
    const pad = this.gamepad.poll();
    const keys = this.keyboard.axes();
    this.source = keys ? (pad ? 'gamepad+keyboard' : 'keyboard') : pad ? 'gamepad' : 'none';
    return mergeSnapshot(pad, keys, this.keyboard.buttons?.() ?? []);
  }

  /** What the console should say about the input, or null when all is well. */
  notice() {
    if (this.paused !== null) return this.paused;
    if (this.gamepad.lost) return `gamepad "${this.gamepad.lost}" disconnected: its input stopped (the keyboard still drives)`;
    return null;
  }

  tick(now) {
    const snap = this.read();
    this.current = snap;
    this.onSnapshot(snap, this.source);
    if (!this.policy.shouldSend(snap, now)) return;
    if (this.sendFn(snap.axes, snap.buttons)) {
      this.policy.sent(snap, now);
      this.sentCount += 1;
    }
  }
}
