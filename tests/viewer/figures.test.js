/* figures.test.js: figures for slides without a browser (viewer/figures.js, figure.js;
 * issue 14). The diagram layer itself is kit.test.js's: here the figure path around it —
 * the same marks as the viewer's step, the slide defaults (no hint, no id, white, the
 * aspect asked), unique names, --steps, a rerun that does nothing, and rsvg-convert's
 * PNG and PDF (their sizes read back from the files). */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const zlib = require('zlib');
const {spawnSync} = require('child_process');
const H = require('./helpers.js');
const {loadViewer, figureRules} = require('../../viewer/figure-load.js');
const F = require('../../viewer/figures.js');

const RS = loadViewer({layout: true});
const lessons = H.allTraces().filter((t) => t.dir !== H.FIXTURES);
const byName = (f) => lessons.find((t) => t.file === f);
const HAVE_RSVG = !spawnSync('rsvg-convert', ['--version']).error;
const CI = !!process.env.CI && process.env.CI !== 'false';

/* A PNG's size from its IHDR, and its first pixel (RGBA): every filter leaves the first
 * pixel of the first row as it is, so it is the inflated data's bytes 1 to 4. */
function pngInfo(file) {
  const b = fs.readFileSync(file);
  assert.equal(b.toString('latin1', 1, 4), 'PNG', file + ' is a PNG');
  const w = b.readUInt32BE(16), h = b.readUInt32BE(20), colour = b[25];
  const idat = [];
  for (let p = 8; p < b.length;) {
    const len = b.readUInt32BE(p), type = b.toString('latin1', p + 4, p + 8);
    if (type === 'IDAT') idat.push(b.subarray(p + 8, p + 8 + len));
    p += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const px = colour === 6 ? [raw[1], raw[2], raw[3], raw[4]] : [raw[1], raw[2], raw[3], 255];
  return {w, h, px};
}

/* A whole 8-bit RGB or RGBA PNG decoded to RGBA bytes (the five row filters undone, by
 * the PNG specification's section 9), to compare two writers' pixels. */
function pngPixels(file) {
  const b = fs.readFileSync(file);
  const w = b.readUInt32BE(16), h = b.readUInt32BE(20), depth = b[24], colour = b[25];
  assert.ok(depth === 8 && (colour === 2 || colour === 6) && b[28] === 0, file + ': 8-bit RGB or RGBA, not interlaced');
  const idat = [];
  for (let p = 8; p < b.length;) {
    const len = b.readUInt32BE(p), type = b.toString('latin1', p + 4, p + 8);
    if (type === 'IDAT') idat.push(b.subarray(p + 8, p + 8 + len));
    p += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat)), bpp = colour === 6 ? 4 : 3, stride = w * bpp;
  const cur = Buffer.alloc(stride), prev = Buffer.alloc(stride), rgba = Buffer.alloc(w * h * 4);
  for (let y = 0; y < h; y++) {
    const f = raw[y * (stride + 1)], row = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? cur[i - bpp] : 0, up = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      let pred = 0;
      if (f === 1) pred = a;
      else if (f === 2) pred = up;
      else if (f === 3) pred = (a + up) >> 1;
      else if (f === 4) {
        const pa = Math.abs(up - c), pb = Math.abs(a - c), pc = Math.abs(a + up - 2 * c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? up : c;
      } else assert.equal(f, 0, file + ': a row filter 0 to 4');
      cur[i] = (row[i] + pred) & 255;
    }
    for (let x = 0; x < w; x++) {
      const o = (y * w + x) * 4;
      rgba[o] = cur[x * bpp]; rgba[o + 1] = cur[x * bpp + 1]; rgba[o + 2] = cur[x * bpp + 2];
      rgba[o + 3] = bpp === 4 ? cur[x * bpp + 3] : 255;
    }
    cur.copy(prev);
  }
  return {w, h, colour, rgba};
}

function tmp(tag) { return H.tmpDir('figures-' + tag); }

/* Leaf marks (not texts) of a step layer, as sorted strings without style: what the label
 * pass does not move. */
