// The pilot's explicit hand-over on the real scorpiond: request_pilot from an observer, the
// pilot's grant or deny, every client told who pilots and who asked (pilot_lease), a request
// granted at once when nobody pilots, cancelled when its socket closes, expired unanswered,
// granted when the pilot goes silent past the lease timeout; the same over REST; with auth on,
// only roles that may pilot may ask. Every /ws message is checked against proto/schemas.
//   SCORPIOND=... SCORPION_CLI=... node --test tests/integration/pilot_handover.test.mjs
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import { Client, openapiValidators, pushInput, rest, schemaValidators, sleep, startServer } from './lib/scorpiond.mjs';

const validators = schemaValidators();
const api = openapiValidators();
const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-handover-'));
after(() => rmSync(dir, { recursive: true, force: true }));

function configFile(name, body) {
  const file = path.join(dir, `${name}.json`);
  writeFileSync(file, JSON.stringify(body));
  return file;
}

async function connect(url, role, name, token = '') {
  const c = new Client(url, validators, token);
  await c.open();
  c.welcome = await c.hello(role, name);
  await c.next((m) => m.type === 'pilot_lease');
  return c;
}

// The next pilot_lease (after mark) that satisfies pred.
function lease(c, pred, at, ms = 5000) {
  return c.next((m) => m.type === 'pilot_lease' && pred(m), ms, { fromIndex: at });
}

async function command(c, msg) {
  const at = c.mark();
  const id = Math.floor(Math.random() * 1e9) + 1;
  c.send({ ...msg, id });
  return c.next((m) => (m.type === 'ack' || m.type === 'error') && m.id === id, 5000, { fromIndex: at });
}

function noSchemaErrors(...clients) {
  for (const c of clients) assert.deepEqual(c.schemaErrors, [], 'every message matches its schema');
}

function restValid(r, schema) {
  const v = api[schema];
  assert.ok(v(r.json), `${schema}: ${JSON.stringify(v.errors)} in ${JSON.stringify(r.json)}`);
}

