// The manipulators as the pilot drives them: Stinger and Pincer listed over REST, commanded
// over /ws and REST with clear errors, the simulated gripper closing on the pipe between its
// jaws and holding it, and the dead-man stopping the arm without dropping what it holds.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  startServer, schemaValidators, openapiValidators, Client, rest, restLease, waitFor, sleep,
} from './lib/scorpiond.mjs';

const validators = schemaValidators();
const api = openapiValidators();

function assertError(r, status, code, field) {
  assert.equal(r.status, status, JSON.stringify(r.json));
  assert.equal(r.json.error.code, code);
  assert.ok(r.json.error.message.length > 10, 'the message says what to do');
  if (field !== undefined) assert.equal(r.json.error.field, field);
}

test('REST: both arms listed; commands need the lease and name what is wrong', async () => {
  const srv = await startServer();
  try {
    const r = await rest(srv.url, 'GET', '/manipulators');
    assert.equal(r.status, 200);
    assert.ok(api.Manipulators(r.json), JSON.stringify(api.Manipulators.errors));
    assert.deepEqual(r.json.arms.map((a) => a.name), ['stinger', 'pincer']);
    assert.deepEqual(r.json.arms[0].axes.map((a) => `${a.name}:${a.kind}`),
      ['shoulder:joint', 'elbow:joint', 'wrist:continuous', 'gripper:gripper']);
    assertError(await rest(srv.url, 'POST', '/manipulators/stinger', { body: { axes: { gripper: -1 } } }),
      401, 'bad_token');
    const lease = await restLease(srv.url, 'arm-script');
    try {
      const t = lease.token;
      assertError(await rest(srv.url, 'POST', '/manipulators/octopus', { token: t, body: { axes: [0] } }),
        404, 'unknown_arm', 'arm');
      assertError(await rest(srv.url, 'POST', '/manipulators/stinger', { token: t, body: { axes: { elbo: 1 } } }),
        400, 'unknown_axis', 'axes.elbo');
      assertError(await rest(srv.url, 'POST', '/manipulators/stinger', { token: t, body: { axes: { elbow: 3 } } }),
        400, 'out_of_range', 'axes.elbow');
      assertError(await rest(srv.url, 'POST', '/manipulators/pincer', { token: t, body: { axes: [0, 1] } }),
        400, 'bad_length', 'axes');
      assertError(await rest(srv.url, 'POST', '/manipulators/pincer', { token: t, body: {} }),
        400, 'missing_field', 'axes');
      const ok = await rest(srv.url, 'POST', '/manipulators/stinger', { token: t, body: { axes: { elbow: 0.5 } } });
      assert.equal(ok.status, 200, JSON.stringify(ok.json));
      assert.ok(api.Manipulators(ok.json));
      // The elbow moves while commanded.
      await waitFor(async () => {
        await rest(srv.url, 'POST', '/manipulators/stinger', { token: t, body: { axes: { elbow: 0.5 } } });
        const s = await rest(srv.url, 'GET', '/manipulators');
        const elbow = s.json.arms[0].axes[1];
        return { ok: elbow.position > 0.05, elbow };
      }, 10000, 'the elbow turns', 100);
    } finally {
      await lease.stop();
    }
  } finally {
    await srv.stopCleanly();
  }
});

test('/ws: the pilot grips the pipe and the grip holds through the dead-man; observers are refused', async () => {
  const srv = await startServer();
  const pilot = new Client(srv.url, validators);
  const observer = new Client(srv.url, validators);
  try {
    await pilot.open();
    await observer.open();
    await pilot.hello('pilot', 'arm-pilot');
    await observer.hello('observer', 'watcher');

    const at = observer.mark();
    observer.send({ type: 'manipulator', id: 7, arm: 'stinger', axes: { gripper: -1 } });
    const refused = await observer.next((m) => m.type === 'error' && m.id === 7, 5000, { fromIndex: at });
    assert.equal(refused.code, 'not_pilot');

    const p0 = pilot.mark();
    pilot.send({ type: 'manipulator', id: 8, arm: 'stinger', axes: { wrist: 'fast' } });
    const bad = await pilot.next((m) => m.type === 'error' && m.id === 8, 5000, { fromIndex: p0 });
    assert.equal(bad.code, 'bad_type');
    assert.equal(bad.field, 'axes.wrist');

    // Close the gripper at 20 Hz, as a held trigger does.
    const timer = setInterval(() => pilot.send({ type: 'manipulator', arm: 'stinger', axes: { gripper: -1 } }), 50);
    let held;
    try {
      held = await pilot.next((m) => m.type === 'manipulators' && m.arms[0].axes[3].state === 'holding',
        15000, { fromIndex: pilot.mark() });
    } finally {
      clearInterval(timer);
    }
    const jaws = held.arms[0].axes[3];
    assert.ok(Math.abs(jaws.position - 0.03) < 1e-3, `the jaws stopped on the 30 mm pipe: ${jaws.position}`);
    assert.ok(held.arms[0].jaw_force_n > 50, `it squeezes: ${held.arms[0].jaw_force_n} N`);

    // The operator lets go: the arm goes stale, the grip stays.
    const stale = await pilot.next((m) => m.type === 'manipulators' && m.arms[0].stale, 5000, { fromIndex: pilot.mark() });
    assert.equal(stale.arms[0].axes[3].state, 'holding');
    assert.ok(stale.arms[0].jaw_force_n > 50);
    // Observers see the arms too.
    await observer.next((m) => m.type === 'manipulators' && m.arms.length === 2, 5000);
    await sleep(100);
    assert.deepEqual(pilot.schemaErrors, []);
    assert.deepEqual(observer.schemaErrors, []);
  } finally {
    pilot.close();
    observer.close();
    await srv.stopCleanly();
  }
});
