/* serve.test.js: `raystep serve` on 127.0.0.1, on a port the system picks (--port 0),
 * against the command line: /api/trace gives the bytes of `raystep trace`, /api/render
 * and /api/heatmap the PNG of `raystep render`, errors carry the CLI's own messages;
 * oversized and malformed requests are refused and the server keeps answering; 200
 * traces from 20 clients at once are all correct; the scene edited on disk or through
 * PUT (--writable only) is the one rendered; SIGTERM and SIGINT (Ctrl-C) stop it
 * cleanly; --open hands the URL to xdg-open. */
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const os = require('os');
const path = require('path');
const http = require('http');

const {spawn, spawnSync} = require('child_process');
const {ROOT, BIN, LESSON, cli, cliMessage, start, stop, request, get, json, raw} = require('./util.js');

test('raystep serve answers as the command line does', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });

  await t.test('/api/trace is raystep trace, byte for byte', async () => {
    for (const q of [['120,110', []], ['5,7', ['--accel', 'bvh']], ['200,150', ['--sphere', 'geometric', '--triangle', 'barycentric', '--accel', 'grid']],
      ['120,110', ['--accel', 'all']], ['31,17', ['--size', '64x48', '--spp', '4', '--accel', 'octree']]]) {
      const [pixel, opts] = q;
      const params = new URLSearchParams({pixel});
      for (let k = 0; k < opts.length; k += 2) params.set(opts[k].slice(2), opts[k + 1]);
      const r = await get(s, '/api/trace?' + params);
      assert.equal(r.code, 200, r.body.toString());
      assert.equal(r.type, 'application/json');
      const want = cli(['trace', LESSON, '--pixel', pixel, ...opts]);
      assert.equal(want.status, 0);
      assert.ok(r.body.equals(want.stdout), 'trace ' + pixel + ' ' + opts.join(' '));
      const [i, j] = pixel.split(',').map(Number);
      assert.deepEqual(json(r).pixel, [i, j]);
    }
  });

  await t.test('/api/render and /api/heatmap are raystep render\'s PNGs, byte for byte', async () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-serve-'));
    t.after(() => fs.rmSync(dir, {recursive: true, force: true}));
    const png = path.join(dir, 'r.png'), map = path.join(dir, 'h.png');
    const r = await get(s, '/api/render?size=96x72&accel=bvh&spp=4');
    assert.equal(r.code, 200);
    assert.equal(r.type, 'image/png');
    assert.equal(cli(['render', LESSON, '-o', png, '--size', '96x72', '--accel', 'bvh', '--spp', '4', '-q']).status, 0);
    assert.ok(r.body.equals(fs.readFileSync(png)));
    const h = await get(s, '/api/heatmap?size=96x72&accel=grid&heatmap-max=40');
    assert.equal(cli(['render', LESSON, '-o', png, '--size', '96x72', '--accel', 'grid', '-q', '--heatmap', map, '--heatmap-max', '40']).status, 0);
    assert.ok(h.body.equals(fs.readFileSync(map)));
    // The render with the scene's own size differs from the small one: the size was used.
    const full = await get(s, '/api/render');
    assert.equal(full.body.readUInt32BE(16), 320, 'the scene\'s width in the PNG header');
    const st = json(await get(s, '/api/stats?size=40x30&accel=bvh'));
    assert.equal(st.accel, 'bvh');
    assert.equal(st.pixels, 1200);
  });

  await t.test('errors are JSON with the CLI\'s messages', async () => {
    const cases = [
      ['/api/trace?pixel=320,0', ['trace', LESSON, '--pixel', '320,0']],
      ['/api/trace?pixel=1,1&accel=bvhh', ['trace', LESSON, '--pixel', '1,1', '--accel', 'bvhh']],
      ['/api/trace?pixel=1;1', ['trace', LESSON, '--pixel', '1;1']],
      ['/api/render?size=16384x16384', ['render', LESSON, '-o', '/dev/null', '--size', '16384x16384']],
      ['/api/render?spp=3', ['render', LESSON, '-o', '/dev/null', '--spp', '3']],
      ['/api/trace?pixel=1,1&sphere=round', ['trace', LESSON, '--pixel', '1,1', '--sphere', 'round']],
      ['/api/render?accel=all', ['render', LESSON, '-o', '/dev/null', '--accel', 'all']],
    ];
    for (const [url, args] of cases) {
      const r = await get(s, url);
      assert.equal(r.code, 400, url);
      assert.equal(r.type, 'application/json');
      const want = cliMessage(args);
      assert.deepEqual(json(r), {error: want.message, status: want.status}, url);
    }
    assert.match(json(await get(s, '/api/trace?pixle=1,1')).error, /unknown parameter 'pixle' \(did you mean pixel\?\)/);
    assert.equal((await get(s, '/api/trace')).code, 400);
    assert.equal((await get(s, '/api/nothing')).code, 404);
    assert.equal((await request(s, 'DELETE', '/api/scene')).code, 405);
  });

  await t.test('only the viewer\'s files and the API are served', async () => {
    const index = await get(s, '/index.html');
    assert.equal(index.code, 200);
    assert.ok(index.body.equals(fs.readFileSync(path.join(ROOT, 'viewer', 'index.html'))));
    assert.equal((await get(s, '/diagrams/sphere.js')).code, 200);
    for (const p of ['/../../../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '/lessons/01-first-image/scene.json',
      '/src/main.c', '//etc/passwd', '/api/../../etc/passwd']) {
      const got = await raw(s, 'GET ' + p + ' HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n');
      assert.match(got, /^HTTP\/1\.1 404 /, p);
      assert.doesNotMatch(got, /root:|#include|"camera"/, p);
    }
  });

  await t.test('a body over 1 MB is refused, and the scene is read-only without --writable', async () => {
    const big = await request(s, 'PUT', '/api/scene', Buffer.alloc((1 << 20) + 1, 0x20));
    assert.equal(big.code, 413);
    assert.match(json(big).error, /over 1048576 bytes/);
    // Announced far too large: refused before a byte of the body is read.
    const huge = await raw(s, 'PUT /api/scene HTTP/1.1\r\nHost: x\r\nContent-Length: 1000000000000\r\n\r\n');
    assert.match(huge, /^HTTP\/1\.1 413 /);
    const ro = await request(s, 'PUT', '/api/scene', fs.readFileSync(path.join(ROOT, LESSON)));
    assert.equal(ro.code, 403);
    assert.match(json(ro).error, /--writable/);
  });

  await t.test('50 malformed requests, and the server still answers', async () => {
    const junk = ['\r\n\r\n', 'GARBAGE\r\n\r\n', 'GET\r\n\r\n', 'GET / HTTP/9.9\r\n\r\n', '\x00\x01\x02\xff\r\n\r\n',
      'GET / HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n', 'GET /' + 'a'.repeat(70000) + ' HTTP/1.1\r\n\r\n',
      'GET / HTTP/1.1\r\n' + 'X: y\r\n'.repeat(5000) + '\r\n', 'PUT /api/scene HTTP/1.1\r\nHost: x\r\nContent-Length: 10\r\n\r\nab',
      'GET /api/trace?pixel=%zz HTTP/1.1\r\nHost: x\r\n\r\n'];
    for (let k = 0; k < 50; k++) await raw(s, junk[k % junk.length]);
    assert.equal(s.proc.exitCode, null, 'still running');
    const r = await get(s, '/api/trace?pixel=120,110');
    assert.ok(r.body.equals(cli(['trace', LESSON, '--pixel', '120,110']).stdout));
  });

  await t.test('200 traces from 20 clients at once, all correct, twice, in flat memory', async () => {
    const pixels = ['0,0', '319,239', '120,110', '160,120', '40,200', '250,60', '10,100', '300,10', '77,133', '200,200'];
    const accels = ['list', 'bvh', 'grid', 'octree', 'bsp'];
    const want = new Map();
    for (const p of pixels) for (const a of accels) want.set(p + ' ' + a, cli(['trace', LESSON, '--pixel', p, '--accel', a]).stdout);
    let next = 0, bad = 0, done = 0;
    const client = async () => {
      while (next < 200) {
        const k = next++;
        const p = pixels[k % pixels.length], a = accels[Math.floor(k / pixels.length) % accels.length];
        const r = await get(s, '/api/trace?pixel=' + p + '&accel=' + a);
        if (r.code !== 200 || !r.body.equals(want.get(p + ' ' + a))) bad++;
        done++;
      }
    };
    const rss = () => Number(/VmRSS:\s+(\d+) kB/.exec(fs.readFileSync('/proc/' + s.proc.pid + '/status', 'utf8'))[1]);
    await Promise.all(Array.from({length: 20}, client));
    assert.equal(done, 200);
    assert.equal(bad, 0);
    // A second round: every accelerator is built already, so the memory stays flat
    // (24-204 kB seen here; a leak of each reply, ~20 kB, adds over 2 MB).
    const before = rss();
    next = 0;
    done = 0;
    await Promise.all(Array.from({length: 20}, client));
    assert.equal(done, 200);
    assert.equal(bad, 0);
    const grown = rss() - before;
    assert.ok(grown < 1024, 'the server grew by ' + grown + ' kB over the second round');
  });

  const end = await stop(s);
  assert.deepEqual(end, {code: 0, signal: null}, 'SIGTERM stops it cleanly');
  assert.match(s.stderr(), /stopping \(SIGTERM\)/);
});