test('request, deny, grant, cancel over /ws and REST (auth off)', async () => {
  const srv = await startServer();
  const clients = [];
  try {
    // Nobody pilots: a request is granted at once.
    const first = await connect(srv.url, 'observer', 'first');
    clients.push(first);
    let at = first.mark();
    const quick = await command(first, { type: 'request_pilot', name: 'first' });
    assert.equal(quick.type, 'ack', JSON.stringify(quick));
    const quickAnswer = await first.next((m) => m.type === 'pilot_answer', 5000, { fromIndex: at });
    assert.deepEqual([quickAnswer.request_id, quickAnswer.outcome], [quick.request_id, 'granted']);
    await lease(first, (m) => m.pilot?.session === first.welcome.session, at);
    assert.equal((await command(first, { type: 'release_pilot' })).type, 'ack');

    const alice = await connect(srv.url, 'pilot', 'alice');
    const bob = await connect(srv.url, 'observer', 'bob');
    clients.push(alice, bob);
    assert.equal(alice.welcome.role, 'pilot');
    const seen = await lease(bob, (m) => m.pilot !== null, 0);
    assert.equal(seen.pilot.name, 'alice');
    assert.equal(seen.pilot.session, alice.welcome.session, 'the holder is named by session');

    // Errors name the field and change nothing.
    let e = await command(bob, { type: 'grant_pilot', request_id: 1 });
    assert.deepEqual([e.type, e.code], ['error', 'not_pilot']);
    e = await command(alice, { type: 'grant_pilot' });
    assert.deepEqual([e.code, e.field], ['missing_field', 'request_id']);
    e = await command(alice, { type: 'deny_pilot', request_id: 999 });
    assert.deepEqual([e.code, e.field], ['not_found', 'request_id']);
    e = await command(alice, { type: 'request_pilot' });
    assert.equal(e.code, 'already_pilot');

    // bob asks: everyone sees it; alice declines; bob is told.
    at = alice.mark();
    const bobAt = bob.mark();
    const asked = await command(bob, { type: 'request_pilot', name: 'bob' });
    assert.equal(asked.type, 'ack');
    assert.match(asked.message, /waiting for the pilot 'alice'/);
    const pending = await lease(alice, (m) => m.requests.length === 1, at);
    assert.deepEqual([pending.requests[0].id, pending.requests[0].name, pending.requests[0].via], [asked.request_id, 'bob', 'ws']);
    assert.ok(pending.requests[0].expires_utc_us - pending.requests[0].t_utc_us === 30e6, 'expires after 30 s');
    await lease(bob, (m) => m.requests.length === 1, bobAt);
    const again = await command(bob, { type: 'request_pilot' });
    assert.equal(again.request_id, asked.request_id, 'one request per session: asking again renews it');
    const denied = await command(alice, { type: 'deny_pilot', request_id: asked.request_id });
    assert.equal(denied.type, 'ack');
    const no = await bob.next((m) => m.type === 'pilot_answer', 5000, { fromIndex: bobAt });
    assert.equal(no.outcome, 'denied');
    assert.match(no.message, /the pilot 'alice' declined/);
    await lease(bob, (m) => m.requests.length === 0, bobAt);

    // bob asks again; alice grants: the seat moves, alice is an observer now.
    const held = pushInput(alice, [0, 0, 0, 0], 20);
    const asked2 = await command(bob, { type: 'request_pilot' });
    assert.notEqual(asked2.request_id, asked.request_id);
    at = alice.mark();
    const granted = await command(alice, { type: 'grant_pilot', request_id: asked2.request_id });
    held.stop();
    assert.equal(granted.type, 'ack');
    assert.match(granted.message, /observer now/);
    const yes = await bob.next((m) => m.type === 'pilot_answer' && m.request_id === asked2.request_id);
    assert.equal(yes.outcome, 'granted');
    await lease(alice, (m) => m.pilot?.session === bob.welcome.session && m.requests.length === 0, at);
    const state = await alice.next((m) => m.type === 'state' && m.pilot?.name === 'bob', 5000, { fromIndex: at });
    assert.ok(state);
    const alert = await alice.next((m) => m.type === 'alert' && m.code === 'pilot_handover', 5000, { fromIndex: at });
    assert.match(alert.message, /'bob' now, after 'alice'/);
    assert.equal((await command(alice, { type: 'set_mode', mode: 'manual' })).code, 'not_pilot');
    assert.equal((await command(bob, { type: 'set_mode', mode: 'stabilize' })).type, 'ack', 'bob commands now');

    // A requester whose socket closes: its request is cancelled for everyone.
    const carol = await connect(srv.url, 'observer', 'carol');
    at = bob.mark();
    await command(carol, { type: 'request_pilot' });
    await lease(bob, (m) => m.requests.some((r) => r.name === 'carol'), at);
    at = bob.mark();
    await carol.close();
    await lease(bob, (m) => m.requests.length === 0, at);

    // REST: a script asks and waits; the /ws pilot grants it.
    let r = await rest(srv.url, 'GET', '/pilot');
    assert.equal(r.status, 200);
    restValid(r, 'PilotLease');
    assert.equal(r.json.pilot.name, 'bob');
    r = await rest(srv.url, 'POST', '/pilot/requests', { body: { name: 'script' } });
    assert.equal(r.status, 202, JSON.stringify(r.json));
    restValid(r, 'PilotRequestAnswer');
    const scriptToken = r.json.token;
    const scriptRequest = r.json.request.id;
    assert.equal(r.json.request.state, 'pending');
    assert.equal((await rest(srv.url, 'POST', '/pilot/requests', { token: scriptToken })).json.request.id, scriptRequest,
      'the same token renews its request');
    assert.equal((await rest(srv.url, 'GET', '/pilot')).json.requests[0].via, 'rest');
    r = await rest(srv.url, 'POST', `/pilot/requests/${scriptRequest}/grant`, { token: 'not-the-pilot' });
    assert.equal(r.status, 409, 'only the pilot grants');
    assert.equal((await command(bob, { type: 'grant_pilot', request_id: scriptRequest })).type, 'ack');
    r = await rest(srv.url, 'GET', `/pilot/requests/${scriptRequest}`);
    restValid(r, 'PilotRequestState');
    assert.equal(r.json.state, 'granted');
    assert.equal((await rest(srv.url, 'GET', '/pilot')).json.pilot.via, 'rest');
    assert.equal((await rest(srv.url, 'PUT', '/mode', { token: scriptToken, body: { mode: 'manual' } })).status, 200,
      'the script commands with its request token');

    // A /ws observer asks the REST pilot, which denies one and grants the next over REST.
    const dave = await connect(srv.url, 'observer', 'dave');
    clients.push(dave);
    at = dave.mark();
    const d1 = await command(dave, { type: 'request_pilot' });
    r = await rest(srv.url, 'POST', `/pilot/requests/${d1.request_id}/deny`, { token: scriptToken });
    assert.equal(r.status, 200, JSON.stringify(r.json));
    restValid(r, 'PilotRequestAnswer');
    assert.equal(r.json.request.state, 'denied');
    assert.equal((await dave.next((m) => m.type === 'pilot_answer', 5000, { fromIndex: at })).outcome, 'denied');
    const d2 = await command(dave, { type: 'request_pilot' });
    r = await rest(srv.url, 'POST', `/pilot/requests/${d2.request_id}/grant`, { token: scriptToken });
    assert.equal(r.status, 200, JSON.stringify(r.json));
    await dave.next((m) => m.type === 'pilot_answer' && m.outcome === 'granted');
    assert.equal((await rest(srv.url, 'GET', '/pilot')).json.pilot.name, 'dave');
    assert.equal((await rest(srv.url, 'PUT', '/mode', { token: scriptToken, body: { mode: 'manual' } })).status, 409,
      'the old REST pilot is no longer');
    r = await rest(srv.url, 'POST', '/pilot/requests/abc/grant', { token: scriptToken });
    assert.equal(r.status, 409, 'a non-pilot is refused before the id is looked at');
    r = await rest(srv.url, 'GET', '/pilot/requests/12345');
    assert.equal(r.status, 404);
    assert.equal(r.json.error.field, 'id');
    noSchemaErrors(first, alice, bob, carol, dave);
  } finally {
    for (const c of clients) c.ws.close();
    await srv.stopCleanly();
  }
});

