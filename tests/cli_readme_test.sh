#!/usr/bin/env bash
# cli_readme_test.sh: the README's "Command line" section and `raystep COMMAND --help`
# agree: the table's options of each command are exactly that command's --help options
# (long and short, paired alike), and the section names no option raystep lacks.
set -u
source "$(dirname "$0")/cli_util.sh"
README=${README:-$PWD/README.md}
sed -n '/^## Command line$/,/^## /p' "$README" > "$TMP/section"
[ -s "$TMP/section" ] && ok || bad "README.md has no '## Command line' section"

# The table: | `-o`, `--output FILE` | render | trace | bench | locate | serve |; a cell with ✓
# means the command takes the option. Prints "COMMAND OPTION" per ✓ ("-o --output").
awk -F'|' '
    /^\| option \|/ { for (k = 3; k < NF; k++) { name[k] = $k; gsub(/ /, "", name[k]) } next }
    /^\| `-/ {
        opt = $2
        long = ""; short = ""
        if (match(opt, /`--[a-z][a-z-]*/)) long = substr(opt, RSTART + 1, RLENGTH - 1)
        if (match(opt, /^ `-[a-z]`/)) short = substr(opt, RSTART + 2, 2)
        for (k = 3; k < NF; k++) if (index($k, "✓") > 0) print name[k], (short != "" ? short " " : "") long
    }' <(sed 's/\\|/\//g' "$TMP/section") | sort > "$TMP/readme-table"
[ "$(wc -l < "$TMP/readme-table")" -gt 40 ] && ok || bad "the README's option table has $(wc -l < "$TMP/readme-table") entries"

: > "$TMP/help-table"
for cmd in render trace bench locate serve diff; do
    "$RAYSTEP" "$cmd" --help | sed -nE "s/^  (-[a-z]), (--[a-z-]+).*/$cmd \\1 \\2/p; s/^      (--[a-z-]+).*/$cmd \\1/p" >> "$TMP/help-table"
done
sort "$TMP/help-table" -o "$TMP/help-table"
d=$(diff "$TMP/help-table" "$TMP/readme-table")
[ -z "$d" ] && ok || bad "README table vs --help ('<' only in --help, '>' only in the README): $(echo "$d" | grep '^[<>]' | tr '\n' ';')"

# Every option the section names (in prose and examples too) is one raystep has, or an
# abbreviation of exactly one (which getopt_long takes); the quoted error message's
# misspelling is the example of one that is not.
sed "s/unknown option '[^']*'//g" "$TMP/section" | grep -oE -- '(^|[^a-z0-9-])--[a-z][a-z-]*' | grep -oE -- '--[a-z-]+' | sort -u > "$TMP/readme-opts"
{ awk '{print $NF}' "$TMP/help-table"; echo --version; } | sort -u > "$TMP/known"
unknown=""
for o in $(cat "$TMP/readme-opts"); do
    grep -qxF -- "$o" "$TMP/known" && continue
    [ "$(grep -c -- "^$o" "$TMP/known")" -eq 1 ] && continue
    unknown="$unknown $o"
done
[ -z "$unknown" ] && ok || bad "the README names options raystep does not have: $unknown"
# And the usage lines name the commands --help lists.
for cmd in render trace bench locate; do
    grep -qE "^    raystep $cmd +SCENE.json" "$TMP/section" && ok || bad "the README has no usage line for $cmd"
done
# serve's scene is optional (without it, the installed lessons), as its --help says.
grep -qF "$("$RAYSTEP" serve --help | sed -n 's/^usage: raystep serve /raystep serve  /p')" "$TMP/section" && ok \
    || bad "the README's usage line for serve is not its --help's: $("$RAYSTEP" serve --help | head -1)"

# diff compares two traces, as its --help says.
grep -qF "$("$RAYSTEP" diff --help | sed -n 's/^usage: raystep diff /raystep diff   /p')" "$TMP/section" && ok \
    || bad "the README's usage line for diff is not its --help's: $("$RAYSTEP" diff --help | head -1)"

# The "Layout" section names every source file of src/ and viewer/ (the tree it describes).
sed -n '/^## Layout$/,/^## /p' "$README" > "$TMP/layout"
missing=""
for f in $(cd "$(dirname "$README")" && ls src/*.c src/*.h src/shapes/* src/accel/* viewer/*.js viewer/*.html viewer/diagrams/*.js 2>/dev/null); do
    b=$(basename "$f")
    case $b in studio.html|studio.js|index.html|assets.h) continue ;; esac   # named as studio.*, the page
    # A module's header goes with its .c (camera.h with camera.c).
    named() { grep -qE "(^|[^A-Za-z0-9_.-])${1//./\\.}([^A-Za-z0-9_-]|\$)" "$TMP/layout"; }
    named "$b" || { [ "${b%.h}" != "$b" ] && named "${b%.h}.c"; } || missing="$missing $f"
done
[ -z "$missing" ] && ok || bad "the README's Layout section does not name:$missing"

finish cli-readme
