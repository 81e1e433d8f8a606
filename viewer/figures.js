#!/usr/bin/env node
/* figures.js: figures for slides from traces, without a browser (issue 14). The viewer's
 * scripts run in a Node context (figure-load.js); RS.figure.build (figure.js, which the
 * viewer's export buttons call too) draws each step; SVG is written here, PNG by librsvg
 * through raystep-svg2png (src/tools/svg2png.c) when built, else rsvg-convert, PDF by
 * rsvg-convert. `node viewer/figures.js --help` lists the options. */
'use strict';
const fs = require('fs');
const path = require('path');
const os = require('os');
const crypto = require('crypto');
const {spawn, spawnSync} = require('child_process');
const L = require('./figure-load.js');

const HELP = `usage: node viewer/figures.js TRACE.json... [options]

Writes one figure per step of each trace: DIR/LESSON.TRACE.step-NNN.kind.svg (and .png,
.pdf), NNN the step's number in the viewer (#NNN; four digits in a trace of more than 1000
steps, so that names sort in step order), and an index page DIR/index.LANG.html.

  -o, --out DIR          where to write (default build/figures)
  --steps SPEC           all (default), decisions (the steps that decide: a test's hit or
                         miss, an accelerator's break / next), or numbers and ranges: 2,5-9
  --lang pt|en           the figures' language (default pt, the lessons' language)
  --theme light|dark|print
                         the viewer's colours (default light); print: black ink on white
  --background white|transparent|theme
                         white (default; dark: theme), none, or the theme's own
  --aspect 16:9|4:3|1:1  the figure's shape (default 16:9)
  --width PX             the PNG's width (default 1920: 1920x1080 at 16:9); the SVG's
                         width and height say the same size
  --format LIST          svg, png, pdf, comma-separated (default svg); PNG through build/raystep-svg2png
                         (make svg2png; Debian librsvg2-dev) or else rsvg-convert,
                         PDF through rsvg-convert (Debian librsvg2-bin)
  --formula              the step's formula with its numbers under the drawing
  --hints                keep the on-screen hints (drag: pan, wheel: zoom) and the insets'
                         collapse buttons
  --ids                  keep the step's id in the corner ("#2 sphere.algebraic")
  --no-crop              the whole view the viewer shows, not cropped to the step's subject
  -j, --jobs N           processes drawing and converting at once (default: the number
                         of CPUs)
  -q, --quiet            no summary line
  -h, --help             this text

Defaults are for slides: white, no hints, no ids, cropped to the step's subject (the
tested object, the stretch of ray its marks span, their labels) with a margin.

A rerun with nothing changed does no work: each trace's outputs are keyed by a SHA-256
of the trace file, the options and the text of the viewer's scripts and stylesheet,
kept in DIR/.figures/TRACE.json; a trace whose key changed (or whose files are missing)
is drawn again. Delete that folder to force it.`;

function fail(msg) { const e = new Error(msg); e.usage = true; throw e; }

