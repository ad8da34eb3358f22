// The video panel: two cameras (main large, the other small, swap), each a VideoView that
// draws its frames and the detections of the same frame on top. Transport: MJPEG through
// fetch() part parsing; WebRTC (with fallback to MJPEG) plugs in as another transport of
// VideoView (see VideoView.transport).

import { DetectionList, Highlight } from './detection-list.js';
import { DetectionStore, OverlayToggles, drawDetections } from './overlay.js';
import { MjpegReader } from './video-mjpeg.js';
import { RtpOffsetEstimator, TopsideTransport, topsideMount } from './topside.js';
import { WebRtcTransport, chooseTransport, detectionsForRtp } from './webrtc.js';

// What the path badge on a view says for each way the picture can come.
export const PATH_LABELS = Object.freeze({
  topside: 'via topside server',
  webrtc: 'direct WebRTC',
  mjpeg: 'MJPEG',
});

export class VideoView {
  // el: a .video-view element with a canvas.frame and a canvas.overlay inside.
  constructor(el, store, toggles, { transport = 'mjpeg', client = null } = {}) {
    this.el = el;
    this.frameCanvas = el.querySelector('canvas.frame');
    this.overlayCanvas = el.querySelector('canvas.overlay');
    this.label = el.querySelector('.video-label');
    // Which path the picture takes (topside server, direct WebRTC, MJPEG), and why not a
    // better one in its title.
    this.pathEl = el.querySelector('.video-path') ?? document.createElement('span');
    this.pathEl.className = 'video-path';
    if (!this.pathEl.parentNode) el.append(this.pathEl);
    this.topside = null; // GET /api/v1/janus (VideoPanel sets it)
    this.store = store;
    this.toggles = toggles;
    this.transport = transport;
    this.client = client;
    this.webrtc = null;
    this.rtpTs = null;
    this.highlight = null; // the detection list's (VideoPanel sets it)
    this.camera = null;
    this.reader = null;
    this.seq = 0;
    this.frames = 0;
    this.busy = false;
    this.lastFrameMs = null;
    // A picture that stops is said on the video itself (a camera lost, a stream restarting),
    // and the notice goes when frames come again.
    this.stallTimer = setInterval(() => this.checkStall(), 500);
  }

  checkStall() {
    if (this.camera === null || this.lastFrameMs === null) return;
    const silentS = (performance.now() - this.lastFrameMs) / 1000;
    const stalled = silentS >= 2;
    if (stalled) {
      this.el.dataset.stalled = 'true';
      this.label.textContent = `${this.camera.id}: no picture for ${Math.floor(silentS)} s (waiting for the camera)`;
    } else if (this.el.dataset.stalled === 'true') {
      delete this.el.dataset.stalled;
      delete this.el.dataset.problem;
      this.label.textContent = `${this.camera.id} ${this.camera.width}x${this.camera.height}`;
    }
  }

  show(camera) {
    if (this.camera?.id === camera?.id) return;
    this.reader?.stop();
    this.stopWebRtc();
    this.camera = camera;
    this.seq = 0;
    this.lastFrameMs = null;
    this.el.dataset.camera = camera?.id ?? '';
    this.label.textContent = camera ? `${camera.id} ${camera.width}x${camera.height}` : 'no camera';
    if (!camera) return;
    this.setAspect(camera.width, camera.height);
    if (camera.status === 'failed') {
      this.label.textContent = `${camera.id}: ${camera.error}`;
      this.el.dataset.problem = camera.error;
      return;
    }
    delete this.el.dataset.fallback;
    if (this.client && chooseTransport(this.transport, 'RTCPeerConnection' in globalThis) === 'webrtc') {
      // auto and topside watch through the topside server where it serves this camera.
      const mount = this.transport === 'webrtc' ? null : topsideMount(this.topside, camera.id);
      if (mount) {
        this.startWebRtc(camera, mount);
        return;
      }
      this.startWebRtc(camera);
      return;
    }
    this.startMjpeg(camera);
  }

