// Recording on the vehicle against the real scorpiond with a live test camera (640x360 at 15 fps):
// REST round trip and errors, a file that plays after kill -9, a stalled disk (a FIFO nobody
// reads as the recording file) that never lowers the live frame rate, and a full disk (a 256 KiB
// tmpfs in a private mount namespace) that stops the recording with an alert.
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { Client, authArgs, binaryPath, schemaValidators, sleep, startServer, stopServer } from './lib/scorpiond.mjs';

const FPS = 15;
const validators = schemaValidators();

function setup(extra = {}) {
  const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-rec-'));
  const recDir = path.join(dir, 'recordings');
  const config = path.join(dir, 'config.json');
  writeFileSync(config, JSON.stringify({ cameras: { front: { kind: 'test' } }, recording: { dir: recDir }, ...extra }));
  return { dir, recDir, config };
}

async function api(url, method, route, body) {
  const r = await fetch(url + '/api/v1' + route, {
    method,
    headers: body ? { 'content-type': 'application/json' } : {},
    body: body ? JSON.stringify(body) : undefined,
  });
  const text = await r.text();
  let json = null;
  try {
    json = JSON.parse(text);
  } catch {
    // a download
  }
  return { status: r.status, json, text };
}

function ffprobeFrames(file) {
  const out = execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-select_streams', 'v:0',
    '-show_entries', 'stream=codec_name,width,height,nb_read_frames', '-of', 'json', file], { encoding: 'utf8' });
  return JSON.parse(out).streams[0];
}

async function captured(url) {
  const r = await api(url, 'GET', '/cameras/front/stats');
  return r.json.frames_captured;
}

