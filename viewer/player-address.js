/* player-address.js: the address keeps the place, #step=N (and &lesson=NAME&file=FILE
 * when a lesson of a list of several is open; &compare=B&row=K while the compare view
 * is open, compare-view.js), so a link or a reload opens the same step or compared row;
 * going back in the history follows it (opening and closing the compare view are
 * entries of the history, the steps and rows replace the current one). Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player;

  Player.prototype._parseHash = function () {
    var s = String(window.location.hash || '').replace(/^#/, '');
    var out = {};
    s.split('&').forEach(function (kv) {
      var i = kv.indexOf('=');
      if (i > 0) {
        try { out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1)); } catch (e) { /* ignore */ }
      }
    });
    return out;
  };
  Player.prototype._hashStep = function () {
    var v = this._parseHash().step;
    if (v === undefined || !/^\d+$/.test(v)) return null;
    return parseInt(v, 10);
  };
  Player.prototype.hashLesson = function () { return this._parseHash().lesson || null; };
  /* push: a new entry in the history rather than the current one replaced. */
  Player.prototype._setHash = function (step, lessonIndex, push) {
    var l = typeof lessonIndex === 'number' ? this.lessons[lessonIndex] : (typeof this.meta.lessonIndex === 'number' ? this.lessons[this.meta.lessonIndex] : null);
    var hash = '#step=' + step + (l && l.lesson && this.lessons.length > 1 ? '&lesson=' + encodeURIComponent(l.lesson) + (l.file ? '&file=' + encodeURIComponent(l.file) : '') : '') +
      (this._hashMore ? this._hashMore() : '') +   /* &mode=quiz (quiz.js) */
      (this._compareHash ? this._compareHash() : '');   /* &compare=B&row=K (compare-view.js) */
    if (window.location.hash === hash) return;
    this._hashSelf = hash;
    try {
      if (push) window.history.pushState(null, '', hash);
      else window.history.replaceState(null, '', hash);
    } catch (e) { window.location.hash = hash; }
  };

  Player.prototype._bindAddress = function () {
    var self = this;
    window.addEventListener('hashchange', function () {
      if (window.location.hash === self._hashSelf) return;
      /* The next change (forward again, say) may bring back the hash written last. */
      self._hashSelf = null;
      if (self._compareFromHash && self._compareFromHash()) return;
      var k = self.lessonFromHash();
      if (k >= 0 && k !== self.meta.lessonIndex) { self.openLesson(k); return; }
      var n = self._hashStep();
      if (n !== null && n !== self.index) self.go(n);
    });
  };
})(window.RS = window.RS || {});
