/* The viewer's scripts are listed once, in viewer/index.html: raystep serve sends the
 * studio page with that list where studio.html marks it (src/html.c rs_html_studio),
 * every script of it served, then the studio's own. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const {ROOT, LESSON, start, stop, get} = require('./util.js');

const MARK = '<!-- the viewer\'s scripts: those of index.html (raystep serve writes them here) -->';
const scriptsOf = (html) => html.split('\n').map((l) => /^<script src="([^"]+)"><\/script>$/.exec(l.trim())).filter(Boolean).map((m) => m[1]);

test('the studio page loads index.html\'s scripts, then studio.js', async () => {
  const index = fs.readFileSync(path.join(ROOT, 'viewer', 'index.html'), 'utf8');
  const studio = fs.readFileSync(path.join(ROOT, 'viewer', 'studio.html'), 'utf8');
  assert.equal(studio.split('\n').filter((l) => l === MARK).length, 1, 'studio.html marks the place once');
  assert.deepEqual(scriptsOf(studio), ['studio.js'], 'studio.html lists only its own script');
  const want = scriptsOf(index).filter((s) => s !== '../traces/index.js').concat(['studio.js']);
  assert.ok(want.indexOf('player.js') >= 0 && want.indexOf('app.js') === want.length - 2, want.join(' '));
  const s = await start([LESSON]);
  try {
    for (const url of ['/', '/studio.html']) {
      const page = await get(s, url);
      assert.equal(page.code, 200, url);
      assert.match(page.type, /^text\/html/);
      const text = page.body.toString();
      assert.doesNotMatch(text, /raystep serve writes them here/, url);
      assert.deepEqual(scriptsOf(text), want, url);
      /* All but the mark is studio.html's own text. */
      assert.equal(text.split('\n').filter((l) => !/^<script src=/.test(l)).join('\n'),
        studio.split('\n').filter((l) => l !== MARK && !/^<script src=/.test(l)).join('\n'));
    }
    for (const js of want) assert.equal((await get(s, '/' + js)).code, 200, js);
  } finally {
    await stop(s);
  }
});
