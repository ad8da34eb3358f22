// REST as a script uses it: state, lease, commands, errors, and the OpenAPI document.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import net from 'node:net';
import { startServer } from './lib/scorpiond.mjs';

let srv;
before(async () => {
  srv = await startServer();
});
after(async () => {
  await srv.stopCleanly();
});

async function call(method, path, { body, token, raw } = {}) {
  const headers = {};
  if (token) headers.authorization = `Bearer ${token}`;
  if (body !== undefined) headers['content-type'] = 'application/json';
  const res = await fetch(srv.url + '/api/v1' + path, {
    method,
    headers,
    body: raw ?? (body === undefined ? undefined : JSON.stringify(body)),
  });
  const text = await res.text();
  return { status: res.status, json: text ? JSON.parse(text) : null, headers: res.headers };
}

function assertError(r, status, code) {
  assert.equal(r.status, status, JSON.stringify(r.json));
  assert.equal(r.json.error.code, code);
  assert.equal(typeof r.json.error.message, 'string');
  assert.ok(r.json.error.message.length > 10, 'the message says what to do');
  assert.equal(typeof r.json.error.field, 'string');
}

test('GET /state has pose, velocities, depth, heading and time', async () => {
  const r = await call('GET', '/state');
  assert.equal(r.status, 200);
  const s = r.json;
  assert.equal(s.armed, false);
  for (const k of ['x', 'y', 'z', 'roll', 'pitch', 'yaw']) assert.equal(typeof s.pose[k], 'number');
  for (const k of ['u', 'v', 'w', 'p', 'q', 'r']) assert.equal(typeof s.velocity[k], 'number');
  assert.ok(s.depth_m > 0.5 && s.depth_m < 5, `starts submerged (depth ${s.depth_m})`);
  assert.ok(s.heading_deg >= 0 && s.heading_deg < 360);
  assert.ok(s.t_utc_us > 1.6e15);
  assert.equal(r.headers.get('content-type'), 'application/json');
});

test('GET /telemetry has thrusters, power and internal sensors', async () => {
  const r = await call('GET', '/telemetry');
  assert.equal(r.status, 200);
  assert.equal(r.json.thrusters.length, 8);
  assert.ok(r.json.power.voltage_v > 10);
  assert.ok(r.json.internal.pressure_pa > 90000);
});

test('commands need the lease; a second pilot is told who holds it', async () => {
  assertError(await call('POST', '/arm'), 401, 'bad_token');
  const lease = await call('POST', '/pilot', { body: { name: 'script-a' } });
  assert.equal(lease.status, 200);
  assert.match(lease.json.token, /^[0-9a-f]{32}$/);
  const other = await call('POST', '/pilot', { body: { name: 'script-b' } });
  assertError(other, 409, 'pilot_taken');
  assert.match(other.json.error.message, /script-a/);
  assertError(await call('POST', '/arm', { token: 'deadbeef' }), 409, 'pilot_taken');

  const token = lease.json.token;
  const armed = await call('POST', '/arm', { token });
  assert.equal(armed.status, 200, JSON.stringify(armed.json));
  assert.equal(armed.json.armed, true);
  const mode = await call('PUT', '/mode', { token, body: { mode: 'depth_hold' } });
  assert.equal(mode.status, 200);
  assert.equal(mode.json.mode, 'depth_hold');
  assertError(await call('PUT', '/mode', { token, body: { mode: 'warp' } }), 400, 'unknown_mode');
  const input = await call('POST', '/input', { token, body: { seq: 1, axes: [0, 0, 0, 0] } });
  assert.equal(input.status, 200);
  const bad = await call('POST', '/input', { token, body: { seq: 2, axes: [0, 'x'] } });
  assertError(bad, 400, 'bad_type');
  assert.equal(bad.json.error.field, 'axes[1]');
  assertError(await call('POST', '/input', { token, body: { seq: 3, axes: [0, 3] } }), 400, 'out_of_range');
  assertError(await call('POST', '/input', { token, raw: '{"seq": 4, "axes": [' }), 400, 'bad_json');
  const dis = await call('POST', '/disarm', { token });
  assert.equal(dis.json.armed, false);
  assert.equal((await call('DELETE', '/pilot', { token })).status, 200);
  assert.equal((await call('GET', '/state')).json.pilot, null);
});

test('a REST lease outlives stale input: commands typed line by line still work', async () => {
  const lease = await call('POST', '/pilot', { body: { name: 'typist' } });
  assert.equal(lease.status, 200);
  assert.equal(lease.json.lease_timeout_s, 30);
  await new Promise((r) => setTimeout(r, 1500)); // three times the input timeout
  const arm = await call('POST', '/arm', { token: lease.json.token });
  assert.equal(arm.status, 200, JSON.stringify(arm.json));
  assert.equal((await call('POST', '/disarm', { token: lease.json.token })).status, 200);
  await call('DELETE', '/pilot', { token: lease.json.token });
});

