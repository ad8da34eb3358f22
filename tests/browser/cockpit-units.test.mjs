// Unit tests of the cockpit's DOM-free logic in web/js (panel memory, gamepad mapping, HUD
// figures, picture-in-picture place, snapshot names, input pause), run by node:
//   node --test tests/browser/cockpit-units.test.mjs
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import { GamepadSource } from '../../web/js/gamepad.js';
import {
  MAPPING_KEY_PREFIX,
  MappingStore,
  applyMapping,
  defaultMapping,
  shapeAxis,
  validateMapping,
} from '../../web/js/gamepad-mapping.js';
import { DockPlan, MIN_PANEL_PX, dockCapacity } from '../../web/js/dock-plan.js';
import { HudModel, TRACE_S, depthSlope } from '../../web/js/hud-model.js';
import { InputLoop } from '../../web/js/input-loop.js';
import { PANELS_KEY, PanelState } from '../../web/js/panels.js';
import { clampPlace } from '../../web/js/pip.js';
import { snapshotName } from '../../web/js/snapshot-tool.js';

class MemoryStorage {
  constructor(init = {}) {
    this.m = new Map(Object.entries(init));
  }
  getItem(k) {
    return this.m.has(k) ? this.m.get(k) : null;
  }
  setItem(k, v) {
    this.m.set(k, String(v));
  }
  removeItem(k) {
    this.m.delete(k);
  }
}

describe('DockPlan', () => {
  const DOCK = ['detections', 'thrusters', 'alerts', 'telemetry', 'position', 'mapping'];
  test('the dock holds as many panels as its height gives a usable size, two columns upright', () => {
    assert.equal(dockCapacity({ height: 678, columns: 1 }), 3); // 1366x768 and 1024x768 beside the video
    assert.equal(dockCapacity({ height: 1017, columns: 1 }), 5); // 1920x1080
    assert.equal(dockCapacity({ height: 460, columns: 2 }), 4); // 768x1024 under the video
    assert.equal(dockCapacity({ height: MIN_PANEL_PX - 20, columns: 1 }), 1, 'always one');
  });
  test('the panels brought forward last are shown, in dock order; the rest wait in the tray', () => {
    const plan = new DockPlan();
    for (const id of ['detections', 'thrusters', 'alerts', 'position', 'mapping']) plan.bringForward(id);
    assert.deepEqual(plan.split(DOCK, 3), { shown: ['alerts', 'position', 'mapping'], tray: ['detections', 'thrusters'] });
    plan.bringForward('detections');
    assert.deepEqual(plan.split(DOCK, 3), { shown: ['detections', 'position', 'mapping'], tray: ['thrusters', 'alerts'] });
    plan.close('position');
    assert.deepEqual(plan.split(DOCK, 3), { shown: ['detections', 'alerts', 'mapping'], tray: ['thrusters'] });
    assert.deepEqual(plan.split(DOCK, 10), { shown: ['detections', 'thrusters', 'alerts', 'mapping'], tray: [] });
    assert.deepEqual(new DockPlan().split(DOCK, 3), { shown: [], tray: [] });
  });
});

describe('PanelState', () => {
  test('defaults until the browser remembers a choice, then the choice', () => {
    const storage = new MemoryStorage();
    const s = new PanelState(storage);
    assert.equal(s.isOpen('thrusters', true), true);
    assert.equal(s.isOpen('position', false), false);
    s.set('thrusters', false);
    s.set('position', true);
    const again = new PanelState(storage);
    assert.equal(again.isOpen('thrusters', true), false);
    assert.equal(again.isOpen('position', false), true);
    assert.deepEqual(JSON.parse(storage.getItem(PANELS_KEY)), { thrusters: false, position: true });
  });

  test('a damaged or odd entry gives the defaults', () => {
    for (const bad of ['{', '[true]', '{"a":"yes"}', 'null']) {
      const s = new PanelState(new MemoryStorage({ [PANELS_KEY]: bad }));
      assert.equal(s.isOpen('a', true), true, bad);
    }
  });

  test('no storage: choices hold for the page only', () => {
    const s = new PanelState(null);
    s.set('a', false);
    assert.equal(s.isOpen('a', true), false);
  });
});

