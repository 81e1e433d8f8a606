#!/usr/bin/env node
/* bench.js: how fast the viewer loads a 100,000-step trace and redraws a step.
 * Not a test (nothing is asserted): run `node tests/viewer/bench.js [STEPS]` and read
 * the numbers. The goals (issue 4): load under 1 s, a step change under 16 ms.
 * `node tests/viewer/bench.js --html PAGE.html` times a standalone page instead (see
 * standalonePage below), e.g. the Stanford bunny's pixel with --accel list:
 *     node tests/bench/mesh_scene.js ../shared/data/meshes/stanford-bunny.obj /tmp/bunny.json 640x480
 *     build/raystep trace /tmp/bunny.json --pixel 320,240 --accel list --html /tmp/bunny.html
 *     node tests/viewer/bench.js --html /tmp/bunny.html
 *
 * The synthetic trace has the shape of a real one at max_steps: one camera.ray, one
 * primary scene.intersect holding a sphere.algebraic or triangle.edges test plus a
 * scene.closest for each of many objects (2,000 objects drawn in the context), then a
 * shade with a shadow scene.intersect. Load is measured inside the page from the JSON
 * text to the first painted frame (parse + index + timeline + tree + first drawing);
 * a step change from go(n) to the end of style and layout. */
'use strict';
const path = require('path');
const H = require('./helpers.js');

function synthetic(nSteps) {
  const fix = H.loadFixture('lesson01-center.json');
  const cam = fix.steps[0];
  const objects = [];
  const N_OBJ = 2000;
  let seed = 7;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (let k = 0; k < N_OBJ; k++) {
    if (k % 4 === 3) {
      const c = [rnd() * 16 - 8, rnd() * 3 - 1, -rnd() * 20];
      objects.push({id: k, type: 'triangle', name: 'tri ' + k, material: 'default', first_prim: k, n_prims: 1,
        vertices: [c, [c[0] + 0.5, c[1], c[2]], [c[0], c[1] + 0.5, c[2] - 0.2]], N: [0, 0, 1], d: -c[2], area: 0.125,
        bounds: {min: [c[0], c[1], c[2] - 0.2], max: [c[0] + 0.5, c[1] + 0.5, c[2]]}});
    } else {
      const c = [rnd() * 16 - 8, rnd() * 3 - 1, -rnd() * 20];
      const r = 0.1 + rnd() * 0.3;
      objects.push({id: k, type: 'sphere', name: 'ball ' + k, material: 'default', first_prim: k, n_prims: 1, center: c, radius: r,
        bounds: {min: c.map((x) => x - r), max: c.map((x) => x + r)}});
    }
  }
  const P0 = cam.P0, V = cam.V;
  const steps = [Object.assign({}, cam, {id: 0}), {id: 1, parent: null, kind: 'scene.intersect', purpose: 'primary', accel: 'list', P0, V, t_min: 1e-6, t_max: 'inf', object: 5, prim: 5, t: 6.5}];
  let minT = 'inf';
  let k = 0;
  while (steps.length < nSteps - 4) {
    const o = objects[k % N_OBJ];
    const id = steps.length;
    if (o.type === 'sphere') {
      const t0 = 4 + rnd() * 10;
      steps.push({id, parent: 1, kind: 'sphere.algebraic', object: o.id, O: o.center, r: o.radius, P0, V, a: 1, b: -2 * t0 - 0.2,
        c: t0 * (t0 + 0.2), discriminant: 0.04, t0: t0, t1: t0 + 0.2, t: t0, hit: true});
      const accepted = minT === 'inf' || t0 < minT;
      if (accepted) minT = t0;
      steps.push({id: id + 1, parent: 1, kind: 'scene.closest', object: o.id, prim: o.id, t: t0, accepted, reason: accepted ? 'hit' : 'farther', min_t: minT});
    } else {
      steps.push({id, parent: 1, kind: 'triangle.edges', object: o.id, T: o.vertices, P0, V, plane: {N: [0, 0, 1], d: o.d, P0dotN: P0[2], VdotN: V[2], t: 9},
        P: [0, 0, 0], facing: true, edges: [0, 1, 2].map((e) => ({V1: o.vertices[e], V2: o.vertices[(e + 1) % 3], N1: [0, 1, 0], dot: e === 2 ? -1 : 1, inside: e !== 2})),
        inside: false, hit: false});
      steps.push({id: id + 1, parent: 1, kind: 'scene.closest', object: o.id, prim: o.id, t: null, accepted: false, reason: 'miss', min_t: minT});
    }
    k++;
  }
  const sid = steps.length;
  const P = [0, 0.2, -0.5];
  steps.push({id: sid, parent: null, kind: 'shade', object: 5, prim: 5, P, N: [0, 0, 1], flipped: false, E: V.map((x) => -x), material: 'default',
    kd: [0.8, 0.8, 0.8], ks: [0, 0, 0], n: 32, ambient: [0.1, 0.1, 0.1],
    lights: [{light: 0, L: [-0.4, 0.6, 0.6], NdotL: 0.6, facing: true, shadow_step: sid + 1, shadowed: false, diffuse: [0.4, 0.4, 0.4], R: [0.4, 0.6, 0.6], RdotE: 0.3, specular: [0, 0, 0]}],
    color: [0.5, 0.5, 0.5]});
  steps.push({id: sid + 1, parent: sid, kind: 'scene.intersect', purpose: 'shadow', accel: 'list', P0: P, V: [-0.4, 0.6, 0.6], t_min: 1e-6, t_max: 9, object: null, prim: null, t: null});
  steps.push({id: sid + 2, parent: sid + 1, kind: 'sphere.algebraic', object: 0, O: objects[0].center, r: objects[0].radius, P0: P, V: [-0.4, 0.6, 0.6], a: 1, b: 3, c: 4, discriminant: -7, t0: null, t1: null, t: null, hit: false});
  steps.push({id: sid + 3, parent: sid + 1, kind: 'scene.closest', object: 0, prim: 0, t: null, accepted: false, reason: 'miss', min_t: 9});
  return Object.assign({}, fix, {objects, steps, max_steps: nSteps, truncated: false});
}

