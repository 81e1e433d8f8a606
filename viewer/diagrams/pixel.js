/* diagrams/pixel.js: the end of Image() for one pixel (the trace's last step): the
 * camera ray up to the hit, or out of the picture when it hits nothing, and the
 * colour the pixel takes: GetColor's ("shade") or the scene's background. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'kind.pixel': {pt: 'A cor do pixel', en: 'The pixel’s colour'},
    'explain.pixel': {pt: 'O fim de Image() para este pixel: image[i][j] = GetColor(hit), ou a cor de fundo quando o raio não atinge nada.',
                      en: 'The end of Image() for this pixel: image[i][j] = GetColor(hit), or the background colour when the ray hits nothing.'},
    'pixel.shade': {pt: 'o pixel recebe a cor calculada no ponto atingido (GetColor)', en: 'the pixel takes the colour computed at the hit (GetColor)'},
    'pixel.background': {pt: 'o raio não atinge nada: o pixel recebe a cor de fundo', en: 'the ray hits nothing: the pixel takes the background colour'},
    'pixel.mixed': {pt: 'a média das amostras: umas atingem um objeto, outras ficam com a cor de fundo', en: 'the mean of the samples: some hit an object, the others take the background colour'},
    'pixel.hits': {pt: 'atingem um objeto', en: 'hit an object'}
  });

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
