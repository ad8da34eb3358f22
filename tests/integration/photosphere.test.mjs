// The photosphere from the console (server/photosphere) end to end on the simulator: the pilot
// starts the yaw sweep over /ws, every console sees its progress (heading turned, frames taken,
// then the stitcher's stages), the finished picture is an equirectangular JPEG (2:1) listed in
// GET /api/v1/photospheres; the pilot's sticks and abort_photosphere end a sweep; bad requests
// get an error naming the field or the state. The sweep runs at 20 deg/s (36 frames, about
// 18 s) instead of the default 5 deg/s (72 s): scorpiond runs in real time, so the test sweeps
// faster rather than waiting.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { serverForFile } from './lib/file-server.mjs';
import { armedPilot as armedPilotOf, openapiValidators, rest, restLease, sleep, waitFor } from './lib/scorpiond.mjs';

const dir = mkdtempSync(path.join(tmpdir(), 'photosphere-'));
const spheres = path.join(dir, 'spheres');
const config = path.join(dir, 'config.json');
writeFileSync(config, JSON.stringify({ photosphere: { dir: spheres, max_width: 1024 } }));
const server = serverForFile(['--config', config]);
const api = openapiValidators();
const FAST = { rate_deg_s: 20 };  // a frame every 10 deg, the default

// The width and height of a baseline or progressive JPEG from its SOF marker, and whether it
// ends with EOI: the file is a whole JPEG of that size.
function jpegSize(buf) {
  assert.equal(buf.readUInt16BE(0), 0xffd8, 'starts with SOI');
  assert.equal(buf.readUInt16BE(buf.length - 2), 0xffd9, 'ends with EOI');
  let i = 2;
  while (i < buf.length) {
    assert.equal(buf[i], 0xff, `a marker at ${i}`);
    const marker = buf[i + 1];
    const len = buf.readUInt16BE(i + 2);
    if (marker >= 0xc0 && marker <= 0xc2) return { height: buf.readUInt16BE(i + 5), width: buf.readUInt16BE(i + 7) };
    i += 2 + len;
  }
  throw new Error('no SOF marker');
}

const armedPilot = (name) => armedPilotOf(server, name);

async function leave({ pilot, push }) {
  push.stop();
  pilot.send({ type: 'disarm', id: 99 });
  await pilot.next((m) => m.id === 99);
  await pilot.close();
}

test('bad requests name the field or the state and start nothing', async () => {
  let r = await rest(server.url, 'GET', '/photosphere');
  assert.equal(r.status, 200);
  assert.equal(r.json.state, 'idle');
  assert.ok(api.PhotosphereState(r.json), JSON.stringify(api.PhotosphereState.errors));
  r = await rest(server.url, 'POST', '/photosphere', { body: {} });
  assert.equal(r.status, 401, 'a sweep moves the vehicle: the lease is needed');
  const lease = await restLease(server.url, 'script');
  try {
    r = await rest(server.url, 'POST', '/photosphere', { token: lease.token, body: { rate_deg_s: 90 } });
    assert.equal(r.status, 400);
    assert.equal(r.json.error.field, 'rate_deg_s');
    assert.match(r.json.error.message, /0\.5 to 30 deg\/s/);
    r = await rest(server.url, 'POST', '/photosphere', { token: lease.token, body: { step_deg: 'ten' } });
    assert.equal(r.status, 400);
    assert.equal(r.json.error.field, 'step_deg');
    r = await rest(server.url, 'POST', '/photosphere', { token: lease.token, body: { camera: 'aft' } });
    assert.equal(r.status, 404);
    assert.equal(r.json.error.field, 'camera');
    assert.match(r.json.error.message, /front/);
    r = await rest(server.url, 'POST', '/photosphere', { token: lease.token, body: { speed: 3 } });
    assert.equal(r.status, 400);
    assert.equal(r.json.error.field, 'speed');
    r = await rest(server.url, 'POST', '/photosphere', { token: lease.token, raw: '{"camera":' });
    assert.equal(r.status, 400);
    assert.equal(r.json.error.code, 'bad_json');
    // While the simulator prepares its seabed the camera's stand-in is refused first.
    r = await waitFor(async () => {
      const x = await rest(server.url, 'POST', '/photosphere', { token: lease.token, body: FAST });
      if (x.json.error.code === 'camera_not_ready') assert.equal(x.json.error.field, 'camera');
      return { ok: x.json.error.code !== 'camera_not_ready', ...x };
    }, 60000, 'the camera shows the seabed', 500);
    assert.equal(r.status, 409, 'disarmed');
    assert.equal(r.json.error.code, 'not_armed');
    assert.match(r.json.error.message, /arm first/);
    r = await rest(server.url, 'DELETE', '/photosphere', { token: lease.token });
    assert.equal(r.status, 409);
    assert.equal(r.json.error.code, 'no_sweep');
  } finally {
    await lease.stop();
  }
  r = await rest(server.url, 'GET', '/photospheres');
  assert.deepEqual(r.json, { photospheres: [] });
  r = await rest(server.url, 'GET', '/photospheres/20261222-000000.jpg');
  assert.equal(r.status, 404);
  r = await rest(server.url, 'GET', '/photospheres/..%2f..%2fetc.jpg');
  assert.equal(r.status, 404);
  r = await rest(server.url, 'PUT', '/photospheres');
  assert.equal(r.status, 405);
});

test('an observer cannot start a sweep over /ws', async () => {
  const obs = await server.client();
  await obs.hello('observer', 'obs');
  obs.send({ type: 'start_photosphere', id: 5 });
  const e = await obs.next((m) => m.type === 'error' && m.id === 5);
  assert.equal(e.code, 'not_pilot');
  await obs.close();
});

