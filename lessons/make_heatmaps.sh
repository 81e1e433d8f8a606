#!/usr/bin/env bash
# make_heatmaps.sh LESSON MAX [NAME=ARGS ...]: renders the lesson's scene once per
# NAME=ARGS (raystep render options, e.g. "grid-4=--accel grid --grid-res 4,4,4"; by
# default list, bounds and bvh) and writes heatmap-NAME.png (cost per pixel on one
# logarithmic scale up to MAX, so that they compare) and stats-NAME.json (the counts,
# without timings) into lessons/LESSON/. Run by `make heatmaps`.
set -eu
LESSON=${1:?usage: make_heatmaps.sh LESSON MAX [NAME=ARGS ...]}
MAX=${2:?usage: make_heatmaps.sh LESSON MAX [NAME=ARGS ...]}
shift 2
[ $# -gt 0 ] || set -- "list=--accel list" "bounds=--accel bounds" "bvh=--accel bvh"
RAYSTEP=${RAYSTEP:-build/raystep}
DIR=lessons/$LESSON
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for run in "$@"; do
    name=${run%%=*}
    read -r -a opts <<< "${run#*=}"
    "$RAYSTEP" render "$DIR/scene.json" -o "$TMP/image.png" "${opts[@]}" --quiet \
        --heatmap "$DIR/heatmap-$name.png" --heatmap-max "$MAX" --stats "$TMP/stats.json"
    # Keep the counts, not the timings: the committed file must not change from run to run.
    node -e 'const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
             for (const k of Object.keys(s)) if (k.endsWith("_ms")) delete s[k];
             process.stdout.write(JSON.stringify(s, null, 2) + "\n");' "$TMP/stats.json" > "$DIR/stats-$name.json"
    echo "wrote $DIR/heatmap-$name.png"
done