  setPath(path) {
    this.el.dataset.transport = path;
    this.pathEl.dataset.path = path;
    this.pathEl.textContent = PATH_LABELS[path] ?? path;
    this.pathEl.title = this.el.dataset.fallback ? `fell back: ${this.el.dataset.fallback}` : '';
  }

  // WebRTC into a <video> over the frame canvas, through the topside server's mountpoint
  // when given one (falling back to direct WebRTC), else straight from the vehicle (falling
  // back to MJPEG).
  startWebRtc(camera, mount = null) {
    const video = document.createElement('video');
    video.className = 'webrtc';
    video.muted = true;
    video.autoplay = true;
    video.playsInline = true;
    this.el.prepend(video);
    this.setPath(mount ? 'topside' : 'webrtc');
    const t = mount
      ? new TopsideTransport({ mount, video })
      : new WebRtcTransport({ client: this.client, camera: camera.id, video });
    this.webrtc = t;
    // Through Janus the frames' RTP clock is the vehicle's minus a constant, learnt here.
    this.rtpOffset = mount ? new RtpOffsetEstimator() : null;
    t.addEventListener('connected', (e) => {
      this.el.dataset.firstFrameMs = String(Math.round(e.detail.firstFrameMs));
    });
    t.addEventListener('frame', (e) => {
      this.frames++;
      const raw = e.detail.rtpTimestamp ?? null;
      this.rtpOffset?.addFrame(raw);
      this.rtpTs = this.rtpOffset ? this.rtpOffset.map(raw) : raw;
      this.el.dataset.frames = String(this.frames);
      if (this.rtpTs !== null) this.el.dataset.rtpTs = String(this.rtpTs);
      // The frame's seq is known through its detections (same rtp_ts), when it has any.
      const d = detectionsForRtp(this.store.byCamera.get(camera.id)?.values() ?? [], this.rtpTs);
      if (d) {
        this.seq = d.seq;
        this.el.dataset.seq = String(d.seq);
        this.el.dataset.captureUs = String(d.t_capture_us);
        this.el.dataset.latencyMs = String(Math.round(Date.now() - d.t_capture_us / 1000));
      }
      const o = this.overlayCanvas;
      if (video.videoWidth && (o.width !== video.videoWidth || o.height !== video.videoHeight)) {
        o.width = video.videoWidth;
        o.height = video.videoHeight;
        this.setAspect(o.width, o.height);
      }
      this.redrawOverlay();
    });
    t.addEventListener('fallback', (e) => {
      if (this.webrtc !== t) return;
      this.stopWebRtc(false);
      const before = this.el.dataset.fallback;
      this.el.dataset.fallback = before ? `${before}; ${e.detail.reason}` : e.detail.reason;
      if (mount) this.startWebRtc(camera);
      else this.startMjpeg(camera);
    });
    t.start();
  }

  stopWebRtc(tellVehicle = true) {
    if (!this.webrtc) return;
    const t = this.webrtc;
    this.webrtc = null;
    t.stop(tellVehicle && t.state !== 'failed');
    t.video?.remove();
    this.rtpTs = null;
  }

  startMjpeg(camera) {
    this.setPath('mjpeg');
    this.reader = new MjpegReader(camera.streams.mjpeg, (f) => this.onFrame(f), (why) => {
      this.el.dataset.problem = why;
      this.label.textContent = `${camera.id}: ${why}`;
    });
    this.reader.start();
  }

