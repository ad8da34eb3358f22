// WebRTC video for one camera over the console's /ws (docs/protocol.md, "WebRTC"): the vehicle
// offers send-only H.264, this side answers and trickles candidates. The transport reports
// `connected` with the first decoded frame; no answer, no connection or no frame within
// `timeoutMs`, an error or a failed connection is a `fallback` (the view then plays MJPEG).
// Frames come with requestVideoFrameCallback's rtpTimestamp, which the vehicle keeps on the
// same 90 kHz clock as the detections' rtp_ts (timestamp-offset 0 from the frame's PTS).

// topside: through the topside server where there is one (docs/scale-out.md), like auto.
export const TRANSPORTS = Object.freeze(['auto', 'topside', 'webrtc', 'mjpeg']);
const RTP_WRAP = 2 ** 32;

/** auto and webrtc try WebRTC where the browser has it; mjpeg (or no RTCPeerConnection) does not. */
export function chooseTransport(preference, hasWebRtc) {
  const p = TRANSPORTS.includes(preference) ? preference : 'auto';
  if (p === 'mjpeg' || !hasWebRtc) return 'mjpeg';
  return 'webrtc';
}

/** Distance between two 32-bit RTP timestamps, modulo the wrap. */
export function rtpDistance(a, b) {
  const d = (((a - b) % RTP_WRAP) + RTP_WRAP) % RTP_WRAP;
  return Math.min(d, RTP_WRAP - d);
}

/**
 * The detections message of the frame with this RTP timestamp among `messages` (newest last),
 * or null. One tick of slack: the server computes rtp_ts from the PTS in microseconds and the
 * payloader in nanoseconds, which can round apart by one 90 kHz tick.
 */
export function detectionsForRtp(messages, rtpTimestamp, slack = 1) {
  if (!Number.isFinite(rtpTimestamp)) return null;
  let best = null;
  let bestD = slack + 1;
  for (const m of messages) {
    if (!Number.isFinite(m?.rtp_ts)) continue;
    const d = rtpDistance(m.rtp_ts, rtpTimestamp);
    if (d < bestD) {
      best = m;
      bestD = d;
    }
  }
  return best;
}

/**
 * Calls onFrame(meta) for every frame the <video> presents (requestVideoFrameCallback's
 * metadata, with its rtpTimestamp) until done() says so; where the browser lacks the callback,
 * once with null when it starts playing (frames play, overlays cannot be matched).
 */
export function watchVideoFrames(video, onFrame, done) {
  if (typeof video.requestVideoFrameCallback !== 'function') {
    video.addEventListener('playing', () => onFrame(null), { once: true });
    return;
  }
  const tick = (_now, meta) => {
    if (done()) return;
    onFrame(meta);
    video.requestVideoFrameCallback(tick);
  };
  video.requestVideoFrameCallback(tick);
}

export class WebRtcTransport extends EventTarget {
  /**
   * @param {object} o
   * @param {import('./connection.js').ConsoleClient} o.client the console's /ws client
   * @param {string} o.camera camera id
   * @param {HTMLVideoElement} o.video where the picture plays
   * @param {number} [o.timeoutMs] no first frame by then: fall back
   */
  constructor({ client, camera, video, timeoutMs = 3000, PeerConnection = globalThis.RTCPeerConnection }) {
    super();
    this.client = client;
    this.camera = camera;
    this.video = video;
    this.timeoutMs = timeoutMs;
    this.PeerConnection = PeerConnection;
    this.pc = null;
    this.state = 'idle';
    this.frames = 0;
    this.firstFrameMs = null;
    this.listeners = [];
    this.timer = null;
    this.pendingIce = [];
  }

