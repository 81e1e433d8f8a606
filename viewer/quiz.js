/* quiz.js: the "predict the next step" mode of the viewer (issue 15), #mode=quiz or the
 * header's toggle. Going forward onto a step that has questions (RS.quiz.questionsFor,
 * quiz_questions.js) stops on the step before it, so the outcome is not yet drawn, and
 * asks; an answer says right or wrong with the explanation (the formula with its
 * numbers), and the last answer of the step reveals it. A step with no step before it
 * (step 0) and a click question (camera.ray: "click where P is") are asked on the step
 * itself with its outcome hidden (class rs-quiz-masked, quiz.css): a click needs the
 * step's own drawing, and step 0 has nothing before it to stand on. A click on the
 * diagram (or in its close-up) is mapped back to the drawing plane; a marker moved with
 * the arrow keys answers without a pointer. A lesson's instructors may choose the
 * questions (lesson.json "quiz", carried in traces/index.js: RS.quiz.chosenFor); else
 * every question of every step is asked. The answers of a trace are kept in
 * localStorage (raystep.quiz.NAME), so the score survives a reload and an answered
 * question is not asked twice; after the trace's last question, a summary: the score,
 * the kinds missed, "another pixel" (the lesson's next trace, or under `raystep serve`
 * a random pixel of the same scene) and "start again". Its strings, both languages,
 * are here (not in i18n.js). Loaded after the player-*.js files, it wraps a few of
 * their methods. Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, Q = RS.quiz;

  var TEXT = {
    toggle: {pt: 'Modo quiz', en: 'Quiz'},
    head: {pt: 'Preveja o próximo passo', en: 'Predict the next step'},
    step: {pt: 'passo', en: 'step'},
    ok: {pt: 'Certo!', en: 'Right!'},
    wrong: {pt: 'Errado. A resposta:', en: 'Wrong. The answer:'},
    check: {pt: 'Responder', en: 'Answer'},
    field: {pt: 'Sua resposta (vírgula ou ponto decimal)', en: 'Your answer (decimal point or comma)'},
    more: {pt: 'Próxima pergunta', en: 'Next question'},
    go: {pt: 'Continuar →', en: 'Continue →'},
    done: {pt: 'Fim do quiz deste traço', en: 'End of this trace\'s quiz'},
    score: {pt: 'Acertos', en: 'Score'},
    missed: {pt: 'Tipos de passo errados:', en: 'Kinds of step missed:'},
    none: {pt: 'nenhum', en: 'none'},
    another: {pt: 'Outro pixel', en: 'Another pixel'},
    again: {pt: 'Recomeçar', en: 'Start again'},
    marker: {pt: 'Marcador: setas movem, Enter responde', en: 'Marker: arrows move it, Enter answers'},
    hint: {pt: 'Clique no diagrama (ou no detalhe "A câmera de perto"). Pelo teclado: foque o marcador, mova-o com as setas (Shift: 5 vezes mais) e tecle Enter.',
           en: 'Click on the diagram (or in the close-up "The camera, close up"). With the keyboard: focus the marker, move it with the arrows (Shift: 5 times as far) and press Enter.'},
    given: {pt: 'sua resposta', en: 'your answer'}
  };
  /* One arrow press moves the marker 4 screen pixels (Shift: 20): half the 8 px a click
   * may be off P (quiz_questions.js), so the keyboard can land on any answer. */
  var MARK_STEP = 4, MARK_FAST = 5;

  function isTextField(el) {
    return !!el && (el.tagName === 'TEXTAREA' || (el.tagName === 'INPUT' && el.type !== 'button' && el.type !== 'range'));
  }

  Player.prototype._qt = function (key) { return TEXT[key][this.lang] || TEXT[key].en; };

  /* ---- the answers of this trace, kept in localStorage ---- */

  Player.prototype._quizKey = function () { return 'raystep.quiz.' + String(this.meta.name || 'trace'); };
  Player.prototype._quizLoad = function () {
    var v = null;
    try { v = JSON.parse(window.localStorage.getItem(this._quizKey()) || 'null'); } catch (e) { v = null; }
    return v && typeof v === 'object' && v.results && typeof v.results === 'object' ? v : {results: {}};
  };
  Player.prototype._quizSave = function (rec) {
    try { window.localStorage.setItem(this._quizKey(), JSON.stringify(rec)); } catch (e) { /* file:// storage may be off */ }
  };

  /* The instructors' choice for this trace (lesson.json "quiz", the index's "quiz"), or
   * null: every question. A trace the studio traced is no lesson's. */
  Player.prototype._quizPicks = function () {
    var l = typeof this.meta.lessonIndex === 'number' && this.lessons ? this.lessons[this.meta.lessonIndex] : null;
    return l && Array.isArray(l.quiz) ? l.quiz : null;
  };
  /* The questions of step k not yet answered; each keyed step:id:n (a shading step asks
   * one question per light, all with one id). */
  Player.prototype._quizPending = function (k) {
    var rec = this._quiz.rec;
    return Q.chosenFor({steps: this.ix.steps}, k, this._quizPicks()).map(function (q, n) { q.key = k + ':' + q.id + ':' + n; return q; })
      .filter(function (q) { return !(q.key in rec.results); });
  };
  /* Whether q is asked on its own step (outcome hidden) rather than on the one before. */
  function asksHere(q) { return q.step === 0 || q.type === 'click'; }
  /* The first step after `from` with a question left, or -1. */
  Player.prototype._quizNext = function (from) {
    this.ix.ensure(this.ix.n - 1);
    for (var m = Math.max(0, from + 1); m < this.ix.n; m++) if (this._quizPending(m).length) return m;
    return -1;
  };

  /* ---- moving: forward onto a step with questions stops before it ---- */

  /* Going forward stops at the first step with a question left: before it, or on it with
   * its outcome hidden (asksHere). Landing anywhere else (back, a jump, opening a trace)
   * on a step whose question is asked there asks it, since the step's own drawing would
   * otherwise show the answer. */
  var baseGo = Player.prototype.go;
  Player.prototype.go = function (n, opt) {
    var qz = this._quiz;
    if (!qz || !qz.on || !this.ix || this.ix.n === 0) {
      if (qz) this._quizHide();
      return baseGo.call(this, n, opt);
    }
    var k = Math.max(0, Math.min(this.ix.n - 1, Math.floor(Number(n) || 0)));
    if (opt && opt.quizReveal) return baseGo.call(this, k, opt);
    if (k > this.index && !(opt && opt.replace)) {
      this.ix.ensure(k);
      for (var m = Math.max(0, this.index + 1); m <= k; m++) {
        var qs = this._quizPending(m);
        if (!qs.length) continue;
        if (this.playing) this.stop();
        this._quizHide();
        baseGo.call(this, asksHere(qs[0]) ? m : m - 1, opt);
        this._quizAsk(m);
        return;
      }
    }
    this._quizHide();
    baseGo.call(this, k, opt);
    var here = this._quizPending(k);
    if (here.length && asksHere(here[0])) { if (this.playing) this.stop(); this._quizAsk(k); return; }
    if (k === this.ix.n - 1 && this._quizNext(-1) < 0) this._quizSummary(null);
  };

  /* ---- the box: a question, its feedback, the summary ---- */

  Player.prototype._quizHide = function () {
    var qz = this._quiz;
    if (!qz) return;
    qz.asking = null;
    qz.feedback = null;
    qz.box.hidden = true;
    this.root.classList.remove('rs-quiz-asking');
    this.root.classList.remove('rs-quiz-masked');
    if (qz.modeBefore) { var m = qz.modeBefore; qz.modeBefore = null; this.setMode(m); }
    this._quizDrawMark();
  };
  Player.prototype._quizClear = function () {
    var box = this._quiz.box;
    while (box.firstChild) box.removeChild(box.firstChild);
    box.hidden = false;
    return box;
  };

  Player.prototype._quizAsk = function (m) {
    var self = this, qz = this._quiz, lang = this.lang;
    var q = this._quizPending(m)[0];
    qz.asking = q;
    qz.feedback = null;
    this.root.classList.add('rs-quiz-asking');
    this.root.classList.toggle('rs-quiz-masked', asksHere(q) && this.index === m);
    var box = this._quizClear();
    box.appendChild(h('h3', {'class': 'rs-quiz-head',
                             text: this._qt('head') + ' · ' + this._qt('step') + ' ' + (m + 1) + ' (' + q.kind + ')'}));
    box.appendChild(h('p', {'class': 'rs-quiz-prompt', id: 'rs-quiz-prompt', text: q.prompt[lang]}));
    var first;
    if (q.type === 'choice') {
      var list = h('div', {'class': 'rs-quiz-choices', role: 'group', 'aria-labelledby': 'rs-quiz-prompt'});
      q.choices.forEach(function (c, i) {
        var b = h('button', {type: 'button', 'class': 'rs-btn rs-quiz-choice', 'data-value': String(c.value),
                             text: (i + 1) + '. ' + c.label[lang], on: {click: function () { self._quizAnswer(c.value); }}});
        if (!first) first = b;
        list.appendChild(b);
      });
      box.appendChild(list);
    } else if (q.type === 'click') {
      /* The marker starts on the eye P0, a point every camera drawing shows, so where it
       * starts says nothing of where P is. It stays where it was moved (a language change
       * asks again). */
      var s = this.ix.steps[m];
      /* Asked in the top view: the ray plane (and the camera plane, the same frame) is
       * spanned by V itself, so there P always lies level with P0 and the drawing would
       * answer. The view chosen before comes back once the feedback is left (_quizHide). */
      if (this.mode !== 'top') { qz.modeBefore = qz.modeBefore || this.mode; this.setMode('top'); }
      if (!qz.marker || qz.marker.key !== q.key) qz.marker = {key: q.key, at: (s.P0 || [0, 0, 0]).slice()};
      box.appendChild(h('p', {'class': 'rs-quiz-hint', id: 'rs-quiz-hint', text: this._qt('hint')}));
      first = h('button', {type: 'button', 'class': 'rs-btn rs-quiz-marker', 'aria-describedby': 'rs-quiz-prompt rs-quiz-hint',
                           text: this._qt('marker'), on: {
        click: function () { self._quizAnswer(self._quizMarkAnswer()); },
        keydown: function (ev) { if (self._quizMarkKey(ev)) { ev.preventDefault(); ev.stopPropagation(); } }}});
      box.appendChild(h('div', {'class': 'rs-quiz-buttons'}, [first]));
      this._quizDrawMark();
    } else {
      var input = h('input', {type: 'text', inputmode: 'decimal', autocomplete: 'off', 'class': 'rs-quiz-number',
                              'aria-label': this._qt('field'), placeholder: this._qt('field')});
      box.appendChild(h('form', {'class': 'rs-quiz-form', on: {submit: function (ev) {
        ev.preventDefault();
        if (input.value.trim() !== '') self._quizAnswer(input.value.trim());
      }}}, [input, h('button', {type: 'submit', 'class': 'rs-btn rs-quiz-submit', text: this._qt('check')})]));
      first = input;
    }
    first.focus();
  };

  /* ---- a click question: the click or the marker in the drawing plane ---- */

  /* The point of the drawing plane under a click at client (x, y): in the close-up inset
   * through its own view (diagrams/camera.js keeps it on the inset), else through the
   * diagram's; null on an inset without one (the image) or on a control. As
   * quiz_questions.js's check takes it: {point, n, px}. */
  Player.prototype._quizPlaneAt = function (x, y) {
    var el = document.elementFromPoint(x, y);
    if (el && el.closest && el.closest('[role="button"], button')) return null;
    var inset = el && el.closest ? el.closest('.rs-inset') : null;
    var view = inset ? inset.rsView : this.view, space = inset || this.el.svg;
    var m = view && space.getScreenCTM ? space.getScreenCTM() : null;
    if (!m) return null;
    var p = new DOMPoint(x, y).matrixTransform(m.inverse());
    return planePoint(view, view.inv([p.x, p.y]));
  };
  function planePoint(view, ab) {
    var f = view.frame;
    return {point: [f.Q[0] + ab[0] * f.ex[0] + ab[1] * f.ey[0], f.Q[1] + ab[0] * f.ex[1] + ab[1] * f.ey[1],
                    f.Q[2] + ab[0] * f.ex[2] + ab[1] * f.ey[2]], n: f.n.slice(), px: 1 / view.k};
  }
  Player.prototype._quizMarkAnswer = function () {
    var v = this.view, at = this._quiz.marker.at;
    return {point: at.slice(), n: v.frame.n.slice(), px: 1 / v.k};
  };
  /* The arrows move the marker on the diagram, in screen pixels turned into the plane's. */
  Player.prototype._quizMarkKey = function (ev) {
    var d = {ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1]}[ev.key];
    var qz = this._quiz, v = this.view;
    if (!d || !qz.marker || !v || ev.ctrlKey || ev.metaKey || ev.altKey) return false;
    var px = MARK_STEP * (ev.shiftKey ? MARK_FAST : 1) / v.k, f = v.frame, at = qz.marker.at;
    for (var i = 0; i < 3; i++) at[i] += px * (d[0] * f.ex[i] + d[1] * f.ey[i]);
    this._quizDrawMark();
    return true;
  };
  /* The marker (while asking) or the answer given (after it), over the diagram: drawn
   * again with every diagram (the wrap of _renderDiagram below). */
  Player.prototype._quizDrawMark = function () {
    var qz = this._quiz, Ly = this.el && this.el.layers, v = this.view;
    if (!qz || !Ly) return;
    if (qz.markNode && qz.markNode.parentNode) qz.markNode.parentNode.removeChild(qz.markNode);
    qz.markNode = null;
    var at = qz.asking && qz.asking.type === 'click' && qz.marker ? qz.marker.at
      : qz.feedback && qz.feedback.q.type === 'click' && qz.feedback.given ? qz.feedback.given.point : null;
    if (!at || !v) return;
    var p = v.pt(at), S = RS.svg, r = 9;
    var g = S.g('rs-quiz-mark' + (qz.asking ? '' : ' rs-quiz-mark-given'));
    g.appendChild(S.circle(p, r, 'rs-quiz-mark-ring'));
    g.appendChild(S.line([p[0] - r - 4, p[1]], [p[0] + r + 4, p[1]], 'rs-quiz-mark-hair'));
    g.appendChild(S.line([p[0], p[1] - r - 4], [p[0], p[1] + r + 4], 'rs-quiz-mark-hair'));
    if (!qz.asking) g.appendChild(S.text([p[0] + r + 5, p[1] + r + 10], this._qt('given'), 'rs-label rs-label-small'));
    Ly.over.appendChild(g);
    qz.markNode = g;
  };

  var baseRender = Player.prototype._renderDiagram;
  Player.prototype._renderDiagram = function () {
    baseRender.call(this);
    this._quizDrawMark();
  };

  /* The answer in words: a choice's label, or the number as the step recorded it. */
  function answerText(q, lang) {
    if (q.type !== 'choice') return Q.show(q.answer, lang);
    var c = q.choices.filter(function (x) { return x.value === q.answer; })[0];
    return c ? c.label[lang] : String(q.answer);
  }

  Player.prototype._quizAnswer = function (given) {
    var qz = this._quiz, q = qz.asking;
    if (!q) return;
    var ok = Q.check(q, given);
    qz.rec.results[q.key] = {ok: ok, kind: q.kind};
    this._quizSave(qz.rec);
    var m = q.step, more = this._quizPending(m).length > 0;
    /* The step's last question answered: its outcome is shown. */
    if (!more) baseGo.call(this, m, {quizReveal: true});
    qz.asking = null;
    this.root.classList.remove('rs-quiz-asking');
    if (!more) this.root.classList.remove('rs-quiz-masked');
    this._quizFeedback(q, ok, q.type === 'click' ? given : null);
  };

  /* Right or wrong, the explanation, and the way on: the step's next question, the next
   * step, or (the trace's last question) the summary. */
  Player.prototype._quizFeedback = function (q, ok, given) {
    var self = this, lang = this.lang, m = q.step, more = this._quizPending(m).length > 0;
    this._quiz.feedback = {q: q, ok: ok, given: given || null};
    this._quizDrawMark();
    var box = this._quizClear();
    box.appendChild(h('h3', {'class': 'rs-quiz-head', text: this._qt('head') + ' · ' + this._qt('step') + ' ' + (m + 1)}));
    box.appendChild(h('p', {'class': 'rs-quiz-prompt', text: q.prompt[lang]}));
    box.appendChild(h('p', {'class': 'rs-quiz-verdict ' + (ok ? 'rs-quiz-right' : 'rs-quiz-wrong'), role: 'status',
                            text: ok ? this._qt('ok') : this._qt('wrong') + ' ' + answerText(q, lang)}));
    box.appendChild(h('p', {'class': 'rs-quiz-explain', text: q.explain[lang]}));
    if (!more && this._quizNext(m) < 0) { this._quizSummary(box); return; }
    var btn = h('button', {type: 'button', 'class': 'rs-btn rs-quiz-next', text: more ? this._qt('more') : this._qt('go'),
                           on: {click: function () { if (more) self._quizAsk(m); else self.go(self.index + 1); }}});
    box.appendChild(btn);
    btn.focus();
  };

  /* The score of this trace and the kinds missed, appended to `box` (null: a fresh box). */
  Player.prototype._quizSummary = function (box) {
    var self = this, res = this._quiz.rec.results, keys = Object.keys(res);
    if (!keys.length) return;
    box = box || this._quizClear();
    var right = keys.filter(function (k) { return res[k].ok; }).length;
    var missed = [];
    keys.forEach(function (k) { if (!res[k].ok && missed.indexOf(res[k].kind) < 0) missed.push(res[k].kind); });
    var sum = h('div', {'class': 'rs-quiz-summary'}, [
      h('h3', {'class': 'rs-quiz-head', text: this._qt('done')}),
      h('p', {'class': 'rs-quiz-score', text: this._qt('score') + ': ' + right + ' / ' + keys.length}),
      h('p', {'class': 'rs-quiz-missed', text: this._qt('missed') + ' ' + (missed.length ? missed.sort().join(', ') : this._qt('none'))})
    ]);
    var again = h('button', {type: 'button', 'class': 'rs-btn rs-quiz-again', text: this._qt('again'), on: {click: function () {
      self._quiz.rec = {results: {}};
      self._quizSave(self._quiz.rec);
      self._quizHide();
      self.go(0);
    }}});
    var next = this._quizAnotherPixel(), buttons = [];
    if (next !== -1)
      buttons.push(h('button', {type: 'button', 'class': 'rs-btn rs-quiz-another', text: this._qt('another'), on: {click: function () {
        /* The new pixel's trace opens at the step the address names: its first. */
        if (Array.isArray(next)) { self._setHash(0); RS.studio.trace(next); return; }
        self._setHash(0, next);
        self.openLesson(next);
      }}}));
    buttons.push(again);
    sum.appendChild(h('div', {'class': 'rs-quiz-buttons'}, buttons));
    box.appendChild(sum);
    buttons[0].focus();
  };

  /* Under `raystep serve` (the studio, studio.js, is on the page: RS.studio.trace traces a
   * pixel of the served scene with the options chosen there) a random pixel [I, J] of
   * the image, whose W × H the trace's camera ray recorded. Math.random, not a seed: each
   * press, each student and each reload should meet a new pixel; the trace records which
   * one it is. Else the index of the lesson list's next trace of the same lesson
   * (wrapping round), else the next entry of the list, or -1 when there is no other. */
  Player.prototype._quizAnotherPixel = function () {
    if (RS.studio && typeof RS.studio.trace === 'function') {
      var cam = null;
      for (var c = 0; c < this.ix.n && c < 64 && !cam; c++) if (this.ix.steps[c].kind === 'camera.ray') cam = this.ix.steps[c];
      var W = cam && cam.W, H = cam && cam.H, was = this.trace.pixel || [];
      if (W > 0 && H > 0) {
        var px;
        /* Not the pixel just done, unless it is the only one. */
        for (var tries = 0; tries < 8 && (!px || (W * H > 1 && px[0] === was[0] && px[1] === was[1])); tries++)
          px = [Math.floor(Math.random() * W), Math.floor(Math.random() * H)];
        return px;
      }
    }
    var L = this.lessons, k = this.meta.lessonIndex;
    if (typeof k !== 'number' || L.length < 2) return -1;
    for (var d = 1; d < L.length; d++) {
      var j = (k + d) % L.length;
      if (L[j].lesson === L[k].lesson) return j;
    }
    return (k + 1) % L.length;
  };

  /* ---- the mode: toggle, address, language, keys ---- */

  Player.prototype.setQuiz = function (on) {
    var qz = this._quiz;
    qz.on = !!on;
    qz.btn.setAttribute('aria-pressed', qz.on ? 'true' : 'false');
    this.root.classList.toggle('rs-quiz-on', qz.on);
    this._quizHide();
    if (this.trace) this._setHash(this.index);
  };
  /* #mode=quiz kept in the address (player-address.js _setHash). */
  Player.prototype._hashMore = function () { return this._quiz && this._quiz.on ? '&mode=quiz' : ''; };

  var baseBuild = Player.prototype._build;
  Player.prototype._build = function () {
    baseBuild.call(this);
    var self = this, E = this.el;
    var btn = h('button', {type: 'button', 'class': 'rs-btn rs-quiz-toggle', 'aria-pressed': 'false',
                           on: {click: function () { self.setQuiz(!self._quiz.on); }}});
    E.header.insertBefore(btn, E.themeBtn);
    var box = h('section', {'class': 'rs-quiz', hidden: true, 'aria-live': 'polite'});
    E.panel.insertBefore(box, E.panel.firstChild);
    this._quiz = {on: false, btn: btn, box: box, asking: null, rec: {results: {}}};
    /* A click question is answered by a click that does not move (a move pans, as
     * player-diagram.js's drag does); the point is read where the pointer went down. */
    var down = null;
    E.svg.addEventListener('pointerdown', function (ev) { down = ev.button === 0 ? [ev.clientX, ev.clientY] : null; });
    E.svg.addEventListener('pointerup', function (ev) {
      var q = self._quiz.asking, d = down;
      down = null;
      if (!d || !q || q.type !== 'click' || Math.hypot(ev.clientX - d[0], ev.clientY - d[1]) > 4) return;
      var at = self._quizPlaneAt(d[0], d[1]);
      if (at) self._quizAnswer(at);
    });
    btn.textContent = this._qt('toggle');
    this.setQuiz(this._parseHash().mode === 'quiz');
  };

  var baseOpen = Player.prototype.open;
  Player.prototype.open = function (trace, meta) {
    if (this._quiz) { this._quiz.rec = {results: {}}; this._quizHide(); }
    this.meta = meta || {};
    if (this._quiz) this._quiz.rec = this._quizLoad();
    return baseOpen.call(this, trace, meta);
  };

  var baseLang = Player.prototype.setLang;
  Player.prototype.setLang = function (l) {
    baseLang.call(this, l);
    var qz = this._quiz;
    if (!qz) return;
    qz.btn.textContent = this._qt('toggle');
    if (qz.asking) this._quizAsk(qz.asking.step);
    else if (qz.feedback) this._quizFeedback(qz.feedback.q, qz.feedback.ok, qz.feedback.given);
  };

  /* Digits 1–9 pick a choice (Tab and Enter work as on any button). */
  var baseBind = Player.prototype._bindGlobal;
  Player.prototype._bindGlobal = function () {
    baseBind.call(this);
    var self = this;
    document.addEventListener('keydown', function (ev) {
      var q = self._quiz && self._quiz.asking;
      if (!q || q.type !== 'choice' || ev.ctrlKey || ev.metaKey || ev.altKey || isTextField(ev.target)) return;
      var i = /^[1-9]$/.test(ev.key) ? parseInt(ev.key, 10) - 1 : -1;
      if (i < 0 || i >= q.choices.length) return;
      ev.preventDefault();
      self._quizAnswer(q.choices[i].value);
    });
  };
})(window.RS = window.RS || {});
