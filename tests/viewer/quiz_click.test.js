/* quiz_click.test.js: camera.ray's "click where P is" (viewer/quiz.js, issue 15) in
 * chromium: asked on step 0 itself with P, V and the ray hidden; a click just inside and
 * just outside its tolerance, in the main view and in the camera close-up, the tolerance
 * and P's place read from the drawing (the dots it drew for P1, P2 and P) and the step's
 * own numbers, not from the quiz's mapping; the marker moved with the arrow keys alone;
 * both languages. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');
const Q = require('../../viewer/quiz_questions.js').quiz;

const FILE = '03-sphere-algebraic.just-above.json';
const trace = JSON.parse(fs.readFileSync(path.join(H.ROOT, 'traces', FILE), 'utf8'));
const cam = trace.steps[0];

let browser, site;
before(async () => {
  browser = await H.launch();
  site = H.site([{file: FILE, trace, lesson: '03-sphere-algebraic', name: FILE}], 'quiz-click');
});
after(async () => { if (browser) await browser.close(); });

const url = () => site.url + '#step=0&mode=quiz';

/* The centres of the dots the drawing made for P1, P2 and P, in the main view (`where`
 * 'main') or in the close-up ('inset'), in the page's pixels. */
function dots(page, where) {
  return page.evaluate((w) => {
    const g = document.querySelector('.rs-step-camera');
    const inset = [...g.querySelectorAll('.rs-inset')].find((e) => e.querySelector('.rs-pixel'));
    const scope = w === 'inset' ? inset : g;
    const mine = (el) => (w === 'inset' ? true : !el.closest('.rs-inset'));
    const centre = (sel, n) => {
      const el = [...scope.querySelectorAll(sel)].filter(mine)[n || 0].querySelector('.rs-dot');
      const r = el.getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    };
    return {P1: centre('.rs-key', 0), P2: centre('.rs-key', 1), P: centre('.rs-pixel'), P0: centre('.rs-eye')};
  }, where);
}

/* The tolerance in page pixels: a twentieth of P1 P2 (world units, the step's numbers)
 * at the drawing's scale (the drawn P1 P2 against its world length, in the top view's
 * plane: x and z), or 8 px, the larger. */
function tolerancePx(d) {
  const world = Math.hypot(cam.P2[0] - cam.P1[0], cam.P2[2] - cam.P1[2]);
  const scale = Math.hypot(d.P2[0] - d.P1[0], d.P2[1] - d.P1[1]) / world;
  const span = Math.hypot(cam.P2[0] - cam.P1[0], cam.P2[1] - cam.P1[1], cam.P2[2] - cam.P1[2]);
  return Math.max(span / 20 * scale, 8);
}

function state(page) {
  return page.evaluate(() => {
    const p = window.RS.app.player, q = p._quiz.asking;
    const vis = (sel) => { const e = document.querySelector(sel); return e ? getComputedStyle(e).visibility : null; };
    return {step: p.index, mode: p.mode, asking: q ? q.id : null, text: document.querySelector('.rs-quiz').textContent,
            P: vis('.rs-step-camera > .rs-pixel'), V: vis('.rs-step-camera > .rs-vec-v'), ray: vis('.rs-layer-step .rs-ray-primary'),
            ctxRay: vis('.rs-layer-context .rs-ray-primary'), row: vis('.rs-step-camera > .rs-viewplane'),
            formulas: vis('.rs-formulas'), focus: document.activeElement && document.activeElement.className};
  });
}

test('step 0 asks where P is, with P, V, the ray and the formula hidden, in the top view', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(url());
  const s = await state(page);
  assert.equal(s.step, 0);
  assert.equal(s.asking, 'camera.ray.P');
  assert.equal(s.mode, 'top', 'the ray plane is spanned by V: asked in the top view');
  assert.deepEqual([s.P, s.V, s.ray, s.ctxRay, s.formulas], ['hidden', 'hidden', 'hidden', 'hidden', 'hidden']);
  assert.equal(s.row, 'visible', 'the row P1 P2 is drawn');
  assert.match(s.focus, /rs-quiz-marker/, 'the marker has the focus');
  assert.ok(s.text.includes(Q.questionsFor(trace, 0)[0].prompt.pt));
  assert.match(s.text, /Pelo teclado: foque o marcador/);
  await page.click('[data-lang="en"]');
  const e = await state(page);
  assert.ok(e.text.includes(Q.questionsFor(trace, 0)[0].prompt.en) && /With the keyboard: focus the marker/.test(e.text), 'in English');
  assert.equal(e.asking, 'camera.ray.P');
  await page.screenshot({path: path.join(H.tmpDir('quiz-shots'), 'ask.png')});
  assert.deepEqual(errors, []);
  await context.close();
});

/* Unzoomed, the 8 px decide (the row is some 50 px long on the diagram, 130 in the
 * close-up); zoomed in four times, a twentieth of the row is the larger. */