  async onFrame(f) {
    // Newest wins here too: a frame that arrives while the last one decodes replaces it.
    this.pending = f;
    if (this.busy) return;
    this.busy = true;
    while (this.pending) {
      const frame = this.pending;
      this.pending = null;
      try {
        const bmp = await createImageBitmap(new Blob([frame.jpeg], { type: 'image/jpeg' }));
        const c = this.frameCanvas;
        if (c.width !== bmp.width || c.height !== bmp.height) {
          c.width = bmp.width;
          c.height = bmp.height;
          this.overlayCanvas.width = bmp.width;
          this.overlayCanvas.height = bmp.height;
          this.setAspect(bmp.width, bmp.height);
        }
        c.getContext('2d').drawImage(bmp, 0, 0);
        bmp.close();
        this.seq = frame.seq;
        this.frames++;
        this.lastFrameMs = performance.now();
        this.el.dataset.seq = String(frame.seq);
        this.el.dataset.frames = String(this.frames);
        this.el.dataset.captureUs = String(frame.captureUs);
        this.el.dataset.latencyMs = String(Math.round(Date.now() - frame.captureUs / 1000));
        this.redrawOverlay();
      } catch (err) {
        this.el.dataset.problem = `cannot decode a frame: ${err}`;
      }
    }
    this.busy = false;
  }

  // The layout keeps the view at its camera's aspect (cockpit.css reads --ar).
  setAspect(w, h) {
    if (w > 0 && h > 0) this.el.style.setProperty('--ar', (w / h).toFixed(4));
  }

  redrawOverlay() {
    if (!this.camera) return;
    // WebRTC frames are matched by RTP time (the detections' rtp_ts), MJPEG parts by seq.
    const msg = this.webrtc
      ? detectionsForRtp(this.store.byCamera.get(this.camera.id)?.values() ?? [], this.rtpTs)
      : this.store.forFrame(this.camera.id, this.seq);
    const n = drawDetections(this.overlayCanvas.getContext('2d'), msg, this.toggles,
      this.overlayCanvas.width, this.overlayCanvas.height, this.highlight);
    this.el.dataset.overlaySeq = msg ? String(msg.seq) : '';
    // How often a frame has found its own detections (for the tests: sync proven, not sampled).
    if (msg) this.el.dataset.overlayMatches = String((this.overlayMatches = (this.overlayMatches ?? 0) + 1));
    this.el.dataset.overlayDrawn = String(n);
    // How many drawn objects the detection list's highlight picked (0 or 1).
    this.el.dataset.overlayHighlighted = String(
      msg?.objects.filter((o) => this.toggles.shows(o) && this.highlight?.matches(msg.camera, o)).length ?? 0);
  }

  stop() {
    this.reader?.stop();
    this.stopWebRtc();
  }
}

const TRANSPORT_KEY = 'scorpion.console.video';

// ?video=auto|webrtc|mjpeg wins, then the remembered choice, then auto (WebRTC, MJPEG fallback).
function videoTransportPreference() {
  const fromUrl = new URLSearchParams(location.search).get('video');
  if (fromUrl) return fromUrl;
  try {
    return localStorage.getItem(TRANSPORT_KEY) ?? 'auto';
  } catch {
    return 'auto';
  }
}

