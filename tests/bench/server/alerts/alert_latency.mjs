// Alert to screen: a leak injected over REST (probe delay 0, so the 200 ms debounce is the only
// wait before the server's alert) reaches a pilot page and two observer pages in Debian's
// Chromium; each page records when its banner was drawn (performance.timeOrigin + now, the
// same machine clock as the server's t_utc_us). Prints, per page and overall, the distribution
// of (page render time - server alert time), and injection to alert for reference.
//   SCORPIOND=build/release/server/scorpiond node tests/bench/server/alerts/alert_latency.mjs [rounds]
import { mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';

import { rest, startServer } from '../../../integration/lib/scorpiond.mjs';
import { HOST, launchChromium } from '../../../browser/console-harness.mjs';

const rounds = Number(process.argv[2] ?? 20);
const pct = (xs, p) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))];
};
const summary = (xs) =>
  `p50 ${pct(xs, 50).toFixed(1)} ms, p95 ${pct(xs, 95).toFixed(1)} ms, max ${Math.max(...xs).toFixed(1)} ms (n=${xs.length})`;

const srv = await startServer();
const dir = await mkdtemp(path.join(tmpdir(), 'scorpion-alert-bench-'));
const context = await launchChromium(dir, { width: 1366, height: 768 }, ['--autoplay-policy=no-user-gesture-required']);
const origin = `http://${HOST}:${srv.port}`;
const pages = [];
for (const [url, w, h, who] of [
  [`${origin}/?name=bench&video=mjpeg`, 1366, 768, 'pilot 1366x768'],
  [`${origin}/?role=observer&video=mjpeg`, 1024, 768, 'observer 1024x768'],
  [`${origin}/?role=observer&video=mjpeg`, 768, 1024, 'observer 768x1024'],
]) {
  const p = pages.length === 0 ? context.pages()[0] ?? (await context.newPage()) : await context.newPage();
  await p.setViewportSize({ width: w, height: h });
  await p.goto(url);
  await p.waitForFunction(() => window.scorpionConsole?.client?.isOpen === true, null, { timeout: 15000 });
  pages.push({ p, who, lat: [] });
}
const inject = [];
const all = [];
for (let i = 0; i < rounds; i++) {
  const t0 = Date.now();
  await rest(srv.url, 'PUT', '/sim/faults/leak', { body: { params: { probe_delay_s: 0 } } });
  for (const { p } of pages) await p.waitForSelector('#alert-slot [data-code="leak"]', { timeout: 10000 });
  const leak = (await rest(srv.url, 'GET', '/alerts')).json.active.find((a) => a.code === 'leak');
  inject.push(leak.t_utc_us / 1000 - t0);
  for (const pg of pages) {
    const at = await pg.p.evaluate((id) => window.scorpionConsole.alertBanner.renderTimes[id], leak.id);
    pg.lat.push(at - leak.t_utc_us / 1000);
    all.push(at - leak.t_utc_us / 1000);
  }
  await rest(srv.url, 'DELETE', '/sim/faults/leak');
  for (const { p } of pages) await p.waitForSelector('#alert-slot [data-code="leak"]', { state: 'detached', timeout: 10000 });
}
console.log(`alert to screen over ${rounds} leaks, three consoles (pilot + 2 observers), video on:`);
for (const pg of pages) console.log(`  ${pg.who}: ${summary(pg.lat)}`);
console.log(`  all pages: ${summary(all)}`);
console.log(`  REST injection to the server's alert (the probe's 200 ms debounce): ${summary(inject)}`);
await context.close();
await srv.stopCleanly();
