/* compare.test.js: the compare view (viewer/compare-view.js, issue 15) in headless
 * Chromium. Lesson 04's pair (inside the dome, geometric, against the dome, algebraic)
 * aligns test for test with the kind differing; lesson 19's list run against its BVH run
 * shows the tests the BVH skipped as gaps on the BVH side and its node visits as gaps on
 * the list side; the rows shown are RS.compare.align's; → moves one row; two files picked
 * in the open dialog open the same view. Screenshots in RS_SHOTS when set. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');
const C = require('../../viewer/compare_align.js').compare;

const TRACES = path.join(H.ROOT, 'traces');
const DOME = '04-sphere-geometric.inside-the-dome.json';
const ALGEBRAIC = '04-sphere-geometric.dome-algebraic.json';
const ALL = '19-acceleration-compared.all-six.json';

let browser, site;
const load = (f) => JSON.parse(fs.readFileSync(path.join(TRACES, f), 'utf8'));

before(async () => {
  browser = await H.launch();
  const entry = (file, name) => ({file, name, lesson: file.split('.')[0], trace: load(file)});
  site = H.site([entry(DOME, 'inside the dome'), entry(ALGEBRAIC, 'dome, algebraic'), entry(ALL, 'all six')], 'compare');
});
after(async () => { if (browser) await browser.close(); });

async function shot(page, name) {
  if (process.env.RS_SHOTS) await page.screenshot({path: path.join(process.env.RS_SHOTS, name), fullPage: true});
}

/* The rows the page shows: each row's step indices (null for a gap) and its mark. */
function shownRows(page) {
  return page.$$eval('.rs-cv-row', (rows) => rows.map((r) => ({
    a: r.dataset.a === '' ? null : Number(r.dataset.a), b: r.dataset.b === '' ? null : Number(r.dataset.b), mark: r.dataset.mark})));
}
function expectedRows(res) {
  return res.rows.map((r) => ({a: r.a < 0 ? null : r.a, b: r.b < 0 ? null : r.b}));
}

test('#compare= opens lesson 04\'s pair: test for test, the kind differing, → one row', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url + '#step=0&lesson=04-sphere-geometric&file=' + DOME + '&compare=dome-algebraic');
  await page.waitForSelector('.rs-cv-row');
  const a = load(DOME), b = load(ALGEBRAIC), res = C.align(C.side(a), C.side(b));
  const rows = await shownRows(page);
  assert.deepEqual(rows.map((r) => ({a: r.a, b: r.b})), expectedRows(res), 'the rows of RS.compare.align');
  assert.equal(res.onlyA + res.onlyB, 0, 'no gaps: the two methods test the same objects');
  const tests = rows.filter((r) => a.steps[r.a].kind === 'sphere.geometric');
  assert.ok(tests.length >= 4);
  for (const r of tests) {
    assert.equal(b.steps[r.b].kind, 'sphere.algebraic', 'a geometric test beside an algebraic one');
    assert.equal(r.mark, 'kind', 'marked: the kind differs');
  }
  /* Rows whose steps are equal are marked so, and the others list their fields. */
  rows.forEach((r, k) => { if (r.mark !== 'kind') assert.equal(r.mark, res.rows[k].same ? 'same' : 'fields'); });
  const verdict = await page.textContent('.rs-cv-verdict');
  assert.equal(res.sameHit, true);
  /* The trace's own digits, with the decimal comma in Portuguese (format.js). */
  assert.match(verdict, new RegExp('^(mesmo acerto: objeto ' + a.hit.object + ', .* ' + a.hit.prim + ', t = ' + String(a.hit.t).replace('.', ',') +
    '|same hit: object ' + a.hit.object + ', .* ' + a.hit.prim + ', t = ' + String(a.hit.t).replace('.', '\\.') + ')$'));

  /* → moves one row; both sides' diagrams show that row's steps; the detail lists fields. */
  const k = rows.indexOf(tests[0]);
  await page.click('.rs-cv-row[data-row="' + k + '"]');
  const cur = () => page.evaluate(() => window.RS.app.player.cmp.row);
  assert.equal(await cur(), k);
  await page.keyboard.press('ArrowRight');
  assert.equal(await cur(), k + 1);
  assert.equal(await page.$$eval('.rs-cv-current', (e) => e.map((x) => x.dataset.row)).then((x) => x.join()), String(k + 1));
  const drawn = await page.$$eval('.rs-cv-svg', (s) => s.map((x) => x.dataset.step));
  assert.deepEqual(drawn, [String(rows[k + 1].a), String(rows[k + 1].b)]);
  await page.keyboard.press('ArrowLeft');
  assert.equal(await cur(), k);
  const fields = await page.$$eval('.rs-cv-table tr[data-field]', (t) => t.map((x) => x.dataset.field));
  const d = C.differences(a.steps[rows[k].a], b.steps[rows[k].b]);
  assert.ok(fields.includes('kind'));
  assert.deepEqual(fields.slice(0, d.differs.length + d.onlyA.length + d.onlyB.length), d.differs.concat(d.onlyA, d.onlyB));
  assert.ok(await page.$$eval('.rs-cv-svg .rs-focus, .rs-cv-svg [data-object]', (e) => e.length) > 0, 'the test is drawn');
  await shot(page, 'compare-04.png');
  /* English, on the same row. */
  await page.click('button[data-lang="en"]');
  assert.equal(await cur(), k);
  assert.match(await page.textContent('.rs-cv-verdict'), /^same hit: object /);
  assert.equal(await page.textContent('.rs-cv-row[data-row="' + k + '"] .rs-cv-mark'), 'kind differs');
  await page.keyboard.press('End');
  assert.equal(await cur(), rows.length - 1);
  await page.keyboard.press('ArrowRight');
  assert.equal(await cur(), rows.length - 1, '→ stops at the last row');
  assert.deepEqual(errors, []);
  await context.close();
});

