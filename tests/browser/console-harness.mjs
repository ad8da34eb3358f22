// The console end-to-end test's harness: where the binaries are, starting and stopping
// scorpiond, the virtual gamepad and reading the page against GET /state.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { once } from 'node:events';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { authArgs } from '../integration/lib/auth-defaults.mjs';

export const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const SCORPIOND = path.resolve(process.env.SCORPIOND ?? path.join(REPO, 'build/release/server/scorpiond'));
export const ARTIFACTS = path.resolve(process.env.SCORPION_ARTIFACTS ?? path.join(REPO, 'tests/artifacts'));
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const README_SHOT = process.env.SCORPION_README_SCREENSHOT;

export const HARD_TIMEOUT_MS = 90_000;
export const HOST = 'rov.test'; // mapped to 127.0.0.1 in Chromium, so the page is not a secure context
export const PILOT_NAME = 'browser-test';

// Screen and REST are read a few tens of milliseconds apart, so they differ by what the vehicle
// moved in that time: a fixed allowance plus speed (or turn rate) times the sample-time gap.
export const POS_TOL_M = 0.2;
export const ANGLE_TOL_DEG = 5;

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
export const angleDiffDeg = (a, b) => ((((a - b) % 360) + 540) % 360) - 180;

// Authentication is off unless {auth: true} (see tests/integration/lib/auth-defaults.mjs).
export function startServer(log, port = 0, { auth = false } = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(SCORPIOND, ['--port', String(port), ...authArgs({ auth })], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`scorpiond printed no URL within 15 s; output so far:\n${out}`));
    }, 15_000);
    const onData = (chunk) => {
      const text = chunk.toString();
      out += text;
      log.push(text);
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({ child, port: Number(m[1]) });
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('error', (err) => {
      clearTimeout(timer);
      reject(new Error(`cannot start scorpiond at ${SCORPIOND}: ${err.message}`));
    });
    child.on('exit', (code, signal) => {
      clearTimeout(timer);
      reject(new Error(`scorpiond exited (code ${code}, signal ${signal}) before printing its URL:\n${out}`));
    });
  });
}

export async function stopServer(child) {
  if (child.exitCode !== null || child.signalCode !== null) {
    return { code: child.exitCode, signal: child.signalCode };
  }
  const exited = once(child, 'exit');
  child.kill('SIGTERM');
  const killer = setTimeout(() => child.kill('SIGKILL'), 10_000);
  const [code, signal] = await exited;
  clearTimeout(killer);
  return { code, signal };
}

/** Runs in the page before its scripts: a standard-mapping pad the test moves, and a tap on sends. */
export function installVirtualGamepad() {
  const pad = {
    id: 'Virtual standard gamepad (test)',
    index: 0,
    connected: true,
    mapping: 'standard',
    timestamp: 0,
    axes: [0, 0, 0, 0],
    buttons: Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 })),
  };
  window.__pad = {
    setAxes(axes) {
      pad.axes = axes.slice(0, 4);
      pad.timestamp = performance.now();
    },
    setButton(i, value) {
      pad.buttons[i] = { pressed: value > 0.5, touched: value > 0, value };
      pad.timestamp = performance.now();
    },
    // Unplugged, the browser lists no pad at all.
    setConnected(on) {
      pad.connected = on;
    },
  };
  Object.defineProperty(Navigator.prototype, 'getGamepads', {
    configurable: true,
    value() {
      if (!pad.connected) return [null, null, null, null];
      const copy = { ...pad, axes: pad.axes.slice(), buttons: pad.buttons.map((b) => ({ ...b })) };
      return [copy, null, null, null];
    },
  });
  window.__sent = [];
  // Set by the test to stall the pilot's input on the wire, as a dying link would.
  window.__dropInputs = false;
  const send = WebSocket.prototype.send;
  WebSocket.prototype.send = function (data) {
    try {
      const m = JSON.parse(data);
      if (m.type === 'input' && window.__dropInputs) return undefined;
      window.__sent.push({ t: performance.now(), type: m.type, seq: m.seq, axes: m.axes });
      if (window.__sent.length > 4000) window.__sent.splice(0, 2000);
    } catch {
      // Not JSON: the console never sends that, and the server will say so.
    }
    return send.call(this, data);
  };
}

