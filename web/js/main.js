// Wiring only: builds the client, the input loop and the views, and redraws on new data.

import { AlertBanner } from './alert-banner.js';
import { AlertStore, AlertView, alertsFromResponse } from './alerts.js';
import { ConsoleClient, cleanName, socketUrlFor } from './connection.js';
import { Controls } from './controls.js';
import { CockpitLayout } from './cockpit-layout.js';
import { GamepadSource } from './gamepad.js';
import { MappingStore } from './gamepad-mapping.js';
import { HudModel } from './hud-model.js';
import { HudView } from './hud.js';
import { InstructorPanel } from './instructor-panel.js';
import { InputLoop } from './input-loop.js';
import { KEY_BINDINGS, KEY_BUTTONS, KeyboardSource } from './keyboard.js';
import { MappingEditor } from './mapping-editor.js';
import { ParametersView } from './parameters-view.js';
import { PilotRequest } from './pilot-request.js';
import { HandoverView } from './pilot-handover.js';
import { PerceptionControls } from './perception-controls.js';
import { PhotospherePanel } from './photosphere-panel.js';
import { DepthStrip, PositionPlot, TrackHistory } from './position-plot.js';
import { StatusView, currentStatus } from './status-view.js';
import { StickView } from './sticks.js';
import { TelemetryView } from './telemetry-view.js';
import { RecordButton } from './record-button.js';
import { VideoPanel } from './video.js';
import { ThrusterPanel } from './thruster-panel.js';
import { guardConsole } from './auth.js';

const NAME_KEY = 'scorpion.console.name';

function consoleRole(params) {
  return params.get('role') === 'observer' || document.documentElement.dataset.role === 'observer'
    ? 'observer'
    : 'pilot';
}

function initialName(params, role) {
  const fromUrl = params.get('name');
  if (fromUrl) return cleanName(fromUrl);
  try {
    const saved = localStorage.getItem(NAME_KEY);
    if (saved) return cleanName(saved);
  } catch {
    // Storage can be disabled; a generated name is fine then.
  }
  // Math.random, not crypto.randomUUID: the console runs in an insecure (plain http) context.
  return `${role}-${Math.floor(Math.random() * 0xffff).toString(16).padStart(4, '0')}`;
}

function saveName(name) {
  try {
    localStorage.setItem(NAME_KEY, name);
  } catch {
    // Not saving only means typing the name again next time.
  }
}

function renderKeyHelp(el) {
  const rows = [...KEY_BINDINGS, ...KEY_BUTTONS].map((b) => `<kbd>${b.key}</kbd> ${b.help}`);
  rows.push('<kbd>Shift</kbd> half stick', '<kbd>Esc</kbd> disarm (while measuring: back to live first)', '<kbd>H</kbd> video and HUD only');
  el.innerHTML = rows.map((r) => `<span>${r}</span>`).join('');
}

async function fetchJson(path) {
  const r = await fetch(path, { cache: 'no-store' });
  if (!r.ok) throw new Error(`${path} answered ${r.status}`);
  return r.json();
}

/** Drive and Parameters views, chosen by the tabs or the URL hash (#params), e.g. on a tablet. */
function setupTabs(onParams) {
  const drive = document.getElementById('drive-view');
  const params = document.getElementById('params-view');
  const tabDrive = document.getElementById('tab-drive');
  const tabParams = document.getElementById('tab-params');
  const show = () => {
    const wantParams = location.hash === '#params';
    drive.hidden = wantParams;
    params.hidden = !wantParams;
    tabDrive.setAttribute('aria-selected', String(!wantParams));
    tabParams.setAttribute('aria-selected', String(wantParams));
    if (wantParams) onParams();
  };
  if (tabParams === null) {
    // The observer view has no parameter page: only the drive view.
    drive.hidden = false;
    params.hidden = true;
    return;
  }
  tabDrive.addEventListener('click', () => {
    tabDrive.blur();
    history.replaceState(null, '', location.pathname + location.search);
    show();
  });
  tabParams.addEventListener('click', () => {
    tabParams.blur();
    location.hash = 'params';
  });
  window.addEventListener('hashchange', show);
  show();
}

