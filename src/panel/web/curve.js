// SPDX-License-Identifier: MIT
// The Falloff Curve editor: Blender 2.79's curve-widget gestures (docs/panel.md). Every
// curve operation (insert, move with group clamping, sorting, snapping, removing doubles,
// handles, the 257-entry table) runs in the library on the server (/api/curve); this file
// only turns the mouse into requests and draws what comes back.

const PICK = 14, ON_CURVE = 8, MARGIN = 6;
let serial = 0;

export function curveEditor(api, getLamp, schemaField) {
  const wrap = document.createElement('div');
  const canvas = document.createElement('canvas');
  canvas.className = 'curve';
  canvas.width = 320;
  canvas.height = 160;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'application');
  canvas.setAttribute('aria-label', 'Falloff Curve');
  const tools = document.createElement('div');
  tools.className = 'tools';
  wrap.append(canvas, tools);
  const ctx = canvas.getContext('2d');
  let curve = null, selected = [], view = { xmin: 0, xmax: 1, ymin: 0, ymax: 1 };
  let drag = null, busy = false, pending = null;

  const W = () => canvas.width - 2 * MARGIN, H = () => canvas.height - 2 * MARGIN;
  const px = (x) => MARGIN + (x - view.xmin) / (view.xmax - view.xmin) * W();
  const py = (y) => canvas.height - MARGIN - (y - view.ymin) / (view.ymax - view.ymin) * H();
  const cx = (p) => view.xmin + (p - MARGIN) / W() * (view.xmax - view.xmin);
  const cy = (p) => view.ymin + (canvas.height - MARGIN - p) / H() * (view.ymax - view.ymin);

  function publish() {
    canvas.dataset.view = JSON.stringify({ ...view, margin: MARGIN, width: canvas.width, height: canvas.height });
    canvas.dataset.points = JSON.stringify(curve ? curve.points : []);
    canvas.dataset.selected = JSON.stringify(selected);
  }

  function draw() {
    const w = canvas.width, h = canvas.height;
    ctx.fillStyle = 'rgb(122,122,122)';
    ctx.fillRect(0, 0, w, h);
    ctx.fillStyle = 'rgb(153,153,153)';               // the clip rectangle
    ctx.fillRect(px(0), py(1), px(1) - px(0), py(0) - py(1));
    ctx.lineWidth = 1;
    for (let g = 0; g <= 4; g++) {                     // 0.25 grid
      ctx.strokeStyle = g % 4 ? 'rgb(137,137,137)' : 'rgb(129,129,129)';
      const t = g / 4;
      ctx.beginPath();
      ctx.moveTo(px(t) + 0.5, 0); ctx.lineTo(px(t) + 0.5, h);
      ctx.moveTo(0, py(t) + 0.5); ctx.lineTo(w, py(t) + 0.5);
      ctx.stroke();
    }
    if (!curve) return;
    ctx.strokeStyle = 'rgb(25,25,25)';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    const n = curve.table.length, x0 = curve.table_min, x1 = curve.table_max;
    const first = [x0, curve.table[0]], last = [x1, curve.table[n - 1]];
    // Outside the table: horizontal, or along the end directions (as the library evaluates).
    const far = 1000;
    if (curve.extend === 'HORIZONTAL') ctx.moveTo(px(x0 - far), py(first[1]));
    else ctx.moveTo(px(x0 + curve.ext_in[0] * far), py(first[1] + curve.ext_in[1] * far));
    for (let i = 0; i < n; i++) ctx.lineTo(px(x0 + (x1 - x0) * i / (n - 1)), py(curve.table[i]));
    if (curve.extend === 'HORIZONTAL') ctx.lineTo(px(x1 + far), py(last[1]));
    else ctx.lineTo(px(x1 - curve.ext_out[0] * far), py(last[1] - curve.ext_out[1] * far));
    ctx.stroke();
    curve.points.forEach(([x, y], i) => {             // Blender: selected white, others black
      ctx.fillStyle = 'rgb(25,25,25)';
      ctx.fillRect(Math.round(px(x)) - 3, Math.round(py(y)) - 3, 7, 7);
      ctx.fillStyle = selected[i] ? 'rgb(255,255,255)' : 'rgb(0,0,0)';
      ctx.fillRect(Math.round(px(x)) - 2, Math.round(py(y)) - 2, 5, 5);
    });
    publish();
  }

  function take(c) {
    curve = c;
    selected = c.selected ? c.selected.slice() : curve.points.map((_, i) => selected[i] || false);
    draw();
  }

  // One request in flight; while it runs, only the newest next one waits (latest wins).
  async function send(body) {
    if (busy) { pending = body; return; }
    busy = true;
    try {
      const r = await api('/api/curve', { lamp: getLamp(), points: curve.points,
        handle_types: curve.handle_types, selected, extend: curve.extend, use_clip: curve.use_clip, ...body });
      if (r.curve) take(r.curve);
      if (r.state) wrap.dispatchEvent(new CustomEvent('state', { detail: r.state }));
    } finally {
      busy = false;
      if (pending) { const b = pending; pending = null; send(b); }
    }
  }

  function mouse(e) {
    const r = canvas.getBoundingClientRect();
    return [(e.clientX - r.left) * canvas.width / r.width, (e.clientY - r.top) * canvas.height / r.height];
  }

  function nearest(mx, my) {
    let best = -1, bd = PICK * PICK;
    curve.points.forEach(([x, y], i) => {
      const d = (px(x) - mx) ** 2 + (py(y) - my) ** 2;
      if (d < bd) { bd = d; best = i; }
    });
    return best;
  }

  function nearCurve(mx, my) {
    const n = curve.table.length;
    for (let i = 0; i + 1 < n; i++) {
      const ax = px(curve.table_min + (curve.table_max - curve.table_min) * i / (n - 1)), ay = py(curve.table[i]);
      const bx = px(curve.table_min + (curve.table_max - curve.table_min) * (i + 1) / (n - 1)), by = py(curve.table[i + 1]);
      const dx = bx - ax, dy = by - ay, L = dx * dx + dy * dy || 1;
      const t = Math.max(0, Math.min(1, ((mx - ax) * dx + (my - ay) * dy) / L));
      if ((ax + t * dx - mx) ** 2 + (ay + t * dy - my) ** 2 < ON_CURVE * ON_CURVE) return true;
    }
    return false;
  }

  canvas.addEventListener('pointerdown', async (e) => {
    if (!curve || e.button !== 0) return;
    canvas.focus();
    canvas.setPointerCapture(e.pointerId);
    const [mx, my] = mouse(e);
    const group = `curve${++serial}`;
    let hit = e.ctrlKey ? -1 : nearest(mx, my);
    if (hit < 0 && (e.ctrlKey || nearCurve(mx, my))) {
      // Insert at the mouse (not projected onto the curve); it becomes the dragged point.
      drag = { mx, my, group, moved: false, pan: false, wait: true };
      busy = true;
      try {
        const r = await api('/api/curve', { lamp: getLamp(), op: 'insert', x: cx(mx), y: cy(my),
          points: curve.points, handle_types: curve.handle_types, selected, extend: curve.extend,
          use_clip: curve.use_clip, group });
        take(r.curve);
        if (r.state) wrap.dispatchEvent(new CustomEvent('state', { detail: r.state }));
      } finally { busy = false; }
      drag.start = curve.points.map((p) => p.slice());
      drag.startSel = selected.slice();
      drag.wait = false;
      return;
    }
    if (hit >= 0) {
      if (e.shiftKey) selected[hit] = !selected[hit];
      else { selected = selected.map(() => false); selected[hit] = true; }
      draw();
      drag = { mx, my, group, moved: false, pan: false, hit, start: curve.points.map((p) => p.slice()), startSel: selected.slice() };
    } else {
      drag = { mx, my, group, moved: false, pan: true, view: { ...view } };
    }
  });

  canvas.addEventListener('pointermove', (e) => {
    if (!drag || drag.wait) return;
    const [mx, my] = mouse(e);
    const ddx = (mx - drag.mx) / W() * (view.xmax - view.xmin), ddy = -(my - drag.my) / H() * (view.ymax - view.ymin);
    if (drag.pan) {
      view = { xmin: drag.view.xmin - ddx, xmax: drag.view.xmax - ddx, ymin: drag.view.ymin - ddy, ymax: drag.view.ymax - ddy };
      draw();
      return;
    }
    const far = Math.hypot(mx - drag.mx, my - drag.my) > 3;
    if (!far && !drag.moved) return;
    drag.moved = true;
    const f = e.shiftKey ? 0.05 : 1;
    // The press-time points plus the whole mouse delta: the server snaps and clamps.
    send({ op: 'move', points: drag.start, selected: drag.startSel, dx: ddx * f, dy: ddy * f,
           snap: e.ctrlKey && far, group: drag.group });
  });

  canvas.addEventListener('pointerup', async () => {
    if (!drag) return;
    const d = drag;
    drag = null;
    if (d.pan) return;
    if (!d.moved) return;
    while (busy) await new Promise((r) => setTimeout(r, 5));
    send({ op: 'release', group: d.group });
  });

  canvas.addEventListener('keydown', (e) => {
    if (!curve) return;
    if (e.key === 'Delete' || e.key === 'x' || e.key === 'X') { e.preventDefault(); send({ op: 'remove' }); }
    if (e.key === 'Escape' && drag && drag.start) {
      const d = drag; drag = null;
      send({ op: 'changed', points: d.start, selected: d.startSel, group: d.group });
    }
  });

  function button(label, fn) {
    const b = document.createElement('button');
    b.textContent = label;
    b.setAttribute('aria-label', label);
    b.addEventListener('click', fn);
    tools.append(b);
    return b;
  }
  button('Zoom In', () => { zoom(0.8); });
  button('Zoom Out', () => { zoom(1.25); });
  button('Reset View', () => { view = { xmin: 0, xmax: 1, ymin: 0, ymax: 1 }; draw(); });
  button('Delete Points', () => send({ op: 'remove' }));
  for (const h of schemaField.handle_types)
    button(`${h.label} Handle`, () => {
      send({ op: 'changed', handle_types: curve.handle_types.map((t, i) => (selected[i] ? h.value : t)) });
    });
  const ext = document.createElement('select');
  ext.setAttribute('aria-label', 'Extend');
  for (const o of schemaField.extend) { const op = document.createElement('option'); op.value = o.value; op.textContent = o.label; ext.append(op); }
  ext.addEventListener('change', () => send({ op: 'changed', extend: ext.value }));
  tools.append(ext);
  button('Reset Curve', () => send({ op: 'reset' }));

  function zoom(k) {
    // Blender: never out past the clipping rectangle.
    const mx = (view.xmin + view.xmax) / 2, my = (view.ymin + view.ymax) / 2;
    let hw = (view.xmax - view.xmin) / 2 * k, hh = (view.ymax - view.ymin) / 2 * k;
    hw = Math.min(hw, 0.5); hh = Math.min(hh, 0.5);
    view = { xmin: mx - hw, xmax: mx + hw, ymin: my - hh, ymax: my + hh };
    draw();
  }

  return {
    el: wrap,
    set(c) {
      if (drag || busy) return;
      const same = curve && JSON.stringify(curve.points) === JSON.stringify(c.points);
      const keep = same ? selected : c.points.map(() => false);
      curve = c;
      selected = keep;
      ext.value = c.extend;
      draw();
    },
  };
}
