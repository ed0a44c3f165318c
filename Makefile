# bladesh: see README. Run ./configure first; it writes config.mk.
-include config.mk

VERSION = 0.1.0
B = build
CFLAGS_ALL = $(CFLAGS) -Ilua-free-interp -Isrc -DBLADESH_VERSION='"$(VERSION)"'

LFI_SRC  = $(wildcard lua-free-interp/lfi_*.c)
CORE_SRC = $(wildcard src/bl_*.c)
SHELL_SRC = $(wildcard src/sh_*.c)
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
	$(CC) $(CFLAGS_ALL) $(LDFLAGS) -o $@ $< $(LIBCORE) $(LIBS_NUM)

tests-build: bladesh $(UNIT_BIN)

check: tests-build
	sh tests/run.sh

# The whole suite built with AddressSanitizer and UndefinedBehaviorSanitizer,
# in a copy of the tree under build/san (this tree's config.mk is untouched).
check-sanitize:
	rm -rf $(B)/san && mkdir -p $(B)/san
	git ls-files -co --exclude-standard | tar -cf - -T - | tar -xf - -C $(B)/san
	cd $(B)/san && ./configure --enable-sanitizers && $(MAKE) tests-build && \
		ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 sh tests/run.sh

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

clean:
	rm -rf $(B) bladesh

.PHONY: all check check-sanitize check-valgrind bench figures man install clean tests-build
# keep the objects of the test harness between test binaries
.SECONDARY:
-include $(shell find $(B) -path $(B)/san -prune -o -name '*.d' -print 2>/dev/null)
