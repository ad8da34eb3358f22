// The alerts' sound, made with Web Audio (no files, nothing from outside): a two-tone alarm
// repeated while a critical alert waits for the pilot, a single chime for a new warning.
// Browsers start audio only after a user gesture; until then the first key or click starts it.

const ALARM_PERIOD_MS = 1200;

export class AlertSound {
  constructor(win = globalThis, el = null) {
    this.win = win;
    this.el = el; // data-sound shows what is playing (alarm / off), for people and tests
    this.ctx = null;
    this.timer = null;
    this.beeps = 0;
    const resume = () => this.context()?.resume?.();
    win.addEventListener?.('pointerdown', resume);
    win.addEventListener?.('keydown', resume);
  }

  context() {
    if (this.ctx === null) {
      const Ctx = this.win.AudioContext ?? this.win.webkitAudioContext;
      if (Ctx === undefined) return null;
      try {
        this.ctx = new Ctx();
      } catch {
        return null;
      }
    }
    return this.ctx;
  }

  /** Starts or stops the repeated alarm. */
  setAlarm(on) {
    if (on && this.timer === null) {
      this.alarmOnce();
      this.timer = this.win.setInterval(() => this.alarmOnce(), ALARM_PERIOD_MS);
    } else if (!on && this.timer !== null) {
      this.win.clearInterval(this.timer);
      this.timer = null;
    }
    if (this.el !== null) this.el.dataset.sound = on ? 'alarm' : 'off';
  }

  alarmOnce() {
    this.tone(880, 0, 0.18);
    this.tone(660, 0.22, 0.18);
  }

  chime() {
    this.tone(1175, 0, 0.12);
  }

  tone(freq, delayS, lengthS) {
    const ctx = this.context();
    if (ctx === null) return;
    if (ctx.state === 'suspended') ctx.resume?.();
    const t0 = ctx.currentTime + delayS;
    const osc = ctx.createOscillator();
    const gain = ctx.createGain();
    osc.type = 'square';
    osc.frequency.value = freq;
    // A short ramp in and out: no click, and loud enough over a generator on a boat.
    gain.gain.setValueAtTime(0.0001, t0);
    gain.gain.exponentialRampToValueAtTime(0.25, t0 + 0.01);
    gain.gain.exponentialRampToValueAtTime(0.0001, t0 + lengthS);
    osc.connect(gain).connect(ctx.destination);
    osc.start(t0);
    osc.stop(t0 + lengthS + 0.02);
    this.beeps += 1;
    if (this.el !== null) this.el.dataset.beeps = String(this.beeps);
  }

  /** 'running' once the browser lets the page play sound. */
  state() {
    return this.ctx?.state ?? 'none';
  }
}
