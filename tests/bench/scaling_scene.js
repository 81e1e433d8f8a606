#!/usr/bin/env node
// scaling_scene.js N OUTDIR [SEED]: a synthetic scene of about N small random triangles,
// for the time-per-ray-against-primitives chart of `make bench`.
// Lesson 19: the expected time per ray grows sublinearly with the number of primitives.
//
// OUTDIR/cluster.obj holds CLUSTER random triangles (edges about 0.25) inside a unit
// cube; OUTDIR/scene-N.json places N / CLUSTER copies of it (mesh objects with a random
// translation and rotation) inside a cube of side 20, with the camera outside looking
// at it. Every copy is its own object, so `bounds` has N / CLUSTER volumes to sort;
// list, bvh and Embree see N triangles. The same SEED gives the same scene.
'use strict';
const fs = require('fs');
const path = require('path');

const CLUSTER = 100;
const [nArg, outDir, seedArg = '1'] = process.argv.slice(2);
if (!nArg || !outDir) {
  console.error('usage: scaling_scene.js N OUTDIR [SEED]');
  process.exit(2);
}
const N = Number(nArg);
let state = (Number(seedArg) * 2654435761) >>> 0 || 1;
function rand() {
  // xorshift32: small and the same everywhere
  state ^= state << 13; state >>>= 0;
  state ^= state >>> 17;
  state ^= state << 5; state >>>= 0;
  return state / 4294967296;
}
const r6 = (x) => Number(x.toFixed(6));

fs.mkdirSync(outDir, { recursive: true });
const obj = path.join(outDir, 'cluster.obj');
if (!fs.existsSync(obj)) {
  const lines = ['# scaling_scene.js: ' + CLUSTER + ' random triangles in the unit cube'];
  for (let t = 0; t < CLUSTER; t++) {
    const c = [rand(), rand(), rand()];
    for (let k = 0; k < 3; k++)
      lines.push('v ' + c.map((x) => r6(x + (rand() - 0.5) * 0.25)).join(' '));
  }
  for (let t = 0; t < CLUSTER; t++) lines.push(`f ${3 * t + 1} ${3 * t + 2} ${3 * t + 3}`);
  fs.writeFileSync(obj, lines.join('\n') + '\n');
}
const copies = Math.max(1, Math.round(N / CLUSTER));
const objects = [];
for (let k = 0; k < copies; k++) {
  objects.push({
    type: 'mesh', file: path.resolve(obj), material: 'grey',
    transform: {
      translate: [r6(rand() * 19 - 10), r6(rand() * 19 - 10), r6(rand() * 19 - 10)],
      rotate: [r6(rand() * 360), r6(rand() * 360), r6(rand() * 360)],
    },
  });
}
const scene = {
  camera: { eye: [0, 0, 40], towards: [0, 0, -1], up: [0, 1, 0], half_angle: 20 },
  image: { width: 256, height: 192 },
  background: [0.02, 0.03, 0.06],
  ambient: [0.1, 0.1, 0.1],
  lights: [{ type: 'directional', direction: [-0.4, -1, -0.3], color: [0.9, 0.9, 0.9] }],
  materials: { grey: { diffuse: [0.6, 0.6, 0.6], specular: [0, 0, 0], shininess: 1 } },
  objects,
};
const out = path.join(outDir, `scene-${N}.json`);
fs.writeFileSync(out, JSON.stringify(scene) + '\n');
console.log(out);
