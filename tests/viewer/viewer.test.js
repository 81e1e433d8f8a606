/* The viewer in headless Chromium: every trace replays without a console error,
 * keys and buttons visit every step, the values shown are the trace's, #step=N opens
 * step N, figures export, a standalone page works from a temporary folder. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

/* The step kinds the trace format defines: the kinds of the schema's step, one
 * `if: {properties: {kind: {const: K}}}` per kind (src/trace.schema.json). Every one
 * of them has its own diagram, never the placeholder. */
const SCHEMA_KINDS = require('../../src/trace.schema.json').$defs.step.allOf
  .map((c) => c.if && c.if.properties && c.if.properties.kind && c.if.properties.kind.const)
  .filter((k) => typeof k === 'string');

let browser;
let traces;
let lessonSite;

before(async () => {
  browser = await H.launch();
  traces = H.allTraces();
  lessonSite = H.site(traces.map((t) => ({file: t.file, trace: t.trace})), 'lessons');
});
after(async () => { if (browser) await browser.close(); });

async function openLesson(file, hash) {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(lessonSite.url + (hash || ''));
  if (file) {
    const k = traces.findIndex((t) => t.file === file);
    await page.selectOption('.rs-lesson-field select', String(k));
  }
  return {page, errors, context};
}

/* The trace's values flattened the way the table shows them. */
function flatten(obj, prefix, out) {
  for (const key of Object.keys(obj)) {
    if (!prefix && key === 'notes') continue;
    const v = obj[key];
    const p = prefix ? prefix + '.' + key : key;
    const isVec = (a) => Array.isArray(a) && a.length === 3 && a.every((x) => typeof x === 'number' || typeof x === 'string');
    if (Array.isArray(v) && v.length && v[0] && typeof v[0] === 'object' && !Array.isArray(v[0])) {
      v.forEach((x, i) => flatten(x, p + '[' + i + ']', out));
    } else if (Array.isArray(v) && v.length && v.every(isVec) && !isVec(v)) {
      v.forEach((x, i) => out.push([p + '[' + i + ']', x]));
    } else if (v && typeof v === 'object' && !Array.isArray(v)) {
      flatten(v, p, out);
    } else {
      out.push([p, v]);
    }
  }
  return out;
}

/* A value as shown ("(1, -2, 3)", "0.5", "null", "inf") back to JSON-comparable form. */
/* A value as the table shows it, in the page's language: Portuguese writes the decimal comma
 * and separates a vector's components by "; " (issue 13); both write − for minus. */
function parseShown(text, lang) {
  const pt = lang === 'pt';
  const num = (s) => {
    const plain = (pt ? s.replace(',', '.') : s).replace('\u2212', '-');
    return /^-?(\d|\.)/.test(plain) && !isNaN(Number(plain)) ? Number(plain) : s;
  };
  if (text.startsWith('(') && text.endsWith(')')) return text.slice(1, -1).split(pt ? '; ' : ', ').map(num);
  if (text === 'null') return null;
  if (text === 'true') return true;
  if (text === 'false') return false;
  return num(text);
}

