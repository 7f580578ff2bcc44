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
#   bash data/run_ensembles.sh [WORKDIR] [FILTER] [SEEDS] [FILL] [SET]   (default ., "1 2 3 4 5", phi, none)
#
# WORKDIR: default /tmp/drumseg-ensembles, with -counts and -SET appended for
# those (the runs are named A_s1 ... in each: one WORKDIR, and one OUTDIR of
# data/ensemble_summary.py, per kind of ensemble: data/results/ensembles,
# with _counts and _SET appended). A pour whose record is committed in that
# OUTDIR is not made again.
#
# FILL phi: filled to the paper's Phi (above); counts: the paper's grain
# counts as the case files hold them (600 / 850 / 1100 / 1200 per species),
# which settle to another Phi here: the two fills are not the same bed.
# SET: a parameter set of the calibration's design (set01 .. set24 of
# data/results/calibration/lhs/design.txt), its keys on top of each case's
# file, the rim kept at the case's mu (a full ensemble of one of the best
# sets).
#
# Then `/usr/bin/python3 data/ensemble_summary.py WORKDIR OUTDIR` (above; counts:
# WORKDIR /tmp/drumseg-ensembles-counts, OUTDIR data/results/ensembles_counts, SEEDS "1 2 3").
# Frames every 0.05 s (one per period), 0.2 GB per minute of vibration.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
filter="${2:-.}"
seeds="${3:-1 2 3 4 5}"
fill="${4:-phi}"
[[ "$fill" =~ ^(phi|counts)$ ]] || { echo "run_ensembles.sh: FILL = $fill; allowed: phi, counts" >&2; exit 2; }
set_name="${5:-}"
default_work=/tmp/drumseg-ensembles results=data/results/ensembles
[ "$fill" = counts ] && default_work+=-counts results+=_counts
[ -n "$set_name" ] && default_work+=-$set_name results+=_$set_name
work="${1:-$default_work}"
source "$top/data/queue.sh"
source "$top/data/case_ini.sh"
set_keys=()
if [ -n "$set_name" ]; then
  design="$top/data/results/calibration/lhs/design.txt"
  line=""
  [[ "$set_name" =~ ^set[0-9]+$ ]] && line=$(grep -v -e '^#' -e '^[[:space:]]*$' "$design" | sed -n "$((10#${set_name#set}))p")
  [ -n "$line" ] || { echo "run_ensembles.sh: SET = $set_name; allowed: set01 .. set$(grep -vc -e '^#' -e '^[[:space:]]*$' "$design") of $design" >&2; exit 2; }
  for kv in $line; do set_keys+=("--${kv%%=*}" "${kv#*=}"); done
fi
mkdir -p "$work"
# Pours whose records are committed in the summary's folder are not made again.
QUEUE_SKIP=$("$queue_py" "$top/data/committed_runs.py" ensembles "$top/$results") || exit 1

# run NAME CASE SEED FROM [KEYS...]: vibration to FROM + 25 s, averages from FROM
run() {
  local name=$1 case=$2 seed=$3 from=$4; shift 4
  [[ "$name" =~ $filter ]] || return 0
  local ini="$top/data/cases/$case.ini" target=() rim=()
  [ "$fill" = phi ] && target=(--case.target_Phi "$(ini_value "$ini" case.nominal_Phi)")
  # A set's grain friction is its own; the rim keeps the case's mu.
  [ -n "$set_name" ] && rim=(--contact.wall_friction "$(ini_value "$ini" contact.friction)")
  queue_run "$work" "$name" --config "$ini" --case.name "$name" "${target[@]}" "${set_keys[@]}" "${rim[@]}" \
    --run.seed "$seed" --run.dt auto --run.duration $((from + 25)) --output.frame_interval 0.05 \
    --output.average_from "$from" --output.wall_sample_interval 0 --output.checkpoint_interval 300 --threads 1 "$@"
}

for seed in $seeds; do
  run A_s$seed phi048_mu028 $seed 30
  run B_s$seed phi073_mu028 $seed 105
  run C_s$seed phi087_mu028 $seed 130
  run D_s$seed phi095_mu028 $seed 130
done
