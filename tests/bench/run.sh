#!/usr/bin/env bash
# run.sh: the benchmarks behind `make bench`. Each figure is the median of REPS
# runs, the two binaries measured alternately so machine noise hits both alike.
#   - render time of the demo scene at 640x480 and of 500 spheres, 1 and 2 threads;
#   - the cost of the trace recorder when off: build/raystep against a build with
#     every recording block compiled out (RS_NO_TRACE);
#   - `raystep bench` on the shared meshes (bunny, ogre, igea) for list, bounds and
#     bvh, 1 and 2 threads, with Embree 3 beside it when EMBREE names its benchmark
#     (tests/bench/embree_bench.c), measured alternately, and how often its hits
#     agree with ours;
#   - issue 17's rows (section "accel", also `make bench-accel`): bvh against Embree 3
#     on the bunny and igea, 1024x768 camera rays and ACCEL_RAYS incoherent rays
#     (incoherent_rays.js, seed ACCEL_SEED), 1 and 2 threads, alternated; and on each
#     set of rays how often the two name the same primitive, brute force (list, in
#     double) deciding every ray where they differ (agree.js);
#   - time per ray against the number of primitives, 10^3 to 10^6 (synthetic scenes
#     from scaling_scene.js), as BENCH_OUT/scaling.md and BENCH_OUT/scaling.svg.
#   - fans of 10^3 to 10^6 triangles sharing a vertex (fan_scene.js, issue 19): build
#     time and bytes of bvh, grid, octree and bsp (8x8 pixels, 1 thread).
# Environment: RAYSTEP, NOTRACE, EMBREE (empty: no Embree), REPS, MESH_REPS (3),
# MESH_DIR (../shared/data/meshes), BENCH_OUT (build/bench), SCALING_SIZES,
# FAN_SIZES, ACCEL_RAYS (1000000), ACCEL_SEED (1), ACCEL_MESHES (stanford-bunny igea),
# BENCH_SECTIONS (default "render traces accel meshes scaling fans": the parts to run).
set -eu
RAYSTEP=${RAYSTEP:-build/raystep}
NOTRACE=${NOTRACE:-build/notrace/raystep}
EMBREE=${EMBREE:-}
REPS=${REPS:-7}
MESH_REPS=${MESH_REPS:-3}
BENCH_OUT=${BENCH_OUT:-build/bench}
SCALING_SIZES=${SCALING_SIZES:-1000 3000 10000 30000 100000 300000 1000000}
MESH_DIR=${MESH_DIR:-../shared/data/meshes}
BENCH_SECTIONS=${BENCH_SECTIONS:-render traces accel meshes scaling fans}
ACCEL_RAYS=${ACCEL_RAYS:-1000000}
ACCEL_SEED=${ACCEL_SEED:-1}
ACCEL_MESHES=${ACCEL_MESHES:-stanford-bunny igea}
FAN_SIZES=${FAN_SIZES:-1000 10000 100000 1000000}
want() { case " $BENCH_SECTIONS " in *" $1 "*) return 0 ;; esac; return 1; }
[ -d "$MESH_DIR" ] || MESH_DIR=/work/shared/data/meshes
HERE=$(cd "$(dirname "$0")" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$BENCH_OUT"
want render && bash tests/bench/spheres.sh 500 7 > "$TMP/spheres500.json"

seconds() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); awk -v s="$s" -v e="$e" 'BEGIN { printf "%.6f\n", e - s }'; }
median() { sort -g | awk '{ a[NR] = $1 } END { m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.4f", m }'; }

# time_pair LABEL ARGS...: median seconds for $RAYSTEP and $NOTRACE on the same args
time_pair() {
    local label=$1; shift
    : > "$TMP/a"; : > "$TMP/b"
    for _ in $(seq "$REPS"); do
        seconds "$RAYSTEP" "$@" >> "$TMP/a"
        seconds "$NOTRACE" "$@" >> "$TMP/b"
    done
    local a b
    a=$(median < "$TMP/a"); b=$(median < "$TMP/b")
    printf '| %-34s | %8.3f s | %8.3f s | %+6.2f %% |\n' "$label" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { print (a - b) * 100 / b }')"
}

if want render; then
echo "raystep bench: median of $REPS runs; 'no trace' is the same code built with -DRS_NO_TRACE"
echo
echo "| render (brute force, 640x480)      | raystep    | no trace   | recorder off costs |"
echo "|------------------------------------|-----------:|-----------:|---------:|"
time_pair "demo scene, 1 thread"   render lessons/01-first-image/scene.json -o "$TMP/o.png" --size 640x480 --threads 1 --quiet
time_pair "demo scene, 2 threads"  render lessons/01-first-image/scene.json -o "$TMP/o.png" --size 640x480 --threads 2 --quiet
time_pair "500 spheres, 1 thread"  render "$TMP/spheres500.json" -o "$TMP/o.png" --threads 1 --quiet
time_pair "500 spheres, 2 threads" render "$TMP/spheres500.json" -o "$TMP/o.png" --threads 2 --quiet
fi

