/* player.js: the viewer's state and its one root element.
 * RS.Player(root, options) builds the whole page inside `root` and owns it: the
 * current step (kept in the address as #step=N), the keys (← → Home End Space),
 * play/pause, the language, the theme, the view (ray plane or top), pan and zoom.
 * Nothing else touches the page. Each step is drawn from the trace alone, so going
 * back is exact. */
(function (RS) {
  'use strict';
  var h = RS.h, S = RS.svg, G = RS.geom, F = RS.format, I = RS.i18n;

  var ROW_H = 24;            /* px per row of the step tree */
  var SPEEDS = [0.5, 1, 2, 4, 8, 16, 32];
  var ICONS = {
    first: 'M3 2h2v12H3zM14 2 6 8l8 6z', prev: 'M12 2 4 8l8 6z', play: 'M4 2l10 6-10 6z',
    pause: 'M4 2h3v12H4zM9 2h3v12H9z', next: 'M4 2l8 6-8 6z', last: 'M11 2h2v12h-2zM2 2l8 6-8 6z',
    make: function (name) {
      return S.el('svg', {viewBox: '0 0 16 16', 'aria-hidden': 'true', focusable: 'false'}, [S.el('path', {d: ICONS[name]})]);
    }
  };

  /* Family of a kind, for colours: camera, intersect, closest, sphere, plane, triangle,
   * box, quadric, polygon, shade, accel, other. */
  function family(kind) {
    if (typeof kind !== 'string') return 'other';
    if (kind === 'scene.intersect') return 'intersect';
    if (kind === 'scene.closest') return 'closest';
    var head = kind.split('.')[0];
    if (head === 'pixel') return 'shade';   /* the pixel's colour ends the shading */
    if (head === 'camera' || head === 'sphere' || head === 'plane' || head === 'triangle' || head === 'shade' ||
        head === 'box' || head === 'polygon') return head;
    if (head === 'cylinder' || head === 'cone' || head === 'ellipsoid') return 'quadric';
    if (/^(bounds|bvh|grid|octree|bsp|accel)$/.test(head)) return 'accel';
    return 'other';
  }

  /* ---- the trace index: parents, children, depths, the loops' candidates ---- */

  function buildIndex(trace) {
    var steps = Array.isArray(trace.steps) ? trace.steps : [];
    var n = steps.length;
    var sequential = true;
    for (var i = 0; i < n; i++) { if (!steps[i] || steps[i].id !== i) { sequential = false; break; } }
    var posOf = null;
    if (!sequential) {
      posOf = new Map();
      for (var j = 0; j < n; j++) if (steps[j] && steps[j].id !== undefined) posOf.set(steps[j].id, j);
    }
    function pos(id) {
      if (sequential) return (typeof id === 'number' && id >= 0 && id < n) ? id : -1;
      var p = posOf.get(id);
      return p === undefined ? -1 : p;
    }
    var parent = new Int32Array(n), depth = new Uint16Array(n), loop = new Int32Array(n);
    var children = new Array(n), roots = [];
    var closest = new Map();
    for (var k = 0; k < n; k++) {
      var s = steps[k] || {};
      var p = s.parent === null || s.parent === undefined ? -1 : pos(s.parent);
      if (p >= k) p = -1;   /* a parent must come first; anything else is a root */
      parent[k] = p;
      if (p < 0) { roots.push(k); depth[k] = 0; }
      else {
        depth[k] = Math.min(65535, depth[p] + 1);
        (children[p] || (children[p] = [])).push(k);
      }
      /* The loop a step belongs to: its nearest scene.intersect ancestor (an
       * accelerator nests the candidates inside its own steps: bounds.visit, bvh.node). */
      loop[k] = p < 0 ? -1 : (steps[p] && steps[p].kind === 'scene.intersect' ? p : loop[p]);
      if (s.kind === 'scene.closest' && loop[k] >= 0) {
        var key = steps[loop[k]].id;
        var list = closest.get(key);
        if (!list) closest.set(key, list = []);
        list.push(k);
      }
    }
    return {
      steps: steps, n: n, parent: parent, depth: depth, children: children, roots: roots, loop: loop,
      pos: function (id) { return pos(id); },
      byId: function (id) { var q = pos(id); return q < 0 ? null : steps[q]; },
      closestOf: function (id) { return closest.get(id) || []; }
    };
  }

  /* ---- the values table ------------------------------------------------------ */

  function isVecArray(v) { return Array.isArray(v) && v.length > 0 && v.every(G.isVec); }
  function flattenFields(obj, prefix, out) {
    for (var key in obj) {
      if (!Object.prototype.hasOwnProperty.call(obj, key)) continue;
      if (!prefix && key === 'notes') continue;
      var v = obj[key], path = prefix ? prefix + '.' + key : key;
      if (Array.isArray(v) && v.length && v[0] && typeof v[0] === 'object' && !Array.isArray(v[0])) {
        for (var i = 0; i < v.length; i++) {
          if (v[i] && typeof v[i] === 'object') flattenFields(v[i], path + '[' + i + ']', out);
          else out.push({path: path + '[' + i + ']', key: key, value: v[i]});
        }
      } else if (isVecArray(v) && !G.isVec(v)) {
        for (var j = 0; j < v.length; j++) out.push({path: path + '[' + j + ']', key: key, value: v[j]});
      } else if (v && typeof v === 'object' && !Array.isArray(v)) {
        flattenFields(v, path, out);
      } else {
        out.push({path: path, key: key, value: v});
      }
    }
    return out;
  }

  /* ---- the player ------------------------------------------------------------ */

  function Player(root, options) {
    this.root = root;
    this.opts = options || {};
    this.lessons = this.opts.lessons || [];
    this.trace = null;
    this.ix = null;
    this.index = 0;
    this.meta = {};
    this.lang = this._pref('lang', 'pt');
    this.theme = this._pref('theme', (window.matchMedia && window.matchMedia('(prefers-color-scheme: dark)').matches) ? 'dark' : 'light');
    this.mode = 'ray';
    this.zoom = 1;
    this.pan = [0, 0];
    this.playing = false;
    this.speed = 2;
    this.timer = null;
    this.expanded = null;
    this.ctxCache = null;
    this.lastError = null;
    this.sub = null;           /* the current sub-step (an edge of a polygon test), or null */
    this.insetState = {collapsed: this._loadInsets()};   /* insets collapsed to their titles, by title */
    this._build();
    this._bindGlobal();
  }

  Player.prototype._loadInsets = function () {
    try {
      var v = JSON.parse((window.localStorage && window.localStorage.getItem('raystep.insets')) || '{}');
      return v && typeof v === 'object' && !Array.isArray(v) ? v : {};
    } catch (e) { return {}; }
  };
  /* Collapses or opens one inset (by its title), or all of them (key null: the key I). */
  Player.prototype.toggleInset = function (key) {
    var c = this.insetState.collapsed;
    if (key === null || key === undefined) {
      var keys = Array.prototype.map.call(this.el.svg.querySelectorAll('.rs-inset[data-inset]'), function (g) { return g.getAttribute('data-inset'); });
      var anyOpen = keys.some(function (k) { return !c[k]; });
      keys.forEach(function (k) { if (anyOpen) c[k] = true; else delete c[k]; });
    } else if (c[key]) delete c[key];
    else c[key] = true;
    this._save('insets', JSON.stringify(c));
    if (this.trace) this._renderDiagram();
  };
  Player.prototype._pref = function (name, dflt) {
    try {
      var v = window.localStorage && window.localStorage.getItem('raystep.' + name);
      if (name === 'lang' && (v === 'pt' || v === 'en')) return v;
      if (name === 'theme' && (v === 'light' || v === 'dark')) return v;
    } catch (e) { /* file:// storage may be off */ }
    return dflt;
  };
  Player.prototype._save = function (name, v) {
    try { window.localStorage.setItem('raystep.' + name, v); } catch (e) { /* ignore */ }
  };
  Player.prototype.t = function (key) { return I.t(key, this.lang); };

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
    E.lessonSelect = h('select', {'class': 'rs-select', 'aria-label': 'lesson', on: {change: function () { self._pickLesson(E.lessonSelect.value); }}});
    E.lessonWrap = h('label', {'class': 'rs-field rs-lesson-field'}, [E.lessonLabel = h('span', {'class': 'rs-field-label'}), E.lessonSelect]);
    E.fileInput = h('input', {type: 'file', accept: '.json,application/json', 'class': 'rs-file-input', on: {change: function () {
      var f = E.fileInput.files && E.fileInput.files[0];
      if (f && self.opts.onFile) self.opts.onFile(f);
      E.fileInput.value = '';
    }}});
    E.openBtn = h('button', {type: 'button', 'class': 'rs-btn', on: {click: function () { E.fileInput.click(); }}});
    E.source = h('div', {'class': 'rs-source'});
    E.langBtns = I.langs.map(function (l) {
      return h('button', {type: 'button', 'class': 'rs-seg', 'data-lang': l, text: l.toUpperCase(), on: {click: function () { self.setLang(l); }}});
    });
    E.themeBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-icon rs-theme-btn', on: {click: function () { self.setTheme(self.theme === 'dark' ? 'light' : 'dark'); }}});
    E.header = h('header', {'class': 'rs-header'}, [
      h('div', {'class': 'rs-brand'}, [h('span', {'class': 'rs-logo', 'aria-hidden': 'true'}), h('span', {'class': 'rs-brand-name', text: 'raystep'})]),
      E.lessonWrap, E.openBtn, E.fileInput, E.source,
      h('div', {'class': 'rs-spacer'}),
      h('div', {'class': 'rs-segmented', role: 'group'}, E.langBtns),
      E.themeBtn
    ]);

    /* stage: toolbar + diagram */
    E.modeBtns = ['ray', 'camera', 'top'].map(function (m) {
      return h('button', {type: 'button', 'class': 'rs-seg', 'data-mode': m, on: {click: function () { self.setMode(m); }}});
    });
    E.resetBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet', on: {click: function () { self.resetView(); }}});
    E.svgBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-export-svg', on: {click: function () { self.downloadSvg(); }}});
    E.pngBtn = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-export-png', on: {click: function () { self.downloadPng(); }}});
    E.toolbar = h('div', {'class': 'rs-toolbar'}, [h('div', {'class': 'rs-segmented'}, E.modeBtns), h('div', {'class': 'rs-spacer'}), E.resetBtn, E.svgBtn, E.pngBtn]);
    E.banner = h('div', {'class': 'rs-banner', hidden: true});
    E.svgWrap = h('div', {'class': 'rs-svg-wrap'});
    E.empty = h('div', {'class': 'rs-empty'});
    E.stage = h('section', {'class': 'rs-stage'}, [E.toolbar, E.banner, E.svgWrap, E.empty]);

    /* panel */
    E.lesson = h('details', {'class': 'rs-lesson', hidden: true}, [E.lessonTitle = h('summary'), E.lessonText = h('div', {'class': 'rs-lesson-text'})]);
    E.caption = h('p', {'class': 'rs-trace-caption', hidden: true});
    E.stepHead = h('div', {'class': 'rs-step-head'});
    E.stepTitle = h('h2', {'class': 'rs-step-title'});
    E.explain = h('p', {'class': 'rs-explain'});
    E.subBar = h('div', {'class': 'rs-subbar', hidden: true}, [
      E.subPrev = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-sub-prev', text: '\u2039', on: {click: function () { self.subStep(-1); }}}),
      E.subText = h('span', {'class': 'rs-sub-text'}),
      E.subNext = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-sub-next', text: '\u203a', on: {click: function () { self.subStep(1); }}}),
      E.subAll = h('button', {type: 'button', 'class': 'rs-btn rs-btn-quiet rs-sub-all', on: {click: function () { self.setSub(null); }}})
    ]);
    E.formulaHead = h('h3', {'class': 'rs-h3'});
    E.formulas = h('div', {'class': 'rs-formulas'});
    E.notes = h('div', {'class': 'rs-notes'});
    E.valuesHead = h('h3', {'class': 'rs-h3'});
    E.values = h('table', {'class': 'rs-values'});
    E.summary = h('div', {'class': 'rs-trace-summary'});
    E.panel = h('aside', {'class': 'rs-panel'}, [E.lesson, E.caption, E.stepHead, E.stepTitle, E.explain, E.subBar, E.formulaHead, E.formulas, E.notes, E.valuesHead, E.values, E.summary]);

    /* tree */
    E.treeHead = h('h3', {'class': 'rs-h3 rs-tree-head'});
    E.treeInner = h('div', {'class': 'rs-tree-inner'});
    E.tree = h('div', {'class': 'rs-tree', role: 'tree', tabindex: '0'}, [E.treeInner]);
    E.tree.addEventListener('scroll', function () { self._renderTreeRows(); });
    E.tree.addEventListener('click', function (ev) {
      var row = ev.target.closest ? ev.target.closest('[data-pos]') : null;
      if (!row) return;
      var p = parseInt(row.getAttribute('data-pos'), 10);
      if (ev.target.closest('.rs-caret')) { self._toggle(p); return; }
      self.go(p);
    });
    E.treePane = h('aside', {'class': 'rs-tree-pane'}, [E.treeHead, E.tree]);

    E.main = h('main', {'class': 'rs-main'}, [E.treePane, E.stage, E.panel]);

    /* transport */
    function tbtn(cls, icon, fn) { return h('button', {type: 'button', 'class': 'rs-btn rs-tbtn ' + cls, on: {click: fn}}, [ICONS.make(icon)]); }
    E.first = tbtn('rs-first', 'first', function () { self.go(0); });
    E.prev = tbtn('rs-prev', 'prev', function () { self.go(self.index - 1); });
    E.play = tbtn('rs-play', 'play', function () { self.togglePlay(); });
    E.next = tbtn('rs-next', 'next', function () { self.go(self.index + 1); });
    E.last = tbtn('rs-last', 'last', function () { self.go(self.ix ? self.ix.n - 1 : 0); });
    E.speed = h('select', {'class': 'rs-select rs-speed', on: {change: function () { self.speed = parseFloat(E.speed.value); if (self.playing) self._schedule(); }}},
      SPEEDS.map(function (s) { return h('option', {value: String(s), text: s + '\u00d7'}); }));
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
    this._fillLessons();
    this._labels();
    this._renderEmpty();
  };

  Player.prototype._fillLessons = function () {
    var E = this.el, self = this;
    while (E.lessonSelect.firstChild) E.lessonSelect.removeChild(E.lessonSelect.firstChild);
    E.lessonWrap.hidden = this.lessons.length === 0;
    this.lessons.forEach(function (l, k) {
      E.lessonSelect.appendChild(h('option', {value: String(k), text: self._lessonLabel(l)}));
    });
  };
  Player.prototype._lessonLabel = function (l) {
    var title = I.pick(l.title, this.lang) || l.lesson || l.file || '?';
    var num = /^(\d+)-/.exec(String(l.lesson || ''));
    var px = l.trace && Array.isArray(l.trace.pixel) ? this.t('app.pixel') + ' ' + l.trace.pixel.join(',') :
      l.trace && l.trace.mode === 'locate' && Array.isArray(l.trace.point) ? this.t('app.locate') + ' ' + l.trace.point.join(',') : '';
    return (num ? num[1] + ' \u00b7 ' : '') + title + ' \u2014 ' + (l.name ? String(l.name) + (px ? ' (' + px + ')' : '') : px);
  };

  /* Every label in the current language. */
  Player.prototype._labels = function () {
    var E = this.el, self = this;
    this.root.setAttribute('lang', this.lang);
    E.lessonLabel.textContent = this.t('app.lesson');
    E.openBtn.textContent = this.t('app.open');
    E.langBtns.forEach(function (b) { b.setAttribute('aria-pressed', String(b.getAttribute('data-lang') === self.lang)); });
    E.themeBtn.textContent = this.theme === 'dark' ? '\u2600' : '\u263e';
    E.themeBtn.title = this.t('app.theme') + ': ' + this.t(this.theme === 'dark' ? 'app.theme.light' : 'app.theme.dark');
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

  /* ---- opening a trace ---- */

  /* meta: {name, lessonIndex, title, text} */
  Player.prototype.open = function (trace, meta) {
    this.stop();
    this.trace = trace;
    this.meta = meta || {};
    this.ix = buildIndex(trace);
    this.zoom = 1; this.pan = [0, 0];
    this.ctxCache = null;
    this.expanded = null;
    this._shownError = null;
    this._renderBanner();
    if (typeof this.meta.lessonIndex === 'number') this.el.lessonSelect.value = String(this.meta.lessonIndex);
    this._renderEmpty();
    this._treeH = 0;
    this._wrapSize = null;
    this._renderSource();
    this._renderLesson();
    this._buildTimeline();
    this._initTree();
    this.el.slider.max = String(Math.max(0, this.ix.n - 1));
    var want = this._hashStep();
    this.index = -1;
    this.go(want === null ? 0 : want, {replace: true});
  };

  /* The banner above the diagram: a truncated trace, and (--accel all) a run that
   * disagrees with list, which is an error of the code and shown first. */
  Player.prototype._renderBanner = function () {
    var E = this.el, trace = this.trace;
    if (this._shownError) return;   /* a message of showError stays until the next trace */
    E.banner.hidden = true;
    if (!trace) return;
    var bad = RS.compare ? RS.compare.problems(trace, RS.compare.runsOf(trace, this.ix)) : [];
    if (bad.length) {
      E.banner.hidden = false;
      E.banner.className = 'rs-banner rs-banner-error rs-accel-error';
      E.banner.setAttribute('role', 'alert');
      E.banner.textContent = this.t('app.disagree') + ' ' + bad.map(function (e) { return e.accel + (e.message ? ': ' + e.message : ''); }).join('; ') +
        (trace.truncated === true ? ' \u00b7 ' + this.t('app.truncated') : '');
    } else if (trace.truncated === true) {
      E.banner.hidden = false;
      E.banner.className = 'rs-banner';
      E.banner.removeAttribute('role');
      E.banner.textContent = this.t('app.truncated');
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
      if (i) E.source.appendChild(h('span', {'class': 'rs-sep', text: '\u00b7'}));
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
    return parts.join(' \u00b7 ');
  };
  Player.prototype._accelTitle = function (info) {
    var out = [];
    for (var k in info) if (Object.prototype.hasOwnProperty.call(info, k)) out.push(k + ': ' + F.full(info[k]));
    return out.join('\n');
  };

  /* The lesson's text (a string with blank lines between paragraphs, or a list of
   * paragraphs) and this trace's caption, in the chosen language. */
  Player.prototype._renderLesson = function () {
    var E = this.el, m = this.meta;
    var title = I.pick(m.title, this.lang), text = I.pick(m.text, this.lang), caption = I.pick(m.caption, this.lang);
    E.lesson.hidden = !title && !text;
    E.lessonTitle.textContent = this.t('panel.lesson') + (title ? ': ' + title : '');
    while (E.lessonText.firstChild) E.lessonText.removeChild(E.lessonText.firstChild);
    var paras = Array.isArray(text) ? text : String(text || '').split(/\n\s*\n/);
    paras.forEach(function (para) {
      para = String(para === null || para === undefined ? '' : para).trim();
      if (para) E.lessonText.appendChild(h('p', {text: para}));
    });
    /* The lesson's asides (implementation detail), collapsed under the text. */
    var asides = I.pick(m.asides, this.lang);
    asides = (Array.isArray(asides) ? asides : [asides]).map(function (a) { return String(a || '').trim(); }).filter(Boolean);
    if (asides.length) {
      E.lessonText.appendChild(h('details', {'class': 'rs-aside'}, [h('summary', {text: this.t('panel.aside')})].concat(
        asides.map(function (a) { return h('p', {text: a}); }))));
    }
    /* The lesson's pictures (the cost maps of lessons 14 and 15), each with its
     * caption. Only plain relative paths to PNG files are shown. */
    var lang = this.lang;
    (Array.isArray(m.images) ? m.images : []).forEach(function (img) {
      var src = img && typeof img.src === 'string' ? img.src : '';
      if (!/^(\.\.\/)*([A-Za-z0-9_-][A-Za-z0-9_.-]*\/)*[A-Za-z0-9_-][A-Za-z0-9_.-]*\.png$/.test(src)) return;
      var cap = I.pick(img.caption, lang);
      E.lessonText.appendChild(h('figure', {'class': 'rs-lesson-figure'},
        [h('img', {src: src, alt: cap ? String(cap) : src, loading: 'lazy'}), cap ? h('figcaption', {text: String(cap)}) : null]));
    });
    E.caption.hidden = !caption;
    while (E.caption.firstChild) E.caption.removeChild(E.caption.firstChild);
    if (caption) {
      E.caption.appendChild(h('span', {'class': 'rs-caption-label', text: this.t('panel.thistrace') + (m.traceName ? ' \u00b7 ' + m.traceName : '')}));
      E.caption.appendChild(h('span', {text: String(caption)}));
    }
  };

  Player.prototype._pickLesson = function (value) {
    var k = parseInt(value, 10);
    if (!this.lessons[k]) return;
    this._setHash(0, k);
    this.openLesson(k);
  };
  /* Opens lesson k of the list, at the step the address names. */
  Player.prototype.openLesson = function (k) {
    var l = this.lessons[k];
    if (!l || !l.trace) return;
    this.open(l.trace, {name: l.file || l.lesson, lessonIndex: k, title: l.title, text: l.text, asides: l.asides, lesson: l.lesson,
                        caption: l.caption, traceName: l.name, images: l.images});
  };
  /* The lesson the address names (file=..., else lesson=...), or -1. */
  Player.prototype.lessonFromHash = function () {
    var want = this._parseHash();
    for (var i = 0; i < this.lessons.length; i++) if (want.file && this.lessons[i].file === want.file) return i;
    if (!want.file && want.lesson) for (var j = 0; j < this.lessons.length; j++) if (this.lessons[j].lesson === want.lesson) return j;
    return -1;
  };

  /* ---- the address: #step=N (and lesson=NAME when a lesson of the list is open) ---- */

  Player.prototype._parseHash = function () {
    var s = String(window.location.hash || '').replace(/^#/, '');
    var out = {};
    s.split('&').forEach(function (kv) {
      var i = kv.indexOf('=');
      if (i > 0) {
        try { out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1)); } catch (e) { /* ignore */ }
      }
    });
    return out;
  };
  Player.prototype._hashStep = function () {
    var v = this._parseHash().step;
    if (v === undefined || !/^\d+$/.test(v)) return null;
    return parseInt(v, 10);
  };
  Player.prototype.hashLesson = function () { return this._parseHash().lesson || null; };
  Player.prototype._setHash = function (step, lessonIndex) {
    var l = typeof lessonIndex === 'number' ? this.lessons[lessonIndex] : (typeof this.meta.lessonIndex === 'number' ? this.lessons[this.meta.lessonIndex] : null);
    var hash = '#step=' + step + (l && l.lesson && this.lessons.length > 1 ? '&lesson=' + encodeURIComponent(l.lesson) + (l.file ? '&file=' + encodeURIComponent(l.file) : '') : '');
    if (window.location.hash === hash) return;
    this._hashSelf = hash;
    try { window.history.replaceState(null, '', hash); }
    catch (e) { window.location.hash = hash; }
  };

  /* ---- stepping ---- */

  Player.prototype.go = function (n, opt) {
    if (!this.ix || this.ix.n === 0) { this._render(); return; }
    var k = Math.max(0, Math.min(this.ix.n - 1, Math.floor(Number(n) || 0)));
    var changed = k !== this.index;
    this.index = k;
    if (changed) this.sub = null;
    this._setHash(k);
    if (changed || (opt && opt.replace)) this._render();
    if (this.playing && k >= this.ix.n - 1 && !(opt && opt.fromPlay)) this.stop();
  };
  Player.prototype.step = function () { return this.ix ? this.ix.steps[this.index] : null; };

  Player.prototype.togglePlay = function () { if (this.playing) this.stop(); else this.playFrom(); };
  Player.prototype.playFrom = function () {
    if (!this.ix || this.ix.n < 2) return;
    if (this.index >= this.ix.n - 1) this.go(0);
    this.playing = true;
    this._playIcon('pause');
    this.el.play.classList.add('rs-playing');
    this._schedule();
  };
  Player.prototype._playIcon = function (name) {
    var b = this.el.play;
    while (b.firstChild) b.removeChild(b.firstChild);
    b.appendChild(ICONS.make(name));
  };
  Player.prototype._schedule = function () {
    var self = this;
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(function () {
      if (!self.playing) return;
      if (self.index >= self.ix.n - 1) { self.stop(); return; }
      self.go(self.index + 1, {fromPlay: true});
      if (self.index >= self.ix.n - 1) self.stop();
      else self._schedule();
    }, 1000 / this.speed);
  };
  Player.prototype.stop = function () {
    this.playing = false;
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    if (this.el && this.el.play) { this._playIcon('play'); this.el.play.classList.remove('rs-playing'); }
  };

  Player.prototype._bindGlobal = function () {
    var self = this;
    document.addEventListener('keydown', function (ev) {
      if (!self.trace || ev.ctrlKey || ev.metaKey || ev.altKey) return;
      var tag = ev.target && ev.target.tagName;
      if (tag === 'SELECT' || tag === 'TEXTAREA' || (tag === 'INPUT' && ev.target.type !== 'range')) return;
      var handled = true;
      switch (ev.key) {
        case 'ArrowRight': self.go(self.index + 1); break;
        case 'ArrowLeft': self.go(self.index - 1); break;
        case 'Home': self.go(0); break;
        case 'End': self.go(self.ix.n - 1); break;
        case ' ': case 'Spacebar': if (!ev.repeat) self.togglePlay(); break;
        case 'ArrowDown': handled = self.subStep(1); break;
        case 'ArrowUp': handled = self.subStep(-1); break;
        case 'i': case 'I': self.toggleInset(null); break;
        default: handled = false;
      }
      if (handled) ev.preventDefault();
    });
    /* A focused button must not also "click" on Space. */
    document.addEventListener('keyup', function (ev) { if (ev.key === ' ' && self.trace) ev.preventDefault(); });
    window.addEventListener('hashchange', function () {
      if (window.location.hash === self._hashSelf) return;
      var k = self.lessonFromHash();
      if (k >= 0 && k !== self.meta.lessonIndex) { self.openLesson(k); return; }
      var n = self._hashStep();
      if (n !== null && n !== self.index) self.go(n);
    });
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
      var f = ev.dataTransfer.files[0];
      if (f && self.opts.onFile) self.opts.onFile(f);
    });
    function hasFiles(ev) {
      var dt = ev.dataTransfer;
      if (!dt) return false;
      if (dt.files && dt.files.length) return true;
      return Array.prototype.indexOf.call(dt.types || [], 'Files') >= 0;
    }
  };

  /* ---- sub-steps: a step whose diagram walks through parts of it (RS.substeps[kind]) ---- */

  Player.prototype.subCount = function () {
    var step = this.step(), fn = step && RS.substeps && RS.substeps[step.kind];
    if (!fn) return 0;
    try { return Math.max(0, fn(step) | 0); } catch (e) { return 0; }
  };
  /* null: the whole step; 0..n-1: one part. */
  Player.prototype.setSub = function (k) {
    var n = this.subCount();
    var v = typeof k === 'number' && n > 0 ? Math.max(0, Math.min(n - 1, k)) : null;
    if (v === this.sub) return;
    this.sub = v;
    if (this.trace) { this._renderDiagram(); this._renderPanel(); }
  };
  /* Moves through the parts: whole → 0 → 1 → … → n−1 (and back); false when the step has none. */
  Player.prototype.subStep = function (d) {
    var n = this.subCount();
    if (!n) return false;
    if (d > 0) this.setSub(this.sub === null ? 0 : Math.min(n - 1, this.sub + 1));
    else this.setSub(this.sub === null || this.sub === 0 ? null : this.sub - 1);
    return true;
  };

  Player.prototype.setLang = function (l) {
    if (I.langs.indexOf(l) < 0) return;
    this.lang = l;
    this._save('lang', l);
    this.ctxCache = null;
    this._labels();
    if (this.trace) { this._renderBanner(); this._renderSource(); this._renderLesson(); this._render(); this._treeRendered = null; this._renderTreeRows(); }
    else this._renderEmpty();
  };
  Player.prototype.setTheme = function (t) {
    this.theme = t === 'dark' ? 'dark' : 'light';
    this._save('theme', this.theme);
    this.root.setAttribute('data-theme', this.theme);
    this._labels();
  };
  Player.prototype.setMode = function (m) {
    this.mode = m === 'top' || m === 'camera' ? m : 'ray';
    this.zoom = 1; this.pan = [0, 0];
    this.ctxCache = null;
    this._labels();
    if (this.trace) this._renderDiagram();
  };
  Player.prototype.resetView = function () {
    this.zoom = 1; this.pan = [0, 0];
    this.ctxCache = null;
    if (this.trace) this._renderDiagram();
  };

  /* ---- drawing ---- */

  Player.prototype._render = function () {
    if (!this.trace) return;
    this._renderDiagram();
    this._renderPanel();
    this._renderTransport();
    /* The tree follows on the next frame: it is not what the eye is on. */
    var self = this;
    if (!this._treeQueued) {
      this._treeQueued = true;
      window.requestAnimationFrame(function () { self._treeQueued = false; if (self.ix) self._revealInTree(); });
    }
  };

  Player.prototype._setupDiagram = function () {
    var self = this, E = this.el;
    /* Two stacked SVGs: the scene's context below, the step above. Each is its own
     * layout root, so a step change never lays out the whole scene again. */
    E.svgCtx = S.el('svg', {'class': 'rs-diagram-context', xmlns: S.NS, 'aria-hidden': 'true'});
    E.svg = S.el('svg', {'class': 'rs-diagram', xmlns: S.NS, role: 'img'});
    E.svgWrap.appendChild(E.svgCtx);
    E.svgWrap.appendChild(E.svg);
    var drag = null;
    E.svg.addEventListener('pointerdown', function (ev) {
      if (ev.button !== 0) return;
      /* A part of the step drawn with data-sub (a cell of a polygon's edge strip) is
       * selected by a click that does not move: remember it before the capture. */
      var part = ev.target && ev.target.closest ? ev.target.closest('[data-sub]') : null;
      drag = {x: ev.clientX, y: ev.clientY, pan: self.pan.slice(), part: part};
      try { E.svg.setPointerCapture(ev.pointerId); } catch (e) { /* ignore */ }
      E.svg.classList.add('rs-dragging');
    });
    E.svg.addEventListener('pointermove', function (ev) {
      if (!drag) return;
      self.pan = [drag.pan[0] + ev.clientX - drag.x, drag.pan[1] + ev.clientY - drag.y];
      self._queueDiagram();
    });
    function end() { drag = null; E.svg.classList.remove('rs-dragging'); }
    E.svg.addEventListener('pointerup', function (ev) {
      var d = drag;
      end();
      if (!d || !d.part || Math.hypot(ev.clientX - d.x, ev.clientY - d.y) > 4) return;
      self.pan = d.pan;
      var k = parseInt(d.part.getAttribute('data-sub'), 10);
      if (isFinite(k)) self.setSub(k === self.sub ? null : k);
    });
    E.svg.addEventListener('pointercancel', end);
    E.svg.addEventListener('wheel', function (ev) {
      if (!self.view) return;
      ev.preventDefault();
      var r = E.svg.getBoundingClientRect();
      var q = [ev.clientX - r.left, ev.clientY - r.top];
      var p = self.view.inv(q);
      var z = Math.max(0.1, Math.min(200, self.zoom * Math.exp(-ev.deltaY * 0.0015)));
      var k = self.view.k0 * z;
      /* Keep the point under the cursor in place. */
      var cx = q[0] - (p[0] - self.view.ca) * k, cy = q[1] - (p[1] - self.view.cb) * k;
      self.pan = [self.pan[0] + cx - self.view.cx, self.pan[1] + cy - self.view.cy];
      self.zoom = z;
      self._queueDiagram();
    }, {passive: false});
  };
  Player.prototype._queueDiagram = function () {
    var self = this;
    if (this._diagramQueued) return;
    this._diagramQueued = true;
    window.requestAnimationFrame(function () { self._diagramQueued = false; self._renderDiagram(); });
  };

  Player.prototype._makeView = function () {
    var E = this.el;
    /* The stage's size, measured once per size (reading it would force a layout). */
    if (!this._wrapSize) this._wrapSize = [Math.round(E.svgWrap.clientWidth) || 820, Math.round(E.svgWrap.clientHeight) || 560];
    var w = this._wrapSize[0], hgt = this._wrapSize[1];
    var frameMode = this.mode === 'top' ? 'top' : 'ray';
    if (!this._frame || this._frameKey !== frameMode || this._frameTrace !== this.trace) {
      this._frame = G.makeFrame(this.trace, frameMode);
      this._bounds = G.contextBounds(this.trace, this._frame);
      this._frameKey = frameMode;
      this._frameTrace = this.trace;
    }
    /* "Ray plane": a quadric test is drawn in the plane of its ray and its centre,
     * where a miss is visibly a miss (d > r); "Camera plane" keeps the lecture's
     * plane of P0, V and right for every step. */
    var frame = this._frame, bounds = this._bounds, frameId = 'camera';
    var step = this.step();
    var tf = this.mode === 'ray' ? G.testFrame(step, this._frame) : null;
    if (tf) {
      frameId = 'test:' + step.id;
      if (!this._testFrame || this._testFrame.id !== frameId || this._testFrame.trace !== this.trace)
        this._testFrame = {id: frameId, trace: this.trace, frame: tf, bounds: G.testBounds(tf, step) || G.contextBounds(this.trace, tf)};
      frame = this._testFrame.frame;
      bounds = this._testFrame.bounds;
    }
    var opts = {width: w, height: hgt, bounds: bounds, zoom: this.zoom, pan: this.pan, margin: [36, 40, 44, 48]};
    var view = new G.View(frame, opts);
    /* A test's hit point off the picture: widen the picture to it (unless the user
     * zoomed or panned), so that a hit is drawn where the ray meets the object. */
    var hitT = step && step.hit === true ? G.num(step.t !== undefined ? step.t : step.plane && step.plane.t) : NaN;
    var sP0 = step && G.vec(step.P0), sV = step && G.vec(step.V);
    if (isFinite(hitT) && G.finite(sP0) && G.finite(sV) && this.zoom === 1 && !this.pan[0] && !this.pan[1]) {
      var HP = G.rayAt(sP0, sV, hitT), q = view.pt(HP);
      if (q[0] < 40 || q[0] > view.width - 40 || q[1] < 40 || q[1] > view.height - 60) {
        var p2 = G.to2(frame, HP);
        opts.bounds = {a0: Math.min(bounds.a0, p2[0]), a1: Math.max(bounds.a1, p2[0]), b0: Math.min(bounds.b0, p2[1]), b1: Math.max(bounds.b1, p2[1])};
        view = new G.View(frame, opts);
        frameId += ':fit' + step.id;
      }
    }
    view.frameId = frameId;
    view.trace = this.trace;
    view.ix = this.ix;
    view.lang = this.lang;
    view.index = this.index;
    view.sub = this.sub;
    return view;
  };

  Player.prototype._renderDiagram = function () {
    var E = this.el;
    if (!this.trace) return;
    var view = this._makeView();
    this.view = view;
    var key = [view.mode, view.frameId, view.width, view.height, this.zoom, this.pan[0], this.pan[1], this.lang].join('|');
    if (!this.ctxCache || this.ctxCache.key !== key) {
      var ctxNode;
      try { ctxNode = RS.draw.context(view); } catch (e) { ctxNode = S.g('rs-context'); this.lastError = e; }
      this.ctxCache = {key: key, node: ctxNode};
    }
    var step = this.step();
    var fn = step && RS.diagrams[step.kind];
    var node = null, placeholder = !fn;
    if (fn) {
      try { node = fn(step, view); } catch (e) { node = null; placeholder = true; this.lastError = e; }
    }
    if (!node) node = RS.diagrams._placeholder(step || {}, view);
    /* Outlines a step diagram drew itself are those of the step's object. */
    if (step && typeof step.object === 'number') RS.draw.tagOutlines(node, step.object, view);
    var size = view.width + ' ' + view.height;
    if (E.svg.getAttribute('data-size') !== size) {
      [E.svg, E.svgCtx].forEach(function (el) {
        el.setAttribute('viewBox', '0 0 ' + size);
        el.setAttribute('width', String(view.width));
        el.setAttribute('height', String(view.height));
        el.setAttribute('data-size', size);
      });
    }
    E.svg.setAttribute('data-kind', step ? String(step.kind) : '');
    E.svg.setAttribute('data-step', String(this.index));
    E.svg.classList.toggle('rs-is-placeholder', placeholder);
    /* Layers: the context stays in place while only the step's layer changes, so a
     * step change restyles a few dozen nodes however large the scene is. */
    if (!E.layers) {
      E.layers = {bg: S.g('rs-layer-bg'), ctx: S.g('rs-layer-context'), step: S.g('rs-layer-step'), over: S.g('rs-layer-over')};
      while (E.svg.firstChild) E.svg.removeChild(E.svg.firstChild);
      E.svgCtx.appendChild(E.layers.bg); E.svgCtx.appendChild(E.layers.ctx);
      E.svg.appendChild(E.layers.step); E.svg.appendChild(E.layers.over);
    }
    var Ly = E.layers;
    if (Ly.ctx.firstChild !== this.ctxCache.node) {
      while (Ly.ctx.firstChild) Ly.ctx.removeChild(Ly.ctx.firstChild);
      Ly.ctx.appendChild(this.ctxCache.node);
      this._under = null;
      while (Ly.bg.firstChild) Ly.bg.removeChild(Ly.bg.firstChild);
      Ly.bg.appendChild(S.rect(0, 0, view.width, view.height, 'rs-bg'));
      while (Ly.over.firstChild) Ly.over.removeChild(Ly.over.firstChild);
      Ly.over.appendChild(RS.draw.caption(view, this.t(view.mode === 'top' ? 'view.caption.top' : view.frame.test ? 'view.caption.test' : this.trace.mode === 'locate' ? 'view.caption.locate' : 'view.caption.ray')));
      Ly.over.appendChild(RS.draw.scaleBar(view));
      Ly.over.appendChild(Ly.tag = S.text([14, 24], '', 'rs-step-tag'));
    }
    Ly.tag.textContent = '#' + this.index + '  ' + (step ? String(step.kind) : '');
    /* The step redraws its object on top: hide the context's copy underneath. */
    var focusId = step && typeof step.object === 'number' ? String(step.object) : null;
    if (this._under && this._under.getAttribute('data-obj') !== focusId) { this._under.classList.remove('rs-under-focus'); this._under = null; }
    if (focusId !== null && !this._under && node.querySelector('.rs-focus')) {
      var under = Ly.ctx.querySelector('[data-obj="' + focusId + '"]');
      if (under) { under.classList.add('rs-under-focus'); this._under = under; }
    }
    while (Ly.step.firstChild) Ly.step.removeChild(Ly.step.firstChild);
    Ly.step.appendChild(node);
    /* Insets clear of the subject, then labels clear of each other and of the insets. */
    var self = this;
    try {
      RS.layout.insets(Ly.step, view, step, this.insetState, function (key) { self.toggleInset(key); });
      RS.layout.tables(Ly.step);
      RS.layout.labels(Ly.step, Ly.ctx, Ly.over, view);
    } catch (e) { this.lastError = e; }
  };

  Player.prototype._ctx = function () {
    var self = this;
    return {
      lang: this.lang, ix: this.ix, trace: this.trace, sub: this.sub,
      t: function (key) { return I.t(key, self.lang); },
      objectName: function (id) { return RS.draw.objectName({trace: self.trace}, id); }
    };
  };

  Player.prototype._renderPanel = function () {
    var E = this.el, self = this, step = this.step() || {};
    var fam = family(step.kind);
    /* head: step N of M, the kind, the parent */
    while (E.stepHead.firstChild) E.stepHead.removeChild(E.stepHead.firstChild);
    E.stepHead.appendChild(h('span', {'class': 'rs-chip rs-k-' + fam, text: String(step.kind)}));
    E.stepHead.appendChild(h('span', {'class': 'rs-step-no', text: this.t('tr.step') + ' ' + (this.index + 1) + ' ' + this.t('tr.of') + ' ' + this.ix.n}));
    var pp = this.ix.parent[this.index];
    if (pp >= 0) {
      var ps = this.ix.steps[pp];
      E.stepHead.appendChild(h('button', {type: 'button', 'class': 'rs-link', text: '\u2191 ' + this.t('panel.parent') + ' #' + pp + ' ' + ps.kind, on: {click: function () { self.go(pp); }}}));
    }
    E.stepTitle.textContent = I.kindTitle(step, this.lang);
    var nSub = this.subCount();
    E.subBar.hidden = nSub === 0;
    if (nSub) {
      E.subText.textContent = this.sub === null ? this.t('panel.sub.all').replace('{n}', nSub)
        : this.t('panel.sub.one').replace('{k}', this.sub + 1).replace('{n}', nSub);
      E.subAll.textContent = this.t('panel.sub.whole');
      E.subAll.hidden = this.sub === null;
      E.subPrev.disabled = this.sub === null;
      E.subNext.disabled = this.sub === nSub - 1;
      E.subPrev.title = this.t('panel.sub.prev'); E.subNext.title = this.t('panel.sub.next');
    }
    while (E.explain.firstChild) E.explain.removeChild(E.explain.firstChild);
    E.explain.appendChild(F.formula(I.kindExplain(step, this.lang), {}));

    /* formulas */
    while (E.formulas.firstChild) E.formulas.removeChild(E.formulas.firstChild);
    var fn = RS.formulas[step.kind], lines = [];
    if (fn) {
      try { lines = fn(step, this._ctx()) || []; } catch (e) { lines = []; this.lastError = e; }
    }
    E.formulaHead.hidden = lines.length === 0;
    lines.forEach(function (ln) {
      var node = ln && ln.nodeType ? ln : ln && ln.node;
      if (!node) return;
      var row = h('div', {'class': 'rs-fline' + (ln.tone ? ' rs-tone-' + ln.tone : '')}, [node]);
      if (ln.swatch) row.appendChild(h('span', {'class': 'rs-swatch-inline', style: 'background:' + F.srgb(ln.swatch)}));
      E.formulas.appendChild(row);
    });

    /* notes: the pitfalls */
    while (E.notes.firstChild) E.notes.removeChild(E.notes.firstChild);
    var notes = Array.isArray(step.notes) ? step.notes : [];
    notes.forEach(function (nt) {
      if (!nt || typeof nt !== 'object') return;
      var id = nt.id === undefined ? '' : String(nt.id);
      var title = I.has('note.' + id) ? I.t('note.' + id, self.lang) : self.t('panel.notes');
      E.notes.appendChild(h('div', {'class': 'rs-note', role: 'note'}, [
        h('div', {'class': 'rs-note-head'}, [h('span', {'class': 'rs-note-icon', text: '!'}), h('span', {'class': 'rs-note-title', text: title}), h('code', {'class': 'rs-note-id', text: id})]),
        h('p', {'class': 'rs-note-text', text: nt.text === undefined ? '' : String(nt.text)})
      ]));
    });

    /* values */
    while (E.values.firstChild) E.values.removeChild(E.values.firstChild);
    var rows = flattenFields(step, '', []);
    var tbody = h('tbody');
    var objectish = {object: 1, blocker: 1};
    rows.forEach(function (r) {
      var valCell = h('td', {'class': 'rs-vcell'}, [h('span', {'class': 'rs-v', 'data-path': r.path, text: F.full(r.value)})]);
      if (objectish[r.key] && typeof r.value === 'number') valCell.appendChild(h('span', {'class': 'rs-hint', text: RS.draw.objectName({trace: self.trace}, r.value)}));
      if (r.key === 'shadow_step' && typeof r.value === 'number') {
        valCell.appendChild(h('button', {type: 'button', 'class': 'rs-link rs-hint', text: '\u2192 #' + r.value, on: {click: function () { self.go(self.ix.pos(r.value)); }}}));
      }
      if ((r.key === 'color' || r.key === 'kd' || r.key === 'diffuse' || r.key === 'ambient') && G.isVec(r.value)) {
        valCell.appendChild(h('span', {'class': 'rs-swatch-inline', style: 'background:' + F.srgb(r.value)}));
      }
      tbody.appendChild(h('tr', {'class': r.value === null ? 'rs-null' : ''}, [
        h('th', {scope: 'row', title: I.field(r.key, self.lang), text: r.path}), valCell
      ]));
    });
    E.values.appendChild(tbody);

    /* the trace, in one line */
    while (E.summary.firstChild) E.summary.removeChild(E.summary.firstChild);
    var tr = this.trace, hit = tr.hit;
    var parts = [this.t('panel.summary') + ': ' + this.ix.n + ' ' + this.t('word.steps')];
    if (tr.scene) parts.push(String(tr.scene));
    if (hit && typeof hit === 'object') parts.push(this.t('res.hit') + ' ' + RS.draw.objectName({trace: tr}, hit.object) + ' t = ' + F.num(hit.t));
    else if (hit === null) parts.push(this.t('word.nothing'));
    /* Point location: the cell that holds the point, in place of a hit. */
    if (tr.mode === 'locate') {
      var cell = tr.cell && typeof tr.cell === 'object' ? tr.cell : null;
      parts.push(!cell ? this.t('word.nothing') : cell.inside === false ? this.t('word.locate.outside') :
        this.t('word.finalcell') + ' ' + (cell.node !== undefined ? this.t('word.node') + ' ' + cell.node : '') +
        (Array.isArray(cell.cell) ? ' (' + cell.cell.join(', ') + ')' : '') + (cell.depth !== undefined ? ' d' + cell.depth : '') +
        ' \u00b7 ' + (Array.isArray(cell.prims) ? cell.prims.length : 0) + ' prims');
    }
    E.summary.appendChild(h('span', {'class': 'rs-summary-text', text: parts.join(' \u00b7 ')}));
    var col = (hit && hit.color) || tr.color;
    if (G.isVec(col)) E.summary.appendChild(h('span', {'class': 'rs-swatch-inline', title: F.full(col), style: 'background:' + F.srgb(col)}));
    /* --accel all: the runs side by side, whatever the step. */
    var runs = RS.compare && step.kind !== 'accel.run' ? RS.compare.runsTable(tr, this.ix, this.lang, null) : null;
    if (runs) E.summary.appendChild(runs);
  };

  Player.prototype._renderTransport = function () {
    var E = this.el, n = this.ix.n;
    E.slider.value = String(this.index);
    /* Counted from 1, like everything students count; #N in the tree and the
     * diagram's tag are the trace's 0-based ids. */
    E.counter.textContent = (n ? this.index + 1 : 0) + ' / ' + n;
    E.first.disabled = E.prev.disabled = this.index <= 0;
    E.last.disabled = E.next.disabled = this.index >= n - 1;
  };

  /* The tick marks of the timeline: one path per family, one tick per pixel column. */
  Player.prototype._buildTimeline = function () {
    var E = this.el;
    while (E.ticks.firstChild) E.ticks.removeChild(E.ticks.firstChild);
    if (!this.ix) return;
    var w = Math.max(100, Math.round(E.timeline.clientWidth || 600)), ht = 14, n = this.ix.n;
    E.ticks.setAttribute('viewBox', '0 0 ' + w + ' ' + ht);
    var thumb = 8;  /* the slider's track is inset by half a thumb at each end */
    var cols = Math.max(1, Math.round(w * 2)), fams = {}, kindFam = {};
    for (var i = 0; i < n; i++) {
      var s = this.ix.steps[i];
      var kind = s && s.kind;
      var fam = kindFam[kind] || (kindFam[kind] = family(kind));
      var x = n > 1 ? thumb + (w - 2 * thumb) * i / (n - 1) : w / 2;
      var col = Math.min(cols - 1, Math.round(x * 2));
      var arr = fams[fam] || (fams[fam] = new Uint8Array(cols));
      var d = Math.min(3, this.ix.depth[i]) + 1;
      if (!arr[col] || d < arr[col]) arr[col] = d;   /* the shallowest step in that column */
    }
    for (var f in fams) {
      var a = fams[f], parts = [];
      for (var c = 0; c < cols; c++) if (a[c]) parts.push('M' + (c / 2) + ' ' + Math.min(8, (a[c] - 1) * 3) + 'V' + ht);
      E.ticks.appendChild(S.path(parts.join(''), 'rs-tick-k rs-k-' + f));
    }
  };

  /* ---- the tree of nested steps (rows drawn only where visible) ---- */

  Player.prototype._initTree = function () {
    var n = this.ix.n;
    this.expanded = new Uint8Array(n);
    if (n <= 4000) for (var i = 0; i < n; i++) this.expanded[i] = this.ix.children[i] ? 1 : 0;
    this._flatten();
    this.el.tree.scrollTop = 0;
  };
  Player.prototype._flatten = function () {
    var ix = this.ix, rows = [], rowOf = new Int32Array(ix.n).fill(-1);
    var stack = ix.roots.slice().reverse();
    while (stack.length) {
      var p = stack.pop();
      rowOf[p] = rows.length;
      rows.push(p);
      var ch = ix.children[p];
      if (ch && this.expanded[p]) for (var k = ch.length - 1; k >= 0; k--) stack.push(ch[k]);
    }
    this.rows = rows;
    this.rowOf = rowOf;
    this.el.treeInner.style.height = (rows.length * ROW_H) + 'px';
    this._treeRendered = null;
    this._treeEls = null;
  };
  /* The tree's visible height, measured once per size (reading it would force a layout). */
  Player.prototype._treeHeight = function () {
    if (!this._treeH) this._treeH = this.el.tree.clientHeight || 400;
    return this._treeH;
  };
  Player.prototype._toggle = function (p) {
    if (!this.ix.children[p]) return;
    this.expanded[p] = this.expanded[p] ? 0 : 1;
    this._flatten();
    this._renderTreeRows(true);
  };
  Player.prototype._revealInTree = function () {
    var p = this.index, ix = this.ix, changed = false;
    for (var a = ix.parent[p]; a >= 0; a = ix.parent[a]) if (!this.expanded[a]) { this.expanded[a] = 1; changed = true; }
    if (changed) this._flatten();
    var r = this.rowOf[p], tree = this.el.tree;
    if (r >= 0) {
      var y = r * ROW_H, vh = this._treeHeight();
      if (y < tree.scrollTop) tree.scrollTop = Math.max(0, y - ROW_H * 2);
      else if (y + ROW_H > tree.scrollTop + vh) tree.scrollTop = y - vh + ROW_H * 3;
    }
    this._renderTreeRows(true);
  };
  Player.prototype._renderTreeRows = function (force) {
    if (!this.ix || !this.rows) return;
    var tree = this.el.tree, inner = this.el.treeInner;
    var vh = this._treeHeight();
    var first = Math.max(0, Math.floor(tree.scrollTop / ROW_H) - 2);
    var last = Math.min(this.rows.length, Math.ceil((tree.scrollTop + vh) / ROW_H) + 2);
    var win = first + ':' + last + ':' + this.lang;
    if (this._treeRendered === win && this._treeEls) {
      /* Same rows on screen: only the highlight moves (no layout). */
      if (this._treeCurrent !== this.index) {
        var was = this._treeEls.get(this._treeCurrent), now = this._treeEls.get(this.index);
        if (was) { was.classList.remove('rs-current'); was.setAttribute('aria-selected', 'false'); }
        if (now) { now.classList.add('rs-current'); now.setAttribute('aria-selected', 'true'); }
        this._treeCurrent = this.index;
      }
      return;
    }
    this._treeRendered = win;
    this._treeCurrent = this.index;
    this._treeEls = new Map();
    while (inner.firstChild) inner.removeChild(inner.firstChild);
    for (var r = first; r < last; r++) {
      var row = this._treeRow(this.rows[r], r);
      this._treeEls.set(this.rows[r], row);
      inner.appendChild(row);
    }
  };
  Player.prototype._treeRow = function (p, r) {
    var ix = this.ix, s = ix.steps[p] || {}, fam = family(s.kind);
    var hasKids = !!ix.children[p];
    var row = h('div', {'class': 'rs-row' + (p === this.index ? ' rs-current' : ''), role: 'treeitem', 'data-pos': String(p),
      'aria-selected': String(p === this.index), style: 'top:' + (r * ROW_H) + 'px;padding-left:' + (8 + ix.depth[p] * 14) + 'px'});
    if (hasKids) row.setAttribute('aria-expanded', String(!!this.expanded[p]));
    row.appendChild(h('span', {'class': 'rs-caret', text: hasKids ? (this.expanded[p] ? '\u25be' : '\u25b8') : ''}));
    row.appendChild(h('span', {'class': 'rs-dotk rs-k-' + fam}));
    row.appendChild(h('span', {'class': 'rs-row-id', text: String(s.id !== undefined ? s.id : p)}));
    row.appendChild(h('span', {'class': 'rs-row-kind', text: String(s.kind)}));
    var sum = this._summary(s);
    if (sum) row.appendChild(h('span', {'class': 'rs-row-sum', text: sum}));
    return row;
  };
  Player.prototype._summary = function (s) {
    var name = function (id) { return RS.draw.objectName({trace: this.trace}, id); }.bind(this);
    switch (s.kind) {
      case 'camera.ray': return '(' + s.i + ', ' + s.j + ')';
      case 'scene.intersect': return (s.purpose ? this.t('word.' + s.purpose) + ' ' : '') + '\u2192 ' + (s.t === null || s.t === undefined ? this.t('word.nothing') : name(s.object) + ' t=' + F.num(s.t, 3));
      case 'scene.closest': return name(s.object) + ' \u00b7 ' + (s.reason || '');
      case 'shade': return name(s.object);
      case 'pixel': return '(' + s.i + ', ' + s.j + ') \u00b7 ' + (s.source === 'background' ? this.t('word.background') : s.source === 'mixed' ? this.t('word.mean') : 'GetColor');
      case 'bounds.test': return name(s.object) + (s.hit ? ' \u2713 bv_t=' + F.num(s.bv_t, 3) : ' \u2717');
      case 'bounds.sort': return (Array.isArray(s.order) ? s.order : []).map(name).join(' < ');
      case 'bounds.visit': return name(s.object) + ' \u00b7 ' + (s.decision === 'break' ? 'break' : this.t('word.search'));
      case 'grid.setup': return s.hit === false ? this.t('res.miss') : (Array.isArray(s.resolution) ? s.resolution.join('\u00d7') : '') + ' \u2192 (' + (Array.isArray(s.cell) ? s.cell.join(',') : '') + ')';
      case 'grid.cell': return '(' + (Array.isArray(s.cell) ? s.cell.join(',') : '') + ') [' + F.num(s.t_entry, 3) + ', ' + F.num(s.t_exit, 3) + ']' + (s.next_axis ? ' \u2192 ' + s.next_axis : ' \u00b7 ' + (s.decision || ''));
      case 'octree.cell':
        if (s.hit === false) return this.t('res.miss');
        return '#' + s.node + ' d' + s.depth + ' [' + F.num(s.t_entry, 3) + ', ' + F.num(s.t_exit, 3) + ']' + (s.exit_face ? ' \u2192 ' + s.exit_face : ' \u00b7 ' + (s.decision || ''));
      case 'bsp.node':
        if (s.hit === false) return this.t('res.miss');
        return '#' + s.node + ' d' + s.depth + (s.pruned ? ' \u00b7 ' + this.t('word.pruned') : s.leaf ? ' \u00b7 ' + this.t('word.leaf') : ' \u00b7 ' + (s.decision || '')) +
          ' [' + F.num(s.min, 3) + ', ' + F.num(s.max, 3) + ']';
      case 'bsp.locate': case 'octree.locate':
        return '#' + s.node + ' d' + s.depth + (s.leaf ? ' \u00b7 ' + this.t('word.leaf') : s.side ? ' \u00b7 ' + s.side + ' \u2192 ' + s.child : s.octant !== undefined ? ' \u00b7 ' + this.t('word.octant') + ' ' + s.octant : '');
      case 'grid.locate': return '(' + (Array.isArray(s.cell) ? s.cell.join(',') : '') + ')';
      case 'accel.run': return String(s.accel) + (s.agrees === false ? ' \u2717' : s.agrees === true ? ' \u2713' : '') + ' \u00b7 ' + s.primitive_tests + ' tests';
      case 'bvh.node':
        if (s.hit === false) return this.t('res.miss');
        return '#' + s.node + ' d' + s.depth + (s.pruned ? ' \u00b7 ' + this.t('word.pruned') : s.leaf ? ' \u00b7 ' + this.t('word.leaf') : '') +
          ' [' + F.num(s.t_entry, 3) + ', ' + F.num(s.t_exit, 3) + ']';
      default:
        if (s.object !== undefined) {
          var t = s.t !== undefined ? s.t : (s.plane && s.plane.t);
          return name(s.object) + (s.hit === true ? ' \u2713' + (t !== undefined && t !== null ? ' t=' + F.num(t, 3) : '') : s.hit === false ? ' \u2717' : '');
        }
        return '';
    }
  };

  /* ---- export ---- */

  var STYLE_PROPS = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-linecap',
                     'stroke-linejoin', 'opacity', 'font-family', 'font-size', 'font-weight', 'font-style', 'paint-order', 'visibility', 'display'];

  /* The current diagram as a standalone SVG document (styles inlined). */
  Player.prototype.exportSvgString = function () {
    var src = this.el.svg, below = this.el.svgCtx;
    var clone = src.cloneNode(false);
    var origs = [];
    [below, src].forEach(function (svg) {
      for (var c = svg.firstChild; c; c = c.nextSibling) {
        clone.appendChild(c.cloneNode(true));
        origs.push(c);
      }
    });
    var a = [], b = clone.querySelectorAll('*');
    origs.forEach(function (o) { a.push(o); Array.prototype.push.apply(a, o.querySelectorAll('*')); });
    for (var i = 0; i < a.length && i < b.length; i++) {
      var cs = window.getComputedStyle(a[i]);
      var style = '';
      for (var k = 0; k < STYLE_PROPS.length; k++) {
        var v = cs.getPropertyValue(STYLE_PROPS[k]);
        if (v) style += STYLE_PROPS[k] + ':' + v + ';';
      }
      b[i].setAttribute('style', style);
      b[i].removeAttribute('class');
    }
    clone.removeAttribute('class');
    clone.removeAttribute('data-size');
    clone.setAttribute('xmlns', S.NS);
    clone.setAttribute('font-family', window.getComputedStyle(src).getPropertyValue('font-family'));
    var title = S.el('title');
    title.textContent = 'raystep \u00b7 ' + this._figureName();
    clone.insertBefore(title, clone.firstChild);
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(clone);
  };
  Player.prototype._figureName = function () {
    var base = String(this.meta.lesson || this.meta.name || 'trace').replace(/\.json$/i, '').replace(/[^A-Za-z0-9._-]+/g, '_');
    return base + '-step-' + this.index + (this.mode === 'top' ? '-top' : '');
  };
  Player.prototype._download = function (blob, name) {
    var url = URL.createObjectURL(blob);
    var a = h('a', {href: url, download: name, 'class': 'rs-hidden-link'});
    this.root.appendChild(a);
    a.click();
    a.remove();
    setTimeout(function () { URL.revokeObjectURL(url); }, 4000);
  };
  Player.prototype.downloadSvg = function () {
    if (!this.trace) return;
    this._download(new Blob([this.exportSvgString()], {type: 'image/svg+xml'}), this._figureName() + '.svg');
  };
  /* PNG through a canvas, at twice the screen size; calls done(blob) when given. */
  Player.prototype.downloadPng = function (done) {
    if (!this.trace) return;
    var self = this, svg = this.exportSvgString();
    var w = parseFloat(this.el.svg.getAttribute('width')), hgt = parseFloat(this.el.svg.getAttribute('height'));
    var img = new Image();
    img.onload = function () {
      var c = document.createElement('canvas');
      c.width = Math.round(w * 2); c.height = Math.round(hgt * 2);
      var g = c.getContext('2d');
      g.scale(2, 2);
      g.drawImage(img, 0, 0, w, hgt);
      c.toBlob(function (blob) {
        if (!blob) return;
        if (typeof done === 'function') done(blob);
        else self._download(blob, self._figureName() + '.png');
      }, 'image/png');
    };
    img.onerror = function () { self.showError(self.t('app.error') + ' PNG'); };
    img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(svg);
  };

  RS.Player = Player;
  RS.player = {family: family, buildIndex: buildIndex, flattenFields: flattenFields};
})(window.RS = window.RS || {});
