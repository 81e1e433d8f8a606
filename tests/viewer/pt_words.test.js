/* pt_words.test.js: the viewer in Portuguese speaks Portuguese (issue 13 item 1). Every step
 * of every lesson trace, opened from the real traces/index.js in headless Chromium with the
 * page in Portuguese: the text a student reads (the diagram's SVG texts and tooltips, the
 * panel's title, explanation, formulas, notes and summary, the step tree's line, the lesson
 * list, the trace's caption) holds none of the English-only words below and no number with
 * a decimal point; in English, the same numbers keep their point. A file that is not a trace
 * is refused with what to do, in the page's language.
 *
 * What counts as prose: text nodes, less what is code the student also reads in the trace
 * and in the lecture's pseudo-code: identifiers with "_" or "." (t_ca, min_t,
 * sphere.algebraic, hit.t), `backquoted` commands, a function's name (GetColor(hit),
 * floor(...)), a field next to "=" ("inside = true",
 * "exit = t_ca<0": the trace's field and value as the values table prints them), the kind
 * chips, and the values table (field paths and the trace's own values; its numbers are
 * checked, its words are the trace's codes). The whole lesson list is checked once. A
 * pitfall note is read whole, its title and its body (written from the note's values,
 * tests/viewer/notes.test.js), and so are the materials' names (lesson.json "materials"). */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

/* Words that are English only: each must never be read in the Portuguese page. Chosen from
 * what the issue saw ("centre", "behind", "farther", "discriminant", "both", "near", "teal
 * ball", "floor", "marble") and from the trace's codes and the scenes' names. Not listed:
 * words that are also Portuguese or the lecture's own (cone, disco, base, grid, octree,
 * BSP tree, kd-tree, ray casting, volume, break: the pseudo-code's keyword), and "list", "prim": code. */
const ENGLISH = ['centre', 'center', 'behind', 'farther', 'nearer', 'discriminant', 'both', 'near', 'far', 'hit', 'hits',
  'miss', 'misses', 'ball', 'balls', 'floor', 'marble', 'inside', 'outside', 'closest', 'nothing', 'shadow', 'light',
  'eye', 'sky', 'wall', 'sail', 'wedge', 'torus', 'ring', 'pillar', 'crate', 'room', 'dome', 'egg', 'star', 'screen',
  'panel', 'edge', 'edges', 'cell', 'node', 'leaf', 'pruned', 'search', 'stop', 'next', 'leave', 'tests', 'visits',
  'steps', 'the', 'of', 'and', 'with', 'from', 'above', 'below', 'front', 'side', 'negative', 'positive',
  'parallel', 'accepted', 'rejected', 'tested', 'skipped', 'sphere', 'plane', 'triangle', 'box', 'polygon',
  'cylinder', 'ellipsoid', 'disc', 'object', 'background', 'samples', 'step', 'rays'];
const ENGLISH_RE = new RegExp(`(?<![\\p{L}\\p{N}_-])(${ENGLISH.join('|')})(?![\\p{L}\\p{N}_-])`, 'giu');

/* A decimal point between digits, as in 0.433 (not an ellipsis, not a version, not a path). */
const POINT_RE = /(?<![\p{L}\p{N}_.\-/])\d+\.\d+(?![\p{L}_.\-/])/gu;