export async function readScreen(page) {
  return page.evaluate(() => {
    const text = (id) => document.getElementById(id)?.textContent ?? null;
    const num = (id) => Number.parseFloat(text(id));
    const stamp = document.getElementById('telemetry-stamp');
    return {
      depth: num('depth'),
      heading: num('heading'),
      roll: num('roll'),
      pitch: num('pitch'),
      x: num('pos-x'),
      y: num('pos-y'),
      armed: text('armed'),
      mode: text('mode'),
      link: text('link'),
      pilot: text('pilot'),
      seq: Number.parseInt(text('tel-seq'), 10),
      tMonoNs: Number(stamp?.dataset.tMonoNs),
    };
  });
}

export async function getJson(port, p) {
  const r = await fetch(`http://127.0.0.1:${port}/api/v1${p}`);
  assert.equal(r.status, 200, `GET ${p} answered ${r.status}`);
  return r.json();
}

/** Screen against GET /state, with tolerances widened by how far apart the two samples are. */
export async function checkAgreement(page, port, label, log) {
  // The pair read closest in time of a few tries: on a loaded CI machine one read can lag by
  // a scheduling hiccup, while a screen that stopped updating lags on every try.
  let s;
  let st;
  let dtS = Infinity;
  for (let i = 0; i < 5 && !(dtS < 0.25); i++) {
    const screen = await readScreen(page);
    const state = await getJson(port, '/state');
    const dt = Math.abs(state.t_mono_ns - screen.tMonoNs) / 1e9;
    if (!(dt >= dtS)) [s, st, dtS] = [screen, state, dt];
  }
  assert.ok(Number.isFinite(dtS), `${label}: the screen shows the time of its sample`);
  assert.ok(dtS < 1.0, `${label}: screen sample is ${dtS.toFixed(3)} s older than GET /state on the best of 5 reads`);
  const v = st.velocity;
  const speed = Math.hypot(v.u, v.v, v.w);
  const posTol = POS_TOL_M + speed * dtS;
  const angTol = ANGLE_TOL_DEG + (Math.max(Math.abs(v.p), Math.abs(v.q), Math.abs(v.r)) * 180 * dtS) / Math.PI;
  const deg = (rad) => (rad * 180) / Math.PI;
  const diffs = {
    depth: Math.abs(s.depth - st.depth_m),
    x: Math.abs(s.x - st.pose.x),
    y: Math.abs(s.y - st.pose.y),
    heading: Math.abs(angleDiffDeg(s.heading, st.heading_deg)),
    roll: Math.abs(angleDiffDeg(s.roll, deg(st.pose.roll))),
    pitch: Math.abs(angleDiffDeg(s.pitch, deg(st.pose.pitch))),
  };
  log.push(
    `${label}: dt ${(dtS * 1000).toFixed(0)} ms, tol ${posTol.toFixed(3)} m / ${angTol.toFixed(1)} deg, ` +
      `diffs ${Object.entries(diffs).map(([k, d]) => `${k} ${d.toFixed(3)}`).join(', ')}`,
  );
  for (const k of ['depth', 'x', 'y']) {
    assert.ok(diffs[k] <= posTol, `${label}: ${k} on screen vs GET /state differs by ${diffs[k]} m (tolerance ${posTol})`);
  }
  for (const k of ['heading', 'roll', 'pitch']) {
    assert.ok(diffs[k] <= angTol, `${label}: ${k} on screen vs GET /state differs by ${diffs[k]} deg (tolerance ${angTol})`);
  }
  assert.equal(s.armed, st.armed ? 'armed' : 'disarmed', `${label}: armed state`);
  assert.equal(s.mode, st.mode, `${label}: mode`);
  return s;
}

/** Debian's Chromium, headless, with HOST mapped to loopback; a profile of its own under dir. */
// extraArgs: e.g. --autoplay-policy=no-user-gesture-required, for a page whose sound is tested.
export async function launchChromium(dir, viewport, extraArgs = []) {
  const { chromium } = await import('playwright-core');
  return chromium.launchPersistentContext(path.join(dir, 'chromium'), {
    executablePath: CHROMIUM,
    headless: true,
    viewport,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', `--host-resolver-rules=MAP ${HOST} 127.0.0.1`, ...extraArgs],
  });
}

export const textIs = (page, id, want, timeout = 5000) =>
  page.waitForFunction(([i, w]) => document.getElementById(i)?.textContent === w, [id, want], { timeout });

/** Screenshots of page at each size as ARTIFACTS/<name>-<w>x<h>.png; back to 1366x768 after. */
export async function screenshotsAt(page, name, sizes) {
  for (const [w, h] of sizes) {
    await page.setViewportSize({ width: w, height: h });
    await page.waitForTimeout(400);
    await page.screenshot({ path: path.join(ARTIFACTS, `${name}-${w}x${h}.png`) });
  }
  await page.setViewportSize({ width: 1366, height: 768 });
}
