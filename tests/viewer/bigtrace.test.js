/* A big trace shows its first step before the whole trace is indexed (issue 13 item 5):
 * the player indexes the first steps when it opens a trace and the rest between
 * frames (viewer/player-traceindex.js, player.js _indexRest). The index built a
 * slice at a time is the index built at once; a step not yet indexed can be visited
 * at once; when all is indexed, the timeline and the tree are complete. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const H = require('./helpers.js');
const {synthetic} = require('./bench.js');

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

const N = 45000;   /* more than the steps indexed at once (player.js INDEX_FIRST) */

test('the index built a slice at a time equals the index built at once', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(H.site([], 'bigindex').url);
  const traces = [synthetic(6000)].concat(H.allTraces().slice(0, 6).map((t) => t.trace));
  for (const trace of traces) {
    const diff = await page.evaluate((text) => {
      const tr = JSON.parse(text);
      const whole = window.RS.player.buildIndex(tr);
      const part = window.RS.player.buildIndex(tr, 3);
      const bad = [];
      if (whole.complete !== true) bad.push('whole not complete');
      if (tr.steps.length > 3 && part.complete !== false) bad.push('part complete at once');
      /* In uneven slices, with a jump ahead (ensure) among them. */
      part.ensure(Math.floor(tr.steps.length / 2));
      while (!part.complete) part.more(7);
      for (const k of ['parent', 'depth', 'loop']) if (Array.from(whole[k]).join() !== Array.from(part[k]).join()) bad.push(k);
      if (whole.roots.join() !== part.roots.join()) bad.push('roots');
      for (let i = 0; i < tr.steps.length; i++) {
        if (String(whole.children[i] || '') !== String(part.children[i] || '')) { bad.push('children of ' + i); break; }
        if (whole.closestOf(tr.steps[i].id).join() !== part.closestOf(tr.steps[i].id).join()) { bad.push('closestOf ' + i); break; }
      }
      return {bad, n: tr.steps.length, done: part.done};
    }, JSON.stringify(trace));
    assert.deepEqual(diff.bad, [], 'steps: ' + diff.n);
    assert.equal(diff.done, diff.n);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a trace of ' + N + ' steps shows its first step before it is indexed, and any step at once', async () => {
  const trace = synthetic(N);
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(H.site([], 'bigtrace').url);
  const first = await page.evaluate((text) => {
    const p = window.RS.app.player;
    p.open(window.RS.app.parseTrace(text), {name: 'big.json'});
    /* Synchronously after open: the first step is drawn, the index is not whole. */
    const svg = document.querySelector('svg.rs-diagram');
    const out = {step: svg.getAttribute('data-step'), complete: p.ix.complete, done: p.ix.done, n: p.ix.n,
      ticks: document.querySelectorAll('.rs-ticks path').length};
    /* A step far ahead of the index: indexed through it, drawn with its parent. */
    const far = 31234;
    p.go(far);
    out.far = {step: svg.getAttribute('data-step'), done: p.ix.done, parentPos: p.ix.parent[far], parentId: p.ix.steps[far].parent,
      complete: p.ix.complete, head: document.querySelector('.rs-step-head').textContent};
    return out;
  }, JSON.stringify(trace));
  assert.equal(first.step, '0');
  assert.equal(first.n, N);
  assert.equal(first.complete, false, 'not indexed whole when the first step is drawn');
  assert.ok(first.done > 0 && first.done < N, 'done ' + first.done);
  assert.equal(first.ticks, 0, 'the timeline waits for the whole index');
  assert.equal(first.far.step, '31234');
  assert.ok(first.far.done > 31234 && first.far.complete === false, 'indexed through the step, not beyond: ' + first.far.done);
  assert.equal(first.far.parentPos, first.far.parentId, 'its parent known');
  assert.match(first.far.head, /#1 scene\.intersect/);
  /* Then the rest, between frames: the timeline and the tree follow. */
  await page.waitForFunction(() => window.RS.app.player.ix.complete === true, null, {timeout: 60000});
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0))));
  const done = await page.evaluate(() => {
    const p = window.RS.app.player;
    return {ticks: document.querySelectorAll('.rs-ticks path').length, roots: p.ix.roots.every((r) => p.rowOf[r] >= 0),
      row: p.rowOf[p.index], current: document.querySelectorAll('.rs-row.rs-current').length, index: p.index,
      closest: p.ix.closestOf(1).length};
  });
  assert.ok(done.ticks > 0, 'timeline drawn');
  assert.ok(done.roots, 'the tree lists every root');
  assert.ok(done.row > 0, 'the tree holds the step visited');
  assert.equal(done.current, 1, 'and shows it');
  assert.equal(done.index, 31234, 'still on the step visited');
  assert.equal(done.closest, trace.steps.filter((s) => s.kind === 'scene.closest' && s.parent === 1).length);
  /* End goes to the last step. */
  await page.keyboard.press('End');
  assert.equal(await H.currentStep(page), N - 1);
  assert.deepEqual(errors, []);
  await context.close();
});
