/* mesh_cache.test.js: a mesh's paths are kept per view (viewer/diagrams/triangle.js), so
 * a long trace does not rebuild them at every step; a kept path must never be one of
 * another view. Each drawing below, made with the memo warm (after other views and
 * steps of the same trace), is compared with one drawn cold (a copy of the trace, whose
 * steps array the memo has never seen). No browser: the viewer's scripts in Node. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const H = require('./helpers.js');
const {loadViewer} = require('../../viewer/figure-load.js');

const RS = loadViewer({layout: true});
const meshTraces = H.allTraces().filter((t) => (t.trace.objects || []).some((o) => o && o.type === 'mesh'));

/* cache: the player's view cache (one per trace, kept across steps, as player-diagram.js
 * keeps it), so the frames are the same objects from step to step, as in the viewer. */
function meshText(trace, ix, index, opts, id, cache) {
  const v = RS.figure.view(trace, ix, index, Object.assign({width: 820, height: 560, lang: 'pt', cache}, opts));
  return RS.svg.toText(RS.shapes.mesh(trace.objects.find((o) => o.id === id), v, 'rs-focus'));
}

test('a mesh drawn with its paths kept equals the mesh drawn afresh, across views, zooms, pans and steps', () => {
  assert.ok(meshTraces.length >= 2, 'lesson traces with a mesh: ' + meshTraces.length);
  let compared = 0, distinct = new Set();
  for (const t of meshTraces) {
    const ix = RS.player.buildIndex(t.trace), mesh = t.trace.objects.find((o) => o && o.type === 'mesh');
    const steps = [], cache = {};
    for (let i = 0; i < ix.n && steps.length < 6; i += Math.max(1, Math.floor(ix.n / 6))) steps.push(i);
    const views = [{mode: 'ray'}, {mode: 'top'}, {mode: 'ray', zoom: 2}, {mode: 'ray', zoom: 2, pan: [40, -25]}, {mode: 'ray'}];
    for (const i of steps) {
      for (const o of views) {
        const warm = meshText(t.trace, ix, i, o, mesh.id, cache);
        const copy = JSON.parse(JSON.stringify(t.trace));
        const cold = meshText(copy, RS.player.buildIndex(copy), i, o, mesh.id, {});
        assert.equal(warm, cold, t.file + ' step ' + i + ' ' + JSON.stringify(o));
        distinct.add(warm);
        compared++;
      }
    }
  }
  /* The views differ, so their drawings must: a cache that handed one view's paths to
   * all would make them equal. */
  assert.ok(distinct.size >= meshTraces.length * 4, distinct.size + ' distinct drawings of ' + compared);
});
