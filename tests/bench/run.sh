#!/usr/bin/env bash
# run.sh: the benchmarks behind `make bench`. Each figure is the median of REPS
# runs, the two binaries measured alternately so machine noise hits both alike.
#   - render time of the demo scene at 640x480 and of 500 spheres, 1 and 2 threads;
#   - the cost of the trace recorder when off: build/raystep against a build with
#     every recording block compiled out (RS_NO_TRACE).
set -eu
RAYSTEP=${RAYSTEP:-build/raystep}
NOTRACE=${NOTRACE:-build/notrace/raystep}
REPS=${REPS:-7}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
bash tests/bench/spheres.sh 500 7 > "$TMP/spheres500.json"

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

echo "raystep bench: median of $REPS runs; 'no trace' is the same code built with -DRS_NO_TRACE"
echo
echo "| render (brute force, 640x480)      | raystep    | no trace   | recorder off costs |"
echo "|------------------------------------|-----------:|-----------:|---------:|"
time_pair "demo scene, 1 thread"   render lessons/01-first-image/scene.json -o "$TMP/o.png" --size 640x480 --threads 1 --quiet
time_pair "demo scene, 2 threads"  render lessons/01-first-image/scene.json -o "$TMP/o.png" --size 640x480 --threads 2 --quiet
time_pair "500 spheres, 1 thread"  render "$TMP/spheres500.json" -o "$TMP/o.png" --threads 1 --quiet
time_pair "500 spheres, 2 threads" render "$TMP/spheres500.json" -o "$TMP/o.png" --threads 2 --quiet

# Recording: size and time of each lesson trace (the median of REPS runs of `raystep trace`,
# which includes loading the scene and writing the file).
echo
echo "| lesson trace                                  | steps | bytes   | time     |"
echo "|-----------------------------------------------|------:|--------:|---------:|"
for f in traces/*.json; do
    scene=$(awk -F'"' '/"scene":/ { print $4; exit }' "$f")
    pixel=$(awk '/"pixel":/ { gsub(/[^0-9,]/, ""); sub(/,$/, ""); print; exit }' "$f")
    args=""
    grep -q '"sphere":	"geometric"' "$f" && args="$args --sphere geometric"
    grep -q '"triangle":	"barycentric"' "$f" && args="$args --triangle barycentric"
    size=$(awk '/"image":/ { gsub(/[^0-9,]/, ""); sub(/,$/, ""); sub(/,/, "x"); print; exit }' "$f")
    : > "$TMP/tt"
    for _ in $(seq "$REPS"); do
        # shellcheck disable=SC2086
        seconds "$RAYSTEP" trace "$scene" --pixel "$pixel" --size "$size" $args -o "$TMP/t.json" >> "$TMP/tt"
    done
    cmp -s "$TMP/t.json" "$f" || echo "warning: $f differs from a fresh trace (run make traces)"
    printf '| %-45s | %5d | %7d | %6.1f ms |\n' "$(basename "$f" .json)" "$(grep -c '"kind":' "$f")" \
        "$(wc -c < "$f")" "$(median < "$TMP/tt" | awk '{ print $1 * 1000 }')"
done
