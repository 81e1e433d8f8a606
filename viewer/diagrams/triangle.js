/* diagrams/triangle.js: a triangle as its intersection segment with the drawing plane
 * (and its projection, dashed), and the two inside tests, each with an inset drawn in
 * the triangle's own plane:
 *   triangle.edges        the three edges in order, each with its N1 side and its flag;
 *   triangle.barycentric  the sub-triangles T1 P T3 (area α) and T1 T2 P (area β). */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.triangle.plane': {pt: 'No plano do triângulo', en: 'In the triangle’s plane'},
    'kind.triangle.edges': {pt: 'Raio–triângulo: normais das arestas', en: 'Ray–triangle: edge normals'},
    'kind.triangle.barycentric': {pt: 'Raio–triângulo: áreas baricêntricas', en: 'Ray–triangle: barycentric areas'},
    'explain.triangle.edges': {pt: 'Primeiro o plano do triângulo dá P; depois, para cada aresta, o plano por P₀ e pela aresta (normal N₁): P está dentro se estiver do mesmo lado das três.',
                               en: 'First the triangle’s plane gives P; then for each edge the plane through P₀ and that edge (normal N₁): P is inside when it is on the same side of all three.'},
    'explain.triangle.barycentric': {pt: 'Primeiro o plano do triângulo dá P; depois as razões de áreas do slide, α = Área(T₁ T₂ P)/Área(T₁ T₂ T₃) e β = Área(T₁ P T₃)/Área(T₁ T₂ T₃), com P = T₁ + β(T₂ − T₁) + α(T₃ − T₁).',
                                     en: 'First the triangle’s plane gives P; then the slide’s ratios of areas, α = Area(T₁ T₂ P)/Area(T₁ T₂ T₃) and β = Area(T₁ P T₃)/Area(T₁ T₂ T₃), with P = T₁ + β(T₂ − T₁) + α(T₃ − T₁).'},
    'word.front': {pt: 'de frente', en: 'facing'},
    'word.back': {pt: 'de costas', en: 'back-facing'},
    'word.firstfail': {pt: 'o pseudo-código da aula pararia aqui', en: 'the lecture’s pseudo-code would stop here'},
    'note.triangle.back_facing': {pt: 'Triângulo de costas para o raio', en: 'Triangle facing away from the ray'},
    'note.triangle.back_facing.body': {
      pt: 'O triângulo está de costas para o raio (V·N > 0), então todo (P − P0)·N1 é negativo: o teste da aula "if ((P − P0)·N1 < 0) return FALSE" perderia esta interseção; os triângulos do raystep têm dois lados e aceitam três sinais iguais.',
      en: 'The triangle faces away from the ray (V·N > 0), so every (P − P0)·N1 is negative: the lecture’s test "if ((P − P0)·N1 < 0) return FALSE" would miss this hit; raystep’s triangles are two-sided and accept three equal signs.'},
    'note.triangle.beyond_corner': {pt: 'P além de um canto agudo', en: 'P beyond a sharp corner'},
    'note.triangle.beyond_corner.body': {
      pt: 'O teste de cada aresta só passa dentro da sua faixa de arredondamento, e P fica além da caixa limítrofe do triângulo por mais do que o próprio arredondamento de P: perto de um canto muito agudo, essas faixas se sobrepõem muito além do vértice. P não está no triângulo: não há interseção.',
      en: 'Every edge’s test passes only within its band of rounding, and P lies beyond the triangle’s bounding box by more than P’s own rounding: near a very sharp corner those bands overlap far past the vertex. P is not on the triangle: a miss.'}
  });

  function drawTriangle(view, T, name, cls) {
    var g = S.g('rs-obj rs-obj-triangle ' + (cls || ''));
    if (!T || T.length < 3 || !T.every(G.finite)) return g;
    var pts = T.map(function (P) { return view.pt(P); });
    D.flatShape(g, view, pts, function () { var sec = G.triangleSection(view.frame, T); return sec ? [sec] : []; });
    if (name) {
      var c = [(pts[0][0] + pts[1][0] + pts[2][0]) / 3, (pts[0][1] + pts[1][1] + pts[2][1]) / 3];
      var top = Math.min(pts[0][1], pts[1][1], pts[2][1]);
      g.appendChild(S.text([c[0] + 8, Math.min(c[1], top) - 8], name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  RS.shapes.triangle = function (obj, view, cls) {
    var T = (obj.vertices || []).map(G.vec);
    return drawTriangle(view, T, D.objectName(view, obj.id), cls);
  };

  /* A mesh: the trace's objects[] holds only its bounds and n_prims, so it is drawn as
   * its bounds' section (dashed) and, near the ray, the triangles whose tests appear
   * in the trace (each step carries its vertices T): their sections with the drawing
   * plane solid, their projections faint. */
  var MESH_MAX_TRIANGLES = 4000;
  /* Memo per trace (keyed by its steps array): the same input always gives the same list.
   * A trace still arriving (a page in parts, app.js) grows its steps array: the scan
   * goes on from where it stopped, so the list is the one of the whole trace's first
   * steps, as if it had been there at once. */
  var meshMemo = new WeakMap();
  function meshEntry(view, id) {
    var steps = (view.ix && view.ix.steps) || (view.trace && view.trace.steps) || [];
    var memo = meshMemo.get(steps);
    if (!memo) meshMemo.set(steps, memo = new Map());
    var m = memo.get(id);
    if (!m) memo.set(id, m = {seen: new Set(), out: [], scanned: 0, paths: null});
    if (m.scanned < steps.length && m.out.length < MESH_MAX_TRIANGLES) collectTriangles(steps, id, m);
    return m;
  }
  function collectTriangles(steps, id, m) {
    var seen = m.seen, out = m.out, i = m.scanned;
    for (; i < steps.length && out.length < MESH_MAX_TRIANGLES; i++) {
      var s = steps[i];
      if (!s || s.object !== id || (s.kind !== 'triangle.edges' && s.kind !== 'triangle.barycentric') || !Array.isArray(s.T)) continue;
      var key = JSON.stringify(s.T);
      if (seen.has(key)) continue;
      seen.add(key);
      var T = s.T.map(G.vec);
      if (T.length === 3 && T.every(G.finite)) out.push(T);
    }
    m.scanned = i;
  }

  RS.shapes.mesh = function (obj, view, cls) {
    var g = S.g('rs-obj rs-obj-mesh ' + (cls || ''));
    var b = obj.bounds || {};
    var bp = D.boxPoints(view, G.vec(b.min), G.vec(b.max));
    if (bp && bp.pts.length >= 2) g.appendChild(S.poly(bp.pts, true, 'rs-mesh-bounds'));
    var m = meshEntry(view, obj.id), tris = m.out;
    /* The paths depend only on the triangles and the view's projection (its frame, scale,
     * centre and offset): a list trace's thousands of steps on one mesh draw the same
     * paths, so they are built once per view and triangle count. */
    var key = [view.mode, view.k, view.ca, view.cb, view.cx, view.cy, tris.length].join('|');
    if (!m.paths || m.paths.frame !== view.frame || m.paths.key !== key) {
      var pj = '', sc = '';
      tris.forEach(function (T) {
        var p = T.map(function (P) { return view.pt(P); });
        pj += 'M' + S.f(p[0][0]) + ' ' + S.f(p[0][1]) + 'L' + S.f(p[1][0]) + ' ' + S.f(p[1][1]) + 'L' + S.f(p[2][0]) + ' ' + S.f(p[2][1]) + 'Z';
        if (view.mode !== 'top') {
          var s2 = G.triangleSection(view.frame, T);
          if (s2) { var a = view.s2(s2[0]), c = view.s2(s2[1]); sc += 'M' + S.f(a[0]) + ' ' + S.f(a[1]) + 'L' + S.f(c[0]) + ' ' + S.f(c[1]); }
        }
      });
      m.paths = {frame: view.frame, key: key, proj: pj, sec: sc};
    }
    var proj = m.paths.proj, sec = m.paths.sec;
    if (proj) g.appendChild(S.path(proj, 'rs-mesh-tris' + (view.mode === 'top' ? '' : ' rs-projected')));
    if (sec) g.appendChild(S.path(sec, 'rs-shape rs-mesh-section'));
    if (bp && bp.pts.length >= 2) {
      var tl = D.topLeft(bp.pts);
      var label = D.objectName(view, obj.id) + (typeof obj.n_prims === 'number' ? ' · ' + obj.n_prims + ' △' : '');
      g.appendChild(S.text([tl[0] + 6, tl[1] - 7], label, 'rs-label rs-label-obj'));
    }
    return g;
  };

  /* 2D coordinates in the triangle's plane, seen from the side N points to. */
  function planeFrame(T, N) {
    var e1 = G.norm(G.sub(T[1], T[0]));
    var n = G.finite(N) && G.len(N) > 0 ? G.norm(N) : G.norm(G.cross(G.sub(T[1], T[0]), G.sub(T[2], T[0])));
    var e2 = G.cross(n, e1);
    return {
      n: n,
      p: function (P) { var r = G.sub(P, T[0]); return [G.dot(r, e1), -G.dot(r, e2)]; },
      d: function (Dv) { return [G.dot(Dv, e1), -G.dot(Dv, e2)]; }
    };
  }

  /* The inset: the triangle T1 T2 T3 and P, fitted into a card. Returns helpers. */
  function triangleInset(view, step, title) {
    var T = (step.T || []).map(G.vec);
    var box = D.inset(view, 236, 212, title);
    if (T.length < 3 || !T.every(G.finite)) return null;
    var pl = step.plane || {};
    var fr = planeFrame(T, G.vec(pl.N));
    var t2 = T.map(fr.p);
    var P = G.vec(step.P), p2 = G.finite(P) ? fr.p(P) : null;
    var xs = t2.map(function (p) { return p[0]; }), ys = t2.map(function (p) { return p[1]; });
    var size = Math.max(Math.max.apply(null, xs) - Math.min.apply(null, xs), Math.max.apply(null, ys) - Math.min.apply(null, ys), 1e-9);
    var cx = (Math.max.apply(null, xs) + Math.min.apply(null, xs)) / 2, cy = (Math.max.apply(null, ys) + Math.min.apply(null, ys)) / 2;
    var clamped = false;
    if (p2) {
      var dx = p2[0] - cx, dy = p2[1] - cy, dist = Math.hypot(dx, dy), lim = size * 1.6;
      if (dist > lim) { p2 = [cx + dx / dist * lim, cy + dy / dist * lim]; clamped = true; }
      xs.push(p2[0]); ys.push(p2[1]);
    }
    var x0 = Math.min.apply(null, xs), x1 = Math.max.apply(null, xs), y0 = Math.min.apply(null, ys), y1 = Math.max.apply(null, ys);
    var k = Math.min(176 / Math.max(x1 - x0, 1e-9), 122 / Math.max(y1 - y0, 1e-9));
    var ox = 30 + (176 - (x1 - x0) * k) / 2, oy = 44 + (122 - (y1 - y0) * k) / 2;
    var X = function (p) { return [ox + (p[0] - x0) * k, oy + (p[1] - y0) * k]; };
    return {box: box, T: T, t2: t2.map(X), P: p2 ? X(p2) : null, clamped: clamped, fr: fr, X: X};
  }

  function vertexLabels(g, pts) {
    var c = [(pts[0][0] + pts[1][0] + pts[2][0]) / 3, (pts[0][1] + pts[1][1] + pts[2][1]) / 3];
    pts.forEach(function (p, k) {
      var dx = p[0] - c[0], dy = p[1] - c[1], l = Math.hypot(dx, dy) || 1;
      var q = [p[0] + dx / l * 13 - 6, p[1] + dy / l * 13 + 4];
      g.appendChild(S.rich(q, ['T', {sub: String(k + 1)}], 'rs-label rs-label-small'));
    });
  }

  function mainView(step, view, g) {
    var T = (step.T || []).map(G.vec);
    g.appendChild(drawTriangle(view, T, D.objectName(view, step.object), 'rs-focus'));
    var pl = step.plane || {};
    if (RS.plane && view.mode !== 'top') {
      var seg = RS.plane.sectionSegment(view, G.vec(pl.N), G.num(pl.d));
      if (seg) g.appendChild(S.line(seg.a, seg.b, 'rs-tri-plane'));
    }
    var P0 = G.vec(step.P0), V = G.vec(step.V);
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    var P = G.vec(step.P);
    if (G.finite(P)) g.appendChild(D.point(view, P, 'P', step.hit ? 'rs-root-chosen' : (step.inside ? 'rs-root' : 'rs-root rs-missed'), 9, 17, 5.5));
    if (G.finite(P) && G.finite(G.vec(pl.N))) g.appendChild(D.vecArrow(view, P, G.vec(pl.N), 46, 'N', 'rs-vec-n'));
  }

  RS.diagrams['triangle.edges'] = function (step, view) {
    var g = S.g('rs-step rs-step-triangle');
    mainView(step, view, g);
    var ins = triangleInset(view, step, RS.i18n.t('view.triangle.plane', view.lang));
    if (!ins) return g;
    var bg = ins.box.g;
    bg.appendChild(S.poly(ins.t2, true, 'rs-inset-tri'));
    var edges = Array.isArray(step.edges) ? step.edges : [];
    var firstFail = -1;
    for (var e = 0; e < edges.length; e++) if (edges[e] && edges[e].inside === false) { firstFail = e; break; }
    var c = [(ins.t2[0][0] + ins.t2[1][0] + ins.t2[2][0]) / 3, (ins.t2[0][1] + ins.t2[1][1] + ins.t2[2][1]) / 3];
    for (var k = 0; k < 3; k++) {
      var a = ins.t2[k], b = ins.t2[(k + 1) % 3], edge = edges[k];
      var ok = edge ? edge.inside === true : null;
      var cls = 'rs-edge ' + (ok === null ? '' : ok ? 'rs-edge-in' : 'rs-edge-out') + (k === firstFail ? ' rs-edge-first' : '');
      bg.appendChild(S.line(a, b, cls));
      var m = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      /* N1's side of the edge, as an arrow in the triangle's plane. */
      var N1 = edge && G.vec(edge.N1);
      if (G.finite(N1)) {
        var inPlane = G.sub(N1, G.scale(ins.fr.n, G.dot(N1, ins.fr.n)));
        var d2 = ins.fr.d(inPlane), l = Math.hypot(d2[0], d2[1]);
        if (l > 1e-12) bg.appendChild(S.arrow(m, [m[0] + d2[0] / l * 16, m[1] + d2[1] / l * 16], 'rs-n1 ' + (ok ? 'rs-edge-in' : 'rs-edge-out'), 6));
      }
      var ox = m[0] - c[0], oy = m[1] - c[1], ol = Math.hypot(ox, oy) || 1;
      var lbl = String(k + 1) + (ok === null ? '' : ok ? ' ✓' : ' ✗');
      var tx = S.text([m[0] + ox / ol * 16 - 8, m[1] + oy / ol * 16 + 4], lbl, 'rs-label rs-label-small ' + (ok ? 'rs-hit-text' : 'rs-miss-text'));
      bg.appendChild(tx);
    }
    vertexLabels(bg, ins.t2);
    if (ins.P) bg.appendChild(S.point(ins.P, ins.clamped ? 'P →' : 'P', step.inside ? 'rs-root-chosen' : 'rs-root rs-missed', 7, -7, 4));
    bg.appendChild(S.text([12, 203], (step.inside ? '✓ ' + RS.i18n.t('res.inside', view.lang) : '✗ ' + RS.i18n.t('res.outside', view.lang)) + ' · ' + RS.i18n.t(step.facing === false ? 'word.back' : 'word.front', view.lang), 'rs-caption'));
    g.appendChild(bg);
    return g;
  };

  RS.diagrams['triangle.barycentric'] = function (step, view) {
    var g = S.g('rs-step rs-step-triangle');
    mainView(step, view, g);
    var ins = triangleInset(view, step, RS.i18n.t('view.triangle.plane', view.lang));
    if (!ins) return g;
    var bg = ins.box.g, t = ins.t2;
    bg.appendChild(S.poly(t, true, 'rs-inset-tri'));
    if (ins.P && !ins.clamped) {
      var aA = G.num(step.area_alpha), aB = G.num(step.area_beta);
      /* The slide's α: Area(T1 T2 P); β: Area(T1 P T3) (dashed when the signed area is negative). */
      bg.appendChild(S.poly([t[0], t[1], ins.P], true, 'rs-sub rs-sub-alpha' + (aA < 0 ? ' rs-negative' : '')));
      bg.appendChild(S.poly([t[0], ins.P, t[2]], true, 'rs-sub rs-sub-beta' + (aB < 0 ? ' rs-negative' : '')));
      var ca = [(t[0][0] + t[1][0] + ins.P[0]) / 3, (t[0][1] + t[1][1] + ins.P[1]) / 3];
      var cb = [(t[0][0] + ins.P[0] + t[2][0]) / 3, (t[0][1] + ins.P[1] + t[2][1]) / 3];
      bg.appendChild(S.text([ca[0] - 8, ca[1] + 4], 'α', 'rs-label rs-label-alpha'));
      bg.appendChild(S.text([cb[0] - 8, cb[1] + 4], 'β', 'rs-label rs-label-beta'));
    }
    vertexLabels(bg, t);
    if (ins.P) bg.appendChild(S.point(ins.P, ins.clamped ? 'P →' : 'P', step.inside ? 'rs-root-chosen' : 'rs-root rs-missed', 7, -7, 4));
    bg.appendChild(S.text([12, 203], 'α = ' + F.num(step.alpha, 3) + '  β = ' + F.num(step.beta, 3) + '  γ = ' + F.num(step.gamma, 3), 'rs-caption'));
    g.appendChild(bg);
    return g;
  };

  function planeLines(step, ctx, out) {
    var f = F.formula;
    var pl = step.plane || {};
    var v = Object.assign({}, pl, {P: step.P, P0: step.P0, V: step.V});
    if (pl.t === null || pl.t === undefined) {
      out.push({node: f(ctx.t('word.parallel'), v), tone: 'miss'});
      return false;
    }
    out.push(f('t = −(P_0·N + d) / (V·N) = −({P0dotN} + {d}) / {VdotN} = {t}', v));
    out.push(f('P = P_0 + tV = {P}', v));
    return true;
  }

  RS.formulas['triangle.edges'] = function (step, ctx) {
    var f = F.formula, out = [];
    if (!planeLines(step, ctx, out)) return out;
    var edges = Array.isArray(step.edges) ? step.edges : [];
    var firstFail = -1;
    edges.forEach(function (e, k) {
      var a = String(k + 1), b = String((k + 1) % 3 + 1);
      var v = Object.assign({}, e);
      var line = f('' + ctx.t('word.edge') + ' ' + a + ': V_1 = T_' + a + ' − P_0,  V_2 = T_' + b + ' − P_0,  N_1 = V_2 × V_1 / |V_2 × V_1| = {N1};  (P − P_0)·N_1 = {dot}  ' + (e.inside ? '✓' : '✗'), v);
      out.push({node: line, tone: e.inside ? 'ok' : 'bad'});
      if (!e.inside && firstFail < 0) {
        firstFail = k;
        if (step.facing !== false) out.push({node: f('↳ ' + ctx.t('word.firstfail'), v), tone: 'note'});
      }
    });
    var name = {text: ctx.objectName(step.object)};
    out.push({node: f('→  ' + (step.inside ? ctx.t('res.inside') : ctx.t('res.outside')) + (step.hit ? ', ' + ctx.t('res.hit') + ' {name}' : ''), {name: name}), tone: step.hit ? 'hit' : 'miss'});
    return out;
  };

  RS.formulas['triangle.barycentric'] = function (step, ctx) {
    var f = F.formula, out = [];
    if (!planeLines(step, ctx, out)) return out;
    out.push(f('α = Area(T_1 T_2 P) / Area(T_1 T_2 T_3) = {area_alpha} / {area} = {alpha}', step));
    out.push(f('β = Area(T_1 P T_3) / Area(T_1 T_2 T_3) = {area_beta} / {area} = {beta}', step));
    out.push(f('γ = 1 − α − β = {gamma};   P = T_1 + β(T_2 − T_1) + α(T_3 − T_1)', step));
    var name = {text: ctx.objectName(step.object)};
    out.push({node: f('α ≥ 0, β ≥ 0, α + β ≤ 1  →  ' + (step.inside ? ctx.t('res.inside') : ctx.t('res.outside')) + (step.hit ? ', ' + ctx.t('res.hit') + ' {name}' : ''), {name: name}), tone: step.hit ? 'hit' : 'miss'});
    return out;
  };
})(window.RS = window.RS || {});
