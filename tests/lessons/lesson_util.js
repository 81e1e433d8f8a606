// What the lesson tests share: every lesson with its committed traces, and every string
// a lesson shows a student, with where it comes from and in which role.
'use strict';
const fs = require('fs');
const path = require('path');
const { slugOf, traceKey } = require('../../lessons/placeholders.js');

const root = path.resolve(__dirname, '..', '..');

/* [{name, dir, meta, traces: [[traceKey, trace], ...]}] from lessons/ and traces/. */
function lessons() {
  const dir = path.join(root, 'lessons');
  return fs.readdirSync(dir).filter((n) => /^\d\d-/.test(n) && fs.existsSync(path.join(dir, n, 'lesson.json'))).sort()
    .map((name) => {
      const meta = JSON.parse(fs.readFileSync(path.join(dir, name, 'lesson.json'), 'utf8'));
      const traces = (meta.traces || []).map((t) => {
        const file = path.join(root, 'traces', `${name}.${slugOf(t.name)}.json`);
        return [traceKey(t.name), JSON.parse(fs.readFileSync(file, 'utf8'))];
      });
      return { name, dir: path.join(dir, name), meta, traces };
    });
}

/* Every string of one lesson.json (or of its filled form: same shape) as
 * {where, lang, role, trace, text}: role "text" for the title, text and asides (about the
 * method), "caption" for a trace's or an image's caption (about that trace or picture),
 * "name" for a scene object's or material's name in both languages (lesson.json's
 * "objects" and "materials"). */
function strings(meta) {
  const out = [];
  const add = (obj, where, role, trace) => {
    if (!obj) return;
    for (const lang of ['pt', 'en']) {
      const v = typeof obj === 'string' ? obj : obj[lang];
      if (v === undefined) continue;
      (Array.isArray(v) ? v : [v]).forEach((text, k) =>
        out.push({ where: Array.isArray(v) ? `${where}.${lang}[${k}]` : `${where}.${lang}`, lang, role, trace, text }));
    }
  };
  add(meta.title, 'title', 'text', null);
  add(meta.text, 'text', 'text', null);
  add(meta.asides, 'asides', 'text', null);
  (meta.traces || []).forEach((t, k) => {
    add(t.caption, `traces[${k}].caption`, 'caption', traceKey(t.name));
    if (t.name && typeof t.name === 'object') add(t.name, `traces[${k}].name`, 'text', null);
  });
  (meta.images || []).forEach((img, k) => add(img.caption, `images[${k}].caption`, 'caption', null));
  for (const [name, v] of Object.entries(meta.objects || {})) add(v, `objects[${JSON.stringify(name)}]`, 'name', null);
  for (const [name, v] of Object.entries(meta.materials || {})) add(v, `materials[${JSON.stringify(name)}]`, 'name', null);
  return out;
}

module.exports = { root, lessons, strings };
