// The observer's "request to pilot": request_pilot on /ws, then the pilot's answer. The button
// says "waiting for the pilot" until it comes; granted, the page reloads as the pilot view
// (whose hello takes the lease the grant freed for it); declined or expired, it can ask again.

export class PilotRequest {
  /**
   * @param {HTMLButtonElement} button
   * @param {ConsoleClient} client
   * @param {(text: string, level: string) => void} say
   * @param {() => void} go opens the pilot view
   */
  constructor(button, client, say, go) {
    this.button = button;
    this.client = client;
    this.say = say;
    this.go = go;
    this.requestId = null;
    this.label = button.textContent;
    button.addEventListener('click', () => this.send());
    client.addEventListener('pilot_answer', (e) => this.answered(e.detail));
    client.addEventListener('role', (e) => {
      if (e.detail.role === null && this.requestId !== null) this.reset('the link dropped: ask again', 'bad', 'cancelled');
    });
  }

  async send() {
    this.button.blur();
    this.button.disabled = true;
    this.say('asking the pilot\u2026', 'ok');
    try {
      const ack = await this.client.requestPilot();
      this.requestId = ack?.request_id ?? null;
      this.button.dataset.answer = 'waiting';
      if (this.client.role === 'pilot') {
        this.granted('nobody was piloting: you are the pilot');
        return;
      }
      this.button.textContent = 'Waiting for the pilot\u2026';
      this.say(ack?.message ?? 'waiting for the pilot', 'ok');
    } catch (err) {
      this.reset(`request to pilot: ${err.message}`, 'bad', err.code ?? 'error');
    }
  }

  answered(msg) {
    if (this.requestId === null || msg.request_id !== this.requestId) return;
    if (msg.outcome === 'granted') this.granted(msg.message);
    else this.reset(msg.outcome === 'denied' ? `${msg.message}` : msg.message, 'bad', msg.outcome);
  }

  granted(message) {
    this.requestId = null;
    this.button.dataset.answer = 'granted';
    this.button.textContent = 'Granted';
    this.say(`${message}: opening the pilot view\u2026`, 'ok');
    this.go();
  }

  reset(text, level, answer) {
    this.requestId = null;
    this.button.dataset.answer = answer;
    this.button.textContent = this.label;
    this.button.disabled = false;
    this.say(text, level);
  }
}
