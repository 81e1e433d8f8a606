/* The diagrams of the other primitives and the accelerators, in headless Chromium:
 * box, cylinder, cone, ellipsoid, polygon (edges and crossings), meshes, bounds.* and
 * bvh.node draw on real traces (tests/viewer/fixtures) with no console error and no
 * placeholder; the polygon's parity strip is the trace's; the BVH greys its pruned
 * nodes; the header shows the accelerator (figures for slides: figures.test.js). */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('./helpers.js');

const FILES = ['lesson10-box-inside.json', 'lesson11-top-cap.json', 'lesson11-above-apex.json', 'lesson12-star.json',
  'lesson08-bounds-break.json', 'lesson08-bvh.json', 'torus-bvh.json'];
const NEW_KINDS = ['box', 'cylinder', 'cone', 'ellipsoid', 'polygon', 'bounds.test', 'bounds.sort', 'bounds.visit', 'bvh.node'];

let browser, site, traces;

before(async () => {
  browser = await H.launch();
  traces = FILES.map((f) => ({file: f, trace: H.loadFixture(f)}));
  site = H.site(traces, 'primitives');
});
after(async () => { if (browser) await browser.close(); });

async function open(file, hash) {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url + (hash || ''));
  await page.evaluate((k) => { window.RS.app.player.setLang('en'); window.RS.app.player.openLesson(k); }, FILES.indexOf(file));
  return {page, errors, context};
}

test('every step of the new kinds draws its own diagram, in both views and both themes, with no error', async () => {
  const seen = {};
  for (const {file, trace} of traces) {
    const {page, errors, context} = await open(file);
    for (const theme of ['light', 'dark']) {
      for (const mode of ['ray', 'top']) {
        const res = await page.evaluate(({kinds, theme, mode}) => {
          const p = window.RS.app.player;
          p.setTheme(theme); p.setMode(mode);
          const out = {bad: [], kinds: {}};
          for (let i = 0; i < p.ix.n; i++) {
            p.go(i);
            const kind = p.step().kind, svg = document.querySelector('svg.rs-diagram');
            if (p.lastError) { out.bad.push(i + ' ' + kind + ': ' + p.lastError.message); p.lastError = null; }
            if (kinds.indexOf(kind) < 0) continue;
            out.kinds[kind] = (out.kinds[kind] || 0) + 1;
            if (svg.classList.contains('rs-is-placeholder') || svg.querySelector('.rs-placeholder')) out.bad.push(i + ' ' + kind + ': placeholder');
            if (svg.querySelectorAll('.rs-step *').length < 5) out.bad.push(i + ' ' + kind + ': nearly empty');
            /* The formula panel has the step's numbers. */
            if (!document.querySelector('.rs-formulas .rs-fline')) out.bad.push(i + ' ' + kind + ': no formula');
          }
          return out;
        }, {kinds: NEW_KINDS, theme, mode});
        assert.deepEqual(res.bad, [], file + ' ' + theme + ' ' + mode);
        for (const k in res.kinds) seen[k] = true;
      }
    }
    assert.deepEqual(errors, [], file);
    await context.close();
  }
  assert.deepEqual(NEW_KINDS.filter((k) => !seen[k]), [], 'every new kind was drawn');
});

test('box: the faces tried, each with its candidate point; the exit when the origin is inside', async () => {
  const {page, errors, context} = await open('lesson10-box-inside.json');
  const trace = H.loadFixture('lesson10-box-inside.json');
  const room = trace.steps.find((s) => s.kind === 'box' && s.exit);
  assert.ok(room, 'the fixture has an exit');
  await page.evaluate((i) => window.RS.app.player.go(i), room.id);
  const got = await page.evaluate(() => ({
    faces: document.querySelectorAll('svg.rs-diagram .rs-face').length,
    far: document.querySelectorAll('svg.rs-diagram .rs-face-far').length,
    chosen: document.querySelectorAll('svg.rs-diagram .rs-face-chosen').length,
    rows: [...document.querySelectorAll('svg.rs-diagram .rs-trow')].map((r) => r.textContent),
    focusShape: document.querySelector('svg.rs-diagram .rs-focus .rs-shape') !== null
  }));
  assert.equal(got.faces, room.faces.length);
  assert.equal(got.far, room.faces.filter((f) => f.front === false).length);
  assert.equal(got.chosen, 1);
  assert.ok(got.focusShape);
  assert.ok(got.rows.some((r) => r.startsWith('z min') && r.includes('nearest')), got.rows.join(' | '));
  assert.deepEqual(errors, []);
  await context.close();
});

