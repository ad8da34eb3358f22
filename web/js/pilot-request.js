// The observer's "request to pilot": a request_pilot message on /ws; whatever the vehicle
// answers (accepted, refused, or that it does not know the message) is shown beside the button.

export class PilotRequest {
  constructor(button, client, say) {
    this.button = button;
    this.client = client;
    this.say = say;
    button.addEventListener('click', () => this.send());
  }

  async send() {
    this.button.blur();
    this.button.disabled = true;
    this.say('asking the pilot\u2026', 'ok');
    try {
      const ack = await this.client.command('request_pilot', { name: this.client.name });
      this.say(ack?.message ?? 'request sent: the pilot has been asked', 'ok');
      this.button.dataset.answer = 'ack';
    } catch (err) {
      this.say(`request to pilot: ${err.message}`, 'bad');
      this.button.dataset.answer = err.code ?? 'error';
    } finally {
      this.button.disabled = false;
    }
  }
}
