/* diagrams/camera.js: the drawing helpers every diagram shares (the scene's context,
 * rays with tick marks of t, labelled points, vectors, insets) and the camera.ray
 * diagram: P0, the view plane segment P1–P2, the pixel's point P, the frustum, V.
 * Diagrams are pure: (step, view) in, an SVG node out; no page queries, no timers. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format;
  RS.diagrams = RS.diagrams || {};
  RS.formulas = RS.formulas || {};
  RS.shapes = RS.shapes || {};

  function tr(view, key) { return RS.i18n.t(key, view.lang); }

  function objectName(view, id) {
    var o = view.trace && view.trace.objects && view.trace.objects[id];
    if (o && o.id !== id) {
      /* ids are positions in the list; look the object up if they are not. */
      o = (view.trace.objects || []).filter(function (x) { return x && x.id === id; })[0] || o;
    }
    if (!o) return id === null || id === undefined ? '' : '#' + id;
    return (o.name !== undefined && o.name !== null && o.name !== '') ? String(o.name) : (o.type || 'object') + ' ' + id;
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

  RS.draw = {
    tr: tr, objectName: objectName, objectById: objectById, vecArrow: vecArrow, tMark: tMark, ray: ray,
    point: point, segment: segment, dimension: dimension, inset: inset, object: object,
    boxPoints: boxPoints, boxShape: boxShape, topLeft: topLeft, table: table,
    focusObject: focusObject, tagOutlines: tagOutlines, lightGlyph: lightGlyph, camera: camera, context: context,
    caption: caption, scaleBar: scaleBar
  };

  /* ---- camera.ray ---------------------------------------------------------- */

  /* Inset: the camera close up, in the same plane: P0, d, Θ, P1, P2, P and V. */
  function cameraDetail(step, view, slot) {
    var P0 = G.vec(step.P0), P1 = G.vec(step.P1), P2 = G.vec(step.P2), P = G.vec(step.P), V = G.vec(step.V);
    var towards = G.vec(step.towards), d = G.num(step.d);
    var w = 250, hh = 200;
    var box = RS.draw.inset(view, w, hh, tr(view, 'view.cameraDetail'), slot);
    var pts = [P0, P1, P2].map(function (Q) { return view.to2(Q); });
    var b = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    pts.forEach(function (p) { b.a0 = Math.min(b.a0, p[0]); b.a1 = Math.max(b.a1, p[0]); b.b0 = Math.min(b.b0, p[1]); b.b1 = Math.max(b.b1, p[1]); });
    var v2 = new G.View(view.frame, {width: w, height: hh, bounds: b, pad: 0.12, margin: [34, 30, 22, 34]});
    var g = S.g('rs-detail');
    /* The frustum edges, to the edge of the card. */
    [P1, P2].forEach(function (Pk) {
      var D = G.sub(Pk, P0), r = v2.rayRange(P0, D, 0, Infinity, -4);
      if (r) g.appendChild(S.line(v2.pt(P0), v2.pt(G.rayAt(P0, D, r[1])), 'rs-frustum'));
    });
    if (G.finite(towards) && isFinite(d)) {
      var C = G.rayAt(P0, towards, d);
      g.appendChild(S.line(v2.pt(P0), v2.pt(C), 'rs-towards'));
      /* d on the side away from P2, where Θ is drawn. */
      var tc = v2.dir2(towards), p2d = G.sub(v2.pt(P2), v2.pt(P0));
      var side = (tc[0] * p2d[1] - tc[1] * p2d[0]) > 0 ? -12 : 12;
      g.appendChild(dimension(v2, P0, C, 'd', 'rs-measure', side));
      /* Θ: the angle between towards and the frustum edge through P2. */
      var a = v2.pt(P0), u = v2.dir2(towards), e = v2.dir2(G.norm(G.sub(P2, P0)));
      var ul = Math.hypot(u[0], u[1]), el = Math.hypot(e[0], e[1]);
      if (ul > 1e-9 && el > 1e-9) {
        var R = 30, s0 = [a[0] + u[0] / ul * R, a[1] + u[1] / ul * R], s1 = [a[0] + e[0] / el * R, a[1] + e[1] / el * R];
        var sweep = (u[0] * e[1] - u[1] * e[0]) > 0 ? 1 : 0;
        g.appendChild(S.path('M' + S.f(s0[0]) + ' ' + S.f(s0[1]) + 'A' + R + ' ' + R + ' 0 0 ' + sweep + ' ' + S.f(s1[0]) + ' ' + S.f(s1[1]), 'rs-angle'));
        var m = [(s0[0] + s1[0]) / 2 - a[0], (s0[1] + s1[1]) / 2 - a[1]], ml = Math.hypot(m[0], m[1]) || 1;
        g.appendChild(S.text([a[0] + m[0] / ml * (R + 11) - 4, a[1] + m[1] / ml * (R + 11) + 4], '\u0398', 'rs-label rs-label-small'));
      }
    }
    g.appendChild(S.line(v2.pt(P1), v2.pt(P2), 'rs-viewplane rs-emph'));
    if (G.finite(V)) {
      var r2 = v2.rayRange(P0, V, 0, Infinity, -4);
      if (r2) g.appendChild(S.line(v2.pt(P0), v2.pt(G.rayAt(P0, V, r2[1])), 'rs-ray-line'));
      g.appendChild(vecArrow(v2, P0, V, v2.len(G.len(G.sub(P, P0))) * 0.62, 'V', 'rs-vec-v', 0, -6));
    }
    g.appendChild(point(v2, P0, ['P', {sub: '0'}], 'rs-eye', -22, 4, 4));
    g.appendChild(point(v2, P1, ['P', {sub: '1'}], 'rs-key', 7, 14, 3.5));
    g.appendChild(point(v2, P2, ['P', {sub: '2'}], 'rs-key', 7, -6, 3.5));
    if (G.finite(P)) g.appendChild(point(v2, P, 'P', 'rs-pixel', 8, -7, 4.5));
    box.g.appendChild(g);
    return box.g;
  }

  RS.diagrams['camera.ray'] = function (step, view) {
    var g = S.g('rs-step rs-step-camera');
    var P0 = G.vec(step.P0), P1 = G.vec(step.P1), P2 = G.vec(step.P2), P = G.vec(step.P), V = G.vec(step.V);
    var towards = G.vec(step.towards), d = G.num(step.d);
    g.appendChild(RS.draw.camera(view, true));
    if (G.finite(P0) && G.finite(towards) && isFinite(d)) {
      var C = G.rayAt(P0, towards, d);
      g.appendChild(segment(view, P0, C, 'rs-towards'));
    }
    if (G.finite(P1) && G.finite(P2)) {
      g.appendChild(segment(view, P1, P2, 'rs-viewplane rs-emph'));
      g.appendChild(point(view, P1, '', 'rs-key', 0, 0, 3));
      g.appendChild(point(view, P2, '', 'rs-key', 0, 0, 3));
    }
    if (G.finite(P0) && G.finite(V)) {
      g.appendChild(RS.draw.ray(view, P0, V, {cls: 'rs-ray-primary', ticks: true}));
      g.appendChild(vecArrow(view, P0, V, Math.max(56, view.len(0.6)), 'V', 'rs-vec-v', 0, -8));
    }
    if (G.finite(P)) g.appendChild(point(view, P, '', 'rs-pixel', 0, 0, 4.5));

    /* Inset: the image, its W × H pixels, this pixel's row (P1 → P2) and the pixel. */
    var W = G.num(step.W), H = G.num(step.H), used = 0;
    if (W > 0 && H > 0) {
      var iw = 176, ih = Math.max(60, Math.min(132, iw * H / W));
      var box = RS.draw.inset(view, iw + 24, ih + 42, tr(view, 'view.image') + ' ' + W + '\u00d7' + H);
      var ox = 12, oy = 30, w = iw, h = ih;
      box.g.appendChild(S.rect(ox, oy, w, h, 'rs-image-frame'));
      var x = isFinite(G.num(step.x)) ? G.num(step.x) : G.num(step.i) + 0.5;
      var y = isFinite(G.num(step.y)) ? G.num(step.y) : G.num(step.j) + 0.5;
      var py = oy + h * y / H, px = ox + w * x / W;
      box.g.appendChild(S.line([ox, py], [ox + w, py], 'rs-image-row'));
      var cw = Math.max(3, w / W), chh = Math.max(3, h / H);
      box.g.appendChild(S.rect(px - cw / 2, py - chh / 2, cw, chh, 'rs-image-pixel'));
      var ly = py - 5 < oy + 12 ? py + 13 : py - 5;   /* the row's end labels, inside the frame */
      box.g.appendChild(S.rich([ox + 3, ly], ['P', {sub: '1'}], 'rs-label rs-label-small'));
      var p2 = S.rich([ox + w - 3, ly], ['P', {sub: '2'}], 'rs-label rs-label-small');
      p2.setAttribute('text-anchor', 'end');
      box.g.appendChild(p2);
      var below = py + 16 < oy + h - 2;
      var ijy = below ? py + (ly > py ? 28 : 16) : py - (ly < py ? 18 : 8);
      var ij = S.text([Math.min(ox + w - 50, Math.max(ox + 50, px)), ijy], '(i, j) = (' + step.i + ', ' + step.j + ')', 'rs-label rs-label-small', {'text-anchor': 'middle'});
      box.g.appendChild(ij);
      g.appendChild(box.g);
      used = ih + 42 + 10;
    }
    if (G.finite(P0) && G.finite(P1) && G.finite(P2)) g.appendChild(cameraDetail(step, view, used));
    return g;
  };

  RS.formulas['camera.ray'] = function (step) {
    var f = F.formula, G_ = G;
    var out = [];
    out.push(f('tan \u03a6 = tan \u0398 \u00b7 H / W = tan {theta}\u00b0 \u00b7 {H} / {W} = {tan_phi}', step));
    out.push(f('v = d \u00b7 tan \u03a6 \u00b7 (1 \u2212 2y / H) = {d} \u00b7 {tan_phi} \u00b7 (1 \u2212 2 \u00b7 {y} / {H}) = {v}', step));
    var vals = Object.assign({}, step, {dtan: G_.num(step.d) * G_.num(step.tan_theta)});
    out.push(f('P_1 = P_0 + d\u00b7towards \u2212 d\u00b7tan\u0398\u00b7right + v\u00b7up\u2032 = {P0} + {d}\u00b7{towards} \u2212 {dtan}\u00b7{right} + {v}\u00b7{up_prime} = {P1}', vals));
    out.push(f('P_2 = P_0 + d\u00b7towards + d\u00b7tan\u0398\u00b7right + v\u00b7up\u2032 = {P2}', step));
    out.push(f('P = P_1 + (x / W)\u00b7(P_2 \u2212 P_1) = {P1} + ({x} / {W})\u00b7{P2mP1} = {P}',
               Object.assign({}, step, {P2mP1: G_.vec(step.P2) && G_.vec(step.P1) ? G_.sub(G_.vec(step.P2), G_.vec(step.P1)) : null})));
    var PmP0 = G_.vec(step.P) && G_.vec(step.P0) ? G_.sub(G_.vec(step.P), G_.vec(step.P0)) : null;
    out.push(f('V = (P \u2212 P_0) / |P \u2212 P_0| = {PmP0} / {len} = {V}', Object.assign({}, step, {PmP0: PmP0, len: PmP0 ? G_.len(PmP0) : null})));
    return out;
  };
})(window.RS = window.RS || {});
