/* player-diagram.js: the diagram: two stacked SVGs (the scene's context below, the
 * step above), the view (frame, pan, zoom) and the drawing of one step through
 * RS.diagrams[kind]. Lesson: all (each kind's diagram is in diagrams/). */
(function (RS) {
  'use strict';
  var Player = RS.Player, S = RS.svg, G = RS.geom;

  Player.prototype._setupDiagram = function () {
    var self = this, E = this.el;
    /* Two stacked SVGs: the scene's context below, the step above. Each is its own
     * layout root, so a step change never lays out the whole scene again. */
    E.svgCtx = S.el('svg', {'class': 'rs-diagram-context', xmlns: S.NS, 'aria-hidden': 'true'});
    /* A group, not an img: the insets' controls inside it are buttons (an img's
     * content is not reachable). Its name and description: player-page.js. */
    E.svg = S.el('svg', {'class': 'rs-diagram', xmlns: S.NS, role: 'group'});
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
    this._viewCache = this._viewCache || {};
    return RS.figure.view(this.trace, this.ix, this.index, {width: w, height: hgt, mode: this.mode, zoom: this.zoom, pan: this.pan,
                                                            lang: this.lang, sub: this.sub, cache: this._viewCache,
                                                            names: this.meta.objectNames || null});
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
      Ly.over.appendChild(RS.draw.caption(view, this.t(view.mode === 'top' ? 'view.caption.top' : view.frame.test ? 'view.caption.test' : this.trace.mode === 'locate' ? 'view.caption.locate' : 'view.caption.ray') + ' · ' + this.t('view.hint')));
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
})(window.RS = window.RS || {});
