/* i18n.js: every label of the viewer in Portuguese (the lecture's language) and English.
 * RS.i18n.t(key, lang) returns the label, or the key itself when there is none. */
(function (RS) {
  'use strict';
  var L = {
    /* page */
    'app.title': {pt: 'raystep \u00b7 visualizador de tra\u00e7os', en: 'raystep \u00b7 trace viewer'},
    'app.lesson': {pt: 'Li\u00e7\u00e3o', en: 'Lesson'},
    'app.open': {pt: 'Abrir tra\u00e7o\u2026', en: 'Open trace\u2026'},
    'app.lang': {pt: 'Idioma', en: 'Language'},
    'app.theme': {pt: 'Tema', en: 'Theme'},
    'app.theme.light': {pt: 'Claro', en: 'Light'},
    'app.theme.dark': {pt: 'Escuro', en: 'Dark'},
    'app.empty.title': {pt: 'Nenhum tra\u00e7o aberto', en: 'No trace open'},
    'app.empty.text': {pt: 'Abra um ficheiro de tra\u00e7o (.json) ou arraste-o para esta p\u00e1gina. Um tra\u00e7o conta, passo a passo, o percurso do raio de um pixel:',
                       en: 'Open a trace file (.json) or drop it on this page. A trace tells, step by step, the journey of one pixel\u2019s ray:'},
    'app.drop': {pt: 'Largue o tra\u00e7o aqui', en: 'Drop the trace here'},
    'app.error': {pt: 'N\u00e3o foi poss\u00edvel abrir', en: 'Could not open'},
    'app.truncated': {pt: 'Tra\u00e7o truncado: s\u00f3 os primeiros passos foram gravados (max_steps).', en: 'Truncated trace: only the first steps were recorded (max_steps).'},
    'app.pixel': {pt: 'pixel', en: 'pixel'},
    'app.file': {pt: 'ficheiro', en: 'file'},
    'app.embedded': {pt: 'tra\u00e7o inclu\u00eddo', en: 'embedded trace'},
    /* view */
    'view.ray': {pt: 'Plano do raio', en: 'Ray plane'},
    'view.top': {pt: 'Vista de topo', en: 'Top view'},
    'view.reset': {pt: 'Repor vista', en: 'Reset view'},
    'view.svg': {pt: 'Exportar SVG', en: 'Export SVG'},
    'view.png': {pt: 'Exportar PNG', en: 'Export PNG'},
    'view.caption.ray': {pt: 'Plano por P\u2080 com V e right, visto de cima \u00b7 arrastar: mover \u00b7 roda: ampliar',
                         en: 'Plane through P\u2080 with V and right, seen from above \u00b7 drag: pan \u00b7 wheel: zoom'},
    'view.caption.top': {pt: 'Vista de topo ao longo de y (x \u2192 direita, z \u2192 baixo) \u00b7 arrastar: mover \u00b7 roda: ampliar',
                         en: 'Top view along y (x \u2192 right, z \u2192 down) \u00b7 drag: pan \u00b7 wheel: zoom'},
    'view.projected': {pt: 'projetado', en: 'projected'},
    'view.unit': {pt: 'unidade', en: 'unit'},
    'view.units': {pt: 'unidades', en: 'units'},
    'view.light': {pt: 'luz', en: 'light'},
    'view.eye': {pt: 'olho', en: 'eye'},
    'view.offplane': {pt: 'O est\u00e1 a {d} do plano do desenho: d e r aparecem projetados', en: 'O lies {d} off the drawing plane: d and r are drawn projected'},
    'view.rayoff': {pt: 'este raio sai do plano do desenho: aparece projetado (tracejado)', en: 'this ray leaves the drawing plane: drawn projected (dashed)'},
    'view.noline': {pt: 'o plano \u00e9 paralelo ao desenho', en: 'the plane is parallel to the drawing'},
    'view.triangle.plane': {pt: 'No plano do tri\u00e2ngulo', en: 'In the triangle\u2019s plane'},
    'view.quadratic': {pt: 'f(t) = a t\u00b2 + b t + c', en: 'f(t) = a t\u00b2 + b t + c'},
    'view.cameraDetail': {pt: 'A c\u00e2mara de perto', en: 'The camera, close up'},
    'view.offplane.slice': {pt: 'O est\u00e1 a {d} do plano do desenho: o c\u00edrculo \u00e9 o corte da esfera', en: 'O lies {d} off the drawing plane: the circle is the sphere\u2019s slice'},
    'view.phong': {pt: 'No ponto P: N, E, L, R', en: 'At the hit P: N, E, L, R'},
    'view.phong.note': {pt: 'plano de N e E; L, R projetados', en: 'plane of N and E; L, R projected'},
    'view.geoPlane': {pt: 'Plano de P\u2080, V, O (medidas reais)', en: 'Plane of P\u2080, V, O (true lengths)'},
    'view.image': {pt: 'Imagem', en: 'Image'},
    'view.nodiagram': {pt: 'sem diagrama para este tipo de passo', en: 'no diagram for this kind of step'},
    /* transport */
    'tr.first': {pt: 'Primeiro passo (Home)', en: 'First step (Home)'},
    'tr.prev': {pt: 'Passo anterior (\u2190)', en: 'Previous step (\u2190)'},
    'tr.play': {pt: 'Reproduzir / pausar (espa\u00e7o)', en: 'Play / pause (Space)'},
    'tr.next': {pt: 'Passo seguinte (\u2192)', en: 'Next step (\u2192)'},
    'tr.last': {pt: '\u00daltimo passo (End)', en: 'Last step (End)'},
    'tr.speed': {pt: 'Velocidade', en: 'Speed'},
    'tr.step': {pt: 'Passo', en: 'Step'},
    'tr.of': {pt: 'de', en: 'of'},
    'tr.timeline': {pt: 'Linha do tempo dos passos', en: 'Step timeline'},
    'tr.persec': {pt: 'passos/s', en: 'steps/s'},
    /* panel */
    'panel.formula': {pt: 'F\u00f3rmula', en: 'Formula'},
    'panel.values': {pt: 'Valores do passo', en: 'Step values'},
    'panel.notes': {pt: 'Armadilhas', en: 'Pitfalls'},
    'panel.tree': {pt: 'Passos', en: 'Steps'},
    'panel.lesson': {pt: 'Li\u00e7\u00e3o', en: 'Lesson'},
    'panel.thistrace': {pt: 'Este tra\u00e7o', en: 'This trace'},
    'panel.field': {pt: 'campo', en: 'field'},
    'panel.value': {pt: 'valor', en: 'value'},
    'panel.parent': {pt: 'dentro do passo', en: 'inside step'},
    'panel.result': {pt: 'Resultado', en: 'Result'},
    'panel.summary': {pt: 'Resumo do tra\u00e7o', en: 'Trace summary'},
    'panel.expand': {pt: 'expandir', en: 'expand'},
    'panel.collapse': {pt: 'recolher', en: 'collapse'},
    /* kinds */
    'kind.camera.ray': {pt: 'Raio atrav\u00e9s do pixel', en: 'Ray through the pixel'},
    'kind.scene.intersect': {pt: 'Interse\u00e7\u00e3o com a cena', en: 'Intersecting the scene'},
    'kind.scene.intersect.shadow': {pt: 'Raio de sombra', en: 'Shadow ray'},
    'kind.sphere.algebraic': {pt: 'Raio\u2013esfera: m\u00e9todo alg\u00e9brico', en: 'Ray\u2013sphere: algebraic method'},
    'kind.sphere.geometric': {pt: 'Raio\u2013esfera: m\u00e9todo geom\u00e9trico', en: 'Ray\u2013sphere: geometric method'},
    'kind.plane': {pt: 'Raio\u2013plano', en: 'Ray\u2013plane'},
    'kind.triangle.edges': {pt: 'Raio\u2013tri\u00e2ngulo: normais das arestas', en: 'Ray\u2013triangle: edge normals'},
    'kind.triangle.barycentric': {pt: 'Raio\u2013tri\u00e2ngulo: \u00e1reas baric\u00eantricas', en: 'Ray\u2013triangle: barycentric areas'},
    'kind.scene.closest': {pt: 'Interse\u00e7\u00e3o mais pr\u00f3xima (min_t)', en: 'Closest hit so far (min_t)'},
    'kind.shade': {pt: 'Cor do ponto (GetColor)', en: 'Colour of the hit (GetColor)'},
    'kind.unknown': {pt: 'Passo de tipo desconhecido', en: 'Step of an unknown kind'},
    /* one-line explanations */
    'explain.camera.ray': {pt: 'ConstructRayThroughPixel: P\u2081 e P\u2082 s\u00e3o as pontas da linha do pixel no plano de vis\u00e3o, P \u00e9 o centro do pixel e V a dire\u00e7\u00e3o unit\u00e1ria de P\u2080 para P.',
                           en: 'ConstructRayThroughPixel: P\u2081 and P\u2082 are the ends of the pixel\u2019s row on the view plane, P is the pixel\u2019s centre and V the unit direction from P\u2080 to P.'},
    'explain.scene.intersect': {pt: 'FindIntersection: testa cada objeto e guarda o menor t (min\\_t) entre t_{min} e t_{max}.',
                                en: 'FindIntersection: test every object and keep the smallest t (min\\_t) between t_{min} and t_{max}.'},
    'explain.scene.intersect.shadow': {pt: 'Raio de sombra de P para a luz: qualquer objeto com t_{min} < t < t_{max} (a dist\u00e2ncia \u00e0 luz) tapa a luz.',
                                       en: 'Shadow ray from P toward the light: any object with t_{min} < t < t_{max} (the distance to the light) blocks it.'},
    'explain.sphere.algebraic': {pt: 'Substituir P = P\u2080 + tV em |P \u2212 O|\u00b2 \u2212 r\u00b2 = 0 d\u00e1 a t\u00b2 + b t + c = 0; as ra\u00edzes s\u00e3o as interse\u00e7\u00f5es.',
                                 en: 'Substituting P = P\u2080 + tV into |P \u2212 O|\u00b2 \u2212 r\u00b2 = 0 gives a t\u00b2 + b t + c = 0; its roots are the hits.'},
    'explain.sphere.geometric': {pt: 'L vai de P\u2080 ao centro O; t_{ca} \u00e9 a proje\u00e7\u00e3o de L em V, d a dist\u00e2ncia de O ao raio e t_{hc} metade da corda.',
                                 en: 'L runs from P\u2080 to the centre O; t_{ca} is L projected on V, d the distance from O to the ray and t_{hc} half the chord.'},
    'explain.plane': {pt: 'Substituir P = P\u2080 + tV em P\u00b7N + d = 0 d\u00e1 t = \u2212(P\u2080\u00b7N + d) / (V\u00b7N).',
                      en: 'Substituting P = P\u2080 + tV into P\u00b7N + d = 0 gives t = \u2212(P\u2080\u00b7N + d) / (V\u00b7N).'},
    'explain.triangle.edges': {pt: 'Primeiro o plano do tri\u00e2ngulo d\u00e1 P; depois, para cada aresta, o plano por P\u2080 e pela aresta (normal N\u2081): P est\u00e1 dentro se estiver do mesmo lado das tr\u00eas.',
                               en: 'First the triangle\u2019s plane gives P; then for each edge the plane through P\u2080 and that edge (normal N\u2081): P is inside when it is on the same side of all three.'},
    'explain.triangle.barycentric': {pt: 'Primeiro o plano do tri\u00e2ngulo d\u00e1 P; depois P = T\u2081 + \u03b1(T\u2082 \u2212 T\u2081) + \u03b2(T\u2083 \u2212 T\u2081), com \u03b1 e \u03b2 raz\u00f5es de \u00e1reas.',
                                     en: 'First the triangle\u2019s plane gives P; then P = T\u2081 + \u03b1(T\u2082 \u2212 T\u2081) + \u03b2(T\u2083 \u2212 T\u2081), with \u03b1 and \u03b2 ratios of areas.'},
    'explain.scene.closest': {pt: 'No ciclo de FindIntersection: o candidato s\u00f3 \u00e9 aceite se t_{min} < t < min\\_t, e ent\u00e3o min\\_t = t.',
                              en: 'Inside FindIntersection\u2019s loop: a candidate is accepted only when t_{min} < t < min\\_t, and then min\\_t = t.'},
    'explain.shade': {pt: 'Ilumina\u00e7\u00e3o local: ambiente mais, para cada luz que n\u00e3o est\u00e1 na sombra, difusa kd(N\u00b7L) e especular ks(R\u00b7E)\u207f.',
                      en: 'Local illumination: ambient plus, for each light not in shadow, diffuse kd(N\u00b7L) and specular ks(R\u00b7E)\u207f.'},
    'explain.unknown': {pt: 'Este visualizador ainda n\u00e3o conhece este tipo de passo; os valores est\u00e3o todos na tabela.',
                        en: 'This viewer does not know this kind of step yet; all its values are in the table.'},
    /* results and words */
    'res.hit': {pt: 'acerta', en: 'hit'},
    'res.miss': {pt: 'falha', en: 'miss'},
    'res.inside': {pt: 'dentro', en: 'inside'},
    'res.outside': {pt: 'fora', en: 'outside'},
    'res.accepted': {pt: 'aceite: min_t = t', en: 'accepted: min_t = t'},
    'reason.hit': {pt: 't_{min} < t < min\\_t: aceite, min\\_t passa a t', en: 't_{min} < t < min\\_t: accepted, min\\_t becomes t'},
    'reason.miss': {pt: 'sem interse\u00e7\u00e3o: min\\_t fica', en: 'no intersection: min\\_t stays'},
    'reason.behind': {pt: 't \u2264 t_{min} (atr\u00e1s da origem ou na pr\u00f3pria superf\u00edcie): rejeitado', en: 't \u2264 t_{min} (behind the origin or on the surface itself): rejected'},
    'reason.farther': {pt: 't \u2265 min\\_t: mais longe do que o melhor at\u00e9 agora, rejeitado', en: 't \u2265 min\\_t: farther than the best so far, rejected'},
    'word.object': {pt: 'objeto', en: 'object'},
    'word.nothing': {pt: 'nada', en: 'nothing'},
    'word.primary': {pt: 'prim\u00e1rio', en: 'primary'},
    'word.shadow': {pt: 'sombra', en: 'shadow'},
    'word.shadowed': {pt: 'na sombra', en: 'in shadow'},
    'word.lit': {pt: 'iluminado', en: 'lit'},
    'word.behind': {pt: 'luz atr\u00e1s da superf\u00edcie', en: 'light behind the surface'},
    'word.blocker': {pt: 'tapada por', en: 'blocked by'},
    'word.edge': {pt: 'aresta', en: 'edge'},
    'word.candidates': {pt: 'candidatos', en: 'candidates'},
    'word.colour': {pt: 'cor', en: 'colour'},
    'word.steps': {pt: 'passos', en: 'steps'},
    'word.previous': {pt: 'anterior', en: 'previous'},
    'word.front': {pt: 'de frente', en: 'facing'},
    'word.back': {pt: 'de costas', en: 'back-facing'},
    'word.flipped': {pt: 'N foi invertida para o lado do raio', en: 'N was flipped to the ray\u2019s side'},
    'word.noroot': {pt: '\u0394 < 0: sem ra\u00edzes reais, o raio falha a esfera', en: '\u0394 < 0: no real roots, the ray misses the sphere'},
    'word.parallel': {pt: 'V\u00b7N = 0: raio paralelo ao plano', en: 'V\u00b7N = 0: the ray is parallel to the plane'},
    'word.exit.tca': {pt: 't_{ca} < 0 e P\u2080 fora da esfera: a esfera est\u00e1 atr\u00e1s, falha', en: 't_{ca} < 0 and P\u2080 outside: the sphere is behind, miss'},
    'word.exit.d2': {pt: 'd\u00b2 > r\u00b2: o raio passa ao lado, falha', en: 'd\u00b2 > r\u00b2: the ray passes beside it, miss'},
    'word.firstfail': {pt: 'o pseudo-c\u00f3digo da aula pararia aqui', en: 'the lecture\u2019s pseudo-code would stop here'},
    /* notes (pitfalls) */
    'note.sphere.t_ca_negative_inside': {pt: 't_ca < 0 com a origem dentro da esfera', en: 't_ca < 0 with the origin inside the sphere'},
    'note.triangle.back_facing': {pt: 'Tri\u00e2ngulo de costas para o raio', en: 'Triangle facing away from the ray'},
    'note.plane.parallel': {pt: 'Raio paralelo ao plano', en: 'Ray parallel to the plane'},
    'note.ray.self_hit': {pt: 'Auto-interse\u00e7\u00e3o (t \u2248 0)', en: 'Self-intersection (t \u2248 0)'},
    'note.ray.not_unit': {pt: 'V n\u00e3o \u00e9 unit\u00e1rio', en: 'V is not a unit vector'}
  };

  /* What each field means (tooltips of the values table). */
  var F = {
    i: ['coluna do pixel', 'pixel column'], j: ['linha do pixel (de cima)', 'pixel row (from the top)'],
    x: ['posi\u00e7\u00e3o horizontal da amostra, i + 0.5', 'horizontal sample position, i + 0.5'],
    y: ['posi\u00e7\u00e3o vertical da amostra, j + 0.5', 'vertical sample position, j + 0.5'],
    W: ['largura da imagem', 'image width'], H: ['altura da imagem', 'image height'],
    P0: ['origem do raio (o olho no raio prim\u00e1rio)', 'ray origin (the eye for the primary ray)'],
    towards: ['dire\u00e7\u00e3o para onde a c\u00e2mara olha', 'the direction the camera looks'],
    up: ['vetor up da cena', 'the scene\u2019s up vector'], right: ['towards \u00d7 up, normalizado', 'towards \u00d7 up, normalised'],
    up_prime: ['up\u2032 = right \u00d7 towards', 'up\u2032 = right \u00d7 towards'],
    d: ['dist\u00e2ncia ao plano de vis\u00e3o / termo d do plano', 'distance to the view plane / the plane\u2019s d'],
    theta: ['\u0398, meio \u00e2ngulo horizontal (graus)', '\u0398, horizontal half angle (degrees)'],
    tan_theta: ['tan \u0398', 'tan \u0398'], tan_phi: ['tan \u03a6 = tan \u0398 \u00b7 H / W', 'tan \u03a6 = tan \u0398 \u00b7 H / W'],
    v: ['altura da linha no plano de vis\u00e3o', 'height of the row on the view plane'],
    P1: ['ponta esquerda da linha do pixel', 'left end of the pixel\u2019s row'], P2: ['ponta direita da linha do pixel', 'right end of the pixel\u2019s row'],
    P: ['ponto: o pixel, ou a interse\u00e7\u00e3o', 'point: the pixel, or the hit'],
    V: ['dire\u00e7\u00e3o do raio (unit\u00e1ria)', 'ray direction (unit)'],
    purpose: ['raio prim\u00e1rio ou de sombra', 'primary or shadow ray'], accel: ['estrutura de acelera\u00e7\u00e3o', 'acceleration structure'],
    t_min: ['menor t aceite (\u03b5)', 'smallest accepted t (\u03b5)'], t_max: ['maior t aceite', 'largest accepted t'],
    object: ['id do objeto', 'object id'], prim: ['id da primitiva', 'primitive id'],
    t: ['par\u00e2metro ao longo do raio: P = P\u2080 + tV', 'parameter along the ray: P = P\u2080 + tV'],
    O: ['centro da esfera', 'sphere centre'], r: ['raio da esfera', 'sphere radius'],
    a: ['a = V\u00b7V', 'a = V\u00b7V'], b: ['b = 2 V\u00b7(P\u2080 \u2212 O)', 'b = 2 V\u00b7(P\u2080 \u2212 O)'], c: ['c = |P\u2080 \u2212 O|\u00b2 \u2212 r\u00b2', 'c = |P\u2080 \u2212 O|\u00b2 \u2212 r\u00b2'],
    discriminant: ['\u0394 = b\u00b2 \u2212 4ac', '\u0394 = b\u00b2 \u2212 4ac'], t0: ['raiz menor', 'smaller root'], t1: ['raiz maior', 'larger root'],
    hit: ['h\u00e1 interse\u00e7\u00e3o \u00e0 frente (t > \u03b5)', 'there is a hit in front (t > \u03b5)'],
    L: ['L = O \u2212 P\u2080 (esfera) ou dire\u00e7\u00e3o para a luz', 'L = O \u2212 P\u2080 (sphere) or the direction to the light'],
    t_ca: ['t do ponto mais pr\u00f3ximo de O: L\u00b7V', 't of the closest approach to O: L\u00b7V'], L2: ['L\u00b7L', 'L\u00b7L'],
    d2: ['d\u00b2 = L\u00b7L \u2212 t_ca\u00b2', 'd\u00b2 = L\u00b7L \u2212 t_ca\u00b2'], r2: ['r\u00b2', 'r\u00b2'], inside: ['P\u2080 dentro / P dentro do tri\u00e2ngulo', 'P\u2080 inside / P inside the triangle'],
    t_hc: ['meia corda: \u221a(r\u00b2 \u2212 d\u00b2)', 'half chord: \u221a(r\u00b2 \u2212 d\u00b2)'], exit: ['sa\u00edda antecipada', 'early exit'],
    N: ['normal', 'normal'], P0dotN: ['P\u2080\u00b7N', 'P\u2080\u00b7N'], VdotN: ['V\u00b7N', 'V\u00b7N'],
    T: ['v\u00e9rtices T\u2081 T\u2082 T\u2083', 'vertices T\u2081 T\u2082 T\u2083'], facing: ['de frente para o raio (V\u00b7N < 0)', 'facing the ray (V\u00b7N < 0)'],
    V1: ['V\u2081 = T_a \u2212 P\u2080', 'V\u2081 = T_a \u2212 P\u2080'], V2: ['V\u2082 = T_b \u2212 P\u2080', 'V\u2082 = T_b \u2212 P\u2080'],
    N1: ['N\u2081 = V\u2082 \u00d7 V\u2081 normalizado', 'N\u2081 = V\u2082 \u00d7 V\u2081 normalised'], dot: ['(P \u2212 P\u2080)\u00b7N\u2081', '(P \u2212 P\u2080)\u00b7N\u2081'],
    area: ['\u00e1rea do tri\u00e2ngulo', 'triangle area'], area_alpha: ['\u00e1rea(T\u2081 P T\u2083) com sinal', 'signed area(T\u2081 P T\u2083)'],
    area_beta: ['\u00e1rea(T\u2081 T\u2082 P) com sinal', 'signed area(T\u2081 T\u2082 P)'], alpha: ['\u03b1', '\u03b1'], beta: ['\u03b2', '\u03b2'], gamma: ['\u03b3 = 1 \u2212 \u03b1 \u2212 \u03b2', '\u03b3 = 1 \u2212 \u03b1 \u2212 \u03b2'],
    accepted: ['candidato aceite', 'candidate accepted'], reason: ['porqu\u00ea', 'why'], min_t: ['o menor t at\u00e9 agora', 'the smallest t so far'],
    E: ['dire\u00e7\u00e3o para o olho, \u2212V', 'direction to the eye, \u2212V'], flipped: ['N invertida', 'N flipped'], material: ['material', 'material'],
    kd: ['cor difusa', 'diffuse colour'], ks: ['cor especular', 'specular colour'], n: ['expoente especular', 'specular exponent'],
    ambient: ['I_A \u00b7 kd', 'I_A \u00b7 kd'], light: ['id da luz', 'light id'], NdotL: ['N\u00b7L', 'N\u00b7L'],
    shadow_step: ['passo do raio de sombra', 'step of the shadow ray'], shadowed: ['na sombra', 'in shadow'], blocker: ['objeto que tapa', 'blocking object'],
    diffuse: ['I_L \u00b7 kd \u00b7 (N\u00b7L)', 'I_L \u00b7 kd \u00b7 (N\u00b7L)'], R: ['R = 2(N\u00b7L)N \u2212 L', 'R = 2(N\u00b7L)N \u2212 L'], RdotE: ['R\u00b7E', 'R\u00b7E'],
    specular: ['I_L \u00b7 ks \u00b7 (R\u00b7E)\u207f', 'I_L \u00b7 ks \u00b7 (R\u00b7E)\u207f'], color: ['cor resultante (RGB linear)', 'resulting colour (linear RGB)']
  };

  function t(key, lang) {
    var e = L[key];
    if (!e) return key;
    return e[lang] || e.en || key;
  }
  function field(name, lang) {
    var e = F[name];
    return e ? e[lang === 'pt' ? 0 : 1] : '';
  }
  function has(key) { return Object.prototype.hasOwnProperty.call(L, key); }
  /* A lesson's {pt, en} text in the chosen language. */
  function pick(obj, lang) {
    if (obj === null || obj === undefined) return '';
    if (typeof obj === 'string') return obj;
    return obj[lang] || obj.en || obj.pt || '';
  }
  function kindTitle(step, lang) {
    var k = step && step.kind;
    if (k === 'scene.intersect' && step.purpose === 'shadow') return t('kind.scene.intersect.shadow', lang);
    return has('kind.' + k) ? t('kind.' + k, lang) : t('kind.unknown', lang);
  }
  function kindExplain(step, lang) {
    var k = step && step.kind;
    if (k === 'scene.intersect' && step.purpose === 'shadow') return t('explain.scene.intersect.shadow', lang);
    return has('explain.' + k) ? t('explain.' + k, lang) : t('explain.unknown', lang);
  }

  RS.i18n = {t: t, field: field, has: has, pick: pick, kindTitle: kindTitle, kindExplain: kindExplain, langs: ['pt', 'en']};
})(window.RS = window.RS || {});
