// Unit tests of the console's DOM-free logic (web/js), run by node without a browser:
//   node --test tests/browser/console-units.test.mjs
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import { AlertStore, alertsFromResponse, isProminent } from '../../web/js/alerts.js';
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
import { TrackHistory, fitView, niceStep } from '../../web/js/position-plot.js';
import { banners, currentStatus, pilotLabel } from '../../web/js/status-view.js';
import { readouts, setpointLabel } from '../../web/js/telemetry-view.js';
import { capacityCells, thrusterRow, wrenchRows } from '../../web/js/thruster-panel.js';
import { groupOf, stepFor, valueError, valueText } from '../../web/js/parameters-view.js';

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

describe('connection', () => {
  test('urls and names follow the protocol', () => {
    assert.equal(socketUrlFor({ protocol: 'http:', host: '10.0.0.2:8080' }), 'ws://10.0.0.2:8080/ws');
    assert.equal(socketUrlFor({ protocol: 'https:', host: 'rov' }), 'wss://rov/ws');
    assert.equal(cleanName('x'.repeat(80)).length, 64);
    assert.equal(cleanName('   '), 'console');
    assert.equal(backoffMs(0, () => 0.5), 250);
    assert.equal(backoffMs(10, () => 0.5), 4000);
  });

  test('hello, welcome, then inputs with strictly increasing seq', () => {
    const client = makeClient();
    client.start();
    try {
      const ws = SocketDouble.instances[0];
      ws.serverOpens();
      assert.deepEqual(ws.sent[0], { type: 'hello', protocol: '1.0', role: 'pilot', name: 'tester' });
      assert.equal(client.sendInput([0, 0, 0, 0], []), false, 'no input before welcome');
      ws.serverSends(welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: 1 }));
      assert.equal(client.link, Link.CONNECTED);
      assert.ok(client.isPilot);
      assert.ok(client.sendInput([0, 0, 0, -1], new Array(17).fill(0)));
      assert.ok(client.sendInput([0, 0, 0, -1], new Array(17).fill(0)));
      const inputs = ws.sent.filter((m) => m.type === 'input');
      assert.equal(inputs.length, 2);
      assert.ok(inputs[1].seq > inputs[0].seq);
      assert.equal(typeof inputs[0].t_client_ms, 'number');
    } finally {
      client.stop();
    }
  });

  test('commands resolve on their ack and reject with the server error', async () => {
    const client = makeClient();
    client.start();
    try {
      const ws = SocketDouble.instances[0];
      ws.serverOpens();
      ws.serverSends(welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: 1 }));
      const arm = client.arm();
      const armMsg = ws.sent.find((m) => m.type === 'arm');
      assert.ok(Number.isInteger(armMsg.id));
      ws.serverSends({ type: 'ack', id: armMsg.id, command: 'arm' });
      assert.equal((await arm).command, 'arm');

      const mode = client.setMode('warp');
      const modeMsg = ws.sent.find((m) => m.type === 'set_mode');
      ws.serverSends({ type: 'error', code: 'unknown_mode', message: 'no', field: 'mode', id: modeMsg.id });
      await assert.rejects(mode, (err) => err.code === 'unknown_mode' && err.field === 'mode');
    } finally {
      client.stop();
    }
  });

  test('a refused pilot hello leaves an observer that does not ask again', () => {
    const client = makeClient();
    client.start();
    try {
      const ws = SocketDouble.instances[0];
      ws.serverOpens();
      ws.serverSends({ type: 'error', code: 'pilot_taken', message: 'held by bob', field: '' });
      ws.serverSends(welcome('observer', { name: 'bob', via: 'ws', since_utc_us: 1 }));
      assert.equal(client.role, 'observer');
      assert.equal(client.isPilot, false);
      assert.equal(client.wantPilot, false);
      assert.equal(client.sendInput([0, 0, 0, 0], []), false);
      // Taking the lease later is a new pilot hello on the same socket.
      client.takePilot();
      assert.deepEqual(ws.sent.at(-1), { type: 'hello', protocol: '1.0', role: 'pilot', name: 'tester' });
      ws.serverSends(welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: 2 }));
      assert.ok(client.isPilot);
      assert.equal(SocketDouble.instances.length, 1, 'no reconnect was needed');
    } finally {
      client.stop();
    }
  });

  test('a state naming someone else ends this session being pilot', () => {
    const client = makeClient();
    client.start();
    try {
      const ws = SocketDouble.instances[0];
      ws.serverOpens();
      ws.serverSends(welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: 1 }));
      ws.serverSends({ type: 'state', armed: false, mode: 'manual', input_stale: true, pilot: null, t_mono_ns: 5, t_utc_us: 5 });
      assert.equal(client.isPilot, false);
    } finally {
      client.stop();
    }
  });

  test('a dropped socket reconnects, asks for pilot again and keeps seq increasing', async () => {
    const client = makeClient();
    client.start();
    try {
      const first = SocketDouble.instances[0];
      first.serverOpens();
      first.serverSends(welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: 1 }));
      client.sendInput([0, 0, 0, 0], []);
      const lastSeq = first.sent.filter((m) => m.type === 'input').at(-1).seq;
      first.serverCloses();
      assert.equal(client.link, Link.RECONNECTING);
      await new Promise((r) => setTimeout(r, 400));
      const second = SocketDouble.instances[1];
      assert.ok(second, 'a new socket was opened');
      second.serverOpens();
      assert.equal(second.sent[0].role, 'pilot');
      second.serverSends(welcome('pilot', { name: 'tester', via: 'ws', since_utc_us: 2 }));
      client.sendInput([0, 0, 0, 0], []);
      assert.ok(second.sent.find((m) => m.type === 'input').seq > lastSeq);
    } finally {
      client.stop();
    }
  });

  test('silence on an open socket is treated as a dead link', async () => {
    let now = 0;
    const client = makeClient({ now: () => now });
    client.start();
    try {
      const ws = SocketDouble.instances[0];
      ws.serverOpens();
      ws.serverSends(welcome('observer', null));
      now = 3500;
      await new Promise((r) => setTimeout(r, 300));
      assert.notEqual(client.link, Link.CONNECTED);
      assert.equal(ws.readyState, 3, 'the silent socket was closed');
    } finally {
      client.stop();
    }
  });
});

