/* player.js: the viewer's state and its one root element.
 * RS.Player(root, options) builds the whole page inside `root` and owns it: the
 * current step (kept in the address as #step=N), the keys (← → Home End Space),
 * play/pause, the language, the theme, the view (ray plane or top), pan and zoom.
 * Nothing else touches the page. Each step is drawn from the trace alone, so going
 * back is exact. This file holds the state, opening a trace and the settings; the
 * rest of the player adds to RS.Player.prototype, one concern a file, loaded after
 * it: player-traceindex.js (the steps' index), player-page.js (the page and its
 * labels), player-lessons.js (the lesson list), player-address.js (#step=N),
 * player-transport.js (stepping, play, the timeline), player-keys.js,
 * player-diagram.js, player-touch.js (swipe, pinch), player-panel.js, player-tree.js
 * and player-export.js.
 * Lesson: all. */
(function (RS) {
  'use strict';
  var I = RS.i18n;

  /* Steps indexed when a trace opens; the rest follow in slices (_indexRest). The
   * bunny's 100,000 steps took 0.15 to 0.25 s to index on the loaded 2-core machine,
   * so the first 20,000 cost a few tens of ms, and every lesson trace (1,506 steps at
   * most) is indexed whole at once. */
  var INDEX_FIRST = 20000, INDEX_CHUNK = 5000, INDEX_SLICE_MS = 12;

  /* Family of a kind, for colours: camera, intersect, closest, sphere, plane, triangle,
   * box, quadric, polygon, shade, accel, other. */
  function family(kind) {
    if (typeof kind !== 'string') return 'other';
    if (kind === 'scene.intersect') return 'intersect';
    if (kind === 'scene.closest') return 'closest';
    var head = kind.split('.')[0];
    /* A kind's own diagram file may name its family (diagrams/disc.js: a plane's). */
    if (RS.kindFamilies && Object.prototype.hasOwnProperty.call(RS.kindFamilies, head)) return RS.kindFamilies[head];
    if (head === 'pixel') return 'shade';   /* the pixel's colour ends the shading */
    if (head === 'camera' || head === 'sphere' || head === 'plane' || head === 'triangle' || head === 'shade' ||
        head === 'box' || head === 'polygon') return head;
    if (head === 'cylinder' || head === 'cone' || head === 'ellipsoid') return 'quadric';
    if (/^(bounds|bvh|grid|octree|bsp|accel)$/.test(head)) return 'accel';
    return 'other';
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
    RS.format.setLang(this.lang);   /* every number the page writes, in its language */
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
  /* Collapses or opens one inset (by its title), or all of them (key null: the key I),
   * from what is shown: layout.js may have collapsed one that would cover the subject
   * of a narrow diagram, and false keeps it open when the student opens it. */
  Player.prototype.toggleInset = function (key) {
    var c = this.insetState.collapsed;
    var shown = {};
    Array.prototype.forEach.call(this.el.svg.querySelectorAll('.rs-inset[data-inset]'), function (g) {
      shown[g.getAttribute('data-inset')] = g.classList.contains('rs-collapsed');
    });
    if (key === null || key === undefined) {
      var keys = Object.keys(shown);
      var anyOpen = keys.some(function (k) { return !shown[k]; });
      keys.forEach(function (k) { c[k] = anyOpen; });
    } else {
      c[key] = !(key in shown ? shown[key] : c[key]);
    }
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

  /* The page-wide listeners, one file each: keys, address, resize, drop. */
  Player.prototype._bindGlobal = function () {
    this._bindKeys();
    this._bindAddress();
    this._bindResize();
    this._bindDrop();
  };

  /* ---- opening a trace ---- */

  /* meta: {name, lessonIndex, title, text; total: the steps of a trace still arriving
   * (app.js, a page in parts), which come through addSteps} */
  Player.prototype.open = function (trace, meta) {
    this.stop();
    this.trace = trace;
    this.meta = meta || {};
    this._waitFor = null;
    /* A big trace: its first steps indexed now, the rest between frames (_indexRest). */
    this.ix = RS.player.buildIndex(trace, INDEX_FIRST, this.meta.total);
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
    this._indexRest();
    if (this._compareAfterOpen) this._compareAfterOpen();   /* compare-view.js: #compare=, run pickers */
  };

  /* The rest of a big trace's index, a slice of about INDEX_SLICE_MS at a time with
   * the page free in between, so the first step shows at once (issue 13: 100,000
   * steps). Going to a step not yet indexed indexes up to it first (go). Once all is
   * indexed, what reads the whole index is drawn again: the banner (the runs), the
   * timeline's ticks, the tree, and the step (a loop's candidates). */
  Player.prototype._indexRest = function () {
    var self = this, ix = this.ix;
    if (this._indexTimer) clearTimeout(this._indexTimer);
    this._indexTimer = null;
    if (!ix || ix.complete) return;
    this._indexTimer = setTimeout(function () {
      self._indexTimer = null;
      if (self.ix !== ix) return;   /* another trace was opened meanwhile */
      var t0 = Date.now();
      while (!ix.complete && ix.done < ix.loaded && Date.now() - t0 < INDEX_SLICE_MS) ix.more(INDEX_CHUNK);
      /* A step asked for before it had arrived (go): shown once it is here. */
      if (self._waitFor !== null && self._waitFor < ix.loaded) self.go(self._waitFor);
      if (!ix.complete) {
        if (ix.done < ix.loaded) self._indexRest();   /* else addSteps resumes it */
        return;
      }
      self._renderBanner();
      self._buildTimeline();
      self._flatten();
      self._wrapSize = null;   /* the banner's progress line may have gone */
      self.ctxCache = null;    /* a mesh's triangles near the ray come from the steps (diagrams/triangle.js) */
      self._render();
    }, 0);
  };

  /* More steps of the trace opened with meta.total (app.js reads a page's parts);
   * false when they do not fit the total announced. The banner says how far it is. */
  Player.prototype.addSteps = function (list) {
    if (!this.ix || !this.ix.append(list)) return false;
    this._renderBanner();
    this._indexRest();
    return true;
  };
  /* The trace's parts stopped short (a damaged page): what arrived is the trace. */
  Player.prototype.endSteps = function () {
    if (!this.ix || this.ix.loaded >= this.ix.n) return;
    this.ix.truncate();
    this._waitFor = null;
    this.el.slider.max = String(Math.max(0, this.ix.n - 1));
    this._indexRest();
    if (this.ix.complete) { this._buildTimeline(); this._flatten(); this._render(); }
  };

  /* The banner above the diagram: a truncated trace, and (--accel all) a run that
   * disagrees with list, which is an error of the code and shown first. */
  Player.prototype._renderBanner = function () {
    var E = this.el, trace = this.trace;
    if (this._shownError) return;   /* a message of showError stays until the next trace */
    E.banner.hidden = true;
    if (!trace) return;
    if (this.ix && this.ix.loaded < this.ix.n) {
      /* A page in parts still arriving: how much of it is here (whole percents, as
       * the language writes them). */
      E.banner.hidden = false;
      E.banner.className = 'rs-banner rs-banner-loading';
      E.banner.removeAttribute('role');
      E.banner.textContent = I.t('app.loading', this.lang).replace('{pct}', String(Math.floor(100 * this.ix.loaded / this.ix.n))) +
        (trace.truncated === true ? ' · ' + this.t('app.truncated') : '');
      return;
    }
    var bad = RS.compare ? RS.compare.problems(trace, RS.compare.runsOf(trace, this.ix)) : [];
    if (bad.length) {
      E.banner.hidden = false;
      E.banner.className = 'rs-banner rs-banner-error rs-accel-error';
      E.banner.setAttribute('role', 'alert');
      E.banner.textContent = this.t('app.disagree') + ' ' + bad.map(function (e) { return e.accel + (e.message ? ': ' + e.message : ''); }).join('; ') +
        (trace.truncated === true ? ' · ' + this.t('app.truncated') : '');
    } else if (trace.truncated === true) {
      E.banner.hidden = false;
      E.banner.className = 'rs-banner';
      E.banner.removeAttribute('role');
      E.banner.textContent = this.t('app.truncated');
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
    RS.format.setLang(l);
    this._save('lang', l);
    this.ctxCache = null;
    this._labels();
    if (this.trace) { this._renderBanner(); this._renderSource(); this._renderLesson(); this._render(); this._treeRendered = null; this._renderTreeRows(); }
    else this._renderEmpty();
    if (this.cmp) this._relabelCompare();   /* compare-view.js */
    else if (this._pairButtons && this.el.cmpPairs) this._pairButtons();   /* the lesson's pairs, in the new language */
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

  RS.Player = Player;
  RS.player = {family: family};
})(window.RS = window.RS || {});
