// The hand-over as every console sees it: who asked to pilot, in the top bar for everyone, and
// for the pilot a prompt over the video (who, how long the request still waits, Grant / Deny)
// that cannot be missed while flying. The server's `pilot_lease` message is the only source.

/** The server's clock now (µs), from the newest telemetry stamp and the time since it came. */
export function serverNowUs(client, nowMs = performance.now()) {
  const t = client.telemetry?.t_utc_us;
  if (Number.isFinite(t) && client.lastTelemetryRxMs !== null) {
    return t + (nowMs - client.lastTelemetryRxMs) * 1000;
  }
  return Date.now() * 1000;
}

/** Seconds a request still waits (whole, never below 0). */
export function secondsLeft(request, nowUs) {
  return Math.max(0, Math.ceil((request.expires_utc_us - nowUs) / 1e6));
}

/** "olga asks" / "olga, bob ask" / "" for the top bar. */
export function askedLabel(requests) {
  if (!Array.isArray(requests) || requests.length === 0) return '';
  const names = requests.map((r) => r.name);
  const shown = names.length > 3 ? `${names.slice(0, 3).join(', ')} +${names.length - 3}` : names.join(', ');
  return `${shown} ${names.length === 1 ? 'asks' : 'ask'} to pilot`;
}

export class HandoverView {
  constructor(doc, client, say) {
    this.doc = doc;
    this.client = client;
    this.say = say;
    this.prompt = doc.getElementById('handover');
    this.asked = doc.getElementById('pilot-asked');
    this.shownKey = null;
    this.busy = new Set();
    client.addEventListener('pilot_lease', () => this.render());
    client.addEventListener('role', () => this.render());
    client.addEventListener('link', () => this.render());
    setInterval(() => this.tick(), 250);
  }

  requests() {
    return this.client.isOpen ? (this.client.lease?.requests ?? []) : [];
  }

  render() {
    const requests = this.requests();
    if (this.asked !== null) {
      this.asked.textContent = askedLabel(requests);
      this.asked.hidden = requests.length === 0;
    }
    if (this.prompt === null) return;
    const mine = this.client.isPilot ? requests.slice(0, 3) : [];
    const key = mine.map((r) => r.id).join(',');
    if (key === this.shownKey) return;
    this.shownKey = key;
    this.prompt.replaceChildren();
    this.prompt.hidden = mine.length === 0;
    for (const r of mine) this.prompt.append(this.card(r));
    this.tick();
  }

  card(r) {
    const doc = this.doc;
    const card = doc.createElement('div');
    card.className = 'handover-card';
    card.dataset.request = String(r.id);
    card.setAttribute('role', 'alertdialog');
    const text = doc.createElement('span');
    text.className = 'handover-text';
    const who = doc.createElement('b');
    who.textContent = r.name;
    const left = doc.createElement('small');
    left.className = 'handover-left';
    text.append(who, ' asks to pilot ', left);
    const grant = doc.createElement('button');
    grant.type = 'button';
    grant.className = 'handover-grant touch';
    grant.textContent = 'Grant';
    const deny = doc.createElement('button');
    deny.type = 'button';
    deny.className = 'handover-deny touch';
    deny.textContent = 'Deny';
    grant.addEventListener('click', () => this.answer(r, true, [grant, deny]));
    deny.addEventListener('click', () => this.answer(r, false, [grant, deny]));
    card.append(text, grant, deny);
    return card;
  }

  answer(r, grant, buttons) {
    if (this.busy.has(r.id)) return;
    this.busy.add(r.id);
    for (const b of buttons) {
      b.disabled = true;
      b.blur();
    }
    this.client.answerRequest(r.id, grant).then(
      (ack) => this.say(ack?.message ?? (grant ? `${r.name} is the pilot now` : `declined ${r.name}`), 'ok'),
      (err) => {
        this.say(`${grant ? 'grant' : 'deny'} ${r.name}: ${err.message}`, 'bad');
        for (const b of buttons) b.disabled = false;
      },
    ).finally(() => this.busy.delete(r.id));
  }

  tick() {
    if (this.prompt === null || this.prompt.hidden) return;
    const now = serverNowUs(this.client);
    for (const r of this.requests()) {
      const el = this.prompt.querySelector(`[data-request="${r.id}"] .handover-left`);
      if (el !== null) el.textContent = `(${secondsLeft(r, now)} s)`;
    }
  }
}
