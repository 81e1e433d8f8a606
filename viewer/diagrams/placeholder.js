/* diagrams/placeholder.js: what a step of a kind this viewer does not know yet
 * looks like: a labelled card, and whatever the step holds that can be drawn
 * without knowing it (a ray P0 + tV, a box min..max, a point P). Never an exception:
 * the viewer stays "ductile" when the C side adds kinds (bvh.node, grid.cell, ...).
 * Also the drawer for objects no diagram file knows: the outline of their bounds. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.nodiagram': {pt: 'sem diagrama para este tipo de passo', en: 'no diagram for this kind of step'}
  });

  /* The outline of the projected box min..max (the hull of its 8 corners). */
  function boxOutline(view, lo, hi, cls) {
    return S.poly(G.hull2(G.boxCorners(lo, hi).map(function (C) { return view.pt(C); })), true, cls);
  }

  RS.shapes._generic = function (obj, view, cls) {
    var g = S.g('rs-obj rs-obj-generic ' + (cls || ''));
    var b = obj && obj.bounds;
    var lo = b && G.vec(b.min), hi = b && G.vec(b.max);
    if (!G.finite(lo) || !G.finite(hi)) return g;
    g.appendChild(boxOutline(view, lo, hi, 'rs-shape rs-projected'));
    var c = view.pt(G.lerpPoint(lo, hi, 0.5));
    g.appendChild(S.text([c[0] + 6, c[1] - 6], D.objectName(view, obj.id), 'rs-label rs-label-obj'));
    return g;
  };

  RS.diagrams._placeholder = function (step, view) {
    var g = S.g('rs-step rs-step-placeholder');
    var kind = step && step.kind !== undefined ? String(step.kind) : '?';
    if (step && step.object !== undefined && step.object !== null) {
      var f = D.focusObject(view, step.object);
      if (f) g.appendChild(f);
    }
    var P0 = G.vec(step && step.P0), V = G.vec(step && step.V);
    if (G.finite(P0) && G.finite(V)) g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    var lo = G.vec(step && step.min), hi = G.vec(step && step.max);
    if (G.finite(lo) && G.finite(hi)) g.appendChild(boxOutline(view, lo, hi, 'rs-placeholder-box'));
    if (step && Array.isArray(step.vertices)) {
      var pv = step.vertices.map(G.vec);
      if (pv.length >= 3 && pv.every(G.finite)) g.appendChild(S.poly(pv.map(function (Q) { return view.pt(Q); }), true, 'rs-placeholder-box'));
    }
    var P = G.vec(step && step.P);
    if (G.finite(P)) g.appendChild(D.point(view, P, 'P', step.hit ? 'rs-root-chosen' : 'rs-root', 8, -8, 4.5));
    var w = Math.min(340, view.width - 40), x = (view.width - w) / 2, y = 18;
    var card = S.g('rs-placeholder');
    card.appendChild(S.rect(x, y, w, 52, 'rs-placeholder-card', {rx: 8, ry: 8}));
    var t1 = S.text([x + w / 2, y + 22], kind, 'rs-placeholder-kind');
    t1.setAttribute('text-anchor', 'middle');
    card.appendChild(t1);
    var t2 = S.text([x + w / 2, y + 41], RS.i18n.t('view.nodiagram', view.lang), 'rs-caption');
    t2.setAttribute('text-anchor', 'middle');
    card.appendChild(t2);
    g.appendChild(card);
    return g;
  };
})(window.RS = window.RS || {});
