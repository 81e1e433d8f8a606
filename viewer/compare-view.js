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
 * by a lesson's compared pair (lesson.json's "compare", a button in the toolbar, with its
 * caption), by picking or dropping two files, by the toolbar's run pickers of an `--accel
 * all` trace, or at once in a page of `raystep trace ... --compare OPTIONS --html` (the
 * second trace in the element window.RS_EMBEDDED_COMPARE names; #compare=pair). The address
 * keeps the pair and the row (&compare=...&row=K, player-address.js): reload, back and
 * forward return to it. Both sides step together (← →) or one alone (a, Shift+A; b,
 * Shift+B: the next or previous row where that side has a step). The list of rows draws
 * only the rows in sight (ROW_H each), so a comparison of 20,000 rows opens and steps at
 * once. Its strings are here, in both languages. Lesson: 04, 07, 15, 19. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, S = RS.svg, G = RS.geom, F = RS.format;

  var TEXT = {
    pt: {title: 'Comparação', close: 'Fechar comparação', prev: 'Linha anterior', next: 'Próxima linha',
         row: 'linha', gap: 'lacuna: este lado não tem este passo', same: 'igual', kind: 'tipo difere',
         fields: 'campos diferem', onlyA: 'só em A', onlyB: 'só em B', sameHit: 'mesmo acerto: objeto',
         prim: 'primitiva', diffHits: 'acertos diferentes', bothMiss: 'mesmo resultado: nenhum acerto',
         counts: 'alinhados {m} · só em A {a} · só em B {b} · diferentes {d}', runs: 'Comparar execuções',
         go: 'Comparar', none: 'nenhum', field: 'campo', exitA: 'saída antecipada em A', exitB: 'saída antecipada em B',
         aNext: 'Próximo passo de A (a)', aPrev: 'Passo anterior de A (Shift+A)', bNext: 'Próximo passo de B (b)', bPrev: 'Passo anterior de B (Shift+B)',
         both: 'os dois', pair: 'Comparar: {a} × {b}', steps: 'passo'},
    en: {title: 'Compare', close: 'Close compare', prev: 'Previous row', next: 'Next row',
         row: 'row', gap: 'gap: this side has no such step', same: 'same', kind: 'kind differs',
         fields: 'fields differ', onlyA: 'only in A', onlyB: 'only in B', sameHit: 'same hit: object',
         prim: 'primitive', diffHits: 'different hits', bothMiss: 'same outcome: no hit',
         counts: 'aligned {m} · only in A {a} · only in B {b} · differing {d}', runs: 'Compare runs',
         go: 'Compare', none: 'none', field: 'field', exitA: 'early exit in A', exitB: 'early exit in B',
         aNext: 'Next step of A (a)', aPrev: 'Previous step of A (Shift+A)', bNext: 'Next step of B (b)', bPrev: 'Previous step of B (Shift+B)',
         both: 'both', pair: 'Compare: {a} × {b}', steps: 'step'}
  };
  Player.prototype._ct = function (key) { return (TEXT[this.lang] || TEXT.en)[key]; };

  /* #compare=...&row=K as the page was opened: read before the player rewrites the
   * address. `stepOnly`: the address names a step but no compare (a compared page whose
   * view was closed before a reload stays closed). */
  var initial = (function () {
    /* (No location where the scripts run without a page: tests/viewer/kit.test.js.) */
    var hash = String((window.location && window.location.hash) || '');
    var m = /(?:^#|&)compare=([^&]*)/.exec(hash), r = /(?:^#|&)row=(\d+)/.exec(hash);
    var want = null;
    try { want = m ? decodeURIComponent(m[1]) : null; } catch (e) { want = null; }
    return {want: want, row: r ? parseInt(r[1], 10) : 0, stepOnly: !m && /(?:^#|&)step=/.test(hash)};
  })();
  var wanted = initial.want;

  /* The rows' height in the list, in CSS pixels (style.css .rs-cv-row), and how many rows
   * beyond those in sight are drawn on each side; a list of at most WHOLE rows is drawn
   * whole. */
  var ROW_H = 20, PAD = 20, WHOLE = 400;

  /* A compared page's second trace (window.RS_EMBEDDED_COMPARE), once read. */
  var embedded = null;

  /* ---- opening ---- */

  /* a, b: {doc, run (or null), name}. Shows a message (and stays in the player) when a side
   * is not a trace to compare. */
  Player.prototype.openCompare = function (a, b, how) {
    var sa, sb;
    how = how || {};
    try {
      sa = RS.compare.side(a.doc, a.run);
      sb = RS.compare.side(b.doc, b.run);
    } catch (e) {
      this.showError(this._ct('title') + ': ' + e.message);
      return false;
    }
    this.stop();
    this.cmp = {a: a, b: b, sa: sa, sb: sb, res: RS.compare.align(sa, sb), row: -1,
                want: typeof how.want === 'string' ? how.want : null, caption: how.caption || null,
                ixA: RS.player.buildIndex(a.doc), ixB: b.doc === a.doc ? null : RS.player.buildIndex(b.doc)};
    if (!this.cmp.ixB) this.cmp.ixB = this.cmp.ixA;
    this._buildCompare();
    this.compareGo(how.row || 0, {push: !!how.push});
    return true;
  };

  /* push: the user closed it (a new entry in the history, so Back returns to it); not
   * when the address itself closed it, or another trace was opened. */
  Player.prototype.closeCompare = function (push) {
    var E = this.el, had = !!(this.cmp && this.cmp.want !== null);
    this.cmp = null;
    if (E.cmp) { E.cmp.remove(); E.cmp = null; }
    E.main.hidden = false;
    E.transport.hidden = !this.trace;
    if (push && had && this.trace) this._setHash(this.index, undefined, true);
  };

  /* &compare=...&row=K for the address (player-address.js), when the pair can be found
   * again from it. */
  Player.prototype._compareHash = function () {
    var c = this.cmp;
    if (!c || c.want === null || c.row < 0) return '';
    return '&compare=' + encodeURIComponent(c.want) + '&row=' + c.row;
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
    var shown = !!(this.el.cmpRuns && !this.el.cmpRuns.hidden), tall = this.el.toolbar.offsetHeight;
    this._runPickers();
    this._pairButtons();
    /* Showing or hiding the run pickers or the lesson's pair buttons can change the
     * toolbar's height, so the diagram drawn before them would be scaled to its new box:
     * draw it again at its true size (the truth test measures drawn points against the ray
     * in pixels). Only then: the first drawing of a big trace's step costs a second or
     * more on a loaded machine (issue 13). */
    if (this.ix && this._renderDiagram && (shown !== !this.el.cmpRuns.hidden || tall !== this.el.toolbar.offsetHeight)) {
      this._wrapSize = null;
      this._renderDiagram();
    }
    if (this.cmp) this.closeCompare(false);
    var pend = this._cmpPending || null;
    this._cmpPending = null;
    if (!pend && wanted !== null) pend = {want: wanted, row: initial.row};
    wanted = null;
    /* A compared page opens in the compare view, unless its address says it was closed. */
    if (window.RS_EMBEDDED_COMPARE && !this._embeddedSeen) {
      this._embeddedSeen = true;
      if (!pend && !initial.stepOnly) pend = {want: 'pair', row: initial.row};
    }
    if (pend) this._openWanted(pend.want, pend.row, false);
  };

  /* The pair an address names: `pair` (a compared page's two traces), RUN or RUN,RUN (an
   * `--accel all` trace), or a trace of the lesson list by its file or name. push: a new
   * entry in the history. */
  Player.prototype._openWanted = function (want, row, push) {
    var tr = this.trace;
    if (!tr) return false;
    if (want === 'pair') return this._openEmbedded(row, push);
    var runs = Array.isArray(tr.runs) ? tr.runs.map(function (r) { return r.accel; }) : null;
    if (runs) {
      var two = want.split(',');
      if (two.length === 1) two.unshift(runs[0]);
      return this.openCompare({doc: tr, run: two[0], name: two[0], names: this.meta.objectNames}, {doc: tr, run: two[1], name: two[1], names: this.meta.objectNames},
                              {want: two.join(','), row: row, push: push});
    }
    var me = {doc: tr, run: null, name: this.meta.name || '', names: this.meta.objectNames};
    var cur = this.lessons[this.meta.lessonIndex];
    var pick = null;
    this.lessons.forEach(function (l) {
      if (pick || !l || l === cur) return;
      var sameLesson = !cur || l.lesson === cur.lesson;
      if (l.file === want || (sameLesson && (l.name === want || l.file === (cur ? cur.lesson : '') + '.' + want + '.json'))) pick = l;
    });
    if (!pick) { this.showError(this._ct('title') + ': ' + this.t('app.error') + ' ' + want); return false; }
    /* The lesson's own pair (lesson.json "compare"): its caption too. */
    var pair = cur && Array.isArray(cur.compare) ? cur.compare.filter(function (p) { return p && p.with === pick.file; })[0] : null;
    return this.openCompare(me, {doc: pick.trace, run: null, name: pick.file || pick.name, names: pick.objectNames},
                            {want: pick.file || want, row: row, push: push, caption: pair ? pair.caption : null});
  };

  /* A compared page: its second trace, read once the page is whole and the first trace's
   * parts are all in (the alignment needs both whole). */
  Player.prototype._openEmbedded = function (row, push) {
    var self = this, tr = this.trace, spec = window.RS_EMBEDDED_COMPARE;
    if (!spec) return false;
    function ready() { return document.readyState !== 'loading' && self.ix && self.ix.loaded >= self.ix.n; }
    function open() {
      if (self.trace !== tr) return;
      if (!ready()) { setTimeout(open, 30); return; }
      if (!embedded) {
        var el = document.getElementById(String(spec.element));
        try { embedded = RS.app.parseTrace(el ? el.textContent : '', self.lang); }
        catch (e) { self.showError(self._ct('title') + ': ' + e.message); return; }
        if (el) el.textContent = '';   /* read: the page's text is not held twice */
      }
      self.openCompare({doc: tr, run: null, name: String(spec.a || 'A')},
                       {doc: embedded, run: null, name: String(spec.b || 'B')}, {want: 'pair', row: row, push: push});
    }
    open();
    return true;
  };

  /* The lesson's compared pairs (lesson.json "compare", in traces/index.js beside the
   * first trace of each): one button each in the toolbar, the pair one click away. */
  Player.prototype._pairButtons = function () {
    var self = this, E = this.el;
    if (!E.cmpPairs) {
      E.cmpPairs = h('div', {'class': 'rs-cv-pairs'});
      E.toolbar.insertBefore(E.cmpPairs, E.cmpRuns || E.resetBtn);
    }
    while (E.cmpPairs.firstChild) E.cmpPairs.removeChild(E.cmpPairs.firstChild);
    var cur = this.meta ? this.lessons[this.meta.lessonIndex] : null, list = cur && Array.isArray(cur.compare) ? cur.compare : [];
    var lang = this.lang;
    function label(l) { return l ? (l.label && l.label[lang]) || l.name || l.file : '?'; }
    list.forEach(function (p) {
      var other = self.lessons.filter(function (l) { return l && l.file === p.with; })[0];
      E.cmpPairs.appendChild(h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-cv-pair', 'data-with': String(p.with),
        title: p.caption ? String(p.caption[lang] || p.caption.en || '') : '',
        text: self._ct('pair').replace('{a}', label(cur)).replace('{b}', label(other)),
        on: {click: function () { self._openWanted(p.with, 0, true); }}}));
    });
    E.cmpPairs.hidden = !list.length;
  };

  /* The address changed (back, forward, a link): the compare view it names, or none.
   * Returns whether that settled it (player-address.js then leaves the step alone). */
  Player.prototype._compareFromHash = function () {
    var q = this._parseHash(), c = this.cmp;
    var row = /^\d+$/.test(q.row || '') ? parseInt(q.row, 10) : 0;
    if (q.compare === undefined) {
      if (c) this.closeCompare(false);
      return false;
    }
    var k = this.lessonFromHash();
    if (k >= 0 && k !== this.meta.lessonIndex) {
      this._cmpPending = {want: q.compare, row: row};   /* _compareAfterOpen opens it */
      this.openLesson(k);
      return true;
    }
    if (c && c.want === q.compare) this.compareGo(row);
    else this._openWanted(q.compare, row, false);
    return true;
  };

  /* Two drop-downs of runs and a button in the toolbar, for an `--accel all` trace. */
  Player.prototype._runPickers = function () {
    var self = this, E = this.el, tr = this.trace;
    if (!E.cmpRuns) {
      E.cmpRunA = h('select', {'class': 'rs-select rs-cv-run-a'});
      E.cmpRunB = h('select', {'class': 'rs-select rs-cv-run-b'});
      E.cmpRunGo = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-cv-run-go', on: {click: function () {
        self.openCompare({doc: self.trace, run: E.cmpRunA.value, name: E.cmpRunA.value}, {doc: self.trace, run: E.cmpRunB.value, name: E.cmpRunB.value},
                         {want: E.cmpRunA.value + ',' + E.cmpRunB.value, push: true});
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
    function btn(cls, text, key, on) {
      return h('button', {type: 'button', 'class': 'rs-btn ' + cls, text: text, title: self._ct(key), 'aria-label': self._ct(key), on: {click: on}});
    }
    E.cmpPrev = btn('rs-cv-prev', '←', 'prev', function () { self.compareGo(c.row - 1); });
    E.cmpNext = btn('rs-cv-next', '→', 'next', function () { self.compareGo(c.row + 1); });
    /* One side alone: the next or previous row where that side has a step. */
    E.cmpAPrev = btn('rs-btn-quiet rs-cv-a-prev', 'A ←', 'aPrev', function () { self.compareStep('a', -1); });
    E.cmpANext = btn('rs-btn-quiet rs-cv-a-next', 'A →', 'aNext', function () { self.compareStep('a', 1); });
    E.cmpBPrev = btn('rs-btn-quiet rs-cv-b-prev', 'B ←', 'bPrev', function () { self.compareStep('b', -1); });
    E.cmpBNext = btn('rs-btn-quiet rs-cv-b-next', 'B →', 'bNext', function () { self.compareStep('b', 1); });
    E.cmpCounter = h('span', {'class': 'rs-cv-counter'});
    E.cmpSides = h('span', {'class': 'rs-cv-sidepos'});
    E.cmpVerdict = h('p', {'class': 'rs-cv-verdict ' + (c.res.sameHit ? 'rs-cv-samehit' : 'rs-cv-diffhit'), role: 'status', text: this._verdict()});
    var counts = this._ct('counts').replace('{m}', c.res.matched).replace('{a}', c.res.onlyA).replace('{b}', c.res.onlyB).replace('{d}', c.res.differing);
    E.cmpDiagrams = h('div', {'class': 'rs-cv-diagrams'}, [E.cmpDiagA = h('div', {'class': 'rs-cv-diagram rs-cv-side-a'}), E.cmpDiagB = h('div', {'class': 'rs-cv-diagram rs-cv-side-b'})]);
    E.cmpDetail = h('div', {'class': 'rs-cv-detail'});
    /* Each side's count of steps up to a row, for "A 4 / 28" and stepping one side. */
    var n = c.res.rows.length, posA = new Int32Array(n), posB = new Int32Array(n), ka = 0, kb = 0;
    c.res.rows.forEach(function (r, k) { if (r.a >= 0) ka++; if (r.b >= 0) kb++; posA[k] = ka; posB[k] = kb; });
    c.posA = posA; c.posB = posB; c.nA = ka; c.nB = kb;
    /* The list: a track as tall as every row, holding only the rows in sight. */
    E.cmpTrack = h('div', {'class': 'rs-cv-track'});
    E.cmpTrack.style.height = (n * ROW_H) + 'px';
    E.cmpRows = h('div', {'class': 'rs-cv-rows', role: 'listbox', tabindex: '0', 'aria-label': this._ct('title')}, [E.cmpTrack]);
    E.cmpRows.addEventListener('click', function (ev) {
      var row = ev.target.closest ? ev.target.closest('[data-row]') : null;
      if (row) self.compareGo(parseInt(row.getAttribute('data-row'), 10));
    });
    var queued = false;
    E.cmpRows.addEventListener('scroll', function () {
      if (queued) return;
      queued = true;
      window.requestAnimationFrame(function () { queued = false; if (self.cmp === c) self._cvRows(); });
    });
    c.shown = {from: 0, to: 0};
    var caption = c.caption ? String(c.caption[this.lang] || c.caption.en || '') : '';
    E.cmp = h('section', {'class': 'rs-cv'}, [
      h('div', {'class': 'rs-cv-head'}, [
        h('h2', {'class': 'rs-cv-title', text: this._ct('title')}),
        h('span', {'class': 'rs-cv-names', text: 'A: ' + sideName(c.a) + '   B: ' + sideName(c.b)}),
        h('div', {'class': 'rs-spacer'}),
        h('span', {'class': 'rs-cv-alone', role: 'group'}, [E.cmpAPrev, E.cmpANext, E.cmpBPrev, E.cmpBNext]),
        E.cmpPrev, E.cmpCounter, E.cmpNext,
        h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-cv-close', text: this._ct('close'), on: {click: function () { self.closeCompare(true); }}})
      ]),
      caption ? h('p', {'class': 'rs-cv-caption', text: caption}) : null,
      E.cmpVerdict,
      h('p', {'class': 'rs-cv-counts'}, [document.createTextNode(counts + ' · '), E.cmpSides]),
      E.cmpDiagrams,
      h('div', {'class': 'rs-cv-lower'}, [
        h('div', {'class': 'rs-cv-list'}, [
          h('div', {'class': 'rs-cv-colhead'}, [h('span', {text: 'A'}), h('span', {text: 'B'}), h('span', {text: ''})]),
          E.cmpRows]),
        E.cmpDetail])
    ].filter(Boolean));
    this.root.insertBefore(E.cmp, E.main);
  };

  /* The rows in sight (and PAD more each side) in the track; all of a short list. */
  Player.prototype._cvRows = function () {
    var c = this.cmp, E = this.el, n = c.res.rows.length, from = 0, to = n;
    if (n > WHOLE) {
      var top = E.cmpRows.scrollTop, seen = E.cmpRows.clientHeight || 400;
      from = Math.max(0, Math.floor(top / ROW_H) - PAD);
      to = Math.min(n, Math.ceil((top + seen) / ROW_H) + PAD);
    }
    if (c.shown.from === from && c.shown.to === to && c.shown.current === c.row && c.shown.lang === this.lang) return;
    var track = E.cmpTrack, frag = document.createDocumentFragment();
    while (track.firstChild) track.removeChild(track.firstChild);
    for (var k = from; k < to; k++) frag.appendChild(this._compareRow(c.res.rows[k], k));
    track.appendChild(frag);
    c.shown = {from: from, to: to, current: c.row, lang: this.lang};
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

  /* Which side left its test early where the other has no such exit (the geometric
   * sphere's t_ca < 0 or d² > r² against the algebraic discriminant): 'a', 'b' or ''. */
  function earlyExit(c, r) {
    if (r.a < 0 || r.b < 0) return '';
    var x = c.sa.steps[r.a], y = c.sb.steps[r.b];
    var ex = typeof x.exit === 'string' && x.exit !== '', ey = typeof y.exit === 'string' && y.exit !== '';
    return ex && !('exit' in y) ? 'a' : ey && !('exit' in x) ? 'b' : '';
  }

  function stepLabel(step) {
    var bits = ['#' + step.id, String(step.kind)];
    if (typeof step.object === 'number') bits.push('obj ' + step.object);
    if (typeof step.node === 'number') bits.push('node ' + step.node);
    if (step.hit === true || step.hit === false) bits.push(step.hit ? 'hit' : 'miss');
    if (typeof step.exit === 'string' && step.exit) bits.push('exit ' + step.exit);
    return bits.join(' ');
  }

  Player.prototype._compareRow = function (r, k) {
    var c = this.cmp, cls = rowClass(c, r), exit = earlyExit(c, r);
    var gap = this._ct('gap');
    function cell(steps, i, j, side) {
      if (i < 0) return h('span', {'class': 'rs-cv-cell rs-cv-gap', title: gap, text: '—'});
      /* A test with its scene.closest: the primitive it tested, which the rows align on. */
      var prim = j >= 0 && typeof steps[j].prim === 'number' ? ' prim ' + steps[j].prim : '';
      return h('span', {'class': 'rs-cv-cell rs-cv-side-' + side, text: stepLabel(steps[i]) + prim + (j >= 0 ? ' → ' + steps[j].kind : '')});
    }
    var el = h('div', {'class': 'rs-cv-row rs-cv-' + cls + (k === c.row ? ' rs-cv-current' : '') + (exit ? ' rs-cv-exit' : ''), role: 'option',
                       'aria-selected': k === c.row ? 'true' : 'false', 'data-row': String(k),
                       'data-a': r.a < 0 ? '' : String(r.a), 'data-b': r.b < 0 ? '' : String(r.b), 'data-mark': cls, 'data-exit': exit}, [
      cell(c.sa.steps, r.a, r.aClosest, 'a'), cell(c.sb.steps, r.b, r.bClosest, 'b'),
      h('span', {'class': 'rs-cv-mark', text: this._ct(cls) + (exit ? ' · ' + this._ct(exit === 'a' ? 'exitA' : 'exitB') : '')})
    ]);
    el.style.top = (k * ROW_H) + 'px';
    return el;
  };

  /* The language changed: the view again in it, on the same row. */
  Player.prototype._relabelCompare = function () {
    var row = this.cmp.row;
    this._buildCompare();
    this.cmp.row = -1;
    this.compareGo(row);
    this._runPickers();
    if (this.trace) this._pairButtons();
  };

    /* ---- stepping ---- */

  /* opt.push: a new entry in the history (the view just opened by a click). */
  Player.prototype.compareGo = function (k, opt) {
    var c = this.cmp, E = this.el, n = c.res.rows.length;
    if (!n) { E.cmpCounter.textContent = '0 / 0'; return; }
    k = Math.max(0, Math.min(n - 1, k | 0));
    var moved = k !== c.row;
    c.row = k;
    /* Scroll the list alone (scrollIntoView would move the whole page too). */
    var top = k * ROW_H, box = E.cmpRows, seen = box.clientHeight;
    if (top < box.scrollTop) box.scrollTop = top;
    else if (seen > 0 && top + ROW_H > box.scrollTop + seen) box.scrollTop = top + ROW_H - seen;
    this._cvRows();
    E.cmpCounter.textContent = this._ct('row') + ' ' + (k + 1) + ' / ' + n;
    E.cmpSides.textContent = 'A ' + this._ct('steps') + ' ' + c.posA[k] + ' / ' + c.nA + ' · B ' + this._ct('steps') + ' ' + c.posB[k] + ' / ' + c.nB;
    E.cmpPrev.disabled = k <= 0;
    E.cmpNext.disabled = k >= n - 1;
    E.cmpAPrev.disabled = this._cvFind('a', k, -1) < 0;
    E.cmpANext.disabled = this._cvFind('a', k, 1) < 0;
    E.cmpBPrev.disabled = this._cvFind('b', k, -1) < 0;
    E.cmpBNext.disabled = this._cvFind('b', k, 1) < 0;
    if (moved || opt && opt.redraw !== false) {
      var r = c.res.rows[k];
      this._compareDiagram(E.cmpDiagA, c.a.doc, c.ixA, r.a, 'A', c.a.names);
      this._compareDiagram(E.cmpDiagB, c.b.doc, c.ixB, r.b, 'B', c.b.names);
      this._compareDetail(r);
    }
    /* The address keeps the pair and the row (player-address.js). */
    if (this.trace && c.want !== null) this._setHash(this.index, undefined, !!(opt && opt.push));
  };

  /* The next (dir 1) or previous (-1) row after k where side ('a' or 'b') has a step, or
   * -1. The two sides' steps are in order in the rows, so this walks that side's trace. */
  Player.prototype._cvFind = function (side, k, dir) {
    var rows = this.cmp.res.rows;
    for (var j = k + dir; j >= 0 && j < rows.length; j += dir) if (rows[j][side] >= 0) return j;
    return -1;
  };

  /* One side alone: its next or previous step; the other side shows what is aligned
   * with it (its own step, or a gap). */
  Player.prototype.compareStep = function (side, dir) {
    var j = this._cvFind(side, this.cmp.row, dir);
    if (j >= 0) this.compareGo(j);
  };

  /* The keys in the compare view: ← → a row, Home End the first and last; a, b the next
   * step of side A or B alone, Shift+A, Shift+B the previous. Returns whether the key was
   * the compare view's (player-keys.js). */
  Player.prototype._compareKey = function (ev) {
    var c = this.cmp;
    switch (ev.key) {
      case 'ArrowRight': this.compareGo(c.row + 1); return true;
      case 'ArrowLeft': this.compareGo(c.row - 1); return true;
      case 'Home': this.compareGo(0); return true;
      case 'End': this.compareGo(c.res.rows.length - 1); return true;
      case 'a': this.compareStep('a', 1); return true;
      case 'A': this.compareStep('a', -1); return true;
      case 'b': this.compareStep('b', 1); return true;
      case 'B': this.compareStep('b', -1); return true;
      case 'Escape': this.closeCompare(true); return true;
      default: return false;
    }
  };

  /* The fields the current row's steps differ in, each with both values (and the same for
   * a test's scene.closest); a field one side has not is a gap on that side. */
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
      function td(step, f) { return f in step ? h('td', {text: F.full(step[f])}) : h('td', {'class': 'rs-cv-gap', title: self._ct('gap'), text: '—'}); }
      names.forEach(function (f) { rows.push(h('tr', {'data-field': f}, [h('td', {text: f}), td(x, f), td(y, f)])); });
      E.cmpDetail.appendChild(h('table', {'class': 'rs-cv-table'}, rows));
    });
    if (!any) E.cmpDetail.appendChild(h('p', {'class': 'rs-cv-note', text: this._ct('same')}));
  };

  /* One side's step drawn as the player draws it: the scene's context and the step, in the
   * ray plane of the test (geometry.js), without pan or zoom. */
  /* names: a lesson scene's object names in both languages (traces/index.js), or none. */
  Player.prototype._compareDiagram = function (box, trace, ix, index, label, names) {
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
      view.trace = trace; view.ix = ix; view.lang = this.lang; view.index = index; view.sub = null; view.names = names || null;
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
