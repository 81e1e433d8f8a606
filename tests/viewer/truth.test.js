/* truth.test.js: the pictures say what the steps say (issue 12, item 8). Every step of
 * every lesson trace, and every step of traces of generated scenes (random spheres,
 * ellipsoids, cylinders, cones, boxes and triangles, pixels on and near their
 * silhouettes, hits and misses), is drawn in Chromium and checked:
 *   (a) in a test step with hit false, no cut section of the tested object meets the
 *       drawn ray; with hit true, the drawn ray meets it at the drawn hit point;
 *   (b) no two labels' boxes overlap;
 *   (c) no inset covers the hit point or the tested object's centre;
 *   (d) in any view (the ray plane and the top view), an outline marked
 *       data-section="projected" (a shape the drawing plane does not cut) is drawn
 *       dashed, never solid like a cut section.
 * The drawing says what it draws through data-object, data-section ("cut" or
 * "projected"), data-role="ray" (with data-seg, the stretch drawn) and
 * data-role="label". Each check's violations are counted and printed (the count
 * before a fix is what that fix is measured by), then asserted to be zero. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');
const H = require('./helpers.js');

let browser;
after(async () => { if (browser) await browser.close(); });
before(async () => { browser = await H.launch(); });

const TEST_KINDS = ['sphere.algebraic', 'sphere.geometric', 'ellipsoid', 'cylinder', 'cone', 'box', 'triangle.edges',
  'triangle.barycentric', 'polygon', 'plane'];

/* A small deterministic generator (the scenes must be the same on every run). */
function rng(seed) {
  let s = seed >>> 0;
  return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 4294967296; };
}

/* Random scenes in front of a camera at the origin looking down −z, and for each the
 * pixels on and near the silhouettes of its objects: the projection of the centre
 * and of points at the object's radius times 0.9, 1.0 and 1.1 from it. */
function generatedScenes(dir) {
  const rnd = rng(12);
  const W = 96, H = 72, tanT = Math.tan(30 * Math.PI / 180), tanP = tanT * H / W;
  const pixelOf = (P) => {
    const x = P[0] / -P[2], y = P[1] / -P[2];
    return [Math.floor((x / tanT + 1) / 2 * W), Math.floor((1 - y / tanP) / 2 * H)];
  };
  const out = [];
  for (let k = 0; k < 6; k++) {
    const objects = [];
    const centres = [];
    const types = ['sphere', 'ellipsoid', 'cylinder', 'cone', 'box', 'triangle'];
    for (let q = 0; q < types.length; q++) {
      const C = [(rnd() - 0.5) * 5, (rnd() - 0.5) * 3, -5 - rnd() * 5];
      const r = 0.4 + rnd() * 0.6;
      const type = types[(q + k) % types.length];
      if (type === 'sphere') objects.push({type, center: C, radius: r});
      else if (type === 'ellipsoid') objects.push({type, center: C, radii: [r, r * (0.5 + rnd()), r * (0.5 + rnd())]});
      else if (type === 'cylinder' || type === 'cone') {
        const a = [rnd() - 0.5, 1, rnd() - 0.5], l = Math.hypot(...a);
        objects.push({type, base: C.map((c, i) => c - a[i] / l * r), axis: a.map((x) => x / l), radius: r * 0.7, height: 2 * r});
      } else if (type === 'box') objects.push({type, min: C.map((c) => c - r * 0.8), max: C.map((c) => c + r * 0.8)});
      else objects.push({type, vertices: [[C[0] - r, C[1] - r, C[2]], [C[0] + r, C[1] - r * 0.5, C[2] - r], [C[0], C[1] + r, C[2] + r * 0.5]]});
      objects[objects.length - 1].name = type + ' ' + q;
      centres.push([C, r]);
    }
    const scene = {camera: {eye: [0, 0, 0], towards: [0, 0, -1], up: [0, 1, 0], half_angle: 30},
      image: {width: W, height: H}, lights: [{type: 'point', position: [2, 4, 2]}], objects};
    const file = path.join(dir, 'gen' + k + '.scene.json');
    fs.writeFileSync(file, JSON.stringify(scene));
    const pixels = new Set();
    centres.forEach(([C, r]) => {
      [0, 0.9, 1.0, 1.1].forEach((f) => {
        const a = rnd() * 2 * Math.PI;
        const P = [C[0] + Math.cos(a) * r * f, C[1] + Math.sin(a) * r * f, C[2]];
        const [i, j] = pixelOf(P);
        if (i >= 0 && i < W && j >= 0 && j < H) pixels.add(i + ',' + j);
      });
    });
    out.push({file, pixels: [...pixels]});
  }
  return out;
}

