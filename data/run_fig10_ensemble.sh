#!/usr/bin/env bash
# Fig. 10 on poured beds with two pours per point: Q̄(Phi) at mu = 0.28 and
# 0.1 at twelve target Phi from 0.30 (below Eq. 4's Phi* = 0.377 at mu =
# 0.28) to 0.95, on today's defaults (random pour, diameters d (1 +- 0.05),
# mindlin, run.dt = auto), 60 s of vibration each, averages over the last
# 25 s, seeds 1 and 2 (an independent pour each). The runs come from
# `drumseg sweep --emit-jobs`, one workdir per seed (WORKDIR/s1, WORKDIR/s2),
# seed 1 whole before seed 2, so that every finished seed is a whole figure.
#
# A queue like data/queue.sh's: start the script once per free core; a run
# being made by another copy is skipped, a complete one is skipped, an
# interrupted one resumes from its checkpoint (every 5 min), one whose row is
# committed in data/results/fig10_ensemble/runs.csv is not made again:
#
#   bash data/run_fig10_ensemble.sh [WORKDIR] [FILTER] [SEEDS]   (default /tmp/drumseg-fig10-ensemble, ., "1 2")
#
# About 3-10 min of one core per run (the fuller drums the longer), 48 runs.
# Frames every 0.05 s, ~0.1-0.2 GB per run.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
work="${1:-/tmp/drumseg-fig10-ensemble}"
filter="${2:-.}"
seeds="${3:-1 2}"
source "$top/data/queue.sh"

for seed in $seeds; do
  dir="$work/s$seed"
  mkdir -p "$dir"
  jobs=$("$exe" sweep --out "$dir" --mu 0.28,0.1 --Phi 0.30,0.40,0.48,0.55,0.60,0.65,0.70,0.75,0.80,0.85,0.90,0.95 \
    --duration 60 --average-from 35 --threads 1 --run.dt auto --run.seed "$seed" --output.frame_interval 0.05 \
    --output.wall_sample_interval 0 --output.checkpoint_interval 300 --emit-jobs) || exit 1
  QUEUE_SKIP=$("$queue_py" "$top/data/committed_runs.py" fig10 "s$seed") || exit 1
  queue_jobs "$dir" "$filter" <<<"$jobs"
done
