// What the console says about a photosphere from the server's `photosphere` message, pure:
// one line of text, a fraction for the progress bar and whether it is still going.

const STAGES = {
  frames: 'preparing frames',
  features: 'finding features',
  matching: 'matching',
  adjusting: 'adjusting',
  warping: 'warping',
  blending: 'blending',
};

const REASONS = {
  pilot_abort: 'aborted by the pilot',
  pilot_stick: 'aborted: the pilot took the sticks',
  mode_changed: 'aborted: the mode changed',
  not_driving: 'aborted: disarmed or no live input',
  replaced: 'aborted',
};

/** {text, fraction, busy, done} for a photosphere message (null: nothing to show). */
export function photosphereStatus(msg) {
  if (!msg || msg.state === 'idle') return null;
  const pct = (f) => `${Math.round(Math.max(0, Math.min(1, f)) * 100)} %`;
  switch (msg.state) {
    case 'starting':
      return { text: 'photosphere: starting the sweep…', fraction: 0, busy: true, done: false };
    case 'sweeping': {
      const turned = Math.max(0, Math.round(msg.turned_deg ?? 0));
      return {
        text: `photosphere: sweeping ${turned}° · ${msg.frames}/${msg.frame_count || '?'} frames`,
        fraction: msg.sweep_progress ?? 0,
        busy: true,
        done: false,
      };
    }
    case 'stitching':
      return {
        text: `photosphere: stitching (${STAGES[msg.stage] ?? msg.stage}) ${pct(msg.stitch_progress ?? 0)}`,
        fraction: msg.stitch_progress ?? 0,
        busy: true,
        done: false,
      };
    case 'done': {
      const p = msg.photosphere ?? {};
      const loop = p.loop_closed ? 'loop closed' : 'loop open';
      return {
        text: `photosphere ${msg.id}: ${p.placed ?? '?'}/${p.frames ?? '?'} frames, ${loop}`,
        fraction: 1,
        busy: false,
        done: true,
      };
    }
    case 'failed':
      return { text: `photosphere failed: ${msg.error ?? 'unknown error'}`, fraction: 0, busy: false, done: false };
    case 'aborted':
      return {
        text: `photosphere ${REASONS[msg.reason] ?? `aborted (${msg.reason ?? '?'})`}`,
        fraction: 0,
        busy: false,
        done: false,
      };
    default:
      return null;
  }
}
