/* The grid, octree, BSP, point-location and --accel all diagrams in headless Chromium:
 * every step of their fixtures draws its own diagram (never the placeholder) with no
 * console error; what is drawn and written matches the trace: the walked cells so far,
 * the current cell, the tMax that chose the next axis, the leaves by depth and their
 * exit faces, the BSP interval [min, max], its near and far children and its ancestors,
 * the six runs of --accel all with their primitive tests, a disagreement shown as an
 * error, and the final cell of a point location. The fixtures are real traces made by
 * build/raystep from tests/viewer/fixtures/accel.scene.json (see fixtures/README.md). */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

const FIXTURES = ['accel-grid.json', 'accel-octree.json', 'accel-bsp.json', 'accel-bsp-auto.json', 'accel-all.json',
  'accel-all-disagree.json', 'accel-all-miss.json', 'locate-bsp.json', 'locate-octree.json', 'locate-grid.json'];

let browser;
let site;
const traces = {};

before(async () => {
  browser = await H.launch();
  for (const f of FIXTURES) traces[f] = H.loadFixture(f);
  site = H.site(FIXTURES.map((f) => ({file: f, trace: traces[f]})), 'accel');
});
after(async () => { if (browser) await browser.close(); });

async function open(file, lang) {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.selectOption('.rs-lesson-field select', String(FIXTURES.indexOf(file)));
  await page.waitForFunction((f) => window.RS.app.player.meta.name === f, file);
  await page.click('button[data-lang="' + (lang || 'en') + '"]');
  return {page, errors, context};
}

/* Goes to step i; returns whether the diagram is the placeholder and any drawing error. */
async function go(page, i) {
  return page.evaluate((i) => {
    const p = window.RS.app.player;
    p.go(i);
    const e = p.lastError;
    p.lastError = null;
    const svg = document.querySelector('svg.rs-diagram');
    return {index: p.index, kind: svg.getAttribute('data-kind'), placeholder: svg.classList.contains('rs-is-placeholder'), error: e ? String(e.stack || e) : null};
  }, i);
}
async function value(page, pathName) {
  return page.evaluate((p) => { const e = document.querySelector('.rs-values [data-path="' + p + '"]'); return e ? e.textContent : null; }, pathName);
}
const shown = (v) => (Array.isArray(v) ? '(' + v.join(', ') + ')' : String(v));

/* The steps of `kind` under the same parent as steps[i], up to and including it. */
function walkSoFar(trace, i, kinds) {
  const s = trace.steps[i];
  return trace.steps.filter((x) => x.id <= s.id && x.parent === s.parent && kinds.includes(x.kind));
}

test('the fixtures are valid traces (src/trace.schema.json)', () => {
  const Ajv2020 = require('ajv/dist/2020');
  const schema = JSON.parse(fs.readFileSync(path.join(H.ROOT, 'src', 'trace.schema.json'), 'utf8'));
  const validate = new Ajv2020({allErrors: true, strict: true}).compile(schema);
  for (const f of FIXTURES) assert.ok(validate(traces[f]), f + ': ' + JSON.stringify((validate.errors || []).slice(0, 3)));
  /* Each fixture holds the kinds it is here for. */
  const kinds = (f) => new Set(traces[f].steps.map((s) => s.kind));
  assert.ok(kinds('accel-grid.json').has('grid.setup') && kinds('accel-grid.json').has('grid.cell'));
  assert.ok(kinds('accel-octree.json').has('octree.cell'));
  assert.ok(traces['accel-bsp.json'].steps.some((s) => s.kind === 'bsp.node' && s.decision === 'far'));
  assert.ok(traces['accel-bsp-auto.json'].steps.some((s) => s.kind === 'bsp.node' && s.pruned));
  assert.equal(traces['accel-all.json'].steps.filter((s) => s.kind === 'accel.run').length, 6);
  assert.equal(traces['accel-all-disagree.json'].agree, false);
  for (const f of ['locate-bsp.json', 'locate-octree.json', 'locate-grid.json']) assert.equal(traces[f].mode, 'locate');
});

