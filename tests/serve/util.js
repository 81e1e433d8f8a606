/* util.js: the serve tests' helpers: the CLI run the same way, the server started on
 * 127.0.0.1 with --port 0 (its URL read from its first line), HTTP and raw requests. */
'use strict';
const path = require('path');
const net = require('net');
const http = require('http');
const assert = require('node:assert/strict');
const {spawn, spawnSync} = require('child_process');

const ROOT = path.resolve(__dirname, '..', '..');
const BIN = path.resolve(ROOT, process.env.RAYSTEP || 'build/raystep');
const LESSON = 'lessons/01-first-image/scene.json';

function cli(args) {
  const r = spawnSync(BIN, args, {cwd: ROOT, maxBuffer: 256 << 20});
  return {status: r.status, stdout: r.stdout, stderr: r.stderr.toString()};
}

/* The CLI's message, as serve's "error" carries it: the first line, without "raystep: ". */
function cliMessage(args) {
  const r = cli(args);
  assert.notEqual(r.status, 0, 'the CLI refuses ' + args.join(' '));
  return {status: r.status, message: r.stderr.split('\n')[0].replace(/^raystep: /, '')};
}

/* Starts the server; resolves with {url, port, proc, stderr()} once it printed its URL. */
function start(args) {
  return new Promise((resolve, reject) => {
    // Under AddressSanitizer freed memory is held back (quarantine), which would hide
    // whether the server's memory stays flat; without ASan the variable does nothing.
    const env = Object.assign({}, process.env, {ASAN_OPTIONS: (process.env.ASAN_OPTIONS ? process.env.ASAN_OPTIONS + ':' : '') +
      'quarantine_size_mb=0:thread_local_quarantine_size_kb=0'});
    const proc = spawn(BIN, ['serve', ...args, '--port', '0'], {cwd: ROOT, env});
    let out = '', err = '';
    const timer = setTimeout(() => { proc.kill('SIGKILL'); reject(new Error('no URL after 20 s: ' + err)); }, 20000);
    proc.stderr.on('data', (d) => { err += d; });
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({url: m[0], port: Number(m[1]), proc, stdout: () => out, stderr: () => err});
      }
    });
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error('serve exited ' + code + ': ' + err)); });
  });
}

function stop(s) {
  return new Promise((resolve) => {
    s.proc.removeAllListeners('exit');
    s.proc.on('exit', (code, signal) => resolve({code, signal}));
    s.proc.kill('SIGTERM');
  });
}

function request(s, method, url, body) {
  return new Promise((resolve, reject) => {
    const req = http.request({host: '127.0.0.1', port: s.port, method, path: url, agent: false}, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({code: res.statusCode, type: res.headers['content-type'], body: Buffer.concat(chunks)}));
    });
    req.setTimeout(60000, () => req.destroy(new Error('timeout ' + url)));
    req.on('error', reject);
    if (body !== undefined) req.write(body);
    req.end();
  });
}
const get = (s, url) => request(s, 'GET', url);
const json = (r) => JSON.parse(r.body.toString());

/* Raw bytes to the port; resolves with whatever came back (or '' at a reset), bounded by a timeout. */
function raw(s, bytes) {
  return new Promise((resolve) => {
    const sock = net.connect(s.port, '127.0.0.1');
    let got = '';
    const done = () => { sock.destroy(); resolve(got); };
    sock.setTimeout(5000, done);
    sock.on('data', (d) => { got += d; });
    sock.on('end', done);
    sock.on('error', done);
    sock.on('connect', () => { sock.end(bytes); });
  });
}


module.exports = {ROOT, BIN, LESSON, cli, cliMessage, start, stop, request, get, json, raw};
