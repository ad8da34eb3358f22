// The picture-in-picture: the second camera's view dragged anywhere over the main one (its
// place remembered in this browser as fractions of the stage, so it survives a resize), and a
// double click swaps the two cameras.

export const PIP_KEY = 'scorpion.console.pip';

/** The inset's place as fractions of the free room, in [0, 1]; a bad saved value puts it bottom right. */
export function clampPlace(fx, fy) {
  const c = (v) => (Number.isFinite(v) ? Math.min(1, Math.max(0, v)) : 1);
  return { fx: c(fx), fy: c(fy) };
}

export class PictureInPicture {
  constructor(view, stage, { storage = null, onSwap = () => {} } = {}) {
    this.view = view;
    this.stage = stage;
    this.storage = storage;
    let saved = { fx: 1, fy: 1 };
    try {
      saved = JSON.parse(storage?.getItem(PIP_KEY) ?? '{"fx":1,"fy":1}');
    } catch {
      // A damaged entry: bottom right.
    }
    this.place = clampPlace(saved?.fx, saved?.fy);
    this.drag = null;
    view.addEventListener('pointerdown', (e) => this.down(e));
    view.addEventListener('pointermove', (e) => this.move(e));
    view.addEventListener('pointerup', (e) => this.up(e));
    view.addEventListener('pointercancel', (e) => this.up(e));
    view.addEventListener('dblclick', () => onSwap());
    new ResizeObserver(() => this.apply()).observe(stage);
    this.apply();
  }

  room() {
    const s = this.stage.getBoundingClientRect();
    const v = this.view.getBoundingClientRect();
    return { s, v, freeX: Math.max(0, s.width - v.width), freeY: Math.max(0, s.height - v.height) };
  }

  apply() {
    const { freeX, freeY } = this.room();
    this.view.style.left = `${Math.round(this.place.fx * freeX)}px`;
    this.view.style.top = `${Math.round(this.place.fy * freeY)}px`;
    this.view.dataset.place = `${this.place.fx.toFixed(2)},${this.place.fy.toFixed(2)}`;
  }

  down(e) {
    if (e.button !== 0) return;
    const { v } = this.room();
    this.drag = { id: e.pointerId, dx: e.clientX - v.left, dy: e.clientY - v.top };
    this.view.setPointerCapture(e.pointerId);
  }

  move(e) {
    if (this.drag === null || e.pointerId !== this.drag.id) return;
    const { s, freeX, freeY } = this.room();
    const left = e.clientX - this.drag.dx - s.left;
    const top = e.clientY - this.drag.dy - s.top;
    this.place = clampPlace(freeX > 0 ? left / freeX : 0, freeY > 0 ? top / freeY : 0);
    this.apply();
  }

  up(e) {
    if (this.drag === null || e.pointerId !== this.drag.id) return;
    this.drag = null;
    try {
      this.storage?.setItem(PIP_KEY, JSON.stringify(this.place));
    } catch {
      // Not remembered: the place holds for this page only.
    }
  }
}
