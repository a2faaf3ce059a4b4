// Browser test of `unpile view` (ctest view.browser): Debian's headless Chromium,
// driven by playwright-core, opens the page of tests/data/analysis/stack3.json
// (floor, A, B on A, C on B: C costs 0, B 1, A 2) from file:// with every
// network request refused, and checks what it draws.
//   node browser_test.mjs UNPILE_BINARY SCENE OUT_DIR
import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { mkdirSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import assert from 'node:assert/strict';

const [unpile, sceneFile, outDir] = process.argv.slice(2);
rmSync(outDir, { recursive: true, force: true });
mkdirSync(outDir, { recursive: true });
const run = (...args) => execFileSync(unpile, args, { stdio: ['ignore', 'ignore', 'inherit'] });
const report = join(outDir, 'analysis.json'), plan = join(outDir, 'plan.json'), page = join(outDir, 'pile.html');
run('analyze', sceneFile, '--out', report);
run('plan', sceneFile, '--out', plan);
run('view', sceneFile, '--report', report, '--plan', plan, '--out', page);

const browser = await chromium.launch({
  executablePath: process.env.UNPILE_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run',
         '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 480, height: 360 }, deviceScaleFactor: 1 });
  const outside = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    outside.push(url);
    return route.abort();
  });
  const browserPage = await context.newPage();
  const errors = [];
  browserPage.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  browserPage.on('pageerror', (e) => errors.push(String(e)));
  await browserPage.goto(pathToFileURL(page).href);
  await browserPage.waitForFunction(() => window.unpileView && window.unpileView.ready, null, { timeout: 30000 });

  // The canvas's pixels (RGBA rows, bottom first) and where object centres are drawn on it.
  const pixels = () => browserPage.evaluate(() => {
    const canvas = document.querySelector('canvas');
    const gl = canvas.getContext('webgl2') || canvas.getContext('webgl');
    const data = new Uint8Array(canvas.width * canvas.height * 4);
    gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, data);
    return { width: canvas.width, height: canvas.height, data: Array.from(data) };
  });
  const pixelAt = (image, x, y) => {
    const row = image.height - 1 - Math.round(y), k = (row * image.width + Math.round(x)) * 4;
    return image.data.slice(k, k + 3);
  };
  const hue = ([r, g, b]) => {
    const max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
    if (d < 0.3 * max || max < 40) return NaN;  // grey, or too dark to have a colour: edges, background
    const h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
    return (h * 60 + 360) % 360;
  };
  // The median hue of the coloured pixels within 6 px of a point (the point itself may be on an edge line).
  const hueNear = (image, [x, y]) => {
    const hues = [];
    for (let dy = -6; dy <= 6; ++dy)
      for (let dx = -6; dx <= 6; ++dx) {
        const h = hue(pixelAt(image, x + dx, y + dy));
        if (!Number.isNaN(h)) hues.push(h);
      }
    hues.sort((a, b) => a - b);
    return hues.length > 20 ? hues[hues.length >> 1] : NaN;
  };
  const hueOf = (hex) => hue([1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16)));
  const setChecked = (id, on) => browserPage.evaluate(([id, on]) => {
    const box = document.getElementById(id);
    box.checked = on;
    box.dispatchEvent(new Event('change'));
  }, [id, on]);
  const moveSlider = (value) => browserPage.evaluate((value) => {
    const slider = document.getElementById('plan');
    slider.value = String(value);
    slider.dispatchEvent(new Event('input'));
  }, value);
  const differing = (a, b) => a.data.filter((v, k) => v !== b.data[k]).length;

  await browserPage.screenshot({ path: join(outDir, 'stack3.png') });
  const full = await pixels();
  // Not blank: many pixels differ from the background (#f4f4f4).
  let drawn = 0;
  for (let k = 0; k < full.data.length; k += 4) if (Math.abs(full.data[k] - 0xf4) > 8) ++drawn;
  assert.ok(drawn > 0.05 * full.width * full.height, `only ${drawn} pixels drawn`);

  // Each object's colour at its drawn centre, arrows and contact outlines hidden (they are drawn on top).
  await setChecked('show-support', false);
  await setChecked('show-contacts', false);
  const bare = await pixels();
  const colours = await browserPage.evaluate(() =>
    Object.fromEntries(JSON.parse(document.getElementById('unpile-data').textContent).objects
      .map((o) => [o.id, o.colour])));
  assert.equal(colours.C, '#2ca02c', 'cost 0 is green');
  assert.equal(colours.A, '#fd8d3c', 'cost 2 is orange');
  for (const id of ['A', 'B', 'C']) {
    const at = await browserPage.evaluate((id) => window.unpileView.visiblePoint(id), id);
    assert.ok(at, `${id} is seen`);
    const seen = hueNear(bare, at), expected = hueOf(colours[id]);
    const off = Math.min(Math.abs(seen - expected), 360 - Math.abs(seen - expected));
    assert.ok(off < 12, `${id} at ${at}: hue ${seen}, expected ${expected.toFixed(0)} (${colours[id]})`);
  }
  assert.ok(differing(full, bare) > 50, 'support arrows and contacts are drawn');
  await setChecked('show-support', true);
  await setChecked('show-contacts', true);

  // A click on A lists what the analysis says of it.
  const a = await browserPage.evaluate(() => window.unpileView.visiblePoint('A'));
  await browserPage.mouse.click(a[0], a[1]);
  const panel = await browserPage.textContent('#panel');
  assert.match(panel, /id: A/);
  assert.match(panel, /cost: 2/);
  assert.match(panel, /supports: B, C/);
  assert.match(panel, /supported by: floor/);

  // The plan (C, B, A): step 1 takes C away, the last step leaves only the floor.
  await moveSlider(1);
  const afterOne = await pixels();
  await browserPage.screenshot({ path: join(outDir, 'stack3_step1.png') });
  assert.ok(differing(full, afterOne) > 500, 'step 1 changes the picture');
  assert.match(await browserPage.textContent('#step'), /step 1: remove C/);
  assert.equal(await browserPage.evaluate(() => window.unpileView.visiblePoint('C')), null, 'C is not seen');
  const c = await browserPage.evaluate(() => window.unpileView.project('C'));
  const left = hueNear(afterOne, c);
  assert.ok(Number.isNaN(left) || Math.abs(left - hueOf('#2ca02c')) > 30, 'C is gone after step 1');
  await moveSlider(3);
  const empty = await pixels();
  assert.ok(differing(afterOne, empty) > 500, 'the last step changes the picture');

  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(outside, [], 'requests outside the file');
  console.log(`view.browser: ${drawn} pixels drawn; hues, panel, plan slider as expected; screenshots in ${outDir}`);
} catch (e) {
  failed = true;
  console.error(e.message);
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
