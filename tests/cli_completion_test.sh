#!/usr/bin/env bash
# cli_completion_test.sh: the bash completion (src/raystep.bash-completion), sourced and
# driven as bash drives it (COMP_WORDS, COMP_CWORD, then COMPREPLY): commands, each
# command's options against its --help, the accelerators (each one raystep accepts),
# values after --opt and --opt=, and file names by kind.
set -u
source "$(dirname "$0")/cli_util.sh"
COMPLETION=${COMPLETION:-$PWD/src/raystep.bash-completion}
SCENE=$PWD/lessons/01-first-image/scene.json
bash -n "$COMPLETION" && ok || bad "$COMPLETION is not valid bash"
# shellcheck source=/dev/null
source "$COMPLETION"
complete -p raystep 2>/dev/null | grep -q -- "-F _raystep raystep" && ok || bad "the file registers _raystep for raystep"

# offers WORD...: the completions for the command line WORD... (the last word is the one
# being completed), sorted, one a line.
offers() {
    COMP_WORDS=("$@")
    COMP_CWORD=$(($# - 1))
    COMP_LINE="$*"
    COMPREPLY=()
    _raystep
    printf '%s\n' "${COMPREPLY[@]}" | sed '/^$/d' | sort
}
# same WHAT WANT GOT: the two lists (one item a line) are equal.
same() {
    [ "$2" = "$3" ] && ok || bad "$1: got [$(echo $3)], want [$(echo $2)]"
}
lines() { printf '%s\n' "$@" | sort; }

same "raystep <TAB>" "$(lines --help --version bench diff help locate render serve trace)" "$(offers raystep "")"
same "raystep re<TAB>" "render" "$(offers raystep re)"
same "raystep help <TAB>" "$(lines bench diff locate render serve trace)" "$(offers raystep help "")"
same "raystep se<TAB>" "serve" "$(offers raystep se)"

# Each command's options are those its --help lists, long and short.
for cmd in render trace bench locate serve diff; do
    want=$("$RAYSTEP" "$cmd" --help | sed -nE 's/^  (-[a-z]), (--[a-z-]+).*/\1\n\2/p; s/^      (--[a-z-]+).*/\1/p' | sort -u)
    [ -n "$want" ] && ok || bad "$cmd --help lists no options"
    same "raystep $cmd -<TAB>" "$want" "$(offers raystep "$cmd" "$SCENE" -)"
    same "raystep $cmd --<TAB>" "$(echo "$want" | grep -- '^--')" "$(offers raystep "$cmd" --)"
done

# Accelerators: the names offered, each accepted by raystep for that command.
same "render --accel <TAB>" "$(lines bounds bsp bvh grid list octree)" "$(offers raystep render x.json --accel "")"
same "bench --accel <TAB>" "$(lines bounds bsp bvh grid list octree)" "$(offers raystep bench --accel "")"
same "trace --accel <TAB>" "$(lines all bounds bsp bvh grid list octree)" "$(offers raystep trace -p 1,1 --accel "")"
same "locate --accel <TAB>" "$(lines bsp grid octree)" "$(offers raystep locate --accel "")"
for kind in $(offers raystep render --accel ""); do
    expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/k.png" -s 8x6 --accel "$kind"
done
for kind in $(offers raystep trace --accel ""); do
    expect 0 "" -- "$RAYSTEP" trace "$SCENE" -p 1,1 -s 8x6 -o "$TMP/k.json" --accel "$kind"
done
for kind in $(offers raystep locate --accel ""); do
    expect 0 "" -- "$RAYSTEP" locate "$SCENE" --point 0,0,0 -o "$TMP/k.json" --accel "$kind"
done
for kind in $(offers raystep bench --accel ""); do
    expect 0 "" -- "$RAYSTEP" bench "$SCENE" -s 8x6 --reps 1 --accel "$kind"
done
# --opt=value, split at '=' as bash does, and whole.
same "render --accel=b<TAB> (split)" "$(lines bounds bsp bvh)" "$(offers raystep render --accel = b)"
same "render --accel=<TAB> (split)" "$(lines bounds bsp bvh grid list octree)" "$(offers raystep render --accel =)"
same "render --accel=b<TAB> (whole)" "$(lines --accel=bounds --accel=bsp --accel=bvh)" "$(offers raystep render --accel=b)"
same "--bsp-planes <TAB>" "$(lines auto axis)" "$(offers raystep render --bsp-planes "")"
same "--sphere <TAB>" "$(lines algebraic geometric)" "$(offers raystep trace --sphere "")"
same "--triangle b<TAB>" "barycentric" "$(offers raystep bench --triangle b)"
same "--size <TAB>" "" "$(offers raystep render -s "")"
same "serve --port <TAB>" "" "$(offers raystep serve --port "")"
same "serve --host <TAB>" "" "$(offers raystep serve --host "")"

# File names: scenes, and each output's kind, with folders to descend into.
mkdir -p "$TMP/files/sub" && touch "$TMP/files/a.json" "$TMP/files/b.png" "$TMP/files/c.txt" "$TMP/files/d.html"
cd "$TMP/files" || exit 1
same "render <TAB>" "$(lines a.json sub)" "$(offers raystep render "")"
same "render a.json -o <TAB>" "$(lines b.png sub)" "$(offers raystep render a.json -o "")"
same "render --heatmap <TAB>" "$(lines b.png sub)" "$(offers raystep render --heatmap "")"
same "trace -o <TAB>" "$(lines a.json sub)" "$(offers raystep trace -o "")"
same "trace --html <TAB>" "$(lines d.html sub)" "$(offers raystep trace --html "")"
same "bench --rays <TAB>" "$(lines a.json b.png c.txt d.html sub)" "$(offers raystep bench --rays "")"
same "serve <TAB> (a scene or a lessons folder)" "$(lines a.json sub)" "$(offers raystep serve "")"
cd - > /dev/null || exit 1

finish cli-completion
