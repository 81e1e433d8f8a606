/* player-tree.js: the tree of nested steps, each row a step with its one-line summary;
 * only the rows on screen are drawn, so a trace of 100,000 steps scrolls at once.
 * Lesson: all. */
(function (RS) {
  'use strict';
  var Player = RS.Player, h = RS.h, F = RS.format, I = RS.i18n, family = RS.player.family;

  var ROW_H = 24;            /* px per row of the step tree */

  Player.prototype._initTree = function () {
    var n = this.ix.n;
    this.expanded = new Uint8Array(n);
    /* A small trace opens with every row shown: every step marked open (a leaf's mark
     * is never read), so steps whose children are still to arrive (a page in parts,
     * app.js) open too. */
    if (n <= 4000) this.expanded.fill(1);
    this._flatten();
    this.el.tree.scrollTop = 0;
  };
  Player.prototype._flatten = function () {
    var ix = this.ix, rows = [], rowOf = new Int32Array(ix.n).fill(-1);
    var stack = ix.roots.slice().reverse();
    while (stack.length) {
      var p = stack.pop();
      rowOf[p] = rows.length;
      rows.push(p);
      var ch = ix.children[p];
      if (ch && this.expanded[p]) for (var k = ch.length - 1; k >= 0; k--) stack.push(ch[k]);
    }
    this.rows = rows;
    this.rowOf = rowOf;
    this.el.treeInner.style.height = (rows.length * ROW_H) + 'px';
    this._treeRendered = null;
    this._treeEls = null;
  };
  /* The tree's visible height, measured once per size (reading it would force a layout). */
  Player.prototype._treeHeight = function () {
    if (!this._treeH) this._treeH = this.el.tree.clientHeight || 400;
    return this._treeH;
  };
  Player.prototype._toggle = function (p) {
    if (!this.ix.children[p]) return;
    this.expanded[p] = this.expanded[p] ? 0 : 1;
    this._flatten();
    this._renderTreeRows(true);
  };
  Player.prototype._revealInTree = function () {
    var p = this.index, ix = this.ix, changed = false;
    for (var a = ix.parent[p]; a >= 0; a = ix.parent[a]) if (!this.expanded[a]) { this.expanded[a] = 1; changed = true; }
    if (changed) this._flatten();
    var r = this.rowOf[p], tree = this.el.tree;
    if (r >= 0) {
      var y = r * ROW_H, vh = this._treeHeight();
      if (y < tree.scrollTop) tree.scrollTop = Math.max(0, y - ROW_H * 2);
      else if (y + ROW_H > tree.scrollTop + vh) tree.scrollTop = y - vh + ROW_H * 3;
    }
    this._renderTreeRows(true);
  };
  Player.prototype._renderTreeRows = function (force) {
    if (!this.ix || !this.rows) return;
    var tree = this.el.tree, inner = this.el.treeInner;
    var vh = this._treeHeight();
    var first = Math.max(0, Math.floor(tree.scrollTop / ROW_H) - 2);
    var last = Math.min(this.rows.length, Math.ceil((tree.scrollTop + vh) / ROW_H) + 2);
    var win = first + ':' + last + ':' + this.lang;
    if (this._treeRendered === win && this._treeEls) {
      /* Same rows on screen: only the highlight moves (no layout). */
      if (this._treeCurrent !== this.index) {
        var was = this._treeEls.get(this._treeCurrent), now = this._treeEls.get(this.index);
        if (was) { was.classList.remove('rs-current'); was.setAttribute('aria-selected', 'false'); }
        if (now) { now.classList.add('rs-current'); now.setAttribute('aria-selected', 'true'); }
        this._treeCurrent = this.index;
      }
      return;
    }
    this._treeRendered = win;
    this._treeCurrent = this.index;
    this._treeEls = new Map();
    while (inner.firstChild) inner.removeChild(inner.firstChild);
    for (var r = first; r < last; r++) {
      var row = this._treeRow(this.rows[r], r);
      this._treeEls.set(this.rows[r], row);
      inner.appendChild(row);
    }
  };
  Player.prototype._treeRow = function (p, r) {
    var ix = this.ix, s = ix.steps[p] || {}, fam = family(s.kind);
    var hasKids = !!ix.children[p];
    var row = h('div', {'class': 'rs-row' + (p === this.index ? ' rs-current' : ''), role: 'treeitem', 'data-pos': String(p),
      'aria-selected': String(p === this.index), style: 'top:' + (r * ROW_H) + 'px;padding-left:' + (8 + ix.depth[p] * 14) + 'px'});
    if (hasKids) row.setAttribute('aria-expanded', String(!!this.expanded[p]));
    row.appendChild(h('span', {'class': 'rs-caret', text: hasKids ? (this.expanded[p] ? '▾' : '▸') : ''}));
    row.appendChild(h('span', {'class': 'rs-dotk rs-k-' + fam}));
    row.appendChild(h('span', {'class': 'rs-row-id', text: String(s.id !== undefined ? s.id : p)}));
    row.appendChild(h('span', {'class': 'rs-row-kind', text: String(s.kind)}));
    var sum = this._summary(s);
    if (sum) row.appendChild(h('span', {'class': 'rs-row-sum', text: sum}));
    return row;
  };
  Player.prototype._summary = function (s) {
    var name = this.objectName.bind(this), lang = this.lang;
    /* A decision or reason code ("near", "farther") in the page's language. */
    var word = function (group, v) { return v === undefined || v === null ? '' : I.value(group, v, lang); };
    var cell = function (c) { return '(' + (Array.isArray(c) ? c.join(',') : '') + ')'; };
    switch (s.kind) {
      case 'camera.ray': return '(' + s.i + ', ' + s.j + ')';
      case 'scene.intersect': return (s.purpose ? this.t('word.' + s.purpose) + ' ' : '') + '→ ' + (s.t === null || s.t === undefined ? this.t('word.nothing') : name(s.object) + ' t=' + F.num(s.t, 3));
      case 'scene.closest': return name(s.object) + ' · ' + word('reason', s.reason);
      case 'shade': return name(s.object);
      case 'pixel': return '(' + s.i + ', ' + s.j + ') · ' + (s.source === 'background' ? this.t('word.background') : s.source === 'mixed' ? this.t('word.mean') : 'GetColor');
      case 'bounds.test': return name(s.object) + (s.hit ? ' ✓ bv_t=' + F.num(s.bv_t, 3) : ' ✗');
      case 'bounds.sort': return (Array.isArray(s.order) ? s.order : []).map(name).join(' < ');
      case 'bounds.visit': return name(s.object) + ' · ' + word('decision', s.decision);
      case 'grid.setup': return s.hit === false ? this.t('res.miss') : (Array.isArray(s.resolution) ? s.resolution.join('×') : '') + ' → ' + cell(s.cell);
      case 'grid.cell': return cell(s.cell) + ' ' + F.interval(s.t_entry, s.t_exit, 3) + (s.next_axis ? ' → ' + s.next_axis : ' · ' + word('decision', s.decision));
      case 'octree.cell':
        if (s.hit === false) return this.t('res.miss');
        return '#' + s.node + ' d' + s.depth + ' ' + F.interval(s.t_entry, s.t_exit, 3) + (s.exit_face ? ' → ' + s.exit_face : ' · ' + word('decision', s.decision));
      case 'bsp.node':
        if (s.hit === false) return this.t('res.miss');
        return '#' + s.node + ' d' + s.depth + (s.pruned ? ' · ' + this.t('word.pruned') : s.leaf ? ' · ' + this.t('word.leaf') : ' · ' + word('decision', s.decision)) +
          ' ' + F.interval(s.min, s.max, 3);
      case 'bsp.locate': case 'octree.locate':
        return '#' + s.node + ' d' + s.depth + (s.leaf ? ' · ' + this.t('word.leaf') : s.side ? ' · ' + word('side', s.side) + ' → ' + s.child : s.octant !== undefined ? ' · ' + this.t('word.octant') + ' ' + s.octant : '');
      case 'grid.locate': return cell(s.cell);
      case 'accel.run': return String(s.accel) + (s.agrees === false ? ' ✗' : s.agrees === true ? ' ✓' : '') + ' · ' + s.primitive_tests + ' ' + this.t('word.tests.short');
      case 'bvh.node':
        if (s.hit === false) return this.t('res.miss');
        return '#' + s.node + ' d' + s.depth + (s.pruned ? ' · ' + this.t('word.pruned') : s.leaf ? ' · ' + this.t('word.leaf') : '') +
          ' ' + F.interval(s.t_entry, s.t_exit, 3);
      default:
        if (s.object !== undefined) {
          var t = s.t !== undefined ? s.t : (s.plane && s.plane.t);
          return name(s.object) + (s.hit === true ? ' ✓' + (t !== undefined && t !== null ? ' t=' + F.num(t, 3) : '') : s.hit === false ? ' ✗' : '');
        }
        return '';
    }
  };
})(window.RS = window.RS || {});
