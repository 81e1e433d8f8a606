/* player-keys.js: the keys: ← → one step, Home End the first and last, Space play or
 * pause, ↓ ↑ the parts of a step, I the insets. They work whatever has the focus (a
 * button, the lesson or speed list, the timeline, the diagram) except a field one
 * types in, whose keys are its own (issue 13: a student who picks a lesson and
 * presses → wants the next step, not the next lesson). Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player;

  /* <input> types that take no typed text: the keys can step there. */
  var UNTYPED = {range: 1, checkbox: 1, radio: 1, button: 1, submit: 1, reset: 1, file: 1, color: 1, image: 1};

  function isTextField(el) {
    if (!el) return false;
    if (el.isContentEditable) return true;
    var tag = el.tagName;
    return tag === 'TEXTAREA' || (tag === 'INPUT' && !UNTYPED[String(el.type).toLowerCase()]);
  }

  Player.prototype._bindKeys = function () {
    var self = this;
    document.addEventListener('keydown', function (ev) {
      if (!self.trace || ev.ctrlKey || ev.metaKey || ev.altKey) return;
      var target = ev.target;
      if (isTextField(target)) return;
      /* The compare view (compare-view.js) steps through its aligned rows instead. */
      if (self.cmp) { if (self._compareKey(ev)) ev.preventDefault(); return; }
      /* In a drop-down, ↑ ↓ still move through its options (and Alt+↓ opens it);
       * ← → Home End Space, which would also change the option, step instead. */
      var inList = target && target.tagName === 'SELECT';
      var handled = true;
      switch (ev.key) {
        case 'ArrowRight': self.go(self.index + 1); break;
        case 'ArrowLeft': self.go(self.index - 1); break;
        case 'Home': self.go(0); break;
        case 'End': self.go(self.ix.n - 1); break;
        case ' ': case 'Spacebar': if (!ev.repeat) self.togglePlay(); break;
        case 'ArrowDown': handled = !inList && self.subStep(1); break;
        case 'ArrowUp': handled = !inList && self.subStep(-1); break;
        case 'i': case 'I': self.toggleInset(null); break;
        default: handled = false;
      }
      if (handled) ev.preventDefault();
    });
    /* A focused button must not also "click" on Space. */
    document.addEventListener('keyup', function (ev) { if (ev.key === ' ' && self.trace && !isTextField(ev.target)) ev.preventDefault(); });
  };

  /* After a choice in a drop-down (a lesson, a speed) the focus goes back to the
   * diagram, so that the next key steps and does not change the choice again. */
  Player.prototype._focusDiagram = function () {
    var wrap = this.el && this.el.svgWrap;
    if (wrap && typeof wrap.focus === 'function') {
      try { wrap.focus({preventScroll: true}); } catch (e) { wrap.focus(); }
    }
  };
})(window.RS = window.RS || {});
