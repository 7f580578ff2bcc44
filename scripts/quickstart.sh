#!/usr/bin/env bash
# The README's first command: installs what the drumseg executable needs
# (the "run" set of scripts/install-deps.sh), builds it, and runs the main
# job on its embedded default — `drumseg reproduce`: the paper's four cases
# continued from their developed states in data/states/, side by side, then
# their analysis, every figure and the report — writing into out/ (or $1).
# Rerunning it skips the runs already done.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
bash scripts/install-deps.sh run
# Tests, benchmarks and the Python module are the test command's (scripts/test.sh).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDRUMSEG_BUILD_TESTS=OFF -DDRUMSEG_BUILD_BENCH=OFF \
      -DDRUMSEG_BUILD_PYTHON=OFF >/dev/null
cmake --build build -j2 --target drumseg
build/app/drumseg reproduce --out "$out"
echo "quickstart: open $out/report/report.html (figures in $out/report/figures/)"
