// "Watch via topside server": one camera through the topside Janus (docs/scale-out.md). The
// vehicle pushes each camera's H.264 once to Janus's streaming plugin; this side watches that
// mountpoint with Debian's janus.js (served by scorpiond at /vendor/janus-gateway/janus.js).
// Same events as WebRtcTransport: `connected` with the first frame, `frame` with
// requestVideoFrameCallback's rtpTimestamp (on Janus's per-viewer clock: RtpOffsetEstimator
// below maps it back onto the vehicle's, which the detections' rtp_ts use), `fallback`
// when Janus cannot be reached, refuses, or shows nothing within `timeoutMs`.

import { watchVideoFrames } from './webrtc.js';

const JANUS_JS = '/vendor/janus-gateway/janus.js';
let janusReady = null;

/** The camera's mountpoint on the topside server, or null when there is none to watch. */
export function topsideMount(status, cameraId) {
  if (!status?.configured || status.state !== 'up') return null;
  const cam = (status.cameras ?? []).find((c) => c.camera === cameraId);
  if (!cam || !cam.created) return null;
  return { url: status.public_url, mountpoint: cam.mountpoint_id };
}

/** janus.js, loaded once as a classic script and initialised (it sets globalThis.Janus). */
export function loadJanus(doc = document) {
  if (janusReady) return janusReady;
  janusReady = new Promise((resolve, reject) => {
    const done = () => {
      const J = globalThis.Janus;
      if (!J) {
        reject(new Error(`${JANUS_JS} did not define Janus`));
        return;
      }
      // Debian's janus.js ships without webrtc-adapter: tell it the browser instead.
      J.init({
        debug: false,
        dependencies: J.useDefaultDependencies({ adapter: { browserDetails: { browser: 'chrome', version: 156 } } }),
        callback: () => resolve(J),
      });
    };
    if (globalThis.Janus) {
      done();
      return;
    }
    const s = doc.createElement('script');
    s.src = JANUS_JS;
    s.onload = done;
    s.onerror = () => reject(new Error(`${JANUS_JS} is missing on the vehicle (apt-get install libjs-janus-gateway)`));
    doc.head.append(s);
  }).catch((err) => {
    janusReady = null; // try again next time
    throw err;
  });
  return janusReady;
}

export class TopsideTransport extends EventTarget {
  /**
   * @param {object} o
   * @param {{url: string, mountpoint: number}} o.mount where to watch (topsideMount)
   * @param {HTMLVideoElement} o.video where the picture plays
   * @param {number} [o.timeoutMs] no first frame by then: fall back
   */
  constructor({ mount, video, timeoutMs = 8000, load = loadJanus }) {
    super();
    this.mount = mount;
    this.video = video;
    this.timeoutMs = timeoutMs;
    this.load = load;
    this.state = 'idle';
    this.frames = 0;
    this.firstFrameMs = null;
    this.janus = null;
    this.handle = null;
    this.timer = null;
  }

  async start() {
    this.state = 'starting';
    this.startedAt = performance.now();
    this.timer = setTimeout(() => {
      if (this.frames === 0) this.fail(`no picture from the topside server within ${this.timeoutMs / 1000} s`);
    }, this.timeoutMs);
    let J;
    try {
      J = await this.load();
    } catch (err) {
      this.fail(err.message ?? String(err));
      return;
    }
    if (this.state !== 'starting') return;
    this.janus = new J({
      server: this.mount.url,
      iceServers: [], // the tether has no internet: host candidates only
      success: () => this.attach(),
      error: (e) => this.fail(`the topside server at ${this.mount.url} is unreachable: ${e?.message ?? e}`),
      destroyed: () => {},
    });
  }