function generatedTraces() {
  const bin = H.raystepBin();
  assert.ok(bin, 'no raystep binary (set RAYSTEP)');
  const dir = H.tmpDir('truth');
  const traces = [];
  for (const g of generatedScenes(dir)) {
    g.pixels.forEach((px, k) => {
      const args = ['trace', g.file, '--pixel', px];
      if (k % 2) args.push('--sphere', 'geometric', '--triangle', 'barycentric');
      const trace = JSON.parse(execFileSync(bin, args, {encoding: 'utf8'}));
      traces.push({file: path.basename(g.file) + '@' + px, trace});
    });
  }
  return traces;
}

/* Runs in the page: the violations of (a), (b), (c) on every step of the open trace. */
function checkSteps(kinds) {
  const p = window.RS.app.player;
  const svg = document.querySelector('svg.rs-diagram');
  const out = {a: [], b: [], c: [], d: [], steps: 0, tests: 0};
  const inInset = (e) => !!e.closest('.rs-inset');
  const seg = (e) => (e.getAttribute('data-seg') || '').split(' ').map(Number);
  const dist2 = (p, a, b) => {
    const dx = b[0] - a[0], dy = b[1] - a[1], l = dx * dx + dy * dy;
    const t = l > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l)) : 0;
    return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
  };
  /* An outline sampled as a polyline (SVG px). */
  const samples = (e) => {
    const n = Math.max(8, Math.min(400, Math.ceil(e.getTotalLength() / 2)));
    const L = e.getTotalLength(), pts = [];
    for (let i = 0; i <= n; i++) { const q = e.getPointAtLength(L * i / n); pts.push([q.x, q.y]); }
    return pts;
  };
  /* The straight pieces of an open outline: a line, or a path of M and L commands. */
  const pieces = (e) => {
    if (e.tagName === 'line') return [[[+e.getAttribute('x1'), +e.getAttribute('y1')], [+e.getAttribute('x2'), +e.getAttribute('y2')]]];
    const out = [];
    let last = null;
    (e.getAttribute('d') || '').replace(/([ML])\s*([-\d.e]+)[\s,]+([-\d.e]+)/gi, (m, c, x, y) => {
      const q = [+x, +y];
      if (c.toUpperCase() === 'L' && last) out.push([last, q]);
      last = q;
      return m;
    });
    return out;
  };
  const orient = (a, b, c) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  const crosses = (a, b, c, d) => orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
  /* How much the drawn ray meets an outline, leaving out its first 4 px: for a closed
   * outline the px of the ray inside its fill (a grazing miss may touch the stroke),
   * for an open one (a section line) the pieces it properly crosses. */
  const meets = (e, s) => {
    const L = Math.hypot(s[2] - s[0], s[3] - s[1]), n = Math.max(2, Math.ceil(L));
    const closed = e.tagName === 'circle' || /Z\s*$/i.test(e.getAttribute('d') || '');
    if (!closed) {
      const k0 = Math.min(1, 4 / Math.max(L, 1));
      const a = [s[0] + (s[2] - s[0]) * k0, s[1] + (s[3] - s[1]) * k0], b = [s[2], s[3]];
      return pieces(e).filter((pc) => crosses(a, b, pc[0], pc[1])).length * 3;
    }
    let count = 0;
    /* A ray leaving a surface (a shadow ray, a self-hit) touches it at its origin. */
    for (let i = Math.ceil(4 * n / Math.max(L, 1)); i <= n; i++) {
      const dp = svg.createSVGPoint();
      dp.x = s[0] + (s[2] - s[0]) * i / n;
      dp.y = s[1] + (s[3] - s[1]) * i / n;
      if (e.isPointInFill(dp)) count++;
    }
    return count;
  };
  const nearOutline = (e, q) => {
    if (e.tagName === 'circle') return Math.abs(Math.hypot(q[0] - +e.getAttribute('cx'), q[1] - +e.getAttribute('cy')) - +e.getAttribute('r')) < 3;
    const pts = samples(e);
    for (let k = 1; k < pts.length; k++) if (dist2(q, pts[k - 1], pts[k]) < 3) return true;
    return false;
  };
  const box = svg.getBoundingClientRect();
  for (let i = 0; i < p.ix.n; i++) {
    p.go(i);
    out.steps++;
    const step = p.step();
    const layer = svg.querySelector('.rs-layer-step');
    /* (b) labels: screen boxes of every visible label, the context's and the step's. */
    const labels = [...document.querySelectorAll('svg.rs-diagram [data-role="label"], svg.rs-diagram-context [data-role="label"]')]
      .filter((e) => e.textContent.trim() !== '' && getComputedStyle(e).visibility !== 'hidden' && !e.closest('.rs-under-focus, .rs-collapsed'))
      .map((e) => ({e, r: e.getBoundingClientRect()})).filter((x) => x.r.width > 0 && x.r.height > 0);
    for (let u = 0; u < labels.length; u++) {
      for (let v = u + 1; v < labels.length; v++) {
        const A = labels[u].r, B = labels[v].r;
        const ox = Math.min(A.right, B.right) - Math.max(A.left, B.left), oy = Math.min(A.bottom, B.bottom) - Math.max(A.top, B.top);
        if (ox > 1.5 && oy > 1.5) out.b.push(i + ': "' + labels[u].e.textContent + '" / "' + labels[v].e.textContent + '"');
      }
    }
    /* (d) projected outlines, the context's and the step's, are dashed. */
    document.querySelectorAll('svg.rs-diagram [data-section="projected"], svg.rs-diagram-context [data-section="projected"]').forEach((e) => {
      if (e.closest('.rs-under-focus, .rs-collapsed')) return;
      const cs = getComputedStyle(e);
      if (cs.display === 'none' || cs.visibility === 'hidden' || cs.stroke === 'none' || parseFloat(cs.strokeWidth) === 0) return;
      if (cs.strokeDasharray === 'none' || cs.strokeDasharray === '') out.d.push(i + ': object ' + e.getAttribute('data-object') + ' projected but drawn solid (' + e.tagName + ')');
    });
    if (kinds.indexOf(step.kind) < 0 || typeof step.object !== 'number') continue;
    out.tests++;
    /* (c) insets over the hit point or the object's centre. */
    const insets = [...layer.querySelectorAll('.rs-inset')].filter((e) => !e.classList.contains('rs-collapsed'))
      .map((e) => (e.querySelector('.rs-inset-card') || e).getBoundingClientRect());
    const under = (q) => insets.some((r) => q[0] > r.left && q[0] < r.right && q[1] > r.top && q[1] < r.bottom);
    const hitDot = [...layer.querySelectorAll('.rs-root-chosen .rs-dot')].filter((e) => !inInset(e))[0];
    if (hitDot) {
      const r = hitDot.getBoundingClientRect(), q = [(r.left + r.right) / 2, (r.top + r.bottom) / 2];
      if (under(q)) out.c.push(i + ': hit point under an inset');
    }
    const obj = (p.trace.objects || []).find((o) => o.id === step.object);
    const b = obj && obj.bounds;
    if (b && b.min.every(Number.isFinite) && b.max.every(Number.isFinite)) {
      const s = p.view.pt(b.min.map((x, k) => (x + b.max[k]) / 2));
      const q = [box.left + s[0], box.top + s[1]];
      if (q[0] > box.left && q[0] < box.right && q[1] > box.top && q[1] < box.bottom && under(q)) out.c.push(i + ': centre of object ' + step.object + ' under an inset');
    }
    /* (a) the drawn ray against the object's cut sections. */
    const ray = [...layer.querySelectorAll('[data-role="ray"][data-seg]')].filter((e) => !inInset(e) && !e.classList.contains('rs-projected'))[0];
    if (!ray) continue;
    const s = seg(ray);
    const cuts = [...layer.querySelectorAll('[data-object="' + step.object + '"][data-section="cut"]')].filter((e) => !inInset(e));
    if (step.hit === false) {
      cuts.forEach((e) => { if (meets(e, s) > 2) out.a.push(i + ' ' + step.kind + ': a miss whose ray crosses the cut section'); });
    } else if (step.hit === true && cuts.length) {
      const dotR = hitDot && hitDot.getBoundingClientRect();
      const q = dotR && [(dotR.left + dotR.right) / 2 - box.left, (dotR.top + dotR.bottom) / 2 - box.top];
      if (!q) out.a.push(i + ' ' + step.kind + ': a hit with no hit point drawn');
      else if (dist2(q, [s[0], s[1]], [s[2], s[3]]) > 3 || !cuts.some((e) => nearOutline(e, q))) out.a.push(i + ' ' + step.kind + ': the hit point is not where the ray meets the section');
    }
  }
  return out;
}

