/* quiz.test.js: the "predict the next step" mode (viewer/quiz.js, issue 15) in chromium:
 * going forward stops before a step with questions; a right and a wrong answer, each with
 * its explanation, and the step revealed after its last question; a number at the edge of
 * its tolerance typed with the decimal comma; answering with the keyboard alone; the score
 * surviving a reload; every kind of question asked through the page on some lesson trace;
 * the summary at the end, and "another pixel". */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');
const Q = require('../../viewer/quiz_questions.js').quiz;

const TRACES = path.join(H.ROOT, 'traces');
const load = (f) => ({file: f, trace: JSON.parse(fs.readFileSync(path.join(TRACES, f), 'utf8'))});
const lessonOf = (f) => f.split('.')[0];

/* The first step after step 0 with a question asked on the step before it (not a click:
 * step 0 and the clicks are asked on their own step, quiz_click.test.js), for every kind. */
function firstAsked(trace, kind) {
  for (let k = 1; k < trace.steps.length; k++) {
    const qs = Q.questionsFor(trace, k).filter((q) => q.type !== 'click');
    if (qs.length && (!kind || qs[0].kind === kind)) return {k, qs};
  }
  return null;
}
/* Where the diagram drew P (its dot in the main view), in the page's coordinates: a right
 * answer to camera.ray's click question. */
function clickP(page) {
  return page.evaluate(() => {
    const r = document.querySelector('.rs-step-camera > .rs-pixel .rs-dot').getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2];
  }).then(([x, y]) => page.mouse.click(x, y));
}

const all = fs.readdirSync(TRACES).filter((f) => f.endsWith('.json')).sort().map(load);
/* One trace per kind (camera.ray's click, asked on step 0: quiz_click.test.js). */
const KINDS = Q.KINDS.filter((k) => k !== 'camera.ray');
const perKind = KINDS.map((kind) => {
  const t = all.find((x) => firstAsked(x.trace, kind));
  return {kind, entry: t};
});

let browser, site, entries;
before(async () => {
  browser = await H.launch();
  const want = ['03-sphere-algebraic.centre.json', '03-sphere-algebraic.grazing.json', '07-triangle-barycentric.inside.json', '05-plane.floor.json'];
  const files = new Set(want.concat(perKind.filter((p) => p.entry).map((p) => p.entry.file)));
  entries = all.filter((t) => files.has(t.file));
  site = H.site(entries.map((t) => ({file: t.file, trace: t.trace, lesson: lessonOf(t.file), name: t.file})), 'quiz');
});
after(async () => { if (browser) await browser.close(); });

function urlFor(file, extra) {
  return site.url + '#step=0&lesson=' + lessonOf(file) + '&file=' + file + '&mode=quiz' + (extra || '');
}
function state(page) {
  return page.evaluate(() => {
    const p = window.RS.app.player, q = p._quiz.asking, box = document.querySelector('.rs-quiz');
    return {step: p.index, asking: q ? {id: q.id, step: q.step} : null, shown: !box.hidden, text: box.textContent,
            focus: document.activeElement && document.activeElement.className, hash: location.hash};
  });
}
/* → until a question is asked (or the last step). */
async function forwardToQuestion(page) {
  for (let i = 0; i < 3000; i++) {
    const s = await state(page);
    if (s.asking) return s;
    await page.keyboard.press('ArrowRight');
  }
  throw new Error('no question asked');
}

