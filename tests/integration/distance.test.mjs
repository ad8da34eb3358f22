// Distances to objects of known size on the simulator's live front camera: every truth
// detection of a marker (perception.known_sizes_m: by default the scene's plates, 0.50 m for the
// red T's, 0.30 m for the others) carries distance_m and distance_sigma_m, ranged from the
// plate's four corners through the camera's lens. The true range is worked out here from the
// vehicle's pose in the telemetry around the frame's capture time, the front camera's mount
// and the scene's marker positions: first from where the vehicle floats after start-up (the
// markers 3-7 m away), then from 1.5 m off the T after a pilot has flown there in station
// keeping. Then the configuration errors, each naming its key.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {
  Client, rest, runToExit, schemaValidators, startServer, waitFor,
} from './lib/scorpiond.mjs';
import { flyToPlate } from './lib/plate.mjs';

let srv;
let seabed = 5;

before(async () => {
  srv = await startServer([]);
  seabed = (await rest(srv.url, 'GET', '/config')).json.sim.seabed_depth_m;
  await waitFor(async () => {
    const r = await rest(srv.url, 'GET', '/cameras/front');
    return { ok: r.json.status === 'playing' && r.json.scene === 'ready', r: r.json.scene };
  }, 90000, "the front camera's scene ready", 250);
});
after(async () => {
  assert.equal(await srv.stop(), 0);
});

// Scene::default_scene's markers (north, east) and CameraMount::front's offset in body FRD.
const kMarkers = {
  marker_red_T: [3.5, 0.0],
  marker_blue_square: [2.9, 1.3],
  marker_yellow_circle: [2.8, -1.4],
  marker_red_circle: [6.3, -0.5],
};
const kFrontOffset = [0.25, 0.0, -0.05];

// Body FRD -> NED for ZYX Euler angles.
function rotate([x, y, z], { roll: r, pitch: p, yaw: w }) {
  const [cr, sr, cp, sp, cw, sw] = [Math.cos(r), Math.sin(r), Math.cos(p), Math.sin(p), Math.cos(w), Math.sin(w)];
  return [
    cw * cp * x + (cw * sp * sr - sw * cr) * y + (cw * sp * cr + sw * sr) * z,
    sw * cp * x + (sw * sp * sr + cw * cr) * y + (sw * sp * cr - cw * sr) * z,
    -sp * x + cp * sr * y + cp * cr * z,
  ];
}

// The vehicle's pose at t_mono_ns, between the two telemetry samples around it.
function poseAt(messages, t) {
  const tel = messages.filter((m) => m.type === 'telemetry');
  const i = tel.findIndex((m) => m.t_mono_ns >= t);
  if (i <= 0) return null;
  const a = tel[i - 1], b = tel[i];
  const f = (t - a.t_mono_ns) / (b.t_mono_ns - a.t_mono_ns);
  const pose = {};
  for (const k of ['x', 'y', 'z', 'roll', 'pitch', 'yaw']) pose[k] = a.pose[k] + f * (b.pose[k] - a.pose[k]);
  return pose;
}

function trueRange(pose, cls) {
  const [n, e] = kMarkers[cls];
  const o = rotate(kFrontOffset, pose);
  const cam = [pose.x + o[0], pose.y + o[1], pose.z + o[2]];
  return Math.hypot(n - cam[0], e - cam[1], seabed - 0.002 - cam[2]);
}

// The ranged truth detections of `frames` detections messages from index `from`, each with
// its true range.
async function rangedMarkers(client, from, frames) {
  const out = [];
  let seen = 0;
  let at = from;
  while (seen < frames) {
    const m = await client.next((x) => x.type === 'detections' && x.camera === 'front', 10000, { fromIndex: at });
    at = client.messages.indexOf(m) + 1;
    // The telemetry after the frame (10 Hz) brackets its capture time; a frame captured before
    // the first telemetry this client got is not used.
    await client.next((x) => x.type === 'telemetry' && x.t_mono_ns > m.t_mono_ns, 5000, { fromIndex: at });
    const pose = poseAt(client.messages, m.t_mono_ns);
    if (!pose) continue;
    seen++;
    for (const o of m.objects) {
      if (!(o.cls in kMarkers)) continue;
      const truth = trueRange(pose, o.cls);
      out.push({ seq: m.seq, detector: o.detector, cls: o.cls, d: o.distance_m, sigma: o.distance_sigma_m, truth,
        corners: o.keypoints?.length === 5 });
    }
  }
  return out;
}

