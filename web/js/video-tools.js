// The tool bar on the video: a named button per tool (snapshot, record, measure, photosphere,
// detection list). A module that provides a tool registers its handler; until then the button
// stays disabled and says nobody provides it.

export class VideoToolbar {
  constructor(bar) {
    this.bar = bar;
    this.tools = new Map();
    for (const b of bar.querySelectorAll('button[data-tool]')) {
      this.tools.set(b.dataset.tool, b);
      if (!b.dataset.owned) {
        b.disabled = true;
        b.title = `${b.textContent.trim()}: not available in this build`;
      }
    }
  }

  /** The button of `tool` (created at the end of the bar if the page has none). */
  button(tool, label = tool) {
    let b = this.tools.get(tool);
    if (b === undefined) {
      b = this.bar.ownerDocument.createElement('button');
      b.type = 'button';
      b.className = 'tool';
      b.dataset.tool = tool;
      b.textContent = label;
      this.bar.append(b);
      this.tools.set(tool, b);
    }
    return b;
  }

  /** Gives `tool` its handler; returns the button so the module can show its own state on it. */
  register(tool, { onClick, title = null, label = null }) {
    const b = this.button(tool, label ?? tool);
    if (b.dataset.owned) throw new Error(`tool "${tool}" has a handler already: one module owns each tool`);
    b.dataset.owned = 'true';
    b.disabled = false;
    if (label !== null) b.textContent = label;
    b.title = title ?? b.textContent.trim();
    b.addEventListener('click', (e) => {
      b.blur();
      onClick(e);
    });
    return b;
  }
}
