/* Accessibility (issue 13, item 4): axe-core finds no serious or critical violation on
 * the viewer (a lesson trace open, several of its steps) nor on a standalone page of
 * `raystep trace --html`, in both themes and both languages; every control is reached
 * with Tab and shows a focus ring of at least 3:1 against what surrounds it; Enter
 * works the buttons; the diagram is named after its step, in the page's language, and
 * described by the step's sentence. */
'use strict';
const test = require('node:test');
const {before, after} = test;
const assert = require('node:assert/strict');
const path = require('path');
const {execFileSync} = require('child_process');
const {pathToFileURL} = require('url');
const {AxeBuilder} = require('@axe-core/playwright');
const H = require('./helpers.js');

let browser;
let site;
let lesson;

const LESSON = '03-sphere-algebraic.centre.json';
const COMBOS = [['light', 'pt'], ['dark', 'pt'], ['light', 'en'], ['dark', 'en']];

before(async () => {
  browser = await H.launch();
  const all = H.allTraces();
  lesson = all.find((t) => t.file === LESSON) || all[0];
  const other = all.filter((t) => t !== lesson && Array.isArray(t.trace.steps) && t.trace.steps.some((s) => Array.isArray(s.notes) && s.notes.length))[0];
  site = H.site([lesson].concat(other ? [other] : []).map((t) => ({file: t.file, trace: t.trace})), 'a11y');
});
after(async () => { if (browser) await browser.close(); });

async function open(url, viewport) {
  const {page, errors, context} = await H.newPage(browser, {viewport: viewport || {width: 1280, height: 800}});
  await page.goto(url);
  return {page, errors, context};
}
async function setLook(page, theme, lang) {
  await page.evaluate(([t, l]) => { window.RS.app.player.setTheme(t); window.RS.app.player.setLang(l); }, [theme, lang]);
}

/* axe's serious and critical findings, one line each, for the assertion's message. */
async function seriousViolations(page) {
  /* preload false: axe would fetch the page's style sheets again, which file:// forbids
   * (console errors; only css-orientation-lock reads them, and nothing here locks the
   * orientation). */
  const r = await new AxeBuilder({page}).options({preload: false}).analyze();
  const bad = r.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  return bad.map((v) => `${v.impact} ${v.id}: ${v.nodes.slice(0, 5).map((n) => n.target.join(' ') + ' (' + String(n.failureSummary || '').replace(/\s+/g, ' ').slice(0, 160) + ')').join('; ')}`);
}

/* Steps worth a look (axe takes seconds a page): one with a hit, one with a pitfall
 * note, the last (the pixel's colour), else the first. */
async function stepsToCheck(page) {
  return page.evaluate(() => {
    const ix = window.RS.app.player.ix, out = new Set();
    const hit = ix.steps.findIndex((s) => s && s.hit === true);
    const note = ix.steps.findIndex((s) => s && Array.isArray(s.notes) && s.notes.length);
    if (hit >= 0) out.add(hit);
    if (note >= 0) out.add(note);
    out.add(out.size ? ix.n - 1 : 0);
    return [...out];
  });
}

