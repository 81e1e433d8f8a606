#!/usr/bin/env bash
# cli_i18n_test.sh: the command line in the user's language (GNU gettext, src/po/pt_BR.po).
# With LANG, LC_MESSAGES or LC_ALL starting with "pt" (the first one set wins, as POSIX
# says), messages and --help are Brazilian Portuguese; otherwise English. The locations
# (FILE:LINE:COL, FILE:LINE, the JSON path) are the same in both, and numbers in traces
# and JSON keep their '.': the output is byte for byte the same in both languages. The
# expected texts are written here by hand, in both languages, one message per check.
# Portuguese works whether or not the machine has a pt_BR locale generated (raystep then
# falls back to C.UTF-8 with LANGUAGE=pt_BR): this script runs in both cases.
set -u
source "$(dirname "$0")/cli_util.sh"

# Runs raystep in a clean environment with the given locale variables: stdout in
# $TMP/out, stderr in $TMP/err, the status in $status.
in_env() {
    local vars=()
    while [ "$1" != "--" ]; do vars+=("$1"); shift; done
    shift
    env -u LANG -u LANGUAGE -u LC_ALL -u LC_MESSAGES -u LC_CTYPE -u LC_NUMERIC "${vars[@]}" "$RAYSTEP" "$@" \
        > "$TMP/out" 2> "$TMP/err"
    status=$?
}
EN_ENVS=("LANG=C" "LANG=en_US.UTF-8" "-" "LC_ALL=C LANG=pt_BR.UTF-8" "LANG=pt_BR.UTF-8 LC_MESSAGES=C" "LANGUAGE=en LANG=pt_BR.UTF-8")
PT_ENVS=("LANG=pt_BR.UTF-8" "LC_MESSAGES=pt" "LC_ALL=pt_BR.UTF-8 LANG=C" "LANG=pt_PT.UTF-8")

# check STATUS 'English line' 'Portuguese line' -- ARGS: under every English environment
# stderr holds the English line exactly (a whole line), under every Portuguese one the
# Portuguese line.
check() {
    local want=$1 en=$2 pt=$3; shift 4
    local e env_words
    for e in "${EN_ENVS[@]}" "${PT_ENVS[@]}"; do
        local expected=$en
        for p in "${PT_ENVS[@]}"; do [ "$e" = "$p" ] && expected=$pt; done
        if [ "$e" = "-" ]; then env_words=(); else read -r -a env_words <<< "$e"; fi
        in_env "${env_words[@]}" -- "$@"
        if [ "$status" != "$want" ]; then bad "[$e] raystep $* -> status $status, want $want"; continue; fi
        grep -qxF -- "$expected" "$TMP/err" && ok || bad "[$e] raystep $*: stderr lacks the line '$expected': $(head -c 300 "$TMP/err")"
    done
}

cd "$TMP" || exit 1
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]},\n "objects": [{"type": "sphere", "center": [0,0,0], "radius": -1}]}\n' > negative.json
printf '{\n  "camera": {"eye": [0, 0, 5],\n' > truncated.json
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]},\n "objects": [{"type": "sphere", "center": [0,0,0], "radius": "big", "radus": 1}]}\n' > typed.json
printf '{"objects": []}\n' > nocamera.json
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > bad.obj
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]}, "objects": [{"type": "mesh", "file": "bad.obj"}]}\n' > mesh.json
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n' > flat.obj
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]}, "objects": [{"type": "mesh", "file": "flat.obj"}]}\n' > flat.json
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]}, "materials": {"steel": {}},\n "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "stel"}]}\n' > material.json
SCENE=$OLDPWD/lessons/01-first-image/scene.json

# 1. A bad value at a JSON path: the path unchanged, the message translated.
check 2 "raystep: negative.json: objects[0].radius: must be positive, got -1" \
        "raystep: negative.json: objects[0].radius: deve ser positivo, recebeu -1" -- render negative.json -o n.png
# 2. A JSON syntax error at FILE:LINE:COL.
check 2 "raystep: truncated.json:3:1: JSON syntax error: unexpected end of input" \
        "raystep: truncated.json:3:1: erro de sintaxe JSON: fim inesperado da entrada" -- render truncated.json -o n.png
# 3. A type error, the type's name translated too; 4. the unknown-key warning before it.
check 2 "raystep: typed.json: objects[0].radius: expected a number, got a string" \
        "raystep: typed.json: objects[0].radius: esperado um número, recebeu uma string" -- render typed.json -o n.png
check 2 'raystep: typed.json: objects[0].radus: warning: unknown key (did you mean "radius"?)' \
        'raystep: typed.json: objects[0].radus: aviso: chave desconhecida (você quis dizer "radius"?)' -- render typed.json -o n.png
# 5. A missing field.
check 2 "raystep: nocamera.json: camera: missing required field" \
        "raystep: nocamera.json: camera: campo obrigatório ausente" -- render nocamera.json -o n.png
