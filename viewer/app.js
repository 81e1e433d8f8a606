/* app.js: boots the viewer. Where traces come from:
 *
 * 1. window.RS_EMBEDDED_TRACE: a standalone page (`raystep trace ... --html OUT.html`)
 *    inlines every file of viewer/index.html and defines, in a <script> placed before
 *    this one,
 *        window.RS_EMBEDDED_TRACE = { ...the whole trace... };
 *    or the trace's JSON text (src/html.c: the text of a <script type="application/json">
 *    element). A big trace's page comes in parts (src/html.c): that text holds only the
 *    first steps, window.RS_EMBEDDED_PARTS = {parts: K, steps: N} says that the others
 *    (N in all) follow as JSON arrays in the elements rs-trace-1 ... rs-trace-K, placed
 *    before </body>; the page then boots at once, shows the first step, and reads the
 *    parts as the browser reaches them (readParts).
 *    Optionally with window.RS_EMBEDDED_META = {name: "...", lesson: "...",
 *    title: {pt, en}, text: {pt, en}}. The page opens it directly. (Whoever inlines
 *    JSON into a <script> must write "<\/" for every "<" + "/", so a name holding a closing
 *    script tag cannot end the script early; JSON.stringify output plus that
 *    replacement is enough.)
 *
 * 2. window.RS_TRACES, defined by ../traces/index.js (written by `make traces`
 *    through lessons/make_traces.js from lessons/<name>/lesson.json):
 *        window.RS_TRACES = [
 *          { lesson: "01-first-image",                 // folder under lessons/
 *            title: {pt: "...", en: "..."},            // from lesson.json, else the name
 *            text:  {pt: [...], en: [...]},            // optional lesson text beside the trace:
 *                                                      //   a list of paragraphs, or one string
 *                                                      //   with blank lines between paragraphs
 *            name:  "centre",                          // optional: this trace within the lesson
 *            caption: {pt: "...", en: "..."},          // optional: what this trace shows
 *            file:  "01-first-image.centre.json",      // the file under traces/
 *            trace: { ...the whole trace... } },
 *          ...
 *        ];
 *    file:// pages cannot fetch files, hence a script. When the file is missing the
 *    page still works (the list is simply empty).
 *
 * 3. A file the user picks (Open trace…) or drops on the page.
 *
 * The address keeps the place: #step=N, plus &lesson=NAME&file=FILE for a lesson of
 * the list when there are several. */
