/* diagrams/shade.js: GetColor at the hit: the normal N, the direction to the eye E,
 * and for each light L, the reflected R and the shadow ray (cut where a blocker
 * sits); an inset shows the colour and what each term adds. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.phong': {pt: 'No ponto P: N, E, L, R', en: 'At the hit P: N, E, L, R'},
    'view.phong.note': {pt: 'plano de N e E; L, R projetados', en: 'plane of N and E; L, R projected'},
    'kind.shade': {pt: 'Cor do ponto (GetColor)', en: 'Colour of the hit (GetColor)'},
    'explain.shade': {pt: 'Iluminação local: ambiente mais, para cada luz que não está na sombra, difusa kd(N·L) e especular ks(R·E)ⁿ.',
                      en: 'Local illumination: ambient plus, for each light not in shadow, diffuse kd(N·L) and specular ks(R·E)ⁿ.'},
    'word.behind': {pt: 'luz atrás da superfície', en: 'light behind the surface'},
    'word.blocker': {pt: 'tapada por', en: 'blocked by'},
    'word.colour': {pt: 'cor', en: 'colour'},
    'word.flipped': {pt: 'N foi invertida para o lado do raio', en: 'N was flipped to the ray’s side'}
  });

  function lightOf(view, id) {
    var ls = (view.trace && view.trace.lights) || [];
    for (var i = 0; i < ls.length; i++) if (ls[i] && (ls[i].id === id || (ls[i].id === undefined && i === id))) return ls[i];
    return ls[id] || null;
  }

  function shadowRay(view, P, Ldir, light, entry, g) {
    var ix = view.ix;
    var ss = ix && typeof entry.shadow_step === 'number' ? ix.byId(entry.shadow_step) : null;
    var tmax = ss ? G.num(ss.t_max) : NaN;
    var pos = G.vec(light && light.position);
    if (!isFinite(tmax) && G.finite(pos)) tmax = G.len(G.sub(pos, P));
    var range = view.rayRange(P, Ldir, 0, isFinite(tmax) ? tmax : Infinity, 20);
    if (!range) return;
    if (entry.shadowed && ss && isFinite(G.num(ss.t))) {
      var tb = G.num(ss.t);
      var B = G.rayAt(P, Ldir, tb);
      g.appendChild(D.segment(view, P, B, 'rs-shadow-ray rs-blocked'));
      g.appendChild(D.segment(view, B, G.rayAt(P, Ldir, range[1]), 'rs-shadow-ray rs-after-block'));
      var b = view.pt(B);
      g.appendChild(S.path('M' + S.f(b[0] - 6) + ' ' + S.f(b[1] - 6) + 'L' + S.f(b[0] + 6) + ' ' + S.f(b[1] + 6) + 'M' + S.f(b[0] + 6) + ' ' + S.f(b[1] - 6) + 'L' + S.f(b[0] - 6) + ' ' + S.f(b[1] + 6), 'rs-block-mark'));
    } else {
      g.appendChild(D.segment(view, P, G.rayAt(P, Ldir, range[1]), 'rs-shadow-ray' + (entry.facing === false ? ' rs-unused' : '')));
    }
  }

  RS.diagrams.shade = function (step, view) {
    var g = S.g('rs-step rs-step-shade');
    g.appendChild(D.focusObject(view, step.object));
    var P = G.vec(step.P), N = G.vec(step.N), E = G.vec(step.E || step.V);
    if (!G.finite(P)) return g;
    var cam = G.cameraInfo(view.trace);
    if (G.finite(cam.P0)) g.appendChild(D.segment(view, cam.P0, P, 'rs-ray-incoming'));
    var lights = Array.isArray(step.lights) ? step.lights : [];
    lights.forEach(function (entry) {
      var L = G.vec(entry && entry.L);
      if (!G.finite(L)) return;
      shadowRay(view, P, L, lightOf(view, entry.light), entry, g);
    });
    lights.forEach(function (entry) {
      var L = G.vec(entry && entry.L);
      if (!G.finite(L)) return;
      var k = String(entry.light !== undefined ? entry.light : '');
      g.appendChild(D.vecArrow(view, P, L, 62, ['L', {sub: k}], 'rs-vec-l' + (entry.shadowed || entry.facing === false ? ' rs-dim-vec' : '')));
    });
    if (G.finite(N)) g.appendChild(D.vecArrow(view, P, N, 66, 'N', 'rs-vec-n'));
    if (G.finite(E)) g.appendChild(D.vecArrow(view, P, E, 44, 'E', 'rs-vec-e'));
    g.appendChild(D.point(view, P, 'P', 'rs-root-chosen', 9, 18, 5));

    /* Inset: the lecture's picture at the hit: the surface, N up, E, and each L and R,
     * in the plane of N and E (L and R drawn projected onto it). */
    var usedH = 0;
    if (G.finite(N) && G.finite(E)) {
      var cw = 232, chh = 168;
      var cbox = D.inset(view, cw, chh, RS.i18n.t('view.phong', view.lang));
      var n = G.norm(N), e1 = G.sub(E, G.scale(n, G.dot(E, n)));
      if (!(G.len(e1) > 1e-9)) e1 = Math.abs(n[0]) < 0.9 ? G.cross(n, [1, 0, 0]) : G.cross(n, [0, 1, 0]);
      e1 = G.norm(e1);
      var o = [cw / 2, chh - 36], len = 66;
      var to2 = function (Dv) { return [o[0] + G.dot(Dv, e1) * len, o[1] - G.dot(Dv, n) * len]; };
      cbox.g.appendChild(S.rect(14, o[1], cw - 28, 12, 'rs-surface-below'));
      cbox.g.appendChild(S.line([14, o[1]], [cw - 14, o[1]], 'rs-surface'));
      var arrows = [['N', N, 'rs-vec-n']];
      arrows.push(['E', E, 'rs-vec-e']);
      lights.forEach(function (entry) {
        var k = String(entry.light !== undefined ? entry.light : '');
        if (G.finite(G.vec(entry.L))) arrows.push([['L', {sub: k}], G.vec(entry.L), 'rs-vec-l' + (entry.shadowed || entry.facing === false ? ' rs-dim-vec' : '')]);
        if (G.finite(G.vec(entry.R))) arrows.push([['R', {sub: k}], G.vec(entry.R), 'rs-vec-r']);
      });
      arrows.forEach(function (a) {
        var b = to2(G.norm(a[1]));
        var ag = S.g('rs-vec ' + a[2]);
        ag.appendChild(S.arrow(o, b, 'rs-arrow', 8));
        var dx = b[0] - o[0], dy = b[1] - o[1], l = Math.hypot(dx, dy) || 1;
        var q = [b[0] + dx / l * 10 - 5, b[1] + dy / l * 10 + 4];
        ag.appendChild(Array.isArray(a[0]) ? S.rich(q, a[0], 'rs-label rs-label-vec') : S.text(q, a[0], 'rs-label rs-label-vec'));
        cbox.g.appendChild(ag);
      });
      cbox.g.appendChild(S.circle(o, 3.5, 'rs-phong-p'));
      cbox.g.appendChild(S.text([14, chh - 8], RS.i18n.t('view.phong.note', view.lang), 'rs-caption'));
      g.appendChild(cbox.g);
      usedH = chh + 10;
    }

    /* Inset: the colour and its terms. */
    var rows = [['ambient', 'I_A·kd', step.ambient]];
    lights.forEach(function (e) {
      var k = e.light;
      if (e.diffuse) rows.push(['d' + k, RS.i18n.t('view.light', view.lang) + ' ' + k + ' kd(N·L)', e.diffuse]);
      if (e.specular) rows.push(['s' + k, RS.i18n.t('view.light', view.lang) + ' ' + k + ' ks(R·E)ⁿ', e.specular]);
      if (e.shadowed) rows.push(['x' + k, RS.i18n.t('view.light', view.lang) + ' ' + k + ': ' + RS.i18n.t('word.shadowed', view.lang), null]);
    });
    var h = 74 + rows.length * 20;
    var box = D.inset(view, 232, h, RS.i18n.t('word.colour', view.lang), usedH);
    box.g.appendChild(S.rect(12, 30, 44, 32, 'rs-swatch rs-swatch-main', {rx: 5, fill: F.srgb(step.color)}));
    box.g.appendChild(S.text([64, 44], F.vec(step.color, 3), 'rs-label rs-label-small'));
    box.g.appendChild(S.text([64, 59], 'RGB linear', 'rs-caption'));
    rows.forEach(function (r, i) {
      var y = 76 + i * 20;
      if (r[2]) box.g.appendChild(S.rect(12, y - 11, 22, 14, 'rs-swatch', {rx: 3, fill: F.srgb(r[2])}));
      else box.g.appendChild(S.text([14, y], '✗', 'rs-label rs-label-small rs-miss-text'));
      box.g.appendChild(S.text([42, y], r[1], 'rs-label rs-label-small'));
    });
    g.appendChild(box.g);
    return g;
  };

  RS.formulas.shade = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}, mat: {text: step.material === undefined ? '' : ctx.materialName ? ctx.materialName(step.material) : String(step.material)}});
    out.push(f('P = {P}  ({name}, material {mat})', v));
    out.push(f('N = {N}' + (step.flipped ? '  — ' + ctx.t('word.flipped') : ''), v));
    out.push(f('E = −V = {E}', v));
    out.push(f('I = I_A·kd + Σ_L I_L·(kd (N·L) + ks (R·E)^n),   kd = {kd},  ks = {ks},  n = {n}', v));
    out.push(f('I_A·kd = {ambient}', v));
    (Array.isArray(step.lights) ? step.lights : []).forEach(function (e) {
      var w = Object.assign({}, e, {n: step.n, k: e.light});
      out.push(f(ctx.t('view.light') + ' {k}:  L = {L},  N·L = {NdotL}', w));
      if (e.facing === false) { out.push({node: f('↳ N·L ≤ 0: ' + ctx.t('word.behind'), w), tone: 'note'}); return; }
      if (e.shadowed) {
        w.blk = {text: e.blocker !== undefined ? ctx.objectName(e.blocker) : '?'};
        out.push({node: f('↳ ' + ctx.t('word.shadowed') + ': ' + ctx.t('word.blocker') + ' {blk}', w), tone: 'miss'});
        return;
      }
      out.push(f('↳ I_L·kd·(N·L) = {diffuse}', w));
      out.push(f('↳ R = 2(N·L)N − L = {R},  R·E = {RdotE}', w));
      out.push(f('↳ I_L·ks·(R·E)^n = {specular}', w));
    });
    out.push({node: f('I = {color}', v), tone: 'hit', swatch: step.color});
    return out;
  };
})(window.RS = window.RS || {});
