// The console's video panel in Debian's Chromium against the real scorpiond with two test
// cameras (640x360, 15 fps): MJPEG frames change with the sequence number rising, the
// overlay of the same frame is drawn (the test camera's ball detector), class and detector
// toggles, swap, the observer view, and closing the tab stops the server's sends.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/video.test.mjs
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { once } from 'node:events';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { authArgs, waitFor } from '../integration/lib/scorpiond.mjs';
import { launchChromium } from './console-harness.mjs';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const SCORPIOND = path.resolve(process.env.SCORPIOND ?? path.join(REPO, 'build/release/server/scorpiond'));
const ARTIFACTS = path.resolve(process.env.SCORPION_ARTIFACTS ?? path.join(REPO, 'tests/artifacts'));
const HOST = 'rov.test';
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function startServer(config) {
  return new Promise((resolve, reject) => {
    const child = spawn(SCORPIOND, ['--port', '0', ...authArgs(), '--config', config], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`scorpiond printed no URL within 15 s:\n${out}`));
    }, 15_000);
    const onData = (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({ child, port: Number(m[1]), output: () => out });
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code) => reject(new Error(`scorpiond exited with ${code}:\n${out}`)));
  });
}

async function viewState(page, id) {
  return page.evaluate((sel) => {
    const el = document.getElementById(sel);
    return { ...el.dataset };
  }, id);
}

// One detections message with a ground-truth object, dispatched on the page's /ws client.
function injectTruth(page) {
  return page.evaluate(() => window.scorpionConsole.client.dispatchEvent(new CustomEvent('detections', {
    detail: {
      type: 'detections', camera: 'front', seq: 1, t_capture_us: 0, t_mono_ns: 0, rtp_ts: 0, width: 640, height: 360,
      objects: [{ cls: 'pipe', id: 5, bbox: [10, 10, 120, 40], distance_m: 2, score: 1, detector: 'truth', track_id: 0,
        endpoints: [0, 20, 130, 30] }],
    },
  })));
}

