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
    /* Point location (raystep locate) has no ray: the plane goes through the point. */
    var point = trace && trace.mode === 'locate' ? vec(trace.point) : null;
    if (finite(point)) Q = point;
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

  /* The plane that shows a quadric test's decision: through the test's ray P0 + tV
   * and the centre (a sphere's O, an ellipsoid's centre; for a cylinder or a cone the
   * point of its axis nearest the ray). In it the sphere's section is its great circle
   * and the ray's distance d to the centre is true, so a miss shows as d > r. Null when
   * the step is not such a test, or the centre lies on the ray (any plane through the
   * ray then holds it: the camera's will do). ey is turned to agree with `base`'s. */
  var TEST_KINDS = {'sphere.algebraic': 1, 'sphere.geometric': 1, ellipsoid: 1, cylinder: 1, cone: 1};
  function testCentre(step) {
    if (step.kind === 'ellipsoid') return vec(step.center);
    if (step.kind === 'cylinder' || step.kind === 'cone') {
      var B = vec(step.base), A = vec(step.axis), P0 = vec(step.P0), V = vec(step.V);
      if (!finite(B) || !finite(A) || !finite(P0) || !finite(V)) return null;
      /* Closest points of the lines B + sA and P0 + tV. */
      var w = sub(B, P0), a = dot(A, A), b = dot(A, V), c = dot(V, V), d = dot(A, w), e = dot(V, w);
      var den = a * c - b * b;
      var sAx = den > 1e-12 * a * c ? (b * e - c * d) / den : 0;
      return add(B, scale(A, sAx));
    }
    return vec(step.O);
  }
  function testFrame(step, base) {
    if (!step || !TEST_KINDS[step.kind]) return null;
    var P0 = vec(step.P0), V = vec(step.V), C = testCentre(step);
    if (!finite(P0) || !finite(V) || !finite(C) || !(len(V) > 0)) return null;
    var ex = norm(V), w = sub(C, P0);
    var ey = sub(w, scale(ex, dot(w, ex)));
    if (!(len(ey) > 1e-9 * Math.max(1, len(w)))) return null;
    ey = norm(ey);
    if (base && finite(base.ey) && dot(ey, base.ey) < 0) ey = scale(ey, -1);
    return {mode: 'ray', Q: P0, ex: ex, ey: ey, n: cross(ex, ey), test: true, centre: C};
  }

  /* What a test frame is fitted to: the ray's origin and the tested solid (its
   * centre and size), so that the decision fills the picture. */
  function testBounds(frame, step) {
    var C = frame.centre, P0 = vec(step.P0);
    var size = num(step.r);
    if (step.kind === 'ellipsoid' && Array.isArray(step.radii)) size = Math.max.apply(null, step.radii.map(num));
    if (step.kind === 'cylinder' || step.kind === 'cone') size = Math.max(num(step.radius), num(step.height));
    if (!(size > 0) || !isFinite(size)) return null;
    var c = to2(frame, C), p = to2(frame, P0), e = size * 1.25;
    return {a0: Math.min(p[0], c[0] - e), a1: Math.max(p[0], c[0] + e), b0: Math.min(p[1], c[1] - e), b1: Math.max(p[1], c[1] + e)};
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
        boxCorners(vec(o.bounds.min), vec(o.bounds.max)).forEach(function (C) { addP(C); });
      }
    }
    if (trace && trace.hit && finite(vec(trace.hit.P))) addP(vec(trace.hit.P));
    if (trace && trace.mode === 'locate' && finite(vec(trace.point))) addP(vec(trace.point));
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

  /* The segments where the planar polygon P[0..n-1] cuts the frame's plane (2D pairs;
   * several for a non-convex polygon): the edges' crossings sorted along the line of
   * intersection, taken in pairs (in, out, in, out, ...). */
  function polygonSection(frame, P) {
    var n = P.length;
    if (n < 3) return [];
    var offs = P.map(function (Q) { return dot(sub(Q, frame.Q), frame.n); });
    var pts = [];
    for (var k = 0; k < n; k++) {
      var oa = offs[k], ob = offs[(k + 1) % n];
      /* Half-open at the far end, so a vertex on the plane counts once. */
      if ((oa <= 0 && ob > 0) || (oa > 0 && ob <= 0)) {
        var s = oa / (oa - ob);
        pts.push(to2(frame, lerpPoint(P[k], P[(k + 1) % n], s)));
      }
    }
    if (pts.length < 2) return [];
    var dx = pts[1][0] - pts[0][0], dy = pts[1][1] - pts[0][1];
    for (var i = 2; i < pts.length && Math.hypot(dx, dy) < 1e-12; i++) { dx = pts[i][0] - pts[0][0]; dy = pts[i][1] - pts[0][1]; }
    pts.sort(function (a, b) { return (a[0] * dx + a[1] * dy) - (b[0] * dx + b[1] * dy); });
    var out = [];
    for (var j = 0; j + 1 < pts.length; j += 2) out.push([pts[j], pts[j + 1]]);
    return out;
  }

  /* Convex hull of 2D points (monotone chain), counter-clockwise in y-up terms. */
  function hull2(points) {
    var pts = points.slice().sort(function (a, b) { return a[0] - b[0] || a[1] - b[1]; });
    if (pts.length < 3) return pts;
    function cr(o, a, b) { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); }
    var lower = [], upper = [];
    for (var i = 0; i < pts.length; i++) {
      while (lower.length >= 2 && cr(lower[lower.length - 2], lower[lower.length - 1], pts[i]) <= 0) lower.pop();
      lower.push(pts[i]);
    }
    for (var j = pts.length - 1; j >= 0; j--) {
      while (upper.length >= 2 && cr(upper[upper.length - 2], upper[upper.length - 1], pts[j]) <= 0) upper.pop();
      upper.push(pts[j]);
    }
    return lower.slice(0, -1).concat(upper.slice(0, -1));
  }

  /* The polygon pts clipped to the rectangle [x0, x1] × [y0, y1] (Sutherland–Hodgman). */
  function clipPolygon(pts, x0, y0, x1, y1) {
    var out = pts;
    var edges = [[0, x0, 1], [0, x1, -1], [1, y0, 1], [1, y1, -1]];
    for (var e = 0; e < 4 && out.length; e++) {
      var ax = edges[e][0], lim = edges[e][1], sg = edges[e][2], inp = out;
      out = [];
      for (var i = 0; i < inp.length; i++) {
        var P = inp[i], Q = inp[(i + 1) % inp.length];
        var pin = (P[ax] - lim) * sg >= 0, qin = (Q[ax] - lim) * sg >= 0;
        if (pin) out.push(P);
        if (pin !== qin) {
          var s = (lim - P[ax]) / (Q[ax] - P[ax]);
          out.push([P[0] + (Q[0] - P[0]) * s, P[1] + (Q[1] - P[1]) * s]);
        }
      }
    }
    return out;
  }
  /* The segment a–b clipped to the rectangle (Liang–Barsky), or null. */
  function clipSegment(a, b, x0, y0, x1, y1) {
    var t0 = 0, t1 = 1, dx = b[0] - a[0], dy = b[1] - a[1];
    var p = [-dx, dx, -dy, dy], q = [a[0] - x0, x1 - a[0], a[1] - y0, y1 - a[1]];
    for (var i = 0; i < 4; i++) {
      if (p[i] === 0) { if (q[i] < 0) return null; continue; }
      var r = q[i] / p[i];
      if (p[i] < 0) { if (r > t1) return null; if (r > t0) t0 = r; }
      else { if (r < t0) return null; if (r < t1) t1 = r; }
    }
    return [[a[0] + dx * t0, a[1] + dy * t0], [a[0] + dx * t1, a[1] + dy * t1]];
  }

  /* The 8 corners of the box lo..hi. */
  function boxCorners(lo, hi) {
    var c = [];
    for (var m = 0; m < 8; m++) c.push([m & 1 ? hi[0] : lo[0], m & 2 ? hi[1] : lo[1], m & 4 ? hi[2] : lo[2]]);
    return c;
  }
  var BOX_EDGES = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]];

  /* The convex polygon (2D, in order) where the box lo..hi cuts the frame's plane, or null. */
  function boxSection(frame, lo, hi) {
    var C = boxCorners(lo, hi);
    var offs = C.map(function (P) { return dot(sub(P, frame.Q), frame.n); });
    var pts = [];
    for (var k = 0; k < 8; k++) if (offs[k] === 0) pts.push(to2(frame, C[k]));
    for (var e = 0; e < 12; e++) {
      var a = BOX_EDGES[e][0], b = BOX_EDGES[e][1], oa = offs[a], ob = offs[b];
      if ((oa < 0 && ob > 0) || (oa > 0 && ob < 0)) pts.push(to2(frame, lerpPoint(C[a], C[b], oa / (oa - ob))));
    }
    if (pts.length < 3) return null;
    var h = hull2(pts);
    return h.length >= 3 ? h : null;
  }

  /* Marching squares: the curves fn(x, y) = 0 over [x0, x1] × [y0, y1] sampled on an
   * nx × ny grid, as polylines ({pts, closed}). Negative values are inside; saddles
   * are resolved by the value at the cell's centre. */
  function contour(fn, x0, x1, y0, y1, nx, ny) {
    var dx = (x1 - x0) / nx, dy = (y1 - y0) / ny, W = nx + 1;
    var v = new Float64Array(W * (ny + 1));
    for (var j = 0; j <= ny; j++) for (var i = 0; i <= nx; i++) {
      var f = fn(x0 + i * dx, y0 + j * dy);
      v[j * W + i] = isFinite(f) ? f : 1e30;
    }
    var nH = nx * (ny + 1);
    var pt = new Map(), adj = new Map(), segs = [];
    function edgePoint(id, ia, ib, xa, ya, xb, yb) {
      if (!pt.has(id)) {
        var a = v[ia], b = v[ib], s = a / (a - b);
        pt.set(id, [xa + (xb - xa) * s, ya + (yb - ya) * s]);
      }
      return id;
    }
    function link(e1, e2) {
      var s = segs.length;
      segs.push([e1, e2]);
      (adj.get(e1) || adj.set(e1, []).get(e1)).push(s);
      (adj.get(e2) || adj.set(e2, []).get(e2)).push(s);
    }
    for (var cj = 0; cj < ny; cj++) for (var ci = 0; ci < nx; ci++) {
      var i00 = cj * W + ci, i10 = i00 + 1, i01 = i00 + W, i11 = i01 + 1;
      var c = (v[i00] < 0 ? 1 : 0) | (v[i10] < 0 ? 2 : 0) | (v[i11] < 0 ? 4 : 0) | (v[i01] < 0 ? 8 : 0);
      if (c === 0 || c === 15) continue;
      var X0 = x0 + ci * dx, Y0 = y0 + cj * dy, X1 = X0 + dx, Y1 = Y0 + dy;
      var E = {};
      if ((c & 1) !== ((c & 2) >> 1)) E.b = edgePoint(cj * nx + ci, i00, i10, X0, Y0, X1, Y0);
      if (((c & 2) >> 1) !== ((c & 4) >> 2)) E.r = edgePoint(nH + cj * W + ci + 1, i10, i11, X1, Y0, X1, Y1);
      if (((c & 8) >> 3) !== ((c & 4) >> 2)) E.t = edgePoint((cj + 1) * nx + ci, i01, i11, X0, Y1, X1, Y1);
      if ((c & 1) !== ((c & 8) >> 3)) E.l = edgePoint(nH + cj * W + ci, i00, i01, X0, Y0, X0, Y1);
      if (c === 5 || c === 10) {
        var centre = (v[i00] + v[i10] + v[i11] + v[i01]) / 4 < 0;
        if ((c === 5) === centre) { link(E.b, E.r); link(E.t, E.l); }
        else { link(E.b, E.l); link(E.r, E.t); }
      } else {
        var ks = [E.b, E.r, E.t, E.l].filter(function (x) { return x !== undefined; });
        link(ks[0], ks[1]);
      }
    }
    /* Chain the segments: open curves from the grid's border first, then loops. */
    var used = new Uint8Array(segs.length), out = [];
    function walk(startEdge, s0) {
      var pts = [pt.get(startEdge)], e = startEdge, s = s0;
      while (s !== undefined && !used[s]) {
        used[s] = 1;
        var seg = segs[s], next = seg[0] === e ? seg[1] : seg[0];
        pts.push(pt.get(next));
        e = next;
        var list = adj.get(e), ns;
        for (var q = 0; q < list.length; q++) if (!used[list[q]]) { ns = list[q]; break; }
        s = ns;
      }
      return {pts: pts, closed: e === startEdge && pts.length > 3};
    }
    adj.forEach(function (list, e) { if (list.length === 1 && !used[list[0]]) out.push(walk(e, list[0])); });
    for (var s = 0; s < segs.length; s++) if (!used[s]) out.push(walk(segs[s][0], s));
    return out;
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
    cameraInfo: cameraInfo, makeFrame: makeFrame, testFrame: testFrame, testCentre: testCentre, testBounds: testBounds, to2: to2, contextBounds: contextBounds,
    sphereSection: sphereSection, planeSection: planeSection, triangleSection: triangleSection,
    polygonSection: polygonSection, hull2: hull2, clipPolygon: clipPolygon, clipSegment: clipSegment, boxCorners: boxCorners, boxSection: boxSection, contour: contour,
    View: View
  };
})(window.RS = window.RS || {});