async function walk(traces, tag, mode) {
  const site = H.site(traces.map((t) => ({file: t.file.replace(/[^\w.-]/g, '_'), trace: t.trace})), tag);
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.evaluate(() => window.RS.app.player.setLang('en'));
  /* RS_TRUTH_MODE=camera measures the lecture's camera plane for every step (the
   * drawing before the test planes); the default is the viewer's own choice. */
  const m = mode || process.env.RS_TRUTH_MODE;
  if (m) await page.evaluate((m) => window.RS.app.player.setMode(m), m);
  const total = {a: [], b: [], c: [], d: [], steps: 0, tests: 0};
  for (let k = 0; k < traces.length; k++) {
    await page.evaluate((k) => window.RS.app.player.openLesson(k), k);
    const r = await page.evaluate(checkSteps, TEST_KINDS);
    for (const key of ['a', 'b', 'c', 'd']) total[key].push(...r[key].map((m) => traces[k].file + ' #' + m));
    total.steps += r.steps;
    total.tests += r.tests;
  }
  await context.close();
  assert.deepEqual(errors, []);
  console.log(`# ${tag}: ${total.steps} steps (${total.tests} tests): (a) ${total.a.length}, (b) ${total.b.length}, (c) ${total.c.length}, (d) ${total.d.length} violations`);
  for (const key of ['a', 'b', 'c', 'd']) total[key].slice(0, 8).forEach((m) => console.log(`#   (${key}) ${m}`));
  return total;
}

