#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the
# whole test suite (including the tests labelled "slow") through CTest; then
# the sanitizer build of the suite without the slow tests (ASan + UBSan,
# build-asan/, scripts/sanitize.sh) and a 60-second run of each fuzz harness
# (scripts/fuzz.sh). DRUMSEG_PLAIN_ONLY=1 stops after the plain suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Explicit: a build/ configured by scripts/quickstart.sh has them off.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDRUMSEG_BUILD_TESTS=ON -DDRUMSEG_BUILD_BENCH=ON \
      -DDRUMSEG_BUILD_PYTHON=ON >/dev/null
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 900
[ "${DRUMSEG_PLAIN_ONLY:-0}" = 1 ] && exit 0
bash scripts/sanitize.sh build-asan
bash scripts/fuzz.sh 60 build-asan
