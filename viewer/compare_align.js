/* compare_align.js: two traces of one pixel, aligned by what each step tests: the viewer's
 * side of `raystep diff` (src/trace_diff.c, whose rule this follows exactly;
 * tests/viewer/compare_align.test.js checks that both give the same rows).
 * Lessons 04, 07 and 15: one question answered two ways (the algebraic or the geometric
 * sphere test, edge normals or barycentric areas, brute force or a BVH).
 *
 * A unit is a step, or a primitive's test followed by its scene.closest. Units are keyed by
 * what they test: "ray R: test of prim P" (R counts the scene.intersect steps), "ray R:
 * bvh.node 5", "camera.ray", ... with their occurrence number. Rows follow A's order; B's
 * unmatched units go just before B's next matched one. Works in the page (RS.compare) and
 * in Node (module.exports). */
(function (RS) {
  'use strict';

  /* The C side reads ids with (int) of a number within ±1e9. */
  function intOf(step, key) {
    var v = step[key];
    if (typeof v !== 'number' || !(v >= -1e9 && v <= 1e9)) return null;
    return Math.trunc(v);
  }

  function isPrimitiveTest(kind, step) {
    return 'object' in step && 'hit' in step && kind.indexOf('bounds.') !== 0;
  }

  function accelId(step) {
    var keys = ['node', 'index', 'object'];
    for (var k = 0; k < keys.length; k++) {
      var id = intOf(step, keys[k]);
      if (id !== null) return id;
    }
    return -1;
  }

  /* A message in the page's language (i18n.js, format.js's page language); English in
   * Node, where the viewer's tables are not loaded. */
  function say(key, en) {
    return RS.i18n && RS.format ? RS.i18n.t(key, RS.format.lang()) : en;
  }

  /* One side: the document, or the run `run` of an `--accel all` document. Throws an Error
   * whose message says what is wrong, and what to do. */
  function side(doc, run) {
    if (!doc || typeof doc !== 'object' || doc.format !== 'raystep-trace' || !Array.isArray(doc.steps))
      throw new Error(say('app.notrace', 'not a raystep trace') + ': ' +
        say('app.notrace.hint', 'make one with `raystep trace SCENE.json --pixel I,J -o trace.json`'));
    var steps = doc.steps, n = steps.length;
    if (run === undefined || run === null) {
      if (Array.isArray(doc.runs)) throw new Error(say('app.notrace.all', 'a trace of every accelerator: name one of its runs'));
      return {doc: doc, steps: steps, begin: 0, end: n, accel: doc.accel, hit: hitOf(doc.hit)};
    }
    var runs = Array.isArray(doc.runs) ? doc.runs : [];
    for (var k = 0; k < runs.length; k++) {
      if (runs[k].accel !== run) continue;
      var first = runs[k].step;
      var next = k + 1 < runs.length ? runs[k + 1].step : n;
      var last = typeof next === 'number' && next > first && next <= n ? next : n;
      return {doc: doc, steps: steps, begin: first, end: last, accel: run, hit: hitOf(steps[first])};
    }
    throw new Error(say('app.notrace.run', 'no run #{run} in this trace').replace('{run}', String(run)));
  }

  function hitOf(from) {
    if (!from || typeof from !== 'object' || typeof from.t !== 'number') return null;
    var object = intOf(from, 'object'), prim = intOf(from, 'prim');
    if (object === null || prim === null) return null;
    return {object: object, prim: prim, t: from.t};
  }

  function units(s) {
    var out = [], seen = Object.create(null), ray = -1;
    for (var k = s.begin; k < s.end; k++) {
      var step = s.steps[k];
      var kind = typeof step.kind === 'string' ? step.kind : '?';
      var closest = -1, base, prim;
      if (kind === 'scene.intersect') {
        ray++;
        base = 'ray ' + ray + ': ' + (typeof step.purpose === 'string' ? step.purpose : '?');
      } else if (isPrimitiveTest(kind, step)) {
        var next = k + 1 < s.end ? s.steps[k + 1] : null;
        if (next && next.kind === 'scene.closest' && (prim = intOf(next, 'prim')) !== null) {
          closest = k + 1;
          base = 'ray ' + ray + ': test of prim ' + prim;
        } else {
          var object = intOf(step, 'object');
          base = 'ray ' + ray + ': test of object ' + (object === null ? -1 : object);
        }
      } else if (kind === 'scene.closest' && (prim = intOf(step, 'prim')) !== null) {
        base = 'ray ' + ray + ': closest of prim ' + prim;
      } else if (kind === 'camera.ray' || kind === 'shade' || kind === 'pixel' || kind === 'accel.run') {
        base = kind;
      } else {
        base = 'ray ' + ray + ': ' + kind + ' ' + accelId(step);
      }
      seen[base] = base in seen ? seen[base] + 1 : 0;
      out.push({step: k, closest: closest, key: base + ' #' + seen[base], match: -1});
      if (closest >= 0) k++;
    }
    return out;
  }

  /* Equal JSON values, numbers exactly. */
  function same(x, y) {
    if (x === y) return true;
    if (x === null || y === null || typeof x !== 'object' || typeof y !== 'object') return false;
    if (Array.isArray(x) !== Array.isArray(y)) return false;
    if (Array.isArray(x)) {
      if (x.length !== y.length) return false;
      for (var i = 0; i < x.length; i++) if (!same(x[i], y[i])) return false;
      return true;
    }
    var kx = Object.keys(x), ky = Object.keys(y);
    if (kx.length !== ky.length) return false;
    for (var k = 0; k < kx.length; k++) if (!(kx[k] in y) || !same(x[kx[k]], y[kx[k]])) return false;
    return true;
  }

  /* The fields of two steps that differ (ids and parents aside): in both with other values,
   * only in a, only in b; each list in the steps' own field order. */
  function differences(a, b) {
    var d = {differs: [], onlyA: [], onlyB: []};
    Object.keys(a).forEach(function (f) {
      if (f === 'id' || f === 'parent') return;
      if (!(f in b)) d.onlyA.push(f);
      else if (!same(a[f], b[f])) d.differs.push(f);
    });
    Object.keys(b).forEach(function (f) {
      if (f !== 'id' && f !== 'parent' && !(f in a)) d.onlyB.push(f);
    });
    return d;
  }

  function count(d) { return d.differs.length + d.onlyA.length + d.onlyB.length; }

  function align(a, b) {
    var ua = units(a), ub = units(b), where = Object.create(null);
    ub.forEach(function (u, j) { where[u.key] = j; });
    ua.forEach(function (u, i) {
      var j = where[u.key];
      if (j !== undefined && ub[j].match < 0) { u.match = j; ub[j].match = i; }
    });
    var result = {rows: [], matched: 0, onlyA: 0, onlyB: 0, differing: 0};
    function push(x, y) {
      var row = {a: x ? x.step : -1, b: y ? y.step : -1,
                 aClosest: x ? x.closest : -1, bClosest: y ? y.closest : -1, same: false};
      if (x && y) {
        row.same = count(differences(a.steps[row.a], b.steps[row.b])) === 0 &&
          (row.aClosest < 0) === (row.bClosest < 0) &&
          (row.aClosest < 0 || count(differences(a.steps[row.aClosest], b.steps[row.bClosest])) === 0);
        result.matched++;
        if (!row.same) result.differing++;
      } else if (x) {
        result.onlyA++;
      } else {
        result.onlyB++;
      }
      result.rows.push(row);
    }
    var scan = 0;
    ua.forEach(function (u) {
      var j = u.match;
      for (; j >= 0 && scan < j; scan++) if (ub[scan].match < 0) push(null, ub[scan]);
      if (j >= 0 && scan === j) scan++;
      push(u, j >= 0 ? ub[j] : null);
    });
    for (; scan < ub.length; scan++) if (ub[scan].match < 0) push(null, ub[scan]);
    var ha = a.hit, hb = b.hit;
    result.sameHit = (ha === null) === (hb === null) &&
      (ha === null || (ha.object === hb.object && ha.prim === hb.prim && ha.t === hb.t));
    return result;
  }

  /* Beside diagrams/compare.js's RS.compare (runsOf, problems, runsTable), loaded before. */
  var C = RS.compare || (RS.compare = {});
  C.side = side; C.align = align; C.differences = differences;
})(typeof window !== 'undefined' ? (window.RS = window.RS || {}) : module.exports);