// localStorage, or null where the browser refuses it (then nothing is remembered).
export function browserStorage() {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

export class VideoPanel {
  constructor(root, client) {
    this.root = root;
    this.store = new DetectionStore();
    this.toggles = new OverlayToggles(browserStorage());
    const transport = videoTransportPreference();
    this.main = new VideoView(root.querySelector('#video-main'), this.store, this.toggles, { transport, client });
    this.small = new VideoView(root.querySelector('#video-small'), this.store, this.toggles, { transport, client });
    this.transportSelect = root.querySelector('#video-transport');
    if (this.transportSelect) {
      this.transportSelect.value = transport;
      this.transportSelect.addEventListener('change', () => this.setTransport(this.transportSelect.value));
    }
    this.togglesEl = document.getElementById('overlay-toggles');
    this.highlight = new Highlight();
    this.main.highlight = this.small.highlight = this.highlight;
    const listEl = document.getElementById('detections');
    if (listEl) {
      this.list = new DetectionList(listEl, client, {
        highlight: this.highlight,
        shows: (o) => this.toggles.shows(o),
        redraw: () => this.redrawOverlays(),
        fetchJson: async (p) => {
          const r = await fetch(p, { cache: 'no-store' });
          if (!r.ok) throw new Error(`${p} answered ${r.status}`);
          return r.json();
        },
      });
    }
    this.cameras = [];
    this.topside = null;
    client.addEventListener('detections', (e) => this.onDetections(e.detail));
    root.querySelector('#video-swap')?.addEventListener('click', () => this.swap());
    window.addEventListener('pagehide', () => {
      this.main.stop();
      this.small.stop();
    });
    this.load();
  }

  async load() {
    try {
      const r = await fetch('/api/v1/cameras', { cache: 'no-store' });
      this.cameras = (await r.json()).cameras ?? [];
    } catch {
      this.cameras = [];
    }
    this.root.dataset.cameras = String(this.cameras.length);
    if (this.cameras.length === 0) {
      this.root.querySelector('#video-main .video-label').textContent = 'no cameras configured';
      return;
    }
    // The topside server, when the vehicle has one: asked before the first picture starts.
    try {
      const r = await fetch('/api/v1/janus', { cache: 'no-store' });
      this.topside = r.ok ? await r.json() : null;
    } catch {
      this.topside = null;
    }
    this.main.topside = this.small.topside = this.topside;
    this.root.dataset.topside = this.topside?.configured ? (this.topside.state ?? 'down') : 'none';
    const option = this.transportSelect?.querySelector('option[value="topside"]');
    if (option) option.hidden = !this.topside?.configured;
    const pick = (id) => this.cameras.find((c) => c.id === id);
    const mainCam = pick('front') ?? this.cameras[0];
    const smallCam = pick('wide') ?? this.cameras.find((c) => c !== mainCam) ?? null;
    this.main.show(mainCam);
    this.small.show(smallCam);
  }

  // auto/webrtc/mjpeg for both views, remembered in this browser.
  setTransport(t) {
    try {
      localStorage.setItem(TRANSPORT_KEY, t);
    } catch {
      // Not remembered: the choice holds for this page only.
    }
    const a = this.main.camera;
    const b = this.small.camera;
    this.main.show(null);
    this.small.show(null);
    this.main.transport = this.small.transport = t;
    this.main.show(a);
    this.small.show(b);
  }

  swap() {
    const a = this.main.camera;
    const b = this.small.camera;
    this.main.show(null);
    this.small.show(null);
    this.main.show(b);
    this.small.show(a);
  }

  onDetections(msg) {
    const before = this.store.classes.size + this.store.detectors.size;
    this.store.add(msg);
    if (this.store.classes.size + this.store.detectors.size !== before) this.renderToggles();
    for (const v of [this.main, this.small]) {
      if (v.camera?.id === msg.camera) v.rtpOffset?.addDetection(msg.rtp_ts);
      if (v.camera?.id === msg.camera && (v.webrtc ? v.rtpTs !== null : v.seq === msg.seq)) v.redrawOverlay();
    }
  }

  redrawOverlays() {
    this.main.redrawOverlay();
    this.small.redrawOverlay();
  }

  // One checkbox per detector (data-detector), then per class (data-cls) within them.
  renderToggles() {
    this.togglesEl.textContent = '';
    const group = (title, names, key, isOn, set) => {
      if (names.length === 0) return;
      const span = document.createElement('span');
      span.className = 'toggle-group';
      span.dataset.group = key;
      span.append(title);
      for (const name of names) {
        const label = document.createElement('label');
        const box = document.createElement('input');
        box.type = 'checkbox';
        box.checked = isOn(name);
        box.dataset[key] = name;
        box.addEventListener('change', () => {
          set(name, box.checked);
          this.redrawOverlays();
          if (this.list) this.list.dirty = true;
        });
        label.append(box, ` ${name}`);
        span.append(label);
      }
      this.togglesEl.append(span);
    };
    group('detectors:', [...this.store.detectors].sort(), 'detector', (d) => this.toggles.detectorShown(d),
      (d, on) => this.toggles.setDetector(d, on));
    group('classes:', [...this.store.classes].sort(), 'cls', (c) => this.toggles.shown(c),
      (c, on) => this.toggles.set(c, on));
  }
}