test('quadrics: the exact section, the roots beyond the height greyed, the caps, the quadratic', async () => {
  const {page, errors, context} = await open('lesson11-top-cap.json');
  const trace = H.loadFixture('lesson11-top-cap.json');
  const cyl = trace.steps.find((s) => s.kind === 'cylinder' && s.part === 'top');
  await page.evaluate((i) => window.RS.app.player.go(i), cyl.id);
  const got = await page.evaluate(() => {
    const svg = document.querySelector('svg.rs-diagram');
    const shape = svg.querySelector('.rs-focus.rs-obj-quadric path.rs-shape');
    return {
      d: shape ? shape.getAttribute('d').length : 0,
      infinite: svg.querySelectorAll('.rs-quadric-infinite').length,
      beyond: svg.querySelectorAll('.rs-point.rs-beyond').length,
      chosen: [...svg.querySelectorAll('.rs-root-chosen .rs-label')].map((t) => t.textContent),
      plot: svg.querySelectorAll('.rs-plot-curve').length,
      rows: [...svg.querySelectorAll('.rs-trow')].map((r) => r.getAttribute('class'))
    };
  });
  assert.ok(got.d > 50, 'the cylinder\'s section is drawn');
  assert.equal(got.infinite, 1, 'the infinite surface, faint');
  assert.equal(got.beyond, cyl.roots.filter((r) => !r.within).length, 'roots beyond the height, greyed');
  assert.deepEqual(got.chosen, ['top \u2713']);
  assert.equal(got.plot, 1);
  assert.equal(got.rows.length, cyl.roots.length + cyl.caps.length);
  assert.equal(got.rows.filter((c) => /rs-row-hit/.test(c)).length, 1);
  /* The section is the exact surface: sample points of the contour satisfy x² + y² = r² or lie on a cap. */
  const res = await page.evaluate((s) => {
    const p = window.RS.app.player, v = p._makeView(), G = window.RS.geom;
    const path = document.querySelector('svg.rs-diagram .rs-focus.rs-obj-quadric path.rs-shape').getAttribute('d');
    const nums = path.match(/-?\d+(\.\d+)?/g).map(Number);
    let worst = 0;
    for (let k = 0; k + 1 < nums.length; k += 2 * 7) {
      const q = v.inv([nums[k], nums[k + 1]]);
      const X = G.add(v.frame.Q, G.add(G.scale(v.frame.ex, q[0]), G.scale(v.frame.ey, q[1])));
      const r = G.sub(X, s.base), h = G.dot(r, s.axis), rho = Math.sqrt(Math.max(0, G.dot(r, r) - h * h));
      const dist = Math.min(Math.abs(rho - s.radius), Math.abs(h), Math.abs(h - s.height));
      worst = Math.max(worst, dist);
    }
    return {worst, px: v.world(1)};
  }, cyl);
  assert.ok(res.worst < res.px * 2.5, 'contour within 2.5 px of the surface: ' + JSON.stringify(res));
  assert.deepEqual(errors, []);
  await context.close();
});

