// The cockpit layout in Debian's Chromium against the real scorpiond, at 1366x768, 1920x1080,
// 1024x768 and 768x1024: every open panel inside the window and none over another, the HUD
// agreeing with GET /state, panels remembered, H leaving only the video, the gamepad mapping
// editor taking effect on what is sent, and the observer view with no control that commands.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/cockpit.test.mjs
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { startServer, waitFor } from '../integration/lib/scorpiond.mjs';
import { ANGLE_TOL_DEG, ARTIFACTS, HOST, POS_TOL_M, angleDiffDeg, installVirtualGamepad, launchChromium, sleep } from './console-harness.mjs';
import { layoutProblems } from './layout-check.mjs';

const SIZES = [[1366, 768], [1920, 1080], [1024, 768], [768, 1024]];
const PAD_ID = 'Virtual standard gamepad (test)';

// The HUD's own figures (its data-* attributes) against GET /state, the pair read closest in time.
async function hudAgrees(page, api, label) {
  let best = null;
  for (let i = 0; i < 5 && !(best?.dt < 0.25); i++) {
    const hud = await page.evaluate(() => ({ ...document.getElementById('hud').dataset }));
    const st = await api('/state');
    const dt = Math.abs(st.t_mono_ns - Number(hud.tMonoNs)) / 1e9;
    if (best === null || dt < best.dt) best = { hud, st, dt };
  }
  const { hud, st, dt } = best;
  assert.ok(dt < 1, `${label}: the HUD's sample is ${dt.toFixed(2)} s from GET /state`);
  const v = st.velocity;
  const posTol = POS_TOL_M + Math.hypot(v.u, v.v, v.w) * dt;
  const angTol = ANGLE_TOL_DEG + (Math.max(Math.abs(v.p), Math.abs(v.q), Math.abs(v.r)) * 180 * dt) / Math.PI;
  const deg = (r) => (r * 180) / Math.PI;
  assert.ok(Math.abs(Number(hud.depth) - st.depth_m) <= posTol, `${label}: HUD depth ${hud.depth}, state ${st.depth_m}`);
  assert.ok(Math.abs(angleDiffDeg(Number(hud.heading), st.heading_deg)) <= angTol, `${label}: HUD heading ${hud.heading}, state ${st.heading_deg}`);
  assert.ok(Math.abs(angleDiffDeg(Number(hud.roll), deg(st.pose.roll))) <= angTol, `${label}: HUD roll ${hud.roll}`);
  assert.ok(Math.abs(angleDiffDeg(Number(hud.pitch), deg(st.pose.pitch))) <= angTol, `${label}: HUD pitch ${hud.pitch}`);
  assert.equal(hud.mode, st.mode, `${label}: HUD mode`);
  assert.equal(hud.armed, String(st.armed), `${label}: HUD armed`);
  assert.ok(Number.isFinite(Number(hud.vspeed)), `${label}: HUD vertical speed ${hud.vspeed}`);
  assert.ok(Number(hud.latencyMs) >= 0, `${label}: HUD link latency ${hud.latencyMs}`);
}

const lastInput = (page) => page.evaluate(() => window.__sent.filter((m) => m.type === 'input').at(-1)?.axes ?? null);

