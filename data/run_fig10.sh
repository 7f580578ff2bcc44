#!/usr/bin/env bash
# Fig. 10 on the named estimators: Q̄(Phi) at mu = 0.28 (12 Phi, dense around
# Eq. 4's Phi* = 0.377) and mu = 0.1 (10 Phi; its Phi* = 0.150 is a bed 1.35
# grains high, below every fill), each run filled to its target Phi at 1:1,
# 20 s of vibration, one frame per period, in-situ averages from 2 s; then one
# report of all runs (Fig. 10 with the transport and the eulerian-lab Q̄ on
# the same axes, the zero crossings against Phi*).
#
#   bash data/run_fig10.sh [WORKDIR] [MU]     run or resume (MU: 0.28 or 0.1;
#                                             start one copy per mu and core)
#   bash data/run_fig10.sh --summarise [WORKDIR]
# (default WORKDIR /tmp/drumseg-fig10). Writes data/results/fig10/.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
source "$top/data/first_model.sh"
summarise=0
[ "${1:-}" = --summarise ] && { summarise=1; shift; }
work="${1:-/tmp/drumseg-fig10}"
declare -A phis=([0.28]="0.26,0.30,0.34,0.38,0.43,0.48,0.55,0.64,0.73,0.81,0.87,0.95"
                 [0.1]="0.30,0.38,0.43,0.48,0.55,0.64,0.73,0.81,0.87,0.95")
if [ $summarise = 0 ]; then
  for mu in ${2:-0.28 0.1}; do
    "$exe" sweep --out "$work/mu$mu" --mu "$mu" --Phi "${phis[$mu]}" --duration 20 --average-from 2 --jobs 1 \
      --threads 1 --output.frame_interval 0.05 --output.wall_sample_interval 0 --output.checkpoint_interval 300 "${first_model[@]}"
  done
  exit 0
fi
out="$top/data/results/fig10"
mkdir -p "$out"
export HDF5_USE_FILE_LOCKING=FALSE
"$exe" report "$work"/mu*/*.h5 --out "$out/report" --force --quiet --no-animation
rm -f "$out/report/figures/"*.svg
for d in "$work"/mu*/; do [ -e "$d/sweep.json" ] && cp "$d/sweep.json" "$out/sweep_$(basename "$d").json"; done
