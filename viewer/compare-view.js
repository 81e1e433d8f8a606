/* compare-view.js: the compare view (issue 15): two traces of one pixel side by side, their
 * steps aligned by RS.compare.align (compare_align.js, the same rows as `raystep diff`).
 * Two columns of aligned steps, a side's missing steps shown as gaps, differences marked
 * (the kind differs; the fields that differ, with both values; the same); a stepper through
 * the aligned rows (both sides together) and the current row's two steps drawn side by side
 * with the player's own drawing of one step (RS.draw.stepNode). The verdict line says
 * whether both reach the same hit. Lessons 04, 07, 15 and 19: one question answered two
 * ways (the algebraic or the geometric sphere, edge normals or areas, list or an accelerator).
 *
 * Opened by #compare=FILE beside a lesson's address (FILE: a trace of the lesson list, by
 * its file or its name; for an `--accel all` trace, #compare=RUN or RUN,RUN names its runs),
 * by picking or dropping two files, or by the toolbar's run pickers of an `--accel all`
 * trace. Its strings are here, in both languages. Lesson: 04, 07, 15, 19. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, S = RS.svg, G = RS.geom, F = RS.format;

  var TEXT = {
    pt: {title: 'Comparação', close: 'Fechar comparação', prev: 'Linha anterior', next: 'Próxima linha',
         row: 'linha', gap: 'lacuna: este lado não tem este passo', same: 'igual', kind: 'tipo difere',
         fields: 'campos diferem', onlyA: 'só em A', onlyB: 'só em B', sameHit: 'mesmo acerto: objeto',
         prim: 'primitiva', diffHits: 'acertos diferentes', bothMiss: 'mesmo resultado: nenhum acerto',
         counts: 'alinhados {m} · só em A {a} · só em B {b} · diferentes {d}', runs: 'Comparar execuções',
         go: 'Comparar', none: 'nenhum', field: 'campo'},
    en: {title: 'Compare', close: 'Close compare', prev: 'Previous row', next: 'Next row',
         row: 'row', gap: 'gap: this side has no such step', same: 'same', kind: 'kind differs',
         fields: 'fields differ', onlyA: 'only in A', onlyB: 'only in B', sameHit: 'same hit: object',
         prim: 'primitive', diffHits: 'different hits', bothMiss: 'same outcome: no hit',
         counts: 'aligned {m} · only in A {a} · only in B {b} · differing {d}', runs: 'Compare runs',
         go: 'Compare', none: 'none', field: 'field'}
  };
  Player.prototype._ct = function (key) { return (TEXT[this.lang] || TEXT.en)[key]; };

  /* #compare=... as the page was opened: read before the player rewrites the address. */
  var wanted = (function () {
    /* (No location where the scripts run without a page: tests/viewer/kit.test.js.) */
    var m = /(?:^#|&)compare=([^&]*)/.exec(String((window.location && window.location.hash) || ''));
    try { return m ? decodeURIComponent(m[1]) : null; } catch (e) { return null; }
  })();

  /* ---- opening ---- */

  /* a, b: {doc, run (or null), name}. Shows a message (and stays in the player) when a side
   * is not a trace to compare. */
  Player.prototype.openCompare = function (a, b) {
    var sa, sb;
    try {
      sa = RS.compare.side(a.doc, a.run);
      sb = RS.compare.side(b.doc, b.run);
    } catch (e) {
      this.showError(this._ct('title') + ': ' + e.message);
      return false;
    }
    this.stop();
    this.cmp = {a: a, b: b, sa: sa, sb: sb, res: RS.compare.align(sa, sb), row: 0,
                ixA: RS.player.buildIndex(a.doc), ixB: b.doc === a.doc ? null : RS.player.buildIndex(b.doc)};
    if (!this.cmp.ixB) this.cmp.ixB = this.cmp.ixA;
    this._buildCompare();
    this.compareGo(0);
    return true;
  };

  Player.prototype.closeCompare = function () {
    var E = this.el;
    this.cmp = null;
    if (E.cmp) { E.cmp.remove(); E.cmp = null; }
    E.main.hidden = false;
    E.transport.hidden = !this.trace;
  };

  /* Two files picked or dropped together. */
  Player.prototype.openCompareFiles = function (files) {
    var self = this, docs = [], left = 2;
    Array.prototype.slice.call(files, 0, 2).forEach(function (file, k) {
      var reader = new FileReader();
      reader.onload = function () {
        try { docs[k] = {doc: RS.app.parseTrace(String(reader.result)), run: null, name: file.name}; }
        catch (e) { docs[k] = {error: file.name + ': ' + e.message}; }
        if (--left) return;
        var bad = docs.filter(function (d) { return d.error; });
        if (bad.length) { self.showError(self.t('app.error') + ' ' + bad[0].error); return; }
        /* One `--accel all` trace beside another: compare their first runs. */
        docs.forEach(function (d) { if (Array.isArray(d.doc.runs) && d.doc.runs.length) d.run = d.doc.runs[0].accel; });
        self.openCompare(docs[0], docs[1]);
      };
      reader.onerror = function () { docs[k] = {error: file.name}; if (!--left) self.showError(self.t('app.error') + ' ' + file.name); };
      reader.readAsText(file);
    });
  };

  /* The hook at the end of Player.open: the run pickers of an `--accel all` trace, and
   * #compare=... of the address the page was opened with (once). */
  Player.prototype._compareAfterOpen = function () {
    var shown = !!(this.el.cmpRuns && !this.el.cmpRuns.hidden);
    this._runPickers();
    /* Showing or hiding the run pickers changes the toolbar's height, so the diagram drawn
     * before them would be scaled to its new box: draw it again at its true size (the truth
     * test measures drawn points against the ray in pixels). Only then: the first drawing
     * of a big trace's step costs a second or more on a loaded machine (issue 13). */
    if (this.ix && this._renderDiagram && shown !== !this.el.cmpRuns.hidden) {
      this._wrapSize = null;
      this._renderDiagram();
    }
    if (this.cmp) this.closeCompare();
    if (wanted === null) return;
    var want = wanted;
    wanted = null;
    var tr = this.trace, runs = Array.isArray(tr.runs) ? tr.runs.map(function (r) { return r.accel; }) : null;
    var me = {doc: tr, run: null, name: this.meta.name || ''};
    if (runs) {
      var two = want.split(',');
      if (two.length === 1) two.unshift(runs[0]);
      this.openCompare({doc: tr, run: two[0], name: two[0]}, {doc: tr, run: two[1], name: two[1]});
      return;
    }
    var cur = this.lessons[this.meta.lessonIndex];
    var pick = null;
    this.lessons.forEach(function (l) {
      if (pick || !l || l === cur) return;
      var sameLesson = !cur || l.lesson === cur.lesson;
      if (l.file === want || (sameLesson && (l.name === want || l.file === (cur ? cur.lesson : '') + '.' + want + '.json'))) pick = l;
    });
    if (!pick) { this.showError(this._ct('title') + ': ' + this.t('app.error') + ' ' + want); return; }
    this.openCompare(me, {doc: pick.trace, run: null, name: pick.file || pick.name});
  };

  /* Two drop-downs of runs and a button in the toolbar, for an `--accel all` trace. */
  Player.prototype._runPickers = function () {
    var self = this, E = this.el, tr = this.trace;
    if (!E.cmpRuns) {
      E.cmpRunA = h('select', {'class': 'rs-select rs-cv-run-a'});
      E.cmpRunB = h('select', {'class': 'rs-select rs-cv-run-b'});
      E.cmpRunGo = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-cv-run-go', on: {click: function () {
        self.openCompare({doc: self.trace, run: E.cmpRunA.value, name: E.cmpRunA.value}, {doc: self.trace, run: E.cmpRunB.value, name: E.cmpRunB.value});
      }}});
      E.cmpRuns = h('div', {'class': 'rs-cv-runs'}, [E.cmpRunA, E.cmpRunB, E.cmpRunGo]);
      E.toolbar.insertBefore(E.cmpRuns, E.resetBtn);
    }
    var runs = tr && Array.isArray(tr.runs) ? tr.runs.map(function (r) { return String(r.accel); }) : [];
    E.cmpRuns.hidden = runs.length < 2;
    [E.cmpRunA, E.cmpRunB].forEach(function (sel, k) {
      while (sel.firstChild) sel.removeChild(sel.firstChild);
      runs.forEach(function (r) { sel.appendChild(h('option', {value: r, text: r})); });
      if (runs.length > 1) sel.value = runs[k];
      sel.setAttribute('aria-label', self._ct('runs') + ' ' + (k ? 'B' : 'A'));
    });
    E.cmpRunGo.textContent = this._ct('runs');
  };

  /* ---- the page ---- */

  Player.prototype._buildCompare = function () {
    var self = this, E = this.el, c = this.cmp;
    if (E.cmp) E.cmp.remove();
    E.main.hidden = true;
    E.transport.hidden = true;
    E.banner.hidden = true;
    E.cmpPrev = h('button', {type: 'button', 'class': 'rs-btn rs-cv-prev', text: '←', title: this._ct('prev'), 'aria-label': this._ct('prev'),
                             on: {click: function () { self.compareGo(c.row - 1); }}});
    E.cmpNext = h('button', {type: 'button', 'class': 'rs-btn rs-cv-next', text: '→', title: this._ct('next'), 'aria-label': this._ct('next'),
                             on: {click: function () { self.compareGo(c.row + 1); }}});
    E.cmpCounter = h('span', {'class': 'rs-cv-counter'});
    E.cmpVerdict = h('p', {'class': 'rs-cv-verdict ' + (c.res.sameHit ? 'rs-cv-samehit' : 'rs-cv-diffhit'), role: 'status', text: this._verdict()});
    var counts = this._ct('counts').replace('{m}', c.res.matched).replace('{a}', c.res.onlyA).replace('{b}', c.res.onlyB).replace('{d}', c.res.differing);
    E.cmpDiagrams = h('div', {'class': 'rs-cv-diagrams'}, [E.cmpDiagA = h('div', {'class': 'rs-cv-diagram rs-cv-side-a'}), E.cmpDiagB = h('div', {'class': 'rs-cv-diagram rs-cv-side-b'})]);
    E.cmpDetail = h('div', {'class': 'rs-cv-detail'});
    E.cmpRows = h('div', {'class': 'rs-cv-rows', role: 'listbox', tabindex: '0'});
    E.cmpRows.addEventListener('click', function (ev) {
      var row = ev.target.closest ? ev.target.closest('[data-row]') : null;
      if (row) self.compareGo(parseInt(row.getAttribute('data-row'), 10));
    });
    var frag = document.createDocumentFragment();
    c.res.rows.forEach(function (r, k) { frag.appendChild(self._compareRow(r, k)); });
    E.cmpRows.appendChild(frag);
    E.cmp = h('section', {'class': 'rs-cv'}, [
      h('div', {'class': 'rs-cv-head'}, [
        h('h2', {'class': 'rs-cv-title', text: this._ct('title')}),
        h('span', {'class': 'rs-cv-names', text: 'A: ' + sideName(c.a) + '   B: ' + sideName(c.b)}),
        h('div', {'class': 'rs-spacer'}),
        E.cmpPrev, E.cmpCounter, E.cmpNext,
        h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-cv-close', text: this._ct('close'), on: {click: function () { self.closeCompare(); }}})
      ]),
      E.cmpVerdict,
      h('p', {'class': 'rs-cv-counts', text: counts}),
      E.cmpDiagrams,
      h('div', {'class': 'rs-cv-lower'}, [
        h('div', {'class': 'rs-cv-list'}, [
          h('div', {'class': 'rs-cv-colhead'}, [h('span', {text: 'A'}), h('span', {text: 'B'}), h('span', {text: ''})]),
          E.cmpRows]),
        E.cmpDetail])
    ]);
    this.root.insertBefore(E.cmp, E.main);
  };

  function sideName(s) { return String(s.name || '') + (s.run && s.name !== s.run ? ' #' + s.run : ''); }

  /* "same hit: object 3, primitive 3, t = 4.5" or "different hits (A: …; B: …)". */
  Player.prototype._verdict = function () {
    var c = this.cmp, ha = c.sa.hit, hb = c.sb.hit;
    function hitText(x) { return x ? x.object + '/' + x.prim + ', t = ' + F.full(x.t) : this._ct('none'); }
    if (c.res.sameHit) return ha ? this._ct('sameHit') + ' ' + ha.object + ', ' + this._ct('prim') + ' ' + ha.prim + ', t = ' + F.full(ha.t) : this._ct('bothMiss');
    return this._ct('diffHits') + ' (A: ' + hitText.call(this, ha) + '; B: ' + hitText.call(this, hb) + ')';
  };

  /* What a row's two steps differ in: 'same', 'kind', 'fields', or 'onlyA' / 'onlyB'. */
  function rowClass(c, r) {
    if (r.a < 0) return 'onlyB';
    if (r.b < 0) return 'onlyA';
    if (r.same) return 'same';
    return c.sa.steps[r.a].kind !== c.sb.steps[r.b].kind ? 'kind' : 'fields';
  }

  function stepLabel(step) {
    var bits = ['#' + step.id, String(step.kind)];
    if (typeof step.object === 'number') bits.push('obj ' + step.object);
    if (typeof step.node === 'number') bits.push('node ' + step.node);
    if (step.hit === true || step.hit === false) bits.push(step.hit ? 'hit' : 'miss');
    return bits.join(' ');
  }

  Player.prototype._compareRow = function (r, k) {
    var c = this.cmp, cls = rowClass(c, r);
    var gap = this._ct('gap');
    function cell(steps, i, j, side) {
      if (i < 0) return h('span', {'class': 'rs-cv-cell rs-cv-gap', title: gap, text: '—'});
      /* A test with its scene.closest: the primitive it tested, which the rows align on. */
      var prim = j >= 0 && typeof steps[j].prim === 'number' ? ' prim ' + steps[j].prim : '';
      return h('span', {'class': 'rs-cv-cell rs-cv-side-' + side, text: stepLabel(steps[i]) + prim + (j >= 0 ? ' → ' + steps[j].kind : '')});
    }
    return h('div', {'class': 'rs-cv-row rs-cv-' + cls, role: 'option', 'data-row': String(k),
                     'data-a': r.a < 0 ? '' : String(r.a), 'data-b': r.b < 0 ? '' : String(r.b), 'data-mark': cls}, [
      cell(c.sa.steps, r.a, r.aClosest, 'a'), cell(c.sb.steps, r.b, r.bClosest, 'b'),
      h('span', {'class': 'rs-cv-mark', text: this._ct(cls)})
    ]);
  };

  /* The language changed: the view again in it, on the same row. */
  Player.prototype._relabelCompare = function () {
    var row = this.cmp.row;
    this._buildCompare();
    this.cmp.row = 0;
    this.compareGo(row);
    this._runPickers();
  };

    /* ---- stepping ---- */

  Player.prototype.compareGo = function (k) {
    var c = this.cmp, E = this.el, n = c.res.rows.length;
    if (!n) { E.cmpCounter.textContent = '0 / 0'; return; }
    k = Math.max(0, Math.min(n - 1, k | 0));
    var old = E.cmpRows.children[c.row];
    if (old) { old.classList.remove('rs-cv-current'); old.setAttribute('aria-selected', 'false'); }
    c.row = k;
    var cur = E.cmpRows.children[k];
    cur.classList.add('rs-cv-current');
    cur.setAttribute('aria-selected', 'true');
    /* Scroll the list alone (scrollIntoView would move the whole page too). */
    var top = cur.offsetTop - E.cmpRows.offsetTop, box = E.cmpRows;
    if (top < box.scrollTop) box.scrollTop = top;
    else if (top + cur.offsetHeight > box.scrollTop + box.clientHeight) box.scrollTop = top + cur.offsetHeight - box.clientHeight;
    E.cmpCounter.textContent = this._ct('row') + ' ' + (k + 1) + ' / ' + n;
    E.cmpPrev.disabled = k <= 0;
    E.cmpNext.disabled = k >= n - 1;
    var r = c.res.rows[k];
    this._compareDiagram(E.cmpDiagA, c.a.doc, c.ixA, r.a, 'A');
    this._compareDiagram(E.cmpDiagB, c.b.doc, c.ixB, r.b, 'B');
    this._compareDetail(r);
  };

  /* The keys in the compare view: ← → a row, Home End the first and last. Returns whether
   * the key was the compare view's (player-keys.js). */
  Player.prototype._compareKey = function (ev) {
    var c = this.cmp;
    switch (ev.key) {
      case 'ArrowRight': this.compareGo(c.row + 1); return true;
      case 'ArrowLeft': this.compareGo(c.row - 1); return true;
      case 'Home': this.compareGo(0); return true;
      case 'End': this.compareGo(c.res.rows.length - 1); return true;
      case 'Escape': this.closeCompare(); return true;
      default: return false;
    }
  };

  /* The fields the current row's steps differ in, each with both values (and the same for
   * a test's scene.closest). */
  Player.prototype._compareDetail = function (r) {
    var c = this.cmp, E = this.el, self = this;
    while (E.cmpDetail.firstChild) E.cmpDetail.removeChild(E.cmpDetail.firstChild);
    if (r.a < 0 || r.b < 0) {
      E.cmpDetail.appendChild(h('p', {'class': 'rs-cv-note', text: (r.a < 0 ? 'A' : 'B') + ': ' + this._ct('gap')}));
      return;
    }
    var pairs = [[r.a, r.b]];
    if (r.aClosest >= 0 && r.bClosest >= 0) pairs.push([r.aClosest, r.bClosest]);
    var any = false;
    pairs.forEach(function (p) {
      var x = c.sa.steps[p[0]], y = c.sb.steps[p[1]], d = RS.compare.differences(x, y);
      var names = d.differs.concat(d.onlyA, d.onlyB);
      if (!names.length) return;
      any = true;
      var rows = [h('tr', {}, [h('th', {text: self._ct('field')}), h('th', {text: 'A #' + x.id}), h('th', {text: 'B #' + y.id})])];
      names.forEach(function (f) {
        rows.push(h('tr', {'data-field': f}, [h('td', {text: f}), h('td', {text: f in x ? F.full(x[f]) : '—'}), h('td', {text: f in y ? F.full(y[f]) : '—'})]));
      });
      E.cmpDetail.appendChild(h('table', {'class': 'rs-cv-table'}, rows));
    });
    if (!any) E.cmpDetail.appendChild(h('p', {'class': 'rs-cv-note', text: this._ct('same')}));
  };

  /* One side's step drawn as the player draws it: the scene's context and the step, in the
   * ray plane of the test (geometry.js), without pan or zoom. */
  Player.prototype._compareDiagram = function (box, trace, ix, index, label) {
    while (box.firstChild) box.removeChild(box.firstChild);
    var w = Math.max(240, Math.round(box.clientWidth) || 480), hgt = Math.max(220, Math.round(box.clientHeight) || 340);
    var svg = S.el('svg', {'class': 'rs-cv-svg', xmlns: S.NS, role: 'img', viewBox: '0 0 ' + w + ' ' + hgt, width: String(w), height: String(hgt),
                           'data-step': index < 0 ? '' : String(index)});
    box.appendChild(svg);
    svg.appendChild(S.rect(0, 0, w, hgt, 'rs-bg'));
    var step = index >= 0 ? trace.steps[index] : null;
    if (!step) {
      svg.appendChild(S.text([14, 24], label + ': ' + this._ct('gap'), 'rs-step-tag rs-cv-gap-tag'));
      return;
    }
    try {
      var base = G.makeFrame(trace, 'ray'), tf = G.testFrame(step, base), frame = tf || base;
      var bounds = (tf && G.testBounds(tf, step)) || G.contextBounds(trace, frame);
      var view = new G.View(frame, {width: w, height: hgt, bounds: bounds, zoom: 1, pan: [0, 0], margin: [36, 40, 44, 48]});
      view.frameId = tf ? 'test:' + step.id : 'camera';
      view.trace = trace; view.ix = ix; view.lang = this.lang; view.index = index; view.sub = null;
      var ctx = S.g('rs-layer-context'), layer = S.g('rs-layer-step'), over = S.g('rs-layer-over');
      ctx.appendChild(RS.draw.context(view));
      layer.appendChild(RS.draw.stepNode(step, view));
      svg.appendChild(ctx); svg.appendChild(layer); svg.appendChild(over);
      RS.layout.insets(layer, view, step, {collapsed: {}}, function () {});
      RS.layout.labels(layer, ctx, over, view);
    } catch (e) { this.lastError = e; }
    svg.appendChild(S.text([14, 24], label + '  #' + step.id + '  ' + String(step.kind), 'rs-step-tag'));
  };
})(window.RS = window.RS || {});
