/* diagrams/disc.js: the disc (center C, normal N, radius r) and its step, disc.test: the
 * ray–plane test through C (t = −(P0·N + d)/(V·N), d = −N·C), then |P − C|² ≤ r².
 * The drawing plane cuts a disc along a chord of the line where the two planes meet (the
 * points of that line within r of C); the rim is drawn as its projection, dashed.
 * The step's texts live here, beside its drawing and formula. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;
  RS.diagrams = RS.diagrams || {};
  RS.formulas = RS.formulas || {};
  RS.shapes = RS.shapes || {};

  RS.kindFamilies = RS.kindFamilies || {};
  RS.kindFamilies.disc = 'plane';

  RS.i18n.add({
    'kind.disc.test': {pt: 'Raio–disco: o plano, depois |P − C|² ≤ r²', en: 'Ray–disc: the plane, then |P − C|² ≤ r²'},
    'explain.disc.test': {
      pt: 'O teste das tampas sozinho: o raio contra o plano do disco, que passa por C com normal N; depois o ponto P = P0 + tV precisa ficar a no máximo r de C, |P − C|² ≤ r² (sem raiz quadrada). Um ponto além da borda é um erro, mesmo que o plano seja atingido.',
      en: 'The caps\' test on its own: the ray against the disc\'s plane, through C with normal N; then the point P = P0 + tV must lie within r of C, |P − C|² ≤ r² (no square root needed). A point beyond the rim is a miss, even though the plane is hit.'},
    'disc.outside': {pt: 'fora da borda', en: 'beyond the rim'},
    'note.disc.on_rim': {pt: 'P na borda (no arredondamento)', en: 'P on the rim (within rounding)'},
    'note.disc.on_rim.body': {
      pt: '|P − C|² = {d2:full} e r² = {r2:full} coincidem dentro do seu arredondamento: P está na borda, e se ele conta como no disco (|P − C|² ≤ r²) é decidido pelos últimos dígitos.',
      en: '|P − C|² = {d2:full} and r² = {r2:full} agree to within their rounding: P is on the rim, and whether it counts as on the disc (|P − C|² ≤ r²) is decided by the last digits.'}
  });

  /* Two unit vectors spanning the disc's plane. */
  function basis(N) {
    var n = G.norm(N);
    var a = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    var u = G.norm(G.cross(n, a));
    return [u, G.cross(n, u)];
  }

  /* The chord the drawing plane cuts from the disc, as two 2D points of the frame, or null. */
  function chord(view, C, N, r) {
    var sec = G.planeSection(view.frame, G.norm(N), -G.dot(G.norm(N), C));
    if (!sec) return null;
    var off = G.dot(G.sub(C, view.frame.Q), view.frame.n);
    var C2 = G.to2(view.frame, C);
    var sc = (C2[0] - sec.p[0]) * sec.dir[0] + (C2[1] - sec.p[1]) * sec.dir[1];
    var foot = [sec.p[0] + sec.dir[0] * sc, sec.p[1] + sec.dir[1] * sc];
    var h2 = r * r - off * off - ((C2[0] - foot[0]) * (C2[0] - foot[0]) + (C2[1] - foot[1]) * (C2[1] - foot[1]));
    if (!(h2 > 0)) return null;
    var h = Math.sqrt(h2);
    return [[foot[0] - sec.dir[0] * h, foot[1] - sec.dir[1] * h], [foot[0] + sec.dir[0] * h, foot[1] + sec.dir[1] * h]];
  }

  function drawDisc(view, C, N, r, name, cls) {
    var g = S.g('rs-obj rs-obj-disc ' + (cls || ''));
    if (!G.finite(C) || !G.finite(N) || !(r > 0)) return g;
    var b = basis(N), rim = [];
    for (var k = 0; k < 48; k++) {
      var a = 2 * Math.PI * k / 48;
      rim.push(view.pt(G.add(C, G.add(G.scale(b[0], r * Math.cos(a)), G.scale(b[1], r * Math.sin(a))))));
    }
    /* The rim is only ever a projection: dashed, whatever the view. */
    g.appendChild(S.poly(rim, true, 'rs-shape rs-projected rs-disc-rim'));
    var cut = view.mode === 'top' ? null : chord(view, C, N, r);
    if (cut) g.appendChild(S.line(view.s2(cut[0]), view.s2(cut[1]), 'rs-shape rs-disc-chord'));
    if (name) {
      var c = view.pt(C), R = view.len(r);
      g.appendChild(S.text([c[0] + R * 0.71 + 4, c[1] - R * 0.71 - 4], name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  RS.shapes.disc = function (obj, view, cls) {
    return drawDisc(view, G.vec(obj.center), G.vec(obj.normal || obj.N), G.num(obj.radius), D.objectName(view, obj.id), cls);
  };
  RS.disc = {drawDisc: drawDisc, chord: chord};

  RS.diagrams['disc.test'] = function (step, view) {
    var g = S.g('rs-step rs-step-disc');
    var C = G.vec(step.center), N = G.vec(step.N), r = G.num(step.radius);
    var P0 = G.vec(step.P0), V = G.vec(step.V), t = G.num(step.t);
    g.appendChild(drawDisc(view, C, N, r, D.objectName(view, step.object), 'rs-focus'));
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    if (!G.finite(P0) || !G.finite(V) || !G.finite(N) || !G.finite(C)) return g;
    g.appendChild(D.point(view, C, 'C', 'rs-centre', -14, -8, 3.5));
    if (isFinite(t)) {
      var P = G.rayAt(P0, V, t);
      if (t < 0) g.appendChild(D.segment(view, P0, P, 'rs-behind'));
      g.appendChild(D.dimension(view, P0, P, 't = ' + F.num(t), 'rs-measure', -18));
      /* |P − C|, the distance the test squares and compares with r. */
      g.appendChild(D.segment(view, C, P, 'rs-measure rs-disc-distance'));
      g.appendChild(D.point(view, P, 'P', step.hit ? 'rs-root-chosen' : 'rs-root rs-missed', 9, 17, 5.5));
    }
    g.appendChild(D.vecArrow(view, C, G.norm(N), 48, 'N', 'rs-vec-n'));
    return g;
  };

  RS.formulas['disc.test'] = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
    out.push(f('d = −N·C = {d}', v));
    out.push(f('V·N = {V}·{N} = {VdotN}', v));
    if (step.t === null || step.t === undefined) {
      out.push({node: f(ctx.t('word.parallel'), v), tone: 'miss'});
      return out;
    }
    out.push(f('t = −(P_0·N + d) / (V·N) = −({P0dotN} + {d}) / {VdotN} = {t}', v));
    if (step.P) out.push(f('P = P_0 + tV = {P}', v));
    if (typeof step.d2 === 'number') {
      var cmp = step.inside ? '≤' : '>';
      out.push(f('|P − C|² = {d2} ' + cmp + ' r² = {r2}', v));
    }
    var why = step.hit ? '' : step.reason === 'outside' ? '  (' + ctx.t('disc.outside') + ')' :
      step.reason === 'behind' ? '  (' + ctx.t('word.behindEye') + ')' : '';
    out.push({node: f('→  ' + (step.hit ? ctx.t('res.hit') : ctx.t('res.miss')) + ' {name}' + why, v), tone: step.hit ? 'hit' : 'miss'});
    return out;
  };
})(window.RS = window.RS || {});
