#!/usr/bin/env bash
# cli_stdio_test.sh: the standard streams: a scene from standard input (`-`, meshes then
# relative to the current folder), `-o -` for the PNG and the trace, and a PNG refused
# when standard output is a terminal.
set -u
source "$(dirname "$0")/cli_util.sh"
SCENE=$PWD/lessons/01-first-image/scene.json

# The scene from standard input gives the image of the scene file, byte for byte.
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/file.png" --size 40x30
"$RAYSTEP" render - -o "$TMP/stdin.png" --size 40x30 < "$SCENE" 2>"$TMP/err" && ok || bad "render - failed: $(cat "$TMP/err")"
cmp -s "$TMP/file.png" "$TMP/stdin.png" && ok || bad "render - differs from render FILE"
# -o - writes the same PNG to standard output (a pipe here), nothing on stderr.
"$RAYSTEP" render "$SCENE" -o - --size 40x30 > "$TMP/stdout.png" 2>"$TMP/err" && ok || bad "render -o - failed: $(cat "$TMP/err")"
cmp -s "$TMP/file.png" "$TMP/stdout.png" && ok || bad "render -o - differs from -o FILE"
[ ! -s "$TMP/err" ] && ok || bad "render -o - printed on stderr: $(cat "$TMP/err")"
[ ! -e ./- ] && [ ! -e "$TMP/-" ] && ok || bad "render -o - made a file named -"
# Both at once, through a pipe.
"$RAYSTEP" render - -o - --size 40x30 < "$SCENE" | cat > "$TMP/pipe.png"
cmp -s "$TMP/file.png" "$TMP/pipe.png" && ok || bad "render - -o - | cat differs"

# On a terminal the PNG is refused (exit 2) before any work, and no byte of it is written.
if script -qec "true" /dev/null > /dev/null 2>&1; then
    script -qec "'$RAYSTEP' render '$SCENE' -o - --size 40x30; echo \"status=\$?\"" /dev/null > "$TMP/tty" 2>&1
    grep -q "standard output is a terminal" "$TMP/tty" && ok || bad "-o - on a terminal: no refusal: $(head -c 200 "$TMP/tty")"
    grep -q "status=2" "$TMP/tty" && ok || bad "-o - on a terminal: status is not 2"
    grep -aq "IHDR" "$TMP/tty" && bad "-o - on a terminal wrote PNG bytes" || ok
    # A trace is text: it may go to a terminal.
    script -qec "'$RAYSTEP' trace '$SCENE' -p 1,1 -s 4x3 -o -; echo \"status=\$?\"" /dev/null > "$TMP/tty" 2>&1
    grep -q "status=0" "$TMP/tty" && grep -q '"format":' "$TMP/tty" && ok || bad "trace -o - on a terminal"
else
    bad "script(1) cannot make a terminal here (util-linux's script is needed)"
fi

# One output at most on standard output, checked before any work (nothing printed).
expect 2 "-o and --heatmap cannot both go to standard output" -- "$RAYSTEP" render "$SCENE" -o - --heatmap - -s 8x6
[ ! -s "$TMP/out" ] && ok || bad "render -o - --heatmap - printed something"
expect 2 "-o and --stats cannot both go to standard output" -- "$RAYSTEP" render "$SCENE" -o - --stats - -s 8x6
expect 2 "the JSON result and --dump-hits cannot both go to standard output" -- "$RAYSTEP" bench "$SCENE" --dump-hits - -s 8x6
[ ! -s "$TMP/out" ] && ok || bad "bench --dump-hits - printed something"
expect 2 "-o and --html cannot both go to standard output" -- "$RAYSTEP" trace "$SCENE" -p 1,1 -s 8x6 -o - --html -
# Each alone is fine: the heatmap, the stats and the viewer page on standard output.
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/h.png" -s 8x6 --heatmap "$TMP/heat.png"
"$RAYSTEP" render "$SCENE" -o "$TMP/h2.png" -s 8x6 --heatmap - > "$TMP/heat-stdout.png" && cmp -s "$TMP/heat.png" "$TMP/heat-stdout.png" && ok \
    || bad "--heatmap - differs from --heatmap FILE"
"$RAYSTEP" render "$SCENE" -o "$TMP/h3.png" -s 8x6 --stats - | grep -q '"primitive_tests_per_ray"' && ok || bad "--stats - prints the statistics"
expect 0 "" -- "$RAYSTEP" trace "$SCENE" -p 1,1 -s 8x6 --html "$TMP/page.html"
"$RAYSTEP" trace "$SCENE" -p 1,1 -s 8x6 --html - > "$TMP/page-stdout.html" && [ -s "$TMP/page.html" ] && cmp -s "$TMP/page.html" "$TMP/page-stdout.html" && ok \
    || bad "--html - differs from --html FILE"
