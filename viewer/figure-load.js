/* figure-load.js (Node only): the viewer's scripts run without a page, for the figure
 * command (viewer/figures.js) and the tests (tests/viewer/kit.test.js, figures.test.js),
 * and the stylesheet a figure embeds (style.css's diagram rules, one theme's colours
 * resolved, since renderers such as librsvg know no CSS variables). */
'use strict';
const fs = require('fs');
const path = require('path');
const vm = require('vm');

const VIEWER = __dirname;

/* The viewer's scripts, in the order index.html loads them (no app.js: no page to start). */
function viewerScripts() {
  const html = fs.readFileSync(path.join(VIEWER, 'index.html'), 'utf8');
  return [...html.matchAll(/<script src="([^"]+)"><\/script>/g)].map((m) => m[1])
    .filter((f) => !f.startsWith('../') && f !== 'app.js');
}

/* A Node context with the viewer's RS; `layout` adds what RS.layout asks of the DOM
 * (boxes from the marks' geometry, classList, a computed style that knows the hiding
 * classes), so that labels and insets are placed in Node too. */
function loadViewer(opts) {
  const ctx = vm.createContext({console});
  ctx.window = ctx;
  for (const f of viewerScripts()) vm.runInContext(fs.readFileSync(path.join(VIEWER, f), 'utf8'), ctx, {filename: f});
  const RS = ctx.RS;
  if (opts && opts.layout) shimLayout(RS, ctx);
  return RS;
}

function shimLayout(RS, ctx) {
  const proto = Object.getPrototypeOf(RS.svg.el('g'));
  if (proto.getBoundingClientRect) return;
  const root = (n) => { while (n.parentNode) n = n.parentNode; return n; };
  proto.getBoundingClientRect = function () {
    let b;
    if (!this.parentNode) {
      const vb = (this.getAttribute('viewBox') || '0 0 0 0').split(/\s+/).map(Number);
      b = {x0: 0, y0: 0, x1: vb[2], y1: vb[3]};
    } else b = RS.figure.rootBox(this) || {x0: 0, y0: 0, x1: 0, y1: 0};
    return {left: b.x0, top: b.y0, right: b.x1, bottom: b.y1, width: b.x1 - b.x0, height: b.y1 - b.y0};
  };
  Object.defineProperty(proto, 'ownerSVGElement', {get() { return root(this); }});
  Object.defineProperty(proto, 'children', {get() { return this.childNodes.filter((c) => c.nodeType === 1); }});
  Object.defineProperty(proto, 'classList', {get() {
    const e = this;
    const list = () => (e.getAttribute('class') || '').split(/\s+/).filter(Boolean);
    const set = (l) => e.setAttribute('class', l.join(' '));
    return {
      contains: (c) => list().includes(c),
      add: (c) => { const l = list(); if (!l.includes(c)) { l.push(c); set(l); } },
      remove: (c) => set(list().filter((x) => x !== c)),
      toggle: (c, on) => { const l = list().filter((x) => x !== c); if (on === undefined ? !list().includes(c) : on) l.push(c); set(l); }
    };
  }});
  /* A path's or circle's outline, for the points the inset placement keeps clear of (the
   * tested object's outline): a polyline through the path's points (M and L, as svg.js
   * writes them; an arc by its end points), a circle's 48 points. */
  const outline = (e) => {
    if (e.tagName === 'circle') {
      const cx = +e.getAttribute('cx'), cy = +e.getAttribute('cy'), r = +e.getAttribute('r');
      return Array.from({length: 49}, (x, k) => [cx + r * Math.cos(k * Math.PI / 24), cy + r * Math.sin(k * Math.PI / 24)]);
    }
    const n = ((e.getAttribute('d') || '').match(/-?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?/g) || []).map(Number), pts = [];
    for (let k = 0; k + 1 < n.length; k += 2) pts.push([n[k], n[k + 1]]);
    return pts;
  };
  proto.getTotalLength = function () {
    const p = outline(this);
    let L = 0;
    for (let k = 1; k < p.length; k++) L += Math.hypot(p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1]);
    return L;
  };
  proto.getPointAtLength = function (at) {
    const p = outline(this);
    for (let k = 1; k < p.length; k++) {
      const l = Math.hypot(p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1]);
      if (at <= l && l > 0) return {x: p[k - 1][0] + (p[k][0] - p[k - 1][0]) * at / l, y: p[k - 1][1] + (p[k][1] - p[k - 1][1]) * at / l};
      at -= l;
    }
    const q = p[p.length - 1] || [0, 0];
    return {x: q[0], y: q[1]};
  };
  ctx.getComputedStyle = (e) => {
    const h = RS.figure.hidden(e);
    return {display: h ? 'none' : 'inline', visibility: h ? 'hidden' : 'visible', getPropertyValue: () => ''};
  };
}

/* ---- the stylesheet -------------------------------------------------------- */

/* The presentation properties an SVG renderer reads. */
const SVG_PROPS = new Set(['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-linecap',
  'stroke-linejoin', 'opacity', 'font-family', 'font-size', 'font-weight', 'font-style', 'paint-order', 'visibility', 'display',
  'text-anchor', 'dominant-baseline', 'letter-spacing', 'stroke-dashoffset', 'fill-rule']);

