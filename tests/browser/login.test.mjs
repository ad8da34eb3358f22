// The set-up and login pages in Debian's Chromium against the real scorpiond with auth on: the
// first run opens the set-up page, which creates the admin; the console then shows who is logged
// in; log-out goes back to the login page; a wrong password says why; the right one reaches the
// console, which takes the pilot's seat. Screenshots at 1366x768, 1024x768 and 768x1024.
//   SCORPIOND=build/release/server/scorpiond node --test tests/browser/login.test.mjs
//   (SCORPION_DOCS_SHOTS=1 also writes docs/img/login*.png and setup.png)
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { startServer } from '../integration/lib/scorpiond.mjs';
import { ARTIFACTS, HOST, REPO, launchChromium, textIs } from './console-harness.mjs';
import { layoutProblems } from './layout-check.mjs';

const SIZES = [[1366, 768], [1024, 768], [768, 1024]];
const DOCS = process.env.SCORPION_DOCS_SHOTS ? path.join(REPO, 'docs', 'img') : null;

// The form fits the window, nothing overflows, and its controls are touch-sized.
async function formFits(page, label) {
  const geo = await page.evaluate(() => {
    const r = (el) => el.getBoundingClientRect();
    const form = r(document.getElementById('login'));
    const controls = [...document.querySelectorAll('#login input, #login button')].map((el) => ({ id: el.id, h: r(el).height }));
    return {
      form: { left: form.left, right: form.right, top: form.top, bottom: form.bottom },
      w: innerWidth,
      h: innerHeight,
      scroll: document.documentElement.scrollWidth > innerWidth,
      controls,
    };
  });
  assert.ok(geo.form.left >= 0 && geo.form.right <= geo.w && geo.form.bottom <= geo.h, `${label}: the form is inside the window ${JSON.stringify(geo)}`);
  assert.equal(geo.scroll, false, `${label}: no sideways scrolling`);
  for (const c of geo.controls) assert.ok(c.h >= 39.5, `${label}: #${c.id} is ${c.h} px tall`);
}

async function shots(page, name) {
  for (const [w, h] of SIZES) {
    await page.setViewportSize({ width: w, height: h });
    await page.waitForTimeout(150);
    await formFits(page, `${name} at ${w}x${h}`);
    await page.screenshot({ path: path.join(ARTIFACTS, `${name}-${w}x${h}.png`) });
    if (DOCS !== null) await page.screenshot({ path: path.join(DOCS, w === 1366 ? `${name}.png` : `${name}-${w}x${h}.png`) });
  }
  await page.setViewportSize({ width: 1366, height: 768 });
}

test('first run, set-up, log-out, wrong password, log-in', { timeout: 120_000 }, async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-login-browser-'));
  await mkdir(ARTIFACTS, { recursive: true });
  const cfg = path.join(dir, 'auth.json');
  await writeFile(cfg, JSON.stringify({ auth: { required: true, accounts_file: path.join(dir, 'accounts.json') } }));
  const srv = await startServer(['--config', cfg], { auth: true });
  const origin = `http://${HOST}:${srv.port}`;
  const context = await launchChromium(dir, { width: 1366, height: 768 });
  const problems = [];
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on('pageerror', (e) => problems.push(e.message));
    // The first run: the console sends the browser to the set-up form.
    await page.goto(`${origin}/`);
    await page.waitForURL(/\/login\.html$/, { timeout: 10_000 });
    await textIs(page, 'login-title', 'First run: create the admin account');
    assert.equal(await page.textContent('#login-submit'), 'Create admin');
    await shots(page, 'setup');
    // Too short a password: refused, and the page says why.
    await page.fill('#login-name', 'admin');
    await page.fill('#login-password', 'short');
    await page.click('#login-submit');
    await page.waitForFunction(() => document.getElementById('login-error').textContent.length > 0);
    assert.match(await page.textContent('#login-error'), /at least 8 characters/);
    await page.fill('#login-password', 'admin-password');
    await page.click('#login-submit');
    await page.waitForURL(`${origin}/`, { timeout: 10_000 });
    await page.waitForSelector('#auth-user', { timeout: 10_000 });
    assert.equal(await page.textContent('#auth-user'), 'admin (admin)');
    await textIs(page, 'pilot', 'you', 10_000);
    assert.deepEqual(await layoutProblems(page), [], 'the console with the auth panel');
    await page.screenshot({ path: path.join(ARTIFACTS, 'login-console.png') });

    // Log out: back at the login page, the session gone for REST too.
    await page.click('#auth-logout');
    await page.waitForURL(/\/login\.html$/, { timeout: 10_000 });
    await textIs(page, 'login-title', 'Log in to the vehicle');
    assert.equal((await page.evaluate(() => fetch('/api/v1/state').then((r) => r.status))), 401);
    await shots(page, 'login');
    // A wrong password says so and leaves the browser on the form.
    await page.fill('#login-name', 'admin');
    await page.fill('#login-password', 'not-the-password');
    await page.click('#login-submit');
    await page.waitForFunction(() => document.getElementById('login-error').textContent.length > 0);
    assert.equal(await page.textContent('#login-error'), 'wrong name or password');
    assert.match(page.url(), /\/login\.html$/);
    await page.screenshot({ path: path.join(ARTIFACTS, 'login-wrong-password.png') });
    if (DOCS !== null) await page.screenshot({ path: path.join(DOCS, 'login-wrong-password.png') });
    // The right one reaches the console, which drives: the seat is ours.
    await page.fill('#login-password', 'admin-password');
    await page.click('#login-submit');
    await page.waitForURL(`${origin}/`, { timeout: 10_000 });
    await textIs(page, 'pilot', 'you', 10_000);
    assert.equal(await page.textContent('#auth-user'), 'admin (admin)');
    assert.deepEqual(problems, [], 'no page errors');
  } finally {
    await context.close().catch(() => {});
    await srv.stopCleanly();
    await rm(dir, { recursive: true, force: true });
  }
});
