// The cockpit's frame: the dock's panels, the tool bar on the video, the picture-in-picture,
// the input notice and the H shortcut. Other modules add their own panel with
// layout.panels.add({id, title, element}) and their tool with layout.tools.register(tool, {onClick}).

import { CaliperTool } from './caliper-tool.js';
import { typingInto } from './keyboard.js';
import { PanelState, PanelSystem } from './panels.js';
import { PictureInPicture } from './pip.js';
import { SnapshotTool } from './snapshot-tool.js';
import { VideoToolbar } from './video-tools.js';
import { browserStorage } from './video.js';

/** The built-in panels, in dock order, and whether they are open on a first visit. */
export const BUILT_IN_PANELS = Object.freeze([
  { id: 'detections', title: 'Detections', defaultOpen: true },
  { id: 'thrusters', title: 'Thrusters', defaultOpen: true },
  { id: 'alerts', title: 'Alerts', defaultOpen: true },
  { id: 'telemetry', title: 'Telemetry', defaultOpen: false },
  { id: 'position', title: 'Position', defaultOpen: false },
  { id: 'overlays', title: 'Overlays', defaultOpen: false },
  { id: 'input', title: 'Input', defaultOpen: false },
  { id: 'mapping', title: 'Gamepad mapping', defaultOpen: false },
]);

export class CockpitLayout {
  constructor(doc, role) {
    this.doc = doc;
    this.role = role;
    this.storage = browserStorage();
    this.panels = new PanelSystem(doc.getElementById('dock'), doc.getElementById('panel-switches'),
      new PanelState(this.storage));
    for (const p of BUILT_IN_PANELS) {
      if (doc.getElementById(`panel-${p.id}`) !== null) this.panels.add(p);
    }
    this.tools = new VideoToolbar(doc.getElementById('video-tools'));
    this.togglePanelTool('detections');
    this.togglePanelTool('overlays');
    this.notice = doc.getElementById('input-notice');
    // The panel menu is a drop-down: a press anywhere else closes it, as menus do.
    const menu = doc.getElementById('panel-menu');
    doc.addEventListener('pointerdown', (e) => {
      if (menu?.open && !menu.contains(e.target)) menu.open = false;
    });
    doc.defaultView.addEventListener('keydown', (e) => {
      if (e.code !== 'KeyH' || typingInto(e.target) || e.ctrlKey || e.metaKey || e.altKey) return;
      this.setVideoOnly(!doc.body.classList.contains('video-only'));
    });
  }

  // A tool bar button that opens and closes a panel, pressed while the panel is open.
  togglePanelTool(id) {
    if (!this.panels.panels.has(id)) return;
    const b = this.tools.register(id, { onClick: () => this.panels.toggle(id), title: `open or close ${id}` });
    const show = () => b.setAttribute('aria-pressed', String(this.panels.isShown(id)));
    this.panels.panels.get(id).box.addEventListener('change', show);
    b.addEventListener('click', show);
    this.panels.panels.get(id).el.querySelector('.panel-close')?.addEventListener('click', show);
    show();
  }

  setVideoOnly(on) {
    this.doc.body.classList.toggle('video-only', on);
  }

  /** The video's parts once the panel exists: the inset, swap on double click, the snapshot. */
  attachVideo(videoPanel, say) {
    this.pip = new PictureInPicture(this.doc.getElementById('video-small'), this.doc.getElementById('video-stage'), {
      storage: this.storage,
      onSwap: () => videoPanel.swap(),
    });
    const snapshot = new SnapshotTool(videoPanel.main, say);
    this.tools.register('snapshot', { onClick: () => snapshot.take(), title: 'save the main view as a PNG' });
    // The caliper: freezes the main view and measures on that frame (pilot and observer).
    this.caliper = new CaliperTool(this.doc, videoPanel.main, { say });
    this.caliper.attach(this.tools.register('measure', {
      onClick: () => this.caliper.toggle(),
      title: 'freeze the picture and measure lengths on it (Esc: back to live)',
    }));
  }

  /** Says over the video why input stopped; null hides it. */
  showInputNotice(text) {
    if (this.notice === null) return;
    const hidden = text === null;
    if (this.notice.hidden !== hidden) this.notice.hidden = hidden;
    if (!hidden && this.notice.textContent !== text) this.notice.textContent = text;
  }
}
