// Faults on demand (server/faults) and the alert path (server/alerts) end to end: injected over
// REST and /ws into the real scorpiond's simulator, seen by a pilot and an observer as alerts
// with code, severity and what to do, repeated until the pilot acknowledges, cleared by rule.
// Cameras and the tether too. Bad requests get an error naming the field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import WebSocket from 'ws';
import { serverForFile } from './lib/file-server.mjs';
import { openMjpeg } from './lib/mjpeg.mjs';
import { armedPilot as armedPilotOf, pushInput, rest, sleep, waitFor } from './lib/scorpiond.mjs';

const dir = mkdtempSync(path.join(tmpdir(), 'faults-'));
const config = path.join(dir, 'config.json');
// Repeats every second so that the test sees two without waiting the default 5 s.
writeFileSync(config, JSON.stringify({ alerts: { repeat_s: 1 } }));
const server = serverForFile(['--config', config]);

// A pilot with its input streaming at rest (commands ids 1 and 2 used), armed in manual.
const armedPilot = (name) => armedPilotOf(server, name, 'manual');

test('the catalogue lists every fault with its parameters, none in force', async () => {
  const r = await rest(server.url, 'GET', '/sim/faults');
  assert.equal(r.status, 200);
  assert.equal(r.json.available, true);
  const names = r.json.faults.map((f) => f.name);
  for (const n of ['leak', 'depth_frozen', 'depth_noisy', 'imu_drift', 'dvl_dropout', 'usbl_dropout', 'thruster_failure',
    'thruster_reduced', 'voltage_sag', 'over_current', 'hull_heating', 'camera_frozen', 'camera_lost', 'tether_drop',
    'tether_delay']) {
    assert.ok(names.includes(n), `${n} listed`);
  }
  const leak = r.json.faults.find((f) => f.name === 'leak');
  assert.deepEqual(leak.params.map((p) => p.name), ['pressure_rise_pa_per_s', 'probe_delay_s']);
  assert.ok(r.json.faults.every((f) => f.active === false));
});

test('bad fault requests name the field and change nothing', async () => {
  let r = await rest(server.url, 'PUT', '/sim/faults/flood');
  assert.equal(r.status, 404);
  assert.match(r.json.error.message, /no fault 'flood'.*leak/);
  r = await rest(server.url, 'PUT', '/sim/faults/thruster_failure', { body: { params: { thruster: 2.5 } } });
  assert.equal(r.status, 400);
  assert.equal(r.json.error.field, 'params');
  assert.match(r.json.error.message, /thruster must be a whole number from 0 to 11/);
  r = await rest(server.url, 'PUT', '/sim/faults/thruster_failure', { body: { params: { thruster: 9 } } });
  assert.equal(r.status, 400, 'the layout has 8 thrusters');
  assert.equal(r.json.error.code, 'bad_fault');
  r = await rest(server.url, 'PUT', '/sim/faults/leak', { body: { params: { rate: 3 } } });
  assert.equal(r.status, 400);
  assert.equal(r.json.error.field, 'params.rate');
  assert.match(r.json.error.message, /pressure_rise_pa_per_s, probe_delay_s/);
  r = await rest(server.url, 'PUT', '/sim/faults/camera_lost', { body: {} });
  assert.equal(r.status, 400);
  assert.equal(r.json.error.field, 'camera');
  r = await rest(server.url, 'PUT', '/sim/faults/camera_lost', { body: { camera: 'aft' } });
  assert.equal(r.status, 404);
  r = await rest(server.url, 'PUT', '/sim/faults/leak', { raw: '{"params": ' });
  assert.equal(r.status, 400);
  assert.equal(r.json.error.code, 'bad_json');
  r = await rest(server.url, 'POST', '/sim/faults/leak');
  assert.equal(r.status, 405);
  const after = await rest(server.url, 'GET', '/sim/faults');
  assert.ok(after.json.faults.every((f) => f.active === false));
});