test('a REST lease with no command for pilot.lease_timeout_s is free again', async () => {
  const { mkdtempSync, writeFileSync, rmSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const dir = mkdtempSync(tmpdir() + '/scorpion-lease-');
  writeFileSync(dir + '/c.json', JSON.stringify({ pilot: { lease_timeout_s: 1 } }));
  const s = await startServer(['--config', dir + '/c.json']);
  try {
    const at = (p, o) => fetch(s.url + '/api/v1' + p, o).then(async (r) => ({ status: r.status, json: await r.json() }));
    const lease = await at('/pilot', { method: 'POST', body: '{"name":"sleepy"}' });
    assert.equal(lease.status, 200);
    await new Promise((r) => setTimeout(r, 1400));
    assertError(await at('/arm', { method: 'POST', headers: { authorization: `Bearer ${lease.json.token}` } }), 401, 'bad_token');
    assert.equal((await at('/pilot', { method: 'POST', body: '{"name":"next"}' })).status, 200);
  } finally {
    await s.stopCleanly();
    rmSync(dir, { recursive: true, force: true });
  }
});

test('unknown paths and methods get JSON errors', async () => {
  assertError(await call('GET', '/nope'), 404, 'not_found');
  const r = await call('GET', '/arm');
  assertError(r, 405, 'method_not_allowed');
  assert.equal(r.headers.get('allow'), 'POST');
});

test('every operation in openapi.json is served, and only those', async () => {
  const doc = (await call('GET', '/openapi.json')).json;
  assert.match(doc.openapi, /^3\./);
  const base = doc.servers[0].url;
  assert.equal(base, '/api/v1');
  for (const [p, ops] of Object.entries(doc.paths)) {
    // A templated path is called with its parameter's documented example.
    const example = (name) =>
      Object.values(ops).flatMap((op) => op.parameters ?? []).find((q) => q.name === name)?.example;
    const concrete = p.replace(/\{(\w+)\}/g, (_, name) => {
      const v = example(name);
      assert.notEqual(v, undefined, `${p}: path parameter ${name} has an example`);
      return encodeURIComponent(String(v));
    });
    for (const method of Object.keys(ops)) {
      const r = await fetch(srv.url + base + concrete, { method: method.toUpperCase() });
      assert.notEqual(r.status, 405, `${method} ${p} answered 405`);
      const text = await r.text();
      // A 404 is fine when the resource says so (no such recording); never the router's own.
      if (r.status === 404) {
        assert.ok(!text.includes('no such API path'), `${method} ${p} is not routed: ${text}`);
      }
    }
    // Methods the document does not list are refused.
    for (const method of ['get', 'post', 'put', 'delete'].filter((m) => !(m in ops))) {
      const r = await fetch(srv.url + base + concrete, { method: method.toUpperCase() });
      assert.equal(r.status, 405, `${method} ${p} is undocumented and must be 405`);
      await r.arrayBuffer();
    }
  }
});

test('the console is served at / without anything from the internet', async () => {
  const r = await fetch(srv.url + '/');
  assert.equal(r.status, 200);
  assert.match(r.headers.get('content-type'), /text\/html/);
  const html = await r.text();
  assert.doesNotMatch(html, /https?:\/\/(?!127\.0\.0\.1)[a-z]/i, 'no external URLs in the page');
  assert.equal((await fetch(srv.url + '/../etc/passwd')).status === 200, false);
});

function rawExchange(port, bytes) {
  return new Promise((resolve) => {
    const sock = net.connect(port, '127.0.0.1');
    let got = '';
    sock.on('data', (d) => (got += d));
    sock.on('close', () => resolve(got));
    sock.on('error', () => resolve(got));
    sock.write(bytes);
    setTimeout(() => sock.end(), 500);
  });
}

test('garbage and oversized HTTP requests get a JSON error and the server goes on', async () => {
  const garbage = await rawExchange(srv.port, 'HELLO THERE\r\n\r\n');
  assert.match(garbage, /^HTTP\/1\.1 400/);
  assert.match(garbage, /"code":"bad_request"/);
  const big = await rawExchange(srv.port, `POST /api/v1/input HTTP/1.1\r\nHost: x\r\nContent-Length: ${200 * 1024}\r\n\r\n` + 'x'.repeat(200 * 1024));
  assert.match(big, /^HTTP\/1\.1 413/);
  assert.match(big, /"code":"too_large"/);
  assert.equal((await call('GET', '/state')).status, 200);
});

test('POST /allocation/solve is a dry run: thrusts, PWM and current out, the vehicle does not move', async () => {
  const before = (await call('GET', '/state')).json;
  const r = await call('POST', '/allocation/solve', { body: { wrench: [40, 0, 0, 0, 0, 0] } });
  assert.equal(r.status, 200, JSON.stringify(r.json));
  assert.equal(r.json.thrusters.length, 8);
  assert.ok(Math.abs(r.json.achieved[0] - 40) < 0.5, `achieved X ${r.json.achieved[0]}`);
  for (const k of [1, 2, 3, 4, 5]) assert.ok(Math.abs(r.json.achieved[k]) < 0.5);
  assert.equal(r.json.status, 'optimal');
  for (const t of r.json.thrusters) assert.ok(t.pwm_us >= 1100 && t.pwm_us <= 1900);
  // Far past what the thrusters can do: saturated, inside the current budget, same direction.
  const big = await call('POST', '/allocation/solve', { body: { wrench: [500, 0, 0, 0, 0, 0] } });
  assert.ok(big.json.total_current_a <= 120.0 + 1e-6);
  assert.ok(big.json.achieved[0] > 50 && big.json.angle_deg < 2);
  const after = (await call('GET', '/state')).json;
  assert.equal(after.armed, before.armed);
  let e = await call('POST', '/allocation/solve', { body: { wrench: [1, 2, 3] } });
  assertError(e, 400, 'out_of_range');
  assert.equal(e.json.error.field, 'wrench');
  e = await call('POST', '/allocation/solve', { body: { wrench: [1, 'x', 0, 0, 0, 0] } });
  assertError(e, 400, 'bad_type');
  assert.equal(e.json.error.field, 'wrench[1]');
});
