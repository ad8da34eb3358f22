// Accounts on the real scorpiond (auth on): `scorpion user add`, login, Bearer tokens on REST
// and /ws, 401/403 naming the reason, the first-run set-up, anonymous observers, and the REST
// lease living past input staleness (the README's curl example typed line by line).
//   SCORPIOND=... SCORPION_CLI=... node --test tests/integration/auth.test.mjs
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import WebSocket from 'ws';
import { rest, sleep, startServer } from './lib/scorpiond.mjs';

const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-auth-'));
after(() => rmSync(dir, { recursive: true, force: true }));

function config(name, auth, extra = {}) {
  const file = path.join(dir, `${name}.json`);
  writeFileSync(file, JSON.stringify({ auth: { required: true, accounts_file: path.join(dir, `${name}-accounts.json`), ...auth }, ...extra }));
  return file;
}

function userAdd(cfg, name, role, password) {
  const cli = process.env.SCORPION_CLI;
  assert.ok(cli, 'set SCORPION_CLI to the scorpion binary (ctest does this)');
  const r = spawnSync(cli, ['user', 'add', name, '--role', role, '--password-stdin', '--config', cfg], { input: `${password}\n` });
  assert.equal(r.status, 0, r.stderr.toString());
}

function refused(r, status, code) {
  assert.equal(r.status, status, JSON.stringify(r.json));
  assert.equal(r.json.error.code, code);
  assert.ok(r.json.error.message.length > 20, 'the refusal says what to do');
}

// Resolves with the socket once open, or with {status} when the upgrade is refused.
function openWs(url, token) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url.replace('http', 'ws') + '/ws' + (token ? `?token=${token}` : ''));
    const messages = [];
    ws.on('message', (d) => messages.push(JSON.parse(d.toString())));
    ws.once('open', () => resolve({ ws, messages }));
    ws.once('unexpected-response', (_req, res) => resolve({ status: res.statusCode }));
  });
}

async function waitMessage(messages, pred, ms = 3000) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    const m = messages.find(pred);
    if (m) return m;
    await sleep(20);
  }
  throw new Error(`no such message in ${JSON.stringify(messages.map((m) => m.type))}`);
}

