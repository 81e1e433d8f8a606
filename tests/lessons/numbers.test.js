// Every number a lesson states about a trace or a cost comes from that trace or from the
// lesson's stats files: it is a placeholder ({2.alpha:.2}, {stats-bvh@primitive_tests_per_ray:.3},
// filled by lessons/make_traces.js), never a number typed by hand that the next change to the
// code leaves behind. What may stay literal is this short, explicit list:
//
//   - lesson numbers ("lição 05", "lessons 14 and 15") and years in parentheses ("(1987)");
//   - the value of a command-line option that the lesson's traces are made with
//     ("--grid-res 2,1,2" when a trace of the lesson passes exactly that);
//   - counts of the scene's own objects of 10 or more ("40 marbles", "2304 triangles"),
//     as the lesson's traces list them (objects, objects of one type, an object's primitives,
//     all primitives);
//   - 0 and 1 anywhere in the lesson text (not in captions);
//   - the constants of a formula, inside it (a digit next to an operator, or in a
//     parenthesised list): 0, 0.5, 1, 2, 3 and 4 ("(i + 0,5)/W", "b² − 4c", "N = (0, 1, 0)");
//     but in a caption, which is about one trace, a number stated as a value (right after
//     = ≈ < > ≤ ≥) may only be the bound 0 or 1 ("α + β > 1").
//
// Digits that belong to a name are not numbers: P0, t0, T1, N1, 2D, 3D-DDA, 4x3.
// Number words in captions ("three tests", "dois nós") must be placeholders too; the few
// that state a property of the method rather than of the trace are listed in WORD_PHRASES.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const { fillLesson, strip } = require('../../lessons/placeholders.js');
const { lessons, strings } = require('./lesson_util.js');

const FORMULA_CONSTANTS = [0, 0.5, 1, 2, 3, 4];
const CAPTION_BOUNDS = [0, 1];
const SCENE_COUNT_MIN = 10;
const NUMBER_WORDS = {
  pt: ['dois', 'duas', 'três', 'quatro', 'cinco', 'seis', 'sete', 'oito', 'nove', 'dez', 'onze', 'doze', 'treze',
    'vinte', 'trinta', 'cem', 'cento', 'centenas', 'mil', 'dezenas', 'ambos', 'ambas'],
  en: ['two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten', 'eleven', 'twelve', 'thirteen',
    'twenty', 'thirty', 'hundred', 'hundreds', 'thousand', 'dozen', 'dozens', 'both']
};
/* Number words in captions that state a property of the method, not a count read off the
 * trace (a triangle has three sides and three dot products whatever the trace). */
const WORD_PHRASES = ['três dot', 'three dots', 'três lados', 'three sides', 'os dois lados', 'both sides', 'as duas pontas', 'ambas as pontas'];
const FORMULA_CHARS = '+\u2212-\u00d7\u00b7/()=\u2248<>\u2264\u2265^\u221a\u00b1*[]|\u00b2';

const NUMBER = /(?<![\p{L}\p{N}_'′.,\u2039])\d+(?:[.,]\d+)*(?![\p{L}_\u203a])/gu;

/* The counts of the scene's own objects that a lesson may state as literals. */
function sceneCounts(traces) {
  const counts = new Set();
  for (const [, tr] of traces) {
    const objects = tr.objects || [];
    counts.add(objects.length);
    const byType = {};
    let prims = 0;
    for (const o of objects) {
      byType[o.type] = (byType[o.type] || 0) + 1;
      counts.add(o.n_prims);
      prims += o.n_prims;
    }
    Object.values(byType).forEach((n) => counts.add(n));
    counts.add(prims);
  }
  return new Set([...counts].filter((n) => n >= SCENE_COUNT_MIN));
}

/* The option values the lesson's traces are made with: "--grid-res 2,1,2", "--size 4x3". */
function optionValues(meta) {
  const out = new Set();
  for (const t of meta.traces || []) {
    const a = t.args || [];
    for (let k = 0; k + 1 < a.length; k++) if (a[k].startsWith('--')) out.add(`${a[k]} ${a[k + 1]}`);
  }
  return out;
}

/* Blanks what may stay literal by its context (lesson numbers, years, option values);
 * returns the text with those digits replaced by '#', or throws for an option value the
 * lesson's traces do not use. */
function blankContexts(text, meta) {
  const hide = (s) => s.replace(/\d/g, '#');
  text = text.replace(/\b(lição|lições|lessons?)\s+\d\d(?:(?:\s*,\s*|\s+(?:e|and|a|to)\s+|\s*[–-]\s*)\d\d)*/gi, hide);
  text = text.replace(/\((1[89]|20)\d\d\)/g, hide);
  const options = optionValues(meta);
  text = text.replace(/--[a-z][a-z-]*\s+([^\s,;)]+(?:,[^\s,;)]+)*)/g, (all, value) => {
    if (!/\d/.test(value)) return all;
    const key = all.replace(/\s+/, ' ');
    if (!options.has(key)) throw new Error(`"${key}": no trace of the lesson is made with this option value`);
    return hide(all);
  });
  return text;
}

/* Is the number at `index` (of length `len`) inside a formula: next to an operator, or in
 * a parenthesised list? */
function inFormula(text, index, len) {
  let before = index - 1, after = index + len;
  while (before >= 0 && text[before] === ' ') before--;
  while (after < text.length && text[after] === ' ') after++;
  let depth = 0;
  for (let k = 0; k < index; k++) {
    if (text[k] === '(') depth++;
    else if (text[k] === ')') depth = Math.max(0, depth - 1);
  }
  const chars = depth > 0 ? FORMULA_CHARS + ',;' : FORMULA_CHARS;
  return (before >= 0 && chars.includes(text[before])) || (after < text.length && chars.includes(text[after]));
}

