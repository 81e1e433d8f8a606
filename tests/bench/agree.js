#!/usr/bin/env node
// agree.js: raystep's hits against Embree's on the same rays, brute force deciding (issue 17).
// Lesson 19: raystep's accelerators are exact (brute force's hit, in double); Embree works in
// float, so where the two differ the lecture's brute force says who is right.
//
//   agree.js split RAYS R.hits E.hits OUT.rays OUT.index
//       writes the rays on which raystep and Embree differ (another primitive, or a hit
//       against a miss) to OUT.rays, and their indices (int32) to OUT.index
//   agree.js judge R.hits E.hits OUT.index LIST.hits
//       LIST.hits: `raystep bench --accel list --dump-hits` on OUT.rays; prints one JSON line
//
// Records are those of `--dump-hits`: little-endian float32 t (+inf on a miss), int32 primitive
// (−1). raystep is right on a ray when its record equals brute force's bit for bit (the same
// primitive and the same t rounded to float); Embree when it names brute force's primitive (or
// misses with it). Exits 1 when raystep differs from brute force on any ray.
'use strict';
const fs = require('fs');

function usage() {
  console.error('usage: agree.js split RAYS R.hits E.hits OUT.rays OUT.index\n' +
                '       agree.js judge R.hits E.hits OUT.index LIST.hits');
  process.exit(2);
}
const read = (f) => fs.readFileSync(f);
const prim = (b, k) => b.readInt32LE(8 * k + 4);
const tbits = (b, k) => b.readUInt32LE(8 * k);

const [mode, ...args] = process.argv.slice(2);
if (mode === 'split' && args.length === 5) {
  const [raysPath, rPath, ePath, outRays, outIndex] = args;
  const rays = read(raysPath), r = read(rPath), e = read(ePath);
  const n = r.length / 8;
  if (e.length !== r.length || rays.length !== 24 * n) {
    console.error('agree.js: the rays and the two hit files do not have the same number of rays');
    process.exit(2);
  }
  const picked = [];
  for (let k = 0; k < n; k++) if (prim(r, k) !== prim(e, k)) picked.push(k);
  const sub = Buffer.alloc(24 * picked.length), idx = Buffer.alloc(4 * picked.length);
  picked.forEach((k, i) => {
    rays.copy(sub, 24 * i, 24 * k, 24 * k + 24);
    idx.writeInt32LE(k, 4 * i);
  });
  fs.writeFileSync(outRays, sub);
  fs.writeFileSync(outIndex, idx);
  console.log(picked.length);
} else if (mode === 'judge' && args.length === 4) {
  const [rPath, ePath, indexPath, listPath] = args;
  const r = read(rPath), e = read(ePath), idx = read(indexPath), list = read(listPath);
  const n = r.length / 8, m = idx.length / 4;
  if (list.length !== 8 * m) {
    console.error('agree.js: the brute-force hits do not match the index');
    process.exit(2);
  }
  let raystepRight = 0, embreeRight = 0, neither = 0, samePrim = 0;
  for (let k = 0; k < n; k++) if (prim(r, k) === prim(e, k)) samePrim++;
  for (let i = 0; i < m; i++) {
    const k = idx.readInt32LE(4 * i);
    const rOk = prim(r, k) === prim(list, i) && tbits(r, k) === tbits(list, i);
    const eOk = prim(e, k) === prim(list, i);
    raystepRight += rOk ? 1 : 0;
    embreeRight += eOk ? 1 : 0;
    neither += !rOk && !eOk ? 1 : 0;
  }
  console.log(JSON.stringify({rays: n, same_prim: samePrim, differ: m, brute_force_sides_with_raystep: raystepRight,
                              brute_force_sides_with_embree: embreeRight, neither}));
  process.exit(raystepRight === m ? 0 : 1);
} else {
  usage();
}
