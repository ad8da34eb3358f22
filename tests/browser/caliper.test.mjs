// The caliper in the console, in Debian's Chromium against the real scorpiond on its simulator:
// a pilot (a /ws client of this test) flies to the red T's yellow plate; an observer's console
// freezes the picture with the measure tool, clicks the plate's far edge (its truth corners, a
// pixel or two off, from the truth detection of the frozen frame's seq) as the reference,
// types 0.50, then clicks the T's bar (0.36 m) and the stem's foot (0.10 m): each length is
// drawn on the frozen frame with its +/- sigma, the bar is checked against the truth and the
// frame is saved with the drawn results as a JPEG. Then
// the pilot's console: the tool freezes, a server error (its frame no longer kept) shows next
// to the picture, Esc returns to live without disarming. Screenshots at 1366x768,
// 1024x768 and 768x1024 (tests/artifacts/caliper-*.png).
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/caliper.test.mjs
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { clicks, flyToPlate, kBarM, truthPlate } from '../integration/lib/plate.mjs';
import { Client, rest, schemaValidators, sleep, startServer } from '../integration/lib/scorpiond.mjs';
import { ARTIFACTS, HOST, launchChromium, screenshotsAt } from './console-harness.mjs';

const SIZES = [[1366, 768], [1024, 768], [768, 1024]];

async function shots(page, name) {
  await screenshotsAt(page, `caliper-${name}`, SIZES);
  await page.waitForTimeout(300);
}

// Clicks the frozen picture at [x, y] of the frame's own pixels.
async function clickFrame(page, [x, y]) {
  const box = await page.locator('.caliper-marks').boundingBox();
  const size = await page.evaluate(() => {
    const c = document.querySelector('.caliper-marks');
    return [c.width, c.height];
  });
  await page.mouse.click(box.x + (x / size[0]) * box.width, box.y + (y / size[1]) * box.height);
}

const caliperState = (page) => page.evaluate(() => ({ ...document.querySelector('.caliper').dataset }));

