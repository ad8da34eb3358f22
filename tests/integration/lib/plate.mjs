// The red T's yellow plate of the simulator's default scene, where the caliper tests click:
// its truth (sizes, the T's edges in the plate's own units), the plate's homography from the
// truth detection's drawn corners, and where a careful person clicks near them. Shared by
// integration.measure and browser.caliper.
import { pushInput, sleep, waitFor } from './scorpiond.mjs';

export const kPlateM = 0.5; // Scene::default_scene: marker 1, marker_red_T, size_m 0.5, yaw 0
// DecalTexture, in the plate's own units (corners at +-1; s the size): the stem spans
// -0.10 s .. 0.10 s across and its foot lies at -0.38 s; the bar spans -0.36 s .. 0.36 s across
// and its far edge lies at 0.36 s.
export const kStemM = 0.1;
export const kFoot = [[-0.76, -0.2], [-0.76, 0.2]];
export const kBarM = 0.36;
export const kBarEdge = [[0.72, -0.72], [0.72, 0.72]];

// The plane-to-image homography of the plate from its four drawn corners (keypoints 1..4 at
// local (+1,-1), (+1,+1), (-1,+1), (-1,-1)), by the direct linear transform with h33 = 1.
export function homography(corners) {
  const local = [[1, -1], [1, 1], [-1, 1], [-1, -1]];
  const a = [], b = [];
  local.forEach(([u, v], i) => {
    const [x, y] = corners[i];
    a.push([u, v, 1, 0, 0, 0, -u * x, -v * x]); b.push(x);
    a.push([0, 0, 0, u, v, 1, -u * y, -v * y]); b.push(y);
  });
  for (let c = 0; c < 8; c++) { // Gauss-Jordan elimination with partial pivoting
    let p = c;
    for (let r = c + 1; r < 8; r++) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
    [a[c], a[p]] = [a[p], a[c]]; [b[c], b[p]] = [b[p], b[c]];
    for (let r = 0; r < 8; r++) {
      if (r === c) continue;
      const f = a[r][c] / a[c][c];
      for (let k = c; k < 8; k++) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  const h = b.map((v, i) => v / a[i][i]);
  return ([u, v]) => {
    const w = h[6] * u + h[7] * v + 1;
    return [(h[0] * u + h[1] * v + h[2]) / w, (h[3] * u + h[4] * v + h[5]) / w];
  };
}

// Where a careful person clicks: within a couple of pixels of the point, never on it.
export const off = ([x, y], dx, dy) => [x + dx, y + dy];
export function clicks(keypoints) {
  const corners = keypoints.slice(1, 5);
  const toImage = homography(corners);
  return {
    near: [off(corners[3], 1.5, -1.0), off(corners[2], -1.0, 1.5)],
    far: [off(corners[0], 1.0, 1.5), off(corners[1], -1.5, -1.0)],
    stem: [off(toImage(kFoot[0]), -1.5, 1.0), off(toImage(kFoot[1]), 1.0, -1.5)],
    bar: [off(toImage(kBarEdge[0]), 1.5, 1.0), off(toImage(kBarEdge[1]), -1.0, -1.5)],
  };
}

// Flies the vehicle (client: a pilot's /ws Client) in station keeping to where the front camera
// sees the plate from about 1.5 m, as one would before measuring; returns the input pusher
// (centred sticks, still sending: stop() it when done).
export async function flyToPlate(client) {
  const push = pushInput(client, [0, 0, 0, 0]);
  client.send({ type: 'arm', id: 1 });
  await client.next((m) => m.type === 'ack' && m.id === 1, 10000);
  client.send({ type: 'set_mode', id: 2, mode: 'station_keep' });
  await client.next((m) => m.type === 'ack' && m.id === 2, 10000);
  // To 0.75 m above the seabed (5 m) and 1.85 m north: the 30-degree front camera then looks
  // at the plate (3.5 m north) from 1.6 m. Sticks: axes[3] -1 forward, axes[1] +1 down.
  const pose = () => client.messages.findLast((m) => m.type === 'telemetry')?.pose ?? { x: 0, z: 0 };
  await waitFor(async () => {
    const p = pose();
    push.axes = [0, p.z < 4.2 ? 0.8 : 0, 0, p.x < 1.8 ? -0.6 : 0];
    await sleep(100);
    return { ok: p.z >= 4.2 && p.x >= 1.8, p };
  }, 60000, 'the vehicle at the plate', 100);
  push.axes = [0, 0, 0, 0];
  await sleep(3000); // station keeping settles where the sticks let go
  return push;
}

// The truth detection of the plate in a detections message, when its corners are there.
export function truthPlate(m) {
  return m.objects.find((o) => o.detector === 'truth' && o.cls === 'marker_red_T' && o.keypoints?.length === 5) ?? null;
}
