// Starts the real scorpiond on a free port and talks to it as clients do.
import { spawn } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import WebSocket from 'ws';
import Ajv from 'ajv';
import { authArgs } from './auth-defaults.mjs';

export { authArgs };

const here = path.dirname(fileURLToPath(import.meta.url));
export const repoRoot = path.resolve(here, '../../..');

export function binaryPath() {
  const bin = process.env.SCORPIOND;
  if (!bin) throw new Error('set SCORPIOND to the scorpiond binary (ctest does this)');
  return bin;
}

// Resolves with {url, port, proc, output(), stop()} once the server printed its URL.
// Authentication is off unless {auth: true} (see auth-defaults.mjs).
export function startServer(args = [], { timeoutMs = 15000, auth = false } = {}) {
  return new Promise((resolve, reject) => {
    const proc = spawn(binaryPath(), ['--port', '0', ...authArgs({ auth }), ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => {
      proc.kill('SIGKILL');
      reject(new Error(`scorpiond printed no URL within ${timeoutMs} ms; output:\n${out}`));
    }, timeoutMs);
    const onData = (d) => {
      out += d.toString();
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m && !proc.started) {
        proc.started = true;
        clearTimeout(timer);
        const port = Number(m[1]);
        resolve({
          url: `http://127.0.0.1:${port}`,
          port,
          proc,
          output: () => out,
          stop: () => stopServer(proc),
          // SIGTERM and expect exit 0; a failure shows what the server printed (a sanitizer
          // report, say), since the exit code alone tells nothing.
          stopCleanly: async () => {
            const code = await stopServer(proc);
            if (code !== 0) throw new Error(`scorpiond exited with ${code} on SIGTERM; its output ends:\n${out.slice(-6000)}`);
          },
        });
      }
    };
    proc.stdout.on('data', onData);
    proc.stderr.on('data', onData);
    proc.on('exit', (code) => {
      if (!proc.started) {
        clearTimeout(timer);
        reject(new Error(`scorpiond exited with ${code} before printing its URL:\n${out}`));
      }
    });
  });
}

// SIGTERM, then resolves with the exit code (SIGKILL after 10 s).
export function stopServer(proc) {
  return new Promise((resolve) => {
    if (proc.exitCode !== null) return resolve(proc.exitCode);
    const t = setTimeout(() => proc.kill('SIGKILL'), 10000);
    proc.once('exit', (code, signal) => {
      clearTimeout(t);
      resolve(code ?? signal);
    });
    proc.kill('SIGTERM');
  });
}

