// Bad input never crashes the server or drops the connection: each gets a clear error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { serverForFile } from './lib/file-server.mjs';
import { Client } from './lib/scorpiond.mjs';

const server = serverForFile();

test('malformed JSON, wrong types and unknown types are answered; the socket stays up', async () => {
  const c = new Client(server.url, server.validators);
  await c.open();
  const cases = [
    ['{"type": "hello", ', 'bad_json', ''],
    ['[1,2,3]', 'bad_type', ''],
    [{ type: 'warp_drive' }, 'unknown_type', 'type'],
    [{ type: 42 }, 'bad_type', 'type'],
    [{ type: 'hello', protocol: '1.0', role: 'captain' }, 'out_of_range', 'role'],
    [{ type: 'hello', protocol: '7.0', role: 'pilot' }, 'protocol_mismatch', 'protocol'],
    [{ type: 'hello', protocol: '1.0' }, 'missing_field', 'role'],
    [{ type: 'arm', id: 5 }, 'missing_field', 'type'], // before hello
  ];
  for (const [msg, code, field] of cases) {
    const at = c.mark();
    c.send(msg);
    const e = await c.next((m) => m.type === 'error', 2000, { fromIndex: at });
    assert.equal(e.code, code, `for ${JSON.stringify(msg)}: ${e.message}`);
    assert.equal(e.field, field);
    assert.ok(e.message.length > 10);
  }
  assert.equal((await c.hello('pilot', 'tester')).role, 'pilot');
  const inputCases = [
    [{ type: 'input', seq: 'one', axes: [] }, 'bad_type', 'seq'],
    [{ type: 'input', seq: 1 }, 'missing_field', 'axes'],
    [{ type: 'input', seq: 1, axes: [0, 0, 2] }, 'out_of_range', 'axes[2]'],
    [{ type: 'input', seq: 1, axes: [0, null] }, 'bad_type', 'axes[1]'],
    [{ type: 'input', seq: 1, axes: new Array(40).fill(0) }, 'out_of_range', 'axes'],
    [{ type: 'input', seq: 1, axes: [0], buttons: ['x'] }, 'bad_type', 'buttons[0]'],
    [{ type: 'set_mode', mode: 'ludicrous', id: 9 }, 'unknown_mode', 'mode'],
    [{ type: 'set_mode', id: 10 }, 'missing_field', 'mode'],
  ];
  for (const [msg, code, field] of inputCases) {
    const at = c.mark();
    c.send(msg);
    const e = await c.next((m) => m.type === 'error', 2000, { fromIndex: at });
    assert.equal(e.code, code, `for ${JSON.stringify(msg)}: ${e.message}`);
    assert.equal(e.field, field);
    if (msg.id) assert.equal(e.id, msg.id);
  }
  c.ws.send(Buffer.from([1, 2, 3]), { binary: true });
  await c.next((m) => m.type === 'error' && /binary/.test(m.message));
  // Still connected and still served.
  c.send({ type: 'set_mode', mode: 'manual', id: 99 });
  assert.equal((await c.next((m) => m.type === 'ack' && m.id === 99)).command, 'set_mode');
  await c.next((m) => m.type === 'telemetry', 2000, { fromIndex: c.mark() });
  assert.deepEqual(c.schemaErrors, []);
  await c.close();
});

test('an oversized message gets an error naming the limit and the socket stays open', async () => {
  const c = new Client(server.url, server.validators);
  await c.open();
  const at = c.mark();
  c.send('{"type":"hello","name":"' + 'x'.repeat(100 * 1024) + '"}');
  const e = await c.next((m) => m.type === 'error', 3000, { fromIndex: at });
  assert.equal(e.code, 'too_large');
  assert.match(e.message, /limit is 65536 bytes/);
  assert.equal((await c.hello('observer', 'still-here')).role, 'observer', 'the socket stays open');
  await c.close();
});

test('an absurd frame (over 1 MiB) closes only that connection; the server goes on', async () => {
  const c = new Client(server.url, server.validators);
  await c.open();
  c.send('{"type":"hello","name":"' + 'x'.repeat(1100 * 1024) + '"}');
  const { code } = await c.closed;
  // 1009 when the close frame is read; 1006 when the server's close meets the rest of the frame
  // still in flight and the kernel resets the connection before the client reads the close.
  assert.ok(code === 1009 || code === 1006, `closed with ${code}`);
  const d = new Client(server.url, server.validators);
  await d.open();
  assert.equal((await d.hello('observer', 'after')).role, 'observer');
  await d.close();
});
