# Remove Before Takeoff. A newcomer needs two commands: `make run` and
# `make test`; missing build dependencies are installed (or named) by
# tools/deps.sh. Every variable below may be overridden on the command line.

PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
DATADIR ?= $(PREFIX)/share/rbt
MANDIR  ?= $(PREFIX)/share/man
DESTDIR ?=

CC      ?= cc
CFLAGS  ?= -O2 -g
LDFLAGS ?=
PKG_CONFIG ?= pkg-config
WERROR  ?= 0
# Where objects go; `make check` uses a second tree for the sanitizer build.
BUILD   ?= build
# The program; the sanitizer build keeps its own inside its tree.
BIN     ?= rbt

WARNINGS := -Wall -Wextra -Wpedantic -Wshadow -Wmissing-prototypes \
	-Wwrite-strings
ifeq ($(WERROR),1)
WARNINGS += -Werror
endif
# -fno-math-errno: nothing reads errno after a math call, and it lets the
# compiler inline sqrt and fmax (the flight step is full of them).
BASE_CFLAGS := -std=c11 -D_DEFAULT_SOURCE -fno-math-errno $(WARNINGS) -MMD -MP

# Library flags come from pkg-config once tools/deps.sh has made sure the
# libraries are there (these are expanded only when a recipe runs). Only the
# faces get curses and readline, so a curses call in the core cannot build.
# Of curses' companion libraries only menu is used (the catalog's grid):
# pages and prompts are plain windows, so neither panel nor form is linked.
CORE_PKGS := libcjson
FACE_PKGS := ncursesw menuw readline
TEST_PKGS := cmocka
pkg_cflags = $(shell $(PKG_CONFIG) --cflags $(1))
pkg_libs   = $(shell $(PKG_CONFIG) --libs $(1))