function summary(rows) {
  const errs = rows.map((r) => Math.abs(r.d - r.truth) / r.truth).sort((a, b) => a - b);
  const z = rows.map((r) => Math.abs(r.d - r.truth) / r.sigma).sort((a, b) => a - b);
  const q = (a, p) => a[Math.min(a.length - 1, Math.floor(p * a.length))];
  return `${rows.length} ranges ${Math.min(...rows.map((r) => r.truth)).toFixed(2)}-` +
    `${Math.max(...rows.map((r) => r.truth)).toFixed(2)} m: error p50 ${(100 * q(errs, 0.5)).toFixed(2)} %, ` +
    `max ${(100 * errs[errs.length - 1]).toFixed(2)} %; |error|/sigma p50 ${q(z, 0.5).toFixed(2)}, ` +
    `max ${z[z.length - 1].toFixed(2)}; sigma p50 ${(100 * q(rows.map((r) => r.sigma / r.truth).sort((a, b) => a - b), 0.5)).toFixed(2)} %`;
}

function checkTruthRanges(rows, where) {
  const truth = rows.filter((r) => r.detector === 'truth');
  assert.ok(truth.length >= 5, `${where}: ranged truth markers: ${JSON.stringify(rows)}`);
  for (const r of truth) {
    const detail = `${where}: ${JSON.stringify(r)}`;
    assert.ok(r.corners, `from the plate's corners: ${detail}`);
    assert.ok(r.sigma > 0, detail);
    assert.ok(Math.abs(r.d - r.truth) <= 3 * r.sigma, `within 3 sigma: ${detail}`);
    assert.ok(Math.abs(r.d - r.truth) <= 0.1 * r.truth, `within 10 %: ${detail}`);
  }
  console.log(`${where}, truth (corners): ${summary(truth)}`);
  const boxes = rows.filter((r) => r.detector === 'markers' && r.d > 0);
  if (boxes.length) console.log(`${where}, markers detector (boxes): ${summary(boxes)}`);
  return truth;
}

test('every marker in view is ranged from its known size, within 3 sigma and 10 % of the truth', async () => {
  const client = new Client(srv.url, schemaValidators());
  await client.open();
  await client.hello('observer', 'distance-test');
  const rows = await rangedMarkers(client, client.mark(), 15);
  checkTruthRanges(rows, 'from the start position');
  // Only the sized classes are ranged by size: the others keep the detector's own word.
  const last = client.messages.findLast((m) => m.type === 'detections' && m.camera === 'front');
  for (const o of last.objects) {
    if (!(o.cls in kMarkers)) assert.equal(o.distance_sigma_m, undefined, JSON.stringify(o));
  }
  assert.deepEqual(client.schemaErrors, []);
  await client.close();
});

test('from 1.5 m off the T after a pilot flew there', async () => {
  const client = new Client(srv.url, schemaValidators());
  await client.open();
  assert.equal((await client.hello('pilot', 'distance-pilot')).role, 'pilot');
  const push = await flyToPlate(client);
  const rows = await rangedMarkers(client, client.mark(), 15);
  push.stop();
  const near = checkTruthRanges(rows.filter((r) => r.cls === 'marker_red_T'), 'near the T');
  assert.ok(near.every((r) => r.truth < 2.2), JSON.stringify(near));
  assert.deepEqual(client.schemaErrors, []);
  await client.close();
});

test('the sizes in force are in GET /config; bad sizes and unknown classes stop the start, naming the key', async () => {
  const config = (await rest(srv.url, 'GET', '/config')).json;
  assert.equal(config.perception.known_sizes_m.marker_red_T, 0.5);
  assert.equal(config.perception.known_sizes_m.marker_blue_square, 0.3);
  const dir = mkdtempSync(path.join(os.tmpdir(), 'scorpion-distance-'));
  const cases = {
    'negative.json': ['{"perception": {"known_sizes_m": {"marker_red_T": -0.5}}}',
      /perception\.known_sizes_m\.marker_red_T'.*0\.005\.\.50 m/],
    'text.json': ['{"perception": {"known_sizes_m": {"marker_red_T": "big"}}}',
      /perception\.known_sizes_m\.marker_red_T'.*must be a number/],
    'list.json': ['{"perception": {"known_sizes_m": [0.3]}}', /perception\.known_sizes_m'.*must be an object/],
    'unknown.json': ['{"perception": {"known_sizes_m": {"marker_purple_T": 0.3}}}',
      /perception\.known_sizes_m\.marker_purple_T'.*no detector of this server names class 'marker_purple_T'/],
  };
  for (const [name, [body, re]] of Object.entries(cases)) {
    writeFileSync(path.join(dir, name), body);
    const r = await runToExit(['--port', '0', '--config', path.join(dir, name)], 20000);
    assert.notEqual(r.code, 0, `${name} must fail: ${r.out}`);
    assert.match(r.out, re);
  }
});
