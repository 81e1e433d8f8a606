#!/usr/bin/env node
// studio_timing.js: click-to-first-step times of the studio (`raystep serve`, issue 16),
// a measurement, not a test. For each scene it starts `raystep serve SCENE --port 0`,
// opens the studio in headless Chromium, picks the accelerator, and clicks N pixels (a
// fixed pseudo-random set over the middle half of the image, where the objects are); for
// each click it takes the time from the click event to the frame after the player drew
// the trace's first step (the /api/trace request, the JSON parsed, the player's index and
// drawing, one paint). The first click of a scene is reported apart: it builds the
// accelerator, which the server then keeps. Goals (issue 16): under 150 ms for the lesson
// scenes, under 500 ms for the Stanford bunny with the BVH. Then the bounded load:
// 200 traces of lesson 01 from 20 clients at once (five accelerators, ten pixels), its
// wall time (goal: under 30 s; serve.test.js checks that the answers are right).
//
//   /work/campaign/quiet.sh node tests/bench/studio_timing.js   (on a busy machine)
//
// On a loaded machine the wall times above count the time other processes ran. So each
// scene also reports the CPU time of a click, which the load does not change: the server's
// (its user and system time over CPU_CLICKS more clicks, /proc/PID/stat) and the page's
// main thread (the thread time of its tasks in a Chromium trace of those clicks; raster,
// compositor and the browser process are not counted). A quiet machine's click takes
// about their sum plus the wait for the next frame (at most 16.7 ms at 60 Hz).
//
// Environment: RAYSTEP (build/raystep), N (clicks per scene, 20), MESH_DIR (the shared
// meshes, ../shared/data/meshes, else /work/shared/data/meshes; RAYSTEP_MESHES, when set,
// wins), ONLY (a regular expression: only the scenes whose "label accel" it matches, and no
// load round), CPU_CLICKS (5), SHOTS (a folder: a screenshot of each scene's studio after its clicks, and one
// of the compare view). The bunny is skipped, with a message, when its file is absent.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const {ROOT, start, stop, get} = require('../serve/util.js');
const H = require('../viewer/helpers.js');

const N = Math.max(1, Number(process.env.N) || 20);
const SHOTS = process.env.SHOTS || '';
const ONLY = process.env.ONLY ? new RegExp(process.env.ONLY) : null;
const CPU_CLICKS = Math.max(0, Number(process.env.CPU_CLICKS === undefined ? 5 : process.env.CPU_CLICKS) || 0);

/* The server's user + system CPU time so far, in ms (/proc/PID/stat fields 14 and 15). */
function cpuMs(pid) {
  const f = fs.readFileSync('/proc/' + pid + '/stat', 'utf8').replace(/^.*\) /, '').split(' ');
  const hz = 100; /* USER_HZ: 100 on Linux */
  return (Number(f[11]) + Number(f[12])) * 1000 / hz;
}