CORE_DIRS := src/physics src/model src/mission src/render src/game
CORE_SRC  := $(foreach d,$(CORE_DIRS),$(wildcard $(d)/*.c))
FACE_SRC  := $(wildcard src/text/*.c src/tui/*.c) src/main.c
TEST_SRC  := $(wildcard tests/test_*.c)
BENCH_SRC := $(wildcard bench/bench_*.c)
FUZZ_SRC  := $(wildcard tests/fuzz/fuzz_*.c)

CORE_OBJ  := $(CORE_SRC:%.c=$(BUILD)/%.o)
FACE_OBJ  := $(FACE_SRC:%.c=$(BUILD)/%.o)
CORE_LIB  := $(BUILD)/librbtcore.a
TEST_BIN  := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)
FUZZ_BIN  := $(FUZZ_SRC:tests/fuzz/%.c=$(BUILD)/fuzz/%)

DEPS_BUILD := $(BUILD)/.deps-build
DEPS_TEST  := $(BUILD)/.deps-test
DEPS_FUZZ  := $(BUILD)/.deps-fuzz

# The fuzzers: clang's libFuzzer over the core's sources, FUZZ_TIME seconds
# each (CI runs a short round).
FUZZ_CC   ?= clang
FUZZ_TIME ?= 60
FUZZ_FLAGS := -g -O1 -fsanitize=fuzzer,address,undefined \
	-fno-sanitize-recover=all

SAN_FLAGS := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer \
	-fno-sanitize-recover=all

.PHONY: all run test test-no-home check bench fuzz soak install uninstall \
	propeller-family \
	clean deps help
.DEFAULT_GOAL := all

all: $(BIN)

help:
	@echo "make run        build and start the game"
	@echo "make test       build and run every test suite"
	@echo "make check      warnings as errors, then the suites under ASan+UBSan"
	@echo "make test-no-home  the cmocka suites and transcripts with HOME unset"
	@echo "make bench      build and run the benchmarks"
	@echo "make propeller-family  solve the fixed-pitch propellers' blades again"
	@echo "make fuzz       run each fuzzer for FUZZ_TIME seconds (now $(FUZZ_TIME))"
	@echo "make soak       long runs: random airplanes flown, fuzzers, valgrind (SOAK_QUICK=1: a minute)"
	@echo "make install    install under PREFIX (now $(PREFIX)), honouring DESTDIR"
	@echo "make uninstall  remove what install put there"
	@echo "make deps       install the build and test dependencies"
	@echo "make clean      remove build products"

$(DEPS_BUILD): tools/deps.sh
	@mkdir -p $(@D)
	@tools/deps.sh build
	@touch $@

$(DEPS_TEST): tools/deps.sh $(DEPS_BUILD)
	@tools/deps.sh test
	@touch $@

$(DEPS_FUZZ): tools/deps.sh $(DEPS_BUILD)
	@tools/deps.sh fuzz
	@touch $@

deps:
	@tools/deps.sh test

$(CORE_OBJ): $(BUILD)/%.o: %.c | $(DEPS_BUILD)
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) $(OBJ_CFLAGS) $(call pkg_cflags,$(CORE_PKGS)) -c $< -o $@

# The installed program looks for its data under DATADIR. Only datadir.o
# knows it, and it is rebuilt whenever DATADIR changes (a stamp holds the
# last value), so `make install PREFIX=...` after a plain `make` installs a
# binary that finds its data.
DATADIR_STAMP := $(BUILD)/.datadir
$(DATADIR_STAMP): FORCE
	@mkdir -p $(@D)
	@echo '$(DATADIR)' | cmp -s - $@ 2>/dev/null || echo '$(DATADIR)' > $@
$(BUILD)/src/model/datadir.o: $(DATADIR_STAMP)
$(BUILD)/src/model/datadir.o: OBJ_CFLAGS = -DRBT_INSTALL_DATADIR='"$(DATADIR)"'
.PHONY: FORCE
FORCE:

$(FACE_OBJ): $(BUILD)/%.o: %.c | $(DEPS_BUILD)
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) $(call pkg_cflags,$(CORE_PKGS) $(FACE_PKGS)) -c $< -o $@

$(CORE_LIB): $(CORE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BIN): $(FACE_OBJ) $(CORE_LIB)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(FACE_OBJ) $(CORE_LIB) \
		$(call pkg_libs,$(CORE_PKGS) $(FACE_PKGS)) -lm

$(BUILD)/tests/%: tests/%.c $(CORE_LIB) | $(DEPS_TEST)
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) $(call pkg_cflags,$(CORE_PKGS) $(TEST_PKGS)) \
		$(LDFLAGS) -o $@ $< $(CORE_LIB) \
		$(call pkg_libs,$(CORE_PKGS) $(TEST_PKGS)) -lm

# What any process linking rbt's libraries costs to start, for bench_design.
$(BUILD)/bench/idle: bench/idle.c
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) $(call pkg_cflags,$(CORE_PKGS) $(FACE_PKGS)) \
		$(LDFLAGS) -o $@ $< $(call pkg_libs,$(CORE_PKGS) $(FACE_PKGS))

$(BUILD)/bench/%: bench/%.c $(CORE_LIB)
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) $(call pkg_cflags,$(CORE_PKGS)) \
		$(LDFLAGS) -o $@ $< $(CORE_LIB) $(call pkg_libs,$(CORE_PKGS)) -lm

$(BUILD)/fuzz/%: tests/fuzz/%.c $(CORE_SRC) | $(DEPS_FUZZ)
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c11 -D_DEFAULT_SOURCE $(FUZZ_FLAGS) \
		$(call pkg_cflags,$(CORE_PKGS)) -o $@ $< $(CORE_SRC) \
		$(call pkg_libs,$(CORE_PKGS)) -lm

fuzz: $(FUZZ_BIN)
	@tools/fuzz.sh $(FUZZ_TIME) $(BUILD)/fuzz $(FUZZ_BIN)

# The soak: random airplanes analysed and flown whole (tests/soak), the
# fuzzers for a long time and valgrind over the headless commands and the
# text mode (tools/soak.sh; SOAK_QUICK=1 for a short round).
SOAK_SRC := $(wildcard tests/soak/soak_*.c)
SOAK_BIN := $(SOAK_SRC:tests/soak/%.c=$(BUILD)/soak/%)

$(BUILD)/soak/%: tests/soak/%.c $(CORE_LIB)
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) $(call pkg_cflags,$(CORE_PKGS)) \
		$(LDFLAGS) -o $@ $< $(CORE_LIB) $(call pkg_libs,$(CORE_PKGS)) -lm

soak: $(SOAK_BIN) $(BIN)
	@MAKE="$(MAKE)" BUILD="$(BUILD)" RBT_DATA_DIR="$(CURDIR)/data" \
		tools/soak.sh $(BIN) $(SOAK_BIN)

run: $(BIN)
	./$(BIN)

test: $(TEST_BIN) $(BIN)
	@RBT_DATA_DIR="$(CURDIR)/data" tests/run-suites.sh "$(BIN)" $(TEST_BIN)

# The cmocka suites and the transcripts once more with HOME and the XDG
# folders unset: what the game says of a missing home must be written,
# never what a buffer happened to hold.
test-no-home: $(TEST_BIN) $(BIN)
	@RBT_DATA_DIR="$(CURDIR)/data" tests/run-suites.sh --no-home "$(BIN)" \
		$(TEST_BIN)

# Fresh trees each time, so every file is compiled with -Werror; the
# sanitizer build runs every suite, then the suites and transcripts with
# no home.
check:
	rm -rf build/werror build/san
	$(MAKE) WERROR=1 BUILD=build/werror BIN=build/werror/rbt \
		build/werror/rbt $(TEST_BIN:$(BUILD)/%=build/werror/%) \
		$(BENCH_BIN:$(BUILD)/%=build/werror/%)
	$(MAKE) WERROR=1 BUILD=build/san BIN=build/san/rbt \
		CFLAGS="$(SAN_FLAGS)" LDFLAGS="-fsanitize=address,undefined" test \
		test-no-home

# The fixed-pitch propellers' family, src/physics/propeller_family.c,
# solved from the blades of src/physics/propeller.c (a second or so);
# tests/test_propeller.c fails until it is redone after they change.
propeller-family: tools/propeller-family.c src/physics/propeller.c \
		src/physics/propeller.h
	@mkdir -p $(BUILD)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) -o $(BUILD)/propeller-family \
		tools/propeller-family.c src/physics/propeller.c -lm
	$(BUILD)/propeller-family > src/physics/propeller_family.c.new
	mv src/physics/propeller_family.c.new src/physics/propeller_family.c

bench: $(BENCH_BIN) $(BIN) $(BUILD)/bench/idle
	@for b in $(BENCH_BIN); do RBT_DATA_DIR="$(CURDIR)/data" $$b ./$(BIN) \
		$(BUILD)/bench/idle || exit 1; done
	@RBT_DATA_DIR="$(CURDIR)/data" bench/tui_bytes.sh ./$(BIN)
	@RBT_DATA_DIR="$(CURDIR)/data" bench/tui_paste.sh ./$(BIN)

install: $(BIN)
	install -d "$(DESTDIR)$(BINDIR)" "$(DESTDIR)$(DATADIR)" \
		"$(DESTDIR)$(MANDIR)/man6"
	install -m 755 $(BIN) "$(DESTDIR)$(BINDIR)/rbt"
	install -m 644 docs/rbt.6 "$(DESTDIR)$(MANDIR)/man6/rbt.6"
	cd data && find . -type f | while read -r f; do \
		install -D -m 644 "$$f" "$(DESTDIR)$(DATADIR)/$$f" || exit 1; done
	cd missions && find . -type f | while read -r f; do \
		install -D -m 644 "$$f" "$(DESTDIR)$(DATADIR)/missions/$$f" || exit 1; done

# Removes the files install copied (named from the source tree, so a
# teacher's own files in DATADIR stay), then the directories left empty:
# DATADIR's, and man6 and MANDIR (only those of MANDIR; rmdir keeps any
# that still hold something).
uninstall:
	rm -f "$(DESTDIR)$(BINDIR)/rbt" "$(DESTDIR)$(MANDIR)/man6/rbt.6"
	rmdir "$(DESTDIR)$(MANDIR)/man6" "$(DESTDIR)$(MANDIR)" 2>/dev/null || true
	cd data && find . -type f | while read -r f; do \
		rm -f "$(DESTDIR)$(DATADIR)/$$f"; done
	cd missions && find . -type f | while read -r f; do \
		rm -f "$(DESTDIR)$(DATADIR)/missions/$$f"; done
	-find "$(DESTDIR)$(DATADIR)" -depth -type d -empty -delete 2>/dev/null

clean:
	rm -rf build $(BIN)

-include $(CORE_OBJ:.o=.d) $(FACE_OBJ:.o=.d) $(TEST_BIN:=.d) $(BENCH_BIN:=.d)
