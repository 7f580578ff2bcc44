#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the
# main job on its embedded default, writing into out/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
mkdir -p "$out"
build/app/drumseg theory --mu 0.28 --gamma 2.4 --plot "$out/fig8b.png" | tee "$out/theory.txt"
build/app/drumseg theory --mu 0.28 --gamma 2.4 --json > "$out/theory.json"
build/app/drumseg simulate --config data/cases/phi048_mu028.ini --duration 0.5 --force --out "$out/phi048_mu028.h5"
echo "quickstart: results in $out/"
