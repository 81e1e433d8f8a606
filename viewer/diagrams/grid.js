/* diagrams/grid.js: the uniform grid, cell by cell (the 3D-DDA of Amanatides & Woo).
 *   grid.setup  the grid's box and its cells in the drawing plane, the resolution and
 *               cell size, where the ray enters (t_entry, P) and the entry cell, with
 *               the first tMax of each axis;
 *   grid.cell   the cells walked so far, numbered in order (those holding primitives
 *               tinted, the current one bold), the ray with each cell's crossing and
 *               the current [t_entry, t_exit], the tMax comparison that chose the next
 *               axis (tMax x, y, z marked on the ray, the smallest highlighted), the
 *               mailbox's tested and skipped primitives, min_t and the decision.
 * Also the helpers the octree, BSP, locate and comparison diagrams share (RS.draw):
 * the walk a step belongs to, the accelerator it runs in, a close-up inset, lines
 * clipped to a cell, a list of primitive chips. Drawn from the trace alone. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw, I = RS.i18n;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.grid.setup': {pt: 'Grid uniforme: a entrada do raio', en: 'Uniform grid: where the ray enters'},
    'kind.grid.cell': {pt: 'Grid uniforme: uma célula', en: 'Uniform grid: one cell'},
    'explain.grid.setup': {pt: 'O raio entra na caixa do grid em t_{entry}, no ponto P; a célula de entrada é floor((P − min) / tamanho da célula). Por eixo, tMax é o t do primeiro plano de células a cruzar e tDelta o t entre dois planos.', en: 'The ray enters the grid’s box at t_{entry}, at P; the entry cell is floor((P − min) / cell size). Per axis, tMax is the t of the first cell boundary to cross and tDelta the t between two boundaries.'},
    'explain.grid.cell': {pt: 'Percurso 3D-DDA: testa as primitivas da célula (a caixa de correio salta as já testadas); a próxima célula é a do eixo com o menor tMax. Para quando t_{exit} ≥ min\\_t: uma interseção só conta dentro da célula atual.', en: '3D-DDA walk: test the cell’s primitives (the mailbox skips those already tested); the next cell is along the axis with the smallest tMax. Stop once t_{exit} ≥ min\\_t: a hit counts only inside the current cell.'},
    'view.grid.walk': {pt: 'Células percorridas, por ordem', en: 'Cells walked, in order'},
    'view.grid.setup': {pt: 'O grid', en: 'The grid'},
    'view.grid.miss': {pt: 'o raio falha a caixa do grid: só os planos são testados', en: 'the ray misses the grid’s box: only the planes are tested'},
    'word.grid': {pt: 'grid', en: 'grid'},
    'word.resolution': {pt: 'resolução', en: 'resolution'},
    'word.entrycell': {pt: 'célula de entrada', en: 'entry cell'},
    'word.grid.miss': {pt: 'O raio falha a caixa do grid: nenhuma célula é percorrida', en: 'The ray misses the grid’s box: no cell is walked'},
    'word.nextaxis': {pt: 'eixo seguinte', en: 'next axis'},
    'word.grid.edge': {pt: 'a célula seguinte estaria fora do grid', en: 'the next cell would lie outside the grid'},
    'word.walk.next': {pt: 'seguinte', en: 'next'},
    'word.walk.stop': {pt: 'parar', en: 'stop'},
    'word.walk.leave': {pt: 'sai do grid', en: 'leaves'},
    'word.walk.leave.why': {pt: 'A célula seguinte está fora do grid: o percurso acaba', en: 'The next cell lies outside the grid: the walk ends'},
    'word.walk.next.why': {pt: 'continuar na célula seguinte, ao longo de', en: 'go on to the next cell, along'}
  });

  var MAX_CELLS = 400, MAX_LINES = 900, AXES = ['x', 'y', 'z'];

  var tr = D.tr;
  function arr(v) { return Array.isArray(v) ? v : []; }
  function ints(v) { return Array.isArray(v) && v.length === 3 ? v.map(G.num) : null; }

  /* ---- shared helpers ------------------------------------------------------ */

  /* The steps of the given kinds under the same parent as step, up to and including it. */
  function walkOf(step, ix, kinds) {
    if (!ix) return [step];
    var pos = ix.pos(step.id), par = pos >= 0 ? ix.parent[pos] : -1;
    var sib = par >= 0 ? ix.children[par] || [] : ix.roots, out = [];
    for (var i = 0; i < sib.length && sib[i] <= pos; i++) {
      var s = ix.steps[sib[i]];
      if (s && kinds.indexOf(s.kind) >= 0) out.push(s);
    }
    if (!out.length || out[out.length - 1] !== step) out.push(step);
    return out;
  }

  /* The accelerator's description: its accel.run's (trace --accel all), else the document's. */
  function accelInfo(view, step) {
    var ix = view.ix;
    if (ix && step) {
      for (var p = ix.parent[ix.pos(step.id)]; p >= 0; p = ix.parent[p]) {
        var s = ix.steps[p];
        if (s && s.kind === 'accel.run') return s.accel_info && typeof s.accel_info === 'object' ? s.accel_info : {};
      }
    }
    var info = view.trace && view.trace.accel_info;
    return info && typeof info === 'object' ? info : {};
  }

  var closeUp = D.closeUp, box2 = D.box2, grow2 = D.grow2, clipLine = D.clipLine, planeLine = D.planeLine, chips = D.chips;
  var depthRamp = D.depthRamp, line = D.cardLine, lit = D.lit, list = D.list, vec3s = D.vec3s, ijk = D.ijk, barSide = D.barSide;

  /* The decision word of a walk step (grid.cell, octree.cell). */
  function decisionText(view, s) {
    if (s.decision === 'stop') return tr(view, 'word.walk.stop');
    if (s.decision === 'leave') return tr(view, 'word.walk.leave');
    if (s.decision === 'next') return tr(view, 'word.walk.next');
    return s.decision === undefined ? '' : String(s.decision);
  }

  /* ---- crowded cells ------------------------------------------------------- */

  /* Lesson 16's coarse grid holds a dozen marbles per cell: their names, one each on a
   * short leader, hide the walk. Objects sharing a cell (by the centre of their bounds)
   * with GROUP_MIN − 1 others get one label for the cell, "cell (i,j,k): 12 objects",
   * the names in its tooltip. Returns {hide: {id: true}, node} or null. */
  var GROUP_MIN = 4;
  var GROUP_TEXT = {pt: 'célula ({c}): {n} objetos', en: 'cell ({c}): {n} objects'};
  function cellGroups(view) {
    var trace = view.trace || {}, info = trace.accel_info || {};
    if (trace.accel !== 'grid') return null;
    var lo = G.vec(info.min), size = G.vec(info.cell_size), res = ints(info.resolution);
    if (!G.finite(lo) || !G.finite(size) || !res) return null;
    var cells = {}, keys = [];
    arr(trace.objects).forEach(function (o) {
      var b = o && o.bounds, bl = b && G.vec(b.min), bh = b && G.vec(b.max);
      if (!G.finite(bl) || !G.finite(bh)) return;   /* an unbounded plane lies in no one cell */
      var C = G.scale(G.add(bl, bh), 0.5);
      var c = [0, 1, 2].map(function (a) { return Math.max(0, Math.min(res[a] - 1, Math.floor((C[a] - lo[a]) / size[a]))); });
      var key = c.join(',');
      if (!cells[key]) { cells[key] = []; keys.push(key); }
      cells[key].push({obj: o, C: C});
    });
    var hide = {}, g = S.g('rs-cell-groups');
    keys.forEach(function (key) {
      var list = cells[key];
      if (list.length < GROUP_MIN) return;
      var x = 0, y = Infinity;
      list.forEach(function (e) {
        hide[e.obj.id] = true;
        var q = view.pt(e.C);
        x += q[0] / list.length;
        y = Math.min(y, q[1]);
      });
      var text = (GROUP_TEXT[view.lang] || GROUP_TEXT.en).replace('{c}', key).replace('{n}', String(list.length));
      var names = list.map(function (e) { return D.objectName(view, e.obj.id); }).join(', ');
      var cg = S.g('rs-cell-group', [S.text([x, y - 14], text, 'rs-label rs-label-obj rs-label-group', {'text-anchor': 'middle'})], {'data-cell': key});
      g.appendChild(S.title(cg, names));
    });
    return {hide: hide, node: g};
  }

  D.cellGroups = cellGroups;
  D.walkOf = walkOf;
  D.accelInfo = accelInfo;
  D.decisionText = decisionText;

  /* ---- the grid ------------------------------------------------------------ */

  /* The grid's geometry: the walk's grid.setup, else the accelerator's description. */
  function gridOf(step, view) {
    var src = null;
    if (step.kind === 'grid.setup' || step.kind === 'grid.locate') src = step;
    else {
      var w = walkOf(step, view.ix, ['grid.setup']);
      for (var i = w.length - 1; i >= 0; i--) if (w[i].kind === 'grid.setup') { src = w[i]; break; }
    }
    var info = accelInfo(view, step);
    var lo = G.vec(src && (src.min || src.grid_min)) || G.vec(info.min);
    var size = G.vec(src && src.cell_size) || G.vec(info.cell_size);
    var res = ints(src && src.resolution) || ints(info.resolution);
    var hi = G.vec(src && src.kind === 'grid.setup' ? src.max : null) || G.vec(info.max);
    if (!G.finite(lo) || !G.finite(size)) return null;
    if (!res && G.finite(hi)) res = [0, 1, 2].map(function (a) { return Math.max(1, Math.round((hi[a] - lo[a]) / size[a])); });
    if (!res || !res.every(function (n) { return n >= 1 && isFinite(n); })) return null;
    if (!G.finite(hi)) hi = [0, 1, 2].map(function (a) { return lo[a] + res[a] * size[a]; });
    return {lo: lo, hi: hi, size: size, res: res};
  }
  function cellBox(grid, c) {
    var lo = [0, 1, 2].map(function (a) { return grid.lo[a] + (G.num(c[a]) * grid.size[a]); });
    var hi = [0, 1, 2].map(function (a) { return grid.lo[a] + ((G.num(c[a]) + 1) * grid.size[a]); });
    return {lo: lo, hi: hi};
  }

  /* The grid's box and the section lines of its cell planes (one path), in a view. */
  function gridLines(view, grid, minGap) {
    var g = S.g('rs-grid');
    var b = D.boxPoints(view, grid.lo, grid.hi);
    if (!b || b.pts.length < 3) return g;
    g.appendChild(S.poly(b.pts, true, 'rs-grid-box' + (b.projected ? ' rs-projected' : '')));
    var d = '', drawn = 0;
    for (var a = 0; a < 3; a++) {
      var N = [0, 0, 0];
      N[a] = 1;
      var first = planeLine(view, N, -grid.lo[a]);
      if (!first) continue;
      var gap = grid.size[a] * Math.hypot(first.dir[0], first.dir[1]);
      if (gap < (minGap || 3) || grid.res[a] > MAX_LINES) continue;
      for (var i = 1; i < grid.res[a] && drawn < MAX_LINES; i++) {
        var L = planeLine(view, N, -(grid.lo[a] + (i * grid.size[a])));
        var seg = L && clipLine(L.p, L.dir, b.pts);
        if (!seg) continue;
        d += 'M' + S.f(seg[0][0]) + ' ' + S.f(seg[0][1]) + 'L' + S.f(seg[1][0]) + ' ' + S.f(seg[1][1]);
        drawn++;
      }
    }
    if (d) g.appendChild(S.path(d, 'rs-grid-lines'));
    return g;
  }

  /* The walked cells (grid.cell steps), numbered; the last one is `now` when asked. */
  function walkedCells(view, grid, cells, nowStep, numbers) {
    var g = S.g('rs-grid-walk');
    var from = Math.max(0, cells.length - MAX_CELLS);
    /* A number that would sit on an earlier one (cells one above the other in the top
     * view) replaces it: the later visit is the one to read. */
    var labels = [];
    for (var i = from; i < cells.length; i++) {
      var s = cells[i], c = ints(s.cell);
      if (!c) continue;
      var cb = cellBox(grid, c), b = D.boxPoints(view, cb.lo, cb.hi);
      if (!b || b.pts.length < 3) continue;
      var full = arr(s.prims).length > 0, now = s === nowStep;
      var cg = S.g('rs-grid-cell' + (full ? ' rs-grid-full' : '') + (now ? ' rs-grid-now' : '') + (b.projected ? ' rs-projected' : ''),
        null, {'data-order': String(i + 1), 'data-cell': c.join(',')});
      cg.appendChild(S.poly(b.pts, true, 'rs-grid-cell-shape'));
      if (numbers) {
        var xs = b.pts.map(function (p) { return p[0]; }), ys = b.pts.map(function (p) { return p[1]; });
        var w = Math.max.apply(null, xs) - Math.min.apply(null, xs), h = Math.max.apply(null, ys) - Math.min.apply(null, ys);
        if (w > 15 && h > 13) {
          var cx = xs.reduce(function (x, y) { return x + y; }, 0) / xs.length, cy = ys.reduce(function (x, y) { return x + y; }, 0) / ys.length;
          for (var q = labels.length - 1; q >= 0; q--) {
            var o = labels[q];
            if (Math.abs(o.x - cx) < 14 && Math.abs(o.y - cy) < 12) { if (o.node.parentNode) o.node.parentNode.removeChild(o.node); labels.splice(q, 1); }
          }
          var lt = S.text([cx, cy + 4], String(i + 1), 'rs-grid-order', {'text-anchor': 'middle'});
          cg.appendChild(lt);
          labels.push({x: cx, y: cy, node: lt});
        }
      }
      g.appendChild(cg);
    }
    return g;
  }

  /* Ticks across the ray where it crosses from one walked cell into the next. */
  function crossings(view, r, cells) {
    var a = view.pt(r.P0), b = view.pt(G.add(r.P0, r.V)), dx = b[0] - a[0], dy = b[1] - a[1];
    var l = Math.hypot(dx, dy) || 1, nx = -dy / l * 5, ny = dx / l * 5, d = '';
    cells.forEach(function (s) {
      var t = G.num(s.t_entry);
      if (!isFinite(t)) return;
      var px = a[0] + dx * t, py = a[1] + dy * t;
      d += 'M' + S.f(px - nx) + ' ' + S.f(py - ny) + 'L' + S.f(px + nx) + ' ' + S.f(py + ny);
    });
    return d ? S.path(d, 'rs-grid-crossings') : null;
  }

  /* tMax x, y, z as marks on the ray; the chosen axis (next_axis, or the smallest when
   * the walk leaves) highlighted. */
  function tMaxMarks(view, r, step, labelled) {
    var g = S.g('rs-tmax-marks');
    var tm = arr(step.tMax).map(G.num);
    if (tm.length !== 3) return g;
    var chosen = AXES.indexOf(step.next_axis);
    if (chosen < 0) chosen = tm[0] <= tm[1] ? (tm[0] <= tm[2] ? 0 : 2) : (tm[1] <= tm[2] ? 1 : 2);
    var side = -barSide(view, r.V);
    var order = [0, 1, 2].filter(function (a) { return isFinite(tm[a]); }).sort(function (p, q) { return tm[p] - tm[q]; });
    var pxPerT = view.len(1) * Math.hypot.apply(null, view.dir2(r.V)), lastPx = -1e9, lift = 0;
    /* 'auto': only marks clear of the others (and of t_entry, t_exit) get a label. */
    var others = [G.num(step.t_entry), G.num(step.t_exit)];
    function clear(a) {
      for (var b = 0; b < 3; b++) if (b !== a && isFinite(tm[b]) && Math.abs(tm[b] - tm[a]) * pxPerT < 46) return false;
      for (var k = 0; k < 2; k++) if (isFinite(others[k]) && Math.abs(others[k] - tm[a]) * pxPerT < 30 && Math.abs(others[k] - tm[a]) > 0) return false;
      return true;
    }
    order.forEach(function (a) {
      var px = tm[a] * pxPerT;
      lift = labelled === true && px - lastPx < 46 ? lift + 1 : 0;
      lastPx = px;
      var label = labelled === true || (labelled === 'auto' && clear(a)) ? ['tMax', {sub: AXES[a]}] : '';
      var m = D.tMark(view, r.P0, r.V, tm[a], label, 'rs-tmax-mark' + (a === chosen ? ' rs-tmax-min' : ''), side, 10 + lift * 13);
      m.setAttribute('data-axis', AXES[a]);
      g.appendChild(m);
    });
    return g;
  }

  /* The walk so far as a card: the cells in order, the tMax comparison, the mailbox. */
  function walkCard(view, step, cells) {
    var maxRows = 6, first = Math.max(0, cells.length - maxRows), W = 330;
    var rows = [];
    for (var i = first; i < cells.length; i++) {
      var s = cells[i];
      rows.push({cells: [String(i + 1), Array.isArray(s.cell) ? '(' + s.cell.join(',') + ')' : '—', F.interval(s.t_entry, s.t_exit, 3),
        String(arr(s.prims).length), s.next_axis ? '→ ' + s.next_axis : I.value('decision', s.decision || '', view.lang)],
        cls: (s === step ? 'rs-row-now ' : '') + (arr(s.prims).length ? 'rs-row-full' : '')});
    }
    var tm = arr(step.tMax);
    var hasPrims = step.prims !== undefined;
    var h = 46 + (rows.length + (first > 0 ? 1 : 0)) * 16 + 24 + (hasPrims ? 62 : 0) + 22;
    var box = D.inset(view, W, h, tr(view, 'view.grid.walk'));
    box.g.setAttribute('class', 'rs-inset rs-grid-card');
    box.g.appendChild(S.text([12, 38], '#', 'rs-caption'));
    box.g.appendChild(S.text([34, 38], tr(view, 'word.cell'), 'rs-caption'));
    box.g.appendChild(S.rich([124, 38], ['[t', {sub: 'entry'}, ', t', {sub: 'exit'}, ']'], 'rs-caption'));
    box.g.appendChild(S.text([266, 38], 'prims', 'rs-caption', {'text-anchor': 'end'}));
    var y = 54;
    if (first > 0) { box.g.appendChild(S.text([12, y], '… ' + first + ' ' + tr(view, 'word.earlier'), 'rs-caption')); y += 16; }
    y = D.table(box.g, 12, y, W - 24, [{x: 0}, {x: 22}, {x: 112}, {x: 254, anchor: 'end'}, {x: 262}], rows, 16);
    /* tMax: the smallest picks the axis. */
    if (tm.length === 3) {
      var chosen = AXES.indexOf(step.next_axis);
      var parts = ['tMax: '];
      for (var a = 0; a < 3; a++) {
        parts.push([AXES[a] + ' ' + F.num(tm[a], 4), a === chosen ? 'rs-card-min' : 'rs-card-val']);
        if (a < 2) parts.push('  ');
      }
      var t = line(box.g, 12, y + 6, parts);
      t.setAttribute('class', 'rs-card-line rs-tmax-line');
      y += 24;
    }
    if (hasPrims) {
      y = chips(box.g, 12, y + 4, W - 24, arr(step.tested), 'rs-chip-tested', step.closest, tr(view, 'word.tested'));
      y = chips(box.g, 12, y, W - 24, arr(step.skipped), 'rs-chip-skipped', null, tr(view, 'word.skipped.mailbox'));
      y += 2;
    }
    var dec = line(box.g, 12, y + 6, ['min_t = ', [F.num(step.min_t), 'rs-card-min'], '  ·  ', [decisionText(view, step), 'rs-card-decision rs-decision-' + String(step.decision)]]);
    dec.setAttribute('data-decision', String(step.decision));
    return box.g;
  }

  /* The close-up of a cell and its neighbours: the grid's lines, the walked cells, the
   * ray, the cell's interval and the tMax marks. */
  function gridCloseUp(view, grid, cellLo, cellHi, cells, step, r) {
    var b = box2(view, cellLo, cellHi);
    var sz = Math.max(b.a1 - b.a0, b.b1 - b.b0);
    var cu = closeUp(view, grow2(b, sz * 1.1, sz * 1.1), 280, 230, tr(view, 'view.closeup'), 0);
    var v2 = cu.v2;
    cu.body.appendChild(gridLines(v2, grid, 6));
    cu.body.appendChild(walkedCells(v2, grid, cells, step, true));
    if (r) {
      cu.body.appendChild(D.ray(v2, r.P0, r.V, {cls: 'rs-ray-active'}));
      var te = G.num(step.t_entry), tx = G.num(step.t_exit);
      if (isFinite(te) && isFinite(tx)) {
        cu.body.appendChild(D.intervalBar(v2, r.P0, r.V, te, tx, 0, 'rs-interval-now'));
        var sb = barSide(v2, r.V);
        cu.body.appendChild(D.tMark(v2, r.P0, r.V, te, ['t', {sub: 'entry'}], 'rs-bvt rs-bvt-now', sb, 14));
        cu.body.appendChild(D.tMark(v2, r.P0, r.V, tx, ['t', {sub: 'exit'}], 'rs-bvt rs-bvt-now', sb, 14 + (Math.abs(tx - te) * v2.len(1) < 40 ? 14 : 0)));
      }
      cu.body.appendChild(tMaxMarks(v2, r, step, true));
    }
    return cu.g;
  }

  function rayOf(step, view) {
    var r = D.loopRay(step, view);
    return r && G.finite(r.P0) && G.finite(r.V) ? r : null;
  }
  function rayClass(r) { return r && r.parent && r.parent.purpose === 'shadow' ? 'rs-ray-shadow' : 'rs-ray-active'; }
  function polySize(pts) {
    var xs = pts.map(function (p) { return p[0]; }), ys = pts.map(function (p) { return p[1]; });
    return Math.max(Math.max.apply(null, xs) - Math.min.apply(null, xs), Math.max.apply(null, ys) - Math.min.apply(null, ys));
  }

  RS.diagrams['grid.cell'] = function (step, view) {
    var g = S.g('rs-step rs-step-grid');
    var grid = gridOf(step, view);
    var cells = walkOf(step, view.ix, ['grid.cell']);
    var r = rayOf(step, view);
    var cardNode = walkCard(view, step, cells);   /* first: the close-up keeps clear of it */
    if (grid) {
      g.appendChild(gridLines(view, grid, 4));
      g.appendChild(walkedCells(view, grid, cells, step, true));
    }
    if (r) {
      g.appendChild(D.ray(view, r.P0, r.V, {cls: rayClass(r), ticks: true, tmax: isFinite(r.tmax) ? r.tmax : undefined}));
      if (!view.inPlane(r.P0, r.V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
      var cr = crossings(view, r, cells);
      if (cr) g.appendChild(cr);
      var te = G.num(step.t_entry), tx = G.num(step.t_exit);
      var c = ints(step.cell), cb = grid && c ? cellBox(grid, c) : null;
      var pts = cb ? D.boxPoints(view, cb.lo, cb.hi) : null;
      var small = !pts || pts.pts.length < 3 || polySize(pts.pts) < 110;
      if (isFinite(te) && isFinite(tx)) g.appendChild(D.intervalBar(view, r.P0, r.V, te, tx, 0, 'rs-interval-now'));
      if (!small) {
        var sb = barSide(view, r.V);
        g.appendChild(D.tMark(view, r.P0, r.V, te, ['t', {sub: 'entry'}], 'rs-bvt rs-bvt-now', sb, 14));
        g.appendChild(D.tMark(view, r.P0, r.V, tx, ['t', {sub: 'exit'}], 'rs-bvt rs-bvt-now', sb, 28));
      }
      g.appendChild(tMaxMarks(view, r, step, small ? 'auto' : true));
      var minT = G.num(step.min_t);
      if (isFinite(minT)) g.appendChild(D.flag(view, r.P0, r.V, minT, ['min_t = ' + F.num(minT)], 'rs-flag-now'));
      if (small && cb) g.appendChild(gridCloseUp(view, grid, cb.lo, cb.hi, cells, step, r));
    }
    g.appendChild(cardNode);
    return g;
  };

  RS.diagrams['grid.setup'] = function (step, view) {
    var g = S.g('rs-step rs-step-grid rs-step-grid-setup');
    var grid = gridOf(step, view);
    if (grid) g.appendChild(gridLines(view, grid, 4));
    var P0 = G.vec(step.P0), V = G.vec(step.V);
    var r = G.finite(P0) && G.finite(V) ? {P0: P0, V: V} : rayOf(step, view);
    var c = ints(step.cell), cb = grid && c ? cellBox(grid, c) : null;
    if (cb) {
      var b = D.boxPoints(view, cb.lo, cb.hi);
      if (b && b.pts.length >= 3) g.appendChild(S.g('rs-grid-cell rs-grid-now rs-grid-entry' + (b.projected ? ' rs-projected' : ''), [S.poly(b.pts, true, 'rs-grid-cell-shape')]));
    }
    if (r) {
      g.appendChild(D.ray(view, r.P0, r.V, {cls: 'rs-ray-active', ticks: true}));
      if (!view.inPlane(r.P0, r.V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
      var te = G.num(step.t_entry), tx = G.num(step.t_exit);
      if (step.hit !== false && isFinite(te) && isFinite(tx)) {
        g.appendChild(D.intervalBar(view, r.P0, r.V, Math.max(0, te), tx, 0, 'rs-interval-now'));
        var sb = barSide(view, r.V);
        g.appendChild(D.tMark(view, r.P0, r.V, te, ['t', {sub: 'entry'}], 'rs-bvt rs-bvt-now', sb, 14));
        g.appendChild(D.tMark(view, r.P0, r.V, tx, ['t', {sub: 'exit'}], 'rs-bvt rs-bvt-now', sb, 14));
      }
    }
    var P = G.vec(step.P);
    if (step.hit !== false && G.finite(P)) g.appendChild(D.point(view, P, 'P', 'rs-grid-entry-point', 8, -9, 4.5));
    if (step.hit === false) g.appendChild(D.caption(view, tr(view, 'view.grid.miss'), 2));
    /* The card: the grid in numbers. */
    var res = arr(step.resolution);
    var box = D.inset(view, 280, step.hit === false ? 84 : 154, tr(view, 'view.grid.setup'));
    box.g.setAttribute('class', 'rs-inset rs-grid-card');
    var y = 40;
    line(box.g, 12, y, [tr(view, 'word.resolution') + ': ', [res.join(' × '), 'rs-card-val rs-grid-res']]); y += 18;
    line(box.g, 12, y, [tr(view, 'word.cellsize') + ': ', [vec3s(step.cell_size), 'rs-card-val']]); y += 18;
    if (step.hit !== false) {
      line(box.g, 12, y, ['t_entry = ', [F.num(step.t_entry), 'rs-card-val'], '   t_exit = ', [F.num(step.t_exit), 'rs-card-val']]); y += 18;
      line(box.g, 12, y, ['P = ', [vec3s(step.P), 'rs-card-val']]); y += 18;
      line(box.g, 12, y, [tr(view, 'word.entrycell') + ': ', [ijk(step.cell), 'rs-card-min rs-grid-entry-cell']]); y += 18;
      line(box.g, 12, y, ['step = ', [ijk(step.step), 'rs-card-val']]); y += 18;
    } else {
      line(box.g, 12, y, [[tr(view, 'res.miss'), 'rs-card-decision rs-decision-leave']]);
    }
    g.appendChild(box.g);
    /* The entry cell close up, with the first tMax of each axis. */
    if (cb && r && step.hit !== false) {
      var pb = D.boxPoints(view, cb.lo, cb.hi);
      if (!pb || pb.pts.length < 3 || polySize(pb.pts) < 110) {
        var one = Object.assign({}, step, {next_axis: null, prims: []});
        var cu = gridCloseUp(view, grid, cb.lo, cb.hi, [one], one, r);
        g.appendChild(cu);
      }
    }
    return g;
  };

  /* ---- formulas ---- */

  RS.formulas['grid.setup'] = function (step, ctx) {
    var f = F.formula, out = [];
    var res = arr(step.resolution);
    out.push(f(ctx.t('word.grid') + ' {min} .. {max}:  ' + ctx.t('word.resolution') + ' ' + res.join(' × ') + ',  ' + ctx.t('word.cellsize') + ' {cell_size}', step));
    if (step.hit === false) { out.push({node: f(ctx.t('word.grid.miss'), step), tone: 'miss'}); return out; }
    out.push(f('[t_{entry}, t_{exit}] = [{t_entry}, {t_exit}],   P = P_0 + t_{entry} V = {P}', step));
    out.push(f(ctx.t('word.entrycell') + ' = floor((P − min) / ' + ctx.t('word.cellsize') + ') = {cell},   step = {step}', step));
    out.push(f('tMax = {tMax},   tDelta = {tDelta}', step));
    return out;
  };

  RS.formulas['grid.cell'] = function (step, ctx) {
    var f = F.formula, out = [];
    out.push(f(ctx.t('word.cell') + ' {cell}, index {index}:  [t_{entry}, t_{exit}] = [{t_entry}, {t_exit}]', step));
    var tm = arr(step.tMax);
    var v = Object.assign({}, step, {tx: tm[0], ty: tm[1], tz: tm[2]});
    if (step.next_axis) out.push({node: f(ctx.t('word.nextaxis') + ' = argmin(tMax) = ' + lit(step.next_axis) + ':  tMax = ({tx}, {ty}, {tz})', v), tone: 'cur'});
    else out.push({node: f('tMax = ({tx}, {ty}, {tz}):  ' + ctx.t('word.grid.edge'), v), tone: 'cur'});
    if (step.prims !== undefined) {
      out.push(f(ctx.t('word.prims') + ' ' + list(step.prims) + ':  ' + ctx.t('word.tested') + ' ' + list(step.tested) + ',  ' + ctx.t('word.skipped.mailbox') + ' ' + list(step.skipped), step));
    }
    out.push(f('min\\_t = {min_t}  (' + ctx.t('word.closestprim') + ' ' + lit(step.closest) + ')', step));
    if (step.decision === 'stop') out.push({node: f('t_{exit} = {t_exit} ≥ min\\_t = {min_t}  →  ' + ctx.t('word.walk.stop.why'), step), tone: 'hit'});
    else if (step.decision === 'leave') out.push({node: f(ctx.t('word.walk.leave.why'), step), tone: 'miss'});
    else if (step.decision === 'next') out.push({node: f('t_{exit} = {t_exit} < min\\_t = {min_t}  →  ' + ctx.t('word.walk.next.why') + ' ' + (step.next_axis || ''), step), tone: 'ok'});
    return out;
  };
})(window.RS = window.RS || {});
