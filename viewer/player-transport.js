/* player-transport.js: moving through the steps (go, play, pause, speed) and the
 * transport bar at the bottom: buttons, counter, the timeline and its ticks.
 * Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, S = RS.svg, family = RS.player.family, icon = RS.player.icon;

  Player.prototype.go = function (n, opt) {
    if (!this.ix || this.ix.n === 0) { this._render(); return; }
    var k = Math.max(0, Math.min(this.ix.n - 1, Math.floor(Number(n) || 0)));
    /* A step of a page in parts that has not arrived yet: the last one here for now,
     * that one as soon as it arrives (player.js _indexRest). */
    this._waitFor = null;
    if (k >= this.ix.loaded) { this._waitFor = k; k = Math.max(0, this.ix.loaded - 1); }
    this.ix.ensure(k);   /* a big trace's step not yet indexed (player.js _indexRest) */
    var changed = k !== this.index;
    this.index = k;
    if (changed) this.sub = null;
    this._setHash(k);
    if (changed || (opt && opt.replace)) this._render();
    if (this.playing && k >= this.ix.n - 1 && !(opt && opt.fromPlay)) this.stop();
  };
  Player.prototype.step = function () { return this.ix ? this.ix.steps[this.index] : null; };

  Player.prototype.togglePlay = function () { if (this.playing) this.stop(); else this.playFrom(); };
  Player.prototype.playFrom = function () {
    if (!this.ix || this.ix.n < 2) return;
    if (this.index >= this.ix.n - 1) this.go(0);
    this.playing = true;
    this._playIcon('pause');
    this.el.play.classList.add('rs-playing');
    this._schedule();
  };
  Player.prototype._playIcon = function (name) {
    var b = this.el.play;
    while (b.firstChild) b.removeChild(b.firstChild);
    b.appendChild(icon(name));
  };
  Player.prototype._schedule = function () {
    var self = this;
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(function () {
      if (!self.playing) return;
      if (self.index >= self.ix.n - 1) { self.stop(); return; }
      self.go(self.index + 1, {fromPlay: true});
      if (self.index >= self.ix.n - 1) self.stop();
      else self._schedule();
    }, 1000 / this.speed);
  };
  Player.prototype.stop = function () {
    this.playing = false;
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    if (this.el && this.el.play) { this._playIcon('play'); this.el.play.classList.remove('rs-playing'); }
  };

  Player.prototype._renderTransport = function () {
    var E = this.el, n = this.ix.n;
    E.slider.value = String(this.index);
    /* Counted from 1, like everything students count; #N in the tree and the
     * diagram's tag are the trace's 0-based ids. */
    E.counter.textContent = (n ? this.index + 1 : 0) + ' / ' + n;
    E.first.disabled = E.prev.disabled = this.index <= 0;
    E.last.disabled = E.next.disabled = this.index >= n - 1;
    this._labelDiagram();
  };

  /* The tick marks of the timeline: one path per family, one tick per pixel column. */
  Player.prototype._buildTimeline = function () {
    var E = this.el;
    while (E.ticks.firstChild) E.ticks.removeChild(E.ticks.firstChild);
    if (!this.ix || !this.ix.complete) return;   /* drawn once the whole trace is indexed */
    var w = Math.max(100, Math.round(E.timeline.clientWidth || 600)), ht = 14, n = this.ix.n;
    E.ticks.setAttribute('viewBox', '0 0 ' + w + ' ' + ht);
    var thumb = 8;  /* the slider's track is inset by half a thumb at each end */
    var cols = Math.max(1, Math.round(w * 2)), fams = {}, kindFam = {};
    for (var i = 0; i < n; i++) {
      var s = this.ix.steps[i];
      var kind = s && s.kind;
      var fam = kindFam[kind] || (kindFam[kind] = family(kind));
      var x = n > 1 ? thumb + (w - 2 * thumb) * i / (n - 1) : w / 2;
      var col = Math.min(cols - 1, Math.round(x * 2));
      var arr = fams[fam] || (fams[fam] = new Uint8Array(cols));
      var d = Math.min(3, this.ix.depth[i]) + 1;
      if (!arr[col] || d < arr[col]) arr[col] = d;   /* the shallowest step in that column */
    }
    for (var f in fams) {
      var a = fams[f], parts = [];
      for (var c = 0; c < cols; c++) if (a[c]) parts.push('M' + (c / 2) + ' ' + Math.min(8, (a[c] - 1) * 3) + 'V' + ht);
      E.ticks.appendChild(S.path(parts.join(''), 'rs-tick-k rs-k-' + f));
    }
  };
})(window.RS = window.RS || {});