/* The thread time (ms) of the page's main-thread tasks in a Chromium trace. */
function mainThreadMs(file) {
  const ev = JSON.parse(fs.readFileSync(file, 'utf8')).traceEvents;
  const mains = new Set(ev.filter((e) => e.name === 'thread_name' && e.args && e.args.name === 'CrRendererMain').map((e) => e.pid + ':' + e.tid));
  /* Top-level tasks only: a task's nested ones are inside its time. */
  const tasks = ev.filter((e) => e.ph === 'X' && mains.has(e.pid + ':' + e.tid) && (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask'))
    .sort((a, b) => a.ts - b.ts);
  let total = 0, end = -Infinity;
  for (const e of tasks) {
    if (e.ts >= end) { total += e.tdur || 0; end = e.ts + e.dur; }
  }
  return total / 1000;
}

function meshDir() {
  for (const d of [process.env.RAYSTEP_MESHES, process.env.MESH_DIR, path.join(ROOT, '..', 'shared', 'data', 'meshes'), '/work/shared/data/meshes']) {
    if (d && fs.existsSync(path.join(d, 'stanford-bunny.obj'))) return path.resolve(d);
  }
  return null;
}

/* The bunny's scene (the README's), in a temporary folder; its mesh named by a relative
 * path into the meshes' folder, which RAYSTEP_MESHES lets the server read. */
function bunnyScene(dir) {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raystep-studio-timing-'));
  process.on('exit', () => fs.rmSync(tmp, {recursive: true, force: true}));
  const file = path.join(tmp, 'bunny.json');
  fs.writeFileSync(file, JSON.stringify({
    camera: {eye: [-0.016, 0.11, 0.27], towards: [0, -0.03, -1], up: [0, 1, 0], half_angle: 22},
    image: {width: 320, height: 240},
    lights: [{type: 'point', position: [0.5, 0.8, 0.8]}],
    objects: [{type: 'mesh', file: path.relative(tmp, path.join(dir, 'stanford-bunny.obj'))}]
  }, null, 1));
  return file;
}

/* N distinct pixels in the middle half of a W×H image, the same on every run (an LCG). */
function pixels(w, h, n) {
  let x = 12345;
  const next = () => { x = (Math.imul(x, 1103515245) + 12345) >>> 0; return x / 4294967296; };
  const out = [], seen = new Set();
  while (out.length < n && seen.size < (w >> 1) * (h >> 1)) {
    const i = Math.floor(w / 4 + next() * (w >> 1)), j = Math.floor(h / 4 + next() * (h >> 1));
    if (seen.has(i + ',' + j)) continue;
    seen.add(i + ',' + j);
    out.push([i, j]);
  }
  return out;
}

const median = (xs) => {
  const s = xs.slice().sort((a, b) => a - b), m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

/* In the page: the time of the next click on the picture, and a promise of the time the
 * frame after that pixel's first step was drawn. */
function instrument(page) {
  return page.evaluate(() => {
    const pic = document.getElementById('rs-studio-picture');
    pic.addEventListener('click', (ev) => { window.__clickAt = ev.timeStamp; }, true);
    window.__drawn = (want) => new Promise((resolve) => {
      const check = () => {
        const p = window.RS.app.player, svg = document.querySelector('#raystep svg[data-step]');
        if (document.body.getAttribute('data-traced') !== want || !p.trace || p.index !== 0 || !svg || svg.getAttribute('data-step') !== '0') return false;
        obs.disconnect();
        /* The step is in the DOM; the frame that shows it is painted before a task queued
         * from its animation frame runs. */
        const drawnAt = performance.now();
        requestAnimationFrame(() => setTimeout(() => {
          /* Where the time went: until the trace's last byte arrived (Resource Timing), then
           * the page's work until the step was in the DOM, then the paint. */
          const res = performance.getEntriesByType('resource').filter((e) => /\/api\/trace\?/.test(e.name)).pop();
          performance.clearResourceTimings();
          resolve({ms: performance.now() - window.__clickAt, fetched: res ? res.responseEnd - window.__clickAt : NaN,
            dom: drawnAt - window.__clickAt, steps: p.trace.steps.length, hit: !!(p.trace.hit && p.trace.hit.object >= 0)});
        }, 0));
        return true;
      };
      const obs = new MutationObserver(check);
      obs.observe(document.body, {attributes: true, attributeFilter: ['data-traced']});
      check();
    });
  });
}

async function measure(browser, label, scene, accel, env, clicks) {
  if (ONLY && !ONLY.test(label + ' ' + accel)) return null;
  Object.assign(process.env, env || {});
  const s = await start([scene]);
  try {
    const {page, errors} = await H.newPage(browser);
    await page.setViewportSize({width: 1280, height: 1000});
    await page.goto(s.url);
    await page.waitForFunction(() => document.getElementById('rs-studio-image').naturalWidth > 0, null, {timeout: 120000});
    await page.selectOption('#rs-studio-accel', accel);
    const size = await page.evaluate(() => [document.getElementById('rs-studio-image').naturalWidth, document.getElementById('rs-studio-image').naturalHeight]);
    await instrument(page);
    const box = await page.locator('#rs-studio-image').boundingBox();
    const scale = box.width / size[0];
    const runs = [];
    const clickAt = async ([i, j]) => {
      const want = i + ',' + j;
      await page.evaluate(() => document.body.removeAttribute('data-traced'));
      const drawn = page.evaluate((w) => window.__drawn(w), want);
      await page.mouse.click(box.x + (i + 0.5) * scale, box.y + (j + 0.5) * scale);
      return drawn;
    };
    const n = clicks || N, all = pixels(size[0], size[1], n + 1 + CPU_CLICKS);
    for (const px of all.slice(0, n + 1)) runs.push(await clickAt(px));
    /* The CPU time of CPU_CLICKS more clicks (traced apart: tracing slows the page). */
    let cpu = null;
    if (CPU_CLICKS && all.length > n + 1) {
      const file = path.join(os.tmpdir(), 'raystep-studio-timing-' + process.pid + '.json');
      const before = cpuMs(s.proc.pid);
      await browser.startTracing(page, {path: file, categories: ['disabled-by-default-devtools.timeline']});
      const more = all.slice(n + 1);
      for (const px of more) await clickAt(px);
      await browser.stopTracing();
      cpu = {clicks: more.length, server_ms: (cpuMs(s.proc.pid) - before) / more.length, page_main_ms: mainThreadMs(file) / more.length};
      fs.rmSync(file, {force: true});
    }
    const first = runs.shift(), ms = runs.map((r) => r.ms);
    const line = {scene: label, accel, clicks: runs.length, median_ms: +median(ms).toFixed(1), max_ms: +Math.max(...ms).toFixed(1),
      first_click_ms: +first.ms.toFixed(1), median_fetched_ms: +median(runs.map((r) => r.fetched)).toFixed(1),
      median_in_dom_ms: +median(runs.map((r) => r.dom)).toFixed(1), median_steps: median(runs.map((r) => r.steps)), max_steps: Math.max(...runs.map((r) => r.steps)),
      hits: runs.filter((r) => r.hit).length};
    if (cpu) {
      line.cpu_server_ms = +cpu.server_ms.toFixed(1);
      line.cpu_page_main_ms = +cpu.page_main_ms.toFixed(1);
    }
    if (errors.length) line.page_errors = errors;
    if (SHOTS) {
      fs.mkdirSync(SHOTS, {recursive: true});
      const name = label.replace(/[^a-z0-9]+/gi, '-');
      await page.screenshot({path: path.join(SHOTS, 'studio-' + name + '.png'), fullPage: true});
      // The compare view over the last pixel: A (this accelerator) against B's default.
      if (label === 'lesson 01') {
        await page.evaluate(() => document.body.removeAttribute('data-traced'));
        await page.click('#rs-studio-compare');
        await page.waitForFunction(() => document.body.hasAttribute('data-traced') && document.querySelector('.rs-cv'));
        await page.keyboard.press('ArrowRight');
        await page.screenshot({path: path.join(SHOTS, 'studio-compare.png'), fullPage: true});
      }
    }
    await page.close();
    return line;
  } finally {
    await stop(s);
  }
}

/* 200 /api/trace requests from 20 concurrent clients, as serve.test.js sends them. */
async function load() {
  const s = await start(['lessons/01-first-image/scene.json']);
  try {
    const pixels = ['0,0', '319,239', '120,110', '160,120', '40,200', '250,60', '10,100', '300,10', '77,133', '200,200'];
    const accels = ['list', 'bvh', 'grid', 'octree', 'bsp'];
    let next = 0, failed = 0;
    const client = async () => {
      while (next < 200) {
        const k = next++;
        const r = await get(s, '/api/trace?pixel=' + pixels[k % 10] + '&accel=' + accels[Math.floor(k / 10) % 5]);
        if (r.code !== 200) failed++;
      }
    };
    const t0 = process.hrtime.bigint();
    await Promise.all(Array.from({length: 20}, client));
    return {requests: 200, clients: 20, seconds: Number(process.hrtime.bigint() - t0) / 1e9, failed};
  } finally {
    await stop(s);
  }
}

async function main() {
  const browser = await H.launch();
  const lines = [];
  try {
    lines.push(await measure(browser, 'lesson 01', 'lessons/01-first-image/scene.json', 'list'));
    /* List over the torus's 2304 triangles: a 13 MB trace a click, no goal (its lesson's
     * traces use the BVH); a few clicks only. */
    lines.push(await measure(browser, 'lesson 13', 'lessons/13-triangle-mesh/scene.json', 'list', null, Math.min(N, 5)));
    lines.push(await measure(browser, 'lesson 13', 'lessons/13-triangle-mesh/scene.json', 'bvh'));
    const dir = meshDir();
    if (!dir) console.log('skipped: the Stanford bunny (no stanford-bunny.obj in MESH_DIR, RAYSTEP_MESHES or ../shared/data/meshes)');
    else lines.push(await measure(browser, 'stanford bunny', bunnyScene(dir), 'bvh', {RAYSTEP_MESHES: dir}));
  } finally {
    await browser.close();
  }
  const goal = (l) => (l.scene === 'stanford bunny' ? 500 : l.scene === 'lesson 13' && l.accel === 'list' ? Infinity : 150);
  for (const l of lines.filter(Boolean)) {
    console.log(`${(l.scene + ' (' + l.accel + ')').padEnd(24)} ${l.clicks} clicks: median ${l.median_ms} ms, max ${l.max_ms} ms` +
      (goal(l) === Infinity ? ' (no goal)' : ` (goal ${goal(l)} ms: ${l.max_ms < goal(l) ? 'met' : l.median_ms < goal(l) ? 'median met' : 'missed'})`) +
      `; first click ${l.first_click_ms} ms;` +
      ` trace received at ${l.median_fetched_ms} ms, step in the page at ${l.median_in_dom_ms} ms (medians);` +
      (l.cpu_page_main_ms !== undefined ? ` CPU a click: server ${l.cpu_server_ms} ms, page ${l.cpu_page_main_ms} ms;` : '') +
      ` steps median ${l.median_steps}, max ${l.max_steps}; ${l.hits} of ${l.clicks} pixels hit`);
  }
  const l = ONLY ? {requests: 0, clients: 0, seconds: 0, failed: 0} : await load();
  console.log(`load: ${l.requests} traces from ${l.clients} clients in ${l.seconds.toFixed(2)} s (goal 30 s), ${l.failed} refused`);
  console.log(JSON.stringify({clicks: lines, load: l}));
}

main().catch((e) => { console.error(e); process.exit(1); });
