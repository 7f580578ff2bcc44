#!/usr/bin/env bash
# Two builds of bench/analysis_throughput, alternating, in one invocation, on
# the same files (a 2400-grain, 2400-frame gzip dump: a 30 s run's size).
#   bash bench/run_gzip_pair.sh BEFORE_EXE AFTER_EXE [ROUNDS] [DIR]
# (e.g. a `git archive` build of the older commit's bench, then build/bench/analysis_throughput)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: run_gzip_pair.sh BEFORE_EXE AFTER_EXE [ROUNDS] [DIR]" >&2; exit 2; }
rounds=${3:-2}
dir=${4:-/tmp/perfbench}
for r in $(seq "$rounds"); do
  for exe in "$1" "$2"; do
    echo "== $exe round $r $(date +%T) load $(cut -d' ' -f1 /proc/loadavg)"
    "$exe" 2400 10 2400 "$dir"
  done
done