(function (RS) {
  'use strict';

  /* Parses and checks a trace; returns the trace or throws an Error whose message says,
   * in the page's language (or `lang`), what is wrong and how to make a trace. */
  function parseTrace(text, lang) {
    var data;
    try { data = JSON.parse(text); }
    catch (e) { throw new Error(say('app.notrace.json', lang) + ' (' + e.message + '): ' + say('app.notrace.hint', lang)); }
    return checkTrace(data, lang);
  }
  function say(key, lang) { return RS.i18n.t(key, lang || RS.format.lang()); }
  function notTrace(why, lang) {
    return new Error(say('app.notrace', lang) + ' (' + why + '): ' + say('app.notrace.hint', lang));
  }
  function checkTrace(data, lang) {
    if (!data || typeof data !== 'object' || Array.isArray(data)) throw notTrace(say('app.notrace.object', lang), lang);
    if (data.format !== undefined && data.format !== 'raystep-trace') throw notTrace(say('app.notrace.format', lang).replace('{f}', String(data.format)), lang);
    if (!Array.isArray(data.steps)) throw notTrace(say('app.notrace.steps', lang), lang);
    if (data.version !== undefined && data.version !== 1 && window.console) {
      window.console.warn('raystep: trace version ' + data.version + ', this viewer knows version 1');
    }
    return data;
  }

  /* The parts rs-trace-1 ... rs-trace-K of a page in parts, one per task, as the
   * browser's parser reaches them: a part is whole once the element after it exists,
   * or once the page is parsed. Each is read by one JSON.parse and its element
   * emptied, so the page's text is not held twice. */
  function readParts(player, trace, spec) {
    var k = 1, parts = spec.parts | 0;
    function whole() {
      return document.readyState !== 'loading' || document.getElementById('rs-trace-' + (k + 1)) !== null;
    }
    function fail(msg) {
      player.showError(player.t('app.error') + ': ' + msg);
      player.endSteps();
    }
    function next() {
      if (player.trace !== trace) return;   /* another trace was opened meanwhile */
      function short() {
        return player.t('app.parts').replace('{have}', String(player.ix.loaded)).replace('{total}', String(player.ix.n)) + ' (rs-trace-' + k + ')';
      }
      if (k > parts) {
        if (player.ix.loaded < player.ix.n) fail(short());
        return;
      }
      var el = document.getElementById('rs-trace-' + k);
      if (!el || !whole()) {
        if (document.readyState !== 'loading' && !el) { fail(short()); return; }
        setTimeout(next, 20);   /* the parser has not got there yet */
        return;
      }
      var list;
      try { list = JSON.parse(el.textContent); }
      catch (e) { fail('rs-trace-' + k + ': JSON: ' + e.message); return; }
      el.textContent = '';
      if (!Array.isArray(list) || !player.addSteps(list)) { fail('rs-trace-' + k); return; }
      k++;
      setTimeout(next, 0);
    }
    setTimeout(next, 0);
  }

  function lessonList() {
    var list = window.RS_TRACES;
    if (!Array.isArray(list)) return [];
    return list.filter(function (l) { return l && typeof l === 'object' && l.trace && Array.isArray(l.trace.steps); });
  }

  function boot() {
    var root = document.getElementById('raystep');
    if (!root) {
      root = document.createElement('div');
      root.id = 'raystep';
      document.body.appendChild(root);
    }
    var lessons = lessonList();
    var player = new RS.Player(root, {
      lessons: lessons,
      onFile: function (file) {
        var reader = new FileReader();
        reader.onload = function () {
          try {
            var tr = parseTrace(String(reader.result), player.lang);
            player.open(tr, {name: file.name});
          } catch (e) {
            player.showError(player.t('app.error') + ' ' + file.name + ': ' + e.message);
          }
        };
        reader.onerror = function () { player.showError(player.t('app.error') + ' ' + file.name); };
        reader.readAsText(file);
      }
    });
    RS.app.player = player;

    var embedded = window.RS_EMBEDDED_TRACE;
    if (embedded !== undefined && embedded !== null) {
      try {
        var tr = typeof embedded === 'string' ? parseTrace(embedded, player.lang) : checkTrace(embedded, player.lang);
        var meta = window.RS_EMBEDDED_META || {}, parts = window.RS_EMBEDDED_PARTS;
        var inParts = parts && typeof parts === 'object' && parts.parts > 0 && parts.steps > tr.steps.length;
        window.RS_EMBEDDED_TRACE = null;   /* the text is read: let it go */
        player.open(tr, {name: meta.name || RS.i18n.t('app.embedded', player.lang), lesson: meta.lesson, title: meta.title, text: meta.text,
                         caption: meta.caption, traceName: meta.traceName, total: inParts ? parts.steps : undefined});
        if (inParts) readParts(player, tr, parts);
      } catch (e) {
        player.showError(player.t('app.error') + ': ' + e.message);
      }
      return player;
    }
    if (lessons.length) player.openLesson(Math.max(0, player.lessonFromHash()));
    return player;
  }

  RS.app = {parseTrace: parseTrace, checkTrace: checkTrace, boot: boot, player: null};

  /* A page in parts boots at once: this script comes after the page's elements and
   * before the parts, which the parser is still to read (DOMContentLoaded waits for
   * them all). */
  if (document.readyState === 'loading' && !window.RS_EMBEDDED_PARTS) document.addEventListener('DOMContentLoaded', boot);
  else boot();
})(window.RS = window.RS || {});
