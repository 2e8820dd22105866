// SPDX-License-Identifier: MIT
// Browser tests of `lucerna panel` in Debian's Chromium (playwright-core, no download).
// Each test starts the server on a copy of a test scene (port 0, the URL read from its
// output) and kills it by pid at the end. Run: node --test tests/panel/ (needs LC_CLI).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, copyFileSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const cli = process.env.LC_CLI || join(here, '../../build/lucerna');
const scene = join(here, 'scene.yaml');
const chrome = process.env.LC_CHROMIUM || '/usr/bin/chromium';
let browser, dir;

function startServer(path) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, ['panel', path, '--threads', '2'], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error('no URL printed')), 10000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/\S+/);
      if (m) { clearTimeout(timer); resolve({ child, url: m[0] }); }
    });
    child.on('exit', (code) => reject(new Error(`server exited ${code}`)));
  });
}

function stop(server) { try { process.kill(server.child.pid, 'SIGTERM'); } catch { /* gone */ } }

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'lc-panel-'));
  browser = await chromium.launch({ executablePath: chrome, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'] });
});
after(async () => { await browser?.close(); rmSync(dir, { recursive: true, force: true }); });

async function openPage(name) {
  const path = join(dir, `${name}.yaml`);
  copyFileSync(scene, path);
  const server = await startServer(path);
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]');
  return { server, page, path };
}

// Waits for the final pass of a generation newer than `after` and returns its pixels.
async function finalFrame(page, after = 0) {
  await page.waitForFunction((a) => {
    const c = document.getElementById('preview');
    return c.dataset.pass === '2/2' && Number(c.dataset.gen) > a;
  }, after, { timeout: 20000 });
  return page.evaluate(() => {
    const c = document.getElementById('preview');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    return { gen: Number(c.dataset.gen), w: c.width, h: c.height, pixels: Array.from(d) };
  });
}

const same = (a, b) => a.w === b.w && a.h === b.h && a.pixels.every((v, i) => v === b.pixels[i]);

async function curvePoint(page, x, y) {
  const v = JSON.parse(await page.getAttribute('canvas[aria-label="Falloff Curve"]', 'data-view'));
  const box = await page.locator('canvas[aria-label="Falloff Curve"]').boundingBox();
  const px = v.margin + (x - v.xmin) / (v.xmax - v.xmin) * (v.width - 2 * v.margin);
  const py = v.height - v.margin - (y - v.ymin) / (v.ymax - v.ymin) * (v.height - 2 * v.margin);
  return [box.x + px * box.width / v.width, box.y + py * box.height / v.height];
}

async function pixelAt(page, x, y) {
  return page.evaluate(([X, Y]) => {
    const c = document.querySelector('canvas[aria-label="Falloff Curve"]');
    const r = c.getBoundingClientRect();
    return Array.from(c.getContext('2d').getImageData(Math.round(X - r.left), Math.round(Y - r.top), 1, 1).data);
  }, [x, y]);
}

test('drag Dist: the preview changes; undo to the start gives the original image bit for bit', async () => {
  const { server, page } = await openPage('dist');
  try {
    const start = await finalFrame(page);
    const dist = page.getByRole('slider', { name: 'Dist', exact: true });
    const before = Number(await dist.getAttribute('data-value'));
    const box = await dist.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 - 12, box.y + box.height / 2, { steps: 6 });
    await page.mouse.up();
    await page.waitForFunction((b) => Number(document.querySelector('[aria-label="Dist"]').dataset.value) < b, before);
    const changed = await finalFrame(page, start.gen);
    assert.ok(!same(start, changed), 'the preview changed');
    // Undo back to the start (the drag is one step).
    await page.getByRole('button', { name: 'Undo' }).click();
    await page.waitForFunction(() => document.getElementById('undo').disabled);
    const back = await finalFrame(page, changed.gen);
    assert.ok(same(start, back), 'undo gives the original image');
    assert.equal(Number(await dist.getAttribute('data-value')), before);
  } finally { stop(server); }
});

