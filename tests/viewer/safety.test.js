/* Trace text is shown as text: markup and script in a trace run nothing and appear
 * literally; an unknown kind draws a labelled placeholder, never an exception; the
 * viewer's sources never parse strings as HTML. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

const IMG = '<img src=x onerror="window.__pwned=1">';
const SCRIPT = '<script>window.__pwned=2</script>';
const SVGX = '<svg onload="window.__pwned=3"></svg>';

function hostileTrace() {
  const t = H.loadFixture('mini.json');
  t.objects[0].name = IMG + ' ball';
  t.objects[1].name = SCRIPT + ' floor';
  t.materials[1].name = SVGX;
  t.scene = '<b onmouseover="window.__pwned=4">scene</b>.json';
  for (const s of t.steps) {
    if (s.kind === 'shade') s.material = SVGX;
    if (s.kind === 'sphere.algebraic') s.notes = [{id: '<i>x</i>', text: IMG + ' and ' + SCRIPT}];
    if (s.kind === 'scene.intersect' && s.purpose === 'primary') s.purpose = '<img src=y onerror="window.__pwned=5">';
  }
  t.steps.push({id: t.steps.length, parent: null, kind: '<img src=z onerror="window.__pwned=6">', P: [0, 0, 0]});
  return t;
}

async function assertInert(page, label) {
  await page.waitForTimeout(200);
  assert.equal(await page.evaluate(() => window.__pwned), undefined, label + ': nothing ran');
  assert.equal(await page.locator('#raystep img').count(), 0, label + ': no <img> element');
  assert.equal(await page.evaluate(() => document.querySelectorAll('#raystep script, #raystep b, #raystep i').length), 0, label + ': no element from the trace');
}

test('names with <img onerror> and <script> run nothing and show literally', async () => {
  const trace = hostileTrace();
  const dir = H.tmpDir('xss');
  const file = path.join(dir, 'hostile.json');
  fs.writeFileSync(file, JSON.stringify(trace));
  const site = H.site([{file: 'hostile.json', trace: trace, title: {pt: SCRIPT, en: IMG}, text: {pt: IMG, en: SCRIPT}}], 'xss');

  /* 1. From the lesson list (traces/index.js). */
  {
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(site.url);
    const n = trace.steps.length;
    for (let i = 0; i < n; i++) {
      await page.evaluate((i) => window.RS.app.player.go(i), i);
      await assertInert(page, 'lesson list, step ' + i);
    }
    await page.evaluate(() => window.RS.app.player.go(2));
    const text = await page.textContent('#raystep');
    assert.ok(text.includes(IMG + ' ball'), 'the name is shown as text');
    assert.ok(text.includes(IMG + ' and ' + SCRIPT), 'the note is shown as text');
    const svgText = await page.$$eval('svg.rs-diagram text', (els) => els.map((e) => e.textContent).join('\n'));
    assert.ok(svgText.includes(IMG + ' ball'), 'in the diagram too');
    await page.evaluate(() => window.RS.app.player.go(1));
    assert.ok((await page.textContent('#raystep')).includes('<img src=y onerror="window.__pwned=5">'));
    await page.evaluate((n) => window.RS.app.player.go(n - 1), n);
    assert.ok((await page.textContent('.rs-step-head')).includes('<img src=z onerror="window.__pwned=6">'));
    /* Exported figures carry the text as text as well. */
    await page.evaluate(() => window.RS.app.player.go(2));
    const svg = await page.evaluate(() => window.RS.app.player.exportSvgString());
    const parsed = await page.evaluate((s) => {
      const d = new DOMParser().parseFromString(s, 'image/svg+xml');
      return {err: d.getElementsByTagName('parsererror').length, img: d.getElementsByTagName('img').length, script: d.getElementsByTagName('script').length};
    }, svg);
    assert.deepEqual(parsed, {err: 0, img: 0, script: 0});
    await assertInert(page, 'lesson list');
    assert.deepEqual(errors, []);
    await context.close();
  }

  /* 2. Opened with the file picker. */
  {
    const blank = H.site(null, 'xss-picker');
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(blank.url + '#step=2');
    await page.setInputFiles('input.rs-file-input', file);
    await page.waitForFunction(() => window.RS.app.player.trace !== null);
    assert.ok((await page.textContent('#raystep')).includes(IMG + ' ball'));
    await page.keyboard.press('End');
    await assertInert(page, 'file picker');
    assert.deepEqual(errors.filter((e) => !/ERR_FILE_NOT_FOUND|Failed to load resource/.test(e)), []);
    await context.close();
  }

  /* 3. Embedded in a standalone page ("</script>" inside the JSON must not end the script). */
  {
    const url = H.standalone(trace, path.join(dir, 'hostile.html'));
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(url + '#step=2');
    assert.equal(await H.currentStep(page), 2);
    assert.ok((await page.textContent('#raystep')).includes(SCRIPT + ' floor'));
    await assertInert(page, 'standalone');
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('an unknown kind renders the labelled placeholder', async () => {
  const t = H.loadFixture('mini.json');
  const n = t.steps.length;
  t.steps.push({id: n, parent: null, kind: 'octree.node', min: [-1, -1, -1], max: [1, 1, 1], bv_t: 3.2, near_child: 1, far_child: 2, P0: [0, 0, 5], V: [0, 0, -1]});
  t.steps.push({id: n + 1, parent: n, kind: 'kdtree.cell', cell: [1, 2, 3]});
  t.steps.push({id: n + 2, parent: null, kind: 'sphere.algebraic', note: 'a known kind with its fields missing'});
  t.objects.push({id: 2, type: 'torus', name: 'can', bounds: {min: [1, -1, -1], max: [2, 1, 0]}});
  const site = H.site([{file: 'unknown.json', trace: t}], 'unknown');
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url + '#step=' + n);
  assert.equal(await H.currentStep(page), n);
  assert.equal(await page.evaluate(() => document.querySelector('svg.rs-diagram').classList.contains('rs-is-placeholder')), true);
  assert.equal(await page.textContent('svg.rs-diagram .rs-placeholder-kind'), 'octree.node');
  assert.equal(await page.locator('svg.rs-diagram .rs-placeholder-box').count(), 1, 'its box min..max is drawn');
  /* In the page's language: Portuguese writes the decimal comma (issue 13). */
  const lang = await page.evaluate(() => window.RS.app.player.lang);
  assert.equal(await page.textContent('.rs-values [data-path="bv_t"]'), lang === 'pt' ? '3,2' : '3.2', 'its values are listed');
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.textContent('svg.rs-diagram .rs-placeholder-kind'), 'kdtree.cell');
  await page.keyboard.press('ArrowRight');
  assert.equal(await H.currentStep(page), n + 2, 'a broken known step still shows');
  assert.ok((await page.locator('svg.rs-diagram *').count()) > 5);
  /* The generic object drawer names an object of a type no drawer knows. */
  assert.ok((await page.$$eval('.rs-svg-wrap svg text', (e) => e.map((x) => x.textContent))).includes('can'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the viewer sources never parse strings as HTML and can be inlined', () => {
  const files = [];
  (function walk(d) {
    for (const e of fs.readdirSync(d, {withFileTypes: true})) {
      const p = path.join(d, e.name);
      if (e.isDirectory()) walk(p); else if (/\.(js|css)$/.test(e.name)) files.push(p);
    }
  })(H.VIEWER);
  assert.ok(files.length >= 13);
  for (const f of files) {
    const src = fs.readFileSync(f, 'utf8');
    assert.doesNotMatch(src, /\.innerHTML|\.outerHTML|insertAdjacentHTML|document\.write|\beval\(|new Function/, f);
    /* Inlined into <script>/<style>, these would end it or open a comment. */
    assert.doesNotMatch(src, /<\/(script|style)|<!--/i, f);
  }
  /* index.html lists local files in exactly the form the --html writer inlines. */
  const html = fs.readFileSync(path.join(H.VIEWER, 'index.html'), 'utf8').split('\n');
  const refs = html.filter((l) => /<(script|link)\b/.test(l));
  for (const l of refs) assert.match(l, /^(<link rel="stylesheet" href="[\w./-]+">|<script src="[\w./-]+"><\/script>)$/, l);
  const srcs = refs.map((l) => /(?:src|href)="([^"]+)"/.exec(l)[1]);
  for (const s of srcs) if (!s.startsWith('../')) assert.ok(fs.existsSync(path.join(H.VIEWER, s)), s);
  assert.ok(srcs.indexOf('../traces/index.js') >= 0 && srcs.indexOf('../traces/index.js') < srcs.indexOf('app.js'));
  assert.equal(srcs[srcs.length - 1], 'app.js');
});
