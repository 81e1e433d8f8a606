/* The keys step whatever has the focus (issue 13, item 2): a student picks a lesson or
 * a speed in its drop-down, then presses → and gets the next step, not the next
 * lesson; in a text field the keys stay the field's. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const H = require('./helpers.js');

let browser;
let traces;
let site;

before(async () => {
  browser = await H.launch();
  traces = H.allTraces().slice(0, 3);
  site = H.site(traces.map((t) => ({file: t.file, trace: t.trace})), 'keys');
});
after(async () => { if (browser) await browser.close(); });

const LESSON = '.rs-lesson-field select';

/* What the page shows: the step, the lesson chosen in the list, the speed. */
function state(page) {
  return page.evaluate(() => {
    const p = window.RS.app.player;
    return {step: p.index, lesson: p.meta.lessonIndex, speed: p.speed, focus: document.activeElement && document.activeElement.className};
  });
}

test('→ right after choosing a lesson in its list steps that lesson', async () => {
  assert.ok(traces.length >= 2, 'two lessons to choose between');
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  /* As a student does: the list gets the focus, an option is chosen, the list keeps
   * the focus unless the page hands it on. */
  await page.focus(LESSON);
  await page.selectOption(LESSON, '1');
  let s = await state(page);
  assert.equal(s.lesson, 1);
  assert.equal(s.step, 0);
  await page.keyboard.press('ArrowRight');
  s = await state(page);
  assert.equal(s.lesson, 1, 'the lesson stays the one chosen');
  assert.equal(s.step, 1, '→ went to the next step');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('End');
  s = await state(page);
  assert.equal(s.lesson, 1);
  assert.equal(s.step, traces[1].trace.steps.length - 1, 'End went to the last step');
  await page.keyboard.press('Home');
  assert.equal((await state(page)).step, 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('→ right after choosing a speed steps, and the speed stays', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  await page.focus('select.rs-speed');
  await page.selectOption('select.rs-speed', '4');
  await page.keyboard.press('ArrowRight');
  let s = await state(page);
  assert.equal(s.speed, 4, 'the speed chosen');
  assert.equal(s.step, 1, '→ went to the next step');
  assert.equal(s.lesson, 0, 'and not to another lesson');
  /* Space then plays (at 4 steps a second) and pauses. */
  await page.keyboard.press(' ');
  assert.equal(await page.evaluate(() => window.RS.app.player.playing), true);
  await page.keyboard.press(' ');
  assert.equal(await page.evaluate(() => window.RS.app.player.playing), false);
  assert.equal((await state(page)).speed, 4);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the keys step from a button or the list too, but not inside a text field', async () => {
  const {page, errors, context} = await H.newPage(browser);
  await page.goto(site.url);
  /* The lesson list focused (tabbed to, nothing chosen): → steps, the lesson stays. */
  await page.focus(LESSON);
  await page.keyboard.press('ArrowRight');
  let s = await state(page);
  assert.equal(s.step, 1);
  assert.equal(s.lesson, 0);
  await page.focus('button.rs-next');
  await page.keyboard.press('ArrowRight');
  assert.equal((await state(page)).step, 2);
  /* A text field keeps its keys. */
  await page.evaluate(() => {
    const input = document.createElement('input');
    input.type = 'text';
    input.id = 'rs-test-text';
    input.value = 'abc';
    document.body.appendChild(input);
  });
  await page.focus('#rs-test-text');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Home');
  assert.equal((await state(page)).step, 2, 'the text field had the keys');
  assert.deepEqual(errors, []);
  await context.close();
});