test('a sweep over /ws: progress to every console, stitched into a 2:1 JPEG kept and listed', async () => {
  const seat = await armedPilot('pilot-sweep');
  const obs = await server.client();
  await obs.hello('observer', 'watcher');
  const from = obs.mark();
  // The simulator prepares its seabed for a few seconds after the start: until then the camera
  // shows a stand-in and a sweep is refused, naming the camera.
  let id = 10;
  const ack = await waitFor(async () => {
    const at = seat.pilot.mark();
    seat.pilot.send({ type: 'start_photosphere', id: ++id, camera: 'front', ...FAST });
    const m = await seat.pilot.next((x) => x.id === id, 5000, { fromIndex: at });
    if (m.type === 'error') assert.equal(m.code, 'camera_not_ready', JSON.stringify(m));
    return { ok: m.type === 'ack', m };
  }, 60000, 'the sweep started', 500);
  assert.equal(ack.m.command, 'start_photosphere');
  // A second start while it runs is refused.
  seat.pilot.send({ type: 'start_photosphere', id: 9 });
  const busy = await seat.pilot.next((m) => m.id === 9);
  assert.equal(busy.code, 'sweep_running');
  const done = await obs.next((m) => m.type === 'photosphere' && (m.state === 'done' || m.state === 'failed' ||
    m.state === 'aborted'), 120000, { fromIndex: from });
  assert.equal(done.state, 'done', JSON.stringify(done));
  const seen = obs.messages.slice(from).filter((m) => m.type === 'photosphere');
  const sweeping = seen.filter((m) => m.state === 'sweeping');
  assert.ok(sweeping.length >= 10, `progress while sweeping (${sweeping.length} messages)`);
  const turned = sweeping.map((m) => m.turned_deg);
  assert.ok(turned.at(-1) > 300, `the heading turned reached ${turned.at(-1)}`);
  for (let i = 1; i < sweeping.length; i++) assert.ok(sweeping[i].frames >= sweeping[i - 1].frames, 'frames only rise');
  const stitching = seen.filter((m) => m.state === 'stitching');
  assert.ok(stitching.length >= 3, 'the stitch reports its progress');
  assert.ok(new Set(stitching.map((m) => m.stage)).size >= 3, 'through several stages');
  const p = done.photosphere;
  assert.equal(p.frames, 36, 'a frame every 10 deg of a full turn');
  assert.equal(done.frame_count, 36);
  // Every frame reaches the stitcher with its attitude; how many it places depends on the
  // seabed's texture in each direction (docs/photosphere.md: on the live simulator the bare
  // sand away from the objects often gives too few matches, and the loop stays open).
  assert.ok(p.placed >= 2 && p.pairs >= 1, `frames on the picture: ${p.placed} of ${p.frames}, ${p.pairs} pairs`);
  assert.equal(typeof p.loop_closed, 'boolean');
  assert.ok(p.coverage_deg > 0 && p.coverage_deg <= 360);
  assert.equal(p.width, 1024);
  assert.equal(p.height, 512);
  const res = await fetch(server.url + p.url);
  assert.equal(res.status, 200);
  assert.equal(res.headers.get('content-type'), 'image/jpeg');
  const size = jpegSize(Buffer.from(await res.arrayBuffer()));
  assert.deepEqual(size, { width: 1024, height: 512 });
  const list = await rest(server.url, 'GET', '/photospheres');
  assert.equal(list.json.photospheres.length, 1);
  assert.ok(api.Photosphere(list.json.photospheres[0]), JSON.stringify(api.Photosphere.errors));
  assert.equal(list.json.photospheres[0].id, done.id);
  const files = readdirSync(path.join(spheres, done.id)).sort();
  assert.ok(files.includes('frame_00.jpg') && files.includes('frame_35.jpg') && files.includes('pano.jpg') &&
    files.includes('photosphere.json'), files.join(', '));
  await obs.close();
  await leave(seat);
});

test('the pilot\'s sticks end a sweep, and so does abort_photosphere; nothing is kept', async () => {
  const seat = await armedPilot('pilot-abort');
  const before = (await rest(server.url, 'GET', '/photospheres')).json.photospheres.length;
  seat.pilot.send({ type: 'start_photosphere', id: 20, ...FAST });
  assert.equal((await seat.pilot.next((m) => m.id === 20)).type, 'ack');
  await seat.pilot.next((m) => m.type === 'photosphere' && m.state === 'sweeping' && m.frames >= 2, 15000);
  seat.push.axes = [0, 0.6, 0, 0];  // surge: the sticks win
  const stick = await seat.pilot.next((m) => m.type === 'photosphere' && m.state === 'aborted', 5000);
  assert.equal(stick.reason, 'pilot_stick');
  seat.push.axes = [0, 0, 0, 0];
  await sleep(300);
  seat.pilot.send({ type: 'start_photosphere', id: 21, ...FAST });
  assert.equal((await seat.pilot.next((m) => m.id === 21)).type, 'ack');
  const at = seat.pilot.mark();
  await seat.pilot.next((m) => m.type === 'photosphere' && m.state === 'sweeping' && m.frames >= 1, 15000,
    { fromIndex: at });
  seat.pilot.send({ type: 'abort_photosphere', id: 22 });
  assert.equal((await seat.pilot.next((m) => m.id === 22)).type, 'ack');
  const aborted = await seat.pilot.next((m) => m.type === 'photosphere' && m.state === 'aborted', 5000,
    { fromIndex: at });
  assert.equal(aborted.reason, 'pilot_abort');
  const after = (await rest(server.url, 'GET', '/photospheres')).json.photospheres.length;
  assert.equal(after, before, 'an aborted sweep leaves no photosphere');
  await leave(seat);
});
