// trace_schema.test.js: every trace the project makes is valid against src/trace.schema.json
// (JSON Schema draft 2020-12, checked with Ajv): the lesson traces in traces/, the traces
// the C tests dump into build/test-traces/, and fresh traces from the command line.
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');
const Ajv2020 = require('ajv/dist/2020');

const root = path.resolve(__dirname, '..', '..');
const raystep = path.resolve(root, process.env.RAYSTEP || 'build/raystep');
// The C tests dump their traces beside the binary they were built with (make test-c).
const dumped = path.join(path.dirname(raystep), 'test-traces');
const schema = JSON.parse(fs.readFileSync(path.join(root, 'src', 'trace.schema.json'), 'utf8'));
const validate = new Ajv2020({ allErrors: true, strict: true }).compile(schema);

function assertValid(file, doc) {
  const ok = validate(doc);
  assert.ok(ok, `${file}: ${JSON.stringify((validate.errors || []).slice(0, 5), null, 1)}`);
}

function jsonFiles(dir) {
  return fs.existsSync(dir) ? fs.readdirSync(dir).filter((f) => f.endsWith('.json')).sort().map((f) => path.join(dir, f)) : [];
}

test('every lesson trace in traces/ is valid', () => {
  const files = jsonFiles(path.join(root, 'traces'));
  assert.ok(files.length >= 9, `only ${files.length} lesson traces`);
  for (const f of files) assertValid(f, JSON.parse(fs.readFileSync(f, 'utf8')));
});

test('every trace the C tests made is valid', () => {
  const files = jsonFiles(dumped);
  assert.ok(files.length >= 10, `only ${files.length} dumped traces: run the C tests first (make test-c)`);
  for (const f of files) assertValid(f, JSON.parse(fs.readFileSync(f, 'utf8')));
});

test('traces from the command line, with every method and a truncation, are valid', () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-schema-'));
  const scene = 'lessons/01-first-image/scene.json';
  const runs = [
    ['--pixel', '160,120'],
    ['--pixel', '160,120', '--sphere', 'geometric', '--triangle', 'barycentric'],
    ['--pixel', '300,150', '--triangle', 'barycentric'],
    ['--pixel', '0,0'],
    ['--pixel', '40,200', '--spp', '4'],
    ['--pixel', '160,120', '--max-steps', '5'],
  ];
  runs.forEach((args, k) => {
    const out = path.join(tmp, `t${k}.json`);
    execFileSync(raystep, ['trace', scene, ...args, '-o', out], { cwd: root });
    const doc = JSON.parse(fs.readFileSync(out, 'utf8'));
    assertValid(out, doc);
    assertEndsWithPixel(out, doc);
    if (args.includes('--max-steps')) assert.strictEqual(doc.truncated, true);
  });
  fs.rmSync(tmp, { recursive: true, force: true });
});

test('traces of every accelerator, of --accel all and of locate are valid', () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-schema-'));
  const scene = 'lessons/12-polygons/scene.json';
  const runs = [
    ['trace', scene, '--pixel', '100,100', '--accel', 'grid'],
    ['trace', scene, '--pixel', '100,100', '--accel', 'octree'],
    ['trace', scene, '--pixel', '100,100', '--accel', 'bsp', '--bsp-planes', 'auto'],
    ['trace', scene, '--pixel', '100,100', '--accel', 'all'],
    ['locate', scene, '--point', '0,0.5,0'],
    ['locate', scene, '--point', '0,0.5,0', '--accel', 'octree'],
    ['locate', scene, '--point', '0,0.5,0', '--accel', 'grid'],
  ];
  runs.forEach((args, k) => {
    const out = path.join(tmp, `a${k}.json`);
    execFileSync(raystep, [...args, '-o', out], { cwd: root });
    const doc = JSON.parse(fs.readFileSync(out, 'utf8'));
    assertValid(out, doc);
    assertEndsWithPixel(out, doc);
  });
  fs.rmSync(tmp, { recursive: true, force: true });
});

// A pixel's trace (one that builds a camera ray: not a point location, nor a C test's
// single ray cast straight into an accelerator) ends with its "pixel" step: the colour
// the document reports, from GetColor ("shade") when every sample hit something, the
// background when none did.
function isPixelTrace(doc) {
  return doc.mode !== 'locate' && !doc.truncated && doc.steps.some((s) => s.kind === 'camera.ray');
}
function assertEndsWithPixel(file, doc) {
  if (!isPixelTrace(doc)) return;
  const last = doc.steps[doc.steps.length - 1];
  assert.strictEqual(last.kind, 'pixel', `${file}: the last step is ${last.kind}, not pixel`);
  assert.deepStrictEqual(last.color, doc.color, `${file}: the pixel step's colour is not the trace's`);
  assert.deepStrictEqual([last.i, last.j], doc.pixel, `${file}: the pixel step names another pixel`);
  if (last.samples === 1) assert.strictEqual(last.source, doc.hit === null ? 'background' : 'shade', file);
  if (last.source === 'background') assert.deepStrictEqual(last.color, doc.background, file);
  const pixels = doc.steps.filter((s) => s.kind === 'pixel');
  assert.strictEqual(pixels.length, doc.accel === 'all' ? doc.runs.length : 1, `${file}: ${pixels.length} pixel steps`);
}

test('every pixel trace ends with its pixel step (lessons and the C tests\' traces)', () => {
  const files = jsonFiles(path.join(root, 'traces')).concat(jsonFiles(dumped));
  let ends = 0;
  for (const f of files) {
    const doc = JSON.parse(fs.readFileSync(f, 'utf8'));
    if (!isPixelTrace(doc)) continue;
    assertEndsWithPixel(f, doc);
    ends++;
  }
  assert.ok(ends >= 40, `only ${ends} pixel traces`);
  assert.ok(files.some((f) => JSON.parse(fs.readFileSync(f, 'utf8')).hit === null), 'no trace of a miss');
});

test('the schema rejects broken traces', () => {
  const file = jsonFiles(path.join(root, 'traces'))[0];
  const good = JSON.parse(fs.readFileSync(file, 'utf8'));
  assertValid(file, good);
  const broken = [
    (d) => { delete d.steps; },
    (d) => { d.format = 'other'; },
    (d) => { d.steps[0].P1 = [0, 0]; },                        // a vec3 of two
    (d) => { delete d.steps[0].V; },                           // camera.ray without V
    (d) => { d.steps.find((s) => s.kind === 'scene.closest').reason = 'maybe'; },
    (d) => { d.steps[1].parent = 'root'; },
    (d) => { d.steps[0].notes = [{ id: 'x', text: 1 }]; },
    (d) => { d.hit = { object: 0 }; },
    (d) => { d.steps[d.steps.length - 1].source = 'somewhere'; },   // the pixel step's source
    (d) => { delete d.steps[d.steps.length - 1].color; },
  ];
  broken.forEach((mutate, k) => {
    const doc = JSON.parse(JSON.stringify(good));
    mutate(doc);
    assert.strictEqual(validate(doc), false, `mutation ${k} was accepted`);
  });
});
