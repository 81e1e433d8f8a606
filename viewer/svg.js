/* svg.js: the only place that creates DOM nodes for the viewer (SVG and HTML).
 * Text always goes in through textContent, never through innerHTML & co., so a
 * name like "<img onerror=...>" in a trace is shown as those characters.
 * Points are [x, y] arrays in SVG pixels (the caller projects world points first). */
(function (RS) {
  'use strict';
  var NS = 'http://www.w3.org/2000/svg';

  /* Rounds a coordinate to 1/100 px: smaller files, same picture. An odd value from a
   * trace (1e308, an infinity, NaN) stays a valid length: clamped far off the picture. */
  var FAR = 1e6;
  function f(x) {
    if (!(x === x)) return 0;
    return Math.round(Math.max(-FAR, Math.min(FAR, x)) * 100) / 100;
  }

  function setAttrs(node, attrs) {
    if (!attrs) return node;
    for (var k in attrs) {
      if (!Object.prototype.hasOwnProperty.call(attrs, k)) continue;
      var v = attrs[k];
      if (v === undefined || v === null || v === false) continue;
      if (k === 'text') node.textContent = String(v);
      else node.setAttribute(k, String(v));
    }
    return node;
  }

  function append(node, children) {
    if (children === undefined || children === null || children === false) return node;
    if (!Array.isArray(children)) children = [children];
    for (var i = 0; i < children.length; i++) {
      var c = children[i];
      if (c === undefined || c === null || c === false) continue;
      if (Array.isArray(c)) append(node, c);
      else if (typeof c === 'string' || typeof c === 'number') node.appendChild(document.createTextNode(String(c)));
      else node.appendChild(c);
    }
    return node;
  }

  function el(name, attrs, children) {
    return append(setAttrs(document.createElementNS(NS, name), attrs), children);
  }

  /* A text that names a mark of the drawing (class rs-label) says so: data-role="label". */
  function labelRole(cls) {
    return /(^|\s)rs-label(\s|$)/.test(cls || '') ? {'data-role': 'label'} : {};
  }

  var S = {
    NS: NS,
    f: f,
    el: el,
    append: append,
    g: function (cls, children, attrs) {
      var a = attrs || {};
      if (cls) a['class'] = cls;
      return el('g', a, children);
    },
    line: function (a, b, cls, attrs) {
      var o = {x1: f(a[0]), y1: f(a[1]), x2: f(b[0]), y2: f(b[1]), 'class': cls};
      return el('line', Object.assign(o, attrs || {}));
    },
    circle: function (c, r, cls, attrs) {
      return el('circle', Object.assign({cx: f(c[0]), cy: f(c[1]), r: f(Math.max(0, r)), 'class': cls}, attrs || {}));
    },
    rect: function (x, y, w, h, cls, attrs) {
      return el('rect', Object.assign({x: f(x), y: f(y), width: f(Math.max(0, w)), height: f(Math.max(0, h)), 'class': cls}, attrs || {}));
    },
    path: function (d, cls, attrs) {
      return el('path', Object.assign({d: d, 'class': cls}, attrs || {}));
    },
    /* An open or closed polyline through points. */
    poly: function (pts, closed, cls, attrs) {
      var d = '';
      for (var i = 0; i < pts.length; i++) d += (i ? 'L' : 'M') + f(pts[i][0]) + ' ' + f(pts[i][1]);
      if (closed && pts.length) d += 'Z';
      return S.path(d, cls, attrs);
    },
    /* A text label; `str` is shown literally. */
    text: function (p, str, cls, attrs) {
      var t = el('text', Object.assign({x: f(p[0]), y: f(p[1]), 'class': cls}, labelRole(cls), attrs || {}));
      t.textContent = String(str);
      return t;
    },
    /* A label made of parts: strings, {sub: "0"} and {sup: "2"} become tspans. */
    rich: function (p, parts, cls, attrs) {
      var t = el('text', Object.assign({x: f(p[0]), y: f(p[1]), 'class': cls}, labelRole(cls), attrs || {}));
      for (var i = 0; i < parts.length; i++) {
        var part = parts[i];
        if (typeof part === 'string') { t.appendChild(document.createTextNode(part)); continue; }
        var isSub = part.sub !== undefined;
        var span = el('tspan', {'baseline-shift': isSub ? '-28%' : '38%', 'font-size': '72%'});
        span.textContent = String(isSub ? part.sub : part.sup);
        t.appendChild(span);
      }
      return t;
    },
    title: function (node, str) {
      var t = el('title');
      t.textContent = String(str);
      node.appendChild(t);
      return node;
    },
    /* An arrow from a to b with a filled head of `head` px. */
    arrow: function (a, b, cls, head) {
      var h = head || 9;
      var dx = b[0] - a[0], dy = b[1] - a[1];
      var len = Math.hypot(dx, dy);
      var g = el('g', {'class': cls});
      if (!(len > 0.5)) {
        g.appendChild(S.circle(a, 2.5, 'rs-arrow-head'));
        return g;
      }
      var ux = dx / len, uy = dy / len;
      var hh = Math.min(h, len * 0.6);
      var base = [b[0] - ux * hh, b[1] - uy * hh];
      g.appendChild(S.line(a, base, 'rs-arrow-shaft'));
      var w = hh * 0.42;
      g.appendChild(S.poly([b, [base[0] - uy * w, base[1] + ux * w], [base[0] + uy * w, base[1] - ux * w]], true, 'rs-arrow-head'));
      return g;
    },
    /* A point: a dot with an optional label placed at an offset. */
    point: function (p, label, cls, dx, dy, r) {
      var g = el('g', {'class': 'rs-point ' + (cls || '')});
      g.appendChild(S.circle(p, r || 4, 'rs-dot'));
      if (label !== undefined && label !== null && label !== '') {
        var off = [p[0] + (dx === undefined ? 7 : dx), p[1] + (dy === undefined ? -7 : dy)];
        g.appendChild(Array.isArray(label) ? S.rich(off, label, 'rs-label') : S.text(off, label, 'rs-label'));
      }
      return g;
    }
  };

  /* HTML elements for the page around the diagram, with the same rules. */
  function h(tag, attrs, children) {
    var node = document.createElement(tag);
    if (attrs) {
      for (var k in attrs) {
        if (!Object.prototype.hasOwnProperty.call(attrs, k)) continue;
        var v = attrs[k];
        if (v === undefined || v === null || v === false) continue;
        if (k === 'text') node.textContent = String(v);
        else if (k === 'on') {
          for (var ev in v) node.addEventListener(ev, v[ev]);
        } else if (k === 'className') node.className = v;
        else node.setAttribute(k, v === true ? '' : String(v));
      }
    }
    return append(node, children);
  }

  RS.svg = S;
  RS.h = h;
})(window.RS = window.RS || {});