if script -qec "true" /dev/null > /dev/null 2>&1; then
    script -qec "'$RAYSTEP' render '$SCENE' -o '$TMP/h4.png' -s 8x6 --heatmap -; echo \"status=\$?\"" /dev/null > "$TMP/tty" 2>&1
    grep -q -- "--heatmap -: standard output is a terminal" "$TMP/tty" && grep -q "status=2" "$TMP/tty" && ok || bad "--heatmap - on a terminal: $(head -c 200 "$TMP/tty")"
    [ ! -e "$TMP/h4.png" ] && ok || bad "--heatmap - on a terminal still rendered the image"
fi

# Traces: -o - and no -o are the same text; from standard input the scene is "<stdin>".
expect 0 "" -- "$RAYSTEP" trace "$SCENE" -p 20,15 -s 40x30 -o "$TMP/t-file.json"
"$RAYSTEP" trace "$SCENE" -p 20,15 -s 40x30 -o - > "$TMP/t-dash.json" && ok || bad "trace -o - failed"
cmp -s "$TMP/t-file.json" "$TMP/t-dash.json" && ok || bad "trace -o - differs from -o FILE"
"$RAYSTEP" trace - -p 20,15 -s 40x30 < "$SCENE" > "$TMP/t-stdin.json" && ok || bad "trace - failed"
grep -q '"scene":	"<stdin>"' "$TMP/t-stdin.json" && ok || bad "a trace of standard input names its scene <stdin>"
# Apart from the scene's name, the trace is the file's.
diff <(grep -v '"scene":' "$TMP/t-file.json") <(grep -v '"scene":' "$TMP/t-stdin.json") > /dev/null && ok || bad "trace - differs from trace FILE beyond the name"
"$RAYSTEP" locate - --point 0,0.5,0 < lessons/12-polygons/scene.json > "$TMP/loc.json" && ok || bad "locate - failed"
grep -q '"kind":	"bsp.locate"' "$TMP/loc.json" && ok || bad "locate - traces the descent"
"$RAYSTEP" bench - --size 16x12 --reps 1 < "$SCENE" > "$TMP/bench.json" && ok || bad "bench - failed"
grep -q '"rays": 192' "$TMP/bench.json" && ok || bad "bench - casts 16x12 rays"

# Errors on standard input are named <stdin>, with line and column, exit 2.
printf '{\n  "camera": {\n    "eye": [0, 0, 0,]\n' > "$TMP/broken.json"
expect 2 "raystep: <stdin>:3:" -- sh -c "'$RAYSTEP' render - -o '$TMP/b.png' < '$TMP/broken.json'"
[ ! -e "$TMP/b.png" ] && ok || bad "no PNG after a scene error on standard input"
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]}}\0{}' > "$TMP/nul.json"
expect 2 "raystep: <stdin>:1:" -- sh -c "'$RAYSTEP' render - -o '$TMP/b.png' < '$TMP/nul.json'"
grep -q "NUL" "$TMP/err" && ok || bad "a NUL byte on standard input is named: $(cat "$TMP/err")"
expect 2 "empty file" -- sh -c "'$RAYSTEP' render - -o '$TMP/b.png' < /dev/null"

# Meshes: relative to the scene file's folder for a file, to the current folder for `-`.
mkdir -p "$TMP/a"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$TMP/a/tri.obj"
printf '{"camera": {"eye": [0.3,0.3,3], "towards": [0,0,-1], "up": [0,1,0]}, "image": {"width": 8, "height": 6},\n "objects": [{"type": "mesh", "file": "tri.obj"}]}\n' > "$TMP/a/mesh.json"
(cd "$TMP" && "$RAYSTEP" render a/mesh.json -o m1.png) 2>"$TMP/err" && ok || bad "a mesh beside its scene file: $(cat "$TMP/err")"
(cd "$TMP/a" && "$RAYSTEP" render - -o ../m2.png < mesh.json) 2>"$TMP/err" && ok || bad "a mesh in the current folder from -: $(cat "$TMP/err")"
cmp -s "$TMP/m1.png" "$TMP/m2.png" && ok || bad "the mesh scene renders the same from - and from the file"
(cd "$TMP" && "$RAYSTEP" render - -o m3.png < a/mesh.json) 2>"$TMP/err"; st=$?
[ $st -eq 2 ] && grep -q 'raystep: <stdin>: objects\[0\].file: cannot read mesh "tri.obj"' "$TMP/err" && ok \
    || bad "from -, tri.obj is looked for in the current folder (status $st: $(cat "$TMP/err"))"

finish cli-stdio
