// The photosphere from the console in Debian's Chromium against the real scorpiond: the tool on
// the video opens its panel, the pilot starts a sweep, its progress shows in the panel and over
// the video, the stitched photosphere opens in the three.js viewer (served by scorpiond at
// /vendor/three/), which renders it (a canvas that is not blank) and follows a drag and the
// wheel. Screenshots of the panel, the progress and the viewer at 1366x768, 1024x768 and
// 768x1024. The sweep runs at 20 deg/s (the panel's fastest) with a frame every 10 deg: 36
// frames in about 18 s.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/photosphere.test.mjs
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { startServer, waitFor } from '../integration/lib/scorpiond.mjs';
import { ARTIFACTS, HOST, launchChromium, screenshotsAt } from './console-harness.mjs';
import { layoutProblems } from './layout-check.mjs';

const SIZES = [[1366, 768], [1024, 768], [768, 1024]];

// What the viewer's canvas shows: the spread of its pixels' brightness and a small thumbnail
// of them, read back through a 2D canvas (the WebGL canvas keeps its drawing buffer).
const canvasPixels = (page) => page.evaluate(() => {
  const src = document.querySelector('#photosphere-viewer canvas');
  const c = document.createElement('canvas');
  c.width = 64;
  c.height = 48;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0, 64, 48);
  const d = ctx.getImageData(0, 0, 64, 48).data;
  const lum = [];
  for (let i = 0; i < d.length; i += 4) lum.push((d[i] + d[i + 1] + d[i + 2]) / 3);
  const mean = lum.reduce((a, b) => a + b, 0) / lum.length;
  const sd = Math.sqrt(lum.reduce((a, b) => a + (b - mean) ** 2, 0) / lum.length);
  return { mean, sd, lum };
});

async function shots(page, name) {
  await screenshotsAt(page, `photosphere-${name}`, SIZES);
}

