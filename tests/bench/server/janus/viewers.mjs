// Viewers through the topside Janus beside direct WebRTC (docs/benchmarks.md, "Topside Janus"):
// for 1, 10, 50, 100 viewers, scorpiond's CPU, Janus's CPU, each viewer's frame rate and the
// glass-to-glass latency (the test camera draws its capture time into each frame as blocks; a
// tab reads it back at requestVideoFrameCallback, tests/bench/lib/frame-stamp.js). Up to
// MAX_TABS viewers are headless Chromium tabs, a browser context each, each a bare page using
// the console's own TopsideTransport or WebRtcTransport; beyond it one tab (for the latency)
// and light_viewers.py peers. Direct WebRTC only with tabs. Needs a Janus reached over a real
// interface: run as root through
//   SCORPIOND=build/release/server/scorpiond tests/browser/topside-netns.sh \
//     tests/bench/server/janus/viewers.mjs [counts, default 1,10,50,100] [MAX_TABS, default 10]
// which sets JANUS_URL and JANUS_PID. BENCH_VERBOSE=1 prints each light viewer's frame rate.
import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { spawn } from 'node:child_process';
import os, { tmpdir } from 'node:os';
import { createInterface } from 'node:readline';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { chromium } from 'playwright-core';

import { startServer, waitFor } from '../../../integration/lib/scorpiond.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const REPO = path.resolve(HERE, '../../../..');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const COUNTS = (process.argv[2] ?? '1,10,50,100').split(',').map(Number);
// Up to this many viewers are Chromium tabs (a browser context each); beyond it one tab
// measures the latency and the rest are light_viewers.py peers.
const MAX_TABS = Number(process.argv[3] ?? 10);
const WINDOW_MS = 10_000;
const TICK_S = 100; // USER_HZ

const PAGE = `<!doctype html><meta charset="utf-8"><video id="v" muted autoplay playsinline width="320"></video>
<canvas id="c" width="640" height="360" hidden></canvas>
<script type="module">
import { ConsoleClient } from '/js/connection.js';
import { TopsideTransport } from '/js/topside.js';
import { WebRtcTransport } from '/js/webrtc.js';
import { readStamp, sinceStamp } from '/bench-lib/frame-stamp.js';
const ctx = document.getElementById('c').getContext('2d', { willReadFrequently: true });
window.stats = { frames: 0, lat: [], first: null };
window.watch = async (path, mount) => {
  const video = document.getElementById('v');
  let t;
  if (path === 'topside') t = new TopsideTransport({ mount, video, timeoutMs: 90000 });
  else {
    const client = new ConsoleClient({ url: 'ws://' + location.host + '/ws', name: 'bench', wantPilot: false });
    const welcomed = new Promise((r) => client.addEventListener('welcome', r, { once: true }));
    client.start();
    await welcomed;
    t = new WebRtcTransport({ client, camera: 'latency', video, timeoutMs: 90000 });
  }
  t.addEventListener('connected', (e) => { window.stats.first = e.detail.firstFrameMs; });
  t.addEventListener('fallback', (e) => { window.stats.error = e.detail.reason; });
  let lastRtp;
  t.addEventListener('frame', (e) => {
    const now = Date.now();
    // A frame counts once: the callback can come again for a frame already shown (headless
    // Chromium's compositor ran at twice the camera's 15 fps).
    const rtp = e.detail.rtpTimestamp;
    if (rtp !== undefined && rtp === lastRtp) return;
    lastRtp = rtp;
    window.stats.frames++;
    // Every third frame is read back: the latency sample without a read per frame per tab.
    if (window.stats.frames % 3 !== 0) return;
    ctx.drawImage(video, 0, 0, 640, 360);
    const s = readStamp(ctx);
    if (s !== null) window.stats.lat.push(sinceStamp(now, s));
  });
  t.start();
};
window.ready = true;
</script>`;

const median = (a) => (a.length ? [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)] : NaN);

async function cpuTicks(pid) {
  const f = (await readFile(`/proc/${pid}/stat`, 'utf8')).split(') ')[1].split(' ');
  return Number(f[11]) + Number(f[12]); // utime + stime
}

const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-janus-bench-'));
const webRoot = path.join(dir, 'web');
await cp(path.join(REPO, 'web'), webRoot, { recursive: true });
await writeFile(path.join(webRoot, 'viewer.html'), PAGE);
await cp(path.join(REPO, 'tests/bench/lib'), path.join(webRoot, 'bench-lib'), { recursive: true });
const config = path.join(dir, 'config.json');
await writeFile(config, JSON.stringify({
  server: { web_root: webRoot, max_clients: 200 },
  cameras: {},
  webrtc: { test_camera: 'latency' },
  recording: { dir: path.join(dir, 'rec') },
  janus: { url: process.env.JANUS_URL, cameras: { latency: { port: 5204, mountpoint_id: 51 } } },
}));
const s = await startServer(['--config', config]);
// One browser, a context per viewer: Chromium allows 6 connections per host per network
// context, and each janus.js session holds a long-poll to Janus, so tabs of one context beyond
// the fifth or sixth never got their answers (10 tabs: 5 got frames).
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run', '--disable-background-timer-throttling',
    '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows'],
});
const rows = [];

// The light viewers (light_viewers.py): a child that answers one JSON line per request.
function startLight(n, mount) {
  const child = spawn('/usr/bin/python3', [path.join(HERE, 'light_viewers.py'), '--janus', mount.url,
    '--mountpoint', String(mount.mountpoint), '--viewers', String(n)], { stdio: ['pipe', 'pipe', 'inherit'] });
  const lines = createInterface({ input: child.stdout });
  const queue = [];
  const waiters = [];
  lines.on('line', (l) => (waiters.length ? waiters.shift()(JSON.parse(l)) : queue.push(JSON.parse(l))));
  const next = () => (queue.length ? Promise.resolve(queue.shift()) : new Promise((r) => waiters.push(r)));
  return {
    pid: child.pid,
    ready: next(),
    sample: () => { child.stdin.write('sample\n'); return next(); },
    stop: () => new Promise((r) => { child.on('exit', r); child.stdin.end('quit\n'); }),
  };
}

