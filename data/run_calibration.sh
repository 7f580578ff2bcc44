#!/usr/bin/env bash
# The calibration that can say "none": every set of the Latin-hypercube
# design (data/results/calibration/lhs/design.txt, made by
# data/calibration_design.py) on the paper's four cases at the paper's mu =
# 0.28 on the rim, filled to the paper's Phi (0.48, 0.73, 0.87, 0.95), from
# random pours (seed 1), 40 s of vibration each, the in-situ averages over
# the last 25 s (from 15 s). The runs come from `drumseg sweep --sets
# --emit-jobs` in design order, all four cases of a set before the next, so
# that every finished set is complete.
#
# A queue like data/queue.sh's: start the script once per free core; a run
# being made by another copy is skipped (a lock beside it), a complete one is
# skipped, an interrupted one resumes from its checkpoint (every 5 min), and
# one whose row is committed in lhs/outcomes.csv is not made again:
#
#   bash data/run_calibration.sh [WORKDIR] [FILTER]   (default /tmp/drumseg-calibration, .)
#
# Then `/usr/bin/python3 data/calibration_summary.py WORKDIR data/results/calibration/lhs`.
# Frames every 0.05 s (one per period), ~0.13 GB per run.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
work="${1:-/tmp/drumseg-calibration}"
filter="${2:-.}"
source "$top/data/queue.sh"
mkdir -p "$work"

# The base: the cases' ini (its grain counts are replaced by the fill to each Phi).
jobs=$("$exe" sweep --config "$top/data/cases/phi048_mu028.ini" --Phi 0.48,0.73,0.87,0.95 --mu 0.28 --sets "$top/data/results/calibration/lhs/design.txt" \
  --duration 40 --average-from 15 --run.dt auto --run.seed 1 --output.frame_interval 0.05 \
  --output.checkpoint_interval 300 --threads 1 --emit-jobs --out "$work") || exit 1

QUEUE_SKIP=$("$queue_py" "$top/data/committed_runs.py" calibration) || exit 1
queue_jobs "$work" "$filter" <<<"$jobs"