test('REST: start, list, stop, download, delete; errors name the field', async () => {
  const { dir, recDir, config } = setup();
  const s = await startServer(['--config', config]);
  const c = new Client(s.url, validators);
  try {
    await c.open();
    await c.hello('observer', 'rec-test');
    assert.equal((await api(s.url, 'POST', '/recordings', { camera: 'back' })).json.error.field, 'camera');
    assert.equal((await api(s.url, 'POST', '/recordings', { camera: 'front', name: '../x.mkv' })).status, 400);
    assert.equal((await api(s.url, 'POST', '/recordings', {})).json.error.field, 'camera');
    assert.equal((await api(s.url, 'DELETE', '/recordings/active')).status, 409);
    assert.equal((await api(s.url, 'GET', '/recordings/notes.txt')).status, 400);
    const start = await api(s.url, 'POST', '/recordings', { camera: 'front', name: 'dive1.mkv' });
    assert.equal(start.status, 201, start.text);
    assert.equal(start.json.recording.name, 'dive1.mkv');
    await c.next((m) => m.type === 'alert' && m.code === 'recording_started');
    assert.equal((await api(s.url, 'POST', '/recordings', { camera: 'front' })).status, 409);
    await sleep(2500);
    const list = await api(s.url, 'GET', '/recordings');
    assert.equal(list.json.active.length, 1);
    assert.ok(list.json.recordings.some((f) => f.name === 'dive1.mkv' && f.active));
    assert.equal((await api(s.url, 'DELETE', '/recordings/dive1.mkv')).status, 409);
    const stop = await api(s.url, 'DELETE', '/recordings/active?camera=front');
    assert.equal(stop.status, 200, stop.text);
    assert.ok(stop.json.stopped[0].frames >= 2 * FPS, JSON.stringify(stop.json));
    await c.next((m) => m.type === 'alert' && m.code === 'recording_stopped');
    const dl = await fetch(s.url + '/api/v1/recordings/dive1.mkv');
    assert.equal(dl.status, 200);
    assert.equal(dl.headers.get('content-type'), 'video/x-matroska');
    const bytes = Buffer.from(await dl.arrayBuffer());
    assert.equal(bytes.length, statSync(path.join(recDir, 'dive1.mkv')).size);
    const probe = ffprobeFrames(path.join(recDir, 'dive1.mkv'));
    assert.equal(probe.codec_name, 'h264');
    assert.equal(probe.width, 640);
    assert.equal((await api(s.url, 'DELETE', '/recordings/dive1.mkv')).status, 200);
    assert.equal((await api(s.url, 'GET', '/recordings/dive1.mkv')).status, 404);
    assert.deepEqual(c.schemaErrors, []);
  } finally {
    c.close();
    await s.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

// curl as the client: {status, headers (lower-case names), file} for one GET into out.
function curl(url, out, extra = []) {
  const headerFile = `${out}.headers`;
  const status = execFileSync('curl', ['-s', '-o', out, '-D', headerFile, '-w', '%{http_code}', ...extra, url],
    { encoding: 'utf8' });
  const headers = {};
  for (const line of readFileSync(headerFile, 'utf8').split('\r\n').slice(1)) {
    const i = line.indexOf(':');
    if (i > 0) headers[line.slice(0, i).toLowerCase()] = line.slice(i + 1).trim();
  }
  return { status: Number(status), headers, file: out };
}

test('downloads stream from disk: whole file (cmp), a range (206), past the end (416), while recording', async () => {
  const { dir, recDir, config } = setup();
  const s = await startServer(['--config', config]);
  try {
    const start = await api(s.url, 'POST', '/recordings', { camera: 'front', name: 'dl.mkv' });
    assert.equal(start.status, 201, start.text);
    await sleep(2500);
    const src = path.join(recDir, 'dl.mkv');
    const url = s.url + '/api/v1/recordings/dl.mkv';

    // Still being written: what is on disk at the time of the request, byte for byte.
    const before = statSync(src).size;
    const live = curl(url, path.join(dir, 'live.mkv'));
    const after = statSync(src).size;
    assert.equal(live.status, 200);
    const got = readFileSync(live.file);
    assert.equal(Number(live.headers['content-length']), got.length);
    assert.ok(got.length >= before && got.length <= after, `${got.length} bytes of ${before}..${after}`);
    assert.ok(readFileSync(src).subarray(0, got.length).equals(got), 'the live download is the file so far');

    await sleep(3500);  // the test pattern is about 17 kB/s: past one 64 KiB chunk
    assert.equal((await api(s.url, 'DELETE', '/recordings/active?camera=front')).status, 200);
    const size = statSync(src).size;
    assert.ok(size > 71_000, `${size} bytes recorded`);

    const whole = curl(url, path.join(dir, 'whole.mkv'));
    assert.equal(whole.status, 200);
    assert.equal(whole.headers['content-type'], 'video/x-matroska');
    assert.equal(whole.headers['accept-ranges'], 'bytes');
    assert.equal(Number(whole.headers['content-length']), size);
    execFileSync('cmp', [src, whole.file]);  // throws when they differ

    const part = curl(url, path.join(dir, 'part.bin'), ['-r', '1000-70999']);
    assert.equal(part.status, 206);
    assert.equal(part.headers['content-range'], `bytes 1000-70999/${size}`);
    assert.equal(Number(part.headers['content-length']), 70000);
    assert.ok(readFileSync(src).subarray(1000, 71000).equals(readFileSync(part.file)));

    const tail = curl(url, path.join(dir, 'tail.bin'), ['-H', 'Range: bytes=-100']);
    assert.equal(tail.status, 206);
    assert.ok(readFileSync(src).subarray(size - 100).equals(readFileSync(tail.file)));

    const past = curl(url, path.join(dir, 'past.json'), ['-r', `${size}-`]);
    assert.equal(past.status, 416);
    assert.equal(past.headers['content-range'], `bytes */${size}`);
    assert.equal(JSON.parse(readFileSync(past.file, 'utf8')).error.code, 'range_not_satisfiable');

    // Keep-alive: two downloads and a REST call over one connection.
    const two = execFileSync('curl', ['-s', '-o', '/dev/null', '-o', '/dev/null', '-o', '/dev/null', '-w', '%{http_code} %{num_connects}\n',
      url, url, s.url + '/api/v1/recordings'], { encoding: 'utf8' }).trim().split('\n');
    assert.deepEqual(two, ['200 1', '200 0', '200 0']);
    assert.equal((await api(s.url, 'GET', '/recordings/none.mkv')).status, 404);
  } finally {
    await s.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

test('after kill -9 the file plays and holds at least (T - 3 s) x fps frames', async () => {
  const { dir, recDir, config } = setup();
  const s = await startServer(['--config', config]);
  try {
    const start = await api(s.url, 'POST', '/recordings', { camera: 'front', name: 'crash.mkv' });
    assert.equal(start.status, 201, start.text);
    const t0 = Date.now();
    await sleep(6000);
    const T = (Date.now() - t0) / 1000;
    s.proc.kill('SIGKILL');
    await new Promise((r) => s.proc.once('exit', r));
    const probe = ffprobeFrames(path.join(recDir, 'crash.mkv'));
    const frames = Number(probe.nb_read_frames);
    assert.equal(probe.codec_name, 'h264');
    assert.ok(frames >= (T - 3) * FPS, `${frames} frames after ${T.toFixed(1)} s; need ${((T - 3) * FPS).toFixed(0)}`);
  } finally {
    if (s.proc.exitCode === null && s.proc.signalCode === null) s.proc.kill('SIGKILL');
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a stalled disk raises an alert, stops the recording and never lowers the live frame rate', async () => {
  const { dir, recDir, config } = setup();
  const s = await startServer(['--config', config]);
  const c = new Client(s.url, validators);
  try {
    await c.open();
    await c.hello('observer', 'stall-test');
    // The recording file is a FIFO nobody reads: open() and write() never return.
    execFileSync('mkfifo', [path.join(recDir, 'stall.mkv')]);
    const start = await api(s.url, 'POST', '/recordings', { camera: 'front', name: 'stall.mkv' });
    assert.equal(start.status, 201, start.text);
    const n0 = await captured(s.url);
    const t0 = Date.now();
    const alert = await c.next((m) => m.type === 'alert' && m.code === 'recording_stalled', 6000);
    assert.match(alert.message, /stall\.mkv/);
    await sleep(1000);
    const n1 = await captured(s.url);
    const fps = (n1 - n0) / ((Date.now() - t0) / 1000);
    // A recording that blocked the camera would stop it (0 fps); half the rate leaves room for a
    // loaded ASan build, and the rate itself is a benchmark figure (docs/benchmarks.md).
    assert.ok(fps >= FPS * 0.5, `live frame rate ${fps.toFixed(1)} fps while the disk stalled`);
    const list = await api(s.url, 'GET', '/recordings');
    assert.equal(list.json.active.length, 0, 'the stalled recording was stopped');
    assert.equal((await api(s.url, 'GET', '/state')).status, 200);
    assert.deepEqual(c.schemaErrors, []);
  } finally {
    c.close();
    await s.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

// scorpiond in a private mount namespace over a 256 KiB tmpfs recordings directory.
function startInTmpfs(recDir, config) {
  return new Promise((resolve, reject) => {
    const proc = spawn('unshare', ['-m', 'sh', '-c',
      `mount -t tmpfs -o size=256k scorpion-rec "${recDir}" && exec "${binaryPath()}" --port 0 ${authArgs().join(' ')} --config "${config}"`],
    { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error(`no URL in 15 s:\n${out}`)), 15000);
    const on = (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m && !proc.started) {
        proc.started = true;
        clearTimeout(timer);
        resolve({ url: `http://127.0.0.1:${m[1]}`, proc, output: () => out });
      }
    };
    proc.stdout.on('data', on);
    proc.stderr.on('data', on);
    proc.on('exit', (code) => {
      if (!proc.started) reject(new Error(`exited ${code}:\n${out}`));
    });
  });
}

test('a full disk stops the recording with an alert; the file so far plays', { skip: process.getuid?.() !== 0 && 'needs root for a tmpfs mount' }, async () => {
  const { dir, recDir, config } = setup();
  execFileSync('mkdir', ['-p', recDir]);
  const s = await startInTmpfs(recDir, config);
  const c = new Client(s.url, validators);
  try {
    await c.open();
    await c.hello('observer', 'full-test');
    const start = await api(s.url, 'POST', '/recordings', { camera: 'front', name: 'full.mkv' });
    assert.equal(start.status, 201, start.text);
    const alert = await c.next((m) => m.type === 'alert' && m.code === 'recording_disk_full', 40000);
    assert.match(alert.message, /full/);
    await sleep(500);
    const list = await api(s.url, 'GET', '/recordings');
    assert.equal(list.json.active.length, 0);
    const f = list.json.recordings.find((x) => x.name === 'full.mkv');
    assert.ok(f && f.bytes > 200_000, JSON.stringify(list.json));
    // The tmpfs is visible only inside scorpiond's namespace: download the file to probe it.
    const dl = Buffer.from(await (await fetch(s.url + '/api/v1/recordings/full.mkv')).arrayBuffer());
    const copy = path.join(dir, 'full-copy.mkv');
    writeFileSync(copy, dl);
    assert.ok(Number(ffprobeFrames(copy).nb_read_frames) > FPS, 'the file written before the disk filled plays');
    assert.equal((await api(s.url, 'GET', '/state')).status, 200);
    assert.deepEqual(c.schemaErrors, []);
  } finally {
    c.close();
    await stopServer(s.proc);
    rmSync(dir, { recursive: true, force: true });
  }
});
