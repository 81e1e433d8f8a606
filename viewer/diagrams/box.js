/* diagrams/box.js: an axis-aligned box min..max as its section with the drawing plane
 * (a convex polygon; the outline of its projection when the plane misses it), and the
 * lecture's ray–box test:
 *   box  the three faces that face the ray (chosen by the signs of V), each as its
 *        plane's line and, solid, the part of it that is the face; the candidate point
 *        P = P0 + tV of each on the ray, inside its face or not; the far faces too when
 *        the origin is inside the box (the exit). An inset lists the faces' numbers. */
(function (RS) {
  'use strict';
  var S = RS.svg, G = RS.geom, F = RS.format, D = RS.draw;

  /* The texts of this file's steps, beside their drawing and formula. */
  RS.i18n.add({
    'view.box.faces': {pt: 'Faces testadas', en: 'Faces tried'},
    'word.nearest': {pt: 'mais próximo', en: 'nearest'},
    'word.farfaces': {pt: 'faces de trás (saída)', en: 'far faces (the exit)'},
    'word.face': {pt: 'face', en: 'face'},
    'word.insideface': {pt: 'dentro', en: 'inside'},
    'word.frontfaces': {pt: 'Faces viradas para o raio', en: 'Faces facing the ray'},
    'word.exitfaces': {pt: 'A origem está dentro da caixa: nenhuma face da frente está à frente dela, as faces de trás dão a saída', en: 'The origin is inside the box: no front face lies ahead of it, the far faces give the exit'},
    'word.parallel.face': {pt: 'o raio é paralelo a esta face', en: 'the ray is parallel to this face'},
    'kind.box': {pt: 'Raio–caixa: faces da frente', en: 'Ray–box: front faces'},
    'explain.box': {pt: 'As três faces viradas para o raio (escolhidas pelos sinais de V): para cada uma t = −(P₀·N + d) / (V·N) e P = P₀ + tV; fica a mais próxima cujo P está dentro da sua face.', en: 'The three faces that face the ray (chosen by the signs of V): for each, t = −(P₀·N + d) / (V·N) and P = P₀ + tV; keep the closest whose P lies inside its face.'},
    'note.box.axis_parallel': {pt: 'V tem uma componente nula: esse eixo não tem face da frente', en: 'V has a zero component: that axis has no front face'},
    'note.box.axis_parallel.body': {
      pt: 'V.{axis} = 0: o raio é paralelo às duas faces {axis}, então nenhuma delas está de frente para ele e dividir por V.{axis} daria ±inf; só os outros eixos têm uma face da frente.',
      en: 'V.{axis} = 0: the ray is parallel to the two {axis} faces, so neither faces it and dividing by V.{axis} would give ±inf; only the other axes have a front face.'},
    'note.box.origin_inside': {pt: 'A origem está dentro da caixa', en: 'The origin is inside the box'},
    'note.box.origin_inside.body': {
      pt: 'A origem está dentro da caixa (ou na sua superfície): todas as faces da frente ficam atrás dela (a entrada é em t = {t_entry:.6} ≤ ε), então as três faces da aula não dão interseção. O raystep intersecta as três faces do fundo e toma a saída, t = {t:.6}.',
      en: 'The origin is inside the box (or on its surface): every front face lies behind it (the entry is at t = {t_entry:.6} ≤ ε), so the lecture’s three faces report no hit. raystep intersects the three far faces instead and takes the exit, t = {t:.6}.'}
  });

  var AXES = {x: 0, y: 1, z: 2};

  var tr = D.tr;

  function drawBox(view, lo, hi, name, cls) {
    var g = S.g('rs-obj rs-obj-box ' + (cls || ''));
    var b = D.boxPoints(view, lo, hi);
    if (!b || b.pts.length < 2) return g;
    g.appendChild(S.poly(b.pts, true, 'rs-shape' + (b.projected ? ' rs-projected' : '')));
    if (name) {
      var p = D.topLeft(b.pts);
      g.appendChild(S.text([p[0] + 6, p[1] - 7], name, 'rs-label rs-label-obj'));
    }
    return g;
  }

  RS.shapes.box = function (obj, view, cls) {
    var lo = G.vec(obj.min) || (obj.bounds && G.vec(obj.bounds.min)), hi = G.vec(obj.max) || (obj.bounds && G.vec(obj.bounds.max));
    return drawBox(view, lo, hi, D.objectName(view, obj.id), cls);
  };
  RS.box = {draw: drawBox};

  /* The face x_axis = min or max of the box, as its 4 corners. */
  function faceCorners(lo, hi, axis, side) {
    var a = AXES[axis], u = (a + 1) % 3, w = (a + 2) % 3, val = side === 'min' ? lo[a] : hi[a];
    return [[lo[u], lo[w]], [hi[u], lo[w]], [hi[u], hi[w]], [lo[u], hi[w]]].map(function (q) {
      var P = [0, 0, 0];
      P[a] = val; P[u] = q[0]; P[w] = q[1];
      return P;
    });
  }

  function faceName(face) { return face.axis + ' ' + face.side; }

  RS.diagrams.box = function (step, view) {
    var g = S.g('rs-step rs-step-box');
    var lo = G.vec(step.min), hi = G.vec(step.max), P0 = G.vec(step.P0), V = G.vec(step.V);
    var name = D.objectName(view, step.object);
    g.appendChild(drawBox(view, lo, hi, name, 'rs-focus'));
    var faces = Array.isArray(step.faces) ? step.faces : [];
    var t = G.num(step.t);
    var chosenIdx = -1;
    faces.forEach(function (fc, k) { if (step.hit && chosenIdx < 0 && fc.axis + fc.side === step.part) chosenIdx = k; });
    faces.forEach(function (fc, k) { if (step.hit && chosenIdx < 0 && G.num(fc.t) === t && fc.inside) chosenIdx = k; });
    var planar = view.mode !== 'top' && G.finite(lo) && G.finite(hi);
    /* The faces tried: far faces (the exit) only when the step needed them. */
    faces.forEach(function (fc, k) {
      var N = G.vec(fc.plane && fc.plane.N), d = G.num(fc.plane && fc.plane.d);
      var fg = S.g('rs-face ' + (fc.front === false ? 'rs-face-far ' : '') + (k === chosenIdx ? 'rs-face-chosen' : fc.inside ? 'rs-face-in' : 'rs-face-out'));
      if (planar && RS.plane) {
        var seg = RS.plane.sectionSegment(view, N, d);
        if (seg) fg.appendChild(S.line(seg.a, seg.b, 'rs-face-plane'));
      }
      if (G.finite(lo) && G.finite(hi) && AXES[fc.axis] !== undefined) {
        var C = faceCorners(lo, hi, fc.axis, fc.side);
        if (planar) {
          G.polygonSection(view.frame, C).forEach(function (s2) { fg.appendChild(S.line(view.s2(s2[0]), view.s2(s2[1]), 'rs-face-part')); });
        } else {
          fg.appendChild(S.poly(C.map(function (P) { return view.pt(P); }), true, 'rs-face-part rs-face-proj'));
        }
      }
      g.appendChild(fg);
    });
    g.appendChild(D.ray(view, P0, V, {cls: 'rs-ray-active', ticks: true}));
    if (!G.finite(P0) || !G.finite(V)) return g;
    if (!view.inPlane(P0, V)) g.appendChild(D.caption(view, tr(view, 'view.rayoff'), 1));
    /* Each face's candidate point on the ray, labelled by the face; far faces faint. */
    var order = faces.map(function (fc, k) { return k; }).filter(function (k) { return isFinite(G.num(faces[k].t)); })
      .sort(function (a, b) { return G.num(faces[a].t) - G.num(faces[b].t); });
    order.forEach(function (k, i) {
      var fc = faces[k], tk = G.num(fc.t), P = G.rayAt(P0, V, tk);
      var up = i % 2 === 0;
      var cls = k === chosenIdx ? 'rs-root-chosen' : fc.inside ? 'rs-root' : 'rs-root rs-missed';
      if (fc.front === false) cls += ' rs-far';
      if (tk < 0) g.appendChild(D.segment(view, P0, P, 'rs-behind'));
      g.appendChild(D.point(view, P, faceName(fc) + (fc.inside ? ' ✓' : ' ✗'), cls, up ? -16 : 8, up ? -12 : 19, k === chosenIdx ? 5.5 : 4.5));
    });
    if (chosenIdx >= 0) {
      var fc = faces[chosenIdx], Pc = G.vec(fc.P) || G.rayAt(P0, V, t);
      g.appendChild(D.vecArrow(view, Pc, G.vec(fc.plane && fc.plane.N), 44, 'N', 'rs-vec-n'));
    }
    g.appendChild(faceTable(view, step, faces, chosenIdx));
    return g;
  };

  function faceTable(view, step, faces, chosenIdx) {
    var rows = [];
    var far = false;
    faces.forEach(function (fc, k) {
      if (fc.front === false && !far) {
        far = true;
        rows.push({cells: [tr(view, 'word.farfaces')], cls: 'rs-row-head'});
      }
      var mark = k === chosenIdx ? '✓ ' + tr(view, 'word.nearest') : fc.inside ? '✓' : '✗';
      rows.push({cells: [faceName(fc), F.num(fc.VdotN, 3), F.num(fc.t, 4), mark],
                 cls: k === chosenIdx ? 'rs-row-now rs-row-hit' : (fc.inside ? '' : 'rs-row-off')});
    });
    var box = D.inset(view, 250, 44 + rows.length * 17, tr(view, 'view.box.faces'));
    box.g.appendChild(S.text([12, 38], tr(view, 'word.face'), 'rs-caption'));
    box.g.appendChild(S.text([104, 38], 'V·N', 'rs-caption', {'text-anchor': 'end'}));
    box.g.appendChild(S.text([166, 38], 't', 'rs-caption', {'text-anchor': 'end'}));
    box.g.appendChild(S.text([238, 38], tr(view, 'word.insideface'), 'rs-caption', {'text-anchor': 'end'}));
    D.table(box.g, 12, 56, 226, [{x: 0}, {x: 92, anchor: 'end'}, {x: 154, anchor: 'end'}, {x: 226, anchor: 'end'}], rows, 17);
    return box.g;
  }

  RS.formulas.box = function (step, ctx) {
    var f = F.formula, out = [];
    var faces = Array.isArray(step.faces) ? step.faces : [];
    var V = G.vec(step.V), P0 = G.vec(step.P0);
    var front = faces.filter(function (fc) { return fc.front !== false; });
    if (front.length) {
      var parts = front.map(function (fc) {
        var a = AXES[fc.axis];
        var sign = V && V[a] < 0 ? '< 0' : '> 0';
        return 'V_' + fc.axis + ' ' + sign + ' → ' + fc.axis + ' = ' + fc.side;
      });
      out.push(f(ctx.t('word.frontfaces') + ':  ' + parts.join(',  '), step));
    }
    var farShown = false;
    faces.forEach(function (fc) {
      if (fc.front === false && !farShown) {
        farShown = true;
        out.push({node: f(ctx.t('word.exitfaces'), step), tone: 'note'});
      }
      var N = G.vec(fc.plane && fc.plane.N);
      var v = Object.assign({}, fc, {d: fc.plane && fc.plane.d, P0dotN: P0 && N ? G.dot(P0, N) : null});
      if (fc.t === null || fc.t === undefined) {
        out.push({node: f(fc.axis + ' = ' + fc.side + ':  V·N = 0, ' + ctx.t('word.parallel.face'), v), tone: 'bad'});
        return;
      }
      var line = fc.axis + ' = ' + fc.side + ':  t = −(P_0·N + d) / (V·N) = −({P0dotN} + {d}) / {VdotN} = {t},  P = {P}  ' +
        (fc.inside ? '✓ ' + ctx.t('res.inside') : '✗ ' + ctx.t('res.outside'));
      out.push({node: f(line, v), tone: fc.inside ? 'ok' : 'bad'});
    });
    var v2 = {name: {text: ctx.objectName(step.object)}, t: step.t, part: {text: step.part ? String(step.part) : ''}};
    if (step.hit) out.push({node: f('→  t = {t}: ' + ctx.t('res.hit') + ' {name}, ' + ctx.t('word.face') + ' {part}', v2), tone: 'hit'});
    else out.push({node: f('→  ' + ctx.t('res.miss') + ' {name}', v2), tone: 'miss'});
    return out;
  };
})(window.RS = window.RS || {});
