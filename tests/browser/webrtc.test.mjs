// WebRTC from the real scorpiond to Debian's Chromium inside a loopback-only network namespace
// (no interface but lo, so 127.0.0.1 is the only ICE address: the server must add it itself).
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/webrtc.test.mjs
// The file re-runs itself under `unshare -n` (root) or `unshare -rn`, brings lo up, then:
//   - a test page (only this page calls getUserMedia, which makes Chromium expose host
//     candidates) reaches `connected`, framesDecoded rises and the codec is H.264 (getStats);
//   - teardown: a closed tab, a dropped socket (ss -K) and a frozen browser (SIGSTOP on every
//     Chromium process of this profile) each release the vehicle's peer within 2 s, and its
//     webrtcbin stops taking RTP (GET /api/v1/webrtc: peers, created/released, rtp bytes).
import assert from 'node:assert/strict';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import { cp, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { readdirSync, readFileSync } from 'node:fs';
import http from 'node:http';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { authArgs } from '../integration/lib/auth-defaults.mjs';

const HERE = fileURLToPath(import.meta.url);
const REPO = path.resolve(path.dirname(HERE), '../..');
const SCORPIOND = path.resolve(process.env.SCORPIOND ?? path.join(REPO, 'build/release/server/scorpiond'));
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

if (!process.env.SCORPION_IN_NETNS) {
  // Outside: run this same file in a fresh loopback-only namespace and report its result.
  test('webrtc in a loopback-only network namespace', () => {
    const unshareArgs = process.getuid?.() === 0 ? ['-n'] : ['-rn'];
    const env = { ...process.env, SCORPION_IN_NETNS: '1' };
    delete env.NODE_TEST_CONTEXT;  // the inner run is a test run of its own, not a subtest
    const r = spawnSync('unshare', [...unshareArgs, 'sh', '-c',
      `ip link set lo up && exec "${process.execPath}" --test --test-reporter=spec "${HERE}"`], {
      encoding: 'utf8',
      env,
      timeout: 170_000,
    });
    process.stdout.write(r.stdout ?? '');
    process.stderr.write(r.stderr ?? '');
    assert.equal(r.error, undefined, `cannot run unshare: ${r.error?.message}`);
    assert.equal(r.status, 0, 'the tests inside the namespace failed (see above)');
    // Guard against an inner run that ran nothing: it must report its passes.
    assert.match(r.stdout ?? '', /ℹ pass [1-9]/, 'no test ran inside the namespace');
    assert.match(r.stdout ?? '', /ℹ fail 0/);
  });
} else {
  const { chromium } = await import('playwright-core');

  function interfaces() {
    return execFileSync('ip', ['-o', 'addr'], { encoding: 'utf8' });
  }

  function startServer(config) {
    return new Promise((resolve, reject) => {
      const child = spawn(SCORPIOND, ['--port', '0', ...authArgs(), '--config', config], { stdio: ['ignore', 'pipe', 'pipe'] });
      let out = '';
      const timer = setTimeout(() => reject(new Error(`scorpiond printed no URL in 15 s:\n${out}`)), 15_000);
      const onData = (d) => {
        out += d;
        const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
        if (m && !child.port) {
          child.port = Number(m[1]);
          clearTimeout(timer);
          resolve({ child, port: child.port, output: () => out });
        }
      };
      child.stdout.on('data', onData);
      child.stderr.on('data', onData);
      child.on('exit', (code) => reject(new Error(`scorpiond exited (${code}):\n${out}`)));
    });
  }

  // The test page: getUserMedia once (host candidates), then the console's own modules.
  const TEST_PAGE = `<!doctype html><meta charset="utf-8"><title>webrtc test</title>
<video id="v" muted autoplay playsinline style="width:640px"></video>
<script type="module">
import { ConsoleClient } from '/js/connection.js';
import { WebRtcTransport } from '/js/webrtc.js';
window.events = [];
const media = await navigator.mediaDevices.getUserMedia({ video: true });
for (const t of media.getTracks()) t.stop();
const client = new ConsoleClient({ url: 'ws://' + location.host + '/ws', name: 'webrtc-test', wantPilot: false });
window.client = client;
client.addEventListener('webrtc_ice', (e) => window.events.push(['server-ice', e.detail.candidate]));
const welcomed = new Promise((r) => client.addEventListener('welcome', r, { once: true }));
client.start();
await welcomed;
const t = new WebRtcTransport({ client, camera: 'front', video: document.getElementById('v'), timeoutMs: 15000 });
window.transport = t;
t.addEventListener('connected', (e) => window.events.push(['connected', e.detail.firstFrameMs]));
t.addEventListener('fallback', (e) => window.events.push(['fallback', e.detail.reason]));
t.addEventListener('frame', (e) => { window.lastRtp = e.detail.rtpTimestamp; });
t.start();
window.stats = async () => {
  const out = { framesDecoded: 0, bytesReceived: 0, codec: null, state: t.pc?.connectionState, local: [], remote: [] };
  if (!t.pc) return out;
  const r = await t.pc.getStats();
  const codecs = new Map();
  r.forEach((s) => { if (s.type === 'codec') codecs.set(s.id, s.mimeType); });
  r.forEach((s) => {
    if (s.type === 'inbound-rtp' && s.kind === 'video') {
      out.framesDecoded = s.framesDecoded; out.bytesReceived = s.bytesReceived; out.codec = codecs.get(s.codecId) ?? null;
    }
    if (s.type === 'local-candidate') out.local.push(s.address);
    if (s.type === 'remote-candidate') out.remote.push(s.address);
  });
  return out;
};
window.ready = true;
</script>`;

  // One connection per request (no keep-alive): `ss -K` below must find only the browser's.
  function webrtcStatus(port) {
    return new Promise((resolve, reject) => {
      http.get({ host: '127.0.0.1', port, path: '/api/v1/webrtc', agent: false }, (res) => {
        let body = '';
        res.on('data', (d) => (body += d));
        res.on('end', () => resolve(JSON.parse(body).cameras.find((c) => c.camera === 'front')));
      }).on('error', reject);
    });
  }

  async function waitFor(fn, ms, what) {
    const end = Date.now() + ms;
    let last;
    while (Date.now() < end) {
      last = await fn();
      if (last) return last;
      await sleep(50);
    }
    throw new Error(`${what} within ${ms} ms`);
  }

  // The browser's own processes (this profile only), for SIGSTOP/SIGCONT by pid.
  function chromiumPids(userDir) {
    const pids = [];
    for (const d of readdirSync('/proc')) {
      if (!/^\d+$/.test(d)) continue;
      try {
        const cmd = readFileSync(`/proc/${d}/cmdline`, 'utf8');
        if (cmd.includes(userDir) && cmd.includes('chrom')) pids.push(Number(d));
      } catch {
        // gone meanwhile
      }
    }
    return pids;
  }

  test('WebRTC in a loopback-only namespace: connected, H.264 decoded, strict teardown', { timeout: 150_000 }, async (t) => {
    assert.doesNotMatch(interfaces(), /inet (?!127\.)/, 'the namespace has an address besides loopback');
    const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-webrtc-'));
    const config = path.join(dir, 'config.json');
    // The console's files plus the test page, served by scorpiond itself (a page from anywhere
    // else is a "public" origin to Chromium, which then blocks its WebSocket to 127.0.0.1).
    const webRoot = path.join(dir, 'web');
    await cp(path.join(REPO, 'web'), webRoot, { recursive: true });
    await writeFile(path.join(webRoot, 'webrtc-test.html'), TEST_PAGE);
    await writeFile(config, JSON.stringify({
      server: { web_root: webRoot },
      cameras: { front: { kind: 'test' } },
      recording: { dir: path.join(dir, 'recordings') },
    }));
    const server = await startServer(config);
    const origin = `http://127.0.0.1:${server.port}`;
    const userDir = path.join(dir, 'profile');
    const context = await chromium.launchPersistentContext(userDir, {
      executablePath: CHROMIUM,
      headless: true,
      args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
        '--disable-sync', '--no-first-run', '--allow-loopback-in-peer-connection',
        '--use-fake-ui-for-media-stream', '--use-fake-device-for-media-stream'],
    });
    const pageErrors = [];
    const open = async () => {
      const page = await context.newPage();
      const log = [];
      page.on('pageerror', (e) => pageErrors.push(e.message));
      page.on('console', (m) => log.push(m.text()));
      await page.goto(`${origin}/webrtc-test.html`);
      await page.waitForFunction(() => window.ready === true, null, { timeout: 10_000 }).catch((e) => {
        throw new Error(`the test page did not start: ${e.message}; page errors ${pageErrors}; console ${log}`);
      });
      const first = await page.waitForFunction(() => window.events.find((e) => e[0] === 'connected' || e[0] === 'fallback'),
        null, { timeout: 20_000 }).then((h) => h.jsonValue());
      assert.equal(first[0], 'connected', `WebRTC did not connect: ${JSON.stringify(await page.evaluate(() => window.events))}`);
      return { page, firstFrameMs: first[1] };
    };
    try {
      const status0 = await webrtcStatus(server.port);
      const baseCreated = status0.created;

      await t.test('connected with H.264 frames decoded, over 127.0.0.1 only', async () => {
        const { page, firstFrameMs } = await open();
        const s1 = await page.evaluate(() => window.stats());
        await sleep(1500);
        const s2 = await page.evaluate(() => window.stats());
        assert.equal(s2.state, 'connected');
        assert.match(s2.codec ?? '', /^video\/H264$/i, `codec ${s2.codec}`);
        assert.ok(s2.framesDecoded > s1.framesDecoded + 10, `framesDecoded ${s1.framesDecoded} -> ${s2.framesDecoded}`);
        assert.ok(s2.remote.every((a) => a === '127.0.0.1'), `remote candidates ${s2.remote}`);
        const ice = (await page.evaluate(() => window.events)).filter((e) => e[0] === 'server-ice');
        assert.ok(ice.length > 0 && ice.every((e) => e[1] === '' || / 127\.0\.0\.1 /.test(e[1])), JSON.stringify(ice));
        assert.ok(Number.isFinite(await page.evaluate(() => window.lastRtp)), 'rtpTimestamp in requestVideoFrameCallback');
        const st = await webrtcStatus(server.port);
        assert.equal(st.peer_count, 1);
        assert.equal(st.encoder, 'x264');
        assert.ok(st.keyframes_forced >= 1, 'a keyframe was forced for the new viewer');
        t.diagnostic(`first frame ${firstFrameMs.toFixed(0)} ms after webrtc_start`);
        await page.close();
      });

      const releasedWithin = async (what, cut, restore = async () => {}) => {
        const before = await webrtcStatus(server.port);
        const createdBefore = before.created;
        const { page } = await open();
        const during = await waitFor(async () => {
          const s = await webrtcStatus(server.port);
          return s.created === createdBefore + 1 && s.peer_count === 1 && s.peers[0]?.rtp_bytes > 0 ? s : null;
        }, 5000, `${what}: the peer did not carry RTP`);
        const t0 = Date.now();
        await cut(page);
        // Released: every peer up to this one has left the pipeline (a console that reconnects
        // after a dropped socket may already have started a new one).
        await waitFor(async () => {
          const s = await webrtcStatus(server.port);
          return s.released >= during.created && s.peers.every((p) => p.peer > during.peers[0].peer) ? s : null;
        }, 2000, `${what}: the peer was not released`);
        const ms = Date.now() - t0;
        await restore(page);
        t.diagnostic(`${what}: released after ${ms} ms`);
        return ms;
      };

      await t.test('a closed tab releases its peer within 2 s', async () => {
        await releasedWithin('tab closed', (page) => page.close());
      });

      await t.test('a dropped socket releases its peer within 2 s', async () => {
        await releasedWithin('socket dropped', async () => {
          // Kill the browser's end of /ws (the server's end sees silence or a reset).
          execFileSync('ss', ['-K', 'dst', '127.0.0.1', 'dport', '=', String(server.port)]);
        }, async (page) => page.close());
      });

      await t.test('a frozen browser (SIGSTOP) releases its peer within 2 s', async () => {
        let pids = [];
        await releasedWithin('browser SIGSTOPped', async () => {
          pids = chromiumPids(userDir);
          assert.ok(pids.length > 0, 'no Chromium process found for this profile');
          for (const p of pids) process.kill(p, 'SIGSTOP');
        }, async (page) => {
          for (const p of pids) process.kill(p, 'SIGCONT');
          await page.close().catch(() => {});
        });
      });

      const final = await waitFor(async () => {
        const s = await webrtcStatus(server.port);
        return s.peer_count === 0 ? s : null;
      }, 3000, 'peers left after every page closed');
      assert.equal(final.released, final.created);
      assert.ok(final.created >= baseCreated + 4);
      assert.deepEqual(pageErrors, []);
    } finally {
      await context.close().catch(() => {});
      server.child.kill('SIGTERM');
      await new Promise((r) => server.child.once('exit', r));
      await rm(dir, { recursive: true, force: true });
    }
  });
}
