#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Builds and runs every test of fxrt and ends with one line "N passed, N failed"
# (", N skipped" when some were).
# Usage: run_tests.sh [--quick] CONFIG...   (host test configurations of the Makefile)
# Each GoogleTest case counts as one test; so does each build and each check.
# --quick (make check): only the unit tests of CONFIG... and the image tests.
# A test that needs the SPD files (FXRT_SPD_DIR, default ../shared/spd) skips
# without them: a GoogleTest case by GTEST_SKIP, a check by exiting 77.
set -u
cd "$(dirname "$0")/.."
quick=0
[ "${1:-}" = --quick ] && { quick=1; shift; }
B=build
passed=0 failed=0 skipped=0
failures=()
jobs=$(nproc 2>/dev/null || echo 2)

check() { # name, command...: one test that passes when the command does
    local name=$1; shift
    local log="$B/logs/${name//[^A-Za-z0-9_.-]/_}.log"
    mkdir -p "$B/logs"
    local t0=$SECONDS
    "$@" >"$log" 2>&1
    local rc=$?
    if [ $rc -eq 0 ]; then
        passed=$((passed + 1)); printf 'ok    %-52s %3ds\n' "$name" $((SECONDS - t0))
    elif [ $rc -eq 77 ]; then
        skipped=$((skipped + 1))
        printf 'skip  %-52s %3ds  %s\n' "$name" $((SECONDS - t0)) "$(tail -n 1 "$log")"
    else
        failed=$((failed + 1)); failures+=("$name")
        printf 'FAIL  %-52s %3ds  (log: %s)\n' "$name" $((SECONDS - t0)) "$log"
        tail -n 20 "$log" | sed 's/^/      /'
    fi
}