/* Defines, in the page, window.__rsMeasure(label, targets, out): the time of go(k) to
 * the end of style and layout for each k, summed up as out[label] = {count, median,
 * p95, max}. Both benchmarks below time their step changes with it. */
function installMeasure() {
  window.__rsMeasure = function (label, targets, out) {
    const p = window.RS.app.player, t = [];
    for (const k of targets) {
      const t0 = performance.now();
      p.go(k);
      void document.body.offsetHeight;
      t.push(performance.now() - t0);
    }
    t.sort((a, b) => a - b);
    out[label] = {count: t.length, median: t[t.length >> 1], p95: t[Math.floor(t.length * 0.95)], max: t[t.length - 1]};
  };
}

/* A standalone page (`raystep trace SCENE --pixel I,J --html FILE`) opened as a student
 * opens it: the time from the start of the navigation to the first step drawn
 * (svg.rs-diagram at data-step 0, polled each frame, so up to one frame late), to
 * the whole trace indexed (the player's ix.complete), then step changes to the end
 * of layout. The goals (issue 13): first step under 1.5 s, a step under 50 ms. The
 * first step's time includes starting the page's own scripts, which a page of a small
 * trace pays too: on a loaded machine, time one for comparison, e.g.
 *     build/raystep trace lessons/01-first-image/scene.json --pixel 100,100 --html /tmp/small.html
 *     node tests/viewer/bench.js --html /tmp/small.html */
async function standalonePage(file) {
  const url = require('url').pathToFileURL(path.resolve(file)).href;
  const browser = await H.launch();
  const {page, errors} = await H.newPage(browser);
  const firstStep = [];
  for (let run = 0; run < 3; run++) {
    const t0 = Date.now();
    await page.goto(url, {waitUntil: 'commit', timeout: 120000});
    const handle = await page.waitForFunction(() => {
      const svg = document.querySelector('svg.rs-diagram');
      return svg && svg.getAttribute('data-step') === '0' ? performance.now() : false;
    }, null, {polling: 'raf', timeout: 120000});
    const inPage = await handle.jsonValue();
    const wall = Date.now() - t0;
    const done = await page.waitForFunction(() => {
      const p = window.RS && window.RS.app && window.RS.app.player;
      return p && p.ix && p.ix.complete !== false ? performance.now() : false;
    }, null, {polling: 100, timeout: 120000});
    firstStep.push({inPage, wall, indexed: await done.jsonValue()});
  }
  await page.evaluate(installMeasure);
  const steps = await page.evaluate(() => {
    const p = window.RS.app.player, n = p.ix.n;
    const out = {n, kinds: {}};
    const measure = (label, targets) => window.__rsMeasure(label, targets, out);
    const next = [];
    for (let i = 1; i <= 200; i++) next.push(i);
    measure('next step (\u2192) from the start', next);
    let seed = 3;
    const far = [];
    for (let i = 0; i < 200; i++) { seed = (seed * 69069 + 1) % 4294967296; far.push(seed % n); }
    measure('random jump', far);
    const late = [];
    for (let i = 0; i < 100; i++) late.push(n - 1 - i);
    measure('the last 100 steps', late);
    return out;
  });
  const key = await page.evaluate(() => new Promise((resolve) => {
    const p = window.RS.app.player;
    p.go(50000);
    const out = [];
    for (let i = 0; i < 100; i++) {
      const t0 = performance.now();
      document.dispatchEvent(new KeyboardEvent('keydown', {key: 'ArrowRight', bubbles: true}));
      void document.body.offsetHeight;
      out.push(performance.now() - t0);
    }
    out.sort((a, b) => a - b);
    resolve({index: p.index, median: out[50], p95: out[95]});
  }));
  await browser.close();
  const f = (x) => x.toFixed(1) + ' ms';
  console.log('raystep standalone page: ' + file + ' (' + (require('fs').statSync(file).size / 1e6).toFixed(1) + ' MB), ' + steps.n + ' steps; load average ' +
    require('os').loadavg().map((x) => x.toFixed(1)).join(' ') + ' on ' + require('os').cpus().length + ' cores');
  firstStep.forEach((r, i) => console.log('  load #' + (i + 1) + ': first step drawn at ' + f(r.inPage) + ' after navigation start (' + r.wall +
    ' ms from goto), whole trace indexed at ' + f(r.indexed)));
  for (const k of Object.keys(steps)) {
    if (typeof steps[k] !== 'object' || steps[k].count === undefined) continue;
    const r = steps[k];
    console.log('  step change, ' + k + ' (' + r.count + '): median ' + f(r.median) + ', p95 ' + f(r.p95) + ', max ' + f(r.max));
  }
  console.log('  key \u2192 (100 presses from step 50000, handler + layout): median ' + f(key.median) + ', p95 ' + f(key.p95) + ' (now at step ' + key.index + ')');
  if (errors.length) console.log('  console errors: ' + errors.join('\n'));
}

