/* diagrams/camera.js: the camera.ray diagram (lecture: ConstructRayThroughPixel):
 * P0, the view plane segment P1–P2, the pixel's point P, the frustum, V.
 * Diagrams are pure: (step, view) in, an SVG node out; no page queries, no timers. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.cameraDetail': {pt: 'A câmera de perto', en: 'The camera, close up'},
    'view.image': {pt: 'Imagem', en: 'Image'},
    'kind.camera.ray': {pt: 'Raio através do pixel', en: 'Ray through the pixel'},
    'explain.camera.ray': {pt: 'ConstructRayThroughPixel: P₁ e P₂ são as pontas da linha do pixel no plano de visão, P é o centro do pixel e V a direção unitária de P₀ para P.',
                           en: 'ConstructRayThroughPixel: P₁ and P₂ are the ends of the pixel’s row on the view plane, P is the pixel’s centre and V the unit direction from P₀ to P.'}
  });
  var tr = D.tr, vecArrow = D.vecArrow, point = D.point, segment = D.segment, dimension = D.dimension;

  /* ---- camera.ray ---------------------------------------------------------- */

  /* Inset: the camera close up, in the same plane: P0, d, Θ, P1, P2, P and V. */
  function cameraDetail(step, view, slot) {
    var P0 = G.vec(step.P0), P1 = G.vec(step.P1), P2 = G.vec(step.P2), P = G.vec(step.P), V = G.vec(step.V);
    var towards = G.vec(step.towards), d = G.num(step.d);
    var w = 250, hh = 200;
    var box = RS.draw.inset(view, w, hh, tr(view, 'view.cameraDetail'), slot);
    var pts = [P0, P1, P2].map(function (Q) { return view.to2(Q); });
    var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    pts.forEach(function (p) { b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]); });
    var v2 = new G.View(view.frame, {width: w, height: hh, bounds: b, pad: 0.12, margin: [34, 30, 22, 34]});
    /* The quiz (quiz.js) maps a click in the close-up back to the drawing plane. */
    box.g.rsView = v2;
    var g = S.g('rs-detail');
    /* The frustum edges, to the edge of the card. */
    [P1, P2].forEach(function (Pk) {
      var D = G.sub(Pk, P0), r = v2.rayRange(P0, D, 0, Infinity, -4);
      if (r) g.appendChild(S.line(v2.pt(P0), v2.pt(G.rayAt(P0, D, r[1])), 'rs-frustum'));
    });
    if (G.finite(towards) && isFinite(d)) {
      var C = G.rayAt(P0, towards, d);
      g.appendChild(S.line(v2.pt(P0), v2.pt(C), 'rs-towards'));
      /* d on the side away from P2, where Θ is drawn. */
      var tc = v2.dir2(towards), p2d = G.sub(v2.pt(P2), v2.pt(P0));
      var side = (tc[0] * p2d[1] - tc[1] * p2d[0]) > 0 ? -12 : 12;
      g.appendChild(dimension(v2, P0, C, 'd', 'rs-measure', side));
      /* Θ: the angle between towards and the frustum edge through P2. */
      var a = v2.pt(P0), u = v2.dir2(towards), e = v2.dir2(G.norm(G.sub(P2, P0)));
      var ul = Math.hypot(u[0], u[1]), el = Math.hypot(e[0], e[1]);
      if (ul > 1e-9 && el > 1e-9) {
        var R = 30, s0 = [a[0] + u[0] / ul * R, a[1] + u[1] / ul * R], s1 = [a[0] + e[0] / el * R, a[1] + e[1] / el * R];
        var sweep = (u[0] * e[1] - u[1] * e[0]) > 0 ? 1 : 0;
        g.appendChild(S.path('M' + S.f(s0[0]) + ' ' + S.f(s0[1]) + 'A' + R + ' ' + R + ' 0 0 ' + sweep + ' ' + S.f(s1[0]) + ' ' + S.f(s1[1]), 'rs-angle'));
        var m = [(s0[0] + s1[0]) / 2 - a[0], (s0[1] + s1[1]) / 2 - a[1]], ml = Math.hypot(m[0], m[1]) || 1;
        g.appendChild(S.text([a[0] + m[0] / ml * (R + 11) - 4, a[1] + m[1] / ml * (R + 11) + 4], 'Θ', 'rs-label rs-label-small'));
      }
    }
    g.appendChild(S.line(v2.pt(P1), v2.pt(P2), 'rs-viewplane rs-emph'));
    if (G.finite(V)) {
      var r2 = v2.rayRange(P0, V, 0, Infinity, -4);
      if (r2) g.appendChild(S.line(v2.pt(P0), v2.pt(G.rayAt(P0, V, r2[1])), 'rs-ray-line'));
      g.appendChild(vecArrow(v2, P0, V, v2.len(G.len(G.sub(P, P0))) * 0.62, 'V', 'rs-vec-v', 0, -6));
    }
    g.appendChild(point(v2, P0, ['P', {sub: '0'}], 'rs-eye', -22, 4, 4));
    g.appendChild(point(v2, P1, ['P', {sub: '1'}], 'rs-key', 7, 14, 3.5));
    g.appendChild(point(v2, P2, ['P', {sub: '2'}], 'rs-key', 7, -6, 3.5));
    if (G.finite(P)) g.appendChild(point(v2, P, 'P', 'rs-pixel', 8, -7, 4.5));
    box.g.appendChild(g);
    return box.g;
  }

  RS.diagrams['camera.ray'] = function (step, view) {
    var g = S.g('rs-step rs-step-camera');
    var P0 = G.vec(step.P0), P1 = G.vec(step.P1), P2 = G.vec(step.P2), P = G.vec(step.P), V = G.vec(step.V);
    var towards = G.vec(step.towards), d = G.num(step.d);
    g.appendChild(RS.draw.camera(view, true));
    if (G.finite(P0) && G.finite(towards) && isFinite(d)) {
      var C = G.rayAt(P0, towards, d);
      g.appendChild(segment(view, P0, C, 'rs-towards'));
    }
    if (G.finite(P1) && G.finite(P2)) {
      g.appendChild(segment(view, P1, P2, 'rs-viewplane rs-emph'));
      g.appendChild(point(view, P1, '', 'rs-key', 0, 0, 3));
      g.appendChild(point(view, P2, '', 'rs-key', 0, 0, 3));
    }
    if (G.finite(P0) && G.finite(V)) {
      g.appendChild(RS.draw.ray(view, P0, V, {cls: 'rs-ray-primary', ticks: true}));
      g.appendChild(vecArrow(view, P0, V, Math.max(56, view.len(0.6)), 'V', 'rs-vec-v', 0, -8));
    }
    if (G.finite(P)) g.appendChild(point(view, P, '', 'rs-pixel', 0, 0, 4.5));

    /* Inset: the image, its W × H pixels, this pixel's row (P1 → P2) and the pixel. */
    var W = G.num(step.W), H = G.num(step.H), used = 0;
    if (W > 0 && H > 0) {
      var iw = 176, ih = Math.max(60, Math.min(132, iw * H / W));
      var box = RS.draw.inset(view, iw + 24, ih + 42, tr(view, 'view.image') + ' ' + W + '×' + H);
      var ox = 12, oy = 30, w = iw, h = ih;
      box.g.appendChild(S.rect(ox, oy, w, h, 'rs-image-frame'));
      var x = isFinite(G.num(step.x)) ? G.num(step.x) : G.num(step.i) + 0.5;
      var y = isFinite(G.num(step.y)) ? G.num(step.y) : G.num(step.j) + 0.5;
      var py = oy + h * y / H, px = ox + w * x / W;
      box.g.appendChild(S.line([ox, py], [ox + w, py], 'rs-image-row'));
      var cw = Math.max(3, w / W), chh = Math.max(3, h / H);
      box.g.appendChild(S.rect(px - cw / 2, py - chh / 2, cw, chh, 'rs-image-pixel'));
      var ly = py - 5 < oy + 12 ? py + 13 : py - 5;   /* the row's end labels, inside the frame */
      box.g.appendChild(S.rich([ox + 3, ly], ['P', {sub: '1'}], 'rs-label rs-label-small'));
      var p2 = S.rich([ox + w - 3, ly], ['P', {sub: '2'}], 'rs-label rs-label-small');
      p2.setAttribute('text-anchor', 'end');
      box.g.appendChild(p2);
      var below = py + 16 < oy + h - 2;
      var ijy = below ? py + (ly > py ? 28 : 16) : py - (ly < py ? 18 : 8);
      var ij = S.text([Math.min(ox + w - 50, Math.max(ox + 50, px)), ijy], '(i, j) = (' + step.i + ', ' + step.j + ')', 'rs-label rs-label-small', {'text-anchor': 'middle'});
      box.g.appendChild(ij);
      g.appendChild(box.g);
      used = ih + 42 + 10;
    }
    if (G.finite(P0) && G.finite(P1) && G.finite(P2)) g.appendChild(cameraDetail(step, view, used));
    return g;
  };

  RS.formulas['camera.ray'] = function (step) {
    var f = F.formula, G_ = G;
    var out = [];
    out.push(f('tan Φ = tan Θ · H / W = tan {theta}° · {H} / {W} = {tan_phi}', step));
    out.push(f('v = d · tan Φ · (1 − 2y / H) = {d} · {tan_phi} · (1 − 2 · {y} / {H}) = {v}', step));
    var vals = Object.assign({}, step, {dtan: G_.num(step.d) * G_.num(step.tan_theta)});
    out.push(f('P_1 = P_0 + d·towards − d·tanΘ·right + v·up′ = {P0} + {d}·{towards} − {dtan}·{right} + {v}·{up_prime} = {P1}', vals));
    out.push(f('P_2 = P_0 + d·towards + d·tanΘ·right + v·up′ = {P2}', step));
    out.push(f('P = P_1 + (x / W)·(P_2 − P_1) = {P1} + ({x} / {W})·{P2mP1} = {P}',
               Object.assign({}, step, {P2mP1: G_.vec(step.P2) && G_.vec(step.P1) ? G_.sub(G_.vec(step.P2), G_.vec(step.P1)) : null})));
    var PmP0 = G_.vec(step.P) && G_.vec(step.P0) ? G_.sub(G_.vec(step.P), G_.vec(step.P0)) : null;
    out.push(f('V = (P − P_0) / |P − P_0| = {PmP0} / {len} = {V}', Object.assign({}, step, {PmP0: PmP0, len: PmP0 ? G_.len(PmP0) : null})));
    return out;
  };
})(window.RS = window.RS || {});
