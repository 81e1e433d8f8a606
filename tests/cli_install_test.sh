#!/usr/bin/env bash
# cli_install_test.sh: `make install` into a DESTDIR: the command, its manual page (found
# by man under share/man), the bash completion, and the lessons, traces and viewer under
# share/raystep, byte for byte, and the messages' catalogue (Portuguese); the installed
# command renders the installed lessons (meshes found through their relative paths)
# and the installed viewer's index.html loads scripts that are all there and a lesson
# list naming every installed lesson; `raystep serve` alone serves those lessons.
set -u
source "$(dirname "$0")/cli_util.sh"
BUILD=${BUILD:-build}
ROOT=$TMP/root
make --no-print-directory BUILD="$BUILD" DESTDIR="$ROOT" PREFIX=/usr install > "$TMP/install.log" 2>&1 && ok \
    || { bad "make install: $(tail -5 "$TMP/install.log")"; finish cli-install; exit; }
SHARE=$ROOT/usr/share/raystep

[ -x "$ROOT/usr/bin/raystep" ] && ok || bad "no usr/bin/raystep"
cmp -s "$ROOT/usr/share/man/man1/raystep.1" src/raystep.1 && ok || bad "usr/share/man/man1/raystep.1 is not src/raystep.1"
cmp -s "$ROOT/usr/share/bash-completion/completions/raystep" src/raystep.bash-completion && ok || bad "the completion is not installed"
# Every lesson file, trace and viewer file, the same bytes (the tree's own lists).
n=0
for f in lessons/*/* traces/*.json traces/index.js viewer/*.html viewer/*.css viewer/*.js viewer/diagrams/*.js; do
    n=$((n + 1))
    cmp -s "$f" "$SHARE/$f" || { bad "share/raystep/$f missing or different"; n=-1000000; }
done
[ "$n" -gt 100 ] && ok || bad "compared $n installed files"
[ ! -e "$SHARE/lessons/make_traces.js" ] && ok || bad "the build scripts of lessons/ are installed"

# man finds the page where it was installed; the installed command prints its version.
MANPATH=$ROOT/usr/share/man MANWIDTH=80 man raystep > "$TMP/man.txt" 2> "$TMP/man.err"
grep -q "raystep - a teaching ray caster" "$TMP/man.txt" && [ ! -s "$TMP/man.err" ] && ok || bad "man raystep from the install: $(head -c 200 "$TMP/man.err")"
"$ROOT/usr/bin/raystep" --version | grep -q "^raystep " && ok || bad "the installed raystep does not run"
# The messages' catalogue (make builds it from src/po/pt_BR.po), found by the installed
# command beside its bin/ (../share/locale), whatever the PREFIX it was built for.
cmp -s "$ROOT/usr/share/locale/pt_BR/LC_MESSAGES/raystep.mo" "$BUILD/locale/pt_BR/LC_MESSAGES/raystep.mo" && ok \
    || bad "usr/share/locale/pt_BR/LC_MESSAGES/raystep.mo is not installed"
LANG=pt_BR.UTF-8 "$ROOT/usr/bin/raystep" render --help 2>&1 | grep -q "^uso: raystep render" && ok \
    || bad "the installed raystep does not speak Portuguese under LANG=pt_BR.UTF-8"
bash -c "source '$ROOT/usr/share/bash-completion/completions/raystep' && complete -p raystep" > /dev/null 2>&1 && ok || bad "the installed completion does not load"

# The installed lessons render with the installed command, from another folder; 15's
# meshes are ../13-triangle-mesh/torus.obj, relative to the installed scene.
for lesson in 01-first-image 15-bvh 19-acceleration-compared; do
    (cd "$TMP" && "$ROOT/usr/bin/raystep" render "$SHARE/lessons/$lesson/scene.json" -o "$TMP/$lesson.png" -s 32x24 --accel bvh) 2>"$TMP/err" && ok \
        || bad "the installed $lesson does not render: $(cat "$TMP/err")"
done

# The installed viewer: every script index.html loads is installed, and the lesson list
# (RS_TRACES of ../traces/index.js, as the page reads it) names every installed lesson
# with a whole trace, and every picture it shows is installed.
if command -v node > /dev/null; then
    node - "$SHARE" > "$TMP/viewer.txt" 2>&1 <<'JS'
const fs = require('fs'), path = require('path'), vm = require('vm');
const share = process.argv[2], viewer = path.join(share, 'viewer');
const html = fs.readFileSync(path.join(viewer, 'index.html'), 'utf8');
const problems = [];
const scripts = [...html.matchAll(/<script src="([^"]+)"/g)].map((m) => m[1]);
if (!scripts.includes('../traces/index.js')) problems.push('index.html does not load ../traces/index.js');
for (const s of scripts) if (!fs.existsSync(path.join(viewer, s))) problems.push('index.html loads ' + s + ', not installed');
const window = {};
vm.runInNewContext(fs.readFileSync(path.join(viewer, '../traces/index.js'), 'utf8'), {window});
const listed = new Set((window.RS_TRACES || []).filter((e) => e.trace && Array.isArray(e.trace.steps) && e.trace.steps.length > 0).map((e) => e.lesson));
const installed = fs.readdirSync(path.join(share, 'lessons')).filter((d) => fs.existsSync(path.join(share, 'lessons', d, 'lesson.json')));
for (const l of installed) if (!listed.has(l)) problems.push('lesson ' + l + ' is not in the viewer\'s list');
for (const l of listed) if (!installed.includes(l)) problems.push('the viewer lists ' + l + ', not installed');
const text = fs.readFileSync(path.join(share, 'traces', 'index.js'), 'utf8');
for (const m of text.matchAll(/"(\.\.\/lessons\/[^"]+)"/g))
  if (!fs.existsSync(path.join(viewer, m[1]))) problems.push('the viewer shows ' + m[1] + ', not installed');
console.log(problems.length ? problems.join('\n') : 'lessons listed: ' + installed.length);
JS
    grep -q "^lessons listed: 19$" "$TMP/viewer.txt" && ok || bad "installed viewer: $(cat "$TMP/viewer.txt")"
else
    bad "node is needed to read the installed viewer's lesson list"
fi

# `raystep serve` alone serves the installed lessons (found beside its bin/, here under
# the DESTDIR): /api/lessons names every installed lesson, and a lesson's trace (15's
# mesh lies in a sibling lesson's folder) is the installed `raystep trace` of the
# installed scene, byte for byte. Run from another folder, on a port the system picks.
(cd "$TMP" && exec "$ROOT/usr/bin/raystep" serve --port 0 > "$TMP/serve.out" 2> "$TMP/serve.err") &
serve_pid=$!
url=""
for _ in $(seq 1 100); do
    url=$(grep -oE 'http://127\.0\.0\.1:[0-9]+/' "$TMP/serve.out" 2>/dev/null | head -1)
    [ -n "$url" ] && break
    kill -0 "$serve_pid" 2>/dev/null || break
    sleep 0.1
done
if [ -n "$url" ]; then
    ok
    grep -qE "\(19 scenes; Ctrl-C stops\)" "$TMP/serve.out" && ok || bad "serve alone: $(cat "$TMP/serve.out")"
    curl -sf "${url}api/lessons" > "$TMP/lessons.json" && ok || bad "GET /api/lessons from the installed serve"
    served=$(grep -oE '"name": "[^"]+"' "$TMP/lessons.json" | cut -d'"' -f4 | sort | tr '\n' ' ')
    installed=$(cd "$SHARE/lessons" && for d in */; do [ -f "$d/scene.json" ] && printf '%s ' "${d%/}"; done)
    [ "$served" = "$installed" ] && ok || bad "serve alone serves [$served], installed are [$installed]"
    scene=$(sed -nE 's/.*"name": "15-bvh", "scene": "([^"]+)".*/\1/p' "$TMP/lessons.json")
    [ "$scene" = "$(cd "$SHARE/lessons/15-bvh" && pwd -P)/scene.json" ] && ok || bad "15-bvh is served from '$scene'"
    curl -sf "${url}api/trace?lesson=15-bvh&pixel=100,80&accel=bvh&size=160x120" > "$TMP/served-trace.json" && ok \
        || bad "GET /api/trace of the installed 15-bvh"
    "$ROOT/usr/bin/raystep" trace "$scene" -p 100,80 --accel bvh -s 160x120 -o "$TMP/cli-trace.json" 2> "$TMP/err" \
        && cmp -s "$TMP/served-trace.json" "$TMP/cli-trace.json" && ok || bad "the served trace of 15-bvh is not raystep trace's"
    curl -sf "${url}" | grep -q 'id="rs-studio-lesson"' && ok || bad "the installed serve's first page is not the studio"
else
    bad "serve alone printed no URL: $(cat "$TMP/serve.err")"
fi
kill -TERM "$serve_pid" 2>/dev/null
wait "$serve_pid"; st=$?
[ "$st" -eq 0 ] && ok || bad "serve alone stopped with status $st: $(cat "$TMP/serve.err")"

# A command with no lessons beside it (nor in the PREFIX it was built for) says where it
# looked and exits 2.
mkdir -p "$TMP/lone/bin" && cp "$ROOT/usr/bin/raystep" "$TMP/lone/bin/raystep"
if [ ! -d /usr/local/share/raystep/lessons ]; then
    expect 2 "raystep: serve: no lessons installed in $TMP/lone/bin/../share/raystep/lessons or /usr/local/share/raystep/lessons" \
        -- "$TMP/lone/bin/raystep" serve --port 0
    grep -qxF "(see raystep serve --help)" "$TMP/err" && ok || bad "serve without lessons: $(cat "$TMP/err")"
fi

finish cli-install
