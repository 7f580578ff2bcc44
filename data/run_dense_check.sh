#!/usr/bin/env bash
# Eq. 6 resolved in the phase: case A (604 + 604 grains, mu =
# 0.28, seed 1) for 12 s with a frame every T/20, in-situ averages from 5 s,
# then data/dense_phase_check.py over 5-12 s. About 3.5 min of one core;
# the 210 MB trajectory stays in WORKDIR.
#
#   bash data/run_dense_check.sh [WORKDIR]   (default /tmp/drumseg-science)
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
source "$top/data/first_model.sh"
work="${1:-/tmp/drumseg-science}"
mkdir -p "$work/dense"
f="$work/dense/dense048.h5"
[ -e "$f" ] && r=--resume || r=
/usr/bin/python3 -c "import h5py, sys; sys.exit(0 if h5py.File('$f', 'r').attrs.get('complete', 0) == 1 else 1)" 2>/dev/null ||
  "$exe" simulate --case.name dense048 --light.count 604 --heavy.count 604 --run.seed 1 --contact.friction 0.28 \
    --run.duration 12 --output.average_from 5 --output.block_time 1 --output.frame_interval 0.0025 \
    --output.wall_sample_interval 0 --threads 1 "${first_model[@]}" --out "$f" $r
mkdir -p "$top/data/results/science/transport"
PYTHONPATH="$top/build/python" /usr/bin/python3 "$top/data/dense_phase_check.py" "$f" 5 "$top/data/results/science/transport/dense_phase.json"