test('photosphere: sweep from the console, progress, the viewer renders and follows a drag', { timeout: 170_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-photosphere-browser-'));
  await mkdir(ARTIFACTS, { recursive: true });
  const config = path.join(dir, 'config.json');
  await writeFile(config, JSON.stringify({ photosphere: { dir: path.join(dir, 'spheres'), max_width: 2048 } }));
  const srv = await startServer(['--config', config]);
  const origin = `http://${HOST}:${srv.port}`;
  const context = await launchChromium(dir, { width: 1366, height: 768 });
  const problems = [];
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on('pageerror', (e) => problems.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`console: ${m.text()}`);
    });
    await page.goto(`${origin}/?name=sphere-test&video=mjpeg`);
    await waitFor(async () => ({ ok: (await page.textContent('#pilot')) === 'you' }), 10_000, 'the pilot page holds the lease');
    await page.waitForFunction(() => Number(document.getElementById('video-main').dataset.frames) > 0, null, { timeout: 10_000 });
    await page.click('#arm-btn');
    await page.waitForFunction(() => document.getElementById('armed').dataset.armed === 'true', null, { timeout: 5000 });

    // The tool opens the panel: its controls and the (empty) list.
    const tool = page.locator('#video-tools button[data-tool="photosphere"]');
    assert.equal(await tool.isDisabled(), false, 'the photosphere tool is provided');
    await tool.click();
    await page.waitForSelector('#panel-photosphere', { state: 'visible' });
    assert.equal(await page.textContent('#panel-photosphere .sphere-list'), 'none yet');
    await page.selectOption('#panel-photosphere .sphere-rate', '20');
    for (const [w, h] of SIZES) {
      await page.setViewportSize({ width: w, height: h });
      await page.waitForTimeout(400);
      assert.deepEqual(await layoutProblems(page), [], `the panel open at ${w}x${h}`);
    }
    await shots(page, 'panel');

    // Start: refused while the simulator still prepares its seabed, then the sweep runs.
    const panel = page.locator('#panel-photosphere .sphere-panel');
    await waitFor(async () => {
      if (!(await page.isDisabled('#panel-photosphere .sphere-start'))) await page.click('#panel-photosphere .sphere-start');
      await page.waitForTimeout(700);
      const state = await panel.getAttribute('data-state');
      return { ok: state === 'sweeping' || state === 'stitching', state, status: await page.textContent('#panel-photosphere .sphere-status') };
    }, 60_000, 'the sweep started', 300);
    assert.equal(await page.isDisabled('#panel-photosphere .sphere-abort'), false, 'the pilot can abort the running sweep');
    await page.waitForFunction(() => Number(document.querySelector('#photosphere-strip progress').value) > 0.1, null, { timeout: 20_000 });
    assert.equal(await page.isVisible('#photosphere-strip'), true, 'the progress shows over the video');
    assert.match(await page.textContent('#photosphere-strip'), /sweeping \d+° · \d+\/36 frames/);
    await shots(page, 'progress');

    await page.waitForFunction(() => ['done', 'failed', 'aborted'].includes(document.querySelector('#panel-photosphere .sphere-panel').dataset.state),
      null, { timeout: 120_000 });
    assert.equal(await panel.getAttribute('data-state'), 'done', await page.textContent('#panel-photosphere .sphere-status'));
    assert.equal(await page.isVisible('#photosphere-strip'), false, 'the strip goes once the photosphere is stitched');
    await page.waitForSelector('#panel-photosphere .sphere-open', { timeout: 5000 });
    assert.match(await page.textContent('#panel-photosphere .sphere-status'), /photosphere \d{8}-\d{6}: \d+\/36 frames, loop (closed|open)/);

    // The viewer: the new photosphere on the sphere, not blank; a drag turns it, the wheel zooms.
    await page.click('#panel-photosphere .sphere-latest');
    await page.waitForFunction(() => document.getElementById('photosphere-viewer').dataset.loaded === 'true', null, { timeout: 15_000 });
    await page.waitForTimeout(300);
    const first = await canvasPixels(page);
    assert.ok(first.sd > 8, `the viewer shows a picture, not a flat canvas (sd ${first.sd.toFixed(1)}, mean ${first.mean.toFixed(1)})`);
    const before = await page.evaluate(() => ({ ...document.getElementById('photosphere-viewer').dataset }));
    const box = await page.locator('#photosphere-viewer canvas').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    // Left and up: the view turns right and down onto the seabed, where the sweep saw.
    await page.mouse.move(box.x + box.width / 2 - 400, box.y + box.height / 2 - 120, { steps: 10 });
    await page.mouse.up();
    const after = await page.evaluate(() => ({ ...document.getElementById('photosphere-viewer').dataset }));
    const turned = ((Number(after.heading) - Number(before.heading) + 540) % 360) - 180;
    assert.ok(turned > 20, `dragging left looks to the right: heading ${before.heading} -> ${after.heading}`);
    const second = await canvasPixels(page);
    const changed = second.lum.filter((v, i) => Math.abs(v - first.lum[i]) > 12).length / first.lum.length;
    assert.ok(changed > 0.1, `the drag changed the view (${(changed * 100).toFixed(0)} % of the pixels)`);
    await page.mouse.wheel(0, -400);
    await page.waitForFunction((fov) => Number(document.getElementById('photosphere-viewer').dataset.fov) < fov - 5,
      Number(after.fov), { timeout: 5000 });
    await shots(page, 'viewer');
    await page.keyboard.press('Escape');
    assert.equal(await page.isVisible('#photosphere-viewer'), false, 'Escape closes the viewer');

    // The list opens it too.
    await page.click('#panel-photosphere .sphere-open');
    await page.waitForFunction(() => document.getElementById('photosphere-viewer').dataset.loaded === 'true', null, { timeout: 15_000 });
    await page.click('#photosphere-viewer .sphere-close');
    assert.deepEqual(problems, [], 'no page errors');
  } finally {
    await context.close();
    await srv.stopCleanly();
  }
});