test('cockpit: layout at four sizes, HUD, panels, H, mapping editor, observer', { timeout: 170_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-cockpit-browser-'));
  await mkdir(ARTIFACTS, { recursive: true });
  const srv = await startServer();
  const origin = `http://${HOST}:${srv.port}`;
  const api = async (p) => (await fetch(`${srv.url}/api/v1${p}`)).json();
  const context = await launchChromium(dir, { width: 1366, height: 768 });
  await context.addInitScript(installVirtualGamepad);
  const problems = [];
  const watch = (page, who) => {
    page.on('pageerror', (e) => problems.push(`${who}: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`${who} console: ${m.text()}`);
    });
    page.on('requestfailed', (r) => {
      // A download (the snapshot) and a stream closed by a page change are not failures.
      if (!/^blob:/.test(r.url()) && !/ERR_ABORTED/.test(r.failure()?.errorText ?? '')) problems.push(`${who}: ${r.url()} failed`);
    });
    page.on('response', (r) => {
      if (r.status() >= 400) problems.push(`${who}: ${r.url()} answered ${r.status()}`);
    });
  };
  try {
    const pilot = context.pages()[0] ?? (await context.newPage());
    watch(pilot, 'pilot');
    await pilot.goto(`${origin}/?name=cockpit-test&video=mjpeg`);
    await waitFor(async () => ({ ok: (await pilot.textContent('#pilot')) === 'you' }), 10_000, 'the pilot page holds the lease');
    await pilot.waitForFunction(() => document.getElementById('hud').dataset.tMonoNs > 0, null, { timeout: 10_000 });
    await pilot.waitForFunction(() => Number(document.getElementById('video-main').dataset.frames) > 0, null, { timeout: 10_000 });

    // Every size: nothing over anything, nothing off screen, the HUD right, the video filling.
    for (const [w, h] of SIZES) {
      await pilot.setViewportSize({ width: w, height: h });
      await pilot.waitForTimeout(500);
      assert.deepEqual(await layoutProblems(pilot), [], `pilot at ${w}x${h}`);
      await hudAgrees(pilot, api, `pilot at ${w}x${h}`);
      const fill = await pilot.evaluate(() => {
        const v = document.getElementById('video-main').getBoundingClientRect();
        const p = document.getElementById('video-panel').getBoundingClientRect();
        return { w: v.width / p.width, h: v.height / p.height, ar: v.width / v.height };
      });
      assert.ok(Math.max(fill.w, fill.h) > 0.99, `the main video fills its panel one way at ${w}x${h}: ${JSON.stringify(fill)}`);
      assert.ok(Math.abs(fill.ar - 640 / 360) < 0.02, `the main video keeps its 16:9 aspect at ${w}x${h}: ${fill.ar}`);
      await pilot.screenshot({ path: path.join(ARTIFACTS, `cockpit-pilot-${w}x${h}.png`) });
    }
    await pilot.setViewportSize({ width: 1366, height: 768 });

    // The inset dragged to the top left of the stage; the snapshot tool saves the main view.
    const inset = await pilot.locator('#video-small').boundingBox();
    const stage = await pilot.locator('#video-stage').boundingBox();
    await pilot.mouse.move(inset.x + inset.width / 2, inset.y + inset.height / 2);
    await pilot.mouse.down();
    await pilot.mouse.move(stage.x + 5, stage.y + 5, { steps: 8 });
    await pilot.mouse.up();
    assert.equal(await pilot.getAttribute('#video-small', 'data-place'), '0.00,0.00', 'the inset went to the top left');
    const download = pilot.waitForEvent('download', { timeout: 5000 });
    await pilot.click('#video-tools button[data-tool="snapshot"]');
    const file = await download;
    assert.match(file.suggestedFilename(), /^scorpion-front-\d+-.*\.png$/);
    assert.equal(await pilot.getAttribute('#video-tools button[data-tool="measure"]', 'disabled'), null,
      'the caliper provides the measure tool (browser.caliper drives it)');

    // Panels: closed from their title bar, remembered over a reload, opened from the menu.
    await pilot.click('#panel-thrusters .panel-close');
    assert.equal(await pilot.isVisible('#panel-thrusters'), false);
    await pilot.reload();
    await waitFor(async () => ({ ok: (await pilot.textContent('#pilot')) === 'you' }), 10_000, 'the lease again after the reload');
    assert.equal(await pilot.isVisible('#panel-thrusters'), false, 'a closed panel stays closed in this browser');
    assert.equal(await pilot.getAttribute('#video-small', 'data-place'), '0.00,0.00', 'the inset stays where it was put');
    await pilot.click('#panel-menu summary');
    for (const id of ['thrusters', 'position', 'telemetry', 'mapping']) await pilot.check(`#panel-switches input[data-panel="${id}"]`);
    await pilot.click('#panel-menu summary');
    // Seven open: the dock shows what its height holds, the panels opened last; the others wait
    // in its tray, and the video keeps its size (at 1024x768 too).
    const videoShare = async () => pilot.evaluate(() =>
      document.getElementById('video-panel').getBoundingClientRect().width / window.innerWidth);
    const tray = async () => pilot.$$eval('#dock-tray button', (b) => b.map((x) => x.dataset.panel));
    for (const [w, h] of [[1366, 768], [1024, 768], [768, 1024]]) {
      await pilot.setViewportSize({ width: w, height: h });
      await pilot.waitForTimeout(300);
      assert.deepEqual(await layoutProblems(pilot), [], `seven panels open at ${w}x${h}`);
      if (w > h) assert.ok(await videoShare() > 0.65, `the video keeps its width at ${w}x${h}: ${await videoShare()}`);
      assert.equal(await pilot.isVisible('#panel-mapping'), true, `the panel opened last is shown at ${w}x${h}`);
      assert.ok((await tray()).includes('detections'), `the panel used least recently waits in the tray at ${w}x${h}`);
      await pilot.screenshot({ path: path.join(ARTIFACTS, `cockpit-pilot-many-panels-${w}x${h}.png`) });
    }
    await pilot.setViewportSize({ width: 1366, height: 768 });
    await pilot.waitForTimeout(300);
    assert.equal(await pilot.isVisible('#panel-thrusters'), false, 'opened before three others: in the tray');
    await pilot.click('#dock-tray button[data-panel="thrusters"]');
    assert.equal(await pilot.isVisible('#panel-thrusters'), true, 'brought forward from the tray');
    assert.ok(!(await tray()).includes('thrusters'));
    assert.deepEqual(await layoutProblems(pilot), [], 'after bringing a panel forward');
    // The tool bar's button brings a waiting panel forward rather than closing it.
    await pilot.click('#video-tools button[data-tool="detections"]');
    assert.equal(await pilot.isVisible('#panel-detections'), true, 'the detections tool shows its waiting panel');

    // H: only the video and the HUD; H again brings the rest back.
    await pilot.keyboard.press('KeyH');
    assert.equal(await pilot.isVisible('#dock'), false, 'H hides the panels');
    assert.equal(await pilot.isVisible('.topbar'), false, 'H hides the top bar');
    assert.equal(await pilot.isVisible('#hud'), true, 'the HUD stays');
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'cockpit-pilot-video-only.png') });
    await pilot.keyboard.press('KeyH');
    assert.equal(await pilot.isVisible('#dock'), true);

    // Mapping editor: the pad's surge inverted, then a dead zone, each on the wire at once and
    // saved for this pad's id.
    await pilot.waitForSelector('#mapping-editor tr.map-axis[data-axis="3"]', { timeout: 5000 });
    assert.equal(await pilot.textContent('#map-pad'), PAD_ID);
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0.5]));
    await waitFor(async () => ({ ok: (await lastInput(pilot))?.[3] === 0.5 }), 3000, 'the standard mapping sends the pad as it is');
    await pilot.check('tr.map-axis[data-axis="3"] .map-invert');
    await waitFor(async () => ({ ok: (await lastInput(pilot))?.[3] === -0.5 }), 3000, 'surge inverted by the editor');
    await pilot.fill('tr.map-axis[data-axis="3"] .map-deadzone', '0.6');
    await pilot.press('tr.map-axis[data-axis="3"] .map-deadzone', 'Enter');
    await pilot.locator('tr.map-axis[data-axis="3"] .map-deadzone').dispatchEvent('change');
    await waitFor(async () => ({ ok: (await lastInput(pilot))?.[3] === 0 }), 3000, 'half a stick inside a 0.6 dead zone sends 0');
    assert.match(await pilot.textContent('#map-status'), /saved for/);
    const saved = await pilot.evaluate((id) => JSON.parse(localStorage.getItem(`scorpion.console.padmap.${id}`)), PAD_ID);
    assert.deepEqual(saved.axes[3], { source: 3, invert: true, deadzone: 0.6, expo: 0 });
    await pilot.fill('tr.map-axis[data-axis="3"] .map-deadzone', '2');
    await pilot.locator('tr.map-axis[data-axis="3"] .map-deadzone').dispatchEvent('change');
    assert.match(await pilot.textContent('#map-status'), /not saved: mapping\.axes\[3\] \(surge\)\.deadzone must be 0 to 0\.9/);
    await pilot.click('#map-reset');
    await waitFor(async () => ({ ok: (await lastInput(pilot))?.[3] === 0.5 }), 3000, 'the standard mapping again');

    // The pad unplugged while deflected: its input stops and the console says so; plugged in again, it drives.
    await pilot.evaluate(() => window.__pad.setConnected(false));
    await waitFor(async () => ({ ok: (await lastInput(pilot))?.[3] === 0 }), 3000, 'no input from an unplugged pad');
    await pilot.waitForSelector('#input-notice:not([hidden])', { timeout: 2000 });
    assert.match(await pilot.textContent('#input-notice'), new RegExp(`gamepad "${PAD_ID.replace(/[()]/g, '\\$&')}" disconnected`));
    await pilot.evaluate(() => window.__pad.setConnected(true));
    await waitFor(async () => ({ ok: (await lastInput(pilot))?.[3] === 0.5 }), 3000, 'the pad drives again');
    await pilot.waitForSelector('#input-notice', { state: 'hidden', timeout: 2000 });
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0]));

    // The observer at both tablet sizes: the same video, overlays and HUD, nothing that commands.
    const before = await api('/state');
    const observer = await context.newPage();
    watch(observer, 'observer');
    await observer.setViewportSize({ width: 1024, height: 768 });
    await observer.goto(`${origin}/observer.html?video=mjpeg`);
    await observer.waitForURL(/role=observer/);
    await observer.waitForFunction(() => document.getElementById('hud').dataset.tMonoNs > 0, null, { timeout: 10_000 });
    for (const id of ['arm-btn', 'disarm-btn', 'mode-select', 'record-btn', 'tab-params', 'pilot-btn', 'sticks', 'mapping-editor']) {
      assert.equal(await observer.locator(`#${id}`).count(), 0, `the observer has no #${id}`);
    }
    assert.equal(await observer.locator('.th-toggle').count(), 0, 'the observer has no thruster toggles');
    for (const [w, h] of [[1024, 768], [768, 1024]]) {
      await observer.setViewportSize({ width: w, height: h });
      await observer.waitForTimeout(500);
      assert.deepEqual(await layoutProblems(observer), [], `observer at ${w}x${h}`);
      await hudAgrees(observer, api, `observer at ${w}x${h}`);
      const small = await observer.evaluate(() =>
        [...document.querySelectorAll('button, summary')].filter((b) => b.offsetParent !== null)
          .map((b) => ({ id: b.id || b.textContent.trim(), h: b.getBoundingClientRect().height }))
          .filter((b) => b.h < 39.5));
      assert.deepEqual(small, [], `touch targets at ${w}x${h} are at least 40 px tall`);
      await observer.screenshot({ path: path.join(ARTIFACTS, `cockpit-observer-${w}x${h}.png`) });
    }
    // Press everything there is: the vehicle must not change, and nothing but hello, video
    // signalling and the pilot request may go out.
    await observer.evaluate(() => {
      for (const el of document.querySelectorAll('button:not(#request-pilot), input, select, summary')) {
        el.click();
        el.dispatchEvent(new Event('change', { bubbles: true }));
      }
    });
    await sleep(1000);
    const after = await api('/state');
    for (const k of ['armed', 'mode']) assert.equal(after[k], before[k], `the observer changed ${k}`);
    assert.equal(after.pilot?.name, 'cockpit-test', 'the pilot still holds the lease');
    assert.deepEqual((await api('/recordings')).active ?? [], [], 'the observer started no recording');
    const sentTypes = await observer.evaluate(() => [...new Set(window.__sent.map((m) => m.type))]);
    assert.deepEqual(sentTypes.filter((t) => t !== 'hello' && !t.startsWith('webrtc_')), [], 'what the observer sent');

    // Request to pilot: the pilot holds the seat, so the request waits for their answer (the
    // hand-over itself is tests/browser/handover.test.mjs).
    await observer.click('#request-pilot');
    // The button records the vehicle's answer when it comes; the status line beside it is shared
    // with the tools (a snapshot pressed above may still report into it), so it is no signal.
    await observer.waitForFunction(() => document.getElementById('request-pilot').dataset.answer !== undefined,
      null, { timeout: 10000 });
    const answer = await observer.textContent('#request-status');
    assert.equal(await observer.evaluate(() => document.getElementById('request-pilot').dataset.answer), 'waiting');
    assert.match(answer, /waiting for the pilot 'cockpit-test'/);
    assert.match(await observer.textContent('#request-pilot'), /Waiting for the pilot/);
    assert.equal(await observer.locator('#pilot-asked').isVisible(), true, 'the observer sees who asked');
    assert.deepEqual(await observer.evaluate(() => window.__sent.filter((m) => m.type === 'request_pilot').length), 1);

    assert.deepEqual(problems, [], 'no page error, console error or failed request');
  } finally {
    await context.close().catch(() => {});
    await srv.stop();
    await rm(dir, { recursive: true, force: true });
  }
});
