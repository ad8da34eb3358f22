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