gtest_binary() { # name, binary, xml report[, config[, VAR=value...]]: runs it (with
                 # those variables), counts its cases from the report
    local name=$1 bin=$2 xml=$3 cfg=${4:-}
    shift $(($# < 4 ? $# : 4))
    local t0=$SECONDS log="$B/logs/${name//[^A-Za-z0-9_.-]/_}.log"
    rm -f "$xml"
    if [ ! -x "$bin" ]; then
        failed=$((failed + 1)); failures+=("$name (not built)")
        printf 'FAIL  %-52s (not built)\n' "$name"; return
    fi
    local env=()
    [ "$cfg" = fixed ] && env=(FXRT_ACCURACY_TABLE="$B/accuracy.md")
    env+=("$@")
    env "${env[@]}" timeout 900 "$bin" --gtest_brief=1 --gtest_output="xml:$xml" >"$log" 2>&1
    local rc=$?
    if [ ! -f "$xml" ]; then
        failed=$((failed + 1)); failures+=("$name (crashed, exit $rc)")
        printf 'FAIL  %-52s exit %d, no report (log: %s)\n' "$name" $rc "$log"
        tail -n 30 "$log" | sed 's/^/      /'; return
    fi
    local head n f e s
    head=$(grep -m1 '<testsuites' "$xml")
    n=$(sed -n 's/.* tests="\([0-9]*\)".*/\1/p' <<<"$head")
    f=$(sed -n 's/.* failures="\([0-9]*\)".*/\1/p' <<<"$head")
    e=$(sed -n 's/.* errors="\([0-9]*\)".*/\1/p' <<<"$head")
    s=$(grep -c '<skipped' "$xml")
    f=$((f + e))
    passed=$((passed + n - f - s)); failed=$((failed + f)); skipped=$((skipped + s))
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then # exited badly after the cases passed
        failed=$((failed + 1)); f=1
    fi
    local mark=ok; [ "$f" -ne 0 ] && { mark=FAIL; failures+=("$name"); }
    printf '%-5s %-52s %3ds  %d cases, %d failed%s\n' "$mark" "$name" \
        $((SECONDS - t0)) "$n" "$f" "$([ "$s" -gt 0 ] && echo ", $s skipped")"
    [ "$f" -ne 0 ] && grep -E '^\[  FAILED  \]|Failure|error:|Sanitizer' "$log" | head -n 20 | sed 's/^/      /'
    return 0
}

gtest() { # config of the library tests
    gtest_binary "host tests [$1]" "$B/test-$1/fxrt_tests" "$B/test-$1/results.xml" "$1"
}

summary() {
    echo
    if [ ${#failures[@]} -gt 0 ]; then
        echo "failed: ${failures[*]}"
    fi
    # the last line is always "N passed, N failed", which CI reads
    [ "$skipped" -eq 0 ] || echo "$skipped skipped (they need the SPD files)"
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}

# A lane: a function run in the background while this shell goes on, with its
# own counts and its lines kept in a file; join_lanes waits for each, prints its
# lines and adds its counts (a lane that dies before the end is a failure).
lane_pids=() lane_names=()
start_lane() { # name, function, arguments...
    local name=$1; shift
    mkdir -p "$B/logs"
    rm -f "$B/logs/lane-$name.counts"
    (
        passed=0 failed=0 skipped=0 failures=()
        "$@"
        printf '%s %s %s\n' "$passed" "$failed" "$skipped" >"$B/logs/lane-$name.failures.tmp"
        [ ${#failures[@]} -eq 0 ] || printf '%s\n' "${failures[@]}" >>"$B/logs/lane-$name.failures.tmp"
        mv "$B/logs/lane-$name.failures.tmp" "$B/logs/lane-$name.counts"
    ) >"$B/logs/lane-$name.out" 2>&1 &
    lane_pids+=($!) lane_names+=("$name")
}
join_lanes() {
    local i name p f s line
    for i in "${!lane_pids[@]}"; do
        name=${lane_names[$i]}
        wait "${lane_pids[$i]}"
        cat "$B/logs/lane-$name.out"
        if [ ! -f "$B/logs/lane-$name.counts" ]; then
            failed=$((failed + 1)); failures+=("lane $name (did not finish)")
            printf 'FAIL  %-52s (log: %s)\n' "lane $name did not finish" "$B/logs/lane-$name.out"
            continue
        fi
        { read -r p f s; while IFS= read -r line; do failures+=("$line"); done; } <"$B/logs/lane-$name.counts"
        passed=$((passed + p)) failed=$((failed + f)) skipped=$((skipped + s))
    done
}

# The steps make check and make test share: building the unit tests of the
# configurations named, running them, and the image tests.
build_unit_tests() {
    local cfg
    for cfg in "$@"; do
        check "build: host tests [$cfg]" make --no-print-directory -j"$jobs" "$B/test-$cfg/fxrt_tests"
    done
}
run_unit_tests() {
    local cfg
    echo "== host tests"
    for cfg in "$@"; do gtest "$cfg"; done
}
build_image_tests() {
    check "build: fxrt, fxrt-float, fxrt-double and the image tests" make --no-print-directory -j"$jobs" image-tests
}
run_image_tests() {
    echo "== the programs, as a user runs them (images read with OpenImageIO)"
    gtest_binary "image tests" "$B/image-tests/fxrt_image_tests" "$B/image-tests/results.xml"
}

if [ $quick = 1 ]; then
    echo "== build"
    build_unit_tests "$@"
    run_unit_tests "$@"
    build_image_tests
    run_image_tests
    summary
    exit
fi

# make test: the host libraries and programs first (what both lanes below use),
# then two lanes at once, one core's work each: lane A the unit tests, the
# sanitized programs and the documents; lane B the programs as a user runs them,
# the compiler checks, the cross builds, fuzzing, the boards and the audit (the
# two take about as long).
# Lane B's lines come after lane A's; the counts are the sum of both.
echo "== build"
check "build: host libraries (fixed, float, double)" make --no-print-directory -j"$jobs" libs
build_image_tests

host_lane() {
    check "check: make help names every target; make builds the four programs" scripts/check_make_help.sh
    build_unit_tests "$@"
    run_unit_tests "$@"

    echo "== the programs again under ASan and UBSan (any report fails)"
    # abort_on_error: a report ends the program by SIGABRT, never with the status 1
    # that ASan and UBSan exit with by default, which is also what a test expects of
    # a bad file or a write error: no test can take a report for the error it
    # provoked (the image tests give a program killed by a signal status 128).  Each
    # runtime reads its own variable: UBSan's reports abort only by UBSAN_OPTIONS.
    # (Checked once each with a one-byte overread and a signed overflow put into
    # fxrt.c: all 13 image tests and the nff2c check failed.)
    local sanitizer_env=(ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
        UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1)
    check "build: fxrt, fxrt-float, fxrt-double, nff2c under ASan/UBSan" make --no-print-directory -j"$jobs" asan-tools
    gtest_binary "image tests under ASan/UBSan" "$B/image-tests/fxrt_image_tests" "$B/image-tests/results-asan.xml" \
        "" "${sanitizer_env[@]}" FXRT_BIN_DIR=$B/asan
    check "check: nff2c under ASan/UBSan: the same tables, rendered as fxrt does" \
        env "${sanitizer_env[@]}" FXRT_BIN_DIR=$B/asan FXRT_NFF2C_SAME_AS=$B \
        FXRT_RENDER_FLAGS="$(make --no-print-directory -s print-asan-flags)" scripts/check_nff2c.sh
    check "check: output files under ASan/UBSan: signals while writing, -o through links" \
        env "${sanitizer_env[@]}" FXRT_BIN_DIR=$B/asan scripts/check_outputs.py --no-memory

    echo "== documentation and promises"
    check "check: docs/ACCURACY.md's accuracy table is the measured one" scripts/readme_table.sh check $B/accuracy.md
    check "check: README's example is the file it names, builds, runs" scripts/check_readme_example.sh
    check "check: examples minimal.c, static_scene.c, test_intersection.c, display_flush.c build, run, test" \
        scripts/check_examples.sh
    check "check: docs/RAY_TREE.md's --ray-tree example is what fxrt prints" scripts/check_readme_ray_tree.sh
    check "check: README and docs: length, links, no commit hashes, options, CLI" scripts/check_docs.sh
    check "check: every file carries the MIT licence (SPDX lines or REUSE.toml)" scripts/check_licence.sh
}

target_lane() {
    run_image_tests
    check "check: nff2c tables of the SPD scenes compile; errors refused" scripts/check_nff2c.sh
    check "check: FXRT_SCENE_IN_FLASH reads scene and library tables only through the accessors (scrambled tables)" \
        scripts/check_flash.sh
    check "check: the sphere test's pretest (FXRT_SPHERE_PRETEST) changes no answer: 1,000,000 random spheres and rays" \
        scripts/check_sphere_pretest.sh
    check "check: output files: signals while writing, -o through links, memory limits" scripts/check_outputs.py
    check "check: --spd ray counts of six SPD scenes match the SPD Readme's" scripts/spd_counts.py check
    check "check: BVH over 500,000 copies of a sphere: work per ray, --no-bvh image" scripts/check_bvh_copies.sh
    check "check: fxrt --format: each display format is the library's conversion of the P6; Bayer bands stack" \
        scripts/check_pixel_formats.sh
    check "make run renders out/whitted.ppm" bash -c 'rm -f out/whitted.ppm && make --no-print-directory run && test -s out/whitted.ppm'

    echo "== the headers and options with gcc and clang, the cross builds"
    check "check: options header refuses bad values (gcc)" env CC=gcc scripts/check_options.sh
    check "check: options header refuses bad values (clang)" env CC=clang scripts/check_options.sh
    check "check: public headers: no internals, each compiles alone (gcc, g++)" scripts/check_public_headers.sh
    check "check: public headers: no internals, each compiles alone (clang)" env CC=clang CXX=clang++ scripts/check_public_headers.sh
    check "check: the public-header check catches each kind of fault" scripts/check_public_headers.sh --self-test
    check "check: gcc and clang at -O0/-O2/-Os render the built-ins to the same bytes" scripts/check_determinism.sh
    check "build: cross objects, M0/M3/M4F/RV32 (-Werror)" make --no-print-directory -j"$jobs" cross-objects
    check "check: Cortex-M0 fixed build has no float/heap" \
        scripts/check_fixed_objects.sh $(find $B/cross/cortex-m0-fixed -name "*.o")
    check "check: render path's stack within FXRT_STACK_BUDGET (M0, M3, RV32), no recursion" \
        scripts/stack_report.sh --check
    check "check: the tiny profile's render path within its FXRT_STACK_BUDGET (2,048 bytes)" \
        scripts/stack_report.sh --check --profile tiny

    echo "== 16-bit int (AVR)"
    check "check: library and scenes compile for the ATmega2560 (16-bit int and size_t), fixed full and tiny profiles, float (-Werror)" \
        scripts/check_int16.sh

    echo "== fuzzing (libFuzzer, ASan, UBSan): a short run of each target"
    check "build: fuzz targets (clang, libFuzzer, ASan, UBSan)" make --no-print-directory -j"$jobs" fuzz-binaries
    check "fuzz: NFF reader, buffer and chunked source agree (200,000 runs)" scripts/fuzz.sh --check 200000 nff
    check "fuzz: scenes render the same with and without the BVH (100,000 runs)" scripts/fuzz.sh --check 100000 render

    echo "== boards (QEMU): the same bits as the desktop"
    check "build: board programs, fixed, float and tiny (M0, M3, M4F, RV32), build/fxrt-tiny" \
        make --no-print-directory -j"$jobs" boards tiny
    local board c cases
    for board in $(make --no-print-directory -s print-boards); do
        check "board: $board kernel digests equal the host's" scripts/board_digest.sh "$board"
        mapfile -t cases < <(scripts/board_test.sh --cases)
        for c in "${cases[@]}"; do
            check "board: $board renders $c as the desktop does" scripts/board_test.sh --one "$board" "$c"
        done
    done
    check "check: without the SPD files the SPD checks skip (exit 77), the rest runs" bash -c '
        empty=$(mktemp -d); trap "rm -rf $empty" EXIT
        FXRT_SPD_DIR=$empty scripts/check_nff2c.sh; [ $? -eq 77 ] || exit 1
        FXRT_SPD_DIR=$empty scripts/spd_counts.py check; [ $? -eq 77 ] || exit 1
        FXRT_SPD_DIR=$empty scripts/board_test.sh --cases | grep -q "^balls_2 " || exit 1
        FXRT_SPD_DIR=$empty scripts/board_test.sh --one microbit "balls_2 64x64 center"; [ $? -eq 77 ]'

    echo "== the Arduino Mega 2560 (qemu-system-avr, 8-bit AVR): the same bits as the desktop"
    check "board: mega2560 renders card, whitted, tiny and balls_1 (nff2c's tables in flash) as the desktop does" \
        scripts/mega2560_test.sh
    check "arduino: make arduino; arduino-builder builds the sketch card (tiny profile, no millis/micros/delay); under QEMU it sends build/fxrt's bytes" \
        scripts/check_arduino.sh run
    check "arduino: the sketch card builds with the full profile (FXRT_ARDUINO_TINY 0 in the configuration header)" \
        scripts/check_arduino.sh full
    check "arduino: the sketch hello_sphere (a scene of its own) builds and under QEMU sends its 30 rows" \
        scripts/check_arduino.sh hello

    echo "== feature switches"
    check "check: each feature switch at 0 refuses its scenes (scene check, NFF line:column) and renders the rest as the full build" \
        scripts/check_features.sh
    echo "== packaging: make install, pkg-config, the man page, make lib"
    check "check: make install's files, pkg-config, man page; card through pkg-config; make lib CPU= CONFIG=" \
        env JOBS="$jobs" scripts/check_install.sh
    echo "== packaging: the amalgamation"
    check "check: amalgamation: dist/ is the sources; card from it alone: same bytes" scripts/check_amalgamation.sh
    echo "== packaging: CMake, toolchain files, ESP-IDF, Zephyr, PlatformIO"
    check "cmake: add_subdirectory consumer renders the card as build/fxrt" scripts/check_cmake.sh subdirectory
    check "cmake: cmake --install, then find_package(fxrt 0.3) consumer, the same card" scripts/check_cmake.sh install
    check "cmake: consumer cross-built with cmake/cortex-m0.cmake, on QEMU, the same card" scripts/check_cmake.sh cross
    check "cmake: ESP-IDF and Zephyr branches (stand-ins) get LIB_SRCS, include dirs, Kconfig defaults" \
        scripts/check_cmake.sh stand-ins
    check "check: library.json and idf_component.yml: version FXRT_VERSION, folders exist" \
        scripts/check_cmake.sh manifests

    echo "== ESP8266 (compile and link only)"
    check "check: ESP8266 (lx106, -mlongcalls, -Werror): library and scenes, full and tiny, no float/heap; an ELF links" \
        scripts/check_esp8266.sh

    echo "== rendering across machines: fxrt --bands, scripts/farm.sh"
    check "check: farm.sh with parallel -j2: 1, 3, 7 bands of whitted and card (corners) join to fxrt's bytes; a failing band leaves no file" \
        scripts/check_farm.sh
    check "check: films: numbered frames, --frame K alone, .y4m 4:2:0 and 4:4:4 read by ffprobe, farm.sh --frames with parallel -j2" \
        scripts/check_film.sh

    echo "== promises"
    if [ -x ../shared/tools/audit ]; then
        check "check: ../shared/tools/audit prints no FAIL" ../shared/tools/audit
    else
        echo "note  ../shared/tools/audit not found next to the project: audit not run"
    fi
}

start_lane target target_lane
echo "== unit tests (the programs, compiler checks, cross builds, fuzzing and boards run beside them)"
host_lane "$@"
join_lanes
summary