test('caliper: freeze, reference, lengths drawn with sigma, errors, back to live', { timeout: 240_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-caliper-browser-'));
  await mkdir(ARTIFACTS, { recursive: true });
  const srv = await startServer([]);
  for (let i = 0; i < 100; i++) {
    const r = await rest(srv.url, 'GET', '/cameras');
    if (r.json.cameras.some((cam) => cam.id === 'front' && cam.status === 'playing')) break;
    await sleep(100);
  }
  const origin = `http://${HOST}:${srv.port}`;
  const context = await launchChromium(dir, { width: 1366, height: 768 });
  // Opened once Chromium runs (its start can hold node past the server's 1.5 s idle timeout).
  const validators = schemaValidators();
  const pilot = new Client(srv.url, validators);
  const problems = [];
  let push = null;
  try {
    await pilot.open();
    assert.equal((await pilot.hello('pilot', 'caliper-test-pilot')).role, 'pilot');
    push = await flyToPlate(pilot);
    const page = context.pages()[0] ?? (await context.newPage());
    page.on('pageerror', (e) => problems.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`console: ${m.text()}`);
    });
    await page.goto(`${origin}/?role=observer&name=caliper-observer&video=mjpeg`);
    await page.waitForFunction(() => Number(document.getElementById('video-main').dataset.frames) > 5, null, { timeout: 20_000 });
    const tool = page.locator('#video-tools button[data-tool="measure"]');
    assert.equal(await tool.isDisabled(), false, 'the observer has the measure tool');

    // Freeze until the frozen frame shows the plate large enough (its truth from the pilot's
    // detections of that very seq).
    let plate = null;
    let seq = 0;
    const tried = [];
    for (let attempt = 0; attempt < 20 && plate === null; attempt++) {
      await tool.click();
      await page.waitForFunction(() => ['reference', 'failed'].includes(document.querySelector('.caliper').dataset.state), null, { timeout: 10_000 });
      const st = await caliperState(page);
      assert.equal(st.state, 'reference', await page.textContent('.caliper-error'));
      seq = Number(st.seq);
      const m = pilot.messages.find((x) => x.type === 'detections' && x.camera === 'front' && x.seq === seq);
      const p = m ? truthPlate(m) : null;
      const side = p ? Math.hypot(p.keypoints[1][0] - p.keypoints[2][0], p.keypoints[1][1] - p.keypoints[2][1]) : 0;
      if (side >= 120) {
        plate = p;
      } else {
        tried.push(`seq ${seq}: ${m ? `far edge ${side.toFixed(0)} px` : 'no detections message'}`);
        await page.click('.caliper-live');
        await sleep(500);
      }
    }
    assert.ok(plate, `a frozen frame with the plate in view: ${tried.join('; ')}`);
    assert.equal(await page.isVisible('#video-small'), false, 'the inset camera steps aside while measuring');
    assert.match(await page.textContent('.caliper-frame-label'), new RegExp(`front frame ${seq} \\(frozen\\)`));
    await shots(page, 'frozen');

    // The reference: the plate's far edge, 0.50 m.
    const c = clicks(plate.keypoints);
    await clickFrame(page, c.far[0]);
    assert.match(await page.textContent('.caliper-step'), /other end/);
    await clickFrame(page, c.far[1]);
    assert.equal((await caliperState(page)).state, 'length');
    await page.fill('.caliper-length-input', 'half');
    await page.press('.caliper-length-input', 'Enter');
    assert.match(await page.textContent('.caliper-error'), /type the reference's length/);
    await page.fill('.caliper-length-input', '0.50');
    await page.press('.caliper-length-input', 'Enter');
    assert.equal((await caliperState(page)).state, 'targets');
    assert.equal(await page.isVisible('.caliper-error'), false);

    // The bar's far edge, then the stem's foot: several lengths on one frame.
    await clickFrame(page, c.bar[0]);
    await clickFrame(page, c.bar[1]);
    await clickFrame(page, c.stem[0]);
    await clickFrame(page, c.stem[1]);
    await page.waitForFunction(() => [...document.querySelectorAll('.caliper-results li')].filter((li) => li.dataset.state !== 'measuring').length === 2,
      null, { timeout: 20_000 });
    const results = await page.$$eval('.caliper-results li', (lis) => lis.map((li) => ({ ...li.dataset, text: li.textContent })));
    assert.deepEqual(results.map((r) => r.state), ['done', 'done'], JSON.stringify(results));
    for (const r of results) assert.equal(Number(r.frameSeq), seq, 'measured on the frozen frame');
    const bar = { length: Number(results[0].lengthM), sigma: Number(results[0].sigmaM) };
    // What is drawn is what was measured: "1: 35.1 ± 0.7 cm".
    assert.equal(results[0].text, `1: ${(bar.length * 100).toFixed(1)} ± ${(bar.sigma * 100).toFixed(1)} cm`);
    assert.match(results[1].text, /^2: \d+\.\d ± \d+\.\d cm$/);
    const err = (bar.length - kBarM) / kBarM;
    console.log(`bar: ${bar.length.toFixed(4)} m (truth ${kBarM}), error ${(100 * err).toFixed(2)} %, sigma ${(100 * bar.sigma / kBarM).toFixed(2)} %; stem: ${results[1].text} (truth 10 cm) on frame ${seq}`);
    // integration.measure finds the bar 2.2-3.8 % off with a 1.9 % sigma (docs/measurement.md).
    assert.ok(Math.abs(bar.length - kBarM) <= 3 * bar.sigma, `bar ${bar.length} m, truth ${kBarM} m, sigma ${bar.sigma} m`);
    assert.ok(Math.abs(err) <= 0.05, `bar within 5 %: ${(100 * err).toFixed(2)} %`);
    // The marks are drawn on the frozen frame: the canvas is not empty where the bar lies.
    const inked = await page.evaluate(([a, b]) => {
      const cv = document.querySelector('.caliper-marks');
      const d = cv.getContext('2d').getImageData(Math.round((a[0] + b[0]) / 2) - 3, Math.round((a[1] + b[1]) / 2) - 3, 7, 7).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
      return n;
    }, c.bar);
    assert.ok(inked > 0, 'the bar\'s line is drawn');
    await shots(page, 'measured');
    // Saved: the frozen frame with the marks, as a JPEG named after its frame.
    const download = page.waitForEvent('download', { timeout: 10_000 });
    await page.click('.caliper-save');
    const file = await download;
    assert.match(file.suggestedFilename(), new RegExp(`^scorpion-front-${seq}-measured-.*\\.jpg$`));
    const saved = path.join(ARTIFACTS, 'caliper-saved.jpg');
    await file.saveAs(saved);
    const head = (await readFile(saved)).subarray(0, 3);
    assert.deepEqual([...head], [0xff, 0xd8, 0xff], 'a JPEG');

    // Back to live with the button.
    await page.click('.caliper-live');
    assert.equal(await page.isVisible('.caliper'), false);
    assert.equal(await page.isVisible('#video-small'), true, 'the inset camera is back');
    assert.equal(await tool.getAttribute('aria-pressed'), 'false');

    // The pilot's console (without taking the seat from the test's pilot): the tool freezes,
    // the server's refusal shows next to the picture, Esc returns to live and disarms nothing.
    const pilotPage = await context.newPage();
    pilotPage.on('pageerror', (e) => problems.push(`pilot page: ${e.message}`));
    await pilotPage.goto(`${origin}/?take=0&name=caliper-pilot-view&video=mjpeg`);
    await pilotPage.waitForFunction(() => Number(document.getElementById('video-main').dataset.frames) > 5, null, { timeout: 20_000 });
    await pilotPage.click('#video-tools button[data-tool="measure"]');
    await pilotPage.waitForFunction(() => document.querySelector('.caliper').dataset.state === 'reference', null, { timeout: 10_000 });
    await clickFrame(pilotPage, [200, 150]);
    await clickFrame(pilotPage, [400, 150]);
    await pilotPage.fill('.caliper-length-input', '50 cm');
    await pilotPage.press('.caliper-length-input', 'Enter');
    // Eight other consoles freeze newer frames (the server keeps the 8 last frozen beyond its
    // 3 s ring) and 3 s pass: this console's frame is gone, and the server's refusal shows next
    // to the picture, saying what to do.
    for (let i = 0; i < 8; i++) {
      const r = await fetch(`${srv.url}/video/front/frame.jpg`);
      assert.equal(r.status, 200);
      await r.arrayBuffer();
      await sleep(200);
    }
    await sleep(3500);
    await clickFrame(pilotPage, [250, 220]);
    await clickFrame(pilotPage, [350, 220]);
    await pilotPage.waitForFunction(() => document.querySelector('.caliper-results li')?.dataset.state === 'failed', null, { timeout: 20_000 });
    assert.equal(await pilotPage.isVisible('.caliper-error'), true);
    assert.match(await pilotPage.textContent('.caliper-error'), /^measurement 1: frame_seq \d+ of camera 'front' is no longer kept.*freeze the picture again/);
    await shots(pilotPage, 'error');
    const armedBefore = pilot.messages.findLast((m) => m.type === 'telemetry')?.armed;
    await pilotPage.keyboard.press('Escape');
    assert.equal(await pilotPage.isVisible('.caliper'), false, 'Esc returns to live');
    await sleep(500);
    const state = await (await fetch(`${srv.url}/api/v1/state`)).json();
    assert.equal(state.armed, true, `Esc that left the caliper did not disarm (armed before: ${armedBefore})`);
    assert.deepEqual(problems, []);
  } finally {
    push?.stop();
    pilot.close();
    await context.close();
    assert.equal(await srv.stop(), 0);
  }
});
