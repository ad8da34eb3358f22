// Unit tests of the console's input and link logic (format, keyboard, gamepad, input loop,
// connection) in web/js, run by node without a browser (the views: console-views-units):
//   node --test tests/browser/console-units.test.mjs
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import { ConsoleClient, Link, backoffMs, cleanName, socketUrlFor } from '../../web/js/connection.js';
import { angleDiffDeg, fixed, radToDegSigned, wrapDeg360 } from '../../web/js/format.js';
import { pickGamepad, snapshotFromGamepad } from '../../web/js/gamepad.js';
import {
  HEARTBEAT_MS,
  SendPolicy,
  TICK_MS,
  mergeSnapshot,
  snapshotsDiffer,
} from '../../web/js/input-loop.js';
import { AXIS, KeyboardSource, axesFromKeys } from '../../web/js/keyboard.js';

describe('format', () => {
  test('angles wrap into their display ranges', () => {
    assert.equal(wrapDeg360(-10), 350);
    assert.equal(wrapDeg360(725), 5);
    assert.equal(angleDiffDeg(1, 359), 2);
    assert.equal(angleDiffDeg(359, 1), -2);
    assert.ok(Math.abs(radToDegSigned(Math.PI / 2) - 90) < 1e-9);
    assert.ok(Math.abs(radToDegSigned(-0.5) - -28.6479) < 1e-3);
  });
  test('missing numbers show a dash, not NaN', () => {
    assert.equal(fixed(2.345, 2), '2.35');
    assert.equal(fixed(undefined, 2), '\u2014');
    assert.equal(fixed(NaN, 1), '\u2014');
  });
});

describe('keyboard', () => {
  test('keys map onto the default gamepad axes', () => {
    assert.deepEqual(axesFromKeys(new Set(['KeyW'])), [0, 0, 0, -1]);
    assert.deepEqual(axesFromKeys(new Set(['KeyF', 'KeyE'])), [1, 1, 0, 0]);
    assert.deepEqual(axesFromKeys(new Set(['KeyA', 'KeyR'])), [0, -1, -1, 0]);
    assert.equal(axesFromKeys(new Set(['KeyW', 'KeyS']))[AXIS.SURGE], 0);
    assert.equal(axesFromKeys(new Set(['KeyD']), true)[AXIS.SWAY], 0.5);
  });

  function fakeWindowAndDocument() {
    const win = new EventTarget();
    const doc = new EventTarget();
    doc.visibilityState = 'visible';
    return { win, doc };
  }
  const key = (type, code, extra = {}) =>
    Object.assign(new Event(type), { code, shiftKey: false, preventDefault() {}, ...extra });

  test('held keys are released on window blur', () => {
    const { win, doc } = fakeWindowAndDocument();
    const kb = new KeyboardSource({ win, doc });
    kb.attach();
    win.dispatchEvent(key('keydown', 'KeyW'));
    assert.deepEqual(kb.axes(), [0, 0, 0, -1]);
    win.dispatchEvent(new Event('blur'));
    assert.equal(kb.axes(), null);
  });

  test('X is held as button 3 (zero held thrust) and drives no axis', () => {
    const { win, doc } = fakeWindowAndDocument();
    const kb = new KeyboardSource({ win, doc });
    kb.attach();
    win.dispatchEvent(key('keydown', 'KeyX'));
    assert.equal(kb.axes(), null);
    assert.deepEqual(kb.buttons(), [3]);
    win.dispatchEvent(key('keyup', 'KeyX'));
    assert.deepEqual(kb.buttons(), []);
  });

  test('held keys are released when the page is hidden', () => {
    const { win, doc } = fakeWindowAndDocument();
    const kb = new KeyboardSource({ win, doc });
    kb.attach();
    win.dispatchEvent(key('keydown', 'KeyQ'));
    doc.visibilityState = 'hidden';
    doc.dispatchEvent(new Event('visibilitychange'));
    assert.equal(kb.axes(), null);
  });

  test('typing into a field does not drive, and Escape disarms', () => {
    const { win, doc } = fakeWindowAndDocument();
    let disarms = 0;
    const kb = new KeyboardSource({ win, doc, onDisarm: () => disarms++ });
    kb.attach();
    const input = { tagName: 'INPUT' };
    const ev = key('keydown', 'KeyW');
    Object.defineProperty(ev, 'target', { value: input });
    win.dispatchEvent(ev);
    assert.equal(kb.axes(), null);
    win.dispatchEvent(key('keydown', 'Escape'));
    assert.equal(disarms, 1);
  });
});