describe('gamepad mapping', () => {
  test('the default mapping passes a standard pad through unchanged', () => {
    const snap = { axes: [0.7, 0, 0, -0.6], buttons: Array.from({ length: 17 }, (_, i) => (i === 8 ? 1 : 0)) };
    assert.deepEqual(applyMapping(snap, defaultMapping()), snap);
  });

  test('dead zone, rescaled so full deflection still reaches 1', () => {
    const m = { invert: false, deadzone: 0.2, expo: 0 };
    assert.equal(shapeAxis(0.15, m), 0);
    assert.equal(shapeAxis(-0.2, m), 0);
    assert.ok(Math.abs(shapeAxis(0.6, m) - 0.5) < 1e-12);
    assert.equal(shapeAxis(1, m), 1);
    assert.equal(shapeAxis(-1, m), -1);
  });

  test('expo softens the centre and keeps the ends', () => {
    const m = { invert: false, deadzone: 0, expo: 1 };
    assert.ok(Math.abs(shapeAxis(0.5, m) - 0.125) < 1e-12);
    assert.equal(shapeAxis(1, m), 1);
    const half = { invert: false, deadzone: 0, expo: 0.5 };
    assert.ok(Math.abs(shapeAxis(0.5, half) - (0.25 + 0.0625)) < 1e-12);
  });

  test('inversion, clamping and NaN', () => {
    assert.equal(shapeAxis(0.4, { invert: true, deadzone: 0, expo: 0 }), -0.4);
    assert.equal(shapeAxis(3, { invert: false, deadzone: 0, expo: 0 }), 1);
    assert.equal(shapeAxis(NaN, { invert: false, deadzone: 0, expo: 0 }), 0);
  });

  test('axes and buttons come from the pad indices the mapping names', () => {
    const m = defaultMapping();
    m.axes[3] = { source: 1, invert: true, deadzone: 0, expo: 0 }; // surge from the left stick's Y
    m.buttons[9] = 0; // Start from A
    m.buttons[8] = null; // Back off
    const raw = { axes: [0, -0.5, 0, 0.9], buttons: Array.from({ length: 17 }, (_, i) => (i === 0 || i === 8 ? 1 : 0)) };
    const out = applyMapping(raw, m);
    assert.deepEqual(out.axes, [0, -0.5, 0, 0.5]);
    assert.equal(out.buttons[9], 1);
    assert.equal(out.buttons[8], 0);
  });

  test('validation names the field that is wrong', () => {
    const m = defaultMapping();
    m.axes[2].deadzone = 2;
    assert.throws(() => validateMapping(m), /mapping\.axes\[2\] \(sway\)\.deadzone must be 0 to 0\.9/);
    const n = defaultMapping();
    n.buttons[4] = 40;
    assert.throws(() => validateMapping(n), /mapping\.buttons\[4\]/);
    assert.throws(() => validateMapping({ axes: [] }), /mapping\.axes must list 4 axes/);
  });

  test('saved per controller id; a damaged one is ignored and the store says why', () => {
    const storage = new MemoryStorage();
    const store = new MappingStore(storage);
    const m = defaultMapping();
    m.axes[0].invert = true;
    store.save('pad A', m);
    assert.deepEqual(store.load('pad A'), m);
    assert.deepEqual(store.load('pad B'), defaultMapping());
    storage.setItem(`${MAPPING_KEY_PREFIX}pad C`, '{"axes":[1]}');
    assert.deepEqual(store.load('pad C'), defaultMapping());
    assert.match(store.problem, /pad C.*mapping\.axes must list 4 axes/);
    store.reset('pad A');
    assert.deepEqual(store.load('pad A'), defaultMapping());
  });

  test('GamepadSource applies the mapping saved for the pad in use and notices it going', () => {
    const storage = new MemoryStorage();
    const store = new MappingStore(storage);
    const m = defaultMapping();
    m.axes[3].invert = true;
    store.save('pad A', m);
    let pads = [{ id: 'pad A', index: 0, connected: true, mapping: 'standard', axes: [0, 0, 0, 0.5], buttons: [] }];
    const src = new GamepadSource({ getGamepads: () => pads }, store);
    assert.equal(src.poll().axes[3], -0.5);
    assert.equal(src.raw.axes[3], 0.5);
    pads = [];
    assert.equal(src.poll(), null);
    assert.equal(src.lost, 'pad A');
  });
});

