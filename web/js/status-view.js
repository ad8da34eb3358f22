// Status bar (link, telemetry age, pilot, armed, mode) and the banners a pilot must not miss.

import { ageLabel } from './format.js';

/** Newest of `state` and `telemetry` for each shared field, judged by their sample times. */
export function currentStatus(state, telemetry) {
  const s = state ?? {};
  const t = telemetry ?? null;
  const tNewer = t !== null && (s.t_mono_ns === undefined || (t.t_mono_ns ?? 0) >= s.t_mono_ns);
  const pick = (fromState, fromTel) => (tNewer && fromTel !== undefined ? fromTel : fromState ?? fromTel);
  return {
    armed: pick(s.armed, t?.armed),
    mode: pick(s.mode, t?.mode),
    pilot: pick(s.pilot, t?.pilot),
    inputStale: pick(s.input_stale, t?.input?.stale),
    inputAgeS: t?.input?.age_s,
    leak: t?.leak === true,
  };
}

/** "you", the holder's name, or "nobody"; `self` says whether this console holds the lease. */
export function pilotLabel(pilot, self) {
  if (self) return 'you';
  if (pilot === null || pilot === undefined) return 'nobody';
  return String(pilot.name ?? 'someone');
}

/** Banners in order of urgency: [{kind, text}]. */
export function banners({ link, status, self, telemetryAgeMs, prominentAlert }) {
  const out = [];
  if (status.leak) out.push({ kind: 'critical', text: 'LEAK detected: surface and recover the vehicle' });
  if (link === 'lost') out.push({ kind: 'critical', text: 'Link lost: the vehicle is neutral while its input is stale' });
  else if (link === 'reconnecting') out.push({ kind: 'warning', text: 'Reconnecting to the vehicle\u2026' });
  else if (link === 'connected' && telemetryAgeMs > 1000) {
    out.push({ kind: 'warning', text: `Telemetry is ${ageLabel(telemetryAgeMs)} old` });
  }
  // Stale input matters when it is stopping a vehicle that is armed, or this console drives.
  if (status.inputStale && (status.armed || self)) {
    out.push({ kind: 'warning', text: 'Input stale: thrusters neutral until fresh input arrives' });
  }
  // An input_stale alert is old news once input is fresh again; the live state says so above.
  const resolved = prominentAlert?.code === 'input_stale' && !status.inputStale;
  if (prominentAlert && !resolved) {
    out.push({
      kind: prominentAlert.severity === 'critical' ? 'critical' : 'warning',
      text: `${prominentAlert.code}: ${prominentAlert.message}`,
    });
  }
  return out;
}

export class StatusView {
  constructor(doc) {
    this.doc = doc;
    this.link = doc.getElementById('link');
    this.linkAge = doc.getElementById('link-age');
    this.pilot = doc.getElementById('pilot');
    this.armed = doc.getElementById('armed');
    this.mode = doc.getElementById('mode');
    this.stale = doc.getElementById('input-state');
    this.bannerEl = doc.getElementById('banners');
    this.lastBanners = '';
  }

  render({ link, telemetryAgeMs, status, self, prominentAlert }) {
    setText(this.link, link);
    this.link.dataset.state = link;
    setText(this.linkAge, Number.isFinite(telemetryAgeMs) ? ageLabel(telemetryAgeMs) : '\u2014');
    this.linkAge.dataset.level = telemetryAgeMs < 250 ? 'ok' : telemetryAgeMs < 1000 ? 'warn' : 'bad';

    // Without a link the last known holder may be this very console: say nothing rather than wrong.
    const live = link === 'connected';
    setText(this.pilot, live ? pilotLabel(status.pilot, self) : '\u2014');
    this.pilot.dataset.pilot = !live ? 'unknown' : self ? 'self' : status.pilot ? 'other' : 'none';
    if (status.pilot && !self) this.pilot.title = `via ${status.pilot.via ?? '?'}`;

    const armed = status.armed === undefined ? '\u2014' : status.armed ? 'armed' : 'disarmed';
    setText(this.armed, armed);
    this.armed.dataset.armed = String(status.armed === true);
    setText(this.mode, status.mode ?? '\u2014');

    if (this.stale !== null && !live) {
      setText(this.stale, '\u2014');
      this.stale.dataset.stale = 'true';
    } else if (this.stale !== null) {
      // scorpiond reports age_s -1 before any input has arrived.
      const known = Number.isFinite(status.inputAgeS) && status.inputAgeS >= 0;
      const age = known ? ` (${ageLabel(status.inputAgeS * 1000)})` : '';
      setText(this.stale, status.inputStale ? `stale${age}` : `fresh${age}`);
      this.stale.dataset.stale = String(Boolean(status.inputStale));
    }

    const list = banners({ link, status, self, telemetryAgeMs, prominentAlert });
    const key = JSON.stringify(list);
    if (key !== this.lastBanners) {
      this.lastBanners = key;
      this.bannerEl.replaceChildren(
        ...list.map((b) => {
          const div = this.doc.createElement('div');
          div.className = `banner ${b.kind}`;
          div.setAttribute('role', 'alert');
          div.textContent = b.text;
          return div;
        }),
      );
    }
  }
}

function setText(el, text) {
  if (el !== null && el.textContent !== text) el.textContent = text;
}
