// notes.test.js: every pitfall note has its title and its body in both languages, and the
// body the viewer writes (RS.i18n.noteText, from the note's values) quotes the numbers the
// recorder's own English text quotes, which are the code's (tests/test_trace.c checks the
// values against the step's fields). No browser: the viewer's texts as the page loads them.
//
// The notes read: every note of the lesson traces in traces/ and, after `make test-c`, of
// the traces the C tests dump into build/test-traces/ (the rarer pitfalls: a grazing ray,
// a disc's rim, a ray along a plane). The note ids: every rs_step_note call in src/.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const { loadViewer } = require('./i18n_util.js');

const root = path.resolve(__dirname, '..', '..');
const { RS } = loadViewer();
const I = RS.i18n;

/* Every C file under src/, and the note ids its rs_step_note calls name (the id is the
 * call's second argument, a string literal, possibly on the next line). */
function sourceFiles(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sourceFiles(path.join(dir, e.name)) : e.name.endsWith('.c') ? [path.join(dir, e.name)] : []);
}
function noteIdsInSource() {
  const ids = new Set(), cases = new Set();
  for (const f of sourceFiles(path.join(root, 'src'))) {
    const text = fs.readFileSync(f, 'utf8');
    if (f.endsWith(path.join('src', 'trace.c'))) continue;   /* the definition */
    for (const m of text.matchAll(/rs_step_note\(\s*[\w>.-]+,\s*"([^"]+)"/g)) ids.add(m[1]);
    for (const m of text.matchAll(/rs_note_str\([^;]*?"case",\s*([^;]*?)\);/gs)) {
      for (const lit of m[1].matchAll(/"([a-z_]+)"/g)) cases.add(lit[1]);
    }
  }
  return { ids: [...ids].sort(), cases: [...cases].sort() };
}

/* [{file, step, note}] of every note in the traces at hand. */
function tracesNotes() {
  const dirs = [path.join(root, 'traces'), path.join(root, 'build', 'test-traces')];
  const out = [];
  for (const dir of dirs) {
    if (!fs.existsSync(dir)) continue;
    for (const f of fs.readdirSync(dir).filter((n) => n.endsWith('.json')).sort()) {
      const trace = JSON.parse(fs.readFileSync(path.join(dir, f), 'utf8'));
      const walk = (steps) => {
        for (const step of steps || []) {
          for (const note of step.notes || []) out.push({ file: f, trace, step, note });
          /* --accel all nests whole traces inside accel.run steps. */
          if (Array.isArray(step.steps)) walk(step.steps);
        }
      };
      walk(trace.steps);
    }
  }
  return out;
}

/* The numbers of a text as JavaScript numbers: "−2,93937" and "1,09×10⁻¹⁵" as the viewer
 * writes them, "-2.93937" and "1.09e-15" as C's printf does. */
const SUP = { '⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8', '⁹': '9', '⁻': '-' };
function numbersOf(text, decimalComma) {
  const s = String(text).replace(/−/g, '-');
  const re = decimalComma ? /-?\d+(?:,\d+)?(?:×10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?/g : /-?\d+(?:\.\d+)?(?:e[-+]?\d+|×10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?/g;
  return [...s.matchAll(re)].map((m) => {
    const [mant, exp] = m[0].split('×10');
    const x = Number(decimalComma ? mant.replace(',', '.') : mant);
    return exp ? x * Math.pow(10, Number(exp.split('').map((c) => SUP[c]).join(''))) : x;
  });
}
/* a and b agree to the digits either shows (6 significant digits at the least). */
function agree(a, b) { return a === b || Math.abs(a - b) <= 5e-6 * Math.max(Math.abs(a), Math.abs(b)); }

test('every note id in src/ has a title and a body in both languages', () => {
  const { ids, cases } = noteIdsInSource();
  assert.ok(ids.length >= 15, `only ${ids.length} note ids found in src/: ${ids}`);
  const table = I.table(), keys = Object.keys(table), problems = [];
  for (const id of ids) {
    const title = table['note.' + id];
    if (!title || !title.pt || !title.en) problems.push(`note.${id}: no title in both languages`);
    const bodies = keys.filter((k) => k === `note.${id}.body` || k.startsWith(`note.${id}.body.`));
    if (!bodies.length) problems.push(`note.${id}.body: missing`);
    for (const k of bodies) for (const lang of ['pt', 'en']) if (!table[k][lang]) problems.push(`${k}: no ${lang}`);
  }
  /* Each case a recorder names has its template. */
  for (const c of cases) if (!keys.some((k) => /^note\..*\.body\./.test(k) && k.endsWith('.body.' + c))) problems.push(`case ${c}: no template`);
  /* Both languages of a template quote the same values. */
  for (const k of keys.filter((k) => /^note\..*\.body(\.|$)/.test(k))) {
    const names = (lang) => [...table[k][lang].matchAll(/\{([A-Za-z]\w*)(?::[^}]*)?\}/g)].map((m) => m[1]).sort().join(' ');
    if (names('pt') !== names('en')) problems.push(`${k}: pt quotes ${names('pt')}, en ${names('en')}`);
  }
  assert.deepStrictEqual(problems, []);
});

test('every note of the traces is written from its values, with the numbers of the recorder\'s text', () => {
  const all = tracesNotes();
  assert.ok(all.length >= 100, `only ${all.length} notes`);
  const ids = new Set(), problems = [];
  let compared = 0;
  for (const { file, trace, step, note } of all) {
    ids.add(note.id);
    const where = `${file} step ${step.id} ${note.id}`;
    const pt = I.noteText(note, step, trace, 'pt'), en = I.noteText(note, step, trace, 'en');
    if (!pt || !en) { problems.push(`${where}: no template for its values ${JSON.stringify(note.values)}`); continue; }
    const ptText = pt.map((p) => p.text).join(''), enText = en.map((p) => p.text).join('');
    /* Each number the page shows is one the recorder's text quotes, and in the same order:
     * the English sentence is the recorder's, number for number. */
    const fromC = numbersOf(note.text, false), shownEn = numbersOf(enText, false), shownPt = numbersOf(ptText, true);
    if (shownEn.length !== fromC.length || !shownEn.every((x, k) => agree(x, fromC[k]))) {
      problems.push(`${where}: the English body quotes ${shownEn} where the recorder wrote ${fromC}: ${enText}`);
    }
    /* The Portuguese quotes the same values (perhaps in another order), with the comma. */
    const sorted = (a) => a.slice().sort((x, y) => x - y);
    const sp = sorted(shownPt), se = sorted(shownEn);
    if (sp.length !== se.length || !sp.every((x, k) => agree(x, se[k]))) problems.push(`${where}: pt ${sp} ≠ en ${se}`);
    if (/\d\.\d/.test(ptText)) problems.push(`${where}: a decimal point in Portuguese: ${ptText}`);
    /* Each number's tooltip is the value at full precision. */
    for (const p of pt) if (p.full !== undefined && /\d\.\d/.test(p.full)) problems.push(`${where}: tooltip ${p.full}`);
    /* The English body is the recorder's sentence, word for word, once numbers are set aside. */
    const words = (s) => s.replace(/[’']/g, "'").replace(/−/g, '-').replace(/-?\d+(?:[.,]\d+)?(?:e[-+]?\d+|×10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?/g, '#');
    if (words(enText) !== words(note.text)) problems.push(`${where}:\n  viewer:   ${enText}\n  recorder: ${note.text}`);
    compared++;
  }
  assert.deepStrictEqual(problems.slice(0, 20), [], `${problems.length} problems`);
  console.log(`# ${compared} notes of ${ids.size} ids compared: ${[...ids].sort().join(' ')}`);
  assert.ok(compared >= 100);
  /* The lesson traces alone hold these; the C tests' add the rarer ones. */
  for (const id of ['ray.self_hit', 'sphere.t_ca_negative_inside', 'box.origin_inside', 'quadric.beyond_height',
    'triangle.back_facing', 'polygon.edges_would_fail', 'plane.parallel']) assert.ok(ids.has(id), id);
});

test('a note the viewer has no template or values for shows the recorder\'s text', () => {
  const step = { kind: 'sphere.geometric', t_ca: -2 };
  assert.strictEqual(I.noteText({ id: 'sphere.t_ca_negative_inside', text: 'x' }, step, {}, 'pt'), null, 'an older trace, without values');
  assert.strictEqual(I.noteText({ id: 'sphere.unknown', text: 'x', values: {} }, step, {}, 'pt'), null, 'a newer id');
  const body = I.noteText({ id: 'sphere.t_ca_negative_inside', text: 'x', values: { t_ca: -2.93937133518789, L2: 9, r2: 225 } }, step, {}, 'pt');
  const text = body.map((p) => p.text).join('');
  assert.ok(text.startsWith('t_ca = −2,93937 < 0, mas a origem está dentro da esfera (|L|² = 9 < r² = 225)'), text);
  assert.deepStrictEqual(Array.from(body.filter((p) => p.full), (p) => p.full), ['-2,93937133518789', '9', '225']);
  /* scene.closest's self-hit (src/accel/accel.c) carries its t and ε like every note; an
   * older trace's, without them, shows the recorder's text. */
  const closest = I.noteText({ id: 'ray.self_hit', text: 'x', values: { case: 'rejected', t: -1.09e-15, epsilon: 1e-6 } }, { kind: 'scene.closest', t: -1.09e-15 }, { epsilon: 1e-6 }, 'pt');
  assert.strictEqual(closest.map((p) => p.text).join(''), 't = −1,09×10⁻¹⁵ ≈ 0 é rejeitado (t ≤ ε = 1×10⁻⁶): um raio que sai de uma superfície não pode acertar essa mesma superfície na sua própria origem.');
  assert.strictEqual(I.noteText({ id: 'ray.self_hit', text: 'x' }, { kind: 'scene.closest', t: -1.09e-15 }, { epsilon: 1e-6 }, 'pt'), null, 'an older trace');
});

/* The English body is the recorder's sentence for every call in src/, the ones no trace at
 * hand holds included (a far eye's cancellation, a ray along a plane, a needle's tip): its
 * format with each conversion (%.6g, %s) and each placeholder ({t:.6}) set aside. A format
 * whose %s are words the templates spell out per case (quadric.beyond_height's "double
 * cone") is compared in the traces instead, by the test above. */
test('every English note body is the recorder\'s sentence, call by call', () => {
  const table = I.table(), problems = [];
  const norm = (s) => s.replace(/[’']/g, "'").replace(/\{[^}]*\}/g, '#').replace(/%[-+ 0#]*\d*(?:\.\d+)?[a-z]+/g, '#');
  const inTraces = new Set(tracesNotes().map((n) => n.note.id));
  let calls = 0;
  for (const f of sourceFiles(path.join(root, 'src'))) {
    if (f.endsWith(path.join('src', 'trace.c'))) continue;
    const text = fs.readFileSync(f, 'utf8');
    for (const m of text.matchAll(/rs_step_note\(\s*[\w>.-]+,\s*"([^"]+)",\s*((?:"(?:[^"\\]|\\.)*"\s*)+)/g)) {
      calls++;
      const id = m[1];
      const format = [...m[2].matchAll(/"((?:[^"\\]|\\.)*)"/g)].map((x) => x[1]).join('').replace(/\\"/g, '"');
      const bodies = Object.keys(table).filter((k) => k === `note.${id}.body` || k.startsWith(`note.${id}.body.`));
      if (bodies.some((k) => norm(table[k].en) === norm(format))) continue;
      if (inTraces.has(id) && /%s/.test(format)) continue;
      problems.push(`${path.relative(root, f)} ${id}:\n  recorder:  ${norm(format)}\n  templates: ${bodies.map((k) => norm(table[k].en)).join('\n             ')}`);
    }
  }
  assert.ok(calls >= 20, `${calls} rs_step_note calls found`);
  assert.deepStrictEqual(problems, []);
});
