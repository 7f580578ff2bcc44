#!/usr/bin/env bash
# The verdict's ensembles: the paper's four cases at mu = 0.28, filled to the
# paper's Phi (case.target_Phi, 1:1, settled Phi within 0.02), on the
# defaults of data/cases/*.ini (random pour, diameters d (1 +- 0.05),
# mindlin) and run.dt = auto, five independent pours (seeds 1-5) each, to
# the paper's stable time plus 25 s: A 30 + 25 s, B 105 + 25 s, C and D
# 130 + 25 s; the in-situ averages over that last window. The runs go seed
# by seed (all four cases of a seed, then the next), so that every finished
# seed is a complete set.
#
# The queue of data/queue.sh: start the script once per free core; a rerun
# skips complete runs and resumes interrupted ones from their checkpoints
# (every 5 min of wall time):
#
#   bash data/run_ensembles.sh [WORKDIR] [FILTER] [SEEDS] [FILL]   (default /tmp/drumseg-ensembles, ., "1 2 3 4 5", phi)
#
# FILL phi: filled to the paper's Phi (above); counts: the paper's grain
# counts as the case files hold them (600 / 850 / 1100 / 1200 per species),
# which settle to another Phi here: the two fills are not the same bed.
#
# Then `/usr/bin/python3 data/ensemble_summary.py WORKDIR data/results/ensembles`
# (counts: data/results/ensembles_counts, e.g. WORKDIR /tmp/drumseg-ensembles-counts, SEEDS "1 2 3").
# Frames every 0.05 s (one per period), 0.2 GB per minute of vibration.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
work="${1:-/tmp/drumseg-ensembles}"
filter="${2:-.}"
seeds="${3:-1 2 3 4 5}"
fill="${4:-phi}"
[[ "$fill" =~ ^(phi|counts)$ ]] || { echo "run_ensembles.sh: FILL = $fill; allowed: phi, counts" >&2; exit 2; }
source "$top/data/queue.sh"
source "$top/data/case_ini.sh"
mkdir -p "$work"

# run NAME CASE SEED FROM [KEYS...]: vibration to FROM + 25 s, averages from FROM
run() {
  local name=$1 case=$2 seed=$3 from=$4; shift 4
  [[ "$name" =~ $filter ]] || return 0
  local target=()
  [ "$fill" = phi ] && target=(--case.target_Phi "$(ini_value "$top/data/cases/$case.ini" case.nominal_Phi)")
  queue_run "$work" "$name" --config "$top/data/cases/$case.ini" --case.name "$name" "${target[@]}" \
    --run.seed "$seed" --run.dt auto --run.duration $((from + 25)) --output.frame_interval 0.05 \
    --output.average_from "$from" --output.wall_sample_interval 0 --output.checkpoint_interval 300 --threads 1 "$@"
}

for seed in $seeds; do
  run A_s$seed phi048_mu028 $seed 30
  run B_s$seed phi073_mu028 $seed 105
  run C_s$seed phi087_mu028 $seed 130
  run D_s$seed phi095_mu028 $seed 130
done
