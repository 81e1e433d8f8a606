/* diagrams/bounds.js: bounding volumes, the lecture's "check the simpler shape first":
 *   bounds.test   one volume (a sphere's section circle or a box's section) and where
 *                 the ray enters it, bv_t; the batch's earlier volumes faint;
 *   bounds.sort   the volumes hit, numbered front to back on the ray, and the sorted list;
 *   bounds.visit  the list with the current entry: searched, or the break when
 *                 min_t < bv_t (min_t and bv_t side by side); what the break skips greyed.
 * Everything comes from the steps of the same batch: the bounds.test steps before its
 * bounds.sort, under the same scene.intersect. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.bounds.sorted': {pt: 'Volumes atingidos, por bv_t', en: 'Volumes hit, by bv_t'},
    'view.bounds.unbounded': {pt: 'sem volume (um plano): bv_t = 0, procura-se sempre', en: 'no volume (a plane): bv_t = 0, always searched'},
    'view.bounds.missed': {pt: 'o raio falha o volume: o seu conteúdo é ignorado', en: 'the ray misses the volume: its content is skipped'},
    'view.bounds.decision': {pt: 'if (min_t < bv_t[i]) break;', en: 'if (min_t < bv_t[i]) break;'},
    'word.searched': {pt: 'procurado', en: 'searched'},
    'word.skipped': {pt: 'ignorado', en: 'skipped'},
    'word.volumes': {pt: 'volumes', en: 'volumes'},
    'word.volume.sphere': {pt: 'Esfera limítrofe de', en: 'Bounding sphere of'},
    'word.volume.box': {pt: 'Caixa limítrofe de', en: 'Bounding box of'},
    'word.volume.unbounded': {pt: 'Sem volume limítrofe (ilimitado):', en: 'No bounding volume (unbounded):'},
    'word.always': {pt: 'procura-se sempre', en: 'always searched'},
    'word.candidate.volume': {pt: 'atingido: entra na lista a ordenar', en: 'hit: it joins the list to sort'},
    'word.volume.miss': {pt: 'o raio falha o volume: falha o conteúdo, que nem é testado', en: 'the ray misses the volume, so it misses its content, which is never tested'},
    'word.sorted': {pt: 'Ordenados por bv\\_t', en: 'Sorted by bv\\_t'},
    'word.sorted.then': {pt: 'para cada i: if (min\\_t < bv\\_t[i]) break; senão procurar no conteúdo', en: 'for each i: if (min\\_t < bv\\_t[i]) break; else search its content'},
    'word.break.why': {pt: 'todos os volumes seguintes começam depois de min\\_t, nenhum pode ter um t menor', en: 'every volume after this one starts beyond min\\_t, so none can hold a smaller t'},
    'word.search.contents': {pt: 'procurar no conteúdo de', en: 'search the content of'},
    'kind.bounds.test': {pt: 'Volume limítrofe: o raio entra?', en: 'Bounding volume: does the ray enter?'},
    'kind.bounds.sort': {pt: 'Volumes ordenados por bv_t', en: 'Volumes sorted by bv_t'},
    'kind.bounds.visit': {pt: 'Procurar no volume, ou parar', en: 'Search the volume, or break'},
    'explain.bounds.test': {pt: '“Testa primeiro a forma mais simples”: se o raio falha o volume limítrofe, falha o seu conteúdo; bv_t é onde o raio entra nele.', en: '“Check the simpler shape first”: if the ray misses the bounding volume it misses its content; bv_t is where the ray enters it.'},
    'explain.bounds.sort': {pt: 'Os volumes atingidos, ordenados por bv_t da frente para trás, para os procurar por essa ordem.', en: 'The volumes hit, sorted by bv_t front to back, to search them in that order.'},
    'explain.bounds.visit': {pt: 'Por ordem: if (min\\_t < bv\\_t[i]) break; — se já se conhece um t mais próximo do que a entrada neste volume, nenhum dos seguintes pode ser melhor; senão procura no seu conteúdo.', en: 'In order: if (min\\_t < bv\\_t[i]) break; — when a hit closer than this volume’s entry is known, none of the rest can be better; otherwise search its content.'}
  });

  var MAX_FAINT = 400;

  var tr = D.tr;

  /* The batch a bounds step belongs to: {tests: [step], sort: step|null, visits: [step]},
   * with the visits up to and including this step. */
  function batch(step, ix) {
    var out = {tests: [], sort: null, visits: []};
    if (!ix) return out;
    var pos = ix.pos(step.id), par = pos >= 0 ? ix.parent[pos] : -1;
    var sib = par >= 0 ? (ix.children[par] || []) : [];
    /* Binary search for this step among its siblings (they are in step order). */
    var lo = 0, hi = sib.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (sib[mid] < pos) lo = mid + 1; else hi = mid; }
    var i = lo;
    var kind = step.kind;
    /* The sort of this batch: this step, the one before (for visits), or the next (for tests). */
    var sortAt = -1;
    if (kind === 'bounds.sort') sortAt = i;
    else if (kind === 'bounds.visit') { for (var a = i - 1; a >= 0; a--) if (ix.steps[sib[a]].kind === 'bounds.sort') { sortAt = a; break; } }
    var end = kind === 'bounds.test' ? i : sortAt - 1;
    var k;
    for (k = end; k >= 0; k--) {
      var s = ix.steps[sib[k]];
      if (s.kind === 'bounds.sort') break;
      if (s.kind === 'bounds.test') out.tests.push(s);
    }
    out.tests.reverse();
    if (sortAt >= 0) {
      out.sort = ix.steps[sib[sortAt]];
      for (k = sortAt + 1; k <= i && k < sib.length; k++) {
        var v = ix.steps[sib[k]];
        if (v.kind === 'bounds.visit') out.visits.push(v);
      }
    }
    return out;
  }

  /* A volume as recorded by bounds.test, drawn in the view. */
  function volume(view, s, cls) {
    var g = S.g('rs-volume ' + (cls || ''), null, {'data-obj': String(s.object)});
    if (s.volume === 'sphere') {
      var O = G.vec(s.center), r = G.num(s.radius);
      if (!G.finite(O) || !(r > 0)) return g;
      var sec = view.mode === 'top' ? null : G.sphereSection(view.frame, O, r);
      var c = sec ? sec.c : view.to2(O), rr = sec ? sec.r : r;
      g.appendChild(S.circle(view.s2(c), view.len(rr), 'rs-volume-shape' + (!sec && view.mode !== 'top' ? ' rs-projected' : '')));
      g.labelAt = [view.s2(c)[0] + view.len(rr) * 0.71, view.s2(c)[1] - view.len(rr) * 0.71];
    } else if (s.volume === 'box') {
      var b = D.boxPoints(view, G.vec(s.min), G.vec(s.max));
      if (!b || b.pts.length < 2) return g;
      g.appendChild(S.poly(b.pts, true, 'rs-volume-shape' + (b.projected ? ' rs-projected' : '')));
      g.labelAt = D.topLeft(b.pts);
    }
    return g;
  }

  function rayOf(step, view) { return D.loopRay(step, view); }

  /* The tests' volumes, faint, those hit with their bv_t ticked. */
  function faintVolumes(view, tests, except, g) {
    var n = Math.min(tests.length, MAX_FAINT);
    for (var i = 0; i < n; i++) {
      var s = tests[i];
      if (except && except(s)) continue;
      g.appendChild(volume(view, s, s.hit ? 'rs-volume-hit' : 'rs-volume-miss'));
    }
  }

  function bvTick(view, r, t, label, cls, side) {
    if (!r || !isFinite(t)) return null;
    return D.tMark(view, r.P0, r.V, t, label, 'rs-bvt ' + (cls || ''), side || 1, 8);
  }

  /* A numbered badge beside the ray at t (the rank in the sorted list). */
  function badge(view, r, t, label, cls, side) {
    var g = S.g('rs-badge ' + (cls || ''));
    if (!r || !isFinite(t)) return g;
    var p = view.pt(G.rayAt(r.P0, r.V, t));
    var d = view.dir2(r.V), l = Math.hypot(d[0], d[1]) || 1, nx = -d[1] / l, ny = d[0] / l;
    if (ny > 0) { nx = -nx; ny = -ny; }
    var s = side || 1, c = [p[0] + nx * 17 * s, p[1] + ny * 17 * s];
    g.appendChild(S.line([p[0] - nx * 6, p[1] - ny * 6], [p[0] + nx * 6, p[1] + ny * 6], 'rs-tick'));
    g.appendChild(S.line([p[0] + nx * 6 * s, p[1] + ny * 6 * s], [c[0] - nx * 8 * s, c[1] - ny * 8 * s], 'rs-badge-stem'));
    g.appendChild(S.circle(c, 8, 'rs-badge-disc'));
    g.appendChild(S.text([c[0], c[1] + 4], label, 'rs-badge-text', {'text-anchor': 'middle'}));
    return g;
  }

  /* The sorted list as a card: # | object | bv_t | status. */
  function listCard(view, sort, visits, current, slot) {
    var order = Array.isArray(sort.order) ? sort.order : [], bv = Array.isArray(sort.bv_t) ? sort.bv_t : [];
    var byObj = {};
    visits.forEach(function (v) { byObj[v.object] = v; });
    var broke = visits.some(function (v) { return v.decision === 'break'; });
    var maxRows = 12, first = 0;
    var curIdx = current ? order.indexOf(current.object) : -1;
    if (order.length > maxRows) first = Math.max(0, Math.min(order.length - maxRows, curIdx - 4));
    var rows = [];
    var seenBreak = false;
    for (var k = first; k < Math.min(order.length, first + maxRows); k++) {
      var o = order[k], v = byObj[o];
      var status = '', cls = '';
      if (v && v === current) { status = v.decision === 'break' ? 'break' : tr(view, 'word.search'); cls = 'rs-row-now' + (v.decision === 'break' ? ' rs-row-break' : ''); }
      else if (v && v.decision === 'search') { status = '✓ ' + tr(view, 'word.searched'); }
      else if (v && v.decision === 'break') { status = 'break'; cls = 'rs-row-break'; seenBreak = true; }
      else if (broke || seenBreak) { status = tr(view, 'word.skipped'); cls = 'rs-row-off'; }
      else if (current) { status = ''; cls = 'rs-row-later'; }
      rows.push({cells: [String(k + 1), D.objectName(view, o), F.num(bv[k], 4), status], cls: cls});
    }
    var extra = order.length > maxRows ? 1 : 0;
    var box = D.inset(view, 270, 46 + (rows.length + extra) * 17, tr(view, 'view.bounds.sorted'), slot);
    box.g.appendChild(S.text([12, 38], '#', 'rs-caption'));
    box.g.appendChild(S.text([30, 38], tr(view, 'word.object'), 'rs-caption'));
    box.g.appendChild(S.text([178, 38], 'bv_t', 'rs-caption', {'text-anchor': 'end'}));
    var y = D.table(box.g, 12, 56, 246, [{x: 0}, {x: 18, cls: 'rs-tcell-name'}, {x: 166, anchor: 'end'}, {x: 246, anchor: 'end'}], rows, 17);
    if (extra) box.g.appendChild(S.text([12, y], '… ' + order.length + ' ' + tr(view, 'word.volumes'), 'rs-caption'));
    return box;
  }

  /* ---- bounds.test ---- */

  RS.diagrams['bounds.test'] = function (step, view) {
    var g = S.g('rs-step rs-step-bounds');
    var b = batch(step, view.ix);
    faintVolumes(view, b.tests, function (s) { return s === step; }, g);
    g.appendChild(D.focusObject(view, step.object));
    var r = rayOf(step, view);
    if (r) g.appendChild(D.ray(view, r.P0, r.V, {cls: 'rs-ray-active', ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
    g.appendChild(volume(view, step, 'rs-volume-now' + (step.hit ? '' : ' rs-volume-missed')));
    var t = G.num(step.bv_t);
    if (step.volume === 'unbounded') g.appendChild(D.caption(view, tr(view, 'view.bounds.unbounded'), 1));
    else if (step.hit && r && isFinite(t)) {
      var P = G.rayAt(r.P0, r.V, t);
      g.appendChild(D.point(view, P, 'bv_t = ' + F.num(t), 'rs-bv-entry', 8, -10, 5));
    } else g.appendChild(D.caption(view, tr(view, 'view.bounds.missed'), 1));
    /* The batch's earlier hits, as ticks. */
    b.tests.forEach(function (s) {
      if (s !== step && s.hit && s.volume !== 'unbounded') {
        var tk = bvTick(view, r, G.num(s.bv_t), '', 'rs-bvt-faint', 1);
        if (tk) g.appendChild(tk);
      }
    });
    return g;
  };

  RS.formulas['bounds.test'] = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
    if (step.volume === 'sphere') out.push(f(ctx.t('word.volume.sphere') + ' {name}:  O = {center},  r = {radius}', v));
    else if (step.volume === 'box') out.push(f(ctx.t('word.volume.box') + ' {name}:  {min} .. {max}', v));
    else out.push(f(ctx.t('word.volume.unbounded') + ' {name}', v));
    if (step.volume === 'unbounded') out.push({node: f('bv_t = {bv_t}: ' + ctx.t('word.always'), v), tone: 'note'});
    else if (step.hit) out.push({node: f('bv_t = {bv_t}  →  ' + ctx.t('word.candidate.volume'), v), tone: 'hit'});
    else out.push({node: f(ctx.t('word.volume.miss'), v), tone: 'miss'});
    return out;
  };

  /* ---- bounds.sort ---- */

  RS.diagrams['bounds.sort'] = function (step, view) {
    var g = S.g('rs-step rs-step-bounds');
    var b = batch(step, view.ix);
    var order = Array.isArray(step.order) ? step.order : [], bv = Array.isArray(step.bv_t) ? step.bv_t : [];
    var rank = {};
    order.forEach(function (o, k) { rank[o] = k; });
    faintVolumes(view, b.tests, function (s) { return rank[s.object] !== undefined; }, g);
    b.tests.forEach(function (s) { if (rank[s.object] !== undefined) g.appendChild(volume(view, s, 'rs-volume-hit rs-volume-ranked')); });
    var r = rayOf(step, view);
    if (r) {
      g.appendChild(D.ray(view, r.P0, r.V, {cls: 'rs-ray-active', ticks: false, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      order.forEach(function (o, k) { g.appendChild(badge(view, r, G.num(bv[k]), String(k + 1), 'rs-bvt-rank', k % 2 ? -1 : 1)); });
    }
    g.appendChild(listCard(view, step, [], null).g);
    return g;
  };

  RS.formulas['bounds.sort'] = function (step, ctx) {
    var f = F.formula, out = [];
    var order = Array.isArray(step.order) ? step.order : [], bv = Array.isArray(step.bv_t) ? step.bv_t : [];
    var parts = order.slice(0, 16).map(function (o, k) { return ctx.objectName(o) + ' (' + F.num(bv[k]) + ')'; });
    out.push(f(ctx.t('word.sorted') + ':  ' + parts.join('  <  ') + (order.length > 16 ? '  …' : ''), step));
    out.push(f(ctx.t('word.sorted.then'), step));
    return out;
  };

  /* ---- bounds.visit ---- */

  RS.diagrams['bounds.visit'] = function (step, view) {
    var g = S.g('rs-step rs-step-bounds' + (step.decision === 'break' ? ' rs-break' : ''));
    var b = batch(step, view.ix);
    var sort = b.sort || {order: [step.object], bv_t: [step.bv_t]};
    var order = Array.isArray(sort.order) ? sort.order : [];
    var visited = {};
    b.visits.forEach(function (v) { visited[v.object] = v; });
    var broke = step.decision === 'break';
    var inList = {};
    order.forEach(function (o) { inList[o] = 1; });
    faintVolumes(view, b.tests, function (s) { return inList[s.object] === 1; }, g);
    b.tests.forEach(function (s) {
      if (!inList[s.object] || s.object === step.object) return;
      var v = visited[s.object];
      g.appendChild(volume(view, s, v ? 'rs-volume-hit rs-volume-done' : broke ? 'rs-volume-skipped' : 'rs-volume-hit'));
    });
    if (!broke) g.appendChild(D.focusObject(view, step.object));
    var cur = b.tests.filter(function (s) { return s.object === step.object; })[0];
    if (cur) g.appendChild(volume(view, cur, 'rs-volume-now' + (broke ? ' rs-volume-break' : '')));
    var r = rayOf(step, view);
    var t = G.num(step.bv_t), minT = G.num(step.min_t);
    if (r) {
      g.appendChild(D.ray(view, r.P0, r.V, {cls: 'rs-ray-active', ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      if (broke && isFinite(minT) && isFinite(t)) {
        /* The gap the break relies on: nothing past min_t can beat it. */
        g.appendChild(D.segment(view, G.rayAt(r.P0, r.V, minT), G.rayAt(r.P0, r.V, t), 'rs-break-gap'));
      }
      var tk = bvTick(view, r, t, 'bv_t', 'rs-bvt-now', 1);
      if (tk) g.appendChild(tk);
      if (isFinite(minT)) g.appendChild(D.flag(view, r.P0, r.V, minT, ['min_t = ' + F.num(minT)], 'rs-flag-now'));
    }
    var card = listCard(view, sort, b.visits, step);
    g.appendChild(card.g);
    /* min_t and bv_t side by side, with the decision. */
    var cmp = D.inset(view, 270, 80, tr(view, 'view.bounds.decision'), card.h + 10);
    var sym = broke ? '<' : (isFinite(minT) ? '≥' : '= ∞ ≥');
    cmp.g.appendChild(S.text([12, 46], 'min_t = ' + F.num(minT), 'rs-cmp rs-cmp-min'));
    cmp.g.appendChild(S.text([135, 46], sym, 'rs-cmp rs-cmp-op', {'text-anchor': 'middle'}));
    cmp.g.appendChild(S.text([258, 46], 'bv_t = ' + F.num(t), 'rs-cmp rs-cmp-bv', {'text-anchor': 'end'}));
    cmp.g.appendChild(S.text([135, 68], broke ? '→ break' : '→ ' + tr(view, 'word.search') + ' ' + D.objectName(view, step.object), 'rs-cmp-decision' + (broke ? ' rs-miss-text' : ' rs-hit-text'), {'text-anchor': 'middle'}));
    g.appendChild(cmp.g);
    return g;
  };

  RS.formulas['bounds.visit'] = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: ctx.objectName(step.object)}});
    out.push(f('if (min\\_t < bv\\_t[i]) break;     min\\_t = {min_t},  bv\\_t[i] = {bv_t}  ({name})', v));
    if (step.decision === 'break') out.push({node: f('{min_t} < {bv_t}  →  break: ' + ctx.t('word.break.why'), v), tone: 'miss'});
    else out.push({node: f('{min_t} ≥ {bv_t}  →  ' + ctx.t('word.search.contents') + ' {name}', v), tone: 'hit'});
    return out;
  };
})(window.RS = window.RS || {});
