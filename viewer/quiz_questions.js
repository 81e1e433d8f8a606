/* quiz_questions.js: "predict the next step" (issue 15): the questions a decision step
 * asks before it shows its outcome, made from the step's own numbers, and their checking.
 * Every answer is a value the trace recorded (the discriminant's sign, the early exit, the
 * first edge whose test fails, the child visited next, ...), never one recomputed here.
 * Works in the page (RS.quiz) and in Node (module.exports), for the tests.
 *
 * A question: {id, kind, question (its name within the kind), step, type: 'choice' |
 * 'number' | 'click', prompt: {pt, en}, choices: [{value, label: {pt, en}}] (choice),
 * answer (a value, a number, or a point [x, y, z] for click), tolerance ({rel} or {abs}
 * for number; for click {abs} a world distance and {px} screen pixels, the larger wins),
 * explain: {pt, en} (the formula with its numbers, or the rule applied)}. */
(function (RS) {
  'use strict';

  /* The viewer's one number formatter (format.js: 4 significant digits, the decimal comma
   * in Portuguese); in Node it is loaded beside this file. */
  var F = RS.format || require('./format.js').format;
  /* The trace's codes (a reason, a decision) in words, as the step tree and the tables
   * say them (i18n.js: I.value), also loaded beside this file in Node. */
  var I = RS.i18n || require('./i18n.js').i18n;
  function show(x, lang) {
    if (Array.isArray(x)) return F.vec(x, 4, lang || 'en');
    /* The trace's "inf" as ∞, like every other number the viewer writes. */
    if (typeof x !== 'number' && typeof x !== 'string') return String(x);
    return F.num(x, 4, lang || 'en');
  }

  /* x for squaring: a negative number in parentheses, (−12,11)², never −12,11². */
  function base(x, lang) { return x < 0 ? '(' + show(x, lang) + ')' : show(x, lang); }

  function both(pt, en) { return {pt: pt, en: en}; }

  var YES_NO = [{value: true, label: both('sim', 'yes')}, {value: false, label: both('não', 'no')}];

  function choice(id, kind, k, prompt, choices, answer, explain) {
    return {id: id, kind: kind, step: k, type: 'choice', prompt: prompt, choices: choices, answer: answer,
            explain: explain};
  }

  function number(id, kind, k, prompt, answer, tolerance, explain) {
    return {id: id, kind: kind, step: k, type: 'number', prompt: prompt, answer: answer, tolerance: tolerance,
            explain: explain};
  }

  function isNum(v) { return typeof v === 'number' && isFinite(v); }

  /* Explanations: a function of the language, so numbers take its decimal mark. */
  function text(fn) { return {pt: fn('pt'), en: fn('en')}; }

  var MAKERS = {
    'camera.ray': function (s, k) {
      if (!Array.isArray(s.P) || !Array.isArray(s.P1) || !Array.isArray(s.P2)) return [];
      /* Right within a twentieth of the row P1 P2 (in world units: P is x/W of the way
       * along it, so up to a 20-pixel-wide image that is the pixel itself, and beyond it
       * the construction rather than the pixel), or within 8 screen pixels of P however
       * far the drawing is zoomed out: the dot drawn for P is 4.5 px in radius, and a
       * click on it or just beside it is a right answer. */
      var span = Math.hypot(s.P2[0] - s.P1[0], s.P2[1] - s.P1[1], s.P2[2] - s.P1[2]);
      return [{id: 'camera.ray.P', kind: s.kind, step: k, type: 'click',
               prompt: both('Clique onde fica P, o ponto da tela por onde passa o raio do pixel (' + s.i + ', ' + s.j + ').',
                            'Click where P is, the point of the screen the ray of pixel (' + s.i + ', ' + s.j + ') goes through.'),
               answer: s.P, tolerance: {abs: span / 20, px: 8},
               explain: text(function (l) {
                 return 'P = P1 + (x/W)·(P2 − P1), x = ' + show(s.x, l) + ', W = ' + s.W + ' → P = ' + show(s.P, l);
               })}];
    },
    'sphere.algebraic': function (s, k) {
      if (!isNum(s.discriminant)) return [];
      var sign = s.discriminant > 0 ? 'pos' : (s.discriminant < 0 ? 'neg' : 'zero');
      var q = [choice('sphere.algebraic.sign', s.kind, k,
        both('Qual é o sinal do discriminante Δ = b² − 4ac?', 'What is the sign of the discriminant Δ = b² − 4ac?'),
        [{value: 'neg', label: both('Δ < 0 (erra)', 'Δ < 0 (miss)')},
         {value: 'zero', label: both('Δ = 0 (tangente)', 'Δ = 0 (tangent)')},
         {value: 'pos', label: both('Δ > 0 (duas raízes)', 'Δ > 0 (two roots)')}],
        sign, text(function (l) {
          return 'Δ = ' + base(s.b, l) + '² − 4·' + base(s.a, l) + '·' + base(s.c, l) + ' = ' + show(s.discriminant, l);
        }))];
      if (isNum(s.t0))
        q.push(number('sphere.algebraic.t0', s.kind, k,
          both('Quanto vale t0 = (−b − √Δ) / 2a? (1 % de tolerância)', 'What is t0 = (−b − √Δ) / 2a? (within 1 %)'),
          s.t0, {rel: 0.01}, text(function (l) {
            return 't0 = (' + show(-s.b, l) + ' − √' + show(s.discriminant, l) + ') / (2·' + show(s.a, l) + ') = ' + show(s.t0, l);
          })));
      return q;
    },
    'sphere.geometric': function (s, k) {
      if (!('exit' in s)) return [];
      return [choice('sphere.geometric.exit', s.kind, k,
        both('O teste geométrico sai cedo (t_ca < 0 com a origem fora, ou d² > r²)?',
             'Does the geometric test exit early (t_ca < 0 with the origin outside, or d² > r²)?'),
        YES_NO, s.exit !== null, text(function (l) {
          return 't_ca = L·V = ' + show(s.t_ca, l) + ', d² = L·L − t_ca² = ' + show(s.d2, l) + ', r² = ' + show(s.r2, l) +
            (s.exit ? ' → ' + s.exit : '');
        }))];
    },
    'plane': function (s, k) {
      if (!isNum(s.VdotN)) return [];
      var q = [choice('plane.parallel', s.kind, k,
        both('O raio é paralelo ao plano (V·N = 0)?', 'Is the ray parallel to the plane (V·N = 0)?'),
        YES_NO, s.VdotN === 0, text(function (l) { return 'V·N = ' + show(s.VdotN, l); }))];
      if (isNum(s.t))
        q.push(number('plane.t', s.kind, k,
          both('Quanto vale t = −(P0·N + d) / (V·N)? (1 % de tolerância)', 'What is t = −(P0·N + d) / (V·N)? (within 1 %)'),
          s.t, {rel: 0.01}, text(function (l) {
            return 't = −(' + show(s.P0dotN, l) + ' + ' + show(s.d, l) + ') / ' + show(s.VdotN, l) + ' = ' + show(s.t, l);
          })));
      return q;
    },
    'triangle.edges': function (s, k) {
      if (!Array.isArray(s.edges) || s.edges.length !== 3 || !Array.isArray(s.P)) return [];
      var dots = text(function (l) {
        return s.edges.map(function (ed, n) { return '(P − P0)·N' + (n + 1) + ' = ' + show(ed.dot, l); }).join(' · ');
      });
      if (!s.facing)
        return [choice('triangle.edges.inside', s.kind, k,
          both('O triângulo está de costas: os três sinais concordam (P dentro)?',
               'The triangle faces away: do the three signs agree (P inside)?'),
          YES_NO, s.inside, dots)];
      /* Facing the ray, an edge rejects P when its dot is negative beyond its rounding. */
      var first = 'none';
      for (var e = 0; e < 3 && first === 'none'; e++) if (!s.edges[e].inside && !s.edges[e].on_edge) first = e + 1;
      if ((first === 'none') !== s.inside) return [];
      return [choice('triangle.edges.first', s.kind, k,
        both('Qual aresta rejeita P primeiro (o primeiro (P − P0)·N negativo)?',
             'Which edge rejects P first (the first negative (P − P0)·N)?'),
        [1, 2, 3].map(function (n) { return {value: n, label: both('aresta ' + n, 'edge ' + n)}; })
          .concat([{value: 'none', label: both('nenhuma: P está dentro', 'none: P is inside')}]),
        first, dots)];
    },
    'triangle.barycentric': function (s, k) {
      if (!isNum(s.alpha)) return [];
      return [number('triangle.barycentric.alpha', s.kind, k,
        both('Quanto vale α = Área(T1 T2 P) / Área(T1 T2 T3)? (±0,01)', 'What is α = Area(T1 T2 P) / Area(T1 T2 T3)? (±0.01)'),
        s.alpha, {abs: 0.01}, text(function (l) {
          return 'α = ' + show(s.area_alpha, l) + ' / ' + show(s.area, l) + ' = ' + show(s.alpha, l);
        }))];
    },
    'scene.closest': function (s, k) {
      if (typeof s.accepted !== 'boolean' || s.t === null) return [];
      return [choice('scene.closest.accepted', s.kind, k,
        both('Este candidato vira o novo mais próximo (min_t)?', 'Does this candidate become the new closest (min_t)?'),
        YES_NO, s.accepted, text(function (l) {
          return 't = ' + show(s.t, l) + ' → ' + I.value('reason', s.reason, l) + ', min_t = ' + show(s.min_t, l);
        }))];
    },
    'bounds.visit': function (s, k) {
      if (typeof s.decision !== 'string') return [];
      return [choice('bounds.visit.break', s.kind, k,
        both('O laço para aqui (o volume limítrofe começa depois de min_t)?',
             'Does the loop stop here (the bounding volume starts beyond min_t)?'),
        YES_NO, s.decision === 'break', text(function (l) {
          return (l === 'pt' ? 't do volume = ' : 'the volume\'s t = ') + show(s.bv_t, l) + ', min_t = ' + show(s.min_t, l) + ' → ' + I.value('decision', s.decision, l);
        }))];
    },
    'grid.cell': function (s, k) {
      if (s.decision !== 'next' || typeof s.next_axis !== 'string' || !Array.isArray(s.tMax)) return [];
      return [choice('grid.cell.next_axis', s.kind, k,
        both('A próxima célula fica ao longo de qual eixo (o menor tMax)?', 'Along which axis is the next cell (the smallest tMax)?'),
        ['x', 'y', 'z'].map(function (a) { return {value: a, label: both(a, a)}; }),
        s.next_axis, text(function (l) {
          return 'tMax = ' + F.vec(s.tMax, 4, l) + ' → ' + s.next_axis;
        }))];
    },
    'octree.cell': function (s, k) {
      if (s.decision !== 'next' || typeof s.exit_face !== 'string') return [];
      return [choice('octree.cell.exit_face', s.kind, k,
        both('Por qual face o raio sai desta célula (a vizinha seguinte)?', 'Through which face does the ray leave this cell (the next neighbour)?'),
        ['-x', '+x', '-y', '+y', '-z', '+z'].map(function (f) { return {value: f, label: both(f, f)}; }),
        s.exit_face, text(function (l) { return 't_exit = ' + show(s.t_exit, l) + ' → ' + s.exit_face; }))];
    },
    'bsp.node': function (s, k) {
      if (s.leaf || typeof s.decision !== 'string' || typeof s.near_side !== 'string') return [];
      var explain = text(function (l) {
        return 'P0·N + d = ' + show(s.P0dotN_plus_d, l) + ', dist = ' + show(s.dist, l) + ' → ' + I.value('decision', s.decision, l);
      });
      return [
        choice('bsp.node.near_side', s.kind, k,
          both('De que lado do plano está a origem do raio (o lado próximo)?', 'On which side of the plane is the ray\'s origin (the near side)?'),
          [{value: 'positive', label: both('positivo', 'positive')}, {value: 'negative', label: both('negativo', 'negative')}],
          s.near_side, explain),
        choice('bsp.node.far_visited', s.kind, k,
          both('O lado distante é visitado?', 'Is the far side visited?'),
          YES_NO, s.decision === 'both' || s.decision === 'far', explain)];
    },
    'shade': function (s, k) {
      if (!Array.isArray(s.lights)) return [];
      return s.lights.filter(function (L) { return L.facing && typeof L.shadowed === 'boolean'; }).map(function (L) {
        return choice('shade.shadowed', s.kind, k,
          both('A luz ' + (L.light + 1) + ' está bloqueada (P em sombra)?', 'Is light ' + (L.light + 1) + ' blocked (P in shadow)?'),
          YES_NO, L.shadowed, text(function (l) {
            return 'N·L = ' + show(L.NdotL, l) + '; ' + (l === 'pt' ? 'raio de sombra: passo ' : 'shadow ray: step ') + L.shadow_step;
          }));
      });
    }
  };

  /* The bvh.node question needs the trace: the child visited first is the first of its
   * children whose node the trace visits next. */
  function bvhQuestion(steps, k) {
    var s = steps[k];
    if (s.leaf || s.pruned || !Array.isArray(s.children)) return [];
    var hit = s.children.filter(function (c) { return c.hit; });
    if (hit.length < 2) return [];
    var ids = hit.map(function (c) { return c.node; });
    var next = null;
    for (var n = k + 1; n < steps.length && next === null; n++)
      if (steps[n].kind === 'bvh.node' && ids.indexOf(steps[n].node) >= 0) next = steps[n].node;
    if (next === null) return [];
    return [choice('bvh.node.first_child', s.kind, k,
      both('Qual filho é visitado primeiro (o de menor t_entry)?', 'Which child is visited first (the one with the smallest t_entry)?'),
      hit.map(function (c) { return {value: c.node, label: both('nó ' + c.node, 'node ' + c.node)}; }),
      next, text(function (l) {
        return hit.map(function (c) { return (l === 'pt' ? 'nó ' : 'node ') + c.node + ': t_entry = ' + show(c.t_entry, l); }).join(' · ');
      }))];
  }

  /* The questions of step k of a trace (none for a step that decides nothing). Each
   * question's id is its step's kind and its name (q.question): sphere.algebraic.t0. */
  function questionsFor(trace, k) {
    var s = trace.steps[k];
    if (!s) return [];
    var make = s.kind === 'bvh.node' ? function () { return bvhQuestion(trace.steps, k); } : MAKERS[s.kind];
    return make ? make(s, k).map(function (q) { q.question = q.id.slice(s.kind.length + 1); return q; }) : [];
  }

  /* The kinds with questions (for the tests and the summary). */
  var KINDS = Object.keys(MAKERS).concat(['bvh.node']);

  /* Each kind's question names: what an instructor's "quiz" in lesson.json may choose
   * (lessons/make_traces.js checks its entries against this table). */
  var QUESTIONS = {
    'camera.ray': ['P'], 'sphere.algebraic': ['sign', 't0'], 'sphere.geometric': ['exit'], 'plane': ['parallel', 't'],
    'triangle.edges': ['first', 'inside'], 'triangle.barycentric': ['alpha'], 'scene.closest': ['accepted'],
    'bounds.visit': ['break'], 'bvh.node': ['first_child'], 'grid.cell': ['next_axis'], 'octree.cell': ['exit_face'],
    'bsp.node': ['near_side', 'far_visited'], 'shade': ['shadowed']
  };

  /* The questions of step k that an instructor's choice keeps: `picks` is the trace's
   * list from lesson.json ([{kind, question, step (optional)}]); without one, all. */
  function chosenFor(trace, k, picks) {
    var qs = questionsFor(trace, k);
    if (!Array.isArray(picks)) return qs;
    return qs.filter(function (q) {
      return picks.some(function (p) {
        return p && p.kind === q.kind && p.question === q.question && (p.step === undefined || p.step === k);
      });
    });
  }

  /* Whether `given` answers q: the same choice; a number within the tolerance (inclusive);
   * a clicked point within the distance. */
  function check(q, given) {
    if (q.type === 'choice') return given === q.answer;
    if (q.type === 'number') {
      var x = typeof given === 'string' ? F.parse(given) : given;
      if (typeof x !== 'number' || !isFinite(x)) return false;
      var room = q.tolerance.abs !== undefined ? q.tolerance.abs : Math.abs(q.answer) * q.tolerance.rel;
      return Math.abs(x - q.answer) <= room;
    }
    if (q.type === 'click') {
      /* A point in space (3 numbers): its distance to P. A click on a drawing,
       * {point, n, px}: the point of the drawing plane clicked, the plane's unit normal,
       * the world length of one screen pixel there; the distance is then measured in the
       * plane, from P seen on the drawing (P less its offset along n). */
      var C = Array.isArray(given) ? given : given && given.point, n = given && given.n;
      if (!Array.isArray(C) || C.length !== 3 || !C.every(isNum)) return false;
      var d = [q.answer[0] - C[0], q.answer[1] - C[1], q.answer[2] - C[2]];
      if (Array.isArray(n) && n.length === 3 && n.every(isNum)) {
        var off = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
        d = [d[0] - off * n[0], d[1] - off * n[1], d[2] - off * n[2]];
      }
      var px = given && isNum(given.px) && given.px > 0 && isNum(q.tolerance.px) ? given.px * q.tolerance.px : 0;
      return Math.hypot(d[0], d[1], d[2]) <= Math.max(q.tolerance.abs, px);
    }
    return false;
  }

  RS.quiz = {questionsFor: questionsFor, chosenFor: chosenFor, check: check, KINDS: KINDS, QUESTIONS: QUESTIONS, show: show};
})(typeof window !== 'undefined' ? (window.RS = window.RS || {}) : module.exports);
