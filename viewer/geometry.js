/* geometry.js: vector maths with the lecture's names, and the world → 2D view.
 *
 * The lecture's drawing is a plane through the eye P0 spanned by the ray V and the
 * camera's right vector. A frame is that plane: origin Q = P0, unit axes ex = V
 * (to the right on screen) and ey = right' = right made perpendicular to V (down on
 * screen), and their normal n = ex × ey; the picture is seen from above (from up').
 * The top view drops world y: ex = x, ey = z, seen from +y.
 * Every world point reaches the screen through one function, view.pt(P):
 *   plane coordinates (a, b) = ((P − Q)·ex, (P − Q)·ey), then SVG pixels. */
(function (RS) {
  'use strict';

  /* Trace numbers: JSON has no infinities, so traces write "inf", "-inf", "nan". */
  function num(x) {
    if (typeof x === 'number') return x;
    if (x === 'inf' || x === '+inf') return Infinity;
    if (x === '-inf') return -Infinity;
    return NaN;
  }
  function isVec(a) {
    return Array.isArray(a) && a.length === 3 && a.every(function (x) { return typeof x === 'number' || typeof x === 'string'; });
  }
  function vec(a) { return isVec(a) ? [num(a[0]), num(a[1]), num(a[2])] : null; }
  function finite(v) { return !!v && isFinite(v[0]) && isFinite(v[1]) && isFinite(v[2]); }

  function add(a, b) { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function scale(a, s) { return [a[0] * s, a[1] * s, a[2] * s]; }
  function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function len(a) { return Math.sqrt(dot(a, a)); }
  function norm(a) { var l = len(a); return l > 0 ? scale(a, 1 / l) : [0, 0, 0]; }
  /* The point a fraction t of the way from P to Q (Red Blob Games' lerpPoint). */
  function lerpPoint(P, Q, t) { return add(P, scale(sub(Q, P), t)); }
  /* The ray's point P0 + t V. */
  function rayAt(P0, V, t) { return add(P0, scale(V, t)); }

  /* 1, 2 or 5 times a power of ten, at least `raw`. */
  function niceStep(raw) {
    if (!(raw > 0) || !isFinite(raw)) return 1;
    var p = Math.pow(10, Math.floor(Math.log10(raw)));
    var m = raw / p;
    return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
  }

  /* The camera as the first camera.ray step gives it (trace.camera as a fallback). */
  function cameraInfo(trace) {
    var steps = (trace && trace.steps) || [];
    var ray = null;
    for (var i = 0; i < steps.length && i < 64; i++) {
      if (steps[i] && steps[i].kind === 'camera.ray') { ray = steps[i]; break; }
    }
    var cam = (trace && trace.camera) || {};
    var info = {step: ray};
    info.P0 = vec(ray && ray.P0) || vec(cam.eye) || [0, 0, 0];
    info.towards = vec(ray && ray.towards) || vec(cam.towards) || [0, 0, -1];
    info.right = vec(ray && ray.right) || vec(cam.right) || [1, 0, 0];
    info.V = vec(ray && ray.V) || info.towards;
    info.P1 = vec(ray && ray.P1);
    info.P2 = vec(ray && ray.P2);
    info.P = vec(ray && ray.P);
    info.d = ray ? num(ray.d) : num(cam.distance);
    return info;
  }

  /* The drawing plane: mode "ray" (the lecture's) or "top" (drop world y). */
  function makeFrame(trace, mode) {
    var cam = cameraInfo(trace);
    var Q = finite(cam.P0) ? cam.P0 : [0, 0, 0];
    if (mode === 'top') {
      return {mode: 'top', Q: Q, ex: [1, 0, 0], ey: [0, 0, 1], n: [0, -1, 0]};
    }
    var ex = norm(finite(cam.V) ? cam.V : [0, 0, -1]);
    var r = finite(cam.right) ? cam.right : [1, 0, 0];
    var ey = sub(r, scale(ex, dot(r, ex)));
    if (!(len(ey) > 1e-9)) {
      /* The ray runs along right (not possible for a camera ray): pick any normal. */
      ey = Math.abs(ex[1]) < 0.9 ? cross(ex, [0, 1, 0]) : cross(ex, [1, 0, 0]);
    }
    ey = norm(ey);
    return {mode: 'ray', Q: Q, ex: ex, ey: ey, n: cross(ex, ey)};
  }

  function to2(frame, P) { var r = sub(P, frame.Q); return [dot(r, frame.ex), dot(r, frame.ey)]; }

  /* Bounds of the scene as drawn: eye, view plane, finite objects, point lights. */
  function contextBounds(trace, frame) {
    var box = {a0: Infinity, a1: -Infinity, b0: Infinity, b1: -Infinity};
    function addP2(p, pad) {
      var e = pad || 0;
      if (!isFinite(p[0]) || !isFinite(p[1])) return;
      box.a0 = Math.min(box.a0, p[0] - e); box.a1 = Math.max(box.a1, p[0] + e);
      box.b0 = Math.min(box.b0, p[1] - e); box.b1 = Math.max(box.b1, p[1] + e);
    }
    function addP(P, pad) { if (finite(P)) addP2(to2(frame, P), pad); }
    var cam = cameraInfo(trace);
    addP(cam.P0); addP(cam.P1); addP(cam.P2);
    var objects = (trace && trace.objects) || [];
    for (var i = 0; i < objects.length; i++) {
      var o = objects[i] || {};
      if (o.type === 'sphere' && finite(vec(o.center))) {
        var r = num(o.radius);
        if (frame.mode === 'top') { addP(vec(o.center), r); continue; }
        var s = sphereSection(frame, vec(o.center), r);
        if (s) addP2(s.c, s.r); else addP(vec(o.center), r);
      } else if (Array.isArray(o.vertices) && o.vertices.length <= 64) {
        for (var k = 0; k < o.vertices.length; k++) addP(vec(o.vertices[k]));
      } else if (o.bounds && finite(vec(o.bounds.min)) && finite(vec(o.bounds.max))) {
        var lo = vec(o.bounds.min), hi = vec(o.bounds.max);
        addP(lo); addP(hi); addP([lo[0], hi[1], lo[2]]); addP([hi[0], lo[1], hi[2]]);
      }
    }
    if (trace && trace.hit && finite(vec(trace.hit.P))) addP(vec(trace.hit.P));
    if (!(box.a1 >= box.a0)) { box = {a0: -1, a1: 1, b0: -1, b1: 1}; }
    /* Point lights only when they are not far off: they must not shrink the scene. */
    var span = Math.max(box.a1 - box.a0, box.b1 - box.b0, 1e-9);
    var lights = (trace && trace.lights) || [];
    for (var j = 0; j < lights.length; j++) {
      var L = vec(lights[j] && lights[j].position);
      if (!finite(L)) continue;
      var p = to2(frame, L);
      var cx = (box.a0 + box.a1) / 2, cy = (box.b0 + box.b1) / 2;
      if (Math.abs(p[0] - cx) < span * 1.2 && Math.abs(p[1] - cy) < span * 1.2) addP2(p);
    }
    if (box.a1 - box.a0 < 1e-6) { box.a0 -= 1; box.a1 += 1; }
    if (box.b1 - box.b0 < 1e-6) { box.b0 -= 1; box.b1 += 1; }
    return box;
  }

  /* The circle where a sphere (O, r) cuts the frame's plane, or null. */
  function sphereSection(frame, O, r) {
    var off = dot(sub(O, frame.Q), frame.n);
    if (!(Math.abs(off) < r)) return null;
    return {c: to2(frame, O), r: Math.sqrt(r * r - off * off), off: off};
  }

  /* The line where the plane X·N + d = 0 cuts the frame's plane: {p, dir} or null. */
  function planeSection(frame, N, d) {
    var nx = dot(N, frame.ex), ny = dot(N, frame.ey);
    var n2 = nx * nx + ny * ny;
    if (!(n2 > 1e-12)) return null;
    var c0 = dot(N, frame.Q) + d;
    var s = Math.sqrt(n2);
    return {p: [-c0 * nx / n2, -c0 * ny / n2], dir: [-ny / s, nx / s], n2: [nx / s, ny / s]};
  }

  /* The segment where the triangle T[0..2] cuts the frame's plane, or null. */
  function triangleSection(frame, T) {
    var offs = T.map(function (P) { return dot(sub(P, frame.Q), frame.n); });
    var pts = [];
    for (var k = 0; k < 3; k++) {
      var A = T[k], B = T[(k + 1) % 3], oa = offs[k], ob = offs[(k + 1) % 3];
      if (oa === 0) pts.push(to2(frame, A));
      if ((oa < 0 && ob > 0) || (oa > 0 && ob < 0)) pts.push(to2(frame, lerpPoint(A, B, oa / (oa - ob))));
    }
    if (pts.length < 2) return null;
    return [pts[0], pts[pts.length - 1]];
  }

  /* The view: a frame fitted into a width × height viewport, zoomed and panned. */
  function View(frame, opts) {
    this.frame = frame;
    this.mode = frame.mode;
    this.width = opts.width;
    this.height = opts.height;
    var b = opts.bounds;
    var pad = opts.pad === undefined ? 0.1 : opts.pad;
    var margin = opts.margin || [40, 40, 40, 40];   /* top right bottom left, px */
    var w = Math.max(1, this.width - margin[1] - margin[3]);
    var h = Math.max(1, this.height - margin[0] - margin[2]);
    var sa = (b.a1 - b.a0) * (1 + 2 * pad), sb = (b.b1 - b.b0) * (1 + 2 * pad);
    this.k0 = Math.min(w / sa, h / sb);
    this.zoom = opts.zoom || 1;
    this.k = this.k0 * this.zoom;
    this.ca = (b.a0 + b.a1) / 2;
    this.cb = (b.b0 + b.b1) / 2;
    this.cx = margin[3] + w / 2 + (opts.pan ? opts.pan[0] : 0);
    this.cy = margin[0] + h / 2 + (opts.pan ? opts.pan[1] : 0);
    var tl = this.inv([0, 0]), br = this.inv([this.width, this.height]);
    this.visible = {a0: tl[0], a1: br[0], b0: tl[1], b1: br[1]};
  }
  View.prototype.to2 = function (P) { return to2(this.frame, P); };
  View.prototype.dir2 = function (D) { return [dot(D, this.frame.ex), dot(D, this.frame.ey)]; };
  View.prototype.off = function (P) { return dot(sub(P, this.frame.Q), this.frame.n); };
  /* Plane coordinates → SVG pixels. */
  View.prototype.s2 = function (p) { return [this.cx + (p[0] - this.ca) * this.k, this.cy + (p[1] - this.cb) * this.k]; };
  /* World point → SVG pixels: the one projection every diagram uses. */
  View.prototype.pt = function (P) { return this.s2(to2(this.frame, P)); };
  /* SVG pixels → plane coordinates. */
  View.prototype.inv = function (q) { return [(q[0] - this.cx) / this.k + this.ca, (q[1] - this.cy) / this.k + this.cb]; };
  View.prototype.len = function (worldLength) { return worldLength * this.k; };
  /* World length of `px` screen pixels. */
  View.prototype.world = function (px) { return px / this.k; };
  /* True when the ray P0 + tV lies in the drawing plane (drawn solid, else dashed). */
  View.prototype.inPlane = function (P0, V) {
    var tol = this.world(0.5);
    return Math.abs(this.off(P0)) < tol && Math.abs(dot(norm(V), this.frame.n)) < 1e-6;
  };
  /* The range [s0, s1] of s for which the 2D line p + s·dir is inside the viewport
   * (grown by `grow` px), or null. */
  View.prototype.clip2 = function (p, dir, grow) {
    var g = this.world(grow || 0), v = this.visible;
    var lo = [v.a0 - g, v.b0 - g], hi = [v.a1 + g, v.b1 + g];
    var s0 = -Infinity, s1 = Infinity;
    for (var i = 0; i < 2; i++) {
      if (Math.abs(dir[i]) < 1e-15) {
        if (p[i] < lo[i] || p[i] > hi[i]) return null;
        continue;
      }
      var u = (lo[i] - p[i]) / dir[i], w = (hi[i] - p[i]) / dir[i];
      s0 = Math.max(s0, Math.min(u, w));
      s1 = Math.min(s1, Math.max(u, w));
    }
    return s0 <= s1 ? [s0, s1] : null;
  };
  /* The visible part [t0, t1] of the ray P0 + tV with t in [tmin, tmax], or null. */
  View.prototype.rayRange = function (P0, V, tmin, tmax, grow) {
    var d = this.dir2(V);
    var lo = isFinite(tmin) ? tmin : -1e12, hi = isFinite(tmax) ? tmax : 1e12;
    if (Math.hypot(d[0], d[1]) < 1e-12) return [lo, Math.max(lo, Math.min(hi, lo))];
    var r = this.clip2(this.to2(P0), d, grow || 0);
    if (!r) return null;
    var t0 = Math.max(lo, r[0]), t1 = Math.min(hi, r[1]);
    return t0 <= t1 ? [t0, t1] : null;
  };

  RS.geom = {
    num: num, vec: vec, isVec: isVec, finite: finite,
    add: add, sub: sub, scale: scale, dot: dot, cross: cross, len: len, norm: norm,
    lerpPoint: lerpPoint, rayAt: rayAt, niceStep: niceStep,
    cameraInfo: cameraInfo, makeFrame: makeFrame, to2: to2, contextBounds: contextBounds,
    sphereSection: sphereSection, planeSection: planeSection, triangleSection: triangleSection,
    View: View
  };
})(window.RS = window.RS || {});
