// The console watching through a real topside Janus (docs/scale-out.md): scorpiond pushes the
// front camera's H.264 to Janus and creates its mountpoint; headless Chromium opens the console,
// which finds the topside server (GET /api/v1/janus), watches through it, says so on the path
// badge, and matches the detections to the frames by RTP time (Janus shifts each viewer's RTP
// clock by a constant, which the console learns), and the viewer's keyframe requests come back
// from Janus as RTCP PLI/FIR. Then Janus "goes away" for the console (a mountpoint it cannot watch) and the
// console falls back to direct WebRTC by itself. Needs a Janus reachable at JANUS_URL over a
// real interface (Janus offers no loopback ICE): tests/browser/topside-netns.sh makes one in a
// network namespace and runs this file.
import assert from 'node:assert/strict';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { chromium } from 'playwright-core';

import { startServer, waitFor } from '../integration/lib/scorpiond.mjs';

const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const JANUS_URL = process.env.JANUS_URL;
const SHOTS = process.env.SCORPION_ARTIFACTS ? path.join(process.env.SCORPION_ARTIFACTS, 'topside') : null;

const view = (page) => page.evaluate(() => {
  const el = document.getElementById('video-main');
  return { ...el.dataset, path: el.querySelector('.video-path')?.textContent ?? '' };
});

test('console: watch via the topside Janus, overlays in sync, fallback to direct WebRTC', { timeout: 170_000 }, async (t) => {
  assert.ok(JANUS_URL, 'set JANUS_URL (tests/browser/topside-netns.sh does)');
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-topside-'));
  const config = path.join(dir, 'config.json');
  await writeFile(config, JSON.stringify({
    recording: { dir: path.join(dir, 'rec') },
    janus: { url: JANUS_URL, cameras: { front: { port: 5104, mountpoint_id: 41 } } },
  }));
  const s = await startServer(['--config', config]);
  const context = await chromium.launchPersistentContext(path.join(dir, 'profile'), {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
  });
  const errors = [];
  try {
    const up = await waitFor(async () => {
      const j = await (await fetch(`${s.url}/api/v1/janus`)).json();
      const front = j.cameras?.[0] ?? {};
      return { ok: j.state === 'up' && front.created && front.receiving, ...j };
    }, 15_000, 'the mountpoint created on Janus and receiving our RTP');
    t.diagnostic(`janus: ${JSON.stringify(up.cameras[0])}`);

    const page = await context.newPage();
    page.on('pageerror', (e) => errors.push(e.message));
    await page.setViewportSize({ width: 1366, height: 768 });
    await page.goto(`${s.url}/?take=0&name=topside`);
    const v = await waitFor(async () => {
      const d = await view(page);
      return { ok: d.transport === 'topside' && Number(d.frames) > 30, ...d };
    }, 20_000, 'frames through the topside server');
    assert.equal(v.path, 'via topside server');
    assert.equal(v.fallback, undefined);
    t.diagnostic(`first frame through Janus ${v.firstFrameMs} ms after the console asked`);
    // Overlay sync: a frame through Janus finds its own detections by RTP time (within one
    // 90 kHz tick, after the per-viewer offset is learnt; the overlay is drawn only for a
    // match). The detections of a frame may arrive after it is shown, so it is watched often.
    const synced = await waitFor(async () => {
      const d = await view(page);
      return { ok: d.transport === 'topside' && Number(d.overlayMatches) > 0, ...d };
    }, 40_000, 'detections matched to a frame from Janus by RTP time', 20);
    t.diagnostic(`overlay of seq ${synced.overlaySeq} drawn on the Janus frame with RTP time ${synced.rtpTs}`);
    const joined = await (await fetch(`${s.url}/api/v1/janus`)).json();
    assert.ok(joined.cameras[0].viewers >= 1 && joined.cameras[0].viewer_joins >= 1, JSON.stringify(joined));
    // Keyframes on request: Janus relays the viewer's PLI/FIR to the mountpoint's RTCP port,
    // which it learnt from our reports, and they reach the encoder (not only the viewer poll).
    assert.ok(up.cameras[0].rtcp.reports_sent >= 1 && up.cameras[0].rtcp_port === 5105, JSON.stringify(up.cameras[0]));
    const fb = await waitFor(async () => {
      const j = await (await fetch(`${s.url}/api/v1/janus`)).json();
      const r = j.cameras[0].rtcp;
      return { ok: r.pli + r.fir >= 1 && r.keyframe_requests >= 1, ...r };
    }, 10_000, 'a PLI or FIR from Janus for the new viewer');
    assert.equal(fb.malformed, 0);
    t.diagnostic(`rtcp feedback from Janus: ${JSON.stringify(fb)}`);
    // No peer on the vehicle: the picture comes from Janus, not from a WebRTC peer of ours.
    const w = await (await fetch(`${s.url}/api/v1/webrtc`)).json();
    assert.equal(w.cameras.find((c) => c.camera === 'front').peer_count, 0);
    if (SHOTS) {
      for (const [w2, h] of [[1366, 768], [1024, 768], [768, 1024]]) {
        await page.setViewportSize({ width: w2, height: h });
        await page.waitForTimeout(600);
        await page.screenshot({ path: path.join(SHOTS, `topside-${w2}x${h}.png`) });
      }
    }
    await page.close();

    // A console told of a mountpoint Janus does not have: it falls back to direct WebRTC.
    const page2 = await context.newPage();
    page2.on('pageerror', (e) => errors.push(e.message));
    await page2.route('**/api/v1/janus', async (route) => {
      const r = await route.fetch();
      const j = await r.json();
      j.cameras[0].mountpoint_id = 999;
      await route.fulfill({ response: r, json: j });
    });
    await page2.goto(`${s.url}/?take=0&name=topside-fallback`);
    const f = await waitFor(async () => {
      const d = await view(page2);
      return { ok: (d.transport === 'webrtc' || d.transport === 'mjpeg') && Number(d.frames) > 5, ...d };
    }, 20_000, 'the console fell back from the topside server');
    assert.match(f.fallback ?? '', /mountpoint 999|topside/);
    assert.notEqual(f.path, 'via topside server');
    t.diagnostic(`fell back to ${f.transport}: ${f.fallback}`);
    await page2.close();
    assert.deepEqual(errors, []);
  } finally {
    await context.close().catch(() => {});
    await s.stopCleanly();
    await rm(dir, { recursive: true, force: true });
  }
  // Stopped cleanly: scorpiond destroyed its mountpoint on Janus.
  const ids = await janusMountpoints(JANUS_URL);
  assert.ok(!ids.includes(41), `mountpoint 41 still on Janus: ${ids}`);
});

// The streaming plugin's mountpoint ids, asked the way any Janus API client asks.
async function janusMountpoints(url) {
  const post = async (p, body) => (await fetch(url + p, { method: 'POST', body: JSON.stringify({ transaction: 't', ...body }) })).json();
  const session = (await post('', { janus: 'create' })).data.id;
  const handle = (await post(`/${session}`, { janus: 'attach', plugin: 'janus.plugin.streaming' })).data.id;
  const list = await post(`/${session}/${handle}`, { janus: 'message', body: { request: 'list' } });
  await post(`/${session}`, { janus: 'destroy' });
  return (list.plugindata?.data?.list ?? []).map((m) => m.id);
}