test('video panel: MJPEG frames with rising seq, the overlay of the same frame, toggles, swap, observer, tab close', { timeout: 120_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-video-browser-'));
  const config = path.join(dir, 'cameras.json');
  await writeFile(config, JSON.stringify({
    cameras: {
      front: { kind: 'test', pattern: 'ball', width: 640, height: 360, fps: 15 },
      wide: { kind: 'test', pattern: 'smpte', width: 640, height: 360, fps: 15, hfov_deg: 102 },
    },
  }));
  await mkdir(ARTIFACTS, { recursive: true });
  const server = await startServer(config);
  const origin = `http://${HOST}:${server.port}`;
  const api = async (p) => (await fetch(`http://127.0.0.1:${server.port}/api/v1${p}`)).json();
  const context = await launchChromium(dir, { width: 1280, height: 900 });
  const errors = [];
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${origin}/?take=0&name=video-test&video=mjpeg`); // MJPEG here; WebRTC: webrtc*.test.mjs

    // Frames arrive and change: seq rises at about the camera's rate.
    const first = await waitFor(async () => {
      const s = await viewState(page, 'video-main');
      return { ok: Number(s.frames) >= 3, ...s };
    }, 10_000, 'the main view shows frames');
    assert.equal(first.camera, 'front');
    await sleep(2000);
    const later = await viewState(page, 'video-main');
    const dSeq = Number(later.seq) - Number(first.seq);
    const dFrames = Number(later.frames) - Number(first.frames);
    assert.ok(dSeq >= 15 && dFrames >= 15, `in 2 s at 15 fps: seq +${dSeq}, frames +${dFrames}`);
    const small = await viewState(page, 'video-small');
    assert.equal(small.camera, 'wide');
    assert.ok(Number(small.frames) > 0, 'the small view shows the wide camera');

    // The overlay drawn is the one of the frame on screen (same seq).
    const inStep = await waitFor(async () => {
      const s = await viewState(page, 'video-main');
      return { ok: s.overlaySeq === s.seq && s.overlayDrawn === '1', ...s };
    }, 5000, 'the overlay of the frame on screen is drawn');
    assert.equal(inStep.overlaySeq, inStep.seq);
    // The box is on the canvas: some opaque pixels on the overlay, none elsewhere.
    const opaque = await page.evaluate(() => {
      const c = document.querySelector('#video-main canvas.overlay');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
      return n;
    });
    assert.ok(opaque > 50, `${opaque} overlay pixels drawn`);
    await page.screenshot({ path: path.join(ARTIFACTS, 'video-panel.png') });

    // Per-class toggle: the ball's box goes away and comes back.
    // The toggles live in the Overlays panel, opened from the tool bar on the video.
    await page.click('#video-tools button[data-tool="overlays"]');
    await page.waitForSelector('#overlay-toggles input[data-cls="ball"]', { timeout: 5000 });
    await page.uncheck('#overlay-toggles input[data-cls="ball"]');
    await waitFor(async () => {
      const s = await viewState(page, 'video-main');
      return { ok: s.overlayDrawn === '0', ...s };
    }, 3000, 'unticking "ball" hides its boxes');
    await page.check('#overlay-toggles input[data-cls="ball"]');

    // Per-detector toggles: ground truth is off until asked for, and the choice is remembered
    // in this browser. The test cameras render no truth, so a truth frame is handed to the
    // console's own client as the server sends it (an old frame: nothing is drawn from it).
    const truthBox = '#overlay-toggles input[data-detector="truth"]';
    await injectTruth(page);
    await page.waitForSelector(truthBox, { timeout: 5000 });
    assert.equal(await page.isChecked(truthBox), false, 'the truth detector is unticked by default');
    await page.check(truthBox);

    // Swap: the wide camera is large now, and it still runs.
    await page.click('#video-swap');
    const swapped = await waitFor(async () => {
      const s = await viewState(page, 'video-main');
      return { ok: s.camera === 'wide' && Number(s.frames) >= 3, ...s };
    }, 5000, 'after swap the main view shows the wide camera');
    assert.equal(swapped.camera, 'wide');
    assert.equal((await viewState(page, 'video-small')).camera, 'front');

    // Observer view: the same panel.
    const observer = await context.newPage();
    observer.on('pageerror', (e) => errors.push(`observer: ${e.message}`));
    await observer.goto(`${origin}/observer.html?video=mjpeg`);
    await waitFor(async () => {
      const s = await viewState(observer, 'video-main');
      return { ok: Number(s.frames) >= 5, ...s };
    }, 10_000, 'the observer view shows frames');
    await injectTruth(observer);
    await observer.waitForSelector(truthBox, { timeout: 5000 });
    assert.equal(await observer.isChecked(truthBox), true, 'ticking truth is remembered in this browser');
    const before = await api('/cameras/front/stats');
    assert.equal(before.viewers, 2, 'pilot page (small view) and observer (main view) watch front');

    // Closing the tabs ends the streams: no viewer, no more sends, no more encoding.
    await observer.close();
    await page.close();
    const closed = await waitFor(async () => {
      const s = await api('/cameras/front/stats');
      return { ok: s.viewers === 0, ...s };
    }, 5000, 'the server sees the closed tabs');
    // Frames already past the valve when the last viewer left may still be encoded (the
    // one-buffer queue and the encoder: two at most); after that nothing more.
    await sleep(300);
    const settled = await api('/cameras/front/stats');
    assert.ok(settled.frames_encoded - closed.frames_encoded <= 2,
      `at most the frames in flight are encoded after the close (${closed.frames_encoded} -> ${settled.frames_encoded})`);
    await sleep(1000);
    const after = await api('/cameras/front/stats');
    assert.equal(after.frames_encoded, settled.frames_encoded, 'nothing encoded once the tabs are closed');
    assert.deepEqual(errors, []);
  } finally {
    await context.close().catch(() => {});
    const exited = once(server.child, 'exit');
    server.child.kill('SIGTERM');
    await exited;
    await rm(dir, { recursive: true, force: true });
  }
});
