#!/usr/bin/env node
// mesh_scene.js MESH.obj OUT.json [WxH]: a scene that frames one OBJ mesh, for `make bench`.
// Lesson 19: the benchmark meshes are read in place (the scene names the file, never a copy).
// The camera looks down −z at the centre of the mesh's box, from far enough that the
// box fills about 90% of the wider side at a horizontal half-angle of 22 degrees.
'use strict';
const fs = require('fs');
const path = require('path');

const [mesh, out, size = '1024x768'] = process.argv.slice(2);
if (!mesh || !out) {
  console.error('usage: mesh_scene.js MESH.obj OUT.json [WxH]');
  process.exit(2);
}
const [W, H] = size.split('x').map(Number);
const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (const line of fs.readFileSync(mesh, 'utf8').split('\n')) {
  if (!line.startsWith('v ')) continue;
  const v = line.trim().split(/\s+/).slice(1, 4).map(Number);
  for (let a = 0; a < 3; a++) {
    lo[a] = Math.min(lo[a], v[a]);
    hi[a] = Math.max(hi[a], v[a]);
  }
}
const c = [0, 1, 2].map((a) => (lo[a] + hi[a]) / 2);
const half = Math.max((hi[0] - lo[0]) / 2, ((hi[1] - lo[1]) / 2) * (W / H));
const tanTheta = Math.tan((22 * Math.PI) / 180);
const dist = (half / 0.9) / tanTheta + (hi[2] - c[2]);
const scene = {
  camera: { eye: [c[0], c[1], c[2] + dist], towards: [0, 0, -1], up: [0, 1, 0], half_angle: 22 },
  image: { width: W, height: H },
  background: [0.02, 0.03, 0.06],
  ambient: [0.1, 0.1, 0.1],
  lights: [{ type: 'directional', direction: [-0.4, -1, -0.3], color: [0.9, 0.9, 0.85] }],
  materials: { clay: { diffuse: [0.8, 0.7, 0.6], specular: [0.2, 0.2, 0.2], shininess: 20 } },
  objects: [{ type: 'mesh', file: path.resolve(mesh), material: 'clay' }],
};
fs.writeFileSync(out, JSON.stringify(scene, null, 1) + '\n');
