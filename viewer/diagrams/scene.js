/* diagrams/scene.js: the lecture's FindIntersection loop.
 *   scene.intersect  one ray against the scene: t_min..t_max, the candidates, the result;
 *   scene.closest    one candidate: every candidate's t so far marked on the ray, and
 *                    min_t moving (its earlier value from the previous candidate of the
 *                    same loop; the step's own fields are the truth). */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.scene.intersect': {pt: 'Interseção com a cena', en: 'Intersecting the scene'},
    'kind.scene.intersect.shadow': {pt: 'Raio de sombra', en: 'Shadow ray'},
    'kind.scene.closest': {pt: 'Interseção mais próxima (min_t)', en: 'Closest hit so far (min_t)'},
    'explain.scene.intersect': {pt: 'FindIntersection: testa cada objeto e guarda o menor t (min\\_t) entre t_{min} e t_{max}.',
                                en: 'FindIntersection: test every object and keep the smallest t (min\\_t) between t_{min} and t_{max}.'},
    'explain.scene.intersect.shadow': {pt: 'Raio de sombra de P para a luz: qualquer objeto com t_{min} < t < t_{max} (a distância à luz) tapa a luz.',
                                       en: 'Shadow ray from P toward the light: any object with t_{min} < t < t_{max} (the distance to the light) blocks it.'},
    'explain.scene.closest': {pt: 'No ciclo de FindIntersection: o candidato só é aceito se t_{min} < t < min\\_t, e então min\\_t = t.',
                              en: 'Inside FindIntersection’s loop: a candidate is accepted only when t_{min} < t < min\\_t, and then min\\_t = t.'},
    'word.lit': {pt: 'iluminado', en: 'lit'},
    'word.candidates': {pt: 'candidatos', en: 'candidates'},
    'word.previous': {pt: 'anterior', en: 'previous'}
  });

  var MAX_LABELLED = 12;

  /* The loop a step belongs to: its nearest scene.intersect ancestor (the parent, or
   * an accelerator's bounds.visit / bvh.node in between), or null. */
  function loopOf(ix, step) {
    if (!ix || !ix.loop) return ix && step.parent !== null && step.parent !== undefined ? ix.byId(step.parent) : null;
    var p = ix.pos(step.id);
    return p >= 0 && ix.loop[p] >= 0 ? ix.steps[ix.loop[p]] : null;
  }
  /* The ray a step of the loop is about: its loop's, else the step's own (or the
   * test step just before it). */
  function loopRay(step, view) {
    var ix = view.ix;
    var parent = loopOf(ix, step);
    var src = parent && G.vec(parent.P0) && G.vec(parent.V) ? parent : null;
    if (!src && G.vec(step.P0) && G.vec(step.V)) src = step;
    if (!src && ix) {
      var pos = ix.pos(step.id);
      for (var k = pos - 1; k >= 0 && k > pos - 4; k--) {
        var s = ix.steps[k];
        if (s && G.vec(s.P0) && G.vec(s.V)) { src = s; break; }
      }
    }
    return src ? {P0: G.vec(src.P0), V: G.vec(src.V), tmin: G.num(src.t_min), tmax: G.num(src.t_max), parent: parent} : null;
  }

  /* A flag across the ray at t: a pole with a pennant and a label. */
  function flag(view, P0, V, t, label, cls) {
    var g = S.g('rs-flag ' + (cls || ''));
    var p = view.pt(G.rayAt(P0, V, t));
    var d = view.dir2(V), l = Math.hypot(d[0], d[1]) || 1;
    var nx = -d[1] / l, ny = d[0] / l;
    if (ny > 0) { nx = -nx; ny = -ny; }   /* the pole points up the screen */
    var top = [p[0] + nx * 30, p[1] + ny * 30];
    g.appendChild(S.line(p, top, 'rs-flag-pole'));
    var ux = d[0] / l, uy = d[1] / l;
    g.appendChild(S.poly([top, [top[0] + ux * 14 - nx * 5, top[1] + uy * 14 - ny * 5], [top[0] - nx * 10, top[1] - ny * 10]], true, 'rs-flag-cloth'));
    if (label) {
      var t2 = Array.isArray(label) ? S.rich([top[0] + 4, top[1] - 6], label, 'rs-label rs-label-flag') : S.text([top[0] + 4, top[1] - 6], label, 'rs-label rs-label-flag');
      g.appendChild(t2);
    }
    return g;
  }

  /* Ticks for many candidates: one path, one tick per pixel column at most. */
  function candidateTicks(view, P0, V, list, cls, at) {
    var dv = view.dir2(V), l = Math.hypot(dv[0], dv[1]) || 1, nx = -dv[1] / l * 6, ny = dv[0] / l * 6;
    /* The projection is affine in t: one point and one direction give them all. */
    var a = view.pt(P0), b = view.pt(G.add(P0, V)), dx = b[0] - a[0], dy = b[1] - a[1];
    /* One tick per pixel along the ray's main screen axis, and only on screen. */
    var alongX = Math.abs(dx) >= Math.abs(dy);
    var span = alongX ? view.width : view.height;
    var seen = new Uint8Array(Math.max(1, Math.ceil(span)) + 1);
    var parts = [];
    for (var i = 0; i < list.length; i++) {
      var s = at ? at(i) : list[i];
      var t = s ? s.t : null;
      if (typeof t !== 'number' || t < 0) continue;
      var px = a[0] + dx * t, py = a[1] + dy * t;
      if (px < 0 || py < 0 || px > view.width || py > view.height) continue;
      var key = Math.round(alongX ? px : py);
      if (seen[key]) continue;
      seen[key] = 1;
      parts.push('M' + S.f(px - nx) + ' ' + S.f(py - ny) + 'L' + S.f(px + nx) + ' ' + S.f(py + ny));
    }
    return parts.length ? S.path(parts.join(''), cls) : null;
  }

  D.flag = flag;
  D.loopRay = loopRay;
  D.loopOf = loopOf;

  RS.diagrams['scene.intersect'] = function (step, view) {
    var shadow = step.purpose === 'shadow';
    var g = S.g('rs-step rs-step-intersect' + (shadow ? ' rs-shadow' : ''));
    var P0 = G.vec(step.P0), V = G.vec(step.V);
    if (!G.finite(P0) || !G.finite(V)) return g;
    var tmin = G.num(step.t_min), tmax = G.num(step.t_max), t = G.num(step.t);
    if (isFinite(t)) g.appendChild(D.focusObject(view, step.object));
    g.appendChild(D.ray(view, P0, V, {cls: shadow ? 'rs-ray-shadow' : 'rs-ray-active', tmax: isFinite(tmax) ? tmax : undefined, ticks: true}));
    if (!view.inPlane(P0, V)) g.appendChild(D.caption(view, RS.i18n.t('view.rayoff', view.lang), 1));
    if (shadow) g.appendChild(D.point(view, P0, 'P', 'rs-origin', -16, -9, 4.5));
    if (isFinite(tmax)) g.appendChild(D.tMark(view, P0, V, tmax, ['t', {sub: 'max'}], 'rs-tmax', -1, 9));
    var kids = view.ix ? view.ix.closestOf(step.id) : [];
    var tk = candidateTicks(view, P0, V, {length: kids.length, get: null}, 'rs-cand-ticks', function (i) { return view.ix.steps[kids[i]]; });
    if (tk) g.appendChild(tk);
    if (isFinite(t)) {
      var H = G.rayAt(P0, V, t);
      g.appendChild(D.point(view, H, '', 'rs-root-chosen', 0, 0, 5.5));
      g.appendChild(flag(view, P0, V, t, ['min_t = ' + F.num(t)], 'rs-flag-now'));
    }
    return g;
  };

  RS.formulas['scene.intersect'] = function (step, ctx) {
    var f = F.formula, out = [];
    var shadow = step.purpose === 'shadow';
    out.push(f('P(t) = P_0 + tV = {P0} + t {V},   t_{min} = {t_min} < t < t_{max} = {t_max}', step));
    out.push(f('min\\_t = t_{max};  ' + (ctx.lang === 'pt' ? 'para cada objeto: se t_{min} < t < min\\_t então min\\_t = t' : 'for each object: if t_{min} < t < min\\_t then min\\_t = t'), step));
    var n = ctx.ix ? ctx.ix.closestOf(step.id).length : 0;
    if (n) out.push(f(n + ' ' + ctx.t('word.candidates'), step));
    if (step.t === null || step.t === undefined) {
      out.push({node: f('→  ' + ctx.t('word.nothing') + (shadow ? ': ' + ctx.t('word.lit') : ''), step), tone: shadow ? 'hit' : 'miss'});
    } else {
      var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
      out.push({node: f('→  {name},  t = {t}' + (shadow ? ': ' + ctx.t('word.shadowed') : ''), v), tone: shadow ? 'miss' : 'hit'});
    }
    return out;
  };

  /* The candidates of the same loop before this one, and min_t before this one. */
  function loopState(step, view) {
    var ix = view.ix;
    var loop = loopOf(ix, step);
    if (!loop) return {before: {length: 0, at: function () { return null; }}, prevMin: NaN};
    var sib = ix.closestOf(loop.id);
    var pos = ix.pos(step.id);
    /* Binary search: the siblings are in step order. */
    var lo = 0, hi = sib.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (sib[mid] < pos) lo = mid + 1; else hi = mid; }
    var before = {length: lo, at: function (i) { return ix.steps[sib[i]]; }};
    var prevMin;
    if (lo > 0) prevMin = G.num(ix.steps[sib[lo - 1]].min_t);
    else {
      prevMin = G.num(loop.t_max);
      if (loop.t_max === undefined) prevMin = Infinity;
    }
    return {before: before, prevMin: prevMin};
  }

  RS.diagrams['scene.closest'] = function (step, view) {
    var g = S.g('rs-step rs-step-closest');
    g.appendChild(D.focusObject(view, step.object));
    var r = loopRay(step, view);
    if (!r || !G.finite(r.P0) || !G.finite(r.V)) return g;
    var shadow = r.parent && r.parent.purpose === 'shadow';
    g.appendChild(D.ray(view, r.P0, r.V, {cls: shadow ? 'rs-ray-shadow' : 'rs-ray-active', tmax: isFinite(r.tmax) ? r.tmax : undefined, ticks: true}));
    var st = loopState(step, view);
    if (st.before.length > MAX_LABELLED) {
      var tk = candidateTicks(view, r.P0, r.V, st.before, 'rs-cand-ticks', st.before.at);
      if (tk) g.appendChild(tk);
    } else {
      for (var k = 0; k < st.before.length; k++) (function (s, k) {
        var t = G.num(s.t);
        if (!isFinite(t)) return;
        var cls = 'rs-cand rs-cand-' + (s.reason || (s.accepted ? 'hit' : 'miss'));
        g.appendChild(D.tMark(view, r.P0, r.V, t, D.objectName(view, s.object), cls, k % 2 ? 1 : -1, 6));
      })(st.before.at(k), k);
    }
    var t = G.num(step.t), minT = G.num(step.min_t);
    if (isFinite(t)) {
      var P = G.rayAt(r.P0, r.V, t);
      if (t < 0) g.appendChild(D.segment(view, r.P0, P, 'rs-behind'));
      var cls = step.accepted ? 'rs-root-chosen' : 'rs-root rs-missed';
      g.appendChild(D.point(view, P, 't = ' + F.num(t), cls, 9, 18, 5.5));
    }
    if (isFinite(st.prevMin) && st.prevMin !== minT) {
      g.appendChild(flag(view, r.P0, r.V, st.prevMin, [RS.i18n.t('word.previous', view.lang)], 'rs-flag-prev'));
    }
    if (isFinite(minT)) g.appendChild(flag(view, r.P0, r.V, minT, ['min_t = ' + F.num(minT)], 'rs-flag-now'));
    else {
      var end = view.rayRange(r.P0, r.V, 0, Infinity, 0);
      if (end) g.appendChild(flag(view, r.P0, r.V, end[1] * 0.97, ['min_t = ∞'], 'rs-flag-now rs-flag-inf'));
    }
    return g;
  };

  RS.formulas['scene.closest'] = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
    var st = ctx.ix ? loopState(step, {ix: ctx.ix}) : {prevMin: NaN};
    v.prev = isFinite(st.prevMin) || st.prevMin === Infinity ? st.prevMin : null;
    out.push(f(ctx.t('word.object') + ' {name}:  t = {t},   min\\_t (' + ctx.t('word.previous') + ') = {prev}', v));
    var reason = step.reason || (step.accepted ? 'hit' : 'miss');
    var tone = step.accepted ? 'hit' : 'miss';
    var text = ctx.t('reason.' + reason);
    out.push({node: f(text + (reason === 'miss' ? ' {min_t}' : ''), v), tone: tone});
    out.push(f('min\\_t = {min_t}', v));
    return out;
  };
})(window.RS = window.RS || {});
