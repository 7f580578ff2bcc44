#!/usr/bin/env bash
# Which drive model predicts the roll: the ensembles' runs (data/run_ensembles.sh)
# continued by 25 s with this drumseg, whose files (trajectory format 3) also
# record how the grains at the wall slip; data/drive_models.py then sets
# Eq. 4, the measured-load drive (Eq. 4's phases and the whole period) and
# the slip-weighted drive beside the transport of each continued run.
#
#   bash data/run_drive_models.sh [ENSEMBLES] [WORKDIR] [SEEDS]
#   (default /tmp/drumseg-ensembles, /tmp/drumseg-drive-models, "1 2")
#
# A run is copied from ENSEMBLES once, then resumed to its end + 25 s (a
# rerun resumes an interrupted one from its checkpoint; a lock file keeps
# two copies of the script, one per core, off the same run). The slip sums
# start with the continuation; the load sums run on from the ensemble's
# window. About 4 min of one core per run of B, C, D, 1.5 min per A.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
ensembles="${1:-/tmp/drumseg-ensembles}"
work="${2:-/tmp/drumseg-drive-models}"
seeds="${3:-1 2}"
mkdir -p "$work"

# continue NAME END: NAME's ensemble run continued to END seconds.
continue_run() {
  local name=$1 end=$2 lock
  [ -e "$work/$name.done" ] && { echo "$name: complete"; return 0; }
  [ -e "$ensembles/$name.h5" ] || { echo "$name: no ensemble run in $ensembles"; return 0; }
  exec {lock}>"$work/$name.lock"
  if ! flock -n "$lock"; then echo "$name: being run by another copy"; exec {lock}>&-; return 0; fi
  [ -e "$work/$name.h5" ] || cp "$ensembles/$name.h5" "$work/$name.h5"
  echo "$name: continue to $end s $(date -u +%FT%TZ)"
  if "$exe" simulate --resume --out "$work/$name.h5" --duration "$end" --quiet >> "$work/$name.log" 2>&1; then
    touch "$work/$name.done"
  else
    echo "$name: failed (see $work/$name.log)"
  fi
  exec {lock}>&-
}

for seed in $seeds; do
  continue_run A_s$seed 80
  continue_run B_s$seed 155
  continue_run C_s$seed 180
  continue_run D_s$seed 180
done