test('the scene edited on disk or through PUT --writable is the one served', async (t) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-serve-'));
  t.after(() => fs.rmSync(dir, {recursive: true, force: true}));
  const scene = path.join(dir, 'scene.json'), png = path.join(dir, 'r.png');
  const text = fs.readFileSync(path.join(ROOT, LESSON), 'utf8');
  fs.writeFileSync(scene, text);
  const s = await start([scene, '--writable']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const render = async () => (await get(s, '/api/render?size=48x36')).body;
  const cliRender = () => { assert.equal(cli(['render', scene, '-o', png, '--size', '48x36', '-q']).status, 0); return fs.readFileSync(png); };
  assert.ok((await render()).equals(cliRender()));

  // On disk: another background; the next render is of the new file (a new mtime and size).
  const blue = JSON.parse(text);
  blue.background = [0, 0, 1];
  fs.writeFileSync(scene, JSON.stringify(blue));
  const after = await render();
  assert.ok(after.equals(cliRender()));

  // PUT: an invalid scene is refused with its location and leaves the file alone.
  const broken = '{"camera": {"eye": [0, 0, 5],\n "towards": [0, 0, -1] "up": [0, 1, 0]}}';
  const r = await request(s, 'PUT', '/api/scene', broken);
  assert.equal(r.code, 400);
  const e = json(r);
  assert.equal(e.file, scene);
  assert.equal(e.line, 2);
  assert.ok(e.col > 0);
  fs.writeFileSync(path.join(dir, 'broken.json'), broken);
  assert.equal(e.error.replace(scene, path.join(dir, 'broken.json')), cliMessage(['render', path.join(dir, 'broken.json'), '-o', png]).message);
  assert.equal(fs.readFileSync(scene, 'utf8'), JSON.stringify(blue));

  // PUT: a valid one is written to the file and served.
  const red = JSON.parse(text);
  red.background = [1, 0, 0];
  const ok = await request(s, 'PUT', '/api/scene', JSON.stringify(red));
  assert.equal(ok.code, 200, ok.body.toString());
  assert.equal(fs.readFileSync(scene, 'utf8'), JSON.stringify(red));
  assert.equal((await get(s, '/api/scene')).body.toString(), JSON.stringify(red));
  assert.ok((await render()).equals(cliRender()));
  assert.ok(!after.equals(await render()), 'the red scene renders otherwise than the blue');
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('a served scene reads meshes only from under its folder', async (t) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-serve-'));
  t.after(() => fs.rmSync(dir, {recursive: true, force: true}));
  const scene = path.join(dir, 'scene.json');
  const lesson = path.join(ROOT, 'lessons', '13-triangle-mesh');
  fs.copyFileSync(path.join(lesson, 'torus.obj'), path.join(dir, 'torus.obj'));
  fs.symlinkSync('/etc/passwd', path.join(dir, 'link.obj'));
  fs.mkdirSync(path.join(dir, 'sub'));
  fs.symlinkSync(path.join(dir, 'torus.obj'), path.join(dir, 'sub', 'inside.obj'));
  const text = fs.readFileSync(path.join(lesson, 'scene.json'), 'utf8');
  fs.writeFileSync(scene, text);
  const s = await start([scene, '--writable']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const k = JSON.parse(text).objects.findIndex((o) => o.type === 'mesh');
  const naming = (file) => { const j = JSON.parse(text); j.objects[k].file = file; return JSON.stringify(j); };
  for (const [file, why] of [['/etc/passwd', /an absolute mesh path/], ['../../../../../../etc/passwd', /outside the served folder/],
    ['link.obj', /outside the served folder/]]) {
    const r = await request(s, 'PUT', '/api/scene', naming(file));
    assert.equal(r.code, 400, file);
    const e = json(r);
    assert.equal(e.path, 'objects[' + k + '].file', file);
    assert.match(e.error, why, file);
    assert.doesNotMatch(r.body.toString(), /root:/, file);
  }
  assert.equal(fs.readFileSync(scene, 'utf8'), text, 'refused scenes are not written');
  // A link that stays inside is followed; so is the plain file.
  const inside = await request(s, 'PUT', '/api/scene', naming('sub/inside.obj'));
  assert.equal(inside.code, 200, inside.body.toString());
  assert.equal((await get(s, '/api/trace?pixel=160,120&accel=bvh')).code, 200);
  // The same refusal when the file itself is edited on disk to name one outside.
  fs.writeFileSync(scene, naming('link.obj'));
  const r = await get(s, '/api/render?size=8x6');
  assert.equal(r.code, 400);
  assert.match(json(r).error, /outside the served folder/);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('a lessons folder: each lesson\'s scene by ?lesson=NAME', async (t) => {
  const s = await start(['lessons']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const list = json(await get(s, '/api/lessons')).lessons;
  const want = fs.readdirSync(path.join(ROOT, 'lessons')).filter((d) => fs.existsSync(path.join(ROOT, 'lessons', d, 'scene.json'))).sort();
  assert.deepEqual(list.map((l) => l.name), want);
  // Lesson 15 reads lesson 13's torus: a mesh under the served folder.
  const torus = await get(s, '/api/trace?lesson=15-bvh&pixel=20,20&accel=bvh');
  assert.equal(torus.code, 200, torus.body.toString());
  assert.ok(torus.body.equals(cli(['trace', 'lessons/15-bvh/scene.json', '--pixel', '20,20', '--accel', 'bvh']).stdout));
  const r = await get(s, '/api/trace?lesson=02-ray-through-pixel&pixel=3,4');
  assert.ok(r.body.equals(cli(['trace', 'lessons/02-ray-through-pixel/scene.json', '--pixel', '3,4']).stdout));
  assert.match(json(await get(s, '/api/trace?lesson=02-ray-through-pixe&pixel=3,4')).error, /did you mean 02-ray-through-pixel/);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('Ctrl-C (SIGINT) stops the server cleanly; --open hands its URL to xdg-open', async () => {
  // A stand-in xdg-open first on PATH, which writes down what it was asked to open.
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-serve-open-'));
  const asked = path.join(dir, 'asked');
  fs.writeFileSync(path.join(dir, 'xdg-open'), '#!/bin/sh\nprintf "%s\\n" "$@" > "' + asked + '.tmp" && mv "' + asked + '.tmp" "' + asked + '"\n', {mode: 0o755});
  const oldPath = process.env.PATH;
  process.env.PATH = dir + ':' + oldPath;
  let s;
  try {
    s = await start([LESSON, '--open']);
  } finally {
    process.env.PATH = oldPath;
  }
  try {
    for (let k = 0; k < 100 && !fs.existsSync(asked); k++) await new Promise((r) => setTimeout(r, 50));
    assert.equal(fs.readFileSync(asked, 'utf8'), s.url + '\n', 'xdg-open was given the printed URL');
    assert.equal((await get(s, '/api/stats?size=8x8')).code, 200);
    s.proc.removeAllListeners('exit'); /* start's: an exit before the URL */
    const stopped = new Promise((resolve) => s.proc.on('exit', (code, signal) => resolve({code, signal})));
    s.proc.kill('SIGINT');
    assert.deepEqual(await stopped, {code: 0, signal: null}, 'SIGINT: exit 0, not killed by the signal');
  } finally {
    if (s.proc.exitCode === null && s.proc.signalCode === null) s.proc.kill('SIGKILL');
    fs.rmSync(dir, {recursive: true, force: true});
  }
});

test('bad usage of serve: exit 2 with a message', () => {
  for (const [args, re] of [[['serve', LESSON, '--host', 'localhost'], /--host wants an IP address/],
    [['serve', LESSON, '--port', '70000'], /--port wants a number from 0 to 65535/],
    [['serve', 'no/such.json'], /no\/such\.json: cannot open/], [['serve', '-'], /not -/]]) {
    const r = cli(args);
    assert.equal(r.status, 2, args.join(' '));
    assert.match(r.stderr, re);
  }
});

/* --host: a loopback address other than 127.0.0.1 serves without a warning; any other
 * address warns on stderr before it listens. 192.0.2.1 (TEST-NET-1, RFC 5737) is no
 * address of this machine, so the server warns and then cannot listen: nothing is ever
 * reachable from elsewhere during the test. */
test('--host: a warning for an address other machines could reach, none for loopback', async () => {
  const far = spawnSync(BIN, ['serve', LESSON, '--host', '192.0.2.1', '--port', '0'], {cwd: ROOT, timeout: 20000});
  const err = far.stderr.toString();
  assert.match(err, /warning: --host 192\.0\.2\.1: the server is reachable from other machines/);
  assert.ok(err.indexOf('warning') < err.indexOf('cannot listen'), 'the warning comes before the attempt: ' + err);
  assert.notEqual(far.status, 0, 'it could not listen there');
  await new Promise((resolve, reject) => {
    const proc = spawn(BIN, ['serve', LESSON, '--host', '127.0.0.2', '--port', '0'], {cwd: ROOT});
    let out = '', errs = '';
    const timer = setTimeout(() => { proc.kill('SIGKILL'); reject(new Error('no URL: ' + errs)); }, 20000);
    proc.stderr.on('data', (d) => { errs += d; });
    proc.stdout.on('data', (d) => {
      out += d;
      if (/http:\/\/127\.0\.0\.2:\d+\//.test(out)) {
        clearTimeout(timer);
        proc.on('exit', () => {
          try { assert.doesNotMatch(errs, /warning/, 'loopback: no warning'); resolve(); } catch (e) { reject(e); }
        });
        proc.kill('SIGTERM');
      }
    });
  });
});

test('a client that leaves cancels its render; past the queue\'s limit, 503 at once', async (t) => {
  const s = await start([LESSON]);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
  // Far longer than this test waits: 4096×4096 at 16 samples a pixel, through the list.
  const slow = '/api/render?size=4096x4096&spp=16&accel=list';
  const open = (url) => {
    const req = http.request({host: '127.0.0.1', port: s.port, method: 'GET', path: url, agent: false});
    const done = new Promise((resolve) => {
      req.on('response', (res) => { res.resume(); res.on('end', () => resolve(res.statusCode)); });
      req.on('error', () => resolve(null));
    });
    req.end();
    return {req, done};
  };
  // One render running and eight waiting fill the queue: the tenth is refused, at once.
  const running = open(slow);
  await sleep(300);
  const waiting = [];
  for (let k = 0; k < 8; k++) waiting.push(open(slow));
  await sleep(700);
  let t0 = Date.now();
  const refused = await get(s, slow);
  assert.equal(refused.code, 503, refused.body.toString());
  assert.equal(json(refused).error, 'busy: 8 renders are waiting already, try again');
  assert.ok(Date.now() - t0 < 2000, 'the 503 came after ' + (Date.now() - t0) + ' ms');
  assert.equal(s.stderr().includes('cancelled'), false, 'nothing cancelled yet');

  // All nine clients leave: the running render stops at its next row and the waiting
  // ones give up their places (each within a poll of its socket, 50 ms), so a small
  // request is soon answered: at once, or after a 503 or two while the places free.
  for (const c of [running, ...waiting]) c.req.destroy();
  t0 = Date.now();
  let small = await get(s, '/api/stats?size=8x8');
  while (small.code === 503 && Date.now() - t0 < 3000) {
    await sleep(100);
    small = await get(s, '/api/stats?size=8x8');
  }
  const waited = Date.now() - t0;
  assert.equal(small.code, 200, small.body.toString());
  assert.ok(waited < 3000, 'a small request waited ' + waited + ' ms behind renders whose clients left');
  for (let k = 0; k < 50 && !/4096x4096 render cancelled: its client left/.test(s.stderr()); k++) await sleep(100);
  assert.match(s.stderr(), /raystep serve: a 4096x4096 render cancelled: its client left/);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});

test('the studio\'s helpers: /api/hit, /api/costliest and /api/lesson against the command line and the files', async (t) => {
  const s = await start(['lessons']);
  t.after(() => { if (s.proc.exitCode === null) s.proc.kill('SIGKILL'); });
  const traceOf = (lesson, pixel, opts) =>
    JSON.parse(cli(['trace', 'lessons/' + lesson + '/scene.json', '--pixel', pixel, ...opts]).stdout);

  // What a pixel hits: the object, t and counts of the trace's own hit, for a hit and a miss.
  for (const [lesson, pixel] of [['01-first-image', '160,120'], ['01-first-image', '5,5'], ['15-bvh', '70,80']]) {
    const h = json(await get(s, '/api/hit?lesson=' + lesson + '&accel=bvh&pixel=' + pixel));
    const tr = traceOf(lesson, pixel, ['--accel', 'bvh']);
    assert.deepEqual(h.pixel, pixel.split(',').map(Number));
    assert.equal(h.object, tr.hit ? tr.hit.object : -1, lesson + ' ' + pixel);
    if (h.object >= 0) {
      assert.equal(h.t, tr.hit.t);
      assert.equal(h.type, tr.objects[h.object].type);
      assert.equal(h.name, tr.objects[h.object].name || '');
    }
    assert.equal(h.primitive_tests, tr.stats.primitive_tests);
    assert.equal(h.rays, tr.stats.rays);
  }
  const bare = await get(s, '/api/hit?lesson=01-first-image');
  assert.equal(bare.code, 400);
  assert.equal(json(bare).error, 'hit needs --pixel I,J');
  const off = await get(s, '/api/hit?lesson=01-first-image&pixel=320,0');
  assert.equal(off.code, 400);
  assert.equal(json(off).error, cliMessage(['trace', LESSON, '--pixel', '320,0']).message);

  // The costliest pixels of a 16x12 cost map: the eight of highest primitive tests +
  // node visits, each pixel's counts as its trace reports them (all 192 traced here).
  const c = json(await get(s, '/api/costliest?lesson=19-acceleration-compared&accel=grid&size=16x12'));
  assert.equal(c.accel, 'grid');
  const all = [];
  for (let j = 0; j < 12; j++) for (let i = 0; i < 16; i++) {
    const r = await get(s, '/api/trace?lesson=19-acceleration-compared&accel=grid&size=16x12&pixel=' + i + ',' + j);
    const st = json(r).stats;
    all.push({pixel: [i, j], cost: st.primitive_tests + st.node_visits});
  }
  const want = all.slice().sort((a, b) => b.cost - a.cost || (a.pixel[1] - b.pixel[1]) || (a.pixel[0] - b.pixel[0])).slice(0, 8);
  assert.deepEqual(c.pixels, want);

  // A lesson's lesson.json with the strings the lessons' build filled (traces/index.js,
  // beside lessons/): the title, text, asides and trace captions as the static viewer shows
  // them, every placeholder a number; the rest as lesson.json has it. A scene without one: 404.
  const idxText = fs.readFileSync(path.join(ROOT, 'traces', 'index.js'), 'utf8');
  const index = JSON.parse(idxText.slice(idxText.indexOf('=') + 1).trim().replace(/;\s*$/, ''));
  const key = (n) => (n && typeof n === 'object' ? String(n.en) : String(n));
  for (const x of json(await get(s, '/api/lessons')).lessons) {
    const l = await get(s, '/api/lesson?lesson=' + x.name);
    assert.equal(l.code, 200, x.name);
    const want = JSON.parse(fs.readFileSync(path.join(ROOT, 'lessons', x.name, 'lesson.json'), 'utf8'));
    const entries = index.filter((e) => e.lesson === x.name);
    assert.ok(entries.length > 0, x.name + ' is in traces/index.js');
    for (const k of ['title', 'text', 'asides']) if (entries[0][k] !== undefined && entries[0][k] !== null) want[k] = entries[0][k];
    for (const t of want.traces || []) {
      const e = entries.find((en) => en.name === key(t.name));
      if (e && e.caption !== null && e.caption !== undefined) t.caption = e.caption;
    }
    const got = json(l);
    assert.deepEqual(got, want, x.name);
    const shown = JSON.stringify([got.title, got.text, got.asides, (got.traces || []).map((t) => t.caption)]);
    assert.doesNotMatch(shown, /\{[^{}"]*[@.][^{}"]*\}/, x.name + ': no placeholder left');
  }
  /* The same lesson in a folder of its own, with no built index beside it: lesson.json as it is. */
  const ownDir = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-lessons-'));
  t.after(() => fs.rmSync(ownDir, {recursive: true, force: true}));
  fs.mkdirSync(path.join(ownDir, 'lessons', '03-sphere-algebraic'), {recursive: true});
  for (const f of ['scene.json', 'lesson.json']) fs.copyFileSync(path.join(ROOT, 'lessons/03-sphere-algebraic', f), path.join(ownDir, 'lessons/03-sphere-algebraic', f));
  const own = await start([path.join(ownDir, 'lessons')]);
  t.after(() => { if (own.proc.exitCode === null) own.proc.kill('SIGKILL'); });
  const raw = await get(own, '/api/lesson?lesson=03-sphere-algebraic');
  assert.equal(raw.code, 200);
  assert.ok(raw.body.equals(fs.readFileSync(path.join(ROOT, 'lessons/03-sphere-algebraic/lesson.json'))), 'no index: lesson.json byte for byte');
  await stop(own);
  assert.equal((await get(s, '/api/lesson?lesson=nope')).code, 404);
  assert.ok(json(await get(s, '/api/lessons')).lessons.every((x) => x.has_lesson === true), 'every lesson has its lesson.json');
  const one = await start([LESSON.replace('01-first-image/scene.json', '13-triangle-mesh/scene.json')]);
  t.after(() => { if (one.proc.exitCode === null) one.proc.kill('SIGKILL'); });
  assert.equal((await get(one, '/api/lesson')).code, 200, 'a lesson\'s scene given alone: its lesson.json too');
  await stop(one);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-nolesson-'));
  t.after(() => fs.rmSync(dir, {recursive: true, force: true}));
  fs.copyFileSync(path.join(ROOT, LESSON), path.join(dir, 'scene.json'));
  const alone = await start([path.join(dir, 'scene.json')]);
  t.after(() => { if (alone.proc.exitCode === null) alone.proc.kill('SIGKILL'); });
  const none = await get(alone, '/api/lesson');
  assert.equal(none.code, 404);
  assert.equal(json(none).error, 'no lesson.json beside ' + path.join(dir, 'scene.json'));
  assert.deepEqual(json(await get(alone, '/api/lessons')).lessons.map((x) => x.has_lesson), [false]);
  await stop(alone);
  assert.deepEqual(await stop(s), {code: 0, signal: null});
});
