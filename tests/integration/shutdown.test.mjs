// SIGTERM while every kind of client is busy: /ws sessions with WebRTC peers being set up,
// MJPEG viewers (one reading, one that stopped reading), a snapshot, a recording being written,
// a download held up by a client that does not read, an idle keep-alive connection. scorpiond
// must leave with 0, drained (no connection abandoned, no peer left un-reaped) and without a
// sanitizer report, every time (LeakSanitizer checks it at exit in the ASan build). Several
// rounds put the signal at different moments; SCORPION_SHUTDOWN_ROUNDS=50 for a soak.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import net from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { openMjpeg } from './lib/mjpeg.mjs';
import { Client, schemaValidators, sleep, startServer, stopServer } from './lib/scorpiond.mjs';

const validators = schemaValidators();
const ROUNDS = Number(process.env.SCORPION_SHUTDOWN_ROUNDS ?? 4);

// A raw HTTP request on its own socket; the socket is paused (nothing read) when pause is set.
function rawGet(port, target, { pause = false } = {}) {
  const sock = net.connect(port, '127.0.0.1');
  sock.on('error', () => {});
  sock.on('connect', () => {
    sock.write(`GET ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n`);
    if (pause) sock.pause();
  });
  if (!pause) sock.on('data', () => {});
  return sock;
}

const sanitizer = /AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:|Segmentation fault/;

for (let round = 0; round < ROUNDS; round++) {
  test(`round ${round + 1}: SIGTERM with every kind of client busy exits 0, sanitizer-clean`, async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-shutdown-'));
    const config = path.join(dir, 'config.json');
    // The first round uses the built-in synthetic cameras (as the console tests do), the others
    // the cheaper test pattern, so later rounds are about timing, not rendering.
    const cameras = round === 0 ? {} : { cameras: { front: { kind: 'test' }, wide: { kind: 'test', pattern: 'snow' } } };
    writeFileSync(config, JSON.stringify({ ...cameras, recording: { dir: path.join(dir, 'rec') } }));
    const s = await startServer(['--config', config], { timeoutMs: 30000 });
    const sockets = [];
    const clients = [];
    try {
      for (let i = 0; i < 2; i++) {
        const c = new Client(s.url, validators);
        clients.push(c);
        await c.open();
        await c.hello('observer', `shutdown-${i}`);
        c.send({ type: 'webrtc_start', camera: i === 0 ? 'front' : 'wide' });
      }
      const mj = openMjpeg(s.port, '/video/front.mjpg?overlay=1');
      sockets.push(mj.socket);
      sockets.push(rawGet(s.port, '/video/wide.mjpg', { pause: true }));
      sockets.push(rawGet(s.port, '/video/front/snapshot.jpg'));
      sockets.push(rawGet(s.port, '/api/v1/state'));  // then idle on keep-alive
      const rec = await fetch(`${s.url}/api/v1/recordings`, {
        method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ camera: 'front', name: 'r.mkv' }),
      });
      assert.equal(rec.status, 201, await rec.text());
      await clients[0].next((m) => m.type === 'webrtc_sdp', 15000);
      await sleep(1200);
      sockets.push(rawGet(s.port, '/api/v1/recordings/r.mkv', { pause: true }));
      // The signal at a different moment of each round: peers, encoders and writers mid-way.
      await sleep(150 * round);
      const code = await stopServer(s.proc);
      const out = s.output();
      assert.doesNotMatch(out, sanitizer, out.slice(-6000));
      assert.equal(code, 0, `scorpiond exited with ${code}:\n${out.slice(-4000)}`);
      assert.match(out, /thrusters neutral/);
      // Drained: every connection closed and every peer reaped, nothing abandoned.
      assert.doesNotMatch(out, /did not close within|still leaving/, out.slice(-3000));
    } finally {
      for (const c of clients) c.close();
      for (const k of sockets) k.destroy();
      if (s.proc.exitCode === null && s.proc.signalCode === null) s.proc.kill('SIGKILL');
      rmSync(dir, { recursive: true, force: true });
    }
  });
}
