// WebSocket client for protocol 1.0 (docs/protocol.md): hello/welcome, commands with ids,
// telemetry/state/alert fan-out as DOM events, reconnect with backoff and a silence watchdog.

export const PROTOCOL_VERSION = '1.0';

export const Link = Object.freeze({
  CONNECTING: 'connecting',
  CONNECTED: 'connected',
  RECONNECTING: 'reconnecting',
  LOST: 'lost',
});

/** Reconnect delay for the n-th consecutive failure (0-based): 250 ms doubling to 4 s. */
export function backoffMs(attempt, random = Math.random) {
  const base = Math.min(4000, 250 * 2 ** Math.min(attempt, 4));
  // Jitter keeps several consoles from reconnecting in lock-step after the vehicle reboots.
  return Math.round(base * (0.8 + 0.4 * random()));
}

/** The WebSocket URL for the page the console was served from (ws: on http:, wss: on https:). */
export function socketUrlFor(loc) {
  const scheme = loc.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${loc.host}/ws`;
}

/** Names are shown to others and limited to 64 characters by the protocol. */
export function cleanName(name) {
  const trimmed = String(name ?? '').trim().slice(0, 64);
  return trimmed.length > 0 ? trimmed : 'console';
}

export class ConsoleClient extends EventTarget {
  /**
   * @param {object} opts
   * @param {string} opts.url WebSocket URL
   * @param {string} opts.name name shown to other consoles
   * @param {boolean} opts.wantPilot ask for the pilot lease in hello
   * @param {number} [opts.lostAfterMs] disconnected this long counts as "lost" (still retrying)
   * @param {number} [opts.commandTimeoutMs] a command without ack or error by then fails
   */
  constructor({
    url,
    name,
    wantPilot,
    lostAfterMs = 5000,
    commandTimeoutMs = 3000,
    WebSocketImpl = globalThis.WebSocket,
    now = () => performance.now(),
    wallMs = () => performance.timeOrigin + performance.now(),
  }) {
    super();
    this.url = url;
    this.name = cleanName(name);
    this.wantPilot = Boolean(wantPilot);
    this.lostAfterMs = lostAfterMs;
    this.commandTimeoutMs = commandTimeoutMs;
    this.WebSocketImpl = WebSocketImpl;
    this.now = now;
    this.wallMs = wallMs;

    this.ws = null;
    this.link = Link.CONNECTING;
    this.attempt = 0;
    this.reconnectTimer = null;
    this.watchTimer = null;
    this.disconnectedSince = null;
    this.lastRxMs = null;
    this.lastTelemetryRxMs = null;
    this.stopped = true;
    this.everWelcomed = false;

    this.welcome = null;
    this.role = null; // role granted by the server: 'pilot' | 'observer' | null before welcome
    this.telemetryHz = 20;
    this.inputTimeoutS = 0.5;
    this.state = null; // last `state` message (armed, mode, pilot, input_stale)
    this.telemetry = null; // last `telemetry` message
    this.lease = null; // last `pilot_lease` message: holder and the requests to pilot
    this.lastError = null;

    this.nextCommandId = 1;
    this.pending = new Map(); // id -> {command, resolve, reject, timer}
    // seq never restarts within a page, so it stays strictly increasing across reconnects.
    this.inputSeq = 0;
  }

  get isPilot() {
    return this.role === 'pilot' && this.isOpen;
  }

  get isOpen() {
    return this.ws !== null && this.ws.readyState === 1 && this.welcome !== null;
  }

  /** Milliseconds since the last telemetry message arrived (Infinity before the first one). */
  telemetryAgeMs() {
    return this.lastTelemetryRxMs === null ? Infinity : this.now() - this.lastTelemetryRxMs;
  }

  start() {
    if (!this.stopped) return;
    this.stopped = false;
    this.disconnectedSince = this.now();
    this.open();
    // A half-open TCP link (tether cut) never fires `close`; the watchdog notices the silence.
    this.watchTimer = setInterval(() => this.watch(), 250);
  }

  stop() {
    this.stopped = true;
    clearInterval(this.watchTimer);
    clearTimeout(this.reconnectTimer);
    this.dropSocket();
  }

  /**
   * Asks for the lease with a new pilot hello on the open socket (scorpiond answers a repeated
   * hello with a new welcome); when the link is down, the next connection's hello asks.
   */
  takePilot() {
    this.wantPilot = true;
    if (this.role === 'pilot') return;
    if (this.isOpen) this.sendHello();
  }

  releasePilot() {
    this.wantPilot = false;
    return this.command('release_pilot').then((ack) => {
      this.setRole('observer');
      return ack;
    });
  }

  /** Asks the pilot for the seat; the ack carries request_id, the outcome comes as pilot_answer. */
  requestPilot() {
    return this.command('request_pilot', { name: this.name });
  }

  /** The pilot's answer to a request: grant (the seat goes to its sender) or deny. */
  answerRequest(requestId, grant) {
    return this.command(grant ? 'grant_pilot' : 'deny_pilot', { request_id: requestId });
  }

  arm() {
    return this.command('arm');
  }

  disarm() {
    return this.command('disarm');
  }

  setMode(mode) {
    return this.command('set_mode', { mode });
  }

  /**
   * Sends one full gamepad snapshot; returns false when it was not sent (not pilot, not open,
   * or the socket is backed up, in which case a fresher snapshot follows anyway).
   */
  sendInput(axes, buttons) {
    if (!this.isPilot) return false;
    if (this.ws.bufferedAmount > 16384) return false;
    this.inputSeq += 1;
    return this.send({
      type: 'input',
      seq: this.inputSeq,
      t_client_ms: this.wallMs(),
      axes,
      buttons,
    });
  }

  /** Sends a command with an id; resolves with the ack, rejects with the error message. */
  command(type, fields = {}) {
    if (!this.isOpen) {
      return Promise.reject(makeError('not_connected', 'not connected to the vehicle'));
    }
    const id = this.nextCommandId++;
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.pending.delete(id);
        reject(makeError('timeout', `no answer to ${type} within ${this.commandTimeoutMs} ms`));
      }, this.commandTimeoutMs);
      this.pending.set(id, { command: type, resolve, reject, timer });
      if (!this.send({ type, id, ...fields })) {
        clearTimeout(timer);
        this.pending.delete(id);
        reject(makeError('not_connected', 'not connected to the vehicle'));
      }
    });
  }

  send(message) {
    if (this.ws === null || this.ws.readyState !== 1) return false;
    this.ws.send(JSON.stringify(message));
    return true;
  }

  sendHello() {
    return this.send({
      type: 'hello',
      protocol: PROTOCOL_VERSION,
      role: this.wantPilot ? 'pilot' : 'observer',
      name: this.name,
    });
  }

  // --- socket lifecycle -------------------------------------------------------------------

  open() {
    if (!this.everWelcomed) this.setLink(Link.CONNECTING);
    let ws;
    try {
      ws = new this.WebSocketImpl(this.url);
    } catch (err) {
      this.emit('problem', { code: 'socket', message: String(err) });
      this.scheduleReconnect();
      return;
    }
    this.ws = ws;
    ws.onopen = () => {
      this.lastRxMs = this.now();
      this.sendHello();
    };
    ws.onmessage = (ev) => this.receive(ev.data);
    ws.onclose = (ev) => {
      if (this.ws !== ws) return;
      this.emit('problem', { code: 'closed', message: `socket closed (${ev.code} ${ev.reason})` });
      this.dropSocket();
      this.scheduleReconnect();
    };
    ws.onerror = () => {
      // `close` always follows `error`; reconnecting is done there.
    };
  }

  /** Forgets the current socket without waiting for its close handshake. */
  dropSocket() {
    const ws = this.ws;
    const wasWelcomed = this.welcome !== null;
    this.ws = null;
    this.welcome = null;
    this.role = null;
    this.lease = null;
    // lastTelemetryRxMs is kept: while the link is down the age keeps growing on screen.
    for (const [id, p] of this.pending) {
      clearTimeout(p.timer);
      p.reject(makeError('not_connected', 'connection lost before the vehicle answered'));
      this.pending.delete(id);
    }
    if (ws !== null) {
      ws.onopen = ws.onmessage = ws.onclose = ws.onerror = null;
      try {
        ws.close();
      } catch {
        // Closing a socket that never opened throws in some browsers; it is gone either way.
      }
    }
    if (wasWelcomed) {
      this.disconnectedSince = this.now();
      this.emit('role', { role: null });
    }
    if (!this.stopped && this.everWelcomed && this.link !== Link.LOST) {
      this.setLink(Link.RECONNECTING);
    }
  }

  scheduleReconnect(delay = backoffMs(this.attempt)) {
    if (this.stopped) return;
    clearTimeout(this.reconnectTimer);
    this.attempt += 1;
    this.reconnectTimer = setTimeout(() => {
      this.reconnectTimer = null;
      if (!this.stopped && this.ws === null) this.open();
    }, delay);
  }

  watch() {
    const t = this.now();
    if (this.ws !== null && this.lastRxMs !== null) {
      // Telemetry comes at telemetry_hz (>= 1 Hz), so silence longer than this is a dead link.
      const silenceMs = Math.max(3000, 3500 / this.telemetryHz);
      if (t - this.lastRxMs > silenceMs) {
        this.emit('problem', { code: 'silent', message: `nothing received for ${silenceMs} ms` });
        this.dropSocket();
        this.scheduleReconnect(0);
      }
    }
    if (!this.isOpen && this.disconnectedSince !== null && this.link !== Link.LOST) {
      if (t - this.disconnectedSince > this.lostAfterMs) this.setLink(Link.LOST);
    }
    this.emit('tick', { telemetryAgeMs: this.telemetryAgeMs() });
  }

  // --- incoming messages ------------------------------------------------------------------

  receive(text) {
    this.lastRxMs = this.now();
    let msg;
    try {
      msg = JSON.parse(text);
    } catch {
      this.emit('problem', { code: 'bad_json', message: 'the vehicle sent text that is not JSON' });
      return;
    }
    if (msg === null || typeof msg !== 'object') return;
    switch (msg.type) {
      case 'welcome':
        this.onWelcome(msg);
        break;
      case 'telemetry':
        this.lastTelemetryRxMs = this.lastRxMs;
        this.telemetry = msg;
        this.emit('telemetry', msg);
        break;
      case 'state':
        this.onState(msg);
        break;
      case 'pilot_lease':
        this.onLease(msg);
        break;
      case 'pilot_answer':
        this.emit('pilot_answer', msg);
        break;
      case 'alert':
        this.emit('alert', msg);
        break;
      case 'alert_ack':
        this.emit('alert_ack', msg);
        break;
      case 'detections':
        this.emit('detections', msg);
        break;
      case 'photosphere':
        this.emit('photosphere', msg);
        break;
      case 'ack':
        this.onAck(msg);
        break;
      case 'error':
        this.onError(msg);
        break;
      default:
        // WebRTC signalling goes to the camera's transport (web/js/webrtc.js).
        if (typeof msg.type === 'string' && msg.type.startsWith('webrtc_')) this.emit(msg.type, msg);
        // Other unknown types come from a newer minor version of the server; ignoring them is safe.
        break;
    }
  }

  onWelcome(msg) {
    this.welcome = msg;
    this.everWelcomed = true;
    this.attempt = 0;
    this.disconnectedSince = null;
    if (Number.isFinite(msg.telemetry_hz) && msg.telemetry_hz > 0) this.telemetryHz = msg.telemetry_hz;
    if (Number.isFinite(msg.input_timeout_s)) this.inputTimeoutS = msg.input_timeout_s;
    if (msg.role === 'observer') this.wantPilot = false;
    this.setRole(msg.role === 'pilot' ? 'pilot' : 'observer');
    this.state = { ...(this.state ?? {}), pilot: msg.pilot ?? null };
    this.setLink(Link.CONNECTED);
    this.emit('welcome', msg);
    this.emit('state', this.state);
  }

  onState(msg) {
    this.state = msg;
    // Someone else holding the lease, or nobody, means this session is no longer the pilot.
    const mine = this.welcome?.name ?? this.name;
    if (this.role === 'pilot' && (msg.pilot === null || msg.pilot?.name !== mine)) {
      this.setRole('observer');
    }
    this.emit('state', msg);
  }

  onLease(msg) {
    this.lease = msg;
    // The holder is named by session, so a hand-over is seen even between equal names.
    const mine = this.welcome?.session;
    const holds = mine !== undefined && msg.pilot !== null && msg.pilot?.session === mine;
    if (holds && this.role !== 'pilot') {
      this.wantPilot = true; // a reconnect asks for the seat it was given
      this.setRole('pilot');
    } else if (!holds && this.role === 'pilot') {
      this.wantPilot = false;
      this.setRole('observer');
    }
    this.emit('pilot_lease', msg);
  }

  onAck(msg) {
    const p = this.pending.get(msg.id);
    if (p === undefined) return;
    clearTimeout(p.timer);
    this.pending.delete(msg.id);
    p.resolve(msg);
  }

  onError(msg) {
    this.lastError = msg;
    if (msg.code === 'pilot_taken' || msg.code === 'not_pilot') {
      // The session goes on as an observer; asking again would only repeat the refusal.
      this.wantPilot = false;
      if (this.role === 'pilot' || this.welcome !== null) this.setRole('observer');
    }
    const p = msg.id !== undefined && msg.id !== null ? this.pending.get(msg.id) : undefined;
    if (p !== undefined) {
      clearTimeout(p.timer);
      this.pending.delete(msg.id);
      p.reject(makeError(msg.code, msg.message, msg.field));
      return;
    }
    this.emit('problem', { code: msg.code, message: msg.message, field: msg.field });
  }

  // --- helpers ----------------------------------------------------------------------------

  setRole(role) {
    if (this.role === role) return;
    this.role = role;
    this.emit('role', { role });
  }

  setLink(link) {
    if (this.link === link) return;
    this.link = link;
    this.emit('link', { link });
  }

  emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }
}

function makeError(code, message, field = '') {
  const err = new Error(message);
  err.code = code;
  err.field = field;
  return err;
}