function parseArgs(argv) {
  const o = {files: [], out: null, steps: 'all', lang: 'pt', theme: 'light', background: null, aspect: '16:9',
             width: 1920, formats: ['svg'], formula: false, hints: false, ids: false, crop: true, jobs: os.cpus().length || 1, quiet: false};
  const need = (i, a) => { if (i >= argv.length) fail(a + ' needs a value'); return argv[i]; };
  const one = (v, a, list) => { if (!list.includes(v)) fail(a + ' ' + v + ': one of ' + list.join(', ')); return v; };
  for (let i = 0; i < argv.length; i++) {
    let a = argv[i], val = null;
    const eq = a.startsWith('--') ? a.indexOf('=') : -1;
    if (eq > 0) { val = a.slice(eq + 1); a = a.slice(0, eq); }
    const v = () => (val !== null ? val : need(++i, a));
    switch (a) {
      case '-h': case '--help': o.help = true; break;
      case '-o': case '--out': o.out = v(); break;
      case '--steps': o.steps = v(); break;
      case '--lang': o.lang = one(v(), a, ['pt', 'en']); break;
      case '--theme': o.theme = one(v(), a, ['light', 'dark', 'print']); break;
      case '--background': o.background = one(v(), a, ['white', 'transparent', 'theme']); break;
      case '--aspect': o.aspect = one(v(), a, ['16:9', '4:3', '1:1']); break;
      case '--width': { const w = v(); if (!/^\d+$/.test(w) || +w < 16 || +w > 16384) fail('--width ' + w + ': a whole number of pixels, 16 to 16384'); o.width = +w; break; }
      case '--format': {
        const f = v().split(',').map((s) => s.trim()).filter(Boolean);
        f.forEach((x) => one(x, a, ['svg', 'png', 'pdf']));
        if (!f.length) fail('--format: svg, png and/or pdf');
        o.formats = [...new Set(f)];
        break;
      }
      case '--formula': o.formula = true; break;
      case '--hints': o.hints = true; break;
      case '--ids': o.ids = true; break;
      case '--no-crop': o.crop = false; break;
      case '-j': case '--jobs': { const j = v(); if (!/^\d+$/.test(j) || +j < 1) fail('--jobs ' + j + ': a positive number'); o.jobs = +j; break; }
      case '-q': case '--quiet': o.quiet = true; break;
      default:
        if (a.startsWith('-') && a !== '-') fail('unknown option ' + a);
        o.files.push(a);
    }
  }
  if (!o.background) o.background = o.theme === 'dark' ? 'theme' : 'white';
  if (!o.out) o.out = path.join(path.dirname(__dirname), 'build', 'figures');
  return o;
}

function sha(...parts) {
  const h = crypto.createHash('sha256');
  for (const p of parts) h.update(typeof p === 'string' ? p : Buffer.from(p)).update('\0');
  return h.digest('hex');
}

/* The viewer's own text: its scripts, stylesheet and this command; any change redraws. */
function viewerKey() {
  const files = L.viewerScripts().concat(['style.css', 'figures.js', 'figure-load.js']);
  return sha(...files.map((f) => f + '\0' + fs.readFileSync(path.join(L.VIEWER, f), 'utf8')));
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'})[c]);
}

/* Writes a file only when its content differs, so an unchanged rerun touches nothing. */
function writeIfChanged(file, text) {
  try { if (fs.readFileSync(file, 'utf8') === text) return false; } catch (e) { /* new */ }
  fs.writeFileSync(file, text);
  return true;
}

function classesOf(node, set) {
  if (node.nodeType !== 1) return set;
  for (const c of (node.getAttribute('class') || '').split(/\s+/)) if (c) set.add(c);
  for (const k of node.childNodes) classesOf(k, set);
  return set;
}

/* Smaller files, the same picture: the parts of paths wholly off the picture (a mesh's
 * triangles outside a close-up) dropped, and path coordinates to 0.1 unit (0.17 px at 1920
 * px wide). */
function compact(node, W, H) {
  const kids = node.childNodes;
  for (let i = kids.length - 1; i >= 0; i--) {
    const c = kids[i];
    if (c.nodeType !== 1) continue;
    if (c.tagName === 'path') {
      const d = c.getAttribute('d') || '';
      if (d.indexOf('A') >= 0 || d.indexOf('a') >= 0) continue;
      /* M x y L x y ... Z, written as M x y l dx dy ... z in tenths (relative: shorter). */
      const r1 = (x) => Math.round(x * 10);
      const t = (v) => { const a = Math.abs(v), q = String(Math.floor(a / 10)) + (a % 10 ? '.' + (a % 10) : ''); return (v < 0 ? '-' : '') + q.replace(/^0\./, '.'); };
      let out = '';
      for (const sub of d.split(/(?=M)/)) {
        const n = (sub.match(/-?[\d.]+(?:e[-+]?\d+)?/g) || []).map(Number);
        if (!/^M[^A-Za-z]*(L[^A-Za-z]*)*Z?$/.test(sub.replace(/\s+(?=[LZ])/g, ''))) { out += sub; continue; }
        let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
        for (let k = 0; k + 1 < n.length; k += 2) {
          const x = n[k], y = n[k + 1];
          if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
        }
        if (x1 < -10 || y1 < -10 || x0 > W + 10 || y0 > H + 10) continue;
        let px = r1(n[0]), py = r1(n[1]), part = 'M' + t(px) + ' ' + t(py);
        if (n.length > 2) part += 'l';
        for (let k = 2; k + 1 < n.length; k += 2) {
          const x = r1(n[k]), y = r1(n[k + 1]), dx = x - px, dy = y - py;
          const sx = t(dx), sy = t(dy);
          part += (k > 2 && sx[0] !== '-' ? ' ' : '') + sx + (sy[0] === '-' ? '' : ' ') + sy;
          px = x; py = y;
        }
        out += part + (/Z\s*$/.test(sub) ? 'z' : '');
      }
      if (!out && d) { node.removeChild(c); continue; }
      c.setAttribute('d', out);
    } else if (c.tagName === 'g') compact(c, W, H);
  }
}