test('unanswered requests expire; a pilot silent past the lease timeout hands over', async () => {
  const cfg = configFile('timeouts', { pilot: { request_timeout_s: 2, lease_timeout_s: 1.5 } });
  const srv = await startServer(['--config', cfg]);
  const clients = [];
  try {
    const alice = await connect(srv.url, 'pilot', 'alice');
    const bob = await connect(srv.url, 'observer', 'bob');
    clients.push(alice, bob);
    // alice flies (input at 50 Hz): bob's request waits, then expires after 2 s.
    const input = pushInput(alice, [0, 0, 0, 0], 50);
    let at = bob.mark();
    const asked = await command(bob, { type: 'request_pilot' });
    const t0 = Date.now();
    const expired = await bob.next((m) => m.type === 'pilot_answer', 6000, { fromIndex: at });
    const waited = Date.now() - t0;
    assert.equal(expired.outcome, 'expired');
    assert.equal(expired.request_id, asked.request_id);
    assert.ok(waited > 1700 && waited < 3500, `expired after ${waited} ms (2 s configured)`);
    assert.equal((await rest(srv.url, 'GET', `/pilot/requests/${asked.request_id}`)).json.state, 'expired');
    assert.equal((await rest(srv.url, 'GET', '/pilot')).json.pilot.name, 'alice', 'a flying pilot keeps the seat');
    // alice stops sending: 1.5 s later the waiting request gets the seat.
    at = bob.mark();
    const asked2 = await command(bob, { type: 'request_pilot' });
    input.stop();
    const t1 = Date.now();
    const granted = await bob.next((m) => m.type === 'pilot_answer', 6000, { fromIndex: at });
    assert.equal(granted.outcome, 'granted');
    assert.equal(granted.request_id, asked2.request_id);
    assert.match(granted.message, /'alice' sent nothing for/);
    const silentFor = Date.now() - t1;
    assert.ok(silentFor > 1200 && silentFor < 3500, `handed over after ${silentFor} ms of silence (1.5 s configured)`);
    assert.equal((await rest(srv.url, 'GET', '/pilot')).json.pilot.name, 'bob');
    // The pilot's socket closing with a request waiting hands the seat to it too.
    const carol = await connect(srv.url, 'observer', 'carol');
    clients.push(carol);
    const keep = pushInput(bob, [0, 0, 0, 0], 50);
    at = carol.mark();
    await command(carol, { type: 'request_pilot' });
    keep.stop();
    await bob.close();
    const third = await carol.next((m) => m.type === 'pilot_answer', 5000, { fromIndex: at });
    assert.equal(third.outcome, 'granted');
    assert.match(third.message, /lease was free/);
    noSchemaErrors(alice, bob, carol);
  } finally {
    for (const c of clients) c.ws.close();
    await srv.stopCleanly();
  }
});

