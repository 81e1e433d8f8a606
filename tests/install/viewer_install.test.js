/* viewer_install.test.js: the viewer as `make install` leaves it (PREFIX/share/raystep),
 * opened from disk in headless chromium: its lesson menu lists every installed lesson,
 * each lesson opens without an error, and every picture it shows loads. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');
const {pathToFileURL} = require('url');
const H = require('../viewer/helpers.js');

test('the installed viewer lists and opens every installed lesson', async () => {
  const bin = H.raystepBin();
  assert.ok(bin, 'a built raystep (RAYSTEP or build/raystep) is needed: the install is made from its build folder');
  const root = H.tmpDir('install');
  execFileSync('make', ['--no-print-directory', 'BUILD=' + path.relative(H.ROOT, path.dirname(bin)), 'DESTDIR=' + root,
    'PREFIX=/usr', 'install'], {cwd: H.ROOT, stdio: 'ignore'});
  const share = path.join(root, 'usr', 'share', 'raystep');
  const installed = fs.readdirSync(path.join(share, 'lessons'))
    .filter((d) => fs.existsSync(path.join(share, 'lessons', d, 'lesson.json'))).sort();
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