test('grid: the walked cells in order, the current one, the tMax that chose the next axis, the mailbox, the decision', async () => {
  const file = 'accel-grid.json', trace = traces[file];
  const {page, errors, context} = await open(file);
  let cells = 0, skippedSeen = 0;
  for (let i = 0; i < trace.steps.length; i++) {
    const s = trace.steps[i];
    if (s.kind !== 'grid.cell' && s.kind !== 'grid.setup') continue;
    const r = await go(page, i);
    assert.equal(r.kind, s.kind);
    assert.equal(r.placeholder, false, 'step ' + i + ' is drawn by its own diagram');
    assert.equal(r.error, null, 'step ' + i);
    if (s.kind === 'grid.setup') {
      const got = await page.evaluate(() => ({
        res: document.querySelector('svg.rs-diagram .rs-grid-res').textContent,
        lines: document.querySelectorAll('svg.rs-diagram .rs-step > .rs-grid .rs-grid-lines').length,
        entry: (document.querySelector('svg.rs-diagram .rs-grid-entry-cell') || {}).textContent || null
      }));
      assert.equal(got.res, s.resolution.join(' \u00d7 '));
      assert.equal(got.lines, 1, 'the grid\'s cell planes are drawn');
      if (s.hit) assert.equal(got.entry, shown(s.cell));
      assert.equal(await value(page, 'resolution'), shown(s.resolution));
      continue;
    }
    cells++;
    const walk = walkSoFar(trace, i, ['grid.cell']);
    const got = await page.evaluate(() => {
      const q = (sel) => [...document.querySelectorAll('svg.rs-diagram ' + sel)];
      return {
        walked: q('.rs-step > .rs-grid-walk > .rs-grid-cell').map((c) => ({cell: c.getAttribute('data-cell'), order: c.getAttribute('data-order'), full: c.classList.contains('rs-grid-full')})),
        now: q('.rs-step > .rs-grid-walk > .rs-grid-now').map((c) => c.getAttribute('data-cell')),
        marks: q('.rs-step > .rs-tmax-marks > .rs-tmax-mark').map((m) => m.getAttribute('data-axis')),
        min: q('.rs-step > .rs-tmax-marks > .rs-tmax-min').map((m) => m.getAttribute('data-axis')),
        decision: (q('.rs-grid-card [data-decision]')[0] || {getAttribute: () => null}).getAttribute('data-decision'),
        tested: q('.rs-grid-card .rs-chip-tested').map((c) => c.getAttribute('data-prim')),
        skipped: q('.rs-grid-card .rs-chip-skipped').map((c) => c.getAttribute('data-prim')),
        interval: q('.rs-step > .rs-interval-now').length,
        formulas: [...document.querySelectorAll('.rs-fline')].map((e) => e.textContent)
      };
    });
    assert.equal(got.walked.length, walk.length, 'step ' + i + ': one rectangle per grid.cell so far');
    assert.deepEqual(got.walked.map((w) => w.cell), walk.map((w) => w.cell.join(',')), 'step ' + i + ': in walk order');
    assert.deepEqual(got.walked.map((w) => w.full), walk.map((w) => w.prims.length > 0), 'step ' + i + ': cells holding primitives tinted');
    assert.deepEqual(got.now, [s.cell.join(',')], 'step ' + i + ': the current cell highlighted');
    assert.equal(got.interval, 1);
    const finite = [0, 1, 2].filter((a) => typeof s.tMax[a] === 'number').map((a) => 'xyz'[a]);
    assert.deepEqual([...got.marks].sort(), finite, 'tMax x, y, z marked');
    if (s.next_axis) assert.deepEqual(got.min, [s.next_axis], 'the smallest tMax, next_axis, highlighted');
    assert.equal(got.decision, s.decision);
    assert.deepEqual(got.tested, s.tested.map(String));
    assert.deepEqual(got.skipped, s.skipped.map(String));
    skippedSeen += s.skipped.length;
    /* The panel: the step's own values, and its formula with its own numbers. */
    assert.equal(await value(page, 'cell'), shown(s.cell));
    assert.equal(await value(page, 't_entry'), String(s.t_entry));
    assert.equal(await value(page, 'next_axis'), String(s.next_axis));
    assert.equal(await value(page, 'decision'), s.decision);
    const f4 = (x) => String(Number(x.toPrecision(4))).replace('-', '\u2212');
    if (s.next_axis) {
      const line = got.formulas.find((l) => l.startsWith('next axis = argmin(tMax) = ' + s.next_axis + ':'));
      assert.ok(line, got.formulas.join('\n'));
      assert.ok(line.includes('(' + s.tMax.map((x) => (typeof x === 'number' ? f4(x) : '\u221e')).join(', ') + ')'), line);
    }
  }
  assert.ok(cells >= 10, 'the fixture walks cells');
  assert.ok(skippedSeen > 0, 'the fixture has mailbox skips');
  assert.deepEqual(errors, []);
  await context.close();
});

