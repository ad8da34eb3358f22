// The cockpit's layout rule, shared by the browser tests: the top bar, the video panel and every
// open panel of the dock lie inside the viewport and none overlaps another.

// Every pair of boxes that overlaps among the cockpit's parts: the video panel, each open
// panel of the dock, and the top bar (the inset and the tool bar lie on the video on purpose,
// and are checked to stay inside it), and any part of a panel that pokes out of the viewport.
export function layoutProblems(page) {
  return page.evaluate(() => {
    const boxes = [];
    const add = (el, name) => {
      const r = el?.getBoundingClientRect();
      if (r && r.width > 0 && r.height > 0) boxes.push({ name, x0: r.left, y0: r.top, x1: r.right, y1: r.bottom });
    };
    add(document.querySelector('.topbar'), 'top bar');
    add(document.getElementById('video-panel'), 'video panel');
    document.querySelectorAll('#dock > .dock-panel').forEach((el) => add(el, el.id));
    const out = [];
    for (let i = 0; i < boxes.length; i++) {
      const a = boxes[i];
      if (a.x0 < -0.5 || a.y0 < -0.5 || a.x1 > window.innerWidth + 0.5 || a.y1 > window.innerHeight + 0.5) {
        out.push(`${a.name} is not inside the ${window.innerWidth}x${window.innerHeight} viewport`);
      }
      for (let j = i + 1; j < boxes.length; j++) {
        const b = boxes[j];
        const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0);
        const h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
        if (w > 0.5 && h > 0.5) out.push(`${a.name} and ${b.name} overlap by ${w.toFixed(0)}x${h.toFixed(0)} px`);
      }
    }
    const video = boxes.find((x) => x.name === 'video panel');
    for (const id of ['video-small', 'video-tools']) {
      const r = document.getElementById(id)?.getBoundingClientRect();
      if (!r || r.width === 0 || !video) continue;
      if (r.left < video.x0 - 0.5 || r.top < video.y0 - 0.5 || r.right > video.x1 + 0.5 || r.bottom > video.y1 + 0.5) {
        out.push(`${id} is not inside the video panel`);
      }
    }
    // Nothing needs scrolling: the page is exactly the window.
    const doc = document.documentElement;
    if (doc.scrollWidth > window.innerWidth || doc.scrollHeight > window.innerHeight) {
      out.push(`the page is ${doc.scrollWidth}x${doc.scrollHeight}, larger than its ${window.innerWidth}x${window.innerHeight} window`);
    }
    const d = document.getElementById('detections').getBoundingClientRect();
    if (d.right > window.innerWidth + 0.5) out.push(`the detection list ends at ${d.right} px of ${window.innerWidth}`);
    return out;
  });
}
