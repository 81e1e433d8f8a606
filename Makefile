# raystep: build, test, demo, bench, install.
# `make` builds build/raystep; `make test` runs every test; `make asan` runs the C
# tests under AddressSanitizer and UndefinedBehaviorSanitizer.

CC       ?= cc
BUILD    ?= build
PREFIX   ?= /usr/local
DESTDIR  ?=
PKGS     := libcjson libpng libmicrohttpd
OPT      ?= -O2
SANITIZE ?=

PKG_CFLAGS := $(shell pkg-config --cflags $(PKGS))
PKG_LIBS   := $(shell pkg-config --libs $(PKGS))
CMOCKA_CFLAGS := $(shell pkg-config --cflags cmocka 2>/dev/null)
CMOCKA_LIBS   := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
# Optional, for the figure command's PNG writer only (see svg2png below).
SVG2PNG_LIBS  := $(shell pkg-config --libs librsvg-2.0 cairo libpng 2>/dev/null)

WARN   := -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes -Wmissing-prototypes
CFLAGS_ALL := -std=c11 -D_POSIX_C_SOURCE=200809L $(WARN) $(OPT) -g $(PKG_CFLAGS) $(EXTRA_CFLAGS)
LDLIBS_ALL := $(PKG_LIBS) -lm -lpthread

# float-cast-overflow (a double out of an integer's range, or NaN, converted to it) is
# not part of gcc's "undefined" group, so it is named on its own.
ifeq ($(SANITIZE),1)
CFLAGS_ALL += -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all
LDFLAGS_ALL += -fsanitize=address,undefined,float-cast-overflow
endif