function parseRules(css) {
  css = css.replace(/\/\*[\s\S]*?\*\//g, '');
  const out = [];
  let i = 0;
  (function block(media) {
    while (i < css.length) {
      const open = css.indexOf('{', i), close = css.indexOf('}', i);
      if (close >= 0 && (open < 0 || close < open)) { i = close + 1; return; }
      if (open < 0) { i = css.length; return; }
      const head = css.slice(i, open).trim();
      i = open + 1;
      if (head.startsWith('@')) { block(head); continue; }
      const end = css.indexOf('}', i);
      const body = css.slice(i, end);
      i = end + 1;
      const decls = [];
      for (const d of body.split(';')) {
        const k = d.indexOf(':');
        if (k > 0) decls.push([d.slice(0, k).trim(), d.slice(k + 1).trim().replace(/\s*!important$/, '')]);
      }
      out.push({media, selectors: head.split(',').map((s) => s.trim()), decls});
    }
  })(null);
  return out;
}

const THEME_RE = /^\.rs-app\[data-theme="dark"\]\s*/;

/* The custom properties of .rs-app for a theme: light, dark (its own rule), print (the
 * viewer's print rules: black on white). */
function themeVars(rules, theme) {
  const vars = {};
  for (const r of rules) {
    const own = r.selectors.some((s) => s === '.rs-app');
    const dark = r.selectors.some((s) => s === '.rs-app[data-theme="dark"]');
    const take = r.media === null ? (own || (dark && theme === 'dark')) : (/print/.test(r.media) && theme === 'print' && own);
    if (take) for (const [k, v] of r.decls) if (k.startsWith('--')) vars[k] = v;
  }
  return vars;
}

function hex(c) {
  let m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(c.trim());
  if (m) {
    const h = m[1].length === 3 ? m[1].replace(/./g, '$&$&') : m[1];
    return [parseInt(h.slice(0, 2), 16), parseInt(h.slice(2, 4), 16), parseInt(h.slice(4, 6), 16), 1];
  }
  m = /^rgba?\(([^)]*)\)$/.exec(c.trim());
  if (m) { const p = m[1].split(',').map(Number); return [p[0], p[1], p[2], p.length > 3 ? p[3] : 1]; }
  return null;
}
/* color-mix(in srgb, A p%, B), which librsvg does not know, worked out. */
function colorMix(v) {
  return v.replace(/color-mix\(in srgb,\s*([^,]+?)\s+([\d.]+)%,\s*([^)]+?(?:\([^)]*\))?)\s*\)/g, (all, a, p, b) => {
    const A = hex(a), B = hex(b), t = +p / 100;
    if (!A || !B) return all;
    const mix = [0, 1, 2].map((k) => Math.round(A[k] * t + B[k] * (1 - t)));
    const al = A[3] * t + B[3] * (1 - t);
    return al >= 1 ? '#' + mix.map((x) => x.toString(16).padStart(2, '0')).join('') : `rgba(${mix.join(', ')}, ${+al.toFixed(3)})`;
  });
}
function resolve(v, vars, depth) {
  if (depth > 8) return null;
  let bad = false;
  const out = v.replace(/var\((--[\w-]+)(?:,\s*([^)]*))?\)/g, (all, k, dflt) => {
    const r = vars[k] !== undefined ? resolve(vars[k], vars, depth + 1) : dflt !== undefined ? dflt : null;
    if (r === null) bad = true;
    return r === null ? '' : r;
  });
  return bad ? null : colorMix(out);
}

/* style.css's rules that can style a figure, for a theme: [{selector, classes, decls}]
 * (selectors without the page's .rs-app prefix; no pseudo-classes; only the SVG
 * properties, variables resolved). `background`: the colour the labels' halos and the
 * background take (white for slides). */
function figureRules(cssText, theme, background) {
  const rules = parseRules(cssText);
  const vars = themeVars(rules, theme);
  if (background && background !== 'theme' && background !== 'transparent') vars['--diagram-bg'] = background;
  vars['--font-num'] = vars['--font-mono'];
  const out = [];
  for (const r of rules) {
    if (r.media !== null) continue;
    const sels = [];
    for (let s of r.selectors) {
      if (THEME_RE.test(s)) { if (theme !== 'dark') continue; s = s.replace(THEME_RE, ''); }
      else if (s.startsWith('.rs-app ')) s = s.slice(8);
      if (!s || /:(?!not\()|::|\.rs-app\b|\*/.test(s)) continue;
      sels.push(s);
    }
    if (!sels.length) continue;
    const decls = [];
    for (const [k, v] of r.decls) {
      if (!SVG_PROPS.has(k)) continue;
      const val = resolve(v, vars, 0);
      if (val !== null && val !== '') decls.push(k + ':' + val);
    }
    if (!decls.length) continue;
    for (const s of sels) {
      const classes = [...s.matchAll(/\.([\w-]+)/g)].map((m) => m[1]);
      out.push({selector: s, classes, decls: decls.join(';')});
    }
  }
  return {rules: out, vars};
}

/* The stylesheet of one figure: only the rules whose classes all occur in it (a figure
 * carries a few kilobytes, not the whole viewer's CSS), plus the figure's own. */
function figureCss(fr, classSet) {
  const parts = [];
  for (const r of fr.rules) if (r.classes.every((c) => classSet.has(c))) parts.push(r.selector + '{' + r.decls + '}');
  const v = fr.vars;
  const val = (k) => resolve(v[k] || '', v, 0) || '';
  parts.push('.rs-fig-formula{fill:' + val('--ink') + ';font-family:' + val('--font') + '}');
  parts.push('.rs-fig-num{fill:' + val('--c-ray') + ';font-family:' + val('--font-mono') + '}');
  parts.push('.rs-fig-name{fill:' + val('--c-focus-ink') + ';font-weight:600}');
  parts.push('.rs-fig-tone-hit{fill:' + val('--c-hit-ink') + '}.rs-fig-tone-miss{fill:' + val('--c-miss-ink') + '}');
  parts.push('.rs-fig-rule{stroke:' + val('--line-2') + ';stroke-width:1}');
  return parts.join('\n');
}

module.exports = {VIEWER, viewerScripts, loadViewer, parseRules, figureRules, figureCss};