describe('gamepad', () => {
  test('the standard-mapping pad is preferred', () => {
    const a = { id: 'odd', mapping: '', connected: true };
    const b = { id: 'std', mapping: 'standard', connected: true };
    assert.equal(pickGamepad([null, a, b]).id, 'std');
    assert.equal(pickGamepad([a]).id, 'odd');
    assert.equal(pickGamepad([null, null]), null);
  });
  test('snapshots are clamped to the protocol ranges and sizes', () => {
    const pad = {
      axes: [0.5, NaN, -1.2, 1.0000001, ...new Array(20).fill(0.1)],
      buttons: [{ value: 1, pressed: true }, { value: 0, pressed: false }, { value: 2 }, ...new Array(40).fill({ value: 0 })],
    };
    const s = snapshotFromGamepad(pad);
    assert.equal(s.axes.length, 16);
    assert.equal(s.buttons.length, 32);
    assert.deepEqual(s.axes.slice(0, 4), [0.5, 0, -1, 1]);
    assert.deepEqual(s.buttons.slice(0, 3), [1, 0, 1]);
  });
});

describe('input loop', () => {
  test('a held key wins on its axis, the pad provides the rest', () => {
    const pad = { axes: [0.2, 0.3, 0.4, 0.5], buttons: new Array(17).fill(0) };
    const m = mergeSnapshot(pad, [0, 0, 0, -1]);
    assert.deepEqual(m.axes, [0.2, 0.3, 0.4, -1]);
    assert.equal(mergeSnapshot(pad, null, [3]).buttons[3], 1, 'a key held as button 3');
    const keysOnly = mergeSnapshot(null, [1, 0, 0, 0]);
    assert.equal(keysOnly.axes.length, 4);
    assert.equal(keysOnly.buttons.length, 17);
  });

  test('an unchanging snapshot still goes out at >= 20 Hz', () => {
    const policy = new SendPolicy();
    const snap = mergeSnapshot(null, null);
    let sent = 0;
    // Ticks as a 60 Hz rAF plus a 50 Hz timer would give them, for one second.
    const ticks = [];
    for (let t = 0; t < 1000; t += 1000 / 60) ticks.push(t);
    for (let t = 0; t < 1000; t += TICK_MS) ticks.push(t);
    ticks.sort((a, b) => a - b);
    for (const t of ticks) {
      if (policy.shouldSend(snap, t)) {
        policy.sent(snap, t);
        sent++;
      }
    }
    assert.ok(sent >= 20, `sent ${sent} in one second`);
    assert.ok(sent <= 1000 / HEARTBEAT_MS + 1, `sent ${sent}: no change should not flood`);
  });

  test('a change goes out at once, but not closer than the minimum gap', () => {
    const policy = new SendPolicy();
    const a = mergeSnapshot(null, null);
    const b = mergeSnapshot(null, [0, 0, 0, -1]);
    policy.sent(a, 0);
    assert.equal(policy.shouldSend(b, 5), false);
    assert.equal(policy.shouldSend(b, 12), true);
    assert.equal(policy.shouldSend(a, 12), false);
    assert.ok(snapshotsDiffer(a, b));
    assert.ok(!snapshotsDiffer(a, mergeSnapshot(null, null)));
  });
});

/** A stand-in for the browser's WebSocket object (not a server): records what is sent. */
class SocketDouble {
  static instances = [];
  constructor(url) {
    this.url = url;
    this.readyState = 0;
    this.sent = [];
    this.bufferedAmount = 0;
    SocketDouble.instances.push(this);
  }
  send(text) {
    this.sent.push(JSON.parse(text));
  }
  close() {
    this.readyState = 3;
  }
  serverOpens() {
    this.readyState = 1;
    this.onopen?.();
  }
  serverSends(msg) {
    this.onmessage?.({ data: JSON.stringify(msg) });
  }
  serverCloses() {
    this.readyState = 3;
    this.onclose?.({ code: 1006, reason: '' });
  }
}

