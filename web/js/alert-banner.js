// The alert banners over the video: one per severity (critical red, warning amber) with the
// newest alert's code and what to do, how many more there are, and for a critical alert the
// pilot's Acknowledge button (observers see that it waits for the pilot). The sound follows:
// the alarm while a critical alert is unacknowledged, a chime for each new warning.

import { ActiveAlerts } from './active-alerts.js';
import { AlertSound } from './alert-sound.js';

const TITLES = {
  leak: 'LEAK',
  hull_pressure: 'Hull pressure',
  hull_humidity: 'Hull humidity',
  hull_temperature: 'Hull temperature',
  low_voltage: 'Low voltage',
  over_current: 'Over-current',
  current_unexplained: 'Current draw',
  depth_frozen: 'Depth sensor',
  depth_noisy: 'Depth sensor',
  heading_drift: 'Heading drift',
  dvl_lost: 'DVL lost',
  usbl_lost: 'USBL lost',
};

export function alertTitle(code) {
  if (TITLES[code] !== undefined) return TITLES[code];
  const m = /^thruster_(\d+)$/.exec(code ?? '');
  if (m) return `Thruster T${Number(m[1]) + 1}`;
  return String(code ?? '').replace(/_/g, ' ');
}

export class AlertBanner {
  /**
   * slot: the element over the video; client: the Connection; canAck(): whether this console
   * is the pilot's.
   */
  constructor(slot, client, { canAck = () => false, fetchJson = null, win = globalThis } = {}) {
    this.slot = slot;
    this.client = client;
    this.canAck = canAck;
    this.alerts = new ActiveAlerts();
    this.sound = new AlertSound(win, slot);
    this.shownIds = new Set();
    this.renderTimes = {}; // alert id -> page time (ms since the epoch) it was first drawn
    this.win = win;
    this.lastCanAck = null;
    client.addEventListener('alert', (e) => this.onMessage(e.detail));
    client.addEventListener('alert_ack', (e) => this.onMessage(e.detail));
    client.addEventListener('welcome', () => {
      if (fetchJson === null) return;
      fetchJson('/api/v1/alerts')
        .then((body) => {
          this.alerts.load(body?.active ?? []);
          this.render();
        })
        .catch(() => {});
    });
    this.render();
  }

  onMessage(msg) {
    const wasWarning = msg?.type === 'alert' && msg.active === true && msg.severity === 'warning'
      && !this.alerts.has(msg.code);
    if (!this.alerts.apply(msg) && msg?.repeat === undefined) return;
    if (wasWarning) this.sound.chime();
    this.render();
  }

  /** True when this banner shows the alert (so the status line need not repeat it). */
  shows(alert) {
    return alert != null && alert.active !== undefined && this.alerts.has(alert.code);
  }

  acknowledge(alert) {
    return this.client.command('ack_alert', { alert_id: alert.id });
  }

  render() {
    const doc = this.slot.ownerDocument;
    const canAck = this.canAck();
    this.lastCanAck = canAck;
    const banners = [];
    for (const severity of ['critical', 'warning']) {
      const list = this.alerts.of(severity);
      if (list.length === 0) continue;
      const top = list[0];
      const el = doc.createElement('div');
      el.className = `alert-banner sev-${severity}${top.requires_ack ? ' unacked' : ''}`;
      el.dataset.code = top.code;
      el.dataset.alertId = String(top.id);
      el.setAttribute('role', severity === 'critical' ? 'alert' : 'status');
      const title = doc.createElement('strong');
      title.textContent = alertTitle(top.code);
      const msg = doc.createElement('span');
      msg.className = 'alert-banner-msg';
      msg.textContent = top.message ?? '';
      el.append(title, msg);
      if (list.length > 1) {
        const more = doc.createElement('span');
        more.className = 'alert-banner-more';
        more.textContent = `+${list.length - 1} more`;
        more.title = list.slice(1).map((a) => `${alertTitle(a.code)}: ${a.message}`).join('\n');
        el.append(more);
      }
      const unacked = list.filter((a) => a.requires_ack);
      if (unacked.length > 0) {
        if (canAck) {
          const btn = doc.createElement('button');
          btn.type = 'button';
          btn.className = 'alert-ack';
          btn.textContent = 'Acknowledge';
          btn.addEventListener('click', () => {
            btn.disabled = true;
            Promise.all(unacked.map((a) => this.acknowledge(a))).catch(() => {
              btn.disabled = false;
            });
          });
          el.append(btn);
        } else {
          const wait = doc.createElement('span');
          wait.className = 'alert-banner-wait';
          wait.textContent = 'waiting for the pilot to acknowledge';
          el.append(wait);
        }
      } else if (top.acknowledged) {
        const by = doc.createElement('span');
        by.className = 'alert-banner-acked';
        by.textContent = `acknowledged${top.acknowledged_by ? ` by ${top.acknowledged_by}` : ''}`;
        el.append(by);
      }
      banners.push(el);
      const now = (this.win.performance?.timeOrigin ?? 0) + (this.win.performance?.now() ?? 0);
      for (const a of list) {
        if (!this.shownIds.has(a.id)) {
          this.shownIds.add(a.id);
          this.renderTimes[a.id] = now;
        }
      }
    }
    this.slot.replaceChildren(...banners);
    this.sound.setAlarm(this.alerts.alarm());
  }

  /** Re-renders when this console became or stopped being the pilot's. */
  tick() {
    if (this.canAck() !== this.lastCanAck) this.render();
  }
}
