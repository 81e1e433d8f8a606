/* viewer_install.test.js: the viewer as `make install` leaves it (PREFIX/share/raystep),
 * opened from disk in headless chromium: its lesson menu lists every installed lesson,
 * each lesson opens without an error, and every picture it shows loads. Then the
 * installed `raystep serve`, given no scene: its studio page's lesson picker lists every
 * installed lesson, and picking one shows that lesson's render. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {execFileSync, spawn} = require('child_process');
const {pathToFileURL} = require('url');
const H = require('../viewer/helpers.js');

/* One install for both tests: PREFIX=/usr under a DESTDIR. */
let installCache = null;
function install() {
  if (installCache) return installCache;
  const bin = H.raystepBin();
  assert.ok(bin, 'a built raystep (RAYSTEP or build/raystep) is needed: the install is made from its build folder');
  const root = H.tmpDir('install');
  execFileSync('make', ['--no-print-directory', 'BUILD=' + path.relative(H.ROOT, path.dirname(bin)), 'DESTDIR=' + root,
    'PREFIX=/usr', 'install'], {cwd: H.ROOT, stdio: 'ignore'});
  const share = path.join(root, 'usr', 'share', 'raystep');
  const installed = fs.readdirSync(path.join(share, 'lessons'))
    .filter((d) => fs.existsSync(path.join(share, 'lessons', d, 'lesson.json'))).sort();
  installCache = {root, share, installed};
  return installCache;
}

test('the installed viewer lists and opens every installed lesson', async () => {
  const {share, installed} = install();
  assert.equal(installed.length, 19);

  const browser = await H.launch();
  try {
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(pathToFileURL(path.join(share, 'viewer', 'index.html')).href);
    await page.waitForFunction(() => window.RS && window.RS.app && window.RS.app.player);
    const menu = await page.evaluate(() => {
      const p = window.RS.app.player;
      return {lessons: p.lessons.map((l) => l.lesson),
        shown: Array.from(document.querySelectorAll('select.rs-select[aria-label="lesson"] option')).length};
    });
    assert.deepEqual([...new Set(menu.lessons)].sort(), installed);
    assert.equal(menu.shown, menu.lessons.length, 'the menu shows one entry per lesson trace');
    // Each lesson (its first trace) opens, and its pictures (cost maps, the chart) load
    // from the install.
    for (const lesson of installed) {
      const k = menu.lessons.indexOf(lesson);
      const broken = await page.evaluate(async (i) => {
        const p = window.RS.app.player;
        p.openLesson(i);
        if (p.lastError) return [p.lastError.message];
        // The page loads its pictures lazily: fetch each one's address afresh instead.
        const srcs = Array.from(document.querySelectorAll('img')).map((im) => [im.getAttribute('src'), im.src]);
        const loaded = await Promise.all(srcs.map(([, url]) => new Promise((r) => {
          const probe = new Image();
          probe.onload = () => r(probe.naturalWidth > 0);
          probe.onerror = () => r(false);
          probe.src = url;
        })));
        return srcs.filter((s, j) => !loaded[j]).map(([src]) => src);
      }, k);
      assert.deepEqual(broken, [], 'lesson ' + lesson);
    }
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    await browser.close();
  }
});

test('the installed raystep serve, given no scene, lists every installed lesson in its page', async (t) => {
  const {root, installed} = install();
  const proc = spawn(path.join(root, 'usr', 'bin', 'raystep'), ['serve', '--port', '0'], {cwd: H.tmpDir('serve-cwd')});
  t.after(() => { if (proc.exitCode === null) proc.kill('SIGKILL'); });
  const url = await new Promise((resolve, reject) => {
    let out = '', err = '';
    const timer = setTimeout(() => reject(new Error('no URL after 20 s: ' + err)), 20000);
    proc.stderr.on('data', (d) => { err += d; });
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(out);
      if (m) { clearTimeout(timer); resolve(m[0]); }
    });
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error('serve exited ' + code + ': ' + err)); });
  });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('rs-studio-lesson').options.length > 0 &&
    document.getElementById('rs-studio-image').naturalWidth > 0);
  const picker = await page.evaluate(() => {
    const sel = document.getElementById('rs-studio-lesson');
    return {names: Array.from(sel.options).map((o) => o.value), hidden: sel.parentNode.hidden};
  });
  assert.deepEqual(picker.names, installed);
  assert.equal(picker.hidden, false, 'the picker is shown');
  // Picking a lesson renders it (lesson 15's torus: its mesh read from lesson 13's folder).
  await page.selectOption('#rs-studio-lesson', '15-bvh');
  await page.waitForFunction(() => /lesson=15-bvh/.test(document.getElementById('rs-studio-image').src) &&
    document.getElementById('rs-studio-image').complete && document.getElementById('rs-studio-image').naturalWidth > 0);
  assert.equal(await page.textContent('#rs-studio-error'), '');
  assert.deepEqual(errors, []);
  proc.removeAllListeners('exit');
  const stopped = new Promise((resolve) => proc.on('exit', (code, signal) => resolve({code, signal})));
  proc.kill('SIGTERM');
  assert.deepEqual(await stopped, {code: 0, signal: null});
});