/* The prose of one text: the code removed as the header says. */
function prose(text) {
  return String(text)
    .replace(/`[^`]*`/g, ' ')
    .replace(/[\p{L}\p{N}]*(?:[._][\p{L}\p{N}]+)+[\p{L}\p{N}]*/gu, ' ')
    .replace(/[\p{L}_]+\(/gu, ' (')
    .replace(/(?:[\p{L}\p{N}_\]]+\s*)?(?:=|≠)\s*[^\s,;)]+/gu, ' ');
}

function englishIn(text) { return [...new Set([...prose(text).matchAll(ENGLISH_RE)].map((m) => m[0].toLowerCase()))]; }
function pointsIn(text) { return [...String(text).matchAll(POINT_RE)].map((m) => m[0]); }

/* In the page: every step of lesson k as {step, texts: {where: text}, numbers: text}. */
function walkLesson(k) {
  const p = window.RS.app.player, E = p.el, out = [];
  p.openLesson(k);
  while (!p.ix.complete) p.ix.more(1e6);
  /* The words of an element, each text node apart, without the parts that are code. */
  function words(root, skip) {
    const parts = [];
    const walk = document.createTreeWalker(root, NodeFilter.SHOW_TEXT | NodeFilter.SHOW_ELEMENT, {
      acceptNode: (n) => (n.nodeType === 1 && skip && n.matches(skip) ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT)
    });
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      if (n.nodeType === 3) parts.push(n.nodeValue);
      else if (n.hasAttribute && n.hasAttribute('title')) parts.push(n.getAttribute('title'));
    }
    return parts.join('\n');
  }
  const once = {caption: words(E.caption), lessonText: words(E.lessonText)};
  /* The diagram as drawn: the scene's context (once per drawing frame) and the step's own
   * layer, both built by the drawing kit (tests/viewer/kit.test.js: the same SVG as the
   * page's step layer); go() itself is not used, since the address, the transport and the
   * label layout cost some 250 ms a step and write no text of their own. */
  const contexts = {};
  for (let i = 0; i < p.ix.n; i++) {
    const step = p.ix.steps[i];
    p.index = i;
    p.sub = null;
    p._renderPanel();
    const view = p._makeView();
    if (!(view.frameId in contexts)) contexts[view.frameId] = words(window.RS.draw.context(view));
    out.push({
      step: i,
      kind: String(step.kind),
      texts: {
        diagram: contexts[view.frameId] + '\n' + words(window.RS.draw.stepNode(step, view)),
        panel: words(E.panel, '.rs-chip, .rs-values, .rs-lesson, .rs-trace-caption'),
        tree: p._summary(step) || ''
      },
      values: words(E.values)
    });
  }
  return {once, steps: out};
}

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

/* A copy of viewer/ with the committed traces/index.js (the lessons as students get them). */
function lessonSite() {
  const site = H.site(null, 'ptwords');
  fs.copyFileSync(path.join(H.ROOT, 'traces', 'index.js'), path.join(site.dir, 'traces', 'index.js'));
  return site;
}

test('the prose filter keeps words and drops code', () => {
  assert.deepEqual(englishIn('t_ca = 2,5 < 0, mas inside = true; sphere.algebraic · hit.t'), []);
  assert.deepEqual(englishIn('→ acerta “mint ball”'), ['ball']);
  assert.deepEqual(englishIn('é farther do que'), ['farther']);
  assert.deepEqual(pointsIn('t = 0.433 e (1,5; −2; 0,25) …'), ['0.433']);
  assert.deepEqual(pointsIn('t = 0,433, arquivo traço.json v1.2'), []);
});

test('every lesson step in Portuguese: no English word, no decimal point; in English the points stay', async () => {
  const site = lessonSite();
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.waitForFunction(() => window.RS && window.RS.app && window.RS.app.player && window.RS.app.player.trace);
  const lang = await page.evaluate(() => { window.RS.app.player.setLang('pt'); return window.RS.app.player.lang; });
  assert.equal(lang, 'pt');
  const n = await page.evaluate(() => window.RS.app.player.lessons.length);
  assert.ok(n >= 50, `${n} lesson traces`);

  /* The lesson list, whole. */
  const options = await page.evaluate(() => [...window.RS.app.player.el.lessonSelect.options].map((o) => o.textContent));
  const problems = [];
  options.forEach((o, k) => {
    for (const w of englishIn(o)) problems.push(`lesson list [${k}] "${o}": "${w}"`);
    for (const x of pointsIn(o)) problems.push(`lesson list [${k}] "${o}": ${x}`);
  });

  let steps = 0, numbers = 0;
  const kinds = new Set();
  const only = process.env.RS_PT_ONLY ? new RegExp(process.env.RS_PT_ONLY) : null;
  for (let k = 0; k < n; k++) {
    if (only && !only.test(options[k])) continue;
    const r = await page.evaluate(walkLesson, k);
    for (const [where, text] of Object.entries(r.once)) {
      for (const x of pointsIn(text)) problems.push(`lesson ${k} ${where}: ${x}`);
    }
    for (const w of englishIn(r.once.caption)) problems.push(`lesson ${k} caption: "${w}"`);
    for (const s of r.steps) {
      steps++;
      kinds.add(s.kind);
      for (const [where, text] of Object.entries(s.texts)) {
        for (const w of englishIn(text)) problems.push(`lesson ${k} step ${s.step} (${s.kind}) ${where}: "${w}"`);
        for (const x of pointsIn(text)) problems.push(`lesson ${k} step ${s.step} (${s.kind}) ${where}: ${x}`);
        numbers += (text.match(/\d,\d/g) || []).length;
      }
      for (const x of pointsIn(s.values)) problems.push(`lesson ${k} step ${s.step} (${s.kind}) values: ${x}`);
    }
  }
  console.log(`# ${steps} steps of ${n} lesson traces (${kinds.size} kinds), ${numbers} decimal commas read, ${problems.length} problems`);
  if (!only) assert.ok(steps >= 1000, `only ${steps} steps`);
  assert.ok(numbers >= (only ? 1 : 1000), 'Portuguese numbers are written with the decimal comma');
  /* The distinct findings first, so that one missing word reads once. */
  const distinct = [...new Set(problems.map((p) => p.replace(/^lesson \d+ step \d+ /, '')))];
  if (process.env.RS_PT_DUMP) fs.writeFileSync(process.env.RS_PT_DUMP, distinct.join('\n') + '\n');
  assert.deepEqual(distinct.slice(0, 40), [], `${problems.length} findings`);

  /* The same page in English writes points, and vectors with ", ". */
  const en = await page.evaluate(() => {
    const p = window.RS.app.player;
    p.setLang('en');
    const k = p.lessons.findIndex((l) => l.file === '03-sphere-algebraic.centre.json');
    p.openLesson(k);
    const i = p.ix.steps.findIndex((s) => s.kind === 'sphere.algebraic');
    p.go(i);
    return {formulas: p.el.formulas.textContent, option: p.el.lessonSelect.options[k].textContent, tree: p._summary(p.ix.steps[i])};
  });
  assert.ok(pointsIn(en.formulas).length > 0, en.formulas);
  assert.match(en.option, /centre/);
  /* The lessons' pictures (../lessons/*.png) are not part of the site's copy. */
  assert.deepEqual(errors.filter((e) => !/^Failed to load resource/.test(e)), []);
  await context.close();
});

