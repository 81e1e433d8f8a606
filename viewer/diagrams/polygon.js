/* diagrams/polygon.js: a planar polygon as its section with the drawing plane (solid;
 * several pieces when it is not convex) over its projection (dashed), and the
 * ray–polygon step: the plane gives P, then the inside test the trace says ran:
 *   method "edges"      (convex) the triangle's edge-normal test, edge by edge, drawn in
 *                       the polygon's own plane; edges after the first failure untested;
 *   method "crossings"  (non-convex) the polygon in its own 2D projection (the normal's
 *                       largest axis dropped), the half-line from P along +u, each edge's
 *                       crossing marked and the running parity edge by edge.
 * Both have sub-steps, one per edge (RS.substeps): view.sub is the current edge, or
 * null for the whole test at once. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.polygon.2d': {pt: 'Em 2D, sem {axis} · semirreta de P', en: 'In 2D, {axis} dropped · half-line from P'},
    'view.polygon.plane': {pt: 'No plano do polígono', en: 'In the polygon’s plane'},
    'word.crossed': {pt: 'cruza', en: 'crossed'},
    'word.notcrossed': {pt: 'não cruza', en: 'not crossed'},
    'word.parity': {pt: 'paridade', en: 'parity'},
    'word.odd': {pt: 'ímpar', en: 'odd'},
    'word.even': {pt: 'par', en: 'even'},
    'word.untested': {pt: 'não testada', en: 'not tested'},
    'word.earlyreturn': {pt: 'parou na 1.ª mudança de sinal', en: 'stopped at the first sign change'},
    'word.earlyreturn.long': {pt: 'o pseudo-código da aula retorna na primeira aresta de sinal contrário: as seguintes não são testadas', en: 'the lecture’s pseudo-code returns at the first edge of the other sign: the rest are not tested'},
    'word.method.crossings': {pt: 'Não convexo: contagem de cruzamentos em 2D, sem o maior eixo de N,', en: 'Not convex: a crossing count in 2D, dropping N’s largest axis,'},
    'word.method.edges': {pt: 'Convexo: o teste das normais das arestas, como no triângulo', en: 'Convex: the edge-normal test, as for the triangle'},
    'kind.polygon': {pt: 'Raio–polígono', en: 'Ray–polygon'},
    'kind.polygon.edges': {pt: 'Raio–polígono convexo: normais das arestas', en: 'Ray–convex polygon: edge normals'},
    'kind.polygon.crossings': {pt: 'Raio–polígono não convexo: cruzamentos', en: 'Ray–non-convex polygon: crossings'},
    'explain.polygon': {pt: 'Primeiro o plano do polígono dá P; depois o teste de dentro: num polígono convexo as normais das arestas, como no triângulo; num não convexo, em 2D (sem o maior eixo de N), conta as arestas que a semirreta de P cruza: ímpar = dentro.', en: 'First the polygon’s plane gives P; then the inside test: for a convex polygon the edge normals, as for the triangle; for a non-convex one, in 2D (N’s largest axis dropped), count the edges the half-line from P crosses: odd = inside.'},
    'note.polygon.back_facing': {pt: 'Polígono de costas para o raio', en: 'Polygon facing away from the ray'},
    'note.polygon.back_facing.body': {
      pt: 'O polígono está de costas para o raio (V·N > 0), então todo (P − P0)·N1 é negativo: o teste da aula "if ((P − P0)·N1 < 0) return FALSE" perderia esta interseção; os polígonos do raystep têm dois lados e aceitam sinais que concordem todos.',
      en: 'The polygon faces away from the ray (V·N > 0), so every (P − P0)·N1 is negative: the lecture’s test "if ((P − P0)·N1 < 0) return FALSE" would miss this hit; raystep’s polygons are two-sided and accept signs that all agree.'},
    'note.polygon.vertex_on_half_line': {pt: 'A semirreta passa num vértice', en: 'The half-line passes through a vertex'},
    'note.polygon.vertex_on_half_line.body': {
      pt: 'A semirreta que parte de P passa exatamente por vertices[{vertex}]. Contar as duas arestas que se encontram ali o contaria duas vezes; uma aresta só conta quando uma ponta está acima da reta e a outra sobre ela ou abaixo, então o vértice conta uma vez (ou nenhuma, numa ponta).',
      en: 'The half-line from P passes exactly through vertices[{vertex}]. Counting both edges that meet there would count it twice; an edge counts only when one end is above the line and the other on or below it, so the vertex counts once (or not at all at a tip).'},
    'note.polygon.edges_would_fail': {pt: 'O teste das arestas falharia aqui', en: 'The edge test would be wrong here'},
    'note.polygon.edges_would_fail.body': {
      pt: 'Este polígono não é convexo. O teste das normais das arestas (todos os (P − P0)·N1 com o mesmo sinal) diria que P está {edges:word}, mas a contagem de cruzamentos diz {crossings:word}: para um polígono não convexo, só os cruzamentos acertam.',
      en: 'This polygon is not convex. The edge-normal test (all (P − P0)·N1 of one sign) would say P is {edges:word}, but the crossing count says {crossings:word}: for a non-convex polygon only the crossings are right.'}
  });
  RS.substeps = RS.substeps || {};

  var AXES = ['x', 'y', 'z'];

  var tr = D.tr;

  function drawPolygon(view, P, name, cls) {
    var g = S.g('rs-obj rs-obj-polygon ' + (cls || ''));
    if (!P || P.length < 3 || !P.every(G.finite)) return g;
    var pts = P.map(function (Q) { return view.pt(Q); });
    D.flatShape(g, view, pts, function () { return G.polygonSection(view.frame, P); });
    if (name) {
      var top = pts.reduce(function (a, p) { return p[1] < a[1] ? p : a; }, pts[0]);
      g.appendChild(S.text([top[0] + 6, top[1] - 8], name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  RS.shapes.polygon = function (obj, view, cls) {
    var P = (Array.isArray(obj.vertices) ? obj.vertices : []).map(G.vec);
    if (P.length < 3 || !P.every(G.finite)) return RS.shapes._generic(obj, view, cls);
    return drawPolygon(view, P, D.objectName(view, obj.id), cls);
  };

  function edgesOf(step) { return Array.isArray(step.edges) ? step.edges : []; }
  /* One sub-step per edge the test looked at. */
  RS.substeps.polygon = function (step) { return edgesOf(step).length; };

  /* The current edge, or -1 for the whole test. */
  function current(step, view) {
    var n = edgesOf(step).length, s = view.sub;
    return typeof s === 'number' && s >= 0 && s < n ? s : -1;
  }

  /* A card with a fitted 2D drawing area: X(p) maps 2D points (y up) into it. */
  function fit(points, x0, y0, w, h) {
    var xs = points.map(function (p) { return p[0]; }), ys = points.map(function (p) { return p[1]; });
    var a0 = Math.min.apply(null, xs), a1 = Math.max.apply(null, xs), b0 = Math.min.apply(null, ys), b1 = Math.max.apply(null, ys);
    var k = Math.min(w / Math.max(a1 - a0, 1e-9), h / Math.max(b1 - b0, 1e-9));
    var ox = x0 + (w - (a1 - a0) * k) / 2, oy = y0 + (h - (b1 - b0) * k) / 2;
    return function (p) { return [ox + (p[0] - a0) * k, oy + (b1 - p[1]) * k]; };
  }

  /* The strip under the drawing: one cell per edge; `rows` gives each cell's marks. */
  function strip(g, x, y, w, n, cur, labels, cell, labelW) {
    var lw = labelW || 54;
    var cw = Math.max(7, Math.min(24, (w - lw) / Math.max(1, n)));
    var lx = x, cx0 = x + lw;
    labels.forEach(function (l, r) { g.appendChild(S.text([lx, y + 12 + r * 15], l, 'rs-caption')); });
    for (var k = 0; k < n; k++) {
      var cxk = cx0 + k * cw;
      var c = cell(k);
      var cg = S.g('rs-strip-cell' + (k === cur ? ' rs-strip-now' : '') + (cur >= 0 && k > cur ? ' rs-strip-later' : '') + (c.cls ? ' ' + c.cls : ''),
        null, Object.assign({'data-sub': String(k)}, c.data || {}));
      cg.appendChild(S.rect(cxk + 1, y, cw - 2, 15 * labels.length + 4, 'rs-strip-bg', {rx: 3, ry: 3}));
      if (cw >= 12) c.marks.forEach(function (m, r) {
        if (m === '' || m === null) return;
        cg.appendChild(S.text([cxk + cw / 2, y + 12 + r * 15], m, 'rs-strip-text', {'text-anchor': 'middle'}));
      });
      S.title(cg, c.title);
      g.appendChild(cg);
    }
  }

  /* ---- crossings: the polygon in 2D, the half-line, the parity ---- */

  function crossingsInset(view, step) {
    var edges = edgesOf(step), n = edges.length, cur = current(step, view);
    var P2 = Array.isArray(step.P2d) ? step.P2d.map(G.num) : null;
    var W = 300, Hh = 258;
    var drop = step.drop_axis, di = AXES.indexOf(drop);
    var u = di >= 0 ? AXES[(di + 1) % 3] : 'u', v = di >= 0 ? AXES[(di + 2) % 3] : 'v';
    var box = D.inset(view, W, Hh, tr(view, 'view.polygon.2d').replace('{axis}', drop || '?'));
    var g = box.g;
    var pts = [];
    edges.forEach(function (e) { if (Array.isArray(e.A)) pts.push(e.A.map(G.num)); });
    if (P2) pts.push(P2);
    if (pts.length < 3) return g;
    var X = fit(pts, 24, 38, W - 60, 140);
    /* The polygon, filled, then its edges one by one. */
    g.appendChild(S.poly(edges.map(function (e) { return X(e.A.map(G.num)); }), true, 'rs-inset-tri'));
    var xmax = Math.max.apply(null, pts.map(function (p) { return X(p)[0]; }));
    var marks = [];
    edges.forEach(function (e, k) {
      var A = e.A.map(G.num), B = e.B.map(G.num);
      var cls = 'rs-edge2 ' + (e.crossed ? 'rs-edge2-cross' : 'rs-edge2-plain') + (k === cur ? ' rs-edge2-now' : '') + (cur >= 0 && k > cur ? ' rs-edge2-later' : '');
      g.appendChild(S.line(X(A), X(B), cls));
      if (e.crossed && P2) {
        var xc = A[0] + (P2[1] - A[1]) * (B[0] - A[0]) / (B[1] - A[1]);
        /* Named by its edge's number (from 1, as in the strip and the captions). */
        marks.push({p: X([xc, P2[1]]), n: k + 1, later: cur >= 0 && k > cur, now: k === cur});
      }
      if (k === cur) {
        var m = X([(A[0] + B[0]) / 2, (A[1] + B[1]) / 2]);
        g.appendChild(S.text([m[0] + 6, m[1] - 6], String(k + 1), 'rs-label rs-label-small rs-edge2-label'));
      }
    });
    if (P2) {
      var p = X(P2);
      g.appendChild(S.arrow(p, [Math.max(xmax + 22, p[0] + 30), p[1]], 'rs-halfline', 7));
      marks.forEach(function (mk) {
        var mg = S.g('rs-crossing' + (mk.later ? ' rs-strip-later' : '') + (mk.now ? ' rs-crossing-now' : ''));
        mg.appendChild(S.circle(mk.p, mk.now ? 5 : 4, 'rs-crossing-dot'));
        mg.appendChild(S.text([mk.p[0], mk.p[1] - 8], String(mk.n), 'rs-label rs-label-small', {'text-anchor': 'middle'}));
        g.appendChild(mg);
      });
      g.appendChild(S.point(p, 'P', step.inside ? 'rs-root-chosen' : 'rs-root rs-missed', -14, -8, 4));
    }
    g.appendChild(S.text([W - 12, 190], u + ' →   ' + v + ' ↑', 'rs-caption', {'text-anchor': 'end'}));
    strip(g, 12, 198, W - 24, n, cur, [tr(view, 'word.crossed'), tr(view, 'word.parity')], function (k) {
      var e = edges[k];
      return {
        marks: [e.crossed ? '×' : '·', e.parity ? '1' : '0'],
        cls: e.crossed ? 'rs-strip-cross' : '',
        data: {'data-edge': String(k), 'data-crossed': String(!!e.crossed), 'data-parity': e.parity ? 'odd' : 'even'},
        title: tr(view, 'word.edge') + ' ' + (k + 1) + ': ' + (e.crossed ? tr(view, 'word.crossed') : tr(view, 'word.notcrossed')) + ', ' + tr(view, 'word.parity') + ' ' + (e.parity ? tr(view, 'word.odd') : tr(view, 'word.even'))
      };
    }, 62);
    var last = cur >= 0 ? edges[cur] : edges[n - 1];
    var txt = cur >= 0
      ? tr(view, 'word.edge') + ' ' + (cur + 1) + '/' + n + ': ' + tr(view, 'word.parity') + ' ' + tr(view, last.parity ? 'word.odd' : 'word.even')
      : tr(view, 'word.parity') + ' ' + tr(view, last && last.parity ? 'word.odd' : 'word.even') + ' → ' + tr(view, step.inside ? 'res.inside' : 'res.outside');
    g.appendChild(S.text([12, Hh - 9], txt, 'rs-caption'));
    return g;
  }

  /* ---- edges: the convex test in the polygon's plane ---- */

  function edgesInset(view, step) {
    var edges = edgesOf(step), cur = current(step, view);
    var T = (Array.isArray(step.vertices) ? step.vertices : []).map(G.vec);
    var W = 280, Hh = 252;
    var box = D.inset(view, W, Hh, tr(view, 'view.polygon.plane'));
    var g = box.g;
    if (T.length < 3 || !T.every(G.finite)) return g;
    var pl = step.plane || {};
    var n = G.finite(G.vec(pl.N)) ? G.norm(G.vec(pl.N)) : G.norm(G.cross(G.sub(T[1], T[0]), G.sub(T[2], T[0])));
    var e1 = G.norm(G.sub(T[1], T[0])), e2 = G.cross(n, e1);
    var to2 = function (P) { var r = G.sub(P, T[0]); return [G.dot(r, e1), G.dot(r, e2)]; };
    var t2 = T.map(to2);
    var P = G.vec(step.P), p2 = G.finite(P) ? to2(P) : null, clamped = false;
    var all = t2.slice();
    if (p2) {
      var c = [t2.reduce(function (s, q) { return s + q[0]; }, 0) / t2.length, t2.reduce(function (s, q) { return s + q[1]; }, 0) / t2.length];
      var size = Math.max.apply(null, t2.map(function (q) { return Math.hypot(q[0] - c[0], q[1] - c[1]); }));
      var dd = Math.hypot(p2[0] - c[0], p2[1] - c[1]);
      if (dd > size * 1.8) { p2 = [c[0] + (p2[0] - c[0]) / dd * size * 1.8, c[1] + (p2[1] - c[1]) / dd * size * 1.8]; clamped = true; }
      all.push(p2);
    }
    var X = fit(all, 34, 50, W - 68, 118);
    var q = t2.map(X);
    g.appendChild(S.poly(q, true, 'rs-inset-tri'));
    var nE = T.length, firstFail = -1;
    for (var f = 0; f < edges.length; f++) if (edges[f].inside === false) { firstFail = f; break; }
    var cen = [q.reduce(function (s, r) { return s + r[0]; }, 0) / nE, q.reduce(function (s, r) { return s + r[1]; }, 0) / nE];
    for (var k = 0; k < nE; k++) {
      var a = q[k], b = q[(k + 1) % nE], e = edges[k];
      var later = !e || (cur >= 0 && k > cur);
      var cls = 'rs-edge ' + (!e ? 'rs-edge-untested' : e.inside ? 'rs-edge-in' : 'rs-edge-out') + (k === firstFail ? ' rs-edge-first' : '') +
        (k === cur ? ' rs-edge-now' : '') + (later && e ? ' rs-edge2-later' : '');
      g.appendChild(S.line(a, b, cls));
      var m = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      var N1 = e && G.vec(e.N1);
      if (G.finite(N1) && !later) {
        var ip = G.sub(N1, G.scale(n, G.dot(N1, n)));
        var d2 = [G.dot(ip, e1), -G.dot(ip, e2)], l = Math.hypot(d2[0], d2[1]);
        if (l > 1e-12) g.appendChild(S.arrow(m, [m[0] + d2[0] / l * 15, m[1] + d2[1] / l * 15], 'rs-n1 ' + (e.inside ? 'rs-edge-in' : 'rs-edge-out'), 6));
      }
      var ox = m[0] - cen[0], oy = m[1] - cen[1], ol = Math.hypot(ox, oy) || 1;
      g.appendChild(S.text([m[0] + ox / ol * 14 - 4, m[1] + oy / ol * 14 + 4], String(k + 1), 'rs-label rs-label-small' + (k === cur ? ' rs-edge2-label' : '')));
    }
    if (p2) g.appendChild(S.point(X(p2), clamped ? 'P →' : 'P', step.inside ? 'rs-root-chosen' : 'rs-root rs-missed', 7, -7, 4));
    strip(g, 12, 192, W - 24, nE, cur, ['(P−P₀)·N₁'], function (k) {
      var e = edges[k];
      return {
        marks: [e ? (e.inside ? '✓' : '✗') : '–'],
        cls: !e ? 'rs-strip-untested' : e.inside ? 'rs-strip-in' : 'rs-strip-out',
        data: {'data-edge': String(k), 'data-inside': e ? String(!!e.inside) : 'untested'},
        title: tr(view, 'word.edge') + ' ' + (k + 1) + ': ' + (e ? F.num(e.dot) + (e.inside ? ' ✓' : ' ✗') : tr(view, 'word.untested'))
      };
    }, 74);
    var txt = cur >= 0
      ? tr(view, 'word.edge') + ' ' + (cur + 1) + '/' + nE + ': (P − P₀)·N₁ = ' + F.num(edges[cur].dot, 3) + (edges[cur].inside ? ' ✓' : ' ✗')
      : (step.inside ? '✓ ' + tr(view, 'res.inside') : '✗ ' + tr(view, 'res.outside')) + (edges.length < nE ? ' · ' + tr(view, 'word.earlyreturn') : '');
    g.appendChild(S.text([12, Hh - 12], txt, 'rs-caption'));
    return g;
  }

  RS.diagrams.polygon = function (step, view) {
    var g = S.g('rs-step rs-step-polygon');
    var T = (Array.isArray(step.vertices) ? step.vertices : []).map(G.vec);
    g.appendChild(drawPolygon(view, T, D.objectName(view, step.object), 'rs-focus'));
    var pl = step.plane || {};
    if (RS.plane && view.mode !== 'top') {
      var seg = RS.plane.sectionSegment(view, G.vec(pl.N), G.num(pl.d));
      if (seg) g.appendChild(S.line(seg.a, seg.b, 'rs-tri-plane'));
    }
    var P0 = G.vec(step.P0), V = G.vec(step.V);
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    if (G.finite(P0) && G.finite(V) && !view.inPlane(P0, V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
    var P = G.vec(step.P);
    if (G.finite(P)) g.appendChild(D.point(view, P, 'P', step.hit ? 'rs-root-chosen' : (step.inside ? 'rs-root' : 'rs-root rs-missed'), 9, 17, 5.5));
    if (G.finite(P) && G.finite(G.vec(pl.N))) g.appendChild(D.vecArrow(view, P, G.vec(pl.N), 46, 'N', 'rs-vec-n'));
    if (!G.finite(P)) return g;
    g.appendChild(step.method === 'crossings' ? crossingsInset(view, step) : edgesInset(view, step));
    return g;
  };

  RS.formulas.polygon = function (step, ctx) {
    var f = F.formula, out = [];
    var pl = step.plane || {};
    var v = Object.assign({}, pl, {P: step.P});
    if (pl.t === null || pl.t === undefined) {
      out.push({node: f(ctx.t('word.parallel'), v), tone: 'miss'});
      return out;
    }
    out.push(f('t = −(P_0·N + d) / (V·N) = −({P0dotN} + {d}) / {VdotN} = {t}', v));
    out.push(f('P = P_0 + tV = {P}', v));
    var edges = edgesOf(step), cur = typeof ctx.sub === 'number' ? ctx.sub : -1;
    var n = Array.isArray(step.vertices) ? step.vertices.length : edges.length;
    if (step.method === 'crossings') {
      out.push({node: f(ctx.t('word.method.crossings') + ' ' + step.drop_axis + ':  P → {P2d}', step), tone: 'note'});
      edges.forEach(function (e, k) {
        var line = f(ctx.t('word.edge') + ' ' + (k + 1) + ':  {A} → {B}   ' + (e.crossed ? '× ' + ctx.t('word.crossed') : '· ' + ctx.t('word.notcrossed')) +
          ',  ' + ctx.t('word.parity') + ' ' + ctx.t(e.parity ? 'word.odd' : 'word.even'), e);
        out.push({node: line, tone: k === cur ? 'cur' : (e.crossed ? 'ok' : '')});
      });
    } else {
      out.push({node: f(ctx.t('word.method.edges'), step), tone: 'note'});
      edges.forEach(function (e, k) {
        var a = String(k + 1), b = String((k + 1) % n + 1);
        var line = f(ctx.t('word.edge') + ' ' + a + ':  N_1 = (T_' + b + ' − P_0) × (T_' + a + ' − P_0) / |…| = {N1};  (P − P_0)·N_1 = {dot}  ' + (e.inside ? '✓' : '✗'), e);
        out.push({node: line, tone: k === cur ? 'cur' : (e.inside ? 'ok' : 'bad')});
      });
      if (edges.length < n) out.push({node: f('↳ ' + ctx.t('word.earlyreturn.long'), step), tone: 'note'});
    }
    var name = {text: ctx.objectName(step.object)};
    out.push({node: f('→  ' + (step.inside ? ctx.t('res.inside') : ctx.t('res.outside')) + (step.hit ? ', ' + ctx.t('res.hit') + ' {name}' : ''), {name: name}), tone: step.hit ? 'hit' : 'miss'});
    return out;
  };
})(window.RS = window.RS || {});
