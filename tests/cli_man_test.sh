#!/usr/bin/env bash
# cli_man_test.sh: the manual page (src/raystep.1): groff and man render it without a
# warning, it has the sections a manual needs, and it covers every command and every
# option of every command's --help (and names no option raystep does not have).
set -u
source "$(dirname "$0")/cli_util.sh"
PAGE=${PAGE:-$PWD/src/raystep.1}

# groff with every warning on: no message at all, and some text out.
groff -ww -man -Tutf8 "$PAGE" > "$TMP/page.txt" 2> "$TMP/groff.err"; st=$?
[ "$st" -eq 0 ] && [ ! -s "$TMP/groff.err" ] && ok || bad "groff -ww -man: status $st: $(head -c 400 "$TMP/groff.err")"
[ "$(wc -l < "$TMP/page.txt")" -gt 100 ] && ok || bad "the page renders to $(wc -l < "$TMP/page.txt") lines"
# man -l, as a user reads it, with groff's warnings asked for.
MANWIDTH=80 man --warnings=w -l "$PAGE" > "$TMP/man.txt" 2> "$TMP/man.err"; st=$?
[ "$st" -eq 0 ] && [ ! -s "$TMP/man.err" ] && ok || bad "man -l: status $st: $(head -c 400 "$TMP/man.err")"
long=$(LC_ALL=C.UTF-8 bash -c 'while IFS= read -r l; do [ ${#l} -gt 80 ] && echo "$l"; done; true' < "$TMP/man.txt")
[ -z "$long" ] && ok || bad "man -l at 80 columns has longer lines: $long"
if command -v mandoc > /dev/null; then
    mandoc -T lint -W warning "$PAGE" > "$TMP/lint" 2>&1 && ok || bad "mandoc -T lint: $(head -c 400 "$TMP/lint")"
fi

# The page's version is the command's.
grep -q "^\.TH RAYSTEP 1 [0-9-]* \"$("$RAYSTEP" --version)\"" "$PAGE" && ok || bad "the page's .TH does not say $("$RAYSTEP" --version)"

for section in NAME SYNOPSIS DESCRIPTION COMMANDS OPTIONS "STANDARD STREAMS" "SCENE FORMAT" "EXIT STATUS" FILES EXAMPLES; do
    grep -q "^$section\$" "$TMP/man.txt" && ok || bad "the page has no $section section"
done
for cmd in render trace bench locate serve diff help; do
    grep -qE "^       $cmd( |\$)" "$TMP/man.txt" && ok || bad "COMMANDS does not describe $cmd"
done
# Exit statuses 0, 1 and 2 each have their entry.
for st in 0 1 2; do
    sed -n '/^EXIT STATUS$/,/^FILES$/p' "$TMP/man.txt" | grep -qE "^       $st( |\$)" && ok || bad "EXIT STATUS lacks $st"
done

# Options: those of the source (\- is a dash there) against every command's --help.
sed 's/\\-/-/g' "$PAGE" | grep -oE -- '(^|[^a-z-])--[a-z][a-z-]*' | grep -oE -- '--[a-z-]+' | sort -u > "$TMP/man-opts"
: > "$TMP/help-opts"
for cmd in render trace bench locate serve diff; do
    "$RAYSTEP" "$cmd" --help | sed -nE 's/^  -[a-z], (--[a-z-]+).*/\1/p; s/^      (--[a-z-]+).*/\1/p' >> "$TMP/help-opts"
    # Each short option, with its long one, as the help pairs them.
    "$RAYSTEP" "$cmd" --help | sed -nE 's/^  (-[a-z]), (--[a-z-]+).*/\1 \2/p' | while read -r short long; do
        sed 's/\\-/-/g' "$PAGE" | grep -qE -- "^\.BR $short \", \" $long( |\$)" && echo ok || echo "bad $short, $long"
    done > "$TMP/pairs"
    grep -q '^bad' "$TMP/pairs" && bad "$cmd: the page does not pair $(grep '^bad' "$TMP/pairs" | cut -c5- | tr '\n' ' ')" || ok
done
sort -u "$TMP/help-opts" -o "$TMP/help-opts"
# --version is the one option outside the commands.
echo --version >> "$TMP/help-opts"; sort -u "$TMP/help-opts" -o "$TMP/help-opts"
missing=$(comm -23 "$TMP/help-opts" "$TMP/man-opts" | tr '\n' ' ')
[ -z "$missing" ] && ok || bad "the page does not document: $missing"
extra=$(comm -13 "$TMP/help-opts" "$TMP/man-opts" | tr '\n' ' ')
[ -z "$extra" ] && ok || bad "the page names options raystep does not have: $extra"

finish cli-man
