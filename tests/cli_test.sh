#!/usr/bin/env bash
# cli_test.sh: the raystep command line end to end: exit statuses, error texts,
# whole-or-nothing output, determinism across thread counts.
set -u
RAYSTEP=${RAYSTEP:-build/raystep}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0 fail=0
ok()   { pass=$((pass + 1)); }
bad()  { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect STATUS STDERR-SUBSTRING -- command...
expect() {
    local want=$1 text=$2; shift 3
    "$@" >"$TMP/out" 2>"$TMP/err"; local got=$?
    if [ "$got" != "$want" ]; then bad "$* -> status $got, want $want ($(head -c 300 "$TMP/err"))"; return; fi
    if [ -n "$text" ] && ! grep -qF -- "$text" "$TMP/err"; then bad "$* -> stderr lacks '$text': $(head -c 300 "$TMP/err")"; return; fi
    ok
}

SCENE=lessons/01-first-image/scene.json
expect 0 "" -- "$RAYSTEP" --version
grep -q '^raystep [0-9]' "$TMP/out" && ok || bad "--version prints raystep N"
expect 0 "" -- "$RAYSTEP" --help
grep -q 'raystep render SCENE.json' "$TMP/out" && ok || bad "--help shows the render usage"
expect 2 "" -- "$RAYSTEP"
expect 2 "unknown command 'paint'" -- "$RAYSTEP" paint x
expect 2 "render needs -o OUT.png" -- "$RAYSTEP" render "$SCENE"
expect 2 "--size wants WxH" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --size 100
expect 2 "--size wants WxH" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --size 100000x100000
expect 2 "--accel wants" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --accel kd
expect 2 "--sphere wants algebraic or geometric" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --sphere magic
expect 2 "--spp wants a square" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --spp 3
expect 2 "--threads wants" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --threads 0
expect 2 "unknown option '--fast'" -- "$RAYSTEP" render "$SCENE" -o "$TMP/a.png" --fast
expect 2 "trace needs --pixel I,J" -- "$RAYSTEP" trace "$SCENE"
expect 2 "is outside the 320x240 image" -- "$RAYSTEP" trace "$SCENE" --pixel 320,0
expect 1 "raystep: $TMP/none.json: cannot read" -- "$RAYSTEP" render "$TMP/none.json" -o "$TMP/a.png"

# A syntax error names FILE:LINE:COL and writes nothing.
printf '{\n  "camera": {\n    "eye": [0, 0, 0,]\n' > "$TMP/broken.json"
expect 2 "raystep: $TMP/broken.json:3:" -- "$RAYSTEP" render "$TMP/broken.json" -o "$TMP/broken.png"
[ ! -e "$TMP/broken.png" ] && ok || bad "no PNG after a scene error"
# An invalid value names its JSON path.
sed 's/"radius": 1,/"radius": -1,/' "$SCENE" > "$TMP/negative.json"
expect 2 "raystep: $TMP/negative.json: objects[0].radius:" -- "$RAYSTEP" render "$TMP/negative.json" -o "$TMP/n.png"
# An unwritable output fails with status 1 and leaves no temporary file.
expect 1 "cannot write" -- "$RAYSTEP" render "$SCENE" -o "$TMP/no/such/dir/a.png" --size 8x6
[ -z "$(ls "$TMP" | grep tmp-)" ] && ok || bad "temporary files left behind"

# Renders: identical bytes for 1 and 2 threads, and for both sphere methods' image size.
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/t1.png" --threads 1 --size 160x120
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/t2.png" --threads 2 --size 160x120
cmp -s "$TMP/t1.png" "$TMP/t2.png" && ok || bad "1 and 2 threads give different images"
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/t3.png" --threads 3 --size 160x120 --spp 4
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/t4.png" --threads 1 --size 160x120 --spp 4
cmp -s "$TMP/t3.png" "$TMP/t4.png" && ok || bad "--spp 4 differs between 1 and 3 threads"

# Traces: to stdout by default, byte-identical when repeated.
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150
cp "$TMP/out" "$TMP/trace1.json"
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150 -o "$TMP/trace2.json"
cmp -s "$TMP/trace1.json" "$TMP/trace2.json" && ok || bad "repeated traces differ"
grep -q '"format":	"raystep-trace"' "$TMP/trace1.json" && ok || bad "trace has its format tag"
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150 --max-steps 3 -o "$TMP/short.json"
grep -q '"truncated":	true' "$TMP/short.json" && ok || bad "--max-steps marks the trace truncated"

# Accelerators: byte-identical images; --stats and --heatmap written.
for accel in bounds bvh; do
    expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/acc-$accel.png" --size 160x120 --accel "$accel" \
        --stats "$TMP/stats-$accel.json" --heatmap "$TMP/heat-$accel.png"
    cmp -s "$TMP/t1.png" "$TMP/acc-$accel.png" && ok || bad "--accel $accel changes the image"
    grep -q '"primitive_tests_per_ray"' "$TMP/stats-$accel.json" && ok || bad "--stats file for $accel"
    [ "$(head -c 8 "$TMP/heat-$accel.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && ok || bad "heatmap is a PNG"
done
expect 2 "--accel grid is not implemented yet" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g.png" --accel grid

# bench prints one JSON object with the contract's fields.
expect 0 "" -- "$RAYSTEP" bench "$SCENE" --accel bvh --size 64x48 --reps 2 --threads 2
for key in accel threads rays build_ms mrays_best mrays_median primitive_tests_per_ray node_visits_per_ray; do
    grep -q "\"$key\":" "$TMP/out" && ok || bad "bench output lacks $key"
done
grep -q '"rays": 3072' "$TMP/out" && ok || bad "bench casts one ray per pixel"
# --rays FILE (float32 records) and --dump-hits: one ray straight down the camera axis.
printf '\x00\x00\x00\x00\xcd\xcc\x99\x3f\x00\x00\xc0\x40\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\xbf' > "$TMP/one.rays"
expect 0 "" -- "$RAYSTEP" bench "$SCENE" --rays "$TMP/one.rays" --dump-hits "$TMP/hits.bin" --reps 1
[ "$(wc -c < "$TMP/hits.bin")" -eq 8 ] && ok || bad "--dump-hits writes 8 bytes per ray"
printf 'abc' > "$TMP/bad.rays"
expect 2 "24-byte records" -- "$RAYSTEP" bench "$SCENE" --rays "$TMP/bad.rays"

# --html: one self-contained page, the trace inlined, nothing fetched.
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150 --html "$TMP/page.html"
grep -q 'window.RS_EMBEDDED_TRACE = {' "$TMP/page.html" && ok || bad "the page embeds the trace"
grep -q '<script src=' "$TMP/page.html" && bad "the page still loads scripts from files" || ok
[ ! -s "$TMP/out" ] && ok || bad "--html alone prints no trace"

# A mesh that cannot be read is an invalid scene (2), naming the field.
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]}, "objects": [{"type": "mesh", "file": "gone.obj"}]}' > "$TMP/mesh.json"
expect 2 "raystep: $TMP/mesh.json: objects[0].file: cannot read mesh \"gone.obj\"" -- "$RAYSTEP" render "$TMP/mesh.json" -o "$TMP/m.png"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
