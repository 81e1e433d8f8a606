/* compare_pairs.test.js: the compared pairs of lessons 04, 07 and 15 (lesson.json
 * "compare", traces/index.js as make_traces.js writes it), the compare view's address
 * (reload, back and forward), one side stepped alone, and the pages of `raystep trace ...
 * --compare OPTIONS --html` (viewer/compare-view.js, issue 15) in headless Chromium.
 * Expectations come from the traces themselves (RS.compare.align run here in Node, the
 * steps' own fields), not from captured output. Screenshots in RS_SHOTS when set. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');
const {pathToFileURL} = require('url');
const H = require('./helpers.js');
const C = require('../../viewer/compare_align.js').compare;

const TRACES = path.join(H.ROOT, 'traces');
const load = (f) => JSON.parse(fs.readFileSync(path.join(TRACES, f), 'utf8'));
const lesson = (name) => JSON.parse(fs.readFileSync(path.join(H.ROOT, 'lessons', name, 'lesson.json'), 'utf8'));

let browser, site;
before(async () => {
  browser = await H.launch();
  /* The lessons' own index, whole: the pairs as make_traces.js wrote them. */
  site = H.site(null, 'pairs');
  fs.copyFileSync(path.join(TRACES, 'index.js'), path.join(site.dir, 'traces', 'index.js'));
});
after(async () => { if (browser) await browser.close(); });

async function shot(page, name) {
  if (process.env.RS_SHOTS) await page.screenshot({path: path.join(process.env.RS_SHOTS, name), fullPage: true});
}
function shownRows(page) {
  return page.$$eval('.rs-cv-row', (rows) => rows.map((r) => ({
    row: Number(r.dataset.row), a: r.dataset.a === '' ? null : Number(r.dataset.a), b: r.dataset.b === '' ? null : Number(r.dataset.b),
    mark: r.dataset.mark, exit: r.dataset.exit})));
}
const cur = (page) => page.evaluate(() => window.RS.app.player.cmp && window.RS.app.player.cmp.row);
const drawn = (page) => page.$$eval('.rs-cv-svg', (s) => s.map((x) => x.dataset.step));

/* Opens lesson L's trace FILE and clicks its pair's button. */
async function openPair(page, name, file) {
  await page.goto(site.url + '#step=0&lesson=' + name + '&file=' + file);
  await page.waitForSelector('.rs-cv-pair');
  await page.click('.rs-cv-pair');
  await page.waitForSelector('.rs-cv-row');
}

test('lesson 04\'s pair: the geometric early exit is a gap on the algebraic side; the address keeps the row', async () => {
  const {page, errors, context} = await H.newPage(browser);
  const A = '04-sphere-geometric.inside-the-dome.json', B = '04-sphere-geometric.dome-algebraic.json';
  const meta = lesson('04-sphere-geometric').compare[0];
  await openPair(page, '04-sphere-geometric', A);
  const a = load(A), b = load(B), res = C.align(C.side(a), C.side(b));
  assert.equal(await page.textContent('.rs-cv-caption'), meta.caption.pt, 'the caption, in the page\'s language');
  const rows = await shownRows(page);
  assert.deepEqual(rows.map((r) => [r.a, r.b]), res.rows.map((r) => [r.a < 0 ? null : r.a, r.b < 0 ? null : r.b]));
  /* Every geometric test that left early (its "exit") is marked, and no other row. */
  const exits = rows.filter((r) => r.a !== null && typeof a.steps[r.a].exit === 'string');
  assert.ok(exits.some((r) => a.steps[r.a].exit === 't_ca<0'), 'the ball behind the eye');
  for (const r of rows) assert.equal(r.exit, exits.includes(r) ? 'a' : '');
  const behind = exits.find((r) => a.steps[r.a].exit === 't_ca<0');
  assert.equal(b.steps[behind.b].kind, 'sphere.algebraic');
  assert.ok(b.steps[behind.b].discriminant > 0 && b.steps[behind.b].t1 < 0, 'the algebraic side computes on to two negative roots');
  await page.click('.rs-cv-row[data-row="' + behind.row + '"]');
  const exitCells = await page.$$eval('.rs-cv-table tr[data-field="exit"] td', (t) => t.map((x) => ({text: x.textContent, gap: x.classList.contains('rs-cv-gap')})));
  assert.deepEqual(exitCells, [{text: 'exit', gap: false}, {text: 't_ca<0', gap: false}, {text: '—', gap: true}]);
  assert.match(await page.textContent('.rs-cv-verdict'), /^mesmo acerto: objeto /);
  await shot(page, 'compare-pair-04.png');

  /* The address: the pair and the row; a reload returns to them. */
  const hash = await page.evaluate(() => window.location.hash);
  assert.match(hash, new RegExp('&compare=' + B.replace(/\./g, '\\.') + '&row=' + behind.row + '$'));
  await page.reload();
  await page.waitForSelector('.rs-cv-row');
  assert.equal(await cur(page), behind.row);
  assert.deepEqual(await drawn(page), [String(behind.a), String(behind.b)]);
  assert.equal(await page.textContent('.rs-cv-caption'), meta.caption.pt);
  /* Closing is an entry of the history: Back opens the view again on its row, Forward
   * closes it. */
  await page.click('.rs-cv-close');
  assert.equal(await page.$('.rs-cv'), null);
  assert.doesNotMatch(await page.evaluate(() => window.location.hash), /compare=/);
  await page.goBack();
  await page.waitForSelector('.rs-cv-row');
  assert.equal(await cur(page), behind.row);
  await page.goForward();
  await page.waitForFunction(() => !document.querySelector('.rs-cv'));
  assert.equal(await page.isVisible('.rs-main'), true);
  assert.deepEqual(errors, []);
  await context.close();
});