test('polygon: the parity strip shows the trace\'s parities, edge by edge with ↓ ↑ and clicks', async () => {
  const {page, errors, context} = await open('lesson12-star.json');
  const trace = H.loadFixture('lesson12-star.json');
  const star = trace.steps.find((s) => s.kind === 'polygon' && s.method === 'crossings');
  await page.evaluate((i) => window.RS.app.player.go(i), star.id);
  const cells = () => page.$$eval('svg.rs-diagram .rs-strip-cell', (els) => els.map((e) => ({
    edge: +e.getAttribute('data-edge'), parity: e.getAttribute('data-parity'), crossed: e.getAttribute('data-crossed'),
    text: [...e.querySelectorAll('.rs-strip-text')].map((t) => t.textContent), now: e.classList.contains('rs-strip-now')})));
  let got = await cells();
  assert.equal(got.length, star.edges.length);
  got.forEach((c, k) => {
    assert.equal(c.edge, k);
    assert.equal(c.parity, star.edges[k].parity ? 'odd' : 'even', 'parity of edge ' + k);
    assert.equal(c.crossed, String(star.edges[k].crossed));
    assert.deepEqual(c.text, [star.edges[k].crossed ? '\u00d7' : '\u00b7', star.edges[k].parity ? '1' : '0']);
  });
  assert.equal(got.filter((c) => c.now).length, 0, 'the whole test at first');
  /* One crossing mark on the half-line per crossed edge. */
  assert.equal(await page.locator('svg.rs-diagram .rs-crossing').count(), star.edges.filter((e) => e.crossed).length);
  /* ↓ walks the edges: the current one is highlighted, the later ones greyed. */
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  got = await cells();
  assert.deepEqual(got.filter((c) => c.now).map((c) => c.edge), [1]);
  assert.equal(await page.locator('svg.rs-diagram .rs-strip-later').count() >= star.edges.length - 2, true);
  assert.match(await page.textContent('.rs-sub-text'), /Edge 2 of 10/);
  assert.equal(await page.locator('.rs-fline.rs-tone-cur').count(), 1, 'its formula line is marked');
  /* A click on a cell selects that edge. */
  await page.click('svg.rs-diagram .rs-strip-cell[data-edge="6"]');
  got = await cells();
  assert.deepEqual(got.filter((c) => c.now).map((c) => c.edge), [6]);
  assert.equal(await H.currentStep(page), star.id, 'the step stays');
  await page.keyboard.press('ArrowUp');
  assert.equal(await page.evaluate(() => window.RS.app.player.sub), 5);
  /* → goes to the next step as always, and the sub-step is forgotten. */
  await page.keyboard.press('ArrowRight');
  assert.equal(await H.currentStep(page), star.id + 1);
  assert.equal(await page.evaluate(() => window.RS.app.player.sub), null);
  /* The convex one: the edge test, in the polygon's plane, untested edges marked. */
  const hex = trace.steps.find((s) => s.kind === 'polygon' && s.method === 'edges');
  await page.evaluate((i) => window.RS.app.player.go(i), hex.id);
  const inside = await page.$$eval('svg.rs-diagram .rs-strip-cell', (els) => els.map((e) => e.getAttribute('data-inside')));
  assert.deepEqual(inside, hex.vertices.map((v, k) => (hex.edges[k] ? String(hex.edges[k].inside) : 'untested')));
  assert.deepEqual(errors, []);
  await context.close();
});

