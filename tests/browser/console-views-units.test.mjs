// Unit tests of the console's views (status, alerts, position plot, readouts, thruster panel,
// parameter page): their DOM-free logic in web/js, run by node without a browser:
//   node --test tests/browser/console-views-units.test.mjs
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import { AlertStore, alertsFromResponse, isProminent } from '../../web/js/alerts.js';
import { TrackHistory, fitView, niceStep } from '../../web/js/position-plot.js';
import { banners, currentStatus, pilotLabel } from '../../web/js/status-view.js';
import { readouts, setpointLabel } from '../../web/js/telemetry-view.js';
import { capacityCells, thrusterRow, wrenchRows } from '../../web/js/thruster-panel.js';
import { groupOf, stepFor, valueError, valueText } from '../../web/js/parameters-view.js';
import { askedLabel, secondsLeft, serverNowUs } from '../../web/js/pilot-handover.js';

describe('status', () => {
  test('the newer of state and telemetry wins', () => {
    const state = { armed: true, mode: 'stabilize', pilot: null, input_stale: false, t_mono_ns: 200 };
    const older = { armed: false, mode: 'manual', t_mono_ns: 100, input: { stale: true } };
    const newer = { ...older, t_mono_ns: 300 };
    assert.equal(currentStatus(state, older).armed, true);
    assert.equal(currentStatus(state, newer).armed, false);
    assert.equal(currentStatus(null, newer).mode, 'manual');
  });
  test('pilot label is you, a name, or nobody', () => {
    assert.equal(pilotLabel({ name: 'bob' }, true), 'you');
    assert.equal(pilotLabel({ name: 'bob' }, false), 'bob');
    assert.equal(pilotLabel(null, false), 'nobody');
  });
  test('leak and stale input while armed raise banners', () => {
    const b = banners({
      link: 'connected',
      status: { leak: true, inputStale: true, armed: true },
      self: false,
      telemetryAgeMs: 50,
      prominentAlert: null,
    });
    assert.deepEqual(b.map((x) => x.kind), ['critical', 'warning']);
    const quiet = banners({
      link: 'connected',
      status: { leak: false, inputStale: true, armed: false },
      self: false,
      telemetryAgeMs: 50,
      prominentAlert: null,
    });
    assert.equal(quiet.length, 0, 'stale input of a disarmed vehicle is not news to an observer');
    const staleAlert = { code: 'input_stale', severity: 'critical', message: 'm' };
    const args = { link: 'connected', self: true, telemetryAgeMs: 50, prominentAlert: staleAlert };
    assert.equal(banners({ ...args, status: { inputStale: true, armed: true } }).length, 2);
    assert.equal(banners({ ...args, status: { inputStale: false, armed: true } }).length, 0, 'a resolved stale alert leaves the banner');
  });
});

describe('alerts', () => {
  test('alerts are de-duplicated by id and kept in time order', () => {
    const s = new AlertStore(3);
    const a = (id, t, code = 'x') => ({ id, t_mono_ns: t, code, severity: 'info', message: '' });
    assert.ok(s.add(a(1, 10)));
    assert.ok(!s.add(a(1, 10)));
    s.add(a(3, 30));
    s.add(a(2, 20));
    assert.deepEqual(s.newestFirst().map((x) => x.id), [3, 2, 1]);
    s.add(a(4, 40));
    assert.deepEqual(s.newestFirst().map((x) => x.id), [4, 3, 2]);
  });
  test('leak and stale alerts are prominent', () => {
    assert.ok(isProminent({ code: 'leak', severity: 'warning' }));
    assert.ok(isProminent({ code: 'input_stale', severity: 'warning' }));
    assert.ok(!isProminent({ code: 'mode', severity: 'info' }));
    assert.deepEqual(alertsFromResponse({ alerts: [1] }), [1]);
    assert.deepEqual(alertsFromResponse([2]), [2]);
  });
});

describe('position plot', () => {
  test('the track is decimated by distance and restarts when the clock goes back', () => {
    const h = new TrackHistory({ minStepM: 0.1 });
    h.add(0, 0, 0, 1);
    h.add(0.05, 0.01, 0, 1);
    h.add(0.1, 0.2, 0, 1);
    assert.equal(h.points.length, 2);
    h.add(0.2, 0.2, 0, 1, false);
    assert.equal(h.points.length, 2, 'invalid positions are not plotted');
    h.add(-5, 0, 0, 1);
    assert.equal(h.points.length, 1);
  });
  test('the view holds every point at equal scale', () => {
    const v = fitView({ minX: -10, maxX: 10, minY: 0, maxY: 2 }, 400, 300);
    assert.ok(20 * v.scale <= 300);
    assert.equal(v.cx, 0);
    assert.equal(v.cy, 1);
    assert.equal(niceStep(10), 2);
    assert.equal(niceStep(3), 0.5);
  });
});

describe('readouts', () => {
  test('telemetry becomes plain numbers for the id\'d elements', () => {
    const r = readouts({
      depth_m: 2.345,
      heading_deg: 359.96,
      pose: { x: 1.234, y: -0.5, z: 2.3, roll: 0.1, pitch: -0.05, yaw: 0 },
      position_valid: true,
    });
    assert.equal(r.depth, '2.35');
    assert.equal(r.heading, '0.0');
    assert.equal(r['pos-x'], '1.23');
    assert.equal(r['pos-y'], '-0.50');
    assert.equal(r.roll, '5.7');
    assert.equal(r.pitch, '-2.9');
    assert.equal(readouts({ position_valid: false, pose: { x: 1 } })['pos-x'], '\u2014');
  });
});

