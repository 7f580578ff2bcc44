#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the
# whole test suite (including the tests labelled "slow") through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 900
