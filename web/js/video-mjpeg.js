// Reads an MJPEG stream (multipart/x-mixed-replace) with fetch() and splits it into parts, so
// each frame's X-Frame-Seq and capture/encode times are known (an <img> hides them).

const CRLF2 = [13, 10, 13, 10];

function indexOf(buf, pattern, from = 0) {
  outer: for (let i = from; i <= buf.length - pattern.length; i++) {
    for (let k = 0; k < pattern.length; k++) if (buf[i + k] !== pattern[k]) continue outer;
    return i;
  }
  return -1;
}

// Incremental parser: push() bytes, get back the complete parts {headers, jpeg}.
export class MultipartParser {
  constructor(boundary) {
    this.marker = new TextEncoder().encode(`--${boundary}`);
    this.buf = new Uint8Array(0);
  }

  push(chunk) {
    const joined = new Uint8Array(this.buf.length + chunk.length);
    joined.set(this.buf);
    joined.set(chunk, this.buf.length);
    this.buf = joined;
    const parts = [];
    for (;;) {
      const start = indexOf(this.buf, this.marker);
      if (start < 0) break;
      const hend = indexOf(this.buf, CRLF2, start);
      if (hend < 0) break;
      const headers = {};
      const text = new TextDecoder().decode(this.buf.subarray(start, hend));
      for (const line of text.split('\r\n').slice(1)) {
        const i = line.indexOf(':');
        if (i > 0) headers[line.slice(0, i).trim().toLowerCase()] = line.slice(i + 1).trim();
      }
      const len = Number(headers['content-length']);
      if (!Number.isFinite(len)) {
        this.buf = this.buf.subarray(hend + 4);
        continue;
      }
      if (this.buf.length < hend + 4 + len) break;
      parts.push({ headers, jpeg: this.buf.slice(hend + 4, hend + 4 + len) });
      this.buf = this.buf.subarray(hend + 4 + len);
    }
    return parts;
  }
}

export function boundaryOf(contentType) {
  const m = /boundary=("?)([^";]+)\1/.exec(contentType ?? '');
  return m ? m[2] : null;
}

// Streams url; calls onFrame({seq, captureUs, encodeUs, jpeg}) per part until stop().
export class MjpegReader {
  constructor(url, onFrame, onProblem = () => {}, { retryMs = 1000, maxRetryMs = 5000 } = {}) {
    this.url = url;
    this.onFrame = onFrame;
    this.onProblem = onProblem;
    this.controller = null;
    this.stopped = false;
    this.retryMs = retryMs;
    this.maxRetryMs = maxRetryMs;
    this.backoffMs = retryMs;
    this.retryTimer = null;
  }

  // A stream that ends or fails (a camera restarting, the server back after a cut) is opened
  // again after a back-off of 1, 2, 4 ... 5 s, so the video comes back without a reload.
  retry() {
    if (this.stopped || this.retryTimer !== null) return;
    this.retryTimer = setTimeout(() => {
      this.retryTimer = null;
      this.start();
    }, this.backoffMs);
    this.backoffMs = Math.min(this.maxRetryMs, this.backoffMs * 2);
  }

  async start() {
    this.stopped = false;
    this.controller = new AbortController();
    try {
      const res = await fetch(this.url, { signal: this.controller.signal, cache: 'no-store' });
      if (!res.ok) {
        let why = `HTTP ${res.status}`;
        try {
          why = (await res.json()).error?.message ?? why;
        } catch {
          // not JSON: the status says enough
        }
        this.onProblem(why);
        this.retry();
        return;
      }
      const parser = new MultipartParser(boundaryOf(res.headers.get('content-type')) ?? 'scorpionframe');
      const reader = res.body.getReader();
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        for (const p of parser.push(value)) {
          this.backoffMs = this.retryMs;
          this.onFrame({
            seq: Number(p.headers['x-frame-seq']),
            captureUs: Number(p.headers['x-capture-time-us']),
            encodeUs: Number(p.headers['x-encode-time-us']),
            jpeg: p.jpeg,
          });
        }
      }
      this.onProblem('the stream ended');
      this.retry();
    } catch (err) {
      if (err.name !== 'AbortError') {
        this.onProblem(String(err));
        this.retry();
      }
    }
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.retryTimer);
    this.retryTimer = null;
    this.controller?.abort();
  }
}
