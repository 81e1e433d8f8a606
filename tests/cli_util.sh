# cli_util.sh: helpers the command-line test scripts source (tests/cli_*_test.sh).
# Sets RAYSTEP (absolute), TMP (removed on exit), pass/fail counters, ok, bad, expect
# and finish.
RAYSTEP=$(cd "$(dirname "${RAYSTEP:-build/raystep}")" && pwd)/$(basename "${RAYSTEP:-build/raystep}")
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0 fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect STATUS STDERR-SUBSTRING -- command...: stdout in $TMP/out, stderr in $TMP/err.
expect() {
    local want=$1 text=$2; shift 3
    "$@" >"$TMP/out" 2>"$TMP/err"; local got=$?
    if [ "$got" != "$want" ]; then bad "$* -> status $got, want $want ($(head -c 300 "$TMP/err"))"; return; fi
    if [ -n "$text" ] && ! grep -qF -- "$text" "$TMP/err"; then bad "$* -> stderr lacks '$text': $(head -c 300 "$TMP/err")"; return; fi
    ok
}

# png_size FILE: "WxH" from the PNG's IHDR chunk (bytes 16-23, big-endian).
png_size() {
    local w h
    w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print ($1 * 16777216) + ($2 * 65536) + ($3 * 256) + $4}')
    h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print ($1 * 16777216) + ($2 * 65536) + ($3 * 256) + $4}')
    echo "${w}x${h}"
}

# finish NAME: the summary line; the script's status.
finish() {
    echo "$1: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
