// Unit tests of the photosphere's DOM-free logic in web/js: where the viewer looks (drag, wheel,
// pinch, limits, the direction three.js's camera takes) and what the console says about a
// sweep, run by node:
//   node --test tests/browser/photosphere-units.test.mjs
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { photosphereStatus } from '../../web/js/photosphere-status.js';
import { FOV_MAX_DEG, FOV_MIN_DEG, PITCH_MAX_DEG, SphereView } from '../../web/js/sphere-view.js';

const near = (a, b, tol = 1e-9) => assert.ok(Math.abs(a - b) <= tol, `${a} vs ${b}`);

test('a drag moves the picture with the pointer, by the field of view per view height', () => {
  const v = new SphereView({ headingDeg: 10, pitchDeg: 0, fovDeg: 60 });
  v.drag(-100, 0, 600);  // 100 px left on a 600 px view of 60 deg: look 10 deg right
  near(v.headingDeg, 20);
  v.drag(0, 60, 600);  // down: look up
  near(v.pitchDeg, 6);
  v.drag(300, 0, 600);  // through north
  near(v.headingDeg, 350);
  v.drag(0, 100000, 600);
  near(v.pitchDeg, PITCH_MAX_DEG);
});

test('the wheel and pinches zoom within 30-100 deg', () => {
  const v = new SphereView({ fovDeg: 75 });
  v.wheel(-100);
  near(v.fovDeg, 75 / 1.1);
  v.zoom(2);
  near(v.fovDeg, 75 / 2.2);
  v.zoom(100);
  near(v.fovDeg, FOV_MIN_DEG);
  v.zoom(0.001);
  near(v.fovDeg, FOV_MAX_DEG);
  v.zoom(-1);  // nonsense is ignored
  near(v.fovDeg, FOV_MAX_DEG);
});

test('north is the picture\'s middle and east is to its right', () => {
  // three.js's inside-out sphere puts the picture's middle column at -x and its 3/4 column at -z.
  const v = new SphereView({ headingDeg: 0, pitchDeg: 0 });
  const [x, y, z] = v.direction();
  near(x, -1);
  near(y, 0);
  near(z, 0);
  v.set({ headingDeg: 90 });
  const east = v.direction();
  near(east[2], -1);
  v.set({ headingDeg: 0, pitchDeg: 30 });
  near(v.direction()[1], 0.5);
});

test('the status line follows the sweep and the stitch', () => {
  assert.equal(photosphereStatus({ state: 'idle' }), null);
  const sweeping = photosphereStatus({ state: 'sweeping', turned_deg: 121.6, frames: 13, frame_count: 36, sweep_progress: 0.35 });
  assert.equal(sweeping.text, 'photosphere: sweeping 122° · 13/36 frames');
  assert.equal(sweeping.busy, true);
  near(sweeping.fraction, 0.35);
  const stitching = photosphereStatus({ state: 'stitching', stage: 'matching', stitch_progress: 0.416 });
  assert.equal(stitching.text, 'photosphere: stitching (matching) 42 %');
  const done = photosphereStatus({ state: 'done', id: '20261222-054400', photosphere: { placed: 36, frames: 36, loop_closed: true } });
  assert.equal(done.text, 'photosphere 20261222-054400: 36/36 frames, loop closed');
  assert.equal(done.busy, false);
  assert.equal(photosphereStatus({ state: 'aborted', reason: 'pilot_stick' }).text, 'photosphere aborted: the pilot took the sticks');
  assert.match(photosphereStatus({ state: 'failed', error: 'no two frames overlap' }).text, /failed: no two frames overlap/);
});
