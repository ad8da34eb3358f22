// Glass-to-glass WebRTC latency on loopback, scorpiond against a bare webrtcbin pipeline, in one
// run with one Chromium. Each frame carries its capture time (UTC ms) drawn as blocks
// (vehicle/vision/stream/FrameStamp); the page reads it back out of the decoded picture at
// requestVideoFrameCallback and subtracts it from Date.now(). Same machine, same clock.
// Then MJPEG through the console's own reader, from the part's capture time to the drawn frame.
//   node tests/bench/server/webrtc/latency.mjs [frames]   (env SCORPIOND, BARE, CHROMIUM)
import { spawn } from 'node:child_process';
import { cp, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import readline from 'node:readline';
import { fileURLToPath } from 'node:url';
import { authArgs } from '../../../integration/lib/auth-defaults.mjs';

import { chromium } from 'playwright-core';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../..');
const SCORPIOND = process.env.SCORPIOND ?? path.join(REPO, 'build/release/server/scorpiond');
const BARE = process.env.BARE ?? path.join(REPO, 'build/release/tests/bench/server/webrtc/bench_webrtc_bare');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const FRAMES = Number(process.argv[2] ?? 200);

const PAGE = `<!doctype html><meta charset="utf-8"><video id="v" muted autoplay playsinline></video>
<canvas id="c" width="640" height="360"></canvas>
<script type="module">
import { ConsoleClient } from '/js/connection.js';
import { WebRtcTransport } from '/js/webrtc.js';
import { readStamp, sinceStamp } from '/bench-lib/frame-stamp.js';
const ctx = document.getElementById('c').getContext('2d', { willReadFrequently: true });
function collect(video, n) {
  return new Promise((resolve) => {
    const lat = [];
    let unreadable = 0;
    const tick = () => {
      const now = Date.now();
      ctx.drawImage(video, 0, 0, 640, 360);
      const s = readStamp(ctx);
      if (s === null) unreadable++;
      else lat.push(sinceStamp(now, s));
      if (lat.length >= n) resolve({ lat, unreadable });
      else video.requestVideoFrameCallback(tick);
    };
    video.requestVideoFrameCallback(tick);
  });
}
const media = await navigator.mediaDevices.getUserMedia({ video: true });
for (const t of media.getTracks()) t.stop();
window.runScorpion = async (n) => {
  const client = new ConsoleClient({ url: 'ws://' + location.host + '/ws', name: 'bench', wantPilot: false });
  const welcomed = new Promise((r) => client.addEventListener('welcome', r, { once: true }));
  client.start();
  await welcomed;
  const video = document.getElementById('v');
  const t = new WebRtcTransport({ client, camera: 'front', video, timeoutMs: 20000 });
  const marks = {};
  const t0 = performance.now();
  client.addEventListener('webrtc_sdp', () => { marks.offer ??= performance.now() - t0; });
  client.addEventListener('webrtc_state', (e) => { marks['vehicle_' + e.detail.state] ??= performance.now() - t0; });
  t.addEventListener('peer-state', (e) => { marks['browser_' + e.detail] ??= performance.now() - t0; });
  const first = new Promise((r, j) => {
    t.addEventListener('connected', (e) => r(e.detail.firstFrameMs), { once: true });
    t.addEventListener('fallback', (e) => j(new Error(e.detail.reason)), { once: true });
  });
  t.start();
  const firstFrameMs = await first;
  const out = await collect(video, n);
  t.stop();
  client.stop();
  return { ...out, firstFrameMs, marks };
};
window.runBare = async (n) => {
  const pc = new RTCPeerConnection({ iceServers: [] });
  const video = document.getElementById('v');
  const t0 = performance.now();
  pc.onicecandidate = (e) => window.toBare({ type: 'ice', candidate: e.candidate ? e.candidate.candidate : '', sdpMLineIndex: e.candidate?.sdpMLineIndex ?? 0 });
  pc.ontrack = (e) => { video.srcObject = e.streams[0]; };
  window.fromBare = async (m) => {
    if (m.type === 'offer') {
      await pc.setRemoteDescription({ type: 'offer', sdp: m.sdp });
      const a = await pc.createAnswer();
      await pc.setLocalDescription(a);
      window.toBare({ type: 'answer', sdp: a.sdp });
    } else if (m.type === 'ice') {
      await pc.addIceCandidate({ candidate: m.candidate, sdpMLineIndex: m.sdpMLineIndex }).catch(() => {});
    }
  };
  window.bareReady();
  await new Promise((r) => video.requestVideoFrameCallback(r));
  const firstFrameMs = performance.now() - t0;
  const out = await collect(video, n);
  pc.close();
  return { ...out, firstFrameMs };
};
window.ready = true;
</script>`;

const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  return s[Math.floor(s.length / 2)];
};
const pct = (a, p) => [...a].sort((x, y) => x - y)[Math.min(a.length - 1, Math.floor(a.length * p))];

