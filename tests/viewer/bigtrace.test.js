/* A big trace shows its first step before the whole trace is indexed (issue 13 item 5):
 * the player indexes the first steps when it opens a trace and the rest between
 * frames (viewer/player-traceindex.js, player.js _indexRest). The index built a
 * slice at a time is the index built at once; a step not yet indexed can be visited
 * at once; when all is indexed, the timeline and the tree are complete.
 * A standalone page of a big trace comes in parts (src/html.c): it shows its first
 * step before the parser has even reached the other parts, then reads them, and the
 * steps it ends with are exactly those of the trace file (-o). */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');
const {pathToFileURL} = require('url');
const H = require('./helpers.js');
const {synthetic} = require('./bench.js');

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

const N = 45000;   /* more than the steps indexed at once (player.js INDEX_FIRST) */

test('the index built a slice at a time equals the index built at once', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(H.site([], 'bigindex').url);
  const traces = [synthetic(6000)].concat(H.allTraces().slice(0, 6).map((t) => t.trace));
  for (const trace of traces) {
    const diff = await page.evaluate((text) => {
      const tr = JSON.parse(text);
      const whole = window.RS.player.buildIndex(tr);
      const part = window.RS.player.buildIndex(tr, 3);
      const bad = [];
      if (whole.complete !== true) bad.push('whole not complete');
      if (tr.steps.length > 3 && part.complete !== false) bad.push('part complete at once');
      /* In uneven slices, with a jump ahead (ensure) among them. */
      part.ensure(Math.floor(tr.steps.length / 2));
      while (!part.complete) part.more(7);
      for (const k of ['parent', 'depth', 'loop']) if (Array.from(whole[k]).join() !== Array.from(part[k]).join()) bad.push(k);
      if (whole.roots.join() !== part.roots.join()) bad.push('roots');
      for (let i = 0; i < tr.steps.length; i++) {
        if (String(whole.children[i] || '') !== String(part.children[i] || '')) { bad.push('children of ' + i); break; }
        if (whole.closestOf(tr.steps[i].id).join() !== part.closestOf(tr.steps[i].id).join()) { bad.push('closestOf ' + i); break; }
      }
      return {bad, n: tr.steps.length, done: part.done};
    }, JSON.stringify(trace));
    assert.deepEqual(diff.bad, [], 'steps: ' + diff.n);
    assert.equal(diff.done, diff.n);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a trace of ' + N + ' steps shows its first step before it is indexed, and any step at once', async () => {
  const trace = synthetic(N);
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(H.site([], 'bigtrace').url);
  const first = await page.evaluate((text) => {
    const p = window.RS.app.player;
    p.open(window.RS.app.parseTrace(text), {name: 'big.json'});
    /* Synchronously after open: the first step is drawn, the index is not whole. */
    const svg = document.querySelector('svg.rs-diagram');
    const out = {step: svg.getAttribute('data-step'), complete: p.ix.complete, done: p.ix.done, n: p.ix.n,
      ticks: document.querySelectorAll('.rs-ticks path').length};
    /* A step far ahead of the index: indexed through it, drawn with its parent. */
    const far = 31234;
    p.go(far);
    out.far = {step: svg.getAttribute('data-step'), done: p.ix.done, parentPos: p.ix.parent[far], parentId: p.ix.steps[far].parent,
      complete: p.ix.complete, head: document.querySelector('.rs-step-head').textContent};
    return out;
  }, JSON.stringify(trace));
  assert.equal(first.step, '0');
  assert.equal(first.n, N);
  assert.equal(first.complete, false, 'not indexed whole when the first step is drawn');
  assert.ok(first.done > 0 && first.done < N, 'done ' + first.done);
  assert.equal(first.ticks, 0, 'the timeline waits for the whole index');
  assert.equal(first.far.step, '31234');
  assert.ok(first.far.done > 31234 && first.far.complete === false, 'indexed through the step, not beyond: ' + first.far.done);
  assert.equal(first.far.parentPos, first.far.parentId, 'its parent known');
  assert.match(first.far.head, /#1 scene\.intersect/);
  /* Then the rest, between frames: the timeline and the tree follow. */
  await page.waitForFunction(() => window.RS.app.player.ix.complete === true, null, {timeout: 60000});
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0))));
  const done = await page.evaluate(() => {
    const p = window.RS.app.player;
    return {ticks: document.querySelectorAll('.rs-ticks path').length, roots: p.ix.roots.every((r) => p.rowOf[r] >= 0),
      row: p.rowOf[p.index], current: document.querySelectorAll('.rs-row.rs-current').length, index: p.index,
      closest: p.ix.closestOf(1).length};
  });
  assert.ok(done.ticks > 0, 'timeline drawn');
  assert.ok(done.roots, 'the tree lists every root');
  assert.ok(done.row > 0, 'the tree holds the step visited');
  assert.equal(done.current, 1, 'and shows it');
  assert.equal(done.index, 31234, 'still on the step visited');
  assert.equal(done.closest, trace.steps.filter((s) => s.kind === 'scene.closest' && s.parent === 1).length);
  /* End goes to the last step. */
  await page.keyboard.press('End');
  assert.equal(await H.currentStep(page), N - 1);
  assert.deepEqual(errors, []);
  await context.close();
});

