// Cameras and MJPEG against the real scorpiond with two videotestsrc cameras at 640x360 15 fps
// (and one USB camera that is not there): curl and ffprobe read the stream, one encode per
// frame for all viewers, a slow client skips frames without slowing a normal one, closing a
// client stops its sends, and a failed camera leaves the server working.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile, spawn } from 'node:child_process';
import { writeFileSync, mkdtempSync, mkdirSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { Client, schemaValidators, startServer, sleep } from './lib/scorpiond.mjs';
import { openMjpeg } from './lib/mjpeg.mjs';

let srv;
const dir = mkdtempSync(path.join(os.tmpdir(), 'scorpion-video-'));
const config = path.join(dir, 'cameras.json');
// A calibration of front at twice the stream's size (published scaled to it) and one of wide
// at another aspect ratio (not used, and said why), as `scorpion calibrate` writes them.
const calibration = path.join(dir, 'calibration');
mkdirSync(calibration);
const yml = (w, h, fx, fy, cx, cy, d) => `%YAML:1.0
---
image_width: ${w}
image_height: ${h}
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ ${fx}, 0., ${cx}, 0., ${fy}, ${cy}, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ ${d.join(', ')} ]
`;
writeFileSync(path.join(calibration, 'front.yml'), yml(1280, 720, 1010.0, 1012.0, 642.0, 358.0, [-0.07, 0.013, 0.0002, -0.0001, 0.0]));
writeFileSync(path.join(calibration, 'wide.yml'), yml(640, 480, 300.0, 300.0, 320.0, 240.0, [-0.1, 0.0, 0.0, 0.0, 0.0]));
writeFileSync(config, JSON.stringify({
  calibration: { dir: calibration },
  cameras: {
    front: { kind: 'test', width: 640, height: 360, fps: 15 },
    // Noise compresses badly: large JPEGs, so a slow client really cannot keep up.
    wide: { kind: 'test', pattern: 'snow', width: 640, height: 360, fps: 15, hfov_deg: 102 },
    usb: { kind: 'v4l2', device: '/dev/video-scorpion-test-missing' },
  },
}));

const api = async (p) => {
  const r = await fetch(`${srv.url}/api/v1${p}`);
  return { status: r.status, body: await r.json() };
};
const run = (cmd, args, timeout = 20000) => new Promise((resolve) => {
  execFile(cmd, args, { timeout, encoding: 'buffer', maxBuffer: 64 << 20 }, (err, stdout, stderr) =>
    resolve({ err, stdout, stderr: stderr.toString() }));
});

before(async () => {
  srv = await startServer(['--config', config]);
  // Both test cameras play within a few seconds.
  for (let i = 0; i < 100; i++) {
    const { body } = await api('/cameras');
    if (body.cameras.filter((c) => c.status === 'playing').length === 2) break;
    await sleep(100);
  }
});
after(async () => {
  await srv.stopCleanly();
});

test('GET /api/v1/cameras lists ids, sizes, rates, intrinsics; the missing camera is failed with a reason', async () => {
  const { status, body } = await api('/cameras');
  assert.equal(status, 200);
  const byId = Object.fromEntries(body.cameras.map((c) => [c.id, c]));
  assert.deepEqual(Object.keys(byId).sort(), ['front', 'usb', 'wide']);
  assert.equal(byId.front.status, 'playing');
  assert.equal(byId.front.width, 640);
  assert.equal(byId.front.height, 360);
  assert.equal(byId.front.fps, 15);
  assert.ok(Math.abs(byId.wide.intrinsics.hfov_deg - 102) < 1e-6);
  // front's calibration, scaled from 1280x720 to the stream's 640x360.
  assert.equal(byId.front.intrinsics.source, 'calibrated');
  assert.ok(Math.abs(byId.front.intrinsics.fx - 505) < 1e-9);
  assert.ok(Math.abs(byId.front.intrinsics.fy - 506) < 1e-9);
  assert.ok(Math.abs(byId.front.intrinsics.cx - 321) < 1e-9);
  assert.deepEqual(byId.front.intrinsics.distortion, [-0.07, 0.013, 0.0002, -0.0001, 0.0]);
  // wide's is 4:3 against a 16:9 stream: the configured model stays, with the reason.
  assert.equal(byId.wide.intrinsics.source, 'configured');
  assert.match(byId.wide.calibration_error, /aspect ratio/);
  assert.equal(byId.wide.intrinsics.fx, byId.wide.intrinsics.fy);  // square pixels
  assert.equal(byId.wide.intrinsics.distortion.length, 5);
  assert.equal(byId.front.streams.mjpeg, '/video/front.mjpg');
  assert.equal(byId.usb.status, 'failed');
  assert.match(byId.usb.error, /\/dev\/video-scorpion-test-missing/);
  assert.match(byId.usb.error, /plugged in/);
  const one = await api('/cameras/wide');
  assert.equal(one.body.id, 'wide');
  const none = await api('/cameras/nope');
  assert.equal(none.status, 404);
  assert.equal(none.body.error.code, 'camera_not_found');
  // The server goes on: the vehicle state is served, an alert names the camera.
  assert.equal((await api('/state')).status, 200);
  const alerts = (await api('/alerts')).body.alerts;
  assert.ok(alerts.some((a) => a.code === 'camera_error' && a.message.includes("camera 'usb'")));
  // Camera failures are reported once, not on every retry.
  assert.equal(alerts.filter((a) => a.code === 'camera_error').length, 1);
});

test('curl and ffprobe read the MJPEG stream: mjpeg 640x360; a snapshot is one JPEG', async () => {
  const probe = await run('ffprobe', ['-v', 'error', '-show_entries', 'stream=codec_name,width,height',
    '-of', 'json', `${srv.url}/video/front.mjpg`]);
  assert.ok(!probe.err, `ffprobe failed: ${probe.stderr}`);
  const s = JSON.parse(probe.stdout.toString()).streams[0];
  assert.deepEqual([s.codec_name, s.width, s.height], ['mjpeg', 640, 360]);

  const curl = await run('curl', ['-s', '-D', '-', '--max-time', '2', `${srv.url}/video/front.mjpg`]);
  const text = curl.stdout.toString('latin1');
  assert.match(text, /Content-Type: multipart\/x-mixed-replace; boundary=scorpionframe/);
  const seqs = [...text.matchAll(/X-Frame-Seq: (\d+)/g)].map((m) => Number(m[1]));
  assert.ok(seqs.length >= 20, `curl got ${seqs.length} parts in 2 s at 15 fps`);
  for (let i = 1; i < seqs.length; i++) assert.ok(seqs[i] > seqs[i - 1], 'seq rises');
  assert.match(text, /X-Capture-Time-Us: \d+/);
  assert.match(text, /X-Encode-Time-Us: \d+/);

  const snap = await fetch(`${srv.url}/video/front/snapshot.jpg`);
  assert.equal(snap.status, 200);
  assert.equal(snap.headers.get('content-type'), 'image/jpeg');
  assert.ok(Number(snap.headers.get('x-frame-seq')) > 0);
  const bytes = new Uint8Array(await snap.arrayBuffer());
  assert.deepEqual([bytes[0], bytes[1]], [0xff, 0xd8]);
  const missing = await fetch(`${srv.url}/video/nope.mjpg`);
  assert.equal(missing.status, 404);
});

test('several clients: each frame is encoded once for all of them, every client gets the full rate', async () => {
  const clients = [0, 1, 2, 3].map(() => openMjpeg(srv.port, '/video/front.mjpg'));
  await sleep(1000);
  const s0 = (await api('/cameras/front/stats')).body;
  const n0 = clients.map((c) => c.parts.length);
  await sleep(3000);
  const s1 = (await api('/cameras/front/stats')).body;
  const n1 = clients.map((c) => c.parts.length);
  clients.forEach((c) => c.close());
  const captured = s1.frames_captured - s0.frames_captured;
  const encoded = s1.frames_encoded - s0.frames_encoded;
  // Two thirds of the rate: a blocked pipeline gives none; the full rate is a benchmark figure.
  assert.ok(captured >= 30, `captured ${captured} in 3 s at 15 fps`);
  // Once per frame, not per client (4 clients would make it 4x). The two stats reads are not
  // atomic with the frames (one frame either way), and on a starved machine the encoder's
  // one-buffer queue may drop a frame rather than fall behind (newest wins).
  assert.ok(encoded <= captured + 1, `encoded ${encoded} vs captured ${captured}: once per frame`);
  assert.ok(encoded >= 0.9 * captured - 1, `encoded ${encoded} of ${captured} captured frames`);
  for (let i = 0; i < clients.length; i++) {
    const got = n1[i] - n0[i];
    assert.ok(Math.abs(got - encoded) <= 2, `client ${i} got ${got} of ${encoded} frames`);
  }
  assert.equal(s1.viewers, 4);
});

// A client with a 4 KiB receive buffer that reads 8 KiB every 50 ms (160 KB/s) of a stream of
// ~100 KB JPEGs at 15 fps: it must skip frames; a normal client beside it keeps 15 fps.
const slowClient = `
import socket, sys, time
s = socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
s.connect(("127.0.0.1", int(sys.argv[1])))
s.sendall(b"GET /video/wide.mjpg HTTP/1.1\\r\\nHost: x\\r\\n\\r\\n")
end = time.time() + float(sys.argv[2]); got = b""; n = 0
while time.time() < end:
    d = s.recv(8192)
    if not d: break
    got += d; n += got.count(b"X-Frame-Seq"); got = got[-64:]
    time.sleep(0.05)
print(n)
`;

test('a slow client skips frames and never slows a normal client; closing a client stops its sends', async () => {
  const normal = openMjpeg(srv.port, '/video/wide.mjpg');
  const slow = spawn('python3', ['-c', slowClient, String(srv.port), '4']);
  let slowOut = '';
  slow.stdout.on('data', (d) => (slowOut += d));
  await sleep(500);
  const n0 = normal.parts.length;
  const s0 = (await api('/cameras/wide/stats')).body;
  await sleep(3000);
  const n1 = normal.parts.length;
  const s1 = (await api('/cameras/wide/stats')).body;
  await new Promise((r) => slow.on('exit', r));
  const encoded = s1.frames_encoded - s0.frames_encoded;
  assert.ok(encoded >= 40, `encoded ${encoded} in 3 s`);
  // Full rate, give or take what this test's own node client loses when the shared 2-core
  // machine starves it (the server then skips for it too, as it should): the unloaded figure
  // (every frame) is in docs/benchmarks.md.
  assert.ok(n1 - n0 >= 0.85 * encoded - 2, `the normal client got ${n1 - n0} of ${encoded} frames`);
  const size = normal.parts.at(-1).size;
  assert.ok(size > 50000, `noise JPEGs are large (${size} bytes), so the slow client cannot keep up`);
  // The slow one is the open client that was sent least (which of the two connected first
  // depends on how fast python starts on a loaded machine).
  const open = s1.clients.filter((c) => c.open);
  assert.equal(open.length, 2, JSON.stringify(s1.clients));
  const slowStats = open.sort((a, b) => a.frames_sent - b.frames_sent)[0];
  assert.ok(slowStats.frames_skipped > slowStats.frames_sent,
    `slow client: sent ${slowStats.frames_sent}, skipped ${slowStats.frames_skipped}`);
  assert.ok(Number(slowOut) >= 1, 'the slow client still got frames');

  // Closing: the client's sends stop, and with no viewer left the encoder stops too.
  normal.close();
  await sleep(800);
  const c0 = (await api('/cameras/wide/stats')).body;
  await sleep(1000);
  const c1 = (await api('/cameras/wide/stats')).body;
  assert.equal(c1.viewers, 0);
  assert.ok(c1.clients.every((c) => !c.open));
  assert.deepEqual(c1.clients.map((c) => c.frames_sent), c0.clients.map((c) => c.frames_sent));
  assert.equal(c1.frames_encoded, c0.frames_encoded, 'no viewer: nothing encoded');
  assert.ok(c1.frames_captured > c0.frames_captured, 'the camera itself goes on');
});

// Decodes a JPEG to RGB with ffmpeg and counts the pixels of the overlay's "ball" colour.
async function orangePixels(jpeg) {
  const out = await new Promise((resolve, reject) => {
    const p = spawn('ffmpeg', ['-v', 'error', '-f', 'mjpeg', '-i', '-', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-']);
    const chunks = [];
    p.stdout.on('data', (d) => chunks.push(d));
    p.on('error', reject);
    p.on('exit', () => resolve(Buffer.concat(chunks)));
    p.stdin.end(jpeg);
  });
  let n = 0;
  for (let i = 0; i + 2 < out.length; i += 3) {
    if (out[i] > 200 && out[i + 1] > 110 && out[i + 1] < 210 && out[i + 2] < 90) n++;
  }
  return { n, bytes: out.length };
}

test('detections on /ws name the frame (seq, capture time, rtp_ts) and the overlay stream burns them in', async () => {
  const client = new Client(srv.url, schemaValidators());
  await client.open();
  await client.hello('observer', 'video-test');
  const plain = openMjpeg(srv.port, '/video/front.mjpg');
  const overlay = openMjpeg(srv.port, '/video/front.mjpg?overlay=1');
  await sleep(2000);
  plain.close();
  overlay.close();
  await client.close();
  assert.deepEqual(client.schemaErrors, []);
  const dets = client.messages.filter((m) => m.type === 'detections' && m.camera === 'front');
  assert.ok(dets.length >= 20, `${dets.length} detections messages in 2 s at 15 fps`);
  // The same frame is the same seq and capture time on both paths.
  const bySeq = new Map(dets.map((d) => [d.seq, d]));
  const matched = plain.parts.filter((p) => bySeq.has(p.seq));
  assert.ok(matched.length >= 10, `${matched.length} MJPEG parts have their detections`);
  let withBall = 0;
  for (const p of matched) {
    const d = bySeq.get(p.seq);
    assert.equal(Number(p.headers['x-capture-time-us']), d.t_capture_us);
    assert.equal(Number(p.headers['x-rtp-ts']), d.rtp_ts);
    // The test pattern has one ball; the blob detector may miss it in a frame, never doubles it.
    assert.ok(d.objects.length <= 1, `${d.objects.length} objects in seq ${p.seq}`);
    if (d.objects.length === 1) {
      assert.equal(d.objects[0].cls, 'ball');
      ++withBall;
    }
  }
  assert.ok(withBall >= 0.9 * matched.length, `the ball found in ${withBall}/${matched.length}`);
  // The ball's box is orange in the overlay stream and absent from the plain one.
  const o = overlay.parts.find((p) => bySeq.has(p.seq) && bySeq.get(p.seq).objects[0]?.bbox[3] > 60);
  const q = plain.parts.find((p) => p.seq === o?.seq) ?? plain.parts.at(-1);
  assert.ok(o, 'an overlay part with the ball below the stamp band');
  const withBox = await orangePixels(o.jpeg);
  const without = await orangePixels(q.jpeg);
  assert.equal(withBox.bytes, 640 * 360 * 3);
  assert.ok(withBox.n > 100, `${withBox.n} orange pixels in the overlay frame`);
  assert.ok(without.n < 10, `${without.n} orange pixels in the plain frame`);
  const stats = (await api('/cameras/front/stats')).body;
  assert.ok(stats.frames_encoded_overlay > 0);
});
