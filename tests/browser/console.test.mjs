// End-to-end test of the browser console against the real scorpiond and Debian's Chromium:
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/console.test.mjs
// Environment: SCORPIOND (server binary), SCORPION_ARTIFACTS (screenshots and logs, default
// tests/artifacts), CHROMIUM (default /usr/bin/chromium), SCORPION_README_SCREENSHOT (a path
// to also save the pilot screenshot to, e.g. docs/console.png).
import assert from 'node:assert/strict';
import { copyFile, mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { chromium } from 'playwright-core';

import {
  SCORPIOND,
  ARTIFACTS,
  CHROMIUM,
  README_SHOT,
  HARD_TIMEOUT_MS,
  HOST,
  PILOT_NAME,
  sleep,
  angleDiffDeg,
  startServer,
  stopServer,
  installVirtualGamepad,
  readScreen,
  getJson,
  checkAgreement,
  textIs,
} from './console-harness.mjs';

test('console drives the simulated vehicle and shows what the server reports', { timeout: HARD_TIMEOUT_MS + 15_000 }, async (t) => {
  assert.ok(existsSync(SCORPIOND), `no scorpiond at ${SCORPIOND}: build it or set SCORPIOND`);
  assert.ok(existsSync(CHROMIUM), `no Chromium at ${CHROMIUM}: apt-get install chromium or set CHROMIUM`);
  await mkdir(ARTIFACTS, { recursive: true });
  const serverLog = [];
  const notes = [];
  const userDir = await mkdtemp(path.join(tmpdir(), 'scorpion-chromium-'));
  let server = null;
  let context = null;
  let pilot = null;
  let failure = null;
  const killOnExit = () => server?.child.kill('SIGKILL');
  process.on('exit', killOnExit);
  // The hard deadline tears everything down, which makes whatever step is waiting fail.
  const deadline = setTimeout(() => {
    failure ??= new Error(`browser test passed its ${HARD_TIMEOUT_MS / 1000} s deadline`);
    context?.close().catch(() => {});
    server?.child.kill('SIGKILL');
  }, HARD_TIMEOUT_MS);

  try {
    server = await startServer(serverLog);
    const { port } = server;
    const origin = `http://${HOST}:${port}`;
    context = await chromium.launchPersistentContext(userDir, {
      executablePath: CHROMIUM,
      headless: true,
      viewport: { width: 1280, height: 800 },
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        `--host-resolver-rules=MAP ${HOST} 127.0.0.1`,
      ],
    });
    await context.addInitScript(installVirtualGamepad);
    const pageErrors = [];
    const foreign = [];
    // While the test has the server down, Chromium itself logs each refused reconnect.
    let serverDown = false;
    context.on('request', (req) => {
      const u = req.url();
      if (!u.startsWith(`${origin}/`) && !u.startsWith(`ws://${HOST}:${port}/`) && !u.startsWith('data:')) foreign.push(u);
    });
    const watch = (page, name) => {
      page.on('pageerror', (err) => pageErrors.push(`${name}: ${err.message}`));
      page.on('console', (msg) => {
        if (msg.type() !== 'error') return;
        // While the server is down on purpose, the browser itself logs the refused socket and
        // any request in flight; nothing the console could prevent.
        if (serverDown && /WebSocket connection to .* failed|Failed to load resource: net::ERR_CONNECTION_REFUSED/.test(msg.text())) return;
        pageErrors.push(`${name} console: ${msg.text()}`);
      });
    };

    // --- pilot view ---------------------------------------------------------------------
    pilot = context.pages()[0] ?? (await context.newPage());
    watch(pilot, 'pilot');
    await pilot.goto(`${origin}/?name=${PILOT_NAME}`);
    assert.equal(await pilot.evaluate(() => window.isSecureContext), false, 'http://rov.test is an insecure context');
    await textIs(pilot, 'link', 'connected', 10_000);
    await textIs(pilot, 'pilot', 'you');
    await pilot.waitForFunction(() => Number.isFinite(Number.parseFloat(document.getElementById('depth').textContent)));

    const st0 = await getJson(port, '/state');
    assert.equal(st0.pilot?.name, PILOT_NAME, 'the server has this console as pilot');
    assert.equal(st0.pilot?.via, 'ws');

    // Input keeps flowing while nothing changes (the heartbeat, not on-change). The 20 Hz
    // schedule itself is proved in simulated time by console-units; a wall-clock rate here would
    // fail whenever CI's two cores are busy, so this only asserts that the heartbeat exists.
    await sleep(1500);
    const rate = await pilot.evaluate(() => {
      const now = performance.now();
      const inputs = window.__sent.filter((m) => m.type === 'input' && m.t > now - 1000);
      const increasing = inputs.every((m, i) => i === 0 || m.seq > inputs[i - 1].seq);
      return { count: inputs.length, increasing };
    });
    notes.push(`input messages in 1 s with the pad at rest: ${rate.count}`);
    assert.ok(rate.count >= 5, `only ${rate.count} input messages in the last second: no heartbeat`);
    assert.ok(rate.increasing, 'input seq strictly increases');

    // A real change each time (scorpiond starts in stabilize), confirmed by the server.
    for (const mode of ['manual', 'depth_hold', 'stabilize']) {
      await pilot.selectOption('#mode-select', mode);
      await textIs(pilot, 'mode', mode);
      assert.equal((await getJson(port, '/state')).mode, mode, `GET /state says ${mode}`);
    }
    await checkAgreement(pilot, port, 'at rest', notes);
    const start = await readScreen(pilot);

    // A deflected stick makes the server refuse to arm, and the console says why.
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, -1]));
    // Arm only once the console has sent the deflected stick: the server judges an arm by the
    // input it has, and a busy page may send its next input later than any fixed pause.
    await pilot.waitForFunction(() => window.__sent.some((m) => m.type === 'input' && m.axes[3] === -1));
    await sleep(100);
    await pilot.click('#arm-btn');
    await pilot.waitForFunction(() => /arm refused/.test(document.getElementById('cmd-status').textContent));
    notes.push(`arm with a deflected stick: ${await pilot.textContent('#cmd-status')}`);
    assert.equal((await getJson(port, '/state')).armed, false, 'not armed with a deflected stick');
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0]));
    await sleep(200);

    await pilot.click('#arm-btn');
    await textIs(pilot, 'armed', 'armed');
    assert.equal((await getJson(port, '/state')).armed, true, 'GET /state says armed');

    // Forward and down, then forward while turning right.
    await pilot.evaluate(() => window.__pad.setAxes([0, 1, 0, -1]));
    for (let i = 0; i < 3; i++) {
      await sleep(1000);
      await checkAgreement(pilot, port, `driving down+forward ${i + 1} s`, notes);
    }
    await pilot.evaluate(() => window.__pad.setAxes([0.7, 0, 0, -0.6]));
    const pilotShot = path.join(ARTIFACTS, 'console-pilot.png');
    for (let i = 0; i < 3; i++) {
      await sleep(1000);
      await checkAgreement(pilot, port, `turning ${i + 1} s`, notes);
      // Mid-manoeuvre, so the picture shows a track, deflected sticks and working thrusters.
      if (i === 1) await pilot.screenshot({ path: pilotShot });
    }
    if (README_SHOT) await copyFile(pilotShot, path.resolve(README_SHOT));
    const axesSeen = await pilot.evaluate(() => window.__sent.filter((m) => m.type === 'input').at(-1).axes);
    assert.deepEqual(axesSeen.slice(0, 4), [0.7, 0, 0, -0.6], 'the console sends the pad as it is');
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0]));
    await sleep(1500);
    const end = await checkAgreement(pilot, port, 'sticks centred', notes);

    const moved = Math.hypot(end.x - start.x, end.y - start.y);
    notes.push(
      `moved ${moved.toFixed(2)} m, depth ${start.depth} -> ${end.depth} m, heading ${start.heading} -> ${end.heading} deg`,
    );
    assert.ok(end.depth - start.depth > 0.2, `depth went from ${start.depth} to ${end.depth} m`);
    assert.ok(Math.abs(angleDiffDeg(end.heading, start.heading)) > 10, `heading went from ${start.heading} to ${end.heading}`);
    assert.ok(moved > 0.5, `position moved only ${moved} m`);

    // --- thruster panel: PWM, current and a thruster disabled from the console -------------
    await pilot.waitForFunction(() => /hdg /.test(document.getElementById('mode-setpoint').textContent));
    notes.push(`mode setpoint in stabilize: ${await pilot.textContent('#mode-setpoint')}`);
    const row0 = '#thrusters .thruster[data-index="0"]';
    assert.match(await pilot.textContent(`${row0} .th-pwm`), /^\d+ \u00b5s$/, 'the row shows the PWM');
    assert.match(await pilot.textContent(`${row0} .th-current`), /^\d+\.\d A$/, 'the row shows the current');
    assert.equal(await pilot.textContent('#cap-x'), 'X 100%');
    await pilot.click(`${row0} .th-toggle`);
    await pilot.waitForSelector(`${row0}.th-disabled[data-enabled="false"]`, { timeout: 5000 });
    await textIs(pilot, 'cmd-status', 'disable T1: done');
    const thr = await getJson(port, '/thrusters');
    assert.equal(thr.thrusters[0].enabled, false, 'GET /thrusters agrees: T1 is disabled');
    assert.equal(await pilot.textContent(`${row0} .th-value`), 'off');
    const capX = Math.round(thr.capacity.pct[0]);
    assert.ok(capX < 100, `surge capacity ${capX} % with T1 off`);
    await textIs(pilot, 'cap-x', `X ${capX}%`);
    await pilot.waitForSelector('#alerts li[data-code="thruster_disabled"]', { timeout: 5000 });
    // Driving on with T1 off: the others still push, and the wrench table shows demand and result.
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, -1]));
    await sleep(1000);
    assert.notEqual(await pilot.textContent('#w-demand-0'), '0.0', 'the surge demand is shown');
    assert.notEqual(await pilot.textContent('#w-achieved-0'), '0.0', 'the achieved surge is shown');
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'console-thruster-disabled.png') });
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0]));
    await pilot.click(`${row0} .th-toggle`);
    await pilot.waitForSelector(`${row0}[data-enabled="true"]`, { timeout: 5000 });
    assert.equal((await getJson(port, '/thrusters')).thrusters[0].enabled, true, 'T1 back on');
    await textIs(pilot, 'cap-x', 'X 100%');

    // --- the thrust modes, from the mode selector -------------------------------------------
    for (const mode of ['constant_thrust', 'incremental_thrust', 'stabilize']) {
      await pilot.selectOption('#mode-select', mode);
      await textIs(pilot, 'mode', mode);
      assert.equal((await getJson(port, '/state')).mode, mode, `GET /state says ${mode}`);
    }

    // --- parameter page at tablet size: change a parameter, GET /parameters agrees ----------
    await pilot.setViewportSize({ width: 1024, height: 768 });
    await pilot.click('#tab-params');
    await pilot.waitForURL(/#params$/);
    const expoRow = 'tr.param[data-name="control.expo"]';
    await pilot.waitForSelector(`${expoRow} .param-input:not([disabled])`, { timeout: 5000 });
    assert.equal(await pilot.isVisible('#drive-view'), false, 'the drive view is hidden');
    const listed = await pilot.locator('tr.param').count();
    assert.equal(listed, (await getJson(port, '/parameters')).parameters.length, 'every parameter is listed');
    // Out of range: the page says so and sends nothing.
    await pilot.fill(`${expoRow} .param-input`, '5');
    await pilot.click(`${expoRow} .param-set`);
    await pilot.waitForFunction((r) => /allowed 0 to 1/.test(document.querySelector(`${r} .param-status`).textContent), expoRow);
    assert.equal((await getJson(port, '/parameters')).parameters.find((q) => q.name === 'control.expo').value, 0.3);
    await pilot.fill(`${expoRow} .param-input`, '0.45');
    await pilot.click(`${expoRow} .param-set`);
    await pilot.waitForFunction((r) => document.querySelector(`${r} .param-status`)?.textContent === 'applied', expoRow, { timeout: 5000 });
    const after = (await getJson(port, '/parameters')).parameters.find((q) => q.name === 'control.expo');
    assert.equal(after.value, 0.45, 'GET /api/v1/parameters agrees with the page');
    assert.equal(await pilot.inputValue(`${expoRow} .param-input`), '0.45', 'the page shows the server value');
    notes.push(`parameter page: ${await pilot.textContent('#params-status')}`);
    const paramOverflow = await pilot.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(paramOverflow <= 0, `parameter page is ${paramOverflow} px wider than a 1024 px tablet`);
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'console-parameters.png') });
    await pilot.click('#tab-drive');
    await pilot.waitForSelector('#drive-view:not([hidden])');
    await pilot.setViewportSize({ width: 1280, height: 800 });


    // --- stale input: the server's alert is shown prominently -----------------------------
    await pilot.evaluate(() => {
      window.__dropInputs = true;
    });
    await pilot.waitForSelector('#alerts li.prominent[data-code="input_stale"]', { timeout: 5000 });
    await pilot.waitForFunction(() => /Input stale/.test(document.getElementById('banners').textContent));
    // The age follows when known: "stale (0.6 s)".
    await pilot.waitForFunction(() => document.getElementById('input-state').textContent.startsWith('stale'));
    const alerts = await getJson(port, '/alerts');
    const list = Array.isArray(alerts) ? alerts : alerts.alerts;
    assert.ok(list.some((a) => a.code === 'input_stale'), 'GET /alerts has the input_stale alert');
    await pilot.evaluate(() => {
      window.__dropInputs = false;
    });
    await pilot.waitForFunction(() => document.getElementById('input-state').textContent.startsWith('fresh'));
    await pilot.waitForFunction(() => !/Input stale/.test(document.getElementById('banners').textContent));

    // --- observer view at tablet size ---------------------------------------------------
    const observer = await context.newPage();
    watch(observer, 'observer');
    await observer.setViewportSize({ width: 1024, height: 768 });
    await observer.goto(`${origin}/observer.html`);
    await observer.waitForURL(/role=observer/);
    await textIs(observer, 'link', 'connected', 10_000);
    await textIs(observer, 'pilot', PILOT_NAME);
    assert.equal(await observer.locator('#arm-btn').count(), 0, 'observer has no arm button');
    assert.equal(await observer.locator('#disarm-btn').count(), 0, 'observer has no disarm button');
    assert.equal(await observer.locator('#mode-select').count(), 0, 'observer has no mode select');
    // Alerts raised before the observer joined come from GET /api/v1/alerts.
    await observer.waitForSelector('#alerts li.prominent[data-code="input_stale"]', { timeout: 5000 });
    await observer.waitForFunction(() => Number.isFinite(Number.parseFloat(document.getElementById('depth').textContent)));
    const seqA = (await readScreen(observer)).seq;
    // Live: the pilot turns, and the observer sees the heading follow.
    const obsStart = await readScreen(observer);
    await pilot.evaluate(() => window.__pad.setAxes([-0.8, 0, 0, 0]));
    await sleep(1500);
    await checkAgreement(observer, port, 'observer while turning', notes);
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0]));
    const obsEnd = await readScreen(observer);
    assert.ok(obsEnd.seq > seqA, 'observer telemetry keeps arriving');
    assert.ok(
      Math.abs(angleDiffDeg(obsEnd.heading, obsStart.heading)) > 5,
      `observer heading went from ${obsStart.heading} to ${obsEnd.heading}`,
    );
    const overflow = await observer.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `observer view is ${overflow} px wider than a 1024 px tablet`);
    await observer.screenshot({ path: path.join(ARTIFACTS, 'console-observer.png') });
    assert.equal((await getJson(port, '/state')).pilot?.name, PILOT_NAME, 'an observer does not take the lease');

    // --- keyboard fallback: a held key drives, and blur lets go of it --------------------
    const lastAxes = () => pilot.evaluate(() => window.__sent.filter((m) => m.type === 'input').at(-1).axes);
    assert.notEqual(await pilot.evaluate(() => document.activeElement?.tagName), 'SELECT', 'no control keeps the focus');
    await pilot.keyboard.down('KeyW');
    await sleep(200);
    assert.equal((await lastAxes())[3], -1, 'W pushes surge forward');
    await pilot.evaluate(() => window.dispatchEvent(new Event('blur')));
    await sleep(200);
    assert.equal((await lastAxes())[3], 0, 'losing focus releases the held key');
    await pilot.keyboard.up('KeyW');
    // Input stays neutral until the window has the focus again, and the console says so.
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, -1]));
    await sleep(200);
    assert.equal((await lastAxes())[3], 0, 'no pad input while the window has no focus');
    await pilot.waitForSelector('#input-notice:not([hidden])', { timeout: 2000 });
    assert.match(await pilot.textContent('#input-notice'), /lost focus/);
    await pilot.evaluate(() => window.__pad.setAxes([0, 0, 0, 0]));
    await pilot.evaluate(() => window.dispatchEvent(new Event('focus')));
    await pilot.waitForSelector('#input-notice', { state: 'hidden', timeout: 2000 });

    // --- pad buttons reach the server's mapping: Back (8) disarms, Start (9) arms ---------
    await pilot.evaluate(() => window.__pad.setButton(8, 1));
    await textIs(pilot, 'armed', 'disarmed');
    await pilot.evaluate(() => window.__pad.setButton(8, 0));
    await sleep(200);
    await pilot.evaluate(() => window.__pad.setButton(9, 1));
    await textIs(pilot, 'armed', 'armed');
    await pilot.evaluate(() => window.__pad.setButton(9, 0));

    // --- disarm, lose the server, get it back -------------------------------------------
    await pilot.click('#disarm-btn');
    await textIs(pilot, 'armed', 'disarmed');
    await textIs(observer, 'armed', 'disarmed');
    assert.equal((await getJson(port, '/state')).armed, false, 'GET /state says disarmed');

    serverDown = true;
    const firstExit = await stopServer(server.child);
    assert.deepEqual(firstExit, { code: 0, signal: null }, 'scorpiond exits with 0 on SIGTERM');
    server = null;
    await textIs(pilot, 'link', 'reconnecting', 5000);
    await textIs(pilot, 'link', 'lost', 10_000);
    await pilot.waitForFunction(() => /Link lost/.test(document.getElementById('banners').textContent));
    await pilot.screenshot({ path: path.join(ARTIFACTS, 'console-link-lost.png') });
    server = await startServer(serverLog, port);
    await textIs(pilot, 'link', 'connected', 15_000);
    await textIs(pilot, 'pilot', 'you', 5000);
    await textIs(observer, 'link', 'connected', 15_000);
    await textIs(observer, 'pilot', PILOT_NAME, 5000);
    serverDown = false;
    assert.equal((await getJson(port, '/state')).pilot?.name, PILOT_NAME, 'the pilot got its lease back');

    await pilot.click('#pilot-btn');
    await textIs(pilot, 'pilot', 'nobody');
    await textIs(observer, 'pilot', 'nobody');
    assert.equal((await getJson(port, '/state')).pilot, null, 'the lease was released');
    assert.equal(await pilot.locator('#arm-btn').isDisabled(), true, 'no arming without the lease');
    // And taken again, on the same socket.
    await pilot.click('#pilot-btn');
    await textIs(pilot, 'pilot', 'you');
    assert.equal((await getJson(port, '/state')).pilot?.name, PILOT_NAME, 'the lease was taken again');

    assert.deepEqual(pageErrors, [], 'no script errors in the pages');
    assert.deepEqual(foreign, [], 'nothing loaded from outside the vehicle');
  } catch (err) {
    failure ??= err;
    if (pilot !== null) await pilot.screenshot({ path: path.join(ARTIFACTS, 'console-failure.png') }).catch(() => {});
  } finally {
    clearTimeout(deadline);
    await context?.close().catch(() => {});
    let exit = null;
    if (server !== null) exit = await stopServer(server.child);
    process.off('exit', killOnExit);
    await writeFile(path.join(ARTIFACTS, 'console-test.log'), `${notes.join('\n')}\n--- scorpiond ---\n${serverLog.join('')}`);
    await rm(userDir, { recursive: true, force: true });
    for (const n of notes) t.diagnostic(n);
    if (failure === null && exit !== null) {
      assert.deepEqual(exit, { code: 0, signal: null }, 'scorpiond exits with 0 on SIGTERM');
    }
  }
  if (failure !== null) throw failure;
});
