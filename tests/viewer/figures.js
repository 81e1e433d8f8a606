#!/usr/bin/env node
/* figures.js: `make figures` (not a test). For every trace in traces/ it opens the viewer
 * in headless Chromium and writes the diagram of every step as SVG and PNG, through the
 * same functions the Export SVG / Export PNG buttons call (Player.exportSvgString and
 * Player.downloadPng), into
 *     build/figures/<trace name>/step-NNN.svg, step-NNN.png
 * plus build/figures/index.html listing them all.
 *
 *     node tests/viewer/figures.js [--lang pt|en] [--theme light|dark] [--mode ray|top]
 *                                  [--size WxH] [--jobs N] [--out DIR] [TRACE.json ...]
 *
 * Without TRACE arguments it takes traces/*.json. Exports makeFigures() for the tests. */
'use strict';
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

const DEFAULTS = {lang: 'pt', theme: 'light', mode: 'ray', width: 1440, height: 900, jobs: 2, png: true};

/* traces/*.json (the lessons' traces, as `make traces` writes them), sorted. */
function lessonTraceFiles() {
  const dir = path.join(H.ROOT, 'traces');
  let names = [];
  try { names = fs.readdirSync(dir).filter((f) => f.endsWith('.json')).sort(); } catch (e) { names = []; }
  return names.map((f) => path.join(dir, f));
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'})[c]);
}

/* Every step of the trace open in `page`, exported in the page itself (one round trip
 * per step: the SVG text and the PNG as base64). */
async function exportSteps(page, n, opts, onStep) {
  for (let i = 0; i < n; i++) {
    const out = await page.evaluate(async ({i, png}) => {
      const p = window.RS.app.player;
      p.go(i);
      p.lastError = null;
      const svg = p.exportSvgString();
      let data = null;
      if (png) {
        const blob = await new Promise((resolve, reject) => {
          const timer = setTimeout(() => reject(new Error('PNG timed out')), 15000);
          p.downloadPng((b) => { clearTimeout(timer); resolve(b); });
        });
        const bytes = new Uint8Array(await blob.arrayBuffer());
        let bin = '';
        for (let k = 0; k < bytes.length; k += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(k, k + 0x8000));
        data = btoa(bin);
      }
      const err = p.lastError ? String(p.lastError.message || p.lastError) : null;
      return {svg, png: data, kind: String(p.step().kind), placeholder: document.querySelector('svg.rs-diagram').classList.contains('rs-is-placeholder'), err};
    }, {i, png: !!opts.png});
    onStep(i, out);
  }
}

/* Writes the figures of `files` (trace paths) under opts.out; returns
 * {count, ms, traces: [{name, dir, steps: [{svg, png, kind}]}], errors}. */
async function makeFigures(files, options) {
  const opts = Object.assign({}, DEFAULTS, options || {});
  const outRoot = path.resolve(opts.out || path.join(H.ROOT, 'build', 'figures'));
  const t0 = Date.now();
  const entries = files.map((f) => ({file: path.basename(f), trace: JSON.parse(fs.readFileSync(f, 'utf8'))}));
  const site = H.site(entries, 'figures');
  const browser = opts.browser || await H.launch();
  const results = new Array(entries.length);
  const errors = [];
  let next = 0, count = 0;
  async function worker() {
    const {page, errors: pageErrors, context} = await H.newPage(browser, {viewport: {width: opts.width, height: opts.height}});
    await page.goto(site.url);
    await page.evaluate(({lang, theme, mode}) => {
      const p = window.RS.app.player;
      p.setLang(lang); p.setTheme(theme); p.setMode(mode);
    }, {lang: opts.lang, theme: opts.theme, mode: opts.mode});
    while (next < entries.length) {
      const k = next++;
      const e = entries[k];
      const name = e.file.replace(/\.json$/, '');
      const dir = path.join(outRoot, name);
      fs.rmSync(dir, {recursive: true, force: true});
      fs.mkdirSync(dir, {recursive: true});
      const n = await page.evaluate(({k, mode}) => {
        const p = window.RS.app.player;
        p.openLesson(k);
        if (p.mode !== mode) p.setMode(mode);
        return p.ix.n;
      }, {k, mode: opts.mode});
      const width = Math.max(3, String(Math.max(0, n - 1)).length);
      const steps = [];
      await exportSteps(page, n, opts, (i, out) => {
        const base = 'step-' + String(i).padStart(width, '0');
        fs.writeFileSync(path.join(dir, base + '.svg'), out.svg);
        if (out.png) fs.writeFileSync(path.join(dir, base + '.png'), Buffer.from(out.png, 'base64'));
        if (out.err) errors.push(name + ' step ' + i + ': ' + out.err);
        steps.push({svg: base + '.svg', png: out.png ? base + '.png' : null, kind: out.kind, placeholder: out.placeholder});
        count++;
      });
      results[k] = {name, dir, title: e.trace.scene ? String(e.trace.scene) : '', pixel: e.trace.pixel, steps};
    }
    for (const m of pageErrors) errors.push('console: ' + m);
    await context.close();
  }
  try {
    await Promise.all(Array.from({length: Math.max(1, Math.min(opts.jobs, entries.length))}, worker));
  } finally {
    if (!opts.browser) await browser.close();
  }
  writeIndex(outRoot, results.filter(Boolean), opts);
  return {count, ms: Date.now() - t0, out: outRoot, traces: results.filter(Boolean), errors};
}