# 6. An OBJ line error: FILE:LINE, the words of the sentence ("face", "vertices") translated.
check 2 "raystep: bad.obj:4: face index 9 is out of range (3 vertices so far)" \
        "raystep: bad.obj:4: o índice de face 9 está fora do intervalo (3 vértices até aqui)" -- render mesh.json -o n.png
# 7. A plural (ngettext): one degenerate triangle of two.
check 0 "raystep: flat.json: objects[0].file: warning: flat.obj has 1 degenerate triangle (the first on line 6): kept, but no ray can hit it" \
        "raystep: flat.json: objects[0].file: aviso: flat.obj tem 1 triângulo degenerado (o primeiro na linha 6): mantido, mas nenhum raio pode acertá-lo" \
        -- render flat.json -o n.png -s 4x4
# 8. An unknown material, with the nearest name.
check 2 'raystep: material.json: objects[0].material: unknown material "stel" (did you mean "steel"?)' \
        'raystep: material.json: objects[0].material: material desconhecido "stel" (você quis dizer "steel"?)' -- render material.json -o n.png
# 9. An unknown option with "did you mean", and 10. the hint after every usage error.
check 2 "raystep: unknown option '--pixle' (did you mean --pixel?)" \
        "raystep: opção desconhecida '--pixle' (você quis dizer --pixel?)" -- trace "$SCENE" --pixle 3,4
check 2 "(see raystep trace --help)" "(veja raystep trace --help)" -- trace "$SCENE" --pixle 3,4
# 11. A bad option value.
check 2 "raystep: --threads wants a number from 1 to 256, got '0'" \
        "raystep: --threads espera um número de 1 a 256, recebeu '0'" -- render "$SCENE" -o n.png --threads 0
# 12. A missing required option; 13. a pixel outside the image (an rs_error of trace_pixel.c).
check 2 "raystep: trace needs --pixel I,J" "raystep: trace precisa de --pixel I,J" -- trace "$SCENE"
check 2 "raystep: --pixel 900,5 is outside the 320x240 image" \
        "raystep: --pixel 900,5 está fora da imagem de 320x240" -- trace "$SCENE" --pixel 900,5
# 14. An unknown command, answered with all five and help.
check 2 "raystep: unknown command 'rendr' (expected render, trace, bench, locate, serve or help; did you mean render?)" \
        "raystep: comando desconhecido 'rendr' (esperado render, trace, bench, locate, serve ou help; você quis dizer render?)" -- rendr x.json
# 15. serve's own refusals (its HTTP errors: tests/serve/serve.test.js).
check 2 "raystep: serve needs a scene file or a lessons folder (it watches the file), not -" \
        "raystep: serve precisa de um arquivo de cena ou de uma pasta de lições (ele observa o arquivo), não de -" -- serve -
mkdir -p empty
check 2 "raystep: empty: no NAME/scene.json in this folder" \
        "raystep: empty: nenhum NAME/scene.json nesta pasta" -- serve empty

# --help in Portuguese: render's, and the overview; wrapped at 79 columns counted in
# characters (UTF-8 "ç" and "ã" are one column each, not two bytes).
in_env LANG=pt_BR.UTF-8 -- render --help
[ "$status" = 0 ] && grep -qxF "uso: raystep render SCENE.json -o OUT.png [opções]" "$TMP/out" && ok || bad "render --help in Portuguese: $(head -3 "$TMP/out")"
grep -qxF "opções:" "$TMP/out" && grep -qxF "  -h, --help                mostra esta ajuda e sai" "$TMP/out" && ok || bad "render --help: no Portuguese options"
grep -qE "^  -o, --output OUT.png      a imagem a escrever \(obrigatório\);" "$TMP/out" && ok || bad "render --help: -o's help is not Portuguese"
widest=$(LC_ALL=C.UTF-8 wc -L < "$TMP/out")
[ "$widest" -le 79 ] && ok || bad "render --help in Portuguese: a line is $widest columns wide"
grep -qiE "(usage|options|the image to write|show this help)" "$TMP/out" && bad "render --help in Portuguese keeps English: $(grep -iE '(usage|options|the image|show this)' "$TMP/out" | head -2)" || ok
in_env LC_MESSAGES=pt -- --help
grep -qxF "comandos:" "$TMP/out" && grep -qF "  render         renderiza a cena numa imagem PNG" "$TMP/out" && ok || bad "--help in Portuguese: $(head -12 "$TMP/out")"
in_env LANG=C -- render --help
grep -qxF "usage: raystep render SCENE.json -o OUT.png [options]" "$TMP/out" && grep -qxF "  -h, --help                show this help and exit" "$TMP/out" && ok || bad "render --help in English: $(head -3 "$TMP/out")"