if want traces; then
# Recording: size and time of each lesson trace (the median of REPS runs of `raystep trace`,
# which includes loading the scene and writing the file).
echo
echo "| lesson trace                                  | steps | bytes   | time     |"
echo "|-----------------------------------------------|------:|--------:|---------:|"
while IFS=$'\t' read -r -a job; do
    f="traces/${job[0]}"
    : > "$TMP/tt"
    for _ in $(seq "$REPS"); do
        seconds "$RAYSTEP" "${job[@]:1}" -o "$TMP/t.json" >> "$TMP/tt"
    done
    cmp -s "$TMP/t.json" "$f" || echo "warning: $f differs from a fresh trace (run make traces)"
    printf '| %-45s | %5d | %7d | %6.1f ms |\n' "$(basename "$f" .json)" "$(grep -c '"kind":' "$f")" \
        "$(wc -c < "$f")" "$(median < "$TMP/tt" | awk '{ print $1 * 1000 }')"
done < <(node lessons/make_traces.js --list)
fi

# ---------------------------------------------------------------- meshes
# field NAME < JSON: one number of a `raystep bench` line ("null" stays "null").
field() { grep -o "\"$1\": [-0-9.e+nul]*" | head -1 | awk '{ print $2 }'; }
# bench_median OUTFILE PROGRAM ARGS...: appends mrays_median of one run to OUTFILE, keeps its JSON in OUTFILE.json
bench_once() {
    local out=$1; shift
    "$@" 2>/dev/null > "$out.json.tmp" || { echo "warning: failed: $*" >&2; return 0; }
    field mrays_median < "$out.json.tmp" >> "$out"
    mv "$out.json.tmp" "$out.json"
}
median_of() { sort -g "$1" | awk '{ a[NR] = $1 } END { m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.4g", m }'; }
bytes_per() { awk -v b="$1" -v n="$2" 'BEGIN { if (b == "null" || b == "" || b == 0) print "–"; else printf "%.1f", b / n }'; }

if want meshes; then
echo
if [ ! -d "$MESH_DIR" ]; then
    echo "meshes: $MESH_DIR not found, section skipped"
