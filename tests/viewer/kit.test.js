/* kit.test.js: a diagram is a pure function (step, view) → SVG tree, the same in Node as
 * in the viewer (issue 14 item 1, issue 18 item 4). The viewer's scripts are loaded
 * into a plain Node context (no DOM: svg.js builds nodes of its own); for every step of
 * every lesson trace the SVG text Node builds must equal the text of the step layer the
 * viewer drew (its diagram and outline marks, before the label layout pass moves
 * labels), written out by the same RS.svg.toText. The view is the viewer's own (its
 * frame, size and scale, read in the page), so the two draw from the same inputs. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const H = require('./helpers.js');

/* The viewer's scripts, in the order index.html loads them, run without a page (the loader
 * the figure command uses). */
const {loadViewer} = require('../../viewer/figure-load.js');

/* 53-bit string hash (cyrb53), run in the page and here: the texts stay where they are made. */
function hash(str) {
  let h1 = 0xdeadbeef, h2 = 0x41c6ce57;
  for (let i = 0; i < str.length; i++) {
    const c = str.charCodeAt(i);
    h1 = Math.imul(h1 ^ c, 2654435761);
    h2 = Math.imul(h2 ^ c, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  return 4294967296 * (2097151 & h2) + (h1 >>> 0);
}

/* In the page: the step layer as drawn, caught as the layout pass starts on it. */
function capture() {
  const RS = window.RS, orig = RS.layout.insets;
  RS.layout.insets = function (layer, view) {
    const plain = {};
    for (const k of Object.keys(view)) if (k !== 'trace' && k !== 'ix' && k !== 'topCards') plain[k] = view[k];
    window.__drawn = {view: JSON.stringify(plain), text: RS.svg.toText(layer.firstChild)};
    return orig.apply(this, arguments);
  };
}

/* In the page: the steps of lesson k (the first `most`, or all), as {view, hash};
 * `want` asks for texts too. */
function walkLesson([k, want, most]) {
  const p = window.RS.app.player, out = [];
  p.openLesson(k);
  for (let i = 0; i < Math.min(p.ix.n, most); i++) {
    window.__drawn = null;
    p.go(i);
    if (!window.__drawn) p._renderDiagram();   /* go() to the step shown already draws nothing */
    const d = window.__drawn;
    out.push(d ? {view: d.view, hash: window.__hash(d.text), text: want.indexOf(i) >= 0 ? d.text : undefined} : null);
  }
  return out;
}

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

/* The first RS_KIT_STEPS steps of each trace (default 25: over a thousand steps, of most
 * kinds, in a few minutes of make test on a 2-core machine);
 * RS_KIT_STEPS=all checks every step of every lesson (some 4,900; a quarter of an hour). */
const KIT_STEPS = process.env.RS_KIT_STEPS || '25';
const MOST = KIT_STEPS === 'all' ? Infinity : +KIT_STEPS;

test('every lesson step: the SVG built in Node equals the one the viewer draws', async () => {
  const RS = loadViewer();
  assert.ok(RS.draw && RS.draw.stepNode && RS.svg.toText, 'the kit loads without a page');
  const traces = H.allTraces().filter((t) => t.dir !== H.FIXTURES);
  assert.ok(traces.length >= 40);
  const site = H.site(traces.map((t) => ({file: t.file, trace: t.trace})), 'kit');
  const {page, errors, context} = await H.newPage(browser);
  await page.addInitScript({content: 'window.__hash = ' + hash.toString() + ';'});
  await page.goto(site.url);
  await page.evaluate(capture);
  let steps = 0;
  const bad = [], byKind = {};
  for (let k = 0; k < traces.length; k++) {
    const trace = traces[k].trace, ix = RS.player.buildIndex(trace);
    const drawn = await page.evaluate(walkLesson, [k, [], MOST]);
    const miss = [];
    drawn.forEach((d, i) => {
      assert.ok(d, traces[k].file + ' step ' + i + ': the viewer drew nothing');
      const view = Object.assign(Object.create(RS.geom.View.prototype), JSON.parse(d.view), {trace, ix});
      const step = ix.steps[i];
      const text = RS.svg.toText(RS.draw.stepNode(step, view));
      const kind = String(step.kind);
      byKind[kind] = byKind[kind] || {steps: 0, differ: 0};
      byKind[kind].steps++;
      steps++;
      if (hash(text) !== d.hash) { byKind[kind].differ++; miss.push(i); bad.push({k, i, text}); }
    });
    /* The first differences shown in full, to read the first byte that differs. */
    if (miss.length && bad.length <= 3 + miss.length) {
      const again = await page.evaluate(walkLesson, [k, miss.slice(0, 2), MOST]);
      miss.slice(0, 2).forEach((i) => {
        const a = again[i].text, b = bad.find((x) => x.k === k && x.i === i).text;
        let c = 0;
        while (c < a.length && a[c] === b[c]) c++;
        console.log(`# ${traces[k].file} step ${i}: viewer …${a.slice(Math.max(0, c - 60), c + 60)}…\n#   node   …${b.slice(Math.max(0, c - 60), c + 60)}…`);
      });
    }
  }
  await context.close();
  assert.deepEqual(errors, []);
  const kinds = Object.keys(byKind).sort();
  console.log(`# ${steps} steps of ${traces.length} lesson traces, ${kinds.length} kinds: ${bad.length} differ`);
  kinds.filter((x) => byKind[x].differ).forEach((x) => console.log(`#   ${x}: ${byKind[x].differ} of ${byKind[x].steps} differ`));
  if (MOST >= 25) assert.ok(steps >= 1000, `only ${steps} steps`);
  assert.deepEqual(bad.map((b) => traces[b.k].file + ' step ' + b.i).slice(0, 20), [], 'steps whose Node SVG differs from the viewer\'s');
});
