// The pilot's hand-over in Debian's Chromium against the real scorpiond: a pilot page and an
// observer page; the observer asks, the pilot's screen shows who asked (Grant / Deny over the
// video), a denial is shown to the observer, then a grant swaps the roles on both screens: the
// observer's page reloads as the pilot view and drives, the old pilot's controls go dead.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/handover.test.mjs
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { startServer } from '../integration/lib/scorpiond.mjs';
import { ARTIFACTS, HOST, installVirtualGamepad, launchChromium, textIs } from './console-harness.mjs';

const SIZES = [[1366, 768], [1024, 768], [768, 1024]];

test('hand-over: request, deny, grant, roles swap on both screens', { timeout: 120_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-handover-browser-'));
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
  };
  try {
    const pilot = context.pages()[0] ?? (await context.newPage());
    watch(pilot, 'pilot');
    await pilot.goto(`${origin}/?name=alice&video=mjpeg`);
    await textIs(pilot, 'pilot', 'you', 10_000);
    const observer = await context.newPage();
    watch(observer, 'observer');
    await observer.setViewportSize({ width: 1024, height: 768 });
    await observer.goto(`${origin}/observer.html?name=bob&video=mjpeg`);
    await textIs(observer, 'pilot', 'alice', 10_000);
    assert.equal(await pilot.locator('#handover').isVisible(), false, 'no prompt while nobody asks');

    // bob asks: his button waits; alice sees who asked over the video, bob sees it in the bar.
    await observer.click('#request-pilot');
    await observer.waitForFunction(() => document.getElementById('request-pilot').dataset.answer === 'waiting');
    assert.match(await observer.textContent('#request-pilot'), /Waiting for the pilot/);
    assert.equal(await observer.locator('#request-pilot').isDisabled(), true);
    await pilot.waitForSelector('#handover .handover-card', { timeout: 5000 });
    assert.match(await pilot.textContent('#handover'), /bob asks to pilot \(\d+ s\)/);
    assert.match(await pilot.textContent('#pilot-asked'), /bob asks to pilot/);
    assert.match(await observer.textContent('#pilot-asked'), /bob asks to pilot/);
    // The prompt lies over the video, inside it, and its buttons are touch-sized.
    for (const [w, h] of SIZES) {
      await pilot.setViewportSize({ width: w, height: h });
      await pilot.waitForTimeout(300);
      const geo = await pilot.evaluate(() => {
        const r = (el) => el.getBoundingClientRect().toJSON();
        return {
          card: r(document.querySelector('#handover .handover-card')),
          video: r(document.getElementById('video-stage')),
          buttons: [...document.querySelectorAll('#handover button')].map((b) => b.getBoundingClientRect().height),
          top: (() => {
            const c = document.querySelector('#handover .handover-card').getBoundingClientRect();
            const hit = document.elementFromPoint(c.x + c.width / 2, c.y + c.height / 2);
            return hit?.closest('#handover') !== null;
          })(),
        };
      });
      assert.ok(geo.card.left >= geo.video.left && geo.card.right <= geo.video.right + 0.5
        && geo.card.top >= geo.video.top && geo.card.bottom <= geo.video.bottom + 0.5, `prompt inside the video at ${w}x${h}: ${JSON.stringify(geo)}`);
      assert.ok(geo.top, `nothing covers the prompt at ${w}x${h}`);
      for (const bh of geo.buttons) assert.ok(bh >= 39.5, `Grant / Deny at least 40 px tall at ${w}x${h} (${bh})`);
      await pilot.screenshot({ path: path.join(ARTIFACTS, `handover-pilot-${w}x${h}.png`) });
    }
    await pilot.setViewportSize({ width: 1366, height: 768 });
    await observer.screenshot({ path: path.join(ARTIFACTS, 'handover-observer-waiting.png') });

    // alice declines: bob is told and may ask again.
    await pilot.click('#handover .handover-deny');
    await observer.waitForFunction(() => document.getElementById('request-pilot').dataset.answer === 'denied');
    assert.match(await observer.textContent('#request-status'), /the pilot 'alice' declined/);
    assert.equal(await observer.locator('#request-pilot').isDisabled(), false);
    await pilot.waitForSelector('#handover', { state: 'hidden' });
    assert.equal((await api('/pilot')).requests.length, 0);

    // bob asks again; alice grants: the roles swap.
    await observer.click('#request-pilot');
    await pilot.waitForSelector('#handover .handover-grant', { timeout: 5000 });
    const reloaded = observer.waitForNavigation({ url: /\/\?.*name=bob/, timeout: 10_000 });
    await pilot.click('#handover .handover-grant');
    await reloaded;
    assert.equal(new URL(observer.url()).searchParams.get('role'), null, 'the observer page reloaded as the pilot view');
    await textIs(observer, 'pilot', 'you', 10_000);
    await textIs(pilot, 'pilot', 'bob', 10_000);
    assert.equal((await api('/pilot')).pilot.name, 'bob');
    assert.equal(await observer.locator('#arm-btn').count(), 1, 'bob has the pilot controls');
    await observer.waitForFunction(() => !document.getElementById('mode-select').disabled, null, { timeout: 5000 });
    assert.equal(await pilot.locator('#mode-select').isDisabled(), true, "alice's controls are dead");
    assert.equal(await pilot.textContent('#pilot-btn'), 'Request pilot', 'alice may ask for the seat back');
    // bob drives: the mode he picks is the vehicle's.
    await observer.selectOption('#mode-select', 'depth_hold');
    await observer.waitForFunction(() => document.getElementById('mode').textContent.includes('depth'), null, { timeout: 5000 });
    assert.equal((await api('/state')).mode, 'depth_hold');
    const alerts = (await api('/alerts')).alerts.map((a) => a.code);
    assert.ok(alerts.includes('pilot_handover'), `the hand-over is in the alert history: ${alerts}`);
    await observer.screenshot({ path: path.join(ARTIFACTS, 'handover-new-pilot.png') });
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'handover-old-pilot.png') });
    assert.deepEqual(problems, [], 'no page error or console error');
  } finally {
    await context.close().catch(() => {});
    await srv.stopCleanly();
    await rm(dir, { recursive: true, force: true });
  }
});
