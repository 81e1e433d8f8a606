#!/usr/bin/env node
// make_mesh.js: writes torus.obj, lesson 13's own triangle mesh (no dependencies).
// Lesson 13: a triangle mesh, one primitive per face, smooth-shaded from vertex normals.
//
// A torus about the y axis, centred at the origin: ring radius R, tube radius r.
// Vertex (i, j), i around the ring (angle θ), j around the tube (angle φ):
//
//     P = ((R + r cos φ) cos θ,  r sin φ,  −(R + r cos φ) sin θ)
//     N = (cos φ cos θ,          sin φ,    −cos φ sin θ)          (unit, pointing out)
//
// Each grid cell (i, j)–(i+1, j+1) is split into two triangles wound counter-clockwise
// seen from outside, so (T2 − T1) × (T3 − T1) points the same way as N. Vertex k has
// normal k, so faces are written "f a//a b//b c//c". Numbers are JavaScript's shortest
// round-trip form; the output depends on nothing but this file.
//
//   node lessons/13-triangle-mesh/make_mesh.js            writes torus.obj beside this script
//   node lessons/13-triangle-mesh/make_mesh.js --check    exits 1 when torus.obj is out of date
//   ... --segments 12x6 --out FILE                          a coarser torus elsewhere (lesson 14's rings)
'use strict';
const fs = require('fs');
const path = require('path');

const R = 1, r = 0.4;      // ring and tube radii
const argValue = (name) => { const k = process.argv.indexOf(name); return k > 0 ? process.argv[k + 1] : null; };
// Segments around the ring and around the tube: 2·NU·NV triangles.
const [NU, NV] = (argValue('--segments') || '48x24').split('x').map(Number);
if (!(NU >= 3 && NV >= 3)) throw new Error('--segments wants NUxNV, each at least 3');

// sin and cos with the quarter turns exact (cos(π/2) would print as 6.123233995736766e-17).
function sincos(k, n) {
  const q = (4 * k) / n;
  if (Number.isInteger(q)) return [[0, 1, 0, -1][q % 4], [1, 0, -1, 0][q % 4]];
  const a = (2 * Math.PI * k) / n;
  return [Math.sin(a), Math.cos(a)];
}

const num = (x) => String(x === 0 ? 0 : x);   // no "-0"
const index = (i, j) => ((i % NU) * NV) + (j % NV);   // 0-based vertex of grid point (i, j)

function build() {
  const vertices = [], normals = [], faces = [];
  for (let i = 0; i < NU; i++) {
    const [st, ct] = sincos(i, NU);
    for (let j = 0; j < NV; j++) {
      const [sp, cp] = sincos(j, NV);
      const w = R + (r * cp);
      vertices.push([w * ct, r * sp, -w * st]);
      normals.push([cp * ct, sp, -cp * st]);
    }
  }
  for (let i = 0; i < NU; i++) {
    for (let j = 0; j < NV; j++) {
      const a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      faces.push([a, b, c], [a, c, d]);
    }
  }
  return { vertices, normals, faces };
}

// Self-checks: every face faces outwards, and the surface is closed (each edge is used
// once in each direction), which is what lesson 13's rays from inside rely on.
function check({ vertices, normals, faces }) {
  const sub = (p, q) => [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
  const cross = (p, q) => [(p[1] * q[2]) - (p[2] * q[1]), (p[2] * q[0]) - (p[0] * q[2]), (p[0] * q[1]) - (p[1] * q[0])];
  const edges = new Map();
  for (const [a, b, c] of faces) {
    const n = cross(sub(vertices[b], vertices[a]), sub(vertices[c], vertices[a]));
    const m = normals[a].map((x, k) => x + normals[b][k] + normals[c][k]);
    if ((n[0] * m[0]) + (n[1] * m[1]) + (n[2] * m[2]) <= 0) throw new Error(`face ${a} ${b} ${c} faces inwards`);
    for (const [p, q] of [[a, b], [b, c], [c, a]]) edges.set(`${p},${q}`, (edges.get(`${p},${q}`) || 0) + 1);
  }
  for (const [key, count] of edges) {
    const [p, q] = key.split(',');
    if (count !== 1 || edges.get(`${q},${p}`) !== 1) throw new Error(`edge ${key} is not shared by exactly two faces`);
  }
}

function format({ vertices, normals, faces }) {
  const lines = [
    `# ${path.basename(out)}: a triangle mesh written by lessons/13-triangle-mesh/make_mesh.js (do not edit; rerun it).`,
    `# Torus about the y axis: R = ${R}, r = ${r}, ${NU} x ${NV} segments;`,
    `# ${vertices.length} vertices, ${normals.length} unit vertex normals, ${faces.length} triangles.`,
    'o torus',
  ];
  for (const v of vertices) lines.push(`v ${v.map(num).join(' ')}`);
  for (const n of normals) lines.push(`vn ${n.map(num).join(' ')}`);
  for (const f of faces) lines.push(`f ${f.map((k) => `${k + 1}//${k + 1}`).join(' ')}`);
  return lines.join('\n') + '\n';
}

const out = argValue('--out') ? path.resolve(argValue('--out')) : path.join(__dirname, 'torus.obj');
const mesh = build();
check(mesh);
const text = format(mesh);
if (process.argv.includes('--check')) {
  const old = fs.existsSync(out) ? fs.readFileSync(out, 'utf8') : '';
  if (old !== text) {
    console.error(`${out} is out of date: run node lessons/13-triangle-mesh/make_mesh.js`);
    process.exit(1);
  }
} else {
  fs.writeFileSync(out, text);
  console.log(`wrote ${out}: ${mesh.vertices.length} vertices, ${mesh.faces.length} triangles`);
}
