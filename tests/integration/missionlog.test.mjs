// The mission log on the real scorpiond: a dive opens a folder on arming with telemetry.csv and
// events.csv (commands with who sent them, arming and modes, alerts and their acknowledgement,
// the pilot), closes after the disarm, is listed, downloaded and deleted over REST (the active
// one refused), and survives kill -9 whole up to the last second.
//   SCORPIOND=... node --test tests/integration/missionlog.test.mjs
import assert from 'node:assert/strict';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import { Client, armedPilot, openapiValidators, rest, schemaValidators, sleep, startServer, waitFor } from './lib/scorpiond.mjs';

const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-missionlog-'));
after(() => rmSync(dir, { recursive: true, force: true }));
const api = openapiValidators();

// A CSV (ours: fields quoted only when they hold a comma, a quote or a line break) to objects.
function parseCsv(text) {
  const rows = [];
  let row = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') {
        field += '"';
        i++;
      } else if (c === '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c === '"') {
      quoted = true;
    } else if (c === ',') {
      row.push(field);
      field = '';
    } else if (c === '\n') {
      row.push(field);
      rows.push(row);
      row = [];
      field = '';
    } else {
      field += c;
    }
  }
  assert.equal(field + row.join(''), '', 'the file ends with a whole row');
  const [head, ...body] = rows;
  for (const r of body) assert.equal(r.length, head.length, `a row of ${head.length} fields: ${r.join(',')}`);
  return body.map((r) => Object.fromEntries(head.map((h, k) => [h, r[k]])));
}

function config(name, extra = {}) {
  const file = path.join(dir, `${name}.json`);
  const logs = path.join(dir, `${name}-logs`);
  writeFileSync(file, JSON.stringify({
    mission_log: { dir: logs, telemetry_hz: 20, end_after_disarm_s: 0.5, ...extra },
    alerts: { repeat_s: 1 },
  }));
  return { file, logs };
}