describe('thruster panel', () => {
  test('a row shows thrust %, PWM, current, saturation and the disabled state', () => {
    const r = thrusterRow({ output_pct: -37.4, pwm_us: 1388.2, current_a: 3.04, saturated: true, enabled: true, thrust_n: -9, command_n: -9.5 });
    assert.equal(r.pctText, '-37%');
    assert.equal(r.pwmText, '1388 \u00b5s');
    assert.equal(r.currentText, '3.0 A');
    assert.equal(r.saturated, true);
    const off = thrusterRow({ output_pct: 0, pwm_us: 1500, current_a: 0, saturated: false, enabled: false });
    assert.equal(off.enabled, false);
    assert.equal(off.pctText, 'off');
    assert.equal(thrusterRow({ output_pct: -0.3 }).pctText, '0%');
    assert.equal(thrusterRow({ output_pct: 250 }).pct, 100);
  });
  test('capacity is shown as % of nominal with a level', () => {
    const cells = capacityCells({ capacity_pct: [100, 71.2, 100, 40, 100, 99.9] });
    assert.deepEqual(cells.map((c) => c.text), ['100%', '71%', '100%', '40%', '100%', '100%']);
    assert.deepEqual(cells.map((c) => c.level), ['ok', 'warn', 'ok', 'bad', 'ok', 'ok']);
    assert.equal(capacityCells(undefined)[0].text, '\u2014');
  });
  test('demand vs achieved marks an axis that falls short by more than 5 % of capacity', () => {
    const rows = wrenchRows({ demand: [50, 0, 0, 0, 0, 3], achieved: [40, 0, 0, 0, 0, 3], capacity: [90, 90, 110, 36, 23, 24] });
    assert.equal(rows[0].demand, '50.0');
    assert.equal(rows[0].short, true);
    assert.equal(rows[5].short, false);
    assert.equal(rows[3].unit, 'N m');
  });
  test('the mode selector says what the mode holds', () => {
    assert.equal(setpointLabel({ mode: 'depth_hold', setpoints: { depth_held: true, depth_m: 2.345, heading_held: true, heading_deg: 370 } }), 'depth 2.35 m \u00b7 hdg 10.0\u00b0');
    assert.equal(setpointLabel({ mode: 'stabilize', setpoints: { heading_held: false } }), 'hdg: turning');
    assert.equal(
      setpointLabel({ mode: 'station_keep', setpoints: { position_held: true, north_m: 1.234, east_m: -0.5, nav_sigma_m: 0.031, depth_held: true, depth_m: 3, heading_held: true, heading_deg: 90, weathervane: true } }),
      'pos N 1.23 E -0.50 m \u00b10.03 \u00b7 depth 3.00 m \u00b7 hdg 90.0\u00b0 \u00b7 weathervane: bow into the current',
    );
    assert.equal(setpointLabel({ mode: 'station_keep', setpoints: { position_held: false, heading_held: false } }), 'pos: no estimate \u00b7 depth: moving \u00b7 hdg: turning');
    assert.equal(setpointLabel({ mode: 'incremental_thrust', wrench: { incremental_held: [20, 0, -3.25, 0, 0, 0], blending: true } }), 'holding X 20.0 Z -3.3 \u00b7 blending');
    assert.equal(setpointLabel({ mode: 'incremental_thrust', wrench: { incremental_held: [0, 0, 0, 0, 0, 0] } }), 'holding nothing');
  });
});

describe('parameter page', () => {
  const p = { name: 'control.dead_zone', unit: 'fraction', min: 0, max: 0.5, default: 0.08, value: 0.08 };
  test('what the pilot types is checked against the range before it is sent', () => {
    assert.equal(valueError(p, '0.2'), null);
    assert.equal(valueError(p, ' '), 'enter a number');
    assert.equal(valueError(p, 'abc'), '"abc" is not a number');
    assert.equal(valueError(p, '0.9'), 'allowed 0 to 0.5 fraction');
    assert.equal(valueError({ ...p, unit: '-' }, '2'), 'allowed 0 to 0.5');
  });
  test('groups, steps and values', () => {
    assert.equal(groupOf('pid.depth_kp'), 'pid');
    assert.equal(stepFor({ min: 0, max: 1000 }), '1');
    assert.equal(stepFor({ min: 0, max: 0.5 }), '0.001');
    assert.equal(valueText(0.1 + 0.2), '0.3');
    assert.equal(valueText(NaN), '\u2014');
  });
});

describe('hand-over', () => {
  test('who asked, and how long a request still waits by the server clock', () => {
    assert.equal(askedLabel([]), '');
    assert.equal(askedLabel(undefined), '');
    assert.equal(askedLabel([{ name: 'olga' }]), 'olga asks to pilot');
    assert.equal(askedLabel([{ name: 'a' }, { name: 'b' }]), 'a, b ask to pilot');
    assert.equal(askedLabel(['a', 'b', 'c', 'd', 'e'].map((name) => ({ name }))), 'a, b, c +2 ask to pilot');
    assert.equal(secondsLeft({ expires_utc_us: 30e6 }, 1e6), 29);
    assert.equal(secondsLeft({ expires_utc_us: 30e6 }, 29.2e6), 1, 'a part second counts as one');
    assert.equal(secondsLeft({ expires_utc_us: 30e6 }, 31e6), 0);
    // The vehicle's clock from its telemetry, not the browser's (which may be off by hours).
    const client = { telemetry: { t_utc_us: 5e6 }, lastTelemetryRxMs: 1000 };
    assert.equal(serverNowUs(client, 1500), 5.5e6);
    const before = Date.now() * 1000;
    const none = serverNowUs({ telemetry: null, lastTelemetryRxMs: null }, 0);
    assert.ok(none >= before && none <= Date.now() * 1000, 'no telemetry yet: the browser clock');
  });
});
