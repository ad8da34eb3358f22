// What the HUD shows, from telemetry alone: the figures, the vertical speed and the short depth
// trace. DOM-free so the numbers are tested without a browser.

import { RAD_TO_DEG, wrapDeg360 } from './format.js';

/** Seconds of depth kept for the trace drawn beside the depth readout. */
export const TRACE_S = 30;
/** Vertical speed is the slope of depth over this window, not a two-sample difference. */
export const VSPEED_WINDOW_S = 1;

/** Least-squares slope of depth over time (m/s, positive going down), or NaN under 2 samples. */
export function depthSlope(samples) {
  const n = samples.length;
  if (n < 2) return NaN;
  let st = 0;
  let sd = 0;
  for (const s of samples) {
    st += s.t;
    sd += s.d;
  }
  const mt = st / n;
  const md = sd / n;
  let num = 0;
  let den = 0;
  for (const s of samples) {
    num += (s.t - mt) * (s.d - md);
    den += (s.t - mt) * (s.t - mt);
  }
  return den > 0 ? num / den : NaN;
}

export class HudModel {
  constructor() {
    this.trace = []; // {t: s (vehicle monotonic), d: m}, oldest first
    this.t = null;
  }

  update(t) {
    if (t === null || t === this.t) return;
    this.t = t;
    const ts = (t.t_mono_ns ?? NaN) / 1e9;
    if (!Number.isFinite(ts) || !Number.isFinite(t.depth_m)) return;
    // A restarted server starts its clock again: the old trace means nothing then.
    if (ts < (this.trace.at(-1)?.t ?? -Infinity)) this.trace = [];
    const last = this.trace.at(-1);
    if (last === undefined || ts > last.t) this.trace.push({ t: ts, d: t.depth_m });
    while (this.trace.length > 0 && this.trace[0].t < ts - TRACE_S) this.trace.shift();
  }

  verticalSpeed() {
    const last = this.trace.at(-1);
    if (last === undefined) return NaN;
    return depthSlope(this.trace.filter((s) => s.t >= last.t - VSPEED_WINDOW_S));
  }

  /**
   * The HUD's figures; `status` is currentStatus(); latencyMs is the newest telemetry's age at
   * this console, videoLatencyMs the main camera's capture-to-screen time.
   */
  view(status, { latencyMs = NaN, videoLatencyMs = NaN, recording = false } = {}) {
    const t = this.t ?? {};
    const pose = t.pose ?? {};
    const heading = Number.isFinite(t.heading_deg) ? t.heading_deg : (pose.yaw ?? NaN) * RAD_TO_DEG;
    return {
      roll: (pose.roll ?? NaN) * RAD_TO_DEG,
      pitch: (pose.pitch ?? NaN) * RAD_TO_DEG,
      heading: wrapDeg360(heading),
      depth: t.depth_m ?? NaN,
      vspeed: this.verticalSpeed(),
      mode: status.mode ?? null,
      armed: status.armed ?? null,
      gain: Number.isFinite(t.gain) ? t.gain * 100 : NaN,
      latencyMs,
      videoLatencyMs,
      recording,
      tMonoNs: t.t_mono_ns ?? null,
    };
  }
}
