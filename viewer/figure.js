/* figure.js: one step of a trace as a figure for slides, the same in Node (viewer/figures.js)
 * and in the viewer (the export buttons, player-export.js): the view the viewer makes, the
 * diagram cropped to the step's subject, no on-screen hints or ids unless asked, a white or
 * transparent background, a chosen aspect, the formula with its numbers underneath, and one
 * file name per trace and step. Styling is the caller's: Node embeds the stylesheet, the
 * page inlines computed styles. Lesson: all. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom;

  var ASPECTS = {'16:9': [16, 9], '4:3': [4, 3], '1:1': [1, 1]};
  /* Drawing units across a figure: at 1920 px wide one unit is 1920 / 1056 ≈ 1.82 px, so the
   * smallest diagram text (10 px, a grid's visiting order) is 18 px on the slide; 1056 is a
   * multiple of 16, so 16:9, 4:3 and 1:1 come out in whole units. */
  var UNITS = 1056;
  var PNG_WIDTH = 1920;

  function size(aspect) {
    var a = ASPECTS[aspect] || ASPECTS['16:9'];
    return [UNITS, Math.round(UNITS * a[1] / a[0])];
  }

  /* LESSON.TRACE.step-NNN.kind: the trace file's name (03-sphere-algebraic.centre) keeps the
   * centre, grazing and just-above traces of one lesson apart; NNN is the viewer's #index,
   * three digits or as many as the trace's last step needs (count: its number of steps),
   * so that a folder's files sort in step order. */
  function name(file, index, step, count) {
    var base = String(file || 'trace').replace(/^.*[\\/]/, '').replace(/\.json$/i, '').replace(/[^A-Za-z0-9._-]+/g, '_');
    var kind = String(step && step.kind || 'step').replace(/[^A-Za-z0-9._-]+/g, '_');
    var n = String(index), width = Math.max(3, String(Math.max(0, (count | 0) - 1)).length);
    while (n.length < width) n = '0' + n;
    return base + '.step-' + n + '.' + kind;
  }

  /* A step that decides something: a test's hit or miss, an accelerator's break / next. */
  function isDecision(step) {
    return !!step && (typeof step.hit === 'boolean' || typeof step.decision === 'string');
  }
  /* --steps: "all", "decisions", or indices and ranges "2,5-9"; the steps of ix, sorted.
   * Throws on anything else (a typo must not export nothing in silence). */
  function parseSteps(spec, ix) {
    var n = ix.n, out = [], i;
    spec = String(spec === undefined || spec === null ? 'all' : spec).trim();
    if (spec === 'all') { for (i = 0; i < n; i++) out.push(i); return out; }
    if (spec === 'decisions') { for (i = 0; i < n; i++) if (isDecision(ix.steps[i])) out.push(i); return out; }
    var seen = {};
    spec.split(',').forEach(function (part) {
      var m = /^\s*(\d+)\s*(?:-\s*(\d+)\s*)?$/.exec(part);
      if (!m) throw new Error('--steps: "' + part + '" is not a step number or a range A-B');
      var a = +m[1], b = m[2] === undefined ? a : +m[2];
      if (b < a) throw new Error('--steps: the range "' + part.trim() + '" runs backwards');
      for (var k = a; k <= b && k < n; k++) seen[k] = true;
    });
    for (i = 0; i < n; i++) if (seen[i]) out.push(i);
    return out;
  }

  /* The view the viewer draws step `index` in (the player's _makeView calls this): the ray
   * plane of a quadric test or the camera plane, widened to a hit point off the picture.
   * o: {width, height, mode, zoom, pan, lang, sub, names, cache} (cache: an object kept between
   * calls, for the frames). */
  function view(trace, ix, index, o) {
    var cache = o.cache || {};
    var zoom = o.zoom || 1, pan = o.pan || [0, 0];
    var frameMode = o.mode === 'top' ? 'top' : 'ray';
    if (!cache.frame || cache.frameKey !== frameMode || cache.frameTrace !== trace) {
      cache.frame = G.makeFrame(trace, frameMode);
      cache.bounds = G.contextBounds(trace, cache.frame);
      cache.frameKey = frameMode;
      cache.frameTrace = trace;
    }
    var frame = cache.frame, bounds = cache.bounds, frameId = 'camera';
    var step = ix.steps[index];
    var tf = o.mode === 'ray' ? G.testFrame(step, cache.frame) : null;
    if (tf) {
      frameId = 'test:' + step.id;
      if (!cache.test || cache.test.id !== frameId || cache.test.trace !== trace)
        cache.test = {id: frameId, trace: trace, frame: tf, bounds: G.testBounds(tf, step) || G.contextBounds(trace, tf)};
      frame = cache.test.frame;
      bounds = cache.test.bounds;
    }
    var opts = {width: o.width, height: o.height, bounds: bounds, zoom: zoom, pan: pan, margin: [36, 40, 44, 48]};
    var v = new G.View(frame, opts);
    /* A test's hit point off the picture: widen the picture to it (unless the user
     * zoomed or panned), so that a hit is drawn where the ray meets the object. */
    var hitT = step && step.hit === true ? G.num(step.t !== undefined ? step.t : step.plane && step.plane.t) : NaN;
    var sP0 = step && G.vec(step.P0), sV = step && G.vec(step.V);
    if (isFinite(hitT) && G.finite(sP0) && G.finite(sV) && zoom === 1 && !pan[0] && !pan[1]) {
      var HP = G.rayAt(sP0, sV, hitT), q = v.pt(HP);
      if (q[0] < 40 || q[0] > v.width - 40 || q[1] < 40 || q[1] > v.height - 60) {
        var p2 = G.to2(frame, HP);
        opts.bounds = {a0: Math.min(bounds.a0, p2[0]), a1: Math.max(bounds.a1, p2[0]), b0: Math.min(bounds.b0, p2[1]), b1: Math.max(bounds.b1, p2[1])};
        v = new G.View(frame, opts);
        frameId += ':fit' + step.id;
      }
    }
    return dress(v, frameId, trace, ix, index, o);
  }
  function dress(v, frameId, trace, ix, index, o) {
    v.frameId = frameId;
    v.trace = trace;
    v.ix = ix;
    v.lang = o.lang;
    v.index = index;
    v.sub = o.sub === undefined ? null : o.sub;
    v.names = o.names || null;   /* a lesson scene's names in both languages (traces/index.js) */
    return v;
  }

  /* ---- boxes from the marks' own geometry (no rendering, so Node and a page agree) ---- */

  /* The font sizes of the diagram's texts by class (style.css), for a text's box. */
  var FONT = [['rs-label-t', 10.5], ['rs-label-small', 11], ['rs-caption', 11.5], ['rs-step-tag', 11.5], ['rs-label-obj', 12],
              ['rs-label-vec', 13], ['rs-label-L', 13], ['rs-label-d', 13]];
  /* An attribute, read straight from Node's nodes (this runs over every mark of a figure). */
  function attr(e, k) {
    if (e.attrValues) { var v = e.attrValues[k]; return v === undefined ? null : v; }
    return e.getAttribute ? e.getAttribute(k) : null;
  }
  function classes(e) { return ' ' + (attr(e, 'class') || '') + ' '; }
  function hasClass(e, c) { return classes(e).indexOf(' ' + c + ' ') >= 0; }
  /* A text's size: its class's, or the size an ancestor passes down. */
  function ownFont(e, cl, up) {
    for (var i = 0; i < FONT.length; i++) if (cl.indexOf(' ' + FONT[i][0] + ' ') >= 0) return FONT[i][1];
    var fs = attr(e, 'font-size');
    return fs && /px$|^[\d.]+$/.test(fs) ? parseFloat(fs) : up;
  }
  function fontOf(e) {
    var chain = [];
    for (var n = e; n && n.getAttribute; n = n.parentNode) chain.push(n);
    var fs = 12.5;
    for (var i = chain.length - 1; i >= 0; i--) fs = ownFont(chain[i], classes(chain[i]), fs);
    return fs;
  }
  /* What style.css hides (display: none, visibility: hidden) by class: no box. `up`: the
   * hiding an ancestor passes down (1: hidden, 2: names hidden). */
  function hiddenSelf(e, up, cl) {
    if (up === 1) return 1;
    cl = cl || classes(e);
    if (cl.indexOf(' rs-label-hidden ') >= 0 || cl.indexOf(' rs-under-focus ') >= 0 || attr(e, 'display') === 'none') return 1;
    if (up === 2 || cl.indexOf(' rs-unlabelled ') >= 0) return cl.indexOf(' rs-label-obj ') >= 0 ? 1 : 2;
    return 0;
  }
  function inherited(e) {
    var chain = [];
    for (var n = e.parentNode; n && n.getAttribute; n = n.parentNode) chain.push(n);
    var up = 0;
    for (var i = chain.length - 1; i >= 0; i--) up = hiddenSelf(chain[i], up);
    return up;
  }
  function hidden(e) { return hiddenSelf(e, inherited(e)) === 1; }
  function translate(e) {
    var tr = attr(e, 'transform');
    var m = tr && /translate\(\s*([-\d.e]+)[\s,]+([-\d.e]+)\s*\)/.exec(tr);
    return m ? [+m[1], +m[2]] : null;
  }
  function num(e, k) { return parseFloat(attr(e, k)) || 0; }
  var NUM = /-?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?/g;
  /* The box of one mark in its parent's coordinates, or null; `leaf(e, box)` is told each
   * leaf mark's box (in the same coordinates as the top call). */
  function box(e, leaf, off, up, fsz) {
    if (!e || e.nodeType !== 1) return null;
    var cl = classes(e);
    var hid = hiddenSelf(e, up === undefined ? inherited(e) : up, cl);
    var tag = e.tagName.toLowerCase();
    if (hid === 1 || tag === 'title' || tag === 'style') return null;
    var t = translate(e), ox = (off ? off[0] : 0) + (t ? t[0] : 0), oy = (off ? off[1] : 0) + (t ? t[1] : 0);
    var x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, i;
    if (tag === 'g' || tag === 'svg') {
      var kids = e.childNodes, o = [ox, oy], fs = fsz === undefined ? fontOf(e) : ownFont(e, cl, fsz);
      for (i = 0; i < kids.length; i++) {
        var c = box(kids[i], leaf, o, hid, fs);
        if (!c) continue;
        if (c.x0 < x0) x0 = c.x0; if (c.y0 < y0) y0 = c.y0; if (c.x1 > x1) x1 = c.x1; if (c.y1 > y1) y1 = c.y1;
      }
      return x0 <= x1 ? {x0: x0, y0: y0, x1: x1, y1: y1} : null;
    }
    var xs = [], ys = [];
    if (tag === 'line') { xs = [num(e, 'x1'), num(e, 'x2')]; ys = [num(e, 'y1'), num(e, 'y2')]; }
    else if (tag === 'circle') { var r = num(e, 'r'), cx = num(e, 'cx'), cy = num(e, 'cy'); xs = [cx - r, cx + r]; ys = [cy - r, cy + r]; }
    else if (tag === 'rect') { xs = [num(e, 'x'), num(e, 'x') + num(e, 'width')]; ys = [num(e, 'y'), num(e, 'y') + num(e, 'height')]; }
    else if (tag === 'path') {
      /* M, L and Z as svg.js writes them (absolute); an arc's end point. */
      var d = attr(e, 'd') || '';
      if (/[Aa]/.test(d)) {
        var re = /([MLAZ])([^MLAZ]*)/gi, m;
        while ((m = re.exec(d))) {
          var ns = m[2].match(NUM) || [];
          if (m[1] === 'A' || m[1] === 'a') { for (var a = 0; a + 6 < ns.length; a += 7) { xs.push(+ns[a + 5]); ys.push(+ns[a + 6]); } }
          else for (var q = 0; q + 1 < ns.length; q += 2) { xs.push(+ns[q]); ys.push(+ns[q + 1]); }
        }
      } else {
        var all = d.match(NUM) || [];
        for (i = 0; i + 1 < all.length; i += 2) { xs.push(+all[i]); ys.push(+all[i + 1]); }
      }
    } else if (tag === 'text') {
      var f = fsz === undefined ? fontOf(e) : ownFont(e, cl, fsz), w = e.textContent.length * f * 0.56, x = num(e, 'x'), y = num(e, 'y');
      var anchor = attr(e, 'text-anchor');
      var tx = anchor === 'middle' ? x - w / 2 : anchor === 'end' ? x - w : x;
      xs = [tx, tx + w]; ys = [y - f * 0.8, y + f * 0.25];
    } else return null;
    for (i = 0; i < xs.length; i++) {
      var X = xs[i], Y = ys[i];
      if (!isFinite(X) || !isFinite(Y)) continue;
      if (X < x0) x0 = X; if (X > x1) x1 = X; if (Y < y0) y0 = Y; if (Y > y1) y1 = Y;
    }
    if (!(x0 <= x1)) return null;
    var b = {x0: x0 + ox, y0: y0 + oy, x1: x1 + ox, y1: y1 + oy};
    if (leaf) leaf(e, b);
    return b;
  }
  /* A mark's box in its root's coordinates (the translations of its ancestors added). */
  function rootBox(e) {
    var off = [0, 0];
    for (var n = e.parentNode; n && n.getAttribute; n = n.parentNode) { var t = translate(n); if (t) { off[0] += t[0]; off[1] += t[1]; } }
    return box(e, null, off);
  }
  function leafBoxes(node) {
    var out = [];
    box(node, function (e, b) { out.push({e: e, b: b}); }, null, 0, 12.5);
    return out;
  }

  /* The step's subject, in the plane's coordinates: the marks a pan moves by exactly the
   * pan (world-anchored, whole: the tested object, the stretch of ray between its marks,
   * the points and their labels), not those clipped at the picture's edge (a ray or plane
   * running off it) nor those placed on the screen (insets, legends, cards). */
  var PAN = [53, 31];
  function subject(step, v1, v2) {
    var a = leafBoxes(RS.draw.stepNode(step, v1)), b = leafBoxes(RS.draw.stepNode(step, v2));
    if (a.length !== b.length) return null;
    var u = null;
    for (var i = 0; i < a.length; i++) {
      var p = a[i].b, q = b[i].b;
      if (a[i].e.closest && a[i].e.closest('.rs-inset')) continue;
      var moved = Math.abs(q.x0 - p.x0 - PAN[0]) < 0.05 && Math.abs(q.x1 - p.x1 - PAN[0]) < 0.05 &&
                  Math.abs(q.y0 - p.y0 - PAN[1]) < 0.05 && Math.abs(q.y1 - p.y1 - PAN[1]) < 0.05;
      if (!moved) continue;
      if (!u) u = {x0: p.x0, y0: p.y0, x1: p.x1, y1: p.y1};
      else { u.x0 = Math.min(u.x0, p.x0); u.y0 = Math.min(u.y0, p.y0); u.x1 = Math.max(u.x1, p.x1); u.y1 = Math.max(u.y1, p.y1); }
    }
    return u;
  }

  /* The view cropped to the subject: the same plane, bounds = the subject's box (at most
   * 8 times closer than the whole view, so a lone point keeps some surroundings). The scale
   * is one of steps √2 apart and the centre on a grid of 1/16 of the picture, so that steps
   * with nearly the same subject share one view and the scene under them is drawn once. */
  var MARGIN = [44, 56, 64, 56];
  function cropped(v, step, o) {
    var panned = new G.View(v.frame, {width: v.width, height: v.height, bounds: boundsOf(v), pad: 0, margin: [0, 0, 0, 0], pan: PAN});
    dress(panned, v.frameId, v.trace, v.ix, v.index, o);
    var u = subject(step, v, panned);
    if (!u) return v;
    var A = v.inv([u.x0, u.y0]), B = v.inv([u.x1, u.y1]);
    var wa = v.visible.a1 - v.visible.a0, wb = v.visible.b1 - v.visible.b0;
    var bounds = {a0: A[0], a1: B[0], b0: A[1], b1: B[1]};
    grow(bounds, 'a0', 'a1', wa / 8);
    grow(bounds, 'b0', 'b1', wb / 8);
    var w = v.width - MARGIN[1] - MARGIN[3], h = v.height - MARGIN[0] - MARGIN[2];
    var k = Math.min(w / ((bounds.a1 - bounds.a0) * 1.08), h / ((bounds.b1 - bounds.b0) * 1.08));
    var level = Math.floor(2 * Math.log(k / v.k) / Math.LN2);
    k = v.k * Math.pow(2, level / 2);
    var step2 = v.width / 16 / k;
    var ca = Math.round((bounds.a0 + bounds.a1) / 2 / step2) * step2, cb = Math.round((bounds.b0 + bounds.b1) / 2 / step2) * step2;
    /* A view of scale k centred on (ca, cb): bounds of exactly the picture's size. */
    var ha = v.width / 2 / k, hb = v.height / 2 / k;
    var c = new G.View(v.frame, {width: v.width, height: v.height, bounds: {a0: ca - ha, a1: ca + ha, b0: cb - hb, b1: cb + hb}, pad: 0, margin: [0, 0, 0, 0]});
    return dress(c, v.frameId + ':crop:' + level + ':' + Math.round(ca / step2) + ':' + Math.round(cb / step2), v.trace, v.ix, v.index, o);
  }
  function grow(b, lo, hi, min) {
    var d = b[hi] - b[lo];
    if (d < min) { b[lo] -= (min - d) / 2; b[hi] += (min - d) / 2; }
  }
  /* The bounds that make view v again (pad 0, no margin): its visible rectangle. */
  function boundsOf(v) { return {a0: v.visible.a0, a1: v.visible.a1, b0: v.visible.b0, b1: v.visible.b1}; }

  /* ---- the formula under the drawing ---------------------------------------- */

  /* The step's formula lines (RS.formulas, as the panel shows them) as SVG text rows. */
  function formulaLines(step, trace, ix, lang, names) {
    var fn = RS.formulas && RS.formulas[step.kind];
    if (!fn) return [];
    var ctx = {lang: lang, ix: ix, trace: trace, sub: null, names: names || null, t: function (k) { return RS.i18n.t(k, lang); },
               objectName: function (id) { return RS.draw.objectName({trace: trace, names: names || null, lang: lang}, id); }};
    var lines;
    try { lines = fn(step, ctx) || []; } catch (e) { return []; }
    return lines.map(function (ln) {
      var node = ln && ln.nodeType ? ln : ln && ln.node;
      return node ? {node: node, tone: ln.tone || ''} : null;
    }).filter(Boolean);
  }
  /* An HTML formula (text, sub, sup, .rs-num, .rs-name) as tspans of one SVG text. */
  function formulaText(html, p, fs, tone) {
    /* xml:space: the spaces between the parts are the formula's (renderers drop them otherwise). */
    var t = S.el('text', {x: S.f(p[0]), y: S.f(p[1]), 'class': 'rs-fig-formula' + (tone ? ' rs-fig-tone-' + tone : ''), 'font-size': fs, 'xml:space': 'preserve'});
    var chars = 0;
    (function walk(n, shift) {
      for (var ci = 0; ci < n.childNodes.length; ci++) {   /* (Node's nodes have no nextSibling) */
        var c = n.childNodes[ci];
        if (c.nodeType === 3) {
          var s = c.textContent || c.data || '';
          chars += s.length;
          t.appendChild(shift ? S.el('tspan', {'baseline-shift': shift, 'font-size': '72%', text: s}) : S.el('tspan', {text: s}));
          continue;
        }
        if (c.nodeType !== 1) continue;
        var tag = String(c.tagName).toLowerCase(), cls = c.getAttribute('class') || '';
        if (tag === 'sub' || tag === 'sup') { walk(c, tag === 'sub' ? '-28%' : '38%'); continue; }
        if (/rs-num|rs-name/.test(cls)) {
          var txt = c.textContent;
          chars += txt.length;
          t.appendChild(S.el('tspan', {'class': /rs-num/.test(cls) ? 'rs-fig-num' : 'rs-fig-name', text: txt}));
          continue;
        }
        walk(c, shift);
      }
    })(html, null);
    return {node: t, chars: chars};
  }

  /* ---- the figure ------------------------------------------------------------ */

  /* The figure of step `index`: {svg, width, height, view, name}. o: {file, lang, mode,
   * aspect, size: [w, h] (drawing units, instead of the aspect), crop (default true), hints,
   * ids, background ('white', 'transparent' or 'theme'), formula, pngWidth, names (a lesson's object
   * names in both languages), mount}. mount(svg)
   * puts the tree where its texts can be measured for the label layout and returns a function
   * that takes it out again (a page); Node measures with the boxes above (figure-load.js). */
  function build(trace, ix, index, o) {
    o = o || {};
    var lang = o.lang || 'pt', step = ix.steps[index] || {};
    var sz = o.size || size(o.aspect), W = sz[0], H = sz[1];
    var rows = o.formula ? formulaLines(step, trace, ix, lang, o.names) : [];
    var FS = 15, LH = 22, foot = rows.length ? rows.length * LH + 20 : 0;
    var vo = {width: W, height: H - foot, mode: o.mode || 'ray', lang: lang, names: o.names || null, cache: o.cache};
    var v = view(trace, ix, index, vo);
    if (o.crop !== false) v = cropped(v, step, vo);

    var svg = S.el('svg', {xmlns: S.NS, viewBox: '0 0 ' + W + ' ' + H, 'class': 'rs-figure', 'data-kind': String(step.kind || ''), 'data-step': String(index)});
    var pw = o.pngWidth || PNG_WIDTH;
    svg.setAttribute('width', String(Math.round(pw)));
    svg.setAttribute('height', String(Math.round(pw * H / W)));
    var title = S.el('title');
    title.textContent = 'raystep · ' + name(o.file, index, step, ix.steps.length);
    svg.appendChild(title);
    /* The viewer's two stacked SVGs, as two groups with their classes (style.css styles
     * them apart): the scene's context below, the step above. */
    var below = S.g('rs-diagram-context'), above = S.g('rs-diagram');
    svg.appendChild(below);
    svg.appendChild(above);
    if (foot) {
      /* The drawing stops where the formula starts. */
      var clip = S.el('clipPath', {id: 'rs-fig-drawing'});
      clip.appendChild(S.rect(0, 0, W, H - foot));
      svg.insertBefore(S.el('defs', null, [clip]), below);
      below.setAttribute('clip-path', 'url(#rs-fig-drawing)');
      above.setAttribute('clip-path', 'url(#rs-fig-drawing)');
    }
    var Ly = {bg: S.g('rs-layer-bg'), ctx: S.g('rs-layer-context'), step: S.g('rs-layer-step'), over: S.g('rs-layer-over')};
    below.appendChild(Ly.bg); below.appendChild(Ly.ctx);
    above.appendChild(Ly.step); above.appendChild(Ly.over);
    if (o.background !== 'transparent') Ly.bg.appendChild(S.rect(0, 0, W, H, 'rs-bg'));
    /* The scene under the step, drawn once per view (o.cache: the figures of one trace). The
     * label pass restores what it moved in it, as in the viewer. */
    var ctxKey = [v.frameId, W, H - foot, lang].join('|'), ctxNode = o.cache && o.cache.ctx && o.cache.ctx.key === ctxKey ? o.cache.ctx.node : null;
    if (!ctxNode) {
      try { ctxNode = RS.draw.context(v); } catch (e) { ctxNode = S.g('rs-context'); }
      if (o.cache) o.cache.ctx = {key: ctxKey, node: ctxNode};
    }
    Ly.ctx.appendChild(ctxNode);
    var node = RS.draw.stepNode(step, v);
    var cap = RS.i18n.t(v.mode === 'top' ? 'view.caption.top' : v.frame.test ? 'view.caption.test' : trace.mode === 'locate' ? 'view.caption.locate' : 'view.caption.ray', lang);
    if (o.hints) cap += ' · ' + RS.i18n.t('view.hint', lang);
    Ly.over.appendChild(RS.draw.caption(v, cap));
    var bar = RS.draw.scaleBar(v);
    Ly.over.appendChild(bar);
    /* The footnote runs under the scale bar's label when long: the bar goes up a row. */
    var capRight = 14 + S.textWidth(cap, 'rs-caption'), barBox = box(bar);
    if (barBox && capRight > barBox.x0 - 8) bar.setAttribute('transform', 'translate(0 -18)');
    if (o.ids) Ly.over.appendChild(S.text([14, 24], '#' + index + '  ' + String(step.kind || ''), 'rs-step-tag'));
    if (o.cache && o.cache.under) {   /* the scene's copy a step before hid */
      o.cache.under.setAttribute('class', (o.cache.under.getAttribute('class') || '').replace(/\s*rs-under-focus/g, ''));
      o.cache.under = null;
    }
    var under = null, focusId = typeof step.object === 'number' ? String(step.object) : null;
    if (focusId !== null && node.querySelector('.rs-focus')) {
      under = Ly.ctx.querySelector('[data-obj="' + focusId + '"]');
      if (under) under.setAttribute('class', (under.getAttribute('class') || '') + ' rs-under-focus');
    }
    if (o.cache) o.cache.under = under || null;
    Ly.step.appendChild(node);
    v.noTag = !o.ids;   /* the insets may take the top left corner */
    var unmount = o.mount ? o.mount(svg) : null;
    try {
      RS.layout.insets(Ly.step, v, step, {collapsed: {}}, function () {});
      RS.layout.tables(Ly.step);
      RS.layout.labels(Ly.step, Ly.ctx, Ly.over, v);
    } catch (e) { /* the drawing stands without the layout pass */ }
    if (unmount) unmount();
    /* The insets' collapse buttons are the page's controls, not the figure's. */
    if (!o.hints) svg.querySelectorAll('.rs-inset-toggle').forEach(function (b) { b.parentNode.removeChild(b); });
    /* The formula under the drawing, each line shrunk to the width when long. */
    if (rows.length) {
      var g = S.g('rs-fig-formulas');
      g.appendChild(S.line([24, H - foot + 4], [W - 24, H - foot + 4], 'rs-fig-rule'));
      rows.forEach(function (r, k) {
        var ft = formulaText(r.node, [28, H - foot + 4 + LH * (k + 1)], FS, r.tone);
        var need = ft.chars * FS * 0.58;
        if (need > W - 56) ft.node.setAttribute('font-size', S.f(Math.max(10.5, FS * (W - 56) / need)));
        g.appendChild(ft.node);
      });
      svg.appendChild(g);
    }
    return {svg: svg, width: W, height: H, view: v, name: name(o.file, index, step, ix.steps.length)};
  }

  RS.figure = {ASPECTS: ASPECTS, UNITS: UNITS, PNG_WIDTH: PNG_WIDTH, size: size, name: name, isDecision: isDecision,
               parseSteps: parseSteps, view: view, build: build, box: box, rootBox: rootBox, hidden: hidden};
})(window.RS = window.RS || {});
