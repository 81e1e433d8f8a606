/* player-keys.js: the keys: ← → one step, Home End the first and last, Space play or
 * pause, ↓ ↑ the parts of a step, I the insets. Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player;

  Player.prototype._bindKeys = function () {
    var self = this;
    document.addEventListener('keydown', function (ev) {
      if (!self.trace || ev.ctrlKey || ev.metaKey || ev.altKey) return;
      var tag = ev.target && ev.target.tagName;
      if (tag === 'SELECT' || tag === 'TEXTAREA' || (tag === 'INPUT' && ev.target.type !== 'range')) return;
      var handled = true;
      switch (ev.key) {
        case 'ArrowRight': self.go(self.index + 1); break;
        case 'ArrowLeft': self.go(self.index - 1); break;
        case 'Home': self.go(0); break;
        case 'End': self.go(self.ix.n - 1); break;
        case ' ': case 'Spacebar': if (!ev.repeat) self.togglePlay(); break;
        case 'ArrowDown': handled = self.subStep(1); break;
        case 'ArrowUp': handled = self.subStep(-1); break;
        case 'i': case 'I': self.toggleInset(null); break;
        default: handled = false;
      }
      if (handled) ev.preventDefault();
    });
    /* A focused button must not also "click" on Space. */
    document.addEventListener('keyup', function (ev) { if (ev.key === ' ' && self.trace) ev.preventDefault(); });
  };
})(window.RS = window.RS || {});
