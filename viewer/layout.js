/* layout.js: what the diagrams cannot decide alone, done once the step's drawing is
 * in the page (it needs the sizes of the texts):
 *   insets   placed where they cover least of the step's subject (its hit point, the
 *            tested object, the ray's stretch in view), each with a control that
 *            collapses it to its title (the choice is remembered; the key I toggles all);
 *   labels   moved off each other (and off the insets), with a leader line back to
 *            where they were, or hidden and counted in one "+N" label when crowded.
 * Classic script: RS.layout.insets(...), RS.layout.labels(...). */
(function (RS) {
  'use strict';
  var S = RS.svg;

  function rectOf(e, origin) {
    var r = e.getBoundingClientRect();
    return {x0: r.left - origin.left, y0: r.top - origin.top, x1: r.right - origin.left, y1: r.bottom - origin.top};
  }
  function overlap(a, b, pad) {
    var p = pad || 0;
    var ox = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0) + p, oy = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0) + p;
    return ox > 0 && oy > 0 ? ox * oy : 0;
  }
  var NARROW = 560;   /* px: a diagram this narrow collapses an inset that would cover its subject */
  function inInset(e) { return !!(e.closest && e.closest('.rs-inset')); }

  /* The step's subject as weighted points (SVG px): the hit point and the object's
   * centre weigh most, then the tested object's outline, then the ray. */
  function subjectPoints(layer, view, step, origin) {
    var pts = [];
    layer.querySelectorAll('.rs-root-chosen .rs-dot, .rs-root .rs-dot').forEach(function (e) {
      if (inInset(e)) return;
      var r = rectOf(e, origin);
      pts.push([(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2, 200]);
    });
    var obj = step && typeof step.object === 'number' && view.trace && (view.trace.objects || []).filter(function (o) { return o && o.id === step.object; })[0];
    var b = obj && obj.bounds;
    if (b && Array.isArray(b.min) && Array.isArray(b.max) && b.min.concat(b.max).every(function (x) { return typeof x === 'number' && isFinite(x); })) {
      var c = view.pt([0, 1, 2].map(function (k) { return (b.min[k] + b.max[k]) / 2; }));
      pts.push([c[0], c[1], 200]);
    }
    layer.querySelectorAll('.rs-focus .rs-shape').forEach(function (e) {
      if (inInset(e) || !e.getTotalLength) return;
      var L = 0;
      try { L = e.getTotalLength(); } catch (err) { return; }
      var n = Math.min(48, Math.max(8, Math.ceil(L / 20)));
      for (var i = 0; i < n; i++) {
        var q = e.getPointAtLength(L * i / n);
        pts.push([q.x, q.y, 6]);
      }
    });
    layer.querySelectorAll('[data-role="ray"][data-seg]').forEach(function (e) {
      if (inInset(e)) return;
      var s = e.getAttribute('data-seg').split(' ').map(Number);
      for (var i = 0; i <= 40; i++) pts.push([s[0] + (s[2] - s[0]) * i / 40, s[1] + (s[3] - s[1]) * i / 40, 3]);
    });
    return pts;
  }

  /* Places every inset of the step's drawing, in drawing order, where it covers the
   * least weight of the subject and no inset placed before it. state: {collapsed:
   * {key: true (collapsed) or false (opened)}}; onToggle(key) is called by an inset's
   * control. */
  function insets(layer, view, step, state, onToggle) {
    var svg = layer.ownerSVGElement, origin = svg.getBoundingClientRect();
    var list = Array.prototype.slice.call(layer.querySelectorAll('.rs-inset'));
    if (!list.length) return;
    var pts = subjectPoints(layer, view, step, origin);
    var placed = [];
    var W = view.width, H = view.height;
    /* The place of a w × h card that covers the least weight of the subject and no card
     * placed before it, near where its diagram put it (x0, y0). */
    function place(w, h, x0, y0) {
      var best = null;
      var xs = [W - w - 14, 14, Math.round((W - w) / 2)];
      for (var xi = 0; xi < xs.length; xi++) {
        for (var y = 14; y <= Math.max(14, H - h - 62); y += 8) {
          var r = {x0: xs[xi], y0: y, x1: xs[xi] + w, y1: y + h};
          var subject = 0;
          for (var k = 0; k < pts.length; k++) {
            var q = pts[k];
            if (q[0] > r.x0 - 8 && q[0] < r.x1 + 8 && q[1] > r.y0 - 8 && q[1] < r.y1 + 8) subject += q[2];
          }
          var score = subject;
          for (var j = 0; j < placed.length; j++) if (overlap(r, placed[j], 6)) score += 1e6;
          if (!view.noTag && xs[xi] < 200 && y < 34) score += 1e5;   /* the step's tag, top left (a figure may have none) */
          score += (Math.abs(r.x0 - x0) + Math.abs(r.y0 - y0)) / 1000;
          if (!best || score < best.score) best = {score: score, subject: subject, r: r};
        }
      }
      return best;
    }
    list.forEach(function (g) {
      var card = g.querySelector('.rs-inset-card');
      if (!card) return;
      var key = g.getAttribute('data-inset') || '';
      var w = +card.getAttribute('width'), h = +card.getAttribute('height');
      var chosen = state.collapsed ? state.collapsed[key] : undefined;
      var collapsed = chosen === true;
      var m0 = /translate\(([-\d.e]+) ([-\d.e]+)\)/.exec(g.getAttribute('transform') || '');
      var x0 = m0 ? +m0[1] : W - w - 14, y0 = m0 ? +m0[2] : 14;
      var best = place(w, collapsed ? 30 : h, x0, y0);
      /* A narrow diagram (a phone's) has no room beside the subject: an inset that would
       * cover a hit point or the object's centre (weight 200) shows only its title,
       * unless the student opened it (chosen === false); its + opens it. */
      if (!collapsed && chosen !== false && W < NARROW && best && best.subject >= 200) {
        collapsed = true;
        g.classList.add('rs-auto-collapsed');
        best = place(w, 30, x0, y0);
      }
      addToggle(g, w, key, collapsed, onToggle, view);
      if (collapsed) {
        g.classList.add('rs-collapsed');
        h = 30;
        card.setAttribute('height', String(h));
      }
      if (!best) return;
      g.setAttribute('transform', 'translate(' + S.f(best.r.x0) + ' ' + S.f(best.r.y0) + ')');
      placed.push(best.r);
    });
  }

  /* The control in an inset's title bar: − collapses it to its title, + opens it. */
  function addToggle(g, w, key, collapsed, onToggle, view) {
    var b = S.g('rs-inset-toggle', null, {role: 'button', tabindex: '0', 'data-inset-key': key,
      'aria-label': RS.i18n.t(collapsed ? 'view.inset.show' : 'view.inset.hide', view.lang)});
    b.appendChild(S.rect(w - 26, 6, 18, 18, 'rs-inset-toggle-box', {rx: 4, ry: 4}));
    var t = S.text([w - 17, 19.5], collapsed ? '+' : '−', 'rs-inset-toggle-glyph', {'text-anchor': 'middle'});
    b.appendChild(t);
    S.title(b, RS.i18n.t(collapsed ? 'view.inset.show' : 'view.inset.hide', view.lang) + ' (I)');
    var fire = function (ev) { ev.stopPropagation(); ev.preventDefault(); onToggle(key); };
    b.addEventListener('pointerdown', function (ev) { ev.stopPropagation(); });
    b.addEventListener('click', fire);
    b.addEventListener('keydown', function (ev) { if (ev.key === 'Enter' || ev.key === ' ') fire(ev); });
    g.appendChild(b);
  }

  /* Moves a text by (dx, dy): its x and y, and those of its tspans that have them. */
  function shift(e, dx, dy) {
    if (!e.hasAttribute('data-x0')) {
      e.setAttribute('data-x0', e.getAttribute('x') || '0');
      e.setAttribute('data-y0', e.getAttribute('y') || '0');
    }
    e.setAttribute('x', S.f(+e.getAttribute('x') + dx));
    e.setAttribute('y', S.f(+e.getAttribute('y') + dy));
  }
  function restore(e) {
    if (!e.hasAttribute('data-x0')) return;
    e.setAttribute('x', e.getAttribute('data-x0'));
    e.setAttribute('y', e.getAttribute('data-y0'));
    e.removeAttribute('data-x0');
    e.removeAttribute('data-y0');
  }

  var TRIES = (function () {
    var out = [];
    for (var k = 1; k <= 7; k++) {
      out.push([0, -k], [0, k], [k * 0.6, -k], [-k * 0.6, -k], [k * 0.6, k], [-k * 0.6, k], [k * 1.2, 0], [-k * 1.2, 0]);
    }
    return out;
  })();

  /* Labels apart: the step's own labels keep their places in drawing order unless an
   * earlier one or an inset sits there; then each is moved to the nearest free spot
   * (a leader line back), and a context label (an object's name, a light's) that
   * finds none is hidden; the hidden are counted in one "+N" label. */
  function labels(stepLayer, ctxLayer, overLayer, view) {
    var svg = stepLayer.ownerSVGElement, origin = svg.getBoundingClientRect();
    var old = stepLayer.querySelectorAll('.rs-leader, .rs-label-merged');
    for (var o = 0; o < old.length; o++) old[o].parentNode.removeChild(old[o]);
    var ctxLabels = ctxLayer ? Array.prototype.slice.call(ctxLayer.querySelectorAll('[data-role="label"]')) : [];
    ctxLabels.forEach(function (e) { restore(e); e.classList.remove('rs-label-hidden'); });
    var visible = function (e) {
      if (!e.textContent || !e.textContent.trim()) return false;
      if (e.closest('.rs-under-focus, .rs-collapsed')) return false;
      var cs = window.getComputedStyle(e);
      return cs.display !== 'none' && cs.visibility !== 'hidden';
    };
    var taken = [];
    /* Inset cards are taken first: nothing of the drawing may hide under them. */
    stepLayer.querySelectorAll('.rs-inset').forEach(function (g) {
      var c = g.querySelector('.rs-inset-card');
      if (c) taken.push(rectOf(c, origin));
    });
    var fixedTop = overLayer ? Array.prototype.slice.call(overLayer.querySelectorAll('.rs-caption, .rs-scale')) : [];
    fixedTop.forEach(function (e) { taken.push(rectOf(e, origin)); });
    var own = Array.prototype.slice.call(stepLayer.querySelectorAll('[data-role="label"]')).filter(function (e) { return !inInset(e) && visible(e); });
    var insetLabels = Array.prototype.slice.call(stepLayer.querySelectorAll('.rs-inset [data-role="label"]')).filter(visible);
    var hidden = 0, firstHidden = null;
    var insetTaken = [];
    function place(e, mayHide, maxK) {
      var r = rectOf(e, origin);
      /* A label inside an inset stays inside its card and minds only the other labels
       * of insets; one of the drawing minds everything taken so far. */
      var card = e.closest('.rs-inset');
      card = card && card.querySelector('.rs-inset-card');
      var bound = card ? rectOf(card, origin) : {x0: 0, y0: 0, x1: view.width, y1: view.height};
      var list = card ? insetTaken : taken;
      var free = function (q) {
        for (var i = 0; i < list.length; i++) if (overlap(q, list[i], 1)) return false;
        return q.x0 >= bound.x0 && q.x1 <= bound.x1 && q.y0 >= bound.y0 && q.y1 <= bound.y1;
      };
      var keep = function (q) { list.push(q); if (card) taken.push(q); };
      if (free(r)) { keep(r); return; }
      /* The same name drawn twice at one place (the context's and the step's): once. */
      if (mayHide && !card) {
        for (var d = 0; d < own.length; d++) {
          if (own[d] !== e && own[d].textContent === e.textContent && overlap(r, rectOf(own[d], origin), 0)) { e.classList.add('rs-label-hidden'); return; }
        }
      }
      var h = Math.max(10, r.y1 - r.y0), w = Math.max(10, r.x1 - r.x0);
      var n = Math.min(TRIES.length, (maxK || 7) * 8);
      for (var k = 0; k < n; k++) {
        var dx = TRIES[k][0] * Math.min(w, 40) * 0.5, dy = TRIES[k][1] * (h * 0.75);
        var q = {x0: r.x0 + dx, y0: r.y0 + dy, x1: r.x1 + dx, y1: r.y1 + dy};
        if (!free(q)) continue;
        shift(e, dx, dy);
        keep(q);
        if (Math.hypot(dx, dy) > 10 && !e.closest('.rs-inset')) {
          var from = [(r.x0 + r.x1) / 2, dy < 0 ? r.y1 : r.y0], to = [(q.x0 + q.x1) / 2, dy < 0 ? q.y1 : q.y0];
          stepLayer.appendChild(S.line(from, to, 'rs-leader'));
        }
        return;
      }
      if (mayHide) {
        e.classList.add('rs-label-hidden');
        hidden++;
        if (!firstHidden) firstHidden = r;
        return;
      }
      keep(r);
    }
    insetLabels.forEach(function (e) { place(e, false, 2); });
    own.forEach(function (e) { place(e, true, 7); });
    /* The scene's names yield: a short move or none. */
    ctxLabels.filter(visible).forEach(function (e) { place(e, true, 2); });
    if (hidden && firstHidden) {
      var text = '+' + hidden + ' ' + RS.i18n.t(hidden === 1 ? 'view.label.one' : 'view.label.more', view.lang);
      var m = S.text([firstHidden.x0, firstHidden.y1], text, 'rs-label rs-label-small rs-label-merged');
      stepLayer.appendChild(m);
      place(m, true, 7);
      if (m.classList.contains('rs-label-hidden')) m.parentNode.removeChild(m);
    }
    /* A label that could not move stays where it was; tell the test which ones
     * remain crowded (none should). */
    return hidden;
  }

  /* Table cells that would run into the next cell of their row, or past their card's
   * edge, are cut with an ellipsis; the whole text stays in a tooltip. */
  function tables(layer) {
    layer.querySelectorAll('.rs-trow').forEach(function (row) {
      var cells = Array.prototype.slice.call(row.querySelectorAll('.rs-tcell, .rs-tcell-head'));
      var card = row.closest('.rs-inset');
      card = card && card.querySelector('.rs-inset-card');
      var limit = card ? card.getBoundingClientRect().right - 6 : Infinity;
      var boxes = cells.map(function (c) { return c.getBoundingClientRect(); });
      cells.forEach(function (c, i) {
        var right = i + 1 < cells.length ? Math.min(limit, boxes[i + 1].left - 6) : limit;
        if (boxes[i].right <= right || c.children.length) return;
        var full = c.textContent, text = full;
        var anchor = c.getAttribute('text-anchor');
        if (anchor === 'end' || anchor === 'middle') return;   /* those grow to the left: they do not run over */
        while (text.length > 1 && c.getBoundingClientRect().right > right) {
          text = text.slice(0, -1);
          c.textContent = text + '…';
        }
        S.title(c, full);
      });
    });
  }

  RS.layout = {insets: insets, labels: labels, tables: tables};
})(window.RS = window.RS || {});
