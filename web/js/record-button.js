// The record button: full-quality recording on the vehicle (POST /api/v1/recordings, DELETE
// /api/v1/recordings/active), for the camera in the main view. Its state follows the vehicle:
// GET /api/v1/recordings on load, then the recording_* alerts every console receives. Without a
// button (the observer view) it only follows the state, for the HUD.

export class RecordButton {
  constructor(button, client, currentCamera) {
    this.button = button;
    this.client = client;
    this.currentCamera = currentCamera;
    this.active = new Map(); // camera -> recording name
    button?.addEventListener('click', () => this.toggle());
    client.addEventListener('alert', (e) => {
      if (String(e.detail?.code ?? '').startsWith('recording_')) this.refresh();
    });
    client.addEventListener('welcome', () => this.refresh());
    // The main view's camera is known only once the cameras have loaded, and changes on swap.
    setInterval(() => this.render(), 1000);
    this.refresh();
  }

  async refresh() {
    try {
      const r = await fetch('/api/v1/recordings', { cache: 'no-store' });
      const body = await r.json();
      this.active = new Map((body.active ?? []).map((a) => [a.camera, a.name]));
    } catch {
      // The button keeps its last state until the vehicle answers again.
    }
    this.render();
  }

  /** Whether the camera in the main view is being recorded. */
  recording() {
    const cam = this.currentCamera();
    return cam !== null && this.active.has(cam);
  }

  render() {
    if (!this.button) return;
    const cam = this.currentCamera();
    const name = cam ? this.active.get(cam) : undefined;
    this.button.disabled = !cam;
    this.button.dataset.recording = name ? 'true' : 'false';
    this.button.textContent = name ? '■ Stop rec' : '● Rec';
    this.button.title = name ? `recording ${name} on the vehicle` : 'record this camera on the vehicle';
  }

  async toggle() {
    const cam = this.currentCamera();
    if (!cam) return;
    this.button.disabled = true;
    try {
      const r = this.active.has(cam)
        ? await fetch(`/api/v1/recordings/active?camera=${encodeURIComponent(cam)}`, { method: 'DELETE' })
        : await fetch('/api/v1/recordings', {
            method: 'POST',
            headers: { 'content-type': 'application/json' },
            body: JSON.stringify({ camera: cam }),
          });
      if (!r.ok) {
        const body = await r.json().catch(() => ({}));
        this.button.dataset.error = body.error?.message ?? `HTTP ${r.status}`;
      } else {
        delete this.button.dataset.error;
      }
    } finally {
      await this.refresh();
    }
  }
}
