#!/usr/bin/env node
// make_traces.js: regenerates traces/ from the lessons (run by `make traces`).
//
// For every lessons/NN-name/lesson.json, each entry of its "traces" list becomes
// traces/NN-name.TRACE.json, written by `raystep trace` on the lesson's scene.json.
// traces/index.js then gathers them for the viewer, which cannot fetch files from
// file:// pages:
//
//   window.RS_TRACES = [ { lesson: "03-sphere-algebraic", title: {pt, en}, text: {pt: [..], en: [..]}, asides (optional),
//                          name: "centre", label: {pt, en} (optional), caption: {pt, en}, images: [{src, caption}] (optional),
//                          objectNames: {"teal ball": {pt, en}, ...} (optional),
//                          materialNames: {"teal": {pt, en}, ...} (optional),
//                          quiz: [{kind, question, step (optional)}] (optional: the instructors' questions),
//                          file: "03-sphere-algebraic.centre.json", trace: { ...the whole trace... } }, ... ];
//
//   node lessons/make_traces.js [--raystep PATH] [--out DIR]   writes DIR (default traces/)
//   node lessons/make_traces.js --check [--raystep PATH]       exits 1 when traces/ is out of date
//   node lessons/make_traces.js --list                         prints each trace's file and raystep
//                                                              arguments, tab-separated (for make bench)
//
// A trace entry is {name, pixel: [I, J], args, caption} for `raystep trace`, or
// {name, point: [X, Y, Z], args, caption} for `raystep locate` (point location).
// Its "name" is a string or {"pt": "centro", "en": "centre"}: the viewer shows it in the
// page's language (the index's "label"), while the English (or the string) stays its key:
// the file name, the index's "name", NAME@ in placeholders. The lesson's "objects" names
// its scene's objects in both languages, keyed by the name in scene.json:
//   "objects": {"teal ball": {"pt": "bola verde-azulada", "en": "teal ball"}, ...}
// Every named object of the scene must be there, and nothing else (the build stops
// otherwise); the trace keeps the scene's own names, and the viewer shows the page's
// language's (the index's "objectNames"). A scene of the user's own has no such map.
// Its "materials" does the same for the scene's materials (the keys of scene.json's
// "materials"), which the viewer names where it shows a step's material (shading):
//   "materials": {"teal": {"pt": "azul-esverdeado", "en": "teal"}, ...}
// with the same rule: every material of scene.json, and nothing else (the index's
// "materialNames").
// The lesson's "asides" ({pt: [..], en: [..]}, optional) are paragraphs of detail that the
// viewer shows collapsed under the text. A trace entry may carry "asserts": the claims its
// caption makes in words ("count(1>triangle.edges) = 0"), checked when the lesson is built.
//
// The lesson's "quiz" (optional) is the instructors' choice of questions for the viewer's
// quiz (#mode=quiz, viewer/quiz_questions.js); a trace it names is asked exactly those,
// a trace it does not name every question of every step:
//   "quiz": [{"trace": "centre", "kind": "sphere.algebraic", "question": "t0", "step": 2}, ...]
// "trace" is a trace's name (the English of a {pt, en} one), "kind" a step kind with
// questions and "question" one of its questions (RS.quiz.QUESTIONS: camera.ray P,
// sphere.algebraic sign t0, sphere.geometric exit, plane parallel t, triangle.edges first
// inside, triangle.barycentric alpha, scene.closest accepted, bounds.visit break, bvh.node
// first_child, grid.cell next_axis, octree.cell exit_face, bsp.node near_side far_visited,
// shade shadowed); "step" (optional) keeps it to that step of the trace, else every step
// of the kind asks it. Each entry must ask something on its trace (the build stops
// otherwise, naming the entry's JSON path); the index's "quiz" carries the trace's entries.
// A trace entry may name another scene file of its lesson folder ("scene": "pair.json"),
// for a trace that the lesson's own scene would make too big; "objects" and "materials"
// then name the objects and materials of every scene the lesson traces.
// The lesson's "compare" lists compared pairs, each {a, b, caption: {pt, en}}: two of its
// traces (by name) of the same pixel, which the viewer offers side by side, one click
// away (compare-view.js). Both must end on the same hit (the pairs show one question
// answered two ways): checked here with the viewer's own alignment (compare_align.js).
// The index's entry of trace a carries "compare": [{with: FILE of b, caption}].
//
// Every number a lesson string quotes from a trace or a stats file is a placeholder such as
// {2.alpha:.2} (step 2's alpha, two decimals, written per language), filled here from the
// traces just made (lessons/placeholders.js says the syntax); "{{" and "}}" are braces.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');
const { fillLesson, slugOf, traceKey } = require('./placeholders.js');
const QUIZ = require('../viewer/quiz_questions.js').quiz;

