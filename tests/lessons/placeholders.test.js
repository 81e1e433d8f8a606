// The placeholder filler of lessons/placeholders.js on a hand-made trace: each value
// below is worked out by hand from the little trace, not captured from a run.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const path = require('path');
const { LessonSources, fill, strip, failedAsserts } = require('../../lessons/placeholders.js');

const trace = {
  epsilon: 1e-6, hit: { t: 4.854707848865424 }, stats: { rays: 3, primitive_tests: 19766550 },
  steps: [
    { id: 0, parent: null, kind: 'scene.intersect', purpose: 'primary' },
    { id: 1, parent: 0, kind: 'node', depth: 3 },
    { id: 2, parent: 1, kind: 'triangle.edges', prim: 1312, alpha: 0.3249, P2d: [0.934, -0.0249], hit: false },
    { id: 3, parent: 1, kind: 'triangle.edges', prim: 1311, alpha: -0.004, hit: true },
    { id: 4, parent: 0, kind: 'node', depth: 7 },
    { id: 5, parent: null, kind: 'scene.intersect', purpose: 'shadow' },
    { id: 6, parent: 5, kind: 'triangle.edges', prim: 1312, hit: false }
  ]
};
const sources = new LessonSources(path.join(__dirname, '..', '..', 'lessons', '16-uniform-grid'));
sources.addTrace('through the hole', trace);
const pt = (s, d = 'through the hole') => fill(s, 'pt', sources, d);
const en = (s, d = 'through the hole') => fill(s, 'en', sources, d);

test('a step field, rounded and written per language', () => {
  assert.strictEqual(pt('α ≈ {2.alpha:.2}'), 'α ≈ 0,32');
  assert.strictEqual(en('α ≈ {2.alpha:.2}'), 'α ≈ 0.32');
  assert.strictEqual(en('{2.alpha:.2g}'), '0.32');
  assert.strictEqual(en('{hit.t:.3g}'), '4.85');
  assert.strictEqual(en('{stats.rays:.3g}'), '3', '%g drops trailing zeros');
  assert.strictEqual(pt('{2.P2d.1:.1g}'), '\u22120,02');
  assert.strictEqual(pt('{2.P2d:.2}'), '(0,93; \u22120,02)');
  assert.strictEqual(en('{2.P2d:.2}'), '(0.93, \u22120.02)');
  assert.strictEqual(en('{3.alpha:.2}'), '0.00', 'a value that rounds to zero has no minus sign');
  assert.strictEqual(en('{epsilon:pow10}'), '10\u207b\u2076');
  assert.strictEqual(pt('{stats.primitive_tests:n}'), '19\u00a0766\u00a0550');
  assert.strictEqual(en('{stats.primitive_tests:n}'), '19,766,550');
});

test('selectors count, take extremes and list the steps below a step', () => {
  assert.strictEqual(en('{count(0>triangle.edges)}'), '2', 'the shadow ray\'s test is not below step 0');
  assert.strictEqual(en('{count(*>triangle.edges)}'), '3');
  assert.strictEqual(en('{distinct(*>triangle.edges|prim)}'), '2');
  assert.strictEqual(en('{count(*>triangle.edges[hit=false])}'), '2');
  assert.strictEqual(en('{min(0>node|depth)} to {max(0>node|depth)}'), '3 to 7');
  assert.strictEqual(en('{list(0>triangle.edges|prim)}'), '1312, 1311');
  assert.strictEqual(en('{count(*>scene.intersect[purpose=shadow])}'), '1');
  // primary-ray prims {1312, 1311}, shadow-ray prims {1312}: one in common.
  assert.strictEqual(en('{shared(0>triangle.edges|prim, 5>triangle.edges|prim)}'), '1');
  assert.strictEqual(en('{shared(0>node|depth, *>node|depth)}'), '2');
});

test('positions count from 1', () => {
  const t2 = { steps: [{ id: 0, parent: null, kind: 'polygon', edges: [{ crossed: false }, { crossed: true }, { crossed: true }] }] };
  sources.addTrace('star', t2);
  assert.strictEqual(en('{positions(0.edges[crossed=true])}', 'star'), '2, 3');
  assert.strictEqual(en('{count(*>polygon)} of {0.edges.length}', 'star'), '1 of 3');
});

test('arithmetic and named sources', () => {
  assert.strictEqual(en('{stats.rays - 1}'), '2');
  assert.strictEqual(en('{(stats.rays + 1) * 2 / 4}'), '2');
  assert.strictEqual(en('{-2.alpha:.1}'), '\u22120.3');
  assert.strictEqual(en('{through-the-hole@stats.rays}', null), '3');
  // lessons/16-uniform-grid/stats-grid-fine.json: primitive_tests_per_ray 1.22361
  assert.strictEqual(pt('{stats-grid-fine@primitive_tests_per_ray:.2}', null), '1,22');
  assert.strictEqual(en('{{N, d}}'), '{N, d}');
});

test('what cannot be filled is an error naming the placeholder', () => {
  assert.throws(() => en('{2.alpha}'), /\{2\.alpha\}: 0\.3249 is not an integer/);
  assert.throws(() => en('{9.t}'), /no step 9/);
  assert.throws(() => en('{2.beta:.2}'), /no field beta/);
  assert.throws(() => en('{hit.t:.2}', null), /needs a source/);
  assert.throws(() => en('{nowhere@hit.t:.2}'), /unknown source "nowhere"/);
  assert.throws(() => en('{stats-none@x}'), /no stats file/);
  assert.throws(() => en('{min(0>scene.closest|t)}'), /of no steps/);
  assert.throws(() => en('{hit.t:.2x}'), /unknown format|no field/);
});

test('strip leaves the text around the placeholders', () => {
  assert.strictEqual(strip('t ≈ {2.t:.2}, {{x}}'), 't ≈ \u2039\u203a, {x}');
});

test('asserts: the claims a caption makes in words, checked against the trace', () => {
  const ok = ['count(0>triangle.edges) = 2', 'count(5>triangle.edges) < count(0>triangle.edges)', '3.hit = true',
    "0.purpose = 'primary'", '2.alpha ≥ 0.3', 'hit.t > 4', 'count(*>node) != 3'];
  assert.deepStrictEqual(failedAsserts(ok, sources, 'through the hole'), []);
  const bad = failedAsserts(['count(0>triangle.edges) = 0', '2.hit = true', "0.purpose = 'shadow'", '9.t > 0', 'no operator'],
    sources, 'through the hole');
  assert.strictEqual(bad.length, 5, bad.join('\n'));
  assert.match(bad[0], /does not hold \(2 = 0\)/);
  assert.match(bad[3], /no step 9/);
});
