/* diagrams/octree.js: the octree, leaf to neighbouring leaf.
 *   octree.cell  the leaves walked so far, coloured by depth and numbered in order, the
 *                current leaf bold with its interval [t_entry, t_exit], its exit face and
 *                the exit point, how the leaf was found (from the entry point, or as the
 *                neighbour across the previous leaf's face: the lattice point just past
 *                it, the common ancestor, the levels up and down), the primitives tested
 *                or skipped by the mailbox, min_t and the decision. From the trace alone:
 *                the octree.cell steps up to this one under the same scene.intersect. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw, I = RS.i18n;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.octree.cell': {pt: 'Octree: uma folha', en: 'Octree: one leaf'},
    'explain.octree.cell': {pt: 'Células adaptativas: o raio atravessa a folha em [t_{entry}, t_{exit}] e sai pela face do primeiro cruzamento; a folha vizinha é encontrada subindo até o ancestral comum e descendo pelo ponto da rede logo depois da face.', en: 'Adaptive cells: the ray crosses the leaf over [t_{entry}, t_{exit}] and leaves through the face it crosses first; the neighbouring leaf is found by climbing to the common ancestor and descending by the lattice point just past that face.'},
    'view.octree.walk': {pt: 'Folhas percorridas, por ordem', en: 'Leaves walked, in order'},
    'view.octree.miss': {pt: 'o raio falha a célula da raiz: só os planos são testados', en: 'the ray misses the root cell: only the planes are tested'},
    'word.exit': {pt: 'saída', en: 'exit'},
    'word.exitface': {pt: 'face de saída', en: 'exit face'},
    'word.found': {pt: 'encontrada', en: 'found'},
    'word.found.neighbour': {pt: 'vizinha pela face', en: 'neighbour via face'},
    'word.found.entry': {pt: 'pelo ponto de entrada', en: 'from the entry point'},
    'word.ancestor': {pt: 'ancestral', en: 'ancestor'},
    'word.up': {pt: 'sobe', en: 'up'},
    'word.down': {pt: 'desce', en: 'down'},
    'word.octree.miss': {pt: 'O raio falha a célula da raiz: nenhuma folha é percorrida', en: 'The ray misses the root cell: no leaf is walked'},
    'word.octree.leave.why': {pt: 'Não há folha para além desta face: o raio sai do octree', en: 'No leaf lies beyond this face: the ray leaves the octree'},
    'word.octree.next.why': {pt: 'continuar na folha vizinha pela face', en: 'go on to the neighbouring leaf through face'}
  });

  var MAX_BOXES = 400, AXES = ['x', 'y', 'z'];

  var tr = D.tr;
  function arr(v) { return Array.isArray(v) ? v : []; }

  function maxDepth(view, step, list) {
    var info = D.accelInfo(view, step);
    var m = typeof info.depth === 'number' ? info.depth : 0;
    list.forEach(function (s) { if (typeof s.depth === 'number' && s.depth > m) m = s.depth; });
    return m;
  }

  /* The face named "+x" .. "-z" of the box lo..hi: {axis, quad: 4 corners} or null. */
  function face(name, lo, hi) {
    var m = /^([+-])([xyz])$/.exec(String(name || ''));
    if (!m || !G.finite(lo) || !G.finite(hi)) return null;
    var a = AXES.indexOf(m[2]), u = (a + 1) % 3, w = (a + 2) % 3, c = m[1] === '+' ? hi[a] : lo[a];
    function P(pu, pw) { var p = [0, 0, 0]; p[a] = c; p[u] = pu; p[w] = pw; return p; }
    return {axis: a, quad: [P(lo[u], lo[w]), P(hi[u], lo[w]), P(hi[u], hi[w]), P(lo[u], hi[w])]};
  }
  /* The face as drawn: its section with the drawing plane, else its projection. */
  function faceShape(view, f, cls) {
    if (!f) return null;
    if (view.mode !== 'top') {
      var segs = G.polygonSection(view.frame, f.quad);
      if (segs.length) {
        var d = '';
        segs.forEach(function (sg) { var a = view.s2(sg[0]), b = view.s2(sg[1]); d += 'M' + S.f(a[0]) + ' ' + S.f(a[1]) + 'L' + S.f(b[0]) + ' ' + S.f(b[1]); });
        return S.path(d, cls);
      }
    }
    return S.poly(G.hull2(f.quad.map(function (Q) { return view.pt(Q); })), true, cls + ' rs-projected');
  }

  /* The leaves walked so far, by depth; the current one bold and last. */
  function leaves(view, list, step, md, numbers) {
    var g = S.g('rs-oct-leaves');
    var from = Math.max(0, list.length - MAX_BOXES);
    for (var i = from; i < list.length; i++) {
      var s = list[i];
      if (s.hit === false) continue;
      var b = D.boxPoints(view, G.vec(s.min), G.vec(s.max));
      if (!b || b.pts.length < 3) continue;
      var now = s === step;
      var bg = S.g('rs-bvh-box rs-oct-leaf ' + D.depthClass(s.depth, md) + (now ? ' rs-bvh-now rs-oct-now' : '') + (arr(s.prims).length ? ' rs-oct-full' : '') + (b.projected ? ' rs-projected' : ''),
        null, {'data-node': String(s.node), 'data-depth': String(s.depth), 'data-order': String(i + 1)});
      bg.appendChild(S.poly(b.pts, true, 'rs-bvh-outline'));
      if (numbers) {
        var xs = b.pts.map(function (p) { return p[0]; }), ys = b.pts.map(function (p) { return p[1]; });
        if (Math.max.apply(null, xs) - Math.min.apply(null, xs) > 18 && Math.max.apply(null, ys) - Math.min.apply(null, ys) > 14) {
          var tl = D.topLeft(b.pts);
          bg.appendChild(S.text([tl[0] + 4, tl[1] + 13], String(i + 1), 'rs-bvh-order'));
        }
      }
      g.appendChild(bg);
    }
    return g;
  }

  /* The lattice point that found this leaf, as a world point (for drawing only). */
  function latticePoint(view, step) {
    var f = step.found, info = D.accelInfo(view, step);
    var lo = G.vec(info.min), hi = G.vec(info.max), K = f && Array.isArray(f.lattice) ? f.lattice.map(G.num) : null, n = f && G.num(f.lattice_size);
    if (!G.finite(lo) || !G.finite(hi) || !K || K.length !== 3 || !(n > 0)) return null;
    return [0, 1, 2].map(function (a) { return lo[a] + ((hi[a] - lo[a]) * ((K[a] + 0.5) / n)); });
  }

  function drawCurrent(view, g, step, r, labels) {
    var lo = G.vec(step.min), hi = G.vec(step.max);
    var te = G.num(step.t_entry), tx = G.num(step.t_exit);
    var fc = face(step.exit_face, lo, hi);
    if (fc) { var fs = faceShape(view, fc, 'rs-oct-exit'); if (fs) { fs.setAttribute('data-face', String(step.exit_face)); g.appendChild(fs); } }
    if (!r) return;
    if (isFinite(te) && isFinite(tx)) {
      g.appendChild(D.intervalBar(view, r.P0, r.V, Math.max(0, te), tx, 0, 'rs-interval-now'));
      if (labels) {
        var sb = D.barSide(view, r.V);
        g.appendChild(D.tMark(view, r.P0, r.V, te, ['t', {sub: 'entry'}], 'rs-bvt rs-bvt-now', sb, 14));
        g.appendChild(D.tMark(view, r.P0, r.V, tx, ['t', {sub: 'exit'}], 'rs-bvt rs-bvt-now', sb, 14 + (Math.abs(tx - te) * view.len(1) < 40 ? 14 : 0)));
      }
      if (fc) g.appendChild(D.point(view, G.rayAt(r.P0, r.V, tx), labels ? tr(view, 'word.exit') + ' ' + step.exit_face : '', 'rs-oct-exit-point', 8, -10, 4));
    }
    var L = step.found && step.found.from === 'neighbour' ? latticePoint(view, step) : null;
    if (L && labels) {
      var q = view.pt(L);
      g.appendChild(S.g('rs-oct-lattice', [S.path('M' + S.f(q[0]) + ' ' + S.f(q[1] - 5) + 'l5 5l-5 5l-5 -5z', 'rs-oct-lattice-mark'),
        S.text([q[0] - 8, q[1] + 18], 'K', 'rs-label rs-label-small', {'text-anchor': 'end'})]));
    }
  }

  function rayOf(step, view) {
    var r = D.loopRay(step, view);
    return r && G.finite(r.P0) && G.finite(r.V) ? r : null;
  }

  RS.diagrams['octree.cell'] = function (step, view) {
    var g = S.g('rs-step rs-step-octree');
    var list = D.walkOf(step, view.ix, ['octree.cell']);
    var md = maxDepth(view, step, list);
    var r = rayOf(step, view);
    var info = D.accelInfo(view, step);
    var rb = D.boxPoints(view, G.vec(info.min), G.vec(info.max));
    if (rb && rb.pts.length >= 3) g.appendChild(S.poly(rb.pts, true, 'rs-oct-root' + (rb.projected ? ' rs-projected' : '')));
    if (step.hit === false) {
      var mb = D.boxPoints(view, G.vec(step.min), G.vec(step.max));
      if (mb && mb.pts.length >= 3) g.appendChild(S.poly(mb.pts, true, 'rs-oct-root rs-oct-missed'));
      if (r) g.appendChild(D.ray(view, r.P0, r.V, {cls: 'rs-ray-active', ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      g.appendChild(D.caption(view, tr(view, 'view.octree.miss'), 2));
      return g;
    }
    g.appendChild(leaves(view, list, step, md, true));
    var cb = D.boxPoints(view, G.vec(step.min), G.vec(step.max));
    var xs = cb ? cb.pts.map(function (p) { return p[0]; }) : [], ys = cb ? cb.pts.map(function (p) { return p[1]; }) : [];
    var small = !cb || cb.pts.length < 3 || Math.max(Math.max.apply(null, xs) - Math.min.apply(null, xs), Math.max.apply(null, ys) - Math.min.apply(null, ys)) < 120;
    if (r) {
      g.appendChild(D.ray(view, r.P0, r.V, {cls: r.parent && r.parent.purpose === 'shadow' ? 'rs-ray-shadow' : 'rs-ray-active', ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      if (!view.inPlane(r.P0, r.V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
    }
    drawCurrent(view, g, step, r, !small);
    var minT = G.num(step.min_t);
    if (r && isFinite(minT)) g.appendChild(D.flag(view, r.P0, r.V, minT, ['min_t = ' + F.num(minT)], 'rs-flag-now'));
    g.appendChild(card(view, step, list, md));
    g.appendChild(D.depthRamp(view, md));
    if (small && cb && cb.pts.length >= 3) {
      var b = D.box2(view, G.vec(step.min), G.vec(step.max)), sz = Math.max(b.a1 - b.a0, b.b1 - b.b0);
      var cu = D.closeUp(view, D.grow2(b, sz * 0.6, sz * 0.6), 280, 230, tr(view, 'view.closeup'), 0);
      cu.body.appendChild(leaves(cu.v2, list, step, md, false));
      if (r) cu.body.appendChild(D.ray(cu.v2, r.P0, r.V, {cls: 'rs-ray-active'}));
      drawCurrent(cu.v2, cu.body, step, r, true);
      g.appendChild(cu.g);
    }
    return g;
  };

  /* The leaves so far, how this one was found, its mailbox, min_t and the decision. */
  function card(view, step, list, md) {
    var maxRows = 6, first = Math.max(0, list.length - maxRows), W = 300;
    var rows = [];
    for (var i = first; i < list.length; i++) {
      var s = list[i];
      rows.push({cells: [String(i + 1), String(s.node), 'd' + (s.depth === undefined ? '?' : s.depth),
        F.interval(s.t_entry, s.t_exit, 3), s.exit_face ? String(s.exit_face) : I.value('decision', s.decision || '', view.lang)],
        cls: (s === step ? 'rs-row-now ' : '') + D.depthClass(s.depth, md)});
    }
    var f = step.found && typeof step.found === 'object' ? step.found : null;
    var h = 46 + (rows.length + (first > 0 ? 1 : 0)) * 16 + (f ? 60 : 0) + 62 + 22;
    var box = D.inset(view, W, h, tr(view, 'view.octree.walk'));
    box.g.setAttribute('class', 'rs-inset rs-oct-card');
    box.g.appendChild(S.text([12, 38], '#', 'rs-caption'));
    box.g.appendChild(S.text([78, 38], tr(view, 'word.node'), 'rs-caption', {'text-anchor': 'end'}));
    box.g.appendChild(S.rich([118, 38], ['[t', {sub: 'entry'}, ', t', {sub: 'exit'}, ']'], 'rs-caption'));
    box.g.appendChild(S.text([288, 38], tr(view, 'word.exit'), 'rs-caption', {'text-anchor': 'end'}));
    var y = 54;
    if (first > 0) { box.g.appendChild(S.text([12, y], '… ' + first + ' ' + tr(view, 'word.earlier'), 'rs-caption')); y += 16; }
    y = D.table(box.g, 12, y, W - 24, [{x: 0}, {x: 66, anchor: 'end', cls: 'rs-tcell-node'}, {x: 72, cls: 'rs-tcell-depth'}, {x: 106}, {x: 276, anchor: 'end'}], rows, 16);
    if (f) {
      var how = f.from === 'neighbour' ? tr(view, 'word.found.neighbour') + ' ' + (f.via_face || '') : tr(view, 'word.found.entry');
      D.cardLine(box.g, 12, y + 6, [tr(view, 'word.found') + ': ', [how, 'rs-card-min rs-oct-found']]);
      D.cardLine(box.g, 12, y + 24, ['K = ', [D.ijk(f.lattice), 'rs-card-val'], ' / ' + (f.lattice_size === undefined ? '?' : f.lattice_size)]);
      D.cardLine(box.g, 12, y + 42, [tr(view, 'word.ancestor') + ' ', [String(f.ancestor), 'rs-card-val'], ' (d' + f.ancestor_depth + '):  ',
        [tr(view, 'word.up') + ' ' + f.up, 'rs-card-val'], ',  ', [tr(view, 'word.down') + ' ' + f.down, 'rs-card-val']]);
      y += 60;
    }
    y = D.chips(box.g, 12, y + 4, W - 24, arr(step.tested), 'rs-chip-tested', step.closest, tr(view, 'word.tested'));
    y = D.chips(box.g, 12, y, W - 24, arr(step.skipped), 'rs-chip-skipped', null, tr(view, 'word.skipped.mailbox'));
    var dec = D.cardLine(box.g, 12, y + 8, ['min_t = ', [F.num(step.min_t), 'rs-card-min'], '  ·  ', [D.decisionText(view, step), 'rs-card-decision rs-decision-' + String(step.decision)]]);
    dec.setAttribute('data-decision', String(step.decision));
    return box.g;
  }

  RS.formulas['octree.cell'] = function (step, ctx) {
    var f = F.formula, out = [];
    if (step.hit === false) { out.push({node: f(ctx.t('word.octree.miss'), step), tone: 'miss'}); return out; }
    out.push(f(ctx.t('word.leaf') + ' {node}, ' + ctx.t('word.depth') + ' {depth}, ' + ctx.t('word.cell') + ' {cell}:  ' + ctx.t('word.box') + ' {min} .. {max}', step));
    out.push({node: f('[t_{entry}, t_{exit}] = [{t_entry}, {t_exit}],  ' + ctx.t('word.exitface') + ' ' + D.lit(step.exit_face), step), tone: 'cur'});
    var fd = step.found && typeof step.found === 'object' ? step.found : null;
    if (fd) {
      var v = {K: fd.lattice, n: fd.lattice_size, anc: fd.ancestor, ad: fd.ancestor_depth, up: fd.up, down: fd.down};
      if (fd.from === 'neighbour') out.push(f(ctx.t('word.found.neighbour') + ' ' + D.lit(fd.via_face) + ':  K = {K} / {n};  ' + ctx.t('word.ancestor') + ' {anc} (' + ctx.t('word.depth') + ' {ad}):  ' + ctx.t('word.up') + ' {up}, ' + ctx.t('word.down') + ' {down}', v));
      else out.push(f(ctx.t('word.found.entry') + ':  K = {K} / {n};  ' + ctx.t('word.down') + ' {down}', v));
    }
    out.push(f(ctx.t('word.prims') + ' ' + D.list(step.prims) + ':  ' + ctx.t('word.tested') + ' ' + D.list(step.tested) + ',  ' + ctx.t('word.skipped.mailbox') + ' ' + D.list(step.skipped), step));
    out.push(f('min\\_t = {min_t}  (' + ctx.t('word.closestprim') + ' ' + D.lit(step.closest) + ')', step));
    if (step.decision === 'stop') out.push({node: f('t_{exit} = {t_exit} ≥ min\\_t = {min_t}  →  ' + ctx.t('word.walk.stop.why'), step), tone: 'hit'});
    else if (step.decision === 'leave') out.push({node: f(ctx.t('word.octree.leave.why'), step), tone: 'miss'});
    else if (step.decision === 'next') out.push({node: f('t_{exit} = {t_exit} < min\\_t = {min_t}  →  ' + ctx.t('word.octree.next.why') + ' ' + (step.exit_face || ''), step), tone: 'ok'});
    return out;
  };
})(window.RS = window.RS || {});
