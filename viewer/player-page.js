/* player-page.js: the page the player builds inside its root (header, stage, panel,
 * tree, transport), its labels in the current language, the empty page, the error
 * banner, the trace's source line, and the page-wide events (resize, drop a file).
 * Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, S = RS.svg, F = RS.format, I = RS.i18n;

  var SPEEDS = [0.5, 1, 2, 4, 8, 16, 32];
  var pages = 0;   /* a page may hold several players: ids made unique by a count */

  /* The names a screen reader gives the page's parts and the diagram (issue 13 item 4). */
  I.add({
    'a11y.diagram': {pt: 'Diagrama do passo {k} de {n}: {title}', en: 'Diagram of step {k} of {n}: {title}'},
    'a11y.panel': {pt: 'O passo', en: 'The step'},
    'a11y.lang': {pt: 'Idioma', en: 'Language'},
    'a11y.views': {pt: 'Vistas', en: 'Views'},
    'a11y.transport': {pt: 'Passo a passo', en: 'Step by step'}
  });
  var ICONS = {
    first: 'M3 2h2v12H3zM14 2 6 8l8 6z', prev: 'M12 2 4 8l8 6z', play: 'M4 2l10 6-10 6z',
    pause: 'M4 2h3v12H4zM9 2h3v12H9z', next: 'M4 2l8 6-8 6z', last: 'M11 2h2v12h-2zM2 2l8 6-8 6z',
    make: function (name) {
      return S.el('svg', {viewBox: '0 0 16 16', 'aria-hidden': 'true', focusable: 'false'}, [S.el('path', {d: ICONS[name]})]);
    }
  };

  /* ---- building the page ---- */

  Player.prototype._build = function () {
    var self = this, root = this.root;
    root.classList.add('rs-app');
    root.setAttribute('data-theme', this.theme);
    root.setAttribute('lang', this.lang);
    while (root.firstChild) root.removeChild(root.firstChild);

    /* header */
    this.el = {};
    var E = this.el;
    E.lessonSelect = h('select', {'class': 'rs-select', 'aria-label': 'lesson', on: {change: function () { self._pickLesson(E.lessonSelect.value); self._focusDiagram(); }}});
    E.lessonWrap = h('label', {'class': 'rs-field rs-lesson-field'}, [E.lessonLabel = h('span', {'class': 'rs-field-label'}), E.lessonSelect]);
    /* Two files picked together open the compare view (compare-view.js). */
    E.fileInput = h('input', {type: 'file', multiple: true, accept: '.json,application/json', 'class': 'rs-file-input', on: {change: function () {
      var fs = E.fileInput.files, f = fs && fs[0];
      if (fs && fs.length >= 2 && self.openCompareFiles) self.openCompareFiles(fs);
      else if (f && self.opts.onFile) self.opts.onFile(f);
      E.fileInput.value = '';
    }}});
    E.openBtn = h('button', {type: 'button', 'class': 'rs-btn', on: {click: function () { E.fileInput.click(); }}});
    E.source = h('div', {'class': 'rs-source'});
    E.langBtns = I.langs.map(function (l) {
      return h('button', {type: 'button', 'class': 'rs-seg', 'data-lang': l, text: l.toUpperCase(), on: {click: function () { self.setLang(l); }}});
    });
    E.themeBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-icon rs-theme-btn', on: {click: function () { self.setTheme(self.theme === 'dark' ? 'light' : 'dark'); }}});
    E.header = h('header', {'class': 'rs-header'}, [
      h('div', {'class': 'rs-brand'}, [h('span', {'class': 'rs-logo', 'aria-hidden': 'true'}), h('h1', {'class': 'rs-brand-name', text: 'raystep'})]),
      E.lessonWrap, E.openBtn, E.fileInput, E.source,
      h('div', {'class': 'rs-spacer'}),
      E.langGroup = h('div', {'class': 'rs-segmented', role: 'group'}, E.langBtns),
      E.themeBtn
    ]);

    /* stage: toolbar + diagram */
    E.modeBtns = ['ray', 'camera', 'top'].map(function (m) {
      return h('button', {type: 'button', 'class': 'rs-seg', 'data-mode': m, on: {click: function () { self.setMode(m); }}});
    });
    E.resetBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet', on: {click: function () { self.resetView(); }}});
    E.svgBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-export-svg', on: {click: function () { self.downloadSvg(); }}});
    E.pngBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-export-png', on: {click: function () { self.downloadPng(); }}});
    E.toolbar = h('div', {'class': 'rs-toolbar'}, [E.modeGroup = h('div', {'class': 'rs-segmented', role: 'group'}, E.modeBtns), h('div', {'class': 'rs-spacer'}), E.resetBtn, E.svgBtn, E.pngBtn]);
    E.banner = h('div', {'class': 'rs-banner', hidden: true});
    /* Focusable from the script only (tabindex -1): a choice in a drop-down hands the
     * focus back here (player-keys.js). */
    E.svgWrap = h('div', {'class': 'rs-svg-wrap', tabindex: '-1'});
    E.empty = h('div', {'class': 'rs-empty'});
    E.stage = h('section', {'class': 'rs-stage'}, [E.toolbar, E.banner, E.svgWrap, E.empty]);

    /* panel */
    E.lesson = h('details', {'class': 'rs-lesson', hidden: true}, [E.lessonTitle = h('summary'), E.lessonText = h('div', {'class': 'rs-lesson-text'})]);
    E.caption = h('p', {'class': 'rs-trace-caption', hidden: true});
    E.stepHead = h('div', {'class': 'rs-step-head'});
    E.stepTitle = h('h2', {'class': 'rs-step-title'});
    var uid = 'rs' + (++pages) + '-';
    E.explain = h('p', {'class': 'rs-explain', id: uid + 'explain'});
    E.subBar = h('div', {'class': 'rs-subbar', hidden: true}, [
      E.subPrev = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-sub-prev', text: '‹', on: {click: function () { self.subStep(-1); }}}),
      E.subText = h('span', {'class': 'rs-sub-text'}),
      E.subNext = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-sub-next', text: '›', on: {click: function () { self.subStep(1); }}}),
      E.subAll = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-sub-all', on: {click: function () { self.setSub(null); }}})
    ]);
    E.formulaHead = h('h3', {'class': 'rs-h3'});
    E.formulas = h('div', {'class': 'rs-formulas'});
    E.notes = h('div', {'class': 'rs-notes'});
    E.valuesHead = h('h3', {'class': 'rs-h3'});
    E.values = h('table', {'class': 'rs-values'});
    E.summary = h('div', {'class': 'rs-trace-summary'});
    /* Focusable (tabindex 0): a panel taller than its box scrolls from the keyboard
     * (Page Up, Page Down) even on a step with no link in it. */
    E.panel = h('aside', {'class': 'rs-panel', tabindex: '0'}, [E.lesson, E.caption, E.stepHead, E.stepTitle, E.explain, E.subBar, E.formulaHead, E.formulas, E.notes, E.valuesHead, E.values, E.summary]);

    /* tree */
    E.treeHead = h('h2', {'class': 'rs-h3 rs-tree-head', id: uid + 'tree-head'});
    E.treeInner = h('div', {'class': 'rs-tree-inner'});
    E.tree = h('div', {'class': 'rs-tree', role: 'tree', tabindex: '0', 'aria-labelledby': uid + 'tree-head'}, [E.treeInner]);
    E.tree.addEventListener('scroll', function () { self._renderTreeRows(); });
    E.tree.addEventListener('click', function (ev) {
      var row = ev.target.closest ? ev.target.closest('[data-pos]') : null;
      if (!row) return;
      var p = parseInt(row.getAttribute('data-pos'), 10);
      if (ev.target.closest('.rs-caret')) { self._toggle(p); return; }
      self.go(p);
    });
    E.treePane = h('aside', {'class': 'rs-tree-pane', 'aria-labelledby': uid + 'tree-head'}, [E.treeHead, E.tree]);

    E.main = h('main', {'class': 'rs-main'}, [E.treePane, E.stage, E.panel]);

    /* transport */
    function tbtn(cls, icon, fn) { return h('button', {type: 'button', 'class': 'rs-btn rs-tbtn ' + cls, on: {click: fn}}, [ICONS.make(icon)]); }
    E.first = tbtn('rs-first', 'first', function () { self.go(0); });
    E.prev = tbtn('rs-prev', 'prev', function () { self.go(self.index - 1); });
    E.play = tbtn('rs-play', 'play', function () { self.togglePlay(); });
    E.next = tbtn('rs-next', 'next', function () { self.go(self.index + 1); });
    E.last = tbtn('rs-last', 'last', function () { self.go(self.ix ? self.ix.n - 1 : 0); });
    E.speed = h('select', {'class': 'rs-select rs-speed', on: {change: function () {
      self.speed = parseFloat(E.speed.value);
      if (self.playing) self._schedule();
      self._focusDiagram();
    }}},
      SPEEDS.map(function (s) { return h('option', {value: String(s), text: s + '×'}); }));
    E.speed.value = String(this.speed);
    E.speedWrap = h('label', {'class': 'rs-field rs-speed-field'}, [E.speedLabel = h('span', {'class': 'rs-field-label'}), E.speed]);
    E.slider = h('input', {type: 'range', min: '0', max: '0', value: '0', step: '1', 'class': 'rs-slider', on: {input: function () { self.go(parseInt(E.slider.value, 10)); }}});
    E.ticks = S.el('svg', {'class': 'rs-ticks', 'aria-hidden': 'true', preserveAspectRatio: 'none'});
    E.counter = h('div', {'class': 'rs-counter'});
    E.timeline = h('div', {'class': 'rs-timeline'}, [E.ticks, E.slider]);
    E.transport = h('footer', {'class': 'rs-transport'}, [
      h('div', {'class': 'rs-tbtns'}, [E.first, E.prev, E.play, E.next, E.last]), E.speedWrap, E.timeline, E.counter
    ]);
    E.drop = h('div', {'class': 'rs-drop', hidden: true}, [h('div', {'class': 'rs-drop-card'}, [E.dropText = h('span')])]);

    root.appendChild(E.header);
    root.appendChild(E.main);
    root.appendChild(E.transport);
    root.appendChild(E.drop);

    this._setupDiagram();
    /* The diagram's text alternative: its name says which step (_labelDiagram), its
     * description is the step's one sentence in the panel (the kind's explain.*). */
    E.svg.setAttribute('aria-describedby', E.explain.id);
    this._setupTouch();
    this._fillLessons();
    this._labels();
    this._renderEmpty();
  };

  /* Every label in the current language. */
  Player.prototype._labels = function () {
    var E = this.el, self = this;
    this.root.setAttribute('lang', this.lang);
    E.lessonLabel.textContent = this.t('app.lesson');
    E.openBtn.textContent = this.t('app.open');
    E.langBtns.forEach(function (b) { b.setAttribute('aria-pressed', String(b.getAttribute('data-lang') === self.lang)); });
    E.themeBtn.textContent = this.theme === 'dark' ? '☀' : '☾';
    E.themeBtn.title = this.t('app.theme') + ': ' + this.t(this.theme === 'dark' ? 'app.theme.light' : 'app.theme.dark');
    E.themeBtn.setAttribute('aria-label', E.themeBtn.title);
    E.langGroup.setAttribute('aria-label', this.t('a11y.lang'));
    E.modeGroup.setAttribute('aria-label', this.t('a11y.views'));
    E.panel.setAttribute('aria-label', this.t('a11y.panel'));
    E.transport.setAttribute('aria-label', this.t('a11y.transport'));
    E.modeBtns.forEach(function (b) {
      var m = b.getAttribute('data-mode');
      b.textContent = self.t(m === 'ray' ? 'view.ray' : m === 'camera' ? 'view.camera' : 'view.top');
      b.setAttribute('aria-pressed', String(m === self.mode));
    });
    E.resetBtn.textContent = this.t('view.reset');
    E.svgBtn.textContent = this.t('view.svg');
    E.pngBtn.textContent = this.t('view.png');
    E.first.title = this.t('tr.first'); E.prev.title = this.t('tr.prev'); E.play.title = this.t('tr.play');
    E.next.title = this.t('tr.next'); E.last.title = this.t('tr.last');
    [E.first, E.prev, E.play, E.next, E.last].forEach(function (b) { b.setAttribute('aria-label', b.title); });
    E.speedLabel.textContent = this.t('tr.speed');
    E.slider.setAttribute('aria-label', this.t('tr.timeline'));
    E.treeHead.textContent = this.t('panel.tree');
    E.formulaHead.textContent = this.t('panel.formula');
    E.valuesHead.textContent = this.t('panel.values');
    E.dropText.textContent = this.t('app.drop');
    for (var k = 0; k < E.lessonSelect.options.length; k++) E.lessonSelect.options[k].textContent = this._lessonLabel(this.lessons[k]);
  };

  /* The diagram's name, in the page's language: the step's number, its title and
   * the tree's one-line summary of it (player-tree.js), e.g. "Diagrama do passo 6 de
   * 36: Interseção mais próxima (min_t) · rose ball · miss". */
  Player.prototype._labelDiagram = function () {
    var step = this.step();
    if (!step) { this.el.svg.removeAttribute('aria-label'); return; }
    var sum = '';
    try { sum = this._summary(step) || ''; } catch (e) { sum = ''; }
    var label = this.t('a11y.diagram').replace('{k}', String(this.index + 1)).replace('{n}', String(this.ix.n))
      .replace('{title}', I.kindTitle(step, this.lang)) + (sum ? ' · ' + sum : '');
    this.el.svg.setAttribute('aria-label', label);
  };

  Player.prototype._renderEmpty = function () {
    var E = this.el;
    var has = !!this.trace;
    E.empty.hidden = has;
    E.svgWrap.hidden = !has;
    E.toolbar.hidden = !has;
    E.panel.hidden = !has;
    E.treePane.hidden = !has;
    E.transport.hidden = !has;
    this.root.classList.toggle('rs-no-trace', !has);
    if (has) return;
    while (E.empty.firstChild) E.empty.removeChild(E.empty.firstChild);
    E.empty.appendChild(h('div', {'class': 'rs-empty-card'}, [
      h('h2', {text: this.t('app.empty.title')}),
      h('p', {text: this.t('app.empty.text')}),
      h('pre', {'class': 'rs-code', text: 'raystep trace lessons/01-first-image/scene.json --pixel 160,120 -o trace.json'}),
      h('button', {type: 'button', 'class': 'rs-btn rs-btn-primary', text: this.t('app.open'), on: {click: function () { E.fileInput.click(); }.bind(this)}})
    ]));
  };

  Player.prototype.showError = function (msg) {
    var E = this.el;
    this._shownError = msg || null;
    E.banner.hidden = !msg;
    E.banner.textContent = msg || '';
    E.banner.className = 'rs-banner rs-banner-error';
    if (msg && !this.trace) {
      E.empty.hidden = false;
      var card = E.empty.querySelector('.rs-empty-card');
      if (card) {
        var old = card.querySelector('.rs-error');
        if (old) old.remove();
        card.insertBefore(h('p', {'class': 'rs-error', text: msg}), card.firstChild);
      }
    }
  };

  Player.prototype._renderSource = function () {
    var E = this.el, tr = this.trace, m = this.meta;
    while (E.source.firstChild) E.source.removeChild(E.source.firstChild);
    var bits = [];
    if (m.name) bits.push(String(m.name));
    if (Array.isArray(tr.pixel)) bits.push(this.t('app.pixel') + ' ' + tr.pixel.join(','));
    if (tr.mode === 'locate') bits.push(this.t('app.locate') + ' P = ' + (Array.isArray(tr.point) ? F.vec(tr.point) : '?'));
    var info = tr.accel_info && typeof tr.accel_info === 'object' ? tr.accel_info : null;
    var infoAt = bits.length;
    if (tr.accel && !info) bits.push(String(tr.accel));
    if (tr.methods && typeof tr.methods === 'object') {
      for (var k in tr.methods) if (Object.prototype.hasOwnProperty.call(tr.methods, k)) bits.push(k + ': ' + tr.methods[k]);
    }
    var parts = bits.map(function (b) { return h('span', {text: b}); });
    /* The accelerator's summary right after the pixel, before the methods. */
    if (info) parts.splice(infoAt, 0, h('span', {'class': 'rs-accel-info', title: this._accelTitle(info), text: this._accelText(info, tr.accel)}));
    parts.forEach(function (node, i) {
      if (i) E.source.appendChild(h('span', {'class': 'rs-sep', text: '·'}));
      E.source.appendChild(node);
    });
  };
  /* The accelerator in one line: kind, then nodes, depth and SAH cost (bvh) or volumes (bounds). */
  Player.prototype._accelText = function (info, kind) {
    var parts = [String(info.kind || kind || '?')];
    if (typeof info.nodes === 'number') parts.push(info.nodes + ' ' + this.t('accel.nodes'));
    if (typeof info.depth === 'number') parts.push(this.t('accel.depth') + ' ' + info.depth);
    if (info.sah_cost !== undefined) parts.push(this.t('accel.sah') + ' ' + F.num(info.sah_cost));
    if (typeof info.volumes === 'number') parts.push(info.volumes + ' ' + this.t('accel.volumes'));
    return parts.join(' · ');
  };
  Player.prototype._accelTitle = function (info) {
    var out = [];
    for (var k in info) if (Object.prototype.hasOwnProperty.call(info, k)) out.push(k + ': ' + F.full(info[k]));
    return out.join('\n');
  };


  Player.prototype._bindResize = function () {
    var self = this;
    var pending = false;
    window.addEventListener('resize', function () {
      if (pending) return;
      pending = true;
      window.requestAnimationFrame(function () {
        pending = false;
        if (!self.trace) return;
        self.ctxCache = null;
        self._treeH = 0;
        self._wrapSize = null;
        self._buildTimeline();
        self._renderDiagram();
        self._treeRendered = null;
        self._renderTreeRows();
      });
    });
  };

  Player.prototype._bindDrop = function () {
    var self = this;
    /* Drag and drop a trace anywhere on the page. */
    var depth = 0;
    this.root.addEventListener('dragenter', function (ev) { if (hasFiles(ev)) { depth++; self.el.drop.hidden = false; ev.preventDefault(); } });
    this.root.addEventListener('dragover', function (ev) { if (hasFiles(ev)) ev.preventDefault(); });
    this.root.addEventListener('dragleave', function () { depth = Math.max(0, depth - 1); if (!depth) self.el.drop.hidden = true; });
    this.root.addEventListener('drop', function (ev) {
      depth = 0;
      self.el.drop.hidden = true;
      if (!hasFiles(ev)) return;
      ev.preventDefault();
      var fs = ev.dataTransfer.files, f = fs[0];
      if (fs.length >= 2 && self.openCompareFiles) self.openCompareFiles(fs);
      else if (f && self.opts.onFile) self.opts.onFile(f);
    });
    function hasFiles(ev) {
      var dt = ev.dataTransfer;
      if (!dt) return false;
      if (dt.files && dt.files.length) return true;
      return Array.prototype.indexOf.call(dt.types || [], 'Files') >= 0;
    }
  };

  RS.player.icon = ICONS.make;
})(window.RS = window.RS || {});
