# modal - 39-DOF vehicle ride model.  `make run` and `make test` set up a
# fresh Debian machine (tools/deps.sh), build, and run.
PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
LIBDIR  ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
DATADIR ?= $(PREFIX)/share/modal
MANDIR  ?= $(PREFIX)/share/man
DESTDIR ?=
BUILD   ?= build
CC      ?= cc

PKGS    := lapacke openblas fftw3 inih nlopt
# jansson is the tool's only (JSON); libmodal does not use it.
TOOL_PKGS := jansson

# The version: the three numbers of include/modal/version.h, nothing else.
version_field = $(shell sed -n 's/^[#]define MODAL_VERSION_$(1)  *\([0-9][0-9]*\).*/\1/p' include/modal/version.h)
VERSION_MAJOR := $(call version_field,MAJOR)
VERSION := $(VERSION_MAJOR).$(call version_field,MINOR).$(call version_field,PATCH)
SO_NAME := libmodal.so.$(VERSION_MAJOR)
SO_FILE := libmodal.so.$(VERSION)
OPT     ?= -O2 -g
WARN    := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
CPPFLAGS += -Iinclude -D_XOPEN_SOURCE=700
# The tool's own headers (src/, src/plot/) and the data directory are for
# the tool only; the library sees include/ and its private lib/*_impl.h.
TOOL_CPPFLAGS := -Isrc -Isrc/plot -DMODAL_DATADIR='"$(DATADIR)"' $(shell pkg-config --cflags $(TOOL_PKGS) 2>/dev/null)
TOOL_PKG_LIBS = $(shell pkg-config --libs $(TOOL_PKGS) 2>/dev/null)
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
XCFLAGS := -std=c11 $(OPT) $(WARN) $(PKG_CFLAGS) $(CFLAGS)
LDLIBS  += $(PKG_LIBS) -lpthread -lm
# How the modal tool is linked (the library is the same either way):
#   static (default): one static executable of libmodal.a, LAPACKE, OpenBLAS,
#     FFTW and inih from their Debian archives.  Nothing to load and relocate
#     at start; OPENBLAS_NUM_THREADS=1 is set before OpenBLAS's constructor
#     runs, so no BLAS thread is started (src/link/blas_one_thread.c); no
#     libgfortran or libquadmath (src/link/fortran_concat.c has the one
#     Fortran run-time routine LAPACK calls); OpenBLAS's mmap wrapped so that
#     its work buffer is advised as huge pages (src/link/blas_buffer.c).  The
#     threaded OpenBLAS, not the serial one: Debian's serial build is not safe
#     to call from the sweep's threads.
#   shared: libmodal.a with the system's shared LAPACKE, OpenBLAS, FFTW and
#     inih (pkg-config), as distributions link; OpenBLAS then starts its
#     threads before main unless OPENBLAS_NUM_THREADS=1 is set.
MODAL_LINK ?= static
MULTIARCH ?= $(shell $(CC) -print-multiarch)
OPENBLAS_A ?= /usr/lib/$(MULTIARCH)/openblas-pthread/libopenblas.a
# Debian ships NLopt only as a shared library: tools/nlopt-static.sh builds
# the archive from Debian's source package of the installed version.
NLOPT_A := $(BUILD)/nlopt/libnlopt.a
# libgfortran/libquadmath last: only used if a future LAPACK needs more of them.
STATIC_LIBS = -llapacke $(OPENBLAS_A) -lfftw3 -linih -ljansson $(NLOPT_A) -lgfortran -lquadmath -lpthread -lm
LINK_OBJ := $(patsubst src/link/%.c,$(BUILD)/obj/link/%.o,$(wildcard src/link/*.c))
ifeq ($(MODAL_LINK),static)
TOOL_LINK = -static -Wl,--wrap=mmap $(LINK_OBJ) $(BUILD)/libmodal.a $(STATIC_LIBS)
TOOL_LINK_DEPS = $(LINK_OBJ) $(NLOPT_A)
else ifeq ($(MODAL_LINK),shared)
TOOL_LINK = $(BUILD)/libmodal.a $(TOOL_PKG_LIBS) $(LDLIBS)
TOOL_LINK_DEPS =
else
$(error MODAL_LINK=$(MODAL_LINK): expected static or shared)
endif

# libmodal's objects go into both libmodal.a and libmodal.so: position
# independent, and calls between its own functions bound inside the library
# (only modal_* is exported, lib/libmodal.map).
LIB_CFLAGS := -fPIC -fno-semantic-interposition

# lib/ is libmodal (the numeric core); src/ and src/plot/ are the modal tool.
LIB_SRC := $(wildcard lib/*.c)
CLI_SRC := $(wildcard src/*.c src/plot/*.c)
LIB_OBJ := $(LIB_SRC:lib/%.c=$(BUILD)/obj/lib/%.o)
CLI_OBJ := $(CLI_SRC:src/%.c=$(BUILD)/obj/src/%.o)
TEST_SRC := $(wildcard tests/unit/test_*.c)
TEST_BIN := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
LIB_HDRS := $(wildcard include/modal/*.h lib/*.h)
HDRS := $(LIB_HDRS) $(wildcard src/*.h src/plot/*.h tests/unit/*.h)

SAN_BUILD := $(BUILD)/san
SAN_OPT := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined

.PHONY: all build lib deps run test unit cli-test install-test bench bench-option plots fuzz fuzz-bin fuzz-replay \
    install uninstall clean readme-check readme-samples FORCE

all: deps
	@$(MAKE) --no-print-directory build

deps:
	@sh tools/deps.sh

build: modal-bin lib
modal-bin: $(BUILD)/modal
	@ln -sf $(BUILD)/modal modal

# What make install installs besides the tool: libmodal for other programs
# (the archive, the shared library with its soname and links, modal.pc) and
# the man page.
lib: $(BUILD)/libmodal.a $(BUILD)/$(SO_FILE) $(BUILD)/modal.pc $(BUILD)/modal.1

$(BUILD)/libmodal.a: $(LIB_OBJ)
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/$(SO_FILE): $(LIB_OBJ) lib/libmodal.map
	$(CC) $(XCFLAGS) $(LDFLAGS) -shared -Wl,-soname,$(SO_NAME) \
	    -Wl,--version-script=lib/libmodal.map -Wl,--no-undefined -Wl,--as-needed \
	    -o $@ $(LIB_OBJ) $(PKG_LIBS) -lpthread -lm
	ln -sf $(SO_FILE) $(BUILD)/$(SO_NAME)
	ln -sf $(SO_NAME) $(BUILD)/libmodal.so

# modal.pc names its directories relative to ${prefix} where they are under
# PREFIX, so `pkg-config --define-variable=prefix=DIR` finds a staged tree.
pc_dir = $(patsubst $(PREFIX)/%,$${prefix}/%,$(1))
$(BUILD)/modal.pc: lib/modal.pc.in include/modal/version.h FORCE
	@mkdir -p $(@D)
	@sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(call pc_dir,$(LIBDIR))|' \
	    -e 's|@INCLUDEDIR@|$(call pc_dir,$(INCLUDEDIR))|' -e 's|@VERSION@|$(VERSION)|' \
	    lib/modal.pc.in > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

# The man page with the version and the installed data directory filled in.
$(BUILD)/modal.1: doc/modal.1 include/modal/version.h FORCE
	@mkdir -p $(@D)
	@sed -e 's|@VERSION@|$(VERSION)|g' -e 's|@DATADIR@|$(DATADIR)|g' doc/modal.1 > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

# The link mode is part of the binary: relink when MODAL_LINK changes.
$(BUILD)/link.stamp: FORCE
	@mkdir -p $(@D)
	@echo '$(MODAL_LINK)' | cmp -s - $@ || echo '$(MODAL_LINK)' > $@

$(BUILD)/modal: $(CLI_OBJ) $(BUILD)/libmodal.a $(TOOL_LINK_DEPS) $(BUILD)/link.stamp
	$(CC) $(XCFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(TOOL_LINK)

$(NLOPT_A): tools/nlopt-static.sh
	@sh tools/nlopt-static.sh $(@D)

$(BUILD)/obj/link/%.o: src/link/%.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(XCFLAGS) -c -o $@ $<

$(BUILD)/obj/lib/%.o: lib/%.c $(LIB_HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib $(XCFLAGS) $(LIB_CFLAGS) -c -o $@ $<

$(BUILD)/obj/src/%.o: src/%.c $(HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOL_CPPFLAGS) $(XCFLAGS) -c -o $@ $<

$(BUILD)/tests/%: tests/unit/%.c $(BUILD)/libmodal.a $(HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(XCFLAGS) $(shell pkg-config --cflags cmocka) -o $@ $< \
	    $(BUILD)/libmodal.a $(LDLIBS) $(shell pkg-config --libs cmocka)

# The prototype of the fast sweep option (lib/fastride.c) has a private
# header only: its test and benchmark see lib/ too.
$(BUILD)/tests/test_fastride: CPPFLAGS += -Ilib
$(BUILD)/tests/test_sweep_fast: CPPFLAGS += -Ilib

# tests/unit/test_cli_*.c test the tool's own modules: linked with its objects.
CLI_TEST_OBJ := $(filter-out $(BUILD)/obj/src/modal.o,$(CLI_OBJ))
$(BUILD)/tests/test_cli_%: tests/unit/test_cli_%.c $(CLI_TEST_OBJ) $(BUILD)/libmodal.a $(HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOL_CPPFLAGS) $(XCFLAGS) $(shell pkg-config --cflags cmocka) -o $@ $< \
	    $(CLI_TEST_OBJ) $(BUILD)/libmodal.a $(TOOL_PKG_LIBS) $(LDLIBS) $(shell pkg-config --libs cmocka)

# The installed data directory is compiled into cli_plot.o: rebuild it when
# PREFIX or DATADIR change (the stamp is rewritten only when its text differs).
$(BUILD)/datadir.stamp: FORCE
	@mkdir -p $(@D)
	@echo '$(DATADIR)' | cmp -s - $@ || echo '$(DATADIR)' > $@
$(BUILD)/obj/src/plot/cli_plot.o: $(BUILD)/datadir.stamp
FORCE:

run: deps
	@$(MAKE) --no-print-directory build
	./$(BUILD)/modal data/params.ini

# Unit tests (plain build), the same unit tests under ASan+UBSan, the saved
# fuzz inputs replayed under ASan+UBSan, the command-line tests against the
# built binary (as users get it) and against the sanitized one (linked
# shared: the sanitizers need the dynamic loader), then the installed tree
# with the examples built against it.
test: deps
	@sh tools/deps.sh report
	@$(MAKE) --no-print-directory build unit
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) OPT="$(SAN_OPT)" unit
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) OPT="$(SAN_OPT)" fuzz-replay
	@$(MAKE) --no-print-directory cli-test
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) OPT="$(SAN_OPT)" MODAL_LINK=shared cli-test
	@$(MAKE) --no-print-directory install-test

unit: $(TEST_BIN)
	@sh tests/unit/run.sh $(TEST_BIN)

cli-test: $(BUILD)/modal
	@sh tools/deps.sh report
	@MODAL=$(abspath $(BUILD)/modal) MODAL_PLOTS=$(abspath plots) sh tests/cli/run.sh

# make install into a staging directory; the examples/ built against it with
# pkg-config (shared and static), run and checked; make uninstall.
install-test: build
	@MAKE="$(MAKE)" MODAL_LINK="$(MODAL_LINK)" PREFIX="$(PREFIX)" BINDIR="$(BINDIR)" LIBDIR="$(LIBDIR)" \
	    INCLUDEDIR="$(INCLUDEDIR)" PKGCONFIGDIR="$(PKGCONFIGDIR)" DATADIR="$(DATADIR)" \
	    MANDIR="$(MANDIR)" sh tests/install/run.sh

# bench/bench_modal.c times the core in-process; bench/run.sh runs it beside
# the SciPy implementation in bench/ and compares numbers and times.
$(BUILD)/bench/bench_modal: bench/bench_modal.c bench/bench_util.h $(BUILD)/libmodal.a $(HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(XCFLAGS) -o $@ $< $(BUILD)/libmodal.a $(LDLIBS)

# bench/bench_option.c: the cost of one sweep option, today's path against the
# prototype in lib/fastride.c (private header: it sees lib/ too).
$(BUILD)/bench/bench_option: bench/bench_option.c bench/bench_util.h $(BUILD)/libmodal.a $(HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib $(XCFLAGS) -o $@ $< $(BUILD)/libmodal.a $(LDLIBS)

bench-option: $(BUILD)/bench/bench_option
	OPENBLAS_NUM_THREADS=1 $(BUILD)/bench/bench_option data/params.ini

bench: deps
	@sh tools/deps.sh bench
	@$(MAKE) --no-print-directory build $(BUILD)/bench/bench_modal
	@MODAL=$(abspath $(BUILD)/modal) BENCH_MODAL=$(abspath $(BUILD)/bench/bench_modal) sh bench/run.sh

plots: all
	./$(BUILD)/modal plot all data/params.ini -o plots/out

# The README's sample outputs (blocks marked <!-- sample: CMD -->) rerun
# with the built modal: readme-check shows what differs (make test checks it
# too, tests/cli/test_readme.sh), readme-samples rewrites them.
readme-check: $(BUILD)/modal
	@python3 tools/readme-samples.py --check --modal $(abspath $(BUILD)/modal) README.md

readme-samples: $(BUILD)/modal
	@python3 tools/readme-samples.py --write --modal $(abspath $(BUILD)/modal) README.md

# Fuzzing: tests/fuzz/fuzz_<t>.c is one libFuzzer target per parser.
# `make fuzz` builds them with clang (libFuzzer, ASan, UBSan) under
# $(BUILD)/libfuzzer and runs each for FUZZ_SECONDS on a copy of its corpus
# (new inputs stay in the copy, crashes in .../artifacts/<t>/).  `make test`
# replays tests/fuzz/corpus/<t>/ and tests/fuzz/regressions/<t>/ through the
# same targets linked with tests/fuzz/replay.c in the SAN build (no clang).
FUZZ_TARGETS := params profile road_spec set cli
FUZZ_SECONDS ?= 60
FUZZ_TIMEOUT ?= 30
FUZZ_OPT := -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined \
    -fno-sanitize-recover=undefined
FUZZ_MAIN ?= tests/fuzz/replay.c
FUZZ_LINK ?=
FUZZ_BIN := $(FUZZ_TARGETS:%=$(BUILD)/fuzz/fuzz_%)
# fuzz_cli runs the tool in-process: every tool object but main's
TOOL_OBJ := $(filter-out $(BUILD)/obj/src/modal.o,$(CLI_OBJ))
$(BUILD)/fuzz/fuzz_cli: FUZZ_TOOL = $(TOOL_OBJ)
$(BUILD)/fuzz/fuzz_cli: $(TOOL_OBJ)

$(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_util.h $(FUZZ_MAIN) $(BUILD)/libmodal.a $(HDRS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOL_CPPFLAGS) $(XCFLAGS) $(FUZZ_LINK) -o $@ $< $(FUZZ_MAIN) $(FUZZ_TOOL) \
	    $(BUILD)/libmodal.a $(TOOL_PKG_LIBS) $(LDLIBS)

fuzz-bin: $(FUZZ_BIN)

fuzz-replay: $(FUZZ_BIN)
	@sh tests/fuzz/run.sh $(abspath $(BUILD)/fuzz) $(FUZZ_TARGETS)

# the corpus paths are absolute: targets chdir to a temporary directory
FUZZ_DIR := $(abspath $(BUILD)/libfuzzer)
fuzz:
	@sh tools/deps.sh fuzz
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/libfuzzer CC=clang OPT="$(FUZZ_OPT)" \
	    FUZZ_MAIN= FUZZ_LINK=-fsanitize=fuzzer fuzz-bin
	@for t in $(FUZZ_TARGETS); do \
	    mkdir -p $(FUZZ_DIR)/corpus/$$t $(FUZZ_DIR)/artifacts/$$t && \
	    cp tests/fuzz/corpus/$$t/* $(FUZZ_DIR)/corpus/$$t/ && \
	    { cp tests/fuzz/regressions/$$t/* $(FUZZ_DIR)/corpus/$$t/ 2>/dev/null || true; } && \
	    echo "fuzz_$$t: $(FUZZ_SECONDS) s" && \
	    OPENBLAS_NUM_THREADS=1 $(FUZZ_DIR)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) \
	        -timeout=$(FUZZ_TIMEOUT) -max_len=4096 -print_final_stats=1 \
	        -artifact_prefix=$(FUZZ_DIR)/artifacts/$$t/ $(FUZZ_DIR)/corpus/$$t \
	        2>$(FUZZ_DIR)/fuzz_$$t.log; rc=$$?; \
	    grep -E '^#[0-9]+[[:space:]]+DONE' $(FUZZ_DIR)/fuzz_$$t.log; \
	    if [ $$rc -ne 0 ]; then tail -40 $(FUZZ_DIR)/fuzz_$$t.log; exit $$rc; fi; \
	done

# The tool, libmodal (archive, shared library with soname and links, public
# headers, modal.pc), the gnuplot scripts and data, and the man page.
install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(PKGCONFIGDIR) \
	    $(DESTDIR)$(INCLUDEDIR)/modal $(DESTDIR)$(DATADIR)/plots $(DESTDIR)$(DATADIR)/data \
	    $(DESTDIR)$(MANDIR)/man1
	install -m 755 $(BUILD)/modal $(DESTDIR)$(BINDIR)/modal
	install -m 644 $(BUILD)/libmodal.a $(DESTDIR)$(LIBDIR)/libmodal.a
	install -m 755 $(BUILD)/$(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SO_FILE)
	ln -sf $(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SO_NAME)
	ln -sf $(SO_NAME) $(DESTDIR)$(LIBDIR)/libmodal.so
	install -m 644 include/modal/*.h $(DESTDIR)$(INCLUDEDIR)/modal/
	install -m 644 $(BUILD)/modal.pc $(DESTDIR)$(PKGCONFIGDIR)/modal.pc
	install -m 644 plots/*.gp $(DESTDIR)$(DATADIR)/plots/
	install -m 644 data/params.ini $(DESTDIR)$(DATADIR)/data/
	install -m 644 $(BUILD)/modal.1 $(DESTDIR)$(MANDIR)/man1/modal.1
	@if [ -z "$(DESTDIR)" ] && [ "$$(id -u)" -eq 0 ] && command -v ldconfig >/dev/null; then ldconfig; fi

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/modal
	rm -f $(DESTDIR)$(LIBDIR)/libmodal.a $(DESTDIR)$(LIBDIR)/$(SO_FILE) \
	    $(DESTDIR)$(LIBDIR)/$(SO_NAME) $(DESTDIR)$(LIBDIR)/libmodal.so
	rm -f $(DESTDIR)$(PKGCONFIGDIR)/modal.pc
	rm -rf $(DESTDIR)$(INCLUDEDIR)/modal
	rm -rf $(DESTDIR)$(DATADIR)
	rm -f $(DESTDIR)$(MANDIR)/man1/modal.1

clean:
	rm -rf $(BUILD) modal plots/out

# The README's scale-out recipes (examples/cluster/) run for real: GNU
# parallel on this machine and a Slurm job array on a one-node Slurm cluster
# that tests/cluster/ starts and stops, each merged and compared with the
# single-machine sweep.  Installs parallel, munge and Slurm from Debian.
.PHONY: test-cluster
test-cluster: deps
	@sh tools/deps.sh cluster
	@$(MAKE) --no-print-directory build
	@MODAL=$(abspath $(BUILD)/modal) sh tests/cluster/run.sh
