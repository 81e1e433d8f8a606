// A lesson's asides (lesson.json "asides") reach the viewer through traces/index.js and are
// shown collapsed under the text, in the chosen language (headless Chromium).
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const H = require('../viewer/helpers.js');
const { renderIndex } = require('../../lessons/make_traces.js');

test('asides are a collapsed block under the lesson text, in both languages', async () => {
  const browser = await H.launch();
  try {
    // The viewer in a temporary folder, with an index.js as make_traces.js writes it.
    const site = H.site(null, 'asides');
    fs.writeFileSync(path.join(site.dir, 'traces', 'index.js'), renderIndex([
      {lesson: '01-first-image', title: {pt: 'A primeira imagem', en: 'The first image'},
       text: {pt: ['Um raio por pixel.'], en: ['One ray per pixel.']},
       asides: {pt: ['Detalhe um.', 'Detalhe dois.'], en: ['Detail one.', 'Detail two.']},
       name: 'Centre', caption: {pt: 'O pixel do meio.', en: 'The middle pixel.'},
       file: '01-first-image.centre.json', trace: H.loadFixture('lesson01-center.json')}]));
    const {page, errors, context} = await H.newPage(browser);
    await page.goto(site.url);
    await page.click('button[data-lang="en"]');
    await page.evaluate(() => { document.querySelector('.rs-lesson').open = true; });
    assert.equal(await page.locator('.rs-lesson-text > p').count(), 1, 'the main text keeps its own paragraphs');
    const aside = page.locator('.rs-lesson-text details.rs-aside');
    assert.equal(await aside.count(), 1);
    assert.equal(await aside.evaluate((d) => d.open), false, 'collapsed until the student opens it');
    assert.equal(await aside.locator('summary').textContent(), 'Details');
    assert.deepEqual(await aside.locator('p').allTextContents(), ['Detail one.', 'Detail two.']);
    assert.equal(await aside.locator('p').first().isVisible(), false);
    await aside.locator('summary').click();
    assert.equal(await aside.locator('p').first().isVisible(), true);
    await page.click('button[data-lang="pt"]');
    assert.equal(await page.locator('.rs-lesson-text details.rs-aside summary').textContent(), 'Detalhes');
    assert.deepEqual(await page.locator('.rs-lesson-text details.rs-aside p').allTextContents(), ['Detalhe um.', 'Detalhe dois.']);
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    await browser.close();
  }
});
