#!/usr/bin/env bash
# The paper's four cases at mu = 0.28 on the named Q̄ estimators and the
# blocking-scan errors: each run to the paper's stable time plus 25 s (500
# periods) of averaging, A 55 s, B 130 s, C 155 s, D 155 s; two fills, the
# paper's Phi (case.target_Phi, 1:1, settled Phi within 0.02) and the paper's
# grain counts (data/cases/*.ini); seeds 1 and 2 (A: seed 1). Everything else
# is the default of shared/reference/parameters.md (d = 4 mm).
#
# One run at a time, one thread each, in the order of the queue below: the
# discriminating cases first. Start the script once per free core: a run
# being made by another copy is skipped (a lock file beside it). A rerun
# skips the complete runs and resumes an interrupted one from its last
# checkpoint (written every 5 min of wall time), so the script can be killed
# and restarted at any moment:
#
#   bash data/run_cases.sh [WORKDIR] [FILTER]   (default /tmp/drumseg-cases;
#                                                FILTER: a regex on run names)
#   SET="4.2 0.1 0.9 1e7 1e-5" bash data/run_cases.sh WORKDIR [FILTER]
#       the same queue with one material set of the calibration screen
#       (data/calibration_screen.sh: d [mm], grain-plate friction, e, E [Pa],
#       dt [s]); its runs are named B_target_s1_d4.2_pf0.1_e0.9_E1e7 etc.
#
# Then `bash data/summarise_cases.sh WORKDIR` writes the small results under
# data/results/cases/. Frames every 0.05 s (one per period, all at one phase:
# the transport pairs frames one period apart; the Eulerian estimates come
# from the in-situ accumulators), 0.1-0.4 GB per run.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
work="${1:-/tmp/drumseg-cases}"
filter="${2:-.}"
source "$top/data/queue.sh"
source "$top/data/case_ini.sh"
source "$top/data/first_model.sh"
mkdir -p "$work"
set_args=(); set_tag=""
if [ -n "${SET:-}" ]; then
  read -r d pf e E dt <<<"$SET"
  [ -n "$dt" ] || { echo "SET must be \"d[mm] plate_friction restitution youngs[Pa] dt[s]\", got \"$SET\"" >&2; exit 2; }
  dm=$("$queue_py" -c "print($d / 1000)")
  set_args=(--light.diameter "$dm" --heavy.diameter "$dm" --contact.plate_friction "$pf" --contact.restitution "$e"
            --light.youngs "$E" --heavy.youngs "$E" --wall.youngs "$E" --run.dt "$dt")
  set_tag="_d${d}_pf${pf}_e${e}_E${E}"
fi

# run NAME CASE FILL SEED DURATION: FILL is "target" or "counts".
run() {
  local name=$1$set_tag case=$2 fill=$3 seed=$4 duration=$5
  [[ "$name" =~ $filter ]] || return 0
  local args=(--config "$top/data/cases/$case.ini" --case.name "$name" --run.seed "$seed" --run.duration "$duration"
              --output.frame_interval 0.05 --output.average_from 2 --output.wall_sample_interval 0
              --output.checkpoint_interval 300 --threads 1 "${set_args[@]}" "${first_model[@]}")
  if [ "$fill" = target ]; then
    local Phi
    Phi=$(ini_value "$top/data/cases/$case.ini" case.nominal_Phi)
    args+=(--case.target_Phi "$Phi")
  fi
  queue_run "$work" "$name" "${args[@]}"
}

# The queue: B and D (the cases the defaults did not reproduce) first.
run B_target_s1 phi073_mu028 target 1 130
run D_target_s1 phi095_mu028 target 1 155
run B_counts_s1 phi073_mu028 counts 1 130
run D_counts_s1 phi095_mu028 counts 1 155
run A_target_s1 phi048_mu028 target 1 55
run C_target_s1 phi087_mu028 target 1 155
run A_counts_s1 phi048_mu028 counts 1 55
run C_counts_s1 phi087_mu028 counts 1 155
run B_target_s2 phi073_mu028 target 2 130
run D_target_s2 phi095_mu028 target 2 155
run C_target_s2 phi087_mu028 target 2 155
run B_counts_s2 phi073_mu028 counts 2 130
run D_counts_s2 phi095_mu028 counts 2 155
run C_counts_s2 phi087_mu028 counts 2 155
