/* diagrams/compare.js: `raystep trace --accel all`, the same pixel through the six
 * accelerators (list, bounds, bvh, grid, octree, bsp), side by side.
 *   accel.run  a table of the six runs: each one's hit (object, prim, t), its primitive
 *              tests and node visits as bars (one logarithmic scale per column), and
 *              whether it agrees with list; the current run highlighted, its hit
 *              flagged on the ray; any disagreement (a run's "agrees" false, the
 *              document's "agree" false or "errors") shown as an error.
 * The rows are the document's footer "runs", each completed from its own accel.run
 * step (which names the object); without a footer, the accel.run steps themselves.
 * RS.compare.runsTable builds the same table as HTML for the panel. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw, h = RS.h;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.accel.run': {pt: 'O mesmo pixel com outro acelerador', en: 'The same pixel with another accelerator'},
    'explain.accel.run': {pt: 'O mesmo pixel com cada um dos seis aceleradores: todos têm de dar o mesmo ponto e a mesma cor que list; muda só o trabalho (testes de primitivas, nós visitados).', en: 'The same pixel through each of the six accelerators: all must give the same hit and colour as list; only the work changes (primitive tests, nodes visited).'},
    'view.compare.title': {pt: 'Seis aceleradores, o mesmo pixel', en: 'Six accelerators, the same pixel'},
    'view.compare.scale': {pt: 'barras em escala logarítmica por coluna', en: 'bars on one logarithmic scale per column'},
    'word.hit': {pt: 'ponto', en: 'hit'},
    'word.rays': {pt: 'raios', en: 'rays'},
    'word.primtests': {pt: 'testes de primitivas', en: 'primitive tests'},
    'word.nodevisits': {pt: 'nós visitados', en: 'node visits'},
    'word.tests.short': {pt: 'testes', en: 'tests'},
    'word.visits.short': {pt: 'nós', en: 'visits'},
    'word.agrees': {pt: 'concorda com list: o mesmo ponto e a mesma cor, bit a bit', en: 'agrees with list: the same hit and colour, bit for bit'},
    'word.disagrees': {pt: 'NÃO concorda com list: o ponto ou a cor diferem', en: 'DISAGREES with list: the hit or the colour differs'}
  });

  var tr = D.tr;
  function arr(v) { return Array.isArray(v) ? v : []; }

  /* The runs: [{accel, object, prim, t, rays, primitive_tests, node_visits, agrees, step}]. */
  function runsOf(trace, ix) {
    var out = [];
    var foot = arr(trace && trace.runs);
    if (foot.length) {
      foot.forEach(function (r) {
        if (!r || typeof r !== 'object') return;
        var s = ix && typeof r.step === 'number' ? ix.byId(r.step) : null;
        if (s && s.kind !== 'accel.run') s = null;
        out.push({accel: r.accel, object: s ? s.object : undefined, prim: s && s.prim !== undefined ? s.prim : r.prim,
          t: s && s.t !== undefined ? s.t : r.t, rays: s && s.rays !== undefined ? s.rays : r.rays,
          primitive_tests: s && s.primitive_tests !== undefined ? s.primitive_tests : r.primitive_tests,
          node_visits: s && s.node_visits !== undefined ? s.node_visits : r.node_visits,
          agrees: s && s.agrees !== undefined ? s.agrees : r.agrees, step: s ? s.id : r.step});
      });
      return out;
    }
    var steps = ix ? ix.roots.map(function (p) { return ix.steps[p]; }) : arr(trace && trace.steps);
    steps.forEach(function (s) {
      if (s && s.kind === 'accel.run') out.push({accel: s.accel, object: s.object, prim: s.prim, t: s.t, rays: s.rays,
        primitive_tests: s.primitive_tests, node_visits: s.node_visits, agrees: s.agrees, step: s.id});
    });
    return out;
  }
  /* The document's disagreements: [{accel, message}], from "errors" and from runs with agrees false. */
  function problems(trace, runs) {
    var out = [], seen = {};
    arr(trace && trace.errors).forEach(function (e) {
      if (!e || typeof e !== 'object') { out.push({accel: '?', message: String(e)}); return; }
      seen[e.accel] = 1;
      out.push({accel: e.accel === undefined ? '?' : String(e.accel), message: e.message === undefined ? '' : String(e.message)});
    });
    runs.forEach(function (r) { if (r.agrees === false && !seen[r.accel]) out.push({accel: String(r.accel), message: ''}); });
    if (trace && trace.agree === false && !out.length) out.push({accel: '?', message: ''});
    return out;
  }
  /* A run's hit in words; `view` gives the trace, the lesson's names and the language. */
  function hitText(view, r) {
    if (r.prim === null || r.t === null) return '—';
    var name = r.object !== undefined && r.object !== null ? D.objectName(view, r.object) + ' · ' : '';
    return name + 'prim ' + r.prim + ' · t ' + F.num(r.t);
  }
  function logW(v, max, w) {
    var x = G.num(v);
    if (!(x > 0) || !(max > 0)) return 0;
    return Math.max(2, w * Math.log(1 + x) / Math.log(1 + max));
  }

  RS.diagrams['accel.run'] = function (step, view) {
    var g = S.g('rs-step rs-step-compare');
    var trace = view.trace, runs = runsOf(trace, view.ix), bad = problems(trace, runs);
    /* The ray and this run's hit. */
    var cam = G.cameraInfo(trace);
    if (G.finite(cam.P0) && G.finite(cam.V)) {
      g.appendChild(D.ray(view, cam.P0, cam.V, {cls: 'rs-ray-active', ticks: true}));
      var t = G.num(step.t);
      if (isFinite(t)) {
        g.appendChild(D.point(view, G.rayAt(cam.P0, cam.V, t), '', 'rs-root-chosen', 0, 0, 5.5));
        g.appendChild(D.flag(view, cam.P0, cam.V, t, [String(step.accel) + ': t = ' + F.num(t)], 'rs-flag-now'));
      }
    }
    var W = Math.min(view.width - 28, 680), rowH = 24, x0 = 14;
    var nameW = 64, hitW = Math.max(150, W * 0.34), barW = Math.max(60, (W - nameW - hitW - 70) / 2);
    var hh = 58 + runs.length * rowH + (bad.length ? 12 + bad.length * 18 : 0);
    var box = D.inset(view, W, hh, tr(view, 'view.compare.title'), 22);
    box.g.setAttribute('class', 'rs-inset rs-compare-card');
    var maxP = 0, maxN = 0;
    runs.forEach(function (r) { maxP = Math.max(maxP, G.num(r.primitive_tests) || 0); maxN = Math.max(maxN, G.num(r.node_visits) || 0); });
    var cx = [x0, x0 + nameW, x0 + nameW + hitW, x0 + nameW + hitW + barW + 10, W - 18];
    /* The header as a table row: layout.js cuts a heading that would run into the next. */
    var headRow = S.g('rs-trow rs-compare-head');
    headRow.appendChild(S.text([cx[0], 40], 'accel', 'rs-caption rs-tcell-head'));
    headRow.appendChild(S.text([cx[1], 40], tr(view, 'word.hit'), 'rs-caption rs-tcell-head'));
    headRow.appendChild(S.text([cx[2], 40], tr(view, 'word.primtests'), 'rs-caption rs-tcell-head'));
    headRow.appendChild(S.text([cx[3], 40], tr(view, 'word.nodevisits'), 'rs-caption rs-tcell-head'));
    headRow.appendChild(S.text([cx[4], 40], '=list', 'rs-caption rs-tcell-head', {'text-anchor': 'middle'}));
    box.g.appendChild(headRow);
    var y = 50;
    runs.forEach(function (r) {
      var now = r.step === step.id || (r.step === undefined && r.accel === step.accel);
      var row = S.g('rs-compare-row' + (now ? ' rs-compare-now' : '') + (r.agrees === false ? ' rs-compare-bad' : ''), null,
        {'data-accel': String(r.accel), 'data-tests': String(r.primitive_tests), 'data-visits': String(r.node_visits)});
      if (now) row.appendChild(S.rect(x0 - 6, y, W - 2 * x0 + 12, rowH - 2, 'rs-trow-bg', {rx: 4, ry: 4}));
      var base = y + rowH / 2 + 4;
      row.appendChild(S.text([cx[0], base], String(r.accel), 'rs-tcell rs-compare-accel'));
      row.appendChild(S.text([cx[1], base], hitText(view, r), 'rs-tcell rs-tcell-name rs-compare-hit'));
      var wp = logW(r.primitive_tests, maxP, barW - 46), wn = logW(r.node_visits, maxN, barW - 46);
      row.appendChild(S.rect(cx[2], y + 6, wp, rowH - 14, 'rs-compare-bar rs-compare-bar-tests'));
      row.appendChild(S.text([cx[2] + wp + 5, base], String(r.primitive_tests), 'rs-tcell rs-compare-tests'));
      row.appendChild(S.rect(cx[3], y + 6, wn, rowH - 14, 'rs-compare-bar rs-compare-bar-visits'));
      row.appendChild(S.text([cx[3] + wn + 5, base], String(r.node_visits), 'rs-tcell rs-compare-visits'));
      row.appendChild(S.text([cx[4], base], r.agrees === false ? '✗' : r.agrees === true ? '✓' : '?',
        'rs-tcell ' + (r.agrees === false ? 'rs-compare-no' : 'rs-compare-yes'), {'text-anchor': 'middle'}));
      box.g.appendChild(row);
      y += rowH;
    });
    if (bad.length) {
      y += 8;
      var eg = S.g('rs-compare-error', null, {role: 'alert'});
      bad.forEach(function (e) {
        y += 18;
        eg.appendChild(S.text([x0, y - 4], '⚠ ' + e.accel + ': ' + (e.message || tr(view, 'word.disagrees')), 'rs-compare-error-text'));
      });
      box.g.appendChild(eg);
    }
    g.appendChild(box.g);
    g.appendChild(D.caption(view, tr(view, 'view.compare.scale'), 2));
    return g;
  };

  RS.formulas['accel.run'] = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step, {name: {text: step.object === null || step.object === undefined ? '—' : ctx.objectName(step.object)}});
    if (step.prim === null || step.prim === undefined) out.push(f(D.lit(step.accel) + ':  ' + ctx.t('word.nothing'), v));
    else out.push(f(D.lit(step.accel) + ':  ' + ctx.t('word.hit') + ' {name}, prim {prim},  t = {t}', v));
    out.push(f(ctx.t('word.rays') + ' {rays},  ' + ctx.t('word.primtests') + ' {primitive_tests},  ' + ctx.t('word.nodevisits') + ' {node_visits}', step));
    if (step.agrees === false) out.push({node: f(ctx.t('word.disagrees'), step), tone: 'miss'});
    else if (step.agrees === true) out.push({node: f(ctx.t('word.agrees'), step), tone: 'hit'});
    out.push({node: runsTable(ctx.trace, ctx.ix, ctx.lang, step.id, ctx.names)});
    return out;
  };

  /* The runs as an HTML table (panel): accel, hit, tests, visits, agreement; plus the
   * disagreements, as an error. Returns null when the trace has no runs. `names`: a lesson
   * scene's object names in both languages (optional). */
  function runsTable(trace, ix, lang, currentId, names) {
    var view = {trace: trace, lang: lang, names: names || null};
    var runs = runsOf(trace, ix);
    if (!runs.length) return null;
    var bad = problems(trace, runs);
    var body = h('tbody', null, runs.map(function (r) {
      return h('tr', {'class': 'rs-run-row' + (r.step === currentId ? ' rs-run-now' : '') + (r.agrees === false ? ' rs-run-bad' : ''), 'data-accel': String(r.accel)}, [
        h('td', {'class': 'rs-run-accel', text: String(r.accel)}),
        h('td', {'class': 'rs-run-hit', title: hitText(view, r), text: r.prim === null || r.t === null ? '—' : 'prim ' + r.prim + ', t ' + F.num(r.t)}),
        h('td', {'class': 'rs-run-tests', text: String(r.primitive_tests)}),
        h('td', {'class': 'rs-run-visits', text: String(r.node_visits)}),
        h('td', {'class': 'rs-run-agrees', text: r.agrees === false ? '✗' : r.agrees === true ? '✓' : '?'})
      ]);
    }));
    var head = h('thead', null, [h('tr', null, ['accel', tr({lang: lang}, 'word.hit'), tr({lang: lang}, 'word.tests.short'), tr({lang: lang}, 'word.visits.short'), '=list'].map(function (x) { return h('th', {text: x}); }))]);
    var wrap = h('div', {'class': 'rs-runs'}, [h('div', {'class': 'rs-runs-title', text: tr({lang: lang}, 'view.compare.title')}), h('table', {'class': 'rs-runs-table'}, [head, body])]);
    if (bad.length) {
      wrap.appendChild(h('div', {'class': 'rs-runs-error', role: 'alert'}, bad.map(function (e) {
        return h('div', {text: '⚠ ' + e.accel + ': ' + (e.message || tr({lang: lang}, 'word.disagrees'))});
      })));
    }
    return wrap;
  }

  RS.compare = {runsOf: runsOf, problems: problems, runsTable: runsTable};
})(window.RS = window.RS || {});
