#!/usr/bin/env bash
# Poured against lattice beds: the paper's four cases at mu = 0.28 filled to
# the paper's Phi (case.target_Phi, 1:1, settled Phi within 0.02), 60 s of
# vibration each, on the new defaults of data/cases/*.ini (fill.method =
# pour, diameter_spread = 0.05, contact.tangential = mindlin), three
# independent pours (seeds 1-3) per case; then one lattice bed per case on
# the first runs' model (fill.method = lattice, monodisperse, paper S_t) for
# the same 60 s, so that both fills are compared at the same time. In-situ
# averages from 30 s (the window 30-60 s).
#
# The queue of data/queue.sh: start the script once per free core; a rerun
# skips complete runs and resumes interrupted ones from their checkpoints
# (every 5 min of wall time):
#
#   bash data/run_pour.sh [WORKDIR] [FILTER]   (default /tmp/drumseg-pour)
#
# Then `/usr/bin/python3 data/pour_summary.py WORKDIR data/results/pour/pour.csv`.
# Frames every 0.05 s (one per period), about 0.2 GB per run.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
work="${1:-/tmp/drumseg-pour}"
filter="${2:-.}"
source "$top/data/queue.sh"
source "$top/data/case_ini.sh"
mkdir -p "$work"

lattice_model=(--fill.method lattice --light.diameter_spread 0 --heavy.diameter_spread 0 --contact.tangential paper)

# run NAME CASE SEED [KEYS...]
run() {
  local name=$1 case=$2 seed=$3; shift 3
  [[ "$name" =~ $filter ]] || return 0
  local Phi
  Phi=$(ini_value "$top/data/cases/$case.ini" case.nominal_Phi)
  queue_run "$work" "$name" --config "$top/data/cases/$case.ini" --case.name "$name" --case.target_Phi "$Phi" \
    --run.seed "$seed" --run.dt 1e-5 --run.skin 0.0004 --run.duration 60 --output.frame_interval 0.05 --output.average_from 30 \
    --output.wall_sample_interval 0 --output.checkpoint_interval 300 --threads 1 "$@"
}

for seed in 1 2 3; do
  run A_pour_s$seed phi048_mu028 $seed
  run B_pour_s$seed phi073_mu028 $seed
  run C_pour_s$seed phi087_mu028 $seed
  run D_pour_s$seed phi095_mu028 $seed
done
run A_lattice_s1 phi048_mu028 1 "${lattice_model[@]}"
run B_lattice_s1 phi073_mu028 1 "${lattice_model[@]}"
run C_lattice_s1 phi087_mu028 1 "${lattice_model[@]}"
run D_lattice_s1 phi095_mu028 1 "${lattice_model[@]}"