test('generated scenes: every step tells the truth (a), labels apart (b), insets clear (c)', async () => {
  const traces = generatedTraces();
  const t = await walk(traces, 'generated');
  assert.ok(t.steps >= 200, `only ${t.steps} steps`);
  assert.ok(t.tests >= 100, `only ${t.tests} test steps`);
  assert.deepEqual(t.a, [], '(a) a miss drawn as a hit or a hit off its point');
  assert.deepEqual(t.b, [], '(b) overlapping labels');
  assert.deepEqual(t.c, [], '(c) an inset over the subject');
  assert.deepEqual(t.d, [], '(d) a projected outline drawn solid');
});

test('lesson traces: every step tells the truth (a), labels apart (b), insets clear (c)', async () => {
  const traces = H.allTraces().filter((t) => t.dir !== H.FIXTURES && t.trace.mode !== 'locate');
  assert.ok(traces.length >= 40);
  const t = await walk(traces, 'lessons');
  assert.deepEqual(t.a, [], '(a) a miss drawn as a hit or a hit off its point');
  assert.deepEqual(t.b, [], '(b) overlapping labels');
  assert.deepEqual(t.c, [], '(c) an inset over the subject');
  assert.deepEqual(t.d, [], '(d) a projected outline drawn solid');
});

/* The top view cuts nothing: every outline in it is a projection, and must look like one. */
test('lesson traces, top view: projected outlines are dashed (d)', async () => {
  const traces = H.allTraces().filter((t) => t.dir !== H.FIXTURES && t.trace.mode !== 'locate');
  const t = await walk(traces, 'lessons-top', 'top');
  assert.deepEqual(t.d, [], '(d) a projected outline drawn solid');
});
