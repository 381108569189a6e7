#!/usr/bin/env bash
# Set-up, build and run lfrc on a fresh Debian machine.
#   ./run.sh demo   install what is missing, build, compare every method on examples/hecker_rcam_a29.json
#                   and write the best LFR as .m and .mat with a plot (build/demo/)
#   ./run.sh test   install what is missing, build, run the whole test suite
#   ./run.sh bench  install what is missing, build, print the benchmark figures
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(g++ cmake make pkg-config libginac-dev libcln-dev libeigen3-dev liblapack-dev catch2 nlohmann-json3-dev libcli11-dev
    libopenmpi-dev openmpi-bin
    libmatio-dev libgraphviz-dev graphviz libcairo2-dev pybind11-dev python3-dev python3-numpy)
# What the tests need besides: the format check, clang with libFuzzer for the reader's fuzzer, and
# what reads the exports: Octave runs the .m scripts, SciPy reads the MAT-files.
TEST_PACKAGES=(clang-format clang libclang-rt-14-dev octave octave-control python3-scipy)
# Debian's Python, the one its numpy, scipy and pybind11 packages belong to (not a pyenv on PATH).
PYTHON=/usr/bin/python3

install_missing() {
    local missing=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo=sudo
    echo "run.sh: installing ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
}

build() {
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE="$PYTHON" >/dev/null
    cmake --build build -j"$(nproc)"
}

# The installed package must serve an outside project: install into build/prefix, build
# examples/consumer against it with find_package(lfrc), run it; and compile the same program
# with the pkg-config file.
check_install() {
    local prefix="$PWD/build/prefix"
    rm -rf "$prefix" build/consumer
    cmake --install build --prefix "$prefix" >/dev/null
    cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/consumer -j"$(nproc)" >/dev/null
    ./build/consumer/readme_demo
    PKG_CONFIG_PATH="$prefix/lib/pkgconfig" g++ -o build/consumer/readme_demo_pc examples/readme_demo.cpp \
        $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs lfrc)
    ./build/consumer/readme_demo_pc
    "$prefix/bin/lfrc" --version
    PYTHONPATH="$prefix/lib/python3/dist-packages" "$PYTHON" -c \
        'import lfrc; r = lfrc.realize(lfrc.read_model("examples/hecker_ex3_4.json"), method="horner"); print("python: lfrc.realize order", r.order)'
    echo "run.sh: the installed package builds and runs an outside project (find_package and pkg-config) and Python imports it"
}

# The whole suite once more under AddressSanitizer and UndefinedBehaviorSanitizer.
check_sanitizers() {
    # -O1 without debug information (build type None): the build takes minutes, not a quarter hour.
    cmake -S . -B build/sanitize -DLFRC_SANITIZE=ON -DCMAKE_BUILD_TYPE=None >/dev/null
    cmake --build build/sanitize -j"$(nproc)" >/dev/null
    # The suites that run the program hundreds of times (conformance, determinism across workers)
    # or the LHT on the large benchmark models, and every example through the pipeline raw and
    # normalized (142 s), take 10 minutes under the sanitizers and add no code path: the plain run
    # covers them. The mpirun test runs in the plain run only: under the
    # sanitizers it would check Open MPI's runtime, not lfrc's code (whose paths it shares with the
    # single-process searches). The Ctrl-C test on rows outside any search waits for the table's last
    # rows (40 s under the sanitizers) to test the parent's handling of its workers, as the plain run does.
    # print_suppressions=0: LeakSanitizer's summary of the suppressions used would land in the middle
    # of a program's captured output (it writes at exit, between the flushes of stdout).
    (cd build/sanitize && LSAN_OPTIONS="suppressions=$PWD/../../tests/fuzz/lsan.supp:print_suppressions=0" \
        UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ctest --output-on-failure -j"$(nproc)" \
        -E "every method conforms on every example|give the same bytes on every run and for any number of workers|LHT on the benchmark models|every matrix example realizes and verifies|mpirun -np 2|Ctrl-C in compare is prompt when a row has no search to stop")
    echo "run.sh: the test suite passes under AddressSanitizer and UndefinedBehaviorSanitizer"
}

