#!/usr/bin/env bash
# The four paper cases (mu = 0.28) for 30 s of vibration each, averaged from
# 10 s on — a first look at the patterns, far shorter than the paper's 30-130 s
# stable times plus 500 periods (drumseg reproduce --full). About 30 minutes on
# 2 idle cores. Keeps the small results (report.md, report.json, PNG figures)
# in data/results/reproduce_30s/; the trajectories stay in the work directory.
#
#   bash data/run_reproduce_30s.sh [WORKDIR]      (default /tmp/drumseg-reproduce-30s)
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
work="${1:-/tmp/drumseg-reproduce-30s}"
"$top/build/app/drumseg" reproduce --out "$work" --duration 30 --average-from 10 | tee "$work.summary.txt"
dest="$top/data/results/reproduce_30s"
mkdir -p "$dest/figures"
cp "$work/report/report.md" "$work/report/report.json" "$dest/"
cp "$work/report/figures/"*.png "$dest/figures/"
cp "$work.summary.txt" "$dest/summary.txt"
echo "results in $dest"