function makeClient(opts = {}) {
  SocketDouble.instances = [];
  const client = new ConsoleClient({
    url: 'ws://rov.test/ws',
    name: 'tester',
    wantPilot: true,
    WebSocketImpl: SocketDouble,
    ...opts,
  });
  return client;
}

const welcome = (role, pilot) => ({
  type: 'welcome',
  protocol: '1.0',
  session: 's1',
  role,
  name: 'tester',
  pilot,
  telemetry_hz: 20,
  input_timeout_s: 0.5,
});

// Runs body(client, ws) with a started client whose first socket the server has opened; the
// client is stopped however the body ends.
async function withOpenClient(body, opts = {}) {
  const client = makeClient(opts);
  client.start();
  try {
    const ws = SocketDouble.instances[0];
    ws.serverOpens();
    await body(client, ws);
  } finally {
    client.stop();
  }
}
const pilotWelcome = (since) => welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: since });

describe('connection', () => {
  test('urls and names follow the protocol', () => {
    assert.equal(socketUrlFor({ protocol: 'http:', host: '10.0.0.2:8080' }), 'ws://10.0.0.2:8080/ws');
    assert.equal(socketUrlFor({ protocol: 'https:', host: 'rov' }), 'wss://rov/ws');
    assert.equal(cleanName('x'.repeat(80)).length, 64);
    assert.equal(cleanName('   '), 'console');
    assert.equal(backoffMs(0, () => 0.5), 250);
    assert.equal(backoffMs(10, () => 0.5), 4000);
  });

  test('hello, welcome, then inputs with strictly increasing seq', () =>
    withOpenClient(async (client, ws) => {
      assert.deepEqual(ws.sent[0], { type: 'hello', protocol: '1.0', role: 'pilot', name: 'tester' });
      assert.equal(client.sendInput([0, 0, 0, 0], []), false, 'no input before welcome');
      ws.serverSends(pilotWelcome(1));
      assert.equal(client.link, Link.CONNECTED);
      assert.ok(client.isPilot);
      assert.ok(client.sendInput([0, 0, 0, -1], new Array(17).fill(0)));
      assert.ok(client.sendInput([0, 0, 0, -1], new Array(17).fill(0)));
      const inputs = ws.sent.filter((m) => m.type === 'input');
      assert.equal(inputs.length, 2);
      assert.ok(inputs[1].seq > inputs[0].seq);
      assert.equal(typeof inputs[0].t_client_ms, 'number');
    }));

  test('commands resolve on their ack and reject with the server error', () =>
    withOpenClient(async (client, ws) => {
      ws.serverSends(pilotWelcome(1));
      const arm = client.arm();
      const armMsg = ws.sent.find((m) => m.type === 'arm');
      assert.ok(Number.isInteger(armMsg.id));
      ws.serverSends({ type: 'ack', id: armMsg.id, command: 'arm' });
      assert.equal((await arm).command, 'arm');

      const mode = client.setMode('warp');
      const modeMsg = ws.sent.find((m) => m.type === 'set_mode');
      ws.serverSends({ type: 'error', code: 'unknown_mode', message: 'no', field: 'mode', id: modeMsg.id });
      await assert.rejects(mode, (err) => err.code === 'unknown_mode' && err.field === 'mode');
    }));

  test('a refused pilot hello leaves an observer that does not ask again', () =>
    withOpenClient(async (client, ws) => {
      ws.serverSends({ type: 'error', code: 'pilot_taken', message: 'held by bob', field: '' });
      ws.serverSends(welcome('observer', { name: 'bob', via: 'ws', since_utc_us: 1 }));
      assert.equal(client.role, 'observer');
      assert.equal(client.isPilot, false);
      assert.equal(client.wantPilot, false);
      assert.equal(client.sendInput([0, 0, 0, 0], []), false);
      // Taking the lease later is a new pilot hello on the same socket.
      client.takePilot();
      assert.deepEqual(ws.sent.at(-1), { type: 'hello', protocol: '1.0', role: 'pilot', name: 'tester' });
      ws.serverSends(pilotWelcome(2));
      assert.ok(client.isPilot);
      assert.equal(SocketDouble.instances.length, 1, 'no reconnect was needed');
    }));

  test('pilot_lease names the holder by session: a grant makes this console the pilot, a hand-over ends it', () =>
    withOpenClient(async (client, ws) => {
      ws.serverSends(welcome('observer', { name: 'alice', via: 'ws', since_utc_us: 1 }));
      const lease = (pilot, requests = []) => ({ type: 'pilot_lease', pilot, requests, request_timeout_s: 30, lease_timeout_s: 30 });
      const alice = { name: 'alice', via: 'ws', since_utc_us: 1, session: 's9' };
      ws.serverSends(lease(alice, [{ id: 4, name: 'tester', via: 'ws', session: 's1', t_utc_us: 2, expires_utc_us: 30e6 }]));
      assert.equal(client.role, 'observer');
      assert.equal(client.lease.requests[0].id, 4);
      const asked = client.requestPilot();
      const msg = ws.sent.find((m) => m.type === 'request_pilot');
      ws.serverSends({ type: 'ack', id: msg.id, command: 'request_pilot', request_id: 4 });
      assert.equal((await asked).request_id, 4);
      const answers = [];
      client.addEventListener('pilot_answer', (e) => answers.push(e.detail.outcome));
      ws.serverSends({ type: 'pilot_answer', request_id: 4, outcome: 'granted', message: 'you are the pilot now' });
      ws.serverSends(lease({ name: 'tester', via: 'ws', since_utc_us: 3, session: 's1' }));
      assert.deepEqual(answers, ['granted']);
      assert.ok(client.isPilot, 'granted: this session holds the lease');
      assert.equal(client.wantPilot, true, 'a reconnect asks for the seat again');
      // Same name, other session: the seat went to another console.
      ws.serverSends(lease({ name: 'tester', via: 'ws', since_utc_us: 4, session: 's2' }));
      assert.equal(client.isPilot, false);
      assert.equal(client.wantPilot, false);
      const grant = client.answerRequest(7, true);
      const g = ws.sent.find((m) => m.type === 'grant_pilot');
      assert.equal(g.request_id, 7);
      ws.serverSends({ type: 'error', id: g.id, code: 'not_pilot', message: 'only the pilot answers', field: 'type' });
      await assert.rejects(grant, (err) => err.code === 'not_pilot');
      const deny = client.answerRequest(7, false);
      const d = ws.sent.at(-1);
      assert.deepEqual([d.type, d.request_id], ['deny_pilot', 7]);
      ws.serverSends({ type: 'ack', id: d.id, command: 'deny_pilot', request_id: 7 });
      await deny;
    }));

  test('a state naming someone else ends this session being pilot', () =>
    withOpenClient(async (client, ws) => {
      ws.serverSends(pilotWelcome(1));
      ws.serverSends({ type: 'state', armed: false, mode: 'manual', input_stale: true, pilot: null, t_mono_ns: 5, t_utc_us: 5 });
      assert.equal(client.isPilot, false);
    }));

  test('a dropped socket reconnects, asks for pilot again and keeps seq increasing', () =>
    withOpenClient(async (client, first) => {
      first.serverSends(pilotWelcome(1));
      client.sendInput([0, 0, 0, 0], []);
      const lastSeq = first.sent.filter((m) => m.type === 'input').at(-1).seq;
      first.serverCloses();
      assert.equal(client.link, Link.RECONNECTING);
      await new Promise((r) => setTimeout(r, 400));
      const second = SocketDouble.instances[1];
      assert.ok(second, 'a new socket was opened');
      second.serverOpens();
      assert.equal(second.sent[0].role, 'pilot');
      second.serverSends(pilotWelcome(2));
      client.sendInput([0, 0, 0, 0], []);
      assert.ok(second.sent.find((m) => m.type === 'input').seq > lastSeq);
    }));

  test('silence on an open socket is treated as a dead link', () => {
    let now = 0;
    return withOpenClient(async (client, ws) => {
      ws.serverSends(welcome('observer', null));
      now = 3500;
      await new Promise((r) => setTimeout(r, 300));
      assert.notEqual(client.link, Link.CONNECTED);
      assert.equal(ws.readyState, 3, 'the silent socket was closed');
    }, { now: () => now });
  });
});
