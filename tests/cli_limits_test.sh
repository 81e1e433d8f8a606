#!/usr/bin/env bash
# cli_limits_test.sh: hostile sizes from the command line. Reads are bounded (a mesh
# or a rays file that never ends is refused at its cap, named in the message); the
# scene's numbers stay within the working range; a triangle tiny in view is hit by
# no camera ray, with every accelerator and both triangle methods.
set -u
source "$(dirname "$0")/cli_util.sh"
CAM='"camera": {"eye": [0, 0, 5], "towards": [0, 0, -1], "up": [0, 1, 0]}'

# A mesh file that never ends stops at the 256 MiB cap; so does a rays file at 384 MiB.
printf '{%s, "objects": [{"type": "mesh", "file": "/dev/zero"}]}' "$CAM" >"$TMP/zero.json"
expect 2 "file is larger than 256 MiB" -- "$RAYSTEP" render "$TMP/zero.json" -o "$TMP/z.png" --size 8x6
[ ! -e "$TMP/z.png" ] && ok || bad "an image was written after a refused mesh"
printf '{%s, "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]}' "$CAM" >"$TMP/ball.json"
expect 2 "/dev/zero: file is larger than 384 MiB" -- "$RAYSTEP" bench "$TMP/ball.json" --rays /dev/zero --reps 1

# Numbers beyond the working range are refused with their JSON path.
printf '{%s, "objects": [{"type": "box", "min": [-1e308, -1e308, -1e308], "max": [1e308, 1e308, 1e308]}]}' "$CAM" >"$TMP/box.json"
expect 2 "objects[0].min[0]: -1e+308 is beyond raystep's working range" -- "$RAYSTEP" render "$TMP/box.json" -o "$TMP/b.png" --size 8x6 --accel grid
printf 'v 1e308 0 0\nv 0 1e308 0\nv 0 0 -1e308\nf 1 2 3\n' >"$TMP/far.obj"
printf '{%s, "objects": [{"type": "mesh", "file": "far.obj"}]}' "$CAM" >"$TMP/far.json"
expect 2 "far.obj:1: coordinate 1e+308 is beyond raystep's working range" -- "$RAYSTEP" render "$TMP/far.json" -o "$TMP/f.png" --size 8x6

# The issue's triangle with legs 1e-15 seen from 5 away: no pixel of 32x32 hits it,
# whatever the accelerator or method: every image is the background's.
printf '{%s, "objects": [{"type": "triangle", "vertices": [[0, 0, 0], [1e-15, 0, 0], [0, 1e-15, 0]]}]}' "$CAM" >"$TMP/tiny.json"
printf '{%s, "objects": []}' "$CAM" >"$TMP/empty.json"
"$RAYSTEP" render "$TMP/empty.json" -o "$TMP/empty.png" --size 32x32 && ok || bad "the empty scene did not render"
for accel in list bounds bvh grid octree bsp; do
    for method in edges barycentric; do
        "$RAYSTEP" render "$TMP/tiny.json" -o "$TMP/tiny.png" --size 32x32 --accel "$accel" --triangle "$method" &&
            cmp -s "$TMP/tiny.png" "$TMP/empty.png" && ok || bad "tiny triangle, $accel, $method: some pixel hits it"
    done
done

finish "cli limits"