else
    echo "raystep bench on the shared meshes: Mrays/s, median of $MESH_REPS alternated runs of --reps 3"
    [ -n "$EMBREE" ] && echo "(embree: Intel Embree 3 rtcIntersect1 on the same camera rays, $EMBREE)"
    echo
    echo "| mesh | triangles | accel | rays | threads | Mrays/s | vs embree | build ms | prim tests/ray | node visits/ray | bytes/tri |"
    echo "|------|----------:|-------|-----:|--------:|--------:|----------:|---------:|---------------:|----------------:|----------:|"
    AGREE=""
    for mesh in stanford-bunny ogre igea; do
        obj="$MESH_DIR/$mesh.obj"
        [ -f "$obj" ] || { echo "| $mesh | missing | | | | | | | | | |"; continue; }
        node "$HERE/mesh_scene.js" "$obj" "$TMP/$mesh.json" 1024x768
        # (accel, size): bvh, grid, octree and bsp on every camera ray; bounds and list
        # (bunny only) at 32x24, they are slow
        runs="bvh:1024x768 grid:1024x768 octree:1024x768 bsp:1024x768 bounds:32x24"
        [ "$mesh" = stanford-bunny ] && runs="$runs list:32x24"
        for threads in 1 2; do
            for run in $runs; do
                accel=${run%%:*}; size=${run#*:}
                : > "$TMP/r"; : > "$TMP/e"
                for _ in $(seq "$MESH_REPS"); do
                    bench_once "$TMP/r" "$RAYSTEP" bench "$TMP/$mesh.json" --accel "$accel" --threads "$threads" --reps 3 --size "$size"
                    if [ "$accel" = bvh ] && [ -n "$EMBREE" ]; then
                        bench_once "$TMP/e" "$EMBREE" "$TMP/$mesh.json" --threads "$threads" --reps 3 --size "$size"
                    fi
                done
                j="$TMP/r.json"
                r=$(median_of "$TMP/r")
                vs="–"
                if [ -s "$TMP/e" ]; then
                    e=$(median_of "$TMP/e")
                    vs=$(awk -v r="$r" -v e="$e" 'BEGIN { printf "%.2f", r / e }')
                fi
                printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$mesh" "$(field primitives < "$j")" \
                    "$accel" "$(field rays < "$j")" "$threads" "$r" "$vs" "$(field build_ms < "$j")" \
                    "$(field primitive_tests_per_ray < "$j")" "$(field node_visits_per_ray < "$j")" \
                    "$(bytes_per "$(field accel_bytes < "$j")" "$(field primitives < "$j")")"
                if [ -s "$TMP/e" ]; then
                    je="$TMP/e.json"
                    printf '| %s | %s | embree | %s | %s | %s | 1.00 | %s | – | – | – |\n' "$mesh" "$(field primitives < "$je")" \
                        "$(field rays < "$je")" "$threads" "$(median_of "$TMP/e")" "$(field build_ms < "$je")"
                fi
            done
        done
        if [ -n "$EMBREE" ]; then
            "$RAYSTEP" bench "$TMP/$mesh.json" --accel bvh --threads 2 --reps 1 --dump-hits "$TMP/r.hits" > /dev/null
            "$EMBREE" "$TMP/$mesh.json" --threads 2 --reps 1 --dump-hits "$TMP/e.hits" > /dev/null
            AGREE="$AGREE$mesh: $(node "$HERE/compare_hits.js" "$TMP/r.hits" "$TMP/e.hits" || true)"$'\n'
        fi
    done
    if [ -n "$AGREE" ]; then
        echo
        echo "hits, raystep bvh (exact, double) against Embree (float), t within 1e-4 relative:"
        printf '%s' "$AGREE"
    fi
fi
fi

# ---------------------------------------------------------------- accel (issue 17)
if want accel; then
echo
if [ ! -d "$MESH_DIR" ]; then
    echo "accel: $MESH_DIR not found, section skipped"
else
    echo "bvh against Embree (issue 17): Mrays/s, median of $MESH_REPS alternated runs of --reps 3; load average $(cut -d' ' -f1-3 /proc/loadavg)"
    if [ -n "$EMBREE" ]; then
        echo "(embree: Intel Embree 3 rtcIntersect1, high-quality build; camera rays are Embree's: rs_camera_ray rounded to float, cast by both)"
    fi
    echo "(incoherent: $ACCEL_RAYS rays from the sphere around the mesh's box to points in it, incoherent_rays.js seed $ACCEL_SEED)"
    echo
    echo "| mesh | rays | threads | raystep Mrays/s | embree Mrays/s | raystep / embree | node visits/ray | prim tests/ray |"
    echo "|------|------|--------:|----------------:|---------------:|-----------------:|----------------:|---------------:|"
    AGREE=""
    for mesh in $ACCEL_MESHES; do
        obj="$MESH_DIR/$mesh.obj"
        [ -f "$obj" ] || { echo "| $mesh | missing | | | | | | |"; continue; }
        node "$HERE/mesh_scene.js" "$obj" "$TMP/$mesh.json" 1024x768
        node "$HERE/incoherent_rays.js" "$obj" "$ACCEL_RAYS" "$ACCEL_SEED" "$TMP/$mesh.incoherent.rays"
        camera=(--size 1024x768)
        if [ -n "$EMBREE" ]; then
            "$EMBREE" "$TMP/$mesh.json" --reps 1 --size 1024x768 --write-rays "$TMP/$mesh.camera.rays" > /dev/null
            camera=(--rays "$TMP/$mesh.camera.rays")
        fi
        for kind in camera incoherent; do
            if [ "$kind" = camera ]; then rays=("${camera[@]}"); else rays=(--rays "$TMP/$mesh.incoherent.rays"); fi
            for threads in 1 2; do
                : > "$TMP/r"; : > "$TMP/e"
                for _ in $(seq "$MESH_REPS"); do
                    bench_once "$TMP/r" "$RAYSTEP" bench "$TMP/$mesh.json" --accel bvh --threads "$threads" --reps 3 "${rays[@]}"
                    if [ -n "$EMBREE" ]; then
                        bench_once "$TMP/e" "$EMBREE" "$TMP/$mesh.json" --threads "$threads" --reps 3 "${rays[@]}"
                    fi
                done
                r=$(median_of "$TMP/r")
                e="–"; vs="–"
                if [ -s "$TMP/e" ]; then
                    e=$(median_of "$TMP/e")
                    vs=$(awk -v r="$r" -v e="$e" 'BEGIN { printf "%.2f", r / e }')
                fi
                printf '| %s | %s %s | %s | %s | %s | %s | %s | %s |\n' "$mesh" "$(field rays < "$TMP/r.json")" "$kind" \
                    "$threads" "$r" "$e" "$vs" "$(field node_visits_per_ray < "$TMP/r.json")" \
                    "$(field primitive_tests_per_ray < "$TMP/r.json")"
            done
            if [ -n "$EMBREE" ]; then
                "$RAYSTEP" bench "$TMP/$mesh.json" --accel bvh --threads 2 --reps 1 "${rays[@]}" --dump-hits "$TMP/r.hits" > /dev/null
                "$EMBREE" "$TMP/$mesh.json" --threads 2 --reps 1 "${rays[@]}" --dump-hits "$TMP/e.hits" > /dev/null
                node "$HERE/agree.js" split "${rays[1]}" "$TMP/r.hits" "$TMP/e.hits" "$TMP/d.rays" "$TMP/d.index" > /dev/null
                if [ -s "$TMP/d.rays" ]; then
                    "$RAYSTEP" bench "$TMP/$mesh.json" --accel list --threads 2 --reps 1 --rays "$TMP/d.rays" \
                        --dump-hits "$TMP/l.hits" > /dev/null
                else
                    : > "$TMP/l.hits"
                fi
                AGREE="$AGREE$mesh $kind: $(node "$HERE/agree.js" judge "$TMP/r.hits" "$TMP/e.hits" "$TMP/d.index" "$TMP/l.hits" || echo "(raystep differs from brute force)")"$'\n'
            fi
        done
        rm -f "$TMP/$mesh.camera.rays" "$TMP/$mesh.incoherent.rays"
    done
    if [ -n "$AGREE" ]; then
        echo
        echo "hits, raystep bvh against Embree on the same rays, brute force (list, double) deciding where they differ:"
        printf '%s' "$AGREE"
    fi
fi
fi

# --------------------------------------------------------------- scaling
# Time per ray against primitives, 1 thread. list and bounds cast fewer rays as the
# scene grows (they are linear); bvh, grid, octree, bsp and embree always 256x192.
if want scaling; then
size_for() {   # size_for BUDGET N: the largest of 256x192 .. 16x12 with rays <= BUDGET / N
    awk -v b="$1" -v n="$2" 'BEGIN { w = 256; while (w > 16 && (w * w * 3 / 4) > b / n) w /= 2; printf "%dx%d", w, w * 3 / 4 }'
}
echo
echo "time per ray against primitives (1 thread): $BENCH_OUT/scaling.md, $BENCH_OUT/scaling.svg"
: > "$BENCH_OUT/scaling.tsv"
for n in $SCALING_SIZES; do
    scene=$(node "$HERE/scaling_scene.js" "$n" "$TMP/scaling")
    for accel in list bounds bvh grid octree bsp embree; do
        case $accel in
            list) size=$(size_for 5e7 "$n") ;;
            bounds) size=$(size_for 1e9 "$n") ;;
            *) size=256x192 ;;
        esac
        if [ "$accel" = embree ]; then
            [ -n "$EMBREE" ] || continue
            line=$("$EMBREE" "$scene" --threads 1 --reps 3 --size "$size" 2>/dev/null || true)
        else
            line=$("$RAYSTEP" bench "$scene" --accel "$accel" --threads 1 --reps 3 --size "$size" 2>/dev/null || true)
        fi
        m=$(printf '%s' "$line" | field mrays_median)
        [ -n "$m" ] || { echo "warning: $accel on $n primitives failed" >&2; continue; }
        p=$(printf '%s' "$line" | field primitives)
        printf '%s\t%s\t%s\n' "$accel" "$p" "$(awk -v m="$m" 'BEGIN { printf "%.1f", 1000 / m }')" >> "$BENCH_OUT/scaling.tsv"
    done
    rm -f "$scene"
