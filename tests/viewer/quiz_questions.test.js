/* quiz_questions.test.js: the questions of "predict the next step" (viewer/quiz_questions.js,
 * issue 15), over every step of every lesson trace: each kind the issue names is asked
 * somewhere; each answer is right by reasoning independent of the question's code (the
 * discriminant's sign from a, b, c; the next cell from the smallest tMax; the first child
 * from the smallest t_entry and the trace's next visit; a shadow from the shadow ray's own
 * hit); right and wrong answers and the tolerance's edges check as they should. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const Q = require('../../viewer/quiz_questions.js').quiz;

const TRACES = path.resolve(__dirname, '..', '..', 'traces');
const traces = fs.readdirSync(TRACES).filter((f) => f.endsWith('.json'))
  .map((f) => ({file: f, trace: JSON.parse(fs.readFileSync(path.join(TRACES, f), 'utf8'))}));

function allQuestions() {
  const out = [];
  for (const {file, trace} of traces)
    trace.steps.forEach((s, k) => { for (const q of Q.questionsFor(trace, k)) out.push({file, trace, q}); });
  return out;
}
const questions = allQuestions();

test('every kind of decision the issue names is asked on some lesson trace, in both languages', () => {
  const kinds = new Set(questions.map(({q}) => q.kind));
  for (const kind of ['camera.ray', 'sphere.algebraic', 'sphere.geometric', 'plane', 'triangle.edges',
                      'triangle.barycentric', 'scene.closest', 'bounds.visit', 'bvh.node', 'grid.cell',
                      'octree.cell', 'bsp.node', 'shade'])
    assert.ok(kinds.has(kind), `no question on a ${kind} step`);
  for (const {q} of questions) {
    assert.ok(q.prompt.pt && q.prompt.en && q.explain.pt && q.explain.en, q.id);
    if (q.choices) for (const c of q.choices) assert.ok(c.label.pt && c.label.en, q.id);
  }
});

test('each answer is what the step decided, by independent reasoning', () => {
  let checked = 0;
  for (const {file, trace, q} of questions) {
    const s = trace.steps[q.step];
    const at = `${file} step ${q.step} (${q.id})`;
    switch (q.id) {
      case 'sphere.algebraic.sign': {
        const disc = s.b * s.b - 4 * s.a * s.c;
        if (Math.abs(disc) > 1e-9 * (s.b * s.b + Math.abs(4 * s.a * s.c)))
          assert.equal(q.answer, disc > 0 ? 'pos' : 'neg', at);
        checked++;
        break;
      }
      case 'sphere.algebraic.t0':
        assert.ok(Math.abs(q.answer - (-s.b - Math.sqrt(s.discriminant)) / (2 * s.a)) <= 1e-9 * Math.abs(q.answer) + 1e-12, at);
        checked++;
        break;
      case 'grid.cell.next_axis': {
        const m = Math.min(...s.tMax.map(Number));
        assert.equal(Number(s.tMax['xyz'.indexOf(q.answer)]), m, at);
        const next = trace.steps.slice(q.step + 1).find((x) => x.kind === 'grid.cell');
        if (next) assert.equal(next.cell['xyz'.indexOf(q.answer)] !== s.cell['xyz'.indexOf(q.answer)], true, at);
        checked++;
        break;
      }
      case 'bvh.node.first_child': {
        const hit = s.children.filter((c) => c.hit);
        const nearest = hit.reduce((a, c) => (c.t_entry < a.t_entry ? c : a));
        assert.equal(q.answer, nearest.node, at);
        checked++;
        break;
      }
      case 'shade.shadowed': {
        const light = s.lights.find((L) => q.prompt.en.includes(`light ${L.light + 1} `));
        const ray = trace.steps[light.shadow_step];
        assert.equal(ray.kind, 'scene.intersect', at);
        assert.equal(q.answer, ray.object !== null, at);
        checked++;
        break;
      }
      case 'bsp.node.near_side':
        assert.equal(q.answer, s.P0dotN_plus_d >= 0 ? 'positive' : 'negative', at);
        checked++;
        break;
      case 'scene.closest.accepted':
        assert.equal(q.answer, s.reason === 'hit', at);
        checked++;
        break;
      case 'triangle.edges.first':
        if (q.answer === 'none') assert.ok(s.edges.every((e) => e.dot >= 0 || e.on_edge), at);
        else assert.ok(s.edges[q.answer - 1].dot < 0 && s.edges.slice(0, q.answer - 1).every((e) => e.dot >= 0 || e.on_edge), at);
        checked++;
        break;
      case 'triangle.barycentric.alpha':
        assert.ok(Math.abs(q.answer - s.area_alpha / s.area) <= 1e-12, at);
        checked++;
        break;
      case 'plane.t':
        assert.ok(Math.abs(q.answer - -(s.P0dotN + s.d) / s.VdotN) <= 1e-9 * Math.abs(q.answer), at);
        checked++;
        break;
      case 'camera.ray.P': {
        const f = s.x / s.W;
        for (let a = 0; a < 3; a++) assert.ok(Math.abs(q.answer[a] - (s.P1[a] + f * (s.P2[a] - s.P1[a]))) <= 1e-9, at);
        checked++;
        break;
      }
      default:
        break;
    }
  }
  assert.ok(checked >= 200, `only ${checked} answers checked`);
});

test('the right answer passes, every other choice fails, and tolerances are inclusive at their edge', () => {
  for (const {q} of questions) {
    assert.ok(Q.check(q, q.answer), `${q.id}: its own answer`);
    if (q.type === 'choice') {
      for (const c of q.choices) assert.equal(Q.check(q, c.value), c.value === q.answer, `${q.id}: ${c.value}`);
    } else if (q.type === 'number') {
      const room = q.tolerance.abs !== undefined ? q.tolerance.abs : Math.abs(q.answer) * q.tolerance.rel;
      if (room === 0) continue;
      assert.ok(Q.check(q, q.answer + 0.99 * room), `${q.id}: just inside`);
      assert.ok(Q.check(q, q.answer - 0.99 * room), `${q.id}: just inside, below`);
      assert.ok(!Q.check(q, q.answer + 1.01 * room), `${q.id}: just outside`);
      assert.ok(!Q.check(q, q.answer - 1.01 * room), `${q.id}: just outside, below`);
      assert.ok(!Q.check(q, 'abc'), `${q.id}: not a number`);
    } else if (q.type === 'click') {
      const d = q.tolerance.abs;
      assert.ok(Q.check(q, [q.answer[0] + 0.99 * d, q.answer[1], q.answer[2]]), `${q.id}: click inside`);
      assert.ok(!Q.check(q, [q.answer[0], q.answer[1] + 1.01 * d, q.answer[2]]), `${q.id}: click outside`);
    }
  }
});

test('a number typed the Portuguese way (decimal comma, typographic minus) is read', () => {
  const q = questions.find(({q}) => q.id === 'triangle.barycentric.alpha').q;
  const typed = Q.show(q.answer, 'pt');
  assert.match(typed, /,/);
  assert.ok(Q.check(q, typed), typed);
  assert.ok(!Q.check(q, typed.replace(',', '') + '9'), 'a different number');
  const neg = questions.find(({q}) => q.type === 'number' && q.answer < -0.5);
  if (neg) assert.ok(Q.check(neg.q, Q.show(neg.q.answer, 'pt')), Q.show(neg.q.answer, 'pt'));
});

/* The explanations say the trace's codes (a candidate's reason, a decision) in words, the
 * words the step tree and the tables use (viewer/i18n.js: reason.word.X, decision.word.X),
 * never the raw code in Portuguese; every trace value they quote is the step's. */