test('lesson 19\'s list run against its BVH run: skipped tests and node visits are gaps', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url + '#step=0&lesson=19-acceleration-compared&file=' + ALL);
  await page.waitForSelector('.rs-cv-runs:not([hidden])');
  await page.selectOption('.rs-cv-run-a', 'list');
  await page.selectOption('.rs-cv-run-b', 'bvh');
  await page.click('.rs-cv-run-go');
  await page.waitForSelector('.rs-cv-row');
  const doc = load(ALL), res = C.align(C.side(doc, 'list'), C.side(doc, 'bvh'));
  const rows = await shownRows(page);
  assert.deepEqual(rows.map((r) => ({a: r.a, b: r.b})), expectedRows(res));
  const gapsB = rows.filter((r) => r.b === null), gapsA = rows.filter((r) => r.a === null);
  assert.ok(gapsB.length > 0 && gapsA.length > 0);
  for (const r of gapsB) {
    assert.equal(r.mark, 'onlyA');
    assert.ok('hit' in doc.steps[r.a] && 'object' in doc.steps[r.a], 'a test the BVH skipped: ' + doc.steps[r.a].kind);
  }
  assert.ok(gapsA.some((r) => doc.steps[r.b].kind === 'bvh.node'), 'the BVH\'s node visits are gaps on the list side');
  for (const r of gapsA) assert.equal(r.mark, 'onlyB');
  assert.equal(await page.$$eval('.rs-cv-onlyA .rs-cv-side-b.rs-cv-gap, .rs-cv-onlyA .rs-cv-gap', (e) => e.length), gapsB.length);
  assert.match(await page.textContent('.rs-cv-verdict'), /^(mesmo acerto|same hit)/);
  /* A gap's diagram says so. */
  const g = rows.indexOf(gapsB[0]);
  await page.click('.rs-cv-row[data-row="' + g + '"]');
  assert.deepEqual(await page.$$eval('.rs-cv-svg', (s) => s.map((x) => x.dataset.step)), [String(gapsB[0].a), '']);
  await shot(page, 'compare-19.png');
  assert.deepEqual(errors, []);
  await context.close();
});

test('two files picked in the open dialog open the compare view; Escape closes it', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.setInputFiles('input.rs-file-input', [path.join(TRACES, ALGEBRAIC), path.join(TRACES, DOME)]);
  await page.waitForSelector('.rs-cv-row');
  const res = C.align(C.side(load(ALGEBRAIC)), C.side(load(DOME)));
  assert.deepEqual((await shownRows(page)).map((r) => ({a: r.a, b: r.b})), expectedRows(res));
  await page.keyboard.press('Escape');
  assert.equal(await page.$('.rs-cv'), null);
  assert.equal(await page.isVisible('.rs-main'), true);
  await page.keyboard.press('ArrowRight');
  assert.equal(await H.currentStep(page), 1, 'the player steps again');
  assert.deepEqual(errors, []);
  await context.close();
});