test('Custom Curve: click adds a point, drag moves it (white handle), Shift-select two and delete, Ctrl-drag snaps', async () => {
  const { server, page } = await openPage('curve');
  try {
    const start = await finalFrame(page);
    await page.getByRole('combobox', { name: 'Falloff' }).selectOption('CUSTOM_CURVE');
    const canvas = page.locator('canvas[aria-label="Falloff Curve"]');
    await canvas.waitFor({ state: 'visible' });
    const g1 = await finalFrame(page, start.gen);
    // Click on the curve (the default runs (0,1)→(1,0); at x = 0.5 it passes y = 0.5).
    const [x, y] = await curvePoint(page, 0.5, 0.5);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.waitForFunction(() => JSON.parse(document.querySelector('canvas[aria-label="Falloff Curve"]').dataset.points).length === 3);
    await page.mouse.move(x - 20, y - 20, { steps: 5 });
    await page.mouse.up();
    await page.waitForFunction(() => {
      const p = JSON.parse(document.querySelector('canvas[aria-label="Falloff Curve"]').dataset.points);
      return p.length === 3 && p[1][1] > 0.55;
    });
    const pts = JSON.parse(await canvas.getAttribute('data-points'));
    const sel = JSON.parse(await canvas.getAttribute('data-selected'));
    assert.deepEqual(sel, [false, true, false]);
    const [hx, hy] = await curvePoint(page, pts[1][0], pts[1][1]);
    assert.deepEqual((await pixelAt(page, hx, hy)).slice(0, 3), [255, 255, 255], 'the selected handle is white');
    const [ex, ey] = await curvePoint(page, 1, 0);
    assert.deepEqual((await pixelAt(page, ex - 1, ey - 1)).slice(0, 3), [0, 0, 0], 'an unselected handle is black');
    const g2 = await finalFrame(page, g1.gen);
    assert.ok(!same(g1, g2), 'the preview follows the curve');

    // Ctrl-drag snaps the point to the 1/8 grid.
    await page.mouse.move(hx, hy);
    await page.mouse.down();
    await page.keyboard.down('Control');
    await page.mouse.move(hx + 17, hy + 9, { steps: 6 });
    await page.mouse.up();
    await page.keyboard.up('Control');
    await page.waitForFunction(() => {
      const p = JSON.parse(document.querySelector('canvas[aria-label="Falloff Curve"]').dataset.points);
      return p.length === 3 && p[1].every((v) => Math.abs(v * 8 - Math.round(v * 8)) < 1e-6);
    });

    // Add a second point with Ctrl-click, Shift-select the first one too, delete both.
    const [ax, ay] = await curvePoint(page, 0.8, 0.1);
    await page.keyboard.down('Control');
    await page.mouse.click(ax, ay);
    await page.keyboard.up('Control');
    await page.waitForFunction(() => JSON.parse(document.querySelector('canvas[aria-label="Falloff Curve"]').dataset.points).length === 4);
    const p4 = JSON.parse(await canvas.getAttribute('data-points'));
    const [bx, by] = await curvePoint(page, p4[1][0], p4[1][1]);
    await page.keyboard.down('Shift');
    await page.mouse.click(bx, by);
    await page.keyboard.up('Shift');
    assert.deepEqual(JSON.parse(await canvas.getAttribute('data-selected')), [false, true, true, false]);
    await page.keyboard.press('Delete');
    await page.waitForFunction(() => JSON.parse(document.querySelector('canvas[aria-label="Falloff Curve"]').dataset.points).length === 2);
  } finally { stop(server); }
});

test('Sphere: the dotted circle in the views and the cut in the plot', async () => {
  const { server, page } = await openPage('sphere');
  try {
    assert.equal(await page.getAttribute('canvas[aria-label="Top view"]', 'data-sphere-circle'), 'false');
    await page.getByRole('checkbox', { name: 'Sphere' }).check();
    await page.waitForFunction(() => document.querySelector('canvas[aria-label="Falloff plot"]').dataset.sphere === 'true');
    assert.equal(await page.getAttribute('canvas[aria-label="Top view"]', 'data-sphere-circle'), 'true');
    assert.equal(await page.getAttribute('canvas[aria-label="Side view"]', 'data-sphere-circle'), 'true');
    // The plot runs to 2 × Dist: with Sphere the light is 0 there.
    assert.equal(Number(await page.getAttribute('canvas[aria-label="Falloff plot"]', 'data-tail')), 0);
    await page.screenshot({ path: join(dir, 'sphere.png') });
  } finally { stop(server); }
});

test('Save writes only the edited values into the file', async () => {
  const { server, page, path } = await openPage('save');
  try {
    const original = readFileSync(path, 'utf8');
    await page.getByRole('checkbox', { name: 'Sphere' }).check();
    const energy = page.getByRole('slider', { name: 'Energy' });
    await energy.dblclick();
    await page.keyboard.press('Control+A');
    await page.keyboard.type('2.5');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.querySelector('[aria-label="Energy"]').dataset.value === '2.5');
    await page.getByRole('button', { name: 'Save', exact: true }).click();
    await page.waitForFunction(() => /saved/.test(document.getElementById('status').textContent));
    const saved = readFileSync(path, 'utf8');
    const expected = original.replace('energy: 1.5', 'energy: 2.5').replace(
      '      shadow_method: RAY_SHADOW\n', '      shadow_method: RAY_SHADOW\n      use_sphere: true\n');
    assert.equal(saved, expected);
  } finally { stop(server); }
});

test('Lamp type: switch to Spot, the Spot Size control appears, the preview changes; undo switches back', async () => {
  const { server, page } = await openPage('spot');
  try {
    const start = await finalFrame(page);
    // 2.49's Preview buttons; SpotSi is 2.49's label of Spot Size (its tooltip says so).
    const spotSize = page.getByRole('slider', { name: 'SpotSi', exact: true });
    assert.equal(await spotSize.isVisible(), false, 'a point lamp has no Spot Size');
    await page.getByRole('radio', { name: 'Spot', exact: true }).click();
    await spotSize.waitFor({ state: 'visible' });
    assert.match(await spotSize.getAttribute('title'), /^Spot Size/);
    assert.equal(await page.getByRole('radio', { name: 'Spot', exact: true }).getAttribute('aria-checked'), 'true');
    // A new spot's cone is 45° (the key is in radians).
    assert.ok(Math.abs(Number(await spotSize.getAttribute('data-value')) - Math.PI / 4) < 1e-3);
    const spot = await finalFrame(page, start.gen);
    assert.ok(!same(start, spot), 'the preview changed');
    await page.getByRole('button', { name: 'Undo' }).click();
    await spotSize.waitFor({ state: 'hidden' });
    const back = await finalFrame(page, spot.gen);
    assert.ok(same(start, back), 'undo gives the point lamp back, bit for bit');
  } finally { stop(server); }
});