test('logins, roles and refusals over REST and /ws', async () => {
  const cfg = config('roles', {}, { pilot: { lease_timeout_s: 5 } });
  userAdd(cfg, 'alice', 'pilot', 'alice-password');
  userAdd(cfg, 'olga', 'observer', 'olga-password');
  userAdd(cfg, 'sam', 'script', 'sam-password');
  assert.equal(statSync(path.join(dir, 'roles-accounts.json')).mode & 0o777, 0o600);
  const srv = await startServer(['--config', cfg], { auth: true });
  try {
    // Nothing without a login but the login itself.
    refused(await rest(srv.url, 'GET', '/state'), 401, 'unauthenticated');
    refused(await rest(srv.url, 'POST', '/pilot', { body: {} }), 401, 'unauthenticated');
    refused(await rest(srv.url, 'DELETE', '/recordings/dive.mp4'), 401, 'unauthenticated');
    const st = await rest(srv.url, 'GET', '/auth');
    assert.deepEqual([st.json.required, st.json.setup_needed], [true, false]);
    refused(await rest(srv.url, 'POST', '/setup', { body: { name: 'eve', password: 'eve-password' } }), 409, 'setup_done');

    refused(await rest(srv.url, 'POST', '/login', { body: { name: 'alice', password: 'wrong' } }), 401, 'bad_credentials');
    refused(await rest(srv.url, 'POST', '/login', { body: { name: 'nobody', password: 'wrong' } }), 401, 'bad_credentials');
    refused(await rest(srv.url, 'POST', '/login', { body: { name: 'alice' } }), 400, 'missing_field');
    const login = async (name, password) => {
      const r = await rest(srv.url, 'POST', '/login', { body: { name, password } });
      assert.equal(r.status, 200, JSON.stringify(r.json));
      assert.match(r.json.token, /^[0-9a-f]{64}$/);
      assert.ok(r.json.expires_utc_us > Date.now() * 1000);
      return r.json;
    };
    const alice = await login('alice', 'alice-password');
    assert.equal(alice.role, 'pilot');
    const olga = await login('olga', 'olga-password');
    const sam = await login('sam', 'sam-password');

    // The observer reads but never commands; the script commands but deletes nothing.
    assert.equal((await rest(srv.url, 'GET', '/state', { token: olga.token })).status, 200);
    refused(await rest(srv.url, 'POST', '/pilot', { token: olga.token, body: {} }), 403, 'forbidden');
    const del = await rest(srv.url, 'DELETE', '/recordings/dive.mp4', { token: sam.token });
    refused(del, 403, 'forbidden');
    assert.match(del.json.error.message, /pilot or admin/);
    refused(await rest(srv.url, 'PUT', '/parameters/pid.depth_kp', { token: sam.token, body: { value: 1 } }), 403, 'forbidden');

    // The pilot's one token takes the lease under the account's name and commands; the lease
    // outlives input staleness (0.5 s): typed line by line, the arm still works.
    const lease = await rest(srv.url, 'POST', '/pilot', { token: alice.token, body: { name: 'ignored' } });
    assert.equal(lease.status, 200, JSON.stringify(lease.json));
    assert.equal(lease.json.token, alice.token);
    assert.equal(lease.json.pilot.name, 'alice');
    assert.equal(lease.json.lease_timeout_s, 5);
    await sleep(1500);
    const arm = await rest(srv.url, 'POST', '/arm', { token: alice.token });
    assert.equal(arm.status, 200, JSON.stringify(arm.json));
    assert.equal(arm.json.armed, true);
    refused(await rest(srv.url, 'POST', '/disarm', { token: sam.token }), 409, 'pilot_taken');
    assert.equal((await rest(srv.url, 'POST', '/disarm', { token: alice.token })).status, 200);

    // /ws: the token as a query parameter; no token, no socket.
    assert.equal((await openWs(srv.url)).status, 401);
    const o = await openWs(srv.url, olga.token);
    assert.ok(o.ws, 'the observer opens a socket');
    o.ws.send(JSON.stringify({ type: 'hello', protocol: '1.0', role: 'pilot', name: 'mallory' }));
    const welcome = await waitMessage(o.messages, (m) => m.type === 'welcome');
    assert.equal(welcome.role, 'observer');
    assert.equal(welcome.name, 'olga', 'the login names the sender, not the hello');
    const err = await waitMessage(o.messages, (m) => m.type === 'error');
    assert.equal(err.code, 'forbidden');
    assert.equal(err.field, 'role');
    o.ws.close();

    // Logged out: the token is dead.
    assert.equal((await rest(srv.url, 'POST', '/logout', { token: olga.token })).json.logged_out, true);
    refused(await rest(srv.url, 'GET', '/state', { token: olga.token }), 401, 'unauthenticated');
  } finally {
    await srv.stopCleanly();
  }
});

test('first run: the first request creates the admin, only while no account exists', async () => {
  const cfg = config('first', {});
  const srv = await startServer(['--config', cfg], { auth: true });
  try {
    assert.equal((await rest(srv.url, 'GET', '/auth')).json.setup_needed, true);
    refused(await rest(srv.url, 'POST', '/setup', { body: { name: 'root', password: 'short' } }), 400, 'weak_password');
    const [first, second] = await Promise.all([
      rest(srv.url, 'POST', '/setup', { body: { name: 'root', password: 'root-password' } }),
      rest(srv.url, 'POST', '/setup', { body: { name: 'eve', password: 'eve-password' } }),
    ]);
    assert.equal(first.status, 200, JSON.stringify(first.json));
    assert.equal(first.json.role, 'admin');
    refused(second, 409, 'setup_done');
    assert.equal((await rest(srv.url, 'GET', '/auth')).json.setup_needed, false);
    assert.equal((await rest(srv.url, 'GET', '/state', { token: first.json.token })).status, 200);
  } finally {
    await srv.stopCleanly();
  }
});

test('anonymous observers watch without a password and never pilot', async () => {
  const cfg = config('classroom', { anonymous_observers: true });
  const srv = await startServer(['--config', cfg], { auth: true });
  try {
    assert.equal((await rest(srv.url, 'GET', '/state')).status, 200);
    refused(await rest(srv.url, 'POST', '/pilot', { body: {} }), 401, 'unauthenticated');
    const o = await openWs(srv.url);
    assert.ok(o.ws);
    o.ws.send(JSON.stringify({ type: 'hello', protocol: '1.0', role: 'pilot' }));
    assert.equal((await waitMessage(o.messages, (m) => m.type === 'error')).code, 'unauthenticated');
    o.ws.close();
  } finally {
    await srv.stopCleanly();
  }
});
