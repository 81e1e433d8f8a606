// The lecture's glossary (lessons/glossary.json) as a check on one Portuguese string:
// the words it lists to avoid, and decimal points where Portuguese writes a comma.
// Shared by the lesson test (tests/lessons/glossary.test.js) and the viewer's strings
// test (tests/viewer/strings.test.js).
'use strict';
const fs = require('fs');
const path = require('path');

const glossary = JSON.parse(fs.readFileSync(path.join(__dirname, '..', '..', 'lessons', 'glossary.json'), 'utf8'));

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
const AVOID = avoidList();

/* What in one Portuguese string goes against the glossary, as messages. */
function glossaryProblems(text) {
  const bad = [];
  for (const a of AVOID) {
    const m = a.re.exec(text);
    if (m) bad.push(`"${m[0]}": the lecture says "${a.term}"`);
  }
  // A decimal point reads as a thousands separator in Portuguese ("2.253 testes").
  for (const m of text.matchAll(/(?<![\p{L}\p{N}_.-])\d+\.\d+(?![\p{L}_])/gu)) bad.push(`"${m[0]}": Portuguese writes a decimal comma`);
  return bad;
}

module.exports = { glossary, glossaryProblems };
