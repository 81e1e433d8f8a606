// Loads viewer/i18n.js with the drawing kit and every diagram file (diagrams/*.js) in a
// bare Node context with a fake `window`, as the page does,
// so that the tests see the whole i18n table: the shared words and each diagram's own.
'use strict';
const fs = require('fs');
const path = require('path');
const vm = require('vm');

const viewer = path.resolve(__dirname, '..', '..', 'viewer');

/* The scripts index.html loads up to its last diagram (the drawing kit, i18n.js, every
 * diagram), in the page's order. */
function scripts() {
  const html = fs.readFileSync(path.join(viewer, 'index.html'), 'utf8');
  const all = [...html.matchAll(/<script src="([^"]+)"><\/script>/g)].map((m) => m[1]);
  return all.slice(0, all.findLastIndex((s) => s.startsWith('diagrams/')) + 1);
}

/* {RS, files}: the viewer's RS after loading those scripts. */
function loadViewer() {
  const window = {};
  const ctx = vm.createContext({ window, console, Math, Object, Array, JSON, Number, String, Error });
  const files = scripts();
  for (const f of files) vm.runInContext(fs.readFileSync(path.join(viewer, f), 'utf8'), ctx, { filename: f });
  return { RS: window.RS, files };
}

module.exports = { loadViewer, scripts };