async function openTab(path2, mount) {
  const c = await browser.newContext();
  const p = await c.newPage();
  await p.goto(`${s.url}/viewer.html`, { timeout: 120_000 });
  await p.waitForFunction(() => window.ready === true);
  await p.evaluate(([w, m]) => window.watch(w, m), [path2, mount]);
  return p;
}

try {
  const j = await waitFor(async () => {
    const st = await (await fetch(`${s.url}/api/v1/janus`)).json();
    return { ok: st.state === 'up' && st.cameras[0].created && st.cameras[0].receiving, ...st };
  }, 20_000, 'the mountpoint on Janus');
  const mount = { url: j.public_url, mountpoint: j.cameras[0].mountpoint_id };
  for (const path2 of ['topside', 'webrtc']) {
    for (const n of COUNTS) {
      // Direct WebRTC only with tabs: the light viewers speak Janus's API.
      if (path2 === 'webrtc' && n > MAX_TABS) continue;
      const tabs = n > MAX_TABS ? 1 : n; // beyond MAX_TABS: one tab for the latency, the rest light
      const light = n > MAX_TABS ? startLight(n - tabs, mount) : null;
      const pages = [];
      for (let i = 0; i < tabs; i++) pages.push(await openTab(path2, mount));
      await waitFor(async () => {
        const f = await Promise.all(pages.map((p) => p.evaluate(() => window.stats.frames)));
        const why = await Promise.all(pages.map((p) => p.evaluate(() => window.stats.error ?? '')));
        return { ok: f.every((x) => x > 5), f, why: why.filter((w) => w) };
      }, 120_000, `${n} ${path2} viewers showing frames`);
      const lightReady = light ? await light.ready : null;
      if (light) {
        console.error(`light viewers: ${lightReady.with_frames} of ${lightReady.viewers} with frames ${lightReady.errors.join('; ')}`);
        if (lightReady.stuck.length) console.error(`  without frames: ${[...new Set(lightReady.stuck)].map((x) => `${lightReady.stuck.filter((y) => y === x).length}x ${x}`).join(', ')}`);
      }
      const before = await Promise.all(pages.map((p) => p.evaluate(() => ({ f: window.stats.frames, l: window.stats.lat.length }))));
      const l0 = light ? await light.sample() : null;
      const v0 = await cpuTicks(s.proc.pid);
      const j0 = await cpuTicks(process.env.JANUS_PID);
      const c0 = light ? await cpuTicks(light.pid) : 0;
      await new Promise((r) => setTimeout(r, WINDOW_MS));
      const v1 = await cpuTicks(s.proc.pid);
      const j1 = await cpuTicks(process.env.JANUS_PID);
      const c1 = light ? await cpuTicks(light.pid) : 0;
      const l1 = light ? await light.sample() : null;
      const load = os.loadavg()[0];
      const after = await Promise.all(pages.map((p) => p.evaluate(() => ({ f: window.stats.frames, lat: window.stats.lat, first: window.stats.first }))));
      const fps = after.map((a, i) => (a.f - before[i].f) / (WINDOW_MS / 1000));
      if (light) {
        const secs = l1.t - l0.t;
        fps.push(...l1.frames.map((f, i) => (f - l0.frames[i]) / secs));
        if (process.env.BENCH_VERBOSE) console.error('light fps', l1.frames.map((f, i) => ((f - l0.frames[i]) / secs).toFixed(1)).join(' '));
      }
      const lat = after.flatMap((a, i) => a.lat.slice(before[i].l));
      const pct = (a, b) => (((b - a) / TICK_S) / (WINDOW_MS / 1000)) * 100;
      const firsts = after.map((a) => a.first).concat(light ? lightReady.first_frame_s.map((x) => x * 1000) : []);
      const row = {
        path: path2,
        viewers: n,
        tabs,
        light: n - tabs,
        with_frames: tabs + (light ? lightReady.with_frames : 0),
        scorpiond_cpu_pct: pct(v0, v1),
        janus_cpu_pct: pct(j0, j1),
        light_client_cpu_pct: pct(c0, c1),
        load1: load,
        fps_min: Math.min(...fps),
        fps_median: median(fps),
        latency_median_ms: median(lat),
        latency_samples: lat.length,
        first_frame_median_ms: median(firsts),
      };
      rows.push(row);
      console.log(JSON.stringify(row));
      for (const p of pages) await p.context().close();
      if (light) await light.stop();
      await new Promise((r) => setTimeout(r, 3000)); // peers released before the next count
    }
  }
  console.log('\n| path | viewers | scorpiond CPU | Janus CPU | fps per viewer (min / median) | glass-to-glass median | first frame median |');
  console.log('|---|---|---|---|---|---|---|');
  for (const r of rows) {
    console.log(`| ${r.path === 'topside' ? 'via Janus' : 'direct WebRTC'} | ${r.viewers} | ${r.scorpiond_cpu_pct.toFixed(0)} % | ` +
      `${r.path === 'topside' ? `${r.janus_cpu_pct.toFixed(0)} %` : '-'} | ${r.fps_min.toFixed(1)} / ${r.fps_median.toFixed(1)} | ` +
      `${r.latency_median_ms} ms | ${Math.round(r.first_frame_median_ms)} ms |`);
  }
} finally {
  await browser.close().catch(() => {});
  await s.stop();
  await rm(dir, { recursive: true, force: true });
}