done
node "$HERE/chart.js" "$BENCH_OUT/scaling.tsv" "$BENCH_OUT/scaling.svg" "$BENCH_OUT/scaling.md"
echo
cat "$BENCH_OUT/scaling.md"
fi

# ---------------------------------------------------------------- fans
if want fans; then
echo
echo "fans (triangles sharing a vertex, 8x8 pixels, 1 thread): build ms and bytes a triangle"
echo
echo "| fan                | accel  | build ms | bytes/tri | tests/ray |"
echo "|--------------------|--------|---------:|----------:|----------:|"
for kind in flat tilted; do
    for n in $FAN_SIZES; do
        scene=$(node "$HERE/fan_scene.js" "$n" "$TMP/fan" "$kind")
        for accel in bvh grid octree bsp; do
            line=$("$RAYSTEP" bench "$scene" --accel "$accel" --threads 1 --reps 1 --size 8x8 2>/dev/null || true)
            b=$(printf '%s' "$line" | field build_ms)
            [ -n "$b" ] || { echo "warning: $accel on a $kind fan of $n failed" >&2; continue; }
            printf '| %-18s | %-6s | %8.1f | %9.1f | %9.0f |\n' "$kind $n" "$accel" "$b" \
                "$(printf '%s' "$line" | field accel_bytes | awk -v n="$n" '{ print $1 / n }')" \
                "$(printf '%s' "$line" | field primitive_tests_per_ray)"
        done
    done
done
rm -f "$TMP/fan.obj" "$TMP/fan.json"
fi