/* The literal numbers of one string that are not allowed, as messages. */
function strayNumbers(s, meta, counts) {
  // An object's name is the scene's label ("marble 9" is scene.json's own), not a value.
  if (s.role === 'name') return [];
  const bad = [];
  let text;
  try { text = blankContexts(strip(s.text), meta); }
  catch (e) { return [e.message]; }
  for (const m of text.matchAll(NUMBER)) {
    const value = Number(m[0].replace(',', '.'));
    // In a caption, a number right after = ≈ < > ≤ ≥ is a value of the trace: only the
    // bounds 0 and 1 may be written there ("α + β > 1").
    const stated = s.role === 'caption' && /[=\u2248<>\u2264\u2265]\s*[\u2212-]?$/.test(text.slice(0, m.index));
    const constants = stated ? CAPTION_BOUNDS : FORMULA_CONSTANTS;
    if (/^\d+$/.test(m[0]) && counts.has(value)) continue;
    // In the lesson text (about the method, not a trace) 0 and 1 are plain mathematics
    // ("entre 0 e height", "‖N‖ = 1").
    if (s.role === 'text' && (m[0] === '0' || m[0] === '1')) continue;
    if (!/[.,]\d+[.,]/.test(m[0]) && constants.includes(value) && inFormula(text, m.index, m[0].length)) continue;
    bad.push(`"${m[0]}" in …${text.slice(Math.max(0, m.index - 30), m.index + m[0].length + 20)}…`);
  }
  if (s.role === 'caption') {
    let words = text.toLowerCase();
    for (const p of WORD_PHRASES) words = words.split(p).join(' ');
    for (const w of NUMBER_WORDS[s.lang] || []) {
      const re = new RegExp(`(?<![\\p{L}])${w}(?![\\p{L}])`, 'u');
      if (re.test(words)) bad.push(`the number word "${w}": write a placeholder`);
    }
  }
  return bad;
}

module.exports = { strayNumbers, sceneCounts };

test('every lesson fills all its placeholders from its committed traces and stats files', () => {
  for (const l of lessons()) assert.doesNotThrow(() => fillLesson(l.dir, l.meta, l.traces), `${l.name}`);
});

test('no lesson states a number about a trace that is not a placeholder', () => {
  const problems = [];
  for (const l of lessons()) {
    const counts = sceneCounts(l.traces);
    for (const s of strings(l.meta)) {
      for (const msg of strayNumbers(s, l.meta, counts)) problems.push(`${l.name}/lesson.json ${s.where}: ${msg}`);
    }
  }
  assert.deepStrictEqual(problems, []);
});

test('the checker itself: what it lets through and what it stops', () => {
  const meta = { traces: [{ name: 'coarse', args: ['--grid-res', '2,1,2'] }] };
  const counts = new Set([40, 2304]);
  const text = (t) => strayNumbers({ role: 'text', lang: 'pt', text: t }, meta, counts);
  const caption = (t) => strayNumbers({ role: 'caption', lang: 'pt', text: t }, meta, counts);
  assert.deepStrictEqual(text('P = P1 + ((i + 0,5)/W)(P2 − P1), b² − 4c, N = (0, 1, 0), lição 05, lições 14 e 15, (1987)'), []);
  assert.deepStrictEqual(text('os 40 berlindes, 2304 triângulos, --grid-res 2,1,2, P0, t0, 3D-DDA, 4x3'), []);
  assert.deepStrictEqual(caption('t ≈ {2.t:.2}, α + β > 1'), []);
  assert.strictEqual(caption('t ≈ 7,85').length, 1, 'a typed-in decimal');
  assert.strictEqual(caption('testa 2 primitivas').length, 1, 'a small count outside a formula');
  assert.strictEqual(caption('d = 2').length, 1, 'a caption may not use 2 even in a formula');
  assert.strictEqual(text('cerca de 12 planos').length, 1);
  assert.deepStrictEqual(text('entre 0 e height, ‖N‖ = 1'), []);
  assert.strictEqual(caption('limitado a 1 no PNG').length, 1, 'a bare 1 in a caption');
  assert.strictEqual(text('2.253 testes').length, 1);
  assert.strictEqual(caption('testa três primitivas').length, 1, 'a number word');
  assert.deepStrictEqual(caption('os três dot positivos'), [], 'a property of the method');
  assert.strictEqual(text('--grid-res 4,4,4').length, 1, 'an option value no trace uses');
  assert.strictEqual(text('{hit.t:.2} e 41 testes').length, 1);
});

test('every cost a cost map states comes from that map\'s own stats file', () => {
  const problems = [];
  for (const l of lessons()) {
    (l.meta.images || []).forEach((img, k) => {
      const m = /^heatmap-(.+)\.png$/.exec(img.file || '');
      if (!m) return;
      for (const lang of ['pt', 'en']) {
        const text = (img.caption || {})[lang] || '';
        const holders = text.match(/\{[^{}]*\}/g) || [];
        // A cost map's caption states its per-ray costs, read from stats-NAME.json (the
        // default source of its placeholders), not from another file or a trace.
        if (!holders.some((h) => /primitive_tests_per_ray/.test(h))) problems.push(`${l.name} images[${k}].${lang}: no tests per ray from stats-${m[1]}.json`);
        for (const h of holders) {
          const named = /([A-Za-z0-9_.-]+)@/.exec(h);
          if (/per_ray/.test(h) && named && named[1] !== `stats-${m[1]}`) problems.push(`${l.name} images[${k}].${lang}: ${h} reads ${named[1]}, not stats-${m[1]}`);
        }
      }
    });
  }
  assert.deepStrictEqual(problems, []);
});