test('a dive: a folder on arming, telemetry and events, closed after the disarm, listed, downloaded, deleted', { timeout: 120_000 }, async () => {
  const { file, logs } = config('dive');
  const srv = await startServer(['--config', file]);
  const validators = schemaValidators();
  const server = { client: async () => { const c = new Client(srv.url, validators); await c.open(); return c; } };
  try {
    let list = await rest(srv.url, 'GET', '/logs');
    assert.equal(list.status, 200);
    assert.ok(api.MissionLogs(list.json), JSON.stringify(api.MissionLogs.errors));
    assert.equal(list.json.active, null, 'nothing logged before the first arming');
    assert.deepEqual(list.json.logs, []);

    const { pilot, push } = await armedPilot(server, 'logger', 'depth_hold');
    list = await rest(srv.url, 'GET', '/logs');
    const dive = list.json.active;
    assert.match(dive, /^dive-\d{8}-\d{6}$/);
    assert.equal((await rest(srv.url, 'DELETE', `/logs/${dive}`)).status, 409, 'the dive being written is not deleted');
    push.axes = [0, 0, 0, -0.5];  // forward
    await sleep(1500);
    push.axes = [0, 0, 0, 0];
    // A leak, acknowledged by the pilot.
    assert.equal((await rest(srv.url, 'PUT', '/sim/faults/leak')).status, 200);
    const leak = await pilot.next((m) => m.type === 'alert' && m.code === 'leak' && m.active, 15000);
    pilot.send({ type: 'ack_alert', id: 5, alert_id: leak.id });
    await pilot.next((m) => m.type === 'alert_ack', 5000);
    assert.equal((await rest(srv.url, 'DELETE', '/sim/faults/leak')).status, 200);
    pilot.send({ type: 'disarm', id: 3 });
    await pilot.next((m) => m.type === 'ack' && m.id === 3);
    await waitFor(async () => ({ ok: (await rest(srv.url, 'GET', '/logs')).json.active === null }), 5000,
      'the dive closed 0.5 s after the disarm');
    push.stop();
    pilot.ws.close();

    list = await rest(srv.url, 'GET', '/logs');
    assert.ok(api.MissionLogs(list.json), JSON.stringify(api.MissionLogs.errors));
    assert.equal(list.json.logs.length, 1);
    const entry = list.json.logs[0];
    assert.equal(entry.name, dive);
    assert.equal(entry.active, false);
    assert.deepEqual(entry.files.map((f) => f.name), ['events.csv', 'telemetry.csv']);

    const get = async (f) => {
      const res = await fetch(srv.url + entry.files.find((x) => x.name === f).url);
      assert.equal(res.status, 200);
      assert.match(res.headers.get('content-type'), /^text\/csv/);
      return parseCsv(await res.text());
    };
    const tel = await get('telemetry.csv');
    const span = (Number(tel.at(-1).t_mono_ns) - Number(tel[0].t_mono_ns)) / 1e9;
    assert.ok(span > 2, `telemetry over the dive (${span} s)`);
    assert.ok(Math.abs(tel.length / span - 20) < 4, `20 rows a second: ${tel.length} in ${span.toFixed(2)} s`);
    for (let i = 1; i < tel.length; i++) {
      assert.ok(Number(tel[i].t_mono_ns) > Number(tel[i - 1].t_mono_ns), 'monotonic times rise');
      assert.ok(Number(tel[i].t_utc_us) >= Number(tel[i - 1].t_utc_us), 'UTC times rise');
    }
    assert.ok(tel.some((r) => r.armed === '1' && r.mode === 'depth_hold' && r.depth_setpoint_m !== ''), 'armed in depth hold, its setpoint');
    assert.ok(tel.some((r) => Number(r.u_mps) > 0.1), 'the surge forward');
    assert.ok(tel.some((r) => r.leak === '1'), 'the leak');
    assert.ok('t8_pwm_us' in tel[0] && !('t9_pwm_us' in tel[0]), 'eight thrusters');
    assert.ok(tel.some((r) => Number(r.t1_pwm_us) !== 1500), 'the thrusters driven');

    const ev = await get('events.csv');
    const kinds = ev.map((e) => `${e.kind}:${e.code}:${e.detail}`);
    assert.equal(ev[0].kind, 'log');
    assert.equal(ev.at(-1).code, 'closed');
    const cmd = (words) => ev.find((e) => e.kind === 'command' && e.code === words);
    assert.equal(cmd('arm')?.who, 'logger', `the arm, by the pilot: ${kinds}`);
    assert.equal(cmd('set_mode depth_hold')?.detail, 'ok');
    assert.equal(cmd('disarm')?.who, 'logger');
    assert.ok(ev.some((e) => e.kind === 'state' && e.detail === 'armed'), kinds.join(' '));
    assert.ok(ev.some((e) => e.kind === 'state' && e.code === 'depth_hold'), kinds.join(' '));
    const raised = ev.find((e) => e.kind === 'alert' && e.code === 'leak' && e.detail === 'active');
    assert.equal(raised?.severity, 'critical');
    assert.match(raised.message, /leak/i);
    const ack = ev.find((e) => e.kind === 'alert_ack');
    assert.equal(ack?.who, 'logger');
    assert.equal(ack.detail, `id ${leak.id}`);
    assert.equal(cmd('set_fault leak')?.who, 'logger', 'the instructor\'s fault, while logger piloted');

    // Bad paths: named, nothing outside the folder.
    const bad = await rest(srv.url, 'GET', `/logs/${dive}/..%2F..%2Fetc%2Fpasswd`);
    assert.equal(bad.status, 404);
    assert.equal((await rest(srv.url, 'GET', `/logs/${dive}/nope.csv`)).json.error.field, 'file');
    assert.equal((await rest(srv.url, 'DELETE', '/logs/dive-nope')).status, 404);
    assert.equal((await rest(srv.url, 'POST', '/logs')).status, 405);
    const del = await rest(srv.url, 'DELETE', `/logs/${dive}`);
    assert.equal(del.status, 200);
    assert.deepEqual(del.json, { deleted: dive });
    assert.deepEqual(readdirSync(logs), []);
  } finally {
    await srv.stop();
  }
});

test('kill -9 in the middle of a dive: the log parses and is whole up to the last second', { timeout: 60_000 }, async () => {
  const { file, logs } = config('killed', { start: 'always' });
  const srv = await startServer(['--config', file]);
  const [dive] = await waitFor(async () => {
    const d = readdirSync(logs);
    return { ok: d.length === 1, value: d };
  }, 5000, 'the log opened at start-up (start always)').then((r) => r.value);
  await sleep(3000);
  const killedAt = Date.now();
  srv.proc.kill('SIGKILL');
  await new Promise((r) => srv.proc.once('exit', r));
  const tel = parseCsv(readFileSync(path.join(logs, dive, 'telemetry.csv'), 'utf8'));
  const last = Number(tel.at(-1).t_utc_us) / 1000;
  assert.ok(killedAt - last < 1500, `rows up to ${killedAt - last} ms before the kill (fsynced every second)`);
  assert.ok(tel.length >= 30, `${tel.length} rows in 3 s`);
  const ev = parseCsv(readFileSync(path.join(logs, dive, 'events.csv'), 'utf8'));
  assert.equal(ev[0].code, 'opened');
});
