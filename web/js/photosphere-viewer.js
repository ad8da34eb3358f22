// The photosphere viewer: the equirectangular picture on the inside of a sphere (three.js,
// served by scorpiond at /vendor/three/), in a dialog over the console. Drag to look around,
// the wheel or a pinch to zoom; Escape or the close button ends it. What it shows is published
// as data-* on the dialog (heading, pitch, fov, loaded) for the tests.
import { SphereView } from './sphere-view.js';

const THREE_URL = '/vendor/three/three.module.js';

export class PhotosphereViewer {
  constructor(doc) {
    this.doc = doc;
    this.view = new SphereView();
    this.three = null;
    this.renderer = null;
    this.pointers = new Map();
    this.pinch = null;
    this.el = doc.createElement('div');
    this.el.className = 'sphere-viewer';
    this.el.id = 'photosphere-viewer';
    this.el.hidden = true;
    this.el.setAttribute('role', 'dialog');
    this.el.setAttribute('aria-label', 'photosphere viewer');
    this.el.innerHTML = `
      <div class="sphere-bar"><span class="sphere-title"></span>
        <span class="sphere-hint">drag to look around · wheel or pinch to zoom</span>
        <a class="sphere-download" download>download</a>
        <button type="button" class="sphere-close" aria-label="close the viewer">✕ close</button></div>
      <canvas class="sphere-canvas"></canvas>
      <div class="sphere-compass" aria-hidden="true"></div>
      <div class="sphere-message" hidden></div>`;
    doc.body.append(this.el);
    this.canvas = this.el.querySelector('.sphere-canvas');
    this.el.querySelector('.sphere-close').addEventListener('click', () => this.close());
    doc.defaultView.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && !this.el.hidden) this.close();
    });
    this.canvas.addEventListener('pointerdown', (e) => this.onDown(e));
    this.canvas.addEventListener('pointermove', (e) => this.onMove(e));
    for (const t of ['pointerup', 'pointercancel', 'pointerleave']) this.canvas.addEventListener(t, (e) => this.onUp(e));
    this.canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      this.view.wheel(e.deltaY);
      this.draw();
    }, { passive: false });
    new ResizeObserver(() => this.draw()).observe(this.canvas);
  }

  /** Opens the viewer on a photosphere ({id, url}). */
  async open(sphere) {
    this.el.hidden = false;
    this.el.dataset.loaded = 'false';
    this.el.dataset.id = sphere.id;
    this.el.querySelector('.sphere-title').textContent = `photosphere ${sphere.id}`;
    const dl = this.el.querySelector('.sphere-download');
    dl.href = sphere.url;
    dl.download = `scorpion-photosphere-${sphere.id}.jpg`;
    this.view = new SphereView();
    this.say('loading…');
    try {
      await this.ensureScene();
      const texture = await new Promise((resolve, reject) => {
        new this.three.TextureLoader().load(sphere.url, resolve, undefined,
          () => reject(new Error(`cannot load ${sphere.url}`)));
      });
      texture.colorSpace = this.three.SRGBColorSpace;
      if (this.mesh.material.map) this.mesh.material.map.dispose();
      this.mesh.material.map = texture;
      this.mesh.material.needsUpdate = true;
      this.say(null);
      this.el.dataset.loaded = 'true';
      this.draw();
    } catch (e) {
      this.say(`photosphere viewer: ${e.message}`);
    }
  }

  close() {
    this.el.hidden = true;
    this.pointers.clear();
    this.pinch = null;
  }

  say(text) {
    const m = this.el.querySelector('.sphere-message');
    m.hidden = text === null;
    if (text !== null) m.textContent = text;
  }

  async ensureScene() {
    if (this.renderer !== null) return;
    const THREE = await import(THREE_URL);
    this.three = THREE;
    // preserveDrawingBuffer: what is on screen can be read back (tests, screenshots).
    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(this.view.fovDeg, 1, 0.1, 1000);
    const geometry = new THREE.SphereGeometry(500, 96, 48);
    geometry.scale(-1, 1, 1);  // seen from the inside, not mirrored
    this.mesh = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: 0xffffff }));
    this.scene.add(this.mesh);
  }

  draw() {
    if (this.renderer === null || this.el.hidden) return;
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (w === 0 || h === 0) return;
    this.renderer.setPixelRatio(this.doc.defaultView.devicePixelRatio || 1);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.fov = this.view.fovDeg;
    this.camera.updateProjectionMatrix();
    const [x, y, z] = this.view.direction();
    this.camera.lookAt(x, y, z);
    this.renderer.render(this.scene, this.camera);
    const d = this.el.dataset;
    d.heading = this.view.headingDeg.toFixed(1);
    d.pitch = this.view.pitchDeg.toFixed(1);
    d.fov = this.view.fovDeg.toFixed(1);
    this.el.querySelector('.sphere-compass').textContent =
      `heading ${Math.round(this.view.headingDeg)}° · ${Math.round(this.view.pitchDeg)}° · fov ${Math.round(this.view.fovDeg)}°`;
  }

  onDown(e) {
    this.canvas.setPointerCapture?.(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (this.pointers.size === 2) this.pinch = this.spread();
  }

  onMove(e) {
    const last = this.pointers.get(e.pointerId);
    if (last === undefined) return;
    const now = { x: e.clientX, y: e.clientY };
    this.pointers.set(e.pointerId, now);
    if (this.pointers.size >= 2) {
      const s = this.spread();
      if (this.pinch > 0 && s > 0) this.view.zoom(s / this.pinch);
      this.pinch = s;
    } else {
      this.view.drag(now.x - last.x, now.y - last.y, this.canvas.clientHeight);
    }
    this.draw();
  }

  onUp(e) {
    this.pointers.delete(e.pointerId);
    if (this.pointers.size < 2) this.pinch = null;
  }

  spread() {
    const [a, b] = [...this.pointers.values()];
    return Math.hypot(a.x - b.x, a.y - b.y);
  }
}