test('lesson 07\'s pair: α, β beside the edge test\'s three signs, the same answer on every wedge', async () => {
  const {page, errors, context} = await H.newPage(browser);
  const A = '07-triangle-barycentric.inside.json', B = '07-triangle-barycentric.inside-edges.json';
  await openPair(page, '07-triangle-barycentric', A);
  const a = load(A), b = load(B), res = C.align(C.side(a), C.side(b));
  const rows = await shownRows(page);
  assert.deepEqual(rows.map((r) => [r.a, r.b]), res.rows.map((r) => [r.a < 0 ? null : r.a, r.b < 0 ? null : r.b]));
  const tests = rows.filter((r) => r.a !== null && a.steps[r.a].kind === 'triangle.barycentric');
  assert.ok(tests.length >= 6);
  for (const r of tests) {
    const x = a.steps[r.a], y = b.steps[r.b];
    assert.equal(y.kind, 'triangle.edges');
    assert.equal(r.mark, 'kind');
    assert.equal(y.edges.length, 3);
    /* The edge test's three signs say inside exactly when the areas do. */
    assert.equal(y.edges.every((e) => e.inside), x.inside, 'step ' + x.id);
    assert.equal(y.hit, x.hit);
  }
  const k = tests.find((r) => a.steps[r.a].hit).row;
  await page.click('.rs-cv-row[data-row="' + k + '"]');
  const fields = await page.$$eval('.rs-cv-table tr[data-field]', (t) => t.map((x) => x.dataset.field));
  for (const f of ['alpha', 'beta', 'edges']) assert.ok(fields.includes(f), f);
  assert.match(await page.textContent('.rs-cv-verdict'), /^mesmo acerto/);
  /* Both diagrams name the scene's objects in the page's language (lesson.json "objects"). */
  const hit = lesson('07-triangle-barycentric').objects[a.objects[a.hit.object].name];
  for (const side of ['a', 'b']) assert.ok((await page.textContent('.rs-cv-diagram.rs-cv-side-' + side)).includes(hit.pt), side + ': ' + hit.pt);
  await shot(page, 'compare-pair-07.png');
  /* The pair's button names both traces in the page's language. */
  await page.click('.rs-cv-close');
  assert.equal(await page.textContent('.rs-cv-pair'), 'Comparar: dentro × dentro, arestas');
  await page.click('button[data-lang="en"]');
  assert.equal(await page.textContent('.rs-cv-pair'), 'Compare: inside × inside, edges');
  assert.deepEqual(errors, []);
  await context.close();
});

