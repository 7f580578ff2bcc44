#!/usr/bin/env bash
# The science runs (target-Phi cases, the Fig. 10 sweep), one thread per run, two runs at a time
# on a 2-core machine. Every run is filled to a target Phi (case.target_Phi,
# 1:1 light:heavy, settled Phi within 0.02), mu as given, everything else the
# defaults of shared/reference/parameters.md:
#   long   mu = 0.28 at the paper's Phi 0.48 (45 s), 0.73 (35 s), 0.87 (45 s),
#          0.95 (30 s): steady after ~10-20 s, then >= 300-700 periods
#   sweep  Fig. 10: mu = 0.28 at Phi 0.3, 0.4, 0.6, 0.8 (20 s) with the long
#          runs; mu = 0.1 at 0.3, 0.4, 0.48, 0.6 (20 s), 0.73, 0.8, 0.95
#          (16 s), 0.87 (12 s)
#   sens   sensitivity, mu = 0.28: E = 1e8 Pa (dt scaled by E^-2/5 to
#          3.98e-6 s) and e = 0.8, at Phi 0.3 (20 s) and Phi 0.48 (15 s)
# The in-situ averages start at 2 s in blocks of 1 s; the analysis keeps the
# blocks after the steady-state time of the mass centres (analyze_file).
# Reruns skip what is complete and resume what was interrupted. The durations
# fit a compute budget of about 75 min on 2 cores, not the physics: see
# data/results/science/README.md.
#
#   bash data/run_science.sh [WORKDIR]      (default /tmp/drumseg-science)
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="$top/build/app/drumseg"
source "$top/data/first_model.sh"
work="${1:-/tmp/drumseg-science}"
mkdir -p "$work/sweep" "$work/sens"
common=(--average-from 2 --output.block_time 1 --output.frame_interval 0.02 --threads 1 "${first_model[@]}")
sweep() { "$exe" sweep --out "$work/sweep" "${common[@]}" "$@"; }

stream_a() {
  sweep --mu 0.28 --Phi 0.48,0.87 --duration 45
  # Phi(N) jumps from 0.930 (1341 + 1341) to a full drum (1343 + 1343 does
  # not fit) around 0.95: the committed run used the 1341 pairs directly (a
  # target fill now keeps the closer bed of such a jump itself).
  [ -e "$work/sweep/phi095_mu028.h5" ] && r=--resume || r=
  "$exe" simulate --case.name phi095_mu028 --case.nominal_Phi 0.95 --light.count 1341 --heavy.count 1341 \
    --contact.friction 0.28 --run.duration 30 --output.average_from 2 --output.block_time 1 \
    --output.frame_interval 0.02 --output.wall_sample_interval 0 --threads 1 "${first_model[@]}" --out "$work/sweep/phi095_mu028.h5" $r
  local sens=(--case.target_Phi 0.3 --contact.friction 0.28 --run.duration 20 --output.average_from 2
              --output.block_time 1 --output.frame_interval 0.02 --output.wall_sample_interval 0 --threads 1 "${first_model[@]}")
  [ -e "$work/sens/E1e8.h5" ] && r=--resume || r=
  "$exe" simulate "${sens[@]}" --case.name phi030_mu028_E1e8 --light.youngs 1e8 --heavy.youngs 1e8 \
    --wall.youngs 1e8 --run.dt 3.98e-6 --out "$work/sens/E1e8.h5" $r
  [ -e "$work/sens/e08.h5" ] && r=--resume || r=
  "$exe" simulate "${sens[@]}" --case.name phi030_mu028_e08 --contact.restitution 0.8 --out "$work/sens/e08.h5" $r
  # The same two at Phi 0.48 (15 s), where the base run's Q̄ is significant.
  local s48=(--case.target_Phi 0.48 --contact.friction 0.28 --run.duration 15 --output.average_from 2
             --output.block_time 1 --output.frame_interval 0.02 --output.wall_sample_interval 0 --threads 1 "${first_model[@]}")
  [ -e "$work/sens/phi048_E1e8.h5" ] && r=--resume || r=
  "$exe" simulate "${s48[@]}" --case.name phi048_mu028_E1e8 --light.youngs 1e8 --heavy.youngs 1e8 \
    --wall.youngs 1e8 --run.dt 3.98e-6 --out "$work/sens/phi048_E1e8.h5" $r
  [ -e "$work/sens/phi048_e08.h5" ] && r=--resume || r=
  "$exe" simulate "${s48[@]}" --case.name phi048_mu028_e08 --contact.restitution 0.8 \
    --out "$work/sens/phi048_e08.h5" $r
}
stream_b() {
  sweep --mu 0.28 --Phi 0.73 --duration 35
  sweep --mu 0.28 --Phi 0.3,0.4,0.6,0.8 --duration 20
  sweep --mu 0.1 --Phi 0.3,0.4,0.48,0.6 --duration 20
  sweep --mu 0.1 --Phi 0.73,0.8,0.95 --duration 16
  # The target fill for 0.87 at mu = 0.1 poured an overfull drum for 13 min
  # (its second guess, 1394 pairs, does not fit); the 1354 pairs that the
  # 0.95 search had found to settle at Phi = 0.874 were run directly, 12 s.
  [ -e "$work/sweep/phi087_mu010.h5" ] && r=--resume || r=
  "$exe" simulate --case.name phi087_mu010 --case.nominal_Phi 0.87 --light.count 1354 --heavy.count 1354 \
    --contact.friction 0.1 --run.duration 12 --output.average_from 2 --output.block_time 1 \
    --output.frame_interval 0.02 --output.wall_sample_interval 0 --threads 1 --out "$work/sweep/phi087_mu010.h5" $r
}
stream_a > "$work/stream_a.log" 2>&1 &
stream_b > "$work/stream_b.log" 2>&1
wait
# Cases B and C extended at the end (about 20 min of 2 cores).
"$exe" simulate --resume --duration 60 --threads 1 --out "$work/sweep/phi073_mu028.h5"
"$exe" simulate --resume --duration 65 --threads 1 --out "$work/sweep/phi087_mu028.h5"
# Then the runs of data/run_science_more.sh (B and C to 140 s, Eq. 4's
# crossing at low Phi, sensitivity at case D, seeds of case A).
bash "$top/data/run_science_more.sh" "$work"
# The table of every run (all complete: nothing is rerun).
sweep --mu 0.1,0.28 --Phi 0.15,0.2,0.25,0.3,0.4,0.48,0.6,0.73,0.8,0.87,0.95 --duration 20 --quiet > "$work/sweep_table.txt"
echo "runs in $work; table in $work/sweep_table.txt and $work/sweep/sweep.json"
