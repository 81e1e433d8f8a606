/* diagrams/bsp.js: the BSP tree, the lecture's RayTreeIntersect(ray, node, min, max).
 *   bsp.node  interior: the split planes seen so far, each drawn inside its own node's
 *             cell (the root's box cut by the planes above it), the current plane bold
 *             with its near side and far side tinted apart (near_side, near_child,
 *             far_child), dist marked on the ray, the interval [min, max] of the current
 *             node bold and its ancestors' fainter (it shrinks as the recursion
 *             descends), and the decision (near only, far only, both);
 *             leaf: its cell, its primitives and the closest, min_t before and after;
 *             pruned: a far side entered beyond min_t, greyed.
 * The cells are rebuilt from the bsp.node steps up to this one under the same
 * scene.intersect (each interior step names its two children). In the top view a
 * cell is cut at the eye's height; planes parallel to the view are not drawn. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw, I = RS.i18n;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.bsp.node': {pt: 'BSP tree: RayTreeIntersect', en: 'BSP tree: RayTreeIntersect'},
    'explain.bsp.node': {pt: 'RayTreeIntersect(raio, nó, min, max): dist é o t do plano do nó; o filho próximo tem a origem. Se dist > max ou dist < 0 só o próximo; se dist < min só o distante; senão o próximo em [min, dist] e depois o distante em [dist, max].', en: 'RayTreeIntersect(ray, node, min, max): dist is the t of the node’s plane; the near child holds the origin. If dist > max or dist < 0 only the near one; if dist < min only the far one; else the near one over [min, dist], then the far one over [dist, max].'},
    'view.bsp.miss': {pt: 'o raio falha a célula da raiz: só os planos são testados', en: 'the ray misses the root cell: only the planes are tested'},
    'view.bsp.path': {pt: 'Recursão: da raiz a este nó', en: 'Recursion: from the root to this node'},
    'word.near': {pt: 'próximo', en: 'near'},
    'word.far': {pt: 'distante', en: 'far'},
    'word.bsp.rootmiss': {pt: 'O raio falha a célula da raiz: a árvore não é percorrida', en: 'The ray misses the root cell: the tree is not walked'},
    'word.bsp.prune.why': {pt: 'podado: este lado distante começa depois da interseção mais próxima', en: 'pruned: this far side starts beyond the closest hit'},
    'word.bsp.hitincell': {pt: 'A interseção está antes do fim desta célula: nenhuma célula seguinte pode ser melhor', en: 'The hit lies before this cell’s far end: no later cell can beat it'},
    'word.bsp.onside': {pt: 'está no', en: 'lies on the'},
    'word.bsp.near.behind': {pt: 'o plano está atrás da origem: só o filho próximo', en: 'the plane is behind the origin: the near child only'},
    'word.bsp.near.beyond': {pt: 'o plano está para lá desta célula: só o filho próximo', en: 'the plane lies beyond this cell: the near child only'},
    'word.bsp.far.why': {pt: 'o raio já passou o plano ao entrar: só o filho distante', en: 'the ray is past the plane when it enters: the far child only'},
    'word.bsp.both.why': {pt: 'o próximo em [min, dist], depois o distante em [dist, max]', en: 'the near child over [min, dist], then the far child over [dist, max]'}
  });

  var MAX_PLANES = 300, MAX_BARS = 6;

  var tr = D.tr;
  function arr(v) { return Array.isArray(v) ? v : []; }

  /* The root cell: a root-miss step's box, the accelerator's, else the bounded objects'. */
  function rootBox(view, step, list) {
    for (var i = 0; i < list.length; i++) {
      var lo = G.vec(list[i].cell_min), hi = G.vec(list[i].cell_max);
      if (G.finite(lo) && G.finite(hi)) return {lo: lo, hi: hi};
    }
    var info = D.accelInfo(view, step);
    if (G.finite(G.vec(info.min)) && G.finite(G.vec(info.max))) return {lo: G.vec(info.min), hi: G.vec(info.max)};
    var b = {lo: [Infinity, Infinity, Infinity], hi: [-Infinity, -Infinity, -Infinity]}, any = false;
    ((view.trace && view.trace.objects) || []).forEach(function (o) {
      var l = o && o.bounds && G.vec(o.bounds.min), h = o && o.bounds && G.vec(o.bounds.max);
      if (!G.finite(l) || !G.finite(h)) return;
      any = true;
      for (var a = 0; a < 3; a++) { b.lo[a] = Math.min(b.lo[a], l[a]); b.hi[a] = Math.max(b.hi[a], h[a]); }
    });
    return any ? b : null;
  }

  /* The root cell as a polygon in plane coordinates (its section, or its projection). */
  function rootPoly(view, box) {
    if (!box) {
      var v = view.visible;
      return [[v.a0, v.b0], [v.a1, v.b0], [v.a1, v.b1], [v.a0, v.b1]];
    }
    var sec = view.mode !== 'top' && G.boxSection(view.frame, box.lo, box.hi);
    return sec || G.hull2(G.boxCorners(box.lo, box.hi).map(function (C) { return view.to2(C); }));
  }

  /* The polygon (plane coordinates) cut to one side of the plane X·N + d = 0. */
  function cut(view, poly, N, d, side) {
    var fr = view.frame, c0 = G.dot(N, fr.Q) + d, ca = G.dot(N, fr.ex), cb = G.dot(N, fr.ey);
    var s = side === 'positive' ? -1 : 1, out = [];
    function f(p) { return s * (c0 + (ca * p[0]) + (cb * p[1])); }
    for (var i = 0; i < poly.length; i++) {
      var P = poly[i], Q = poly[(i + 1) % poly.length], fp = f(P), fq = f(Q);
      if (fp <= 0) out.push(P);
      if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
        var t = fp / (fp - fq);
        out.push([P[0] + (Q[0] - P[0]) * t, P[1] + (Q[1] - P[1]) * t]);
      }
    }
    return out;
  }

  /* The tree as far as this step has seen it: for each node the interior step that
   * named it and on which side, and each node's cell (memoised). */
  function treeOf(view, step) {
    var list = D.walkOf(step, view.ix, ['bsp.node']);
    var from = {}, splits = {};
    list.forEach(function (s) {
      if (s.leaf !== false || !G.finite(G.vec(s.N))) return;
      splits[s.node] = s;
      var nearNeg = s.near_side !== 'positive';
      from[s.near_child] = {step: s, side: nearNeg ? 'negative' : 'positive', near: true};
      from[s.far_child] = {step: s, side: nearNeg ? 'positive' : 'negative', near: false};
    });
    var root = rootPoly(view, rootBox(view, step, list)), cells = {};
    function cell(node) {
      if (cells[node]) return cells[node];
      var chain = [], seen = {}, n = node;
      while (from[n] && !seen[n]) { seen[n] = 1; chain.push(from[n]); n = from[n].step.node; }
      var poly = root;
      for (var i = chain.length - 1; i >= 0 && poly.length >= 3; i--) poly = cut(view, poly, G.vec(chain[i].step.N), G.num(chain[i].step.d), chain[i].side);
      cells[node] = poly;
      return poly;
    }
    /* The ancestors' steps of a node, root first. */
    function ancestors(node) {
      var out = [], seen = {}, n = node;
      while (from[n] && !seen[n]) { seen[n] = 1; out.unshift(from[n]); n = from[n].step.node; }
      return out;
    }
    return {list: list, from: from, splits: splits, cell: cell, ancestors: ancestors};
  }

  var polyPath = D.polyPath, centroid = D.centroid;

  /* The split plane of an interior step, inside its node's cell (SVG px), or null. */
  function planeSeg(view, tree, s) {
    var poly = tree.cell(s.node);
    if (poly.length < 3) return null;
    var L = D.planeLine(view, G.vec(s.N), G.num(s.d));
    return L ? D.clipLine(L.p, L.dir, poly.map(function (p) { return view.s2(p); })) : null;
  }

  function drawTree(view, tree, step, g, labels) {
    /* Leaves searched so far (before this step), lightly. */
    var cur = step, leavesG = S.g('rs-bsp-leaves');
    tree.list.forEach(function (s) {
      if (s === cur || s.hit === false) return;
      if (s.leaf === true) {
        var p = polyPath(view, tree.cell(s.node), 'rs-bsp-leaf' + (s.hit_in_cell ? ' rs-bsp-leaf-hit' : ''), {'data-node': String(s.node)});
        if (p) leavesG.appendChild(p);
      } else if (s.pruned) {
        var q = polyPath(view, tree.cell(s.node), 'rs-bsp-pruned', {'data-node': String(s.node)});
        if (q) leavesG.appendChild(q);
      }
    });
    g.appendChild(leavesG);
    /* The current node's cell: near and far halves for an interior node. */
    var poly = tree.cell(step.node);
    if (step.leaf === false && G.finite(G.vec(step.N))) {
      var nearNeg = step.near_side !== 'positive', N = G.vec(step.N), d = G.num(step.d);
      var nearP = cut(view, poly, N, d, nearNeg ? 'negative' : 'positive'), farP = cut(view, poly, N, d, nearNeg ? 'positive' : 'negative');
      var np = polyPath(view, nearP, 'rs-bsp-near', {'data-node': String(step.near_child)}), fp = polyPath(view, farP, 'rs-bsp-far', {'data-node': String(step.far_child)});
      if (np) g.appendChild(np);
      if (fp) g.appendChild(fp);
      if (labels) {
        if (nearP.length >= 3) { var cn = view.s2(centroid(nearP)); g.appendChild(S.text([cn[0], cn[1]], tr(view, 'word.near') + ' ' + step.near_child, 'rs-label rs-bsp-side-label rs-bsp-near-label', {'text-anchor': 'middle'})); }
        if (farP.length >= 3) { var cf = view.s2(centroid(farP)); g.appendChild(S.text([cf[0], cf[1]], tr(view, 'word.far') + ' ' + step.far_child, 'rs-label rs-bsp-side-label rs-bsp-far-label', {'text-anchor': 'middle'})); }
      }
    } else {
      var cp = polyPath(view, poly, step.pruned ? 'rs-bsp-pruned rs-bsp-now-cell' : 'rs-bsp-cell rs-bsp-now-cell', {'data-node': String(step.node)});
      if (cp) g.appendChild(cp);
    }
    /* The planes seen so far, each inside its node's cell; the current one bold. */
    var d2 = '', nowSeg = null, count = 0, missing = 0;
    for (var k in tree.splits) {
      if (!Object.prototype.hasOwnProperty.call(tree.splits, k) || count >= MAX_PLANES) continue;
      var s = tree.splits[k], seg = planeSeg(view, tree, s);
      if (!seg) { if (s === step) missing++; continue; }
      count++;
      if (s === step) { nowSeg = seg; continue; }
      d2 += 'M' + S.f(seg[0][0]) + ' ' + S.f(seg[0][1]) + 'L' + S.f(seg[1][0]) + ' ' + S.f(seg[1][1]);
    }
    if (d2) g.appendChild(S.path(d2, 'rs-bsp-planes'));
    if (nowSeg) g.appendChild(S.line(nowSeg[0], nowSeg[1], 'rs-bsp-plane-now', {'data-node': String(step.node)}));
    return {missing: missing, planes: count};
  }

  /* The intervals [min, max] of the ancestors (fainter, farther from the ray) and of
   * this node (bold, next to the ray). */
  function intervals(view, r, tree, step, labels, noAncestors) {
    var g = S.g('rs-bsp-intervals');
    var anc = noAncestors ? [] : tree.ancestors(step.node).map(function (a) { return a.step; });
    var shown = anc.slice(Math.max(0, anc.length - MAX_BARS));
    shown.forEach(function (s, k) {
      var off = shown.length - k;
      var bar = D.intervalBar(view, r.P0, r.V, G.num(s.min), G.num(s.max), off * 0.9 + 0.6, 'rs-interval-child rs-bsp-anc',
        labels ? 'd' + s.depth : '');
      bar.setAttribute('data-depth', String(s.depth));
      g.appendChild(bar);
    });
    var mn = G.num(step.min), mx = G.num(step.max);
    if (isFinite(mn) && isFinite(mx)) {
      var now = D.intervalBar(view, r.P0, r.V, mn, mx, 0, 'rs-interval-now rs-bsp-now-interval' + (step.pruned ? ' rs-interval-pruned' : ''));
      now.setAttribute('data-min', String(step.min));
      now.setAttribute('data-max', String(step.max));
      g.appendChild(now);
      var side = -D.barSide(view, r.V);
      g.appendChild(D.tMark(view, r.P0, r.V, mn, labels ? 'min' : '', 'rs-bvt rs-bvt-now rs-bsp-min', side, 9));
      g.appendChild(D.tMark(view, r.P0, r.V, mx, labels ? 'max' : '', 'rs-bvt rs-bvt-now rs-bsp-max', side, 9 + (Math.abs(mx - mn) * view.len(1) < 34 ? 13 : 0)));
    }
    var dist = G.num(step.dist);
    if (step.leaf === false && isFinite(dist) && dist > 0) {
      g.appendChild(D.tMark(view, r.P0, r.V, dist, labels ? 'dist' : '', 'rs-bsp-dist', D.barSide(view, r.V), 20));
    }
    return g;
  }

  function rayOf(step, view) {
    var r = D.loopRay(step, view);
    return r && G.finite(r.P0) && G.finite(r.V) ? r : null;
  }

  RS.diagrams['bsp.node'] = function (step, view) {
    var g = S.g('rs-step rs-step-bsp');
    var r = rayOf(step, view);
    if (step.hit === false) {
      var mb = D.boxPoints(view, G.vec(step.cell_min), G.vec(step.cell_max));
      if (mb && mb.pts.length >= 3) g.appendChild(S.poly(mb.pts, true, 'rs-bsp-cell rs-bsp-missed'));
      if (r) g.appendChild(D.ray(view, r.P0, r.V, {cls: 'rs-ray-active', ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      g.appendChild(D.caption(view, tr(view, 'view.bsp.miss'), 2));
      return g;
    }
    var tree = treeOf(view, step);
    var poly = tree.cell(step.node).map(function (p) { return view.s2(p); });
    var xs = poly.map(function (p) { return p[0]; }), ys = poly.map(function (p) { return p[1]; });
    var span = poly.length >= 3 ? Math.max(Math.max.apply(null, xs) - Math.min.apply(null, xs), Math.max.apply(null, ys) - Math.min.apply(null, ys)) : 0;
    var small = span < 120;
    var info = drawTree(view, tree, step, g, !small);
    if (r) {
      g.appendChild(D.ray(view, r.P0, r.V, {cls: r.parent && r.parent.purpose === 'shadow' ? 'rs-ray-shadow' : 'rs-ray-active', ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      if (!view.inPlane(r.P0, r.V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
      g.appendChild(intervals(view, r, tree, step, true));
      var minT = G.num(step.min_t);
      if (isFinite(minT)) g.appendChild(D.flag(view, r.P0, r.V, minT, ['min_t = ' + F.num(minT)], 'rs-flag-now'));
    }
    if (info.missing) g.appendChild(D.caption(view, tr(view, 'view.bsp.parallel'), 2));
    g.appendChild(card(view, step, tree));
    if (small && poly.length >= 3) {
      var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
      tree.cell(step.node).forEach(function (p) { b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]); });
      var sz = Math.max(b.a1 - b.a0, b.b1 - b.b0, view.world(4));
      var cu = D.closeUp(view, D.grow2(b, sz * 0.25, sz * 0.25), 280, 230, tr(view, 'view.closeup'), 0);
      var t2 = treeOf(cu.v2, step);
      drawTree(cu.v2, t2, step, cu.body, true);
      if (r) {
        cu.body.appendChild(D.ray(cu.v2, r.P0, r.V, {cls: 'rs-ray-active'}));
        cu.body.appendChild(intervals(cu.v2, r, t2, step, true, true));
      }
      g.appendChild(cu.g);
    }
    return g;
  };

  /* The recursion from the root to this node: each level's [min, max] and choice. */
  function card(view, step, tree) {
    var anc = tree.ancestors(step.node), W = 316;
    var first = Math.max(0, anc.length - 6), rows = [];
    for (var i = first; i < anc.length; i++) {
      var a = anc[i], s = a.step;
      rows.push({cells: ['d' + s.depth, String(s.node), F.interval(s.min, s.max, 3), I.value('decision', s.decision || '', view.lang),
        (a.near ? tr(view, 'word.near') : tr(view, 'word.far')) + ' → ' + (a.near ? s.near_child : s.far_child)], cls: 'rs-row-anc'});
    }
    var status = step.pruned ? tr(view, 'word.pruned') : step.leaf ? tr(view, 'word.leaf') : I.value('decision', step.decision || '', view.lang);
    rows.push({cells: ['d' + step.depth, String(step.node), F.interval(step.min, step.max, 3), status, ''],
      cls: 'rs-row-now' + (step.pruned ? ' rs-row-off' : '')});
    var extra = step.leaf === true ? 64 : step.pruned ? 24 : 40;
    var h = 46 + (rows.length + (first > 0 ? 1 : 0)) * 16 + extra;
    var box = D.inset(view, W, h, tr(view, 'view.bsp.path'));
    box.g.setAttribute('class', 'rs-inset rs-bsp-card');
    box.g.appendChild(S.text([12, 38], 'd', 'rs-caption'));
    box.g.appendChild(S.text([82, 38], tr(view, 'word.node'), 'rs-caption', {'text-anchor': 'end'}));
    box.g.appendChild(S.text([90, 38], '[min, max]', 'rs-caption'));
    var y = 54;
    if (first > 0) { box.g.appendChild(S.text([12, y], '… ' + first + ' ' + tr(view, 'word.earlier'), 'rs-caption')); y += 16; }
    y = D.table(box.g, 12, y, W - 24, [{x: 0, cls: 'rs-tcell-depth'}, {x: 70, anchor: 'end'}, {x: 78}, {x: 184}, {x: 224}], rows, 16);
    if (step.leaf === false) {
      var dec = D.cardLine(box.g, 12, y + 6, ['dist = ', [F.num(step.dist), 'rs-card-val rs-bsp-dist-val'], '  →  ', [tr(view, 'word.bsp.' + step.decision), 'rs-card-decision rs-decision-' + String(step.decision)]]);
      dec.setAttribute('data-decision', String(step.decision));
    } else if (step.pruned) {
      D.cardLine(box.g, 12, y + 6, ['min = ', [F.num(step.min), 'rs-card-val'], ' ≥ min_t = ', [F.num(step.min_t), 'rs-card-min'], '  →  ', [tr(view, 'word.pruned'), 'rs-card-decision rs-decision-pruned']]);
    } else {
      y = D.chips(box.g, 12, y + 6, W - 24, arr(step.prims), 'rs-chip-tested', step.closest, tr(view, 'word.prims'));
      D.cardLine(box.g, 12, y + 2, ['min_t: ', [F.num(step.min_t_before), 'rs-card-val'], ' → ', [F.num(step.min_t), 'rs-card-min'],
        '  ' + tr(view, 'word.closestprim') + ' ', [step.closest === null || step.closest === undefined ? '—' : String(step.closest), 'rs-card-val']]);
    }
    return box.g;
  }

  RS.formulas['bsp.node'] = function (step, ctx) {
    var f = F.formula, out = [];
    if (step.hit === false) { out.push({node: f(ctx.t('word.bsp.rootmiss'), step), tone: 'miss'}); return out; }
    if (step.pruned) {
      out.push(f(ctx.t('word.node') + ' {node}, ' + ctx.t('word.depth') + ' {depth}:  [min, max] = [{min}, {max}]', step));
      out.push({node: f('min = {min} ≥ min\\_t = {min_t}  →  ' + ctx.t('word.bsp.prune.why'), step), tone: 'miss'});
      return out;
    }
    if (step.leaf === true) {
      out.push(f(ctx.t('word.leaf') + ' {node}, ' + ctx.t('word.depth') + ' {depth}:  [min, max] = [{min}, {max}]', step));
      out.push({node: f(ctx.t('word.leaf.test') + ' ' + D.list(step.prims), step), tone: 'cur'});
      out.push(f('min\\_t: {min_t_before} → {min_t}  (' + ctx.t('word.closestprim') + ' ' + D.lit(step.closest) + ')', step));
      if (step.hit_in_cell) out.push({node: f(ctx.t('word.bsp.hitincell'), step), tone: 'hit'});
      return out;
    }
    out.push(f(ctx.t('word.node') + ' {node}, ' + ctx.t('word.depth') + ' {depth}:  ' + ctx.t('word.plane') + ' P·N + d = 0,  N = {N},  d = {d};  [min, max] = [{min}, {max}]', step));
    out.push({node: f('dist = −(P_0·N + d) / (V·N) = −{P0dotN_plus_d} / {VdotN} = {dist}', step), tone: 'cur'});
    out.push(f('P_0·N + d = {P0dotN_plus_d}:  P_0 ' + ctx.t('word.bsp.onside') + ' ' + ctx.t('word.side.' + (step.near_side === 'positive' ? 'positive' : 'negative')) + '  →  near\\_child = {near_child},  far\\_child = {far_child}', step));
    var dist = G.num(step.dist);
    if (step.decision === 'near') {
      if (!(dist > 0)) out.push({node: f('dist = {dist} ≤ 0  →  ' + ctx.t('word.bsp.near.behind'), step), tone: 'ok'});
      else out.push({node: f('dist = {dist} > max = {max}  →  ' + ctx.t('word.bsp.near.beyond'), step), tone: 'ok'});
    } else if (step.decision === 'far') {
      out.push({node: f('dist = {dist} < min = {min}  →  ' + ctx.t('word.bsp.far.why'), step), tone: 'ok'});
    } else if (step.decision === 'both') {
      out.push({node: f('min = {min} ≤ dist = {dist} ≤ max = {max}  →  ' + ctx.t('word.bsp.both.why'), step), tone: 'ok'});
    }
    return out;
  };

  D.bspCut = cut;
  D.bspRootBox = rootBox;
  D.bspRootPoly = rootPoly;
})(window.RS = window.RS || {});