test('lesson 15\'s pair: the BVH\'s skipped tests are B-side gaps; each side steps alone', async () => {
  const {page, errors, context} = await H.newPage(browser);
  const A = '15-bvh.balls-list.json', B = '15-bvh.balls-bvh.json';
  await openPair(page, '15-bvh', A);
  const a = load(A), b = load(B), res = C.align(C.side(a), C.side(b));
  assert.equal(a.accel, 'list');
  assert.equal(b.accel, 'bvh');
  const rows = await shownRows(page);
  assert.deepEqual(rows.map((r) => [r.a, r.b]), res.rows.map((r) => [r.a < 0 ? null : r.a, r.b < 0 ? null : r.b]));
  const gapsB = rows.filter((r) => r.b === null), gapsA = rows.filter((r) => r.a === null);
  assert.ok(gapsB.length > 0);
  for (const r of gapsB) assert.ok('hit' in a.steps[r.a] && 'object' in a.steps[r.a], 'a test the BVH skipped');
  for (const r of gapsA) assert.equal(b.steps[r.b].kind, 'bvh.node');
  /* Both end on the same object and t. */
  assert.equal(a.hit.object, b.hit.object);
  assert.equal(a.hit.t, b.hit.t);
  assert.match(await page.textContent('.rs-cv-verdict'), new RegExp('^mesmo acerto: objeto ' + a.hit.object + ','));

  /* A alone: from row 0, `a` visits exactly the rows where A has a step, in order; B's
   * diagram shows its aligned step or the gap. */
  const withA = rows.filter((r) => r.a !== null).map((r) => r.row), withB = rows.filter((r) => r.b !== null).map((r) => r.row);
  await page.click('.rs-cv-row[data-row="0"]');
  const seen = [0];
  for (let k = 1; k < withA.length; k++) {
    await page.keyboard.press('a');
    seen.push(await cur(page));
    const r = rows[seen[seen.length - 1]];
    assert.deepEqual(await drawn(page), [String(r.a), r.b === null ? '' : String(r.b)]);
  }
  assert.deepEqual(seen, withA);
  await page.keyboard.press('a');
  assert.equal(await cur(page), withA[withA.length - 1], 'A\'s last step: a stays');
  assert.equal(await page.isDisabled('.rs-cv-a-next'), true);
  /* Shift+A walks back; B alone by its buttons and keys. */
  await page.keyboard.press('Shift+A');
  assert.equal(await cur(page), withA[withA.length - 2]);
  await page.click('.rs-cv-row[data-row="0"]');
  const seenB = [0];
  for (let k = 1; k < Math.min(withB.length, 12); k++) {
    await page.click('.rs-cv-b-next');
    seenB.push(await cur(page));
  }
  assert.deepEqual(seenB, withB.slice(0, seenB.length));
  await page.keyboard.press('Shift+B');
  assert.equal(await cur(page), withB[seenB.length - 2]);
  /* Both together: → one row, whatever the sides hold. */
  const here = await cur(page);
  await page.keyboard.press('ArrowRight');
  assert.equal(await cur(page), here + 1);
  await shot(page, 'compare-pair-15.png');
  assert.deepEqual(errors, []);
  await context.close();
});

const RAYSTEP = H.raystepBin();

