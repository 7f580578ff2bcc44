#!/usr/bin/env bash
# The small results of the runs of data/run_cases.sh, under
# data/results/cases/: per run `drumseg classify --json` (the label, the three
# Q̄ with their blocking-scan errors, the wall drive per grain against Eq. 4)
# and the fill log; for the complete runs one report (report.md, report.json,
# figures/) and its verdict table (verdict.md, data/verdict_table.py).
# Runs still going go to data/results/cases/in_progress/ (their window ends
# where the run stood). Safe while the runs write (no HDF5 file locking).
#
#   bash data/summarise_cases.sh [WORKDIR]     (default /tmp/drumseg-cases)
#   RESULTS=DIR bash data/summarise_cases.sh WORKDIR   (another results folder,
#        e.g. for the runs of one calibration set: the default folder's report
#        is remade from the runs in WORKDIR only)
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
work="${1:-/tmp/drumseg-cases}"
py=/usr/bin/python3
out="${RESULTS:-$top/data/results/cases}"
export HDF5_USE_FILE_LOCKING=FALSE
mkdir -p "$out/in_progress"
complete_runs=()
for run in "$work"/*.h5; do
  [ -e "$run" ] || continue
  name=$(basename "$run" .h5)
  done=$("$py" -c 'import h5py, sys; print(int(h5py.File(sys.argv[1], "r").attrs.get("complete", 0)))' "$run")
  if [ "$done" = 1 ]; then dest="$out"; complete_runs+=("$run"); rm -f "$out/in_progress/$name".*
  else dest="$out/in_progress"; fi
  "$exe" classify "$run" --json > "$dest/$name.classify.json"
  # The fill report and the last progress line (the log is kept, not the run).
  { grep -v '^simulate: [0-9.]*%' "$work/$name.log" || true; grep '^simulate: [0-9.]*%' "$work/$name.log" | tail -1 || true; } \
    > "$dest/$name.log.txt"
  echo "$name: $("$py" -c '
import json, sys
r = json.load(open(sys.argv[1]))[0]
se = r["Qbar_std_error"]
se = "∞" if se in ("inf", None) else "%.1f" % se  # an infinite error is written "inf"
print(r["pattern"], "transport Q̄ = %+.1f ± %s s⁻¹ (%s)" % (r["Qbar"], se, r["Qbar_claim"]))' "$dest/$name.classify.json")"
done
if [ ${#complete_runs[@]} -gt 0 ]; then
  "$exe" report "${complete_runs[@]}" --out "$out/report" --force --quiet
  "$py" "$top/data/verdict_table.py" "$out/report/report.json" > "$out/verdict.md"
  rm -f "$out/report/figures/"*.svg  # the PNGs are enough here; svg doubles the size
fi
