#!/usr/bin/env bash
# Set-up, build and run lfrc on a fresh Debian machine.
#   ./run.sh demo   install what is missing, build, realize examples/hecker_rcam_a29.json
#   ./run.sh test   install what is missing, build, run the whole test suite
#   ./run.sh bench  install what is missing, build, print the benchmark figures
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(g++ cmake make pkg-config libginac-dev libcln-dev libeigen3-dev catch2 nlohmann-json3-dev libcli11-dev clang-format)

install_missing() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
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
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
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
    echo "run.sh: the installed package builds and runs an outside project (find_package and pkg-config)"
}

# The sources follow .clang-format.
check_format() {
    find cas reduce realize tests examples -name '*.cpp' -o -name '*.hpp' | sort | xargs clang-format --dry-run --Werror
    echo "run.sh: the sources follow .clang-format"
}

case "${1:-demo}" in
    demo)
        install_missing
        build
        ./build/lfrc realize examples/hecker_rcam_a29.json --normalize
        ;;
    test)
        install_missing
        build
        check_format
        (cd build && ctest --output-on-failure -j"$(nproc)")
        check_install
        ;;
    bench)
        install_missing
        build
        ./build/lfrc-bench
        ;;
    *)
        echo "usage: ./run.sh demo|test|bench" >&2
        exit 2
        ;;
esac
