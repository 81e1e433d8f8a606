/* The viewer on a phone (390×844) and a tablet (768×1024) (issue 13, item 3): no
 * sideways scroll, a lesson list one can use, the diagram first and at least 55 % of
 * the screen's height, a transport bar that does not cover it, the panel and the tree
 * below it, the view names whole, insets clear of the subject, and fingers: a swipe
 * steps, a pinch zooms about the point between the fingers. The facts are read from
 * the page (getBoundingClientRect); the fingers are real touches (Chromium's
 * Input.dispatchTouchEvent), so that touch-action and the pointer events are the
 * browser's own. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const H = require('./helpers.js');

let browser;
let site;
let traces;

/* Lesson 3 (the sphere, its hit point) first, then a shade step's insets. */
const LESSONS = ['03-sphere-algebraic.centre.json', '01-first-image.centre.json', '04-sphere-geometric.dome-algebraic.json'];

before(async () => {
  browser = await H.launch();
  const all = H.allTraces();
  traces = LESSONS.map((f) => all.find((t) => t.file === f)).filter(Boolean);
  if (traces.length < LESSONS.length) traces = all.slice(0, 3);   /* no lesson traces: the fixtures */
  site = H.site(traces.map((t) => ({file: t.file, trace: t.trace})), 'phone');
});
after(async () => { if (browser) await browser.close(); });

const SIZES = [{width: 390, height: 844}, {width: 768, height: 1024}];

async function open(viewport) {
  const context = await browser.newContext({viewport, hasTouch: true, isMobile: true, deviceScaleFactor: 1});
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e && e.stack || e)));
  await page.goto(site.url);
  await page.evaluate(() => window.RS.app.player.setLang('pt'));
  return {context, page, errors};
}

function box(page, sel) {
  return page.$eval(sel, (e) => { const r = e.getBoundingClientRect(); return {x0: r.left, y0: r.top, x1: r.right, y1: r.bottom, w: r.width, h: r.height}; });
}
function overlaps(a, b) { return Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0); }

