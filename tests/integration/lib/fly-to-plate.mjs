// A pilot's flight to the red T's plate of the simulator's default scene, as one flies before
// measuring: armed, in station keeping, down to 0.75 m above the seabed (5 m) and 1.85 m
// north, where the 30-degree front camera looks at the plate (3.5 m north) from about 1.6 m.
// Resolves with the stick pusher (sticks centred, the vehicle settled) for the caller to stop.
import { pushInput, sleep, waitFor } from './scorpiond.mjs';

export async function flyToThePlate(client) {
  const push = pushInput(client, [0, 0, 0, 0]);
  client.send({ type: 'arm', id: 1 });
  await client.next((m) => m.type === 'ack' && m.id === 1, 10000);
  client.send({ type: 'set_mode', id: 2, mode: 'station_keep' });
  await client.next((m) => m.type === 'ack' && m.id === 2, 10000);
  // Sticks: axes[3] -1 forward, axes[1] +1 down.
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
