// placeholders.js: the numbers a lesson quotes, filled from its traces and stats files
// when the lesson is built (lessons/make_traces.js), so that a caption can never disagree
// with the trace it describes.
//
// A placeholder is {EXPR} or {EXPR:FORMAT} inside any lesson string (text, aside,
// trace caption, image caption). EXPR is arithmetic (+ − * / and parentheses, numbers)
// over
//
//   REF                 a value of the default source (see below):
//                         2.alpha            step 2's field alpha (steps by id)
//                         12.lights.0.NdotL  a path: numeric parts index arrays
//                         hit.t, stats.primitive_tests, accel_info.cells, epsilon
//                         objects.length     (an array's length)
//                                            the trace's own top-level fields
//   SOURCE@REF          the same in a named source: a trace of the lesson by name or file
//                       slug ("torus@5.t", "through-the-hole@stats.rays"), one of the
//                       lesson's stats files by base name ("stats-bvh@primitive_tests_per_ray"),
//                       an OBJ file of the lesson ("torus.obj@v": its count of v lines), or a
//                       table ("scaling.tsv@max.1": the largest number of column 1; also min, rows)
//   count(SEL)          how many steps SEL selects
//   min(SEL|F) max(..) sum(..) distinct(..)   over the field F of the selected steps
//                       (distinct counts different values)
//   list(SEL|F)         the values themselves, printed "a, b, c" (only as a whole placeholder)
//   positions(REF[f=v]) the places, counted from 1, of the elements of the list REF that
//                       pass the filters ("{positions(4.edges[crossed=true])}": 5, 6, 7)
//   shared(SEL|F, SEL|F)  how many different values of the first are also values of the
//                       second (two neighbouring pixels' traces: the nodes both visit)
//
// and SEL is [SOURCE@]ROOT>KIND[filter][filter]...: the steps of kind KIND below step ROOT
// (ROOT a step id, or * for the whole trace), each [field=value] keeping the steps whose
// field prints as value ("[reason=hit]", "[hit=true]", "[purpose=primary]").
//
// FORMAT: .2 or .2f  two decimals; .3g  at most three significant digits (no trailing zeros); pow10  10⁻⁶ for an exact
// power of ten; n  an integer with its thousands grouped; none  an integer (anything else
// is an error: a quoted number must say how it is rounded). Each language writes its own
// numbers: Portuguese with the decimal comma and vectors as (a; b; c), English (a, b, c);
// a minus sign is U+2212.
//
// The default source: a trace caption's is its own trace; an image caption's is the stats
// file of the same name (heatmap-bvh.png: stats-bvh.json); the lesson text has none.
'use strict';
const fs = require('fs');
const path = require('path');

const MINUS = '\u2212';
const SUPERSCRIPT = { '-': '\u207b', 0: '\u2070', 1: '\u00b9', 2: '\u00b2', 3: '\u00b3', 4: '\u2074', 5: '\u2075', 6: '\u2076', 7: '\u2077', 8: '\u2078', 9: '\u2079' };

/* A trace's key: its "name" as written, or the English of a {pt, en} name. The key names
 * the trace everywhere the tools do (its file, NAME@ sources, the caption it owns), so
 * translating a name never renames its file. */
function traceKey(name) {
  return name && typeof name === 'object' ? String(name.en) : String(name);
}
function slugOf(name) {
  return traceKey(name).toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');
}

/* Everything one lesson's placeholders may read: its traces (parsed, with steps indexed
 * by id and their children), its stats files and its OBJ files. */
