// Every text the viewer shows, as the page has it (viewer/i18n.js and the texts each diagram
// file adds, loaded as index.html loads them): both languages present and non-empty, and
// every Portuguese string in the lecture's Brazilian Portuguese (lessons/glossary.json: no
// word it lists to avoid, a decimal comma and never a decimal point). No browser.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const { loadViewer } = require('./i18n_util.js');
const { glossaryProblems } = require('../lessons/glossary.js');

const { RS, files } = loadViewer();
const labels = RS.i18n.table();
const fields = RS.i18n.fields();

/* [{where, pt, en}] for every label and every field tooltip. */
function allStrings() {
  return Object.keys(labels).map((k) => ({ where: k, pt: labels[k].pt, en: labels[k].en }))
    .concat(Object.keys(fields).map((f) => ({ where: `field ${f}`, pt: fields[f].pt, en: fields[f].en })));
}

test('the diagram files add their own texts', () => {
  assert.ok(files.includes('i18n.js') && files.filter((f) => f.startsWith('diagrams/')).length >= 15, files.join(' '));
  // Each kind's title and paragraph come from its diagram file, beside its drawing.
  for (const k of ['kind.sphere.geometric', 'explain.bsp.node', 'kind.disc.test', 'explain.grid.cell']) assert.ok(RS.i18n.has(k), k);
  assert.ok(Object.keys(labels).length > 300);
});

test('every label and field has both languages, non-empty', () => {
  const missing = [];
  for (const s of allStrings()) {
    for (const lang of ['pt', 'en']) {
      if (typeof s[lang] !== 'string' || s[lang].trim() === '') missing.push(`${s.where}: no ${lang}`);
    }
  }
  assert.deepStrictEqual(missing, []);
});

test('every Portuguese string uses the lecture\'s terms and decimal commas', () => {
  const problems = [];
  for (const s of allStrings()) for (const msg of glossaryProblems(s.pt || '')) problems.push(`${s.where}: ${msg}`);
  assert.deepStrictEqual(problems, []);
});