describe('status', () => {
  test('the newer of state and telemetry wins', () => {
    const state = { armed: true, mode: 'stabilize', pilot: null, input_stale: false, t_mono_ns: 200 };
    const older = { armed: false, mode: 'manual', t_mono_ns: 100, input: { stale: true } };
    const newer = { ...older, t_mono_ns: 300 };
    assert.equal(currentStatus(state, older).armed, true);
    assert.equal(currentStatus(state, newer).armed, false);
    assert.equal(currentStatus(null, newer).mode, 'manual');
  });
  test('pilot label is you, a name, or nobody', () => {
    assert.equal(pilotLabel({ name: 'bob' }, true), 'you');
    assert.equal(pilotLabel({ name: 'bob' }, false), 'bob');
    assert.equal(pilotLabel(null, false), 'nobody');
  });
  test('leak and stale input while armed raise banners', () => {
    const b = banners({
      link: 'connected',
      status: { leak: true, inputStale: true, armed: true },
      self: false,
      telemetryAgeMs: 50,
      prominentAlert: null,
    });
    assert.deepEqual(b.map((x) => x.kind), ['critical', 'warning']);
    const quiet = banners({
      link: 'connected',
      status: { leak: false, inputStale: true, armed: false },
      self: false,
      telemetryAgeMs: 50,
      prominentAlert: null,
    });
    assert.equal(quiet.length, 0, 'stale input of a disarmed vehicle is not news to an observer');
    const staleAlert = { code: 'input_stale', severity: 'critical', message: 'm' };
    const args = { link: 'connected', self: true, telemetryAgeMs: 50, prominentAlert: staleAlert };
    assert.equal(banners({ ...args, status: { inputStale: true, armed: true } }).length, 2);
    assert.equal(banners({ ...args, status: { inputStale: false, armed: true } }).length, 0, 'a resolved stale alert leaves the banner');
  });
});

