// The WebRTC transport's DOM-free rules (web/js/webrtc.js), in node.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { chooseTransport, detectionsForRtp, rtpDistance } from '../../web/js/webrtc.js';

test('auto and webrtc try WebRTC when the browser has it; mjpeg never does', () => {
  assert.equal(chooseTransport('auto', true), 'webrtc');
  assert.equal(chooseTransport('webrtc', true), 'webrtc');
  assert.equal(chooseTransport('mjpeg', true), 'mjpeg');
  assert.equal(chooseTransport('webrtc', false), 'mjpeg');
  assert.equal(chooseTransport('bogus', true), 'webrtc'); // unknown preference = auto
});

test('RTP distance wraps at 2^32', () => {
  assert.equal(rtpDistance(10, 4), 6);
  assert.equal(rtpDistance(4, 10), 6);
  assert.equal(rtpDistance(2 ** 32 - 3, 2), 5);
});

test('detections are matched to a frame by rtp_ts within one tick, never to a neighbour', () => {
  // 15 fps on the 90 kHz clock: frames 6000 ticks apart.
  const msgs = [0, 6000, 12000].map((rtp, i) => ({ seq: i + 1, rtp_ts: rtp, objects: [] }));
  assert.equal(detectionsForRtp(msgs, 6000).seq, 2);
  assert.equal(detectionsForRtp(msgs, 6001).seq, 2); // us vs ns rounding: one tick
  assert.equal(detectionsForRtp(msgs, 3000), null);
  assert.equal(detectionsForRtp(msgs, undefined), null);
  const wrapped = [{ seq: 9, rtp_ts: 2 ** 32 - 1 }];
  assert.equal(detectionsForRtp(wrapped, 0).seq, 9);
});

test('topside: watched only where the vehicle says Janus is up and has the camera', async () => {
  const { topsideMount } = await import('../../web/js/topside.js');
  const status = {
    configured: true,
    state: 'up',
    public_url: 'http://10.0.0.2:8088/janus',
    cameras: [{ camera: 'front', mountpoint_id: 7, created: true }, { camera: 'wide', mountpoint_id: 8, created: false }],
  };
  assert.deepEqual(topsideMount(status, 'front'), { url: 'http://10.0.0.2:8088/janus', mountpoint: 7 });
  assert.equal(topsideMount(status, 'wide'), null); // its mountpoint is not there
  assert.equal(topsideMount(status, 'rear'), null);
  assert.equal(topsideMount({ ...status, state: 'down' }, 'front'), null);
  assert.equal(topsideMount({ configured: false }, 'front'), null);
  assert.equal(topsideMount(null, 'front'), null);
  assert.equal(chooseTransport('topside', true), 'webrtc');
  assert.equal(chooseTransport('topside', false), 'mjpeg');
});

test('topside: the per-viewer RTP offset Janus adds is found from the spacing, and only then', async () => {
  const { RtpOffsetEstimator } = await import('../../web/js/topside.js');
  // Irregular frame times (a renderer under load), the vehicle's clock; Janus's is 9e6 less
  // (mod 2^32); the detections cover every other frame and arrive late.
  let t = 9_000_000;
  const vehicle = [];
  for (let i = 0; i < 30; i++) vehicle.push((t += 6000 + ((i * 7919) % 1700)));
  const e = new RtpOffsetEstimator();
  const janus = (v) => (v - 9_000_000 + 2 ** 32) % 2 ** 32;
  for (const v of vehicle.slice(0, 2)) e.addFrame(janus(v));
  e.addDetection(vehicle[0]);
  assert.equal(e.map(janus(vehicle[1])), null); // one match says nothing yet
  for (let i = 2; i < vehicle.length; i++) {
    e.addFrame(janus(vehicle[i]));
    if (i % 2 === 0) e.addDetection(vehicle[i - 2]);
  }
  assert.equal(e.map(janus(vehicle[20])), vehicle[20]);
  assert.equal(e.map(5), (5 + 9_000_000) % 2 ** 32);
  // Evenly spaced frames give no unique answer: no offset rather than a wrong one.
  const even = new RtpOffsetEstimator();
  for (let i = 0; i < 30; i++) even.addFrame(i * 6000);
  for (let i = 0; i < 30; i += 2) even.addDetection(1_000_000 + i * 6000);
  assert.equal(even.map(0), null);
});
