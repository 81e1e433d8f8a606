/* diagrams/locate.js: point location (raystep locate), the descent to the cell that
 * holds a point P; the drawing plane goes through P.
 *   bsp.locate     each node's plane inside its cell, the side of P (the sign of
 *                  P·N + d) tinted and the child it leads to; the leaf reached, bold;
 *   octree.locate  the nested cells so far, coloured by depth, the octant of P
 *                  (x + 2y + 4z from the lattice point's bits) and the leaf reached;
 *   grid.locate    the grid, and the cell floor((P − min) / cell size) holding P.
 * The document's "cell" (after the steps) names the final cell; every step reads only
 * its own fields and the locate steps before it. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.bsp.locate': {pt: 'Localizar um ponto: nó da BSP', en: 'Locating a point: BSP node'},
    'kind.octree.locate': {pt: 'Localizar um ponto: célula do octree', en: 'Locating a point: octree cell'},
    'kind.grid.locate': {pt: 'Localizar um ponto: célula do grid', en: 'Locating a point: grid cell'},
    'explain.bsp.locate': {pt: 'Descer a árvore: o sinal de P·N + d diz de que lado do plano está P, e esse filho é o seguinte, até a uma folha.', en: 'Going down the tree: the sign of P·N + d says which side of the plane P lies on, and that child is next, down to a leaf.'},
    'explain.octree.locate': {pt: 'Descer o octree: em cada célula o octante de P (x + 2y + 4z, dos bits do ponto da rede) é o filho seguinte, até a uma folha.', en: 'Going down the octree: in each cell the octant of P (x + 2y + 4z, from the lattice point’s bits) is the next child, down to a leaf.'},
    'explain.grid.locate': {pt: 'Em um grid uniforme a célula de P se calcula de uma vez: floor((P − min) / tamanho da célula) em cada eixo.', en: 'In a uniform grid the cell of P is computed at once: floor((P − min) / cell size) on each axis.'},
    'view.locate.path': {pt: 'Descida até a célula de P', en: 'Descent to the cell of P'},
    'word.locate.final': {pt: 'célula de P; primitivas:', en: 'the cell of P; primitives:'},
    'word.locate.onplane': {pt: 'P está no plano: as duas células contêm P, fica a negativa', en: 'P lies on the plane: both cells hold P, the negative one is taken'},
    'word.child': {pt: 'filho', en: 'child'}
  });

  var tr = D.tr;
  function arr(v) { return Array.isArray(v) ? v : []; }

  /* The locate steps of this descent up to this one (they are roots, in order). */
  function descent(step, view) { return D.walkOf(step, view.ix, [step.kind]); }

  function drawP(view, g, step) {
    var P = G.vec(step.P) || G.vec(view.trace && view.trace.point);
    if (G.finite(P)) g.appendChild(D.point(view, P, 'P', 'rs-locate-point', 9, -9, 5));
  }

  /* The card: the descent so far, and the final cell when reached. */
  function card(view, step, rows, finalText) {
    var W = 300, first = Math.max(0, rows.length - 8), shown = rows.slice(first);
    var h = 46 + (shown.length + (first > 0 ? 1 : 0)) * 16 + (finalText ? 26 : 0);
    var box = D.inset(view, W, h, tr(view, 'view.locate.path'));
    box.g.setAttribute('class', 'rs-inset rs-locate-card');
    box.g.appendChild(S.text([12, 38], 'd', 'rs-caption'));
    box.g.appendChild(S.text([84, 38], tr(view, 'word.node'), 'rs-caption', {'text-anchor': 'end'}));
    var y = 54;
    if (first > 0) { box.g.appendChild(S.text([12, y], '… ' + first + ' ' + tr(view, 'word.earlier'), 'rs-caption')); y += 16; }
    y = D.table(box.g, 12, y, W - 24, [{x: 0, cls: 'rs-tcell-depth'}, {x: 72, anchor: 'end'}, {x: 82}], shown, 16);
    if (finalText) {
      var t = D.cardLine(box.g, 12, y + 8, [tr(view, 'word.finalcell') + ': ', [finalText, 'rs-card-min rs-locate-final-text']]);
      t.setAttribute('class', 'rs-card-line rs-locate-final-line');
    }
    return box.g;
  }
  function primsText(list) { var a = arr(list); return a.length ? a.length + ' prims (' + a.slice(0, 8).join(', ') + (a.length > 8 ? ', …' : '') + ')' : '0 prims'; }

  /* ---- bsp.locate ---- */

  /* A close-up of the cell region b2 (plane coordinates) when it is small on screen,
   * drawn again by draw(v2, g). */
  function closeUpIfSmall(view, b2, draw) {
    var pa = view.s2([b2.a0, b2.b0]), pb = view.s2([b2.a1, b2.b1]);
    if (!(Math.max(Math.abs(pb[0] - pa[0]), Math.abs(pb[1] - pa[1])) < 110)) return null;
    var sz = Math.max(b2.a1 - b2.a0, b2.b1 - b2.b0, view.world(2));
    var cu = D.closeUp(view, D.grow2(b2, sz * 0.5, sz * 0.5), 280, 230, tr(view, 'view.closeup'), 0);
    draw(cu.v2, cu.body);
    return cu.g;
  }
  function bounds2(poly) {
    var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    poly.forEach(function (p) { b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]); });
    return b;
  }

  RS.diagrams['bsp.locate'] = function (step, view) {
    var g = S.g('rs-step rs-step-locate rs-step-bsp-locate');
    var cur = drawBspLocate(step, view, g, true);
    var list = descent(step, view);
    var rows = list.map(function (s) {
      return {cells: ['d' + s.depth, String(s.node), s.leaf ? tr(view, 'word.leaf') + ': ' + primsText(s.prims) : tr(view, 'word.side.' + (s.side || 'negative')) + ' (' + F.num(s.PdotN_plus_d, 3) + ') → ' + s.child],
        cls: s === step ? 'rs-row-now' : ''};
    });
    g.appendChild(card(view, step, rows, step.leaf === true ? tr(view, 'word.leaf') + ' ' + step.node + ' · ' + primsText(step.prims) : ''));
    if (cur && cur.length >= 3) {
      var cu = closeUpIfSmall(view, bounds2(cur), function (v2, body) { drawBspLocate(step, v2, body, false); });
      if (cu) g.appendChild(cu);
    }
    return g;
  };

  function drawBspLocate(step, view, g, main) {
    var list = descent(step, view);
    var root = D.bspRootPoly(view, D.bspRootBox(view, step, []));
    var poly = root, planes = '', cur = null;
    for (var i = 0; i < list.length; i++) {
      var s = list[i], N = G.vec(s.N), d = G.num(s.d);
      if (s === step) { cur = poly; break; }
      if (!G.finite(N) || !isFinite(d)) continue;
      var L = D.planeLine(view, N, d);
      var seg = L && poly.length >= 3 ? D.clipLine(L.p, L.dir, poly.map(function (p) { return view.s2(p); })) : null;
      if (seg) planes += 'M' + S.f(seg[0][0]) + ' ' + S.f(seg[0][1]) + 'L' + S.f(seg[1][0]) + ' ' + S.f(seg[1][1]);
      poly = D.bspCut(view, poly, N, d, s.side === 'positive' ? 'positive' : 'negative');
    }
    if (!cur) cur = poly;
    var rp = D.polyPath(view, root, 'rs-locate-root');
    if (rp) g.appendChild(rp);
    var N0 = G.vec(step.N), d0 = G.num(step.d);
    if (step.leaf !== true && G.finite(N0) && isFinite(d0)) {
      var side = step.side === 'positive' ? 'positive' : 'negative', other = side === 'positive' ? 'negative' : 'positive';
      var inP = D.bspCut(view, cur, N0, d0, side), outP = D.bspCut(view, cur, N0, d0, other);
      var a = D.polyPath(view, inP, 'rs-locate-side', {'data-node': String(step.child)}), b = D.polyPath(view, outP, 'rs-locate-other');
      if (b) g.appendChild(b);
      if (a) g.appendChild(a);
      if (planes) g.appendChild(S.path(planes, 'rs-bsp-planes'));
      var L0 = D.planeLine(view, N0, d0);
      var seg0 = L0 && cur.length >= 3 ? D.clipLine(L0.p, L0.dir, cur.map(function (p) { return view.s2(p); })) : null;
      if (seg0) g.appendChild(S.line(seg0[0], seg0[1], 'rs-bsp-plane-now'));
      else if (main) g.appendChild(D.caption(view, tr(view, 'view.bsp.parallel'), 1));
    } else {
      if (planes) g.appendChild(S.path(planes, 'rs-bsp-planes'));
      var fp = D.polyPath(view, cur, 'rs-locate-final', {'data-node': String(step.node)});
      if (fp) g.appendChild(fp);
    }
    drawP(view, g, step);
    return cur;
  }

  RS.formulas['bsp.locate'] = function (step, ctx) {
    var f = F.formula, out = [];
    if (step.leaf === true) {
      out.push({node: f(ctx.t('word.leaf') + ' {node}, ' + ctx.t('word.depth') + ' {depth}:  ' + ctx.t('word.locate.final') + ' ' + D.list(step.prims), step), tone: 'hit'});
      return out;
    }
    out.push(f(ctx.t('word.node') + ' {node}, ' + ctx.t('word.depth') + ' {depth}:  ' + ctx.t('word.plane') + ' N = {N},  d = {d}', step));
    out.push({node: f('P·N + d = {P}·{N} + {d} = {PdotN_plus_d}  →  ' + ctx.t('word.side.' + (step.side || 'negative')) + '  →  ' + ctx.t('word.child') + ' {child}', step), tone: 'cur'});
    if (step.side === 'on_plane') out.push({node: f(ctx.t('word.locate.onplane'), step), tone: 'note'});
    return out;
  };

  /* ---- octree.locate ---- */

  RS.diagrams['octree.locate'] = function (step, view) {
    var g = S.g('rs-step rs-step-locate rs-step-octree-locate');
    var list = descent(step, view);
    var info = view.trace && view.trace.accel_info || {};
    var md = typeof info.depth === 'number' ? info.depth : 0;
    list.forEach(function (s) { if (typeof s.depth === 'number' && s.depth > md) md = s.depth; });
    drawOctLocate(step, view, g, list, md);
    var rows = list.map(function (s) {
      return {cells: ['d' + s.depth, String(s.node), s.leaf ? tr(view, 'word.leaf') + ': ' + primsText(s.prims) : D.ijk(s.cell) + ' → ' + tr(view, 'word.octant') + ' ' + s.octant],
        cls: (s === step ? 'rs-row-now ' : '') + D.depthClass(s.depth, md)};
    });
    g.appendChild(card(view, step, rows, step.leaf === true ? tr(view, 'word.leaf') + ' ' + step.node + ' · ' + primsText(step.prims) : ''));
    g.appendChild(D.depthRamp(view, md));
    var lo = G.vec(step.min), hi = G.vec(step.max);
    if (G.finite(lo) && G.finite(hi)) {
      var cu = closeUpIfSmall(view, D.box2(view, lo, hi), function (v2, body) { drawOctLocate(step, v2, body, list, md); });
      if (cu) g.appendChild(cu);
    }
    return g;
  };

  function drawOctLocate(step, view, g, list, md) {
    list.forEach(function (s) {
      var b = D.boxPoints(view, G.vec(s.min), G.vec(s.max));
      if (!b || b.pts.length < 3) return;
      var now = s === step;
      g.appendChild(S.g('rs-bvh-box rs-oct-leaf ' + D.depthClass(s.depth, md) + (now ? ' rs-bvh-now' : '') + (now && s.leaf ? ' rs-locate-final-box' : '') + (b.projected ? ' rs-projected' : ''),
        [S.poly(b.pts, true, 'rs-bvh-outline')], {'data-node': String(s.node), 'data-depth': String(s.depth)}));
    });
    /* The octant of P in the current cell: bit 0 is x, bit 1 y, bit 2 z. */
    var lo = G.vec(step.min), hi = G.vec(step.max), o = G.num(step.octant);
    if (step.leaf !== true && G.finite(lo) && G.finite(hi) && o >= 0 && o < 8) {
      var mid = G.lerpPoint(lo, hi, 0.5), clo = [], chi = [];
      for (var a = 0; a < 3; a++) { var bit = (o >> a) & 1; clo.push(bit ? mid[a] : lo[a]); chi.push(bit ? hi[a] : mid[a]); }
      var ob = D.boxPoints(view, clo, chi);
      if (ob && ob.pts.length >= 3) g.appendChild(S.poly(ob.pts, true, 'rs-locate-octant' + (ob.projected ? ' rs-projected' : ''), {'data-octant': String(o)}));
    }
    drawP(view, g, step);
  }

  RS.formulas['octree.locate'] = function (step, ctx) {
    var f = F.formula, out = [];
    out.push(f(ctx.t('word.node') + ' {node}, ' + ctx.t('word.depth') + ' {depth}, ' + ctx.t('word.cell') + ' {cell}:  ' + ctx.t('word.box') + ' {min} .. {max}', step));
    if (step.leaf === true) {
      out.push({node: f(ctx.t('word.locate.final') + ' ' + D.list(step.prims), step), tone: 'hit'});
      return out;
    }
    out.push({node: f('K = {lattice}:  ' + ctx.t('word.octant') + ' = x + 2y + 4z = {octant}', step), tone: 'cur'});
    return out;
  };

  /* ---- grid.locate ---- */

  RS.diagrams['grid.locate'] = function (step, view) {
    var g = S.g('rs-step rs-step-locate rs-step-grid-locate');
    drawGridLocate(step, view, g, 3);
    var rows = [{cells: ['', String(step.index), D.ijk(step.cell)], cls: 'rs-row-now'}];
    g.appendChild(card(view, step, rows, tr(view, 'word.cell') + ' ' + D.ijk(step.cell) + ' · ' + primsText(step.prims)));
    var lo = G.vec(step.min), hi = G.vec(step.max);
    if (G.finite(lo) && G.finite(hi)) {
      var cu = closeUpIfSmall(view, D.box2(view, lo, hi), function (v2, body) { drawGridLocate(step, v2, body, 6); });
      if (cu) g.appendChild(cu);
    }
    return g;
  };

  function drawGridLocate(step, view, g, minGap) {
    var info = view.trace && view.trace.accel_info || {};
    var lo = G.vec(step.grid_min) || G.vec(info.min), size = G.vec(step.cell_size) || G.vec(info.cell_size);
    var res = Array.isArray(info.resolution) ? info.resolution.map(G.num) : null;
    var hi = G.vec(info.max);
    if (G.finite(lo) && G.finite(size) && res && res.length === 3) {
      if (!G.finite(hi)) hi = [0, 1, 2].map(function (a) { return lo[a] + res[a] * size[a]; });
      var b = D.boxPoints(view, lo, hi);
      if (b && b.pts.length >= 3) {
        g.appendChild(S.poly(b.pts, true, 'rs-grid-box' + (b.projected ? ' rs-projected' : '')));
        var d = '';
        for (var a = 0; a < 3; a++) {
          var N = [0, 0, 0]; N[a] = 1;
          for (var i = 1; i < res[a] && i < 900; i++) {
            var L = D.planeLine(view, N, -(lo[a] + (i * size[a])));
            var seg = L && D.clipLine(L.p, L.dir, b.pts);
            if (seg && Math.hypot(L.dir[0], L.dir[1]) * size[a] >= minGap) d += 'M' + S.f(seg[0][0]) + ' ' + S.f(seg[0][1]) + 'L' + S.f(seg[1][0]) + ' ' + S.f(seg[1][1]);
          }
        }
        if (d) g.appendChild(S.path(d, 'rs-grid-lines'));
      }
    }
    var cb = D.boxPoints(view, G.vec(step.min), G.vec(step.max));
    if (cb && cb.pts.length >= 3) g.appendChild(S.poly(cb.pts, true, 'rs-locate-final' + (cb.projected ? ' rs-projected' : ''), {'data-cell': String(arr(step.cell).join(','))}));
    drawP(view, g, step);
  }

  RS.formulas['grid.locate'] = function (step, ctx) {
    var f = F.formula, out = [];
    out.push({node: f(ctx.t('word.cell') + ' = floor((P − min) / ' + ctx.t('word.cellsize') + ') = floor(({P} − {grid_min}) / {cell_size}) = {cell}', step), tone: 'cur'});
    out.push(f('index = {index}:  ' + ctx.t('word.box') + ' {min} .. {max}', step));
    out.push({node: f(ctx.t('word.locate.final') + ' ' + D.list(step.prims), step), tone: 'hit'});
    return out;
  };
})(window.RS = window.RS || {});