for (const where of ['main', 'inset', 'zoomed']) {
  test(`a click ${where === 'inset' ? 'in the close-up' : 'on the diagram' + (where === 'zoomed' ? ', zoomed in' : '')}: just inside the tolerance is right, just outside wrong`, async () => {
    for (const [f, right] of [[0.9, true], [1.1, false]]) {
      for (const dir of [[1, 0], [0, -1]]) {
        const {page, errors, context} = await H.newPage(browser);
        await page.goto(url());
        if (where === 'zoomed') {
          const p = (await dots(page, 'main')).P;
          await page.mouse.move(p[0], p[1]);
          await page.mouse.wheel(0, -Math.log(4) / 0.0015);   /* player-diagram.js: zoom × exp(−deltaY · 0.0015) */
          await page.waitForFunction(() => window.RS.app.player.zoom > 3.9);
          await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        }
        const d = await dots(page, where === 'inset' ? 'inset' : 'main'), tol = tolerancePx(d);
        if (where === 'zoomed') assert.ok(tol > 8.5, `a twentieth of the row is ${tol} px`);
        await page.mouse.click(d.P[0] + dir[0] * f * tol, d.P[1] + dir[1] * f * tol);
        const s = await state(page);
        assert.equal(s.asking, null, 'answered');
        assert.match(s.text, right ? /Certo!/ : /Errado\. A resposta: /, `${where} ${f} × ${tol.toFixed(1)} px along ${dir}`);
        assert.ok(s.text.includes(Q.questionsFor(trace, 0)[0].explain.pt), 'the explanation with P');
        assert.equal(s.P, 'visible', 'P is revealed');
        assert.equal(await page.$$eval('.rs-quiz-mark-given', (x) => x.length), 1, 'the answer given is drawn');
        const rec = await page.evaluate((key) => JSON.parse(localStorage.getItem(key)), 'raystep.quiz.' + FILE);
        assert.deepEqual(Object.values(rec.results), [{ok: right, kind: 'camera.ray'}]);
        /* Going on: the view chosen before comes back. */
        await page.click('.rs-quiz-next');
        assert.equal((await state(page)).mode, 'ray');
        assert.deepEqual(errors, []);
        await context.close();
      }
    }
  });
}

test('a drag pans and answers nothing; a click on the image inset answers nothing', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(url());
  const d = await dots(page, 'main');
  await page.mouse.move(d.P0[0] + 60, d.P0[1] + 60);
  await page.mouse.down();
  await page.mouse.move(d.P0[0] + 100, d.P0[1] + 90, {steps: 4});
  await page.mouse.up();
  assert.equal((await state(page)).asking, 'camera.ray.P');
  const img = await page.evaluate(() => {
    const r = [...document.querySelectorAll('.rs-inset')].find((e) => e.querySelector('.rs-image-frame')).querySelector('.rs-image-frame').getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2];
  });
  await page.mouse.click(img[0], img[1]);
  assert.equal((await state(page)).asking, 'camera.ray.P');
  assert.deepEqual(errors, []);
  await context.close();
});

test('keyboard only: the marker, moved with the arrows from P0, answers with Enter', async () => {
  for (const right of [true, false]) {
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(url());
    const d = await dots(page, 'main');
    assert.match((await state(page)).focus, /rs-quiz-marker/);
    /* The marker starts on P0's dot; each press moves it 4 px (Shift: 20 px). To P (right)
     * or to a point twice the tolerance beyond it along the row (wrong). */
    const tol = tolerancePx(d);
    const goal = right ? d.P : [d.P[0] + 2 * tol, d.P[1]];
    for (const [axis, plus, minus] of [[0, 'ArrowRight', 'ArrowLeft'], [1, 'ArrowDown', 'ArrowUp']]) {
      let px = Math.round(goal[axis] - d.P0[axis]);
      const key = px >= 0 ? plus : minus;
      px = Math.abs(px);
      for (let i = 0; i < Math.floor(px / 20); i++) await page.keyboard.press('Shift+' + key);
      for (let i = 0; i < Math.round((px % 20) / 4); i++) await page.keyboard.press(key);
    }
    const s0 = await state(page);
    assert.equal(s0.step, 0, 'the arrows moved the marker, not the step');
    assert.equal(s0.asking, 'camera.ray.P');
    const mark = await page.evaluate(() => {
      const r = document.querySelector('.rs-quiz-mark-ring').getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    });
    assert.ok(Math.hypot(mark[0] - goal[0], mark[1] - goal[1]) <= 2.5, `the marker at ${mark}, aimed at ${goal}`);
    await page.keyboard.press('Enter');
    const s = await state(page);
    assert.match(s.text, right ? /Certo!/ : /Errado/);
    assert.match(s.focus, /rs-quiz-next/, 'Enter again goes on');
    await page.keyboard.press('Enter');
    assert.deepEqual([(await state(page)).step, (await state(page)).asking], [1, null], 'Continue: one step on');
    await page.keyboard.press('ArrowRight');
    assert.equal((await state(page)).asking, 'sphere.algebraic.sign', '→ stops before the next question');
    assert.deepEqual(errors, []);
    await context.close();
  }
});
