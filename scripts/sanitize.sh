#!/usr/bin/env bash
# The sanitizer check of scripts/test.sh: builds everything in BUILD_DIR with
# clang, AddressSanitizer + UndefinedBehaviorSanitizer (float-cast-overflow
# included; -fno-sanitize-recover: the first report fails the test) at -O1
# with asserts on, and the libFuzzer harnesses of fuzz/; then runs the test
# suite except
#  - the tests labelled "slow" (as in `ctest -LE slow`), and
#  - the tests in `heavy` below, which each run a DEM fill or run of a full
#    bed (or LAMMPS, or a report of several runs) for 20-200 s under the
#    sanitizers (1-45 s in the plain build): ~1270 of the ~1430 s the whole
#    fast suite took here under ASan. The code they reach (contacts,
#    neighbour list, integrator, writer, checkpoint, readers, CLI) is run
#    under the sanitizers by the tests kept, on small beds; what they check
#    beyond that (fill tolerances, agreement with LAMMPS, the report's
#    figures) is numbers, checked by the plain build of scripts/test.sh.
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
      -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" -DCMAKE_C_FLAGS_RELEASE="-O1 -g1" \
      -DDRUMSEG_SANITIZE=ON -DDRUMSEG_BUILD_BENCH=OFF -DDRUMSEG_BUILD_PYTHON=OFF >/dev/null
cmake --build "$dir" -j2
heavy='ExportLammps\.|ReportCli\.|^h5md_'
heavy+='|TargetFill\.(RejectsATargetOutsideTheDrum|TargetInAJumpKeepsTheCloserBed|SettledBedIsWithinTolerance)$'
heavy+='|SimulateCli\.(ExtendedRunKeepsTheWallTimeOfEverySegment|ResumeNeverShortensARunAndSaysWhenNothingIsLeft)$'
heavy+='|SimulateCli\.(ShortRunWritesH5mdAndXdmf|NeverOverwritesWithoutForce)$'
heavy+='|Simulation\.(PourAndSettleBuildsReverseBrazilNut|SameInputsGiveBitwiseIdenticalRuns)$'
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$dir" --output-on-failure -j2 --timeout 900 -LE slow -E "$heavy"
