# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt - a Whitted ray tracer in portable C99 with fixed-point arithmetic only.
#
#   make, make all       the library in three number types (build/libfxrt.a fixed,
#                        build/libfxrt-float.a, build/libfxrt-double.a), the
#                        built-in scenes' archives (build/libfxrt_scenes.a,
#                        -float, -double) and every program: build/fxrt,
#                        build/fxrt-float, build/fxrt-double (the renderer in each
#                        number type) and build/nff2c (an NFF file as C tables)
#   make libs            the three libraries and the three scene archives only
#   make tools           the four programs only
#   make install         PREFIX=/usr/local DESTDIR=: the headers, the libraries and
#                        scene archives, their pkg-config files (fxrt, fxrt-float,
#                        fxrt-double, fxrt-scenes), the four programs and the man
#                        page fxrt(1) (from docs/CLI.md); make uninstall removes them
#   make lib CPU=cortex-m0 CONFIG=my_config.h: one libfxrt.a for that CPU (one of
#                        mk/cross.mk's CROSS_CPUS, or host) built with that
#                        configuration header, in build/lib-CPU-my_config/
#   make run             renders the default scene to out/whitted.ppm
#   make test            installs what is missing (apt-get, as root), builds
#                        everything, runs every test; ends with "N passed, N failed"
#                        (and "N skipped": the SPD tests, without the SPD files)
#   make check           the fast loop: the fixed and double unit tests and the
#                        image tests only (no apt-get, QEMU, fuzzing, sanitizers)
#   make test-binaries   the GoogleTest binaries of every configuration
#                        (build/test-NAME/fxrt_tests), without running them
#   make image-tests     the programs and build/image-tests/fxrt_image_tests,
#                        which runs them as a user does
#   make asan-tools      the four programs under ASan and UBSan, in build/asan
#   make amalgamation    the library as one C file and its header, dist/fxrt.c and
#                        dist/fxrt.h, and the built-in scenes as dist/fxrt_scenes.c
#                        with dist/fxrt_builtin.h (scripts/amalgamate.py)
#   make arduino         the Arduino library in build/arduino/fxrt/ and its zip
#                        build/arduino/fxrt-VERSION.zip (scripts/arduino_library.sh,
#                        docs/ARDUINO.md)
#   make cross           the library for Cortex-M0, M3, M4F and RV32, -Werror, and
#                        the check that the M0's fixed build has no float or heap
#   make cross-objects   the library's objects for those CPUs, without the check
#   make tiny            build/fxrt-tiny: the renderer built with the tiny profile
#                        (include/fxrt/profiles/tiny.h)
#   make boards          the board demo for every QEMU board (ports/), fixed,
#                        float and tiny (demo-tiny: the tiny profile);
#                        make board-programs is the same
#   make board-test      every board renders the test scenes as the desktop does
#   make board-run-BOARD PROGRAM=demo-fixed ARGS="--builtin card": one board
#                        program (build/board/BOARD/PROGRAM.elf) on BOARD
#   make bench-boards    instructions per pixel, size, stack and RAM on every board
#   make bench-kernels   instructions per kernel call on every board
#   make bench-nff       the NFF reader's speed (MB/s) on the SPD files
#   make bench           fxrt against POV-Ray on the seven SPD scenes, one thread;
#                        RUNS=5 rounds by default, SCENES="tetra_6" for a subset;
#                        then make bench-instructions
#   make bench-instructions  the instructions fxrt_render executes, fixed against
#                        float, on the seven SPD scenes (callgrind; SCENES too)
#   make fuzz            the libFuzzer targets (fuzz/), FUZZ_SECONDS each (default 600)
#   make fuzz-binaries   the libFuzzer targets, without running them
#   make accuracy-table  re-measures the accuracy table and writes it into docs/ACCURACY.md
#   make print-boards    the boards' names; make print-qemu-BOARD a board's QEMU
#   make print-warnings  the C compiler's warning flags; make print-asan-flags
#                        the sanitizers' flags (for scripts)
#   make print-VAR       a make variable's value, e.g. make print-LIB_SRCS,
#                        print-SCENE_SRCS, print-TOOL_SRCS, print-SPD_DIR
#   make help            this list
#   make clean
#
# CC and CXX choose the host compilers (gcc/g++ by default; the tests also build
# with clang).  Options of the library: include/fxrt_options.h.

