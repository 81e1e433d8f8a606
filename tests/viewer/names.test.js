/* A standalone page (`raystep trace --html`) whatever the scene's names hold: HTML's
 * script-data states ("<!--<script>", "</script>"), CDATA ends, U+2028 and U+2029
 * must neither end the inlined trace early nor blank the page. Built by raystep
 * itself (src/html.c), not by the test's own inliner. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');
const {pathToFileURL} = require('url');
const H = require('./helpers.js');

let browser;
before(async () => { browser = await H.launch(); });
after(async () => { if (browser) await browser.close(); });

const NAMES = ['<!--<script>', '</script>', ']]>', 'line\u2028sep\u2029para', '<!-- -->&amp;<\/b>'];

test('awkward object names keep the standalone page whole', async (t) => {
  const bin = H.raystepBin();
  assert.ok(bin, 'needs build/raystep (make test builds it)');
  const dir = H.tmpDir('names');
  const scene = {
    camera: {eye: [0, 0, 6], towards: [0, 0, -1], up: [0, 1, 0], half_angle: 30},
    image: {width: 40, height: 30},
    lights: [{type: 'point', position: [2, 3, 6]}],
    objects: NAMES.map((name, k) => ({type: 'sphere', name: name, center: [-4 + 2 * k, 0, 0], radius: 0.8})),
  };
  const sceneFile = path.join(dir, 'names.json');
  fs.writeFileSync(sceneFile, JSON.stringify(scene));
  const page = path.join(dir, 'names.html');
  /* Pixel 20,15 looks down the axis at the middle sphere. */
  execFileSync(bin, ['trace', sceneFile, '--pixel', '20,15', '-o', path.join(dir, 'names.trace.json'), '--html', page]);
  const html = fs.readFileSync(page, 'utf8');
  const open = '<script type="application/json" id="rs-embedded-trace">';
  assert.ok(html.includes(open), 'the trace is inlined as JSON text');
  const embedded = html.slice(html.indexOf(open) + open.length);
  const json = embedded.slice(0, embedded.indexOf('</script>'));
  assert.ok(!/[<>&\u2028\u2029]/.test(json), 'the inlined trace holds no <, >, &, U+2028, U+2029');
  assert.equal(JSON.parse(json).steps.length, JSON.parse(fs.readFileSync(path.join(dir, 'names.trace.json'), 'utf8')).steps.length,
    'the element holds the whole trace');

  const {page: p, errors, context} = await H.newPage(browser);
  await p.goto(pathToFileURL(page).href + '#step=0');
  await p.waitForFunction(() => window.RS && window.RS.app && window.RS.app.player && window.RS.app.player.trace !== null,
    null, {timeout: 5000});
  const trace = JSON.parse(fs.readFileSync(path.join(dir, 'names.trace.json'), 'utf8'));
  const loaded = await p.evaluate(() => ({
    steps: window.RS.app.player.trace.steps.length,
    names: window.RS.app.player.trace.objects.map((o) => o.name),
  }));
  assert.equal(loaded.steps, trace.steps.length, 'the whole trace was read');
  assert.deepEqual(loaded.names, NAMES, 'every name reads back exactly');
  await p.keyboard.press('End');
  const text = await p.textContent('body');
  assert.ok(text.includes(NAMES[2]), 'the hit object\'s name is shown');
  assert.deepEqual(errors, []);
  await context.close();
});
