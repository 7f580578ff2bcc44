#!/usr/bin/env bash
# Starts the open long runs in the background, one queue per core, on a copy
# of build/app/drumseg (so that rebuilds do not touch them):
#   core 1: the calibration (data/run_calibration.sh, nice 5);
#   core 2: Fig. 10 on poured beds (data/run_fig10_ensemble.sh), then the
#           ensembles at the paper's grain counts (data/run_ensembles.sh
#           with FILL counts, seeds 1-3), then a second calibration queue
#           beside the first (their locks keep them off the same run), nice 10.
# Each queue skips what is complete in its work folder or committed under
# data/results/, and resumes what was interrupted, so this is the one command
# to go on after a machine lost its /tmp. Logs in LOGDIR/*.log; the
# summaries that commit the results are in each script's header.
#
#   bash data/resume_long_runs.sh [LOGDIR]   (default /tmp/drumseg-queues)
#
# Pause them (e.g. for a benchmark or CI): pkill -STOP -f "$LOGDIR/drumseg simulate"; go on: -CONT.
# Summarise what landed (every summary in one command): bash data/summarise_long_runs.sh.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
logs="${1:-/tmp/drumseg-queues}"
[ -x "$top/build/app/drumseg" ] || { echo "resume_long_runs.sh: build first (no $top/build/app/drumseg)" >&2; exit 2; }
# Two copies would put four runs on two cores (the locks keep them off the same run).
if running=$(pgrep -f 'data/run_(calibration|fig10_ensemble|ensembles)\.sh'); then
  echo "resume_long_runs.sh: queues are running already (pids $(echo $running)); stop them first" >&2
  exit 2
fi
mkdir -p "$logs"
cp "$top/build/app/drumseg" "$logs/drumseg.new" && mv "$logs/drumseg.new" "$logs/drumseg"
export DRUMSEG="$logs/drumseg"
nohup nice -n 5 bash "$top/data/run_calibration.sh" /tmp/drumseg-calibration > "$logs/calibration.log" 2>&1 &
echo "calibration: pid $! (log $logs/calibration.log)"
nohup nice -n 10 bash -c "bash '$top/data/run_fig10_ensemble.sh' /tmp/drumseg-fig10-ensemble; \
  bash '$top/data/run_ensembles.sh' /tmp/drumseg-ensembles-counts . '1 2 3' counts; \
  bash '$top/data/run_calibration.sh' /tmp/drumseg-calibration" > "$logs/fig10_counts.log" 2>&1 &
echo "Fig. 10, then the grain-count ensembles, then the calibration beside the first: pid $! (log $logs/fig10_counts.log)"
