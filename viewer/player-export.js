/* player-export.js: the current diagram as a standalone SVG (styles inlined) or as a
 * PNG, for slides and notes. Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, S = RS.svg;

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
    title.textContent = 'raystep · ' + this._figureName();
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

})(window.RS = window.RS || {});
