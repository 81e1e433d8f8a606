/* quiz_lessons.test.js: the instructors' questions (lesson.json "quiz", issue 15) and
 * "another pixel": lessons/make_traces.js refuses an unknown trace, kind, question, field
 * or step, and an entry that asks nothing, naming its JSON path; the lessons' own
 * choices reach traces/index.js; the page asks exactly the chosen questions (the set
 * worked out here from lesson.json and the trace's steps); under `raystep serve`,
 * "another pixel" traces a random pixel of the served scene. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const vm = require('vm');
const H = require('./helpers.js');
const Q = require('../../viewer/quiz_questions.js').quiz;
const {quizProblems, quizOf, renderIndex} = require('../../lessons/make_traces.js');
const {traceKey} = require('../../lessons/placeholders.js');

const TRACES = path.join(H.ROOT, 'traces');
const load = (f) => JSON.parse(fs.readFileSync(path.join(TRACES, f), 'utf8'));
const lessonJson = (name) => JSON.parse(fs.readFileSync(path.join(H.ROOT, 'lessons', name, 'lesson.json'), 'utf8'));
/* The committed index, as the page reads it. */
function index() {
  const sandbox = {window: {}};
  vm.runInNewContext(fs.readFileSync(path.join(TRACES, 'index.js'), 'utf8'), sandbox);
  return JSON.parse(JSON.stringify(sandbox.window.RS_TRACES));   /* out of the sandbox's own Array */
}

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

