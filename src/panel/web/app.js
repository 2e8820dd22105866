// SPDX-License-Identifier: MIT
// The Lamp panel page (docs/panel.md). Plain ES modules, no build step; the server is the
// source of truth for values, ranges (/api/schema), the curve maths and the image.
import { numberField, toggleField, menuField, rowField, colorField, shown } from './fields.js';
import { curveEditor } from './curve.js';
import { drawViews, drawPlot } from './views.js';

const token = new URLSearchParams(location.search).get('token') || '';
const $ = (id) => document.getElementById(id);

async function api(path, body) {
  const init = { headers: { 'X-Lucerna-Token': token } };
  if (body !== undefined) {
    init.method = 'POST';
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const r = await fetch(path, init);
  const json = await r.json();
  if (!r.ok) { status(json.error || `HTTP ${r.status}`, true); throw new Error(json.error); }
  return json;
}

function status(text, bad) {
  $('status').textContent = text;
  $('status').style.color = bad ? '#f88' : '#9c9';
}

let schema = null, state = null, lamp = null;
const controls = new Map(); // key -> { set, row }
let curve = null;

// Latest value wins: one /api/set in flight per key, the newest waiting behind it.
const inflight = new Map();
async function edit(key, value, group) {
  const q = inflight.get(key);
  if (q) { q.next = { value, group }; return; }
  const job = { next: null };
  inflight.set(key, job);
  let v = { value, group };
  try {
    while (v) {
      try { applyState(await api('/api/set', { lamp, key, value: v.value, group: v.group || undefined })); } catch (e) { /* shown */ }
      v = job.next;
      job.next = null;
    }
  } finally { inflight.delete(key); }
}

function build() {
  const panels = $('panels');
  panels.textContent = '';
  const byPanel = new Map();
  for (const f of schema.fields) {
    if (!byPanel.has(f.panel)) byPanel.set(f.panel, []);
    byPanel.get(f.panel).push(f);
  }
  for (const [name, fields] of byPanel) {
    const sec = document.createElement('section');
    sec.className = 'panel';
    sec.setAttribute('aria-label', name);
    const h = document.createElement('h2');
    h.textContent = name;
    sec.append(h);
    fields.sort((a, b) => a.order - b.order);
    for (const f of fields) {
      const row = document.createElement('div');
      row.className = 'row';
      const onChange = (v, group) => edit(f.key, v, group);
      let c;
      if (f.widget === 'number' || f.widget === 'slider') c = numberField(f, onChange);
      else if (f.widget === 'toggle') c = toggleField(f, onChange);
      else if (f.widget === 'menu') c = menuField(f, onChange);
      else if (f.widget === 'row') c = rowField(f, onChange);
      else if (f.widget === 'color') c = colorField(f, onChange);
      else if (f.widget === 'curve') {
        c = curve = curveEditor(api, () => lamp, f);
        c.el.addEventListener('state', (e) => applyState(e.detail));
      }
      if (f.widget === 'menu' || f.widget === 'row' || f.widget === 'color') {
        const l = document.createElement('span');
        l.className = 'label';
        l.textContent = f.label;
        row.append(l);
      }
      row.append(c.el);
      sec.append(row);
      controls.set(f.key, { set: c.set, row });
    }
    panels.append(sec);
  }
}

async function refreshPlot() {
  const l = state.lamps.find((x) => x.name === lamp);
  if (!l) return drawPlot($('plot'), null);
  const d = l.values.distance;
  const data = await api(`/api/falloff?lamp=${encodeURIComponent(lamp)}&n=241&rmax=${2 * d}`);
  drawPlot($('plot'), data);
}

function applyState(s) {
  state = s;
  $('file').textContent = s.file;
  $('error').hidden = !s.error;
  $('error').textContent = s.error || '';
  $('undo').disabled = !s.can_undo;
  $('redo').disabled = !s.can_redo;
  const sel = $('lamp');
  const names = s.lamps.map((l) => l.name);
  if ([...sel.options].map((o) => o.value).join('\n') !== names.join('\n')) {
    sel.textContent = '';
    for (const n of names) { const o = document.createElement('option'); o.value = o.textContent = n; sel.append(o); }
  }
  if (!names.includes(lamp)) lamp = names[0] || null;
  sel.value = lamp;
  const l = s.lamps.find((x) => x.name === lamp);
  document.body.dataset.rev = String(s.rev);
  if (l) {
    for (const [key, c] of controls) {
      const f = schema.fields.find((x) => x.key === key);
      c.row.hidden = !f.types.includes(l.values.type) || !shown(f.show_if, l.values);
      c.set(l.values[key]);
    }
    // A panel with no control for this lamp type (Spot Shape for a point lamp) is hidden.
    for (const sec of $('panels').children) sec.hidden = ![...sec.querySelectorAll('.row')].some((r) => !r.hidden);
  }
  $('sets').textContent = s.sets.map((x) => `--set '${x}'`).join(' \\\n');
  drawViews($('top'), [0, 1], s, lamp);
  drawViews($('side'), [0, 2], s, lamp);
  refreshPlot();
}

// Frames: fetch only the newest, one at a time.
let fetching = false, wanted = false;
async function fetchFrame() {
  if (fetching) { wanted = true; return; }
  fetching = true;
  try {
    do {
      wanted = false;
      const r = await fetch(`/api/frame?token=${token}`);
      if (!r.ok) break;
      const w = +r.headers.get('X-Width'), h = +r.headers.get('X-Height');
      const pass = r.headers.get('X-Pass'), gen = r.headers.get('X-Gen'), ms = r.headers.get('X-Ms');
      const bytes = new Uint8ClampedArray(await r.arrayBuffer());
      const img = new ImageData(bytes, w, h);
      const canvas = $('preview');
      const [p, n] = pass.split('/').map(Number);
      if (p === n && (canvas.width !== w || canvas.height !== h)) { canvas.width = w; canvas.height = h; }
      const ctx = canvas.getContext('2d');
      if (w === canvas.width && h === canvas.height) ctx.putImageData(img, 0, 0);
      else {
        const tmp = new OffscreenCanvas(w, h);
        tmp.getContext('2d').putImageData(img, 0, 0);
        ctx.imageSmoothingEnabled = false;
        ctx.drawImage(tmp, 0, 0, canvas.width, canvas.height);
      }
      canvas.dataset.gen = gen;
      canvas.dataset.pass = pass;
      $('passinfo').textContent = `pass ${pass}: ${w}×${h} in ${(+ms).toFixed(0)} ms`;
    } while (wanted);
  } finally { fetching = false; }
}

async function main() {
  schema = await api('/api/schema');
  build();
  applyState(await api('/api/state'));
  $('lamp').addEventListener('change', () => { lamp = $('lamp').value; applyState(state); });
  const undo = async () => applyState(await api('/api/undo', {}));
  const redo = async () => applyState(await api('/api/redo', {}));
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);
  $('save').addEventListener('click', async () => {
    const r = await api('/api/save', {});
    applyState(r.state);
    status(`saved ${r.saved} (${r.bytes} bytes)`);
  });
  $('saveas').addEventListener('click', () => { $('sets').hidden = !$('sets').hidden; });
  $('render').addEventListener('click', async () => {
    status('rendering…');
    const r = await api('/api/render', {});
    status(`wrote ${r.written} in ${(r.ms / 1000).toFixed(2)} s`);
  });
  document.addEventListener('keydown', (e) => {
    if ((e.ctrlKey || e.metaKey) && (e.key === 'z' || e.key === 'Z')) {
      e.preventDefault();
      (e.shiftKey ? redo : undo)().catch(() => {});
    }
  });
  const events = new EventSource(`/api/events?token=${token}`);
  events.addEventListener('state', async () => { applyState(await api('/api/state')); });
  events.addEventListener('frame', () => fetchFrame());
  document.body.dataset.ready = 'true';
}

main().catch((e) => status(String(e), true));
