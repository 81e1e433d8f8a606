/* compare_align.test.js: the viewer's alignment of two traces (viewer/compare_align.js)
 * gives exactly the rows of `raystep diff --json` (src/trace_diff.c), on every pair of
 * traces of each lesson, on the runs of lesson 19's all-accelerators trace, and on a list
 * trace against a BVH trace of lesson 15 (tens of thousands of rows). Issue 15. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const os = require('os');
const path = require('path');
const {spawnSync} = require('child_process');
const C = require('../../viewer/compare_align.js').compare;

const ROOT = path.resolve(__dirname, '..', '..');
const RAYSTEP = path.resolve(ROOT, process.env.RAYSTEP || 'build/raystep');
const TRACES = path.join(ROOT, 'traces');

function load(file) { return JSON.parse(fs.readFileSync(file, 'utf8')); }

/* `raystep diff A B --json`: its document and exit status. */
function cDiff(a, b) {
  const r = spawnSync(RAYSTEP, ['diff', a, b, '--json'], {encoding: 'utf8', maxBuffer: 1 << 30});
  assert.ok(r.status === 0 || r.status === 1, `raystep diff ${a} ${b}: status ${r.status}: ${r.stderr}`);
  return {doc: JSON.parse(r.stdout), status: r.status};
}

function idOf(side, index) { return index < 0 ? null : side.steps[index].id; }

/* Compares the JavaScript alignment of two sides with the C one, row by row. */
function agree(fileA, runA, fileB, runB) {
  const sa = C.side(load(fileA), runA), sb = C.side(load(fileB), runB);
  const js = C.align(sa, sb);
  const {doc, status} = cDiff(fileA + (runA ? '#' + runA : ''), fileB + (runB ? '#' + runB : ''));
  const what = `${path.basename(fileA)}${runA ? '#' + runA : ''} / ${path.basename(fileB)}${runB ? '#' + runB : ''}`;
  assert.equal(doc.rows.length, js.rows.length, what + ': row count');
  doc.rows.forEach((c, r) => {
    const j = js.rows[r];
    assert.equal(c.a, idOf(sa, j.a), `${what}: row ${r} A`);
    assert.equal(c.b, idOf(sb, j.b), `${what}: row ${r} B`);
    if (c.a_closest !== undefined || j.aClosest >= 0 || j.bClosest >= 0) {
      assert.equal(c.a_closest, idOf(sa, j.aClosest), `${what}: row ${r} A's closest`);
      assert.equal(c.b_closest, idOf(sb, j.bClosest), `${what}: row ${r} B's closest`);
    }
    if (c.a !== null && c.b !== null) {
      assert.equal(c.same, j.same, `${what}: row ${r} same`);
      if (!c.same) {
        const d = C.differences(sa.steps[j.a], sb.steps[j.b]);
        assert.deepEqual([c.differs, c.only_a, c.only_b], [d.differs, d.onlyA, d.onlyB], `${what}: row ${r} fields`);
      }
    }
  });
  assert.deepEqual([doc.counts.aligned, doc.counts.only_a, doc.counts.only_b, doc.counts.differing],
                   [js.matched, js.onlyA, js.onlyB, js.differing], what + ': counts');
  assert.equal(doc.same_hit, js.sameHit, what + ': same hit');
  assert.equal(status, js.sameHit ? 0 : 1, what + ': exit status');
  return js;
}

test('every pair of traces of one lesson aligns the same in the viewer and in raystep diff', () => {
  const byLesson = {};
  for (const f of fs.readdirSync(TRACES).filter((f) => f.endsWith('.json'))) {
    const doc = load(path.join(TRACES, f));
    if (Array.isArray(doc.runs) || doc.kind === 'locate' || !doc.steps.some((s) => s.kind === 'camera.ray')) continue;
    (byLesson[f.split('.')[0]] = byLesson[f.split('.')[0]] || []).push(path.join(TRACES, f));
  }
  let pairs = 0;
  for (const files of Object.values(byLesson))
    for (const a of files) for (const b of files) { agree(a, null, b, null); pairs++; }
  assert.ok(pairs >= 100, `only ${pairs} pairs`);
});

test('the runs of an --accel all trace align against one another, each reaching list\'s hit', () => {
  const file = path.join(TRACES, '19-acceleration-compared.all-six.json');
  const runs = load(file).runs.map((r) => r.accel);
  assert.ok(runs.length >= 6);
  for (const other of runs) {
    const js = agree(file, 'list', file, other);
    assert.ok(js.sameHit, `list and ${other} reach the same hit`);
    if (other !== 'list') assert.ok(js.onlyA > 0, `${other} skips some of list's tests`);
  }
});

test('brute force against a BVH on lesson 15: the BVH\'s skipped tests are A\'s alone, its nodes B\'s', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'rs-compare-'));
  try {
    const out = {};
    for (const accel of ['list', 'bvh']) {
      out[accel] = path.join(dir, accel + '.json');
      const r = spawnSync(RAYSTEP, ['trace', 'scene.json', '--pixel', '70,80', '--accel', accel, '-o', out[accel]],
                          {cwd: path.join(ROOT, 'lessons', '15-bvh'), encoding: 'utf8'});
      assert.equal(r.status, 0, r.stderr);
    }
    const js = agree(out.list, null, out.bvh, null);
    assert.ok(js.sameHit);
    const bvh = C.side(load(out.bvh));
    const nodes = bvh.steps.filter((s) => s.kind === 'bvh.node').length;
    const onlyB = js.rows.filter((r) => r.a < 0).map((r) => bvh.steps[r.b].kind);
    assert.equal(onlyB.filter((k) => k === 'bvh.node').length, nodes, 'every node visit is the BVH\'s alone');
    assert.ok(onlyB.every((k) => k === 'bvh.node'), 'the BVH tests nothing list does not');
  } finally {
    fs.rmSync(dir, {recursive: true, force: true});
  }
});
