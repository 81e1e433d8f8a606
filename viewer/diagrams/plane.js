/* diagrams/plane.js: a plane P·N + d = 0 as its line of intersection with the drawing
 * plane (the side N points away from is shaded), and the ray–plane step: the line, N,
 * the ray and its hit P = P0 + tV. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.noline': {pt: 'o plano é paralelo ao desenho', en: 'the plane is parallel to the drawing'},
    'kind.plane': {pt: 'Raio–plano', en: 'Ray–plane'},
    'explain.plane': {pt: 'Substituir P = P₀ + tV em P·N + d = 0 dá t = −(P₀·N + d) / (V·N).',
                      en: 'Substituting P = P₀ + tV into P·N + d = 0 gives t = −(P₀·N + d) / (V·N).'},
    'note.plane.parallel': {pt: 'Raio paralelo ao plano', en: 'Ray parallel to the plane'},
    'note.plane.parallel.body': {
      pt: 'V·N = 0: o raio é paralelo ao plano; a fórmula dividiria por zero, então o teste responde que não há interseção.',
      en: 'V·N = 0: the ray is parallel to the plane; the formula would divide by zero, so the test reports a miss.'},
    /* a triangle's, polygon's or disc's plane (src/shapes/shape.c: rs_note_parallel) */
    'note.plane.parallel.body.shape': {
      pt: 'V·N = 0: o raio é paralelo ao plano do {what:word} e não pode cruzá-lo.',
      en: 'V·N = 0: the ray is parallel to the {what:word}’s plane and cannot cross it.'},
    'note.plane.edge_on': {pt: 'Raio ao longo do plano (V·N no arredondamento)', en: 'Ray along the plane (V·N within rounding)'},
    'note.plane.edge_on.body': {
      pt: 'V·N = {VdotN:.3}, dentro do arredondamento da normal do {what:word} (4ε|V| = {tolerance:.3}): até onde os números conseguem dizer, o raio corre ao longo do plano, e o t em que o cruzaria é arredondamento. O {what:word} é visto de perfil, sem área: tomado como paralelo, não há interseção.',
      en: 'V·N = {VdotN:.3}, within the rounding of the {what:word}’s normal (4ε|V| = {tolerance:.3}): the ray runs along the plane as far as the numbers can tell, and the t where it would cross is rounding. The {what:word} is seen edge-on, with no area: taken as parallel, a miss.'}
  });

  /* The visible segment of the plane's section line, in SVG pixels, or null. */
  function sectionSegment(view, N, d) {
    if (!G.finite(N) || !isFinite(d)) return null;
    var sec = G.planeSection(view.frame, N, d);
    if (!sec) return null;
    var r = view.clip2(sec.p, sec.dir, 40);
    if (!r) return null;
    var a = [sec.p[0] + sec.dir[0] * r[0], sec.p[1] + sec.dir[1] * r[0]];
    var b = [sec.p[0] + sec.dir[0] * r[1], sec.p[1] + sec.dir[1] * r[1]];
    return {a: view.s2(a), b: view.s2(b), n2: sec.n2};
  }

  function drawPlane(view, N, d, name, cls) {
    var g = S.g('rs-obj rs-obj-plane ' + (cls || ''));
    var seg = sectionSegment(view, N, d);
    if (!seg) return g;
    /* A band on the back side (against N), so the two sides read apart. */
    var nx = seg.n2[0], ny = seg.n2[1], w = 9;
    g.appendChild(S.poly([seg.a, seg.b, [seg.b[0] - nx * w, seg.b[1] - ny * w], [seg.a[0] - nx * w, seg.a[1] - ny * w]], true, 'rs-plane-back'));
    g.appendChild(S.line(seg.a, seg.b, 'rs-shape rs-plane-line'));
    if (name) {
      /* The label near the end of the segment that is on screen. */
      var t = 0.1;
      var p = [seg.a[0] + (seg.b[0] - seg.a[0]) * t, seg.a[1] + (seg.b[1] - seg.a[1]) * t];
      var q = [Math.min(view.width - 80, Math.max(12, p[0] + nx * 12 + 6)), Math.min(view.height - 64, Math.max(40, p[1] + ny * 12 + 4))];
      g.appendChild(S.text(q, name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  RS.shapes.plane = function (obj, view, cls) {
    return drawPlane(view, G.vec(obj.normal || obj.N), G.num(obj.d), D.objectName(view, obj.id), cls);
  };
  RS.plane = {drawPlane: drawPlane, sectionSegment: sectionSegment};

  RS.diagrams.plane = function (step, view) {
    var g = S.g('rs-step rs-step-plane');
    var N = G.vec(step.N), d = G.num(step.d), P0 = G.vec(step.P0), V = G.vec(step.V), t = G.num(step.t);
    g.appendChild(drawPlane(view, N, d, D.objectName(view, step.object), 'rs-focus'));
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    if (!sectionSegment(view, N, d)) g.appendChild(D.caption(view, RS.i18n.t('view.noline', view.lang), 1));
    if (!G.finite(P0) || !G.finite(V) || !G.finite(N)) return g;
    var foot;
    if (isFinite(t)) {
      var P = G.rayAt(P0, V, t);
      if (t < 0) g.appendChild(D.segment(view, P0, P, 'rs-behind'));
      g.appendChild(D.dimension(view, P0, P, 't = ' + F.num(t), 'rs-measure', -18));
      g.appendChild(D.point(view, P, 'P', step.hit ? 'rs-root-chosen' : 'rs-root rs-missed', 9, 17, 5.5));
      foot = P;
    } else {
      foot = G.sub(P0, G.scale(N, G.dot(P0, N) + d));
    }
    g.appendChild(D.vecArrow(view, foot, N, 54, 'N', 'rs-vec-n'));
    return g;
  };

  RS.formulas.plane = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
    out.push(f('P_0·N = {P0}·{N} = {P0dotN}', v));
    out.push(f('V·N = {V}·{N} = {VdotN}', v));
    if (step.t === null || step.t === undefined) {
      out.push({node: f(ctx.t('word.parallel'), v), tone: 'miss'});
      return out;
    }
    out.push(f('t = −(P_0·N + d) / (V·N) = −({P0dotN} + {d}) / {VdotN} = {t}', v));
    var P0 = G.vec(step.P0), V = G.vec(step.V), t = G.num(step.t);
    if (P0 && V && isFinite(t)) {
      v.P = G.rayAt(P0, V, t);
      out.push(f('P = P_0 + tV = {P}', v));
    }
    out.push({node: f('→  ' + (step.hit ? ctx.t('res.hit') : ctx.t('res.miss')) + ' {name}' + (step.hit ? '' : typeof step.t === 'number' && step.t < 0 ? '  (' + ctx.t('word.behindEye') + ')' : '  (t ≤ ε)'), v), tone: step.hit ? 'hit' : 'miss'});
    return out;
  };
})(window.RS = window.RS || {});