test('grid in the top view, in Portuguese and in the dark theme', async () => {
  const file = 'accel-grid.json', trace = traces[file];
  const {page, errors, context} = await open(file, 'pt');
  await page.click('button[data-mode="top"]');
  await page.evaluate(() => window.RS.app.player.setTheme('dark'));
  const i = trace.steps.findIndex((s) => s.kind === 'grid.cell' && s.prims.length > 0);
  const r = await go(page, i);
  assert.equal(r.placeholder, false);
  assert.equal(r.error, null);
  assert.equal(await page.textContent('.rs-step-title'), 'Grid uniforme: uma c\u00e9lula');
  assert.equal(await page.locator('svg.rs-diagram .rs-step > .rs-grid-walk > .rs-grid-cell').count(), walkSoFar(trace, i, ['grid.cell']).length);
  assert.match(await page.textContent('svg.rs-diagram .rs-grid-card .rs-inset-title'), /C\u00e9lulas percorridas/);
  /* The dark theme restyles the same drawing. */
  const fill = await page.$eval('svg.rs-diagram .rs-bg', (e) => getComputedStyle(e).fill).catch(() => null);
  const bg = await page.$eval('svg.rs-diagram-context .rs-bg', (e) => getComputedStyle(e).fill);
  assert.ok(fill === null || fill === bg);
  assert.equal(bg, 'rgb(20, 25, 32)');
  await page.screenshot({path: path.join(H.tmpDir('shots'), 'grid-top-dark.png')});
  assert.deepEqual(errors, []);
  await context.close();
});

test('octree: the leaves so far by depth, the current one with its exit face, how it was found', async () => {
  const file = 'accel-octree.json', trace = traces[file];
  const {page, errors, context} = await open(file);
  const md = Math.max(trace.accel_info.depth, ...trace.steps.filter((s) => s.kind === 'octree.cell').map((s) => s.depth));
  const depthClass = (d) => 'rs-depth-' + Math.min(7, Math.round(Math.max(0, d) / md * 7));
  let n = 0;
  for (let i = 0; i < trace.steps.length; i++) {
    const s = trace.steps[i];
    if (s.kind !== 'octree.cell') continue;
    n++;
    const r = await go(page, i);
    assert.equal(r.placeholder, false, 'step ' + i);
    assert.equal(r.error, null, 'step ' + i);
    const walk = walkSoFar(trace, i, ['octree.cell']).filter((x) => x.hit !== false);
    const got = await page.evaluate(() => {
      const q = (sel) => [...document.querySelectorAll('svg.rs-diagram ' + sel)];
      return {
        leaves: q('.rs-step > .rs-oct-leaves > .rs-oct-leaf').map((c) => ({node: c.getAttribute('data-node'), cls: c.getAttribute('class')})),
        now: q('.rs-step > .rs-oct-leaves > .rs-oct-now').map((c) => c.getAttribute('data-node')),
        face: q('.rs-step > .rs-oct-exit').map((f) => f.getAttribute('data-face')),
        found: (q('.rs-oct-card .rs-oct-found')[0] || {}).textContent || null,
        decision: (q('.rs-oct-card [data-decision]')[0] || {getAttribute: () => null}).getAttribute('data-decision'),
        legend: q('.rs-depth-legend').length
      };
    });
    assert.deepEqual(got.leaves.map((l) => l.node), walk.map((w) => String(w.node)), 'step ' + i + ': the leaves walked, in order');
    walk.forEach((w, k) => assert.ok(got.leaves[k].cls.split(' ').includes(depthClass(w.depth)), 'leaf ' + w.node + ' coloured by its depth ' + w.depth));
    assert.deepEqual(got.now, [String(s.node)]);
    assert.deepEqual(got.face, s.exit_face ? [s.exit_face] : []);
    assert.equal(got.found, s.found.from === 'neighbour' ? 'neighbour via face ' + s.found.via_face : 'from the entry point');
    assert.equal(got.decision, s.decision);
    assert.equal(got.legend, 1);
    assert.equal(await value(page, 'found.ancestor'), String(s.found.ancestor));
    assert.equal(await value(page, 'exit_face'), String(s.exit_face));
    /* Whole numbers keep their digits in the formula: node 387100 is not 387000. */
    const first = await page.textContent('.rs-fline');
    assert.ok(first.startsWith('leaf ' + s.node + ', depth ' + s.depth), first);
  }
  assert.ok(n >= 5);
  assert.deepEqual(errors, []);
  await context.close();
});