const root = path.resolve(__dirname, '..');

/* The index script for a list of entries; "</" is written "<\/" (and the two JSON-legal
 * line separators escaped) so the script can also be inlined into a page. */
function renderIndex(list) {
  const json = JSON.stringify(list).replace(/<\//g, '<\\/').replace(/\u2028/g, '\\u2028').replace(/\u2029/g, '\\u2029');
  return '// Generated by lessons/make_traces.js from lessons/*/lesson.json: do not edit.\n' +
    'window.RS_TRACES = ' + json + ';\n';
}
/* quizProblems and quizOf (below, hoisted) for tests/viewer/quiz_lessons.test.js. */
module.exports = { renderIndex, quizProblems, quizOf };
if (require.main !== module) return;

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const k = args.indexOf(name);
  return k >= 0 && k + 1 < args.length ? args[k + 1] : fallback;
};
const raystep = path.resolve(root, option('--raystep', 'build/raystep'));
const check = args.includes('--check');
const outDir = check ? fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-traces-')) : path.resolve(root, option('--out', 'traces'));

function lessons() {
  const dir = path.join(root, 'lessons');
  return fs.readdirSync(dir)
    .filter((name) => /^\d\d-/.test(name) && fs.existsSync(path.join(dir, name, 'lesson.json')))
    .sort()
    .map((name) => ({ name, meta: JSON.parse(fs.readFileSync(path.join(dir, name, 'lesson.json'), 'utf8')) }));
}

/* Every trace of every lesson: its file name and the raystep arguments that make it
 * (relative paths, run from the top folder: the trace's "scene" field is then the
 * same on every machine). */
function traceJobs() {
  const jobs = [];
  for (const { name, meta } of lessons()) {
    for (const t of meta.traces || []) {
      // File names from trace names (the English of a {pt, en} one): lower case, runs of
      // anything else become '-'.
      const slug = slugOf(t.name);
      const scene = path.posix.join('lessons', name, t.scene || 'scene.json');
      const where = t.point ? ['locate', scene, '--point', t.point.join(',')]
        : ['trace', scene, '--pixel', `${t.pixel[0]},${t.pixel[1]}`];
      jobs.push({ name, meta, t, file: `${name}.${slug}.json`, args: [...where, ...(t.args || [])] });
    }
  }
  return jobs;
}

if (args.includes('--list')) {
  for (const job of traceJobs()) console.log([job.file, ...job.args].join('\t'));
  process.exit(0);
}

/* What is wrong with a lesson's name maps against its scene, as messages: "objects"
 * against the scene's object names, "materials" against its materials' names. */
function mapProblems(field, map, names, what) {
  const bad = [];
  for (const n of names) if (!Object.prototype.hasOwnProperty.call(map || {}, n)) bad.push(`${field}: "${n}" (in scene.json) has no entry`);
  for (const [n, v] of Object.entries(map || {})) {
    if (!names.has(n)) bad.push(`${field}: "${n}" names no ${what} of scene.json`);
    else if (!v || typeof v.pt !== 'string' || typeof v.en !== 'string' || !v.pt || !v.en) bad.push(`${field}: "${n}" needs {"pt", "en"}`);
  }
  return bad;
}
function nameProblems(name, meta) {
  // The names of every scene the lesson traces: scene.json and any trace's own "scene".
  const files = new Set(['scene.json', ...(meta.traces || []).map((t) => t.scene).filter(Boolean)]);
  const objects = new Set(), materials = new Set();
  for (const f of files) {
    const scene = JSON.parse(fs.readFileSync(path.join(root, 'lessons', name, f), 'utf8'));
    for (const o of scene.objects || []) if (typeof o.name === 'string' && o.name !== '') objects.add(o.name);
    if (scene.materials && typeof scene.materials === 'object') for (const m of Object.keys(scene.materials)) materials.add(m);
  }
  const bad = mapProblems('objects', meta.objects, objects, 'object').concat(mapProblems('materials', meta.materials, materials, 'material'));
  for (const [k, t] of (meta.traces || []).entries()) {
    if (t.name && typeof t.name === 'object' && (typeof t.name.pt !== 'string' || typeof t.name.en !== 'string')) bad.push(`traces[${k}].name needs {"pt", "en"}`);
  }
  return bad;
}

