#!/usr/bin/env bash
# cli_options_test.sh: the command line's conventions: help per command, getopt_long's
# forms (--opt=value, --opt value, short options, abbreviations, `--`), an option of
# another command refused, and the nearest option suggested for a misspelt one.
set -u
source "$(dirname "$0")/cli_util.sh"
SCENE=$PWD/lessons/01-first-image/scene.json

# Help: per command, three ways, the same text, exit 0, on standard output.
for cmd in render trace bench locate; do
    expect 0 "" -- "$RAYSTEP" "$cmd" --help
    cp "$TMP/out" "$TMP/help-$cmd"
    head -1 "$TMP/help-$cmd" | grep -q "^usage: raystep $cmd SCENE.json" && ok || bad "$cmd --help starts with its usage"
    expect 0 "" -- "$RAYSTEP" help "$cmd"
    cmp -s "$TMP/out" "$TMP/help-$cmd" && ok || bad "raystep help $cmd differs from $cmd --help"
    expect 0 "" -- "$RAYSTEP" "$cmd" -h
    cmp -s "$TMP/out" "$TMP/help-$cmd" && ok || bad "$cmd -h differs from $cmd --help"
    # --help wins even after other options and a scene that does not exist.
    expect 0 "" -- "$RAYSTEP" "$cmd" /no/such/scene.json --accel bvh --help
    cmp -s "$TMP/out" "$TMP/help-$cmd" && ok || bad "$cmd ... --help prints the help"
    awk 'length($0) > 79 { exit 1 }' "$TMP/help-$cmd" && ok || bad "$cmd --help has lines over 79 columns"
done
grep -q -- '--pixel I,J' "$TMP/help-trace" && ok || bad "trace --help lists --pixel"
grep -q -- '--pixel' "$TMP/help-render" && bad "render --help lists --pixel" || ok
grep -q -- '--point X,Y,Z' "$TMP/help-locate" && ok || bad "locate --help lists --point"
grep -q -- '--reps R' "$TMP/help-bench" && ok || bad "bench --help lists --reps"
expect 0 "" -- "$RAYSTEP" --help
for cmd in render trace bench locate; do
    grep -q "^  $cmd  " "$TMP/out" && ok || bad "--help lists the command $cmd"
done
expect 0 "" -- "$RAYSTEP" help
expect 2 "unknown command 'paint'" -- "$RAYSTEP" help paint
expect 2 "did you mean render?" -- "$RAYSTEP" rendr "$SCENE"

# --size=WxH, --size WxH, -s WxH, -sWxH and an abbreviation give the same image, of that size.
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --size 40x30 --threads 1
[ "$(png_size "$TMP/a.png")" = 40x30 ] && ok || bad "--size 40x30 makes a 40x30 PNG, got $(png_size "$TMP/a.png")"
n=0
for form in "--size=40x30" "-s 40x30" "-s40x30" "--si 40x30" "--siz=40x30"; do
    n=$((n + 1))
    # shellcheck disable=SC2086
    expect 0 "" -- "$RAYSTEP" render $form "$SCENE" -j 2 -q --output="$TMP/f$n.png"
    cmp -s "$TMP/a.png" "$TMP/f$n.png" && ok || bad "render $form differs from --size 40x30"
done
# Trace: -p and --pixel=, the pixel recorded is the one asked for.
expect 0 "" -- "$RAYSTEP" trace -p 12,7 "$SCENE" -s 40x30 -o "$TMP/p1.json"
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel=12,7 --size=40x30 --output "$TMP/p2.json"
cmp -s "$TMP/p1.json" "$TMP/p2.json" && ok || bad "trace -p and --pixel= differ"
grep -q '"pixel":	\[12, 7\]' "$TMP/p1.json" && ok || bad "trace -p 12,7 records pixel [12, 7]"
# A negative value is a value, not an option.
expect 0 "" -- "$RAYSTEP" locate "$SCENE" --point -1,0.5,-2 -o "$TMP/loc.json"
grep -q '"point":	\[-1, 0.5, -2\]' "$TMP/loc.json" && ok || bad "--point -1,0.5,-2 is recorded"

# `--` ends the options: a scene file whose name starts with a dash.
cp "$SCENE" "$TMP/-s.json"
(cd "$TMP" && "$RAYSTEP" render -o dash.png --size 40x30 -- -s.json) 2>"$TMP/err" && ok || bad "-- then -s.json: $(cat "$TMP/err")"
cmp -s "$TMP/a.png" "$TMP/dash.png" && ok || bad "the scene after -- renders the same image"
(cd "$TMP" && "$RAYSTEP" render -o dash2.png -s.json 2>"$TMP/err"); [ $? -eq 2 ] && grep -q -- "--size wants WxH" "$TMP/err" && ok || bad "without --, -s.json is -s .json"
expect 2 "unexpected argument 'b.json'" -- "$RAYSTEP" render -o "$TMP/x.png" -- "$SCENE" b.json

# Bad options: the nearest one suggested, another command's option named, exit 2, nothing written.
expect 2 "unknown option '--pixle' (did you mean --pixel?)" -- "$RAYSTEP" trace "$SCENE" --pixle 1,1
expect 2 "unknown option '--treads' (did you mean --threads?)" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" --treads 2
expect 2 "(did you mean --max-steps?)" -- "$RAYSTEP" trace "$SCENE" -p 1,1 --max-stesp=3
expect 2 "unknown option '--pixel' for render (an option of trace)" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" --pixel 1,1
expect 2 "unknown option '-p' for render (an option of trace)" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" -p 1,1
expect 2 "unknown option '-o' for bench (an option of render)" -- "$RAYSTEP" bench "$SCENE" -o "$TMP/x.png"
expect 2 "option '--octree' is ambiguous: --octree-depth, --octree-leaf" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" --octree 3
expect 2 "option --quiet takes no value" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" --quiet=yes
expect 2 "option -o needs a value" -- "$RAYSTEP" render "$SCENE" -o
expect 2 "option --pixel needs a value" -- "$RAYSTEP" trace "$SCENE" --pixel
expect 2 "unknown option '-x'" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" -qx
expect 2 "(see raystep render --help)" -- "$RAYSTEP" render "$SCENE" -o "$TMP/x.png" --fast
[ ! -e "$TMP/x.png" ] && ok || bad "a usage error wrote an image"

finish cli-options