test('a leak reaches pilot and observer, repeats until the pilot acknowledges, and clears when dry', async () => {
  const pilot = await server.client();
  await pilot.hello('pilot', 'skipper');
  const push = pushInput(pilot, [0, 0, 0, 0]);
  const obs = await server.client();
  await obs.hello('observer', 'bridge');
  const at = obs.mark();
  const t0 = Date.now();
  const r = await rest(server.url, 'PUT', '/sim/faults/leak', { body: { params: { probe_delay_s: 0 } } });
  assert.equal(r.status, 200);
  assert.equal(r.json.faults.find((f) => f.name === 'leak').active, true);
  const isLeak = (m) => m.type === 'alert' && m.code === 'leak' && m.active === true;
  const seen = await obs.next(isLeak, 3000, { fromIndex: at });
  const onPilot = await pilot.next((m) => isLeak(m) && m.id === seen.id, 3000);
  assert.equal(seen.severity, 'critical');
  assert.equal(seen.requires_ack, true);
  assert.match(seen.message, /surface now and recover/);
  // The probe's 200 ms debounce, and the rest of the path on a loaded machine.
  assert.ok(seen._rx - t0 >= 150, `leak after ${seen._rx - t0} ms: not before the debounce`);
  assert.ok(onPilot._rx - t0 < 3000);
  // Unacknowledged: announced again (repeat_s 1 here).
  const again = await obs.next((m) => isLeak(m) && m.repeat >= 1, 3000, { fromIndex: at });
  assert.equal(again.id, seen.id);
  // An observer may not acknowledge; the pilot does, and every console is told.
  obs.send({ type: 'ack_alert', id: 5, alert_id: seen.id });
  const refused = await obs.next((m) => m.type === 'error' && m.id === 5);
  assert.equal(refused.code, 'not_pilot');
  pilot.send({ type: 'ack_alert', id: 6, alert_id: seen.id });
  await pilot.next((m) => m.type === 'ack' && m.id === 6);
  const ack = await obs.next((m) => m.type === 'alert_ack' && m.alert_id === seen.id, 2000, { fromIndex: at });
  assert.equal(ack.by, 'skipper');
  const quietFrom = obs.mark();
  await sleep(1500);
  assert.equal(obs.messages.slice(quietFrom).filter((m) => isLeak(m) && m.repeat !== undefined).length, 0,
    'no repeats once acknowledged');
  const list = await rest(server.url, 'GET', '/alerts');
  const active = list.json.active.find((a) => a.code === 'leak');
  assert.equal(active.acknowledged, true);
  assert.equal(active.acknowledged_by, 'skipper');
  // Acknowledging again is not needed; an unknown id is named.
  pilot.send({ type: 'ack_alert', id: 7, alert_id: 999999 });
  assert.equal((await pilot.next((m) => m.type === 'error' && m.id === 7)).code, 'unknown_alert');
  // The humidity climbs with it.
  const tel = await obs.next((m) => m.type === 'telemetry' && m.internal.humidity_pct > 36, 5000, { fromIndex: at });
  assert.ok(tel.leak);
  // Repaired: the probe dries for 2 s, then the leak clears on every console.
  const c = obs.mark();
  assert.equal((await rest(server.url, 'DELETE', '/sim/faults/leak')).status, 200);
  const cleared = await obs.next((m) => m.type === 'alert' && m.code === 'leak' && m.active === false, 5000,
    { fromIndex: c });
  assert.equal(cleared.severity, 'info');
  const after = await rest(server.url, 'GET', '/alerts');
  assert.equal(after.json.active.find((a) => a.code === 'leak'), undefined);
  push.stop();
  await pilot.close(); // the seat is free for the next test's pilot
});

test('a thruster failing under a pilot who drives is found and named; set_fault over /ws', async () => {
  const { pilot, push } = await armedPilot('driver');
  push.axes = [0, 0, 0, -0.6];
  await pilot.next((m) => m.type === 'telemetry' && Math.abs(m.thrusters[0].command_n) > 5);
  pilot.send({ type: 'set_fault', id: 3, fault: 'thruster_failure', params: { thruster: 0 } });
  await pilot.next((m) => m.type === 'ack' && m.id === 3);
  const a = await pilot.next((m) => m.type === 'alert' && m.code === 'thruster_0' && m.active, 4000);
  assert.equal(a.severity, 'critical');
  assert.match(a.message, /thruster 0 delivers no thrust.*disable it/);
  pilot.send({ type: 'set_fault', id: 4, fault: 'thruster_failure', params: { thruster: 'x' } });
  const bad = await pilot.next((m) => m.type === 'error' && m.id === 4);
  assert.equal(bad.field, 'params.thruster');
  pilot.send({ type: 'clear_fault', id: 5, fault: 'thruster_failure' });
  await pilot.next((m) => m.type === 'ack' && m.id === 5);
  pilot.send({ type: 'disarm', id: 6 });
  await pilot.next((m) => m.type === 'ack' && m.id === 6);
  push.stop();
  await pilot.close();
});

test('an observer cannot inject faults', async () => {
  const obs = await server.client();
  await obs.hello('observer', 'student');
  obs.send({ type: 'set_fault', id: 1, fault: 'leak' });
  const e = await obs.next((m) => m.type === 'error' && m.id === 1);
  assert.equal(e.code, 'not_pilot');
});