test('raystep trace --compare --html: one page, both traces, opened side by side; -o writes A', {skip: !RAYSTEP && 'no build/raystep'}, async () => {
  const dir = H.tmpDir('compare-page');
  const scene = path.join(H.ROOT, 'lessons', '04-sphere-geometric', 'scene.json');
  const out = path.join(dir, 'pair.html'), aFile = path.join(dir, 'a.json'), bFile = path.join(dir, 'b.json');
  execFileSync(RAYSTEP, ['trace', scene, '-p', '160,40', '--html', out, '-o', path.join(dir, 'o.json'), '--compare', '--sphere geometric'], {stdio: 'pipe'});
  execFileSync(RAYSTEP, ['trace', scene, '-p', '160,40', '-o', aFile], {stdio: 'pipe'});
  execFileSync(RAYSTEP, ['trace', scene, '-p', '160,40', '--sphere', 'geometric', '-o', bFile], {stdio: 'pipe'});
  assert.equal(fs.readFileSync(path.join(dir, 'o.json'), 'utf8'), fs.readFileSync(aFile, 'utf8'), '-o: the first trace');
  const a = JSON.parse(fs.readFileSync(aFile, 'utf8')), b = JSON.parse(fs.readFileSync(bFile, 'utf8'));
  const res = C.align(C.side(a), C.side(b));
  const {page, errors, context} = await H.newPage(browser);
  const url = pathToFileURL(out).href;
  await page.goto(url);
  await page.waitForSelector('.rs-cv-row');
  assert.match(await page.textContent('.rs-cv-names'), /A: --accel list --sphere algebraic --triangle edges\s+B: --accel list --sphere geometric --triangle edges/);
  const rows = await shownRows(page);
  assert.deepEqual(rows.map((r) => [r.a, r.b]), res.rows.map((r) => [r.a < 0 ? null : r.a, r.b < 0 ? null : r.b]));
  assert.ok(rows.some((r) => r.exit === 'b'), 'here B is the geometric side: its early exits are marked');
  await page.keyboard.press('End');
  const last = rows.length - 1;
  assert.match(await page.evaluate(() => window.location.hash), new RegExp('&compare=pair&row=' + last + '$'));
  await page.reload();
  await page.waitForSelector('.rs-cv-row');
  assert.equal(await cur(page), last, 'a reload returns to the row');
  /* Closed, and reloaded: the page stays in the player. */
  await page.keyboard.press('Escape');
  await page.reload();
  await page.waitForSelector('.rs-main');
  await page.waitForFunction(() => window.RS.app.player && window.RS.app.player.trace);
  assert.equal(await page.$('.rs-cv'), null);
  await page.goBack();
  await page.waitForSelector('.rs-cv-row');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a long comparison (brute force over lesson 15\'s tori against its BVH, in a page in parts) draws a bounded number of rows', {skip: !RAYSTEP && 'no build/raystep'}, async () => {
  const dir = H.tmpDir('compare-long');
  const out = path.join(dir, 'long.html');
  execFileSync(RAYSTEP, ['trace', path.join(H.ROOT, 'lessons', '15-bvh', 'scene.json'), '-p', '70,80', '--accel', 'list',
                         '--html', out, '--compare', '--accel bvh'], {stdio: 'pipe'});
  const html = fs.readFileSync(out, 'utf8');
  assert.ok(html.includes('id="rs-trace-1"'), 'A comes in parts');
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(pathToFileURL(out).href);
  await page.waitForSelector('.rs-cv-row', {timeout: 240000});
  const n = await page.evaluate(() => window.RS.app.player.cmp.res.rows.length);
  assert.ok(n >= 20000, n + ' rows');
  const bounded = async () => {
    const k = await page.$$eval('.rs-cv-row', (r) => r.length);
    assert.ok(k > 0 && k < 200, k + ' rows in the DOM');
  };
  await bounded();
  /* Steps: End, ← and a row clicked where the list was scrolled to. */
  await page.keyboard.press('End');
  assert.equal(await cur(page), n - 1);
  assert.equal(await page.$$eval('.rs-cv-current', (e) => e.map((x) => x.dataset.row).join()), String(n - 1));
  await bounded();
  await page.keyboard.press('ArrowLeft');
  assert.equal(await cur(page), n - 2);
  await page.$eval('.rs-cv-rows', (box) => { box.scrollTop = box.scrollHeight / 2; });
  const mid = Math.floor(n / 2);
  await page.waitForSelector('.rs-cv-row[data-row="' + mid + '"]');
  /* The row clicked as the list shows it now. A pointer click is not used here: the list
   * redraws its rows a frame after each scroll, and on a loaded machine the row Playwright
   * aimed at could be redrawn between its aim and its click (CI saw the click land on no
   * row); the click event on the row element goes through the same handler. */
  await page.$eval('.rs-cv-row[data-row="' + mid + '"]', (row) => row.click());
  assert.equal(await cur(page), mid);
  await bounded();
  await page.keyboard.press('b');
  const r = await cur(page);
  assert.ok(r > mid && (await page.evaluate((k) => window.RS.app.player.cmp.res.rows[k].b, r)) >= 0);
  await bounded();
  assert.match(await page.textContent('.rs-cv-verdict'), /^mesmo acerto/);
  assert.deepEqual(errors, []);
  await context.close();
});
