// Which open panels the dock shows in full and which wait in its tray, pure: the dock holds as
// many panels as its height (and, upright, its two columns) gives a usable size, so opening
// more never shrinks the video; the panels used least recently give way first.

/** Smallest useful height of a panel (title, a plot or a table of a few rows), in px. */
export const MIN_PANEL_PX = 190;

/**
 * How many panels the dock shows in full: a column as tall as the window beside the video
 * (landscape), or two columns under it (portrait).
 * @param {{height: number, columns: number}} dock the dock's inner height and its columns
 */
export function dockCapacity({ height, columns }) {
  const rows = Math.max(1, Math.floor((height + 6) / (MIN_PANEL_PX + 6)));
  return Math.max(1, rows * Math.max(1, columns));
}

export class DockPlan {
  constructor() {
    this.order = []; // open panel ids, the most recently brought forward last
  }

  /** A panel opened (or brought forward from the tray): shown in full from now. */
  bringForward(id) {
    this.order = this.order.filter((x) => x !== id);
    this.order.push(id);
  }

  close(id) {
    this.order = this.order.filter((x) => x !== id);
  }

  /**
   * Splits the open panels: `shown` (in dock order) and `tray` (the rest, in dock order).
   * @param {string[]} dockOrder every panel id in the dock's order
   * @param {number} capacity from dockCapacity
   */
  split(dockOrder, capacity) {
    const forward = new Set(this.order.slice(-Math.max(1, capacity)));
    const open = new Set(this.order);
    return {
      shown: dockOrder.filter((id) => forward.has(id)),
      tray: dockOrder.filter((id) => open.has(id) && !forward.has(id)),
    };
  }
}