/* What is wrong with a lesson's "quiz" (the instructors' questions), as messages with
 * their JSON paths; `traces` the lesson's [name, trace] pairs, just made. */
function quizProblems(meta, traces) {
  if (meta.quiz === undefined) return [];
  if (!Array.isArray(meta.quiz)) return ['quiz: must be a list of {"trace", "kind", "question"}'];
  const byName = new Map(traces), names = traces.map(([n]) => `"${n}"`).join(', ');
  const bad = [];
  meta.quiz.forEach((e, k) => {
    const at = `quiz[${k}]`;
    if (!e || typeof e !== 'object' || Array.isArray(e)) { bad.push(`${at}: must be {"trace", "kind", "question"}`); return; }
    for (const key of Object.keys(e)) if (!['trace', 'kind', 'question', 'step'].includes(key)) bad.push(`${at}.${key}: unknown field (trace, kind, question, step)`);
    const trace = byName.get(e.trace);
    const questions = Object.prototype.hasOwnProperty.call(QUIZ.QUESTIONS, e.kind) ? QUIZ.QUESTIONS[e.kind] : null;
    if (!trace) bad.push(`${at}.trace: ${JSON.stringify(e.trace)} names no trace of this lesson (${names})`);
    if (!questions) bad.push(`${at}.kind: ${JSON.stringify(e.kind)} is no step kind with questions (${Object.keys(QUIZ.QUESTIONS).join(', ')})`);
    else if (!questions.includes(e.question)) bad.push(`${at}.question: ${JSON.stringify(e.question)} is no question of ${e.kind} (${questions.join(', ')})`);
    if (e.step !== undefined && !(Number.isInteger(e.step) && e.step >= 0)) bad.push(`${at}.step: ${JSON.stringify(e.step)} is not a step number (0, 1, ...)`);
    if (bad.some((m) => m.startsWith(at))) return;
    const pick = { kind: e.kind, question: e.question, step: e.step };
    const asked = trace.steps.some((s, n) => QUIZ.chosenFor(trace, n, [pick]).length > 0);
    if (!asked) bad.push(`${at}: the trace "${e.trace}" has no ${e.kind} step${e.step !== undefined ? ` ${e.step}` : ''} that asks "${e.question}"` +
      (e.step !== undefined && trace.steps[e.step] ? ` (step ${e.step} is ${trace.steps[e.step].kind}` +
        `${QUIZ.questionsFor(trace, e.step).length ? ', asking ' + QUIZ.questionsFor(trace, e.step).map((q) => q.question).join(', ') : ''})` : ''));
  });
  return bad;
}
/* The index's "quiz" of one trace: its entries of the lesson's, without "trace". */
function quizOf(meta, name) {
  if (!Array.isArray(meta.quiz)) return undefined;
  const picks = meta.quiz.filter((e) => e.trace === name).map((e) => (e.step === undefined ? { kind: e.kind, question: e.question }
    : { kind: e.kind, question: e.question, step: e.step }));
  return picks.length ? picks : undefined;
}

/* ---- compared pairs (lesson.json "compare") ---- */

/* What is wrong with a lesson's pairs, before any trace is made. */
function pairProblems(meta) {
  const bad = [], byName = new Map((meta.traces || []).map((t) => [traceKey(t.name), t]));
  if (meta.compare === undefined) return bad;
  if (!Array.isArray(meta.compare)) return ['compare must be a list of {a, b, caption}'];
  meta.compare.forEach((p, k) => {
    const where = `compare[${k}]`;
    if (!p || typeof p !== 'object') { bad.push(`${where} must be {a, b, caption}`); return; }
    const a = byName.get(p.a), b = byName.get(p.b);
    if (!a) bad.push(`${where}.a: "${p.a}" names no trace of the lesson`);
    if (!b) bad.push(`${where}.b: "${p.b}" names no trace of the lesson`);
    if (a && a === b) bad.push(`${where}: a and b are the same trace`);
    if (a && b && (!a.pixel || !b.pixel || a.pixel.join() !== b.pixel.join() || (a.scene || '') !== (b.scene || '')))
      bad.push(`${where}: "${p.a}" and "${p.b}" must trace the same pixel of the same scene`);
    if (!p.caption || typeof p.caption.pt !== 'string' || typeof p.caption.en !== 'string' || !p.caption.pt || !p.caption.en)
      bad.push(`${where}.caption needs {"pt", "en"}`);
  });
  return bad;
}