class LessonSources {
  constructor(dir) {
    this.dir = dir;
    this.traces = new Map();
    this.stats = new Map();
  }
  addTrace(name, trace) {
    const byId = new Map(), children = new Map();
    for (const s of trace.steps || []) {
      byId.set(s.id, s);
      const p = s.parent === null || s.parent === undefined ? '*' : s.parent;
      if (!children.has(p)) children.set(p, []);
      children.get(p).push(s);
    }
    const entry = { trace, byId, children };
    this.traces.set(name, entry);
    this.traces.set(slugOf(name), entry);
  }
  source(name) {
    if (this.traces.has(name)) return { kind: 'trace', value: this.traces.get(name) };
    if (/^stats-[A-Za-z0-9_-]+$/.test(name)) {
      if (!this.stats.has(name)) {
        const file = path.join(this.dir, name + '.json');
        if (!fs.existsSync(file)) throw new Error(`no stats file ${name}.json in the lesson`);
        this.stats.set(name, JSON.parse(fs.readFileSync(file, 'utf8')));
      }
      return { kind: 'stats', value: this.stats.get(name) };
    }
    if (/^[A-Za-z0-9_-]+\.obj$/.test(name)) {
      const file = path.join(this.dir, name);
      if (!fs.existsSync(file)) throw new Error(`no OBJ file ${name} in the lesson`);
      const counts = {};
      for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
        const word = line.trim().split(/\s+/)[0];
        if (word && !word.startsWith('#')) counts[word] = (counts[word] || 0) + 1;
      }
      return { kind: 'obj', value: counts };
    }
    if (/^[A-Za-z0-9_-]+\.tsv$/.test(name)) {
      // A table of measurements (lesson 19's scaling.tsv): rows, and per column its
      // smallest and largest number.
      const file = path.join(this.dir, name);
      if (!fs.existsSync(file)) throw new Error(`no table ${name} in the lesson`);
      const rows = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.trim()).map((l) => l.split('\t').map((c) => (/^-?\d+(\.\d+)?$/.test(c) ? Number(c) : c)));
      const width = Math.max(...rows.map((r) => r.length));
      const column = (k) => rows.map((r) => r[k]).filter((v) => typeof v === 'number');
      const min = [], max = [];
      for (let k = 0; k < width; k++) {
        const c = column(k);
        min.push(c.length ? Math.min(...c) : null);
        max.push(c.length ? Math.max(...c) : null);
      }
      return { kind: 'tsv', value: { rows, min, max } };
    }
    throw new Error(`unknown source "${name}" (a trace of the lesson, stats-NAME, FILE.obj or FILE.tsv)`);
  }
}

/* ---- the expression language ---- */

function tokenize(src) {
  const out = [];
  let k = 0;
  while (k < src.length) {
    const c = src[k];
    if (/\s/.test(c)) { k++; continue; }
    // "*>" is the whole trace in a selector, not a product.
    if ((',()+-*/'.includes(c) || c === MINUS) && src.slice(k, k + 2) !== '*>') { out.push({ op: c === MINUS ? '-' : c }); k++; continue; }
    // A reference or a selector runs up to the next operator outside brackets; a
    // function name is a word directly followed by "(".
    const fn = /^(count|min|max|sum|distinct|list|shared|positions)\(/.exec(src.slice(k));
    if (fn) { out.push({ fn: fn[1] }); k += fn[1].length; continue; }
    let j = k, depth = 0;
    while (j < src.length) {
      const d = src[j];
      if (d === '[') depth++;
      else if (d === ']') depth--;
      else if (depth === 0 && (/\s/.test(d) || ',()+*/'.includes(d) || d === MINUS) && !(d === '*' && src[j + 1] === '>')) break;
      // '-' inside names (slugs, stats-bvh, kinds) is part of the word; as an operator it
      // must stand apart: "a - b".
      j++;
    }
    const word = src.slice(k, j);
    if (/^\d+(\.\d+)?$/.test(word)) out.push({ num: Number(word) });
    else out.push({ word });
    k = j;
  }
  return out;
}

function formatNumber(v, fmt, lang) {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`not a finite number: ${JSON.stringify(v)}`);
  let s;
  if (fmt === 'pow10') {
    const e = Math.round(Math.log10(Math.abs(v)));
    if (v <= 0 || Math.abs(v / Math.pow(10, e) - 1) > 1e-12) throw new Error(`${v} is not a power of ten`);
    return '10' + String(e).split('').map((ch) => SUPERSCRIPT[ch]).join('');
  }
  let m;
  if (fmt === undefined || fmt === '' || fmt === 'n') {
    if (!Number.isInteger(v)) throw new Error(`${v} is not an integer: give a format such as :.2`);
    s = String(Math.abs(v));
    if (fmt === 'n') s = s.replace(/\B(?=(\d{3})+(?!\d))/g, lang === 'pt' ? '\u00a0' : ',');
  } else if ((m = /^\.(\d)f?$/.exec(fmt))) {
    s = Math.abs(v).toFixed(Number(m[1]));
  } else if ((m = /^\.(\d)g$/.exec(fmt))) {
    const digits = Number(m[1]);
    if (v === 0) s = '0';
    else {
      const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(Math.abs(v))));
      s = Math.abs(Number(v.toPrecision(digits))).toFixed(decimals);
      // As printf's %g: no trailing zeros ("9", not "9.00").
      if (s.includes('.')) s = s.replace(/\.?0+$/, '');
    }
  } else throw new Error(`unknown format ":${fmt}"`);
  if (lang === 'pt') s = s.replace('.', ',');
  // No "−0,00": a value that rounds to zero has no sign.
  const negative = v < 0 && /[1-9]/.test(s);
  return (negative ? MINUS : '') + s;
}

