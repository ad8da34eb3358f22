// Alert list: server alerts (live and GET /api/v1/alerts), de-duplicated, newest first.

import { utcUsToClock } from './format.js';

const SEVERITY_RANK = { info: 0, warning: 1, critical: 2 };

/** Leak and stale-input alerts are the ones a pilot must not miss, whatever their severity. */
export function isProminent(alert) {
  const code = String(alert.code ?? '').toLowerCase();
  return alert.severity === 'critical' || code.includes('leak') || code.includes('stale');
}

export class AlertStore {
  constructor(limit = 100) {
    this.limit = limit;
    this.items = []; // oldest first
    this.keys = new Set();
  }

  static key(alert) {
    // The id identifies an alert; the code and time stand in if a server omits it.
    return alert.id !== undefined && alert.id !== null
      ? `id:${alert.id}`
      : `${alert.code}@${alert.t_mono_ns}`;
  }

  /** Adds one alert; returns true when it was new. */
  add(alert) {
    if (alert === null || typeof alert !== 'object') return false;
    const key = AlertStore.key(alert);
    if (this.keys.has(key)) return false;
    this.keys.add(key);
    this.items.push(alert);
    this.items.sort((a, b) => (a.t_mono_ns ?? 0) - (b.t_mono_ns ?? 0));
    while (this.items.length > this.limit) this.keys.delete(AlertStore.key(this.items.shift()));
    return true;
  }

  newestFirst() {
    return this.items.slice().reverse();
  }

  /** The most severe prominent alert of the last `windowNs`, for the banner. */
  latestProminent(nowNs, windowNs = 10e9) {
    let best = null;
    for (const a of this.items) {
      if (!isProminent(a) || (nowNs !== null && nowNs - (a.t_mono_ns ?? 0) > windowNs)) continue;
      if (best === null || (SEVERITY_RANK[a.severity] ?? 0) >= (SEVERITY_RANK[best.severity] ?? 0)) {
        best = a;
      }
    }
    return best;
  }
}

/** The answer of GET /api/v1/alerts as an array, whether it is bare or wrapped. */
export function alertsFromResponse(body) {
  if (Array.isArray(body)) return body;
  if (body && Array.isArray(body.alerts)) return body.alerts;
  return [];
}

export class AlertView {
  constructor(listEl, store) {
    this.listEl = listEl;
    this.store = store;
    this.renderedCount = -1;
  }

  render() {
    const items = this.store.newestFirst();
    const doc = this.listEl.ownerDocument;
    const nodes = items.map((a) => {
      const li = doc.createElement('li');
      // A clearing notice (active: false) says the condition is over; it is history, not news.
      const cleared = a.active === false;
      li.className = `alert sev-${a.severity ?? 'info'}${isProminent(a) && !cleared ? ' prominent' : ''}${cleared ? ' cleared' : ''}`;
      li.dataset.code = a.code ?? '';
      const time = doc.createElement('time');
      time.textContent = utcUsToClock(a.t_utc_us);
      const code = doc.createElement('span');
      code.className = 'alert-code';
      code.textContent = `${a.code ?? ''}${cleared ? ' (cleared)' : ''}`;
      const msg = doc.createElement('span');
      msg.className = 'alert-msg';
      msg.textContent = a.message ?? '';
      li.append(time, code, msg);
      return li;
    });
    if (nodes.length === 0) {
      const li = doc.createElement('li');
      li.className = 'alert empty';
      li.textContent = 'no alerts';
      nodes.push(li);
    }
    this.listEl.replaceChildren(...nodes);
  }
}
