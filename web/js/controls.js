// Pilot controls: arm, disarm, mode, take/release the pilot lease, and the command status line.

export const MODES = Object.freeze([
  'manual', 'stabilize', 'depth_hold', 'station_keep', 'constant_thrust', 'incremental_thrust',
]);

export class Controls {
  constructor(doc, client) {
    this.client = client;
    this.arm = doc.getElementById('arm-btn');
    this.disarm = doc.getElementById('disarm-btn');
    this.mode = doc.getElementById('mode-select');
    this.pilotBtn = doc.getElementById('pilot-btn');
    this.otherPilot = false; // someone else holds the lease: the button asks them
    this.status = doc.getElementById('cmd-status');
    this.modePending = false;

    // Focus left on a control would turn driving keys into control input: letters pick
    // <select> options (S = stabilize) and Space clicks a focused button.
    for (const el of [this.arm, this.disarm, this.mode, this.pilotBtn]) {
      el.addEventListener(el === this.mode ? 'change' : 'click', () => el.blur());
    }
    this.arm.addEventListener('click', () => this.run('arm', () => client.arm()));
    this.disarm.addEventListener('click', () => this.run('disarm', () => client.disarm()));
    this.mode.addEventListener('change', () => {
      const mode = this.mode.value;
      this.modePending = true;
      this.run(`mode ${mode}`, () => client.setMode(mode)).finally(() => {
        this.modePending = false;
      });
    });
    this.pilotBtn.addEventListener('click', () => {
      if (client.isPilot) this.run('release pilot', () => client.releasePilot());
      else if (this.otherPilot) {
        // Someone else pilots: ask them (their console shows Grant / Deny over the video).
        this.say('asking the pilot\u2026', 'info');
        client.requestPilot().then(
          (ack) => this.say(ack?.message ?? 'request sent', 'ok'),
          (err) => this.say(`request to pilot refused: ${err.message}${err.code ? ` [${err.code}]` : ''}`, 'bad'),
        );
      } else {
        this.say('asking for the pilot lease\u2026', 'info');
        client.takePilot();
      }
    });
  }

  /** Runs a command and reports its outcome (the server's refusal text, when refused). */
  run(label, fn) {
    this.say(`${label}\u2026`, 'info');
    return fn().then(
      () => this.say(`${label}: done`, 'ok'),
      (err) => this.say(`${label} refused: ${err.message}${err.code ? ` [${err.code}]` : ''}`, 'bad'),
    );
  }

  say(text, level) {
    this.status.textContent = text;
    this.status.dataset.level = level;
  }

  /** Enables what the session may do and shows the vehicle's real mode. */
  render({ self, status }) {
    const canCommand = self && this.client.isOpen;
    this.arm.disabled = !canCommand || status.armed === true;
    this.disarm.disabled = !canCommand;
    this.mode.disabled = !canCommand;
    if (!this.modePending && MODES.includes(status.mode) && this.mode.value !== status.mode) {
      this.mode.value = status.mode;
    }
    this.otherPilot = !self && status.pilot !== null && status.pilot !== undefined;
    this.pilotBtn.textContent = self ? 'Release pilot' : this.otherPilot ? 'Request pilot' : 'Take pilot';
    this.pilotBtn.disabled = !this.client.isOpen;
    this.pilotBtn.title = this.otherPilot ? `${status.pilot.name} is piloting: ask them for the seat` : '';
  }
}