function main() {
  const params = new URLSearchParams(location.search);
  const role = consoleRole(params);
  document.documentElement.dataset.role = role;
  if (role === 'observer') {
    // Observers get no controls at all, not merely disabled ones.
    for (const el of document.querySelectorAll('.pilot-only')) el.remove();
    document.title = 'Scorpion observer';
    document.getElementById('view-name').textContent = 'observer';
  } else {
    for (const el of document.querySelectorAll('.observer-only')) el.remove();
  }

  // Panels, tool bar, picture-in-picture and the H shortcut; other modules add to them.
  const layout = new CockpitLayout(document, role);
  const name = initialName(params, role);
  const client = new ConsoleClient({
    url: params.get('ws') ?? socketUrlFor(location),
    name,
    wantPilot: role === 'pilot' && params.get('take') !== '0',
  });

  const history = new TrackHistory();
  const hudModel = new HudModel();
  const hud = new HudView(document.getElementById('hud'), hudModel);
  const plot = new PositionPlot(document.getElementById('track'), history);
  const strip = new DepthStrip(document.getElementById('depth-strip'), history);
  const telemetryView = new TelemetryView(document);
  const thrusterPanel = new ThrusterPanel(
    document,
    {
      rows: document.getElementById('thrusters'),
      capacity: document.getElementById('capacity'),
      wrench: document.getElementById('wrench'),
    },
    role === 'pilot' ? (i, enabled) => runThruster(i, enabled) : null,
  );
  const paramsView = new ParametersView(
    document,
    {
      table: document.getElementById('params-table'),
      note: document.getElementById('params-note'),
      status: document.getElementById('params-status'),
    },
    client,
    fetchJson,
  );
  setupTabs(() => paramsView.load());
  const statusView = new StatusView(document);
  const alertStore = new AlertStore();
  const alertView = new AlertView(document.getElementById('alerts'), alertStore);
  alertView.render();

  let controls = null;
  // A thruster toggle is a pilot command like any other; its outcome shows in the status line.
  function runThruster(i, enabled) {
    const label = `${enabled ? 'enable' : 'disable'} T${i + 1}`;
    const send = () => client.command('set_thruster', { thruster: i, enabled });
    return controls !== null ? controls.run(label, send) : send();
  }
  let sticks = null;
  let inputLoop = null;
  let keyboard = null;
  let mappingEditor = null;
  if (role === 'pilot') {
    controls = new Controls(document, client);
    const nameInput = document.getElementById('name-input');
    nameInput.value = name;
    nameInput.addEventListener('change', () => {
      client.name = cleanName(nameInput.value);
      nameInput.value = client.name;
      saveName(client.name);
    });
    keyboard = new KeyboardSource({ onDisarm: () => controls.run('disarm', () => client.disarm()) });
    keyboard.attach();
    renderKeyHelp(document.getElementById('key-help'));
    const gamepad = new GamepadSource(globalThis.navigator, new MappingStore(layout.storage));
    mappingEditor = new MappingEditor(document.getElementById('mapping-body'), gamepad, gamepad.mappings);
    sticks = new StickView(document.getElementById('sticks'), document.getElementById('stick-text'));
    const padName = document.getElementById('pad-name');
    inputLoop = new InputLoop({
      gamepad,
      keyboard,
      send: (axes, buttons) => client.sendInput(axes, buttons),
      onSnapshot: (snap, source) => {
        sticks.set(snap, source);
        const label = gamepad.pad
          ? `${gamepad.pad.id}${gamepad.pad.mapping === 'standard' ? '' : ' (not standard mapping!)'}`
          : 'no gamepad (press one of its buttons): keyboard';
        if (padName.textContent !== label) padName.textContent = label;
      },
    });
    inputLoop.start();
  }

  // Alerts: the server's recent list on every (re)connect, then the live ones.
  let localAlertId = 0;
  const addLocalAlert = (severity, code, message) => {
    const t = client.telemetry;
    const elapsedMs = client.lastTelemetryRxMs === null ? 0 : performance.now() - client.lastTelemetryRxMs;
    alertStore.add({
      id: `local-${++localAlertId}`,
      severity,
      code,
      message,
      t_mono_ns: (t?.t_mono_ns ?? 0) + elapsedMs * 1e6,
      t_utc_us: Date.now() * 1000,
    });
    alertView.render();
  };
  const videoPanel = new VideoPanel(document.getElementById('video-panel'), client);
  const perceptionEl = document.getElementById('perception-controls');
  const perception = perceptionEl ? new PerceptionControls(perceptionEl, client, fetchJson) : null;
  const recordBtn = document.getElementById('record-btn');
  const recording = new RecordButton(recordBtn, client, () => videoPanel.main.camera?.id ?? null);
  const requestStatus = document.getElementById('request-status');
  const say = (text, level) => {
    if (controls !== null) controls.say(text, level);
    else if (requestStatus !== null) {
      requestStatus.textContent = text;
      requestStatus.dataset.level = level;
    }
  };
  layout.attachVideo(videoPanel, say);
  // The photosphere: its panel (the pilot's sweep, everyone's progress and past photospheres,
  // the viewer), opened from the tool on the video.
  const sphere = new PhotospherePanel(document, client, {
    canCommand: () => role === 'pilot' && client.isPilot && client.isOpen,
    strip: document.getElementById('photosphere-strip'),
    observer: role !== 'pilot',
  });
  layout.panels.add({ id: 'photosphere', title: 'Photosphere', element: sphere.el, defaultOpen: false });
  layout.togglePanelTool('photosphere');
  client.addEventListener('state', () => sphere.render());
  const requestBtn = document.getElementById('request-pilot');
  if (requestBtn !== null) {
    // Granted: this page reloads as the pilot view, keeping the other query parameters.
    const openPilotView = () => {
      const next = new URLSearchParams(location.search);
      next.delete('role');
      next.set('name', client.name);
      location.assign(`/?${next.toString()}`);
    };
    new PilotRequest(requestBtn, client, say, openPilotView);
  }
  // Who asked to pilot (everyone) and the pilot's Grant / Deny prompt over the video.
  new HandoverView(document, client, say);
  client.addEventListener('alert', (e) => {
    if (alertStore.add(e.detail)) alertView.render();
  });
  // The alerts in force as banners over the video, with sound and the pilot's acknowledgement.
  const alertBanner = new AlertBanner(document.getElementById('alert-slot'), client, {
    canAck: () => role === 'pilot' && client.isPilot,
    fetchJson,
  });
  // The instructor's faults: a panel of its own, only when the server runs its simulator.
  if (role === 'pilot') {
    const instructor = new InstructorPanel(document, client, fetchJson,
      () => videoPanel.cameras.map((c) => c.id));
    instructor.load().then((available) => {
      if (!available) return;
      layout.panels.add({ id: 'instructor', title: 'Instructor (simulator faults)', element: instructor.el });
      client.addEventListener('alert', (e) => {
        if (e.detail.code === 'fault_injected' || e.detail.code === 'fault_cleared') instructor.refresh();
      });
      // What other consoles and scripts inject shows within a couple of seconds.
      setInterval(() => {
        if (layout.panels.isOpen('instructor')) instructor.refresh();
      }, 2000);
    });
  }
  client.addEventListener('welcome', () => {
    fetch('/api/v1/alerts', { cache: 'no-store' })
      .then((r) => (r.ok ? r.json() : []))
      .then((body) => {
        let added = false;
        for (const a of alertsFromResponse(body)) added = alertStore.add(a) || added;
        if (added) alertView.render();
      })
      .catch(() => {
        // The live alerts still arrive over the socket; the history is a convenience.
      });
  });
  let wasLost = false;
  client.addEventListener('link', (e) => {
    if (e.detail.link === 'lost') {
      wasLost = true;
      addLocalAlert('warning', 'console_link_lost', 'no connection to the vehicle');
    } else if (e.detail.link === 'connected' && wasLost) {
      wasLost = false;
      addLocalAlert('info', 'console_link_restored', 'connected to the vehicle again');
    }
  });
  client.addEventListener('problem', (e) => {
    if (e.detail.code === 'pilot_taken' && controls !== null) {
      controls.say(`pilot refused: ${e.detail.message}`, 'bad');
    } else if (e.detail.code === 'protocol_mismatch') {
      addLocalAlert('critical', 'protocol_mismatch', e.detail.message);
    }
  });

  let telemetryDirty = true;
  let hudDrawnMs = -Infinity;
  let hudShown = null;
  client.addEventListener('telemetry', (e) => {
    const t = e.detail;
    const pose = t.pose ?? {};
    history.add((t.t_mono_ns ?? 0) / 1e9, pose.x, pose.y, t.depth_m, t.position_valid !== false);
    telemetryDirty = true;
  });
  const resized = new ResizeObserver(() => {
    telemetryDirty = true;
  });
  for (const c of document.querySelectorAll('canvas')) resized.observe(c);
  document.getElementById('clear-track')?.addEventListener('click', () => {
    history.clear();
    telemetryDirty = true;
  });

  const frame = () => {
    const status = currentStatus(client.state, client.telemetry);
    const self = client.isPilot;
    const ageMs = client.telemetryAgeMs();
    const newest = alertStore.latestProminent(client.telemetry?.t_mono_ns ?? null);
    // What the alert banner shows in force (or a clearing notice) is not repeated in the status line.
    const prominentAlert = newest && (alertBanner.shows(newest) || newest.active === false) ? null : newest;
    alertBanner.tick();
    // The leak's own banner (with its acknowledgement) replaces the telemetry's fallback one.
    const barStatus = alertBanner.alerts.has('leak') ? { ...status, leak: false } : status;
    statusView.render({ link: client.link, telemetryAgeMs: ageMs, status: barStatus, self, prominentAlert });
    // Figures from a link that is down or silent are history: grey them out.
    document.body.classList.toggle('stale-data', client.link !== 'connected' || ageMs > 1000);
    if (controls !== null) controls.render({ self, status });
    const canCommand = role === 'pilot' && self && client.isOpen;
    thrusterPanel.setCanCommand(canCommand);
    paramsView.setCanCommand(canCommand);
    perception?.setCanCommand(canCommand);
    if (telemetryDirty) {
      telemetryDirty = false;
      const t = client.telemetry;
      if (t !== null) {
        telemetryView.render(t);
        thrusterPanel.render(t);
        const p = t.pose ?? {};
        hudModel.update(t);
        plot.set(p.x, p.y, p.yaw, t.position_valid !== false);
      }
      plot.draw();
      strip.draw();
    }
    // The HUD also shows ages and the recording state, which change without new telemetry.
    const now = performance.now();
    if (now - hudDrawnMs > 100 || hudModel.t !== hudShown) {
      hudDrawnMs = now;
      hudShown = hudModel.t;
      const lat = Number(videoPanel.main.el.dataset.latencyMs);
      hud.draw(status, {
        latencyMs: ageMs,
        videoLatencyMs: videoPanel.main.el.dataset.latencyMs === undefined ? NaN : lat,
        recording: recording.recording(),
      });
      layout.showInputNotice(inputLoop?.notice() ?? null);
      mappingEditor?.tick();
    }
    if (sticks !== null) sticks.draw();
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);

  client.start();
  // A handle for debugging from the developer tools; nothing in the page depends on it.
  window.scorpionConsole = { client, inputLoop, history, alertStore, alertBanner, keyboard, paramsView, layout };
}

guardConsole();
main();