/* The figure of one step as a standalone SVG document (its stylesheet embedded). */
function figureSvg(RS, fr, trace, ix, i, o, file, cache, names) {
  const fig = RS.figure.build(trace, ix, i, {file, lang: o.lang, aspect: o.aspect, crop: o.crop, hints: o.hints, ids: o.ids,
    background: o.background, formula: o.formula, pngWidth: o.width, size: o.size, cache, names});
  const svg = fig.svg;
  compact(svg, fig.width, fig.height);
  svg.setAttribute('font-family', fr.font);
  const style = RS.svg.el('style');
  /* The scene's copy of the step's object, hidden under the step's own (as in the viewer),
   * is left out of the file: a focused mesh is not written twice. */
  const under = svg.querySelectorAll('.rs-under-focus').map((e) => [e, e.parentNode, e.nextSibling || null]);
  under.forEach(([e, p]) => p.removeChild(e));
  style.textContent = L.figureCss(fr, classesOf(svg, new Set()));
  svg.insertBefore(style, svg.childNodes[1] || null);
  const text = '<?xml version="1.0" encoding="UTF-8"?>\n' + RS.svg.toText(svg) + '\n';
  under.reverse().forEach(([e, p, next]) => p.insertBefore(e, next));
  return {name: fig.name, text, kind: String(ix.steps[i].kind)};
}

/* The PNG writer built beside raystep (src/tools/svg2png.c, `make svg2png`): librsvg's
 * pixels as rsvg-convert draws them, from one process for many files. RAYSTEP_SVG2PNG
 * names another; set empty, it is not used. */
function svg2pngBin() {
  const env = process.env.RAYSTEP_SVG2PNG;
  const bin = env !== undefined ? env : path.join(__dirname, '..', 'build', 'raystep-svg2png');
  if (!bin) return null;
  try { fs.accessSync(bin, fs.constants.X_OK); return bin; } catch (e) { return null; }
}

/* [{svg, out, width, height}] through `bin`, one process per share of `jobs`: each
 * request a line, each answer "ok" or "error: ..." in order (svg2png.c's protocol). */
function pngsThrough(bin, list, jobs) {
  for (const t of list) {
    if (/[\t\n]/.test(t.svg + t.out)) return Promise.reject(new Error('figures: a path with a tab or newline: ' + JSON.stringify(t.out)));
  }
  const n = Math.min(jobs, list.length);
  const shares = Array.from({length: n}, (_, k) => list.filter((_, i) => i % n === k));
  return Promise.all(shares.map((share) => new Promise((resolve, reject) => {
    const p = spawn(bin, [], {stdio: ['pipe', 'pipe', 'pipe']});
    let out = '', err = '';
    p.stdout.on('data', (d) => { out += d; });
    p.stderr.on('data', (d) => { err += d; });
    p.on('error', reject);
    p.on('close', (code) => {
      const answers = out.split('\n').filter((l) => l);
      const bad = answers.find((l) => l !== 'ok');
      if (bad) reject(new Error('figures: ' + bin + ': ' + bad.replace(/^error: /, '')));
      else if (code !== 0 || answers.length !== share.length) reject(new Error('figures: ' + bin + ' stopped after ' + answers.length + ' of ' + share.length + ' files' + (err ? ': ' + err.trim() : '')));
      else resolve();
    });
    p.stdin.on('error', () => {});   /* a writer that died is reported by 'close' */
    p.stdin.end(share.map((t) => t.width + '\t' + t.height + '\t' + t.svg + '\t' + t.out + '\n').join(''));
  })));
}

