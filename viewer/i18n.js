/* i18n.js: the viewer's shared labels in Portuguese (the lecture's language) and English.
 * Each step kind's own texts (its 'kind.X' title, 'explain.X' paragraph, pitfall notes and
 * the words only its drawing uses) live in its diagram file, added with RS.i18n.add.
 * RS.i18n.t(key, lang) returns the label, or the key itself when there is none. In Node
 * (quiz_questions.js and its tests) the file is a module: require('./i18n.js').i18n. */
(function (RS) {
  'use strict';
  var L = {
    /* page */
    'app.title': {pt: 'raystep · visualizador de traços', en: 'raystep · trace viewer'},
    'app.lesson': {pt: 'Lição', en: 'Lesson'},
    'app.open': {pt: 'Abrir traço…', en: 'Open trace…'},
    'app.lang': {pt: 'Idioma', en: 'Language'},
    'app.theme': {pt: 'Tema', en: 'Theme'},
    'app.theme.light': {pt: 'Claro', en: 'Light'},
    'app.theme.dark': {pt: 'Escuro', en: 'Dark'},
    'app.empty.title': {pt: 'Nenhum traço aberto', en: 'No trace open'},
    'app.empty.text': {pt: 'Abra um arquivo de traço (.json) ou arraste-o para esta página. Um traço conta, passo a passo, o percurso do raio de um pixel:',
                       en: 'Open a trace file (.json) or drop it on this page. A trace tells, step by step, the journey of one pixel’s ray:'},
    'app.drop': {pt: 'Solte o traço aqui', en: 'Drop the trace here'},
    'app.error': {pt: 'Não foi possível abrir', en: 'Could not open'},
    'app.truncated': {pt: 'Traço truncado: só os primeiros passos foram gravados (max_steps).', en: 'Truncated trace: only the first steps were recorded (max_steps).'},
    'app.pixel': {pt: 'pixel', en: 'pixel'},
    'app.file': {pt: 'arquivo', en: 'file'},
    'app.embedded': {pt: 'traço incluído', en: 'embedded trace'},
    /* a file that is not a trace, and what to do (app.js, compare_align.js) */
    'app.notrace': {pt: 'não é um traço do raystep', en: 'not a raystep trace'},
    'app.notrace.object': {pt: 'não é um objeto JSON', en: 'no JSON object'},
    'app.notrace.format': {pt: 'formato "{f}"', en: 'format "{f}"'},
    'app.notrace.steps': {pt: 'sem a lista "steps"', en: 'no "steps" array'},
    'app.notrace.json': {pt: 'JSON inválido', en: 'invalid JSON'},
    'app.notrace.hint': {pt: 'gere um com `raystep trace CENA.json --pixel I,J -o traço.json`',
                         en: 'make one with `raystep trace SCENE.json --pixel I,J -o trace.json`'},
    'app.notrace.all': {pt: 'um traço de todos os aceleradores: escolha uma de suas execuções',
                        en: 'a trace of every accelerator: name one of its runs'},
    'app.notrace.run': {pt: 'não há a execução #{run} neste traço', en: 'no run #{run} in this trace'},
    'app.parts': {pt: 'a página termina antes do traço: {have} de {total} passos', en: 'the page ends before the trace does: {have} of {total} steps'},
    'app.loading': {pt: 'Carregando o traço: {pct} % dos passos lidos; os demais passos chegam em seguida.', en: 'Loading the trace: {pct}% of the steps read; the other steps follow.'},
    /* view */
    'view.ray': {pt: 'Plano do raio', en: 'Ray plane'},
    'view.top': {pt: 'Vista de topo', en: 'Top view'},
    'view.inset.hide': {pt: 'Recolher este quadro', en: 'Collapse this inset'},
    'view.inset.show': {pt: 'Abrir este quadro', en: 'Open this inset'},
    'view.label.one': {pt: 'nome oculto (sobreposto)', en: 'name hidden (crowded)'},
    'view.label.more': {pt: 'nomes ocultos (sobrepostos)', en: 'names hidden (crowded)'},
    'view.closeup': {pt: 'De perto', en: 'Close up'},
    'view.camera': {pt: 'Plano da câmera', en: 'Camera plane'},
    'view.caption.test': {pt: 'Plano do raio e do centro (P₀, V, O): o corte é o círculo máximo',
                          en: 'Plane of the ray and the centre (P₀, V, O): the section is the great circle'},
    /* The diagram's controls, after its caption on screen (figures for slides leave it out). */
    'view.hint': {pt: 'arrastar: mover · roda: ampliar', en: 'drag: pan · wheel: zoom'},
    'view.reset': {pt: 'Redefinir vista', en: 'Reset view'},
    'view.svg': {pt: 'Exportar SVG', en: 'Export SVG'},
    'view.png': {pt: 'Exportar PNG', en: 'Export PNG'},
    'view.caption.ray': {pt: 'Plano por P₀ com V e right, visto de cima',
                         en: 'Plane through P₀ with V and right, seen from above'},
    'view.caption.locate': {pt: 'Plano por P com towards e right, visto de cima',
                            en: 'Plane through P with towards and right, seen from above'},
    'view.caption.top': {pt: 'Vista de topo ao longo de y (x → direita, z → baixo)',
                         en: 'Top view along y (x → right, z → down)'},
    'view.projected': {pt: 'projetado', en: 'projected'},
    'view.unit': {pt: 'unidade', en: 'unit'},
    'view.units': {pt: 'unidades', en: 'units'},
    'view.light': {pt: 'luz', en: 'light'},
    'view.eye': {pt: 'olho', en: 'eye'},
    'view.rayoff': {pt: 'este raio sai do plano do desenho: aparece projetado (tracejado)', en: 'this ray leaves the drawing plane: drawn projected (dashed)'},
    /* transport */
    'tr.first': {pt: 'Primeiro passo (Home)', en: 'First step (Home)'},
    'tr.prev': {pt: 'Passo anterior (←)', en: 'Previous step (←)'},
    'tr.play': {pt: 'Reproduzir / pausar (espaço)', en: 'Play / pause (Space)'},
    'tr.next': {pt: 'Passo seguinte (→)', en: 'Next step (→)'},
    'tr.last': {pt: 'Último passo (End)', en: 'Last step (End)'},
    'tr.speed': {pt: 'Velocidade', en: 'Speed'},
    'tr.step': {pt: 'Passo', en: 'Step'},
    'tr.of': {pt: 'de', en: 'of'},
    'tr.timeline': {pt: 'Linha do tempo dos passos', en: 'Step timeline'},
    'tr.persec': {pt: 'passos/s', en: 'steps/s'},
    /* panel */
    'panel.formula': {pt: 'Fórmula', en: 'Formula'},
    'panel.values': {pt: 'Valores do passo', en: 'Step values'},
    'panel.notes': {pt: 'Armadilhas', en: 'Pitfalls'},
    'panel.tree': {pt: 'Passos', en: 'Steps'},
    'panel.lesson': {pt: 'Lição', en: 'Lesson'},
    'panel.thistrace': {pt: 'Este traço', en: 'This trace'},
    'panel.aside': {pt: 'Detalhes', en: 'Details'},
    'panel.field': {pt: 'campo', en: 'field'},
    'panel.value': {pt: 'valor', en: 'value'},
    'panel.parent': {pt: 'dentro do passo', en: 'inside step'},
    'panel.result': {pt: 'Resultado', en: 'Result'},
    'panel.summary': {pt: 'Resumo do traço', en: 'Trace summary'},
    'panel.expand': {pt: 'expandir', en: 'expand'},
    'panel.collapse': {pt: 'recolher', en: 'collapse'},
    /* a kind no diagram file knows */
    'kind.unknown': {pt: 'Passo de tipo desconhecido', en: 'Step of an unknown kind'},
    'explain.unknown': {pt: 'Este visualizador ainda não conhece este tipo de passo; os valores estão todos na tabela.',
                        en: 'This viewer does not know this kind of step yet; all its values are in the table.'},
    /* results and words */
    'res.hit': {pt: 'acerta', en: 'hit'},
    'res.miss': {pt: 'falha', en: 'miss'},
    'res.inside': {pt: 'dentro', en: 'inside'},
    'res.outside': {pt: 'fora', en: 'outside'},
    'res.accepted': {pt: 'aceito: min_t = t', en: 'accepted: min_t = t'},
    'reason.hit': {pt: 't_{min} < t < min\\_t: aceito, min\\_t passa a t', en: 't_{min} < t < min\\_t: accepted, min\\_t becomes t'},
    'reason.miss': {pt: 'sem interseção: min\\_t fica', en: 'no intersection: min\\_t stays'},
    'reason.behind': {pt: 't < 0: atrás do olho (da origem do raio), rejeitado', en: 't < 0: behind the eye (the ray’s origin), rejected'},
    'reason.self_hit': {pt: '0 ≤ t ≤ t_{min} = ε: na própria origem (auto-interseção), rejeitado', en: '0 ≤ t ≤ t_{min} = ε: at the origin itself (a self-hit), rejected'},
    'word.behindEye': {pt: 't < 0: atrás do olho', en: 't < 0: behind the eye'},
    'word.background': {pt: 'cor de fundo', en: 'background colour'},
    'word.mean': {pt: 'média das amostras', en: 'mean of the samples'},
    'pixel.samples': {pt: 'amostras', en: 'samples'},
    'reason.farther': {pt: 't ≥ min\\_t: mais longe do que o melhor até agora, rejeitado', en: 't ≥ min\\_t: farther than the best so far, rejected'},
    'word.object': {pt: 'objeto', en: 'object'},
    'word.nothing': {pt: 'nada', en: 'nothing'},
    'word.primary': {pt: 'primário', en: 'primary'},
    'word.shadow': {pt: 'sombra', en: 'shadow'},
    'word.shadowed': {pt: 'na sombra', en: 'in shadow'},
    'word.edge': {pt: 'aresta', en: 'edge'},
    'word.steps': {pt: 'passos', en: 'steps'},
    'word.parallel': {pt: 'V·N = 0: raio paralelo ao plano', en: 'V·N = 0: the ray is parallel to the plane'},
    /* notes (pitfalls) of any ray: the title, then the body (note.ID.body[.CASE], noteText) */
    'note.ray.self_hit': {pt: 'Auto-interseção (t ≈ 0)', en: 'Self-intersection (t ≈ 0)'},
    'note.ray.self_hit.body.passed_over': {
      pt: '{root:word} = {t:.3} ≈ 0: o raio parte desta superfície e a encontra de novo por arredondamento; as raízes com t ≤ ε = {epsilon:.6} são descartadas, senão a superfície faria sombra sobre si mesma.',
      en: '{root:word} = {t:.3} ≈ 0: the ray starts on this surface and meets it again through rounding; roots with t ≤ ε = {epsilon:.6} are passed over, or the surface would shadow itself.'},
    'note.ray.self_hit.body.rejected': {
      pt: 't = {t:.3} ≈ 0 é rejeitado (t ≤ ε = {epsilon:.6}): um raio que sai de uma superfície não pode acertar essa mesma superfície na sua própria origem.',
      en: 't = {t:.3} ≈ 0 is rejected (t ≤ ε = {epsilon:.6}): a ray leaving a surface must not hit that same surface at its own origin.'},
    'note.ray.not_unit': {pt: 'V não é unitário', en: 'V is not a unit vector'},
    'note.ray.not_unit.body': {
      pt: 'V·V = {VdotV:full} ≠ 1: as fórmulas da aula supõem uma direção unitária (a = 1); o raystep divide por a (ou por |V|) para que t continue sendo um parâmetro ao longo de V.',
      en: 'V·V = {VdotV:full} ≠ 1: the lecture’s formulas assume a unit direction (a = 1); raystep divides by a (or |V|) so t stays a parameter along V.'},
    /* the codes a note's values carry ({NAME:word}) */
    'note.word.t_entry': {pt: 't (entrada)', en: 't (entry)'},
    'note.word.t_top': {pt: 't (tampa de cima)', en: 't (top cap)'},
    'note.word.t_base': {pt: 't (tampa da base)', en: 't (base cap)'},
    'note.word.top': {pt: 'de cima', en: 'top'},
    'note.word.base': {pt: 'da base', en: 'base'},
    'note.word.cone': {pt: 'cone', en: 'cone'},
    'note.word.cylinder': {pt: 'cilindro', en: 'cylinder'},
    'note.word.disc': {pt: 'disco', en: 'disc'},
    'note.word.triangle': {pt: 'triângulo', en: 'triangle'},
    'note.word.polygon': {pt: 'polígono', en: 'polygon'},
    'note.word.inside': {pt: 'dentro', en: 'inside'},
    'note.word.outside': {pt: 'fora', en: 'outside'},
    /* words several primitives and accelerators share */
    'part.body': {pt: 'corpo', en: 'body'},
    'part.base': {pt: 'base', en: 'base'},
    'part.top': {pt: 'topo', en: 'top'},
    'word.search': {pt: 'procurar', en: 'search'},
    'word.node': {pt: 'nó', en: 'node'},
    'word.pruned': {pt: 'podado', en: 'pruned'},
    'word.leaf': {pt: 'folha', en: 'leaf'},
    'word.earlier': {pt: 'anteriores', en: 'earlier'},
    'word.depth': {pt: 'profundidade', en: 'depth'},
    'word.box': {pt: 'caixa', en: 'box'},
    'word.leaf.test': {pt: 'folha: testar as primitivas', en: 'leaf: test the primitives'},
    'panel.sub.all': {pt: 'Todas as {n} arestas · ↓ aresta a aresta', en: 'All {n} edges · ↓ edge by edge'},
    'panel.sub.one': {pt: 'Aresta {k} de {n} · ↑ ↓', en: 'Edge {k} of {n} · ↑ ↓'},
    'panel.sub.whole': {pt: 'todas', en: 'all'},
    'panel.sub.prev': {pt: 'Aresta anterior (↑)', en: 'Previous edge (↑)'},
    'panel.sub.next': {pt: 'Aresta seguinte (↓)', en: 'Next edge (↓)'},
    'accel.nodes': {pt: 'nós', en: 'nodes'},
    'accel.depth': {pt: 'profundidade', en: 'depth'},
    'accel.sah': {pt: 'custo SAH', en: 'SAH cost'},
    'accel.volumes': {pt: 'volumes', en: 'volumes'},
    /* the grid, the octree, the BSP tree, point location and --accel all */
    'app.locate': {pt: 'localizar', en: 'locate'},
    'app.disagree': {pt: 'Erro: os aceleradores não concordam com list —', en: 'Error: the accelerators disagree with list —'},
    'view.bsp.parallel': {pt: 'o plano deste nó é paralelo ao desenho (ou não o corta aqui)', en: 'this node’s plane is parallel to the drawing (or does not cut it here)'},
    'word.cell': {pt: 'célula', en: 'cell'},
    'word.cellsize': {pt: 'tamanho da célula', en: 'cell size'},
    'word.prims': {pt: 'primitivas', en: 'prims'},
    'word.tested': {pt: 'testadas', en: 'tested'},
    'word.skipped.mailbox': {pt: 'puladas (caixa de correio)', en: 'skipped (mailbox)'},
    'word.closestprim': {pt: 'primitiva mais próxima', en: 'closest prim'},
    'word.walk.stop.why': {pt: 'parar: qualquer interseção mais próxima estaria numa célula já procurada', en: 'stop: any nearer hit would lie in a cell already searched'},
    'word.bsp.near': {pt: 'só o próximo', en: 'near only'},
    'word.bsp.far': {pt: 'só o distante', en: 'far only'},
    'word.bsp.both': {pt: 'ambos', en: 'both'},
    'word.plane': {pt: 'plano', en: 'plane'},
    'word.side.negative': {pt: 'lado negativo', en: 'negative side'},
    'word.side.positive': {pt: 'lado positivo', en: 'positive side'},
    'word.side.on_plane': {pt: 'no plano', en: 'on the plane'},
    'word.finalcell': {pt: 'célula final', en: 'final cell'},
    'word.locate.outside': {pt: 'P está fora da estrutura', en: 'P lies outside the structure'},
    'word.octant': {pt: 'octante', en: 'octant'},
    /* the trace's codes as the tree and the tables say them (I.value) */
    'reason.word.hit': {pt: 'acerta', en: 'hit'},
    'reason.word.miss': {pt: 'falha', en: 'miss'},
    'reason.word.behind': {pt: 'atrás do olho', en: 'behind'},
    'reason.word.farther': {pt: 'mais longe', en: 'farther'},
    'reason.word.outside': {pt: 'fora', en: 'outside'},
    'reason.word.parallel': {pt: 'paralelo', en: 'parallel'},
    'reason.word.self_hit': {pt: 'auto-interseção', en: 'self-hit'},
    'decision.word.near': {pt: 'só o próximo', en: 'near'},
    'decision.word.far': {pt: 'só o distante', en: 'far'},
    'decision.word.both': {pt: 'ambos', en: 'both'},
    'decision.word.next': {pt: 'seguinte', en: 'next'},
    'decision.word.stop': {pt: 'parar', en: 'stop'},
    'decision.word.leave': {pt: 'sair', en: 'leave'},
    'decision.word.search': {pt: 'procurar', en: 'search'},
    'decision.word.break': {pt: 'break', en: 'break'},
    'side.word.negative': {pt: 'negativo', en: 'negative'},
    'side.word.positive': {pt: 'positivo', en: 'positive'},
    'side.word.on_plane': {pt: 'no plano', en: 'on the plane'},
    'side.word.min': {pt: 'min', en: 'min'},
    'side.word.max': {pt: 'max', en: 'max'}
  };

  /* What each field means (tooltips of the values table). */
  var F = {
    i: ['coluna do pixel', 'pixel column'], j: ['linha do pixel (de cima)', 'pixel row (from the top)'],
    x: ['posição horizontal da amostra, i + 0,5', 'horizontal sample position, i + 0.5'],
    y: ['posição vertical da amostra, j + 0,5', 'vertical sample position, j + 0.5'],
    W: ['largura da imagem', 'image width'], H: ['altura da imagem', 'image height'],
    P0: ['origem do raio (o olho no raio primário)', 'ray origin (the eye for the primary ray)'],
    towards: ['direção para onde a câmera olha', 'the direction the camera looks'],
    up: ['vetor up da cena', 'the scene’s up vector'], right: ['towards × up, normalizado', 'towards × up, normalised'],
    up_prime: ['up′ = right × towards', 'up′ = right × towards'],
    d: ['distância ao plano de visão / termo d do plano', 'distance to the view plane / the plane’s d'],
    theta: ['Θ, meio ângulo horizontal (graus)', 'Θ, horizontal half angle (degrees)'],
    tan_theta: ['tan Θ', 'tan Θ'], tan_phi: ['tan Φ = tan Θ · H / W', 'tan Φ = tan Θ · H / W'],
    v: ['altura da linha no plano de visão', 'height of the row on the view plane'],
    P1: ['ponta esquerda da linha do pixel', 'left end of the pixel’s row'], P2: ['ponta direita da linha do pixel', 'right end of the pixel’s row'],
    P: ['ponto: o pixel, ou a interseção', 'point: the pixel, or the hit'],
    V: ['direção do raio (unitária)', 'ray direction (unit)'],
    purpose: ['raio primário ou de sombra', 'primary or shadow ray'], accel: ['estrutura de aceleração', 'acceleration structure'],
    t_min: ['menor t aceito (ε)', 'smallest accepted t (ε)'], t_max: ['maior t aceito', 'largest accepted t'],
    object: ['id do objeto', 'object id'], prim: ['id da primitiva', 'primitive id'],
    t: ['parâmetro ao longo do raio: P = P₀ + tV', 'parameter along the ray: P = P₀ + tV'],
    O: ['centro da esfera', 'sphere centre'], r: ['raio da esfera', 'sphere radius'],
    a: ['a = V·V', 'a = V·V'], b: ['b = 2 V·(P₀ − O)', 'b = 2 V·(P₀ − O)'], c: ['c = |P₀ − O|² − r²', 'c = |P₀ − O|² − r²'],
    discriminant: ['Δ = b² − 4ac', 'Δ = b² − 4ac'], t0: ['raiz menor', 'smaller root'], t1: ['raiz maior', 'larger root'],
    hit: ['há interseção à frente (t > ε)', 'there is a hit in front (t > ε)'],
    L: ['L = O − P₀ (esfera) ou direção para a luz', 'L = O − P₀ (sphere) or the direction to the light'],
    t_ca: ['t do ponto mais próximo de O: L·V', 't of the closest approach to O: L·V'], L2: ['L·L', 'L·L'],
    d2: ['d² = L·L − t_ca²', 'd² = L·L − t_ca²'], r2: ['r²', 'r²'], inside: ['P₀ dentro / P dentro do triângulo', 'P₀ inside / P inside the triangle'],
    t_hc: ['meia corda: √(r² − d²)', 'half chord: √(r² − d²)'], exit: ['saída antecipada', 'early exit'],
    N: ['normal', 'normal'], P0dotN: ['P₀·N', 'P₀·N'], VdotN: ['V·N', 'V·N'],
    T: ['vértices T₁ T₂ T₃', 'vertices T₁ T₂ T₃'], facing: ['de frente para o raio (V·N < 0)', 'facing the ray (V·N < 0)'],
    V1: ['V₁ = T_a − P₀', 'V₁ = T_a − P₀'], V2: ['V₂ = T_b − P₀', 'V₂ = T_b − P₀'],
    N1: ['N₁ = V₂ × V₁ normalizado', 'N₁ = V₂ × V₁ normalised'], dot: ['(P − P₀)·N₁', '(P − P₀)·N₁'],
    area: ['área do triângulo', 'triangle area'], area_alpha: ['Área(T₁ T₂ P) com sinal', 'signed Area(T₁ T₂ P)'],
    area_beta: ['Área(T₁ P T₃) com sinal', 'signed Area(T₁ P T₃)'], alpha: ['α = Área(T₁ T₂ P) / Área, o peso de T₃', 'α = Area(T₁ T₂ P) / Area, the weight of T₃'], beta: ['β = Área(T₁ P T₃) / Área, o peso de T₂', 'β = Area(T₁ P T₃) / Area, the weight of T₂'], gamma: ['γ = 1 − α − β', 'γ = 1 − α − β'],
    accepted: ['candidato aceito', 'candidate accepted'], reason: ['porquê', 'why'], min_t: ['o menor t até agora', 'the smallest t so far'],
    E: ['direção para o olho, −V', 'direction to the eye, −V'], flipped: ['N invertida', 'N flipped'], material: ['material', 'material'],
    kd: ['cor difusa', 'diffuse colour'], ks: ['cor especular', 'specular colour'], n: ['expoente especular', 'specular exponent'],
    ambient: ['I_A · kd', 'I_A · kd'], light: ['id da luz', 'light id'], NdotL: ['N·L', 'N·L'],
    shadow_step: ['passo do raio de sombra', 'step of the shadow ray'], shadowed: ['na sombra', 'in shadow'], blocker: ['objeto que tapa', 'blocking object'],
    diffuse: ['I_L · kd · (N·L)', 'I_L · kd · (N·L)'], R: ['R = 2(N·L)N − L', 'R = 2(N·L)N − L'], RdotE: ['R·E', 'R·E'],
    specular: ['I_L · ks · (R·E)ⁿ', 'I_L · ks · (R·E)ⁿ'], color: ['cor resultante (RGB linear)', 'resulting colour (linear RGB)'],
    min: ['canto mínimo da caixa (BSP: t de entrada na célula)', 'the box’s minimum corner (BSP: t where the ray enters the cell)'],
    max: ['canto máximo da caixa (BSP: t de saída da célula)', 'the box’s maximum corner (BSP: t where the ray leaves the cell)'],
    faces: ['faces testadas', 'faces tried'],
    axis: ['eixo (da face, ou do cilindro/cone)', 'axis (of the face, or of the cylinder/cone)'],
    side: ['face min ou max nesse eixo', 'the min or max face on that axis'],
    front: ['virada para o raio', 'facing the ray'],
    plane: ['o plano: N e d', 'the plane: N and d'],
    part: ['a parte atingida', 'the part hit'],
    base: ['centro da base', 'centre of the base'],
    radius: ['raio', 'radius'],
    height: ['altura', 'height'],
    apex: ['vértice do cone, B + h·A', 'the cone’s apex, B + h·A'],
    k: ['k = r / h', 'k = r / h'],
    P0_local: ['P₀ no referencial do objeto', 'P₀ in the object’s own frame'],
    V_local: ['V no referencial do objeto', 'V in the object’s own frame'],
    roots: ['raízes do corpo (superfície infinita)', 'the body’s roots (infinite surface)'],
    h: ['altura do ponto sobre a base', 'height of the point above the base'],
    within: ['dentro da altura: 0 ≤ h ≤ altura', 'within the height: 0 ≤ h ≤ height'],
    caps: ['tampas: plano + disco', 'caps: plane + disc'],
    center: ['centro', 'centre'],
    radii: ['raios ao longo dos eixos', 'radii along the axes'],
    convex: ['polígono convexo', 'convex polygon'],
    method: ['teste de dentro usado', 'the inside test used'],
    vertices: ['vértices', 'vertices'],
    drop_axis: ['eixo ignorado (o maior de N)', 'axis dropped (N’s largest)'],
    P2d: ['P em 2D', 'P in 2D'],
    A: ['início da aresta (2D)', 'edge start (2D)'],
    B: ['fim da aresta (2D)', 'edge end (2D)'],
    crossed: ['a semirreta cruza a aresta', 'the half-line crosses the edge'],
    parity: ['paridade até aqui (ímpar = true)', 'parity so far (odd = true)'],
    volume: ['tipo de volume limítrofe', 'kind of bounding volume'],
    bv_t: ['t de entrada no volume', 't where the ray enters the volume'],
    order: ['objetos por ordem de bv_t', 'objects in bv_t order'],
    decision: ['break ou procurar', 'break or search'],
    node: ['id do nó', 'node id'],
    depth: ['profundidade na árvore', 'depth in the tree'],
    t_entry: ['t de entrada na caixa', 't where the ray enters the box'],
    t_exit: ['t de saída da caixa', 't where the ray leaves the box'],
    pruned: ['podado: entra depois de min_t', 'pruned: entered beyond min_t'],
    leaf: ['folha (tem primitivas)', 'leaf (holds primitives)'],
    children: ['filhos por ordem de visita', 'children in visit order'],
    prims: ['primitivas da folha', 'the leaf’s primitives'],
    on_edge: ['P sobre a aresta (banda de arredondamento)', 'P on the edge (rounding band)'],
    resolution: ['células ao longo de x, y, z', 'cells along x, y, z'],
    cell_size: ['tamanho de uma célula', 'the size of one cell'],
    cell: ['coordenadas inteiras da célula (i, j, k)', 'integer coordinates of the cell (i, j, k)'],
    index: ['índice da célula: i + nx·(j + ny·k)', 'cell index: i + nx·(j + ny·k)'],
    step: ['passo de cada eixo: ±1 ou 0', 'step per axis: ±1 or 0'],
    tMax: ['t do próximo plano de células por eixo', 't of the next cell boundary per axis'],
    tDelta: ['t entre dois planos de células por eixo', 't between two cell boundaries per axis'],
    next_axis: ['eixo do menor tMax: o da célula seguinte', 'axis of the smallest tMax: the next cell’s'],
    tested: ['primitivas testadas nesta célula', 'primitives tested in this cell'],
    skipped: ['puladas pela caixa de correio (já testadas)', 'skipped by the mailbox (already tested)'],
    closest: ['a primitiva mais próxima até agora', 'the closest primitive so far'],
    hit_in_cell: ['a interseção mais próxima está já decidida aqui', 'the closest hit is settled here'],
    exit_face: ['a face por onde o raio sai da folha', 'the face the ray leaves the leaf by'],
    from: ['como se encontrou a folha', 'how the leaf was found'],
    via_face: ['a face da folha anterior', 'the previous leaf’s face'],
    lattice: ['ponto da rede mais fina', 'point of the finest lattice'],
    lattice_size: ['passos da rede por eixo (2^profundidade máxima)', 'lattice steps per axis (2^max depth)'],
    ancestor: ['o ancestral comum', 'the common ancestor'],
    ancestor_depth: ['profundidade do ancestral', 'depth of the ancestor'],
    up: ['níveis subidos', 'levels climbed'],
    down: ['níveis descidos', 'levels descended'],
    dist: ['t do plano do nó: −(P₀·N + d) / (V·N)', 't of the node’s plane: −(P₀·N + d) / (V·N)'],
    near_child: ['o filho do lado da origem', 'the child on the origin’s side'],
    far_child: ['o outro filho', 'the other child'],
    near_side: ['lado do plano onde está a origem', 'the side of the plane holding the origin'],
    min_t_before: ['min_t ao entrar na folha', 'min_t when entering the leaf'],
    PdotN_plus_d: ['P·N + d: o lado de P', 'P·N + d: the side of P'],
    P0dotN_plus_d: ['P₀·N + d: o lado da origem', 'P₀·N + d: the side of the origin'],
    child: ['o filho onde está P', 'the child holding P'],
    octant: ['octante de P: x + 2y + 4z', 'octant of P: x + 2y + 4z'],
    grid_min: ['canto mínimo do grid', 'the grid’s minimum corner'],
    rays: ['raios lançados (primário e sombras)', 'rays cast (primary and shadows)'],
    primitive_tests: ['testes de primitivas', 'primitive tests'],
    node_visits: ['nós ou células visitados', 'nodes or cells visited'],
    agrees: ['o mesmo ponto e cor que list', 'the same hit and colour as list'],
    cell_min: ['canto mínimo da célula da raiz', 'the root cell’s minimum corner'],
    cell_max: ['canto máximo da célula da raiz', 'the root cell’s maximum corner'],
    tolerance: ['tolerância do teste', 'the test’s tolerance']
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
  /* Every field's tooltip as {name: {pt, en}}, a copy (for the same tests). */
  function fields() {
    var out = {};
    Object.keys(F).forEach(function (name) { out[name] = {pt: F[name][0], en: F[name][1]}; });
    return out;
  }
  function has(key) { return Object.prototype.hasOwnProperty.call(L, key); }
  /* Every key with its {pt, en}, as a copy (for the tests that check both languages). */
  function table() {
    var out = {};
    Object.keys(L).forEach(function (key) { out[key] = {pt: L[key].pt, en: L[key].en}; });
    return out;
  }
  /* Texts a diagram file keeps beside its drawing ({key: {pt, en}}); a key is defined once. */
  function add(table) {
    Object.keys(table).forEach(function (key) {
      if (has(key)) throw new Error('i18n: ' + key + ' is defined twice');
      L[key] = table[key];
    });
  }
  /* A lesson's {pt, en} text in the chosen language. */
  function pick(obj, lang) {
    if (obj === null || obj === undefined) return '';
    if (typeof obj === 'string') return obj;
    return obj[lang] || obj.en || obj.pt || '';
  }
  /* A code of the trace (a reason, a decision, a side: GROUP.word.CODE) in words; the code
   * itself when it has none. */
  function value(group, code, lang) {
    var key = group + '.word.' + code;
    return has(key) ? t(key, lang) : String(code);
  }
  /* A pitfall note's body in the page's language, from the template note.ID.body (or
   * note.ID.body.CASE when the note's values name a case) and the note's own values,
   * which the recorder writes at full precision beside its English "text":
   *   {name}       the value as it is (a code such as an axis, or a whole number)
   *   {name:.N}    a number with N significant digits (format.js, the page's language)
   *   {name:full}  a number with every digit of the trace
   *   {name:word}  a code in words (note.word.CODE; the code itself when it has none)
   * Returns [{text}, or {text, full} for a number (its tooltip)], or null when there is no
   * template or a value it needs is missing (an older trace): the caller then shows the
   * recorder's English text. */
  function noteValues(note) {
    return note.values && typeof note.values === 'object' ? note.values : {};
  }
  function noteText(note, step, trace, lang) {
    if (!note || typeof note !== 'object' || typeof note.id !== 'string') return null;
    var vals = noteValues(note);
    var key = 'note.' + note.id + '.body' + (typeof vals['case'] === 'string' ? '.' + vals['case'] : '');
    if (!has(key)) return null;
    var F = RS.format || require('./format.js').format, out = [], ok = true;
    t(key, lang).replace(/\{([A-Za-z][A-Za-z0-9_]*)(?::(\.\d+|full|word))?\}|[^{]+|\{/g, function (all, name, how) {
      if (!name) { out.push({text: all}); return all; }
      var v = vals[name];
      if (v === undefined || v === null) { ok = false; return all; }
      if (how === 'word') out.push({text: value('note', v, lang)});
      else if (typeof v === 'string' && isNaN(F.toNum(v))) out.push({text: v});
      else if (how === 'full') out.push({text: F.full(v, lang), full: F.full(v, lang)});
      else out.push({text: F.num(v, how ? Number(how.slice(1)) : undefined, lang), full: F.full(v, lang)});
      return all;
    });
    return ok ? out : null;
  }
  function kindTitle(step, lang) {
    var k = step && step.kind;
    if (k === 'scene.intersect' && step.purpose === 'shadow') return t('kind.scene.intersect.shadow', lang);
    if (k === 'polygon' && has('kind.polygon.' + step.method)) return t('kind.polygon.' + step.method, lang);
    return has('kind.' + k) ? t('kind.' + k, lang) : t('kind.unknown', lang);
  }
  function kindExplain(step, lang) {
    var k = step && step.kind;
    if (k === 'scene.intersect' && step.purpose === 'shadow') return t('explain.scene.intersect.shadow', lang);
    return has('explain.' + k) ? t('explain.' + k, lang) : t('explain.unknown', lang);
  }

  RS.i18n = {t: t, field: field, has: has, add: add, table: table, fields: fields, pick: pick, value: value, noteText: noteText, kindTitle: kindTitle, kindExplain: kindExplain, langs: ['pt', 'en']};
})(typeof window !== 'undefined' ? (window.RS = window.RS || {}) : module.exports);
