/* studio.test.js: the studio page of `raystep serve` in headless chromium: it shows
 * the render; a click on a pixel, or the arrow keys and Enter, traces that pixel
 * (the player then holds the trace whose camera ray is through that I,J, the bytes of
 * `raystep trace`); switching the accelerator re-traces the same pixel; a bad request
 * shows the command line's message. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const {LESSON, cli, start, stop} = require('./util.js');
const H = require('../viewer/helpers.js');

test('the studio: click a pixel, see its trace', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const browser = await H.launch();
  t.after(() => browser.close());
  const {page, errors} = await H.newPage(browser);
  await page.goto(s.url);
  await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth > 0);
  const size = await page.evaluate(() => {
    const img = document.getElementById('rs-studio-image');
    return {w: img.naturalWidth, h: img.naturalHeight};
  });
  assert.deepEqual(size, {w: 320, h: 240});

  /* Clicks the centre of pixel (i, j) as drawn, waits for its trace in the player. */
  const clickPixel = async (i, j) => {
    const box = await page.locator('#rs-studio-image').boundingBox();
    const scale = box.width / size.w; // square pixels; the cost map adds its legend below the rows
    await page.mouse.click(box.x + (i + 0.5) * scale, box.y + (j + 0.5) * scale);
    await page.waitForFunction((want) => document.body.getAttribute('data-traced') === want, i + ',' + j);
  };
  const shown = () => page.evaluate(() => {
    const tr = window.RS.app.player.trace;
    return {pixel: tr.pixel, accel: tr.accel, text: JSON.stringify(tr), index: window.RS.app.player.index};
  });

  await clickPixel(120, 110);
  let got = await shown();
  assert.deepEqual(got.pixel, [120, 110]);
  assert.equal(got.text, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--pixel', '120,110']).stdout)));
  assert.equal(got.index, 0, 'opened at its first step');

  await clickPixel(7, 230);
  assert.deepEqual((await shown()).pixel, [7, 230]);

  // The accelerator switched: the same pixel, traced through the BVH.
  await page.evaluate(() => document.body.removeAttribute('data-traced'));
  await page.selectOption('#rs-studio-accel', 'bvh');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '7,230');
  got = await shown();
  assert.equal(got.accel, 'bvh');
  assert.equal(got.text, JSON.stringify(JSON.parse(cli(['trace', LESSON, '--pixel', '7,230', '--accel', 'bvh']).stdout)));

  // The keys: two to the right, one up, Enter.
  await page.focus('#rs-studio-picture');
  for (const k of ['ArrowRight', 'ArrowRight', 'ArrowUp']) await page.keyboard.press(k);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.body.getAttribute('data-traced') === '9,229');

  // The heatmap replaces the render, with the same size.
  await page.check('#rs-studio-heatmap');
  await page.waitForFunction(() => /api\/heatmap/.test(document.getElementById('rs-studio-image').src) &&
    document.getElementById('rs-studio-image').complete);

  assert.deepEqual(errors, [], 'no error in the page so far');
  // On the cost map (the render's rows, a legend below) a click still means the render's pixel.
  await clickPixel(200, 239);
  assert.deepEqual((await shown()).pixel, [200, 239]);
  // and a click on the legend, below the last row, traces nothing (the status says so at once).
  const box = await page.locator('#rs-studio-image').boundingBox();
  await page.mouse.click(box.x + 200.5 * box.width / size.w, box.y + 250.5 * box.width / size.w);
  assert.match(await page.textContent('#rs-studio-status'), /^pixel 200,239: \d+ steps/);

  // An error is shown with the command line's message (the browser logs the 400).
  await page.evaluate(() => window.RS.studio.trace([400, 1]));
  await page.waitForFunction(() => document.getElementById('rs-studio-error').textContent !== '');
  assert.equal(await page.textContent('#rs-studio-error'), '--pixel 400,1 is outside the 320x240 image');
  assert.deepEqual(errors, ['Failed to load resource: the server responded with a status of 400 (Bad Request)']);
  await page.screenshot({path: require('path').join(H.tmpDir('studio'), 'studio.png'), fullPage: false});
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});
