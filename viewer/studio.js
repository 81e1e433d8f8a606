/* studio.js: the page `raystep serve` opens first: the render of the served scene
 * (GET /api/render, or the cost map, GET /api/heatmap), and a pixel clicked, tapped or
 * chosen with the arrow keys and Enter traced at once (GET /api/trace) and opened in
 * the viewer below (app.js's player). Switching accelerator or method re-traces the
 * same pixel. "Compare" traces the pixel under a second set of options (B) too and opens
 * the viewer's compare view (compare-view.js) on the two traces; a new pixel, or a new
 * choice on either side, traces both again. Errors come back as JSON {"error": the
 * command line's message}. The
 * scene's text is edited in the page (PUT /api/scene, an error shown at its line) or on
 * disk (the page looks once a second): either way the picture and the pixel follow. */
(function (RS) {
  'use strict';

  var $ = function (id) { return document.getElementById(id); };
  var state = {width: 0, height: 0, sizeOf: undefined, pixel: null, cursor: null, lesson: null, seq: 0,
               version: 0, sceneText: null, dirty: false, comparing: false};
  /* The options a trace takes, as A's controls (rs-studio-accel, ...) and B's
   * (rs-studio-b-accel, ...) name them. */
  var CHOICES = ['accel', 'sphere', 'triangle'];

  /* The chosen accelerator and methods as query parameters (loadImage sets its own accel);
   * side 'b': the compare view's second set. */
  function options(side) {
    var p = new URLSearchParams(), pre = side === 'b' ? 'rs-studio-b-' : 'rs-studio-';
    CHOICES.forEach(function (name) { p.set(name, $(pre + name).value); });
    /* The image's size and samples are both sides': one pixel grid, one pixel. */
    var size = $('rs-studio-size').value.trim(), spp = $('rs-studio-spp').value;
    if (size) p.set('size', size);
    if (spp) p.set('spp', spp);
    if (state.lesson) p.set('lesson', state.lesson);
    return p;
  }

  /* What the pixel grid depends on: the scene (a lesson's) and the size asked for. */
  function gridKey() { return (state.lesson || '') + '|' + $('rs-studio-size').value.trim(); }

  /* A new address for the picture once the scene changed (the server ignores "_"). */
  function pictureOptions() {
    var p = options();
    if (state.version) p.set('_', String(state.version));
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
    var p = pictureOptions();
    var heat = $('rs-studio-heatmap').checked;
    /* Every accelerator gives the same image, byte for byte, so the render is the BVH's
     * (list over a 70,000-triangle mesh takes a minute); the cost map is the chosen one's. */
    var chosen = $('rs-studio-accel').value;
    p.set('accel', heat && chosen !== 'all' ? chosen : 'bvh');
    var url = (heat ? 'api/heatmap?' : 'api/render?') + p;
    var img = $('rs-studio-image');
    var show = function () {
      img.onload = function () {
        if (!heat) { state.width = img.naturalWidth; state.height = img.naturalHeight; state.sizeOf = gridKey(); }
        showError('');
        drawCursor();
      };
      img.onerror = function () {
        fetch(url).then(function (res) { return res.text().then(function (t) { showError(errorOf(res, t)); }); })
          .catch(function (e) { showError(String(e)); });
      };
      img.src = url;
    };
    if (!heat || state.sizeOf === gridKey() && state.width) { show(); return; }
    var probe = new Image();
    probe.onload = function () { state.width = probe.naturalWidth; state.height = probe.naturalHeight; state.sizeOf = gridKey(); show(); };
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

  /* A trace's text (GET /api/trace): rejects with the command line's message. */
  function fetchTrace(p) {
    return fetch('api/trace?' + p).then(function (res) {
      return res.text().then(function (text) {
        if (!res.ok) throw new Error(errorOf(res, text));
        return text;
      });
    });
  }

  /* A side's name in the compare view: its accelerator and methods. */
  function sideName(p) { return CHOICES.map(function (name) { return p.get(name); }).join(' · '); }

  /* The pixel traced with A's options, and while comparing with B's too (both asked at
   * once); then the player opens A's trace at its first step, or the compare view both. */
  function trace(pixel) {
    state.pixel = pixel;
    state.cursor = pixel;
    drawCursor();
    var at = pixel[0] + ',' + pixel[1];
    var queries = (state.comparing ? ['a', 'b'] : ['a']).map(function (side) {
      var p = options(side);
      p.set('pixel', at);
      return p;
    });
    var seq = ++state.seq, started = performance.now();
    $('rs-studio-status').textContent = 'pixel ' + at + ' …';
    Promise.all(queries.map(fetchTrace)).then(function (texts) {
      if (seq !== state.seq) return; /* a later click won */
      var docs = texts.map(function (text) { return RS.app.parseTrace(text); });
      var player = RS.app.player;
      /* "Open at the step of the kind shown": the kind of the step the player shows now. */
      var kind = $('rs-studio-at').value === 'kind' && player.trace && !player.cmp && player.step() ? player.step().kind : null;
      var ms = function () { return Math.round(performance.now() - started) + ' ms'; };
      RS.studio.last = {pixel: pixel.slice(), queries: queries.map(String), texts: texts};
      if (docs.length === 1) {
        player.open(docs[0], {name: 'pixel ' + at + ' · ' + queries[0].get('accel')});
        /* The first step, or the first of that kind (none: the first step); the player
         * would keep the address's step number, which means nothing in another trace. */
        var first = kind === null ? 0 : Math.max(0, docs[0].steps.findIndex(function (st) { return st.kind === kind; }));
        if (player.index !== first) player.go(first);
        $('rs-studio-status').textContent = 'pixel ' + at + ': ' + docs[0].steps.length + ' steps, ' + ms();
      } else {
        /* A first, so that closing the compare view leaves its trace in the player. Its
         * open closes a compare view already shown: that is no "compare off". */
        state.reopening = true;
        try { player.open(docs[0], {name: 'pixel ' + at + ' · A'}); } finally { state.reopening = false; }
        /* An `--accel all` trace on side A: its first run (list) against B. */
        var runA = Array.isArray(docs[0].runs) && docs[0].runs.length ? docs[0].runs[0].accel : null;
        player.openCompare({doc: docs[0], run: runA, name: 'pixel ' + at + ' · ' + (runA ? sideName(queries[0]).replace(/^all/, runA) : sideName(queries[0]))},
                           {doc: docs[1], run: null, name: sideName(queries[1])});
        $('rs-studio-status').textContent = 'pixel ' + at + ': A ' + docs[0].steps.length + ' steps, B ' +
          docs[1].steps.length + ' steps, ' + ms();
      }
      showError('');
      document.body.setAttribute('data-traced', at);
    }).catch(function (e) {
      if (seq === state.seq) showError(e && e.message ? e.message : String(e));
    });
  }

  /* ---- compare: A (the controls above) against B ---- */

  /* B's controls offer A's choices (an `--accel all` trace is no one side). */
  function fillB() {
    CHOICES.forEach(function (name) {
      var a = $('rs-studio-' + name), b = $('rs-studio-b-' + name);
      Array.prototype.forEach.call(a.options, function (o) {
        if (o.value !== 'all') b.appendChild(new Option(o.textContent, o.value));
      });
    });
  }

  /* B's default, one question answered two ways: list against the chosen accelerator;
   * with list chosen, the other sphere method when the scene holds a sphere, else the
   * other triangle method when it holds triangles, else the BVH. */
  function defaultB() {
    CHOICES.forEach(function (name) { $('rs-studio-b-' + name).value = $('rs-studio-' + name).value; });
    var accel = $('rs-studio-accel').value;
    if (accel === 'all') { $('rs-studio-b-accel').value = 'bvh'; return; }
    if (accel !== 'list') { $('rs-studio-b-accel').value = 'list'; return; }
    var types = {};
    try {
      (JSON.parse(state.sceneText).objects || []).forEach(function (o) { if (o && typeof o.type === 'string') types[o.type] = true; });
    } catch (e) { /* not read yet: the BVH */ }
    var other = function (id) {
      var sel = $(id), opts = Array.prototype.map.call(sel.options, function (o) { return o.value; });
      sel.value = opts[(opts.indexOf(sel.value) + 1) % opts.length];
    };
    if (types.sphere) other('rs-studio-b-sphere');
    else if (types.triangle || types.mesh) other('rs-studio-b-triangle');
    else $('rs-studio-b-accel').value = 'bvh';
  }

  function showComparing(on) {
    state.comparing = on;
    $('rs-studio-compare').setAttribute('aria-pressed', on ? 'true' : 'false');
    $('rs-studio-compare-b').hidden = !on;
  }

  function toggleCompare() {
    if (state.comparing) {
      showComparing(false);
      if (RS.app.player.cmp) RS.app.player.closeCompare(); /* A's trace stays */
      return;
    }
    defaultB();
    showComparing(true);
    if (state.pixel) trace(state.pixel);
  }

  /* The compare view closed from inside (its button, Escape): compare is off here too. */
  function watchClose() {
    var player = RS.app.player, close = player.closeCompare;
    player.closeCompare = function () {
      close.apply(this, arguments);
      if (!state.reopening) showComparing(false);
    };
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
    } else if (ev.key === 'Enter' || ev.key === ' ') {
      trace(at);
    } else {
      return;
    }
    /* The picture's keys move its cursor: not also a step of the player (player-keys.js
     * listens on the document). */
    ev.preventDefault();
    ev.stopPropagation();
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
      state.lessons = data.lessons || [];
      sel.parentNode.hidden = (data.lessons || []).length < 2;
    });
  }

  function start() {
    var pic = $('rs-studio-picture');
    pic.addEventListener('click', function (ev) { var px = pixelAt(ev); if (px) { pic.focus(); trace(px); } });
    pic.addEventListener('mousemove', function (ev) {
      var px = pixelAt(ev);
      if (px) hoverAt(px);
    });
    pic.addEventListener('keydown', onKey);
    window.addEventListener('resize', drawCursor);
    $('rs-studio-lesson').addEventListener('change', function () {
      state.lesson = this.value;
      state.pixel = state.cursor = null;
      state.sceneText = null;
      state.dirty = false;
      loadImage();
      pollScene();
      loadLesson();
    });
    $('rs-studio-scene').addEventListener('input', function () { state.dirty = true; $('rs-studio-scene-status').textContent = ''; });
    $('rs-studio-scene-save').addEventListener('click', saveScene);
    /* The file edited in the user's own editor: the server reloads it; the page looks
     * once a second (not while hidden). */
    setInterval(function () { if (!document.hidden) pollScene(); }, 1000);
    fillB();
    watchClose();
    $('rs-studio-compare').addEventListener('click', toggleCompare);
    CHOICES.forEach(function (name) {
      $('rs-studio-b-' + name).addEventListener('change', function () { if (state.pixel && state.comparing) trace(state.pixel); });
    });
    ['rs-studio-accel', 'rs-studio-sphere', 'rs-studio-triangle'].forEach(function (id) {
      $(id).addEventListener('change', function () { /* accel, sphere, triangle */
        if ($('rs-studio-heatmap').checked) { loadImage(); loadCostliest(); } /* the cost depends on them */
        if (state.pixel) trace(state.pixel);
      });
    });
    $('rs-studio-heatmap').addEventListener('change', function () { loadImage(); loadCostliest(); });
    /* Another size is another pixel grid: the pixel is forgotten. More samples, the same
     * grid: the pixel traced again. */
    $('rs-studio-size').addEventListener('change', function () {
      state.pixel = state.cursor = null;
      drawCursor();
      loadImage();
      loadCostliest();
    });
    $('rs-studio-spp').addEventListener('change', function () {
      loadImage();
      if ($('rs-studio-heatmap').checked) loadCostliest();
      if (state.pixel) trace(state.pixel);
    });
    loadLessons().catch(function () { /* one scene */ }).then(function () { loadImage(); pollScene(); loadLesson(); });
  }

  /* ---- what a pixel hits (hover), the costliest pixels, the lesson ---- */

  /* Hovering: I,J and what the pixel's ray hits (GET /api/hit, one ray), asked once the
   * pointer rests for a moment, the last answer only. */
  var hover = {timer: 0, seq: 0};
  function hoverAt(px) {
    clearTimeout(hover.timer);
    $('rs-studio-hover').textContent = 'pixel ' + px[0] + ',' + px[1];
    hover.timer = setTimeout(function () {
      var p = pictureOptions();
      p.set('accel', 'bvh'); /* every accelerator finds the same hit */
      p.set('pixel', px[0] + ',' + px[1]);
      var seq = ++hover.seq;
      fetch('api/hit?' + p).then(function (res) { return res.json(); }).then(function (h) {
        if (seq !== hover.seq || h.error) return;
        $('rs-studio-hover').textContent = 'pixel ' + px[0] + ',' + px[1] + ': ' + (h.object < 0 ? 'fundo / background'
          : h.type + (h.name ? ' "' + h.name + '"' : '') + ' (objects[' + h.object + '], t = ' + Number(h.t).toFixed(3) + ')');
      }).catch(function () { /* the next move asks again */ });
    }, 80);
  }

  /* With the cost map shown: its costliest pixels, each a button that traces it. */
  function loadCostliest() {
    var list = $('rs-studio-costliest');
    list.textContent = '';
    list.hidden = !$('rs-studio-heatmap').checked;
    if (list.hidden) return;
    var p = pictureOptions();
    var chosen = $('rs-studio-accel').value;
    p.set('accel', chosen === 'all' ? 'bvh' : chosen);
    fetch('api/costliest?' + p).then(function (res) { return res.json(); }).then(function (c) {
      if (!c.pixels) return;
      list.textContent = 'mais caros / costliest (' + c.accel + '): ';
      c.pixels.forEach(function (e) {
        var b = document.createElement('button');
        b.type = 'button';
        b.textContent = e.pixel[0] + ',' + e.pixel[1] + ' (' + e.cost + ')';
        b.setAttribute('data-pixel', e.pixel[0] + ',' + e.pixel[1]);
        b.addEventListener('click', function () { trace(e.pixel); });
        list.appendChild(b);
      });
    }).catch(function () { /* the cost map shows its own error */ });
  }

  /* A lesson's title, text and traced pixels (GET /api/lesson: its lesson.json); a
   * pixel's button traces it with the lesson's accelerator. */
  function loadLesson() {
    var box = $('rs-studio-lesson-info');
    box.textContent = '';
    box.hidden = true;
    var known = (state.lessons || []).filter(function (l) { return l.name === state.lesson || !state.lesson; })[0];
    if (!known || !known.has_lesson) return Promise.resolve();
    var p = new URLSearchParams();
    if (state.lesson) p.set('lesson', state.lesson);
    var lesson = state.lesson;
    return fetch('api/lesson?' + p).then(function (res) { return res.ok ? res.json() : null; }).then(function (l) {
      if (!l || lesson !== state.lesson) return;
      var lang = document.documentElement.lang === 'en' ? 'en' : 'pt';
      var pick = function (v) { return v && typeof v === 'object' && !Array.isArray(v) ? (v[lang] || v.pt || v.en) : v; };
      var h = document.createElement('h2');
      h.textContent = pick(l.title) || state.lesson;
      box.appendChild(h);
      [].concat(pick(l.text) || []).forEach(function (para) {
        var el = document.createElement('p');
        el.textContent = para;
        box.appendChild(el);
      });
      var traced = document.createElement('div');
      traced.className = 'rs-studio-lesson-pixels';
      (l.traces || []).forEach(function (tr) {
        if (!Array.isArray(tr.pixel)) return;
        var b = document.createElement('button');
        b.type = 'button';
        b.textContent = (pick(tr.name) || '') + ' ' + tr.pixel[0] + ',' + tr.pixel[1];
        b.title = pick(tr.caption) || '';
        b.setAttribute('data-pixel', tr.pixel[0] + ',' + tr.pixel[1]);
        b.addEventListener('click', function () {
          var args = tr.args || [], k = args.indexOf('--accel');
          if (k >= 0 && args[k + 1]) $('rs-studio-accel').value = args[k + 1];
          trace(tr.pixel);
        });
        traced.appendChild(b);
      });
      box.appendChild(traced);
      box.hidden = false;
    }).catch(function () { /* a scene without a lesson */ });
  }

  /* ---- the scene editor ---- */

  /* The line (1-based) of the value at a JSON path such as objects[2].radius or
   * materials.red.diffuse in text, or 0: the text is walked as JSON, keeping where each
   * value starts. Used for the errors that name a path rather than a line. */
  function lineOfPath(text, path) {
    var want = [];
    path.replace(/([^.[\]]+)|\[(\d+)\]/g, function (m, key, index) { want.push(index !== undefined ? Number(index) : key); });
    var at = 0, found = 0;
    var lineAt = function (pos) { return text.slice(0, pos).split('\n').length; };
    var space = function () { while (at < text.length && /\s/.test(text[at])) at++; };
    var string = function () { var start = ++at; while (at < text.length && text[at] !== '"') at += text[at] === '\\' ? 2 : 1; at++; return JSON.parse('"' + text.slice(start, at - 1) + '"'); };
    /* depth: how many steps of want the walk has matched so far. */
    var value = function (depth) {
      space();
      if (depth === want.length && !found) found = lineAt(at);
      var c = text[at];
      if (c === '{') {
        at++; space();
        while (at < text.length && text[at] !== '}') {
          space(); var key = string(); space(); at++; /* : */
          value(depth === want.length || want[depth] !== key ? Infinity : depth + 1);
          space(); if (text[at] === ',') at++; space();
        }
        at++;
      } else if (c === '[') {
        at++; space();
        for (var k = 0; at < text.length && text[at] !== ']'; k++) {
          value(depth === want.length || want[depth] !== k ? Infinity : depth + 1);
          space(); if (text[at] === ',') at++; space();
        }
        at++;
      } else if (c === '"') {
        string();
      } else {
        while (at < text.length && !/[\s,\]}]/.test(text[at])) at++;
      }
    };
    try { value(0); } catch (e) { return 0; }
    return found;
  }

  /* Shows an error of the scene: the message (with its FILE:LINE:COL or JSON path) and
   * the line it points at, highlighted, with the lines around it. */
  function showSceneError(e) {
    var text = $('rs-studio-scene').value;
    var line = e.line || (e.path ? lineOfPath(text, e.path) : 0);
    $('rs-studio-scene-error').textContent = e.error || '';
    var ex = $('rs-studio-scene-excerpt');
    ex.textContent = '';
    ex.hidden = !line;
    if (!line) return;
    var lines = text.split('\n');
    for (var n = Math.max(1, line - 2); n <= Math.min(lines.length, line + 2); n++) {
      var row = document.createElement(n === line ? 'mark' : 'span');
      row.textContent = (n + '').padStart(4) + '  ' + lines[n - 1] + '\n';
      if (n === line) row.setAttribute('data-line', String(line));
      ex.appendChild(row);
    }
    /* And in the text area itself: the line selected. */
    var start = lines.slice(0, line - 1).join('\n').length + (line > 1 ? 1 : 0);
    $('rs-studio-scene').setSelectionRange(start, start + lines[line - 1].length);
  }

  function clearSceneError() {
    $('rs-studio-scene-error').textContent = '';
    $('rs-studio-scene-excerpt').textContent = '';
    $('rs-studio-scene-excerpt').hidden = true;
  }

  /* The scene changed (saved here, or on disk): a new picture, the pixel traced again. */
  function sceneChanged(text) {
    state.sceneText = text;
    state.version++;
    document.body.setAttribute('data-scene-version', String(state.version));
    loadImage();
    loadCostliest();
    if (state.pixel) trace(state.pixel);
  }

  function saveScene() {
    var text = $('rs-studio-scene').value;
    var p = new URLSearchParams();
    if (state.lesson) p.set('lesson', state.lesson);
    $('rs-studio-scene-status').textContent = '…';
    return fetch('api/scene?' + p, {method: 'PUT', body: text}).then(function (res) {
      return res.text().then(function (body) {
        if (!res.ok) {
          var e;
          try { e = JSON.parse(body); } catch (x) { e = {error: 'HTTP ' + res.status}; }
          showSceneError(e);
          $('rs-studio-scene-status').textContent = '';
          return;
        }
        clearSceneError();
        state.dirty = false;
        $('rs-studio-scene-status').textContent = 'salvo / saved';
        sceneChanged(text);
      });
    }).catch(function (e) { showSceneError({error: String(e)}); });
  }

  /* The scene's text from the server: into the editor unless it holds unsaved edits;
   * when it differs from what the page knew (edited on disk), the scene changed. */
  function pollScene() {
    var p = new URLSearchParams();
    if (state.lesson) p.set('lesson', state.lesson);
    var lesson = state.lesson;
    return fetch('api/scene?' + p).then(function (res) { return res.ok ? res.text() : null; }).then(function (text) {
      if (text === null || lesson !== state.lesson || text === state.sceneText) return;
      var first = state.sceneText === null;
      if (!state.dirty) { $('rs-studio-scene').value = text; clearSceneError(); }
      if (first) state.sceneText = text;
      else sceneChanged(text);
    }).catch(function () { /* the server stopped: try again later */ });
  }

  RS.studio = {trace: trace, lineOfPath: lineOfPath};
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})(window.RS = window.RS || {});