function userAdd(cfg, name, role, password) {
  const cli = process.env.SCORPION_CLI;
  assert.ok(cli, 'set SCORPION_CLI to the scorpion binary (ctest does this)');
  const r = spawnSync(cli, ['user', 'add', name, '--role', role, '--password-stdin', '--config', cfg], { input: `${password}\n` });
  assert.equal(r.status, 0, r.stderr.toString());
}

test('with auth on only roles that may pilot may ask, and the login names them', async () => {
  const cfg = configFile('auth', { auth: { required: true, accounts_file: path.join(dir, 'auth-accounts.json') } });
  userAdd(cfg, 'alice', 'pilot', 'alice-password');
  userAdd(cfg, 'pete', 'pilot', 'pete-password');
  userAdd(cfg, 'olga', 'observer', 'olga-password');
  const srv = await startServer(['--config', cfg], { auth: true });
  const clients = [];
  try {
    const login = async (name) => (await rest(srv.url, 'POST', '/login', { body: { name, password: `${name}-password` } })).json.token;
    const [aliceT, peteT, olgaT] = [await login('alice'), await login('pete'), await login('olga')];
    const alice = await connect(srv.url, 'pilot', 'x', aliceT);
    const pete = await connect(srv.url, 'observer', 'y', peteT);
    const olga = await connect(srv.url, 'observer', 'z', olgaT);
    clients.push(alice, pete, olga);
    assert.equal(alice.welcome.role, 'pilot');
    const e = await command(olga, { type: 'request_pilot' });
    assert.deepEqual([e.type, e.code], ['error', 'forbidden']);
    assert.match(e.message, /role 'observer' may not send 'request_pilot'; it needs pilot, admin or script/);
    const r = await rest(srv.url, 'POST', '/pilot/requests', { token: olgaT, body: {} });
    assert.equal(r.status, 403);
    assert.equal((await rest(srv.url, 'POST', '/pilot/requests', { body: {} })).status, 401);
    assert.equal((await rest(srv.url, 'GET', '/pilot', { token: olgaT })).status, 200, 'an observer sees who asked');
    const at = alice.mark();
    const asked = await command(pete, { type: 'request_pilot', name: 'mallory' });
    const seen = await lease(alice, (m) => m.requests.length === 1, at);
    assert.equal(seen.requests[0].name, 'pete', 'the login names the requester, not the message');
    assert.equal((await command(olga, { type: 'grant_pilot', request_id: asked.request_id })).code, 'forbidden');
    assert.equal((await command(alice, { type: 'grant_pilot', request_id: asked.request_id })).type, 'ack');
    await pete.next((m) => m.type === 'pilot_answer' && m.outcome === 'granted');
    assert.equal((await rest(srv.url, 'GET', '/pilot', { token: olgaT })).json.pilot.name, 'pete');
    // pete's login over REST is not his /ws seat: a script of his asks and waits like any other.
    assert.equal((await rest(srv.url, 'POST', '/pilot/requests', { token: peteT, body: {} })).status, 202,
      'a REST request from pete waits for the pilot');
    noSchemaErrors(alice, pete, olga);
  } finally {
    for (const c of clients) c.ws.close();
    await srv.stopCleanly();
  }
});
