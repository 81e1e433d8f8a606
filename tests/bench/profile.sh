#!/usr/bin/env bash
# profile.sh: instructions, simulated cache misses and mispredicted branches per ray of the
# bvh and of Embree, counted by valgrind (issue 17: hardware counters are not available on
# these machines, and callgrind's counts do not depend on the machine's load). Behind
# `make bench-profile`.
#   - the rays: the bunny's camera rays at PROFILE_SIZE (256x192), rounded to float by
#     embree_bench --write-rays so that both cast the same ones, and PROFILE_RAYS (100000)
#     incoherent rays (incoherent_rays.js, seed 1);
#   - callgrind with --toggle-collect on the casting loop only (bench.c's cast_rays,
#     embree_bench.c's cast): loading and building are not counted;
#   - --cache-sim=yes --branch-sim=yes: the model of cachegrind (D1 and LL as valgrind
#     takes them from this machine), Bcm the conditional branches mispredicted.
# Writes BENCH_OUT/callgrind.{raystep,embree}.{camera,incoherent}.out (read them with
# callgrind_annotate --auto=yes) and prints a table. Environment: RAYSTEP, EMBREE (empty:
# raystep only), MESH_DIR, BENCH_OUT (build/bench), PROFILE_SIZE, PROFILE_RAYS.
set -eu
RAYSTEP=${RAYSTEP:-build/raystep}
EMBREE=${EMBREE:-}
BENCH_OUT=${BENCH_OUT:-build/bench}
MESH_DIR=${MESH_DIR:-../shared/data/meshes}
[ -d "$MESH_DIR" ] || MESH_DIR=/work/shared/data/meshes
PROFILE_SIZE=${PROFILE_SIZE:-256x192}
PROFILE_RAYS=${PROFILE_RAYS:-100000}
HERE=$(cd "$(dirname "$0")" && pwd)
command -v valgrind > /dev/null || { echo "profile: valgrind not found"; exit 1; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$BENCH_OUT"
obj="$MESH_DIR/stanford-bunny.obj"
node "$HERE/mesh_scene.js" "$obj" "$TMP/bunny.json" 1024x768
node "$HERE/incoherent_rays.js" "$obj" "$PROFILE_RAYS" 1 "$TMP/incoherent.rays"
camera=(--size "$PROFILE_SIZE")
if [ -n "$EMBREE" ]; then
    "$EMBREE" "$TMP/bunny.json" --reps 1 --size "$PROFILE_SIZE" --write-rays "$TMP/camera.rays" > /dev/null
    camera=(--rays "$TMP/camera.rays")
fi

# totals FILE RAYS: the events of one callgrind file divided by the rays.
totals() {
    callgrind_annotate "$1" 2> /dev/null | awk -v n="$2" '
        /^Events recorded:/ { for (i = 3; i <= NF; i++) ev[i - 2] = $i; ne = NF - 2 }
        /PROGRAM TOTALS/ { k = 0; for (i = 1; i <= NF && k < ne; i++) if ($i ~ /^[0-9,]+$/) { gsub(",", "", $i); v[ev[++k]] = $i } }
        END { printf "%.0f | %.2f | %.3f | %.2f", v["Ir"] / n, v["D1mr"] / n, v["DLmr"] / n, v["Bcm"] / n }'
}

echo "callgrind on the bunny (69,451 triangles), the casting loop only, 1 thread; per ray:"
echo
echo "| program | rays | instructions | D1 read misses | LL read misses | mispredicted branches |"
echo "|---------|------|-------------:|---------------:|---------------:|----------------------:|"
for kind in camera incoherent; do
    if [ "$kind" = camera ]; then rays=("${camera[@]}"); else rays=(--rays "$TMP/incoherent.rays"); fi
    for prog in raystep embree; do
        out="$BENCH_OUT/callgrind.$prog.$kind.out"
        if [ "$prog" = raystep ]; then
            valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes --toggle-collect=cast_rays \
                --callgrind-out-file="$out" "$RAYSTEP" bench "$TMP/bunny.json" --accel bvh --threads 1 --reps 1 \
                "${rays[@]}" > "$TMP/line" 2> /dev/null
        else
            [ -n "$EMBREE" ] || continue
            valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes --toggle-collect=cast \
                --callgrind-out-file="$out" "$EMBREE" "$TMP/bunny.json" --threads 1 --reps 1 \
                "${rays[@]}" > "$TMP/line" 2> /dev/null
        fi
        n=$(grep -o '"rays": [0-9]*' "$TMP/line" | awk '{ print $2 }')
        printf '| %s | %s %s | %s |\n' "$prog" "$n" "$kind" "$(totals "$out" "$n")"
    done
done
echo
echo "(where they go: callgrind_annotate --auto=yes --show=Ir,D1mr,Bcm $BENCH_OUT/callgrind.raystep.incoherent.out)"
