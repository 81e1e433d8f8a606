/* diagrams/bvh.js: the bounding volume hierarchy, node by node.
 *   bvh.node  the boxes of the nodes reached so far by this ray, coloured by depth and
 *             numbered in visit order (pruned ones greyed and dashed), the current node
 *             bold with its interval [t_entry, t_exit] on the ray, its children in visit
 *             order as bars beside the ray, and min_t. Drawn from the trace alone: the
 *             bvh.node steps up to this one under the same scene.intersect. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.bvh.rootmiss': {pt: 'o raio falha a caixa da raiz: nada na árvore pode ser atingido', en: 'the ray misses the root’s box: nothing in the tree can be hit'},
    'view.bvh.visits': {pt: 'Nós visitados, por ordem', en: 'Nodes reached, in order'},
    'view.bvh.children': {pt: 'Filhos, o mais próximo primeiro', en: 'Children, nearer first'},
    'word.inner': {pt: 'interno', en: 'inner'},
    'word.nearer': {pt: 'mais próximo', en: 'nearer'},
    'word.bvh.rootmiss': {pt: 'O raio falha a caixa da raiz: nenhuma primitiva da árvore é testada', en: 'The ray misses the root’s box: no primitive of the tree is tested'},
    'word.prune.why': {pt: 'podado: o raio entra na caixa depois do melhor t encontrado, nada lá dentro pode estar mais perto', en: 'pruned: the ray enters the box beyond the best t found, nothing inside can be closer'},
    'word.visit': {pt: 'visitar', en: 'visit'},
    'word.children.order': {pt: 'filhos por ordem de visita (o mais próximo primeiro)', en: 'children in visit order (nearer first)'},
    'kind.bvh.node': {pt: 'Nó da BVH', en: 'BVH node'},
    'explain.bvh.node': {pt: 'Caixas dentro de caixas: o raio atravessa a caixa do nó em [t_{entry}, t_{exit}]; se entra depois de min\\_t o nó é podado; senão visita primeiro o filho mais próximo, e numa folha testa as primitivas.', en: 'Boxes inside boxes: the ray crosses the node’s box over [t_{entry}, t_{exit}]; if it enters beyond min\\_t the node is pruned; otherwise it visits the nearer child first, and a leaf tests its primitives.'}
  });

  var MAX_BOXES = 600;

  var tr = D.tr;

  /* The bvh.node steps of this ray up to this one, in visit order. */
  function visited(step, ix) {
    if (!ix) return [step];
    var pos = ix.pos(step.id), par = pos >= 0 ? ix.parent[pos] : -1;
    if (par < 0) return [step];
    var sib = ix.children[par] || [], out = [];
    for (var i = 0; i < sib.length && sib[i] <= pos; i++) {
      var s = ix.steps[sib[i]];
      if (s && s.kind === 'bvh.node') out.push(s);
    }
    return out;
  }

  function maxDepth(view, list) {
    var info = view.trace && view.trace.accel_info;
    var m = info && typeof info.depth === 'number' ? info.depth : 0;
    list.forEach(function (s) { if (typeof s.depth === 'number' && s.depth > m) m = s.depth; });
    return m;
  }
  var depthClass = D.depthClass, intervalBar = D.intervalBar, depthLegend = D.depthLegend;

  RS.diagrams['bvh.node'] = function (step, view) {
    var g = S.g('rs-step rs-step-bvh');
    var list = visited(step, view.ix);
    var md = maxDepth(view, list);
    var r = D.loopRay(step, view);
    /* Earlier nodes: deepest last, so small boxes stay on top; pruned ones grey. */
    var earlier = list.slice(0, -1);
    var from = Math.max(0, earlier.length - MAX_BOXES);
    var boxes = S.g('rs-bvh-boxes');
    var placed = [];   /* order labels already placed: a label that would touch one is left out */
    function free(p) {
      for (var q = 0; q < placed.length; q++) if (Math.abs(placed[q][0] - p[0]) < 16 && Math.abs(placed[q][1] - p[1]) < 13) return false;
      placed.push(p);
      return true;
    }
    for (var i = from; i < earlier.length; i++) {
      var s = earlier[i], lo = G.vec(s.min), hi = G.vec(s.max);
      var b = D.boxPoints(view, lo, hi);
      if (!b || b.pts.length < 2) continue;
      var cls = 'rs-bvh-box ' + (s.pruned ? 'rs-bvh-pruned' : depthClass(s.depth, md)) + (b.projected ? ' rs-projected' : '');
      var bg = S.g(cls, null, {'data-node': String(s.node), 'data-pruned': String(!!s.pruned), 'data-order': String(i + 1)});
      bg.appendChild(S.poly(b.pts, true, 'rs-bvh-outline'));
      var xs = b.pts.map(function (p) { return p[0]; });
      var tl = D.topLeft(b.pts);
      if (Math.max.apply(null, xs) - Math.min.apply(null, xs) > 26 && free(tl)) {
        bg.appendChild(S.text([tl[0] + 4, tl[1] + 13], String(i + 1), 'rs-bvh-order'));
      }
      boxes.appendChild(bg);
    }
    g.appendChild(boxes);
    var lo0 = G.vec(step.min), hi0 = G.vec(step.max);
    var cb = D.boxPoints(view, lo0, hi0);
    if (cb && cb.pts.length >= 2) {
      var cg = S.g('rs-bvh-box rs-bvh-now ' + (step.pruned ? 'rs-bvh-pruned' : depthClass(step.depth, md)) + (cb.projected ? ' rs-projected' : ''),
        null, {'data-node': String(step.node), 'data-pruned': String(!!step.pruned), 'data-order': String(list.length)});
      cg.appendChild(S.poly(cb.pts, true, 'rs-bvh-outline'));
      var tl2 = D.topLeft(cb.pts), cx = cb.pts.map(function (p) { return p[0]; });
      if (Math.max.apply(null, cx) - Math.min.apply(null, cx) > 90) {
        cg.appendChild(S.text([tl2[0] + 4, tl2[1] - 6], tr(view, 'word.node') + ' ' + step.node + (step.pruned ? ' · ' + tr(view, 'word.pruned') : ''), 'rs-label rs-bvh-name'));
      }
      g.appendChild(cg);
    }
    if (!r) return g;
    g.appendChild(D.ray(view, r.P0, r.V, {cls: r.parent && r.parent.purpose === 'shadow' ? 'rs-ray-shadow' : 'rs-ray-active', ticks: true,
      tmax: isFinite(r.tmax) ? r.tmax : undefined}));
    if (!view.inPlane(r.P0, r.V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
    var te = G.num(step.t_entry), tx = G.num(step.t_exit), minT = G.num(step.min_t);
    /* A node small on screen gets a close-up; its labels go there. */
    var small = false;
    if (cb && step.hit !== false) {
      var cx2 = cb.pts.map(function (p) { return p[0]; }), cy2 = cb.pts.map(function (p) { return p[1]; });
      small = Math.max(Math.max.apply(null, cx2) - Math.min.apply(null, cx2), Math.max.apply(null, cy2) - Math.min.apply(null, cy2)) < 110;
    }
    if (step.hit === false) {
      g.appendChild(D.caption(view, tr(view, 'view.bvh.rootmiss'), 2));
    } else {
      g.appendChild(intervalBar(view, r.P0, r.V, te, tx, 0, 'rs-interval-now' + (step.pruned ? ' rs-interval-pruned' : '')));
      g.appendChild(D.tMark(view, r.P0, r.V, te, small ? '' : ['t', {sub: 'entry'}], 'rs-bvt rs-bvt-now', -1, 9));
      g.appendChild(D.tMark(view, r.P0, r.V, tx, small ? '' : ['t', {sub: 'exit'}], 'rs-bvt rs-bvt-now', view.len(Math.abs(tx - te) * G.len(view.dir2(r.V))) < 44 ? 1 : -1, 9));
      var kids = Array.isArray(step.children) ? step.children : [];
      if (!small) kids.forEach(function (c, k) {
        if (c.hit) g.appendChild(intervalBar(view, r.P0, r.V, G.num(c.t_entry), G.num(c.t_exit), k + 1.6, 'rs-interval-child',
          (k + 1) + '. ' + tr(view, 'word.node') + ' ' + c.node));
      });
    }
    if (isFinite(minT)) g.appendChild(D.flag(view, r.P0, r.V, minT, ['min_t = ' + F.num(minT)], 'rs-flag-now'));
    else if (step.min_t !== undefined) {
      var end = view.rayRange(r.P0, r.V, 0, Infinity, 0);
      if (end) g.appendChild(D.flag(view, r.P0, r.V, end[0] + (end[1] - end[0]) * 0.86, ['min_t = ∞'], 'rs-flag-now rs-flag-inf'));
    }
    g.appendChild(visitCard(view, step, list, md));
    g.appendChild(depthLegend(view, md));
    if (small) g.appendChild(closeUp(view, step, list, md, r));
    return g;
  };

  /* The current node close up, when it is small in the main view: the boxes reached so
   * far, the ray, the node's interval and the triangles tested in the leaves so far. */
  function closeUp(view, step, list, md, r) {
    var W = 260, Hh = 200;
    var box = D.inset(view, W, Hh, tr(view, 'view.closeup'), 0, 'br');
    var lo = G.vec(step.min), hi = G.vec(step.max);
    var pts = view.mode !== 'top' && G.boxSection(view.frame, lo, hi);
    if (!pts) pts = G.boxCorners(lo, hi).map(function (C) { return view.to2(C); });
    var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    pts.forEach(function (p) { b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]); });
    var v2 = new G.View(view.frame, {width: W, height: Hh, bounds: b, pad: 0.45, margin: [30, 8, 8, 8]});
    v2.trace = view.trace; v2.lang = view.lang; v2.ix = view.ix;
    var x0 = 1, y0 = 26, x1 = W - 1, y1 = Hh - 1;
    var g = S.g('rs-detail rs-bvh-closeup');
    var nowPos = list.length - 1;
    list.forEach(function (s, i) {
      var bp = D.boxPoints(v2, G.vec(s.min), G.vec(s.max));
      if (!bp || bp.pts.length < 3) return;
      var c = G.clipPolygon(bp.pts, x0, y0, x1, y1);
      if (c.length < 3) return;
      var cls = 'rs-bvh-box ' + (s.pruned ? 'rs-bvh-pruned' : depthClass(s.depth, md)) + (i === nowPos ? ' rs-bvh-now' : '') + (bp.projected ? ' rs-projected' : '');
      g.appendChild(S.g(cls, [S.poly(c, true, 'rs-bvh-outline')]));
    });
    /* The triangles tested so far in this ray's leaves (their steps nest in the leaf). */
    var ix = view.ix, d = '';
    if (ix) list.forEach(function (s) {
      var p = ix.pos(s.id), kids = p >= 0 ? ix.children[p] || [] : [];
      kids.forEach(function (k) {
        var t = ix.steps[k];
        if (!t || !Array.isArray(t.T) || t.T.length !== 3) return;
        var T = t.T.map(G.vec);
        if (!T.every(G.finite)) return;
        var sec = view.mode !== 'top' ? G.triangleSection(view.frame, T) : null;
        var segs = sec ? [[v2.s2(sec[0]), v2.s2(sec[1])]] : [[v2.pt(T[0]), v2.pt(T[1])], [v2.pt(T[1]), v2.pt(T[2])], [v2.pt(T[2]), v2.pt(T[0])]];
        segs.forEach(function (sg) {
          var cl = G.clipSegment(sg[0], sg[1], x0, y0, x1, y1);
          if (cl) d += 'M' + S.f(cl[0][0]) + ' ' + S.f(cl[0][1]) + 'L' + S.f(cl[1][0]) + ' ' + S.f(cl[1][1]);
        });
      });
    });
    if (d) g.appendChild(S.path(d, 'rs-closeup-prims'));
    var rr = v2.rayRange(r.P0, r.V, 0, isFinite(r.tmax) ? r.tmax : Infinity, 0);
    if (rr) {
      var seg = G.clipSegment(v2.pt(G.rayAt(r.P0, r.V, rr[0])), v2.pt(G.rayAt(r.P0, r.V, rr[1])), x0, y0, x1, y1);
      if (seg) g.appendChild(S.g('rs-ray rs-ray-active', [S.arrow(seg[0], seg[1], 'rs-ray-line', 8)]));
    }
    var te = G.num(step.t_entry), tx = G.num(step.t_exit), minT = G.num(step.min_t);
    g.appendChild(intervalBar(v2, r.P0, r.V, te, tx, 0, 'rs-interval-now' + (step.pruned ? ' rs-interval-pruned' : '')));
    [[te, 'entry', -1], [tx, 'exit', 1]].forEach(function (m) {
      var q = v2.pt(G.rayAt(r.P0, r.V, m[0]));
      if (q[0] > x0 && q[0] < x1 && q[1] > y0 && q[1] < y1) g.appendChild(D.tMark(v2, r.P0, r.V, m[0], ['t', {sub: m[1]}], 'rs-bvt rs-bvt-now', m[2], 8));
    });
    if (isFinite(minT)) {
      var qm = v2.pt(G.rayAt(r.P0, r.V, minT));
      if (qm[0] > x0 && qm[0] < x1 && qm[1] > y0 + 30 && qm[1] < y1) g.appendChild(D.flag(v2, r.P0, r.V, minT, ['min_t'], 'rs-flag-now'));
    }
    box.g.appendChild(g);
    return box.g;
  }

  /* The visit order so far, the current node's children, a depth legend. */
  function visitCard(view, step, list, md) {
    var maxRows = 7;
    var first = Math.max(0, list.length - maxRows);
    var rows = [];
    for (var i = first; i < list.length; i++) {
      var s = list[i];
      var status = s.hit === false ? tr(view, 'res.miss') : s.pruned ? tr(view, 'word.pruned') : s.leaf ? tr(view, 'word.leaf') + (Array.isArray(s.prims) ? ' (' + s.prims.length + ')' : '') : tr(view, 'word.inner');
      var iv = s.hit === false ? '—' : F.interval(s.t_entry, s.t_exit, 3);
      rows.push({cells: [String(i + 1), String(s.node), 'd' + (s.depth === undefined ? '?' : s.depth), iv, status],
                 cls: (s === step ? 'rs-row-now ' : '') + (s.pruned ? 'rs-row-off' : '') + ' ' + (s.pruned ? '' : depthClass(s.depth, md)), depth: s.depth});
    }
    var kids = Array.isArray(step.children) ? step.children : [];
    var kidRows = kids.map(function (c, k) {
      return {cells: [(k + 1) + '.', String(c.node), '', c.hit ? F.interval(c.t_entry, c.t_exit, 3) : '—', c.hit ? (k === 0 ? tr(view, 'word.nearer') : '') : '✗ ' + tr(view, 'res.miss')],
              cls: c.hit ? '' : 'rs-row-off'};
    });
    var h = 48 + (rows.length + (first > 0 ? 1 : 0)) * 16 + (kidRows.length ? 22 + kidRows.length * 16 : 0);
    var box = D.inset(view, 282, h, tr(view, 'view.bvh.visits'));
    box.g.appendChild(S.text([12, 38], '#', 'rs-caption'));
    box.g.appendChild(S.text([68, 38], tr(view, 'word.node'), 'rs-caption', {'text-anchor': 'end'}));
    box.g.appendChild(S.text([108, 38], '[t_entry, t_exit]', 'rs-caption'));
    var y = 54;
    if (first > 0) { box.g.appendChild(S.text([12, y], '… ' + first + ' ' + tr(view, 'word.earlier'), 'rs-caption')); y += 16; }
    var cols = [{x: 0}, {x: 56, anchor: 'end', cls: 'rs-tcell-node'}, {x: 62, cls: 'rs-tcell-depth'}, {x: 96}, {x: 258, anchor: 'end'}];
    y = D.table(box.g, 12, y, 258, cols, rows, 16);
    if (kidRows.length) {
      box.g.appendChild(S.text([12, y + 6], tr(view, 'view.bvh.children'), 'rs-inset-title rs-inset-sub'));
      y = D.table(box.g, 12, y + 24, 258, cols, kidRows, 16);
    }
    return box.g;
  }

  RS.formulas['bvh.node'] = function (step, ctx) {
    var f = F.formula, out = [];
    if (step.hit === false) { out.push({node: f(ctx.t('word.bvh.rootmiss'), step), tone: 'miss'}); return out; }
    out.push(f(ctx.t('word.node') + ' {node}, ' + ctx.t('word.depth') + ' {depth}:  ' + ctx.t('word.box') + ' {min} .. {max}', step));
    out.push(f('[t_{entry}, t_{exit}] = [{t_entry}, {t_exit}]', step));
    if (step.pruned) {
      out.push({node: f('t_{entry} = {t_entry} > min\\_t = {min_t}  →  ' + ctx.t('word.prune.why'), step), tone: 'miss'});
      return out;
    }
    out.push({node: f('t_{entry} = {t_entry} ≤ min\\_t = {min_t}  →  ' + ctx.t('word.visit'), step), tone: 'ok'});
    if (step.leaf) {
      var prims = Array.isArray(step.prims) ? step.prims : [];
      out.push({node: f(ctx.t('word.leaf.test') + ' ' + prims.join(', '), step), tone: 'hit'});
    } else {
      var kids = Array.isArray(step.children) ? step.children : [];
      var parts = kids.map(function (c) {
        return ctx.t('word.node') + ' ' + c.node + (c.hit ? ' ' + F.interval(c.t_entry, c.t_exit) : ' ✗');
      });
      out.push(f(ctx.t('word.children.order') + ':  ' + parts.join(',  '), step));
    }
    return out;
  };
})(window.RS = window.RS || {});