function writeIndex(outRoot, traces, opts) {
  const total = traces.reduce((s, t) => s + t.steps.length, 0);
  const parts = [];
  parts.push('<!DOCTYPE html>\n<html lang="' + escapeHtml(opts.lang) + '">\n<head>\n<meta charset="utf-8">\n<title>raystep figures</title>');
  parts.push('<style>\nbody{font-family:system-ui,sans-serif;margin:24px;background:#f5f3ee;color:#1c2330}' +
    'h1{font-size:20px;margin:0 0 4px}h2{font-size:16px;margin:28px 0 8px}p{color:#465061;margin:0 0 12px}' +
    '.grid{display:flex;flex-wrap:wrap;gap:10px}figure{margin:0;background:#fffefb;border:1px solid #e0dcd2;border-radius:8px;padding:6px;width:236px}' +
    'figure img{width:100%;height:auto;display:block;border-radius:4px;background:#fffefb}figcaption{font-size:12px;margin-top:4px;display:flex;gap:6px}' +
    'code{font-size:11.5px}a{color:#0072B2}nav a{margin-right:10px;font-size:13px}\n</style>\n</head>\n<body>');
  parts.push('<h1>raystep \u00b7 figures</h1>');
  parts.push('<p>' + total + ' steps of ' + traces.length + ' traces, each as SVG and PNG (' + escapeHtml(opts.lang) + ', ' +
    escapeHtml(opts.theme) + ', ' + escapeHtml(opts.mode) + ' view), written by tests/viewer/figures.js.</p>');
  parts.push('<nav>' + traces.map((t) => '<a href="#' + encodeURIComponent(t.name) + '">' + escapeHtml(t.name) + '</a>').join('') + '</nav>');
  for (const t of traces) {
    const rel = encodeURIComponent(t.name);
    parts.push('<h2 id="' + rel + '">' + escapeHtml(t.name) + '</h2>');
    parts.push('<p>' + escapeHtml(t.title) + (Array.isArray(t.pixel) ? ' \u00b7 pixel ' + escapeHtml(t.pixel.join(',')) : '') + ' \u00b7 ' + t.steps.length + ' steps</p>');
    parts.push('<div class="grid">');
    t.steps.forEach((s, i) => {
      const img = s.png ? rel + '/' + s.png : rel + '/' + s.svg;
      parts.push('<figure><a href="' + rel + '/' + s.svg + '"><img loading="lazy" src="' + img + '" alt="step ' + i + ' ' + escapeHtml(s.kind) + '"></a>' +
        '<figcaption><span>#' + i + '</span><code>' + escapeHtml(s.kind) + '</code>' +
        (s.png ? '<a href="' + rel + '/' + s.png + '">PNG</a>' : '') + '<a href="' + rel + '/' + s.svg + '">SVG</a></figcaption></figure>');
    });
    parts.push('</div>');
  }
  parts.push('</body>\n</html>\n');
  fs.mkdirSync(outRoot, {recursive: true});
  fs.writeFileSync(path.join(outRoot, 'index.html'), parts.join('\n'));
}

function parseArgs(argv) {
  const o = {files: []};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = () => argv[++i];
    if (a === '--lang') o.lang = v();
    else if (a === '--theme') o.theme = v();
    else if (a === '--mode') o.mode = v();
    else if (a === '--jobs') o.jobs = Math.max(1, parseInt(v(), 10) || 1);
    else if (a === '--out') o.out = v();
    else if (a === '--no-png') o.png = false;
    else if (a === '--size') { const m = /^(\d+)x(\d+)$/.exec(v() || ''); if (m) { o.width = +m[1]; o.height = +m[2]; } }
    else if (a === '--help' || a === '-h') { o.help = true; }
    else o.files.push(path.resolve(a));
  }
  return o;
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  if (o.help) {
    console.log('usage: node tests/viewer/figures.js [--lang pt|en] [--theme light|dark] [--mode ray|top] [--size WxH] [--jobs N] [--out DIR] [--no-png] [TRACE.json ...]');
    return 0;
  }
  const files = o.files.length ? o.files : lessonTraceFiles();
  if (!files.length) { console.error('figures: no traces (run make traces first)'); return 1; }
  const res = await makeFigures(files, o);
  const secs = (res.ms / 1000).toFixed(1);
  console.log('figures: ' + res.count + ' steps of ' + res.traces.length + ' traces, ' + res.count * (o.png === false ? 1 : 2) +
    ' files (SVG' + (o.png === false ? '' : ' + PNG') + ') in ' + secs + ' s (' + (res.ms / Math.max(1, res.count)).toFixed(0) + ' ms a step) \u2192 ' +
    path.relative(process.cwd(), path.join(res.out, 'index.html')));
  if (res.errors.length) {
    console.error('figures: ' + res.errors.length + ' problem(s):\n  ' + res.errors.slice(0, 20).join('\n  '));
    return 1;
  }
  return 0;
}

module.exports = {makeFigures, lessonTraceFiles, writeIndex};

if (require.main === module) {
  main().then((code) => process.exit(code), (e) => { console.error(e && e.stack || e); process.exit(1); });
}