test('a camera that dies is reported and comes back without anything restarted by hand', async () => {
  const obs = await server.client();
  await obs.hello('observer', 'camwatch');
  const port = new URL(server.url).port;
  const stream = openMjpeg(Number(port), '/video/front.mjpg');
  await waitFor(async () => ({ ok: stream.parts.length >= 3 }), 5000, 'MJPEG frames before the fault');
  const at = obs.mark();
  assert.equal((await rest(server.url, 'PUT', '/sim/faults/camera_lost', { body: { camera: 'front' } })).status, 200);
  const stalled = await obs.next((m) => m.type === 'alert' && m.code === 'camera_stalled', 8000, { fromIndex: at });
  assert.match(stalled.message, /front/);
  const n = stream.parts.length;
  await sleep(500);
  assert.ok(stream.parts.length - n <= 1, 'no new frames while the camera is lost');
  assert.equal((await rest(server.url, 'DELETE', '/sim/faults/camera_lost')).status, 200);
  await obs.next((m) => m.type === 'alert' && m.code === 'camera_recovered', 15000, { fromIndex: at });
  await waitFor(async () => ({ ok: stream.parts.length >= n + 5 }), 10000, 'MJPEG frames again on the same connection');
  stream.close();
});

test('a frozen camera keeps sending the same picture, and moving the vehicle shows it up', async () => {
  const port = Number(new URL(server.url).port);
  // Frozen on the simulator's stand-in ("preparing the seabed", plain water) there is nothing a
  // move could show up: the seabed takes 20 s and more to build under a sanitizer.
  await waitFor(async () => {
    const r = await rest(server.url, 'GET', '/cameras/wide');
    return { ok: r.json.scene === 'ready', scene: r.json.scene };
  }, 90000, "the wide camera's scene ready", 250);
  const { pilot, push } = await armedPilot('turner');
  const at = pilot.mark();
  assert.equal((await rest(server.url, 'PUT', '/sim/faults/camera_frozen', { body: { camera: 'wide' } })).status, 200);
  await sleep(300);
  const stream = openMjpeg(port, '/video/wide.mjpg');
  await waitFor(async () => ({ ok: stream.parts.length >= 6 }), 5000, 'frames from the frozen camera');
  const last = stream.parts.slice(-4).map((p) => p.jpeg.toString('base64'));
  assert.ok(last.every((j) => j === last[0]), 'the same JPEG again and again');
  // Still: a still scene may legitimately look the same, so nothing is said yet.
  assert.equal(pilot.messages.slice(at).filter((m) => m.type === 'alert' && m.code === 'camera_frozen_wide').length, 0);
  // The pilot slides sideways: the seabed at the bottom of the wide camera's picture does not
  // follow, and the server says so. (The front camera sees open water from here: a noiseless
  // render of it cannot show a freeze; docs/faults.md.)
  push.axes = [0, 0, 0.8, 0];
  const frozen = await pilot.next((m) => m.type === 'alert' && m.code === 'camera_frozen_wide' && m.active, 15000,
    { fromIndex: at });
  assert.equal(frozen.severity, 'warning');
  assert.match(frozen.message, /camera 'wide' shows a frozen picture.*switch to the other camera/);
  const list = await rest(server.url, 'GET', '/alerts');
  assert.ok(list.json.active.some((a) => a.code === 'camera_frozen_wide'), 'in force over REST');
  push.axes = [0, 0, 0, 0];
  const c = pilot.mark();
  assert.equal((await rest(server.url, 'DELETE', '/sim/faults/camera_frozen')).status, 200);
  const live = await pilot.next((m) => m.type === 'alert' && m.code === 'camera_frozen_wide' && !m.active, 5000,
    { fromIndex: c });
  assert.match(live.message, /live picture again/);
  assert.equal((await rest(server.url, 'GET', '/alerts')).json.active.find((a) => a.code === 'camera_frozen_wide'),
    undefined);
  stream.close();
  pilot.send({ type: 'disarm', id: 3 });
  await pilot.next((m) => m.type === 'ack' && m.id === 3);
  push.stop();
  await pilot.close();
});