test('bsp: the interval [min, max] of the node and its ancestors, dist, near and far children, leaves and pruned sides', async () => {
  const f4 = (x) => String(Number(x.toPrecision(4))).replace('-', '\u2212');
  for (const file of ['accel-bsp.json', 'accel-bsp-auto.json']) {
    const trace = traces[file];
    const {page, errors, context} = await open(file);
    const seen = {near: 0, far: 0, both: 0, leaf: 0, pruned: 0};
    for (let i = 0; i < trace.steps.length; i++) {
      const s = trace.steps[i];
      if (s.kind !== 'bsp.node') continue;
      const r = await go(page, i);
      assert.equal(r.placeholder, false, file + ' step ' + i);
      assert.equal(r.error, null, file + ' step ' + i);
      const got = await page.evaluate(() => {
        const q = (sel) => [...document.querySelectorAll('svg.rs-diagram ' + sel)];
        const now = q('.rs-step > .rs-bsp-intervals > .rs-bsp-now-interval')[0];
        return {
          min: now ? now.getAttribute('data-min') : null, max: now ? now.getAttribute('data-max') : null,
          anc: q('.rs-step > .rs-bsp-intervals > .rs-bsp-anc').map((b) => b.getAttribute('data-depth')),
          dist: q('.rs-step > .rs-bsp-intervals > .rs-bsp-dist').length,
          near: q('.rs-step > .rs-bsp-near').map((e) => e.getAttribute('data-node')),
          far: q('.rs-step > .rs-bsp-far').map((e) => e.getAttribute('data-node')),
          plane: q('.rs-step > .rs-bsp-plane-now').length,
          prunedCell: q('.rs-step > .rs-bsp-pruned.rs-bsp-now-cell').length,
          leafCell: q('.rs-step > .rs-bsp-cell.rs-bsp-now-cell').length,
          decision: (q('.rs-bsp-card [data-decision]')[0] || {getAttribute: () => null}).getAttribute('data-decision'),
          chips: q('.rs-bsp-card .rs-chip-prim').map((c) => c.getAttribute('data-prim')),
          formulas: [...document.querySelectorAll('.rs-fline')].map((e) => e.textContent)
        };
      });
      /* The interval shown is the step's own min and max, digit for digit. */
      assert.equal(got.min, String(s.min), file + ' step ' + i + ' min');
      assert.equal(got.max, String(s.max), file + ' step ' + i + ' max');
      assert.equal(await value(page, 'min'), String(s.min));
      /* Its ancestors' intervals, fainter: one per level above (at most six). */
      const depths = [];
      for (let d = Math.max(0, s.depth - 6); d < s.depth; d++) depths.push(String(d));
      assert.deepEqual(got.anc, depths, file + ' step ' + i + ' ancestors');
      if (s.pruned) {
        seen.pruned++;
        assert.equal(got.prunedCell, 1, 'the pruned far side greyed');
        assert.ok(got.formulas.some((l) => l.startsWith('min = ' + f4(s.min) + ' \u2265 min_t = ' + f4(s.min_t))), got.formulas.join('\n'));
      } else if (s.leaf) {
        seen.leaf++;
        /* On the primary ray the drawing plane holds the ray, whose stretch [min, max]
         * lies in the cell, so the cell's section is never empty; a shadow ray leaves
         * the plane, and its cells may not cross it. */
        const primary = trace.steps.find((x) => x.id === s.parent).purpose === 'primary';
        if (primary) assert.equal(got.leafCell, 1, file + ' step ' + i + ': the leaf\'s cell');
        else assert.ok(got.leafCell <= 1, file + ' step ' + i + ': at most one current cell');
        assert.deepEqual(got.chips, s.prims.map(String), 'the leaf\'s primitives');
      } else {
        seen[s.decision]++;
        assert.equal(got.decision, s.decision);
        assert.equal(got.dist, s.dist > 0 ? 1 : 0, 'dist marked on the ray');
        /* Near and far halves of the cell, each named by its child (when it shows in the drawing plane). */
        assert.ok(got.near.length + got.far.length >= 1, file + ' step ' + i);
        got.near.forEach((n) => assert.equal(n, String(s.near_child)));
        got.far.forEach((n) => assert.equal(n, String(s.far_child)));
        /* The code's dist = −(P0·N + d) / (V·N), with the step's numbers. */
        const line = got.formulas.find((l) => l.startsWith('dist = \u2212(P0\u00b7N + d) / (V\u00b7N) = '));
        assert.ok(line, got.formulas.join('\n'));
        assert.ok(line.endsWith('= ' + f4(s.dist)), line);
        assert.ok(line.includes('\u2212' + f4(s.P0dotN_plus_d) + ' / ' + f4(s.VdotN)), line);
      }
    }
    if (file === 'accel-bsp.json') assert.ok(seen.far > 0 && seen.both > 0 && seen.leaf > 0, JSON.stringify(seen));
    else assert.ok(seen.near > 0 && seen.pruned > 0, JSON.stringify(seen));
    assert.deepEqual(errors, [], file);
    await context.close();
  }
});

