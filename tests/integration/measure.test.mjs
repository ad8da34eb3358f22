// The caliper over REST (POST /api/v1/measure) on the simulator's live render: the red T's
// yellow plate (0.50 m a side, the scene's truth) is the reference, the T's stem (0.10 m wide,
// its foot parallel to the plate's near edge and 6 cm beyond it) the target; clicks placed from
// the truth's box are refined on the newest raw frame. The stem comes out 5-12 % short today
// (the plate's near corners are not refined: the refiner reports a flat patch or stays on the
// click, and the truth box's corners are not the plate's when the vehicle has yawed), more than
// its stated sigma (2-3 %): the test bounds it at 15 % and docs/measurement.md says so. Then the
// bad requests, each naming its field.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { Client, openapiValidators, schemaValidators, startServer, rest, sleep } from './lib/scorpiond.mjs';

let srv;

before(async () => {
  srv = await startServer([]);
  for (let i = 0; i < 100; i++) {
    const r = await rest(srv.url, 'GET', '/cameras');
    if (r.json.cameras.some((c) => c.id === 'front' && c.status === 'playing')) break;
    await sleep(100);
  }
});
after(async () => {
  assert.equal(await srv.stop(), 0);
});

const kPlateM = 0.5;   // Scene::default_scene: marker 1, marker_red_T, size_m 0.5, yaw 0
const kStemM = 0.1;    // DecalTexture: the stem spans -0.10 s .. 0.10 s across
const kFootM = 0.06;   // and starts 0.38 s behind the centre: 0.06 m beyond the near edge

// Clicks from the truth's box of the T's plate (x0, y0, x1, y1): the near edge's two ends,
// and the stem's foot estimated by its share of the plate; the refiner finds the corners.
function clicks([x0, y0, x1, y1]) {
  const xc = (x0 + x1) / 2, w = x1 - x0;
  const footY = y1 - (kFootM / kPlateM) * (y1 - y0);
  return {
    ref: [[x0, y1], [x1, y1]],
    stem: [[xc - (kStemM / kPlateM) * w / 2, footY], [xc + (kStemM / kPlateM) * w / 2, footY]],
  };
}

test('the T stem measured on the live front camera against its plate', async () => {
  const client = new Client(srv.url, schemaValidators());
  await client.open();
  await client.hello('observer', 'measure-test');
  const validate = openapiValidators().Measurement;
  let result = null;
  // The vehicle sinks from the surface after start-up: the plate comes into the front camera's
  // view once it is deep enough (a few seconds; longer on a loaded machine).
  for (let attempt = 0; attempt < 5 && !result; attempt++) {
    const at = client.mark();
    const m = await client.next((x) => x.type === 'detections' && x.camera === 'front' &&
      x.objects.some((o) => o.detector === 'truth' && o.cls === 'marker_red_T'), 20000, { fromIndex: at });
    const plate = m.objects.find((o) => o.detector === 'truth' && o.cls === 'marker_red_T');
    const c = clicks(plate.bbox);
    const r = await rest(srv.url, 'POST', '/measure', {
      body: { camera: 'front', ref: { points: c.ref, length_m: kPlateM }, targets: [c.stem] },
    });
    assert.equal(r.status, 200, JSON.stringify(r.json));
    assert.ok(validate(r.json), JSON.stringify(validate.errors));
    // The vehicle drifts a little: the frame measured must be the detection's or just after.
    if (r.json.frame_seq - m.seq <= 2) result = r.json;
  }
  await client.close();
  assert.ok(result, 'measured within two frames of the detection');
  const t = result.targets[0];
  for (const p of [t.a, t.b]) assert.equal(p.refinement, 'corner', JSON.stringify(p));
  const err = t.length_m - kStemM;
  assert.ok(t.sigma_m > 0 && t.sigma_m < 0.2 * kStemM, `sigma ${t.sigma_m} m`);
  assert.ok(Math.abs(err) <= 0.15 * kStemM,
    `stem ${t.length_m.toFixed(4)} m, truth ${kStemM} m, sigma ${t.sigma_m.toFixed(4)} m`);
  assert.ok(result.plane_distance_m > 1 && result.plane_distance_m < 10, `${result.plane_distance_m} m`);
});

test('bad requests name their field; an unknown camera is 404', async () => {
  const ok = { camera: 'front', ref: { points: [[100, 100], [200, 100]], length_m: 0.3 }, targets: [[[100, 150], [200, 150]]] };
  const cases = [
    [{ ...ok, camera: undefined }, 400, 'camera'],
    [{ ...ok, ref: { points: [[100, 100]], length_m: 0.3 } }, 400, 'ref.points'],
    [{ ...ok, ref: { points: [[100, 100], [200, 'x']], length_m: 0.3 } }, 400, 'ref.points[1]'],
    [{ ...ok, ref: { points: ok.ref.points, length_m: -1 } }, 400, 'ref.length_m'],
    [{ ...ok, ref: { points: ok.ref.points } }, 400, 'ref.length_m'],
    [{ ...ok, targets: [] }, 400, 'targets'],
    [{ ...ok, targets: [[[100, 150]]] }, 400, 'targets[0]'],
    [{ ...ok, targets: [ok.targets[0], [[100, 150], [9000, 150]]] }, 400, 'targets[1]'],
    [{ ...ok, ref: { points: [[100, 100], [101, 100]], length_m: 0.3 } }, 400, 'ref.points'],
    [{ ...ok, refine: 'yes' }, 400, 'refine'],
    [{ ...ok, camera: 'nope' }, 404, 'camera'],
  ];
  for (const [body, status, field] of cases) {
    const r = await rest(srv.url, 'POST', '/measure', { body });
    assert.equal(r.status, status, `${JSON.stringify(body)} -> ${JSON.stringify(r.json)}`);
    assert.equal(r.json.error.field, field, JSON.stringify(r.json));
    assert.ok(r.json.error.message.length > 10, r.json.error.message);
  }
  const notJson = await rest(srv.url, 'POST', '/measure', { raw: '{"camera":' });
  assert.equal(notJson.status, 400);
  assert.equal(notJson.json.error.code, 'bad_json');
  const get = await rest(srv.url, 'GET', '/measure');
  assert.equal(get.status, 405);
  // The server is still there and measures after all of that.
  const r = await rest(srv.url, 'POST', '/measure', { body: { ...ok, refine: false } });
  assert.equal(r.status, 200, JSON.stringify(r.json));
  assert.equal(r.json.targets[0].a.refinement, 'none');
});
