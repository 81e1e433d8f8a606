/* studio.js: the page `raystep serve` opens first: the render of the served scene
 * (GET /api/render, or the cost map, GET /api/heatmap), and a pixel clicked, tapped or
 * chosen with the arrow keys and Enter traced at once (GET /api/trace) and opened in
 * the viewer below (app.js's player). Switching accelerator or method re-traces the
 * same pixel. Errors come back as JSON {"error": the command line's message}. */
(function (RS) {
  'use strict';

  var $ = function (id) { return document.getElementById(id); };
  var state = {width: 0, height: 0, sizeOf: undefined, pixel: null, cursor: null, lesson: null, seq: 0};

  /* The chosen accelerator and methods as query parameters (loadImage sets its own accel). */
  function options() {
    var p = new URLSearchParams();
    p.set('accel', $('rs-studio-accel').value);
    p.set('sphere', $('rs-studio-sphere').value);
    p.set('triangle', $('rs-studio-triangle').value);
    if (state.lesson) p.set('lesson', state.lesson);
    return p;
  }

  function showError(text) { $('rs-studio-error').textContent = text || ''; }

  /* The answer's error message (JSON), or the HTTP status when there is none. */
  function errorOf(res, text) {
    try { var e = JSON.parse(text); if (e && e.error) return e.error; } catch (x) { /* not JSON */ }
    return 'HTTP ' + res.status;
  }

  /* The picture: the render, or the cost map (the render's rows, then a legend below
   * them). The pixel grid is the render's: its size is learnt from the render. */
  function loadImage() {
    var p = options();
    var heat = $('rs-studio-heatmap').checked;
    /* Every accelerator gives the same image, byte for byte, so the render is the BVH's
     * (list over a 70,000-triangle mesh takes a minute); the cost map is the chosen one's. */
    var chosen = $('rs-studio-accel').value;
    p.set('accel', heat && chosen !== 'all' ? chosen : 'bvh');
    var url = (heat ? 'api/heatmap?' : 'api/render?') + p;
    var img = $('rs-studio-image');
    var show = function () {
      img.onload = function () {
        if (!heat) { state.width = img.naturalWidth; state.height = img.naturalHeight; state.sizeOf = state.lesson; }
        showError('');
        drawCursor();
      };
      img.onerror = function () {
        fetch(url).then(function (res) { return res.text().then(function (t) { showError(errorOf(res, t)); }); })
          .catch(function (e) { showError(String(e)); });
      };
      img.src = url;
    };
    if (!heat || state.sizeOf === state.lesson && state.width) { show(); return; }
    var probe = new Image();
    probe.onload = function () { state.width = probe.naturalWidth; state.height = probe.naturalHeight; state.sizeOf = state.lesson; show(); };
    probe.onerror = show;
    probe.src = 'api/render?' + p;
  }

  /* The pixel under a pointer event: column I from the left, row J from the top. */
  function pixelAt(ev) {
    var r = $('rs-studio-image').getBoundingClientRect();
    if (!state.width || r.width <= 0 || r.height <= 0) return null;
    var scale = r.width / state.width; /* square pixels: the cost map's legend is below the rows */
    var i = Math.floor((ev.clientX - r.left) / scale);
    var j = Math.floor((ev.clientY - r.top) / scale);
    if (i < 0 || j < 0 || i >= state.width || j >= state.height) return null;
    return [i, j];
  }

  function drawCursor() {
    var c = $('rs-studio-cursor'), at = state.cursor || state.pixel;
    if (!at || !state.width || at[0] >= state.width || at[1] >= state.height) { c.hidden = true; return; }
    var img = $('rs-studio-image');
    var sx = img.clientWidth / state.width, sy = sx;
    c.hidden = false;
    c.style.left = (at[0] * sx) + 'px';
    c.style.top = (at[1] * sy) + 'px';
    c.style.width = Math.max(4, sx) + 'px';
    c.style.height = Math.max(4, sy) + 'px';
  }

  function trace(pixel) {
    state.pixel = pixel;
    state.cursor = pixel;
    drawCursor();
    var p = options();
    p.set('pixel', pixel[0] + ',' + pixel[1]);
    var seq = ++state.seq, started = performance.now();
    $('rs-studio-status').textContent = 'pixel ' + pixel[0] + ',' + pixel[1] + ' …';
    fetch('api/trace?' + p).then(function (res) {
      return res.text().then(function (text) {
        if (seq !== state.seq) return; /* a later click won */
        if (!res.ok) { showError(errorOf(res, text)); return; }
        var tr = RS.app.parseTrace(text);
        RS.app.player.open(tr, {name: 'pixel ' + pixel[0] + ',' + pixel[1] + ' · ' + p.get('accel')});
        showError('');
        $('rs-studio-status').textContent = 'pixel ' + pixel[0] + ',' + pixel[1] + ': ' + tr.steps.length + ' steps, ' +
          Math.round(performance.now() - started) + ' ms';
        document.body.setAttribute('data-traced', pixel[0] + ',' + pixel[1]);
      });
    }).catch(function (e) { showError(String(e)); });
  }

  function onKey(ev) {
    var moves = {ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1]};
    if (!state.width) return;
    var at = state.cursor || [Math.floor(state.width / 2), Math.floor(state.height / 2)];
    if (moves[ev.key]) {
      var step = ev.shiftKey ? 10 : 1;
      state.cursor = [Math.min(state.width - 1, Math.max(0, at[0] + moves[ev.key][0] * step)),
                      Math.min(state.height - 1, Math.max(0, at[1] + moves[ev.key][1] * step))];
      $('rs-studio-status').textContent = 'pixel ' + state.cursor[0] + ',' + state.cursor[1] + ' (Enter: trace)';
      drawCursor();
      ev.preventDefault();
    } else if (ev.key === 'Enter' || ev.key === ' ') {
      trace(at);
      ev.preventDefault();
    }
  }

  function loadLessons() {
    return fetch('api/lessons').then(function (res) { return res.json(); }).then(function (data) {
      var sel = $('rs-studio-lesson');
      (data.lessons || []).forEach(function (l) {
        var o = document.createElement('option');
        o.value = l.name;
        o.textContent = l.name;
        sel.appendChild(o);
      });
      state.lesson = sel.value || null;
      sel.parentNode.hidden = (data.lessons || []).length < 2;
    });
  }

  function start() {
    var pic = $('rs-studio-picture');
    pic.addEventListener('click', function (ev) { var px = pixelAt(ev); if (px) { pic.focus(); trace(px); } });
    pic.addEventListener('mousemove', function (ev) {
      var px = pixelAt(ev);
      if (px) $('rs-studio-status').textContent = 'pixel ' + px[0] + ',' + px[1];
    });
    pic.addEventListener('keydown', onKey);
    window.addEventListener('resize', drawCursor);
    $('rs-studio-lesson').addEventListener('change', function () {
      state.lesson = this.value;
      state.pixel = state.cursor = null;
      loadImage();
    });
    ['rs-studio-accel', 'rs-studio-sphere', 'rs-studio-triangle'].forEach(function (id) {
      $(id).addEventListener('change', function () {
        if ($('rs-studio-heatmap').checked) loadImage(); /* the cost depends on them */
        if (state.pixel) trace(state.pixel);
      });
    });
    $('rs-studio-heatmap').addEventListener('change', loadImage);
    loadLessons().catch(function () { /* one scene */ }).then(loadImage);
  }

  RS.studio = {trace: trace};
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})(window.RS = window.RS || {});