test('--accel all: six runs side by side with the trace\'s primitive tests; nested steps stay navigable', async () => {
  const file = 'accel-all.json', trace = traces[file];
  const runs = trace.steps.filter((s) => s.kind === 'accel.run');
  const {page, errors, context} = await open(file);
  for (const run of runs) {
    const r = await go(page, trace.steps.indexOf(run));
    assert.equal(r.placeholder, false);
    assert.equal(r.error, null);
    const got = await page.evaluate(() => ({
      rows: [...document.querySelectorAll('svg.rs-diagram .rs-compare-row')].map((e) => ({accel: e.getAttribute('data-accel'), tests: e.getAttribute('data-tests'),
        visits: e.getAttribute('data-visits'), text: e.querySelector('.rs-compare-tests').textContent})),
      now: [...document.querySelectorAll('svg.rs-diagram .rs-compare-now')].map((e) => e.getAttribute('data-accel')),
      panel: [...document.querySelectorAll('.rs-formulas .rs-runs-table .rs-run-row')].map((e) => [e.getAttribute('data-accel'), e.querySelector('.rs-run-tests').textContent]),
      error: document.querySelectorAll('svg.rs-diagram .rs-compare-error, .rs-runs-error').length,
      banner: document.querySelector('.rs-banner').hidden
    }));
    assert.deepEqual(got.rows.map((x) => x.accel), ['list', 'bounds', 'bvh', 'grid', 'octree', 'bsp']);
    assert.deepEqual(got.rows.map((x) => x.tests), runs.map((x) => String(x.primitive_tests)), 'the primitive tests of each accel.run');
    assert.deepEqual(got.rows.map((x) => x.text), runs.map((x) => String(x.primitive_tests)));
    assert.deepEqual(got.rows.map((x) => x.visits), runs.map((x) => String(x.node_visits)));
    assert.deepEqual(got.now, [run.accel]);
    assert.deepEqual(got.panel, runs.map((x) => [x.accel, String(x.primitive_tests)]), 'the runs in the panel');
    assert.equal(got.error, 0, 'all agree: no error');
    assert.equal(got.banner, true);
    assert.equal(await value(page, 'primitive_tests'), String(run.primitive_tests));
  }
  /* The steps nested in each run are there as before, and the document's runs stay in view. */
  for (const kind of ['grid.cell', 'octree.cell', 'bsp.node', 'bvh.node', 'bounds.visit']) {
    const i = trace.steps.findIndex((s) => s.kind === kind);
    const r = await go(page, i);
    assert.equal(r.kind, kind);
    assert.equal(r.placeholder, false, kind);
    assert.equal(r.error, null, kind);
    assert.equal(await page.locator('.rs-trace-summary .rs-runs-table .rs-run-row').count(), 6, kind);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('--accel all: a disagreement (agree false, errors) is shown as an error', async () => {
  const file = 'accel-all-disagree.json', trace = traces[file];
  const {page, errors, context} = await open(file);
  const bad = trace.errors[0].accel;
  const banner = await page.evaluate(() => { const b = document.querySelector('.rs-banner'); return {hidden: b.hidden, cls: b.className, text: b.textContent}; });
  assert.equal(banner.hidden, false, 'the document-level error');
  assert.match(banner.cls, /rs-accel-error/);
  assert.ok(banner.text.includes(bad) && banner.text.includes(trace.errors[0].message), banner.text);
  const run = trace.steps.find((s) => s.kind === 'accel.run' && s.accel === bad);
  await go(page, trace.steps.indexOf(run));
  const got = await page.evaluate(() => ({
    svgError: [...document.querySelectorAll('svg.rs-diagram .rs-compare-error text')].map((e) => e.textContent),
    badRow: [...document.querySelectorAll('svg.rs-diagram .rs-compare-bad')].map((e) => e.getAttribute('data-accel')),
    panelError: (document.querySelector('.rs-formulas .rs-runs-error') || {}).textContent || null,
    tone: [...document.querySelectorAll('.rs-fline.rs-tone-miss')].map((e) => e.textContent)
  }));
  assert.equal(got.svgError.length, 1);
  assert.ok(got.svgError[0].includes(bad));
  assert.deepEqual(got.badRow, [bad]);
  assert.ok(got.panelError && got.panelError.includes(bad));
  assert.ok(got.tone.some((t) => /DISAGREES/.test(t)));
  /* Switching the language keeps the error, relabelled. */
  await page.click('button[data-lang="pt"]');
  assert.match(await page.textContent('.rs-banner'), /n\u00e3o concordam/);
  /* A step of a run that agrees still shows the document's error in the summary. */
  await go(page, 1);
  assert.equal(await page.locator('.rs-trace-summary .rs-runs-error').count(), 1);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a ray that misses every structure: the root misses and six runs that hit nothing', async () => {
  const file = 'accel-all-miss.json', trace = traces[file];
  const {page, errors, context} = await open(file);
  for (let i = 0; i < trace.steps.length; i++) {
    const r = await go(page, i);
    assert.equal(r.placeholder, false, 'step ' + i);
    assert.equal(r.error, null, 'step ' + i);
  }
  const miss = {'grid.setup': 'the ray misses the grid\u2019s box', 'octree.cell': 'the ray misses the root cell', 'bsp.node': 'the ray misses the root cell'};
  for (const kind of Object.keys(miss)) {
    const s = trace.steps.find((x) => x.kind === kind);
    assert.equal(s.hit, false, kind);
    await go(page, trace.steps.indexOf(s));
    const captions = await page.$$eval('svg.rs-diagram .rs-caption', (e) => e.map((x) => x.textContent));
    assert.ok(captions.some((c) => c.startsWith(miss[kind])), kind + ': ' + captions.join(' | '));
  }
  await go(page, 0);
  const hits = await page.$$eval('svg.rs-diagram .rs-compare-hit', (e) => e.map((x) => x.textContent));
  assert.deepEqual(hits, ['\u2014', '\u2014', '\u2014', '\u2014', '\u2014', '\u2014']);
  assert.equal(await page.locator('svg.rs-diagram .rs-compare-error').count(), 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('point location: a locate trace loads with no error, shows P and its final cell', async () => {
  const finals = {'locate-bsp.json': '.rs-locate-final', 'locate-octree.json': '.rs-locate-final-box', 'locate-grid.json': '.rs-locate-final'};
  for (const file of Object.keys(finals)) {
    const trace = traces[file];
    const {page, errors, context} = await open(file);
    assert.match(await page.textContent('.rs-source'), /locate P = \(0\.1, 0\.6, \u22122\.6\)/);
    assert.doesNotMatch(await page.textContent('.rs-source'), /pixel/);
    for (let i = 0; i < trace.steps.length; i++) {
      const r = await go(page, i);
      assert.equal(r.placeholder, false, file + ' step ' + i);
      assert.equal(r.error, null, file + ' step ' + i);
      assert.equal(await page.locator('svg.rs-diagram .rs-step > .rs-locate-point').count(), 1, 'P is drawn');
      assert.equal(await page.locator('svg.rs-diagram .rs-locate-card .rs-trow').count(), Math.min(8, file === 'locate-grid.json' ? 1 : i + 1));
    }
    /* The last step: the final cell, drawn and named as the document's "cell" names it. */
    assert.equal(await page.locator('svg.rs-diagram .rs-step > ' + finals[file]).count(), 1, file);
    const text = await page.textContent('svg.rs-diagram .rs-locate-final-text');
    const cell = trace.cell;
    if (cell.node !== undefined) assert.ok(text.includes(String(cell.node)), text);
    else assert.ok(text.includes('(' + cell.cell.join(', ') + ')'), text);
    assert.ok(text.includes(cell.prims.length + ' prims'), text);
    assert.match(await page.textContent('.rs-trace-summary'), /final cell/);
    /* The top view draws too. */
    await page.click('button[data-mode="top"]');
    const top = await go(page, trace.steps.length - 1);
    assert.equal(top.error, null);
    assert.equal(await page.locator('svg.rs-diagram .rs-step > ' + finals[file]).count(), 1, file + ' (top view)');
    assert.deepEqual(errors, [], file);
    await context.close();
  }
});

test('odd or missing fields never throw: each field of each new kind removed, nulled or garbled', async () => {
  const {page, errors, context} = await open('accel-all.json');
  const kinds = ['grid.setup', 'grid.cell', 'octree.cell', 'bsp.node', 'bsp.locate', 'octree.locate', 'grid.locate', 'accel.run'];
  const samples = [];
  for (const f of FIXTURES) {
    for (const k of kinds) {
      const list = traces[f].steps.filter((s) => s.kind === k);
      if (list.length) samples.push(list[0], list[list.length - 1]);
    }
  }
  const bad = await page.evaluate((samples) => {
    const p = window.RS.app.player, out = [];
    const odd = [undefined, null, 'x', -1, 1e308, 'nan', [], [1], {}, ['inf', '-inf', 'nan'], true];
    function attempt(step, label) {
      const view = p.view;
      try {
        const node = window.RS.diagrams[step.kind](step, view);
        if (!node || !node.nodeType) out.push(label + ': no node');
        window.RS.formulas[step.kind](step, p._ctx());
      } catch (e) { out.push(label + ': ' + e.message); }
    }
    for (const s of samples) {
      attempt({id: s.id, kind: s.kind}, s.kind + ' bare');
      for (const key of Object.keys(s)) {
        if (key === 'id' || key === 'kind') continue;
        for (const v of odd) {
          const c = Object.assign({}, s);
          if (v === undefined) delete c[key]; else c[key] = v;
          attempt(c, s.kind + '.' + key + ' = ' + JSON.stringify(v));
        }
      }
    }
    return out;
  }, samples);
  assert.deepEqual(bad.slice(0, 10), []);
  assert.deepEqual(errors, []);
  await context.close();
});

/* The real thing, when a built raystep is at hand (make test sets RAYSTEP). */
const raystepBin = H.raystepBin;

test('raystep trace --html inlines the new diagrams: a grid, octree and BSP page replays', {skip: raystepBin() ? false : 'no built raystep'}, async () => {
  const bin = raystepBin();
  const dir = H.tmpDir('html-accel');
  const {execFileSync} = require('child_process');
  const scene = path.join(H.FIXTURES, 'accel.scene.json');
  for (const [accel, kind] of [['grid', 'grid.cell'], ['octree', 'octree.cell'], ['bsp', 'bsp.node']]) {
    const out = path.join(dir, accel + '.html');
    execFileSync(bin, ['trace', scene, '--pixel', '26,18', '--accel', accel, '-o', path.join(dir, accel + '.json'), '--html', out], {stdio: 'ignore'});
    const trace = JSON.parse(fs.readFileSync(path.join(dir, accel + '.json'), 'utf8'));
    const i = trace.steps.findIndex((s) => s.kind === kind);
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(require('url').pathToFileURL(out).href + '#step=' + i);
    assert.equal(await H.currentStep(page), i);
    assert.equal(await page.getAttribute('svg.rs-diagram', 'data-kind'), kind);
    assert.equal(await page.evaluate(() => document.querySelector('svg.rs-diagram').classList.contains('rs-is-placeholder')), false, accel);
    assert.deepEqual(errors, [], accel);
    await context.close();
  }
});
