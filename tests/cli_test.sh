#!/usr/bin/env bash
# cli_test.sh: the raystep command line end to end: exit statuses, error texts,
# whole-or-nothing output, determinism across thread counts.
set -u
source "$(dirname "$0")/cli_util.sh"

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
for accel in bounds bvh grid bsp octree; do
    expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/acc-$accel.png" --size 160x120 --accel "$accel" \
        --stats "$TMP/stats-$accel.json" --heatmap "$TMP/heat-$accel.png"
    cmp -s "$TMP/t1.png" "$TMP/acc-$accel.png" && ok || bad "--accel $accel changes the image"
    grep -q '"primitive_tests_per_ray"' "$TMP/stats-$accel.json" && ok || bad "--stats file for $accel"
    [ "$(head -c 8 "$TMP/heat-$accel.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && ok || bad "heatmap is a PNG"
done
# Every kind is implemented: none answers "not implemented yet".
"$RAYSTEP" render "$SCENE" -o "$TMP/o.png" --size 16x12 --accel octree 2>&1 | grep -q "not implemented" && bad "--accel octree is not implemented" || ok
# Build options: --grid-res and --bsp-planes change the structure, never the image.
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g111.png" --size 160x120 --accel grid --grid-res 1,1,1
cmp -s "$TMP/t1.png" "$TMP/g111.png" && ok || bad "--grid-res 1,1,1 changes the image"
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/gfine.png" --size 160x120 --accel grid --grid-res 200,150,100
cmp -s "$TMP/t1.png" "$TMP/gfine.png" && ok || bad "a fine --grid-res changes the image"
expect 0 "" -- "$RAYSTEP" render "$SCENE" -o "$TMP/bauto.png" --size 160x120 --accel bsp --bsp-planes auto
cmp -s "$TMP/t1.png" "$TMP/bauto.png" && ok || bad "--bsp-planes auto changes the image"
expect 2 "--grid-res wants NX,NY,NZ" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g.png" --accel grid --grid-res 4,4
expect 2 "--grid-res wants NX,NY,NZ" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g.png" --accel grid --grid-res 0,4,4
expect 2 "is 1000000000000 cells, more than the 16777216 allowed" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g.png" --accel grid --grid-res 10000,10000,10000
expect 2 "--bsp-planes wants axis or auto" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g.png" --accel bsp --bsp-planes diagonal
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150 --accel grid --grid-res 8,6,4 -o "$TMP/gt1.json"
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150 --accel grid --grid-res 8,6,4 -o "$TMP/gt2.json"
cmp -s "$TMP/gt1.json" "$TMP/gt2.json" && ok || bad "repeated grid traces differ"
grep -q '"resolution":	\[8, 6, 4\]' "$TMP/gt1.json" && ok || bad "the grid trace names its resolution"
grep -q '"kind":	"grid.cell"' "$TMP/gt1.json" && ok || bad "the grid trace has grid.cell steps"
# The same pixel through all six accelerators: one file, one run each, all agreeing.
expect 0 "" -- "$RAYSTEP" trace lessons/12-polygons/scene.json --pixel 100,100 --accel all -o "$TMP/all.json"
[ "$(grep -c '"kind":	"accel.run"' "$TMP/all.json")" -eq 6 ] && ok || bad "--accel all has six runs"
grep -q '"agree":	true' "$TMP/all.json" && ok || bad "--accel all: the six agree"
grep -q '"accel":	"all"' "$TMP/all.json" && ok || bad "--accel all names itself"
expect 2 "--accel wants" -- "$RAYSTEP" render "$SCENE" -o "$TMP/g.png" --accel all
# Point location.
expect 0 "" -- "$RAYSTEP" locate lessons/12-polygons/scene.json --point 0,0.5,0 -o "$TMP/loc.json"
grep -q '"kind":	"bsp.locate"' "$TMP/loc.json" && ok || bad "locate traces bsp.locate steps"
grep -q '"mode":	"locate"' "$TMP/loc.json" && ok || bad "a locate trace says so"
expect 0 "" -- "$RAYSTEP" locate lessons/12-polygons/scene.json --point 0,0.5,0 --accel octree
expect 2 "locate needs --accel bsp, octree or grid" -- "$RAYSTEP" locate "$SCENE" --point 0,0,0 --accel bvh
expect 2 "locate needs --point X,Y,Z" -- "$RAYSTEP" locate "$SCENE"
expect 2 "--point wants X,Y,Z" -- "$RAYSTEP" locate "$SCENE" --point 1,2
expect 0 "" -- "$RAYSTEP" trace "$SCENE" --pixel 100,150 --accel bsp -o "$TMP/bt.json"
grep -q '"kind":	"bsp.node"' "$TMP/bt.json" && ok || bad "the bsp trace has bsp.node steps"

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
grep -q '<script type="application/json" id="rs-embedded-trace">' "$TMP/page.html" && ok || bad "the page embeds the trace as JSON text"
grep -q '<script src=' "$TMP/page.html" && bad "the page still loads scripts from files" || ok
[ ! -s "$TMP/out" ] && ok || bad "--html alone prints no trace"

# A mesh that cannot be read is an invalid scene (2), naming the field.
printf '{"camera": {"eye": [0,0,5], "towards": [0,0,-1], "up": [0,1,0]}, "objects": [{"type": "mesh", "file": "gone.obj"}]}' > "$TMP/mesh.json"
expect 2 "raystep: $TMP/mesh.json: objects[0].file: cannot read mesh \"gone.obj\"" -- "$RAYSTEP" render "$TMP/mesh.json" -o "$TMP/m.png"

finish cli