// Each sensor, power and hull fault: injected over REST, its alert (code, severity, what to do)
// on /ws and in force in GET /alerts, then cleared on both once the fault is repaired. Faults
// that do not mask each other go in together to keep the test short. (The default vehicle has a
// DVL and no USBL: usbl_dropout is proved in unit.control.FaultResponse on the usbl profile.)
const sensorFaults = [
  [
    { fault: 'depth_frozen', code: 'depth_frozen', severity: 'warning', text: /has not changed.*check the depth sensor/ },
    { fault: 'imu_drift', params: { rate_deg_per_min: 60 }, code: 'heading_drift', severity: 'warning',
      text: /heading drifts against the gyro/ },
    { fault: 'dvl_dropout', code: 'dvl_lost', severity: 'warning', text: /no bottom lock.*fly by hand/ },
    { fault: 'voltage_sag', params: { sag_v: 1.5 }, code: 'low_voltage', severity: 'warning', text: /bus voltage low.*surface/ },
    { fault: 'hull_heating', params: { rate_c_per_min: 120 }, code: 'hull_temperature', severity: 'warning',
      text: /electronics at .* C: reduce thrust/ },
  ],
  [
    { fault: 'depth_noisy', params: { sigma_m: 0.5 }, code: 'depth_noisy', severity: 'warning', text: /depth readings jump/ },
    { fault: 'over_current', params: { extra_a: 30 }, code: 'current_unexplained', severity: 'warning',
      text: /more than the thrusters explain/ },
  ],
];
for (const [i, batch] of sensorFaults.entries()) {
  test(`sensor, power and hull faults ${i + 1}: ${batch.map((f) => f.fault).join(', ')}`, async () => {
    const obs = await server.client();
    await obs.hello('observer', `sensors-${i}`);
    const at = obs.mark();
    for (const f of batch) {
      const r = await rest(server.url, 'PUT', `/sim/faults/${f.fault}`, { body: f.params ? { params: f.params } : {} });
      assert.equal(r.status, 200, `${f.fault}: ${JSON.stringify(r.json)}`);
    }
    // Each fault is repaired as soon as its alert is in: a hull that heats for the whole batch
    // would take minutes to cool.
    await Promise.all(batch.map(async (f) => {
      const a = await obs.next((m) => m.type === 'alert' && m.code === f.code && m.active === true, 20000,
        { fromIndex: at }).catch((e) => {
        throw new Error(`${f.fault}: no ${f.code} alert (${e.message.slice(0, 200)})`);
      });
      assert.equal(a.severity, f.severity, `${f.code}: ${a.message}`);
      assert.match(a.message, f.text, f.code);
      const list = await rest(server.url, 'GET', '/alerts');
      assert.ok(list.json.active.some((x) => x.code === f.code), `${f.code} in force over REST`);
      const c = obs.mark();
      assert.equal((await rest(server.url, 'DELETE', `/sim/faults/${f.fault}`)).status, 200);
      const cleared = await obs.next((m) => m.type === 'alert' && m.code === f.code && m.active === false, 20000,
        { fromIndex: c }).catch((e) => {
        throw new Error(`${f.fault} repaired: ${f.code} not cleared (${e.message.slice(0, 200)})`);
      });
      assert.equal(cleared.severity, 'info', f.code);
      const after = await rest(server.url, 'GET', '/alerts');
      assert.equal(after.json.active.find((x) => x.code === f.code), undefined, `${f.code} cleared over REST`);
    }));
    obs.ws.close();
  });
}

test('the tether drops: sockets cut, upgrades refused with the reason, then back by itself', async () => {
  const obs = await server.client();
  await obs.hello('observer', 'tethered');
  const closed = new Promise((r) => obs.ws.once('close', r));
  const t0 = Date.now();
  assert.equal((await rest(server.url, 'PUT', '/sim/faults/tether_drop', { body: { params: { duration_s: 2 } } })).status,
    200);
  await closed;
  const refusal = await new Promise((resolve) => {
    const ws = new WebSocket(server.url.replace('http', 'ws') + '/ws');
    ws.on('unexpected-response', (req, res) => {
      let body = '';
      res.on('data', (d) => (body += d));
      res.on('end', () => resolve({ status: res.statusCode, body: JSON.parse(body) }));
    });
    ws.on('open', () => resolve({ status: 101 }));
    ws.on('error', () => {});
  });
  assert.equal(refusal.status, 503);
  assert.equal(refusal.body.error.code, 'tether_down');
  const back = await waitFor(async () => {
    const c = await server.client().catch(() => null);
    return { ok: c !== null, value: c };
  }, 6000, 'a /ws connection after the drop', 200);
  assert.ok(Date.now() - t0 >= 1900, 'not before the drop is over');
  await back.value.hello('observer', 'back');
});

test('a degraded tether delays what the consoles get', async () => {
  const obs = await server.client();
  await obs.hello('observer', 'slow');
  const age = (m) => m._rx - m.t_utc_us / 1000;
  const before = await obs.next((m) => m.type === 'telemetry');
  assert.ok(age(before) < 200, `telemetry ${age(before)} ms old before`);
  assert.equal((await rest(server.url, 'PUT', '/sim/faults/tether_delay', { body: { params: { delay_ms: 400 } } })).status,
    200);
  await sleep(600);
  const at = obs.mark();
  const late = await obs.next((m) => m.type === 'telemetry', 3000, { fromIndex: at });
  assert.ok(age(late) >= 380, `telemetry ${age(late)} ms old with a 400 ms tether delay`);
  assert.equal((await rest(server.url, 'DELETE', '/sim/faults/tether_delay')).status, 200);
});
