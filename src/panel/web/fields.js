// SPDX-License-Identifier: MIT
// Blender-like controls built from the server's schema (/api/schema): number fields and
// sliders (drag, Ctrl snaps, Shift is finer, Esc cancels, double-click or Enter types,
// Backspace resets to the new-lamp default), toggles, menus, button rows, colour swatches.

let dragSerial = 0;

function clamp(v, lo, hi) { return Math.min(hi, Math.max(lo, v)); }

function format(f, v) {
  return f.kind === 'int' ? String(Math.round(v)) : Number(v).toFixed(f.decimals || 3);
}

// The Ctrl-drag snap of Blender's number fields: by the soft range's size.
function snapStep(f) {
  const r = f.soft_max - f.soft_min;
  return r < 2.1 ? 0.1 : r < 21 ? 1 : 10;
}

export function numberField(f, onChange) {
  // JSON has no infinity: an unbounded hard maximum comes as null.
  f = { ...f, max: f.max ?? Infinity, min: f.min ?? -Infinity };
  const el = document.createElement('div');
  el.className = 'num' + (f.widget === 'slider' ? ' slider' : '');
  el.tabIndex = 0;
  el.setAttribute('role', 'slider');
  el.setAttribute('aria-label', f.label);
  el.setAttribute('aria-valuemin', String(f.soft_min));
  el.setAttribute('aria-valuemax', String(f.soft_max));
  el.title = `${f.tip}\n--set ${f.set}\nrange ${f.soft_min} … ${f.soft_max}; default ${f.default}`;
  const fill = document.createElement('div');
  fill.className = 'fill';
  const text = document.createElement('span');
  el.append(fill, text);
  let value = f.default, drag = null, editing = false;

  function show(v) {
    text.textContent = `${f.label}: ${format(f, v)}`;
    el.setAttribute('aria-valuenow', String(v));
    el.dataset.value = String(v);
    fill.style.width = `${100 * clamp((v - f.soft_min) / (f.soft_max - f.soft_min || 1), 0, 1)}%`;
  }
  function set(v) { if (!drag && !editing) { value = v; show(v); } }

  function type() {
    editing = true;
    const input = document.createElement('input');
    input.setAttribute('aria-label', f.label);
    input.value = format(f, value);
    text.replaceWith(input);
    input.focus();
    input.select();
    const done = (commit) => {
      if (!editing) return;
      editing = false;
      input.replaceWith(text);
      const v = Number(input.value);
      if (commit && input.value.trim() !== '' && Number.isFinite(v)) {
        value = clamp(v, f.min, f.max);
        show(value);
        onChange(value, null);
      } else show(value);
      el.focus();
    };
    input.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Enter') done(true);
      if (e.key === 'Escape') done(false);
    });
    input.addEventListener('blur', () => done(true));
  }

  el.addEventListener('pointerdown', (e) => {
    if (editing || e.button !== 0) return;
    el.setPointerCapture(e.pointerId);
    drag = { x: e.clientX, start: value, acc: 0, moved: false, group: `drag${++dragSerial}` };
  });
  el.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x;
    drag.x = e.clientX;
    if (!drag.moved && Math.abs(dx) < 1) return;
    drag.moved = true;
    drag.acc += dx * f.step * (e.shiftKey ? 0.1 : 1);
    let v = drag.start + drag.acc;
    if (e.ctrlKey) { const s = snapStep(f) / (e.shiftKey ? 10 : 1); v = Math.round(v / s) * s; }
    v = clamp(v, Math.max(f.soft_min, f.min), Math.min(f.soft_max, f.max));
    if (f.kind === 'int') v = Math.round(v);
    if (v !== value) { value = v; show(v); onChange(v, drag.group); }
  });
  el.addEventListener('pointerup', () => {
    if (!drag) return;
    const d = drag;
    drag = null;
    if (!d.moved) type();
  });
  el.addEventListener('dblclick', (e) => { e.preventDefault(); if (!editing) type(); });
  el.addEventListener('keydown', (e) => {
    if (editing) return;
    if (e.key === 'Escape' && drag) {
      value = drag.start; drag = null; show(value); onChange(value, null);
    } else if (e.key === 'Enter') { e.preventDefault(); type(); }
    else if (e.key === 'Backspace') { e.preventDefault(); value = f.default; show(value); onChange(value, null); }
    else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      e.preventDefault();
      value = clamp(value + (e.key === 'ArrowLeft' ? -f.step : f.step), f.min, f.max);
      show(value); onChange(value, null);
    }
  });
  show(value);
  return { el, set };
}

export function toggleField(f, onChange) {
  const label = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.title = `${f.tip}\n--set ${f.set}`;
  label.append(box, document.createTextNode(' ' + f.label));
  // A two-valued enum as a toggle (2.49's Ray Shadow): on = the second name.
  const on = (v) => (f.kind === 'enum' ? v === f.options[1].value : Boolean(v)) !== f.inverted;
  box.addEventListener('change', () => {
    const c = box.checked !== f.inverted;
    onChange(f.kind === 'enum' ? f.options[c ? 1 : 0].value : c, null);
  });
  label.addEventListener('keydown', (e) => { if (e.key === 'Backspace') onChange(f.default, null); });
  return { el: label, set: (v) => { box.checked = on(v); } };
}

export function menuField(f, onChange) {
  const sel = document.createElement('select');
  sel.setAttribute('aria-label', f.label);
  sel.title = `${f.tip}\n--set ${f.set}`;
  for (const o of f.options) {
    const opt = document.createElement('option');
    opt.value = o.value;
    opt.textContent = o.label;
    sel.append(opt);
  }
  sel.addEventListener('change', () => onChange(sel.value, null));
  return { el: sel, set: (v) => { sel.value = v; } };
}

export function rowField(f, onChange) {
  const div = document.createElement('div');
  div.className = 'radios';
  div.setAttribute('role', 'radiogroup');
  div.setAttribute('aria-label', f.label);
  const buttons = f.options.map((o) => {
    const b = document.createElement('button');
    b.setAttribute('role', 'radio');
    b.textContent = o.label;
    b.addEventListener('click', () => onChange(o.value, null));
    div.append(b);
    return [o.value, b];
  });
  return { el: div, set: (v) => { for (const [val, b] of buttons) b.setAttribute('aria-checked', String(val === v)); } };
}

const hex = (c) => Math.round(clamp(c, 0, 1) * 255).toString(16).padStart(2, '0');

export function colorField(f, onChange) {
  const input = document.createElement('input');
  input.type = 'color';
  input.setAttribute('aria-label', f.label);
  input.title = `${f.tip}\n--set ${f.set}`;
  input.addEventListener('input', () => {
    const v = input.value;
    onChange([1, 3, 5].map((i) => parseInt(v.substr(i, 2), 16) / 255), `color${f.key}`);
  });
  input.addEventListener('keydown', (e) => { if (e.key === 'Backspace') onChange(f.default, null); });
  return { el: input, set: (v) => { input.value = '#' + v.map(hex).join(''); } };
}

// "key=A|B;other!=C": every clause must hold for the lamp's values.
export function shown(showIf, values) {
  if (!showIf) return true;
  return showIf.split(';').every((clause) => {
    const neg = clause.includes('!=');
    const [k, list] = clause.split(neg ? '!=' : '=');
    const hit = list.split('|').includes(String(values[k]));
    return neg ? !hit : hit;
  });
}
