/* player-export.js: the current step as a figure for slides, SVG (styles inlined) or PNG,
 * through RS.figure.build (figure.js), the code and the file names of the figure command
 * (viewer/figures.js): LESSON.TRACE.step-NNN.kind, cropped to the step's subject, white,
 * no hints, no ids, 16:9, in the viewer's language and theme. Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h;

  var STYLE_PROPS = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-linecap',
                     'stroke-linejoin', 'opacity', 'font-family', 'font-size', 'font-weight', 'font-style', 'paint-order', 'visibility', 'display'];

  /* The figure's options, those of `node viewer/figures.js` by default; `over` changes some
   * (the tests ask for {crop: false, hints: true, ids: true, size: [w, h]}). */
  Player.prototype.figureOptions = function (over) {
    return Object.assign({file: String(this.meta.name || this.meta.lesson || 'trace'), lang: this.lang, mode: this.mode,
                          aspect: '16:9', crop: true, hints: false, ids: false, background: this.theme === 'dark' ? 'theme' : 'white',
                          formula: false, pngWidth: RS.figure.PNG_WIDTH, names: this.meta.objectNames || null}, over || {});
  };

  /* The figure of the current step as a standalone SVG document. It is drawn in a hidden
   * copy of the page's frame (its theme), so the label pass can measure it and every mark
   * takes its computed style inline. */
  Player.prototype.exportSvgString = function (over) {
    var o = this.figureOptions(over);
    var sz = o.size || RS.figure.size(o.aspect);
    var host = h('div', {'class': 'rs-app', 'data-theme': this.theme, 'aria-hidden': 'true',
      style: 'position:absolute;left:-100000px;top:0;overflow:hidden;width:' + sz[0] + 'px;height:' + sz[1] + 'px;' +
             (o.background === 'white' || o.background === 'transparent' && this.theme !== 'dark' ? '--diagram-bg:#ffffff;' : '')});
    document.body.appendChild(host);
    try {
      /* Measured in drawing units: the SVG at its viewBox's size while the labels are placed. */
      o.mount = function (svg) {
        var w = svg.getAttribute('width'), hh = svg.getAttribute('height');
        svg.setAttribute('width', String(sz[0]));
        svg.setAttribute('height', String(sz[1]));
        host.appendChild(svg);
        return function () { svg.setAttribute('width', w); svg.setAttribute('height', hh); };
      };
      var fig = RS.figure.build(this.trace, this.ix, this.index, o);
      var svg = fig.svg;
      if (svg.parentNode !== host) host.appendChild(svg);
      var all = svg.querySelectorAll('*');
      for (var i = 0; i < all.length; i++) {
        var cs = window.getComputedStyle(all[i]), style = '';
        for (var k = 0; k < STYLE_PROPS.length; k++) {
          var v = cs.getPropertyValue(STYLE_PROPS[k]);
          if (v) style += STYLE_PROPS[k] + ':' + v + ';';
        }
        if (all[i].tagName !== 'title') all[i].setAttribute('style', style);
      }
      svg.setAttribute('font-family', window.getComputedStyle(host).getPropertyValue('font-family'));
      this._lastFigure = {name: fig.name, width: +svg.getAttribute('width'), height: +svg.getAttribute('height')};
      return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(svg);
    } finally {
      host.remove();
    }
  };
  Player.prototype._figureName = function () {
    return RS.figure.name(this.figureOptions().file, this.index, this.step(), this.ix.steps.length);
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
  /* PNG through a canvas at the figure's size (1920×1080); calls done(blob) when given. */
  Player.prototype.downloadPng = function (done) {
    if (!this.trace) return;
    var self = this, svg = this.exportSvgString(), f = this._lastFigure;
    var img = new Image();
    img.onload = function () {
      var c = document.createElement('canvas');
      c.width = f.width; c.height = f.height;
      c.getContext('2d').drawImage(img, 0, 0, f.width, f.height);
      c.toBlob(function (blob) {
        if (!blob) return;
        if (typeof done === 'function') done(blob);
        else self._download(blob, f.name + '.png');
      }, 'image/png');
    };
    img.onerror = function () { self.showError(self.t('app.error') + ' PNG'); };
    img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(svg);
  };

})(window.RS = window.RS || {});
