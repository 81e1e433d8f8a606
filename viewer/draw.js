/* draw.js: the drawing kit every diagram shares (RS.draw): the texts (tr), the
 * scene's context, rays with tick marks of t, labelled points, vectors, dimension
 * lines, insets and their tables, boxes as drawn in a view, interval bars, the depth
 * legend, close-ups, chips. Loaded after svg.js, geometry.js, format.js and i18n.js
 * and before every diagram (diagrams/*.js), which register themselves in
 * RS.diagrams, RS.formulas and RS.shapes.
 * Everything here is pure: (view, data) in, an SVG node out, built through RS.svg. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format;
  RS.diagrams = RS.diagrams || {};
  RS.formulas = RS.formulas || {};
  RS.shapes = RS.shapes || {};

  var MAX_CHIPS = 18, DEPTH_COLOURS = 8;

  function tr(view, key) { return RS.i18n.t(key, view.lang); }

  function objectName(view, id) {
    var o = view.trace && view.trace.objects && view.trace.objects[id];
    if (o && o.id !== id) {
      /* ids are positions in the list; look the object up if they are not. */
      o = (view.trace.objects || []).filter(function (x) { return x && x.id === id; })[0] || o;
    }
    if (!o) return id === null || id === undefined ? '' : '#' + id;
    if (o.name === undefined || o.name === null || o.name === '') return (o.type || 'object') + ' ' + id;
    /* A lesson scene's name in the page's language (lesson.json's "objects"); a user's
     * own scene has no such map and keeps its names as they are. */
    var own = view.names && Object.prototype.hasOwnProperty.call(view.names, o.name) ? view.names[o.name] : null;
    return own ? RS.i18n.pick(own, view.lang) || String(o.name) : String(o.name);
  }
  function objectById(view, id) {
    var list = (view.trace && view.trace.objects) || [];
    if (list[id] && list[id].id === id) return list[id];
    for (var i = 0; i < list.length; i++) if (list[i] && list[i].id === id) return list[i];
    return null;
  }

  /* A world direction D drawn from P as an arrow: a unit vector is `px` pixels long,
   * foreshortened by the projection like everything else. */
  function vecArrow(view, P, D, px, label, cls, labelDx, labelDy) {
    var a = view.pt(P);
    var d2 = view.dir2(D);
    var b = [a[0] + d2[0] * px, a[1] + d2[1] * px];
    var g = S.g('rs-vec ' + (cls || ''));
    g.appendChild(S.arrow(a, b, 'rs-arrow', 9));
    if (label) {
      var l = Math.hypot(b[0] - a[0], b[1] - a[1]) || 1;
      var ux = (b[0] - a[0]) / l, uy = (b[1] - a[1]) / l;
      var p = [b[0] + ux * 10 + (labelDx || 0) - 4, b[1] + uy * 10 + (labelDy || 0) + 4];
      g.appendChild(Array.isArray(label) ? S.rich(p, label, 'rs-label rs-label-vec') : S.text(p, label, 'rs-label rs-label-vec'));
    }
    return g;
  }

  /* A small tick across the ray at parameter t, with a label. side: +1 or −1. */
  function tMark(view, P0, V, t, label, cls, side, len) {
    var g = S.g('rs-tmark ' + (cls || ''));
    if (!isFinite(t)) return g;
    var p = view.pt(G.rayAt(P0, V, t));
    var d = view.dir2(V);
    var l = Math.hypot(d[0], d[1]);
    var nx = l > 1e-12 ? -d[1] / l : 0, ny = l > 1e-12 ? d[0] / l : 1;
    var s = side || 1, h = len || 7;
    g.appendChild(S.line([p[0] - nx * h, p[1] - ny * h], [p[0] + nx * h, p[1] + ny * h], 'rs-tick'));
    if (label !== undefined && label !== null && label !== '') {
      var q = [p[0] + nx * (h + 9) * s, p[1] + ny * (h + 9) * s + 4];
      var node = Array.isArray(label) ? S.rich(q, label, 'rs-label rs-label-t') : S.text(q, label, 'rs-label rs-label-t');
      node.setAttribute('text-anchor', 'middle');
      g.appendChild(node);
    }
    return g;
  }

  /* The ray P0 + tV, t from max(tmin, 0) to tmax or the edge of the view, with
   * tick marks at round values of t (opts.ticks). Dashed when it leaves the plane. */
  function ray(view, P0, V, opts) {
    opts = opts || {};
    var g = S.g('rs-ray ' + (opts.cls || ''), null, {'data-role': 'ray'});
    if (!G.finite(P0) || !G.finite(V)) return g;
    var tmin = opts.tmin === undefined ? 0 : Math.max(0, opts.tmin);
    var tmax = opts.tmax === undefined ? Infinity : opts.tmax;
    var range = view.rayRange(P0, V, tmin, tmax, 30);
    var planar = view.inPlane(P0, V);
    if (!planar) g.setAttribute('class', g.getAttribute('class') + ' rs-projected');
    if (!range) return g;
    var a = view.pt(G.rayAt(P0, V, range[0])), b = view.pt(G.rayAt(P0, V, range[1]));
    /* The stretch drawn, in SVG px, for tests that check the picture against the step. */
    g.setAttribute('data-seg', [a[0], a[1], b[0], b[1]].map(S.f).join(' '));
    var endsAtEdge = !isFinite(tmax) || tmax > range[1];
    if (endsAtEdge && opts.arrow !== false) g.appendChild(S.arrow(a, b, 'rs-ray-line', 10));
    else g.appendChild(S.line(a, b, 'rs-ray-line'));
    if (opts.ticks) {
      var vlen = Math.hypot.apply(null, view.dir2(V));
      var pxPerT = view.len(1) * vlen;
      if (pxPerT > 1e-9) {
        var step = G.niceStep(46 / pxPerT);
        var first = Math.ceil(range[0] / step) * step;
        var count = 0;
        for (var t = first; t <= range[1] && count < 400; t += step, count++) {
          if (t <= 0) continue;
          var major = Math.abs(Math.round(t / step) % 2) === 0;
          g.appendChild(tMark(view, P0, V, t, major ? F.num(t, 3) : '', 'rs-tick-t', -1, major ? 4.5 : 3));
        }
      }
    }
    return g;
  }

  /* A point P in world space, labelled. */
  function point(view, P, label, cls, dx, dy, r) {
    if (!G.finite(P)) return null;
    return S.point(view.pt(P), label, cls, dx, dy, r);
  }

  /* The segment P–Q in world space. */
  function segment(view, P, Q, cls) { return S.line(view.pt(P), view.pt(Q), cls); }

  /* A dimension line beside the segment P–Q (offset px to one side), labelled. */
  function dimension(view, P, Q, label, cls, offset) {
    var a = view.pt(P), b = view.pt(Q);
    var dx = b[0] - a[0], dy = b[1] - a[1], l = Math.hypot(dx, dy);
    var g = S.g('rs-dim ' + (cls || ''));
    if (!(l > 0.5)) return g;
    var nx = -dy / l, ny = dx / l, o = offset || 14;
    var a2 = [a[0] + nx * o, a[1] + ny * o], b2 = [b[0] + nx * o, b[1] + ny * o];
    g.appendChild(S.line(a2, b2, 'rs-dim-line'));
    g.appendChild(S.line([a2[0] - nx * 4, a2[1] - ny * 4], [a2[0] + nx * 4, a2[1] + ny * 4], 'rs-dim-end'));
    g.appendChild(S.line([b2[0] - nx * 4, b2[1] - ny * 4], [b2[0] + nx * 4, b2[1] + ny * 4], 'rs-dim-end'));
    if (label) {
      var s = o >= 0 ? 1 : -1;
      var m = [(a2[0] + b2[0]) / 2 + nx * 11 * s, (a2[1] + b2[1]) / 2 + ny * 11 * s + 4];
      var t = Array.isArray(label) ? S.rich(m, label, 'rs-label rs-label-dim') : S.text(m, label, 'rs-label rs-label-dim');
      t.setAttribute('text-anchor', 'middle');
      g.appendChild(t);
    }
    return g;
  }

  /* A card in the top-right corner (fixed size, not panned or zoomed); corner 'br'
   * puts it at the bottom right instead, above the scale bar, `slot` px higher. */
  function inset(view, w, h, title, slot, corner) {
    var x = view.width - w - 14, y = corner === 'br' ? view.height - h - 70 - (slot || 0) : 14 + (slot || 0);
    if (corner === 'tl') { x = 14 + (slot || 0); y = 36; }   /* 'tl': at the top, slot px from the left */
    /* Where the top-right cards end, so that a close-up can keep clear of them. */
    if (corner !== 'br' && corner !== 'tl') {
      view.topCards = {bottom: Math.max(view.topCards ? view.topCards.bottom : 0, y + h), left: Math.min(view.topCards ? view.topCards.left : view.width, x)};
    }
    var g = S.g('rs-inset', null, {transform: 'translate(' + S.f(x) + ' ' + S.f(y) + ')', 'data-inset': title || ''});
    g.appendChild(S.rect(0, 0, w, h, 'rs-inset-card', {rx: 8, ry: 8}));
    if (title) g.appendChild(S.text([12, 20], title, 'rs-inset-title'));
    return {g: g, w: w, h: h, x: x, y: y};
  }

  /* A small table inside a card: rows [{cells: [text or rich parts, ...], cls}] at
   * columns [{x, anchor}], from y (the first baseline), `lh` px apart. Row classes:
   * rs-row-now (highlighted), rs-row-off (greyed). Returns the y after the last row. */
  function table(parent, x0, y, width, cols, rows, lh) {
    var h = lh || 17;
    rows.forEach(function (r) {
      var g = S.g('rs-trow ' + (r.cls || ''));
      if (/rs-row-now/.test(r.cls || '')) g.appendChild(S.rect(x0 - 6, y - h + 5, width + 12, h, 'rs-trow-bg', {rx: 4, ry: 4}));
      r.cells.forEach(function (c, k) {
        if (c === null || c === undefined || c === '') return;
        var col = cols[k] || cols[cols.length - 1];
        var p = [x0 + col.x, y];
        var t = Array.isArray(c) ? S.rich(p, c, 'rs-tcell') : S.text(p, c, 'rs-tcell');
        if (col.anchor) t.setAttribute('text-anchor', col.anchor);
        if (col.cls) t.setAttribute('class', 'rs-tcell ' + col.cls);
        g.appendChild(t);
      });
      parent.appendChild(g);
      y += h;
    });
    return y;
  }

  /* A box lo..hi as drawn in the view: its exact section with the drawing plane when
   * there is one (ray view), else the outline of its projection (dashed in the ray
   * view; solid in the top view, where it is the box's true silhouette).
   * Returns {pts (SVG px), section: bool, projected: bool} or null. */
  function boxPoints(view, lo, hi) {
    if (!G.finite(lo) || !G.finite(hi)) return null;
    if (view.mode !== 'top') {
      var sec = G.boxSection(view.frame, lo, hi);
      if (sec) return {pts: sec.map(function (p) { return view.s2(p); }), section: true, projected: false};
    }
    var hull = G.hull2(G.boxCorners(lo, hi).map(function (C) { return view.pt(C); }));
    return {pts: hull, section: false, projected: view.mode !== 'top'};
  }
  function boxShape(view, lo, hi, cls) {
    var b = boxPoints(view, lo, hi);
    if (!b || b.pts.length < 2) return null;
    return S.poly(b.pts, true, (cls || '') + (b.projected ? ' rs-projected' : ''));
  }
  /* A flat shape (triangle, polygon) drawn into g from its corners pts (SVG px): in
   * the top view its outline; in a plane through the ray its projection (dashed) and
   * the segments sections() where the drawing plane cuts it (plane coordinates). */
  function flatShape(g, view, pts, sections) {
    if (view.mode === 'top') {
      g.appendChild(S.poly(pts, true, 'rs-shape'));
      return;
    }
    g.appendChild(S.poly(pts, true, 'rs-shape rs-projected rs-tri-projection'));
    sections().forEach(function (s2) {
      g.appendChild(S.line(view.s2(s2[0]), view.s2(s2[1]), 'rs-shape rs-tri-section'));
    });
  }

  /* The top-left-most corner of a drawn outline (for a label). */
  function topLeft(pts) {
    var best = pts[0];
    for (var i = 1; i < pts.length; i++) if (pts[i][0] + pts[i][1] < best[0] + best[1]) best = pts[i];
    return best;
  }

  /* Marks what a drawn outline is, so that a test can check a picture against its
   * step: data-object (the object's id) and data-section: "cut" for the exact section
   * of the object by the drawing plane, "projected" for an outline seen along the
   * plane's normal (dashed in the ray plane; every outline of the top view). An
   * outline already marked keeps its marks. */
  function tagOutlines(node, id, view) {
    if (!node || !node.querySelectorAll) return node;
    var list = node.querySelectorAll('.rs-shape, .rs-mesh-tris, .rs-mesh-bounds');
    for (var i = 0; i < list.length; i++) {
      var e = list[i];
      if (e.hasAttribute('data-object') || id === undefined || id === null) continue;
      var cls = e.getAttribute('class') || '';
      var projected = view.mode === 'top' || /rs-projected|rs-mesh-tris|rs-mesh-bounds/.test(cls) || e.closest && e.closest('.rs-projected');
      e.setAttribute('data-object', String(id));
      e.setAttribute('data-section', projected ? 'projected' : 'cut');
      /* A shape the plane does not cut is never drawn as cut: its outline is dashed. */
      if (projected && !/(^|\s)rs-projected(\s|$)/.test(cls)) e.setAttribute('class', cls + ' rs-projected');
    }
    var focus = node.querySelectorAll('.rs-focus');
    if (/(^|\s)rs-focus(\s|$)/.test(node.getAttribute('class') || '')) labelProjected(node, view);
    for (var k = 0; k < focus.length; k++) labelProjected(focus[k], view);
    return node;
  }

  /* The focused object's name says when its outline is only a projection. */
  function labelProjected(node, view) {
    if (!node || !node.querySelector || !node.querySelector('[data-section="projected"]')) return;
    if (node.querySelector('[data-section="cut"]')) return;
    var label = node.querySelector('.rs-label-obj');
    var suffix = ' (' + tr(view, 'view.projected') + ')';
    if (label && label.textContent.slice(-suffix.length) !== suffix) label.textContent += suffix;
  }

  /* One object of the scene, drawn by its type's drawer (or the generic one). */
  function object(view, obj, cls) {
    if (!obj) return null;
    var fn = RS.shapes[obj.type] || RS.shapes._generic;
    if (!fn) return null;
    try {
      var node = fn(obj, view, cls || '');
      if (node && obj.id !== undefined) node.setAttribute('data-obj', String(obj.id));
      tagOutlines(node, obj.id, view);
      return node;
    } catch (e) {
      return null;
    }
  }
  function focusObject(view, id) { return object(view, objectById(view, id), 'rs-focus'); }

  /* A light: a small sun at a point light; an arrow for a directional one. */
  function lightGlyph(view, light, label) {
    var P = G.vec(light && light.position);
    if (!G.finite(P)) return null;
    var c = view.pt(P);
    var g = S.g('rs-light-glyph');
    for (var k = 0; k < 8; k++) {
      var a = k * Math.PI / 4;
      g.appendChild(S.line([c[0] + Math.cos(a) * 8, c[1] + Math.sin(a) * 8], [c[0] + Math.cos(a) * 12, c[1] + Math.sin(a) * 12], 'rs-light-ray'));
    }
    g.appendChild(S.circle(c, 6, 'rs-light-sun'));
    if (label) g.appendChild(S.text([c[0] + 15, c[1] - 9], label, 'rs-label rs-label-small'));
    return g;
  }

  /* The camera: eye P0, frustum edges through P1 and P2, the view plane segment. */
  function camera(view, emphasis) {
    var cam = G.cameraInfo(view.trace);
    var g = S.g('rs-camera' + (emphasis ? ' rs-emph' : ''));
    if (cam.P1 && cam.P2 && G.finite(cam.P1) && G.finite(cam.P2)) {
      [cam.P1, cam.P2].forEach(function (Pk) {
        var D = G.sub(Pk, cam.P0);
        var r = view.rayRange(cam.P0, D, 0, Infinity, 30);
        if (r) g.appendChild(S.line(view.pt(cam.P0), view.pt(G.rayAt(cam.P0, D, r[1])), 'rs-frustum'));
      });
      g.appendChild(segment(view, cam.P1, cam.P2, 'rs-viewplane'));
    }
    g.appendChild(point(view, cam.P0, ['P', {sub: '0'}], 'rs-eye', -22, -10, 4.5));
    return g;
  }

  /* Everything every step is drawn over: objects, lights, camera, the primary ray. */
  function context(view) {
    F.setLang(view.lang);   /* numbers in the view's language, in a page or in Node */
    var g = S.g('rs-context');
    var objects = (view.trace && view.trace.objects) || [];
    var og = S.g('rs-objects');
    /* Past a few hundred objects names would only be noise: the focused one keeps its own. */
    var quiet = objects.length > 300 ? ' rs-unlabelled' : '';
    /* Objects crowded into one grid cell are named once, per cell. */
    var groups = !quiet && RS.draw.cellGroups ? RS.draw.cellGroups(view) : null;
    for (var i = 0; i < objects.length && i < 20000; i++) {
      var n = object(view, objects[i], quiet || (groups && objects[i] && groups.hide[objects[i].id] ? ' rs-unlabelled' : ''));
      if (n) og.appendChild(n);
    }
    g.appendChild(og);
    if (groups) g.appendChild(groups.node);
    var lights = (view.trace && view.trace.lights) || [];
    for (var j = 0; j < lights.length; j++) {
      var lg = lightGlyph(view, lights[j], tr(view, 'view.light') + ' ' + (lights[j].id !== undefined ? lights[j].id : j));
      if (lg) g.appendChild(lg);
    }
    g.appendChild(camera(view, false));
    /* Point location traces no ray: no primary ray to draw. */
    if (view.trace && view.trace.mode === 'locate') return g;
    var cam = G.cameraInfo(view.trace);
    g.appendChild(ray(view, cam.P0, cam.V, {cls: 'rs-ray-primary rs-faint', ticks: true}));
    return g;
  }

  /* A caption line at the bottom of the diagram. */
  function caption(view, text, row) {
    return S.text([14, view.height - 14 - (row || 0) * 18], text, 'rs-caption');
  }

  /* The scale bar: one round world length, bottom right. */
  function scaleBar(view) {
    var L = G.niceStep(view.world(80));
    var px = view.len(L);
    var x1 = view.width - 16, x0 = x1 - px, y = view.height - 40;
    var g = S.g('rs-scale');
    g.appendChild(S.line([x0, y], [x1, y], 'rs-scale-line'));
    g.appendChild(S.line([x0, y - 4], [x0, y + 4], 'rs-scale-line'));
    g.appendChild(S.line([x1, y - 4], [x1, y + 4], 'rs-scale-line'));
    var t = S.text([(x0 + x1) / 2, y - 7], F.num(L, 3) + ' ' + tr(view, L === 1 ? 'view.unit' : 'view.units'), 'rs-caption');
    t.setAttribute('text-anchor', 'middle');
    g.appendChild(t);
    return g;
  }

  /* ---- accelerator pictures: bars, legends, close-ups, cards --------------- */

  function depthClass(depth, max) {
    var k = max > 0 ? Math.round(Math.max(0, depth) / max * (DEPTH_COLOURS - 1)) : 0;
    return 'rs-depth-' + Math.min(DEPTH_COLOURS - 1, k);
  }

  /* Bars beside the ray from t_entry to t_exit: the current node's interval (offset 0)
   * and its children's (offset 1, 2, ...). */
  function intervalBar(view, P0, V, t0, t1, offset, cls, label) {
    var g = S.g('rs-interval ' + (cls || ''));
    if (!isFinite(t0) || !isFinite(t1)) return g;
    var a = view.pt(G.rayAt(P0, V, Math.max(0, t0))), b = view.pt(G.rayAt(P0, V, t1));
    var d = view.dir2(V), l = Math.hypot(d[0], d[1]) || 1;
    var nx = -d[1] / l, ny = d[0] / l;
    if (ny < 0) { nx = -nx; ny = -ny; }   /* below the ray on screen */
    var o = offset * 11;
    var A = [a[0] + nx * o, a[1] + ny * o], B = [b[0] + nx * o, b[1] + ny * o];
    g.appendChild(S.line(A, B, 'rs-interval-bar'));
    g.appendChild(S.line([A[0] - nx * 4, A[1] - ny * 4], [A[0] + nx * 4, A[1] + ny * 4], 'rs-interval-end'));
    g.appendChild(S.line([B[0] - nx * 4, B[1] - ny * 4], [B[0] + nx * 4, B[1] + ny * 4], 'rs-interval-end'));
    if (label) g.appendChild(S.text([B[0] + 6, B[1] + 4], label, 'rs-label rs-label-small'));
    return g;
  }

  /* The depth legend, bottom left: the colour ramp from the root to the deepest level. */
  function depthLegend(view, md) {
    var lg = S.g('rs-depth-legend');
    var label = tr(view, 'word.depth'), pruned = tr(view, 'word.pruned');
    var lx = 14, ly = view.height - 52, sw = 12;
    var x = lx + S.textWidth(label, 'rs-caption') + 8;   /* past the label (11.5 px text) */
    lg.appendChild(S.text([lx, ly], label, 'rs-caption'));
    for (var k = 0; k < DEPTH_COLOURS; k++) lg.appendChild(S.rect(x + k * sw, ly - 8, sw, 9, 'rs-depth-swatch rs-depth-' + k));
    x += DEPTH_COLOURS * sw + 6;
    lg.appendChild(S.text([x, ly], '0 → ' + md, 'rs-caption'));
    x += S.textWidth(md, 'rs-caption') + 34;
    lg.appendChild(S.rect(x, ly - 8, 14, 9, 'rs-depth-swatch rs-depth-pruned'));
    lg.appendChild(S.text([x + 18, ly], pruned, 'rs-caption'));
    return lg;
  }

  /* Which side of the ray a label or bar goes: +1 is where D.intervalBar draws. */
  function barSide(view, V) {
    var d = view.dir2(V), l = Math.hypot(d[0], d[1]) || 1;
    return d[0] / l >= 0 ? 1 : -1;
  }

  /* A close-up inset of the world region b2 (plane coordinates a0..a1, b0..b1) at the
   * bottom right: {g, v2, body}; body clips what is drawn in it to the card. */
  function closeUp(view, b2, W, Hh, title, pad, slot) {
    /* Bottom right, clear of the top-right cards; when the picture is too short for
     * both, shorter, or else beside the cards at the top. */
    var top = view.topCards ? view.topCards.bottom + 10 : 0;
    var avail = view.height - 70 - (slot || 0) - top;
    var box;
    if (avail >= 150 || !view.topCards) {
      Hh = Math.min(Hh, Math.max(150, avail));
      box = inset(view, W, Hh, title, slot || 0, 'br');
    } else {
      Hh = Math.min(Hh, view.height - 120);
      box = inset(view, W, Hh, title, Math.max(0, view.topCards.left - W - 24), 'tl');
    }
    var v2 = new G.View(view.frame, {width: W - 2, height: Hh - 28, bounds: b2, pad: pad === undefined ? 0.3 : pad, margin: [6, 6, 6, 6]});
    v2.trace = view.trace; v2.lang = view.lang; v2.ix = view.ix;
    var body = S.el('svg', {x: 1, y: 27, width: W - 2, height: Hh - 28, viewBox: '0 0 ' + (W - 2) + ' ' + (Hh - 28), 'class': 'rs-closeup-body'});
    box.g.appendChild(body);
    box.g.setAttribute('class', 'rs-inset rs-closeup');
    return {g: box.g, v2: v2, body: body, box: box};
  }
  /* The plane-coordinate bounds of a box lo..hi as drawn (its section, else its corners). */
  function box2(view, lo, hi) {
    var pts = view.mode !== 'top' && G.boxSection(view.frame, lo, hi);
    if (!pts) pts = G.boxCorners(lo, hi).map(function (C) { return view.to2(C); });
    var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    pts.forEach(function (p) { b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]); });
    return b;
  }
  function grow2(b, da, db) { return {a0: b.a0 - da, a1: b.a1 + da, b0: b.b0 - db, b1: b.b1 + db}; }

  /* The line p + s·dir (SVG px) clipped to the convex polygon poly (SVG px), or null. */
  function clipLine(p, dir, poly) {
    var n = poly.length;
    if (n < 3) return null;
    var area = 0;
    for (var i = 0; i < n; i++) { var a = poly[i], b = poly[(i + 1) % n]; area += a[0] * b[1] - b[0] * a[1]; }
    var sg = area > 0 ? 1 : -1, s0 = -Infinity, s1 = Infinity;
    for (var k = 0; k < n; k++) {
      var A = poly[k], B = poly[(k + 1) % n], ex = B[0] - A[0], ey = B[1] - A[1];
      var c0 = sg * (ex * (p[1] - A[1]) - ey * (p[0] - A[0])), c1 = sg * (ex * dir[1] - ey * dir[0]);
      if (Math.abs(c1) < 1e-12) { if (c0 < 0) return null; continue; }
      var r = -c0 / c1;
      if (c1 > 0) s0 = Math.max(s0, r); else s1 = Math.min(s1, r);
    }
    if (!(s0 < s1)) return null;
    return [[p[0] + dir[0] * s0, p[1] + dir[1] * s0], [p[0] + dir[0] * s1, p[1] + dir[1] * s1]];
  }
  /* The section line of the plane X·N + d = 0 in the view (SVG px): {p, dir} or null. */
  function planeLine(view, N, d) {
    var sec = G.planeSection(view.frame, N, d);
    if (!sec) return null;
    return {p: view.s2(sec.p), dir: [sec.dir[0] * view.k, sec.dir[1] * view.k]};
  }

  /* Primitive ids as chips: tested ones solid, skipped ones struck through; `hot` bold. */
  function chips(g, x, y, w, list, cls, hot, label) {
    var cx = x;
    if (label) {
      g.appendChild(S.text([x, y], label, 'rs-caption'));
      cx = x + Math.max(52, S.textWidth(label, 'rs-chips-label') + 8);
    }
    var shown = 0;
    for (var i = 0; i < list.length; i++) {
      if (shown >= MAX_CHIPS) { g.appendChild(S.text([cx, y], '+' + (list.length - shown), 'rs-caption')); break; }
      var t = String(list[i]), cw = S.textWidth(t, 'rs-chip-text') + 8;
      if (cx + cw > x + w) { g.appendChild(S.text([cx, y], '+' + (list.length - shown), 'rs-caption')); break; }
      var c = S.g('rs-chip-prim ' + (cls || '') + (hot !== undefined && hot !== null && list[i] === hot ? ' rs-chip-hot' : ''), null, {'data-prim': t});
      c.appendChild(S.rect(cx, y - 11, cw, 15, 'rs-chip-bg', {rx: 4, ry: 4}));
      c.appendChild(S.text([cx + cw / 2, y], t, 'rs-chip-text', {'text-anchor': 'middle'}));
      g.appendChild(c);
      cx += cw + 4;
      shown++;
    }
    if (!list.length) g.appendChild(S.text([cx, y], '—', 'rs-caption'));
    return y + 19;
  }

  /* The depth ramp legend (bottom left), as bvh.js draws it, without "pruned". */
  function depthRamp(view, md, extra) {
    var lg = S.g('rs-depth-legend');
    var label = tr(view, 'word.depth'), lx = 14, ly = view.height - 52, sw = 12;
    var x = lx + S.textWidth(label, 'rs-caption') + 8;
    lg.appendChild(S.text([lx, ly], label, 'rs-caption'));
    for (var k = 0; k < 8; k++) lg.appendChild(S.rect(x + k * sw, ly - 8, sw, 9, 'rs-depth-swatch rs-depth-' + k));
    x += 8 * sw + 6;
    lg.appendChild(S.text([x, ly], '0 → ' + md, 'rs-caption'));
    if (extra) lg.appendChild(S.text([x + S.textWidth(md, 'rs-caption') + 34, ly], extra, 'rs-caption'));
    return lg;
  }

  /* A text line in a card: parts are strings or [text, cls]. Its spaces are kept as
   * written (xml:space): the spaces between parts are often a part of their own, which
   * librsvg drops otherwise (a figure's "tMax: x 1  y 2" read "tMax:x 1y 2"). */
  function cardLine(g, x, y, parts) {
    var t = S.el('text', {x: S.f(x), y: S.f(y), 'class': 'rs-card-line', 'xml:space': 'preserve'});
    parts.forEach(function (p) {
      if (p === null || p === undefined) return;
      var span = S.el('tspan', Array.isArray(p) && p[1] ? {'class': p[1]} : null);
      span.textContent = String(Array.isArray(p) ? p[0] : p);
      t.appendChild(span);
    });
    g.appendChild(t);
    return t;
  }

  /* Text from the trace placed literally inside a formula template. */
  function lit(v) { return String(v === null || v === undefined ? '—' : v).replace(/[\\{}_^]/g, '\\$&'); }
  function list(v) { return Array.isArray(v) && v.length ? lit(v.join(', ')) : '—'; }

  function vec3s(v) { return Array.isArray(v) ? F.vec(v, 4) : '—'; }
  function ijk(v) { return Array.isArray(v) ? '(' + v.join(', ') + ')' : '—'; }

  function polyPath(view, poly, cls, attrs) {
    if (!poly || poly.length < 3) return null;
    return S.poly(poly.map(function (p) { return view.s2(p); }), true, cls, attrs);
  }
  function centroid(poly) {
    var x = 0, y = 0;
    poly.forEach(function (p) { x += p[0]; y += p[1]; });
    return [x / poly.length, y / poly.length];
  }

  /* The step's own layer: its kind's diagram (the placeholder when there is none or
   * it fails), with the outlines it drew marked as the step's object's. */
  function stepNode(step, view) {
    F.setLang(view.lang);
    var fn = step && RS.diagrams[step.kind], node = null;
    if (fn) {
      try { node = fn(step, view); } catch (e) { node = null; }
    }
    if (!node) node = RS.diagrams._placeholder(step || {}, view);
    if (step && typeof step.object === 'number') tagOutlines(node, step.object, view);
    return node;
  }

  RS.draw = {
    stepNode: stepNode,
    tr: tr, objectName: objectName, objectById: objectById, vecArrow: vecArrow, tMark: tMark, ray: ray,
    point: point, segment: segment, dimension: dimension, inset: inset, object: object,
    boxPoints: boxPoints, boxShape: boxShape, flatShape: flatShape, topLeft: topLeft, table: table,
    focusObject: focusObject, tagOutlines: tagOutlines, lightGlyph: lightGlyph, camera: camera, context: context,
    caption: caption, scaleBar: scaleBar,
    depthClass: depthClass, intervalBar: intervalBar, depthLegend: depthLegend, barSide: barSide, closeUp: closeUp,
    box2: box2, grow2: grow2, clipLine: clipLine, planeLine: planeLine, chips: chips, depthRamp: depthRamp,
    cardLine: cardLine, lit: lit, list: list, vec3s: vec3s, ijk: ijk, polyPath: polyPath, centroid: centroid
  };
})(window.RS = window.RS || {});
