/* diagrams/sphere.js: a sphere's exact cross-section with the drawing plane, and the
 * lecture's two ray–sphere tests:
 *   sphere.algebraic  the roots t0, t1 on the ray, and an inset plot of a t² + b t + c;
 *   sphere.geometric  O, L, t_ca, d and t_hc drawn as labelled segments. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.offplane': {pt: 'O está a {d} do plano do desenho: d e r aparecem projetados', en: 'O lies {d} off the drawing plane: d and r are drawn projected'},
    'view.quadratic': {pt: 'f(t) = a t² + b t + c', en: 'f(t) = a t² + b t + c'},
    'view.offplane.slice': {pt: 'O está a {d} do plano do desenho: o círculo é o corte da esfera', en: 'O lies {d} off the drawing plane: the circle is the sphere’s slice'},
    'view.offplane.nocut': {pt: 'O está a {d} do plano do desenho, mais que r = {r}: o plano não corta a esfera; o contorno tracejado é só a projeção', en: 'O lies {d} off the drawing plane, more than r = {r}: the plane does not cut the sphere; the dashed outline is only its projection'},
    'view.geoPlane': {pt: 'Plano de P₀, V, O (medidas reais)', en: 'Plane of P₀, V, O (true lengths)'},
    'kind.sphere.algebraic': {pt: 'Raio–esfera: método algébrico', en: 'Ray–sphere: algebraic method'},
    'kind.sphere.geometric': {pt: 'Raio–esfera: método geométrico', en: 'Ray–sphere: geometric method'},
    'explain.sphere.algebraic': {pt: 'Substituir P = P₀ + tV em |P − O|² − r² = 0 dá a t² + b t + c = 0; as raízes são as interseções.',
                                 en: 'Substituting P = P₀ + tV into |P − O|² − r² = 0 gives a t² + b t + c = 0; its roots are the hits.'},
    'explain.sphere.geometric': {pt: 'L vai de P₀ ao centro O; t_{ca} é a projeção de L em V, d a distância de O ao raio e t_{hc} metade da corda.',
                                 en: 'L runs from P₀ to the centre O; t_{ca} is L projected on V, d the distance from O to the ray and t_{hc} half the chord.'},
    'word.noroot': {pt: 'Δ < 0: sem raízes reais, o raio falha a esfera', en: 'Δ < 0: no real roots, the ray misses the sphere'},
    'word.exit.tca': {pt: 't_{ca} < 0 e P₀ fora da esfera: a esfera está atrás, falha', en: 't_{ca} < 0 and P₀ outside: the sphere is behind, miss'},
    'word.exit.d2': {pt: 'd² > r²: o raio passa ao lado, falha', en: 'd² > r²: the ray passes beside it, miss'},
    'note.sphere.t_ca_negative_inside': {pt: 't_ca < 0 com a origem dentro da esfera', en: 't_ca < 0 with the origin inside the sphere'},
    'note.sphere.t_ca_negative_inside.body': {
      pt: 't_ca = {t_ca:.6} < 0, mas a origem está dentro da esfera (|L|² = {L2:.6} < r² = {r2:.6}): a saída antecipada da aula, "if (t_ca < 0) return 0", perderia a interseção aqui; o raystep continua e toma a raiz distante t1.',
      en: 't_ca = {t_ca:.6} < 0, but the origin is inside the sphere (|L|² = {L2:.6} < r² = {r2:.6}): the lecture’s early-out "if (t_ca < 0) return 0" would miss here; raystep goes on and takes the far root t1.'},
    'note.sphere.cancellation': {pt: 'd² sem cancelamento', en: 'd² without cancellation'},
    'note.sphere.cancellation.body': {
      pt: 'L·L − t_ca² calculado como está escrito dá {as_written:.6}, e não d² = {d2:.6}: L·L = {L2:.6} e t_ca² coincidem em quase todos os dígitos (o olho está longe da esfera), então a diferença entre eles é quase só arredondamento. O raystep calcula d² como |L − t_ca·V|², o quadrado do comprimento da perpendicular do raio até O: o mesmo número, com os dígitos que importam.',
      en: 'L·L − t_ca² computed as written gives {as_written:.6}, not d² = {d2:.6}: L·L = {L2:.6} and t_ca² agree in nearly all their digits (the eye is far from the sphere), so their difference is mostly rounding. raystep computes d² as |L − t_ca·V|², the squared length of the perpendicular from the ray to O, the same number with the digits that matter.'}
  });

  function drawSphere(view, O, r, name, cls) {
    var g = S.g('rs-obj rs-obj-sphere ' + (cls || ''));
    if (!G.finite(O) || !(r > 0)) return g;
    var c, rr, projected = false;
    var sec = view.mode === 'top' ? null : G.sphereSection(view.frame, O, r);
    if (view.mode === 'top') { c = view.to2(O); rr = r; }
    else if (sec) { c = sec.c; rr = sec.r; }
    else { c = view.to2(O); rr = r; projected = true; }
    var sc = view.s2(c), R = view.len(rr);
    g.appendChild(S.circle(sc, R, projected ? 'rs-shape rs-projected' : 'rs-shape'));
    if (sec && Math.abs(sec.off) > 1e-9 && /rs-focus/.test(cls || '')) {
      /* The silhouette, for a sense of the whole sphere behind its slice. */
      g.appendChild(S.circle(view.s2(view.to2(O)), view.len(r), 'rs-silhouette'));
    }
    if (name) {
      var RL = sec && /rs-focus/.test(cls || '') ? Math.max(R, view.len(r)) : R;
      var p = [sc[0] + RL * 0.71 + 4, sc[1] - RL * 0.71 - 4];
      /* An outline the plane does not cut says so (D.object adds "projected"). */
      g.appendChild(S.text(p, name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  RS.shapes.sphere = function (obj, view, cls) {
    return drawSphere(view, G.vec(obj.center), G.num(obj.radius), D.objectName(view, obj.id), cls);
  };

  /* The note under a sphere whose centre is off the drawing plane: the circle is its
   * slice when the plane cuts it (|off| < r), else the plane misses the sphere and
   * its outline is only projected. */
  function offPlaneCaption(view, g, O, key, r) {
    if (view.mode === 'top' || !G.finite(O)) return;
    var off = view.off(O);
    if (Math.abs(off) > view.world(1.5)) {
      var k = key === 'view.offplane.slice' && !(Math.abs(off) < r) ? 'view.offplane.nocut' : key || 'view.offplane';
      g.appendChild(D.caption(view, RS.i18n.t(k, view.lang).replace('{d}', F.num(Math.abs(off))).replace('{r}', F.num(r)), 1));
    }
  }

  /* A miss: where the ray passes closest to O (t = −b / 2a for a unit-free quadratic;
   * the foot of O on the line), with the distance d beside it, so that d > r shows. */
  function closestApproach(view, g, P0, V, O, r) {
    if (!G.finite(P0) || !G.finite(V) || !G.finite(O)) return;
    var t = G.dot(G.sub(O, P0), V) / G.dot(V, V);
    var F0 = G.rayAt(P0, V, t);
    var d = G.len(G.sub(O, F0));
    g.appendChild(D.segment(view, O, F0, 'rs-measure rs-closest-approach'));
    /* A gap too thin to see at this scale gets a close-up: the ray and the section
     * around the closest approach, magnified until d − r is some 24 px. */
    var gapPx = view.len(Math.abs(d - r));
    if (gapPx < 8 && view.mode !== 'top' && Math.abs(d - r) > 0) {
      var w = 210, h = 130, half = Math.max(Math.abs(d - r) * 4, 1e-12);
      var box = D.inset(view, w, h, RS.i18n.t('view.closeup', view.lang) + ' ×' + F.num(view.len(1) ? (w / (4 * half)) / view.len(1) : 1, 3), 0, 'br');
      var c2 = view.to2(F0), o2 = view.to2(O);
      var v2 = new G.View(view.frame, {width: w, height: h, bounds: {a0: c2[0] - half * 2, a1: c2[0] + half * 2, b0: c2[1] - half, b1: c2[1] + half}, pad: 0, margin: [30, 8, 8, 8]});
      var cg = S.g('rs-detail');
      var sec = G.sphereSection(view.frame, O, r);
      if (sec) {
        /* Only the arc near the closest approach: the whole circle would reach far
         * beyond the card at this magnification. */
        var a0 = Math.atan2(c2[1] - sec.c[1], c2[0] - sec.c[0]), span = 1.8 * half / sec.r, arc = [];
        for (var k = -24; k <= 24; k++) {
          var a = a0 + span * k / 24;
          arc.push(v2.s2([sec.c[0] + sec.r * Math.cos(a), sec.c[1] + sec.r * Math.sin(a)]));
        }
        cg.appendChild(S.g('rs-obj rs-focus', [S.poly(arc, false, 'rs-shape rs-closeup-arc')]));
      }
      var rr = v2.rayRange(P0, V, 0, Infinity, 0);
      if (rr) cg.appendChild(S.g('rs-ray rs-ray-active', [S.line(v2.pt(G.rayAt(P0, V, Math.max(rr[0], t - 4 * half * G.len(V) / G.dot(V, V)))), v2.pt(G.rayAt(P0, V, Math.min(rr[1], t + 4 * half * G.len(V) / G.dot(V, V)))), 'rs-ray-line')]));
      var gq = v2.pt(F0), oq = v2.s2(o2);
      var dir = [oq[0] - gq[0], oq[1] - gq[1]], dl = Math.hypot(dir[0], dir[1]) || 1;
      cg.appendChild(S.line(gq, [gq[0] + dir[0] / dl * v2.len(Math.abs(d - r)), gq[1] + dir[1] / dl * v2.len(Math.abs(d - r))], 'rs-measure rs-closest-approach'));
      cg.appendChild(S.text([10, h - 10], 'd − r = ' + F.num(d - r, 3), 'rs-caption'));
      box.g.appendChild(cg);
      g.appendChild(box.g);
    }
    g.appendChild(D.point(view, F0, 'd = ' + F.num(d, 5) + (d > r ? ' > r = ' : ' ≤ r = ') + F.num(r, 5), 'rs-root rs-missed rs-closest', 8, -10, 3.5));
  }
  D.closestApproach = closestApproach;

  /* ---- sphere.algebraic ----------------------------------------------------- */

  /* opts (optional, for the other quadrics): slot (px below the top), rootCls(k, t)
   * giving each root's class ('rs-root', 'rs-root rs-root-chosen', 'rs-root rs-beyond'). */
  function quadraticInset(view, step, opts) {
    opts = opts || {};
    var a = G.num(step.a), b = G.num(step.b), c = G.num(step.c);
    var t0 = G.num(step.t0), t1 = G.num(step.t1);
    var box = D.inset(view, 240, 178, RS.i18n.t('view.quadratic', view.lang), opts.slot);
    if (!(isFinite(a) && isFinite(b) && isFinite(c)) || a === 0) return box.g;
    var vertex = -b / (2 * a);
    var lo, hi;
    if (isFinite(t0) && isFinite(t1)) {
      var span = Math.max(t1 - t0, 1e-6);
      lo = Math.min(t0 - span * 0.6, 0 > t0 - span * 2 ? 0 : t0 - span * 0.6);
      hi = t1 + span * 0.6;
    } else {
      var w = Math.max(1, Math.sqrt(Math.abs(c / a)) * 0.35, Math.abs(vertex) * 0.25);
      lo = vertex - w; hi = vertex + w;
    }
    var fx = function (t) { return a * t * t + b * t + c; };
    var n = 64, pts = [], ymin = Math.min(0, fx(vertex)), ymax = 0;
    for (var i = 0; i <= n; i++) {
      var t = lo + (hi - lo) * i / n, y = fx(t);
      ymin = Math.min(ymin, y); ymax = Math.max(ymax, y);
      pts.push([t, y]);
    }
    if (ymax - ymin < 1e-12) ymax = ymin + 1;
    var px0 = 16, px1 = 228, py0 = 34, py1 = 150;
    var X = function (t) { return px0 + (t - lo) / (hi - lo) * (px1 - px0); };
    var Y = function (y) { return py1 - (y - ymin) / (ymax - ymin) * (py1 - py0); };
    var axisY = Y(0);
    box.g.appendChild(S.line([px0, axisY], [px1, axisY], 'rs-plot-axis'));
    box.g.appendChild(S.text([px1 - 2, axisY - 5], 't', 'rs-label rs-label-small', {'text-anchor': 'end'}));
    if (lo < 0 && hi > 0) box.g.appendChild(S.line([X(0), py0], [X(0), py1], 'rs-plot-axis rs-plot-axis-v'));
    box.g.appendChild(S.poly(pts.map(function (p) { return [X(p[0]), Y(p[1])]; }), false, 'rs-plot-curve'));
    box.g.appendChild(S.line([X(vertex), axisY], [X(vertex), Y(fx(vertex))], 'rs-plot-vertex'));
    if (isFinite(t0) && isFinite(t1)) {
      [[t0, '0'], [t1, '1']].forEach(function (r, k) {
        if (k === 1 && t1 === t0 && opts.rootCls) return;
        var chosen = G.num(step.t) === r[0] && step.hit;
        var cls = opts.rootCls ? opts.rootCls(k, r[0]) : (chosen ? 'rs-root rs-root-chosen' : 'rs-root');
        box.g.appendChild(S.circle([X(r[0]), axisY], /chosen/.test(cls) ? 5 : 4, cls));
        var lbl = S.rich([X(r[0]), axisY + (k ? 16 : 16)], ['t', {sub: r[1]}, ' = ' + F.num(r[0], 3)], 'rs-label rs-label-small');
        lbl.setAttribute('text-anchor', k ? 'start' : 'end');
        box.g.appendChild(lbl);
      });
    } else {
      box.g.appendChild(S.text([px0 + 4, py0 + 14], 'Δ = ' + F.num(step.discriminant) + ' < 0: ' + RS.i18n.t('res.miss', view.lang), 'rs-label rs-label-small rs-miss-text'));
    }
    box.g.appendChild(S.text([px0, 168], 'a = ' + F.num(a, 3) + '   b = ' + F.num(b, 3) + '   c = ' + F.num(c, 3), 'rs-caption'));
    return box.g;
  }

  D.quadraticInset = quadraticInset;

  RS.diagrams['sphere.algebraic'] = function (step, view) {
    var g = S.g('rs-step rs-step-sphere');
    var O = G.vec(step.O), r = G.num(step.r), P0 = G.vec(step.P0), V = G.vec(step.V);
    g.appendChild(drawSphere(view, O, r, D.objectName(view, step.object), 'rs-focus'));
    g.appendChild(D.point(view, O, 'O', 'rs-center', 7, -7, 3));
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    var t0 = G.num(step.t0), t1 = G.num(step.t1), t = G.num(step.t);
    if (G.finite(P0) && G.finite(V) && isFinite(t0) && isFinite(t1)) {
      [[t0, '0', -1], [t1, '1', 1]].forEach(function (rt) {
        var chosen = rt[0] === t && step.hit;
        var P = G.rayAt(P0, V, rt[0]);
        g.appendChild(D.point(view, P, ['t', {sub: rt[1]}], chosen ? 'rs-root-chosen' : 'rs-root', rt[2] < 0 ? -22 : 9, rt[2] < 0 ? -9 : 17, chosen ? 5.5 : 4.5));
      });
    }
    if (!(isFinite(t0) && isFinite(t1))) closestApproach(view, g, P0, V, O, r);
    g.appendChild(quadraticInset(view, step));
    offPlaneCaption(view, g, O, 'view.offplane.slice', r);
    return g;
  };

  RS.formulas['sphere.algebraic'] = function (step, ctx) {
    var f = F.formula, out = [];
    var P0 = G.vec(step.P0), O = G.vec(step.O);
    var P0mO = P0 && O ? G.sub(P0, O) : null;
    var v = Object.assign({}, step, {P0mO: P0mO, name: {text: ctx.objectName(step.object)}});
    out.push(f('a = V·V = {V}·{V} = {a}', v));
    out.push(f('b = 2 V·(P_0 − O) = 2 · {V}·{P0mO} = {b}', v));
    out.push(f('c = |P_0 − O|^2 − r^2 = |{P0mO}|^2 − {r}^2 = {c}', v));
    out.push(f('Δ = b^2 − 4ac = ({b})^2 − 4 · {a} · {c} = {discriminant}', v));
    var disc = G.num(step.discriminant);
    if (disc >= 0) {
      v.mb = -G.num(step.b); v.sq = Math.sqrt(disc); v.a2 = 2 * G.num(step.a);
      out.push(f('t_{0,1} = (−b ∓ √Δ) / 2a = ({mb} ∓ {sq}) / {a2} = {t0}, {t1}', v));
      out.push({node: f('t = {t}  →  ' + (step.hit ? ctx.t('res.hit') : ctx.t('res.miss')) + ' {name}', v), tone: step.hit ? 'hit' : 'miss'});
    } else {
      out.push({node: f(ctx.t('word.noroot'), v), tone: 'miss'});
    }
    return out;
  };

  /* ---- sphere.geometric ----------------------------------------------------- */

  /* The geometric construction drawn in view v: L, t_ca, d (with its right angle),
   * t_hc on both sides, r, the roots, O. */
  function construction(v, step, g, full) {
    var O = G.vec(step.O), P0 = G.vec(step.P0), V = G.vec(step.V);
    var Vn = G.norm(V);
    var t_ca = G.num(step.t_ca), t_hc = G.num(step.t_hc);
    if (full) {
      g.appendChild(D.segment(v, P0, O, 'rs-L'));
      var mid = v.pt(G.lerpPoint(P0, O, 0.55));
      g.appendChild(S.text([mid[0] + 6, mid[1] - 6], 'L', 'rs-label rs-label-L'));
    }
    if (isFinite(t_ca)) {
      var C = G.rayAt(P0, Vn, t_ca);
      var above = v.to2(O)[1] > v.to2(C)[1];
      if (full) {
        g.appendChild(D.dimension(v, P0, C, ['t', {sub: 'ca'}], 'rs-tca', above ? -16 : 16));
        g.appendChild(D.segment(v, C, O, 'rs-d'));
        var m = v.pt(G.lerpPoint(C, O, 0.5));
        g.appendChild(S.text([m[0] + 7, m[1] + 4], 'd', 'rs-label rs-label-d'));
        var c2 = v.pt(C), vd = v.dir2(Vn), od = G.sub(v.pt(O), c2);
        var ol = Math.hypot(od[0], od[1]), vl = Math.hypot(vd[0], vd[1]);
        if (ol > 12 && vl > 1e-9) {
          var sz = 8, u = [vd[0] / vl * sz, vd[1] / vl * sz], w = [od[0] / ol * sz, od[1] / ol * sz];
          g.appendChild(S.poly([[c2[0] + u[0], c2[1] + u[1]], [c2[0] + u[0] + w[0], c2[1] + u[1] + w[1]], [c2[0] + w[0], c2[1] + w[1]]], false, 'rs-right-angle'));
        }
        g.appendChild(D.point(v, C, '', 'rs-closest', 0, 0, 3));
      }
      if (isFinite(t_hc)) {
        var A = G.rayAt(P0, Vn, t_ca - t_hc), B = G.rayAt(P0, Vn, t_ca + t_hc);
        var chosen1 = G.num(step.t) === G.num(step.t1);
        if (full) {
          var side = above ? 14 : -14;
          g.appendChild(D.dimension(v, A, C, ['t', {sub: 'hc'}], 'rs-thc', side));
          g.appendChild(D.dimension(v, C, B, ['t', {sub: 'hc'}], 'rs-thc', side));
          g.appendChild(D.segment(v, O, step.hit && chosen1 ? B : A, 'rs-r'));
        }
        g.appendChild(D.point(v, A, ['t', {sub: '0'}], step.hit && !chosen1 ? 'rs-root-chosen' : 'rs-root', -20, -9, 4.5));
        g.appendChild(D.point(v, B, ['t', {sub: '1'}], step.hit && chosen1 ? 'rs-root-chosen' : 'rs-root', 8, -9, 4.5));
      }
    }
    g.appendChild(D.point(v, O, 'O', 'rs-center', 7, 15, 3.5));
  }

  /* Inset: the construction in its own plane (through P0, containing V and O), where
   * every length is true and the circle is the sphere's great circle. */
  function geometricInset(step, view) {
    var O = G.vec(step.O), P0 = G.vec(step.P0), V = G.vec(step.V), r = G.num(step.r);
    var w = 260, hh = 200;
    var box = D.inset(view, w, hh, RS.i18n.t('view.geoPlane', view.lang));
    var ex = G.norm(V), L = G.sub(O, P0);
    var ey = G.sub(L, G.scale(ex, G.dot(L, ex)));
    if (!(G.len(ey) > 1e-9 * Math.max(1, G.len(L)))) ey = Math.abs(ex[1]) < 0.9 ? G.cross(ex, [0, 1, 0]) : G.cross(ex, [1, 0, 0]);
    ey = G.norm(ey);
    var frame = {mode: 'ray', Q: P0, ex: ex, ey: ey, n: G.cross(ex, ey)};
    var o2 = G.to2(frame, O);
    var b = {a0: Math.min(0, o2[0] - r), a1: Math.max(0, o2[0] + r), b0: Math.min(0, o2[1] - r), b1: Math.max(0, o2[1] + r)};
    var v2 = new G.View(frame, {width: w, height: hh, bounds: b, pad: 0.08, margin: [36, 26, 22, 30]});
    v2.trace = view.trace; v2.lang = view.lang;
    var g = S.g('rs-detail');
    g.appendChild(S.g('rs-obj rs-focus', [S.circle(v2.pt(O), v2.len(r), 'rs-shape')]));
    var rr = v2.rayRange(P0, ex, 0, Infinity, -6);
    if (rr) g.appendChild(S.g('rs-ray rs-ray-active', [S.arrow(v2.pt(P0), v2.pt(G.rayAt(P0, ex, rr[1])), 'rs-ray-line', 8)]));
    construction(v2, step, g, true);
    g.appendChild(D.point(v2, P0, ['P', {sub: '0'}], 'rs-eye', -8, -9, 3.5));
    box.g.appendChild(g);
    return box.g;
  }

  RS.diagrams['sphere.geometric'] = function (step, view) {
    var g = S.g('rs-step rs-step-sphere');
    var O = G.vec(step.O), r = G.num(step.r), P0 = G.vec(step.P0), V = G.vec(step.V);
    g.appendChild(drawSphere(view, O, r, D.objectName(view, step.object), 'rs-focus'));
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: false}));
    if (!G.finite(P0) || !G.finite(V) || !G.finite(O)) return g;
    /* The whole construction in the main view only when it lies in the drawing plane. */
    var planar = view.inPlane(P0, V) && Math.abs(view.off(O)) < view.world(1.5);
    construction(view, step, g, planar);
    /* In the test's own plane the main view already is that inset's picture. */
    if (!view.frame.test) g.appendChild(geometricInset(step, view));
    return g;
  };

  RS.formulas['sphere.geometric'] = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
    out.push(f('L = O − P_0 = {O} − {P0} = {L}', v));
    out.push(f('t_{ca} = L·V = {L}·{V} = {t_ca}', v));
    if (step.exit === 't_ca<0') {
      out.push({node: f(ctx.t('word.exit.tca'), v), tone: 'miss'});
      return out;
    }
    out.push(f('d^2 = L·L − t_{ca}^2 = {L2} − ({t_ca})^2 = {d2}     r^2 = {r2}', v));
    if (step.exit === 'd2>r2') {
      out.push({node: f(ctx.t('word.exit.d2'), v), tone: 'miss'});
      return out;
    }
    out.push(f('t_{hc} = √(r^2 − d^2) = √({r2} − {d2}) = {t_hc}', v));
    out.push(f('t_{0,1} = t_{ca} ∓ t_{hc} = {t_ca} ∓ {t_hc} = {t0}, {t1}', v));
    out.push({node: f('t = {t}  →  ' + (step.hit ? ctx.t('res.hit') : ctx.t('res.miss')) + ' {name}', v), tone: step.hit ? 'hit' : 'miss'});
    return out;
  };
})(window.RS = window.RS || {});