async function main() {
  const html = process.argv.indexOf('--html');
  if (html >= 0) return standalonePage(process.argv[html + 1]);
  const nSteps = parseInt(process.argv[2] || '100000', 10);
  const trace = synthetic(nSteps);
  const text = JSON.stringify(trace);
  const browser = await H.launch();
  const site = H.site(null, 'bench');
  const {page, errors} = await H.newPage(browser);
  await page.goto(site.url);
  await page.evaluate((t) => { window.__benchText = t; }, text);
  const load = [];
  for (let run = 0; run < 3; run++) {
    load.push(await page.evaluate(() => new Promise((resolve) => {
      const t0 = performance.now();
      const tr = window.RS.app.parseTrace(window.__benchText);
      const t1 = performance.now();
      window.RS.app.player.open(tr, {name: 'bench.json'});
      const t2 = performance.now();
      void document.body.offsetHeight;
      const t3 = performance.now();
      requestAnimationFrame(() => setTimeout(() => resolve({parse: t1 - t0, open: t2 - t1, layout: t3 - t2, firstFrame: performance.now() - t0}), 0));
    })));
  }
  const n = await page.evaluate(() => window.RS.app.player.ix.n);
  /* Step changes: neighbours (← →), far jumps, and the heaviest kinds. */
  await page.evaluate(installMeasure);
  const redraw = await page.evaluate((n) => {
    const p = window.RS.app.player;
    const times = {};
    const measure = (label, targets) => window.__rsMeasure(label, targets, times);
    /* Warm up (JIT, and the garbage of the three loads) before measuring. */
    for (let i = 0; i < 300; i++) { p.go((i * 7919) % n); void document.body.offsetHeight; }
    p.go(Math.floor(n / 2));
    const next = [];
    for (let i = 0; i < 200; i++) next.push(Math.floor(n / 2) + 1 + i);
    measure('next step (\u2192)', next);
    let seed = 3;
    const far = [];
    for (let i = 0; i < 200; i++) { seed = (seed * 69069 + 1) % 4294967296; far.push(seed % n); }
    measure('random jump', far);
    const late = [];
    for (let i = 0; i < 100; i++) late.push(n - 5 - 2 * i - (i % 2));
    measure('late scene.closest (50k earlier candidates)', late);
    measure('camera.ray / shade', [0, n - 4, 0, n - 4, 0, n - 4, 0, n - 4, 0, n - 4]);
    return times;
  }, n);
  /* Key presses (→) through the page's own handler, to the end of layout. */
  const key = await page.evaluate(() => {
    const p = window.RS.app.player;
    p.go(5000);
    const out = [];
    for (let i = 0; i < 100; i++) {
      const t0 = performance.now();
      document.dispatchEvent(new KeyboardEvent('keydown', {key: 'ArrowRight', bubbles: true}));
      void document.body.offsetHeight;
      out.push(performance.now() - t0);
    }
    out.sort((a, b) => a - b);
    return {index: p.index, median: out[50], p95: out[95]};
  });
  await browser.close();
  const f = (x) => x.toFixed(1) + ' ms';
  console.log('raystep viewer benchmark: ' + n + ' steps, ' + trace.objects.length + ' objects, ' + (text.length / 1e6).toFixed(1) + ' MB of JSON');
  load.forEach((l, i) => console.log('  load #' + (i + 1) + ': parse ' + f(l.parse) + ' + open ' + f(l.open) + ' + layout ' + f(l.layout) + ' = first frame ' + f(l.firstFrame)));
  for (const k of Object.keys(redraw)) {
    const r = redraw[k];
    console.log('  step change, ' + k + ' (' + r.count + '): median ' + f(r.median) + ', p95 ' + f(r.p95) + ', max ' + f(r.max));
  }
  console.log('  key \u2192 (100 presses, handler + layout): median ' + f(key.median) + ', p95 ' + f(key.p95) + ' (now at step ' + key.index + ')');
  if (errors.length) console.log('  console errors: ' + errors.join('\n'));
}

module.exports = {synthetic};
if (require.main === module) main().catch((e) => { console.error(e); process.exitCode = 1; });
