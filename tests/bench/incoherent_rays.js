#!/usr/bin/env node
// incoherent_rays.js MESH.obj N SEED OUT.rays: N incoherent rays around a mesh, for `make bench`
// (issue 17), in the format of `raystep bench --rays` (little-endian float32 ox oy oz dx dy dz).
// Lesson 19: camera rays are coherent (neighbours visit the same nodes); these are not.
//
// Each ray starts at a point uniform on the sphere around the mesh's bounding box (centre the
// box's centre, radius its half-diagonal) and is aimed at a point uniform in the box, its
// direction normalised. Deterministic across machines: the generator is xoshiro128** on 32-bit
// integers, the sphere point is Marsaglia's (1972) disc method, and everything else is + − × ÷
// and sqrt in double (IEEE, correctly rounded: no sin, cos or log, whose libraries differ),
// rounded once to float32 at the end. raystep and Embree then read the very same floats.
'use strict';
const fs = require('fs');

const [mesh, nArg, seedArg, out] = process.argv.slice(2);
if (!mesh || !nArg || !seedArg || !out) {
  console.error('usage: incoherent_rays.js MESH.obj N SEED OUT.rays');
  process.exit(2);
}
const n = Number(nArg), seed = Number(seedArg);
if (!Number.isInteger(n) || n < 1 || !Number.isInteger(seed) || seed < 0) {
  console.error('incoherent_rays.js: N must be a positive integer, SEED a non-negative one');
  process.exit(2);
}

const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (const line of fs.readFileSync(mesh, 'utf8').split('\n')) {
  if (!line.startsWith('v ')) continue;
  const v = line.trim().split(/\s+/).slice(1, 4).map(Number);
  for (let a = 0; a < 3; a++) {
    lo[a] = Math.min(lo[a], v[a]);
    hi[a] = Math.max(hi[a], v[a]);
  }
}
if (!(lo[0] <= hi[0])) {
  console.error(`incoherent_rays.js: ${mesh}: no vertices`);
  process.exit(2);
}

// xoshiro128** (Blackman and Vigna), its state seeded by splitmix32 from SEED.
let sm = seed >>> 0;
function splitmix32() {
  sm = (sm + 0x9e3779b9) >>> 0;
  let z = sm;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
  return (z ^ (z >>> 16)) >>> 0;
}
const s = new Uint32Array([splitmix32(), splitmix32(), splitmix32(), splitmix32()]);
const rotl = (x, k) => ((x << k) | (x >>> (32 - k))) >>> 0;
function next32() {
  const r = Math.imul(rotl(Math.imul(s[1], 5) >>> 0, 7), 9) >>> 0;
  const t = (s[1] << 9) >>> 0;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 11);
  return r;
}
// Uniform in [0, 1) with 53 random bits: exact in double.
const uniform = () => ((next32() >>> 5) * 67108864 + (next32() >>> 6)) / 9007199254740992;

const c = [0, 1, 2].map((a) => (lo[a] + hi[a]) / 2);
const ext = [0, 1, 2].map((a) => hi[a] - lo[a]);
const radius = Math.sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]) / 2;
const rays = new Float32Array(6 * n);
for (let k = 0; k < n; k++) {
  // Marsaglia: (x1, x2) uniform in the unit disc, then a point uniform on the unit sphere.
  let x1, x2, q;
  do {
    x1 = 2 * uniform() - 1;
    x2 = 2 * uniform() - 1;
    q = x1 * x1 + x2 * x2;
  } while (q >= 1 || q === 0);
  const root = 2 * Math.sqrt(1 - q);
  const u = [x1 * root, x2 * root, 1 - 2 * q];
  const o = [0, 1, 2].map((a) => c[a] + radius * u[a]);
  const target = [0, 1, 2].map((a) => lo[a] + ext[a] * uniform());
  const d = [0, 1, 2].map((a) => target[a] - o[a]);
  const len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (let a = 0; a < 3; a++) {
    rays[6 * k + a] = o[a];
    rays[6 * k + 3 + a] = len > 0 ? d[a] / len : (a === 2 ? 1 : 0);
  }
}
const buf = Buffer.alloc(24 * n);
for (let i = 0; i < 6 * n; i++) buf.writeFloatLE(rays[i], 4 * i);
fs.writeFileSync(out, buf);