function marks(svgText) {
  const layer = svgText.slice(svgText.indexOf('class="rs-layer-step"'), svgText.indexOf('class="rs-layer-over"'));
  return [...layer.matchAll(/<(line|path|circle|rect)\b([^>]*)>/g)]
    .map((m) => m[1] + m[2].replace(/\s*\/$/, '').replace(/\s*style="[^"]*"/g, '').replace(/ class="([^"]*)"/, (a, c) => ' class="' + c.split(/\s+/).filter((x) => x !== 'rs-label-hidden').join(' ') + '"'))
    .filter((s) => !/rs-leader|rs-inset-toggle/.test(s)).sort();
}
/* The step layer's texts; a table cell the label pass cut to its width ("…", the whole
 * text in a title) counts as the start it keeps, since Node and a page measure apart. */
function texts(svgText) {
  const layer = svgText.slice(svgText.indexOf('class="rs-layer-step"'), svgText.indexOf('class="rs-layer-over"'));
  return [...layer.matchAll(/<text\b[^>]*>(.*?)<\/text>/g)].map((m) => m[1].replace(/<title>.*?<\/title>/g, '').replace(/<[^>]+>/g, ''))
    .filter((s) => s && !/^[+−]$/.test(s) && !/^\+\d+ /.test(s)).map((s) => s.split('…')[0]).sort();
}
function sameTexts(a, b, where) {
  assert.equal(a.length, b.length, where + ': as many texts');
  const left = b.slice();
  for (const s of a) {
    const k = left.findIndex((t) => t === s || t.startsWith(s) || s.startsWith(t));
    assert.ok(k >= 0, where + ': the text "' + s + '"');
    left.splice(k, 1);
  }
}

function nodeFigure(file, i, opts) {
  const t = byName(file), ix = RS.player.buildIndex(t.trace);
  const fr = figureRules(fs.readFileSync(path.join(H.VIEWER, 'style.css'), 'utf8'), 'light', '#ffffff');
  fr.font = 'sans-serif';
  const o = Object.assign({lang: 'pt', aspect: '16:9', crop: true, hints: false, ids: false, background: 'white', formula: false, width: 1920}, opts || {});
  return F.figureSvg(RS, fr, t.trace, ix, i, o, file.replace(/\.json$/, ''), {});
}

const SAMPLE = [['03-sphere-algebraic.just-above.json', [0, 2, 4]], ['04-sphere-geometric.orange-ball.json', [4]],
  ['16-uniform-grid.coarse.json', [5, 9]], ['11-quadrics.disc.json', [2]], ['13-triangle-mesh.torus.json', [3]]];

test('the figure with hints, ids and no crop holds the marks and texts of the viewer\'s step, and the export button makes Node\'s figure', async () => {
  const browser = await H.launch();
  try {
    const files = SAMPLE.map((s) => s[0]);
    const site = H.site(files.map((f) => ({file: f, trace: byName(f).trace})), 'figures');
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(site.url);
    for (let k = 0; k < SAMPLE.length; k++) {
      const [file, steps] = SAMPLE[k];
      for (const i of steps) {
        const got = await page.evaluate(([k, i]) => {
          const p = window.RS.app.player;
          if (p.meta.lessonIndex !== k) p.openLesson(k);
          p.go(i);
          p._renderDiagram();
          const size = [p.view.width, p.view.height];
          const screen = '<g class="rs-layer-step">' + window.RS.svg.toText(p.el.layers.step) + '<g class="rs-layer-over">';
          const cap = p.el.layers.over.querySelector('.rs-caption').textContent, tag = p.el.layers.tag.textContent;
          const plain = p.exportSvgString({crop: false, hints: true, ids: true, size, background: 'theme'});
          const slide = p.exportSvgString();
          return {size, screen, cap, tag, plain, slide, name: p._figureName()};
        }, [k, i]);
        const where = file + ' step ' + i;
        const mine = nodeFigure(file, i, {crop: false, hints: true, ids: true, size: got.size});
        const trace = byName(file).trace, ix = RS.player.buildIndex(trace);
        const fig = RS.figure.build(trace, ix, i, {file, lang: 'pt', crop: false, hints: true, ids: true, size: got.size});
        assert.deepEqual(marks(RS.svg.toText(fig.svg)), marks(got.screen), where + ': the marks the viewer drew');
        sameTexts(texts(RS.svg.toText(fig.svg)), texts(got.screen), where + ': the texts the viewer drew');
        assert.ok(mine.text.includes('>' + got.cap.replace(/&/g, '&amp;') + '<'), where + ': the viewer\'s caption, hint included');
        assert.ok(mine.text.includes('>' + got.tag + '<'), where + ': the viewer\'s id');
        assert.deepEqual(marks(got.plain), marks(RS.svg.toText(fig.svg)), where + ': the export button draws Node\'s figure');
        /* (before figures.js writes it smaller: paths wholly off the picture left out) */
        const slide = RS.figure.build(trace, ix, i, {file, lang: 'pt'});
        assert.deepEqual(marks(got.slide), marks(RS.svg.toText(slide.svg)), where + ': the slide figure, in the page and in Node');
        assert.equal(got.name, slide.name, where + ': one name');
        assert.ok(!/arrastar|roda: ampliar/.test(got.slide) && !got.slide.includes('>' + got.tag + '<'), where + ': the exported figure has no hint, no id');
      }
    }
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    await browser.close();
  }
});

test('default figures: no hint text, no id, a white background, 16:9, text of at least 18 px at 1920', () => {
  for (const t of lessons) {
    const ix = RS.player.buildIndex(t.trace);
    for (const i of [0, Math.floor(ix.n / 2), ix.n - 1]) {
      const f = nodeFigure(t.file, i), where = t.file + ' step ' + i;
      assert.ok(!/arrastar|mover · roda|drag: pan|wheel: zoom/.test(f.text), where + ': a hint');
      assert.ok(!f.text.includes('#' + i + '  ') && !f.text.includes('rs-step-tag'), where + ': the id');
      assert.ok(!f.text.includes('rs-inset-toggle'), where + ': an inset\'s button');
      assert.match(f.text, /<rect x="0" y="0" width="1056" height="594" class="rs-bg">/, where + ': the background covers the figure');
      assert.match(f.text, /\.rs-bg\{fill:#ffffff\}/, where + ': white');
      const vb = /viewBox="0 0 ([\d.]+) ([\d.]+)"/.exec(f.text), wh = /<svg[^>]* width="(\d+)" height="(\d+)"/.exec(f.text);
      assert.equal(+vb[1] * 9, +vb[2] * 16, where + ': 16:9');
      assert.deepEqual([+wh[1], +wh[2]], [1920, 1080], where);
      /* Every font size the figure's stylesheet sets, times the scale, is 18 px or more. */
      const scale = 1920 / +vb[1];
      for (const m of f.text.matchAll(/font-size:([\d.]+)px/g)) assert.ok(+m[1] * scale >= 18, where + ': ' + m[1] + ' px text is ' + (+m[1] * scale).toFixed(1) + ' px');
    }
  }
});

test('the aspect asked, in the viewBox and the SVG size', () => {
  for (const [aspect, w, h] of [['16:9', 16, 9], ['4:3', 4, 3], ['1:1', 1, 1]]) {
    const f = nodeFigure('03-sphere-algebraic.centre.json', 2, {aspect, width: 1000});
    const vb = /viewBox="0 0 ([\d.]+) ([\d.]+)"/.exec(f.text), wh = /<svg[^>]* width="(\d+)" height="(\d+)"/.exec(f.text);
    assert.ok(Math.abs(+vb[1] / +vb[2] - w / h) < 0.01, aspect + ' viewBox ' + vb[0]);
    assert.equal(+wh[1], 1000);
    assert.ok(Math.abs(+wh[2] - 1000 * h / w) <= 1, aspect + ' height ' + wh[2]);
  }
});

test('file names are unique per trace and step across traces/, and sort in step order', () => {
  const seen = new Map();
  let n = 0, longest = 0;
  for (const t of lessons) {
    const ix = RS.player.buildIndex(t.trace), base = t.file.replace(/\.json$/, ''), names = [];
    for (let i = 0; i < ix.n; i++) {
      const name = RS.figure.name(t.file, i, ix.steps[i], ix.steps.length);
      assert.ok(name.startsWith(base + '.step-'), name);
      assert.ok(!seen.has(name), name + ': also ' + seen.get(name));
      seen.set(name, t.file + ' ' + i);
      names.push(name);
      n++;
    }
    /* A folder listing (sorted by name) shows the steps in order, however many. */
    assert.deepEqual(names.slice().sort(), names, t.file + ': names sort in step order');
    longest = Math.max(longest, ix.n);
  }
  assert.ok(n > 1000, n + ' names');
  assert.ok(longest > 1000, 'a lesson trace of more than 1000 steps is among them (' + longest + ')');
  const name = (i, count) => RS.figure.name('traces/03-sphere-algebraic.just-above.json', i, {kind: 'sphere.algebraic'}, count);
  assert.equal(name(2), '03-sphere-algebraic.just-above.step-002.sphere.algebraic');
  assert.equal(name(2, 1000), '03-sphere-algebraic.just-above.step-002.sphere.algebraic', 'steps 0 to 999: three digits');
  assert.equal(name(2, 1001), '03-sphere-algebraic.just-above.step-0002.sphere.algebraic', 'step 1000: four digits for all');
});

test('--steps: all, decisions, lists and ranges; bad ones refused', () => {
  const steps = [{kind: 'a'}, {kind: 'b', hit: false}, {kind: 'c'}, {kind: 'd', decision: 'break'}, {kind: 'e', hit: true}, {kind: 'f'},
    {kind: 'g'}, {kind: 'h'}, {kind: 'i'}, {kind: 'j'}, {kind: 'k'}, {kind: 'l'}];
  const ix = {n: steps.length, steps};
  const P = (spec) => [...RS.figure.parseSteps(spec, ix)];   /* an array of the viewer's context, as one of this one */
  assert.deepEqual(P('all'), [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]);
  assert.deepEqual(P('decisions'), [1, 3, 4]);
  assert.deepEqual(P('2,5-9'), [2, 5, 6, 7, 8, 9]);
  assert.deepEqual(P('9, 2 ,2,10-40'), [2, 9, 10, 11]);
  for (const bad of ['9-5', 'x', '1,,2', '-3', '2.5']) assert.throws(() => RS.figure.parseSteps(bad, ix), /--steps/, bad);
  assert.throws(() => F.parseArgs(['t.json', '--aspect', '2:1']), /--aspect/);
  assert.throws(() => F.parseArgs(['t.json', '--format', 'gif']), /--format/);
  assert.throws(() => F.parseArgs(['t.json', '--frob']), /unknown option/);
  for (const opt of ['-o', '--steps', '--lang', '--theme', '--background', '--aspect', '--width', '--format', '--formula', '--hints', '--ids', '--no-crop'])
    assert.ok(F.HELP.includes(opt), '--help names ' + opt);
  assert.match(F.HELP, /rerun with nothing changed does no work/);
});

test('a rerun with nothing changed does no work; a changed option redraws', async () => {
  const out = tmp('rerun'), trace = path.join(H.ROOT, 'traces', '03-sphere-algebraic.grazing.json');
  const o = F.parseArgs([trace, '-o', out, '--steps', '0-3', '-q']);
  const r1 = await F.run(o);
  assert.equal(r1.drawn, 4);
  const files = fs.readdirSync(out).filter((f) => !f.startsWith('.'));
  const steps = RS.player.buildIndex(JSON.parse(fs.readFileSync(trace, 'utf8'))).steps;
  const want = [0, 1, 2, 3].map((i) => '03-sphere-algebraic.grazing.step-00' + i + '.' + steps[i].kind + '.svg');
  assert.deepEqual(files.sort(), want.concat(['index.pt.html']).sort());
  const mt = () => Object.fromEntries(fs.readdirSync(out).map((f) => [f, fs.statSync(path.join(out, f)).mtimeMs]));
  const before = mt();
  await new Promise((r) => setTimeout(r, 30));
  const r2 = await F.run(F.parseArgs([trace, '-o', out, '--steps', '0-3', '-q']));
  assert.equal(r2.drawn, 0);
  assert.equal(r2.skipped, 4);
  assert.deepEqual(mt(), before, 'no file written again');
  const r3 = await F.run(F.parseArgs([trace, '-o', out, '--steps', '0-3', '--formula', '-q']));
  assert.equal(r3.drawn, 4, 'another option: drawn again');
  const withFormula = fs.readFileSync(path.join(out, '03-sphere-algebraic.grazing.step-002.sphere.algebraic.svg'), 'utf8');
  assert.match(withFormula, /rs-fig-formula/);
  assert.match(withFormula, /Δ = b/, 'the formula the panel shows');
  const en = await F.run(F.parseArgs([trace, '-o', out, '--steps', '2', '--lang', 'en', '-q']));
  assert.equal(en.drawn, 1);
  assert.match(fs.readFileSync(path.join(out, 'index.en.html'), 'utf8'), /figures of/);
  assert.match(fs.readFileSync(path.join(out, 'index.pt.html'), 'utf8'), /figuras de/);
});

test('PNG and PDF through rsvg-convert: 1920x1080, white or transparent', async (t) => {
  if (!HAVE_RSVG) {
    if (CI) assert.fail('rsvg-convert is missing (Debian: librsvg2-bin; .ci/install-deps installs it)');
    t.skip('rsvg-convert is not installed (apt-get install librsvg2-bin): PNG and PDF untested');
    return;
  }
  /* Step 2 of just-above: the corner shows the background, no object drawn there. */
  const out = tmp('png'), trace = path.join(H.ROOT, 'traces', '03-sphere-algebraic.just-above.json');
  await F.run(F.parseArgs([trace, '-o', out, '--steps', '2', '--format', 'png,pdf', '-q']));
  const base = path.join(out, '03-sphere-algebraic.just-above.step-002.sphere.algebraic');
  assert.ok(!fs.existsSync(base + '.svg'), 'svg not asked for');
  const p = pngInfo(base + '.png');
  assert.deepEqual([p.w, p.h], [1920, 1080]);
  assert.deepEqual(p.px.slice(0, 3), [255, 255, 255], 'a white corner');
  assert.equal(fs.readFileSync(base + '.pdf').toString('latin1', 0, 5), '%PDF-');
  const out2 = tmp('png2');
  await F.run(F.parseArgs([trace, '-o', out2, '--steps', '2', '--format', 'png', '--background', 'transparent', '--aspect', '4:3', '--width', '800', '-q']));
  const q = pngInfo(path.join(out2, '03-sphere-algebraic.just-above.step-002.sphere.algebraic.png'));
  assert.deepEqual([q.w, q.h], [800, 600]);
  assert.equal(q.px[3], 0, 'a transparent corner');
});

/* build/raystep-svg2png (src/tools/svg2png.c, `make svg2png`) writes the PNGs when built:
 * it must give the very pixels rsvg-convert gives for the same SVG and size, opaque and
 * transparent, and answer a bad request without leaving a file. */
const SVG2PNG = process.env.RAYSTEP_SVG2PNG || path.join(H.ROOT, 'build', 'raystep-svg2png');
test('raystep-svg2png: the pixels rsvg-convert draws, one process for many files', async (t) => {
  const built = fs.existsSync(SVG2PNG);
  if (!built || !HAVE_RSVG) {
    if (CI) assert.fail((built ? 'rsvg-convert' : SVG2PNG) + ' is missing (.ci/install-deps installs librsvg2-dev and librsvg2-bin; make test builds it)');
    t.skip(built ? 'rsvg-convert is not installed' : SVG2PNG + ' is not built (needs librsvg2-dev: make svg2png)');
    return;
  }
  const trace = path.join(H.ROOT, 'traces', '04-sphere-geometric.orange-ball.json');
  const cases = [['white', ['--steps', '1-4']], ['transparent', ['--steps', '4', '--background', 'transparent', '--aspect', '4:3', '--width', '800']]];
  for (const [tag, args] of cases) {
    const svgs = tmp('px-svg-' + tag), fast = tmp('px-fast-' + tag), slow = tmp('px-slow-' + tag);
    await F.run(F.parseArgs([trace, '-o', svgs, '--format', 'svg', '-q', ...args]));
    const saved = process.env.RAYSTEP_SVG2PNG;
    try {
      process.env.RAYSTEP_SVG2PNG = SVG2PNG;
      await F.run(F.parseArgs([trace, '-o', fast, '--format', 'png', '-q', ...args]));
      process.env.RAYSTEP_SVG2PNG = '';
      await F.run(F.parseArgs([trace, '-o', slow, '--format', 'png', '-q', ...args]));
    } finally {
      if (saved === undefined) delete process.env.RAYSTEP_SVG2PNG; else process.env.RAYSTEP_SVG2PNG = saved;
    }
    const names = fs.readdirSync(slow).filter((f) => f.endsWith('.png')).sort();
    assert.ok(names.length >= 1, tag + ': figures written');
    assert.deepEqual(fs.readdirSync(fast).filter((f) => f.endsWith('.png')).sort(), names, tag + ': the same files');
    for (const f of names) {
      const a = pngPixels(path.join(fast, f)), b = pngPixels(path.join(slow, f));
      assert.deepEqual([a.w, a.h], [b.w, b.h], f + ': size');
      assert.equal(a.colour, tag === 'white' ? 2 : 6, f + ': RGB when opaque, RGBA when not');
      let differ = 0;
      for (let i = 0; i < a.rgba.length; i++) if (a.rgba[i] !== b.rgba[i]) differ++;
      assert.equal(differ, 0, f + ': every byte of every pixel equal to rsvg-convert\'s');
    }
  }
  /* Bad requests: an answer each, in order, and no file left. */
  const dir = tmp('px-bad'), svg = path.join(dir, 'a.svg');
  fs.writeFileSync(svg, '<svg xmlns="http://www.w3.org/2000/svg" width="4" height="2"><rect width="4" height="2" fill="#f00"/></svg>');
  fs.writeFileSync(path.join(dir, 'broken.svg'), '<svg xmlns="http://www.w3.org/2000/svg"><rect');
  const req = ['4\t2\t' + svg + '\t' + path.join(dir, 'a.png'), '0\t2\t' + svg + '\t' + path.join(dir, 'zero.png'),
    '4\t2\t' + path.join(dir, 'missing.svg') + '\t' + path.join(dir, 'missing.png'), '4\t2\t' + path.join(dir, 'broken.svg') + '\t' + path.join(dir, 'broken.png'),
    'not a request', '4\t2\t' + svg + '\t' + path.join(dir, 'no-such-dir', 'x.png')].join('\n') + '\n';
  const r = spawnSync(SVG2PNG, [], {input: req, encoding: 'utf8'});
  assert.equal(r.status, 0);
  const answers = r.stdout.trim().split('\n');
  assert.equal(answers.length, 6, r.stdout);
  assert.equal(answers[0], 'ok');
  for (const k of [1, 2, 3, 4, 5]) assert.match(answers[k], /^error: /, 'request ' + k);
  assert.match(answers[2], /missing\.svg/);
  assert.deepEqual(fs.readdirSync(dir).sort(), ['a.png', 'a.svg', 'broken.svg']);
  const red = pngPixels(path.join(dir, 'a.png'));
  assert.deepEqual([red.w, red.h, ...red.rgba.subarray(0, 4)], [4, 2, 255, 0, 0, 255]);
});

test('every step of a trace: one SVG each, of its kind, rendered by rsvg-convert, listed in the index', async () => {
  const out = tmp('all'), file = path.join(H.FIXTURES, 'lesson08-bvh.json');
  const trace = H.loadFixture('lesson08-bvh.json'), ix = RS.player.buildIndex(trace);
  const formats = HAVE_RSVG ? 'svg,png' : 'svg';
  const r = await F.run(F.parseArgs([file, '-o', out, '--format', formats, '--lang', 'en', '-q']));
  assert.equal(r.drawn, ix.n);
  const svgs = fs.readdirSync(out).filter((f) => f.endsWith('.svg')).sort();
  assert.equal(svgs.length, ix.n);
  const index = fs.readFileSync(path.join(out, 'index.en.html'), 'utf8');
  svgs.forEach((f, i) => {
    const text = fs.readFileSync(path.join(out, f), 'utf8');
    assert.match(text, /^<\?xml version="1\.0" encoding="UTF-8"\?>\n<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
    assert.ok(text.includes(' data-kind="' + ix.steps[i].kind + '" data-step="' + i + '"'), f);
    assert.equal(f, 'lesson08-bvh.step-' + String(i).padStart(3, '0') + '.' + ix.steps[i].kind + '.svg');
    assert.match(text, /<style>[^<]*\.rs-bg\{fill:#ffffff\}/, f + ': its stylesheet');
    assert.ok(index.includes('href="' + f + '"'), f + ' in the index');
    if (HAVE_RSVG) assert.equal(pngInfo(path.join(out, f.replace(/\.svg$/, '.png'))).w, 1920, f);
  });
});