test('bounds: the sorted list, and the break with min_t and bv_t side by side', async () => {
  const {page, errors, context} = await open('lesson08-bounds-break.json');
  const trace = H.loadFixture('lesson08-bounds-break.json');
  const brk = trace.steps.find((s) => s.kind === 'bounds.visit' && s.decision === 'break');
  await page.evaluate((i) => window.RS.app.player.go(i), brk.id);
  const got = await page.evaluate(() => ({
    cmp: [...document.querySelectorAll('svg.rs-diagram .rs-cmp')].map((t) => t.textContent),
    rows: [...document.querySelectorAll('svg.rs-diagram .rs-trow')].map((r) => ({cls: r.getAttribute('class'), text: r.textContent})),
    gap: document.querySelectorAll('svg.rs-diagram .rs-break-gap').length,
    volumes: document.querySelectorAll('svg.rs-diagram .rs-volume').length
  }));
  const fmt = (x) => String(Number(x.toPrecision(4)));
  assert.deepEqual(got.cmp, ['min_t = ' + fmt(brk.min_t), '<', 'bv_t = ' + fmt(brk.bv_t)]);
  assert.equal(got.gap, 1);
  const sort = trace.steps.filter((s) => s.kind === 'bounds.sort' && s.parent === brk.parent)[0];
  assert.equal(got.rows.length, sort.order.length);
  assert.ok(/rs-row-now/.test(got.rows[sort.order.indexOf(brk.object)].cls), 'the current entry');
  assert.ok(got.volumes >= sort.order.length - 1);
  /* The candidate inside a visit knows the loop's previous min_t (the floor's t). */
  const inner = trace.steps.find((s) => s.kind === 'scene.closest' && s.parent !== brk.parent && trace.steps[s.parent].kind === 'bounds.visit' && trace.steps[s.parent].min_t !== 'inf');
  await page.evaluate((i) => window.RS.app.player.go(i), inner.id);
  const line = await page.textContent('.rs-formulas .rs-fline');
  assert.ok(line.includes(fmt(trace.steps[inner.parent].min_t)), line);
  assert.match(await page.textContent('.rs-accel-info'), /^bounds · 6 volumes$/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('bvh: boxes by depth in visit order, pruned ones greyed, the interval, the header summary', async () => {
  const {page, errors, context} = await open('torus-bvh.json');
  const trace = H.loadFixture('torus-bvh.json');
  const nodes = trace.steps.filter((s) => s.kind === 'bvh.node' && s.parent === 1);
  const last = nodes[nodes.length - 1];
  assert.ok(nodes.some((s) => s.pruned), 'the fixture prunes');
  await page.evaluate((i) => window.RS.app.player.go(i), last.id);
  const boxes = await page.$$eval('svg.rs-diagram .rs-bvh-boxes > .rs-bvh-box, svg.rs-diagram .rs-step > .rs-bvh-now', (els) => els.map((e) => {
    const o = e.querySelector('.rs-bvh-outline');
    return {node: +e.getAttribute('data-node'), order: +e.getAttribute('data-order'), pruned: e.getAttribute('data-pruned'),
            cls: e.getAttribute('class'), stroke: getComputedStyle(o).stroke};
  }));
  const grey = await page.evaluate(() => getComputedStyle(document.querySelector('.rs-app')).getPropertyValue('--ink-3').trim());
  const rgb = (hex) => 'rgb(' + [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)).join(', ') + ')';
  const drawn = boxes.filter((b) => b.order > 0).sort((a, b) => a.order - b.order);
  assert.equal(drawn.length, nodes.length, 'every node reached so far');
  drawn.forEach((b, k) => {
    assert.equal(b.node, nodes[k].node, 'visit order');
    assert.equal(b.pruned, String(nodes[k].pruned));
    if (nodes[k].pruned) {
      assert.match(b.cls, /rs-bvh-pruned/);
      assert.equal(b.stroke, rgb(grey), 'pruned: grey');
    } else {
      assert.match(b.cls, /rs-depth-\d/);
      assert.notEqual(b.stroke, rgb(grey));
    }
  });
  /* Colour by depth: the root and the deepest node reached differ. */
  const deepest = Math.max(...nodes.filter((s) => !s.pruned).map((s) => s.depth));
  assert.ok(deepest >= 3, 'the fixture reaches depth ' + deepest);
  assert.notEqual(drawn[0].stroke, drawn.find((b, k) => !nodes[k].pruned && nodes[k].depth === deepest).stroke);
  assert.equal(await page.locator('svg.rs-diagram .rs-interval-now').count(), 1);
  assert.equal(await page.locator('svg.rs-diagram .rs-trow.rs-row-now').count(), 1);
  /* Nodes reached before the current one only: the node before draws one fewer. */
  await page.evaluate((i) => window.RS.app.player.go(i), nodes[nodes.length - 2].id);
  const fewer = await page.locator('svg.rs-diagram .rs-bvh-boxes > .rs-bvh-box').count();
  assert.equal(fewer, drawn.length - 2, 'one fewer earlier node, and no current one among them');
  /* The mesh is drawn as its bounds and the triangles the trace tested. */
  const tri = trace.steps.filter((s) => s.kind.startsWith('triangle.')).length;
  assert.ok(tri > 0);
  assert.equal(await page.locator('svg.rs-diagram-context .rs-obj-mesh .rs-mesh-bounds').count(), 1);
  assert.ok((await page.getAttribute('svg.rs-diagram-context .rs-obj-mesh .rs-mesh-tris', 'd')).split('Z').length - 1 >= 1);
  const info = await page.textContent('.rs-accel-info');
  const ai = trace.accel_info;
  assert.equal(info, `bvh · ${ai.nodes} nodes · depth ${ai.depth} · SAH cost ${ai.sah_cost.toFixed(2)}`);
  assert.deepEqual(errors, []);
  await context.close();
});