  attach() {
    if (this.state !== 'starting') return;
    const stream = new MediaStream();
    this.janus.attach({
      plugin: 'janus.plugin.streaming',
      success: (h) => {
        this.handle = h;
        h.send({ message: { request: 'watch', id: this.mount.mountpoint } });
      },
      error: (e) => this.fail(`the topside server has no streaming plugin: ${e}`),
      onmessage: (msg, jsep) => {
        if (msg?.error) {
          this.fail(`the topside server refused mountpoint ${this.mount.mountpoint}: ${msg.error}`);
          return;
        }
        if (!jsep) return;
        this.handle.createAnswer({
          jsep,
          tracks: [{ type: 'data' }], // receive only: nothing of ours is sent
          success: (answer) => this.handle.send({ message: { request: 'start' }, jsep: answer }),
          error: (e) => this.fail(`cannot answer the topside server: ${e?.message ?? e}`),
        });
      },
      onremotetrack: (track, _mid, on) => {
        if (!on || track.kind !== 'video') return;
        stream.addTrack(track);
        this.video.srcObject = stream;
        this.video.play?.().catch(() => {});
        watchVideoFrames(this.video, (meta) => this.onFrame(meta),
          () => this.state === 'stopped' || this.state === 'failed');
      },
      iceState: (s) => {
        if (s === 'failed') this.fail('the connection to the topside server failed');
      },
      hangup: () => this.fail('the topside server hung up'),
    });
  }

  onFrame(meta) {
    this.frames++;
    if (this.frames === 1) {
      clearTimeout(this.timer);
      this.state = 'connected';
      this.firstFrameMs = performance.now() - this.startedAt;
      this.dispatchEvent(new CustomEvent('connected', { detail: { firstFrameMs: this.firstFrameMs } }));
    }
    this.dispatchEvent(new CustomEvent('frame', { detail: { rtpTimestamp: meta?.rtpTimestamp, meta } }));
  }

  fail(reason) {
    if (this.state === 'failed' || this.state === 'stopped') return;
    this.stop();
    this.state = 'failed';
    this.dispatchEvent(new CustomEvent('fallback', { detail: { reason } }));
  }

  stop() {
    clearTimeout(this.timer);
    this.state = 'stopped';
    try {
      this.handle?.send({ message: { request: 'stop' } });
      this.handle?.hangup();
      this.janus?.destroy({ notifyDestroyed: false });
    } catch {
      // already gone
    }
    this.handle = null;
    this.janus = null;
    if (this.video) this.video.srcObject = null;
  }
}

const WRAP = 2 ** 32;

/**
 * Janus's streaming plugin restarts each viewer's RTP clock (its timestamps are the vehicle's
 * minus a per-viewer constant), so a frame's rtpTimestamp no longer equals its detections'
 * rtp_ts. The constant is found from the spacing: the offset that lines up the most recent
 * frames with the most recent detections (at least `minMatches` of them, within one tick, and
 * clearly better than any other offset) is the one; the frames' irregular spacing makes it
 * unique. Pure (numbers in, numbers out).
 */
export class RtpOffsetEstimator {
  constructor({ keep = 40, minMatches = 4 } = {}) {
    this.keep = keep;
    this.minMatches = minMatches;
    this.frames = [];
    this.detections = [];
    this.offset = null;
  }

  addFrame(ts) {
    if (!Number.isFinite(ts)) return;
    this.frames.push(ts);
    if (this.frames.length > this.keep) this.frames.shift();
  }

  addDetection(ts) {
    if (!Number.isFinite(ts)) return;
    this.detections.push(ts);
    if (this.detections.length > this.keep) this.detections.shift();
    if (this.offset === null) this.solve();
  }

  /** The vehicle's RTP time of a frame from Janus, or null while the offset is unknown. */
  map(ts) {
    if (this.offset === null || !Number.isFinite(ts)) return null;
    return (ts + this.offset) % WRAP;
  }

  solve() {
    const dets = new Set(this.detections);
    const hit = (v) => dets.has(v) || dets.has((v + 1) % WRAP) || dets.has((v + WRAP - 1) % WRAP);
    const score = new Map();
    for (const d of this.detections) {
      for (const f of this.frames) {
        const off = (((d - f) % WRAP) + WRAP) % WRAP;
        if (score.has(off)) continue;
        let n = 0;
        for (const g of this.frames) if (hit((g + off) % WRAP)) n++;
        score.set(off, n);
      }
    }
    let best = null;
    let bestN = 0;
    let second = 0;
    for (const [off, n] of score) {
      if (n > bestN) {
        if (best === null || Math.abs(off - best) > 1) second = bestN;
        best = off;
        bestN = n;
      } else if (n > second && Math.abs(off - best) > 1) {
        second = n;
      }
    }
    if (best !== null && bestN >= this.minMatches && bestN >= 2 * second) this.offset = best;
  }
}