CC ?= gcc
CXX ?= g++
ifeq ($(origin CC),default)
CC := gcc
endif
ifeq ($(origin CXX),default)
CXX := g++
endif

include mk/sources.mk
include mk/warnings.mk
include mk/cross.mk
include ports/ports.mk

B := build
HOST_OPT := -O2
# The SPD scenes (read-only test data, never copied into the project): the
# tests, checks and benchmarks that need them skip, saying so, when absent.
SPD_DIR := $(or $(FXRT_SPD_DIR),../shared/spd)
DEPFLAGS = -MMD -MP

.PHONY: tiny amalgamation arduino check print-warnings print-asan-flags asan-tools fuzz fuzz-binaries all libs tools image-tests bench-nff cross cross-objects boards board-programs board-test bench-boards print-boards bench-kernels bench bench-instructions test test-binaries accuracy-table run clean help
.DEFAULT_GOAL := all

all: libs tools

# The comment at the top of this file, up to its first empty comment line:
# the one list of targets (scripts/check_make_help.sh checks it has each).
help:
	@sed -n '/^#   make, make all/,/^#$$/p' Makefile | sed -e '$$d' -e 's/^# \{0,1\}//'

# ---- the host libraries, one per number type --------------------------------

NUMBER_fixed := -DFXRT_NUMBER=0
NUMBER_float := -DFXRT_NUMBER=1
NUMBER_double := -DFXRT_NUMBER=2
# The tiny profile (include/fxrt/profiles/tiny.h): the fixed build with its parts
# only, for build/fxrt-tiny and the boards' demo-tiny.
PROFILE_tiny := -DFXRT_CONFIG_FILE='"fxrt/profiles/tiny.h"'
NUMBER_tiny := $(NUMBER_fixed) $(PROFILE_tiny)
# build/fxrt-tiny reads its command line: the host's tiny build keeps text
# (FXRT_TEXT, which renders nothing differently)
HOST_ONLY_tiny := -DFXRT_TEXT=1

LIB_fixed := $(B)/libfxrt.a
LIB_float := $(B)/libfxrt-float.a
LIB_double := $(B)/libfxrt-double.a

SCENES_fixed := $(B)/libfxrt_scenes.a
SCENES_float := $(B)/libfxrt_scenes-float.a
SCENES_double := $(B)/libfxrt_scenes-double.a

TOOL_fixed := $(B)/fxrt
TOOL_float := $(B)/fxrt-float
TOOL_double := $(B)/fxrt-double

LIB_tiny := $(B)/libfxrt-tiny.a
SCENES_tiny := $(B)/libfxrt_scenes-tiny.a
TOOL_tiny := $(B)/fxrt-tiny

define HOST_LIB
$(B)/lib-$(1)/%.o: %.c
	@mkdir -p $$(@D)
	$(CC) $(WARNINGS) $(HOST_OPT) $(NUMBER_$(1)) $(HOST_ONLY_$(1)) $(DEPFLAGS) -Iinclude -Isrc -c $$< -o $$@
$(LIB_$(1)): $(LIB_SRCS:%.c=$(B)/lib-$(1)/%.o)
	@rm -f $$@
	$(AR) rcs $$@ $$^
$(SCENES_$(1)): $(SCENE_SRCS:%.c=$(B)/lib-$(1)/%.o)
	@rm -f $$@
	$(AR) rcs $$@ $$^
$(TOOL_$(1)): $(TOOL_SRCS:%.c=$(B)/lib-$(1)/%.o) $(SCENES_$(1)) $(LIB_$(1))
	$(CC) $(HOST_OPT) $$^ -o $$@ -pthread -lm
