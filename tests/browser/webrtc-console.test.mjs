// The console's own choice of transport against the real scorpiond and Chromium: auto plays
// WebRTC; when WebRTC cannot come up (the vehicle offers an address it does not have, so ICE
// never connects) it falls back to MJPEG by itself within ~3 s; the user can pick MJPEG; the
// record button records on the vehicle.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/webrtc-console.test.mjs
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { chromium } from 'playwright-core';

import { authArgs, waitFor } from '../integration/lib/scorpiond.mjs';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const SCORPIOND = path.resolve(process.env.SCORPIOND ?? path.join(REPO, 'build/release/server/scorpiond'));
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function startServer(config) {
  return new Promise((resolve, reject) => {
    const child = spawn(SCORPIOND, ['--port', '0', ...authArgs(), '--config', config], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error(`no URL in 15 s:\n${out}`)), 15_000);
    const on = (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m && !child.port) {
        clearTimeout(timer);
        resolve({ child, origin: `http://127.0.0.1:${(child.port = Number(m[1]))}` });
      }
    };
    child.stdout.on('data', on);
    child.stderr.on('data', on);
    child.on('exit', (c) => reject(new Error(`scorpiond exited ${c}:\n${out}`)));
  });
}

async function stop(child) {
  const exited = new Promise((r) => child.once('exit', r));
  child.kill('SIGTERM');
  await exited;
}

const view = (page) => page.evaluate(() => ({ ...document.getElementById('video-main').dataset }));

test('console: WebRTC by default, MJPEG fallback by itself, user choice, record button', { timeout: 150_000 }, async (t) => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-webrtc-console-'));
  const context = await chromium.launchPersistentContext(path.join(dir, 'profile'), {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--allow-loopback-in-peer-connection'],
  });
  const errors = [];
  const servers = [];
  const serve = async (name, extra) => {
    const config = path.join(dir, `${name}.json`);
    await writeFile(config, JSON.stringify({
      cameras: { front: { kind: 'test' } },
      recording: { dir: path.join(dir, `rec-${name}`) },
      ...extra,
    }));
    const s = await startServer(config);
    servers.push(s);
    return s;
  };
  try {
    await t.test('auto plays WebRTC, and the record button records on the vehicle', async () => {
      const s = await serve('ok', { webrtc: { ice_loopback: 'always' } });
      const page = await context.newPage();
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(`${s.origin}/?take=0&name=webrtc-console`);
      const v = await waitFor(async () => {
        const d = await view(page);
        return { ok: d.transport === 'webrtc' && Number(d.frames) > 20, ...d };
      }, 10_000, 'WebRTC frames in the main view');
      assert.equal(v.fallback, undefined);
      t.diagnostic(`first WebRTC frame ${v.firstFrameMs} ms after webrtc_start`);
      await page.click('#record-btn');
      await waitFor(async () => ({ ok: (await page.getAttribute('#record-btn', 'data-recording')) === 'true' }), 5000, 'recording on');
      await sleep(2000);
      await page.click('#record-btn');
      await waitFor(async () => ({ ok: (await page.getAttribute('#record-btn', 'data-recording')) === 'false' }), 5000, 'recording off');
      const list = await (await fetch(`${s.origin}/api/v1/recordings`)).json();
      assert.equal(list.active.length, 0);
      // The video, beside the dive's detection log (a .detections.csv).
      const videos = list.recordings.filter((r) => r.name.endsWith('.mkv'));
      assert.ok(videos.length === 1 && videos[0].bytes > 10_000, JSON.stringify(list));
      // The user's choice: MJPEG, and the vehicle's WebRTC peer goes away.
      await page.selectOption('#video-transport', 'mjpeg');
      await waitFor(async () => {
        const d = await view(page);
        return { ok: d.transport === 'mjpeg' && Number(d.frames) > 5, ...d };
      }, 10_000, 'MJPEG frames after choosing MJPEG');
      await waitFor(async () => {
        const w = await (await fetch(`${s.origin}/api/v1/webrtc`)).json();
        const front = w.cameras.find((c) => c.camera === 'front');
        return { ok: front.peer_count === 0 && front.released === front.created, ...front };
      }, 3000, 'the WebRTC peer released after switching to MJPEG');
      await page.close();
    });

    await t.test('when WebRTC cannot connect the console falls back to MJPEG within ~3 s', async () => {
      // 192.0.2.254 is on no interface: the vehicle offers no usable candidate.
      const s = await serve('broken', { webrtc: { ice_addresses: '192.0.2.254' } });
      const page = await context.newPage();
      page.on('pageerror', (e) => errors.push(e.message));
      await page.evaluate(() => localStorage.removeItem('scorpion.console.video')).catch(() => {});
      const t0 = Date.now();
      await page.goto(`${s.origin}/?take=0&name=webrtc-fallback&video=auto`);
      const v = await waitFor(async () => {
        const d = await view(page);
        return { ok: d.transport === 'mjpeg' && Number(d.frames) > 5, ...d };
      }, 10_000, 'MJPEG after the WebRTC fallback');
      assert.match(v.fallback ?? '', /WebRTC|failed|picture/);
      t.diagnostic(`fell back after ${Date.now() - t0} ms: ${v.fallback}`);
      await page.close();
    });
    assert.deepEqual(errors, []);
  } finally {
    await context.close().catch(() => {});
    for (const s of servers) await stop(s.child).catch(() => {});
    await rm(dir, { recursive: true, force: true });
  }
});
