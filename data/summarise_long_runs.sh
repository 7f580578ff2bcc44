#!/usr/bin/env bash
# Remakes every committed summary of the long runs (data/resume_long_runs.sh)
# from the work folders this machine holds, in one command: the calibration
# and the drive models' totals, Fig. 10 on poured beds, the ensembles (at the
# paper's Phi, at its grain counts, and of any design set). Each summary keeps
# the committed rows of runs it does not find (data/kept_rows.py), and a
# work folder that is not here is skipped: its committed summary stands.
#
#   bash data/summarise_long_runs.sh [ROOT]   (default /tmp: ROOT/drumseg-calibration, ...)
#
# DRUMSEG: the drumseg that analyses (default: the queues' copy in
# ROOT/drumseg-queues/drumseg, else build/app/drumseg). Then commit
# data/results/ and update the numbers README.md quotes from them.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
root="${1:-/tmp}"
py=/usr/bin/python3
if [ -z "${DRUMSEG:-}" ]; then
  DRUMSEG="$root/drumseg-queues/drumseg"
  [ -x "$DRUMSEG" ] || DRUMSEG="$top/build/app/drumseg"
fi
export DRUMSEG
[ -x "$DRUMSEG" ] || { echo "summarise_long_runs.sh: no drumseg at $DRUMSEG (build first, or set DRUMSEG)" >&2; exit 2; }
status=0 made=0
summary() {  # summary WORKDIR SCRIPT [OUTDIR]
  local work=$1 script=$2
  shift 2
  [ -d "$work" ] || { echo "skipped: $work (not on this machine; its committed summary stands)"; return 0; }
  echo "== $script $work $*"
  if "$py" "$top/data/$script" "$work" "$@" > /dev/null; then made=$((made + 1)); else status=1; fi
}
summary "$root/drumseg-calibration" calibration_summary.py
[ -d "$root/drumseg-calibration" ] && { "$py" "$top/data/drive_model_totals.py" > /dev/null || status=1; }
summary "$root/drumseg-fig10-ensemble" fig10_ensemble_summary.py
summary "$root/drumseg-ensembles" ensemble_summary.py "$top/data/results/ensembles"
summary "$root/drumseg-ensembles-counts" ensemble_summary.py "$top/data/results/ensembles_counts"
for work in "$root"/drumseg-ensembles-set[0-9]*; do
  [ -d "$work" ] && summary "$work" ensemble_summary.py "$top/data/results/ensembles_${work##*-}"
done
echo "summarise_long_runs.sh: $made summaries remade$([ $status = 0 ] || echo ', some failed (above)')"
exit $status