/* Names that could end an inlined element early or fool a scanner of JSON text
 * (names.test.js has the first five), in every part of the page. */
const NAMES = ['<!--<script>', '</script>', ']]>', 'line\u2028sep\u2029para', '<!-- -->&amp;<\/b>', '],[{"id": 1}'];

/* 2,500 spheres on a 50 x 50 lattice (neighbours overlap, so the centre pixel's ray
 * hits one), traced with --accel list: 10,005 steps, 3.7 MB of trace, so a page of
 * the first part and three more (src/html.h: 256 KB, then 1 MB each). */
function bigPage() {
  const bin = H.raystepBin();
  assert.ok(bin, 'needs build/raystep (make test builds it)');
  const dir = H.tmpDir('bigpage');
  const objects = [];
  for (let k = 0; k < 2500; k++) {
    objects.push({type: 'sphere', name: NAMES[k % NAMES.length] + ' ' + k,
      center: [((k % 50) - 25) * 0.5, (Math.floor(k / 50) - 25) * 0.5, -10 - (k % 7)], radius: 0.35});
  }
  const scene = {camera: {eye: [0, 0, 6], towards: [0, 0, -1], up: [0, 1, 0], half_angle: 30}, image: {width: 40, height: 30},
    lights: [{type: 'point', position: [2, 3, 6]}], objects};
  const sceneFile = path.join(dir, 'many.json');
  fs.writeFileSync(sceneFile, JSON.stringify(scene));
  const file = path.join(dir, 'many.trace.json'), page = path.join(dir, 'many.html');
  execFileSync(bin, ['trace', sceneFile, '--pixel', '20,15', '--accel', 'list', '-o', file, '--html', page]);
  return {file, page, trace: JSON.parse(fs.readFileSync(file, 'utf8')), html: fs.readFileSync(page, 'utf8')};
}

/* Before the page's scripts run: notes the first step drawn, the steps present and
 * whether the parser had reached the second part. A MutationObserver's callback runs
 * once app.js's script has run and before the parser goes on, so this sees the page
 * as it is when its first step is drawn, however fast the machine. */
function watchFirstStep() {
  const obs = new MutationObserver(() => {
    const svg = document.querySelector('svg.rs-diagram');
    if (!svg || !svg.hasAttribute('data-step') || window.__first) return;
    const p = window.RS.app.player;
    window.__first = {step: svg.getAttribute('data-step'), loaded: p.ix.loaded, n: p.ix.n, complete: p.ix.complete,
      index: p.index, part2: document.getElementById('rs-trace-2') !== null, banner: document.querySelector('.rs-banner').textContent};
    obs.disconnect();
  });
  obs.observe(document, {subtree: true, childList: true, attributes: true, attributeFilter: ['data-step']});
}

