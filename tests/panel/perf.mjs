// SPDX-License-Identifier: MIT
// docs/performance.md's panel numbers (not a test): edit → first (coarse) preview and → the
// full-quality image, as the page sees them, and the server's memory after 1000 edits.
// Usage: node tests/panel/perf.mjs build/lucerna examples/receding-spheres.yaml [screenshot.png]
import { spawn } from 'node:child_process';
import { readFileSync, copyFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const [cli, sceneArg, shot] = process.argv.slice(2);
const scene = join(mkdtempSync(join(tmpdir(), 'lc-perf-')), 'scene.yaml');
copyFileSync(sceneArg, scene);
const child = spawn(cli, ['panel', scene], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((r) => child.stdout.on('data', (d) => r(String(d).trim())));
const token = new URL(url).searchParams.get('token');
const rss = () => Number(readFileSync(`/proc/${child.pid}/status`, 'utf8').match(/VmRSS:\s+(\d+)/)[1]);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync'] });
const page = await browser.newPage({ viewport: { width: 1040, height: 860 } });
await page.goto(url);
await page.waitForSelector('body[data-ready="true"]');
await page.waitForFunction(() => document.getElementById('preview').dataset.pass === '2/2');
const first = [], full = [];
for (let i = 0; i < 10; i++) {
  const t = await page.evaluate(async ([tok, d]) => {
    const c = document.getElementById('preview');
    const g0 = Number(c.dataset.gen);
    const t0 = performance.now();
    await fetch('/api/set', { method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Lucerna-Token': tok },
      body: JSON.stringify({ lamp: 'Lamp', key: 'distance', value: d }) });
    let t1 = 0;
    for (;;) {
      await new Promise((r) => requestAnimationFrame(r));
      if (Number(c.dataset.gen) > g0 && !t1) t1 = performance.now();
      if (Number(c.dataset.gen) > g0 && c.dataset.pass === '2/2') return [t1 - t0, performance.now() - t0];
    }
  }, [token, 10 + i]);
  first.push(t[0]);
  full.push(t[1]);
}
const med = (a) => a.slice().sort((x, y) => x - y)[a.length >> 1];
console.log(`edit → first preview: median ${med(first).toFixed(0)} ms (min ${Math.min(...first).toFixed(0)}, max ${Math.max(...first).toFixed(0)})`);
console.log(`edit → full-quality image: median ${med(full).toFixed(0)} ms (min ${Math.min(...full).toFixed(0)}, max ${Math.max(...full).toFixed(0)})`);
if (shot) {
  await page.getByRole('checkbox', { name: 'Sphere' }).check();
  await page.getByRole('combobox', { name: 'Falloff' }).selectOption('CUSTOM_CURVE');
  await page.waitForTimeout(300);
  await page.evaluate(async (tok) => {
    await fetch('/api/curve', { method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Lucerna-Token': tok },
      body: JSON.stringify({ lamp: 'Lamp', op: 'changed', points: [[0, 1], [0.375, 0.75], [1, 0]], handle_types: ['AUTO', 'AUTO', 'AUTO'] }) });
  }, token);
  await page.waitForFunction(() => document.getElementById('preview').dataset.pass === '2/2');
  await page.waitForTimeout(500);
  await page.screenshot({ path: shot });
}
await browser.close();
const before = rss();
const post = (body) => fetch(new URL('/api/set', url), { method: 'POST',
  headers: { 'Content-Type': 'application/json', 'X-Lucerna-Token': token }, body: JSON.stringify(body) });
const samples = [];
for (let i = 0; i < 1000; i++) {
  await post({ lamp: 'Lamp', key: 'energy', value: 1 + (i % 50) / 10 });
  if (i % 250 === 249) samples.push(rss());
}
console.log(`server RSS: ${before} KiB before 1000 edits; after 250/500/750/1000: ${samples.join(', ')} KiB`);
child.kill('SIGTERM');
