#!/usr/bin/env node
// compare_hits.js A.hits B.hits [REL_TOL]: how often two `--dump-hits` files agree.
// Lesson 19: raystep's exact double-precision hits beside Embree's float ones.
// Records are little-endian float32 t (+inf on a miss) and int32 primitive (-1).
// A ray agrees when both miss, or both hit with |tA − tB| ≤ REL_TOL·max(tA, tB)
// (default 1e-4). Hits on different primitives at nearly the same t (a shared edge
// or vertex, where float and double may pick either neighbour) are counted apart.
// Prints one JSON line; exits 1 when fewer than 99% of the rays agree.
'use strict';
const fs = require('fs');

const [fa, fb, tolArg = '1e-4'] = process.argv.slice(2);
if (!fa || !fb) {
  console.error('usage: compare_hits.js A.hits B.hits [REL_TOL]');
  process.exit(2);
}
const tol = Number(tolArg);
const a = fs.readFileSync(fa), b = fs.readFileSync(fb);
if (a.length !== b.length || a.length % 8 !== 0) {
  console.error(`compare_hits.js: ${fa} and ${fb} differ in size (${a.length}, ${b.length} bytes)`);
  process.exit(2);
}
const n = a.length / 8;
let agree = 0, bothMiss = 0, samePrim = 0, neighbour = 0, missOne = 0, farT = 0, maxRel = 0;
for (let k = 0; k < n; k++) {
  const ta = a.readFloatLE(8 * k), pa = a.readInt32LE(8 * k + 4);
  const tb = b.readFloatLE(8 * k), pb = b.readInt32LE(8 * k + 4);
  if (pa < 0 && pb < 0) { agree++; bothMiss++; continue; }
  if (pa < 0 || pb < 0) { missOne++; continue; }
  const rel = Math.abs(ta - tb) / Math.max(Math.abs(ta), Math.abs(tb));
  if (rel > tol) { farT++; continue; }
  maxRel = Math.max(maxRel, rel);
  agree++;
  if (pa === pb) samePrim++; else neighbour++;
}
const out = {
  rays: n, agree, agree_rate: Number((agree / n).toFixed(6)), both_miss: bothMiss,
  same_prim: samePrim, other_prim_same_t: neighbour, hit_vs_miss: missOne, t_differs: farT,
  max_rel_t: Number(maxRel.toExponential(3)), tolerance: tol,
};
console.log(JSON.stringify(out));
process.exit(agree >= 0.99 * n ? 0 : 1);