# The same numbers in both languages: a trace, a locate trace (--point's decimals read
# with strtod), bench's JSON apart from its timings, and the image, byte for byte.
for tag in en pt pt_all; do
    case $tag in en) e=LANG=C ;; pt) e=LANG=pt_BR.UTF-8 ;; *) e=LC_ALL=pt_BR.UTF-8 ;; esac
    in_env "$e" -- trace "$SCENE" --pixel 120,110 -o "trace-$tag.json"
    in_env "$e" -- locate "$SCENE" --point 0.25,-0.5,1.75 -o "locate-$tag.json"
    in_env "$e" -- render "$SCENE" -s 32x24 -o "render-$tag.png" --stats "stats-$tag.json"
    in_env "$e" -- bench "$SCENE" -s 8x8 --reps 1
    sed -E 's/"(build_ms|mrays_best|mrays_median)": [^,]*,//g' "$TMP/out" > "bench-$tag.json"
done
for f in trace locate render bench; do
    ext=json; [ "$f" = render ] && ext=png
    [ -s "$f-en.$ext" ] && cmp -s "$f-en.$ext" "$f-pt.$ext" && cmp -s "$f-en.$ext" "$f-pt_all.$ext" \
        && ok || bad "$f's output differs between English and Portuguese"
done
grep -qE '"towards":\s+\[0, -0\.148340452930' trace-pt.json && ok || bad "the Portuguese trace: camera.towards is not [0, -0.14834..., ...]"
grep -qE '"cast_ms": [0-9]+\.[0-9]{3}$' stats-pt.json && ok || bad "the Portuguese stats: $(head -c 300 stats-pt.json)"

# The catalogue: compiled with msgfmt's checks (each translation keeps the %-directives
# of its message), nothing untranslated or fuzzy, and every message the sources hold
# today is in it (after a new message: make po, then translate it).
cd "$OLDPWD" || exit 1
msgfmt --check -o /dev/null src/po/pt_BR.po 2> "$TMP/msgfmt.err" && ok || bad "msgfmt --check src/po/pt_BR.po: $(head -5 "$TMP/msgfmt.err")"
[ -z "$(msgattrib --untranslated src/po/pt_BR.po)" ] && ok || bad "src/po/pt_BR.po has untranslated messages: $(msgattrib --untranslated src/po/pt_BR.po | grep '^msgid' | head -5)"
[ -z "$(msgattrib --only-fuzzy src/po/pt_BR.po)" ] && ok || bad "src/po/pt_BR.po has fuzzy messages: $(msgattrib --only-fuzzy src/po/pt_BR.po | grep '^msgid' | head -5)"
make --no-print-directory -s -f - po-check > "$TMP/pot.log" 2>&1 <<MAKE || true
include Makefile
po-check:
	xgettext --from-code=UTF-8 --language=C \$(XGETTEXT_KEYWORDS) --msgid-bugs-address=- -o $TMP/now.pot \$(sort \$(LIB_SRC) src/main.c)
MAKE
[ -s "$TMP/now.pot" ] && msgcmp src/po/pt_BR.po "$TMP/now.pot" > "$TMP/msgcmp.err" 2>&1 && ok \
    || bad "messages of the sources missing from src/po/pt_BR.po (run make po and translate them): $(head -c 600 "$TMP/msgcmp.err") $(tail -3 "$TMP/pot.log")"

# The lecture's Portuguese: no translation uses a word lessons/glossary.json says to
# avoid (European forms such as "ficheiro", "ecrã", "grelha"; mesoclisis), matched as
# tests/lessons/glossary.test.js matches the lessons.
if command -v node > /dev/null; then
    msgattrib --no-wrap --no-obsolete src/po/pt_BR.po > "$TMP/nowrap.po"
    node - "$TMP/nowrap.po" lessons/glossary.json > "$TMP/glossary.txt" 2>&1 <<'JS'
const fs = require('fs');
const [po, glossaryFile] = process.argv.slice(2);
const glossary = JSON.parse(fs.readFileSync(glossaryFile, 'utf8'));
const esc = (w) => w.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const avoid = [];
for (const t of glossary.terms) {
  for (const w of t.avoid || []) avoid.push({ re: new RegExp(`(?<![\\p{L}-])${esc(w)}(?![\\p{L}-])`, 'iu'), term: t.pt, word: w });
  for (const p of t.avoid_patterns || []) avoid.push({ re: new RegExp(p, 'iu'), term: t.pt, word: p });
}
const strs = [...fs.readFileSync(po, 'utf8').matchAll(/^msgstr(?:\[\d\])? "(.*)"$/gm)].map((m) => m[1].replace(/\\n/g, ' ').replace(/\\"/g, '"'));
const problems = [];
for (const s of strs) for (const a of avoid) if (a.re.test(s)) problems.push(`"${a.word}" (say ${a.term}) in: ${s}`);
console.log(problems.length ? problems.join('\n') : `translations checked: ${strs.length}`);
JS
    grep -qE "^translations checked: [0-9]{3}" "$TMP/glossary.txt" && ok || bad "src/po/pt_BR.po against lessons/glossary.json: $(head -5 "$TMP/glossary.txt")"
else
    bad "node is needed to check src/po/pt_BR.po against lessons/glossary.json"
fi

finish cli-i18n
