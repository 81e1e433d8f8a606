/* player-touch.js: fingers on the diagram (issue 13): a swipe to the left goes to the
 * next step and one to the right to the step before, as one turns a page; two fingers
 * pinch to zoom and move together to pan, the point between them staying under them;
 * a tap on a part of the step (data-sub) selects it, as a click does. One finger never
 * pans, so that a swipe is always a step; a vertical drag scrolls the page (the
 * diagram's touch-action is pan-y, style.css). The mouse keeps player-diagram.js's
 * drag and wheel. Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player;

  var SWIPE_PX = 48;     /* a shorter horizontal move is a tap or a wobble, not a swipe */
  var SWIPE_RATIO = 2;   /* and it must be at least twice as wide as it is tall */
  var TAP_PX = 10;

  Player.prototype._setupTouch = function () {
    var self = this, wrap = this.el.svgWrap, svg = this.el.svg;
    var fingers = {};      /* pointerId → {x0, y0, x, y} in client px */
    var gesture = null;    /* from the first finger down to the last one up */
    var tapPart = null;

    function count() { return Object.keys(fingers).length; }
    function two() {
      var ids = Object.keys(fingers);
      return [fingers[ids[0]], fingers[ids[1]]];
    }
    function local(x, y) {
      var r = svg.getBoundingClientRect();
      return [x - r.left, y - r.top];
    }
    function startPinch() {
      var f = two(), v = self.view;
      if (!v) return;
      var m = local((f[0].x + f[1].x) / 2, (f[0].y + f[1].y) / 2);
      gesture.pinch = {d0: Math.max(1, Math.hypot(f[0].x - f[1].x, f[0].y - f[1].y)), z0: self.zoom, pan0: self.pan.slice(),
        view: v, p0: v.inv(m)};
    }
    /* The view at the pinch's start, zoomed by the fingers' spread and moved so that
     * the plane point first between them is between them again (geometry.js View:
     * screen = c + (p − ca)·k0·zoom, c = base + pan). */
    function movePinch() {
      var P = gesture.pinch;
      if (!P) return;
      var f = two();
      var d = Math.max(1, Math.hypot(f[0].x - f[1].x, f[0].y - f[1].y));
      var m = local((f[0].x + f[1].x) / 2, (f[0].y + f[1].y) / 2);
      var z = Math.max(0.1, Math.min(200, P.z0 * d / P.d0)), k = P.view.k0 * z;
      var cx = m[0] - (P.p0[0] - P.view.ca) * k, cy = m[1] - (P.p0[1] - P.view.cb) * k;
      self.zoom = z;
      self.pan = [P.pan0[0] + cx - P.view.cx, P.pan0[1] + cy - P.view.cy];
      self._queueDiagram();
    }

    /* Listened to on the wrap in the capture phase, so that a finger never reaches the
     * mouse's drag (player-diagram.js) on the SVG inside. */
    function touchOnly(fn) {
      return function (ev) {
        if (ev.pointerType !== 'touch') return;
        ev.stopPropagation();
        fn(ev);
      };
    }
    wrap.addEventListener('pointerdown', touchOnly(function (ev) {
      if (!self.trace) return;
      fingers[ev.pointerId] = {x0: ev.clientX, y0: ev.clientY, x: ev.clientX, y: ev.clientY};
      if (!gesture) {
        gesture = {pinch: null, hadTwo: false};
        tapPart = ev.target && ev.target.closest ? ev.target.closest('[data-sub]') : null;
      }
      /* Once two fingers are down, no finger of this gesture is a swipe or a tap. */
      if (count() >= 2) gesture.hadTwo = true;
      if (count() === 2) startPinch();
    }), true);
    wrap.addEventListener('pointermove', touchOnly(function (ev) {
      var f = fingers[ev.pointerId];
      if (!f) return;
      f.x = ev.clientX; f.y = ev.clientY;
      if (count() === 2) movePinch();
    }), true);
    function lift(ev, cancelled) {
      var f = fingers[ev.pointerId];
      if (!f) return;
      delete fingers[ev.pointerId];
      var g = gesture;
      if (count() === 0) gesture = null;
      else if (count() === 2) startPinch();   /* a third finger lifted: the pinch goes on from here */
      else if (g) g.pinch = null;            /* the finger left after a pinch does nothing more */
      /* A swipe or a tap is one finger, alone from its start to its end. */
      if (cancelled || !g || g.hadTwo || count() !== 0) return;
      var dx = ev.clientX - f.x0, dy = ev.clientY - f.y0;
      if (Math.abs(dx) >= SWIPE_PX && Math.abs(dx) >= SWIPE_RATIO * Math.abs(dy)) {
        self.go(self.index + (dx < 0 ? 1 : -1));
      } else if (tapPart && Math.hypot(dx, dy) <= TAP_PX) {
        var k = parseInt(tapPart.getAttribute('data-sub'), 10);
        if (isFinite(k)) self.setSub(k === self.sub ? null : k);
      }
    }
    wrap.addEventListener('pointerup', touchOnly(function (ev) { lift(ev, false); }), true);
    wrap.addEventListener('pointercancel', touchOnly(function (ev) { lift(ev, true); }), true);
  };
})(window.RS = window.RS || {});
