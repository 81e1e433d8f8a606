/* studio.test.js: the studio page of `raystep serve` in headless chromium: it shows
 * the render; a click or a tap on a pixel, or the arrow keys and Enter, traces that pixel
 * (the player then holds the trace whose camera ray is through that I,J, the bytes of
 * `raystep trace`), at its first step or at the first of the kind shown; switching the
 * accelerator, a method, the size or the samples re-traces it; a bad request shows the
 * command line's message; the scene editor; the lessons' picker; and compare: the pixel
 * under two option sets in the compare view, both sides `raystep trace`'s bytes, the
 * verdict the CLI's hits, by mouse and by keyboard alone. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const {LESSON, cli, cliMessage, start, stop} = require('./util.js');
const H = require('../viewer/helpers.js');

test('the studio: click a pixel, see its trace', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth > 0);
  const size = await page.evaluate(() => {
    const img = document.getElementById('rs-studio-image');
    return {w: img.naturalWidth, h: img.naturalHeight};
  });
  assert.deepEqual(size, {w: 320, h: 240});

  /* Clicks the centre of pixel (i, j) as drawn, waits for its trace in the player. */
  const clickPixel = async (i, j) => {
    const box = await page.locator('#rs-studio-image').boundingBox();
    const scale = box.width / size.w; // square pixels; the cost map adds its legend below the rows
    await page.mouse.click(box.x + (i + 0.5) * scale, box.y + (j + 0.5) * scale);
    await page.waitForFunction((want) => document.body.getAttribute('data-traced') === want, i + ',' + j);
  };
  const shown = () => page.evaluate(() => {
    const tr = window.RS.app.player.trace;
    return {pixel: tr.pixel, accel: tr.accel, text: JSON.stringify(tr), index: window.RS.app.player.index};
  });

  await clickPixel(120, 110);
  let got = await shown();
  assert.deepEqual(got.pixel, [120, 110]);
  assert.equal(got.text, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--pixel', '120,110']).stdout)));
  assert.equal(got.index, 0, 'opened at its first step');

  await clickPixel(7, 230);
  assert.deepEqual((await shown()).pixel, [7, 230]);

  // The accelerator switched: the same pixel, traced through the BVH.
  await page.evaluate(() => document.body.removeAttribute('data-traced'));
  await page.selectOption('#rs-studio-accel', 'bvh');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '7,230');
  got = await shown();
  assert.equal(got.accel, 'bvh');
  assert.equal(got.text, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--pixel', '7,230', '--accel', 'bvh']).stdout)));
  // A method switched: the same pixel again, the BVH's, with the geometric sphere test.
  await page.evaluate(() => document.body.removeAttribute('data-traced'));
  await page.selectOption('#rs-studio-sphere', 'geometric');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '7,230');
  assert.equal((await shown()).text, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--pixel', '7,230', '--accel', 'bvh', '--sphere', 'geometric']).stdout)));

  // The keys: two to the right, one up, Enter.
  await page.focus('#rs-studio-picture');
  for (const k of ['ArrowRight', 'ArrowRight', 'ArrowUp']) await page.keyboard.press(k);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '9,229');

  // The heatmap replaces the render, with the same size.
  await page.check('#rs-studio-heatmap');
  await page.waitForFunction(() => /api\/heatmap/.test(document.getElementById('rs-studio-image').src) &&
    document.getElementById('rs-studio-image').complete);

  assert.deepEqual(errors, [], 'no error in the page so far');
  // On the cost map (the render's rows, a legend below) a click still means the render's pixel.
  await clickPixel(200, 239);
  assert.deepEqual((await shown()).pixel, [200, 239]);
  // and a click on the legend, below the last row, traces nothing (the status says so at once).
  const box = await page.locator('#rs-studio-image').boundingBox();
  await page.mouse.click(box.x + 200.5 * box.width / size.w, box.y + 250.5 * box.width / size.w);
  assert.match(await page.textContent('#rs-studio-status'), /^pixel 200,239: \d+ steps/);

  // An error is shown with the command line's message (the browser logs the 400).
  await page.evaluate(() => window.RS.studio.trace([400, 1]));
  await page.waitForFunction(() => document.getElementById('rs-studio-error').textContent !== '');
  assert.equal(await page.textContent('#rs-studio-error'), '--pixel 400,1 is outside the 320x240 image');
  assert.deepEqual(errors, ['Failed to load resource: the server responded with a status of 400 (Bad Request)']);
  await page.screenshot({path: require('path').join(H.tmpDir('studio'), 'studio.png'), fullPage: false});
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('the studio\'s scene editor: an error shown at its line; a save and an edit on disk re-render', async (t) => {
  const fs = require('fs');
  const path = require('path');
  const dir = H.tmpDir('studio-edit');
  const scene = path.join(dir, 'scene.json');
  const good = fs.readFileSync(path.join(__dirname, '..', '..', LESSON), 'utf8');
  fs.writeFileSync(scene, good);
  const s = await start([scene, '--writable']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 320 &&
    document.getElementById('rs-studio-scene').value.length > 0);
  assert.equal(await page.inputValue('#rs-studio-scene'), good, 'the editor holds the file');
  await page.click('#rs-studio-editor summary');
  const lines = good.split('\n');
  const lineOf = (needle) => lines.findIndex((l) => l.includes(needle)) + 1;
  const saveAndWaitForError = async (text) => {
    await page.fill('#rs-studio-scene', text);
    await page.evaluate(() => { document.getElementById('rs-studio-scene-error').textContent = ''; });
    await page.click('#rs-studio-scene-save');
    await page.waitForFunction(() => document.getElementById('rs-studio-scene-error').textContent !== '');
    return page.evaluate(() => {
      const mark = document.querySelector('#rs-studio-scene-excerpt mark');
      return {error: document.getElementById('rs-studio-scene-error').textContent,
        line: mark ? Number(mark.getAttribute('data-line')) : 0, marked: mark ? mark.textContent : ''};
    });
  };

  // A JSON syntax error: the message at FILE:LINE:COL, that line highlighted.
  const broken = good.replace('"towards": [0, -0.15, -1],', '"towards": [0, -0.15, -1]');
  assert.notEqual(broken, good);
  let got = await saveAndWaitForError(broken);
  const m = /^(.*scene\.json):(\d+):(\d+): JSON syntax error/.exec(got.error);
  assert.ok(m, got.error);
  assert.equal(m[1], scene);
  assert.equal(got.line, Number(m[2]));
  assert.equal(got.line, lineOf('"up": [0, 1, 0]'), 'the line after the missing comma');
  assert.ok(got.marked.includes('"up": [0, 1, 0]'), got.marked);

  // A bad value: the message names its JSON path, and the page finds that path's line.
  const negative = good.replace('"radius": 0.7', '"radius": -0.7');
  got = await saveAndWaitForError(negative);
  assert.equal(got.error, scene + ': objects[1].radius: must be positive, got -0.7');
  assert.equal(got.line, lineOf('"blue ball"'));
  assert.ok(got.marked.includes('"radius": -0.7'), got.marked);
  assert.equal(fs.readFileSync(scene, 'utf8'), good, 'a refused scene is not written');
  assert.deepEqual(errors.filter((e) => !/status of 400/.test(e)), []);

  // A good edit saved from the page: written, and the picture follows (160x120 now).
  const small = good.replace('"image": {"width": 320, "height": 240}', '"image": {"width": 160, "height": 120}');
  await page.fill('#rs-studio-scene', small);
  await page.click('#rs-studio-scene-save');
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 160);
  assert.equal(fs.readFileSync(scene, 'utf8'), small);
  assert.equal(await page.textContent('#rs-studio-scene-error'), '');

  // The file edited on disk, as in the user's own editor: the page re-renders it.
  const version = Number(await page.getAttribute('body', 'data-scene-version'));
  const wide = good.replace('"image": {"width": 320, "height": 240}', '"image": {"width": 200, "height": 150}');
  fs.writeFileSync(scene, wide);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 200, null, {timeout: 10000});
  assert.equal(await page.inputValue('#rs-studio-scene'), wide, 'the editor shows the new text');
  assert.ok(Number(await page.getAttribute('body', 'data-scene-version')) > version);
  // The pixel traced now is traced in the new scene: its camera ray has the new size.
  await page.evaluate(() => window.RS.studio.trace([199, 149]));
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '199,149');
  assert.equal(await page.evaluate(() => JSON.stringify(window.RS.app.player.trace)),
    JSON.stringify(JSON.parse(cli(['trace', scene, '--pixel', '199,149']).stdout)));
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('the studio over the lessons: the lesson\'s text and traced pixels, hover, the costliest pixels', async (t) => {
  const fs = require('fs');
  const path = require('path');
  const s = await start(['lessons']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  const lessonOf = (name) => JSON.parse(fs.readFileSync(path.join(__dirname, '..', '..', 'lessons', name, 'lesson.json'), 'utf8'));
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth > 0 &&
    !document.getElementById('rs-studio-lesson-info').hidden);

  // The picker's lesson: its title and text, a button per traced pixel.
  const first = lessonOf('01-first-image');
  const info = () => page.evaluate(() => ({
    title: document.querySelector('#rs-studio-lesson-info h2').textContent,
    paragraphs: document.querySelectorAll('#rs-studio-lesson-info p').length,
    pixels: Array.from(document.querySelectorAll('#rs-studio-lesson-info button')).map((b) => b.getAttribute('data-pixel')),
    names: Array.from(document.querySelectorAll('#rs-studio-lesson-info button')).map((b) => b.textContent)}));
  let got = await info();
  assert.equal(got.title, first.title.pt);
  assert.equal(got.paragraphs, first.text.pt.length);
  assert.deepEqual(got.pixels, first.traces.map((tr) => tr.pixel.join(',')));
  // Each named in the page's language (Portuguese, the default), then its I,J.
  assert.deepEqual(got.names, first.traces.map((tr) => (tr.name && typeof tr.name === 'object' ? tr.name.pt : tr.name || '') + ' ' + tr.pixel.join(',')));
  assert.ok(got.names.every((n) => !/object Object/.test(n)), got.names.join(' | '));
  // A traced pixel's button traces it, as the lesson's trace was made.
  await page.click('#rs-studio-lesson-info button >> nth=0');
  await page.waitForFunction((want) => document.body.getAttribute('data-traced') === want, first.traces[0].pixel.join(','));
  assert.equal(await page.evaluate(() => JSON.stringify(window.RS.app.player.trace)), JSON.stringify(JSON.parse(
    cli(['trace', LESSON, '--pixel', first.traces[0].pixel.join(','), '--accel', 'list', ...first.traces[0].args]).stdout)));

  // Hovering: I,J and what the pixel hits.
  const box = await page.locator('#rs-studio-image').boundingBox();
  const scale = box.width / 320;
  await page.mouse.move(box.x + 160.5 * scale, box.y + 120.5 * scale);
  await page.waitForFunction(() => /^pixel 160,120: sphere "gold ball" \(objects\[2\], t = 7\.848\)$/.test(
    document.getElementById('rs-studio-hover').textContent));
  await page.mouse.move(box.x + 5.5 * scale, box.y + 5.5 * scale);
  await page.waitForFunction(() => document.getElementById('rs-studio-hover').textContent === 'pixel 5,5: fundo / background');

  // The cost map: its costliest pixels, one click from their traces.
  await page.check('#rs-studio-heatmap');
  await page.waitForFunction(() => document.querySelectorAll('#rs-studio-costliest button').length === 8);
  const costly = await page.getAttribute('#rs-studio-costliest button >> nth=0', 'data-pixel');
  const api = JSON.parse(await page.evaluate(() => fetch('api/costliest?accel=list').then((r) => r.text())));
  assert.equal(costly, api.pixels[0].pixel.join(','));
  await page.click('#rs-studio-costliest button >> nth=0');
  await page.waitForFunction((want) => document.body.getAttribute('data-traced') === want, costly);
  const tr = await page.evaluate(() => window.RS.app.player.trace);
  assert.equal(tr.stats.primitive_tests + tr.stats.node_visits, api.pixels[0].cost, 'the costliest pixel\'s trace counts its cost');

  // Another lesson picked: its text.
  await page.selectOption('#rs-studio-lesson', '15-bvh');
  await page.waitForFunction((want) => {
    const h = document.querySelector('#rs-studio-lesson-info h2');
    return h && h.textContent === want;
  }, lessonOf('15-bvh').title.pt);
  got = await info();
  assert.deepEqual(got.pixels, lessonOf('15-bvh').traces.map((x) => x.pixel.join(',')));
  /* Lesson 16's text quotes numbers of its traces: shown filled, as the static viewer
   * shows them (serve_lesson.c), never as a "{coarse@stats.node_visits}". */
  assert.match(JSON.stringify(lessonOf('16-uniform-grid').text.pt), /\{[^{}]*\}/, 'lesson 16\'s text has placeholders to fill');
  await page.selectOption('#rs-studio-lesson', '16-uniform-grid');
  await page.waitForFunction((want) => {
    const h = document.querySelector('#rs-studio-lesson-info h2');
    return h && h.textContent === want;
  }, lessonOf('16-uniform-grid').title.pt);
  const shownText = await page.evaluate(() => document.getElementById('rs-studio-lesson-info').textContent);
  assert.doesNotMatch(shownText, /\{[^{}]*\}/, shownText.slice(0, 300));
  assert.deepEqual(errors, []);
  await page.screenshot({path: path.join(H.tmpDir('studio-lessons'), 'studio-lessons.png'), fullPage: true});
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

/* ---- compare: the pixel under A's options and B's, in the viewer's compare view ---- */

/* The trace `raystep trace` writes for the lesson's pixel under these options. */
const cliTrace = (pixel, o) => cli(['trace', LESSON, '--pixel', pixel, '--accel', o.accel, '--sphere', o.sphere, '--triangle', o.triangle]).stdout.toString();

/* The verdict line read back: {same: true, object, prim, t} or {same: false, a: {...}, b: {...}}
 * (a miss on a side: null), whichever language the page shows. */
function readVerdict(text) {
  const num = (s) => Number(s.replace(',', '.'));
  let m = /^(?:mesmo acerto: objeto|same hit: object) (\d+), (?:primitiva|primitive) (\d+), t = (\S+)$/.exec(text);
  if (m) return {same: true, object: Number(m[1]), prim: Number(m[2]), t: num(m[3])};
  m = /^(?:acertos diferentes|different hits) \(A: (.*); B: (.*)\)$/.exec(text);
  assert.ok(m, 'a verdict: ' + text);
  const side = (s) => {
    const h = /^(\d+)\/(\d+), t = (\S+)$/.exec(s);
    return h ? {object: Number(h[1]), prim: Number(h[2]), t: num(h[3])} : null;
  };
  return {same: false, a: side(m[1]), b: side(m[2])};
}

/* What the verdict must say, from the CLI's two traces alone: the same hit when both hit
 * the same object and primitive at the same t (bit for bit), else each side's hit. */
function expectedVerdict(textA, textB) {
  const hit = (text) => {
    const h = JSON.parse(text).hit;
    return h && typeof h.t === 'number' && h.object >= 0 ? {object: h.object, prim: h.prim, t: h.t} : null;
  };
  const a = hit(textA), b = hit(textB);
  if ((a === null) !== (b === null)) return {same: false, a, b};
  if (a === null) return null; /* both miss: no numbers to read */
  if (a.object === b.object && a.prim === b.prim && a.t === b.t) return {same: true, object: a.object, prim: a.prim, t: a.t};
  return {same: false, a, b};
}

/* The compare view as shown: both sides' documents, the verdict, and the texts the page
 * fetched with the queries it sent. */
const shownCompare = (page) => page.evaluate(() => {
  const c = window.RS.app.player.cmp, v = document.querySelector('.rs-cv-verdict');
  return c && {a: JSON.stringify(c.a.doc), b: JSON.stringify(c.b.doc), verdict: v ? v.textContent : null,
    last: window.RS.studio.last, counter: document.querySelector('.rs-cv-counter').textContent};
});

/* Checks the compare view shown for pixel I,J against the CLI's traces for A's and B's options. */
async function checkCompare(page, pixel, A, B) {
  const got = await shownCompare(page);
  assert.ok(got, 'the compare view is open');
  const textA = cliTrace(pixel, A), textB = cliTrace(pixel, B);
  assert.deepEqual(got.last.pixel.join(','), pixel);
  assert.equal(got.last.texts.length, 2);
  assert.equal(got.last.texts[0], textA, 'A: the bytes of raystep trace ' + JSON.stringify(A));
  assert.equal(got.last.texts[1], textB, 'B: the bytes of raystep trace ' + JSON.stringify(B));
  assert.equal(got.a, JSON.stringify(JSON.parse(textA)), 'side A holds that trace');
  assert.equal(got.b, JSON.stringify(JSON.parse(textB)), 'side B holds that trace');
  const want = expectedVerdict(textA, textB);
  if (want) assert.deepEqual(readVerdict(got.verdict), want, got.verdict);
  return got;
}

const optionsOf = (page, pre) => page.evaluate((p) => ({accel: document.getElementById(p + 'accel').value,
  sphere: document.getElementById(p + 'sphere').value, triangle: document.getElementById(p + 'triangle').value}), pre);

test('the studio\'s compare: the pixel under two option sets, both the CLI\'s traces, in the compare view', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 320 &&
    document.getElementById('rs-studio-scene').value.length > 0);
  const scale = (await page.locator('#rs-studio-image').boundingBox()).width / 320;
  const traced = async (act, want) => {
    await page.evaluate(() => document.body.removeAttribute('data-traced'));
    await act();
    await page.waitForFunction((w) => document.body.getAttribute('data-traced') === w, want);
  };
  const click = (i, j) => traced(async () => {
    const box = await page.locator('#rs-studio-image').boundingBox();
    await page.mouse.click(box.x + (i + 0.5) * scale, box.y + (j + 0.5) * scale);
  }, i + ',' + j);

  // A sphere pixel (lesson 01's gold ball) traced with list; compare on: B is, by default,
  // the other sphere method (the scene holds spheres), the rest as A.
  await click(160, 120);
  assert.equal(await page.getAttribute('#rs-studio-compare', 'aria-pressed'), 'false');
  await traced(() => page.click('#rs-studio-compare'), '160,120');
  assert.equal(await page.getAttribute('#rs-studio-compare', 'aria-pressed'), 'true');
  assert.equal(await page.isVisible('#rs-studio-compare-b'), true);
  const A = await optionsOf(page, 'rs-studio-');
  assert.deepEqual(A, {accel: 'list', sphere: 'algebraic', triangle: 'edges'});
  let B = await optionsOf(page, 'rs-studio-b-');
  assert.deepEqual(B, {accel: 'list', sphere: 'geometric', triangle: 'edges'});
  assert.equal(await page.isVisible('.rs-cv'), true, 'the compare view is shown');
  let got = await checkCompare(page, '160,120', A, B);
  assert.deepEqual(JSON.parse(got.a).hit.object, 2, 'the gold ball');
  assert.equal(JSON.parse(got.a).methods.sphere, 'algebraic');
  assert.equal(JSON.parse(got.b).methods.sphere, 'geometric');
  assert.equal(JSON.parse(got.a).hit.object, JSON.parse(got.b).hit.object, 'one sphere, two methods');

  // B switched to the BVH with A's sphere method: list against bvh, the same hit bit for bit.
  await traced(() => page.selectOption('#rs-studio-b-sphere', 'algebraic'), '160,120');
  await traced(() => page.selectOption('#rs-studio-b-accel', 'bvh'), '160,120');
  B = await optionsOf(page, 'rs-studio-b-');
  assert.deepEqual(B, {accel: 'bvh', sphere: 'algebraic', triangle: 'edges'});
  got = await checkCompare(page, '160,120', A, B);
  assert.equal(readVerdict(got.verdict).same, true, 'an accelerator finds list\'s hit: ' + got.verdict);

  // Another pixel while comparing: both sides traced again there (a background pixel too).
  for (const [i, j] of [[120, 110], [5, 5]]) {
    await click(i, j);
    got = await checkCompare(page, i + ',' + j, A, B);
    assert.deepEqual(JSON.parse(got.a).pixel, [i, j]);
    assert.deepEqual(JSON.parse(got.b).pixel, [i, j]);
  }
  // A's accelerator switched: both again, A now the grid's.
  await traced(() => page.selectOption('#rs-studio-accel', 'grid'), '5,5');
  await checkCompare(page, '5,5', {accel: 'grid', sphere: 'algebraic', triangle: 'edges'}, B);

  // Compare off: the player holds A's trace alone; a click traces A only.
  await page.click('#rs-studio-compare');
  assert.equal(await page.getAttribute('#rs-studio-compare', 'aria-pressed'), 'false');
  assert.equal(await page.evaluate(() => window.RS.app.player.cmp), null);
  assert.equal(await page.isVisible('.rs-cv'), false);
  await click(160, 120);
  assert.equal(await page.evaluate(() => JSON.stringify(window.RS.app.player.trace)),
    JSON.stringify(JSON.parse(cliTrace('160,120', {accel: 'grid', sphere: 'algebraic', triangle: 'edges'}))));
  assert.equal(await page.evaluate(() => window.RS.studio.last.texts.length), 1);
  assert.deepEqual(errors, []);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('the studio\'s compare by keyboard alone: Tab to it, B chosen, a pixel picked, rows stepped, Escape', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 320 &&
    document.getElementById('rs-studio-scene').value.length > 0);
  const focused = () => page.evaluate(() => document.activeElement && document.activeElement.id);
  const tabTo = async (id) => {
    for (let k = 0; k < 12 && await focused() !== id; k++) await page.keyboard.press('Tab');
    assert.equal(await focused(), id, 'Tab reaches #' + id);
  };
  await tabTo('rs-studio-compare');
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute('#rs-studio-compare', 'aria-pressed'), 'true');
  assert.equal(await page.isVisible('#rs-studio-compare-b'), true);
  // B's accelerator by typing its name's first letters (the drop-down's own keys).
  await tabTo('rs-studio-b-accel');
  await page.keyboard.type('bv');
  assert.equal(await page.inputValue('#rs-studio-b-accel'), 'bvh');
  // The picture: the cursor from the centre, two right, one down, Enter: both traced there.
  await tabTo('rs-studio-picture');
  await page.evaluate(() => document.body.removeAttribute('data-traced'));
  for (const k of ['ArrowRight', 'ArrowRight', 'ArrowDown']) await page.keyboard.press(k);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '162,121');
  const A = await optionsOf(page, 'rs-studio-'), B = await optionsOf(page, 'rs-studio-b-');
  assert.deepEqual([A.accel, B.accel], ['list', 'bvh']);
  let got = await checkCompare(page, '162,121', A, B);
  assert.match(got.counter, /^linha 1 \/ \d+$/);
  // The picture's arrows moved its cursor only; away from it, → steps the compare rows.
  await page.keyboard.press('Tab');
  assert.notEqual(await focused(), 'rs-studio-picture');
  await page.keyboard.press('ArrowRight');
  got = await shownCompare(page);
  assert.match(got.counter, /^linha 2 \/ \d+$/);
  // Escape closes the compare view, and compare is off in the studio too: Enter on the
  // picture then traces A alone.
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => window.RS.app.player.cmp), null);
  assert.equal(await page.getAttribute('#rs-studio-compare', 'aria-pressed'), 'false');
  assert.equal(await page.isVisible('#rs-studio-compare-b'), false);
  await page.focus('#rs-studio-picture');
  await page.evaluate(() => document.body.removeAttribute('data-traced'));
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '162,121');
  assert.equal(await page.evaluate(() => window.RS.studio.last.texts.length), 1);
  await page.screenshot({path: require('path').join(H.tmpDir('studio-compare'), 'studio-compare.png'), fullPage: true});
  assert.deepEqual(errors, []);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('the studio opens a trace at its first step or the kind shown; size and samples per pixel as render\'s', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 320);
  const traceAt = async (i, j) => {
    await page.evaluate(() => document.body.removeAttribute('data-traced'));
    await page.evaluate((px) => window.RS.studio.trace(px), [i, j]);
    await page.waitForFunction((w) => document.body.getAttribute('data-traced') === w, i + ',' + j);
    return page.evaluate(() => ({index: window.RS.app.player.index, text: JSON.stringify(window.RS.app.player.trace)}));
  };
  /* Through the BVH, where a step's place depends on the pixel (list tests every object). */
  const cliSteps = (args) => JSON.parse(cli(['trace', LESSON, '--accel', 'bvh', ...args]).stdout).steps;
  await page.selectOption('#rs-studio-accel', 'bvh');

  // Stepped to the gold ball's shading, then another pixel: at its first step (not at the
  // step number the address still holds).
  await traceAt(160, 120);
  const shadeAt = cliSteps(['--pixel', '160,120']).findIndex((st) => st.kind === 'shade');
  assert.ok(shadeAt > 0);
  await page.evaluate((k) => window.RS.app.player.go(k), shadeAt);
  assert.equal((await traceAt(120, 110)).index, 0);

  // "At the step of the kind shown": the new trace at its first shade step, which the
  // command line's trace of that pixel places elsewhere; a pixel with none, its first step.
  await page.selectOption('#rs-studio-at', 'kind');
  await page.evaluate((k) => window.RS.app.player.go(k), cliSteps(['--pixel', '120,110']).findIndex((st) => st.kind === 'shade'));
  const other = cliSteps(['--pixel', '200,150']).findIndex((st) => st.kind === 'shade');
  assert.ok(other > 0 && other !== shadeAt, 'pixel 200,150 is shaded at another step: ' + other);
  let got = await traceAt(200, 150);
  assert.equal(got.index, other);
  assert.equal(await page.evaluate(() => window.RS.app.player.step().kind), 'shade');
  const sky = cliSteps(['--pixel', '5,5']);
  assert.equal(sky.findIndex((st) => st.kind === 'shade'), -1, 'the background is not shaded');
  assert.equal((await traceAt(5, 5)).index, 0);

  // Another size: the picture's grid and the trace's are the command line's --size.
  await page.fill('#rs-studio-size', '160x120');
  await page.press('#rs-studio-size', 'Enter');
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 160 &&
    document.getElementById('rs-studio-image').naturalHeight === 120);
  got = await traceAt(80, 60);
  assert.equal(got.text, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--accel', 'bvh', '--pixel', '80,60', '--size', '160x120']).stdout)));
  // Four samples per pixel: the pixel traced again with --spp 4 (and so is the render).
  await page.evaluate(() => document.body.removeAttribute('data-traced'));
  await page.selectOption('#rs-studio-spp', '4');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '80,60');
  got = await page.evaluate(() => JSON.stringify(window.RS.app.player.trace));
  assert.equal(got, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--accel', 'bvh', '--pixel', '80,60', '--size', '160x120', '--spp', '4']).stdout)));
  assert.match(await page.getAttribute('#rs-studio-image', 'src'), /size=160x120&spp=4/);
  // A size the command line refuses: its message.
  await page.fill('#rs-studio-size', '16384x16384');
  await page.press('#rs-studio-size', 'Enter');
  await page.waitForFunction(() => document.getElementById('rs-studio-error').textContent !== '');
  assert.equal(await page.textContent('#rs-studio-error'), cliMessage(['render', LESSON, '--size', '16384x16384', '-o', '/dev/null']).message);
  assert.deepEqual(errors.filter((e) => !/status of 400/.test(e)), []);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('the studio on a touch screen: a tap on a pixel traces it', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser, {hasTouch: true, isMobile: true, viewport: {width: 412, height: 900}});
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth === 320);
  const box = await page.locator('#rs-studio-image').boundingBox();
  const scale = box.width / 320;
  // A touch lands on whole CSS pixels: tap at one, and expect the image pixel under it.
  const x = Math.round(box.x + 160.5 * scale), y = Math.round(box.y + 120.5 * scale);
  const want = [Math.floor((x - box.x) / scale), Math.floor((y - box.y) / scale)];
  await page.touchscreen.tap(x, y);
  await page.waitForFunction((w) => document.body.getAttribute('data-traced') === w, want.join(','));
  const got = await page.evaluate(() => window.RS.app.player.trace.pixel);
  assert.deepEqual(got, want);
  assert.equal(await page.evaluate(() => JSON.stringify(window.RS.app.player.trace)),
    JSON.stringify(JSON.parse(cli(['trace', LESSON, '--pixel', got.join(',')]).stdout)));
  assert.deepEqual(errors, []);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});
