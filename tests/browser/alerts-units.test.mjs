// The console's alert model without a browser: what is in force after raised, repeated,
// acknowledged and cleared messages, and the banner titles.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import { ActiveAlerts } from '../../web/js/active-alerts.js';
import { alertTitle } from '../../web/js/alert-banner.js';

const leak = { type: 'alert', id: 7, code: 'leak', severity: 'critical', message: 'surface now', active: true,
  requires_ack: true, t_utc_us: 100 };

describe('ActiveAlerts', () => {
  test('a raised critical alert sounds until the pilot acknowledges it', () => {
    const a = new ActiveAlerts();
    assert.equal(a.apply(leak), true);
    assert.equal(a.alarm(), true);
    assert.equal(a.apply({ ...leak, repeat: 1 }), false, 'a repeat changes nothing in force');
    assert.equal(a.apply({ type: 'alert_ack', alert_id: 6, code: 'leak', by: 'x' }), false, 'another id');
    assert.equal(a.apply({ type: 'alert_ack', alert_id: 7, code: 'leak', by: 'skipper' }), true);
    assert.equal(a.alarm(), false);
    assert.equal(a.list()[0].acknowledged_by, 'skipper');
    assert.equal(a.apply({ type: 'alert', id: 9, code: 'leak', severity: 'info', active: false }), true);
    assert.equal(a.has('leak'), false);
  });

  test('events and info notices are not in force; the list is by severity, then newest', () => {
    const a = new ActiveAlerts();
    assert.equal(a.apply({ type: 'alert', id: 1, code: 'pilot_lost', severity: 'critical', message: '' }), false);
    assert.equal(a.apply({ type: 'alert', id: 2, code: 'fault_injected', severity: 'info', active: true }), false);
    a.apply({ type: 'alert', id: 3, code: 'dvl_lost', severity: 'warning', active: true, t_utc_us: 5 });
    a.apply({ type: 'alert', id: 4, code: 'low_voltage', severity: 'warning', active: true, t_utc_us: 9 });
    a.apply(leak);
    assert.deepEqual(a.list().map((x) => x.code), ['leak', 'low_voltage', 'dvl_lost']);
    assert.deepEqual(a.of('warning').map((x) => x.id), [4, 3]);
  });

  test('the server list replaces everything on a reconnect', () => {
    const a = new ActiveAlerts();
    a.apply(leak);
    a.load([{ id: 11, code: 'hull_temperature', severity: 'warning', active: true }]);
    assert.equal(a.has('leak'), false);
    assert.equal(a.has('hull_temperature'), true);
  });
});

test('banner titles', () => {
  assert.equal(alertTitle('leak'), 'LEAK');
  assert.equal(alertTitle('thruster_3'), 'Thruster T4');
  assert.equal(alertTitle('camera_stalled'), 'camera stalled');
});