test('lesson names in both languages: traces, objects, captions; a user\'s own scene keeps its names', async () => {
  const site = lessonSite();
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.waitForFunction(() => window.RS && window.RS.app && window.RS.app.player && window.RS.app.player.trace);
  const read = (lang) => page.evaluate((lang) => {
    const p = window.RS.app.player;
    p.setLang(lang);
    const k = p.lessons.findIndex((l) => l.file === '02-ray-through-pixel.centre.json');
    p.openLesson(k);
    p.go(p.ix.n - 1);
    const hitStep = p.ix.steps.findIndex((s) => s.kind === 'scene.intersect');
    return {option: p.el.lessonSelect.options[k].textContent, caption: p.el.caption.textContent,
      summary: p.el.summary.textContent, tree: p._summary(p.ix.steps[hitStep]),
      svg: p.el.svgWrap.querySelector('svg').textContent, scene: p.trace.objects.map((o) => o.name)};
  }, lang);
  const pt = await read('pt'), en = await read('en');
  const lesson = JSON.parse(fs.readFileSync(path.join(H.ROOT, 'lessons', '02-ray-through-pixel', 'lesson.json'), 'utf8'));
  const names = lesson.objects;
  const hitName = en.scene.find((n) => en.summary.includes(n));
  assert.ok(hitName, `the English summary names a scene object: ${en.summary}`);
  assert.ok(pt.summary.includes(names[hitName].pt), `${pt.summary} names ${names[hitName].pt}`);
  assert.ok(pt.tree.includes(names[hitName].pt) && en.tree.includes(hitName), `${pt.tree} / ${en.tree}`);
  assert.ok(pt.svg.includes(names[hitName].pt) && !pt.svg.includes(hitName), 'the diagram labels in Portuguese');
  assert.deepEqual(pt.scene, en.scene, 'the trace keeps the scene\'s own names');
  const centre = lesson.traces.find((t) => t.name.en === 'centre');
  assert.ok(pt.option.includes(centre.name.pt) && en.option.includes('centre'), `${pt.option} / ${en.option}`);
  assert.ok(pt.caption.includes(centre.name.pt), pt.caption);
  /* The shading step names the hit's material in the page's language (lesson.json
   * "materials"), the trace keeping the scene's own name. */
  const shade = (lang) => page.evaluate((lang) => {
    const p = window.RS.app.player;
    p.setLang(lang);
    p.openLesson(p.lessons.findIndex((l) => l.file === '02-ray-through-pixel.centre.json'));
    const i = p.ix.steps.findIndex((s) => s.kind === 'shade');
    p.go(i);
    return {material: p.ix.steps[i].material, formulas: p.el.formulas.textContent};
  }, lang);
  const sPt = await shade('pt'), sEn = await shade('en');
  const mat = lesson.materials[sEn.material];
  assert.ok(mat && mat.pt !== mat.en, `lesson 02 names the material ${sEn.material} in both languages`);
  assert.ok(sPt.formulas.includes('material ' + mat.pt) && !sPt.formulas.includes('material ' + mat.en), sPt.formulas);
  assert.ok(sEn.formulas.includes('material ' + mat.en), sEn.formulas);
  await context.close();

  /* The same trace opened as the user's own (no lesson.json beside it): the names as the
   * scene wrote them, in either language. */
  const own = JSON.parse(fs.readFileSync(path.join(H.ROOT, 'traces', '02-ray-through-pixel.centre.json'), 'utf8'));
  const s2 = H.site([{file: 'own.json', trace: own}], 'ptown');
  const b = await H.newPage(browser);
  await b.page.goto(s2.url);
  await b.page.waitForFunction(() => window.RS && window.RS.app && window.RS.app.player && window.RS.app.player.trace);
  const shown = await b.page.evaluate(() => {
    const p = window.RS.app.player;
    p.setLang('pt');
    p.go(p.ix.n - 1);
    return {names: p.trace.objects.map((o) => p.objectName(o.id)), summary: p.el.summary.textContent};
  });
  assert.deepEqual(shown.names, own.objects.map((o) => String(o.name)));
  assert.ok(shown.summary.includes(hitName), shown.summary);
  assert.deepEqual(errors.concat(b.errors), []);
  await b.context.close();
});