test('a big trace\'s page comes in parts, shows its first step before they are read, and ends with the trace file\'s steps', async () => {
  const big = bigPage();
  const n = big.trace.steps.length;
  const spec = /window\.RS_EMBEDDED_PARTS = \{parts: (\d+), steps: (\d+)\};/.exec(big.html);
  assert.ok(spec, 'the page announces its parts');
  assert.equal(Number(spec[2]), n);
  assert.ok(Number(spec[1]) >= 3, 'parts: ' + spec[1]);
  const {page, errors, context} = await H.newPage(browser);
  await page.addInitScript(watchFirstStep);
  await page.goto(pathToFileURL(big.page).href, {waitUntil: 'commit'});
  await page.waitForFunction(() => window.__first, null, {timeout: 60000});
  const first = await page.evaluate(() => window.__first);
  assert.equal(first.step, '0');
  assert.equal(first.n, n, 'the whole trace\'s length is known at once');
  assert.ok(first.loaded > 0 && first.loaded < n / 4, 'only the first part is there: ' + first.loaded);
  assert.equal(first.part2, false, 'drawn before the parser reached the second part');
  assert.equal(first.complete, false);
  assert.match(first.banner, /Carregando o traço: \d+ %/);
  /* Then the parts, read as they come: the steps are the file's, in order, exactly. */
  await page.waitForFunction(() => window.RS.app.player.ix.complete === true, null, {timeout: 120000});
  const got = await page.evaluate(() => {
    const p = window.RS.app.player;
    return {steps: JSON.stringify(p.trace.steps), objects: p.trace.objects.map((o) => o.name), hit: p.trace.hit, loaded: p.ix.loaded,
      emptied: Array.from(document.querySelectorAll('script[id^="rs-trace-"]')).every((e) => e.textContent === ''),
      banner: document.querySelector('.rs-banner').hidden};
  });
  assert.equal(got.loaded, n);
  assert.ok(got.steps === JSON.stringify(big.trace.steps), 'the parts put together are the trace file\'s steps');
  assert.deepEqual(got.objects, big.trace.objects.map((o) => o.name), 'every name reads back exactly');
  assert.deepEqual(got.hit, big.trace.hit);
  assert.ok(got.emptied, 'each part\'s text let go once read');
  assert.equal(got.banner, true, 'no progress line once all is read');
  /* End: the last step, drawn. */
  await page.keyboard.press('End');
  assert.equal(await H.currentStep(page), n - 1);
  assert.equal(await page.evaluate(() => document.querySelector('svg.rs-diagram').getAttribute('data-step')), String(n - 1));
  assert.ok((await page.textContent('.rs-step-head')).includes(big.trace.steps[n - 1].kind));
  /* The hit object's name, as the scene wrote it, in the panel of the primary ray's
   * scene.intersect. */
  await page.evaluate(() => window.RS.app.player.go(1));
  assert.ok((await page.textContent('body')).includes(big.trace.objects[big.trace.hit.object].name));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a step of a page in parts asked for before it has arrived is shown once it has', async () => {
  const big = bigPage();
  const n = big.trace.steps.length;
  const {page, errors, context} = await H.newPage(browser);
  await page.addInitScript(watchFirstStep);
  await page.goto(pathToFileURL(big.page).href + '#step=' + (n - 2), {waitUntil: 'commit'});
  await page.waitForFunction(() => window.__first, null, {timeout: 60000});
  const first = await page.evaluate(() => window.__first);
  assert.equal(Number(first.step), first.loaded - 1, 'meanwhile the last step present');
  await page.waitForFunction(() => window.RS.app.player.ix.complete === true, null, {timeout: 120000});
  assert.equal(await H.currentStep(page), n - 2);
  assert.equal(await page.evaluate(() => document.querySelector('svg.rs-diagram').getAttribute('data-step')), String(n - 2));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a page whose parts stop short says so and keeps the steps it has', async () => {
  const big = bigPage();
  /* The last part cut off (a page truncated in transit): its element is never whole. */
  const cut = big.html.slice(0, big.html.lastIndexOf('<script type="application/json" id="rs-trace-')) + '</body>\n</html>\n';
  const file = big.page.replace(/\.html$/, '.cut.html');
  fs.writeFileSync(file, cut);
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => window.RS.app.player.ix.complete === true, null, {timeout: 120000});
  const got = await page.evaluate(() => ({n: window.RS.app.player.ix.n, banner: document.querySelector('.rs-banner').textContent,
    steps: window.RS.app.player.trace.steps.length}));
  assert.ok(got.n < big.trace.steps.length && got.n === got.steps, JSON.stringify(got));
  assert.match(got.banner, new RegExp('a página termina antes do traço: ' + got.n + ' de ' + big.trace.steps.length + ' passos'));
  await page.keyboard.press('End');
  assert.equal(await H.currentStep(page), got.n - 1);
  assert.deepEqual(errors, []);
  await context.close();
});