function formatValue(v, fmt, lang) {
  if (Array.isArray(v)) return '(' + v.map((x) => formatValue(x, fmt, lang)).join(lang === 'pt' ? '; ' : ', ') + ')';
  if (v === 'inf' || v === Infinity) return '\u221e';
  if (v === '-inf' || v === -Infinity) return MINUS + '\u221e';
  if (typeof v === 'string') return v;
  if (typeof v === 'boolean') return String(v);
  return formatNumber(v, fmt, lang);
}

class Evaluator {
  constructor(sources, defaultSource) {
    this.sources = sources;
    this.defaultSource = defaultSource;
  }
  split(word) {
    const at = word.indexOf('@');
    if (at < 0) {
      if (!this.defaultSource) throw new Error(`"${word}" needs a source (NAME@...): this string belongs to no trace`);
      return { src: this.sources.source(this.defaultSource), rest: word };
    }
    return { src: this.sources.source(word.slice(0, at)), rest: word.slice(at + 1) };
  }
  walk(value, parts, word) {
    for (const p of parts) {
      if (value === null || value === undefined || typeof value !== 'object') throw new Error(`"${word}": no field ${p}`);
      if (Array.isArray(value)) {
        if (p === 'length') { value = value.length; continue; }
        if (!/^\d+$/.test(p) || Number(p) >= value.length) throw new Error(`"${word}": no element ${p}`);
        value = value[Number(p)];
      } else {
        if (!Object.prototype.hasOwnProperty.call(value, p)) throw new Error(`"${word}": no field ${p}`);
        value = value[p];
      }
    }
    return value;
  }
  ref(word) {
    // In an assert: 'text' is a string; null, true and false are themselves.
    if (/^'[^']*'$/.test(word)) return word.slice(1, -1);
    if (word === 'null') return null;
    if (word === 'true' || word === 'false') return word === 'true';
    const { src, rest } = this.split(word);
    const parts = rest.split('.');
    if (src.kind === 'trace' && /^\d+$/.test(parts[0])) {
      const step = src.value.byId.get(Number(parts[0]));
      if (!step) throw new Error(`"${word}": no step ${parts[0]}`);
      return this.walk(step, parts.slice(1), word);
    }
    return this.walk(src.kind === 'trace' ? src.value.trace : src.value, parts, word);
  }
  select(word) {
    const bar = word.indexOf('|');
    const selector = bar < 0 ? word : word.slice(0, bar);
    const field = bar < 0 ? null : word.slice(bar + 1);
    const { src, rest } = this.split(selector);
    if (src.kind !== 'trace') throw new Error(`"${word}": a selector needs a trace`);
    const m = /^(\*|\d+)>([A-Za-z0-9_.]+)((?:\[[A-Za-z0-9_]+=[^\]]*\])*)$/.exec(rest);
    if (!m) throw new Error(`"${word}": a selector is ROOT>KIND[field=value]...`);
    const filters = [...m[3].matchAll(/\[([A-Za-z0-9_]+)=([^\]]*)\]/g)].map((f) => [f[1], f[2]]);
    const t = src.value, found = [];
    if (m[1] !== '*' && !t.byId.has(Number(m[1]))) throw new Error(`"${word}": no step ${m[1]}`);
    const visit = (id) => {
      for (const s of t.children.get(id) || []) {
        if (s.kind === m[2] && filters.every(([k, v]) => String(s[k]) === v)) found.push(s);
        visit(s.id);
      }
    };
    visit(m[1] === '*' ? '*' : Number(m[1]));
    if (field === null) return { steps: found, values: null };
    return { steps: found, values: found.map((s) => this.walk(s, field.split('.'), word)) };
  }
  /* expr := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*; unary := '-' unary | atom */
  parse(tokens) {
    let k = 0;
    const peek = () => tokens[k];
    const expect = (op) => {
      if (!tokens[k] || tokens[k].op !== op) throw new Error(`expected "${op}"`);
      k++;
    };
    const atom = () => {
      const tok = tokens[k++];
      if (!tok) throw new Error('an expression ends too early');
      if (tok.num !== undefined) return tok.num;
      if (tok.op === '(') { const v = expr(); expect(')'); return v; }
      if (tok.fn === 'positions') {
        // positions(REF[field=value]): the places, counted from 1 as a student counts,
        // of the elements of the array REF that pass the filters ("edges 5, 6 and 7").
        expect('(');
        const arg = tokens[k++];
        expect(')');
        const m = arg && arg.word !== undefined && /^([^[\]]+)((?:\[[A-Za-z0-9_]+=[^\]]*\])*)$/.exec(arg.word);
        if (!m) throw new Error('positions() takes REF[field=value]...');
        const arr = this.ref(m[1]);
        if (!Array.isArray(arr)) throw new Error(`positions(): "${m[1]}" is not a list`);
        const filters = [...m[2].matchAll(/\[([A-Za-z0-9_]+)=([^\]]*)\]/g)].map((f) => [f[1], f[2]]);
        const out = [];
        arr.forEach((e, i) => { if (filters.every(([f, v]) => e && String(e[f]) === v)) out.push(i + 1); });
        return { list: out };
      }
      if (tok.fn === 'shared') {
        // shared(A|f, B|f): how many different values of A's field are also B's.
        expect('(');
        const a = tokens[k++];
        expect(',');
        const b = tokens[k++];
        expect(')');
        if (!a || a.word === undefined || !b || b.word === undefined) throw new Error('shared() takes two selectors');
        const va = this.select(a.word).values, vb = this.select(b.word).values;
        if (va === null || vb === null) throw new Error('shared() takes SELECTOR|field twice');
        const inB = new Set(vb.map((v) => JSON.stringify(v)));
        return new Set(va.map((v) => JSON.stringify(v)).filter((v) => inB.has(v))).size;
      }
      if (tok.fn) {
        expect('(');
        const arg = tokens[k++];
        if (!arg || arg.word === undefined) throw new Error(`${tok.fn}() takes a selector`);
        expect(')');
        const sel = this.select(arg.word);
        if (tok.fn === 'count') {
          if (sel.values !== null) throw new Error('count() takes a selector without |field');
          return sel.steps.length;
        }
        if (sel.values === null) throw new Error(`${tok.fn}() takes SELECTOR|field`);
        if (tok.fn === 'list') return { list: sel.values };
        if (tok.fn === 'distinct') return new Set(sel.values.map((v) => JSON.stringify(v))).size;
        if (sel.values.length === 0) throw new Error(`${tok.fn}() of no steps`);
        const nums = sel.values.map(Number);
        if (tok.fn === 'sum') return nums.reduce((a, b) => a + b, 0);
        return tok.fn === 'min' ? Math.min(...nums) : Math.max(...nums);
      }
      if (tok.word !== undefined) return this.ref(tok.word);
      throw new Error(`unexpected "${tok.op}"`);
    };
    const unary = () => {
      if (peek() && peek().op === '-') { k++; return -num(unary()); }
      return atom();
    };
    const num = (v) => {
      if (typeof v !== 'number') throw new Error('arithmetic on something that is not a number');
      return v;
    };
    const term = () => {
      let v = unary();
      while (peek() && (peek().op === '*' || peek().op === '/')) {
        const op = tokens[k++].op, w = num(unary());
        v = op === '*' ? num(v) * w : num(v) / w;
      }
      return v;
    };
    const expr = () => {
      let v = term();
      while (peek() && (peek().op === '+' || peek().op === '-')) {
        const op = tokens[k++].op, w = num(term());
        v = op === '+' ? num(v) + w : num(v) - w;
      }
      return v;
    };
    const v = expr();
    if (k !== tokens.length) throw new Error('unexpected text after the expression');
    return v;
  }
  evaluate(body) {
    // FORMAT is what follows the last ':' outside brackets, when it looks like one.
    const m = /^(.*?):(\.\d[fg]?|pow10|n)$/s.exec(body);
    const src = m ? m[1] : body, fmt = m ? m[2] : undefined;
    return { value: this.parse(tokenize(src)), fmt };
  }
}