test('make_traces.js: a bad "quiz" entry is refused with its JSON path', () => {
  const centre = load('03-sphere-algebraic.centre.json');
  const traces = [['centre', centre], ['grazing', load('03-sphere-algebraic.grazing.json')]];
  const cases = [
    [{trace: 'center', kind: 'sphere.algebraic', question: 'sign'}, /^quiz\[0\]\.trace: "center" names no trace of this lesson \("centre", "grazing"\)$/],
    [{trace: 'centre', kind: 'sphere', question: 'sign'}, /^quiz\[0\]\.kind: "sphere" is no step kind with questions \(camera\.ray, /],
    [{trace: 'centre', kind: 'sphere.algebraic', question: 'delta'}, /^quiz\[0\]\.question: "delta" is no question of sphere\.algebraic \(sign, t0\)$/],
    [{trace: 'centre', kind: 'plane', question: 't', colour: 'red'}, /^quiz\[0\]\.colour: unknown field/],
    [{trace: 'centre', kind: 'plane', question: 't', step: -1}, /^quiz\[0\]\.step: -1 is not a step number/],
    /* Step 4 tests the rose ball, which the ray misses: Δ < 0, no t0 to ask. */
    [{trace: 'centre', kind: 'sphere.algebraic', question: 't0', step: 4}, /^quiz\[0\]: the trace "centre" has no sphere\.algebraic step 4 that asks "t0" \(step 4 is sphere\.algebraic, asking sign\)$/],
    [{trace: 'centre', kind: 'bvh.node', question: 'first_child'}, /^quiz\[0\]: the trace "centre" has no bvh\.node step that asks "first_child"$/],
    ['sign', /^quiz\[0\]: must be \{"trace", "kind", "question"\}$/]
  ];
  assert.equal(centre.steps[4].kind, 'sphere.algebraic');
  assert.ok(centre.steps[4].discriminant < 0);
  for (const [entry, want] of cases) {
    const bad = quizProblems({quiz: [entry]}, traces);
    assert.equal(bad.length, 1, JSON.stringify(bad));
    assert.match(bad[0], want);
  }
  assert.deepEqual(quizProblems({quiz: {trace: 'centre'}}, traces), ['quiz: must be a list of {"trace", "kind", "question"}']);
  assert.deepEqual(quizProblems({}, traces), [], 'no "quiz": nothing to check');
  /* The second entry's path is quiz[1]. */
  assert.match(quizProblems({quiz: [{trace: 'centre', kind: 'plane', question: 't'}, {trace: 'x', kind: 'plane', question: 't'}]}, traces)[0], /^quiz\[1\]\.trace/);
});

test('the lessons\' own choices are valid and reach traces/index.js; a named question exists for each kind', () => {
  const list = index();
  let chosen = 0;
  for (const name of fs.readdirSync(path.join(H.ROOT, 'lessons')).filter((n) => /^\d\d-/.test(n))) {
    const meta = lessonJson(name);
    if (!meta.quiz) continue;
    const traces = list.filter((e) => e.lesson === name).map((e) => [e.name, e.trace]);
    assert.deepEqual(traces.map(([n]) => n), meta.traces.map((x) => traceKey(x.name)), name);
    assert.deepEqual(quizProblems(meta, traces), [], name);
    for (const e of list.filter((x) => x.lesson === name)) {
      assert.deepEqual(e.quiz, quizOf(meta, e.name), `${e.file}: the index carries its entries`);
      if (e.quiz) chosen++;
    }
  }
  assert.ok(chosen >= 6, `${chosen} lesson traces with chosen questions`);
  for (const l of ['04-sphere-geometric', '07-triangle-barycentric', '15-bvh']) assert.equal(lessonJson(l).quiz, undefined, l);
  /* Every question made on a lesson trace has its name in the table the entries are checked against. */
  for (const f of fs.readdirSync(TRACES).filter((x) => x.endsWith('.json'))) {
    const t = load(f);
    t.steps.forEach((s, k) => {
      for (const q of Q.questionsFor(t, k)) assert.ok((Q.QUESTIONS[q.kind] || []).includes(q.question), `${f} ${q.id}`);
    });
  }
});

/* Answers every question of the open trace rightly, to the summary: the keys answered. */
async function answerAll(page) {
  return page.evaluate(() => {
    const p = window.RS.app.player;
    for (let i = 0; i < 20000 && !document.querySelector('.rs-quiz:not([hidden]) .rs-quiz-summary'); i++) {
      const q = p._quiz.asking;
      if (q) p._quizAnswer(q.type === 'click' ? {point: q.answer} : q.answer);
      else p.go(p.index + 1);
    }
    return Object.keys(p._quiz.rec.results);
  });
}

test('the page asks exactly the questions lesson.json chose for the trace', async () => {
  const lesson = '03-sphere-algebraic';
  const entries = index().filter((e) => e.lesson === lesson);
  const site = H.site(null, 'quiz-lessons');
  fs.writeFileSync(path.join(site.dir, 'traces', 'index.js'), renderIndex(entries));
  const meta = lessonJson(lesson);
  for (const e of entries) {
    /* The chosen set, from lesson.json and the steps: an entry with a step asks there; one
     * without, at every step of its kind that has a question of that name. */
    const picks = meta.quiz.filter((x) => x.trace === e.name);
    assert.ok(picks.length, `${e.file} has chosen questions`);
    const want = [];
    e.trace.steps.forEach((s, k) => {
      Q.questionsFor(e.trace, k).forEach((q, n) => {
        if (picks.some((x) => x.kind === s.kind && x.question === q.id.slice(s.kind.length + 1) && (x.step === undefined || x.step === k)))
          want.push(`${k}:${q.id}:${n}`);
      });
    });
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(`${site.url}#step=0&lesson=${lesson}&file=${e.file}&mode=quiz`);
    const got = await answerAll(page);
    assert.deepEqual(got.sort(), want.sort(), e.file);
    const all = e.trace.steps.reduce((n, s, k) => n + Q.questionsFor(e.trace, k).length, 0);
    assert.ok(got.length < all, `${e.file}: ${got.length} of its ${all} questions`);
    assert.equal(await page.textContent('.rs-quiz-score'), `Acertos: ${want.length} / ${want.length}`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('raystep serve: "another pixel" traces a random pixel of the same scene, with the same options', async (t) => {
  const {start} = require('../serve/util.js');
  const s = await start(['lessons/01-first-image/scene.json']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const {page, errors, context} = await H.newPage(browser);
  t.after(() => context.close());
  await page.goto(s.url + '#mode=quiz');
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth > 0);
  await page.selectOption('#rs-studio-accel', 'bvh');
  await page.evaluate(() => window.RS.studio.trace([7, 230]));
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '7,230');
  await answerAll(page);
  const cam = await page.evaluate(() => window.RS.app.player.trace.steps.find((x) => x.kind === 'camera.ray'));
  /* The choice is Math.random's: made known here, to know which pixel to expect. */
  await page.evaluate(() => { const seq = [0.25, 0.75]; Math.random = () => (seq.length ? seq.shift() : 0.5); });
  /* The summary is made with the button; ask for it again with the known numbers. */
  await page.evaluate(() => window.RS.app.player._quizSummary(null));
  assert.equal(await page.textContent('.rs-quiz-another'), 'Outro pixel');
  await page.click('.rs-quiz-another');
  const want = `${Math.floor(0.25 * cam.W)},${Math.floor(0.75 * cam.H)}`;
  await page.waitForFunction((w) => document.body.getAttribute('data-traced') === w, want);
  const tr = await page.evaluate(() => ({pixel: window.RS.app.player.trace.pixel, accel: window.RS.app.player.trace.accel}));
  assert.deepEqual(tr, {pixel: want.split(',').map(Number), accel: 'bvh'}, 'the same options (the BVH)');
  /* The new trace is asked from its step 0. */
  assert.equal(await page.evaluate(() => window.RS.app.player._quiz.asking && window.RS.app.player._quiz.asking.id), 'camera.ray.P');
  assert.deepEqual(errors, []);
});
