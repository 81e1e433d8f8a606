/* diagrams/quadric.js: cylinder, cone and ellipsoid, "similar to the sphere".
 * Each is drawn as the exact contour of its implicit solid in the drawing plane
 * (marching squares on a grid of a few pixels; in the top view, and when the plane
 * misses it, the contour of its silhouette, the minimum of the solid's function along
 * the view's normal, which is convex along any line). The steps:
 *   cylinder, cone  the closed solid, the infinite surface the quadratic solves (faint),
 *                   the roots t0 and t1 (greyed when beyond the height), the caps' hits,
 *                   an inset plot of a t² + b t + c and a table of the candidates;
 *   ellipsoid       the same without height and caps. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.candidates': {pt: 'Candidatos', en: 'Candidates'},
    'word.body': {pt: 'corpo', en: 'body'},
    'word.parallel.short': {pt: 'paralelo', en: 'parallel'},
    'word.noroots': {pt: 'sem raízes reais', en: 'no real roots'},
    'word.apex': {pt: 'vértice', en: 'apex'},
    'word.part': {pt: 'parte', en: 'part'},
    'word.noroot.quadric': {pt: 'Δ < 0: sem raízes reais, o raio falha a superfície (restam as tampas)', en: 'Δ < 0: no real roots, the ray misses the surface (the caps remain)'},
    'word.beyond': {pt: 'fora da altura', en: 'beyond the height'},
    'word.parallel.cap': {pt: 'raio paralelo à tampa', en: 'ray parallel to the cap'},
    'kind.cylinder': {pt: 'Raio–cilindro', en: 'Ray–cylinder'},
    'kind.cone': {pt: 'Raio–cone', en: 'Ray–cone'},
    'kind.ellipsoid': {pt: 'Raio–elipsoide', en: 'Ray–ellipsoid'},
    'explain.cylinder': {pt: 'Como a esfera: no referencial do cilindro (eixo A = z) o raio em x² + y² = r² dá a t² + b t + c = 0; uma raiz só conta se 0 ≤ h ≤ altura, e as tampas testam-se como plano + disco.', en: 'Like the sphere: in the cylinder’s own frame (axis A = z) the ray in x² + y² = r² gives a t² + b t + c = 0; a root only counts when 0 ≤ h ≤ height, and the caps are tested as plane + disc.'},
    'explain.cone': {pt: 'Como a esfera: no referencial do cone o raio em x² + y² = (k (h − z))², k = r / h, dá a t² + b t + c = 0; acima do vértice está o cone espelhado, por isso uma raiz só conta se 0 ≤ z ≤ h; a base é plano + disco.', en: 'Like the sphere: in the cone’s own frame the ray in x² + y² = (k (h − z))², k = r / h, gives a t² + b t + c = 0; above the apex lies the mirrored cone, so a root only counts when 0 ≤ z ≤ h; the base is plane + disc.'},
    'explain.ellipsoid': {pt: 'Dividido pelos raios, o elipsoide é a esfera unitária: P′₀ = (P₀ − C) / raios e V′ = V / raios dão a equação da esfera, com o mesmo t.', en: 'Divided by its radii the ellipsoid is the unit sphere: P′₀ = (P₀ − C) / radii and V′ = V / radii give the sphere’s equation, with the same t.'},
    'note.quadric.grazing': {pt: 'Raio rasante (Δ ≈ 0)', en: 'Grazing ray (Δ ≈ 0)'},
    'note.quadric.grazing.body': {
      pt: 'discriminante = {discriminant:.6} ≈ 0 perto de b² = {b2:.6}: o raio passa rente à superfície e suas duas raízes (quase) coincidem; aqui, no contorno, só o arredondamento decide entre acertar e falhar.',
      en: 'discriminant = {discriminant:.6} ≈ 0 next to b² = {b2:.6}: the ray grazes the surface and its two roots (nearly) coincide; rounding alone decides between a hit and a miss here, on the outline.'},
    'note.quadric.cancellation': {pt: 'b² − 4ac sem cancelamento', en: 'b² − 4ac without cancellation'},
    'note.quadric.cancellation.body': {
      pt: 'b² − 4ac calculado como está escrito dá {as_written:.6}, e não {discriminant:.6}: b² = {b2:.6} e 4ac = {four_ac:.6} coincidem em quase todos os dígitos (o olho está longe da superfície), então a diferença entre eles é quase só arredondamento. O raystep calcula o mesmo discriminante como 4a(r² − d²), com d a distância do centro à reta do raio, o que preserva os dígitos que importam.',
      en: 'b² − 4ac computed as written gives {as_written:.6}, not {discriminant:.6}: b² = {b2:.6} and 4ac = {four_ac:.6} agree in nearly all their digits (the eye is far from the surface), so their difference is mostly rounding. raystep computes the same discriminant as 4a(r² − d²), with d the distance from the centre to the ray’s line, which keeps the digits that matter.'},
    'note.quadric.beyond_height': {pt: 'Raiz fora da altura', en: 'Root beyond the height'},
    'note.quadric.beyond_height.body.cylinder': {
      pt: 'A raiz t{root} = {t:.6} encontra o cilindro infinito em h = {h:.6}, fora de 0 ≤ h ≤ altura = {height:.6}: não está no cilindro fechado e é rejeitada; um teste sem a verificação da altura a desenharia.',
      en: 'The root t{root} = {t:.6} meets the infinite cylinder at h = {h:.6}, outside 0 ≤ h ≤ height = {height:.6}: it is not on the closed cylinder and is rejected; a test without the height check would draw it.'},
    'note.quadric.beyond_height.body.cone': {
      pt: 'A raiz t{root} = {t:.6} encontra o cone duplo infinito em h = {h:.6}, fora de 0 ≤ h ≤ altura = {height:.6}: não está no cone fechado e é rejeitada; um teste sem a verificação da altura a desenharia.',
      en: 'The root t{root} = {t:.6} meets the infinite double cone at h = {h:.6}, outside 0 ≤ h ≤ height = {height:.6}: it is not on the closed cone and is rejected; a test without the height check would draw it.'},
    'note.quadric.beyond_height.body.cone_mirrored': {
      pt: 'A raiz t{root} = {t:.6} encontra o cone duplo infinito em h = {h:.6}, fora de 0 ≤ h ≤ altura = {height:.6} (acima do vértice, no cone espelhado): não está no cone fechado e é rejeitada; um teste sem a verificação da altura a desenharia.',
      en: 'The root t{root} = {t:.6} meets the infinite double cone at h = {h:.6}, outside 0 ≤ h ≤ height = {height:.6} (above the apex, on the mirrored cone): it is not on the closed cone and is rejected; a test without the height check would draw it.'},
    'note.quadric.cap_missed_by_body': {pt: 'A tampa que só o corpo não veria', en: 'A cap that the body alone would miss'},
    'note.quadric.cap_missed_by_body.body.no_body_root': {
      pt: 'A interseção está na tampa {part:word} (t = {t:.6}). Testar só a equação do corpo não a encontraria: nenhuma raiz fica dentro da altura à frente da origem. Um {what:word} fechado precisa das suas tampas.',
      en: 'The hit is on the {part:word} cap (t = {t:.6}). Testing only the body’s quadratic would miss it: no root lies within the height in front of the origin. A closed {what:word} needs its caps.'},
    'note.quadric.cap_missed_by_body.body.far_side': {
      pt: 'A interseção está na tampa {part:word} (t = {t:.6}). Testar só a equação do corpo não a encontraria e veria em seu lugar o lado distante do corpo, em t = {body_t:.6}.',
      en: 'The hit is on the {part:word} cap (t = {t:.6}). Testing only the body’s quadratic would miss it and see the far side of the body at t = {body_t:.6} instead.'},
    'note.quadric.a_zero': {pt: 'a = 0: a equação é linear', en: 'a = 0: the equation is linear'},
    'note.quadric.a_zero.body.cone': {
      pt: 'a = 0: o raio é paralelo a uma geratriz do cone, então a equação do segundo grau é só linear (o 2a da fórmula é 0): sua única raiz é t = −c/b.',
      en: 'a = 0: the ray is parallel to a line of the cone, so the quadratic is only linear (the formula’s 2a is 0): its one root is t = −c/b.'},
    'note.quadric.a_zero.body.cylinder': {
      pt: 'a = V_local.x² + V_local.y² = 0: o raio corre paralelo ao eixo, então a equação do segundo grau não tem raízes (a fórmula dividiria por 2a = 0); só as tampas podem ser atingidas.',
      en: 'a = V_local.x² + V_local.y² = 0: the ray runs parallel to the axis, so the quadratic has no roots (the formula would divide by 2a = 0); only the caps can be hit.'}
  });

  var tr = D.tr;

  /* The solid from an object or a step: {kind, solid(X), body(X) or null, lo, hi}.
   * solid < 0 inside the closed solid; body < 0 inside the infinite surface. */
  function model(src) {
    var kind = src.type || src.kind;
    if (kind === 'ellipsoid') {
      var C = G.vec(src.center), Rr = G.vec(src.radii);
      if (!G.finite(C) || !G.finite(Rr) || !(Rr[0] > 0 && Rr[1] > 0 && Rr[2] > 0)) return null;
      var m = Math.min(Rr[0], Rr[1], Rr[2]);
      return {
        kind: kind, C: C, radii: Rr, lo: G.sub(C, Rr), hi: G.add(C, Rr), body: null,
        solid: function (X) {
          var q0 = (X[0] - C[0]) / Rr[0], q1 = (X[1] - C[1]) / Rr[1], q2 = (X[2] - C[2]) / Rr[2];
          return (Math.sqrt(q0 * q0 + q1 * q1 + q2 * q2) - 1) * m;
        }
      };
    }
    var B = G.vec(src.base), A0 = G.vec(src.axis), R = G.num(src.radius), H = G.num(src.height);
    if (!G.finite(B) || !G.finite(A0) || !(G.len(A0) > 0) || !(R > 0) || !(H > 0)) return null;
    var A = G.norm(A0), T = G.rayAt(B, A, H);
    var ext = A.map(function (a) { return R * Math.sqrt(Math.max(0, 1 - a * a)); });
    var lo = [0, 1, 2].map(function (i) { return Math.min(B[i], T[i]) - ext[i]; });
    var hi = [0, 1, 2].map(function (i) { return Math.max(B[i], T[i]) + ext[i]; });
    function rh(X) {
      var r0 = X[0] - B[0], r1 = X[1] - B[1], r2 = X[2] - B[2];
      var h = r0 * A[0] + r1 * A[1] + r2 * A[2];
      return [Math.sqrt(Math.max(0, r0 * r0 + r1 * r1 + r2 * r2 - h * h)), h];
    }
    if (kind === 'cone') {
      var k = R / H;
      return {
        kind: kind, B: B, A: A, R: R, H: H, top: T, lo: lo, hi: hi,
        solid: function (X) { var q = rh(X); return Math.max(q[0] - k * (H - q[1]), -q[1]); },
        /* The double cone x² + y² = (k (h − z))²: its upper nappe is where the
         * roots beyond the height lie. */
        body: function (X) { var q = rh(X); return q[0] - k * Math.abs(H - q[1]); }
      };
    }
    return {
      kind: 'cylinder', B: B, A: A, R: R, H: H, top: T, lo: lo, hi: hi,
      solid: function (X) { var q = rh(X); return Math.max(q[0] - R, -q[1], q[1] - H); },
      body: function (X) { return rh(X)[0] - R; }
    };
  }

  /* The region of plane coordinates worth sampling for the box lo..hi, or null. */
  function region(view, lo, hi, growPx) {
    var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    G.boxCorners(lo, hi).forEach(function (C) {
      var p = view.to2(C);
      b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]);
    });
    var pad = Math.max(b.a1 - b.a0, b.b1 - b.b0) * 0.03 + view.world(2);
    var v = view.visible, g = view.world(growPx || 20);
    var r = {a0: Math.max(b.a0 - pad, v.a0 - g), a1: Math.min(b.a1 + pad, v.a1 + g),
             b0: Math.max(b.b0 - pad, v.b0 - g), b1: Math.min(b.b1 + pad, v.b1 + g)};
    return r.a1 > r.a0 && r.b1 > r.b0 ? r : null;
  }

  function grid(view, r, cellPx, max) {
    var nx = Math.max(6, Math.min(max, Math.ceil(view.len(r.a1 - r.a0) / cellPx)));
    var ny = Math.max(6, Math.min(max, Math.ceil(view.len(r.b1 - r.b0) / cellPx)));
    return [nx, ny];
  }

  /* The chains as one path; box (optional) collects their screen extent. */
  function chainsPath(view, chains, box) {
    var d = '';
    chains.forEach(function (c) {
      for (var i = 0; i < c.pts.length; i++) {
        var q = view.s2(c.pts[i]);
        d += (i ? 'L' : 'M') + S.f(q[0]) + ' ' + S.f(q[1]);
        if (box) { box.x0 = Math.min(box.x0, q[0]); box.x1 = Math.max(box.x1, q[0]); box.y0 = Math.min(box.y0, q[1]); box.y1 = Math.max(box.y1, q[1]); }
      }
      if (c.closed) d += 'Z';
    });
    return d;
  }

  /* The function f of a world point, as a function of the plane's (a, b). */
  function inPlane(view, f) {
    var fr = view.frame, Q = fr.Q, ex = fr.ex, ey = fr.ey;
    return function (a, b) {
      return f([Q[0] + a * ex[0] + b * ey[0], Q[1] + a * ex[1] + b * ey[1], Q[2] + a * ex[2] + b * ey[2]]);
    };
  }
  /* min over s of f(point + s n): the silhouette seen along the view's normal. */
  function alongNormal(view, f, lo, hi) {
    var fr = view.frame, Q = fr.Q, ex = fr.ex, ey = fr.ey, n = fr.n;
    var s0 = Infinity, s1 = -Infinity;
    G.boxCorners(lo, hi).forEach(function (C) { var s = view.off(C); s0 = Math.min(s0, s); s1 = Math.max(s1, s); });
    return function (a, b) {
      var P = [Q[0] + a * ex[0] + b * ey[0], Q[1] + a * ex[1] + b * ey[1], Q[2] + a * ex[2] + b * ey[2]];
      var at = function (s) { return f([P[0] + s * n[0], P[1] + s * n[1], P[2] + s * n[2]]); };
      var l = s0, h = s1;
      for (var i = 0; i < 22; i++) {   /* ternary search: f is convex along the line */
        var m1 = l + (h - l) / 3, m2 = h - (h - l) / 3;
        if (at(m1) < at(m2)) h = m2; else l = m1;
      }
      return at((l + h) / 2);
    };
  }

  /* The solid's outline in the view: {d, projected, box} (d may be ''; box is its
   * extent on screen). */
  function outline(view, m) {
    var box = {x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity};
    var r = region(view, m.lo, m.hi, 20);
    if (!r) return {d: '', projected: false, box: box};
    if (view.mode !== 'top') {
      var n = grid(view, r, 2.5, 170);
      var ch = G.contour(inPlane(view, m.solid), r.a0, r.a1, r.b0, r.b1, n[0], n[1]);
      if (ch.length) return {d: chainsPath(view, ch, box), projected: false, box: box};
    }
    var n2 = grid(view, r, 3.5, 110);
    var sil = G.contour(alongNormal(view, m.solid, m.lo, m.hi), r.a0, r.a1, r.b0, r.b1, n2[0], n2[1]);
    return {d: chainsPath(view, sil, box), projected: view.mode !== 'top', box: box};
  }

  function drawQuadric(view, m, name, cls) {
    var g = S.g('rs-obj rs-obj-quadric ' + (cls || ''));
    if (!m) return g;
    var o = outline(view, m);
    if (o.d) g.appendChild(S.path(o.d, 'rs-shape' + (o.projected ? ' rs-projected' : '')));
    if (name && o.d && isFinite(o.box.x0)) {
      /* The label just off the top right of the outline, like a sphere's. */
      var b = o.box, cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
      g.appendChild(S.text([cx + (b.x1 - cx) * 0.71 + 4, cy - (cy - b.y0) * 0.71 - 4], name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  ['cylinder', 'cone', 'ellipsoid'].forEach(function (kind) {
    RS.shapes[kind] = function (obj, view, cls) {
      var m = model(Object.assign({}, obj, {type: kind}));
      if (!m) return RS.shapes._generic(obj, view, cls);
      return drawQuadric(view, m, D.objectName(view, obj.id), cls);
    };
  });

  /* ---- the step ------------------------------------------------------------- */

  /* Every candidate of the step: the body's roots and the caps' plane hits. */
  function candidates(step) {
    var out = [], t = G.num(step.t);
    var roots = Array.isArray(step.roots) ? step.roots : null;
    if (roots) {
      roots.forEach(function (r, k) {
        out.push({t: G.num(r.t), name: ['t', {sub: String(k)}], k: k, root: true, h: G.num(r.h), ok: r.within !== false,
                  chosen: step.hit && step.part === 'body' && G.num(r.t) === t});
      });
    } else {
      [[step.t0, 0], [step.t1, 1]].forEach(function (r) {
        var x = G.num(r[0]);
        if (!isFinite(x) || (r[1] === 1 && x === G.num(step.t0))) return;
        out.push({t: x, name: ['t', {sub: String(r[1])}], k: r[1], root: true, ok: true, chosen: step.hit && x === t});
      });
    }
    (Array.isArray(step.caps) ? step.caps : []).forEach(function (c) {
      out.push({t: G.num(c.t), cap: c, part: c.part, ok: c.inside === true, d2: G.num(c.d2), r2: G.num(c.r2),
                chosen: step.hit && step.part === c.part && G.num(c.t) === t});
    });
    return out;
  }

  function partName(view, part) { return tr(view, 'part.' + part); }

  function candidateTable(view, step, list, slot) {
    var rows = list.map(function (c) {
      var mark = c.ok ? '✓' : '✗';
      var test;
      if (c.root && isFinite(c.h)) test = 'h = ' + F.num(c.h, 3) + (c.ok ? ' ≤ ' : ' > ') + F.num(step.height, 3);
      else if (c.root) test = tr(view, 'word.body');
      else if (isFinite(c.d2)) test = 'd² = ' + F.num(c.d2, 3) + (c.ok ? ' ≤ ' : ' > ') + 'r²';
      else test = tr(view, 'word.parallel.short');
      var cls = c.chosen ? 'rs-row-now rs-row-hit' : (c.ok ? '' : 'rs-row-off');
      return {cells: [c.root ? c.name : partName(view, c.part), isFinite(c.t) ? F.num(c.t, 4) : '—', test, mark], cls: cls};
    });
    if (!rows.length) rows.push({cells: ['Δ < 0', '', tr(view, 'word.noroots'), '✗'], cls: 'rs-row-off'});
    var h = 44 + rows.length * 17;
    var box = D.inset(view, 270, h, tr(view, 'view.candidates'), slot, 'br');
    box.g.appendChild(S.text([82, 38], 't', 'rs-caption', {'text-anchor': 'end'}));
    D.table(box.g, 12, 56, 246, [{x: 0, cls: 'rs-tcell-name'}, {x: 70, anchor: 'end'}, {x: 84}, {x: 246, anchor: 'end'}], rows, 17);
    return box.g;
  }

  function quadricStep(step, view) {
    var g = S.g('rs-step rs-step-quadric');
    var m = model(step);
    var name = D.objectName(view, step.object);
    var P0 = G.vec(step.P0), V = G.vec(step.V);
    if (m && m.body && view.mode !== 'top') {
      /* The infinite surface whose equation the quadratic solves, faint, across the view. */
      var v = view.visible, gr = view.world(30);
      var r = {a0: v.a0 - gr, a1: v.a1 + gr, b0: v.b0 - gr, b1: v.b1 + gr};
      var n = grid(view, r, 6, 200);
      var ch = G.contour(inPlane(view, m.body), r.a0, r.a1, r.b0, r.b1, n[0], n[1]);
      if (ch.length) g.appendChild(S.path(chainsPath(view, ch), 'rs-quadric-infinite'));
    }
    g.appendChild(drawQuadric(view, m, name, 'rs-focus'));
    /* The axis, B and the apex (or C), when the solid is large enough on screen to hold them. */
    var big = m && view.len(G.len(G.sub(m.hi, m.lo))) > 90;
    if (m && m.B && big) {
      g.appendChild(D.segment(view, m.B, m.top, 'rs-quadric-axis'));
      g.appendChild(D.point(view, m.B, 'B', 'rs-center', 7, 14, 3));
      if (m.kind === 'cone') g.appendChild(D.point(view, m.top, tr(view, 'word.apex'), 'rs-center', 7, -7, 3));
    } else if (m && m.C && big) {
      g.appendChild(D.point(view, m.C, 'C', 'rs-center', 7, 14, 3));
    }
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    if (!G.finite(P0) || !G.finite(V)) return g;
    if (!view.inPlane(P0, V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
    var list = candidates(step);
    var shown = list.filter(function (c) { return isFinite(c.t); }).sort(function (a, b) { return a.t - b.t; });
    shown.forEach(function (c, i) {
      var P = G.rayAt(P0, V, c.t), up = i % 2 === 0;
      var cls = c.chosen ? 'rs-root-chosen' : c.ok ? 'rs-root' : (c.root ? 'rs-root rs-beyond' : 'rs-cap-miss');
      var label = c.root ? c.name.concat(c.ok ? (c.chosen ? [' ' + partName(view, 'body') + ' ✓'] : []) : [' ✗'])
        : [partName(view, c.part) + (c.ok ? ' ✓' : ' ✗')];
      if (c.t < 0) g.appendChild(D.segment(view, P0, P, 'rs-behind'));
      g.appendChild(D.point(view, P, label, cls, up ? -10 : 8, up ? -12 : 19, c.chosen ? 5.5 : 4.5));
    });
    var disc = G.num(step.discriminant);
    if (isFinite(G.num(step.a)) && G.num(step.a) !== 0) {
      g.appendChild(D.quadraticInset(view, step, {rootCls: function (k, t) {
        var c = list.filter(function (x) { return x.root && x.t === t; })[0];
        if (!c) return 'rs-root';
        return c.chosen ? 'rs-root rs-root-chosen' : c.ok ? 'rs-root' : 'rs-root rs-beyond';
      }}));
    }
    g.appendChild(candidateTable(view, step, list, 0));
    return g;
  }

  RS.diagrams.cylinder = quadricStep;
  RS.diagrams.cone = quadricStep;
  RS.diagrams.ellipsoid = quadricStep;

  /* ---- formulas ------------------------------------------------------------- */

  function resultLine(step, ctx, f, out) {
    var v = {name: {text: ctx.objectName(step.object)}, t: step.t, part: {text: step.part ? ctx.t('part.' + step.part) : ''}};
    if (step.hit) out.push({node: f('→  t = {t}: ' + ctx.t('res.hit') + ' {name}, ' + ctx.t('word.part') + ' {part}', v), tone: 'hit'});
    else out.push({node: f('→  ' + ctx.t('res.miss') + ' {name}', v), tone: 'miss'});
  }

  function rootsLines(step, ctx, f, out) {
    var disc = G.num(step.discriminant);
    if (!(disc >= 0) && G.num(step.a) !== 0) { out.push({node: f(ctx.t('word.noroot.quadric'), step), tone: 'miss'}); return; }
    var v = Object.assign({}, step, {mb: -G.num(step.b), sq: Math.sqrt(Math.max(0, disc)), a2: 2 * G.num(step.a)});
    if (G.num(step.a) !== 0) out.push(f('t_{0,1} = (−b ∓ √Δ) / 2a = ({mb} ∓ {sq}) / {a2} = {t0}, {t1}', v));
    (Array.isArray(step.roots) ? step.roots : []).forEach(function (r, k) {
      var rv = Object.assign({}, r, {zl: G.vec(step.P0_local) ? G.vec(step.P0_local)[2] : null, vz: G.vec(step.V_local) ? G.vec(step.V_local)[2] : null, height: step.height});
      var ok = r.within !== false;
      out.push({node: f('t_' + k + ' = {t}:  h = P′_{0z} + t V′_z = {zl} + {t} · {vz} = {h}  ' + (ok ? '∈' : '∉') + ' [0, {height}]  ' + (ok ? '✓' : '✗ ' + ctx.t('word.beyond')), rv), tone: ok ? 'ok' : 'bad'});
    });
  }

  function capLines(step, ctx, f, out) {
    (Array.isArray(step.caps) ? step.caps : []).forEach(function (c) {
      var v = Object.assign({}, c, {part: {text: ctx.t('part.' + c.part)}});
      if (c.t === null || c.t === undefined) { out.push({node: f('{part}: ' + ctx.t('word.parallel.cap'), v), tone: 'bad'}); return; }
      out.push({node: f('{part}: t = {t},  d^2 = |P − C|^2 = {d2} ' + (c.inside ? '≤' : '>') + ' r^2 = {r2}  ' + (c.inside ? '✓' : '✗'), v), tone: c.inside ? 'ok' : 'bad'});
    });
  }

  RS.formulas.cylinder = function (step, ctx) {
    var f = F.formula, out = [];
    out.push(f('P′_0 = ((P_0 − B)·U, (P_0 − B)·W, (P_0 − B)·A) = {P0_local},   V′ = {V_local}', step));
    out.push(f('a = V′_x^2 + V′_y^2 = {a}', step));
    out.push(f('b = 2 (P′_{0x} V′_x + P′_{0y} V′_y) = {b}', step));
    out.push(f('c = P′_{0x}^2 + P′_{0y}^2 − r^2 = {c}', step));
    out.push(f('Δ = b^2 − 4ac = ({b})^2 − 4 · {a} · {c} = {discriminant}', step));
    rootsLines(step, ctx, f, out);
    capLines(step, ctx, f, out);
    resultLine(step, ctx, f, out);
    return out;
  };

  RS.formulas.cone = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {k2: G.num(step.k) * G.num(step.k)});
    out.push(f('P′_0 = {P0_local},   V′ = {V_local},   k = r / h = {k}', v));
    out.push(f('x^2 + y^2 = k^2 (h − z)^2:   a = V′_x^2 + V′_y^2 − k^2 V′_z^2 = {a}', v));
    out.push(f('b = 2 (P′_{0x} V′_x + P′_{0y} V′_y + k^2 (h − P′_{0z}) V′_z) = {b}', v));
    out.push(f('c = P′_{0x}^2 + P′_{0y}^2 − k^2 (h − P′_{0z})^2 = {c}', v));
    out.push(f('Δ = b^2 − 4ac = {discriminant}', v));
    rootsLines(step, ctx, f, out);
    capLines(step, ctx, f, out);
    resultLine(step, ctx, f, out);
    return out;
  };

  RS.formulas.ellipsoid = function (step, ctx) {
    var f = F.formula, out = [];
    out.push(f('P′_0 = (P_0 − C) / radii = {P0_local},   V′ = V / radii = {V_local}', step));
    out.push(f('a = V′·V′ = {a},   b = 2 P′_0·V′ = {b},   c = P′_0·P′_0 − 1 = {c}', step));
    out.push(f('Δ = b^2 − 4ac = ({b})^2 − 4 · {a} · {c} = {discriminant}', step));
    rootsLines(step, ctx, f, out);
    resultLine(step, ctx, f, out);
    return out;
  };

  RS.quadric = {model: model, outline: outline};
})(window.RS = window.RS || {});
