// Number formatting and angle helpers shared by the views; pure, so node can test them.

export const RAD_TO_DEG = 180 / Math.PI;

/** Fixed-point text for a finite number, or an em dash when the value is missing. */
export function fixed(value, digits) {
  return Number.isFinite(value) ? value.toFixed(digits) : '\u2014';
}

/** Radians to degrees in (-180, 180], the range a pilot reads roll and pitch in. */
export function radToDegSigned(rad) {
  return wrapDeg180(rad * RAD_TO_DEG);
}

/** Any angle in degrees to [0, 360). */
export function wrapDeg360(deg) {
  const w = deg % 360;
  return w < 0 ? w + 360 : w;
}

/** Any angle in degrees to (-180, 180]. */
export function wrapDeg180(deg) {
  const w = wrapDeg360(deg);
  return w > 180 ? w - 360 : w;
}

/** Smallest signed difference a - b in degrees, so 359 and 1 are 2 degrees apart. */
export function angleDiffDeg(a, b) {
  return wrapDeg180(a - b);
}

export function clamp(value, lo, hi) {
  return Math.min(hi, Math.max(lo, value));
}

/** Milliseconds as a short age label ("45 ms", "3.2 s"). */
export function ageLabel(ms) {
  if (!Number.isFinite(ms)) return '\u2014';
  if (ms < 1000) return `${Math.round(ms)} ms`;
  if (ms < 60000) return `${(ms / 1000).toFixed(1)} s`;
  return `${Math.floor(ms / 60000)} min`;
}

/** Local wall-clock time of a t_utc_us stamp, to the second. */
export function utcUsToClock(tUtcUs) {
  if (!Number.isFinite(tUtcUs)) return '';
  const d = new Date(tUtcUs / 1000);
  const pad = (n) => String(n).padStart(2, '0');
  return `${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
}
