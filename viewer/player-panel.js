/* player-panel.js: the panel beside the diagram: the step's title, its explanation,
 * formulas, pitfall notes, the table of its values and the trace in one line.
 * Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, G = RS.geom, F = RS.format, I = RS.i18n, family = RS.player.family;

  /* ---- the values table ------------------------------------------------------ */

  function isVecArray(v) { return Array.isArray(v) && v.length > 0 && v.every(G.isVec); }
  function flattenFields(obj, prefix, out) {
    for (var key in obj) {
      if (!Object.prototype.hasOwnProperty.call(obj, key)) continue;
      if (!prefix && key === 'notes') continue;
      var v = obj[key], path = prefix ? prefix + '.' + key : key;
      if (Array.isArray(v) && v.length && v[0] && typeof v[0] === 'object' && !Array.isArray(v[0])) {
        for (var i = 0; i < v.length; i++) {
          if (v[i] && typeof v[i] === 'object') flattenFields(v[i], path + '[' + i + ']', out);
          else out.push({path: path + '[' + i + ']', key: key, value: v[i]});
        }
      } else if (isVecArray(v) && !G.isVec(v)) {
        for (var j = 0; j < v.length; j++) out.push({path: path + '[' + j + ']', key: key, value: v[j]});
      } else if (v && typeof v === 'object' && !Array.isArray(v)) {
        flattenFields(v, path, out);
      } else {
        out.push({path: path, key: key, value: v});
      }
    }
    return out;
  }

  Player.prototype._ctx = function () {
    var self = this;
    return {
      lang: this.lang, ix: this.ix, trace: this.trace, sub: this.sub, names: this.meta.objectNames || null,
      t: function (key) { return I.t(key, self.lang); },
      objectName: function (id) { return self.objectName(id); },
      materialName: function (name) { return self.materialName(name); }
    };
  };

  Player.prototype._renderPanel = function () {
    var E = this.el, self = this, step = this.step() || {};
    var fam = family(step.kind);
    /* head: step N of M, the kind, the parent */
    while (E.stepHead.firstChild) E.stepHead.removeChild(E.stepHead.firstChild);
    E.stepHead.appendChild(h('span', {'class': 'rs-chip rs-k-' + fam, text: String(step.kind)}));
    E.stepHead.appendChild(h('span', {'class': 'rs-step-no', text: this.t('tr.step') + ' ' + (this.index + 1) + ' ' + this.t('tr.of') + ' ' + this.ix.n}));
    var pp = this.ix.parent[this.index];
    if (pp >= 0) {
      var ps = this.ix.steps[pp];
      E.stepHead.appendChild(h('button', {type: 'button', 'class': 'rs-link', text: '↑ ' + this.t('panel.parent') + ' #' + pp + ' ' + ps.kind, on: {click: function () { self.go(pp); }}}));
    }
    E.stepTitle.textContent = I.kindTitle(step, this.lang);
    var nSub = this.subCount();
    E.subBar.hidden = nSub === 0;
    if (nSub) {
      E.subText.textContent = this.sub === null ? this.t('panel.sub.all').replace('{n}', nSub)
        : this.t('panel.sub.one').replace('{k}', this.sub + 1).replace('{n}', nSub);
      E.subAll.textContent = this.t('panel.sub.whole');
      E.subAll.hidden = this.sub === null;
      E.subPrev.disabled = this.sub === null;
      E.subNext.disabled = this.sub === nSub - 1;
      E.subPrev.title = this.t('panel.sub.prev'); E.subNext.title = this.t('panel.sub.next');
    }
    while (E.explain.firstChild) E.explain.removeChild(E.explain.firstChild);
    E.explain.appendChild(F.formula(I.kindExplain(step, this.lang), {}));

    /* formulas */
    while (E.formulas.firstChild) E.formulas.removeChild(E.formulas.firstChild);
    var fn = RS.formulas[step.kind], lines = [];
    if (fn) {
      try { lines = fn(step, this._ctx()) || []; } catch (e) { lines = []; this.lastError = e; }
    }
    E.formulaHead.hidden = lines.length === 0;
    lines.forEach(function (ln) {
      var node = ln && ln.nodeType ? ln : ln && ln.node;
      if (!node) return;
      var row = h('div', {'class': 'rs-fline' + (ln.tone ? ' rs-tone-' + ln.tone : '')}, [node]);
      if (ln.swatch) row.appendChild(h('span', {'class': 'rs-swatch-inline', style: 'background:' + F.srgb(ln.swatch)}));
      E.formulas.appendChild(row);
    });

    /* notes: the pitfalls */
    while (E.notes.firstChild) E.notes.removeChild(E.notes.firstChild);
    var notes = Array.isArray(step.notes) ? step.notes : [];
    notes.forEach(function (nt) {
      if (!nt || typeof nt !== 'object') return;
      var id = nt.id === undefined ? '' : String(nt.id);
      var title = I.has('note.' + id) ? I.t('note.' + id, self.lang) : self.t('panel.notes');
      /* The body in the page's language from the note's values; the recorder's English
       * text when the viewer has no template for it (a note of a newer raystep). */
      var parts = I.noteText(nt, step, self.trace, self.lang);
      var body = h('p', {'class': 'rs-note-text'});
      if (parts) {
        parts.forEach(function (p) {
          body.appendChild(p.full === undefined ? document.createTextNode(p.text) : h('span', {'class': 'rs-num', title: p.full, text: p.text}));
        });
      } else {
        body.textContent = nt.text === undefined ? '' : String(nt.text);
        body.setAttribute('lang', 'en');
      }
      E.notes.appendChild(h('div', {'class': 'rs-note', role: 'note'}, [
        h('div', {'class': 'rs-note-head'}, [h('span', {'class': 'rs-note-icon', text: '!'}), h('span', {'class': 'rs-note-title', text: title}), h('code', {'class': 'rs-note-id', text: id})]),
        body
      ]));
    });

    /* values */
    while (E.values.firstChild) E.values.removeChild(E.values.firstChild);
    var rows = flattenFields(step, '', []);
    var tbody = h('tbody');
    var objectish = {object: 1, blocker: 1};
    rows.forEach(function (r) {
      var valCell = h('td', {'class': 'rs-vcell'}, [h('span', {'class': 'rs-v', 'data-path': r.path, text: F.full(r.value, self.lang)})]);
      if (objectish[r.key] && typeof r.value === 'number') valCell.appendChild(h('span', {'class': 'rs-hint', text: self.objectName(r.value)}));
      if (r.key === 'shadow_step' && typeof r.value === 'number') {
        valCell.appendChild(h('button', {type: 'button', 'class': 'rs-link rs-hint', text: '→ #' + r.value, on: {click: function () { self.go(self.ix.pos(r.value)); }}}));
      }
      if ((r.key === 'color' || r.key === 'kd' || r.key === 'diffuse' || r.key === 'ambient') && G.isVec(r.value)) {
        valCell.appendChild(h('span', {'class': 'rs-swatch-inline', style: 'background:' + F.srgb(r.value)}));
      }
      tbody.appendChild(h('tr', {'class': r.value === null ? 'rs-null' : ''}, [
        h('th', {scope: 'row', title: I.field(r.key, self.lang), text: r.path}), valCell
      ]));
    });
    E.values.appendChild(tbody);

    /* the trace, in one line */
    while (E.summary.firstChild) E.summary.removeChild(E.summary.firstChild);
    var tr = this.trace, hit = tr.hit;
    var parts = [this.t('panel.summary') + ': ' + this.ix.n + ' ' + this.t('word.steps')];
    if (tr.scene) parts.push(String(tr.scene));
    if (hit && typeof hit === 'object') parts.push(this.t('res.hit') + ' ' + this.objectName(hit.object) + ' t = ' + F.num(hit.t));
    else if (hit === null) parts.push(this.t('word.nothing'));
    /* Point location: the cell that holds the point, in place of a hit. */
    if (tr.mode === 'locate') {
      var cell = tr.cell && typeof tr.cell === 'object' ? tr.cell : null;
      parts.push(!cell ? this.t('word.nothing') : cell.inside === false ? this.t('word.locate.outside') :
        this.t('word.finalcell') + ' ' + (cell.node !== undefined ? this.t('word.node') + ' ' + cell.node : '') +
        (Array.isArray(cell.cell) ? ' ' + F.vec(cell.cell, 4, this.lang) : '') + (cell.depth !== undefined ? ' d' + cell.depth : '') +
        ' · ' + (Array.isArray(cell.prims) ? cell.prims.length : 0) + ' ' + this.t('word.prims'));
    }
    E.summary.appendChild(h('span', {'class': 'rs-summary-text', text: parts.join(' · ')}));
    var col = (hit && hit.color) || tr.color;
    if (G.isVec(col)) E.summary.appendChild(h('span', {'class': 'rs-swatch-inline', title: F.full(col), style: 'background:' + F.srgb(col)}));
    /* --accel all: the runs side by side, whatever the step. */
    var runs = RS.compare && step.kind !== 'accel.run' ? RS.compare.runsTable(tr, this.ix, this.lang, null, this.meta.objectNames) : null;
    if (runs) E.summary.appendChild(runs);
  };

  RS.player.flattenFields = flattenFields;
})(window.RS = window.RS || {});
