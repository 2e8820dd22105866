// SPDX-License-Identifier: MIT
// The top and side views (objects' bounds, lamps as circled dots, the dotted Sphere circle
// of radius Dist) and the falloff plot (the real lamp code's numbers from /api/falloff).

export function drawViews(canvas, axes, state, lampName) {
  const ctx = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  ctx.fillStyle = 'rgb(71,71,71)';
  ctx.fillRect(0, 0, w, h);
  const [a, b] = axes;
  let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  const grow = (p, r = 0) => {
    lo = [Math.min(lo[0], p[a] - r), Math.min(lo[1], p[b] - r)];
    hi = [Math.max(hi[0], p[a] + r), Math.max(hi[1], p[b] + r)];
  };
  for (const o of state.objects) { grow(o.min); grow(o.max); }
  for (const l of state.lamps) grow(l.location, l.values.use_sphere ? l.values.distance : 0);
  if (!isFinite(lo[0])) { lo = [-1, -1]; hi = [1, 1]; }
  const s = Math.min((w - 20) / (hi[0] - lo[0] || 1), (h - 20) / (hi[1] - lo[1] || 1));
  const X = (v) => 10 + (v - lo[0]) * s + ((w - 20) - (hi[0] - lo[0]) * s) / 2;
  const Y = (v) => h - 10 - (v - lo[1]) * s - ((h - 20) - (hi[1] - lo[1]) * s) / 2;
  ctx.strokeStyle = 'rgb(20,20,20)';
  for (const o of state.objects) {
    ctx.strokeRect(X(o.min[a]) + 0.5, Y(o.max[b]) + 0.5, Math.max(1, (o.max[a] - o.min[a]) * s), Math.max(1, (o.max[b] - o.min[b]) * s));
  }
  let circle = false;
  for (const l of state.lamps) {
    const x = X(l.location[a]), y = Y(l.location[b]);
    const sel = l.name === lampName;
    ctx.fillStyle = ctx.strokeStyle = sel ? 'rgb(255,170,64)' : 'rgb(0,0,0)';
    ctx.beginPath(); ctx.arc(x, y, 3, 0, 2 * Math.PI); ctx.fill();
    ctx.setLineDash([2, 2]);
    ctx.beginPath(); ctx.arc(x, y, 9, 0, 2 * Math.PI); ctx.stroke();
    if (l.values.shadow_method === 'RAY_SHADOW') { ctx.beginPath(); ctx.arc(x, y, 12, 0, 2 * Math.PI); ctx.stroke(); }
    if (l.values.use_sphere) {            // Blender's dotted Sphere: radius Dist, in the world
      ctx.setLineDash([1, 3]);
      ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(x, y, l.values.distance * s, 0, 2 * Math.PI); ctx.stroke();
      ctx.lineWidth = 1;
      if (sel) circle = true;
    }
    ctx.setLineDash([]);
  }
  canvas.dataset.sphereCircle = circle ? 'true' : 'false';
}

export function drawPlot(canvas, data) {
  const ctx = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height, m = 28;
  ctx.fillStyle = 'rgb(71,71,71)';
  ctx.fillRect(0, 0, w, h);
  if (!data) return;
  const rmax = data.r[data.r.length - 1];
  const X = (r) => m + r / rmax * (w - 2 * m), Y = (v) => h - m - v * (h - 2 * m);
  ctx.strokeStyle = 'rgb(110,110,110)';
  ctx.strokeRect(m + 0.5, Y(1) + 0.5, w - 2 * m, h - 2 * m);
  ctx.fillStyle = '#ddd';
  ctx.font = '11px sans-serif';
  ctx.fillText('Light decays: visibility against distance', m, 14);
  ctx.fillText('0', m - 4, h - m + 14);
  ctx.fillText(String(+rmax.toFixed(2)), w - m - 20, h - m + 14);
  ctx.fillText('1', m - 12, Y(1) + 4);
  if (data.use_sphere) {                  // the Sphere's cut: no light past Dist
    ctx.fillStyle = 'rgba(200,60,60,0.25)';
    ctx.fillRect(X(data.distance), Y(1), w - m - X(data.distance), h - 2 * m);
  }
  ctx.strokeStyle = 'rgb(230,230,120)';
  ctx.setLineDash([4, 3]);
  ctx.beginPath(); ctx.moveTo(X(data.distance) + 0.5, Y(1)); ctx.lineTo(X(data.distance) + 0.5, Y(0)); ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = 'rgb(230,230,120)';
  ctx.fillText(`Dist ${+data.distance.toFixed(3)}`, X(data.distance) + 4, Y(1) + 12);
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  data.r.forEach((r, i) => (i ? ctx.lineTo(X(r), Y(data.v[i])) : ctx.moveTo(X(r), Y(data.v[i]))));
  ctx.stroke();
  ctx.lineWidth = 1;
  canvas.dataset.sphere = data.use_sphere ? 'true' : 'false';
  canvas.dataset.tail = String(data.v[data.v.length - 1]);
}
