#!/usr/bin/env bash
# Fig. 10 on poured beds, where the transport turns: Q̄(Phi) at mu = 0.28
# from Phi 0.48 (case A, no roll) to 0.95 (case D, clockwise), dense between
# 0.55 and 0.85, on today's defaults (random pour, diameters d (1 +- 0.05),
# mindlin, run.dt = auto) and trajectory format 3 (the wall slip recorded),
# 60 s of vibration each, averages over the last 25 s; one seed. Its runs
# set the drive models (data/drive_models.py) against the transport where
# Eq. 4 and the slip-weighted drive part: Eq. 4 is clockwise above
# Phi* = 0.377, the slip-weighted drive turned between Phi 0.51 and 0.84 in
# data/results/drive_models.
#
#   bash data/run_fig10_poured.sh [WORKDIR]   (default /tmp/drumseg-fig10-poured)
#
# A rerun skips complete runs and resumes interrupted ones (checkpoints every
# 5 min); --jobs 2 uses both cores. About 8-12 min of one core per run.
# Then: for f in WORKDIR/*.h5; do touch "${f%.h5}.done"; done and
# /usr/bin/python3 data/drive_models.py WORKDIR data/results/fig10_poured.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
work="${1:-/tmp/drumseg-fig10-poured}"
"$exe" sweep --out "$work" --mu 0.28 --Phi 0.48,0.55,0.60,0.65,0.70,0.75,0.80,0.85,0.90,0.95 --duration 60 \
  --average-from 35 --jobs 2 --threads 1 --run.dt auto --output.frame_interval 0.05 --output.wall_sample_interval 0 \
  --output.checkpoint_interval 300
