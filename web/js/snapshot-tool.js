// The snapshot tool: the main view as the pilot sees it (frame and overlay, not the HUD) saved
// as a PNG by the browser, named after the camera and frame.

/** File name for a snapshot of `camera` frame `seq` taken at `date`. */
export function snapshotName(camera, seq, date) {
  const stamp = date.toISOString().replace(/[:]/g, '-').replace(/\.\d+Z$/, 'Z');
  return `scorpion-${camera || 'camera'}-${seq || 0}-${stamp}.png`;
}

export class SnapshotTool {
  /** view: the main VideoView; say(text, level): where the outcome is shown. */
  constructor(view, say) {
    this.view = view;
    this.say = say;
  }

  take() {
    const v = this.view;
    const video = v.el.querySelector('video.webrtc');
    const source = v.webrtc && video ? video : v.frameCanvas;
    const w = video && source === video ? video.videoWidth : source.width;
    const h = video && source === video ? video.videoHeight : source.height;
    if (!v.camera || !(w > 0 && h > 0)) {
      this.say('snapshot: no frame on screen yet', 'bad');
      return;
    }
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    const ctx = c.getContext('2d');
    ctx.drawImage(source, 0, 0, w, h);
    ctx.drawImage(v.overlayCanvas, 0, 0, w, h);
    const name = snapshotName(v.camera.id, v.seq, new Date());
    c.toBlob((blob) => {
      if (blob === null) {
        this.say('snapshot: the browser could not encode the PNG', 'bad');
        return;
      }
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = name;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
      v.el.dataset.snapshot = name;
      this.say(`snapshot saved as ${name}`, 'ok');
    }, 'image/png');
  }
}
