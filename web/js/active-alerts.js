// The alerts in force, as the server keeps them: raised and re-graded alerts by code, cleared
// ones removed, the pilot's acknowledgement applied. Pure (no DOM), fed with /ws messages and the
// `active` list of GET /api/v1/alerts.

const RANK = { info: 0, warning: 1, critical: 2 };

export class ActiveAlerts {
  constructor() {
    this.byCode = new Map();
  }

  /** Applies an `alert` or `alert_ack` message; true when what is in force changed. */
  apply(msg) {
    if (msg === null || typeof msg !== 'object') return false;
    if (msg.type === 'alert_ack') {
      const a = this.byCode.get(msg.code);
      if (a === undefined || a.id !== msg.alert_id) return false;
      this.byCode.set(msg.code, { ...a, requires_ack: false, acknowledged: true, acknowledged_by: msg.by });
      return true;
    }
    if (msg.type !== 'alert' && msg.type !== undefined) return false;
    if (typeof msg.code !== 'string') return false;
    if (msg.active === false) return this.byCode.delete(msg.code);
    // Only alerts the server keeps in force (it says so with `active`); info notices pass by.
    if (msg.active !== true || msg.severity === 'info') return false;
    const before = this.byCode.get(msg.code);
    // A repeat of the same alert keeps its acknowledgement state as the server sends it.
    this.byCode.set(msg.code, { ...msg, requires_ack: msg.requires_ack === true });
    return before === undefined || before.id !== msg.id || before.requires_ack !== (msg.requires_ack === true)
      || before.severity !== msg.severity;
  }

  /** Replaces everything with the server's list (on every connect). */
  load(list) {
    this.byCode.clear();
    for (const a of Array.isArray(list) ? list : []) {
      if (a && typeof a.code === 'string' && a.severity !== 'info') this.byCode.set(a.code, { ...a });
    }
  }

  /** Most severe first, then newest first. */
  list() {
    return [...this.byCode.values()].sort(
      (a, b) => (RANK[b.severity] ?? 0) - (RANK[a.severity] ?? 0) || (b.t_utc_us ?? 0) - (a.t_utc_us ?? 0),
    );
  }

  /** The alerts of one severity, newest first. */
  of(severity) {
    return this.list().filter((a) => a.severity === severity);
  }

  /** True while a critical alert waits for the pilot's acknowledgement (the alarm sounds). */
  alarm() {
    for (const a of this.byCode.values()) if (a.requires_ack === true) return true;
    return false;
  }

  has(code) {
    return this.byCode.has(code);
  }
}
