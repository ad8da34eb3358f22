// Reads back the capture time (UTC ms, low 32 bits) the test camera draws into each frame as
// blocks (vehicle/media/FrameStamp): a white start block, a black one, then 32 bits, 16 px
// each, in the top row of a picture drawn at 640x360 on the canvas context ctx. null when the
// blocks are not there (not a stamped frame). Served to the benchmark pages from their web root.
export function readStamp(ctx) {
  const d = ctx.getImageData(0, 0, 544, 16).data;
  const white = (i) => {
    let sum = 0;
    for (let y = 4; y < 12; y++) for (let x = 4; x < 12; x++) {
      const k = (y * 544 + i * 16 + x) * 4;
      sum += 0.299 * d[k] + 0.587 * d[k + 1] + 0.114 * d[k + 2];
    }
    return sum / 64 >= 128;
  };
  if (!white(0) || white(1)) return null;
  let v = 0;
  for (let b = 0; b < 32; b++) v = v * 2 + (white(2 + b) ? 1 : 0);
  return v;
}

// Milliseconds from the stamp to now, on the 32-bit wrap of both.
export const sinceStamp = (now, stamp) => ((now % 2 ** 32) - stamp + 2 ** 32) % 2 ** 32;
