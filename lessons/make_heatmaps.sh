#!/usr/bin/env bash
# make_heatmaps.sh LESSON MAX: renders the lesson's scene with list, bounds and bvh and
# writes heatmap-ACCEL.png (cost per pixel on one logarithmic scale up to MAX, so the
# three compare) and stats-ACCEL.json into lessons/LESSON/. Run by `make heatmaps`.
set -eu
LESSON=${1:?usage: make_heatmaps.sh LESSON MAX}
MAX=${2:?usage: make_heatmaps.sh LESSON MAX}
RAYSTEP=${RAYSTEP:-build/raystep}
DIR=lessons/$LESSON
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for accel in list bounds bvh; do
    "$RAYSTEP" render "$DIR/scene.json" -o "$TMP/image.png" --accel "$accel" --quiet \
        --heatmap "$DIR/heatmap-$accel.png" --heatmap-max "$MAX" --stats "$TMP/stats.json"
    # Keep the counts, not the timings: the committed file must not change from run to run.
    node -e 'const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
             for (const k of Object.keys(s)) if (k.endsWith("_ms")) delete s[k];
             process.stdout.write(JSON.stringify(s, null, 2) + "\n");' "$TMP/stats.json" > "$DIR/stats-$accel.json"
done
echo "wrote $DIR/heatmap-{list,bounds,bvh}.png"
