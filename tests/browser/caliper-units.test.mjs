// Unit tests of the caliper's DOM-free steps (web/js/caliper-session.js): the reference's two
// clicks and typed length, the targets' pairs and the requests they make on the frozen frame,
// answers and refusals, what is drawn, lengths as a person reads them. Run by node:
//   node --test tests/browser/caliper-units.test.mjs
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { CaliperSession, errorText, formatLength, measuredName, parseLength, toPicture } from '../../web/js/caliper-session.js';

const frame = { camera: 'front', seq: 812, width: 640, height: 360, captureUs: 1_700_000_000_000_000 };
const point = (x, y) => ({ click: [x, y], refined: [x + 0.25, y - 0.5], undistorted: [x, y], refinement: 'corner', sigma_px: 0.2 });
const answer = (length, sigma) => ({
  camera: 'front', frame_seq: 812, frame: 'requested',
  reference: { a: point(100, 100), b: point(300, 100), length_m: 0.5 },
  targets: [{ a: point(120, 200), b: point(220, 200), length_m: length, sigma_m: sigma }],
});

test('lengths are typed in metres, centimetres or millimetres', () => {
  assert.deepEqual(parseLength('0.5'), { m: 0.5 });
  assert.deepEqual(parseLength(' 0,25 m '), { m: 0.25 });
  assert.ok(Math.abs(parseLength('50 cm').m - 0.5) < 1e-12);
  assert.ok(Math.abs(parseLength('500mm').m - 0.5) < 1e-12);
  assert.deepEqual(parseLength('.3'), { m: 0.3 });
  for (const bad of ['', 'abc', '-1', '0', '1e3', '0.5 ft', '200']) {
    assert.ok(parseLength(bad).error, `"${bad}" is refused`);
  }
  assert.match(parseLength('x').error, /0\.50 \(metres\), 50 cm or 500 mm/);
});

test('lengths read in cm under a metre, in m above, with their sigma', () => {
  assert.equal(formatLength(0.3621, 0.0068), '36.2 ± 0.7 cm');
  assert.equal(formatLength(1.23456, 0.0123), '1.235 ± 0.012 m');
  assert.equal(formatLength(0.5), '50.0 cm');
});

test('a click on the shown picture is a point in the frame\'s pixels', () => {
  // The 640x360 frame shown 1280x720 at (100, 50).
  const box = { left: 100, top: 50, width: 1280, height: 720 };
  assert.deepEqual(toPicture(100, 50, box, 640, 360), [0, 0]);
  assert.deepEqual(toPicture(741, 411, box, 640, 360), [320.5, 180.5]);
  assert.deepEqual(toPicture(5000, -20, box, 640, 360), [639, 0]); // kept inside the picture
});

test('reference, its length, then pairs of targets measured on the frozen frame', () => {
  const s = new CaliperSession(frame);
  assert.equal(s.step, 'reference');
  assert.match(s.prompt(), /one end of a reference/);
  assert.deepEqual(s.click([100, 100]), {});
  assert.match(s.click([102, 101]).error, /at least 5 px apart/); // the same spot twice
  assert.equal(s.step, 'reference');
  assert.deepEqual(s.click([300, 100]), {});
  assert.equal(s.step, 'length');
  assert.match(s.click([10, 10]).error, /length first/);
  assert.ok(s.setLength('half a metre').error);
  assert.equal(s.step, 'length');
  assert.deepEqual(s.setLength('50 cm'), {});
  assert.equal(s.step, 'targets');
  assert.ok(s.setLength('0.4').error, 'the length is set once per reference');

  assert.deepEqual(s.click([120, 200]), {});
  assert.match(s.prompt(), /second point/);
  assert.deepEqual(s.click([220, 200]), { measure: 0 });
  assert.deepEqual(s.request(0), {
    camera: 'front', frame_seq: 812,
    ref: { points: [[100, 100], [300, 100]], length_m: 0.5 },
    targets: [[[120, 200], [220, 200]]],
  });
  assert.deepEqual(s.marks().map((m) => [m.kind, m.label]), [['reference', 'ref 50.0 cm'], ['measuring', '1: …']]);

  s.resolve(0, answer(0.2512, 0.0047));
  const marks = s.marks();
  assert.deepEqual(marks[0].points, [[100.25, 99.5], [300.25, 99.5]], 'the reference drawn where it was refined');
  assert.equal(marks[1].kind, 'target');
  assert.equal(marks[1].label, '1: 25.1 ± 0.5 cm');
  assert.deepEqual(marks[1].points, [[120.25, 199.5], [220.25, 199.5]]);

  // Several per frame; a refused one keeps its clicks and says so.
  s.click([50, 300]);
  assert.equal(s.marks().at(-1).kind, 'pending');
  assert.deepEqual(s.click([60, 340]), { measure: 1 });
  s.reject(1, 'frame_seq 812 of camera \'front\' is no longer kept');
  assert.equal(s.results[1].state, 'failed');
  assert.deepEqual(s.marks().at(-1).points, [[50, 300], [60, 340]]);
  assert.equal(s.marks().at(-1).label, '2: failed');

  s.clearTargets();
  assert.equal(s.results.length, 0);
  assert.equal(s.step, 'targets', 'clearing keeps the reference');
  s.newReference();
  assert.equal(s.step, 'reference');
  assert.deepEqual(s.marks(), []);
});

test('errors read as the server said them', () => {
  assert.equal(errorText(410, { error: { code: 'frame_gone', message: 'frame_seq 5 is no longer kept', field: 'frame_seq' } }),
    'frame_seq 5 is no longer kept');
  assert.equal(errorText(502, null), 'the server answered 502');
});

test('a saved measurement is named after its camera and frame', () => {
  assert.equal(measuredName('front', 812, new Date('2026-12-22T10:31:07.250Z')), 'scorpion-front-812-measured-2026-12-22T10-31-07Z.jpg');
});