/* [{svg, out, format}]: PNG through svg2png when built, the rest (and PNG without it)
 * through rsvg-convert, `jobs` processes at a time. */
function convertAll(list, jobs) {
  const fast = svg2pngBin();
  if (fast) {
    const pngs = list.filter((t) => t.format === 'png');
    return pngsThrough(fast, pngs, jobs).then(() => rsvgConvertAll(list.filter((t) => t.format !== 'png'), jobs));
  }
  return rsvgConvertAll(list, jobs);
}

function rsvgConvertAll(list, jobs) {
  if (!list.length) return Promise.resolve();
  const bin = process.env.RSVG_CONVERT || 'rsvg-convert';
  if (spawnSync(bin, ['--version']).error) {
    return Promise.reject(new Error('figures: PNG and PDF need rsvg-convert (Debian: apt-get install librsvg2-bin)'));
  }
  let next = 0;
  const one = () => {
    if (next >= list.length) return Promise.resolve();
    const t = list[next++];
    return new Promise((resolve, reject) => {
      const p = spawn(bin, ['-f', t.format, '-w', String(t.width), '-h', String(t.height), '-o', t.out, t.svg], {stdio: ['ignore', 'ignore', 'pipe']});
      let err = '';
      p.stderr.on('data', (d) => { err += d; });
      p.on('error', reject);
      p.on('close', (code) => (code === 0 ? resolve() : reject(new Error('rsvg-convert ' + t.svg + ': ' + (err.trim() || 'exit ' + code)))));
    }).then(one);
  };
  return Promise.all(Array.from({length: Math.min(jobs, list.length)}, one));
}

const INDEX_TEXT = {
  pt: {title: 'raystep · figuras', intro: (n, t) => `${n} figuras de ${t} traços`, step: 'passo', steps: 'passos', pixel: 'pixel',
       how: 'escritas por node viewer/figures.js'},
  en: {title: 'raystep · figures', intro: (n, t) => `${n} figures of ${t} traces`, step: 'step', steps: 'steps', pixel: 'pixel',
       how: 'written by node viewer/figures.js'}
};

function indexPage(done, o) {
  const T = INDEX_TEXT[o.lang];
  const total = done.reduce((s, t) => s + t.steps.length, 0);
  const img = o.formats.includes('png') ? 'png' : 'svg';
  const p = [];
  p.push(`<!DOCTYPE html>\n<html lang="${o.lang === 'pt' ? 'pt-BR' : 'en'}">\n<head>\n<meta charset="utf-8">\n<title>${T.title}</title>`);
  p.push('<style>body{font-family:system-ui,sans-serif;margin:24px;color:#1c2330}h1{font-size:20px}h2{font-size:16px;margin:28px 0 8px}' +
    '.grid{display:flex;flex-wrap:wrap;gap:10px}figure{margin:0;border:1px solid #ddd;border-radius:6px;padding:6px;width:260px}' +
    'figure img{width:100%;display:block}figcaption{font-size:12px;margin-top:4px;display:flex;gap:8px;flex-wrap:wrap}nav a{margin-right:10px;font-size:13px}<\/style>\n</head>\n<body>');
  p.push(`<h1>${T.title}</h1>\n<p>${T.intro(total, done.length)} (${escapeHtml(o.lang)}, ${escapeHtml(o.theme)}, ${escapeHtml(o.aspect)}), ${T.how}.</p>`);
  p.push('<nav>' + done.map((t) => `<a href="#${escapeHtml(t.base)}">${escapeHtml(t.base)}</a>`).join('') + '</nav>');
  for (const t of done) {
    const px = Array.isArray(t.pixel) ? ` · ${T.pixel} ${escapeHtml(t.pixel.join(','))}` : '';
    p.push(`<h2 id="${escapeHtml(t.base)}">${escapeHtml(t.base)}</h2>\n<p>${t.steps.length} ${t.steps.length === 1 ? T.step : T.steps}${px}</p>\n<div class="grid">`);
    for (const s of t.steps) {
      const links = o.formats.map((f) => `<a href="${encodeURIComponent(s.name)}.${f}">${f.toUpperCase()}</a>`).join('');
      p.push(`<figure><a href="${encodeURIComponent(s.name)}.${img}"><img loading="lazy" src="${encodeURIComponent(s.name)}.${img}" alt="${T.step} ${s.index} ${escapeHtml(s.kind)}"></a>` +
        `<figcaption><span>#${s.index}</span><code>${escapeHtml(s.kind)}</code>${links}</figcaption></figure>`);
    }
    p.push('</div>');
  }
  p.push('</body>\n</html>\n');
  return p.join('\n');
}