endef
$(foreach t,fixed float double tiny,$(eval $(call HOST_LIB,$(t))))
# make tiny: the renderer in the tiny profile
tiny: $(TOOL_tiny)

NFF2C := $(B)/nff2c
$(NFF2C): $(NFF2C_SRCS:%.c=$(B)/lib-fixed/%.o) $(SCENES_fixed) $(LIB_fixed)
	$(CC) $(HOST_OPT) $^ -o $@ -pthread -lm

libs: $(LIB_fixed) $(LIB_float) $(LIB_double) $(SCENES_fixed) $(SCENES_float) $(SCENES_double)
tools: $(TOOL_fixed) $(TOOL_float) $(TOOL_double) $(NFF2C)

# make install, make uninstall; make lib CPU= CONFIG= (after CROSS_CPUS and the
# host libraries, which they name)
include mk/install.mk
include mk/lib.mk

# ---- the amalgamation: the library and the scenes as single files ------------
# Written each time (in a fraction of a second); a file whose text is the same
# keeps its date.  dist/ is build output, as build/ is.
amalgamation:
	scripts/amalgamate.py --out dist --lib-srcs "$(LIB_SRCS)" --scene-srcs "$(SCENE_SRCS)"

# ---- the Arduino library: the sources in the Arduino layout ---------------------

arduino:
	@LIB_SRCS="$(LIB_SRCS)" SCENE_SRCS="$(SCENE_SRCS)" scripts/arduino_library.sh $(B)/arduino

# ---- cross objects: every CPU in the fixed and the float build --------------

define CROSS_BUILD
$(B)/cross/$(1)-$(2)/%.o: %.c
	@mkdir -p $$(@D)
	$(CROSS_CC_$(1)) $(WARNINGS) $(CROSS_OPT_$(1)) $(CROSS_FLAGS_$(1)) $(NUMBER_$(2)) $(DEPFLAGS) \
		-Iinclude -Isrc -c $$< -o $$@
CROSS_OBJS += $(LIB_SRCS:%.c=$(B)/cross/$(1)-$(2)/%.o) $(SCENE_SRCS:%.c=$(B)/cross/$(1)-$(2)/%.o)
endef
$(foreach c,$(CROSS_CPUS),$(foreach t,fixed float tiny,$(eval $(call CROSS_BUILD,$(c),$(t)))))

cross-objects: $(CROSS_OBJS)

cross: cross-objects
	@scripts/check_fixed_objects.sh $$(find $(B)/cross/cortex-m0-fixed -name "*.o")

# ---- board programs ------------------------------------------------------------
# demo renders a built-in scene to a host file over semihosting (fixed and float
# builds); board_digest prints the kernel digests; kernel_cost instructions per
# kernel call.  Adding a board: ports/NAME/board.mk (see ports/ports.mk).

