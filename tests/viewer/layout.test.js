/* layout.test.js: the drawing plane of a quadric test and the insets' controls
 * (issue 12, items 1 and 3), on lesson 03's traces. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

let browser, site;
const FILES = ['03-sphere-algebraic.just-above.json', '03-sphere-algebraic.centre.json'];
before(async () => {
  browser = await H.launch();
  site = H.site(FILES.map((f) => ({file: f, trace: JSON.parse(fs.readFileSync(path.join(H.ROOT, 'traces', f), 'utf8'))})), 'layout');
});
after(async () => { if (browser) await browser.close(); });

async function open(k, context) {
  const page = await context.newPage();
  await page.goto(site.url);
  await page.evaluate((k) => { window.RS.app.player.setLang('en'); window.RS.app.player.openLesson(k); }, k);
  return page;
}

test('a sphere test is drawn in the plane of its ray and centre: the great circle, and a miss at d > r', async () => {
  const {page: first, errors, context} = await H.newPage(browser);
  await first.close();
  const page = await open(0, context);
  const trace = JSON.parse(fs.readFileSync(path.join(H.ROOT, 'traces', FILES[0]), 'utf8'));
  const step = trace.steps.find((s) => s.kind === 'sphere.algebraic' && s.discriminant < 0);
  assert.ok(step, 'the trace has a miss');
  const read = () => page.evaluate(() => {
    const c = document.querySelector('svg.rs-diagram .rs-layer-step .rs-focus circle.rs-shape[data-section]');
    const ray = document.querySelector('svg.rs-diagram .rs-layer-step [data-role="ray"][data-seg]');
    const v = window.RS.app.player.view;
    return {section: c && c.getAttribute('data-section'), cx: c && +c.getAttribute('cx'), cy: c && +c.getAttribute('cy'),
      r: c && +c.getAttribute('r'), seg: ray && ray.getAttribute('data-seg').split(' ').map(Number), k: v.k, test: !!v.frame.test};
  });
  await page.evaluate((i) => window.RS.app.player.go(i), step.id);
  const got = await read();
  assert.equal(got.test, true, 'the test plane');
  assert.equal(got.section, 'cut');
  /* The great circle: its drawn radius is r itself. */
  assert.ok(Math.abs(got.r - step.r * got.k) < 0.05, `radius ${got.r} px, r·k = ${step.r * got.k}`);
  /* The ray's distance to O on the page is the true d = sqrt(r² − Δ/4a) > r. */
  const [x1, y1, x2, y2] = got.seg;
  const dPx = Math.abs((x2 - x1) * (y1 - got.cy) - (x1 - got.cx) * (y2 - y1)) / Math.hypot(x2 - x1, y2 - y1);
  const d = Math.sqrt(step.r * step.r - step.discriminant / (4 * step.a));
  assert.ok(Math.abs(dPx / got.k - d) < 1e-3, `drawn d ${dPx / got.k}, true d ${d}`);
  assert.ok(dPx > got.r, 'the miss is drawn as a miss');
  /* The camera plane stays a choice: there the circle is not cut (|off| > r), dashed. */
  await page.click('button[data-mode="camera"]');
  const cam = await read();
  assert.equal(cam.test, false);
  assert.equal(cam.section, 'projected');
  assert.match(await page.textContent('svg.rs-diagram .rs-layer-step'), /projected/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('insets: a visible control collapses each, the key I toggles all, the choice is remembered', async () => {
  const {page: first, errors, context} = await H.newPage(browser);
  await first.close();
  let page = await open(1, context);
  const trace = JSON.parse(fs.readFileSync(path.join(H.ROOT, 'traces', FILES[1]), 'utf8'));
  const shade = trace.steps.find((s) => s.kind === 'shade');
  await page.evaluate((i) => window.RS.app.player.go(i), shade.id);
  const state = () => page.$$eval('svg.rs-diagram .rs-inset', (els) => els.map((e) => ({key: e.getAttribute('data-inset'), collapsed: e.classList.contains('rs-collapsed')})));
  const s0 = await state();
  assert.ok(s0.length >= 2, 'the shade step has its insets');
  assert.ok(s0.every((s) => !s.collapsed));
  await page.click('svg.rs-diagram .rs-inset >> nth=0 >> .rs-inset-toggle');
  const s1 = await state();
  assert.equal(s1.filter((s) => s.collapsed).length, 1, 'one collapsed');
  assert.equal(s1.find((s) => s.collapsed).key, s0[0].key);
  /* Remembered: a new page over the same storage opens it collapsed. */
  await page.close();
  page = await open(1, context);
  await page.evaluate((i) => window.RS.app.player.go(i), shade.id);
  assert.equal((await state()).find((s) => s.key === s0[0].key).collapsed, true, 'remembered');
  /* I collapses every open one, I again opens them all. */
  await page.keyboard.press('i');
  assert.ok((await state()).every((s) => s.collapsed), 'I: all collapsed');
  await page.keyboard.press('i');
  assert.ok((await state()).every((s) => !s.collapsed), 'I again: all open');
  assert.deepEqual(errors, []);
  await context.close();
});