/* A lesson trace's object names in both languages: traces/index.js (written by
 * lessons/make_traces.js beside the traces) carries each lesson's "objects" map as the
 * entry's objectNames. A trace elsewhere, or of a user's own scene, keeps its names. */
const namesCache = new Map();
function lessonNames(file) {
  const dir = path.dirname(path.resolve(file));
  if (!namesCache.has(dir)) {
    const byFile = new Map();
    try {
      const text = fs.readFileSync(path.join(dir, 'index.js'), 'utf8');
      const list = JSON.parse(text.slice(text.indexOf('=') + 1).trim().replace(/;\s*$/, ''));
      for (const e of list) if (e && e.file && e.objectNames) byFile.set(e.file, e.objectNames);
    } catch (e) { /* no index beside it: no lesson names */ }
    namesCache.set(dir, byFile);
  }
  return namesCache.get(dir).get(path.basename(file)) || null;
}

/* Draws the traces of `todo` ([{file, base, key, keyFile}]) and converts their PNG/PDF;
 * returns their records ({key, base, pixel, steps, pending}). */
async function drawSet(todo, o, jobs) {
  const out = path.resolve(o.out);
  let RS = null, fr = null;
  const recs = [], toConvert = [], tmp = [];
  for (const t of todo) {
    let trace;
    try { trace = JSON.parse(fs.readFileSync(t.file, 'utf8')); } catch (e) { fail(t.file + ': not JSON (' + e.message + ')'); }
    if (!RS) {
      RS = L.loadViewer({layout: true});
      fr = L.figureRules(fs.readFileSync(path.join(L.VIEWER, 'style.css'), 'utf8'), o.theme, o.background === 'white' ? '#ffffff' : o.background);
      fr.font = (fr.vars['--font'] || 'sans-serif').replace(/"/g, "'");
    }
    const ix = RS.player.buildIndex(trace);
    const steps = RS.figure.parseSteps(o.steps, ix);
    const rec = {key: t.key, base: t.base, pixel: trace.pixel, steps: [], pending: t.keyFile};
    const cache = {}, names = lessonNames(t.file);
    const size = RS.figure.size(o.aspect), h = Math.round(o.width * size[1] / size[0]);
    for (const i of steps) {
      const fig = figureSvg(RS, fr, trace, ix, i, o, t.base, cache, names);
      const svgFile = o.formats.includes('svg') ? path.join(out, fig.name + '.svg') : path.join(os.tmpdir(), 'rs-fig-' + process.pid + '-' + fig.name + '.svg');
      fs.writeFileSync(svgFile, fig.text);
      if (!o.formats.includes('svg')) tmp.push(svgFile);
      for (const x of ['png', 'pdf']) if (o.formats.includes(x)) toConvert.push({svg: svgFile, out: path.join(out, fig.name + '.' + x), format: x, width: o.width, height: h});
      rec.steps.push({index: i, name: fig.name, kind: fig.kind});
    }
    recs.push(rec);
  }
  try {
    await convertAll(toConvert, jobs);
  } finally {
    for (const f of tmp) fs.rmSync(f, {force: true});
  }
  return recs;
}

/* The traces shared among `jobs` processes (this file, run with --worker), the largest
 * first to the least loaded: a 2-core machine draws in about half the time. */
function drawParallel(todo, o) {
  const {fork} = require('child_process');
  const parts = Array.from({length: Math.min(o.jobs, todo.length)}, () => ({load: 0, todo: []}));
  todo.map((t) => ({t, size: fs.statSync(t.file).size})).sort((a, b) => b.size - a.size).forEach(({t, size}) => {
    const p = parts.reduce((m, q) => (q.load < m.load ? q : m));
    p.todo.push(t);
    p.load += size;
  });
  return Promise.all(parts.map((p) => new Promise((resolve, reject) => {
    const w = fork(__filename, ['--worker'], {stdio: ['ignore', 'inherit', 'inherit', 'ipc']});
    let got = null;
    w.on('message', (m) => { got = m; });
    w.on('error', reject);
    w.on('exit', (code) => (got && got.recs ? resolve(got.recs) : reject(new Error('figures: a worker failed' + (got && got.error ? ': ' + got.error : ' (exit ' + code + ')')))));
    w.send({todo: p.todo, o});
  }))).then((lists) => [].concat(...lists));
}

/* Makes the figures; returns {figures, drawn, skipped, traces, out, index}. */
async function run(o) {
  const out = path.resolve(o.out);
  const keep = path.join(out, '.figures');
  fs.mkdirSync(keep, {recursive: true});
  const vkey = viewerKey();
  const optKey = JSON.stringify({steps: o.steps, lang: o.lang, theme: o.theme, background: o.background, aspect: o.aspect, width: o.width,
    formats: o.formats, formula: o.formula, hints: o.hints, ids: o.ids, crop: o.crop});
  const slots = [], todo = [];
  let skipped = 0;
  const seen = new Map();
  for (const f of o.files) {
    const bytes = fs.readFileSync(f);
    const base = path.basename(f).replace(/\.json$/i, '');
    if (seen.has(base)) fail(`${f} and ${seen.get(base)} have one name: their figures would overwrite each other`);
    seen.set(base, f);
    const key = sha(bytes, optKey, vkey, JSON.stringify(lessonNames(f)));
    const keyFile = path.join(keep, base + '.json');
    let old = null;
    try { old = JSON.parse(fs.readFileSync(keyFile, 'utf8')); } catch (e) { old = null; }
    if (old && old.key === key && old.steps.every((s) => o.formats.every((x) => fs.existsSync(path.join(out, s.name + '.' + x))))) {
      slots.push(old);
      skipped += old.steps.length;
      continue;
    }
    slots.push(base);
    todo.push({file: path.resolve(f), base, key, keyFile});
  }
  const recs = !todo.length ? [] : o.jobs > 1 && todo.length > 1 ? await drawParallel(todo, o) : await drawSet(todo, o, o.jobs);
  const byBase = new Map(recs.map((r) => [r.base, r]));
  const done = slots.map((s) => (typeof s === 'string' ? byBase.get(s) : s));
  let drawn = 0;
  /* The keys last: an interrupted run draws its traces again next time. */
  for (const rec of done) {
    if (!rec.pending) continue;
    const file = rec.pending;
    delete rec.pending;
    drawn += rec.steps.length;
    writeIfChanged(file, JSON.stringify(rec) + '\n');
  }
  const index = path.join(out, 'index.' + o.lang + '.html');
  writeIfChanged(index, indexPage(done, o));
  return {figures: drawn + skipped, drawn, skipped, traces: done.length, out, index};
}

async function main(argv) {
  let o;
  try { o = parseArgs(argv); } catch (e) { console.error('figures: ' + e.message + '\n(node viewer/figures.js --help lists the options)'); return 2; }
  if (o.help) { console.log(HELP); return 0; }
  if (!o.files.length) { console.error('figures: no TRACE.json given (node viewer/figures.js --help)'); return 2; }
  const t0 = Date.now();
  const r = await run(o);
  if (!o.quiet) {
    console.log(`figures: ${r.figures} steps of ${r.traces} traces (${r.drawn} drawn, ${r.skipped} unchanged) as ${o.formats.join('+')} in ` +
      `${((Date.now() - t0) / 1000).toFixed(1)} s -> ${path.relative(process.cwd(), r.index) || r.index}`);
  }
  return 0;
}

module.exports = {parseArgs, run, figureSvg, HELP};

if (require.main === module && process.argv[2] === '--worker') {
  process.on('message', ({todo, o}) => {
    drawSet(todo, o, 1).then((recs) => process.send({recs}, () => process.exit(0)),
      (e) => process.send({error: e && e.message || String(e)}, () => process.exit(1)));
  });
} else if (require.main === module) {
  main(process.argv.slice(2)).then((code) => process.exit(code), (e) => {
    console.error(e && e.usage ? 'figures: ' + e.message : (e && e.stack || e));
    process.exit(e && e.usage ? 2 : 1);
  });
}