describe('HUD model', () => {
  const tel = (s, depth, extra = {}) => ({ t_mono_ns: Math.round(s * 1e9), depth_m: depth, ...extra });

  test('vertical speed is the slope of depth over the last second', () => {
    const hud = new HudModel();
    for (let i = 0; i <= 40; i++) hud.update(tel(i * 0.05, 1 + 0.3 * i * 0.05));
    assert.ok(Math.abs(hud.verticalSpeed() - 0.3) < 1e-9, String(hud.verticalSpeed()));
    assert.ok(Math.abs(depthSlope([{ t: 0, d: 2 }, { t: 2, d: 1 }]) + 0.5) < 1e-12);
    assert.ok(Number.isNaN(depthSlope([{ t: 0, d: 1 }])));
  });

  test('the trace keeps the last TRACE_S seconds, and a restarted clock starts it again', () => {
    const hud = new HudModel();
    for (let i = 0; i <= 100; i++) hud.update(tel(i, 1));
    assert.equal(hud.trace[0].t, 100 - TRACE_S);
    hud.update(tel(3, 2));
    assert.deepEqual(hud.trace, [{ t: 3, d: 2 }]);
  });

  test('the view: angles in degrees, heading wrapped, gain in percent', () => {
    const hud = new HudModel();
    hud.update(tel(1, 2.5, { heading_deg: -10, gain: 0.5, pose: { roll: Math.PI / 6, pitch: -Math.PI / 18 } }));
    const v = hud.view({ mode: 'stabilize', armed: true }, { latencyMs: 40, recording: true });
    assert.ok(Math.abs(v.roll - 30) < 1e-9);
    assert.ok(Math.abs(v.pitch + 10) < 1e-9);
    assert.equal(v.heading, 350);
    assert.equal(v.gain, 50);
    assert.equal(v.depth, 2.5);
    assert.equal(v.mode, 'stabilize');
    assert.equal(v.armed, true);
    assert.equal(v.recording, true);
    assert.equal(v.latencyMs, 40);
  });
});

describe('small pieces', () => {
  test('picture-in-picture place stays in the stage; a bad value puts it bottom right', () => {
    assert.deepEqual(clampPlace(0.3, 0.7), { fx: 0.3, fy: 0.7 });
    assert.deepEqual(clampPlace(-1, 5), { fx: 0, fy: 1 });
    assert.deepEqual(clampPlace(undefined, NaN), { fx: 1, fy: 1 });
  });

  test('snapshot names carry camera, frame and UTC time without colons', () => {
    assert.equal(snapshotName('front', 42, new Date(Date.UTC(2026, 0, 2, 3, 4, 5, 678))),
      'scorpion-front-42-2026-01-02T03-04-05Z.png');
  });

  test('input pauses on blur until focus, a press or a key, and says why', () => {
    const listeners = new Map();
    const win = {
      addEventListener: (t, f) => listeners.set(t, [...(listeners.get(t) ?? []), f]),
      removeEventListener: () => {},
    };
    const fire = (t) => (listeners.get(t) ?? []).forEach((f) => f());
    const sent = [];
    const loop = new InputLoop({
      gamepad: { poll: () => ({ axes: [0, 0, 0, -1], buttons: [] }), lost: null },
      keyboard: { axes: () => null, buttons: () => [] },
      send: (axes) => sent.push(axes[3]) > 0,
      doc: { visibilityState: 'visible' },
      win,
    });
    // start() also needs rAF and a timer: only the listeners matter here.
    globalThis.requestAnimationFrame ??= () => 0;
    globalThis.cancelAnimationFrame ??= () => {};
    loop.start();
    loop.tick(0);
    fire('blur');
    loop.tick(100);
    assert.match(loop.notice(), /lost focus/);
    fire('pointerdown');
    loop.tick(200);
    assert.equal(loop.notice(), null);
    fire('blur');
    fire('focus');
    loop.tick(300);
    loop.stop();
    assert.deepEqual(sent, [-1, 0, -1, -1]);
  });
});
