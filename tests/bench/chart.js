#!/usr/bin/env node
// chart.js RESULTS.tsv OUT.svg OUT.md: the scaling chart of `make bench`, with no dependencies.
// Lesson 19: time per ray against the number of primitives, log-log; a line of slope 1
// is linear growth, a flatter one sublinear.
//
// RESULTS.tsv: one line per measurement, "accel<TAB>primitives<TAB>ns_per_ray".
// OUT.md gets a table (one row per size, one column per accelerator) and each line's
// log-log slope between its first and last points; OUT.svg the chart, one line per
// accelerator, with a dotted slope-1 guide.
'use strict';
const fs = require('fs');

const [tsv, svgOut, mdOut] = process.argv.slice(2);
if (!tsv || !svgOut || !mdOut) {
  console.error('usage: chart.js RESULTS.tsv OUT.svg OUT.md');
  process.exit(2);
}
const series = new Map();   // accel -> [[n, ns]]
for (const line of fs.readFileSync(tsv, 'utf8').split('\n')) {
  const f = line.trim().split('\t');
  if (f.length < 3 || !Number.isFinite(Number(f[1])) || !Number.isFinite(Number(f[2]))) continue;
  if (!series.has(f[0])) series.set(f[0], []);
  series.get(f[0]).push([Number(f[1]), Number(f[2])]);
}
for (const pts of series.values()) pts.sort((p, q) => p[0] - q[0]);
const slope = (pts) => {
  if (pts.length < 2) return NaN;
  const [n0, t0] = pts[0], [n1, t1] = pts[pts.length - 1];
  return Math.log(t1 / t0) / Math.log(n1 / n0);
};

// Markdown
const names = [...series.keys()];
const sizes = [...new Set([].concat(...[...series.values()].map((p) => p.map((q) => q[0]))))].sort((a, b) => a - b);
const fmt = (ns) => (ns >= 1e6 ? (ns / 1e6).toFixed(2) + ' ms' : ns >= 1e3 ? (ns / 1e3).toFixed(2) + ' µs' : ns.toFixed(0) + ' ns');
let md = '| primitives | ' + names.join(' | ') + ' |\n|---:|' + names.map(() => '---:').join('|') + '|\n';
for (const n of sizes) {
  md += `| ${n.toLocaleString('en-US')} | ` +
    names.map((a) => { const p = series.get(a).find((q) => q[0] === n); return p ? fmt(p[1]) : '–'; }).join(' | ') + ' |\n';
}
md += '| log-log slope | ' + names.map((a) => slope(series.get(a)).toFixed(2)).join(' | ') + ' |\n';
md += '\nTime per ray (1 thread, closest hit of camera rays). A slope below 1 is sublinear growth.\n';
fs.writeFileSync(mdOut, md);

// SVG
// A power of ten of nanoseconds as an axis label: "100 ns", "10 µs", "1 ms".
const tick = (ns) => (ns >= 1e6 ? `${Math.round(ns / 1e6)} ms` : ns >= 1e3 ? `${Math.round(ns / 1e3)} µs` : `${Math.round(ns)} ns`);
const W = 720, H = 420, L = 90, R = 170, T = 30, B = 50;
const all = [].concat(...series.values());
const lx = (v) => Math.log10(v);
const xmin = Math.floor(lx(Math.min(...all.map((p) => p[0])))), xmax = Math.ceil(lx(Math.max(...all.map((p) => p[0]))));
const ymin = Math.floor(lx(Math.min(...all.map((p) => p[1])))), ymax = Math.ceil(lx(Math.max(...all.map((p) => p[1]))));
const X = (n) => L + ((lx(n) - xmin) / Math.max(1, xmax - xmin)) * (W - L - R);
const Y = (t) => H - B - ((lx(t) - ymin) / Math.max(1, ymax - ymin)) * (H - T - B);
const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;');
const colours = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#000000'];   // Okabe–Ito
// and a dash pattern each, so that lines stay apart in print and for every eye
const dashes = ['', '6 3', '', '2 2', '8 3 2 3', '4 2', '1 3'];
const sup = (e) => '10' + String(e).split('').map((c) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(c)]).join('');
let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="12">\n`;
svg += `<rect width="${W}" height="${H}" fill="white"/>\n`;
for (let e = xmin; e <= xmax; e++) {
  svg += `<line x1="${X(10 ** e)}" y1="${T}" x2="${X(10 ** e)}" y2="${H - B}" stroke="#ddd"/>`;
  svg += `<text x="${X(10 ** e)}" y="${H - B + 18}" text-anchor="middle">${sup(e)}</text>\n`;
}
for (let e = ymin; e <= ymax; e++) {
  svg += `<line x1="${L}" y1="${Y(10 ** e)}" x2="${W - R}" y2="${Y(10 ** e)}" stroke="#ddd"/>`;
  svg += `<text x="${L - 6}" y="${Y(10 ** e) + 4}" text-anchor="end">${esc(tick(10 ** e))}</text>\n`;
}
svg += `<text x="${(L + W - R) / 2}" y="${H - 12}" text-anchor="middle">primitives (log)</text>\n`;
svg += `<text transform="translate(18 ${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">time per ray (log)</text>\n`;
svg += `<text x="${L}" y="18">raystep: time per ray against primitives, 1 thread</text>\n`;
// slope-1 guide through the first point of the steepest-looking series (list if present)
const ref = series.get('list') || [...series.values()][0];
if (ref && ref.length) {
  const [n0, t0] = ref[0], n1 = 10 ** xmax;
  svg += `<line x1="${X(n0)}" y1="${Y(t0)}" x2="${X(n1)}" y2="${Y(t0 * (n1 / n0))}" stroke="#999" stroke-dasharray="3 3"/>`;
  // the label along the guide, at a third of the way, on its upper side
  const nl = n0 * Math.pow(n1 / n0, 0.33), tl = t0 * (nl / n0);
  const angle = (Math.atan2(Y(t0 * (n1 / n0)) - Y(t0), X(n1) - X(n0)) * 180) / Math.PI;
  svg += `<text transform="translate(${X(nl).toFixed(1)} ${(Y(tl) - 8).toFixed(1)}) rotate(${angle.toFixed(1)})" fill="#777">slope 1 (linear)</text>\n`;
}
names.forEach((a, i) => {
  const pts = series.get(a), c = colours[i % colours.length];
  const dash = dashes[i % dashes.length] ? ` stroke-dasharray="${dashes[i % dashes.length]}"` : '';
  svg += `<polyline fill="none" stroke="${c}" stroke-width="2"${dash} points="${pts.map((p) => `${X(p[0]).toFixed(1)},${Y(p[1]).toFixed(1)}`).join(' ')}"/>\n`;
  for (const p of pts) svg += `<circle cx="${X(p[0]).toFixed(1)}" cy="${Y(p[1]).toFixed(1)}" r="3" fill="${c}"/>`;
  const ly = T + 16 + 18 * i;
  svg += `\n<line x1="${W - R + 6}" y1="${ly - 4}" x2="${W - R + 24}" y2="${ly - 4}" stroke="${c}" stroke-width="2"${dash}/>`;
  svg += `<text x="${W - R + 28}" y="${ly}" fill="${c}">${esc(a)} (slope ${slope(pts).toFixed(2)})</text>\n`;
});
svg += '</svg>\n';
fs.writeFileSync(svgOut, svg);
