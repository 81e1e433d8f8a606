/* player-traceindex.js: the index of a trace's steps (parents, children, depths, the
 * candidates of each scene.intersect loop), which the tree, the timeline and the
 * diagrams read. A trace's steps come parents first, so the index is built in order
 * and can stop anywhere: a big trace (100,000 steps) is indexed a slice at a time
 * (ix.more, ix.ensure), and its first step is shown before the rest is indexed.
 * Lesson: all (the steps nest as the lecture's calls do). */
(function (RS) {
  'use strict';

  /* Indexes the first `first` steps now (all of them when first is undefined); the
   * rest on demand: ix.more(count) indexes count more, ix.ensure(k) through step k.
   * ix.done steps are indexed; ix.complete once all are. Until then the lists are
   * those of the steps indexed so far (the tree, the loops' candidates).
   * A trace still arriving (a standalone page in parts, app.js): `total` is the number
   * of steps it will have; ix.n is that number from the start, ix.loaded the steps
   * present (trace.steps grows by ix.append(list)), and nothing past them is indexed. */
  function buildIndex(trace, first, total) {
    var steps = Array.isArray(trace.steps) ? trace.steps : [];
    var n = Math.max(steps.length, total > 0 ? Math.floor(total) : 0);
    var sequential = true, posOf = null;
    /* Ids equal to positions (every trace raystep writes) need no map. */
    function check(from) {
      for (var i = from; i < steps.length; i++) {
        if (sequential && steps[i] && steps[i].id === i) continue;
        if (sequential) {
          sequential = false;
          posOf = new Map();
          for (var j = 0; j < i; j++) posOf.set(j, j);
        }
        if (steps[i] && steps[i].id !== undefined) posOf.set(steps[i].id, i);
      }
    }
    check(0);
    function pos(id) {
      if (sequential) return (typeof id === 'number' && id >= 0 && id < ix.loaded) ? id : -1;
      var p = posOf.get(id);
      return p === undefined ? -1 : p;
    }
    var parent = new Int32Array(n), depth = new Uint16Array(n), loop = new Int32Array(n);
    var children = new Array(n), roots = [];
    var closest = new Map();
    var ix = {
      steps: steps, n: n, parent: parent, depth: depth, children: children, roots: roots, loop: loop,
      done: 0, complete: n === 0, loaded: steps.length,
      pos: function (id) { return pos(id); },
      byId: function (id) { var q = pos(id); return q < 0 ? null : steps[q]; },
      closestOf: function (id) { return closest.get(id) || []; },
      more: function (count) { advance(ix.done + Math.max(1, count | 0)); return ix.complete; },
      ensure: function (k) { advance(k + 1); return ix.complete; },
      /* More steps of a trace still arriving, in order; false (and nothing added) when
       * they would pass the total announced. */
      append: function (list) {
        if (ix.loaded + list.length > n) return false;
        var from = steps.length;
        for (var i = 0; i < list.length; i++) steps.push(list[i]);
        ix.loaded = steps.length;
        check(from);
        return true;
      },
      /* The trace ends where it is (its parts stopped arriving): n shrinks to the steps
       * present. */
      truncate: function () {
        n = ix.n = ix.loaded;
        ix.complete = ix.done >= n;
      }
    };
    /* Indexes the steps from ix.done up to (not including) position `upTo`. */
    function advance(upTo) {
      var end = Math.min(n, ix.loaded, upTo);
      for (var k = ix.done; k < end; k++) {
        var s = steps[k] || {};
        var p = s.parent === null || s.parent === undefined ? -1 : pos(s.parent);
        if (p >= k) p = -1;   /* a parent must come first; anything else is a root */
        parent[k] = p;
        if (p < 0) { roots.push(k); depth[k] = 0; }
        else {
          depth[k] = Math.min(65535, depth[p] + 1);
          (children[p] || (children[p] = [])).push(k);
        }
        /* The loop a step belongs to: its nearest scene.intersect ancestor (an
         * accelerator nests the candidates inside its own steps: bounds.visit, bvh.node). */
        loop[k] = p < 0 ? -1 : (steps[p] && steps[p].kind === 'scene.intersect' ? p : loop[p]);
        if (s.kind === 'scene.closest' && loop[k] >= 0) {
          var key = steps[loop[k]].id;
          var list = closest.get(key);
          if (!list) closest.set(key, list = []);
          list.push(k);
        }
      }
      if (end > ix.done) ix.done = end;
      ix.complete = ix.done >= n;
    }
    advance(first === undefined ? n : Math.max(0, first | 0));
    return ix;
  }

  RS.player.buildIndex = buildIndex;
})(window.RS = window.RS || {});