# The readers fuzzed by libFuzzer for a fixed number of inputs, seeded with examples/ (model reader)
# and tests/fuzz/seeds (expression reader); a crash, a hang, a leak or a sanitizer report fails.
FUZZ_RUNS=${FUZZ_RUNS:-200000}
MODEL_FUZZ_SECONDS=${MODEL_FUZZ_SECONDS:-150}
fuzz_readers() {
    CXX=clang++ cmake -S . -B build/fuzz -DLFRC_FUZZ=ON -DLFRC_TESTS=OFF -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/fuzz -j"$(nproc)" --target lfrc-fuzz-reader >/dev/null
    local corpus=build/fuzz/corpus
    rm -rf "$corpus" && mkdir -p "$corpus"
    for f in examples/*.json examples/systems/*.json; do { printf '\001'; cat "$f"; } >"$corpus/$(basename "$f")"; done
    for f in tests/fuzz/seeds/*; do { printf '\000'; cat "$f"; } >"$corpus/$(basename "$f")"; done
    LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0" ./build/fuzz/lfrc-fuzz-reader -runs="$FUZZ_RUNS" \
        -max_len=4096 -timeout=10 -rss_limit_mb=2048 -artifact_prefix=build/fuzz/ "$corpus" 2>build/fuzz/log ||
        { tail -40 build/fuzz/log; return 1; }
    grep -E "^Done" build/fuzz/log
    echo "run.sh: $FUZZ_RUNS fuzzed inputs to the readers, no crash, hang, leak or sanitizer report"
    # The export writers, seeded with hostile names (quotes, newlines, %, control bytes, bad UTF-8).
    cmake --build build/fuzz -j"$(nproc)" --target lfrc-fuzz-export >/dev/null
    local names=build/fuzz/names
    rm -rf "$names" && mkdir -p "$names"
    printf 'demo\ndisp("INJECTED")\n%%' >"$names/newline"
    printf "it's ; < & > \\N \001 \377 \316\261" >"$names/mixed"
    LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0" ./build/fuzz/lfrc-fuzz-export \
        -runs="$FUZZ_RUNS" -max_len=256 -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix=build/fuzz/export- "$names" 2>build/fuzz/export.log ||
        { tail -40 build/fuzz/export.log; return 1; }
    grep -E "^Done" build/fuzz/export.log
    echo "run.sh: $FUZZ_RUNS fuzzed names to the export writers, no code, control character or sanitizer report"
    # The C++ Model builders: programs of builder calls from an empty corpus (-len_control=0: long
    # programs from the start), then the checks a realization starts with and the linearization.
    # Its programs reach the symbolic work (about 160 a second, not thousands): a time budget.
    cmake --build build/fuzz -j"$(nproc)" --target lfrc-fuzz-model >/dev/null
    local programs=build/fuzz/programs
    rm -rf "$programs" && mkdir -p "$programs"
    LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0" ./build/fuzz/lfrc-fuzz-model \
        -max_total_time="$MODEL_FUZZ_SECONDS" -max_len=512 -len_control=0 -timeout=10 -rss_limit_mb=3072 \
        -artifact_prefix=build/fuzz/model- "$programs" 2>build/fuzz/model.log ||
        { tail -40 build/fuzz/model.log; return 1; }
    grep -E "^Done" build/fuzz/model.log
    echo "run.sh: $(grep -oE '^Done [0-9]+' build/fuzz/model.log | cut -d' ' -f2) fuzzed programs of Model builder calls in $MODEL_FUZZ_SECONDS s, no exception but lfrc's, no half-built model, no sanitizer report"
}

# The sources follow .clang-format.
check_format() {
    find cas reduce realize tests examples -name '*.cpp' -o -name '*.hpp' | sort | xargs clang-format --dry-run --Werror
    echo "run.sh: the sources follow .clang-format"
}

case "${1:-demo}" in
    demo)
        install_missing "${PACKAGES[@]}"
        build
        # Every method on the RCAM model (Table 5.8 of Hecker's thesis), the best row marked; the best
        # LFR (normalized, n-D reduced) written for MATLAB/Octave and as a MAT-file, the orders drawn.
        mkdir -p build/demo
        ./build/lfrc compare examples/hecker_rcam_a29.json -o build/demo/a29_best.m -o build/demo/a29_best.mat \
            --plot build/demo/a29_compare.svg --tree build/demo/a29_best_tree.svg
        echo "run.sh: in MATLAB or Octave, run('build/demo/a29_best.m') defines M, blocks and Fu; build/demo/a29_best.mat holds the same"
        ;;
    test)
        install_missing "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
        build
        check_format
        (cd build && LFRC_REQUIRE_INTEROP=1 ctest --output-on-failure -j"$(nproc)")
        check_install
        check_sanitizers
        fuzz_readers
        ;;
    bench)
        install_missing "${PACKAGES[@]}"
        build
        ./build/lfrc-bench
        ;;
    *)
        echo "usage: ./run.sh demo|test|bench" >&2
        exit 2
        ;;
esac