describe('alerts', () => {
  test('alerts are de-duplicated by id and kept in time order', () => {
    const s = new AlertStore(3);
    const a = (id, t, code = 'x') => ({ id, t_mono_ns: t, code, severity: 'info', message: '' });
    assert.ok(s.add(a(1, 10)));
    assert.ok(!s.add(a(1, 10)));
    s.add(a(3, 30));
    s.add(a(2, 20));
    assert.deepEqual(s.newestFirst().map((x) => x.id), [3, 2, 1]);
    s.add(a(4, 40));
    assert.deepEqual(s.newestFirst().map((x) => x.id), [4, 3, 2]);
  });
  test('leak and stale alerts are prominent', () => {
    assert.ok(isProminent({ code: 'leak', severity: 'warning' }));
    assert.ok(isProminent({ code: 'input_stale', severity: 'warning' }));
    assert.ok(!isProminent({ code: 'mode', severity: 'info' }));
    assert.deepEqual(alertsFromResponse({ alerts: [1] }), [1]);
    assert.deepEqual(alertsFromResponse([2]), [2]);
  });
});

describe('position plot', () => {
  test('the track is decimated by distance and restarts when the clock goes back', () => {
    const h = new TrackHistory({ minStepM: 0.1 });
    h.add(0, 0, 0, 1);
    h.add(0.05, 0.01, 0, 1);
    h.add(0.1, 0.2, 0, 1);
    assert.equal(h.points.length, 2);
    h.add(0.2, 0.2, 0, 1, false);
    assert.equal(h.points.length, 2, 'invalid positions are not plotted');
    h.add(-5, 0, 0, 1);
    assert.equal(h.points.length, 1);
  });
  test('the view holds every point at equal scale', () => {
    const v = fitView({ minX: -10, maxX: 10, minY: 0, maxY: 2 }, 400, 300);
    assert.ok(20 * v.scale <= 300);
    assert.equal(v.cx, 0);
    assert.equal(v.cy, 1);
    assert.equal(niceStep(10), 2);
    assert.equal(niceStep(3), 0.5);
  });
});

describe('readouts', () => {
  test('telemetry becomes plain numbers for the id\'d elements', () => {
    const r = readouts({
      depth_m: 2.345,
      heading_deg: 359.96,
      pose: { x: 1.234, y: -0.5, z: 2.3, roll: 0.1, pitch: -0.05, yaw: 0 },
      position_valid: true,
    });
    assert.equal(r.depth, '2.35');
    assert.equal(r.heading, '0.0');
    assert.equal(r['pos-x'], '1.23');
    assert.equal(r['pos-y'], '-0.50');
    assert.equal(r.roll, '5.7');
    assert.equal(r.pitch, '-2.9');
    assert.equal(readouts({ position_valid: false, pose: { x: 1 } })['pos-x'], '\u2014');
  });
});

