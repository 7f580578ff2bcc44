#!/usr/bin/env bash
# After data/run_science.sh (which ends with data/run_science_more.sh) and the
# LAMMPS runs below: the sweep table, the
# report of every run, and the small results copied into
# data/results/science/ (never the trajectories).
#
# The LAMMPS cross-checks (about 3 and 28 min on one core) are made with
#   drumseg export lammps --light.count 195 --heavy.count 195 --contact.friction 0.28 \
#     --case.name phi030_mu028_lammps --duration 20 --dump-interval 0.02 --out WORK/lammps030
#   drumseg export lammps --light.count 910 --heavy.count 910 --contact.friction 0.28 \
#     --case.name phi060_mu028_lammps --duration 20 --dump-interval 0.02 --out WORK/lammps060
#   (cd WORK/lammps0X0 && lmp -in drum.in)
# (the grain counts of the drumseg runs phi030_mu028 and phi060_mu028, whose
# target fills chose them; same seed, so the same settled bed). Both drumseg
# runs were later extended to 60 s; the cross-checks use their 20 s copies
# in WORKDIR/cross/.
#
#   bash data/make_science_report.sh [WORKDIR [PART...]]   (default /tmp/drumseg-science, all parts)
#   PART: table sweep_report checks_report copy transport (in this order)
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
source "$top/data/first_model.sh"
work="${1:-/tmp/drumseg-science}"
dest="$top/data/results/science"
mkdir -p "$dest"

s="$work/sweep"
c="$work/cross"

# The sweep table (every run complete: nothing is rerun).
table() {
"$exe" sweep --out "$work/sweep" --mu 0.1,0.28 --Phi 0.15,0.2,0.25,0.3,0.4,0.48,0.6,0.73,0.8,0.87,0.95 --duration 20 \
  --average-from 2 --output.block_time 1 --output.frame_interval 0.02 --threads 1 --quiet "${first_model[@]}" |
  tee "$dest/sweep_table.txt"
cp "$work/sweep/sweep.json" "$dest/sweep.json"
}

# Dumps named after their case (the report names a run by its file's stem).
for p in 030 060; do
  [ -f "$work/lammps$p/dump.lammpstrj" ] &&
    ln -sf "$work/lammps$p/dump.lammpstrj" "$work/lammps$p/phi${p}_mu028_lammps.lammpstrj"
done

# The sweep's 22 runs, the paper's four cases first (Figs. 3b, 5, 6 and 9
# show the first 6-8 runs).
sweep_runs=("$s/phi048_mu028.h5" "$s/phi073_mu028.h5" "$s/phi087_mu028.h5" "$s/phi095_mu028.h5")
for p in 015 020 025 030 040 060 080; do sweep_runs+=("$s/phi${p}_mu028.h5"); done
for p in 015 020 025 030 040 048 060 073 080 087 095; do sweep_runs+=("$s/phi${p}_mu010.h5"); done

# The report of the sweep (Fig. 10, zero crossings per mu).
sweep_report() {
"$exe" report "${sweep_runs[@]}" --no-animation --force --out "$work/report"
}
# The checks, apart so that they do not enter Fig. 10: each LAMMPS run next
# to its drumseg run (20 s both), each sensitivity run and each seed next to
# its base run.
checks_report() {
"$exe" report "$c/phi060_mu028.h5" "$work/lammps060/phi060_mu028_lammps.lammpstrj" \
  "$c/phi030_mu028.h5" "$work/lammps030/phi030_mu028_lammps.lammpstrj" "$work/sens/E1e8.h5" "$work/sens/e08.h5" \
  "$s/phi048_mu028.h5" "$work/sens/phi048_E1e8.h5" "$work/sens/phi048_e08.h5" \
  "$work/seeds/phi048_mu028_seed2.h5" "$work/seeds/phi048_mu028_seed3.h5" \
  "$s/phi095_mu028.h5" "$c/phi095_mu028_30s.h5" "$c/phi095_mu028_75s.h5" "$work/sens/phi095_E1e8.h5" "$work/sens/phi095_e08.h5" "$work/seeds/phi095_mu028_seed2.h5" \
  "$s/phi073_mu028.h5" "$work/seeds/phi073_mu028_seed2.h5" "$s/phi087_mu028.h5" "$work/seeds/phi087_mu028_seed2.h5" "$work/seeds/phi087_mu028_seed3.h5" \
  --heavy-types 2 --dt 1e-5 --no-animation --force --out "$work/checks"
}

copy() {
for r in report checks; do
  mkdir -p "$dest/$r/figures"
  cp "$work/$r/report.md" "$work/$r/report.json" "$dest/$r/"
  cp "$work/$r/figures/"*.png "$dest/$r/figures/"
done
for p in 030 060; do
  d="$dest/lammps$p"
  mkdir -p "$d"
  cp "$work/lammps$p/"{drum.in,drum.ini,case.ini,README.txt} "$d/"
  grep -E "^Loop time|^Performance|^Total wall time" "$work/lammps$p/log.lammps" > "$d/timing.txt" || true
done
python3 "$top/data/verdict_table.py" "$dest/report/report.json" "$dest/checks/report.json" > "$dest/verdict.md"
}

# In-situ vs stroboscopic vs the period-mean Eulerian Q̄ of every run (from
# the trajectories the two reports name), and the phase-resolved check of
# data/run_dense_check.sh if it was run.
transport() {
PYTHONPATH="$top/build/python" /usr/bin/python3 "$top/data/transport_estimators.py" "$dest/transport" "$dest/report/report.json" "$dest/checks/report.json"
local runs=("${sweep_runs[@]}")
for p in 048_mu028_seed2 048_mu028_seed3 073_mu028_seed2 087_mu028_seed2 087_mu028_seed3 095_mu028_seed2; do
  [ -e "$work/seeds/phi$p.h5" ] && runs+=("$work/seeds/phi$p.h5")
done
# The labels by the grains' transport (the default --flow; older reports labelled by the in-situ Q̄).
"$exe" classify "${runs[@]}" --flow transport --json > "$dest/transport/labels_by_transport.json"
# The sweep's report judged by the transport (Fig. 10, zero crossings, the
# verdicts); its report.md and figures are kept (report.json: rerun this).
"$exe" report "${sweep_runs[@]}" --flow transport --no-animation --force --out "$work/report_transport"
mkdir -p "$dest/transport/report/figures"
cp "$work/report_transport/report.md" "$dest/transport/report/"
cp "$work/report_transport/figures/"*.png "$dest/transport/report/figures/"
}

if [ $# -ge 2 ]; then
  for part in "${@:2}"; do "$part"; done
else
  table; sweep_report; checks_report; copy; transport
fi
echo "results in $dest (rebuild the report: drumseg report $dest/report/report.json --out DIR)"