/* Fills every {…} of one string in one language; "{{" and "}}" are literal braces.
 * Throws an Error naming the placeholder when one cannot be filled. */
function fill(str, lang, sources, defaultSource) {
  const ev = new Evaluator(sources, defaultSource);
  return String(str).replace(/\{\{|\}\}|\{([^{}]*)\}/g, (all, body) => {
    if (all === '{{') return '{';
    if (all === '}}') return '}';
    try {
      const { value, fmt } = ev.evaluate(body);
      if (value && value.list) return value.list.flat().map((x) => formatValue(x, fmt, lang)).join(', ');
      return formatValue(value, fmt, lang);
    } catch (e) {
      throw new Error(`{${body}}: ${e.message}`);
    }
  });
}

/* A {pt, en} object (or a list of paragraphs per language, or a plain string) with every
 * placeholder filled; `where` names it in error messages. */
function fillLang(obj, sources, defaultSource, where) {
  if (obj === null || obj === undefined) return obj;
  const one = (s, lang) => {
    try { return fill(s, lang, sources, defaultSource); }
    catch (e) { throw new Error(`${where}.${lang}: ${e.message}`); }
  };
  const each = (v, lang) => (Array.isArray(v) ? v.map((s) => one(s, lang)) : one(v, lang));
  if (typeof obj === 'string') return one(obj, 'en');
  const out = {};
  for (const lang of Object.keys(obj)) out[lang] = each(obj[lang], lang);
  return out;
}

