#!/usr/bin/env node
// fan_scene.js N OUT_PREFIX [flat|tilted]: N triangles sharing one vertex (issue 19), the
// fan an OBJ face of N + 2 vertices becomes: OUT_PREFIX.obj, and OUT_PREFIX.json, a
// scene that frames it (8x8 pixels: `raystep bench` then measures the build). The rim is
// the unit circle in z = 0 (flat) or in z = 0.3x + 0.2y (tilted); the shared vertex is
// the rim's first. Prints the scene's path.
'use strict';
const fs = require('fs');
const path = require('path');

const [n, prefix, kind = 'flat'] = process.argv.slice(2);
const N = Number(n);
if (!(N >= 1) || !prefix || !['flat', 'tilted'].includes(kind)) {
  console.error('usage: fan_scene.js N OUT_PREFIX [flat|tilted]');
  process.exit(2);
}
const lines = [];
for (let i = 0; i < N + 2; i++) {
  const a = (2 * Math.PI * i) / (N + 2), x = Math.cos(a), y = Math.sin(a);
  lines.push(`v ${x} ${y} ${kind === 'flat' ? 0 : 0.3 * x + 0.2 * y}`);
}
for (let i = 0; i < N; i++) lines.push(`f 1 ${i + 2} ${i + 3}`);
fs.writeFileSync(`${prefix}.obj`, lines.join('\n') + '\n');
const scene = {
  camera: { eye: [0, 0, 4], towards: [0, 0, -1], up: [0, 1, 0], half_angle: 22 },
  image: { width: 8, height: 8 },
  objects: [{ type: 'mesh', file: path.resolve(`${prefix}.obj`) }],
};
fs.writeFileSync(`${prefix}.json`, JSON.stringify(scene, null, 1) + '\n');
console.log(`${prefix}.json`);
