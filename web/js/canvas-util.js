// Canvas sizing: draw in CSS pixels on a backing store scaled for the screen's pixel ratio.

/**
 * Resizes the canvas backing store to its displayed size and returns a context whose units
 * are CSS pixels, with the size it has; null while the canvas is not laid out.
 */
export function prepareCanvas(canvas) {
  const rect = canvas.getBoundingClientRect();
  const w = Math.max(0, Math.floor(rect.width));
  const h = Math.max(0, Math.floor(rect.height));
  if (w === 0 || h === 0) return null;
  const dpr = globalThis.devicePixelRatio || 1;
  const bw = Math.round(w * dpr);
  const bh = Math.round(h * dpr);
  if (canvas.width !== bw || canvas.height !== bh) {
    canvas.width = bw;
    canvas.height = bh;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  return { ctx, w, h };
}
