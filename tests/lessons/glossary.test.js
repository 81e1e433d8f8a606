// Every Portuguese string of every lesson (title, text, asides, captions, image captions,
// as filled from the traces) uses the lecture's Brazilian Portuguese: none of the words
// lessons/glossary.json lists to avoid, and decimal commas, never decimal points.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const { fillLesson, traceKey } = require('../../lessons/placeholders.js');
const { lessons, strings } = require('./lesson_util.js');
const { glossary, glossaryProblems } = require('./glossary.js');

test('the glossary lists each term with what to avoid', () => {
  assert.ok(glossary.terms.length >= 20);
  for (const t of glossary.terms) assert.ok(t.pt && t.en && (t.avoid || t.avoid_patterns), JSON.stringify(t));
});

test('every Portuguese lesson string uses the lecture\'s terms', () => {
  const problems = [];
  for (const l of lessons()) {
    const filled = fillLesson(l.dir, l.meta, l.traces);
    const asMeta = { title: filled.title, text: filled.text, asides: filled.asides,
      traces: (l.meta.traces || []).map((t) => ({ name: t.name, caption: filled.captions.get(traceKey(t.name)) })),
      images: filled.images, objects: l.meta.objects, materials: l.meta.materials };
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
    'intersetar', 'os pixéis', 'pára', 'em todo o lado', '2.253 testes', 't = 5.977', 'a câmara', 'Repor vista',
    'Largue o traço aqui', 'saltadas pela caixa de correio']) {
    assert.ok(found(s) > 0, s);
  }
  for (const s of ['o grid uniforme', 'volumes limítrofes', 'o lado distante', 'o caminhamento', 'as primitivas',
    'bolinhas de gude', 'o arquivo', 'compartilham', 'até a tela', 'o trecho', 'ao redor do toro', 'o ancestral',
    'logo depois dela', 'aceito se', 'o rejeitaria', 'nesse momento', 'autointersecta', 'pixels', 'para na', 'em toda parte',
    '2,253 testes', 'make_mesh.js', 'scaling.md', 'P0', 'para o olho', 'a câmera', 'Redefinir vista',
    'Solte o traço aqui', 'puladas pela caixa de correio']) {
    assert.deepStrictEqual(glossaryProblems(s), [], s);
  }
});
