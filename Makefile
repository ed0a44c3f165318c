# bladesh: see README. Run ./configure first; it writes config.mk.
-include config.mk

VERSION = 0.1.0
B = build
# The layers (README, Layout): lua-free-interp/ the language, src/core/ the
# physics and identification library (public headers in src/core/include,
# one folder per concept), src/shell/ the shell and its command bindings
# (src/shell/cmd). The core is compiled without the language's and the
# shell's include paths, so a core file that includes lfi.h or an sh_*.h
# does not build.
INC_CORE = -Isrc/core/include -Isrc/core
INC_SHELL = -Ilua-free-interp $(INC_CORE) -Isrc/shell -Isrc/shell/cmd
CFLAGS_ALL = $(CFLAGS) $(INC_SHELL) -DBLADESH_VERSION='"$(VERSION)"'
CFLAGS_CORE = $(CFLAGS) $(INC_CORE)

LFI_SRC  = $(wildcard lua-free-interp/lfi_*.c)
CORE_SRC = $(sort $(wildcard src/core/*/bl_*.c))
SHELL_SRC = $(sort $(wildcard src/shell/sh_*.c src/shell/cmd/sh_*.c))
MAIN_SRC = src/main.c
UNIT_SRC = $(wildcard tests/unit/test_*.c)
BENCH_SRC = $(wildcard tests/bench/bench_*.c)
TESTLIB_SRC = $(wildcard tests/unit/tlib_*.c)

LFI_OBJ  = $(LFI_SRC:%.c=$(B)/%.o)
CORE_OBJ = $(CORE_SRC:%.c=$(B)/%.o)
SHELL_OBJ = $(SHELL_SRC:%.c=$(B)/%.o)
TESTLIB_OBJ = $(TESTLIB_SRC:%.c=$(B)/%.o)
UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(B)/tests/%)
BENCH_BIN = $(BENCH_SRC:tests/bench/%.c=$(B)/tests/%)

LIBLFI = $(B)/liblfi.a
LIBCORE = $(B)/libbladecore.a
LIBSHELL = $(B)/libbladeshell.a

all: bladesh

config.mk:
	@echo "run ./configure first (./configure --install-deps on a fresh machine)" >&2; exit 1

$(B)/%.o: %.c config.mk
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -MMD -MP -c -o $@ $<

$(B)/src/core/%.o: src/core/%.c config.mk
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_CORE) -MMD -MP -c -o $@ $<

$(LIBLFI): $(LFI_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@; ar rcs $@ $^
$(LIBCORE): $(CORE_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@; ar rcs $@ $^
$(LIBSHELL): $(SHELL_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@; ar rcs $@ $^

bladesh: $(B)/src/main.o $(LIBSHELL) $(LIBCORE) $(LIBLFI)
	$(CC) $(LDFLAGS) -o $@ $^ $(LIBS_EDIT) $(LIBS_NUM) -lutil

$(B)/tests/%: tests/unit/%.c $(TESTLIB_OBJ) $(LIBSHELL) $(LIBCORE) $(LIBLFI) config.mk
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -Itests/unit $(LDFLAGS) -o $@ $< $(TESTLIB_OBJ) $(LIBSHELL) $(LIBCORE) $(LIBLFI) $(LIBS_EDIT) $(LIBS_NUM) -lutil

$(B)/tests/bench_%: tests/bench/bench_%.c $(LIBCORE) config.mk
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_CORE) $(LDFLAGS) -o $@ $< $(LIBCORE) $(LIBS_NUM)

# tests/sh/readerr.sh: the readers with a file changed underneath on purpose
$(B)/tests/readerr-hook: tests/sh/readerr_hook.c $(LIBCORE) config.mk
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_CORE) $(LDFLAGS) -o $@ $< $(LIBCORE) $(LIBS_NUM)

tests-build: bladesh $(UNIT_BIN) $(B)/tests/readerr-hook

check: tests-build
	sh tests/run.sh

# Parallel builds inside check-all, check-sanitize and fuzz: -j$(JOBS) (the
# machine's cores), or nothing when make already runs with -j (jobserver).
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
PAR = $(if $(filter -j%,$(MAKEFLAGS)),,-j$(JOBS))

# The whole suite built with AddressSanitizer and UndefinedBehaviorSanitizer,
# in a copy of the tree under build/san (this tree's config.mk is untouched).
# To keep make check-all inside CI's time budget (10 minutes on 2 cores) it
# skips the shell tests in SAN_SKIP, the slowest under the sanitizers; they
# run unsanitized in make check:
#   tests/sh/diagnose.sh  ~175 s under ASan (~75 s in make check)
#   tests/sh/scripts.sh   ~70 s under ASan (~35 s in make check); every
#                         function it reaches is reached by the rest
# diagnose.sh is the only test that reaches the diagnose command
# (src/shell/cmd/sh_diag_*.c), so while it is skipped the copy gets a shell test of
# diagnose.sh's first case, tests/sanitize/diagnose-dm.sh (~18 s
# under ASan: detuning-mass named in a noisy record, extend, compare; it
# reaches 48 of the 53 functions only diagnose.sh reaches). Not reached under
# ASan then: diagnose's holdout_record= and the friction-parameters candidate
# (diagnose.sh's so and fp cases).
# Each skipped test is named in the output. The whole sanitized suite, with
# nothing skipped: make check-sanitize SAN_FULL=1 (or make check-all SAN_FULL=1).
SAN_SKIP = diagnose scripts
SAN_FULL =
san_skip = $(if $(SAN_FULL),,$(SAN_SKIP))
check-sanitize:
	rm -rf $(B)/san && mkdir -p $(B)/san
	git ls-files -co --exclude-standard | tar -cf - -T - | tar -xf - -C $(B)/san
ifneq ($(filter diagnose,$(san_skip)),)
	cp tests/sanitize/diagnose-dm.sh $(B)/san/tests/sh/diagnose-dm.sh
endif
	cd $(B)/san && ./configure --enable-sanitizers && $(MAKE) $(PAR) tests-build
	@for t in $(san_skip); do echo "check-sanitize: skipped tests/sh/$$t.sh (slow under ASan; runs in make check; make check-sanitize SAN_FULL=1 runs it)"; done
	cd $(B)/san && TEST_SKIP='$(san_skip)' TEST_OVERLAP=1 TEST_ALONE='$(TEST_ALONE)' \
		ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 sh tests/run.sh

# What CI runs (the README's test command), in about 7 minutes on 2 cores:
# the build (-j), the suite, the suite again under ASan and UBSan (but
# SAN_SKIP, see check-sanitize), then a subset under memcheck beside the
# fuzz build, and each fuzz harness for CHECK_FUZZ_SECONDS, JOBS at a time
# (make fuzz alone: 60 s each, one at a time). The unit, golden and
# bad-input tests run one at a time, so the shell tests overlap them
# (TEST_OVERLAP=1, tests/run.sh); memcheck and each fuzzer are one process,
# share nothing but the built ./bladesh, and fuzzing is bounded by time.
# test_sh_repl drives bladesh through a terminal and times it: with both
# cores busy its repl-run-kept check can see "stopped" instead of
# "interrupted" (Ctrl-C inside the run's output callback), so it runs
# before the shell lanes start (TEST_ALONE).
TEST_ALONE = test_sh_repl
CHECK_FUZZ_SECONDS = 20
check-all:
	$(MAKE) $(PAR) tests-build
	TEST_OVERLAP=1 TEST_ALONE='$(TEST_ALONE)' $(MAKE) check
	$(MAKE) check-sanitize
	FUZZ_JOBS=$(JOBS) $(MAKE) $(PAR) --output-sync=target check-valgrind fuzz FUZZ_SECONDS=$(CHECK_FUZZ_SECONDS)

# A representative subset under valgrind's memcheck: no errors, no leaks.
check-valgrind: bladesh
	sh tests/valgrind.sh

bench: bladesh $(BENCH_BIN)
	sh tests/bench/run.sh

figures: bladesh
	@if [ -f scripts/figures.sh ]; then sh scripts/figures.sh; else echo "make figures: no figures yet"; fi

man: bladesh
	sh man/gen.sh

install: bladesh
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1 $(DESTDIR)$(PREFIX)/share/man/man7
	cp bladesh $(DESTDIR)$(PREFIX)/bin/bladesh
	cp man/bladesh.1 $(DESTDIR)$(PREFIX)/share/man/man1/bladesh.1
	cp man/bladesh.7 $(DESTDIR)$(PREFIX)/share/man/man7/bladesh.7
	cp man/bladesh-model.7 $(DESTDIR)$(PREFIX)/share/man/man7/bladesh-model.7

clean:
	rm -rf $(B) bladesh

# ---- fuzzing (tests/fuzz/; optional: needs clang with libFuzzer) -----------
# make fuzz FUZZ_SECONDS=N   each harness for N seconds under libFuzzer with
#                            ASan and UBSan; objects and crashes in build/fuzz
# make fuzz-afl              the same harnesses for AFL++ (afl-clang-fast)
# make fuzz-replay           driver + harness built with $(CC): replays
#                            corpus and regression inputs (tests/sh/fuzz.sh)
# make fuzz-coverage         line coverage of the readers and the language
#                            reached by the corpus (llvm-cov report)
FUZZ_NAMES = lang record table
FUZZ_SECONDS = 60
FUZZ_CC ?= clang
FUZZ_LLVM ?= /usr/lib/llvm-14/bin
FB = $(B)/fuzz
FUZZ_INC = $(INC_SHELL) -I/usr/include/suitesparse -DBLADESH_VERSION='"$(VERSION)"'
FUZZ_SAN = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_CFLAGS = -std=gnu11 -g -O1 $(FUZZ_INC) $(FUZZ_SAN) -fsanitize=fuzzer-no-link
FUZZ_LIBS = $(LIBS_EDIT) $(LIBS_NUM) -lutil
# fuzz_libs DIR: the three libraries as built in DIR
fuzz_libs = $(1)/libbladeshell.a $(1)/libbladecore.a $(1)/liblfi.a
# fuzz_lib_rules DIR: the three libraries of a fuzzing build in DIR from
# its own objects
define fuzz_lib_rules
$(1)/libbladeshell.a: $$(SHELL_SRC:%.c=$(1)/%.o)
	rm -f $$@; ar rcs $$@ $$^
$(1)/libbladecore.a: $$(CORE_SRC:%.c=$(1)/%.o)
	rm -f $$@; ar rcs $$@ $$^
$(1)/liblfi.a: $$(LFI_SRC:%.c=$(1)/%.o)
	rm -f $$@; ar rcs $$@ $$^
endef

fuzz-need-clang:
	@[ -n "$(FUZZ_CC)" ] && command -v $(FUZZ_CC) >/dev/null 2>&1 || { echo "make fuzz: clang not found (FUZZ_CC=$(FUZZ_CC)); fuzzing needs clang with libFuzzer (Debian: clang libclang-rt-14-dev llvm, or ./configure --install-deps)" >&2; exit 1; }

# libFuzzer build: every object with -fsanitize=fuzzer-no-link
$(FB)/%.o: %.c config.mk
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -MMD -MP -c -o $@ $<
$(eval $(call fuzz_lib_rules,$(FB)))
$(FB)/fuzz_%: $(FB)/tests/fuzz/fuzz_%.o $(call fuzz_libs,$(FB))
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $^ $(FUZZ_LIBS)

fuzz: fuzz-need-clang
	$(MAKE) $(PAR) $(FUZZ_NAMES:%=$(FB)/fuzz_%)
	sh tests/fuzz/run.sh $(FB) $(FUZZ_SECONDS) $(FUZZ_NAMES)

# replay build: the driver's main, the normal compiler and flags
FR = $(B)/replay
$(FR)/fuzz_%: tests/fuzz/driver.c tests/fuzz/fuzz_%.c $(LIBSHELL) $(LIBCORE) $(LIBLFI) config.mk
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(LDFLAGS) -o $@ tests/fuzz/driver.c tests/fuzz/fuzz_$*.c $(LIBSHELL) $(LIBCORE) $(LIBLFI) $(FUZZ_LIBS)

fuzz-replay-build: $(FUZZ_NAMES:%=$(FR)/fuzz_%)
fuzz-replay: fuzz-replay-build
	@for n in $(FUZZ_NAMES); do \
		$(FR)/fuzz_$$n tests/fuzz/corpus/$$n tests/fuzz/regress/$$n </dev/null >/dev/null || exit 1; \
	done

# AFL++ build: objects in build/afl, persistent mode through driver.c
FA = $(B)/afl
$(FA)/%.o: %.c config.mk
	@mkdir -p $(dir $@)
	AFL_USE_ASAN=1 afl-clang-fast -std=gnu11 -g -O1 $(FUZZ_INC) -MMD -MP -c -o $@ $<
$(eval $(call fuzz_lib_rules,$(FA)))
$(FA)/fuzz_%: $(FA)/tests/fuzz/driver.o $(FA)/tests/fuzz/fuzz_%.o $(call fuzz_libs,$(FA))
	AFL_USE_ASAN=1 afl-clang-fast -o $@ $^ $(FUZZ_LIBS)

fuzz-afl:
	@command -v afl-clang-fast >/dev/null 2>&1 || { echo "make fuzz-afl: afl-clang-fast not found (Debian package afl++); make fuzz uses libFuzzer instead" >&2; exit 1; }
	$(MAKE) $(FUZZ_NAMES:%=$(FA)/fuzz_%)
	@for n in $(FUZZ_NAMES); do echo "afl-fuzz -i tests/fuzz/corpus/$$n -o $(FA)/out-$$n -- $(FA)/fuzz_$$n"; done

# coverage build: clang's source-based coverage, replaying corpus + regress
FC = $(B)/cov
FUZZ_COVFLAGS = -std=gnu11 -g -O0 $(FUZZ_INC) -fprofile-instr-generate -fcoverage-mapping
$(FC)/%.o: %.c config.mk
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_COVFLAGS) -MMD -MP -c -o $@ $<
$(eval $(call fuzz_lib_rules,$(FC)))
$(FC)/fuzz_%: $(FC)/tests/fuzz/driver.o $(FC)/tests/fuzz/fuzz_%.o $(call fuzz_libs,$(FC))
	$(FUZZ_CC) -fprofile-instr-generate -o $@ $^ $(FUZZ_LIBS)

fuzz-coverage: fuzz-need-clang
	$(MAKE) $(FUZZ_NAMES:%=$(FC)/fuzz_%)
	sh tests/fuzz/coverage.sh $(FC) $(FUZZ_LLVM) $(FUZZ_NAMES)

.PHONY: fuzz fuzz-need-clang fuzz-replay fuzz-replay-build fuzz-afl fuzz-coverage

.PHONY: all check check-sanitize check-valgrind check-all bench figures man install clean tests-build
# keep the objects of the test harness between test binaries
.SECONDARY:
-include $(shell find $(B) -path $(B)/san -prune -o -name '*.d' -print 2>/dev/null)