test('every trace loads and draws every step with no console error', async () => {
  assert.ok(traces.length >= 5, 'fixtures present');
  /* The schema's layout is what the list is read from: an empty list would check nothing. */
  assert.ok(SCHEMA_KINDS.length >= 27 && SCHEMA_KINDS.indexOf('camera.ray') >= 0, 'kinds from the schema: ' + SCHEMA_KINDS.join(' '));
  const {page, errors, context} = await openLesson(null);
  for (let k = 0; k < traces.length; k++) {
    await page.selectOption('.rs-lesson-field select', String(k));
    const n = traces[k].trace.steps.length;
    const res = await page.evaluate(({n, kinds}) => {
      const p = window.RS.app.player;
      const bad = [];
      for (let i = 0; i < n; i++) {
        p.go(i);
        const svg = document.querySelector('svg.rs-diagram');
        const known = kinds.indexOf(p.step().kind) >= 0;
        if (svg.getAttribute('data-step') !== String(i)) bad.push(i + ': data-step');
        if (known && svg.classList.contains('rs-is-placeholder')) bad.push(i + ': placeholder for ' + p.step().kind);
        if (svg.querySelectorAll('.rs-step *').length === 0) bad.push(i + ': empty diagram');
        if (p.lastError) { bad.push(i + ': ' + p.lastError.message); p.lastError = null; }
      }
      return {bad, n: p.ix.n};
    }, {n, kinds: SCHEMA_KINDS});
    assert.equal(res.n, n, traces[k].file);
    assert.deepEqual(res.bad, [], traces[k].file);
    /* The top view draws too. */
    await page.click('button[data-mode="top"]');
    const top = await page.evaluate((n) => {
      const p = window.RS.app.player;
      for (let i = 0; i < n; i++) { p.go(i); if (p.lastError) return p.lastError.message; }
      p.setMode('ray');
      return null;
    }, n);
    assert.equal(top, null, traces[k].file + ' (top view)');
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('keys visit every step: ArrowRight, ArrowLeft, Home, End, Space', async () => {
  const file = 'lesson01-center.json';
  const n = traces.find((t) => t.file === file).trace.steps.length;
  const {page, errors, context} = await openLesson(file);
  await page.keyboard.press('Home');
  assert.equal(await H.currentStep(page), 0);
  for (let i = 1; i < n; i++) {
    await page.keyboard.press('ArrowRight');
    assert.equal(await H.currentStep(page), i);
  }
  await page.keyboard.press('ArrowRight');
  assert.equal(await H.currentStep(page), n - 1, 'stays on the last step');
  for (let i = n - 2; i >= 0; i--) {
    await page.keyboard.press('ArrowLeft');
    assert.equal(await H.currentStep(page), i);
  }
  await page.keyboard.press('End');
  assert.equal(await H.currentStep(page), n - 1);
  await page.keyboard.press('Home');
  assert.equal(await H.currentStep(page), 0);
  /* Space plays at the fastest speed, Space again pauses. */
  await page.selectOption('select.rs-speed', '32');
  await page.keyboard.press(' ');
  await page.waitForFunction(() => window.RS.app.player.index >= 3);
  await page.keyboard.press(' ');
  const paused = await H.currentStep(page);
  assert.equal(await page.evaluate(() => window.RS.app.player.playing), false);
  await page.waitForTimeout(150);
  assert.equal(await H.currentStep(page), paused, 'paused');
  /* Playing runs to the end and stops there. */
  await page.keyboard.press(' ');
  await page.waitForFunction((n) => window.RS.app.player.index === n - 1 && !window.RS.app.player.playing, n, {timeout: 10000});
  assert.deepEqual(errors, []);
  await context.close();
});

test('buttons and the timeline visit every step; the tree jumps', async () => {
  const file = 'lesson01-shadow.json';
  const n = traces.find((t) => t.file === file).trace.steps.length;
  const {page, errors, context} = await openLesson(file);
  await page.click('button.rs-last');
  assert.equal(await H.currentStep(page), n - 1);
  await page.click('button.rs-first');
  assert.equal(await H.currentStep(page), 0);
  assert.equal(await page.isDisabled('button.rs-prev'), true);
  for (let i = 1; i < n; i++) {
    await page.click('button.rs-next');
    assert.equal(await H.currentStep(page), i);
    assert.equal(await page.textContent('.rs-counter'), (i + 1) + ' / ' + n, 'counted from 1');
  }
  assert.equal(await page.isDisabled('button.rs-next'), true);
  for (let i = n - 2; i >= 0; i -= 7) {
    for (let k = 0; k < Math.min(7, i + 1) && (await H.currentStep(page)) > i; k++) await page.click('button.rs-prev');
  }
  await page.click('button.rs-last');
  assert.equal(await H.currentStep(page), n - 1);
  await page.click('button.rs-first');
  await page.fill('input.rs-slider', '9');
  assert.equal(await H.currentStep(page), 9);
  await page.click('.rs-row[data-pos="12"]');
  assert.equal(await H.currentStep(page), 12);
  await page.waitForSelector('.rs-row.rs-current[data-pos="12"]');
  /* Collapsing a node hides its children; the caret toggles. */
  const rowsBefore = await page.locator('.rs-row').count();
  await page.click('.rs-row[data-pos="1"] .rs-caret');
  assert.ok((await page.locator('.rs-row').count()) < rowsBefore);
  /* The kind ticks of the timeline are drawn. */
  assert.ok((await page.locator('svg.rs-ticks path').count()) >= 5);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the values shown equal the trace\'s, and the formula uses the step\'s numbers', async () => {
  const {page, errors, context} = await openLesson('lesson01-center.json');
  /* As traces/index.js carries it (JSON.stringify writes -0 as 0). */
  const trace = JSON.parse(JSON.stringify(traces.find((t) => t.file === 'lesson01-center.json').trace));
  const lang = await page.evaluate(() => window.RS.app.player.lang);
  for (let i = 0; i < trace.steps.length; i++) {
    await page.evaluate((i) => window.RS.app.player.go(i), i);
    const shown = await page.$$eval('.rs-values [data-path]', (els) => els.map((e) => [e.getAttribute('data-path'), e.textContent]));
    const want = flatten(trace.steps[i], '', []);
    assert.deepEqual(shown.map((r) => r[0]), want.map((r) => r[0]), 'fields of step ' + i);
    for (let k = 0; k < want.length; k++) assert.deepEqual(parseShown(shown[k][1], lang), want[k][1], 'step ' + i + ' ' + want[k][0]);
  }
  /* b = 2 V·(P0 − O) with the step's own numbers, rounded to 4 significant digits. */
  const s = trace.steps.find((x) => x.kind === 'sphere.algebraic' && x.hit);
  await page.evaluate((i) => window.RS.app.player.go(i), s.id);
  const lines = await page.$$eval('.rs-fline', (els) => els.map((e) => e.textContent));
  const b = lines.find((l) => l.startsWith('b = 2 V'));
  const minus = (x) => {
    const text = String(Number(x.toPrecision(4))).replace('-', '\u2212');
    return lang === 'pt' ? text.replace('.', ',') : text;
  };
  assert.ok(b.endsWith('= ' + minus(s.b)), b);
  assert.ok(b.includes('(' + s.V.map(minus).join(lang === 'pt' ? '; ' : ', ') + ')'), b);
  /* Each number's tooltip holds it at full precision, written in the page's language. */
  const titles = await page.$$eval('.rs-fline .rs-num[title]', (els) => els.map((e) => e.getAttribute('title')));
  assert.ok(titles.map((x) => parseShown(x, lang)).includes(s.b), 'full precision in a tooltip: ' + s.b + ' among ' + titles.join(' | '));
  assert.deepEqual(errors, []);
  await context.close();
});

test('#step=N opens step N; hashchange and reload keep it', async () => {
  const {page, errors, context} = await H.newPage(browser);
  const url = lessonSite.url;
  await page.goto(url + '#step=5');
  assert.equal(await H.currentStep(page), 5);
  assert.equal(await page.getAttribute('svg.rs-diagram', 'data-step'), '5');
  await page.evaluate(() => { window.location.hash = '#step=7'; });
  await page.waitForFunction(() => window.RS.app.player.index === 7);
  await page.keyboard.press('ArrowRight');
  assert.match(await page.evaluate(() => window.location.hash), /^#step=8(&|$)/);
  await page.reload();
  assert.equal(await H.currentStep(page), 8);
  /* A lesson in the address opens that lesson, on a hash change and on a reload. */
  await page.goto(url + '#step=3&file=lesson01-shadow.json');
  await page.waitForFunction(() => window.RS.app.player.meta.name === 'lesson01-shadow.json');
  assert.equal(await H.currentStep(page), 3);
  await page.reload();
  assert.equal(await page.evaluate(() => window.RS.app.player.meta.name), 'lesson01-shadow.json');
  assert.equal(await H.currentStep(page), 3);
  /* Out of range: the last step. */
  await page.goto(url + '#step=99999');
  await page.reload();
  assert.equal(await H.currentStep(page), await page.evaluate(() => window.RS.app.player.ix.n - 1));
  assert.deepEqual(errors, []);
  await context.close();
});

test('export SVG gives a parseable SVG file, export PNG a PNG', async () => {
  const {page, errors, context} = await openLesson('lesson01-center.json');
  await page.evaluate(() => window.RS.app.player.go(6));
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('button.rs-export-svg')]);
  const file = path.join(H.tmpDir('export'), dl.suggestedFilename());
  await dl.saveAs(file);
  assert.match(dl.suggestedFilename(), /\.svg$/);
  const text = fs.readFileSync(file, 'utf8');
  assert.match(text, /^<\?xml/);
  const check = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const err = doc.getElementsByTagName('parsererror').length;
    const root = doc.documentElement;
    return {err, name: root.localName, ns: root.namespaceURI, texts: root.querySelectorAll('text').length, styled: root.querySelectorAll('[style]').length};
  }, text);
  assert.equal(check.err, 0);
  assert.equal(check.name, 'svg');
  assert.equal(check.ns, 'http://www.w3.org/2000/svg');
  assert.ok(check.texts > 5 && check.styled > 20, JSON.stringify(check));
  /* The exported SVG renders on its own (no page stylesheet). */
  const p2 = await context.newPage();
  await p2.goto(require('url').pathToFileURL(file).href);
  const box = await p2.evaluate(() => { const r = document.documentElement.getBoundingClientRect(); return [r.width, r.height]; });
  assert.ok(box[0] > 100 && box[1] > 100);
  await p2.close();
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('button.rs-export-png')]);
  const pfile = path.join(H.tmpDir('export'), png.suggestedFilename());
  await png.saveAs(pfile);
  const head = fs.readFileSync(pfile).subarray(0, 8);
  assert.deepEqual([...head], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the PT/EN switch and the theme switch relabel the page', async () => {
  const {page, errors, context} = await openLesson('lesson01-center.json');
  await page.evaluate(() => window.RS.app.player.go(2));
  await page.click('button[data-lang="pt"]');
  assert.equal(await page.textContent('.rs-step-title'), 'Raio\u2013esfera: m\u00e9todo alg\u00e9brico');
  assert.equal(await page.textContent('button[data-mode="top"]'), 'Vista de topo');
  await page.click('button[data-lang="en"]');
  assert.equal(await page.textContent('.rs-step-title'), 'Ray\u2013sphere: algebraic method');
  const before = await page.getAttribute('#raystep', 'data-theme');
  await page.click('.rs-theme-btn');
  assert.notEqual(await page.getAttribute('#raystep', 'data-theme'), before);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a standalone page works from a temporary folder', async () => {
  const dir = H.tmpDir('standalone');
  const trace = H.loadFixture('lesson01-sail-barycentric.json');
  const url = H.standalone(trace, path.join(dir, 'trace.html'));
  const {page, errors, context} = await H.newPage(browser);
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(url + '#step=10');
  assert.equal(await H.currentStep(page), 10);
  assert.equal(await page.getAttribute('svg.rs-diagram', 'data-kind'), 'triangle.barycentric');
  await page.keyboard.press('End');
  assert.equal(await H.currentStep(page), trace.steps.length - 1);
  assert.ok(requests.every((u) => u === url + '#step=10' || u.startsWith('data:') || u === url), requests.join('\n'));
  assert.equal(await page.isHidden('.rs-lesson-field'), true, 'no lesson list on a standalone page');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a file opened with the picker or dropped on the page replays', async () => {
  const site = H.site(null, 'nolist');
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  /* No traces/index.js: the page still works, showing how to open a trace. */
  assert.equal(await page.isVisible('.rs-empty-card'), true);
  await page.setInputFiles('input.rs-file-input', path.join(H.FIXTURES, 'mini.json'));
  await page.waitForFunction(() => window.RS.app.player.trace !== null);
  assert.equal(await page.evaluate(() => window.RS.app.player.ix.n), H.loadFixture('mini.json').steps.length);
  const text = fs.readFileSync(path.join(H.FIXTURES, 'lesson01-miss.json'), 'utf8');
  await page.evaluate((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'dropped.json', {type: 'application/json'}));
    const root = document.getElementById('raystep');
    root.dispatchEvent(new DragEvent('dragenter', {dataTransfer: dt, bubbles: true}));
    root.dispatchEvent(new DragEvent('drop', {dataTransfer: dt, bubbles: true, cancelable: true}));
  }, text);
  await page.waitForFunction(() => window.RS.app.player.meta.name === 'dropped.json');
  assert.equal(await page.evaluate(() => window.RS.app.player.trace.hit), null);
  /* A broken file: a message, not an exception. */
  await page.setInputFiles('input.rs-file-input', {name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"steps": [')});
  await page.waitForSelector('.rs-banner-error:not([hidden])');
  assert.match(await page.textContent('.rs-banner'), /bad\.json/);
  /* Only the missing traces/index.js may have been reported. */
  assert.deepEqual(errors.filter((e) => !/ERR_FILE_NOT_FOUND|Failed to load resource/.test(e)), []);
  await context.close();
});

test('the lesson list shows each lesson\'s title, text and caption (index.js as make traces writes it)', async () => {
  const site = H.site([
    {lesson: '01-first-image', file: '01-first-image.centre.json', trace: H.loadFixture('lesson01-center.json'),
     title: {pt: 'A primeira imagem', en: 'The first image'},
     text: {pt: ['Um raio por pixel.', 'Segundo par\u00e1grafo.'], en: ['One ray per pixel.', 'Second paragraph.']},
     name: 'Centre', caption: {pt: 'O pixel do meio.', en: 'The middle pixel.'}},
    {lesson: 'mini', file: 'mini.json', trace: H.loadFixture('mini.json')},
  ], 'index');
  const js = fs.readFileSync(path.join(site.dir, 'traces', 'index.js'), 'utf8');
  assert.match(js, /^\/\/ Generated by lessons\/make_traces\.js/);
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.click('button[data-lang="en"]');
  const options = await page.$$eval('.rs-lesson-field option', (o) => o.map((x) => x.textContent));
  assert.equal(options.length, 2);
  assert.equal(options[0], '01 \u00b7 The first image \u2014 Centre (pixel 160,120)');
  assert.equal(await page.textContent('.rs-lesson summary'), 'Lesson: The first image');
  assert.equal(await page.locator('.rs-lesson-text p').count(), 2);
  assert.match(await page.textContent('.rs-trace-caption'), /The middle pixel\./);
  await page.click('button[data-lang="pt"]');
  assert.match(await page.textContent('.rs-trace-caption'), /O pixel do meio\./);
  assert.equal(await page.textContent('.rs-lesson-text p'), 'Um raio por pixel.');
  await page.selectOption('.rs-lesson-field select', '1');
  assert.equal(await page.evaluate(() => window.RS.app.player.meta.name), 'mini.json');
  assert.deepEqual(errors, []);
  await context.close();
});

/* The real thing, when a built raystep is at hand (make test sets RAYSTEP). */
const raystepBin = H.raystepBin;

test('raystep trace --html writes a page that replays from a temporary folder', {skip: raystepBin() ? false : 'no built raystep'}, async () => {
  const bin = raystepBin();
  const dir = H.tmpDir('html');
  const {execFileSync} = require('child_process');
  execFileSync(bin, ['trace', 'lessons/01-first-image/scene.json', '--pixel', '250,140', '--triangle', 'barycentric',
    '-o', path.join(dir, 't.json'), '--html', path.join(dir, 't.html')], {cwd: H.ROOT, stdio: 'ignore'});
  const trace = JSON.parse(fs.readFileSync(path.join(dir, 't.json'), 'utf8'));
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(require('url').pathToFileURL(path.join(dir, 't.html')).href + '#step=4');
  assert.equal(await H.currentStep(page), 4);
  assert.equal(await page.evaluate(() => window.RS.app.player.ix.n), trace.steps.length);
  for (let i = 0; i < trace.steps.length; i++) {
    await page.keyboard.press(i === 0 ? 'Home' : 'ArrowRight');
    assert.equal(await page.getAttribute('svg.rs-diagram', 'data-kind'), trace.steps[i].kind);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a lesson\'s pictures (the cost maps) show under its text, and only plain relative PNG paths load', async () => {
  const site = H.site([
    {lesson: '15-bvh', file: 'with-images.json', trace: H.loadFixture('mini.json'), title: {pt: 'BVH', en: 'BVH'},
     text: {pt: ['Texto.'], en: ['Text.']},
     images: [{src: 'pic.png', caption: {pt: 'Custo com bvh', en: 'Cost with bvh'}},
              {src: 'javascript:alert(1)//.png', caption: {pt: 'mau', en: 'bad'}}]},
  ], 'images');
  // A real PNG beside the page: the lesson 15 cost map.
  fs.copyFileSync(path.join(H.ROOT, 'lessons', '15-bvh', 'heatmap-bvh.png'), path.join(site.dir, 'viewer', 'pic.png'));
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.click('button[data-lang="en"]');
  const figures = await page.$$eval('.rs-lesson-figure', (fs) => fs.map((f) => ({
    src: f.querySelector('img').getAttribute('src'), caption: f.querySelector('figcaption').textContent})));
  assert.deepEqual(figures, [{src: 'pic.png', caption: 'Cost with bvh'}]);
  await page.evaluate(() => { document.querySelector('.rs-lesson').open = true; });
  await page.waitForFunction(() => { const i = document.querySelector('.rs-lesson-figure img'); return i && i.complete && i.naturalWidth > 0; });
  const width = await page.$eval('.rs-lesson-figure img', (i) => i.naturalWidth);
  assert.equal(width, 320);
  assert.deepEqual(errors, []);
  await context.close();
});