/* Real fingers: touchStart, a few moves, touchEnd; each point [x, y] per finger. */
async function fingers(context, page, from, to, moves) {
  const cdp = await context.newCDPSession(page);
  const at = (pts) => pts.map(([x, y], id) => ({x, y, id}));
  await cdp.send('Input.dispatchTouchEvent', {type: 'touchStart', touchPoints: at(from)});
  const n = moves || 6;
  for (let k = 1; k <= n; k++) {
    await cdp.send('Input.dispatchTouchEvent', {type: 'touchMove',
      touchPoints: at(from.map((p, i) => [p[0] + (to[i][0] - p[0]) * k / n, p[1] + (to[i][1] - p[1]) * k / n]))});
  }
  await cdp.send('Input.dispatchTouchEvent', {type: 'touchEnd', touchPoints: []});
  await cdp.detach();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

for (const vp of SIZES) {
  test(`${vp.width}×${vp.height}: no sideways scroll, the lesson list usable, the diagram first and tall, the bar clear of it`, async () => {
    const {context, page, errors} = await open(vp);
    const doc = await page.evaluate(() => ({sw: document.documentElement.scrollWidth, bw: document.body.scrollWidth, vw: window.innerWidth}));
    assert.ok(doc.sw <= doc.vw && doc.bw <= doc.vw, `the page is ${doc.sw} px wide in a ${doc.vw} px screen`);
    /* Every header control inside the screen (the theme button was cut off). */
    const header = await page.$$eval('.rs-header button, .rs-header select', (els) => els.filter((e) => e.offsetParent).map((e) => {
      const r = e.getBoundingClientRect(); return {t: e.className, x0: r.left, x1: r.right};
    }));
    for (const c of header) assert.ok(c.x0 >= 0 && c.x1 <= vp.width, `${c.t} at ${c.x0}..${c.x1}, outside the screen`);
    const sel = await box(page, '.rs-lesson-field select');
    assert.ok(sel.h >= 44, `the lesson list is ${sel.h} px tall`);
    assert.ok(sel.w >= vp.width - 2 * 10 - 80, `the lesson list is ${sel.w} px wide (about the screen's width)`);
    /* Choosing a lesson as a finger does, then → steps it. */
    await page.tap('.rs-lesson-field select');
    await page.selectOption('.rs-lesson-field select', '1');
    await page.keyboard.press('ArrowRight');
    assert.deepEqual(await page.evaluate(() => [window.RS.app.player.meta.lessonIndex, window.RS.app.player.index]), [1, 1]);
    await page.selectOption('.rs-lesson-field select', '0');
    await page.evaluate(() => window.scrollTo(0, 0));

    const diagram = await box(page, 'svg.rs-diagram');
    const panel = await box(page, '.rs-panel');
    const tree = await box(page, '.rs-tree-pane');
    const bar = await box(page, '.rs-transport');
    assert.ok(diagram.h >= 0.55 * vp.height, `the diagram is ${diagram.h} px tall, under 55 % of ${vp.height}`);
    assert.ok(diagram.x0 >= 0 && diagram.x1 <= vp.width, 'the diagram is inside the screen');
    assert.ok(diagram.y1 <= vp.height, `the diagram ends at ${diagram.y1}, below the screen`);
    assert.ok(panel.y0 >= diagram.y1 && tree.y0 >= diagram.y1, 'the panel and the tree come below the diagram');
    assert.ok(!overlaps(diagram, bar), `the transport bar ${JSON.stringify(bar)} covers the diagram ${JSON.stringify(diagram)}`);
    assert.ok(bar.y1 <= vp.height + 0.5 && bar.y0 >= 0, 'the transport bar is on the screen');
    assert.ok(bar.h <= 100, `the transport bar is ${bar.h} px tall`);
    /* The bar's buttons big enough for a finger. */
    for (const b of await page.$$eval('.rs-transport button', (els) => els.map((e) => e.getBoundingClientRect().height))) assert.ok(b >= 40, `a transport button ${b} px tall`);
    /* The views' names whole: no button clips its text ("Vi… o to"). */
    const views = await page.$$eval('.rs-toolbar .rs-seg, .rs-toolbar .rs-btn', (els) => els.filter((e) => e.offsetParent).map((e) => {
      const r = e.getBoundingClientRect(), range = document.createRange();
      range.selectNodeContents(e);
      const t = range.getBoundingClientRect();
      return {text: e.textContent, sw: e.scrollWidth, cw: e.clientWidth, r: [r.left, r.right, r.top, r.bottom], t: [t.left, t.right, t.top, t.bottom]};
    }));
    assert.ok(views.some((v) => v.text === 'Vista de topo'), 'the top view\'s button');
    for (const v of views) {
      assert.ok(v.sw <= v.cw, `"${v.text}" overflows its button`);
      assert.ok(v.t[0] >= v.r[0] - 0.5 && v.t[1] <= v.r[1] + 0.5 && v.t[2] >= v.r[2] - 0.5 && v.t[3] <= v.r[3] + 0.5, `"${v.text}" is cut by its button`);
      assert.ok(v.r[0] >= 0 && v.r[1] <= vp.width, `"${v.text}" outside the screen`);
    }
    assert.deepEqual(errors, []);
    await context.close();
  });

  test(`${vp.width}×${vp.height}: a swipe steps, a vertical drag scrolls, a pinch zooms about the point between the fingers`, async () => {
    const {context, page, errors} = await open(vp);
    await page.selectOption('.rs-lesson-field select', '0');
    await page.evaluate(() => window.scrollTo(0, 0));
    const d = await box(page, 'svg.rs-diagram');
    const cx = (d.x0 + d.x1) / 2, cy = (d.y0 + d.y1) / 2;
    const state = () => page.evaluate(() => { const p = window.RS.app.player; return {step: p.index, zoom: p.zoom, pan: p.pan.slice()}; });
    assert.equal((await state()).step, 0);
    /* Right to left: the next step, twice; left to right: back one. */
    await fingers(context, page, [[cx + 120, cy]], [[cx - 120, cy + 10]]);
    assert.equal((await state()).step, 1, 'a swipe to the left went to the next step');
    await fingers(context, page, [[cx + 120, cy]], [[cx - 120, cy]]);
    assert.equal((await state()).step, 2);
    await fingers(context, page, [[cx - 120, cy]], [[cx + 120, cy]]);
    const s1 = await state();
    assert.equal(s1.step, 1, 'a swipe to the right went back one step');
    assert.equal(s1.zoom, 1, 'one finger does not zoom');
    assert.deepEqual(s1.pan, [0, 0], 'one finger does not pan');
    /* A short wobble is no swipe. */
    await fingers(context, page, [[cx, cy]], [[cx - 20, cy]]);
    assert.equal((await state()).step, 1);
    /* Two fingers spreading from 60 px apart to 180: three times the zoom, and the plane
     * point under their middle stays under it. */
    const mid = [cx + 30, cy - 40];
    const before = await page.evaluate(([x, y]) => {
      const p = window.RS.app.player, r = p.el.svg.getBoundingClientRect();
      return p.view.inv([x - r.left, y - r.top]);
    }, mid);
    await fingers(context, page, [[mid[0] - 30, mid[1]], [mid[0] + 30, mid[1]]], [[mid[0] - 90, mid[1]], [mid[0] + 90, mid[1]]]);
    const s2 = await state();
    assert.equal(s2.step, 1, 'a pinch does not step');
    assert.ok(Math.abs(s2.zoom - 3) < 1e-9, `zoom ${s2.zoom} after spreading the fingers threefold`);
    const after = await page.evaluate(([x, y]) => {
      const p = window.RS.app.player, r = p.el.svg.getBoundingClientRect();
      return p.view.inv([x - r.left, y - r.top]);
    }, mid);
    const px = Math.hypot(after[0] - before[0], after[1] - before[1]) * (await page.evaluate(() => window.RS.app.player.view.k));
    assert.ok(px < 1, `the point between the fingers moved ${px} px`);
    /* Pinching back in to a third: the zoom of the start. */
    await fingers(context, page, [[mid[0] - 90, mid[1]], [mid[0] + 90, mid[1]]], [[mid[0] - 30, mid[1]], [mid[0] + 30, mid[1]]]);
    assert.ok(Math.abs((await state()).zoom - 1) < 1e-9);
    /* Up the screen: the page scrolls (touch-action pan-y), the step stays. */
    await fingers(context, page, [[cx, cy + 150]], [[cx + 5, cy - 150]], 10);
    assert.equal((await state()).step, 1, 'a vertical drag does not step');
    assert.ok(await page.evaluate(() => window.scrollY) > 0, 'a vertical drag on the diagram scrolls the page');
    assert.deepEqual(errors, []);
    await context.close();
  });
}

/* The subject (a hit or root point, drawn with .rs-root) is never under an inset on
 * the phone: the insets of every step of the lessons, measured in the page. */
test('390×844: no inset covers a hit point of its step', async () => {
  const {context, page, errors} = await open(SIZES[0]);
  let checked = 0;
  for (let l = 0; l < traces.length; l++) {
    await page.selectOption('.rs-lesson-field select', String(l));
    const res = await page.evaluate(() => {
      const p = window.RS.app.player, bad = [];
      let seen = 0;
      for (let i = 0; i < p.ix.n; i++) {
        p.go(i);
        const svg = p.el.svg;
        const cards = [...svg.querySelectorAll('.rs-layer-step .rs-inset > .rs-inset-card')].map((c) => c.getBoundingClientRect());
        if (!cards.length) continue;
        const dots = [...svg.querySelectorAll('.rs-layer-step .rs-root .rs-dot, .rs-layer-step .rs-root-chosen .rs-dot')]
          .filter((e) => !e.closest('.rs-inset')).map((e) => { const r = e.getBoundingClientRect(); return [(r.left + r.right) / 2, (r.top + r.bottom) / 2]; });
        seen += dots.length;
        for (const [x, y] of dots) {
          if (cards.some((r) => x > r.left && x < r.right && y > r.top && y < r.bottom)) bad.push(i + ' ' + p.step().kind);
        }
      }
      return {seen, bad};
    });
    checked += res.seen;
    assert.deepEqual(res.bad, [], `${traces[l].file}: an inset covers the hit point at steps ${res.bad.join(', ')}`);
  }
  assert.ok(checked > 0, 'some steps have both an inset and a hit point');
  /* A collapsed inset opens on its +, and stays open (the student's choice). */
  const shade = await page.evaluate(() => {
    const p = window.RS.app.player;
    for (let i = 0; i < p.ix.n; i++) { p.go(i); if (p.el.svg.querySelector('.rs-inset.rs-collapsed')) return i; }
    return -1;
  });
  if (shade >= 0) {
    const key = await page.$eval('svg.rs-diagram .rs-inset.rs-collapsed', (g) => g.getAttribute('data-inset'));
    await page.evaluate((k) => window.RS.app.player.toggleInset(k), key);
    assert.equal(await page.$eval(`svg.rs-diagram .rs-inset[data-inset="${key}"]`, (g) => g.classList.contains('rs-collapsed')), false, 'opened');
  }
  assert.deepEqual(errors, []);
  await context.close();
});
