# tests/fuzz/fuzz.mk: the libFuzzer targets (included by the Makefile; see tests/fuzz/README.md).
#   make fuzz [FUZZ_SECONDS=60] [FUZZ_TARGETS="scene obj"]  build with clang into build/fuzz, run each
#                     target FUZZ_SECONDS on a copy of its seed corpus (the tree's corpus is never written)
#   make test-fuzz    replay tests/fuzz/regressions/ and the seed corpora with the ordinary compiler
#                     (no clang needed; part of make test, and of make asan under the sanitizers)

FUZZ_TARGETS ?= scene obj cli accel extreme
FUZZ_SECONDS ?= 60
# FUZZ_RUNS=N with FUZZ_SEED=S: each target runs exactly N inputs from the seed S (a fixed
# sequence, the same on every machine; FUZZ_SECONDS still caps the time, so a slower
# machine runs a prefix of it). CI uses this, so that its outcome is the one checked
# before submitting; exploration runs leave FUZZ_RUNS empty (time-bounded, random seed).
FUZZ_RUNS    ?=
FUZZ_SEED    ?= 1
FUZZ_BUILD   ?= build/fuzz
FUZZ_CC      ?= clang
FUZZ_SAN     := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer
# Per target: libFuzzer's options (the dictionary, the longest input).
FUZZ_OPTS_scene   := -dict=tests/fuzz/json.dict -max_len=8192
FUZZ_OPTS_obj     := -dict=tests/fuzz/obj.dict -max_len=4096
FUZZ_OPTS_cli     := -dict=tests/fuzz/json.dict -max_len=8192
FUZZ_OPTS_accel   := -dict=tests/fuzz/json.dict -max_len=8192
FUZZ_OPTS_extreme := -max_len=512
# The command's target links main.c itself, its main renamed (tests/fuzz/raystep_main.h).
FUZZ_MAIN = $(BUILD)/tests/fuzz/main_renamed.o
fuzz_extra = $(if $(filter cli,$(1)),$(FUZZ_MAIN))
$(BUILD)/tests/fuzz/fuzz_cli $(BUILD)/tests/fuzz/replay_cli: $(FUZZ_MAIN)

.PHONY: fuzz fuzz-build test-fuzz

# Runs inside the clang build (BUILD=$(FUZZ_BUILD)): the library objects by the
# Makefile's own rules with the sanitizers and libFuzzer's coverage, then the targets.
fuzz-build: $(FUZZ_TARGETS:%=$(BUILD)/tests/fuzz/fuzz_%)

$(BUILD)/tests/fuzz/main_renamed.o: src/main.c tests/fuzz/raystep_main.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -Dmain=raystep_main -include tests/fuzz/raystep_main.h -MMD -MP -c -o $@ $<

$(BUILD)/tests/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(LIB_OBJ) tests/fuzz/fuzz_util.h tests/fuzz/accel_check.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -fsanitize=fuzzer -MMD -MP -o $@ $< $(call fuzz_extra,$*) $(LIB_OBJ) \
	    -fsanitize=fuzzer $(FUZZ_SAN) $(LDLIBS_ALL)

fuzz:
	$(MAKE) --no-print-directory BUILD=$(FUZZ_BUILD) CC=$(FUZZ_CC) OPT=-O1 \
	    'EXTRA_CFLAGS=-fsanitize=fuzzer-no-link $(FUZZ_SAN)' FUZZ_TARGETS='$(FUZZ_TARGETS)' fuzz-build
	@set -e; for t in $(FUZZ_TARGETS); do \
	    run=$(FUZZ_BUILD)/run/$$t; rm -rf $$run; mkdir -p $$run/corpus; \
	    cp tests/fuzz/corpus/$$t/* $$run/corpus/; \
	    if [ -d tests/fuzz/regressions/$$t ]; then cp tests/fuzz/regressions/$$t/* $$run/corpus/ 2>/dev/null || true; fi; \
	    echo "== fuzz_$$t for $(FUZZ_SECONDS) s (log: $$run/log)"; \
	    opts=; case $$t in scene) opts='$(FUZZ_OPTS_scene)';; obj) opts='$(FUZZ_OPTS_obj)';; \
	        cli) opts='$(FUZZ_OPTS_cli)';; accel) opts='$(FUZZ_OPTS_accel)';; extreme) opts='$(FUZZ_OPTS_extreme)';; esac; \
	    if ! $(FUZZ_BUILD)/tests/fuzz/fuzz_$$t $$opts -max_total_time=$(FUZZ_SECONDS) \
        $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) -seed=$(FUZZ_SEED)) -timeout=20 -rss_limit_mb=2048 \
	        -close_fd_mask=3 -print_final_stats=1 -artifact_prefix=$$run/ $$run/corpus > $$run/log 2>&1; then \
	        tail -n 60 $$run/log; echo "fuzz_$$t: a finding, in $$run/ (crash-*, leak-*, timeout-*, oom-*)"; exit 1; fi; \
	    grep -E '^#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss_mb' $$run/log || true; \
	done

# The replays, with the ordinary compiler and flags.
FUZZ_REPLAY := $(FUZZ_TARGETS:%=$(BUILD)/tests/fuzz/replay_%)

$(BUILD)/tests/fuzz/replay_%: tests/fuzz/replay.c tests/fuzz/fuzz_%.c $(LIB_OBJ) tests/fuzz/fuzz_util.h \
                              tests/fuzz/accel_check.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ tests/fuzz/replay.c tests/fuzz/fuzz_$*.c $(call fuzz_extra,$*) $(LIB_OBJ) \
	    $(LDFLAGS_ALL) $(LDLIBS_ALL)

test-fuzz: $(FUZZ_REPLAY)
	@set -e; for t in $(FUZZ_TARGETS); do echo "== replay_$$t"; \
	    $(BUILD)/tests/fuzz/replay_$$t tests/fuzz/corpus/$$t $$(test -d tests/fuzz/regressions/$$t && \
	        echo tests/fuzz/regressions/$$t) 2>$(BUILD)/tests/fuzz/replay_$$t.log || \
	        { tail -n 40 $(BUILD)/tests/fuzz/replay_$$t.log; exit 1; }; done

test: test-fuzz

# make asan replays them too, under AddressSanitizer and UndefinedBehaviorSanitizer (gcc's):
# a finding that was undefined behaviour fails there, not only under clang.
.PHONY: asan-fuzz
asan-fuzz:
	$(MAKE) --no-print-directory BUILD=build/asan SANITIZE=1 OPT=-O1 test-fuzz
asan: asan-fuzz

-include $(FUZZ_MAIN:.o=.d) $(FUZZ_TARGETS:%=$(BUILD)/tests/fuzz/fuzz_%.d)
