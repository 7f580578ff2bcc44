#!/usr/bin/env bash
# The newest checkpoint of each run of data/run_cases.sh (the first bed
# model) as a small state file under data/states/first_model/ (complete
# runs) or its in_progress/ (runs still going or interrupted: a later run, here or on another machine, goes
# on from them with `drumseg simulate --from-state`). Safe while the runs write:
# their files are opened without HDF5 file locking, and the checkpoint read
# is the newest one sealed on disk. WORKDIR/COMMIT, when present, names the
# commit of the drumseg binary that made the runs.
#
#   bash data/ship_states.sh [WORKDIR]     (default /tmp/drumseg-cases)
#   STATES=DIR bash data/ship_states.sh WORKDIR   (another folder, e.g. one
#        per calibration set: `drumseg reproduce` looks in data/states/ only,
#        which holds the poured beds of the ensembles, data/states/README.md)
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
work="${1:-/tmp/drumseg-cases}"
py=/usr/bin/python3
commit=$(git -C "$top" rev-parse --short HEAD)
export HDF5_USE_FILE_LOCKING=FALSE
states="${STATES:-$top/data/states/first_model}"
mkdir -p "$states/in_progress"
for run in "$work"/*.h5; do
  [ -e "$run" ] || continue
  name=$(basename "$run" .h5)
  done=$("$py" -c 'import h5py, sys; print(int(h5py.File(sys.argv[1], "r").attrs.get("complete", 0)))' "$run")
  if [ "$done" = 1 ]; then dest="$states/$name.h5"; rm -f "$states/in_progress/$name.h5"
  else dest="$states/in_progress/$name.h5"; fi
  "$exe" state "$run" --out "$dest" --force \
    --made-by "bash data/run_cases.sh (drumseg $(cat "$work/COMMIT" 2>/dev/null || echo "$commit")), run $name"
done
# index.csv: one line per state (its time and the run's end time).
"$py" "$top/data/states_index.py" "$states" > "$states/index.csv"
cat "$states/index.csv"
