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
  const files = jsonFiles(path.join(root, 'build', 'test-traces'));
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
    assertValid(out, JSON.parse(fs.readFileSync(out, 'utf8')));
  });
  fs.rmSync(tmp, { recursive: true, force: true });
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
  ];
  broken.forEach((mutate, k) => {
    const doc = JSON.parse(JSON.stringify(good));
    mutate(doc);
    assert.strictEqual(validate(doc), false, `mutation ${k} was accepted`);
  });
});
