// docs/scripting.md's dive, run as written: the shell blocks of its section "The dive" go to
// bash against the real scorpiond (auth on, the account made with `scorpion user add` as the
// page says), so the walk-through a user copies keeps working. Then the server is asked what
// the script did: the recording on disk, the lease released, the token revoked.
//   SCORPIOND=... SCORPION_CLI=... node --test tests/integration/scripting.test.mjs
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import { repoRoot, rest, startServer } from './lib/scorpiond.mjs';

const dir = mkdtempSync(path.join(tmpdir(), 'scorpion-scripting-'));
after(() => rmSync(dir, { recursive: true, force: true }));

// The fenced sh blocks of one section of a Markdown page, in order.
function shellBlocks(file, section) {
  const text = readFileSync(file, 'utf8');
  const start = text.indexOf(`\n## ${section}\n`);
  assert.ok(start >= 0, `${file} has a section "${section}"`);
  const end = text.indexOf('\n## ', start + 1);
  const part = text.slice(start, end < 0 ? undefined : end);
  return [...part.matchAll(/```sh\n([\s\S]*?)```/g)].map((m) => m[1]);
}

function run(cmd, args, opts) {
  return new Promise((resolve) => {
    const p = spawn(cmd, args, opts);
    let out = '';
    let err = '';
    p.stdout.on('data', (d) => (out += d));
    p.stderr.on('data', (d) => (err += d));
    p.on('close', (code) => resolve({ code, out, err }));
  });
}

test("docs/scripting.md's dive runs as written against the vehicle", { timeout: 170_000 }, async () => {
  const doc = path.join(repoRoot, 'docs', 'scripting.md');
  // Its one-time set-up, with this test's configuration.
  const cfg = path.join(dir, 'config.json');
  const recordings = path.join(dir, 'recordings');
  writeFileSync(cfg, JSON.stringify({
    auth: { required: true, accounts_file: path.join(dir, 'accounts.json') },
    recording: { dir: recordings },
  }));
  const setup = shellBlocks(doc, 'Before the first dive: an account for the script');
  assert.equal(setup.length, 1);
  const add = setup[0].match(/echo '([^']+)' \| scorpion (user add .*)/);
  assert.ok(add, 'the set-up adds the account with the scorpion tool');
  const made = spawnSync(process.env.SCORPION_CLI, [...add[2].trim().split(/\s+/), '--config', cfg], { input: `${add[1]}\n` });
  assert.equal(made.status, 0, made.stderr.toString());

  const server = await startServer(['--config', cfg], { auth: true });
  try {
    const blocks = shellBlocks(doc, 'The dive');
    assert.ok(blocks.length >= 4, 'the dive is several steps');
    const script = path.join(dir, 'dive.sh');
    writeFileSync(script, blocks.join('\n'));
    const r = await run('bash', [script], { cwd: dir, env: { ...process.env, S: server.url.replace(/\/$/, '') } });
    assert.equal(r.code, 0, `the dive script failed:\n${r.err}\n${r.out}`);
    const lines = r.out.trim().split('\n').map((l) => JSON.parse(l));
    const find = (pred, what) => {
      const x = lines.find(pred);
      assert.ok(x !== undefined, `${what} in the script's output:\n${r.out}`);
      return x;
    };
    find((l) => typeof l.token === 'string' && l.lease_timeout_s > 0, 'the lease');
    find((l) => l.armed === true && l.mode === 'depth_hold', 'armed in depth hold');
    const moved = find((l) => typeof l.velocity === 'number', 'the state after moving');
    assert.ok(moved.velocity > 0.05, `surging forward after 3 s of -0.4 on axes[3]: u = ${moved.velocity} m/s`);
    const det = find((l) => Array.isArray(l.objects), 'the detections');
    assert.ok(det.seq > 0);
    const listed = find((l) => Array.isArray(l) && l.some((n) => /^front-.*\.mkv$/.test(n)), 'the recording listed');
    const mkv = listed.find((n) => n.endsWith('.mkv'));
    const jpeg = readFileSync(path.join(dir, 'front.jpg'));
    assert.equal(jpeg.readUInt16BE(0), 0xffd8, 'the snapshot is a JPEG');
    find((l) => l.released === true, 'the lease released');
    find((l) => l.logged_out === true, 'the token revoked');

    // What the vehicle says about it.
    const rec = readFileSync(path.join(recordings, mkv));
    assert.ok(rec.length > 10_000, `${mkv} holds video (${rec.length} bytes)`);
    const login = await rest(server.url, 'POST', '/login', { body: { name: 'diver', password: add[1] } });
    assert.equal(login.status, 200);
    const pilot = await rest(server.url, 'GET', '/pilot', { token: login.json.token });
    assert.equal(pilot.status, 200);
    assert.ok(!pilot.json.pilot, `nobody pilots after the script released the lease: ${JSON.stringify(pilot.json)}`);
    const state = await rest(server.url, 'GET', '/state', { token: login.json.token });
    assert.equal(state.json.armed, false, 'disarmed');
  } finally {
    await server.stop();
  }
});
