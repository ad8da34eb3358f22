// Where the photosphere viewer looks, pure (no DOM, no three.js): heading and elevation from
// drags, the field of view from the wheel and pinches, and the direction three.js's camera
// looks along. The picture is equirectangular with north in the middle and east to the right,
// as the server stitches it.

export const FOV_MIN_DEG = 30;
export const FOV_MAX_DEG = 100;
export const PITCH_MAX_DEG = 85;

const rad = (d) => (d * Math.PI) / 180;

export class SphereView {
  constructor({ headingDeg = 0, pitchDeg = -20, fovDeg = 75 } = {}) {
    this.headingDeg = 0;
    this.pitchDeg = 0;
    this.fovDeg = 75;
    this.set({ headingDeg, pitchDeg, fovDeg });
  }

  set({ headingDeg = this.headingDeg, pitchDeg = this.pitchDeg, fovDeg = this.fovDeg }) {
    this.headingDeg = ((headingDeg % 360) + 360) % 360;
    this.pitchDeg = Math.max(-PITCH_MAX_DEG, Math.min(PITCH_MAX_DEG, pitchDeg));
    this.fovDeg = Math.max(FOV_MIN_DEG, Math.min(FOV_MAX_DEG, fovDeg));
  }

  /** A drag of (dx, dy) px on a view `heightPx` tall: the picture follows the pointer. */
  drag(dx, dy, heightPx) {
    const degPerPx = this.fovDeg / Math.max(1, heightPx);
    this.set({ headingDeg: this.headingDeg - dx * degPerPx, pitchDeg: this.pitchDeg + dy * degPerPx });
  }

  /** Zooms by `factor` (> 1 closer): the field of view shrinks by it. */
  zoom(factor) {
    if (!(factor > 0)) return;
    this.set({ fovDeg: this.fovDeg / factor });
  }

  /** A wheel step (deltaY px, positive away): 100 px is 10 % of zoom. */
  wheel(deltaY) {
    this.zoom(Math.pow(1.1, -deltaY / 100));
  }

  /** The unit vector the camera looks along, in three.js's frame for the inside-out sphere. */
  direction() {
    const h = rad(this.headingDeg);
    const p = rad(this.pitchDeg);
    return [-Math.cos(h) * Math.cos(p), Math.sin(p), -Math.sin(h) * Math.cos(p)];
  }
}
