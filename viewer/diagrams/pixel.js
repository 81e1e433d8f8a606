/* diagrams/pixel.js: the end of Image() for one pixel (the trace's last step): the
 * camera ray up to the hit, or out of the picture when it hits nothing, and the
 * colour the pixel takes: GetColor's ("shade") or the scene's background. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  function sourceKey(step) {
    return step.source === 'background' ? 'pixel.background' : step.source === 'mixed' ? 'pixel.mixed' : 'pixel.shade';
  }

  RS.diagrams.pixel = function (step, view) {
    var g = S.g('rs-step rs-step-pixel');
    var cam = G.cameraInfo(view.trace);
    var hit = view.trace && view.trace.hit;
    var t = hit ? G.num(hit.t) : NaN;
    if (hit && step.source !== 'background') {
      var f = D.focusObject(view, hit.object);
      if (f) g.appendChild(f);
    }
    if (G.finite(cam.P0) && G.finite(cam.V)) {
      g.appendChild(D.ray(view, cam.P0, cam.V, {cls: 'rs-ray-active', tmax: isFinite(t) && step.source !== 'background' ? t : undefined}));
      if (isFinite(t) && step.source !== 'background') g.appendChild(D.point(view, G.rayAt(cam.P0, cam.V, t), 'P', 'rs-root-chosen', 9, 18, 5.5));
    }
    var w = 250, h = 96;
    var box = D.inset(view, w, h, RS.i18n.t('kind.pixel', view.lang) + ' (' + step.i + ', ' + step.j + ')', 0, 'br');
    box.g.appendChild(S.rect(12, 32, 44, 32, 'rs-swatch rs-swatch-main', {rx: 5, fill: F.srgb(step.color)}));
    box.g.appendChild(S.text([64, 46], F.vec(step.color, 3), 'rs-label rs-label-small'));
    box.g.appendChild(S.text([64, 61], 'RGB linear', 'rs-caption'));
    box.g.appendChild(S.text([12, 84], step.source === 'background' ? RS.i18n.t('word.background', view.lang) : step.source === 'mixed' ? step.hits + ' / ' + step.samples + ' ' + RS.i18n.t('pixel.hits', view.lang) : 'GetColor', 'rs-caption'));
    g.appendChild(box.g);
    g.appendChild(D.caption(view, RS.i18n.t(sourceKey(step), view.lang), 1));
    return g;
  };

  RS.formulas.pixel = function (step, ctx) {
    var f = F.formula, out = [];
    var v = Object.assign({}, step);
    if (step.source === 'background') {
      out.push(f('image[' + step.i + '][' + step.j + '] = background = {color}', v));
      out.push({node: f('→  ' + ctx.t('pixel.background'), v), tone: 'miss'});
    } else if (step.source === 'mixed') {
      out.push(f('image[' + step.i + '][' + step.j + '] = ' + ctx.t('word.mean') + ' = {color}', v));
      out.push({node: f('→  ' + ctx.t('pixel.mixed') + ' (' + step.hits + ' / ' + step.samples + ')', v), tone: 'note'});
    } else {
      out.push(f('image[' + step.i + '][' + step.j + '] = GetColor(hit) = {color}', v));
      out.push({node: f('→  ' + ctx.t('pixel.shade'), v), tone: 'hit'});
    }
    return out;
  };
})(window.RS = window.RS || {});
