#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the
# main job on its embedded default — `drumseg reproduce`: the paper's four
# cases for a few seconds each, their analysis, every figure and the report —
# writing into out/ (or $1). Rerunning it skips the runs already done.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
build/app/drumseg reproduce --out "$out"
echo "quickstart: open $out/report/report.html (figures in $out/report/figures/)"