test('going forward stops before the step; a right then a wrong answer; the step revealed after its last question', async () => {
  const {file, trace} = load('03-sphere-algebraic.centre.json');
  const {k, qs} = firstAsked(trace);
  assert.equal(qs[0].id, 'sphere.algebraic.sign');
  assert.equal(qs[1].id, 'sphere.algebraic.t0');
  const {page, errors, context} = await H.newPage(browser);
  /* Opened on step 1: landing there asks nothing (step 0's question is asked on step 0). */
  await page.goto(urlFor(file).replace('#step=0', '#step=1'));
  assert.equal(await page.getAttribute('.rs-quiz-toggle', 'aria-pressed'), 'true');
  assert.equal((await state(page)).asking, null);
  const s = await forwardToQuestion(page);
  assert.deepEqual(s.asking, {id: 'sphere.algebraic.sign', step: k});
  assert.equal(s.step, k - 1, 'the step before the question is shown, not its outcome');
  assert.match(s.hash, /mode=quiz/);
  await page.click(`.rs-quiz-choice[data-value="${qs[0].answer}"]`);
  let t = await state(page);
  assert.match(t.text, /Certo!/);
  assert.ok(t.text.includes(qs[0].explain.pt), 'the explanation with its numbers');
  assert.equal(t.step, k - 1, 'a question of the step is left: still not revealed');
  await page.click('.rs-quiz-next');
  t = await state(page);
  assert.deepEqual(t.asking, {id: 'sphere.algebraic.t0', step: k});
  await page.fill('.rs-quiz-number', String(qs[1].answer * 1.02));
  await page.press('.rs-quiz-number', 'Enter');
  t = await state(page);
  assert.match(t.text, /Errado\. A resposta: /);
  assert.ok(t.text.includes(Q.show(qs[1].answer, 'pt')), 'the right number is shown');
  assert.ok(t.text.includes(qs[1].explain.pt));
  assert.equal(t.step, k, 'the step is revealed');
  await page.click('[data-lang="en"]');
  t = await state(page);
  assert.ok(t.text.includes('Wrong. The answer: ' + Q.show(qs[1].answer, 'en')) && t.text.includes(qs[1].explain.en), 'in English');
  const rec = await page.evaluate((key) => JSON.parse(localStorage.getItem(key)), 'raystep.quiz.' + file);
  assert.deepEqual(Object.values(rec.results).map((r) => r.ok), [true, false]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a number at the edge of its tolerance, typed with the decimal comma', async () => {
  const {file, trace} = load('07-triangle-barycentric.inside.json');
  let found = null;
  for (let k = 1; k < trace.steps.length && !found; k++)
    for (const q of Q.questionsFor(trace, k)) if (q.id === 'triangle.barycentric.alpha') found = q;
  assert.ok(found, 'an α question');
  for (const [delta, right] of [[0.0099, true], [-0.0099, true], [0.0101, false], [-0.0101, false]]) {
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(urlFor(file));
    await page.evaluate((m) => { const p = window.RS.app.player; p.go(m - 1, {replace: true}); p.go(m); }, found.step);
    assert.equal((await state(page)).asking.id, 'triangle.barycentric.alpha');
    await page.fill('.rs-quiz-number', String(found.answer + delta).replace('.', ','));
    await page.press('.rs-quiz-number', 'Enter');
    const t = await state(page);
    assert.match(t.text, right ? /Certo!/ : /Errado/, `α ${delta > 0 ? '+' : ''}${delta}`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('a relative tolerance at its edge: t0 within 1 % of the step\'s own t0, and the plane\'s t', async () => {
  for (const [file, id] of [['03-sphere-algebraic.centre.json', 'sphere.algebraic.t0'], ['05-plane.floor.json', 'plane.t']]) {
    const {trace} = load(file);
    let found = null;
    for (let k = 1; k < trace.steps.length && !found; k++) for (const q of Q.questionsFor(trace, k)) if (q.id === id && !found) found = q;
    assert.ok(found, `${file}: a ${id} question`);
    const s = trace.steps[found.step], value = id === 'plane.t' ? s.t : s.t0;
    assert.equal(found.answer, value, 'the step\'s own number');
    for (const [f, right] of [[1.0099, true], [0.9901, true], [1.0101, false], [0.9899, false]]) {
      const {page, errors, context} = await H.newPage(browser);
      await page.goto(urlFor(file).replace('#step=0', '#step=1'));
      await page.evaluate((m) => { const p = window.RS.app.player; p.go(m - 1, {replace: true}); p.go(m); }, found.step);
      /* The step's earlier question (the sign, parallel?) first, rightly. */
      for (let i = 0; i < 3 && (await state(page)).asking.id !== id; i++) {
        const asking = (await state(page)).asking.id;
        const q = Q.questionsFor(trace, found.step).find((x) => x.id === asking);
        await page.click(`.rs-quiz-choice[data-value="${q.answer}"]`);
        await page.click('.rs-quiz-next');
      }
      assert.equal((await state(page)).asking.id, id);
      await page.fill('.rs-quiz-number', String(value * f).replace('.', ','));
      await page.press('.rs-quiz-number', 'Enter');
      assert.match((await state(page)).text, right ? /Certo!/ : /Errado/, `${id} × ${f}`);
      assert.deepEqual(errors, []);
      await context.close();
    }
  }
});

test('keyboard only: Tab to a choice and Enter, a digit picks a choice, Enter continues', async () => {
  const {file, trace} = load('03-sphere-algebraic.grazing.json');
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(urlFor(file).replace('#step=0', '#step=1'));
  let s = await forwardToQuestion(page);
  assert.match(s.focus, /rs-quiz-choice/, 'the first choice has the focus');
  const q1 = Q.questionsFor(trace, s.asking.step)[0];
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  let rec = await page.evaluate((key) => JSON.parse(localStorage.getItem(key)), 'raystep.quiz.' + file);
  assert.equal(rec.results[`${q1.step}:${q1.id}:0`].ok, q1.choices[1].value === q1.answer, 'the second choice was given');
  /* Enter on the focused "next" button, then through to the next choice question, answered by its digit. */
  for (let i = 0; i < 3000; i++) {
    s = await state(page);
    if (s.asking) {
      const q = Q.questionsFor(trace, s.asking.step).find((x) => x.id === s.asking.id);
      if (q.type === 'choice') {
        await page.keyboard.press('1');
        rec = await page.evaluate((key) => JSON.parse(localStorage.getItem(key)), 'raystep.quiz.' + file);
        const got = Object.entries(rec.results).find(([key]) => key.startsWith(`${q.step}:${q.id}:`));
        assert.ok(got, 'the digit answered');
        assert.equal(got[1].ok, q.choices[0].value === q.answer);
        break;
      }
      await page.keyboard.type(Q.show(q.answer, 'pt'));
      await page.keyboard.press('Enter');
    } else if (/rs-quiz-(next|another)/.test(s.focus || '')) await page.keyboard.press('Enter');
    else await page.keyboard.press('ArrowRight');
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('the score survives a reload; an answered question is not asked again; the summary and another pixel', async () => {
  const {file, trace} = load('03-sphere-algebraic.centre.json');
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(urlFor(file));
  /* Step 0's click question first, answered rightly. */
  assert.equal((await state(page)).asking.id, 'camera.ray.P');
  await clickP(page);
  assert.match((await state(page)).text, /Certo!/);
  await page.click('.rs-quiz-next');
  const s = await forwardToQuestion(page);
  await page.click('.rs-quiz-choice >> nth=0');
  await page.reload();
  const rec = await page.evaluate((key) => JSON.parse(localStorage.getItem(key)), 'raystep.quiz.' + file);
  assert.equal(Object.keys(rec.results).length, 2);
  await page.evaluate(() => window.RS.app.player.go(0, {replace: true}));
  assert.equal((await state(page)).asking, null, 'step 0\'s answered question is not asked again');
  const again = await forwardToQuestion(page);
  assert.notDeepEqual(again.asking, s.asking, 'the answered question is not asked again');
  /* Answer every question left, rightly, to the end. */
  for (let i = 0; i < 3000; i++) {
    const t = await state(page);
    if (await page.$('.rs-quiz:not([hidden]) .rs-quiz-summary')) break;
    if (t.asking) {
      const q = Q.questionsFor(trace, t.asking.step).find((x) => x.id === t.asking.id);
      if (q.type === 'choice') await page.click(`.rs-quiz-choice[data-value="${q.answer}"]`);
      else if (q.type === 'click') await clickP(page);
      else { await page.fill('.rs-quiz-number', Q.show(q.answer, 'pt')); await page.press('.rs-quiz-number', 'Enter'); }
    } else if (await page.$('.rs-quiz:not([hidden]) .rs-quiz-next')) await page.click('.rs-quiz-next');
    else await page.keyboard.press('ArrowRight');
  }
  const total = trace.steps.reduce((n, x, k) => n + Q.questionsFor(trace, k).length, 0);
  /* All right but the first, answered by its first choice before the reload. */
  const q0 = Q.questionsFor(trace, s.asking.step)[0];
  const right = total - (Q.check(q0, q0.choices[0].value) ? 0 : 1);
  assert.equal(await page.textContent('.rs-quiz-score'), `Acertos: ${right} / ${total}`);
  assert.equal(await page.textContent('.rs-quiz-missed'), 'Tipos de passo errados: ' + (right === total ? 'nenhum' : q0.kind));
  await page.screenshot({path: '/tmp/w2-quiz-summary.png'});
  await page.click('.rs-quiz-another');
  const p = await page.evaluate(() => window.RS.app.player.meta.name);
  assert.equal(p, '03-sphere-algebraic.grazing.json', 'another pixel: the lesson\'s next trace');
  assert.deepEqual(errors, []);
  await context.close();
});

test('every kind of question is asked through the page on some lesson trace', async () => {
  const missing = perKind.filter((p) => !p.entry).map((p) => p.kind);
  assert.deepEqual(missing, [], 'a lesson trace for every kind');
  const {page, errors, context} = await H.newPage(browser);
  for (const {kind, entry} of perKind) {
    await page.goto(urlFor(entry.file));
    const {k, qs} = firstAsked(entry.trace, kind);
    const s = await page.evaluate((m) => {
      const p = window.RS.app.player; p.go(m - 1, {replace: true}); p.go(m);
      return {step: p.index, kind: p._quiz.asking && p._quiz.asking.kind, prompt: document.querySelector('.rs-quiz-prompt').textContent};
    }, k);
    assert.equal(s.kind, kind, entry.file);
    assert.equal(s.step, k - 1, kind);
    assert.equal(s.prompt, qs[0].prompt.pt, kind);
    if (kind === 'bvh.node') await page.screenshot({path: '/tmp/w2-quiz-question.png'});
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a standalone --html page asks too; the tree is hidden while asking; the toggle turns the quiz off', async () => {
  const {trace} = load('03-sphere-algebraic.centre.json');
  const url = H.standalone(trace, path.join(H.tmpDir('quiz-html'), 'page.html'));
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(url + '#step=1&mode=quiz');
  const s = await forwardToQuestion(page);
  assert.equal(s.asking.step, firstAsked(trace).k);
  assert.equal(await page.$eval('.rs-tree-inner', (e) => getComputedStyle(e).visibility), 'hidden');
  /* In English the same question, in English. */
  await page.click('[data-lang="en"]');
  assert.equal(await page.textContent('.rs-quiz-prompt'), Q.questionsFor(trace, s.asking.step)[0].prompt.en);
  assert.equal(await page.textContent('.rs-quiz-toggle'), 'Quiz');
  assert.equal(await H.currentStep(page), s.step, 'still before the step');
  await page.click('.rs-quiz-toggle');
  assert.equal(await page.getAttribute('.rs-quiz-toggle', 'aria-pressed'), 'false');
  assert.doesNotMatch((await state(page)).hash, /mode=quiz/);
  assert.equal(await page.$eval('.rs-tree-inner', (e) => getComputedStyle(e).visibility), 'visible');
  const at = await H.currentStep(page);
  await page.keyboard.press('ArrowRight');
  assert.equal(await H.currentStep(page), at + 1, 'quiz off: → steps onto the step');
  assert.equal((await state(page)).shown, false);
  assert.deepEqual(errors, []);
  await context.close();
});