BOARD_INCLUDES = -Iinclude -Isrc -Iports
# board, program, its sources, number type (fixed or float), more flags for them.
# The library is the board CPU's cross objects of that number type: the same
# flags, compiled once for every program of the CPU.
BOARD_LIB_OBJS = $(patsubst %.c,$(B)/cross/$(BOARD_CPU_$(1))-$(2)/%.o,$(LIB_SRCS) $(SCENE_SRCS))
define BOARD_PROGRAM
$(B)/board/$(1)/$(2).elf: $(3) $(call BOARD_LIB_OBJS,$(1),$(4)) \
		ports/$(BOARD_ARCH_$(1))/counter.c ports/board.h mk/cross.mk $(wildcard include/*.h src/*.h host_tests/numbers/*.h)
	@mkdir -p $$(@D)
	$(CROSS_CC_$(BOARD_CPU_$(1))) $(WARNINGS) $(CROSS_OPT_$(BOARD_CPU_$(1))) $(CROSS_FLAGS_$(BOARD_CPU_$(1))) \
		$(NUMBER_$(4)) $(5) -DBOARD_NS_PER_TICK_X1000=$(BOARD_TICK_NS_X1000_$(1))u $(BOARD_INCLUDES) \
		$(3) $(call BOARD_LIB_OBJS,$(1),$(4)) ports/$(BOARD_ARCH_$(1))/counter.c \
		$(call BOARD_LDFLAGS,$(1)) -o $$@
BOARD_ELFS += $(B)/board/$(1)/$(2).elf
endef
$(foreach b,$(BOARDS),$(eval $(call BOARD_PROGRAM,$(b),demo-fixed,ports/demo.c,fixed,)))
$(foreach b,$(BOARDS),$(eval $(call BOARD_PROGRAM,$(b),demo-float,ports/demo.c,float,)))
# The demo in the tiny profile, on library objects built with it.
$(foreach b,$(BOARDS),$(eval $(call BOARD_PROGRAM,$(b),demo-tiny,ports/demo.c,tiny,)))
# The demo with an SPD scene from flash: nff2c's tables of BOARD_NFF_SCENE, with
# its BVH (when the SPD files are there).
BOARD_NFF_SCENE := balls_2
ifneq ($(wildcard $(SPD_DIR)/$(BOARD_NFF_SCENE).nff),)
$(B)/scenes/$(BOARD_NFF_SCENE).c: $(SPD_DIR)/$(BOARD_NFF_SCENE).nff $(NFF2C)
	@mkdir -p $(@D)
	$(NFF2C) $< -o $@
$(foreach b,$(BOARDS),$(eval $(call BOARD_PROGRAM,$(b),demo-nff-fixed,ports/demo.c $(B)/scenes/$(BOARD_NFF_SCENE).c,fixed,-DDEMO_NFF_SCENE=fxrt_builtin_$(BOARD_NFF_SCENE))))
endif
$(foreach b,$(BOARDS),$(eval $(call BOARD_PROGRAM,$(b),board_digest,host_tests/numbers/board_digest.c host_tests/numbers/kernel_digest.c,fixed,)))
$(foreach b,$(BOARDS),$(eval $(call BOARD_PROGRAM,$(b),kernel_cost,bench/kernel_cost.c,fixed,)))

boards board-programs: $(BOARD_ELFS)

# The Arduino Mega 2560 (avr-gcc, avr-libc, USART0): its own rules.
include ports/mega2560/mega2560.mk

print-warnings:
	@echo $(WARNINGS)
# make print-VAR: the value of VAR, for scripts (make -s print-LIB_SRCS).
print-%:
	@echo $($*)

print-boards:
	@echo $(BOARDS)
print-qemu-%:
	@echo $(BOARD_QEMU_$*)
# make board-run-BOARD PROGRAM=demo-fixed ARGS="--builtin card"
board-run-%:
	@$(call BOARD_RUN,$*) $(B)/board/$*/$(PROGRAM).elf -append "$(ARGS)" </dev/null

# Every board renders the test scenes; the files must equal the desktop's.
board-test: boards $(TOOL_fixed) $(TOOL_tiny)
	@SPD_DIR=$(SPD_DIR) BOARD_NFF_SCENE=$(BOARD_NFF_SCENE) scripts/board_test.sh $(BOARDS)

# Instructions per call of each kernel on each board (exact under -icount).
bench-kernels: board-programs
	@scripts/bench_kernels.sh $(foreach b,$(BOARDS),"$(b)=$(call BOARD_RUN,$(b)) $(B)/board/$(b)/kernel_cost.elf")

# Instructions per pixel, fixed against float, size, stack, RAM: docs/BOARDS.md's table.
bench-boards: boards cross-objects
	@scripts/install_deps.sh boards
	@BOARD_NFF_SCENE=$(BOARD_NFF_SCENE) scripts/bench_boards.sh $(BOARDS)
	@scripts/bench_mega2560.sh

# The NFF reader's speed on the desktop (fixed build), on the SPD files.
$(B)/nff-speed: bench/nff_speed.c $(LIB_fixed)
	$(CC) $(WARNINGS) $(HOST_OPT) -Iinclude $^ -o $@ -lm
bench-nff: $(B)/nff-speed
	$(B)/nff-speed $(sort $(wildcard $(SPD_DIR)/*.nff)) scenes/*.nff

# fxrt (fixed, float, double) against POV-Ray 3.7 on the SPD scenes, one thread,
# the median of RUNS rounds (scripts/bench.py), after installing POV-Ray and GNU
# time when missing.  SCENES picks scenes of the table, SCALING those of the cost
# per ray (default balls_1..balls_4; empty: none).  Output: markdown, and build/bench/.
RUNS ?= 5
bench: $(TOOL_fixed) $(TOOL_float) $(TOOL_double)
	@scripts/install_deps.sh bench
	@scripts/bench.py --runs $(RUNS) --spd-dir $(SPD_DIR) $(if $(SCENES),--scenes $(SCENES)) \
		$(if $(filter-out undefined,$(origin SCALING)),--scaling $(SCALING))
	@$(BENCH_INSTRUCTIONS)

# The instructions of fxrt_render, fixed against float, under callgrind
# (scripts/bench_instructions.sh: 128x128 --spd, one thread); SCENES as for bench.
BENCH_INSTRUCTIONS = FXRT_SPD_DIR=$(SPD_DIR) scripts/bench_instructions.sh $(if $(SCENES),--scenes "$(SCENES)")
bench-instructions: $(TOOL_fixed) $(TOOL_float)
	@scripts/install_deps.sh instructions
	@$(BENCH_INSTRUCTIONS)

# ---- host tests: one GoogleTest binary per configuration ---------------------
# name, C compiler, C++ compiler, flags for both (number type, options, sanitizers)

# -g1: line tables are all a sanitizer report needs, and full debug information
# makes the nine GoogleTest builds a third slower
SANITIZE := -O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
NARROW := -DFXRT_CONFIG_FILE='"configs/fxrt_config_narrow.h"' -Ihost_tests

# make test runs TEST_CONFIGS; the three of MORE_TEST_CONFIGS add little to them
# (fixed-narrow's code runs under the sanitizers in fixed-narrow-asan and at -O2
# on the Cortex-M0 board; float-asan's in double-asan; fixed-asan's tests run
# under the sanitizers in fixed-narrow-asan, and its wide arithmetic in both fuzz
# targets and the sanitized programs' image tests), and build them with
# `make build/test-NAME/fxrt_tests`.  A configuration takes from 36 s (float) to
# 99 s (fixed-narrow-asan) to build and run, of make test's eleven minutes.
TEST_CONFIGS := fixed float double fixed-clang fixed-narrow-asan double-asan
MORE_TEST_CONFIGS := fixed-narrow float-asan fixed-asan

TC_fixed := $(CC) $(CXX) $(HOST_OPT) $(NUMBER_fixed)
TC_float := $(CC) $(CXX) $(HOST_OPT) $(NUMBER_float)
TC_double := $(CC) $(CXX) $(HOST_OPT) $(NUMBER_double)
TC_fixed-narrow := $(CC) $(CXX) $(HOST_OPT) $(NARROW)
TC_fixed-clang := clang clang++ $(HOST_OPT) $(NUMBER_fixed)
TC_fixed-asan := $(CC) $(CXX) $(SANITIZE) $(NUMBER_fixed)
TC_fixed-narrow-asan := $(CC) $(CXX) $(SANITIZE) $(NARROW)
TC_float-asan := $(CC) $(CXX) $(SANITIZE) $(NUMBER_float)
TC_double-asan := $(CC) $(CXX) $(SANITIZE) $(NUMBER_double)

# The tests' own code is compiled one level lower than the library they test
# (-O2 to -O1, -O1 to -O0: the number type, options and sanitizers stay): it is
# most of a configuration's build time, a third less at -O1 and half under the
# sanitizers at -O0.  The tests whose own loops are most of their run time
# (exhaustive kernel checks against references, brute-force BVH comparisons)
# keep the library's level.  (test file stem, with its folder; flags)
TEST_CODE_AT_LIBRARY_LEVEL := numbers/test_arith numbers/test_sqrt numbers/test_exp bvh/test_bvh \
	intersect/test_intersect
TEST_CODE_FLAGS = $(if $(filter $(1),$(TEST_CODE_AT_LIBRARY_LEVEL)),$(2),$(patsubst -O2,-O1,$(patsubst -O1,-O0,$(2))))

# The test files are compiled a few to a translation unit (unity builds): the
# GoogleTest headers, most of a small test file's compile time, are read once per
# unit.  A unit is a run of consecutive files of TEST_SRCS at one level, so the
# cases register, and run, in the order of TEST_SRCS, which is the order of the
# accuracy table's rows (a test's random inputs depend on its name alone: main.cpp
# seeds the generator for each test).  A file of TEST_UNIT_BREAK starts a unit,
# for a file whose file-local helpers share names with those of a file before it
# in the run (the compiler says so when two files in one unit collide); the
# helpers that files share are in test_support.h, so no file needs one.
# A unit is named by its first file: build/unity/FOLDER/STEM.cpp includes its files
# (STEM: the test file's path in host_tests/ without .cpp).
TEST_UNIT_BREAK :=
TEST_STEMS := $(TEST_SRCS:host_tests/%.cpp=%)
TEST_UNIT_LISTS := $(shell echo $(TEST_STEMS) | awk -v lib="$(TEST_CODE_AT_LIBRARY_LEVEL)" \
	-v brk="$(TEST_UNIT_BREAK)" '{ split(lib, l, " "); for (i in l) atlib[l[i]] = 1; \
	split(brk, b, " "); for (i in b) breaks[b[i]] = 1; unit = ""; \
	for (i = 1; i <= NF; i++) { \
		if (unit != "" && (atlib[$$i] != atlib[$$(i - 1)] || breaks[$$i])) { printf "%s ", unit; unit = "" } \
		unit = unit == "" ? $$i : unit "+" $$i } print unit }')
TEST_UNITS := $(foreach u,$(TEST_UNIT_LISTS),$(firstword $(subst +, ,$(u))))
$(foreach u,$(TEST_UNIT_LISTS),$(eval UNITY_$(firstword $(subst +, ,$(u))) := $(subst +, ,$(u))))
TEST_UNIT_SRCS := $(TEST_UNITS:%=$(B)/unity/%.cpp)
# (rewritten only when its list changes: the units are not recompiled for an
# unrelated edit of the Makefile; static pattern rules: no chain of implicit
# rules reaches them)
$(TEST_UNIT_SRCS): $(B)/unity/%.cpp: Makefile mk/sources.mk
	@mkdir -p $(@D)
	@printf '#include "host_tests/%s.cpp"\n' $(UNITY_$*) >$@.new
	@if cmp -s $@.new $@; then rm $@.new; else mv $@.new $@; fi

# A configuration's library objects are those of build/lib-TYPE (fixed, float,
# double) or build/asan/lib-TYPE (the sanitized ones) when its compiler and flags
# are the same; it compiles its own otherwise (clang, the narrow options).
ASAN_B := $(B)/asan
ASAN_FLAGS := $(SANITIZE)
TEST_LIB_fixed := $(B)/lib-fixed
TEST_LIB_float := $(B)/lib-float
TEST_LIB_double := $(B)/lib-double
TEST_LIB_fixed-asan := $(ASAN_B)/lib-fixed
TEST_LIB_float-asan := $(ASAN_B)/lib-float
TEST_LIB_double-asan := $(ASAN_B)/lib-double

define TEST_CONFIG
$(1)_CC := $(word 1,$(TC_$(1)))
$(1)_CXX := $(word 2,$(TC_$(1)))
$(1)_FLAGS := $(wordlist 3,99,$(TC_$(1)))
$(1)_LIB := $(or $(TEST_LIB_$(1)),$(B)/test-$(1)/lib)
$(B)/test-$(1)/lib/%.o: %.c
	@mkdir -p $$(@D)
	$$($(1)_CC) $(WARNINGS) $$($(1)_FLAGS) $(DEPFLAGS) -Iinclude -Isrc -c $$< -o $$@
$(B)/test-$(1)/%.o: host_tests/%.cpp
	@mkdir -p $$(@D)
	$$($(1)_CXX) $(CXX_WARNINGS) $$(call TEST_CODE_FLAGS,$$*,$$($(1)_FLAGS)) $(DEPFLAGS) -Iinclude -Isrc -Ihost_tests \
		-DFXRT_TEST_CONFIG='"$(1)"' -c $$< -o $$@
$(TEST_UNITS:%=$(B)/test-$(1)/unity/%.o): $(B)/test-$(1)/unity/%.o: $(B)/unity/%.cpp
	@mkdir -p $$(@D)
	$$($(1)_CXX) $(CXX_WARNINGS) $$(call TEST_CODE_FLAGS,$$*,$$($(1)_FLAGS)) $(DEPFLAGS) -I. -Iinclude -Isrc -Ihost_tests \
		-DFXRT_TEST_CONFIG='"$(1)"' -c $$< -o $$@
$(B)/test-$(1)/c/%.o: host_tests/%.c
	@mkdir -p $$(@D)
	$$($(1)_CC) $(WARNINGS) $$($(1)_FLAGS) $(DEPFLAGS) -Iinclude -Ihost_tests -c $$< -o $$@
$(B)/test-$(1)/fxrt_tests: $$(patsubst %.c,$$($(1)_LIB)/%.o,$(LIB_SRCS) $(SCENE_SRCS)) \
		$(TEST_UNITS:%=$(B)/test-$(1)/unity/%.o) \
		$(TEST_C_SRCS:host_tests/%.c=$(B)/test-$(1)/c/%.o)
	$$($(1)_CXX) $$($(1)_FLAGS) $$^ -o $$@ -lgtest -pthread
TEST_BINARIES += $(B)/test-$(1)/fxrt_tests
endef
$(foreach c,$(TEST_CONFIGS) $(MORE_TEST_CONFIGS),$(eval $(call TEST_CONFIG,$(c))))

test-binaries: $(TEST_BINARIES)

# Fuzzing with libFuzzer (clang): the NFF reader, and a fuzzed scene rendered in
# the fixed build with and without its BVH, under ASan and UBSan.
# The library's objects are compiled once for both targets, with libFuzzer's
# coverage instrumentation (fuzzer-no-link); each target links libFuzzer itself.
FUZZ_FLAGS := $(WARNINGS) -g -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
	$(NUMBER_fixed) -Iinclude -Isrc
FUZZ_BINARIES := $(B)/fuzz/fuzz_nff $(B)/fuzz/fuzz_render
FUZZ_SECONDS ?= 600
$(B)/fuzz/lib/%.o: %.c
	@mkdir -p $(@D)
	clang $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link $(DEPFLAGS) -c $< -o $@
$(B)/fuzz/fuzz_%: fuzz/fuzz_%.c $(LIB_SRCS:%.c=$(B)/fuzz/lib/%.o) $(wildcard include/*.h src/*.h)
	@mkdir -p $(@D)
	clang $(FUZZ_FLAGS) -fsanitize=fuzzer $< $(LIB_SRCS:%.c=$(B)/fuzz/lib/%.o) -o $@
fuzz-binaries: $(FUZZ_BINARIES)
fuzz: fuzz-binaries
	scripts/fuzz.sh $(FUZZ_SECONDS)

# Image tests: the programs as a user runs them, images read with OpenImageIO.
OIIO_FLAGS = $(shell pkg-config --cflags --libs OpenImageIO 2>/dev/null)
$(B)/image-tests/fxrt_image_tests: host_tests/image_tests.cpp host_tests/golden_images.inc
	@mkdir -p $(@D)
	$(CXX) $(CXX_WARNINGS) -O1 -Ihost_tests $< -o $@ $(OIIO_FLAGS) -lgtest -lgtest_main -pthread
image-tests: $(B)/image-tests/fxrt_image_tests tools

# The programs again under ASan and UBSan (-fno-sanitize-recover=all), for the
# image tests and check_nff2c.sh to run (FXRT_BIN_DIR=build/asan): the same
# names, the library objects in folders of their own, and the fixed library
# build/asan/libfxrt.a for the render program check_nff2c.sh links with nff2c's
# tables.  -g1: the reports need only file and line, and full debug information
# took about a third longer to compile (SANITIZE has -g1).
define ASAN_BUILD
$(ASAN_B)/lib-$(1)/%.o: %.c
	@mkdir -p $$(@D)
	$(CC) $(WARNINGS) $(ASAN_FLAGS) $(NUMBER_$(1)) $(DEPFLAGS) -Iinclude -Isrc -c $$< -o $$@
$(ASAN_B)/$(notdir $(TOOL_$(1))): $(patsubst %.c,$(ASAN_B)/lib-$(1)/%.o,$(TOOL_SRCS) $(SCENE_SRCS) $(LIB_SRCS))
	$(CC) $(ASAN_FLAGS) $$^ -o $$@ -pthread -lm
ASAN_TOOLS += $(ASAN_B)/$(notdir $(TOOL_$(1)))
endef
$(foreach t,fixed float double,$(eval $(call ASAN_BUILD,$(t))))
$(ASAN_B)/libfxrt.a: $(LIB_SRCS:%.c=$(ASAN_B)/lib-fixed/%.o)
	@rm -f $@
	$(AR) rcs $@ $^
$(ASAN_B)/libfxrt_scenes.a: $(SCENE_SRCS:%.c=$(ASAN_B)/lib-fixed/%.o)
	@rm -f $@
	$(AR) rcs $@ $^
$(ASAN_B)/nff2c: $(NFF2C_SRCS:%.c=$(ASAN_B)/lib-fixed/%.o) $(ASAN_B)/libfxrt_scenes.a $(ASAN_B)/libfxrt.a
	$(CC) $(ASAN_FLAGS) $^ -o $@ -pthread -lm
asan-tools: $(ASAN_TOOLS) $(ASAN_B)/nff2c $(ASAN_B)/libfxrt.a $(ASAN_B)/libfxrt_scenes.a
print-asan-flags:
	@echo $(ASAN_FLAGS)

# Installs missing tools first; run_tests.sh builds and runs each part as a test.
test:
	@scripts/install_deps.sh
	@scripts/run_tests.sh $(TEST_CONFIGS)

# The fast loop: the unit tests of CHECK_CONFIGS and the image tests, built and
# run as make test does them; nothing installed, no QEMU, fuzzing or sanitizers.
CHECK_CONFIGS := fixed double
check:
	@scripts/run_tests.sh --quick $(CHECK_CONFIGS)

accuracy-table: $(B)/test-fixed/fxrt_tests
	FXRT_ACCURACY_TABLE=$(B)/accuracy.md $(B)/test-fixed/fxrt_tests --gtest_brief=1
	scripts/readme_table.sh write $(B)/accuracy.md

# Renders the default scene.
run: $(TOOL_fixed)
	@mkdir -p out
	$(TOOL_fixed) --builtin whitted -o out/whitted.ppm
	@echo "fxrt: rendered out/whitted.ppm (320x240, fixed point)"


clean:
	rm -rf $(B) dist

-include $(shell find $(B) -name '*.d' 2>/dev/null)
