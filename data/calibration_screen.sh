#!/usr/bin/env bash
# Which material parameters the paper's missing Table 1 had: a screen of
# short runs of the two cases the defaults do not reproduce, B (Phi 0.73,
# paper: ccw two-eye, ccw roll) and D (Phi 0.95, paper: cw two-eye, cw roll),
# each filled to the paper's Phi at 1:1, mu = 0.28, over a half-fraction
# 2^(4-1) design (resolution IV: main effects are not aliased with each
# other or with two-factor interactions) of
#   d     grain diameter, both species      4.0 / 4.2 mm
#   pf    grain-plate friction              0.28 (= rim) / 0.1
#   e     restitution, all contacts         0.9 / 0.8
#   E     Young's modulus, grains and walls 1e7 / 1e8 Pa (generator E = d*pf*e;
#         dt 1e-5 / 4e-6 s, so that contacts keep ~50 steps)
# 20 s of vibration each (averages from 2 s, one frame per period). The four
# E = 1e7 sets come first in the queue: they cost 2.5x less.
#
#   bash data/calibration_screen.sh [WORKDIR]          run (or resume) the queue;
#                                                      start once per free core
#   bash data/calibration_screen.sh --summarise [WORKDIR]
#                                                      classify the runs into
#                                                      data/results/calibration/screen.*
# (default WORKDIR /tmp/drumseg-screen)
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"  # DRUMSEG: a copy, so that rebuilds do not touch a running queue
source "$top/data/queue.sh"
source "$top/data/case_ini.sh"
source "$top/data/first_model.sh"
summarise=0
[ "${1:-}" = --summarise ] && { summarise=1; shift; }
work="${1:-/tmp/drumseg-screen}"
mkdir -p "$work"

# set: d[mm] pf e E dt
sets=("4.0 0.28 0.9 1e7 1e-5" "4.2 0.1 0.9 1e7 1e-5" "4.2 0.28 0.8 1e7 1e-5" "4.0 0.1 0.8 1e7 1e-5"
      "4.2 0.28 0.9 1e8 4e-6" "4.0 0.1 0.9 1e8 4e-6" "4.0 0.28 0.8 1e8 4e-6" "4.2 0.1 0.8 1e8 4e-6")
cases=("B phi073_mu028" "D phi095_mu028")  # letter and case file (its nominal_Phi is the fill target)
names=()
for s in "${sets[@]}"; do
  read -r d pf e E dt <<<"$s"
  for c in "${cases[@]}"; do
    read -r letter ini <<<"$c"
    Phi=$(ini_value "$top/data/cases/$ini.ini" case.nominal_Phi)
    name="${letter}_d${d}_pf${pf}_e${e}_E${E}"
    names+=("$name")
    [ $summarise = 1 ] && continue
    dm=$("$queue_py" -c "print($d / 1000)")
    queue_run "$work" "$name" --config "$top/data/cases/$ini.ini" --case.name "$name" --case.target_Phi "$Phi" \
      --light.diameter "$dm" --heavy.diameter "$dm" --contact.plate_friction "$pf" --contact.restitution "$e" \
      --light.youngs "$E" --heavy.youngs "$E" --wall.youngs "$E" --run.dt "$dt" --run.seed 1 --run.duration 20 \
      --output.frame_interval 0.05 --output.average_from 2 --output.wall_sample_interval 0 \
      --output.checkpoint_interval 300 --threads 1 "${first_model[@]}"
  done
done
[ $summarise = 1 ] || exit 0

# The summary: one classify JSON per run, one report of them all (it
# tabulates the varied keys) and the table of set -> label and transport
# roll per case. Runs still going are included up to where they stand.
out="$top/data/results/calibration/screen"
mkdir -p "$out"
export HDF5_USE_FILE_LOCKING=FALSE
runs=()
for name in "${names[@]}"; do
  [ -e "$work/$name.h5" ] || continue
  runs+=("$work/$name.h5")
  "$exe" classify "$work/$name.h5" --json > "$out/$name.classify.json" || rm -f "$out/$name.classify.json"
done
"$exe" report "${runs[@]}" --out "$out/report" --force --quiet
rm -f "$out/report/figures/"*.svg "$out/report/report.html"  # report.md and the PNGs are enough here (the HTML embeds them: > 2 MB)
"$queue_py" "$top/data/screen_table.py" "$out/report/report.json" > "$top/data/results/calibration/screen.md"
gzip -9f "$out/report/report.json"  # > 2 MB with 16 runs; `gunzip -k` it to redraw (drumseg report report.json)
cat "$top/data/results/calibration/screen.md"
