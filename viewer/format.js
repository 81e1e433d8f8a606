/* format.js: numbers and the lecture's formulas with the numbers substituted.
 * Formulas show 4 significant digits (typographic minus, ×10ⁿ for tiny or huge
 * values); each number carries its full precision in its tooltip, and the values
 * table shows the trace's own digits. Every visible number of the viewer is written
 * here, in the page's language: Portuguese with the decimal comma and vectors as
 * (1,5; −2; 0,25) so that the comma is unambiguous, English with the point and ", ".
 * The language is the page's (setLang, called by the player and by the drawing kit's
 * entry points from view.lang); every function also takes it as a last argument.
 * The trace itself keeps plain JSON numbers; SVG coordinates never pass through here. */
(function (RS) {
  'use strict';
  var MINUS = '−';
  var SUP = {'0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵',
             '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹', '-': '⁻'};

  var current = 'pt';
  function setLang(lang) { if (lang === 'pt' || lang === 'en') current = lang; }
  function getLang() { return current; }
  function isPt(lang) { return (lang || current) === 'pt'; }
  /* A number already written with a point, in the language's decimal mark. */
  function mark(s, lang) { return isPt(lang) ? s.replace('.', ',') : s; }
  /* What separates a vector's components. */
  function sep(lang) { return isPt(lang) ? '; ' : ', '; }

  function supDigits(s) { return String(s).split('').map(function (c) { return SUP[c] || c; }).join(''); }

  /* A trace value as a number ("inf" and friends included), else NaN (geometry.js's reading;
   * the same rule here when format.js runs alone, in Node, for quiz_questions.js). */
  function toNum(v) {
    if (RS.geom) return RS.geom.num(v);
    return typeof v === 'number' ? v : v === 'inf' || v === '+inf' ? Infinity : v === '-inf' ? -Infinity : NaN;
  }

  /* v with `digits` significant digits, for reading. */
  function num(v, digits, lang) {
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
    return mark(s, lang).replace(/^-/, MINUS);
  }

  function vec(v, digits, lang) {
    if (!Array.isArray(v)) return num(v, digits, lang);
    return '(' + v.map(function (x) { return num(x, digits, lang); }).join(sep(lang)) + ')';
  }

  /* An interval of t: [a, b], in Portuguese [a; b]. */
  function interval(a, b, digits, lang) { return '[' + num(a, digits, lang) + sep(lang) + num(b, digits, lang) + ']'; }

  /* A list of numbers or names as prose writes it: "1, 2, 3" in English, and in
   * Portuguese "1; 2; 3" once one of them carries a decimal comma. */
  function list(items, digits, lang) {
    var parts = items.map(function (x) { return typeof x === 'number' ? num(x, digits, lang) : String(x); });
    var comma = parts.some(function (p) { return p.indexOf(',') >= 0; });
    return parts.join(comma && isPt(lang) ? '; ' : ', ');
  }

  /* Any value, short: numbers and vectors rounded, the rest as text. */
  function short(v, digits, lang) {
    if (Array.isArray(v)) {
      if (v.length && Array.isArray(v[0])) return '[' + v.map(function (x) { return vec(x, digits, lang); }).join(sep(lang)) + ']';
      return vec(v, digits, lang);
    }
    if (v === null || v === undefined) return '—';
    if (typeof v === 'object') return '{…}';
    return num(v, digits, lang);
  }

  /* The trace's own digits (JavaScript's shortest round-trip form, like the C side),
   * with the language's decimal mark. */
  function full(v, lang) {
    if (v === null) return 'null';
    if (v === undefined) return '';
    if (Array.isArray(v)) return '(' + v.map(function (x) { return full(x, lang); }).join(sep(lang)) + ')';
    if (typeof v === 'object') return JSON.stringify(v);
    if (v === 0 && 1 / v < 0) return '-0';   /* the trace's own "-0" */
    return typeof v === 'number' ? mark(String(v), lang) : String(v);
  }

  /* A number typed by a student: "0,43" in Portuguese, "0.43", "−2", "1,5×10⁻⁶" as num()
   * writes it, "1.5e-6"; NaN when it is none. */
  var UNSUP = {'⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8', '⁹': '9', '⁻': '-'};
  function parse(text) {
    var s = String(text).trim().replace(/\u2212/g, '-').replace(/\s+/g, '')
      .replace(/[×x·*]10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/, function (all, e) { return 'e' + e.split('').map(function (c) { return UNSUP[c]; }).join(''); });
    if (/^[-+]?(\d+,\d*|,\d+)(e[-+]?\d+)?$/i.test(s)) s = s.replace(',', '.');
    return s === '' || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(s) ? NaN : Number(s);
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
    /* Two numbers side by side ("= {t0}, {t1}") are told apart by "; " in Portuguese. */
    if (isPt()) template = template.replace(/\}, \{/g, '}; {');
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

  RS.format = {MINUS: MINUS, num: num, vec: vec, interval: interval, list: list, short: short, full: full, parse: parse, srgb: srgb, formula: formula,
               toNum: toNum, setLang: setLang, lang: getLang};
})(typeof window !== 'undefined' ? (window.RS = window.RS || {}) : module.exports);
