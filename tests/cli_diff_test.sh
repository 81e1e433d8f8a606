#!/usr/bin/env bash
# cli_diff_test.sh: `raystep diff` (issue 15) from the command line: the exit status is the
# verdict (0 the same hit, 1 different hits, 2 bad usage or a file that is not a trace),
# --json is a document, FILE#RUN picks a run of an --accel all trace, and errors name the
# file. The alignment itself is tested in tests/test_trace_diff.c and, against the viewer's,
# in tests/viewer/compare_align.test.js.
set -u
source "$(dirname "$0")/cli_util.sh"
L15=lessons/15-bvh
( cd "$L15" && "$RAYSTEP" trace scene.json -p 70,80 --accel list -o "$TMP/list.json" &&
  "$RAYSTEP" trace scene.json -p 70,80 --accel bvh -o "$TMP/bvh.json" &&
  "$RAYSTEP" trace scene.json -p 71,80 --accel bvh -o "$TMP/next.json" &&
  "$RAYSTEP" trace scene.json -p 5,5 --accel bvh -o "$TMP/sky.json" ) && ok || bad "could not write the traces"

# The same pixel, brute force against the BVH: the same hit, status 0; the text says so and
# folds list's long runs of tests the BVH skipped.
expect 0 "" -- "$RAYSTEP" diff "$TMP/list.json" "$TMP/bvh.json"
grep -q "^same hit" "$TMP/out" && ok || bad "no verdict line: $(tail -2 "$TMP/out")"
grep -qE "steps only in A: triangle.edges [0-9]+" "$TMP/out" && ok || bad "list's skipped tests are not folded"
[ "$(wc -l < "$TMP/out")" -lt 200 ] && ok || bad "the folded text has $(wc -l < "$TMP/out") lines"
expect 0 "" -- "$RAYSTEP" diff --all "$TMP/list.json" "$TMP/bvh.json"
[ "$(wc -l < "$TMP/out")" -gt 10000 ] && ok || bad "--all printed only $(wc -l < "$TMP/out") lines"
# A pixel that hits something against one that hits nothing: status 1.
expect 1 "" -- "$RAYSTEP" diff "$TMP/bvh.json" "$TMP/sky.json"
grep -q "^different hits" "$TMP/out" && ok || bad "no 'different hits' verdict"
# --json: a document whose counts add up to its rows.
expect 0 "" -- "$RAYSTEP" diff "$TMP/list.json" "$TMP/bvh.json" --json
node -e '
  const d = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  const c = d.counts;
  if (d.format !== "raystep-diff" || !d.same_hit || c.rows !== d.rows.length ||
      c.aligned + c.only_a + c.only_b !== c.rows) process.exit(1);
' "$TMP/out" && ok || bad "--json is not a consistent document"
# One run of lesson 19's --accel all trace against another.
expect 0 "" -- "$RAYSTEP" diff traces/19-acceleration-compared.all-six.json#list traces/19-acceleration-compared.all-six.json#octree
expect 2 "its runs: list" -- "$RAYSTEP" diff traces/19-acceleration-compared.all-six.json#kd "$TMP/bvh.json"
expect 2 "name one of its runs" -- "$RAYSTEP" diff traces/19-acceleration-compared.all-six.json "$TMP/bvh.json"
# Bad usage and bad files: status 2, the file named.
expect 2 "diff needs two traces" -- "$RAYSTEP" diff "$TMP/list.json"
expect 2 "unexpected argument" -- "$RAYSTEP" diff "$TMP/list.json" "$TMP/bvh.json" "$TMP/next.json"
expect 2 "$TMP/missing.json" -- "$RAYSTEP" diff "$TMP/missing.json" "$TMP/bvh.json"
printf '{\n  "steps": [\n    1,,\n' > "$TMP/broken.json"
expect 2 "broken.json:3:" -- "$RAYSTEP" diff "$TMP/bvh.json" "$TMP/broken.json"
expect 2 "not a raystep trace" -- "$RAYSTEP" diff package.json "$TMP/bvh.json"
expect 2 "unknown option" -- "$RAYSTEP" diff --pixel 1,1 "$TMP/list.json" "$TMP/bvh.json"
expect 0 "" -- "$RAYSTEP" diff --help
grep -q "^usage: raystep diff A.json B.json" "$TMP/out" && ok || bad "diff --help has no usage line"
finish cli-diff