test('a file that is not a trace: the error says what to do, in the page\'s language', async () => {
  const site = lessonSite();
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.waitForFunction(() => window.RS && window.RS.app && window.RS.app.player);
  const msgs = await page.evaluate(() => {
    const out = {};
    for (const lang of ['pt', 'en']) {
      window.RS.app.player.setLang(lang);
      out[lang] = ['{"objects": []}', '[1]', '{"format": "x", "steps": []}', 'no json'].map((text) => {
        try { window.RS.app.parseTrace(text); return null; } catch (e) { return e.message; }
      });
      try { window.RS.compare.side({format: 'other'}); } catch (e) { out[lang].push(e.message); }
    }
    return out;
  });
  for (const m of msgs.pt) assert.match(m, /não é um traço do raystep|JSON inválido/, m);
  for (const m of msgs.pt) assert.ok(m.includes('`raystep trace CENA.json --pixel I,J -o traço.json`'), m);
  assert.ok(msgs.pt[0].includes('sem a lista "steps"'), msgs.pt[0]);
  for (const m of msgs.en) assert.ok(m.includes('`raystep trace SCENE.json --pixel I,J -o trace.json`'), m);
  assert.ok(msgs.en[0].includes('not a raystep trace (no "steps" array)'), msgs.en[0]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('every i18n key of the whole page has both languages', async () => {
  const site = lessonSite();
  const {page, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.waitForFunction(() => window.RS && window.RS.i18n);
  const missing = await page.evaluate(() => {
    const t = window.RS.i18n.table(), out = [];
    for (const k of Object.keys(t)) for (const l of ['pt', 'en']) if (typeof t[k][l] !== 'string' || !t[k][l].trim()) out.push(k + ': ' + l);
    return {out, n: Object.keys(t).length};
  });
  assert.ok(missing.n > 300);
  assert.deepEqual(missing.out, []);
  await context.close();
});