describe('thruster panel', () => {
  test('a row shows thrust %, PWM, current, saturation and the disabled state', () => {
    const r = thrusterRow({ output_pct: -37.4, pwm_us: 1388.2, current_a: 3.04, saturated: true, enabled: true, thrust_n: -9, command_n: -9.5 });
    assert.equal(r.pctText, '-37%');
    assert.equal(r.pwmText, '1388 \u00b5s');
    assert.equal(r.currentText, '3.0 A');
    assert.equal(r.saturated, true);
    const off = thrusterRow({ output_pct: 0, pwm_us: 1500, current_a: 0, saturated: false, enabled: false });
    assert.equal(off.enabled, false);
    assert.equal(off.pctText, 'off');
    assert.equal(thrusterRow({ output_pct: -0.3 }).pctText, '0%');
    assert.equal(thrusterRow({ output_pct: 250 }).pct, 100);
  });
  test('capacity is shown as % of nominal with a level', () => {
    const cells = capacityCells({ capacity_pct: [100, 71.2, 100, 40, 100, 99.9] });
    assert.deepEqual(cells.map((c) => c.text), ['100%', '71%', '100%', '40%', '100%', '100%']);
    assert.deepEqual(cells.map((c) => c.level), ['ok', 'warn', 'ok', 'bad', 'ok', 'ok']);
    assert.equal(capacityCells(undefined)[0].text, '\u2014');
  });
  test('demand vs achieved marks an axis that falls short by more than 5 % of capacity', () => {
    const rows = wrenchRows({ demand: [50, 0, 0, 0, 0, 3], achieved: [40, 0, 0, 0, 0, 3], capacity: [90, 90, 110, 36, 23, 24] });
    assert.equal(rows[0].demand, '50.0');
    assert.equal(rows[0].short, true);
    assert.equal(rows[5].short, false);
    assert.equal(rows[3].unit, 'N m');
  });
  test('the mode selector says what the mode holds', () => {
    assert.equal(setpointLabel({ mode: 'depth_hold', setpoints: { depth_held: true, depth_m: 2.345, heading_held: true, heading_deg: 370 } }), 'depth 2.35 m \u00b7 hdg 10.0\u00b0');
    assert.equal(setpointLabel({ mode: 'stabilize', setpoints: { heading_held: false } }), 'hdg: turning');
    assert.equal(
      setpointLabel({ mode: 'station_keep', setpoints: { position_held: true, north_m: 1.234, east_m: -0.5, nav_sigma_m: 0.031, depth_held: true, depth_m: 3, heading_held: true, heading_deg: 90, weathervane: true } }),
      'pos N 1.23 E -0.50 m \u00b10.03 \u00b7 depth 3.00 m \u00b7 hdg 90.0\u00b0 \u00b7 weathervane: bow into the current',
    );
    assert.equal(setpointLabel({ mode: 'station_keep', setpoints: { position_held: false, heading_held: false } }), 'pos: no estimate \u00b7 depth: moving \u00b7 hdg: turning');
    assert.equal(setpointLabel({ mode: 'incremental_thrust', wrench: { incremental_held: [20, 0, -3.25, 0, 0, 0], blending: true } }), 'holding X 20.0 Z -3.3 \u00b7 blending');
    assert.equal(setpointLabel({ mode: 'incremental_thrust', wrench: { incremental_held: [0, 0, 0, 0, 0, 0] } }), 'holding nothing');
  });
});

describe('parameter page', () => {
  const p = { name: 'control.dead_zone', unit: 'fraction', min: 0, max: 0.5, default: 0.08, value: 0.08 };
  test('what the pilot types is checked against the range before it is sent', () => {
    assert.equal(valueError(p, '0.2'), null);
    assert.equal(valueError(p, ' '), 'enter a number');
    assert.equal(valueError(p, 'abc'), '"abc" is not a number');
    assert.equal(valueError(p, '0.9'), 'allowed 0 to 0.5 fraction');
    assert.equal(valueError({ ...p, unit: '-' }, '2'), 'allowed 0 to 0.5');
  });
  test('groups, steps and values', () => {
    assert.equal(groupOf('pid.depth_kp'), 'pid');
    assert.equal(stepFor({ min: 0, max: 1000 }), '1');
    assert.equal(stepFor({ min: 0, max: 0.5 }), '0.001');
    assert.equal(valueText(0.1 + 0.2), '0.3');
    assert.equal(valueText(NaN), '\u2014');
  });
});