// Runs scorpiond to completion with the given arguments (for start-up errors).
export function runToExit(args, timeoutMs = 10000) {
  return new Promise((resolve) => {
    const proc = spawn(binaryPath(), args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    proc.stdout.on('data', (d) => (out += d));
    proc.stderr.on('data', (d) => (out += d));
    const t = setTimeout(() => proc.kill('SIGKILL'), timeoutMs);
    proc.on('exit', (code) => {
      clearTimeout(t);
      resolve({ code, out });
    });
  });
}

// JSON Schema validators for every WebSocket message, from proto/schemas.
export function schemaValidators() {
  const ajv = new Ajv({ allErrors: true, strict: false });
  const dir = path.join(repoRoot, 'proto', 'schemas');
  const byType = {};
  for (const f of readdirSync(dir)) {
    if (!f.endsWith('.json')) continue;
    const schema = JSON.parse(readFileSync(path.join(dir, f), 'utf8'));
    byType[f.replace(/\.json$/, '')] = ajv.compile(schema);
  }
  return byType;
}

// A WebSocket client that records every message and checks each against its schema.
export class Client {
  // token: a login's session token, sent as /ws?token= (auth on).
  constructor(url, validators, token = '') {
    this.validators = validators;
    this.messages = [];
    this.schemaErrors = [];
    this.waiters = [];
    this.ws = new WebSocket(url.replace('http', 'ws') + '/ws' + (token ? `?token=${token}` : ''));
    this.closed = new Promise((r) => this.ws.once('close', (code, reason) => r({ code, reason: reason.toString() })));
    this.ws.on('message', (data) => {
      const msg = JSON.parse(data.toString());
      msg._rx = Date.now();
      const v = validators[msg.type];
      if (!v) this.schemaErrors.push(`no schema for message type ${msg.type}`);
      else if (!v(stripRx(msg))) this.schemaErrors.push(`${msg.type}: ${JSON.stringify(v.errors)}`);
      this.messages.push(msg);
      this.waiters = this.waiters.filter((w) => !w(msg));
    });
  }
  open() {
    return new Promise((resolve, reject) => {
      this.ws.once('open', resolve);
      this.ws.once('error', reject);
    });
  }
  send(obj) {
    this.ws.send(typeof obj === 'string' ? obj : JSON.stringify(obj));
  }
  // Resolves with the first message (already received or future) that matches pred.
  next(pred, timeoutMs = 5000, { fromIndex = 0 } = {}) {
    const found = this.messages.slice(fromIndex).find(pred);
    if (found) return Promise.resolve(found);
    return new Promise((resolve, reject) => {
      const t = setTimeout(() => reject(new Error(`no matching message within ${timeoutMs} ms; last: ${JSON.stringify(this.messages.slice(-3))}`)), timeoutMs);
      this.waiters.push((m) => {
        if (!pred(m)) return false;
        clearTimeout(t);
        resolve(m);
        return true;
      });
    });
  }
  mark() {
    return this.messages.length;
  }
  async hello(role, name) {
    const at = this.mark();
    this.send({ type: 'hello', protocol: '1.0', role, name });
    return this.next((m) => m.type === 'welcome', 5000, { fromIndex: at });
  }
  close() {
    this.ws.close();
    return this.closed;
  }
}

function stripRx(msg) {
  const { _rx, ...rest } = msg;
  return rest;
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Polls fn (async, returns {ok, ...}) until ok or ms pass; the error shows the last answer.
export async function waitFor(fn, ms, what, stepMs = 50) {
  const end = Date.now() + ms;
  let last;
  while (Date.now() < end) {
    last = await fn();
    if (last.ok) return last;
    await sleep(stepMs);
  }
  throw new Error(`${what} within ${ms} ms; last: ${JSON.stringify(last)}`);
}

// Sends the same input snapshot at `hz` until stopped; returns {stop()}.
export function pushInput(client, axes, hz = 50, startSeq = 1) {
  let seq = startSeq;
  const send = () => client.send({ type: 'input', seq: seq++, t_client_ms: Date.now(), axes, buttons: new Array(17).fill(0) });
  send();
  const timer = setInterval(send, 1000 / hz);
  // A test that fails before its stop() must not keep the file running until ctest's timeout.
  timer.unref();
  return {
    stop: () => clearInterval(timer),
    get seq() {
      return seq;
    },
    set axes(a) {
      axes = a;
    },
  };
}

// A pilot (a tracked client of `server`, see file-server.mjs) with its input streaming at
// rest, armed (command id 1), and in `mode` when one is given (command id 2). The previous
// test's pilot may still be leaving the seat: it asks again until the seat is its own.
export async function armedPilot(server, name, mode = null) {
  const pilot = await server.client();
  await waitFor(async () => ({ ok: (await pilot.hello('pilot', name)).role === 'pilot' }), 5000,
    `the pilot's seat for ${name}`, 100);
  const push = pushInput(pilot, [0, 0, 0, 0]);
  await sleep(100);
  pilot.send({ type: 'arm', id: 1 });
  await pilot.next((m) => m.type === 'ack' && m.id === 1);
  if (mode !== null) {
    pilot.send({ type: 'set_mode', id: 2, mode });
    await pilot.next((m) => m.type === 'ack' && m.id === 2);
  }
  return { pilot, push };
}

// A REST call: {status, json, headers}.
export async function rest(url, method, p, { body, token, raw } = {}) {
  const headers = {};
  if (token) headers.authorization = `Bearer ${token}`;
  if (body !== undefined) headers['content-type'] = 'application/json';
  const res = await fetch(url + '/api/v1' + p, {
    method,
    headers,
    body: raw ?? (body === undefined ? undefined : JSON.stringify(body)),
  });
  const text = await res.text();
  return { status: res.status, json: text ? JSON.parse(text) : null, headers: res.headers };
}

// Validators for the REST bodies: one per OpenAPI component schema (proto/openapi.json).
export function openapiValidators() {
  const ajv = new Ajv({ allErrors: true, strict: false });
  const doc = JSON.parse(readFileSync(path.join(repoRoot, 'proto', 'openapi.json'), 'utf8'));
  ajv.addSchema({ $id: 'openapi', components: doc.components });
  const out = {};
  for (const name of Object.keys(doc.components.schemas)) {
    out[name] = ajv.compile({ $ref: `openapi#/components/schemas/${name}` });
  }
  return out;
}

// Takes a REST lease and keeps it alive with centred input until stop().
export async function restLease(url, name) {
  const r = await rest(url, 'POST', '/pilot', { body: { name } });
  if (r.status !== 200) throw new Error(`POST /pilot answered ${r.status}: ${JSON.stringify(r.json)}`);
  const token = r.json.token;
  let seq = 1;
  const timer = setInterval(() => {
    rest(url, 'POST', '/input', { token, body: { seq: seq++, axes: [0, 0, 0, 0] } }).catch(() => {});
  }, 100);
  return {
    token,
    stop: async () => {
      clearInterval(timer);
      await rest(url, 'DELETE', '/pilot', { token });
    },
  };
}