LIB_SRC  := $(filter-out src/main.c,$(wildcard src/*.c src/shapes/*.c src/accel/*.c))
# The viewer's files, compiled into the command for `raystep trace --html`.
VIEWER_FILES := $(wildcard viewer/*.html viewer/*.css viewer/*.js viewer/diagrams/*.js)
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o) $(BUILD)/gen/viewer_assets.o
TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)

.PHONY: chart heatmaps figures notrace traces test-traces test-js all test test-c test-js asan demo traces bench bench-accel bench-profile install clean
all: $(BUILD)/raystep

# The messages' translations (GNU gettext, src/po/*.po; see src/po/README): each language's
# catalogue is built beside the command, where it finds it when run from the build folder.
PO_FILES := $(wildcard src/po/*.po)
MO_FILES := $(PO_FILES:src/po/%.po=$(BUILD)/locale/%/LC_MESSAGES/raystep.mo)
$(BUILD)/locale/%/LC_MESSAGES/raystep.mo: src/po/%.po
	@mkdir -p $(dir $@)
	msgfmt --check -o $@ $<

$(BUILD)/raystep: $(LIB_OBJ) $(BUILD)/src/main.o | $(MO_FILES)
	$(CC) $(LDFLAGS_ALL) -o $@ $(LIB_OBJ) $(BUILD)/src/main.o $(LDLIBS_ALL)

# An installed raystep finds its catalogues here (or in ../share/locale beside its bin/).
$(BUILD)/src/i18n.o: CFLAGS_ALL += -DRS_LOCALEDIR='"$(PREFIX)/share/locale"'
# ... and `raystep serve` alone the lessons in PREFIX/share/raystep (or ../share/raystep).
$(BUILD)/src/serve.o: CFLAGS_ALL += -DRS_DATADIR='"$(PREFIX)/share/raystep"'

# After changing messages: src/po/raystep.pot from the sources, merged into each .po
# (then translate the new and "fuzzy" entries; make test checks none is left).
# The setters that translate their own format (i18n.h) are keywords beside _ and N_.
XGETTEXT_KEYWORDS := -k_ -kN_ -kngettext:1,2 -krs_error_set:5 -krs_error_set_at:6 \
	-krs_cli_usage_error:2 -kfail:2 -kfail_at:3 -krs_json_fail:2 -krs_json_fail_at:3 -krs_reply_errorf:3 -kbad_value:2 \
	--flag=rs_error_set:5:c-format --flag=rs_error_set_at:6:c-format --flag=rs_cli_usage_error:2:c-format \
	--flag=fail:2:c-format --flag=fail_at:3:c-format \
	--flag=rs_json_fail:2:c-format --flag=rs_json_fail_at:3:c-format \
	--flag=rs_reply_errorf:3:c-format --flag=bad_value:2:c-format
.PHONY: po
po:
	xgettext --from-code=UTF-8 --language=C $(XGETTEXT_KEYWORDS) --package-name=raystep \
	    --msgid-bugs-address= --sort-by-file -o src/po/raystep.pot $(sort $(LIB_SRC) src/main.c)
	@set -e; for po in $(PO_FILES); do msgmerge --quiet --update --backup=none "$$po" src/po/raystep.pot; done

$(BUILD)/embed: src/embed/embed.c
	@mkdir -p $(dir $@)
	$(CC) -std=c11 -O1 -Wall -Wextra -Werror -o $@ $<

$(BUILD)/gen/viewer_assets.c: $(BUILD)/embed $(VIEWER_FILES)
	@mkdir -p $(dir $@)
	$(BUILD)/embed $@ $(foreach f,$(VIEWER_FILES),$(patsubst viewer/%,%,$(f))=$(f))

$(BUILD)/gen/viewer_assets.o: $(BUILD)/gen/viewer_assets.c
	$(CC) $(CFLAGS_ALL) -Isrc -c -o $@ $<

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -MMD -MP -c -o $@ $<

$(BUILD)/tests/%: tests/%.c $(LIB_OBJ) tests/test_util.h tests/trace_util.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(CMOCKA_CFLAGS) -MMD -MP -o $@ $< $(LIB_OBJ) $(LDFLAGS_ALL) $(LDLIBS_ALL) $(CMOCKA_LIBS)

# The C tests run from the top folder (they read lessons/ and tests/data/).
test-c: $(TEST_BIN) $(BUILD)/raystep
	@rm -rf $(BUILD)/test-traces && mkdir -p $(BUILD)/test-traces
	@set -e; for t in $(TEST_BIN); do echo "== $$t"; RS_TRACE_DUMP=$(BUILD)/test-traces RAYSTEP=$(BUILD)/raystep ./$$t; done
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_output_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_limits_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_options_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_stdio_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_man_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_completion_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_readme_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_i18n_test.sh
	@RAYSTEP=$(BUILD)/raystep bash tests/cli_diff_test.sh
	@RAYSTEP=$(BUILD)/raystep BUILD=$(BUILD) bash tests/cli_install_test.sh

# Lesson traces: regenerated from lessons/*/lesson.json; the committed copies must stay current.
traces: $(BUILD)/raystep
	node lessons/make_traces.js --raystep $(BUILD)/raystep

# Cost maps of the accelerator lessons (list is slow: a minute or more).
heatmaps: $(BUILD)/raystep
	RAYSTEP=$(BUILD)/raystep bash lessons/make_heatmaps.sh 14-bounding-volumes 2000
	RAYSTEP=$(BUILD)/raystep bash lessons/make_heatmaps.sh 15-bvh 7000
	RAYSTEP=$(BUILD)/raystep bash lessons/make_heatmaps.sh 16-uniform-grid 64 \
	    "list=--accel list" "grid-coarse=--accel grid --grid-res 2,1,2" "grid-heuristic=--accel grid" \
	    "grid-fine=--accel grid --grid-res 48,6,40"
	RAYSTEP=$(BUILD)/raystep bash lessons/make_heatmaps.sh 17-octree 500 \
	    "grid=--accel grid" "octree=--accel octree" "bvh=--accel bvh"
	RAYSTEP=$(BUILD)/raystep bash lessons/make_heatmaps.sh 19-acceleration-compared 400 \
	    "list=--accel list" "bounds=--accel bounds" "bvh=--accel bvh" "grid=--accel grid" \
	    "octree=--accel octree" "bsp=--accel bsp"

# Lesson 19's chart of time per ray against primitives, measured here by the scaling
# part of `make bench` (a few minutes; Embree's line too when it is installed).
chart: $(BUILD)/raystep
	@if [ -n "$(EMBREE_LIBS)" ]; then $(MAKE) --no-print-directory $(BUILD)/bench/embree_bench; fi
	RAYSTEP=$(BUILD)/raystep BENCH_SECTIONS=scaling BENCH_OUT=lessons/19-acceleration-compared \
	EMBREE=$$(test -x $(BUILD)/bench/embree_bench && echo $(BUILD)/bench/embree_bench) bash tests/bench/run.sh

# Figures for slides of every step of every lesson trace, without a browser (viewer/figures.js;
# PNG and PDF through rsvg-convert): FIGURES=svg,png adds PNGs. A rerun with nothing changed
# does no work.
FIGURES ?= svg
figures: $(if $(SVG2PNG_LIBS),$(BUILD)/raystep-svg2png)
	RAYSTEP_SVG2PNG=$(BUILD)/raystep-svg2png node viewer/figures.js traces/*.json -o $(BUILD)/figures --format $(FIGURES)

# The figure command's PNG writer (src/tools/svg2png.c): librsvg in one long-lived process,
# several times faster than a rsvg-convert per file. Optional: without librsvg2-dev,
# figures.js uses rsvg-convert. Not linked into raystep.
.PHONY: svg2png
svg2png: $(BUILD)/raystep-svg2png
$(BUILD)/raystep-svg2png: src/tools/svg2png.c
	@mkdir -p $(dir $@)
	$(CC) -std=c11 $(WARN) $(OPT) -g $(shell pkg-config --cflags librsvg-2.0 cairo libpng) -o $@ $< $(SVG2PNG_LIBS)

test-traces: $(BUILD)/raystep
	node lessons/make_traces.js --check --raystep $(BUILD)/raystep

# JavaScript tests (Node's runner): the trace schema, the viewer in headless Chromium, the
# lessons (numbers from placeholders, the lecture's Portuguese) and raystep serve's API.
JS_TESTS := $(wildcard tests/schema/*.test.js tests/viewer/*.test.js tests/lessons/*.test.js tests/install/*.test.js \
    tests/serve/*.test.js)
test-js: $(BUILD)/raystep test-c $(if $(SVG2PNG_LIBS),$(BUILD)/raystep-svg2png)
	@test -d node_modules || { echo "node_modules missing: run npm ci (bash .ci/install-deps does)"; exit 1; }
	RAYSTEP=$(BUILD)/raystep RAYSTEP_SVG2PNG=$(BUILD)/raystep-svg2png node --test $(JS_TESTS)

test: test-c test-traces test-js

asan:
	$(MAKE) BUILD=build/asan SANITIZE=1 OPT=-O1 test-c

DEMO_SCENE := lessons/01-first-image/scene.json
demo: $(BUILD)/raystep
	$(BUILD)/raystep render $(DEMO_SCENE) -o $(BUILD)/demo.png --size 640x480
	$(BUILD)/raystep trace $(DEMO_SCENE) --pixel 120,110 -o $(BUILD)/demo-trace.json --html $(BUILD)/demo.html
	@echo "wrote $(BUILD)/demo.png (the render), $(BUILD)/demo-trace.json (pixel 120,110 traced)"
	@echo "and $(BUILD)/demo.html (that trace in the viewer: open it in a browser)"

# The same code with every trace block compiled out, to measure the recorder's cost.
notrace:
	$(MAKE) BUILD=$(BUILD)/notrace EXTRA_CFLAGS=-DRS_NO_TRACE all

# Intel Embree 3 beside raystep in `make bench`, when installed (optional: raystep
# itself never links it). pkg-config first; Debian's libembree-dev ships no .pc file,
# so then a test link against -lembree3. Evaluated only by the bench recipes.
EMBREE_CFLAGS = $(shell pkg-config --cflags embree3 2>/dev/null)
EMBREE_LIBS = $(shell pkg-config --exists embree3 2>/dev/null && pkg-config --libs embree3 || \
	{ printf '\043include <embree3/rtcore.h>\nint main(void) { return rtcGetDeviceError(0) != 0; }\n' | \
	  $(CC) -x c - -lembree3 -o /dev/null 2>/dev/null && echo -lembree3; })

$(BUILD)/bench/embree_bench: tests/bench/embree_bench.c $(LIB_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(EMBREE_CFLAGS) -o $@ $< $(LIB_OBJ) $(LDFLAGS_ALL) $(LDLIBS_ALL) $(EMBREE_LIBS)

bench: $(BUILD)/raystep notrace
	@if [ -n "$(EMBREE_LIBS)" ]; then $(MAKE) --no-print-directory $(BUILD)/bench/embree_bench; \
	 else echo "bench: Embree 3 not found (apt-get install libembree-dev): raystep only"; rm -f $(BUILD)/bench/embree_bench; fi
	RAYSTEP=$(BUILD)/raystep NOTRACE=$(BUILD)/notrace/raystep BENCH_OUT=$(BUILD)/bench \
	EMBREE=$$(test -x $(BUILD)/bench/embree_bench && echo $(BUILD)/bench/embree_bench) bash tests/bench/run.sh

# Only issue 17's rows of `make bench` (bvh against Embree, camera and incoherent rays, and
# the hits' agreement): about a minute, to iterate on the BVH.
bench-accel: $(BUILD)/raystep
	@if [ -n "$(EMBREE_LIBS)" ]; then $(MAKE) --no-print-directory $(BUILD)/bench/embree_bench; \
	 else echo "bench-accel: Embree 3 not found (apt-get install libembree-dev): raystep only"; rm -f $(BUILD)/bench/embree_bench; fi
	RAYSTEP=$(BUILD)/raystep BENCH_SECTIONS=accel BENCH_OUT=$(BUILD)/bench \
	EMBREE=$$(test -x $(BUILD)/bench/embree_bench && echo $(BUILD)/bench/embree_bench) bash tests/bench/run.sh

# Instructions, simulated cache misses and mispredicted branches per ray, bvh and Embree
# (callgrind, the casting loop only; a few minutes): the profile issue 17 asks for.
bench-profile: $(BUILD)/raystep
	@if [ -n "$(EMBREE_LIBS)" ]; then $(MAKE) --no-print-directory $(BUILD)/bench/embree_bench; \
	 else rm -f $(BUILD)/bench/embree_bench; fi
	RAYSTEP=$(BUILD)/raystep BENCH_OUT=$(BUILD)/bench \
	EMBREE=$$(test -x $(BUILD)/bench/embree_bench && echo $(BUILD)/bench/embree_bench) bash tests/bench/profile.sh

# The command, its manual page and bash completion, and the teaching material under
# PREFIX/share/raystep: lessons/, traces/ and viewer/ side by side, as the viewer's
# relative links (../traces/index.js, ../lessons/NN/heatmap-*.png) expect.
RS_SHARE = $(DESTDIR)$(PREFIX)/share/raystep
SHARE_FILES = $(wildcard lessons/*/*) $(wildcard traces/*.json traces/*.js) $(VIEWER_FILES)
install: $(BUILD)/raystep
	install -d $(DESTDIR)$(PREFIX)/bin
	install -m 755 $(BUILD)/raystep $(DESTDIR)$(PREFIX)/bin/raystep
	install -D -m 644 src/raystep.1 $(DESTDIR)$(PREFIX)/share/man/man1/raystep.1
	install -D -m 644 src/raystep.bash-completion $(DESTDIR)$(PREFIX)/share/bash-completion/completions/raystep
	@set -e; for f in $(SHARE_FILES); do install -D -m 644 "$$f" "$(RS_SHARE)/$$f"; done
	@set -e; for mo in $(MO_FILES); do rel=$${mo#$(BUILD)/locale/}; \
	    install -D -m 644 "$$mo" "$(DESTDIR)$(PREFIX)/share/locale/$$rel"; done
	@echo "installed $(PREFIX)/bin/raystep, its manual page and completion, and $(PREFIX)/share/raystep"

clean:
	rm -rf build

-include $(LIB_OBJ:.o=.d) $(BUILD)/src/main.d $(TEST_BIN:=.d)

# libFuzzer targets (make fuzz) and their replay in make test (make test-fuzz).
include tests/fuzz/fuzz.mk