test('axe: no serious or critical violation on the viewer with a lesson open, both themes, both languages', async () => {
  const {page, errors, context} = await open(site.url + '#step=0');
  const lessons = await page.evaluate(() => window.RS.app.player.lessons.length);
  for (let l = 0; l < lessons; l++) {
    await page.selectOption('.rs-lesson-field select', String(l));
    for (const i of await stepsToCheck(page)) {
      await page.evaluate((k) => window.RS.app.player.go(k), i);
      for (const [theme, lang] of COMBOS) {
        await setLook(page, theme, lang);
        const bad = await seriousViolations(page);
        assert.deepEqual(bad, [], `lesson ${l}, step ${i}, ${theme}, ${lang}:\n${bad.join('\n')}`);
      }
    }
  }
  /* The phone's layout too (its own rules: hidden label, wrapped header). */
  const phone = await open(site.url + '#step=0', {width: 390, height: 844});
  for (const [theme, lang] of [COMBOS[0], COMBOS[3]]) {
    await setLook(phone.page, theme, lang);
    const bad = await seriousViolations(phone.page);
    assert.deepEqual(bad, [], `390×844, ${theme}, ${lang}:\n${bad.join('\n')}`);
  }
  assert.deepEqual(phone.errors, []);
  await phone.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test('axe: no serious or critical violation on a raystep trace --html page, both themes, both languages', async () => {
  const bin = H.raystepBin();
  assert.ok(bin, 'needs build/raystep (make test builds it)');
  const dir = H.tmpDir('a11y-html');
  const out = path.join(dir, 'sphere.html');
  execFileSync(bin, ['trace', path.join(H.ROOT, 'lessons', '03-sphere-algebraic', 'scene.json'), '--pixel', '160,120', '--html', out], {stdio: 'pipe'});
  const {page, errors, context} = await open(pathToFileURL(out).href);
  assert.ok(await page.evaluate(() => window.RS.app.player.ix.n) > 1, 'the page replays its trace');
  for (const i of await stepsToCheck(page)) {
    await page.evaluate((k) => window.RS.app.player.go(k), i);
    for (const [theme, lang] of COMBOS) {
      await setLook(page, theme, lang);
      const bad = await seriousViolations(page);
      assert.deepEqual(bad, [], `--html page, step ${i}, ${theme}, ${lang}:\n${bad.join('\n')}`);
    }
  }
  assert.deepEqual(errors, []);
  await context.close();
});

/* WCAG's contrast ratio of two CSS colours (rgb()/rgba(), alpha over the second). */
function contrastFn() {
  return function contrast(fg, bg) {
    const parse = (c) => (c.match(/[\d.]+/g) || []).map(Number);
    const [r1, g1, b1, a1 = 1] = parse(fg), [r2, g2, b2] = parse(bg);
    const mix = [r1 * a1 + r2 * (1 - a1), g1 * a1 + g2 * (1 - a1), b1 * a1 + b2 * (1 - a1)];
    const lum = (rgb) => {
      const c = rgb.map((v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4); });
      return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    };
    const L1 = lum(mix), L2 = lum([r2, g2, b2]);
    return (Math.max(L1, L2) + 0.05) / (Math.min(L1, L2) + 0.05);
  };
}

for (const theme of ['light', 'dark']) {
  test(`keyboard (${theme}): Tab reaches every control, each with a visible focus ring of 3:1, Enter works them`, async () => {
    const {page, errors, context} = await open(site.url + '#step=0');
    await setLook(page, theme, 'pt');
    await page.evaluate((k) => window.RS.app.player.go(k), 3);
    /* Every control a pointer can use, as the page shows it. */
    const controls = await page.evaluate(() => {
      const root = window.RS.app.player.root;
      return [...root.querySelectorAll('button, select, input, summary, [tabindex="0"], [role="button"]')]
        .filter((e) => !e.disabled && e.getClientRects().length && getComputedStyle(e).visibility !== 'hidden')
        .map((e) => { e.setAttribute('data-a11y', ''); return e.outerHTML.slice(0, 80); }).length;
    });
    assert.ok(controls >= 15, `${controls} controls`);
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    const seen = new Set(), rings = [];
    for (let k = 0; k < 120; k++) {
      await page.keyboard.press('Tab');
      const f = await page.evaluate((contrastSrc) => {
        const contrast = eval('(' + contrastSrc + ')')();
        const e = document.activeElement;
        if (!e || e === document.body) return null;
        if (!e.hasAttribute('data-a11y-id')) e.setAttribute('data-a11y-id', String(document.querySelectorAll('[data-a11y-id]').length));
        const cs = getComputedStyle(e);
        /* What the ring is seen against: the first opaque background outside it. */
        let bg = 'rgb(255, 255, 255)';
        for (let a = e.parentElement; a; a = a.parentElement) {
          const b = getComputedStyle(a).backgroundColor;
          if (b && b !== 'transparent' && !/rgba\(.*, 0\)$/.test(b)) { bg = b; break; }
        }
        const outline = cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 1;
        const shadow = cs.boxShadow && cs.boxShadow !== 'none';
        return {id: e.getAttribute('data-a11y-id'), control: e.hasAttribute('data-a11y'), what: e.tagName + '.' + (e.getAttribute('class') || '') + ' ' + (e.getAttribute('aria-label') || e.textContent || '').slice(0, 30),
          outline, shadow, ratio: outline ? contrast(cs.outlineColor, bg) : null};
      }, contrastFn.toString());
      if (!f) continue;
      if (seen.has(f.id)) break;   /* round the page once */
      seen.add(f.id);
      rings.push(f);
    }
    for (const r of rings) {
      assert.ok(r.outline || r.shadow, `${r.what}: no focus ring`);
      if (r.outline) assert.ok(r.ratio >= 3, `${r.what}: focus ring contrast ${r.ratio.toFixed(2)} < 3`);
    }
    const reached = rings.filter((r) => r.control).length;
    assert.equal(reached, controls, `Tab reached ${reached} of the ${controls} controls: ${rings.map((r) => r.what).join(' | ')}`);
    /* Enter on a focused button does what a click does: the next step, the theme. */
    await page.focus('.rs-transport .rs-next');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => window.RS.app.player.index), 4, 'Enter on ▶| went to the next step');
    await page.focus('.rs-theme-btn');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => window.RS.app.player.theme), theme === 'dark' ? 'light' : 'dark', 'Enter on the theme button');
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('the diagram is named after its step and described by its sentence, each step, in the page\'s language', async () => {
  const {page, errors, context} = await open(site.url + '#step=0');
  const read = () => page.evaluate(() => {
    const p = window.RS.app.player, svg = p.el.svg, I = window.RS.i18n;
    const desc = document.getElementById(svg.getAttribute('aria-describedby'));
    return {role: svg.getAttribute('role'), label: svg.getAttribute('aria-label'), desc: desc && desc.textContent,
      descIsPanels: !!desc && desc === p.el.panel.querySelector('.rs-explain'),
      title: I.kindTitle(p.step(), p.lang), explain: I.kindExplain(p.step(), p.lang), n: p.ix.n, lang: document.querySelector('.rs-app').getAttribute('lang')};
  });
  const labels = new Set(), descs = new Set();
  for (const lang of ['pt', 'en']) {
    await page.evaluate((l) => window.RS.app.player.setLang(l), lang);
    for (let i = 0; i < 6; i++) {
      await page.evaluate((k) => window.RS.app.player.go(k), i);
      const d = await read();
      assert.equal(d.lang, lang);
      assert.ok(d.role === 'img' || d.role === 'group', `role ${d.role}`);
      assert.ok(d.label && d.label.includes(d.title), `"${d.label}" names the step's title "${d.title}"`);
      assert.ok(d.label.includes((lang === 'pt' ? 'passo ' : 'step ') + (i + 1) + ' ' + (lang === 'pt' ? 'de' : 'of') + ' ' + d.n), `"${d.label}" counts the step`);
      /* The panel's sentence (explain.*, drawn with subscripts: compared without them). */
      assert.ok(d.descIsPanels, 'described by the panel\'s sentence');
      const letters = (x) => String(x).replace(/[^\p{L}]/gu, '');
      assert.equal(letters(d.desc), letters(d.explain), 'the sentence is the step kind\'s, in the page\'s language');
      labels.add(d.label);
      descs.add(d.desc);
    }
  }
  assert.equal(labels.size, 12, 'a name per step and language');
  assert.ok(descs.size >= 4, 'the sentences differ between kinds and languages');
  assert.deepEqual(errors, []);
  await context.close();
});
