/* format.js: numbers and the lecture's formulas with the numbers substituted.
 * Formulas show 4 significant digits (typographic minus, ×10ⁿ for tiny or huge
 * values); each number carries its full precision in its tooltip, and the values
 * table shows the trace's own digits. */
(function (RS) {
  'use strict';
  var MINUS = '−';
  var SUP = {'0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵',
             '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹', '-': '⁻'};

  function supDigits(s) { return String(s).split('').map(function (c) { return SUP[c] || c; }).join(''); }

  /* A trace value as a number ("inf" and friends included), else NaN. */
  function toNum(v) { return RS.geom.num(v); }

  /* v with `digits` significant digits, for reading. */
  function num(v, digits) {
    if (v === null || v === undefined) return '—';
    if (typeof v === 'boolean') return String(v);
    var x = toNum(v);
    if (typeof v === 'string' && isNaN(x) && v !== 'nan') return v;
    if (x === Infinity) return '∞';
    if (x === -Infinity) return MINUS + '∞';
    if (isNaN(x)) return 'NaN';
    if (x === 0) return '0';
    /* Whole numbers (ids, counts, cells) keep every digit: node 148101 is not 148100. */
    if (Number.isInteger(x) && Math.abs(x) < 1e9) return String(x).replace(/^-/, MINUS);
    var p = digits || 4;
    var ax = Math.abs(x);
    var s;
    if (ax < 1e-4 || ax >= 1e6) {
      var e = x.toExponential(p - 1).split('e');
      var m = e[0].indexOf('.') >= 0 ? e[0].replace(/0+$/, '').replace(/\.$/, '') : e[0];
      s = m + '×10' + supDigits(String(parseInt(e[1], 10)));
    } else {
      s = x.toPrecision(p);
      if (s.indexOf('e') >= 0) s = String(Number(s));
      if (s.indexOf('.') >= 0) s = s.replace(/0+$/, '').replace(/\.$/, '');
    }
    if (s === '-0') s = '0';
    return s.replace(/^-/, MINUS);
  }

  function vec(v, digits) {
    if (!Array.isArray(v)) return num(v, digits);
    return '(' + v.map(function (x) { return num(x, digits); }).join(', ') + ')';
  }

  /* Any value, short: numbers and vectors rounded, the rest as text. */
  function short(v, digits) {
    if (Array.isArray(v)) {
      if (v.length && Array.isArray(v[0])) return '[' + v.map(function (x) { return vec(x, digits); }).join(', ') + ']';
      return vec(v, digits);
    }
    if (v === null || v === undefined) return '—';
    if (typeof v === 'object') return '{…}';
    return num(v, digits);
  }

  /* The trace's own digits (JavaScript's shortest round-trip form, like the C side). */
  function full(v) {
    if (v === null) return 'null';
    if (v === undefined) return '';
    if (Array.isArray(v)) return '(' + v.map(full).join(', ') + ')';
    if (typeof v === 'object') return JSON.stringify(v);
    if (v === 0 && 1 / v < 0) return '-0';   /* the trace's own "-0" */
    return String(v);
  }

  /* Linear RGB in [0, 1] → a CSS colour (sRGB), for swatches. */
  function srgb(c) {
    var v = RS.geom.vec(c);
    if (!v) return 'transparent';
    var out = v.map(function (x) {
      x = isFinite(x) ? Math.min(1, Math.max(0, x)) : 0;
      var s = x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055;
      return Math.round(s * 255);
    });
    return 'rgb(' + out.join(', ') + ')';
  }

  /* A formula line from a template:
   *   {name}      the value vals[name], rounded, with its full precision as a tooltip
   *   _x, _{ca}   subscript;  ^2, ^{n}  superscript;  \\_ a plain underscore
   * Anything else is literal text. vals[name] may be {text: "..."} for a name from
   * the trace: it goes in as text, unparsed. */
  function formula(template, vals) {
    var h = RS.h;
    var root = h('span', {'class': 'rs-formula'});
    var buf = '';
    function flush() { if (buf) { RS.svg.append(root, buf);   /* a text node in a page or in Node */ buf = ''; } }
    function group(i) {
      if (template[i] === '{') {
        var j = template.indexOf('}', i);
        return {s: template.slice(i + 1, j), next: j + 1};
      }
      return {s: template[i], next: i + 1};
    }
    var i = 0;
    while (i < template.length) {
      var c = template[i];
      if (c === '\\' && i + 1 < template.length) {
        buf += template[i + 1];
        i += 2;
      } else if (c === '{') {
        var j = template.indexOf('}', i);
        var name = template.slice(i + 1, j);
        flush();
        var v = vals ? vals[name] : undefined;
        if (v && typeof v === 'object' && !Array.isArray(v) && 'text' in v) {
          root.appendChild(h('span', {'class': 'rs-name', text: v.text}));
        } else {
          root.appendChild(h('span', {'class': 'rs-num', title: full(v), text: short(v)}));
        }
        i = j + 1;
      } else if ((c === '_' || c === '^') && i + 1 < template.length) {
        flush();
        var gr = group(i + 1);
        root.appendChild(h(c === '_' ? 'sub' : 'sup', {text: gr.s}));
        i = gr.next;
      } else {
        buf += c === '-' && template[i + 1] === ' ' && template[i - 1] === ' ' ? MINUS : c;
        i++;
      }
    }
    flush();
    return root;
  }

  RS.format = {MINUS: MINUS, num: num, vec: vec, short: short, full: full, srgb: srgb, formula: formula, toNum: toNum};
})(window.RS = window.RS || {});
