// Tracking on the live server: detections on /ws carry track ids, and the distinct objects seen
// are counted over REST (GET and DELETE /api/v1/detections/counts), with the test camera's ball.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { Client, openapiValidators, schemaValidators, startServer, sleep } from './lib/scorpiond.mjs';

let srv;
const dir = mkdtempSync(path.join(os.tmpdir(), 'scorpion-detections-'));
const config = path.join(dir, 'cameras.json');
writeFileSync(config, JSON.stringify({
  cameras: { front: { kind: 'test', pattern: 'ball', width: 640, height: 360, fps: 15 } },
}));

const api = async (method, p) => {
  const r = await fetch(`${srv.url}/api/v1${p}`, { method });
  return { status: r.status, body: await r.json() };
};

before(async () => {
  srv = await startServer(['--config', config]);
  for (let i = 0; i < 100; i++) {
    const { body } = await api('GET', '/cameras');
    if (body.cameras.some((c) => c.status === 'playing')) break;
    await sleep(100);
  }
});
after(async () => {
  assert.equal(await srv.stop(), 0);
});

test('the ball keeps its track id while in view and is counted; DELETE starts the counts again', async () => {
  const client = new Client(srv.url, schemaValidators());
  await client.open();
  await client.hello('observer', 'detections-test');
  await sleep(2500);
  await client.close();
  assert.deepEqual(client.schemaErrors, []);
  const frames = client.messages.filter((m) => m.type === 'detections' && m.camera === 'front');
  const balls = frames.flatMap((m) => m.objects.filter((o) => o.cls === 'ball').map((o) => ({ ...o, seq: m.seq })));
  assert.ok(balls.length >= 20, `${balls.length} ball detections in 2.5 s at 15 fps`);
  assert.ok(balls.every((o) => o.track_id > 0), 'every ball detection is tracked');
  // The ball's orbit takes it behind the stamp band at the top, and it comes back out as a
  // sliver of a box: a new track then is honest. While it is whole in view and seen frame
  // after frame, its identity never changes.
  const whole = (o) => o.bbox[3] - o.bbox[1] >= 20;
  let changes = 0;
  for (let i = 1; i < balls.length; i++) {
    const a = balls[i - 1], b = balls[i];
    if (b.seq === a.seq + 1 && whole(a) && whole(b) && a.track_id !== b.track_id) ++changes;
  }
  assert.equal(changes, 0, 'no identity change while the ball is in view');
  const ids = new Set(balls.map((o) => o.track_id));

  const validate = openapiValidators().DetectionCounts;
  const counts = await api('GET', '/detections/counts');
  assert.equal(counts.status, 200);
  assert.ok(validate(counts.body), JSON.stringify(validate.errors));
  const n = counts.body.cameras.front.counts.blob.ball;
  // Counted per confirmed track (3 frames): at most once per identity it has had.
  assert.ok(n >= 1 && n <= Math.max(...ids), `the ball counted ${n} times, ids ${[...ids]}`);
  assert.equal(counts.body.total.blob.ball, n);

  const reset = await api('DELETE', '/detections/counts');
  assert.equal(reset.status, 200);
  assert.ok(validate(reset.body), JSON.stringify(validate.errors));
  assert.deepEqual(reset.body.cameras.front.counts, {});
  const put = await api('PUT', '/detections/counts');
  assert.equal(put.status, 405);
});

test("GET /detections/{camera}: the newest detections message, the same as /ws sends; an unknown camera is 404", async () => {
  const validate = schemaValidators().detections;
  let r;
  for (let i = 0; i < 50; i++) {
    r = await api('GET', '/detections/front');
    if (r.status === 200 && r.body.objects.length > 0) break;
    await sleep(100);
  }
  assert.equal(r.status, 200, JSON.stringify(r.body));
  assert.ok(validate(r.body), JSON.stringify(validate.errors));
  assert.equal(r.body.camera, 'front');
  assert.ok(r.body.objects.some((o) => o.cls === 'ball'), JSON.stringify(r.body.objects));
  const again = await api('GET', '/detections/front');
  assert.ok(again.body.seq >= r.body.seq, 'newer or the same frame');
  const none = await api('GET', '/detections/aft');
  assert.equal(none.status, 404);
  assert.equal(none.body.error.field, 'camera');
  assert.match(none.body.error.message, /runs no detectors.*GET \/api\/v1\/perception/);
});
