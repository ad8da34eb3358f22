// Alerts on every screen, in Debian's Chromium against the real scorpiond: a pilot (1366x768) and
// two observers (1024x768 and 768x1024 tablets); a leak injected over REST shows as a critical
// banner with its alarm sounding on all three, the observers wait for the pilot, the pilot's
// Acknowledge silences every console; the instructor panel injects and clears a fault; a camera
// that dies is said so and its video comes back without a reload. The alert-to-screen time
// (server alert time to each page's render) is printed; its distribution is the bench's
// (tests/bench/alert_latency.mjs, docs/benchmarks.md).
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/alerts.test.mjs
import assert from 'node:assert/strict';
import { mkdir, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { rest, startServer, waitFor } from '../integration/lib/scorpiond.mjs';
import { ARTIFACTS, HOST, REPO, launchChromium } from './console-harness.mjs';
import { layoutProblems } from './layout-check.mjs';

const LEAK = '#alert-slot .alert-banner.sev-critical[data-code="leak"]';

async function renderedAt(page, id) {
  return page.evaluate((i) => window.scorpionConsole.alertBanner.renderTimes[i] ?? null, id);
}

test('a leak on three screens with sound, acknowledged by the pilot; instructor; camera back', { timeout: 170_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-alerts-browser-'));
  await mkdir(ARTIFACTS, { recursive: true });
  const srv = await startServer();
  const origin = `http://${HOST}:${srv.port}`;
  const observerOrigin = `http://127.0.0.1:${srv.port}`;
  const context = await launchChromium(dir, { width: 1366, height: 768 }, ['--autoplay-policy=no-user-gesture-required']);
  const problems = [];
  const watch = (page, who) => {
    page.on('pageerror', (e) => problems.push(`${who}: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`${who} console: ${m.text()}`);
    });
  };
  try {
    const pilot = context.pages()[0] ?? (await context.newPage());
    watch(pilot, 'pilot');
    await pilot.goto(`${origin}/?name=skipper&video=mjpeg`);
    await waitFor(async () => ({ ok: (await pilot.textContent('#pilot')) === 'you' }), 10_000, 'the pilot page holds the lease');
    const observers = [];
    for (const [w, h] of [[1024, 768], [768, 1024]]) {
      const p = await context.newPage();
      watch(p, `observer ${w}x${h}`);
      await p.setViewportSize({ width: w, height: h });
      // Another host name than the pilot's: Chromium's six connections per host are then not
      // all held by the three pages' MJPEG streams, and the pilot's REST calls get through.
      await p.goto(`${observerOrigin}/?role=observer&video=mjpeg`);
      observers.push(p);
    }
    const pages = [pilot, ...observers];
    for (const p of pages) {
      await p.waitForFunction(() => window.scorpionConsole?.client?.isOpen === true, null, { timeout: 10_000 });
    }

    // --- the leak, injected over REST as an instructor's script would ------------------------
    const put = await rest(srv.url, 'PUT', '/sim/faults/leak', { body: { params: { probe_delay_s: 0 } } });
    assert.equal(put.status, 200);
    for (const p of pages) await p.waitForSelector(LEAK, { timeout: 5000 });
    const alerts = await rest(srv.url, 'GET', '/alerts');
    const leak = alerts.json.active.find((a) => a.code === 'leak');
    assert.ok(leak, 'the leak is in force on the server');
    const latencies = [];
    for (const p of pages) {
      const at = await renderedAt(p, leak.id);
      assert.ok(at !== null, 'the page recorded when it drew the leak');
      latencies.push(at - leak.t_utc_us / 1000);
      // The alarm: Web Audio running, beeps scheduled, repeated while unacknowledged.
      assert.equal(await p.evaluate(() => document.getElementById('alert-slot').dataset.sound), 'alarm');
      assert.equal(await p.evaluate(() => window.scorpionConsole.alertBanner.sound.state()), 'running');
      assert.match(await p.textContent(LEAK), /surface now/);
    }
    console.log(`alert to screen: ${latencies.map((l) => l.toFixed(1)).join(', ')} ms (pilot, observer 1024x768, observer 768x1024)`);
    for (const l of latencies) assert.ok(l > -50 && l < 5000, `latency ${l} ms is a time on the same clock`);
    // Observers wait for the pilot; only the pilot has the button.
    for (const o of observers) {
      assert.equal(await o.locator(`${LEAK} .alert-ack`).count(), 0);
      assert.match(await o.textContent(LEAK), /waiting for the pilot/);
    }
    const beeps = Number(await observers[0].evaluate(() => document.getElementById('alert-slot').dataset.beeps));
    await observers[0].waitForFunction((b) => Number(document.getElementById('alert-slot').dataset.beeps) > b + 1, beeps,
      { timeout: 5000 });
    await mkdir(path.join(REPO, 'docs/img'), { recursive: true });
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'alert-leak-pilot-1366x768.png') });
    await pilot.screenshot({ path: path.join(REPO, 'docs/img/alert-leak.png') });
    await observers[0].screenshot({ path: path.join(ARTIFACTS, 'alert-leak-observer-1024x768.png') });
    await observers[1].screenshot({ path: path.join(ARTIFACTS, 'alert-leak-observer-768x1024.png') });
    for (const p of pages) assert.deepEqual(await layoutProblems(p), [], 'the banner fits and covers no panel');

    await pilot.click(`${LEAK} .alert-ack`);
    for (const p of pages) {
      await p.waitForFunction(() => document.getElementById('alert-slot').dataset.sound === 'off', null, { timeout: 5000 });
      await p.waitForFunction((sel) => /acknowledged by skipper/.test(document.querySelector(sel)?.textContent ?? ''), LEAK,
        { timeout: 5000 });
    }
    assert.equal((await rest(srv.url, 'DELETE', '/sim/faults/leak')).status, 200);
    for (const p of pages) await p.waitForSelector(LEAK, { state: 'detached', timeout: 8000 });

    // --- the instructor panel (simulator only) injects and clears ----------------------------
    await pilot.waitForSelector('#panel-instructor', { state: 'attached', timeout: 5000 });
    await pilot.evaluate(() => window.scorpionConsole.layout.panels.set('instructor', true));
    const row = '#panel-instructor tr[data-fault="depth_frozen"]';
    await pilot.click(`${row} .fault-inject`);
    await waitFor(async () => {
      const s = await rest(srv.url, 'GET', '/sim/faults');
      return { ok: s.json.faults.find((f) => f.name === 'depth_frozen').active === true };
    }, 5000, 'depth_frozen in force after the panel injected it');
    await pilot.waitForSelector('#alert-slot .alert-banner.sev-warning[data-code="depth_frozen"]', { timeout: 8000 });
    // The panel shows it in force: its row marked, Clear enabled, the note naming it.
    await pilot.waitForSelector(`${row}.active`, { timeout: 10_000 });
    assert.equal(await pilot.isEnabled(`${row} .fault-clear`), true);
    assert.match(await pilot.textContent('#panel-instructor .instructor-note'),
      /in force: depth_frozen|inject depth_frozen: done/);
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'instructor-1366x768.png') });
    await pilot.screenshot({ path: path.join(REPO, 'docs/img/instructor.png') });
    assert.deepEqual(await layoutProblems(pilot), [], 'the instructor panel in the dock');
    // Cleared over REST by someone else (a script): the panel follows (the fault_cleared event).
    assert.equal((await rest(srv.url, 'DELETE', '/sim/faults/depth_frozen')).status, 200);
    await pilot.waitForSelector(`${row}:not(.active)`, { timeout: 10_000 });
    assert.equal(await pilot.isEnabled(`${row} .fault-clear`), false);
    await pilot.waitForSelector('#alert-slot .alert-banner[data-code="depth_frozen"]', { state: 'detached', timeout: 8000 });
    // Observers see no instructor panel.
    for (const o of observers) assert.equal(await o.locator('#panel-instructor').count(), 0);

    // --- a camera that dies and comes back: said so, and the video recovers, no reload --------
    const frames = async () => Number(await pilot.evaluate(() => document.getElementById('video-main').dataset.frames));
    await waitFor(async () => ({ ok: (await frames()) > 0 }), 10_000, 'video frames on the pilot page');
    const mainCam = await pilot.evaluate(() => document.getElementById('video-main').dataset.camera || 'front');
    assert.equal((await rest(srv.url, 'PUT', '/sim/faults/camera_lost', { body: { camera: mainCam } })).status, 200);
    // Said on the video itself, and in the alert list.
    await pilot.waitForSelector('#video-main[data-stalled="true"]', { timeout: 10_000 });
    assert.match(await pilot.textContent('#video-main .video-label'), /no picture for \d+ s/);
    await pilot.waitForSelector('#alerts li[data-code="camera_stalled"]', { timeout: 10_000 });
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'camera-lost-1366x768.png') });
    const stalledAt = await frames();
    assert.equal((await rest(srv.url, 'DELETE', '/sim/faults/camera_lost')).status, 200);
    await pilot.waitForSelector('#alerts li[data-code="camera_recovered"]', { timeout: 15_000 });
    await waitFor(async () => ({ ok: (await frames()) > stalledAt + 10 }), 15_000, 'the video moving again without a reload');
    await pilot.waitForSelector('#video-main:not([data-stalled])', { timeout: 5000 });
    assert.deepEqual(problems, []);
  } finally {
    await context.close();
    await srv.stopCleanly();
  }
});
