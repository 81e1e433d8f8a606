// Every Portuguese string of every lesson (title, text, asides, captions, image captions,
// as filled from the traces) uses the lecture's Brazilian Portuguese: none of the words
// lessons/glossary.json lists to avoid, and decimal commas, never decimal points.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const { fillLesson } = require('../../lessons/placeholders.js');
const { root, lessons, strings } = require('./lesson_util.js');

const glossary = JSON.parse(fs.readFileSync(path.join(root, 'lessons', 'glossary.json'), 'utf8'));

/* The glossary's words to avoid as [{re, term, word}]. */
function avoidList() {
  const out = [];
  const esc = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  for (const t of glossary.terms) {
    for (const w of t.avoid || []) out.push({ re: new RegExp(`(?<![\\p{L}-])${esc(w)}(?![\\p{L}-])`, 'iu'), term: t.pt, word: w });
    for (const p of t.avoid_patterns || []) out.push({ re: new RegExp(p, 'iu'), term: t.pt, word: p });
  }
  return out;
}

/* What in one Portuguese string goes against the glossary, as messages. */
function glossaryProblems(text) {
  const bad = [];
  for (const a of avoidList()) {
    const m = a.re.exec(text);
    if (m) bad.push(`"${m[0]}": the lecture says "${a.term}"`);
  }
  // A decimal point reads as a thousands separator in Portuguese ("2.253 testes").
  for (const m of text.matchAll(/(?<![\p{L}\p{N}_.-])\d+\.\d+(?![\p{L}_])/gu)) bad.push(`"${m[0]}": Portuguese writes a decimal comma`);
  return bad;
}
module.exports = { glossaryProblems };

test('the glossary lists each term with what to avoid', () => {
  assert.ok(glossary.terms.length >= 20);
  for (const t of glossary.terms) assert.ok(t.pt && t.en && (t.avoid || t.avoid_patterns), JSON.stringify(t));
});

test('every Portuguese lesson string uses the lecture\'s terms', () => {
  const problems = [];
  for (const l of lessons()) {
    const filled = fillLesson(l.dir, l.meta, l.traces);
    const asMeta = { title: filled.title, text: filled.text, asides: filled.asides,
      traces: (l.meta.traces || []).map((t) => ({ name: t.name, caption: filled.captions.get(t.name) })),
      images: filled.images };
    for (const s of strings(asMeta)) {
      if (s.lang !== 'pt') continue;
      for (const msg of glossaryProblems(s.text)) problems.push(`${l.name}/lesson.json ${s.where}: ${msg}`);
    }
  }
  assert.deepStrictEqual(problems, []);
});

test('the checker finds the European forms the issue names', () => {
  const found = (s) => glossaryProblems(s).length;
  for (const s of ['a grelha uniforme', 'os volumes envolventes', 'o lado afastado', 'a travessia', 'os primitivos',
    'os berlindes', 'o ficheiro', 'partilham vértices', 'até ao ecrã', 'o troço', 'à volta do toro', 'o antepassado',
    'logo a seguir a ela', 'aceite se', 'rejeitá-lo-ia', 'estender-se-ia', 'ver-se-ia', 'nessa altura', 'auto-interseta',
    'intersetar', 'os pixéis', 'pára', 'em todo o lado', '2.253 testes', 't = 5.977']) {
    assert.ok(found(s) > 0, s);
  }
  for (const s of ['o grid uniforme', 'volumes limítrofes', 'o lado distante', 'o caminhamento', 'as primitivas',
    'bolinhas de gude', 'o arquivo', 'compartilham', 'até a tela', 'o trecho', 'ao redor do toro', 'o ancestral',
    'logo depois dela', 'aceito se', 'o rejeitaria', 'nesse momento', 'autointersecta', 'pixels', 'para na', 'em toda parte',
    '2,253 testes', 'make_mesh.js', 'scaling.md', 'P0', 'para o olho']) {
    assert.deepStrictEqual(glossaryProblems(s), [], s);
  }
});
