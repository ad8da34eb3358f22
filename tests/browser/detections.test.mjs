// The console's detection list in Debian's Chromium against the real scorpiond (the test
// camera's ball, tracked): the dive's per-class counts, the current detections with their track
// ids, a press on one highlights it on the overlay and a second press clears it; the pilot's
// perception settings go over /ws; the observer view has the list and no settings. Screenshots
// of both views at 1366x768, 1024x768 and 768x1024, where no two panels may overlap.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/detections.test.mjs
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { startServer, waitFor } from '../integration/lib/scorpiond.mjs';
import { ARTIFACTS, HOST, launchChromium } from './console-harness.mjs';
import { layoutProblems } from './layout-check.mjs';

const SIZES = [[1366, 768], [1024, 768], [768, 1024]];

test('detection list: counts, track ids, highlight on the overlay, perception settings, observer, sizes', { timeout: 150_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-detections-browser-'));
  const config = path.join(dir, 'config.json');
  await writeFile(config, JSON.stringify({
    cameras: {
      front: { kind: 'test', pattern: 'ball', width: 640, height: 360, fps: 15 },
      wide: { kind: 'test', pattern: 'smpte', width: 640, height: 360, fps: 15, hfov_deg: 102 },
    },
    perception: { front: { preprocess: { clahe: true } } },
  }));
  await mkdir(ARTIFACTS, { recursive: true });
  const srv = await startServer(['--config', config]);
  const origin = `http://${HOST}:${srv.port}`;
  const api = async (p) => (await fetch(`${srv.url}/api/v1${p}`)).json();
  const context = await launchChromium(dir, { width: 1366, height: 768 });
  const errors = [];
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${origin}/?name=detections-test&video=mjpeg`);
    await waitFor(async () => ({ ok: (await page.textContent('#pilot')) === 'you' }), 10_000, 'the page holds the lease');

    // The ball in the list with its track id, and counted in the dive.
    const row = '#det-list li.det-row[data-cls="ball"][data-camera="front"]';
    await page.waitForSelector(row, { timeout: 10_000 });
    const track = Number(await page.getAttribute(row, 'data-track'));
    assert.ok(track > 0, 'the ball row names its track');
    assert.match(await page.textContent(`${row} .det-track`), /^#\d+$/);
    await page.waitForSelector('#det-counts li.det-count[data-cls="ball"][data-detector="blob"]', { timeout: 10_000 });
    const shownN = Number(await page.getAttribute('#det-counts li.det-count[data-cls="ball"]', 'data-n'));
    const counts = await api('/detections/counts');
    assert.ok(shownN >= 1 && shownN <= counts.total.blob.ball, `${shownN} on screen, ${counts.total.blob.ball} on the vehicle`);

    // A press highlights it on the overlay of the frame on screen; a second press clears it.
    // The ball may change track when it passes behind the stamp band (its row then goes): each
    // attempt takes the row on screen now, and tries again if it went before both presses.
    const state = () => page.evaluate(() => ({
      highlight: document.getElementById('detections').dataset.highlight,
      drawn: document.getElementById('video-main').dataset.overlayHighlighted,
      selected: document.querySelector('#det-list li.selected')?.dataset.key ?? null,
    }));
    let shot = false;
    await waitFor(async () => {
      const key = await page.getAttribute(row, 'data-key');
      const sel = `#det-list li[data-key="${key}"]`;
      if (!(await page.click(sel, { timeout: 1000 }).then(() => true, () => false))) return { ok: false, why: 'row went' };
      const on = await state();
      if (on.highlight !== key || on.selected !== key) return { ok: false, key, ...on };
      // Drawn on the next frame that still has the object.
      const drawn = await page.waitForFunction(() => document.getElementById('video-main').dataset.overlayHighlighted === '1',
        null, { timeout: 2000 }).then(() => true, () => false);
      if (!drawn) return { ok: false, why: 'not drawn', key };
      if (!shot) await page.screenshot({ path: path.join(ARTIFACTS, 'detections-highlight.png') });
      shot = true;
      if (!(await page.click(sel, { timeout: 1000 }).then(() => true, () => false))) return { ok: false, why: 'row went' };
      const cleared = await page.waitForFunction(() => document.getElementById('detections').dataset.highlight === '' &&
        document.getElementById('video-main').dataset.overlayHighlighted === '0', null, { timeout: 2000 }).then(() => true, () => false);
      const off = await state();
      return { ok: cleared && off.selected === null, key, ...off };
    }, 20_000, 'a press on the row highlights the ball on the overlay and a second press clears it', 100);

    // The pilot's perception settings: a toggle goes over /ws and the vehicle applies it.
    await page.click('#perception-controls summary');
    const wb = '.perc-camera[data-camera="front"] input[data-setting="white_balance"]';
    await page.waitForSelector(`${wb}:not([disabled])`, { timeout: 5000 });
    assert.equal(await page.isChecked('.perc-camera[data-camera="front"] input[data-setting="clahe"]'), true, 'the config\'s CLAHE');
    await page.check(wb);
    await page.waitForFunction(() => /front: white balance on: done/.test(document.getElementById('perception-status').textContent),
      null, { timeout: 5000 });
    const front = (await api('/perception')).cameras.find((c) => c.id === 'front');
    assert.equal(front.preprocess.white_balance, true);

    // The observer view: the list, no settings.
    const observer = await context.newPage();
    observer.on('pageerror', (e) => errors.push(`observer: ${e.message}`));
    await observer.setViewportSize({ width: 1366, height: 768 });
    await observer.goto(`${origin}/observer.html?video=mjpeg`);
    await observer.waitForSelector(row, { timeout: 10_000 });
    assert.equal(await observer.$('#perception-controls'), null, 'observers get no perception settings');
    await waitFor(async () => {
      const k = await observer.getAttribute(row, 'data-key');
      await observer.click(`#det-list li[data-key="${k}"]`, { timeout: 2000 }).catch(() => {});
      return { ok: (await observer.evaluate(() => document.getElementById('detections').dataset.highlight)) === k, k };
    }, 10_000, 'the observer highlights too');

    // Both views at the three sizes: screenshots to look at, and no panel over another.
    for (const [who, p] of [['pilot', page], ['observer', observer]]) {
      for (const [w, h] of SIZES) {
        await p.setViewportSize({ width: w, height: h });
        await p.waitForTimeout(700);
        await p.screenshot({ path: path.join(ARTIFACTS, `detections-${who}-${w}x${h}.png`) });
        assert.deepEqual(await layoutProblems(p), [], `${who} at ${w}x${h}`);
      }
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close().catch(() => {});
    await srv.stop();
    await rm(dir, { recursive: true, force: true });
  }
});
