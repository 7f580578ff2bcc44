#!/usr/bin/env bash
# The sanitizer check of scripts/test.sh: builds everything in BUILD_DIR with
# clang, AddressSanitizer + UndefinedBehaviorSanitizer (float-cast-overflow
# included; -fno-sanitize-recover: the first report fails the test) at -O2
# with asserts on and Eigen's small functions forced inline (CMakeLists.txt:
# the DEM runs about twice as fast as at -O1, every check kept), and the
# libFuzzer harnesses of fuzz/; then runs the whole test suite but the tests
# labelled "slow" (as in `ctest -LE slow`), which run in the plain build only.
# Without clang it falls back to GCC (no fuzzers). Usage:
#   scripts/sanitize.sh [BUILD_DIR]      (default build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
compilers=()
if command -v clang++ >/dev/null && command -v clang >/dev/null; then
  compilers=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$dir" "${compilers[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS_RELEASE="-O2 -g1" -DCMAKE_C_FLAGS_RELEASE="-O2 -g1" \
      -DDRUMSEG_SANITIZE=ON -DDRUMSEG_BUILD_BENCH=OFF -DDRUMSEG_BUILD_PYTHON=OFF >/dev/null
cmake --build "$dir" -j2
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$dir" --output-on-failure -j2 --timeout 900 -LE slow
