// scorpiond with `server.backend: ardusub` against a fake ArduSub (node-mavlink) on UDP: it
// finds the autopilot, asks for its streams, stays silent without a pilot, arms through it,
// streams the pilot's input as MANUAL_CONTROL from sysid 255, shows its telemetry, and goes
// silent again when the pilot leaves, so ArduSub's own failsafes would fire.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import dgram from 'node:dgram';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { Client, pushInput, rest, schemaValidators, sleep, startServer, waitFor } from './lib/scorpiond.mjs';
import { FakeArduSub } from './lib/fake-ardusub.mjs';

let srv;
let fake;
const validators = schemaValidators();

async function freeUdpPort() {
  const s = dgram.createSocket('udp4');
  await new Promise((r) => s.bind(0, '127.0.0.1', r));
  const { port } = s.address();
  await new Promise((r) => s.close(r));
  return port;
}

before(async () => {
  const port = await freeUdpPort();
  const dir = mkdtempSync(path.join(tmpdir(), 'ardusub-'));
  const config = path.join(dir, 'config.json');
  writeFileSync(config, JSON.stringify({
    server: { backend: 'ardusub' },
    mavlink: { url: `udp-listen:127.0.0.1:${port}` },
    cameras: {},
  }));
  srv = await startServer(['--config', config]);
  fake = new FakeArduSub();
  await fake.start(port);
});

after(async () => {
  fake.stop();
  await srv.stopCleanly();
});

test('scorpiond finds the autopilot and asks for its streams, and says nothing as a GCS without a pilot', async () => {
  await waitFor(async () => ({ ok: fake.sentBy('COMMAND_LONG').filter((m) => m.data.command === 511).length >= 6 }),
    5000, 'six SET_MESSAGE_INTERVAL requests');
  const requested = fake.sentBy('COMMAND_LONG').filter((m) => m.data.command === 511).map((m) => m.data._param1);
  assert.ok(requested.includes(30) && requested.includes(137), `ATTITUDE and SCALED_PRESSURE2 asked for: ${requested}`);
  const t0 = Date.now();
  await sleep(1500);
  assert.equal(fake.sentBy('MANUAL_CONTROL', t0).length, 0, 'no MANUAL_CONTROL without a pilot');
  assert.equal(fake.sentBy('HEARTBEAT', t0).length, 0, 'no heartbeat posing as a ground station without a pilot');
});

test('a pilot arms through ArduSub and drives it with MANUAL_CONTROL; leaving stops it', async () => {
  const pilot = new Client(srv.url, validators);
  await pilot.open();
  await pilot.hello('pilot', 'laptop');
  const push = pushInput(pilot, [0, 0, 0, 0], 25);
  await sleep(200);
  pilot.send({ type: 'arm', id: 1 });
  const ack = await pilot.next((m) => m.type === 'ack' && m.id === 1, 5000);
  assert.equal(ack.message, 'armed', JSON.stringify(ack));
  await waitFor(async () => ({ ok: fake.armed }), 5000, 'ArduSub armed by COMMAND_LONG 400');
  const arm = fake.sentBy('COMMAND_LONG').find((m) => m.data.command === 400);
  assert.equal(arm.sysid, 255, 'from SYSID_MYGCS');
  push.axes = [0, 0, 0, -1]; // right stick away: forward
  await sleep(1500);
  const t1 = Date.now();
  await sleep(1000);
  const mc = fake.sentBy('MANUAL_CONTROL', t1);
  assert.ok(mc.length >= 10, `${mc.length} MANUAL_CONTROL in 1 s (40 Hz configured)`);
  for (const m of mc) {
    assert.equal(m.sysid, 255);
    assert.equal(m.data.target, 1);
    assert.ok(m.data.x > 0, `forward: x = ${m.data.x}`);
    assert.ok(Math.abs(m.data.z - 500) < 50, `no heave: z = ${m.data.z}`);
  }
  assert.ok(fake.sentBy('HEARTBEAT', t1).length >= 1, 'GCS heartbeats while the pilot is live');
  assert.equal(fake.sentBy('HEARTBEAT', t1)[0].data.type, 6, 'MAV_TYPE_GCS');

  // The autopilot's telemetry is the vehicle's: 1 m of fresh water on the Bar02.
  fake.depthHpa = 1013 + (997 * 9.80665) / 100;
  const tel = await pilot.next((m) => m.type === 'telemetry' && Math.abs(m.depth_m - 1.0) < 0.01, 5000,
    { fromIndex: pilot.mark() });
  assert.ok(Math.abs(tel.heading_deg - (1.0 * 180) / Math.PI) < 0.5, `heading ${tel.heading_deg} from ATTITUDE.yaw`);

  // A leak text from ArduSub becomes the console's leak alert.
  fake.statusText(2, 'Leak Detected');
  await pilot.next((m) => m.type === 'telemetry' && m.leak === true, 5000);

  push.stop();
  pilot.ws.terminate();
  await sleep(1500); // past the input timeout
  const t2 = Date.now();
  await sleep(2000);
  assert.equal(fake.sentBy('MANUAL_CONTROL', t2).length, 0, 'MANUAL_CONTROL stops when the pilot goes');
  assert.equal(fake.sentBy('HEARTBEAT', t2).length, 0, 'and so do the GCS heartbeats');
  assert.deepEqual(pilot.schemaErrors, []);
});

test('a real vehicle takes no injected faults, and says why', async () => {
  const list = await rest(srv.url, 'GET', '/sim/faults');
  assert.equal(list.status, 200);
  assert.equal(list.json.available, false);
  assert.match(list.json.reason, /only into the simulator/);
  const r = await rest(srv.url, 'PUT', '/sim/faults/leak');
  assert.equal(r.status, 409);
  assert.equal(r.json.error.code, 'faults_unsupported');
});