function startScorpiond(config) {
  return new Promise((resolve, reject) => {
    const child = spawn(SCORPIOND, ['--port', '0', ...authArgs(), '--config', config], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m && !child.port) resolve({ child, port: (child.port = Number(m[1])) });
    });
    child.on('exit', (c) => reject(new Error(`scorpiond exited ${c}: ${out}`)));
  });
}

const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-bench-'));
const webRoot = path.join(dir, 'web');
await cp(path.join(REPO, 'web'), webRoot, { recursive: true });
await writeFile(path.join(webRoot, 'bench.html'), PAGE);
await cp(path.join(REPO, 'tests/bench/lib'), path.join(webRoot, 'bench-lib'), { recursive: true });
const config = path.join(dir, 'config.json');
await writeFile(config, JSON.stringify({
  server: { web_root: webRoot },
  cameras: {},
  webrtc: { test_camera: 'front', ice_loopback: 'always' },
  recording: { dir: path.join(dir, 'rec') },
}));
const server = await startScorpiond(config);
const context = await chromium.launchPersistentContext(path.join(dir, 'profile'), {
  executablePath: CHROMIUM,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run', '--allow-loopback-in-peer-connection',
    '--use-fake-ui-for-media-stream', '--use-fake-device-for-media-stream'],
});
try {
  const page = context.pages()[0] ?? (await context.newPage());
  await page.goto(`http://127.0.0.1:${server.port}/bench.html`);
  await page.waitForFunction(() => window.ready === true);
  const viaServer = await page.evaluate((n) => window.runScorpion(n), FRAMES);
  server.child.kill('SIGTERM');

  const bare = spawn(BARE, [], { stdio: ['pipe', 'pipe', 'inherit'] });
  await page.exposeFunction('toBare', (m) => bare.stdin.write(JSON.stringify(m) + '\n'));
  let readyResolve;
  const pageReady = new Promise((r) => (readyResolve = r));
  await page.exposeFunction('bareReady', () => readyResolve());
  const barePromise = page.evaluate((n) => window.runBare(n), FRAMES);
  await pageReady;
  readline.createInterface({ input: bare.stdout }).on('line', (l) => {
    page.evaluate((m) => window.fromBare(m), JSON.parse(l)).catch(() => {});
  });
  const viaBare = await barePromise;
  bare.kill('SIGTERM');

  const row = (name, r) =>
    `${name.padEnd(22)} median ${median(r.lat)} ms, p95 ${pct(r.lat, 0.95)} ms, min ${Math.min(...r.lat)} ms, ` +
    `first frame ${r.firstFrameMs.toFixed(0)} ms, ${r.lat.length} frames (${r.unreadable} unreadable)`;
  console.log(row('scorpiond WebRTC', viaServer));
  console.log(row('bare webrtcbin', viaBare));
  console.log(`scorpiond steps (ms after webrtc_start): ${JSON.stringify(viaServer.marks, (k, v) => (typeof v === 'number' ? Math.round(v) : v))}`);
  console.log(`ratio of medians ${(median(viaServer.lat) / median(viaBare.lat)).toFixed(2)}`);

  // MJPEG through the console itself: a 640x360@30 test camera, the console's MJPEG reader
  // (fetch, part parsing, createImageBitmap, canvas). Its #video-main[data-latency-ms] is the
  // time from the frame's capture (X-Capture-Time-Us) to the moment it is drawn, per frame.
  const mjpegConfig = path.join(dir, 'mjpeg.json');
  await writeFile(mjpegConfig, JSON.stringify({
    server: { web_root: webRoot },
    cameras: { front: { kind: 'test', pattern: 'smpte', width: 640, height: 360, fps: 30 } },
    recording: { dir: path.join(dir, 'rec') },
  }));
  const mjpegServer = await startScorpiond(mjpegConfig);
  try {
    await page.goto(`http://127.0.0.1:${mjpegServer.port}/?video=mjpeg`);
    const viaMjpeg = await page.evaluate((n) => new Promise((resolve) => {
      const el = document.getElementById('video-main');
      const lat = [];
      let lastSeq = null;
      const t0 = performance.now();
      let firstFrameMs = null;
      const tick = () => {
        const seq = el.dataset.seq;
        if (seq !== undefined && seq !== lastSeq && el.dataset.transport === 'mjpeg') {
          if (firstFrameMs === null) firstFrameMs = performance.now() - t0;
          else lat.push(Number(el.dataset.latencyMs));
          lastSeq = seq;
        }
        if (lat.length >= n) resolve({ lat, firstFrameMs, unreadable: 0 });
        else requestAnimationFrame(tick);
      };
      tick();
    }), FRAMES);
    console.log(row('scorpiond MJPEG', viaMjpeg));
  } finally {
    mjpegServer.child.kill('SIGTERM');
  }
} finally {
  await context.close().catch(() => {});
  server.child.kill('SIGKILL');
  await rm(dir, { recursive: true, force: true });
}