  start() {
    this.stopPeer();
    this.state = 'starting';
    this.startedAt = performance.now();
    this.on('webrtc_sdp', (m) => this.onOffer(m));
    this.on('webrtc_ice', (m) => this.onRemoteIce(m));
    this.on('webrtc_state', (m) => {
      if (m.state === 'failed' || m.state === 'closed') this.fail(`the vehicle's peer is ${m.state}`);
    });
    this.on('problem', (p) => {
      if (/^(webrtc_|unknown_camera|not_started|bad_sdp|bad_candidate)/.test(p.code ?? '')) {
        this.fail(p.message ?? p.code);
      }
    });
    // A new /ws session means the vehicle dropped our peer with the old one: start again.
    this.on('welcome', () => {
      if (this.state !== 'failed' && this.state !== 'stopped') this.restart();
    });
    this.timer = setTimeout(() => {
      if (this.frames === 0) this.fail(`no WebRTC picture within ${this.timeoutMs / 1000} s`);
    }, this.timeoutMs);
    if (!this.client.send({ type: 'webrtc_start', camera: this.camera })) {
      this.fail('the link to the vehicle is down');
    }
  }

  restart() {
    this.stopPeer();
    this.client.send({ type: 'webrtc_start', camera: this.camera });
  }

  on(type, fn) {
    const h = (e) => {
      const d = e.detail;
      if (d && d.camera !== undefined && d.camera !== this.camera) return;
      fn(d);
    };
    this.client.addEventListener(type, h);
    this.listeners.push([type, h]);
  }

  async onOffer(msg) {
    if (msg.sdp?.type !== 'offer') return;
    try {
      this.stopPeer();
      // No STUN/TURN: the tether has no internet; host candidates are all there is.
      const pc = new this.PeerConnection({ iceServers: [], bundlePolicy: 'max-bundle' });
      this.pc = pc;
      pc.onicecandidate = (e) => {
        this.client.send({
          type: 'webrtc_ice',
          camera: this.camera,
          candidate: e.candidate ? e.candidate.candidate : '',
          sdpMLineIndex: e.candidate?.sdpMLineIndex ?? 0,
        });
      };
      pc.ontrack = (e) => {
        this.video.srcObject = e.streams[0] ?? new MediaStream([e.track]);
        this.video.play?.().catch(() => {});
        this.watchFrames();
      };
      pc.onconnectionstatechange = () => {
        this.dispatchEvent(new CustomEvent('peer-state', { detail: pc.connectionState }));
        if (pc.connectionState === 'failed') this.fail('the WebRTC connection failed');
      };
      await pc.setRemoteDescription(msg.sdp);
      for (const c of this.pendingIce.splice(0)) await pc.addIceCandidate(c).catch(() => {});
      const answer = await pc.createAnswer();
      await pc.setLocalDescription(answer);
      this.client.send({ type: 'webrtc_sdp', camera: this.camera, sdp: { type: 'answer', sdp: answer.sdp } });
    } catch (err) {
      this.fail(`cannot answer the vehicle's offer: ${err.message ?? err}`);
    }
  }

  async onRemoteIce(msg) {
    const c = { candidate: msg.candidate, sdpMLineIndex: msg.sdpMLineIndex };
    if (!this.pc || !this.pc.remoteDescription) {
      this.pendingIce.push(c);
      return;
    }
    await this.pc.addIceCandidate(c).catch(() => {});
  }

  watchFrames() {
    watchVideoFrames(this.video, (meta) => this.onFrame(meta),
      () => this.state === 'stopped' || this.state === 'failed');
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
    this.state = 'failed';
    this.stop(false);
    this.state = 'failed';
    this.dispatchEvent(new CustomEvent('fallback', { detail: { reason } }));
  }

  stopPeer() {
    this.pendingIce = [];
    if (this.pc) {
      this.pc.ontrack = this.pc.onicecandidate = this.pc.onconnectionstatechange = null;
      this.pc.close();
      this.pc = null;
    }
  }

  // Ends the peer here and on the vehicle (which would otherwise keep it until /ws closes).
  stop(tellVehicle = true) {
    clearTimeout(this.timer);
    for (const [type, h] of this.listeners) this.client.removeEventListener(type, h);
    this.listeners = [];
    this.stopPeer();
    if (tellVehicle) this.client.send({ type: 'webrtc_stop', camera: this.camera });
    if (this.video) this.video.srcObject = null;
    this.state = 'stopped';
  }
}
