/* player-lessons.js: the list of lessons (the select in the header), opening one, and
 * the open lesson's text, asides, pictures and this trace's caption beside the
 * diagram. Lesson: all (lessons/NN-name/lesson.json). */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, I = RS.i18n;

  Player.prototype._fillLessons = function () {
    var E = this.el, self = this;
    while (E.lessonSelect.firstChild) E.lessonSelect.removeChild(E.lessonSelect.firstChild);
    E.lessonWrap.hidden = this.lessons.length === 0;
    this.lessons.forEach(function (l, k) {
      E.lessonSelect.appendChild(h('option', {value: String(k), text: self._lessonLabel(l)}));
    });
  };
  Player.prototype._lessonLabel = function (l) {
    var title = I.pick(l.title, this.lang) || l.lesson || l.file || '?';
    var num = /^(\d+)-/.exec(String(l.lesson || ''));
    var px = l.trace && Array.isArray(l.trace.pixel) ? this.t('app.pixel') + ' ' + l.trace.pixel.join(',') :
      l.trace && l.trace.mode === 'locate' && Array.isArray(l.trace.point) ? this.t('app.locate') + ' ' + RS.format.vec(l.trace.point, 4, this.lang) : '';
    var name = I.pick(l.label || l.name, this.lang);
    return (num ? num[1] + ' · ' : '') + title + ' — ' + (name ? String(name) + (px ? ' (' + px + ')' : '') : px);
  };

  /* Object `id`'s name as the page shows it: a lesson scene's in the page's language
   * (its lesson.json "objects", carried as the index's objectNames), else the scene's own. */
  Player.prototype.objectName = function (id) {
    return RS.draw.objectName({trace: this.trace, names: this.meta.objectNames || null, lang: this.lang}, id);
  };
  /* A material's name the same way (lesson.json "materials", the index's materialNames). */
  Player.prototype.materialName = function (name) {
    var map = this.meta.materialNames;
    return map && Object.prototype.hasOwnProperty.call(map, name) ? I.pick(map[name], this.lang) : String(name);
  };


  /* The lesson's text (a string with blank lines between paragraphs, or a list of
   * paragraphs) and this trace's caption, in the chosen language. */
  Player.prototype._renderLesson = function () {
    var E = this.el, m = this.meta;
    var title = I.pick(m.title, this.lang), text = I.pick(m.text, this.lang), caption = I.pick(m.caption, this.lang);
    E.lesson.hidden = !title && !text;
    E.lessonTitle.textContent = this.t('panel.lesson') + (title ? ': ' + title : '');
    while (E.lessonText.firstChild) E.lessonText.removeChild(E.lessonText.firstChild);
    var paras = Array.isArray(text) ? text : String(text || '').split(/\n\s*\n/);
    paras.forEach(function (para) {
      para = String(para === null || para === undefined ? '' : para).trim();
      if (para) E.lessonText.appendChild(h('p', {text: para}));
    });
    /* The lesson's asides (implementation detail), collapsed under the text. */
    var asides = I.pick(m.asides, this.lang);
    asides = (Array.isArray(asides) ? asides : [asides]).map(function (a) { return String(a || '').trim(); }).filter(Boolean);
    if (asides.length) {
      E.lessonText.appendChild(h('details', {'class': 'rs-aside'}, [h('summary', {text: this.t('panel.aside')})].concat(
        asides.map(function (a) { return h('p', {text: a}); }))));
    }
    /* The lesson's pictures (the cost maps of lessons 14 and 15), each with its
     * caption. Only plain relative paths to PNG files are shown. */
    var lang = this.lang;
    (Array.isArray(m.images) ? m.images : []).forEach(function (img) {
      var src = img && typeof img.src === 'string' ? img.src : '';
      if (!/^(\.\.\/)*([A-Za-z0-9_-][A-Za-z0-9_.-]*\/)*[A-Za-z0-9_-][A-Za-z0-9_.-]*\.png$/.test(src)) return;
      var cap = I.pick(img.caption, lang);
      E.lessonText.appendChild(h('figure', {'class': 'rs-lesson-figure'},
        [h('img', {src: src, alt: cap ? String(cap) : src, loading: 'lazy'}), cap ? h('figcaption', {text: String(cap)}) : null]));
    });
    E.caption.hidden = !caption;
    while (E.caption.firstChild) E.caption.removeChild(E.caption.firstChild);
    if (caption) {
      var traceName = I.pick(m.traceName, this.lang);
      E.caption.appendChild(h('span', {'class': 'rs-caption-label', text: this.t('panel.thistrace') + (traceName ? ' · ' + traceName : '')}));
      E.caption.appendChild(h('span', {text: String(caption)}));
    }
  };

  Player.prototype._pickLesson = function (value) {
    var k = parseInt(value, 10);
    if (!this.lessons[k]) return;
    this._setHash(0, k);
    this.openLesson(k);
  };
  /* Opens lesson k of the list, at the step the address names. */
  Player.prototype.openLesson = function (k) {
    var l = this.lessons[k];
    if (!l || !l.trace) return;
    this.open(l.trace, {name: l.file || l.lesson, lessonIndex: k, title: l.title, text: l.text, asides: l.asides, lesson: l.lesson,
                        caption: l.caption, traceName: l.label || l.name, images: l.images, objectNames: l.objectNames,
                        materialNames: l.materialNames});
  };
  /* The lesson the address names (file=..., else lesson=...), or -1. */
  Player.prototype.lessonFromHash = function () {
    var want = this._parseHash();
    for (var i = 0; i < this.lessons.length; i++) if (want.file && this.lessons[i].file === want.file) return i;
    if (!want.file && want.lesson) for (var j = 0; j < this.lessons.length; j++) if (this.lessons[j].lesson === want.lesson) return j;
    return -1;
  };
})(window.RS = window.RS || {});