/* After the traces are made: each pair ends on the same hit, by the viewer's alignment. */
function pairHitProblems(meta, traceOf) {
  const C = require('../viewer/compare_align.js').compare;
  return (meta.compare || []).flatMap((p, k) => {
    const res = C.align(C.side(traceOf(p.a)), C.side(traceOf(p.b)));
    return res.sameHit ? [] : [`compare[${k}]: "${p.a}" and "${p.b}" end on different hits`];
  });
}

/* The pairs whose first trace is t, for its entry of the index. */
function pairsOf(meta, t, fileOf) {
  const list = (meta.compare || []).filter((p) => p.a === traceKey(t.name))
    .map((p) => ({ with: fileOf(p.b), caption: { pt: p.caption.pt, en: p.caption.en } }));
  return list.length ? list : undefined;
}

function generate() {
  fs.mkdirSync(outDir, { recursive: true });
  const jobs = traceJobs(), parsed = new Map();
  for (const { t, file, args: command } of jobs) {
    execFileSync(raystep, [...command, '-o', path.join(outDir, file)], { cwd: root, stdio: ['ignore', 'inherit', 'inherit'] });
    parsed.set(file, { name: traceKey(t.name), trace: JSON.parse(fs.readFileSync(path.join(outDir, file), 'utf8')) });
  }
  // Each lesson's strings, with the numbers they quote filled from its traces and stats
  // files (lessons/placeholders.js); a placeholder that cannot be filled stops the build.
  const filled = new Map();
  for (const { name, meta } of lessons()) {
    const traces = jobs.filter((j) => j.name === name).map((j) => [traceKey(j.t.name), parsed.get(j.file).trace]);
    const bad = nameProblems(name, meta).concat(quizProblems(meta, traces), pairProblems(meta));
    if (bad.length) { console.error(bad.map((m) => `lessons/${name}/lesson.json: ${m}`).join('\n')); process.exit(2); }
    try { filled.set(name, fillLesson(path.join(root, 'lessons', name), meta, traces)); }
    catch (e) { console.error(`lessons/${e.message}`); process.exit(2); }
    const hits = pairHitProblems(meta, (n) => new Map(traces).get(n));
    if (hits.length) { console.error(hits.map((m) => `lessons/${name}/lesson.json: ${m}`).join('\n')); process.exit(2); }
  }
  const index = [];
  for (const { name, meta, t, file } of jobs) {
    const f = filled.get(name);
    // Pictures of the lesson, as paths from viewer/ (where the page is).
    const images = f.images.map((img) => ({ src: `../lessons/${name}/${img.file}`, caption: img.caption || null }));
    index.push({ lesson: name, title: f.title, text: f.text, asides: f.asides || undefined, name: traceKey(t.name),
      label: t.name && typeof t.name === 'object' ? { pt: t.name.pt, en: t.name.en } : undefined,
      caption: f.captions.get(traceKey(t.name)) || null, images: images.length > 0 ? images : undefined,
      objectNames: meta.objects || undefined, materialNames: meta.materials || undefined, quiz: quizOf(meta, traceKey(t.name)),
      compare: pairsOf(meta, t, (n) => `${name}.${slugOf(n)}.json`), file, trace: parsed.get(file).trace });
  }
  fs.writeFileSync(path.join(outDir, 'index.js'), renderIndex(index));
  return index.length;
}

const count = generate();
if (!check) {
  console.log(`wrote ${count} traces and index.js to ${path.relative(root, outDir) || '.'}`);
  process.exit(0);
}
// --check: the committed traces/ must equal a fresh generation, file for file.
const committed = path.join(root, 'traces');
const names = (dir) => (fs.existsSync(dir) ? fs.readdirSync(dir).filter((f) => f.endsWith('.json') || f === 'index.js').sort() : []);
const fresh = names(outDir), old = names(committed);
const stale = [];
for (const f of new Set([...fresh, ...old])) {
  const a = fresh.includes(f) ? fs.readFileSync(path.join(outDir, f)) : null;
  const b = old.includes(f) ? fs.readFileSync(path.join(committed, f)) : null;
  if (a === null) stale.push(`${f}: in traces/ but no lesson makes it`);
  else if (b === null) stale.push(`${f}: missing from traces/`);
  else if (!a.equals(b)) stale.push(`${f}: differs from a fresh run`);
}
fs.rmSync(outDir, { recursive: true, force: true });
if (stale.length > 0) {
  console.error('traces/ is out of date (run `make traces`):\n  ' + stale.join('\n  '));
  process.exit(1);
}
console.log(`traces/ is current (${count} traces)`);
