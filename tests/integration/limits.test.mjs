// Overload on the real scorpiond: a per-client rate limit on /ws (input at 50 Hz passes, a
// flood is answered with a few rate_limited errors and the socket stays open) and a maximum
// number of /ws clients (one more is refused with 503 naming the limit).
//   SCORPIOND=... node --test tests/integration/limits.test.mjs
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import WebSocket from 'ws';
import { Client, pushInput, schemaValidators, sleep, startServer } from './lib/scorpiond.mjs';

const validators = schemaValidators();
const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-limits-'));
after(() => rmSync(dir, { recursive: true, force: true }));

function configFile(name, body) {
  const file = path.join(dir, `${name}.json`);
  writeFileSync(file, JSON.stringify(body));
  return file;
}

test('rate limit: 50 Hz input passes, a flood gets rate_limited and the socket stays', async () => {
  const srv = await startServer(['--config', configFile('rate', { server: { ws_rate_limit: 100, ws_rate_burst: 100 } })]);
  const c = new Client(srv.url, validators);
  try {
    await c.open();
    assert.equal((await c.hello('pilot', 'flooder')).role, 'pilot');
    // Input at 50 Hz with a command every 100 ms for 3 s: nothing refused.
    const input = pushInput(c, [0, 0, 0, 0], 50);
    for (let i = 0; i < 30; i++) {
      c.send({ type: 'set_mode', mode: 'manual', id: 1000 + i });
      await sleep(100);
    }
    input.stop();
    await c.next((m) => m.type === 'ack' && m.id === 1029);
    assert.deepEqual(c.messages.filter((m) => m.type === 'error'), [], 'nothing refused at 50 Hz');
    // 2000 messages at once, each answered when it passes (the pilot asking for its own seat:
    // already_pilot, nothing changes): the burst and the refill pass, the rest is dropped with
    // a rate_limited error.
    await sleep(1100); // the bucket is full again
    const at = c.mark();
    const t0 = Date.now();
    for (let i = 0; i < 2000; i++) c.send({ type: 'request_pilot', id: 5000 + i });
    const limited = await c.next((m) => m.type === 'error' && m.code === 'rate_limited', 5000, { fromIndex: at });
    assert.match(limited.message, /more than 100 a second \(burst 100, server.ws_rate_limit\)/);
    await sleep(1500);
    const after = c.messages.slice(at);
    const passed = after.filter((m) => m.id >= 5000);
    assert.ok(passed.every((m) => m.code === 'already_pilot'), JSON.stringify(passed[0]));
    const spanS = (Math.max(...passed.map((m) => m._rx)) - t0) / 1000;
    assert.ok(passed.length >= 100 && passed.length <= 100 + 100 * spanS + 10,
      `${passed.length} of 2000 passed in ${spanS.toFixed(2)} s (burst 100, then 100/s)`);
    const errors = after.filter((m) => m.type === 'error' && m.code === 'rate_limited');
    assert.ok(errors.length >= 1 && errors.length <= 3, `one rate_limited error a second at most, got ${errors.length}`);
    // The socket is open and the session still the pilot's: a command is answered.
    c.send({ type: 'set_mode', mode: 'stabilize', id: 77 });
    const ack = await c.next((m) => m.id === 77, 3000, { fromIndex: at });
    assert.equal(ack.type, 'ack', JSON.stringify(ack));
    assert.equal(c.ws.readyState, WebSocket.OPEN);
    assert.deepEqual(c.schemaErrors, []);
  } finally {
    c.ws.close();
    await srv.stopCleanly();
  }
});

function upgrade(url) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url.replace('http', 'ws') + '/ws');
    ws.once('open', () => resolve({ ws }));
    ws.once('unexpected-response', (_req, res) => {
      let body = '';
      res.on('data', (d) => (body += d));
      res.on('end', () => resolve({ status: res.statusCode, retryAfter: res.headers['retry-after'], body: JSON.parse(body) }));
    });
  });
}

test('max clients: one more /ws upgrade is refused with 503 naming the limit', async () => {
  const srv = await startServer(['--config', configFile('max', { server: { max_clients: 3 } })]);
  const open = [];
  try {
    for (let i = 0; i < 3; i++) {
      const c = new Client(srv.url, validators);
      await c.open();
      await c.hello('observer', `watcher-${i}`);
      open.push(c);
    }
    const refused = await upgrade(srv.url);
    assert.equal(refused.status, 503);
    assert.equal(refused.body.error.code, 'too_many_clients');
    assert.match(refused.body.error.message, /3 WebSocket clients are connected.*server.max_clients 3/);
    assert.equal(refused.retryAfter, '5');
    // REST still answers, and a closed console frees its place.
    assert.equal((await fetch(`${srv.url}/api/v1/state`)).status, 200);
    await open.pop().close();
    await sleep(200);
    const again = await upgrade(srv.url);
    assert.ok(again.ws, `a place was free: ${JSON.stringify(again)}`);
    again.ws.close();
  } finally {
    for (const c of open) c.ws.close();
    await srv.stopCleanly();
  }
});
