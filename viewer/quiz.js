/* quiz.js: the "predict the next step" mode of the viewer (issue 15), #mode=quiz or the
 * header's toggle. Going forward onto a step that has questions (RS.quiz.questionsFor,
 * quiz_questions.js) stops on the step before it, so the outcome is not yet drawn, and
 * asks; an answer says right or wrong with the explanation (the formula with its
 * numbers), and the last answer of the step reveals it. The answers of a trace are kept
 * in localStorage (raystep.quiz.NAME), so the score survives a reload and an answered
 * question is not asked twice; after the trace's last question, a summary: the score,
 * the kinds missed, "another pixel" (the lesson's next trace) and "start again".
 * The click questions (camera.P) are not asked yet: the diagram's view is not mapped
 * back to world coordinates. Its strings, both languages, are here (not in i18n.js).
 * Loaded after the player-*.js files, it wraps a few of their methods. Lesson: all. */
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
    again: {pt: 'Recomeçar', en: 'Start again'}
  };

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

  /* The questions of step k not yet answered; each keyed step:id:n (a shading step asks
   * one question per light, all with one id). */
  Player.prototype._quizPending = function (k) {
    var rec = this._quiz.rec;
    return Q.questionsFor({steps: this.ix.steps}, k).map(function (q, n) { q.key = k + ':' + q.id + ':' + n; return q; })
      .filter(function (q) { return q.type !== 'click' && !(q.key in rec.results); });
  };
  /* The first step after `from` with a question left, or -1. */
  Player.prototype._quizNext = function (from) {
    this.ix.ensure(this.ix.n - 1);
    for (var m = Math.max(1, from + 1); m < this.ix.n; m++) if (this._quizPending(m).length) return m;
    return -1;
  };

  /* ---- moving: forward onto a step with questions stops before it ---- */

  var baseGo = Player.prototype.go;
  Player.prototype.go = function (n, opt) {
    var qz = this._quiz;
    if (!qz || !qz.on || !this.ix || this.ix.n === 0 || (opt && opt.replace)) {
      if (qz) this._quizHide();
      return baseGo.call(this, n, opt);
    }
    var k = Math.max(0, Math.min(this.ix.n - 1, Math.floor(Number(n) || 0)));
    if (opt && opt.quizReveal) return baseGo.call(this, k, opt);
    if (k > this.index) {
      this.ix.ensure(k);
      for (var m = Math.max(1, this.index + 1); m <= k; m++) {
        if (!this._quizPending(m).length) continue;
        if (this.playing) this.stop();
        baseGo.call(this, m - 1, opt);
        this._quizAsk(m);
        return;
      }
    }
    this._quizHide();
    baseGo.call(this, k, opt);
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
    this._quizFeedback(q, ok);
  };

  /* Right or wrong, the explanation, and the way on: the step's next question, the next
   * step, or (the trace's last question) the summary. */
  Player.prototype._quizFeedback = function (q, ok) {
    var self = this, lang = this.lang, m = q.step, more = this._quizPending(m).length > 0;
    this._quiz.feedback = {q: q, ok: ok};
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
    if (next >= 0)
      buttons.push(h('button', {type: 'button', 'class': 'rs-btn rs-quiz-another', text: this._qt('another'), on: {click: function () {
        self._setHash(0, next);
        self.openLesson(next);
      }}}));
    buttons.push(again);
    sum.appendChild(h('div', {'class': 'rs-quiz-buttons'}, buttons));
    box.appendChild(sum);
    buttons[0].focus();
  };

  /* The lesson list's next trace of the same lesson (wrapping round), else the next
   * entry of the list, or -1 when there is no other. */
  Player.prototype._quizAnotherPixel = function () {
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
    else if (qz.feedback) this._quizFeedback(qz.feedback.q, qz.feedback.ok);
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
