/* helpers.js: shared by the viewer tests (not a test itself).
 * Headless Debian chromium through playwright-core; pages opened from file://,
 * each test site a temporary copy of viewer/ with its own traces/index.js. */
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const {pathToFileURL} = require('url');
const {chromium} = require('playwright-core');
const {renderIndex} = require('../../lessons/make_traces.js');

const ROOT = path.resolve(__dirname, '..', '..');
const VIEWER = path.join(ROOT, 'viewer');
const FIXTURES = path.join(__dirname, 'fixtures');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];

function launch() {
  return chromium.launch({executablePath: CHROMIUM, args: ARGS});
}

function copyDir(src, dst) {
  fs.mkdirSync(dst, {recursive: true});
  for (const e of fs.readdirSync(src, {withFileTypes: true})) {
    const s = path.join(src, e.name), d = path.join(dst, e.name);
    if (e.isDirectory()) copyDir(s, d);
    else fs.copyFileSync(s, d);
  }
}

/* Temporary folders, removed when the process ends (RS_KEEP_TMP=1 keeps them). */
const made = [];
process.on('exit', () => {
  if (process.env.RS_KEEP_TMP) return;
  for (const d of made) { try { fs.rmSync(d, {recursive: true, force: true}); } catch (e) { /* ignore */ } }
});
function tmpDir(tag) {
  const d = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-viewer-' + tag + '-'));
  made.push(d);
  return d;
}

/* Every trace the tests replay: the fixtures, and traces/*.json when there are any. */
function allTraces() {
  const out = [];
  for (const dir of [FIXTURES, path.join(ROOT, 'traces')]) {
    let files = [];
    try { files = fs.readdirSync(dir).filter((f) => f.endsWith('.json') && !f.endsWith('.scene.json')).sort(); } catch (e) { files = []; }
    for (const f of files) {
      const trace = JSON.parse(fs.readFileSync(path.join(dir, f), 'utf8'));
      if (trace && Array.isArray(trace.steps)) out.push({file: f, dir: dir, trace: trace});
    }
  }
  return out;
}

function loadFixture(name) {
  return JSON.parse(fs.readFileSync(path.join(FIXTURES, name), 'utf8'));
}

/* A temporary site: viewer/ plus traces/index.js listing `entries`
 * ([{file, trace, lesson?, title?, text?, name?, caption?}]), written by the same
 * function as `make traces`; or no index.js when entries is null. */
function site(entries, tag) {
  const dir = tmpDir(tag || 'site');
  copyDir(VIEWER, path.join(dir, 'viewer'));
  fs.mkdirSync(path.join(dir, 'traces'), {recursive: true});
  if (entries) {
    const list = entries.map((e) => ({
      lesson: e.lesson || e.file.replace(/\.json$/, ''),
      title: e.title || {pt: e.file, en: e.file},
      text: e.text,
      name: e.name,
      caption: e.caption,
      images: e.images,
      file: e.file,
      trace: e.trace
    }));
    fs.writeFileSync(path.join(dir, 'traces', 'index.js'), renderIndex(list));
  }
  return {dir: dir, url: pathToFileURL(path.join(dir, 'viewer', 'index.html')).href};
}

/* One self-contained page, built the way src/html.c builds it for --html: every local
 * file of index.html inlined, the trace defined in place of ../traces/index.js. */
function standalone(trace, file) {
  const html = fs.readFileSync(path.join(VIEWER, 'index.html'), 'utf8');
  const embed = 'window.RS_EMBEDDED_TRACE = ' + JSON.stringify(trace).replace(/<\//g, '<\\/') + ';';
  const out = [];
  for (const line of html.split('\n')) {
    const css = /^<link rel="stylesheet" href="([^"]+)">$/.exec(line);
    const js = /^<script src="([^"]+)"><\/script>$/.exec(line);
    if (css) {
      out.push('<style>\n' + fs.readFileSync(path.join(VIEWER, css[1]), 'utf8') + '\n</style>');
    } else if (js && js[1] === '../traces/index.js') {
      /* Where src/html.c puts the trace: in place of the lesson list, before app.js. */
      out.push('<script>\n' + embed + '\n</script>');
    } else if (js) {
      out.push('<script>\n' + fs.readFileSync(path.join(VIEWER, js[1]), 'utf8') + '\n</script>');
    } else {
      out.push(line);
    }
  }
  fs.writeFileSync(file, out.join('\n'));
  return pathToFileURL(file).href;
}

/* A page that records console errors and page errors. */
async function newPage(browser, opts) {
  const context = await browser.newContext(Object.assign({viewport: {width: 1440, height: 900}, acceptDownloads: true}, opts || {}));
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e && e.stack || e)));
  return {page, errors, context};
}

async function currentStep(page) {
  return page.evaluate(() => window.RS.app.player.index);
}

/* The built raystep, when at hand (make test sets RAYSTEP; else build/raystep), or null. */
function raystepBin() {
  const cands = [process.env.RAYSTEP, path.join(ROOT, 'build', 'raystep')].filter(Boolean);
  for (const c of cands) {
    const p = path.resolve(ROOT, c);
    try { fs.accessSync(p, fs.constants.X_OK); return p; } catch (e) { /* next */ }
  }
  return null;
}

module.exports = {ROOT, VIEWER, FIXTURES, launch, site, standalone, newPage, allTraces, loadFixture, tmpDir, currentStep,
  raystepBin};
