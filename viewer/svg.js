/* svg.js: the SVG builder, the only place that creates nodes for the viewer (SVG and
 * HTML). In a page it makes DOM nodes; without one (Node: figures, tests) it makes
 * Nodes of its own, with the few DOM calls the diagrams make on what they build, and
 * S.toText writes either kind out as the same SVG text. So a diagram is a pure
 * function (step, view) → SVG tree, in the browser or not.
 * Text always goes in through textContent, never through innerHTML & co., so a
 * name like "<img onerror=...>" in a trace is shown as those characters.
 * Points are [x, y] arrays in SVG pixels (the caller projects world points first). */
(function (RS) {
  'use strict';
  var NS = 'http://www.w3.org/2000/svg';
  var doc = typeof document !== 'undefined' ? document : null;

  /* ---- nodes without a browser --------------------------------------------- */

  /* A selector of the kind the diagrams and the layout ask for: a list of compound
   * selectors "tag.class[attr=\"value\"]", comma-separated, each maybe after ancestors
   * (descendant combinators: ".rs-focus .rs-shape"). */
  function parseCompound(part) {
    var m, one = {tag: null, cls: [], attrs: []}, re = /([a-zA-Z][\w-]*)|\.([\w-]+)|\[([\w-]+)(?:="([^"]*)")?\]/g;
    while ((m = re.exec(part))) {
      if (m[1]) one.tag = m[1];
      else if (m[2]) one.cls.push(m[2]);
      else one.attrs.push([m[3], m[4]]);
    }
    return one;
  }
  /* Parsed once per selector text: the layout pass asks the same few thousands of times. */
  var parsed = {};
  function parseSelector(sel) {
    sel = String(sel);
    if (!Object.prototype.hasOwnProperty.call(parsed, sel)) parsed[sel] = parseSelectorText(sel);
    return parsed[sel];
  }
  function parseSelectorText(sel) {
    return sel.split(',').map(function (part) {
      var chain = part.trim().replace(/"[^"]*"/g, function (q) { return q.replace(/\s/g, '\u0000'); }).split(/\s+/)
        .map(function (c) { return parseCompound(c.replace(/\u0000/g, ' ')); });
      var one = chain.pop();
      one.up = chain;
      return one;
    });
  }
  function matchOne(node, one) {
    if (one.tag && one.tag !== node.tagName) return false;
    var cls = node.paddedClass();
    for (var i = 0; i < one.cls.length; i++) if (cls.indexOf(' ' + one.cls[i] + ' ') < 0) return false;
    for (var k = 0; k < one.attrs.length; k++) {
      var a = one.attrs[k];
      if (!node.hasAttribute(a[0]) || (a[1] !== undefined && node.getAttribute(a[0]) !== a[1])) return false;
    }
    return true;
  }
  function matches(node, list) {
    if (node.nodeType !== 1) return false;
    return list.some(function (one) {
      if (!matchOne(node, one)) return false;
      /* the ancestors, innermost last, each found further up */
      var n = node.parentNode;
      for (var j = one.up.length - 1; j >= 0; j--) {
        while (n && n.nodeType === 1 && !matchOne(n, one.up[j])) n = n.parentNode;
        if (!n || n.nodeType !== 1) return false;
        n = n.parentNode;
      }
      return true;
    });
  }

  function VText(data) { this.nodeType = 3; this.data = String(data); this.parentNode = null; }
  Object.defineProperty(VText.prototype, 'textContent', {get: function () { return this.data; }, set: function (v) { this.data = String(v); }});

  function VNode(name) { this.nodeType = 1; this.tagName = name; this.attrNames = []; this.attrValues = {}; this.childNodes = []; this.parentNode = null; }
  VNode.prototype.setAttribute = function (k, v) {
    if (!Object.prototype.hasOwnProperty.call(this.attrValues, k)) this.attrNames.push(k);
    this.attrValues[k] = String(v);
    if (k === 'class') this._cls = null;
  };
  /* ' a b c ': the class names between single spaces, for matchOne; kept until the class changes. */
  VNode.prototype.paddedClass = function () {
    if (this._cls == null) this._cls = ' ' + (this.getAttribute('class') || '').split(/\s+/).join(' ') + ' ';
    return this._cls;
  };
  VNode.prototype.getAttribute = function (k) { return this.hasAttribute(k) ? this.attrValues[k] : null; };
  VNode.prototype.hasAttribute = function (k) { return Object.prototype.hasOwnProperty.call(this.attrValues, k); };
  VNode.prototype.removeAttribute = function (k) {
    if (!this.hasAttribute(k)) return;
    delete this.attrValues[k];
    if (k === 'class') this._cls = null;
    this.attrNames.splice(this.attrNames.indexOf(k), 1);
  };
  VNode.prototype.appendChild = function (c) { return this.insertBefore(c, null); };
  VNode.prototype.insertBefore = function (c, ref) {
    if (c.parentNode) c.parentNode.removeChild(c);
    var i = ref ? this.childNodes.indexOf(ref) : -1;
    if (i < 0) this.childNodes.push(c); else this.childNodes.splice(i, 0, c);
    c.parentNode = this;
    return c;
  };
  VNode.prototype.removeChild = function (c) {
    var i = this.childNodes.indexOf(c);
    if (i >= 0) { this.childNodes.splice(i, 1); c.parentNode = null; }
    return c;
  };
  Object.defineProperty(VNode.prototype, 'firstChild', {get: function () { return this.childNodes[0] || null; }});
  Object.defineProperty(VNode.prototype, 'lastChild', {get: function () { return this.childNodes[this.childNodes.length - 1] || null; }});
  Object.defineProperty(VNode.prototype, 'textContent', {
    get: function () { return this.childNodes.map(function (c) { return c.textContent; }).join(''); },
    set: function (v) {
      this.childNodes.forEach(function (c) { c.parentNode = null; });
      this.childNodes = [];
      if (String(v) !== '') this.appendChild(new VText(v));
    }
  });
  VNode.prototype.querySelectorAll = function (sel) {
    var list = parseSelector(sel), out = [];
    (function walk(n) {
      n.childNodes.forEach(function (c) { if (c.nodeType === 1) { if (matches(c, list)) out.push(c); walk(c); } });
    })(this);
    return out;
  };
  VNode.prototype.querySelector = function (sel) { return this.querySelectorAll(sel)[0] || null; };
  VNode.prototype.closest = function (sel) {
    var list = parseSelector(sel);
    for (var n = this; n && n.nodeType === 1; n = n.parentNode) if (matches(n, list)) return n;
    return null;
  };
  VNode.prototype.addEventListener = function () { /* no events without a page */ };

  function createElement(name) { return doc ? doc.createElementNS(NS, name) : new VNode(name); }
  function createText(str) { return doc ? doc.createTextNode(str) : new VText(str); }

  /* SVG text of a node, DOM or not: attributes in the order set, text escaped. The
   * same text for the same drawing in a page and in Node (what the tests compare). */
  function esc(s, attr) {
    s = String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
    return attr ? s.replace(/"/g, '&quot;') : s;
  }
  function toText(node) {
    if (node.nodeType === 3) return esc(node.data);
    if (node.nodeType !== 1) return '';
    var name = node.tagName, out = '<' + name;
    if (node.attrNames) node.attrNames.forEach(function (k) { out += ' ' + k + '="' + esc(node.attrValues[k], true) + '"'; });
    else for (var i = 0; i < node.attributes.length; i++) out += ' ' + node.attributes[i].name + '="' + esc(node.attributes[i].value, true) + '"';
    out += '>';
    for (var c = 0; c < node.childNodes.length; c++) out += toText(node.childNodes[c]);
    return out + '</' + name + '>';
  }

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
      else if (typeof c === 'string' || typeof c === 'number') node.appendChild(createText(String(c)));
      else node.appendChild(c);
    }
    return node;
  }

  function el(name, attrs, children) {
    return append(setAttrs(createElement(name), attrs), children);
  }

  /* A text that names a mark of the drawing (class rs-label) says so: data-role="label". */
  function labelRole(cls) {
    return /(^|\s)rs-label(\s|$)/.test(cls || '') ? {'data-role': 'label'} : {};
  }

  /* The one font-metrics table: the mean advance (px per character) of the texts whose
   * width a diagram needs before it is drawn (the label before a legend's swatches, a
   * chip's box), by the class that styles them. A page and Node lay them out alike;
   * nothing measures the rendered text (no getBBox, no getComputedTextLength). */
  var ADVANCE = {'rs-caption': 6.6, 'rs-chip-text': 6.9, 'rs-chips-label': 6.9};   /* a chip row's caption: roomy */
  function textWidth(str, cls) { return String(str).length * ADVANCE[cls]; }

  var S = {
    NS: NS,
    textWidth: textWidth,
    f: f,
    toText: toText,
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
        if (typeof part === 'string') { t.appendChild(createText(part)); continue; }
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
    var node = doc ? doc.createElement(tag) : new VNode(tag);
    if (attrs) {
      for (var k in attrs) {
        if (!Object.prototype.hasOwnProperty.call(attrs, k)) continue;
        var v = attrs[k];
        if (v === undefined || v === null || v === false) continue;
        if (k === 'text') node.textContent = String(v);
        else if (k === 'on') {
          for (var ev in v) node.addEventListener(ev, v[ev]);
        } else if (k === 'className') node.setAttribute('class', v);
        else node.setAttribute(k, v === true ? '' : String(v));
      }
    }
    return append(node, children);
  }

  RS.svg = S;
  RS.h = h;
})(window.RS = window.RS || {});