/* The default source of an image caption: heatmap-NAME.png reads stats-NAME.json. */
function imageSource(dir, file) {
  const m = /^heatmap-(.+)\.png$/.exec(file || '');
  return m && fs.existsSync(path.join(dir, `stats-${m[1]}.json`)) ? `stats-${m[1]}` : null;
}

/* Removes every placeholder (for the test that looks for numbers left outside them). */
function strip(str) {
  return String(str).replace(/\{\{|\}\}|\{[^{}]*\}/g, (all) => (all === '{{' ? '{' : all === '}}' ? '}' : '\u2039\u203a'));
}

module.exports = { LessonSources, fill, fillLang, imageSource, strip, slugOf, traceKey, formatValue };

/* The claims a caption makes in words ("the primary ray tests no triangle", "the right
 * face has the largest t"), written beside it as "asserts": ["count(1>triangle.edges) = 0",
 * "4.faces.2.t > 4.faces.0.t"]: each is EXPR OP EXPR (OP one of = ≠ < ≤ > ≥, or != <= >=)
 * over the same expressions as the placeholders. Returns the claims that do not hold. */
const OPS = { '=': (a, b) => a === b, '\u2260': (a, b) => a !== b, '!=': (a, b) => a !== b, '<': (a, b) => a < b,
  '\u2264': (a, b) => a <= b, '<=': (a, b) => a <= b, '>': (a, b) => a > b, '\u2265': (a, b) => a >= b, '>=': (a, b) => a >= b };
function failedAsserts(asserts, sources, defaultSource) {
  const ev = new Evaluator(sources, defaultSource);
  const bad = [];
  for (const claim of asserts || []) {
    const m = /^(.*?)\s(!=|<=|>=|=|\u2260|<|\u2264|>|\u2265)\s(.*)$/.exec(claim);
    if (!m) { bad.push(`"${claim}": not EXPR OP EXPR`); continue; }
    let a, b;
    try {
      a = ev.parse(tokenize(m[1]));
      b = ev.parse(tokenize(m[3]));
    } catch (e) { bad.push(`"${claim}": ${e.message}`); continue; }
    const val = (v) => (typeof v === 'boolean' || typeof v === 'number' ? v : v === 'true' ? true : v === 'false' ? false : v);
    if (!OPS[m[2]](val(a), val(b))) bad.push(`"${claim}" does not hold (${JSON.stringify(a)} ${m[2]} ${JSON.stringify(b)})`);
  }
  return bad;
}

/* One lesson with every placeholder filled: its title, text and asides (no default source),
 * each trace's caption (its own trace) and each image's caption (its stats file).
 * `traces` maps each trace entry's name to the parsed trace; `captions` is keyed by traceKey. */
function fillLesson(dir, meta, traces) {
  const sources = new LessonSources(dir);
  for (const [name, trace] of traces) sources.addTrace(traceKey(name), trace);
  const lesson = path.basename(dir);
  (meta.traces || []).forEach((t, k) => {
    const bad = failedAsserts(t.asserts, sources, traceKey(t.name));
    if (bad.length) throw new Error(`${lesson}/lesson.json: traces[${k}].asserts: ${bad.join('; ')}`);
  });
  return {
    title: fillLang(meta.title, sources, null, `${lesson}/lesson.json: title`),
    text: fillLang(meta.text, sources, null, `${lesson}/lesson.json: text`),
    asides: fillLang(meta.asides, sources, null, `${lesson}/lesson.json: asides`),
    captions: new Map((meta.traces || []).map((t, k) =>
      [traceKey(t.name), fillLang(t.caption || null, sources, traceKey(t.name), `${lesson}/lesson.json: traces[${k}].caption`)])),
    images: (meta.images || []).map((img, k) => ({ file: img.file,
      caption: fillLang(img.caption || null, sources, imageSource(dir, img.file), `${lesson}/lesson.json: images[${k}].caption`) }))
  };
}
module.exports.fillLesson = fillLesson;
module.exports.failedAsserts = failedAsserts;
