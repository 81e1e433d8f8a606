#!/usr/bin/env bash
# cli_output_test.sh: where -o writes. A regular file (or a new path) is replaced
# atomically; a symbolic link's target is replaced and the link kept; a character
# device, a FIFO or /dev/stdout is written straight into and never replaced; a
# folder is refused. Run as root, it runs itself again as an unprivileged user
# (root may replace what a user cannot, which is where the old rename went wrong).
set -u
source "$(dirname "$0")/cli_util.sh"
SCENE=$(pwd)/lessons/01-first-image/scene.json
chmod 755 "$TMP"
who=$(id -un)
bad() { fail=$((fail + 1)); echo "FAIL ($who): $*"; }
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

# A device that is always full: a copy of /dev/full when we may make one (root), so
# that a regression replaces only the copy; /dev/full itself otherwise.
FULL=/dev/full
if [ "$(id -u)" -eq 0 ] && mknod -m 666 "$TMP/full" c 1 7 2>/dev/null; then FULL=$TMP/full; fi

"$RAYSTEP" render "$SCENE" -o "$FULL" --size 8x6 2>"$TMP/err"; st=$?
[ "$st" -eq 1 ] && ok || bad "render -o a full device exits $st, want 1"
grep -qF "$FULL: cannot write: No space left on device" "$TMP/err" && ok || bad "full device message: $(cat "$TMP/err")"
[ -c "$FULL" ] && ok || bad "render -o $FULL replaced the device"
"$RAYSTEP" trace "$SCENE" --pixel 1,1 -o "$FULL" 2>"$TMP/err"; st=$?
[ "$st" -eq 1 ] && [ -c "$FULL" ] && ok || bad "trace -o a full device: status $st, or the device replaced"
"$RAYSTEP" trace "$SCENE" --pixel 1,1 >"$FULL" 2>"$TMP/err"; st=$?
[ "$st" -eq 1 ] && ok || bad "trace to a full standard output exits $st, want 1"
grep -qF "standard output: cannot write: No space left on device" "$TMP/err" && ok || bad "stdout message: $(cat "$TMP/err")"

# A FIFO: a reader gets the whole PNG, and the FIFO stays a FIFO.
mkfifo "$TMP/fifo"
cat "$TMP/fifo" >"$TMP/from-fifo.png" &
reader=$!
"$RAYSTEP" render "$SCENE" -o "$TMP/fifo" --size 8x6 && ok || bad "render -o FIFO failed"
wait "$reader"
is_png "$TMP/from-fifo.png" && ok || bad "the FIFO's reader got no PNG"
[ -p "$TMP/fifo" ] && ok || bad "the FIFO was replaced by a file"

# /dev/stdout and -: straight into the redirection.
"$RAYSTEP" render "$SCENE" -o /dev/stdout --size 8x6 >"$TMP/stdout.png" && is_png "$TMP/stdout.png" && ok ||
    bad "render -o /dev/stdout > file gives no PNG"
"$RAYSTEP" trace "$SCENE" --pixel 1,1 -o /dev/stdout >"$TMP/stdout.json" && grep -q '"format":[[:space:]]*"raystep-trace"' "$TMP/stdout.json" &&
    ok || bad "trace -o /dev/stdout > file gives no trace"

# A symbolic link: its target is replaced (a relative link, then a dangling one), the link stays.
echo old >"$TMP/target.png"
ln -s target.png "$TMP/link.png"
"$RAYSTEP" render "$SCENE" -o "$TMP/link.png" --size 8x6 && ok || bad "render -o link failed"
[ -L "$TMP/link.png" ] && ok || bad "the link was replaced by a file"
is_png "$TMP/target.png" && ok || bad "the link's target was not written"
ln -s "$TMP/sub/new.png" "$TMP/dangling.png"
mkdir "$TMP/sub"
"$RAYSTEP" render "$SCENE" -o "$TMP/dangling.png" --size 8x6 && is_png "$TMP/sub/new.png" && [ -L "$TMP/dangling.png" ] && ok ||
    bad "a dangling link's target was not created"

# A regular file is replaced whole; a folder is refused and left as it was.
echo old >"$TMP/plain.png"
"$RAYSTEP" render "$SCENE" -o "$TMP/plain.png" --size 8x6 && is_png "$TMP/plain.png" && ok || bad "a regular file was not replaced"
mkdir "$TMP/folder"
"$RAYSTEP" render "$SCENE" -o "$TMP/folder" --size 8x6 2>"$TMP/err"; st=$?
[ "$st" -eq 1 ] && [ -d "$TMP/folder" ] && grep -qF "it is a folder" "$TMP/err" && ok || bad "a folder: status $st, $(cat "$TMP/err")"
[ -z "$(find "$TMP" -name '*.tmp-*')" ] && ok || bad "temporary files left behind: $(find "$TMP" -name '*.tmp-*')"

status=0
finish "cli output paths ($who)" || status=1
# As root, once more as an unprivileged user. The user may not read the clone (a
# private folder such as mktemp -d's), so it runs a copy of what it needs: this
# script, cli_util.sh, the scene and the command, in a folder anyone may read.
if [ "$(id -u)" -eq 0 ] && [ "${RS_OUTPUT_TEST_INNER:-}" = "" ]; then
    if command -v setpriv >/dev/null; then
        copy=$(mktemp -d)
        mkdir -p "$copy/tests" "$copy/lessons/01-first-image" "$copy/build"
        cp tests/cli_output_test.sh tests/cli_util.sh "$copy/tests/"
        cp "$SCENE" "$copy/lessons/01-first-image/"
        cp "$RAYSTEP" "$copy/build/raystep"
        chmod -R a+rX "$copy"
        (cd "$copy" && RS_OUTPUT_TEST_INNER=1 RAYSTEP=$copy/build/raystep setpriv --reuid=65534 --regid=65534 --clear-groups \
            bash "$copy/tests/cli_output_test.sh") || status=1
        rm -rf "$copy"
    else
        echo "cli output paths: setpriv missing, cannot run as a user"; status=1
    fi
fi
exit $status