test('explanations say the trace\'s reason and decision in the page\'s language', () => {
  const I = require('../../viewer/i18n.js').i18n;
  const words = I.table();
  const field = {'scene.closest': ['reason', 'reason'], 'bounds.visit': ['decision', 'decision'], 'bsp.node': ['decision', 'decision']};
  const seen = new Set();
  for (const {file, trace, q} of questions) {
    const f = field[q.kind];
    if (!f) continue;
    const code = trace.steps[q.step][f[0]];
    const entry = words[`${f[1]}.word.${code}`];
    assert.ok(entry, `${file} ${q.id}: no words for the code "${code}"`);
    for (const lang of ['pt', 'en']) {
      assert.ok(q.explain[lang].endsWith(' → ' + entry[lang]) || q.explain[lang].includes(' → ' + entry[lang] + ','),
        `${file} ${q.id} (${lang}): ${q.explain[lang]} should say ${entry[lang]}`);
    }
    if (entry.pt !== code) assert.ok(!new RegExp(`→ ${code}\\b`).test(q.explain.pt), q.explain.pt);
    seen.add(`${q.kind} ${code}`);
  }
  for (const c of ['scene.closest hit', 'scene.closest farther', 'bounds.visit search', 'bsp.node both'])
    assert.ok(seen.has(c), `no explanation of ${c} on a lesson trace (${[...seen].join(', ')})`);
});
