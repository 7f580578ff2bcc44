#!/usr/bin/env bash
# Cost per particle-step of drum-1200, drum-2400 and drum-20k in the
# vibrated bed, past the start of the vibration: each workload runs FIRST
# and FIRST + M steps from its settled state, M = MORE x 20000 / grains
# (the same particle-steps for each), and the cost is the difference of the
# two runs' CPU seconds over M x grains. The first
# steps after the settled bed starts to shake cost more (a 20 000-grain bed
# 1.9x per step over its first 1000), so a short run's mean rate mixes that
# start with the steady cost.
#
#   bash bench/run_scale.sh [--rounds 2] [--first 1000] [--more 2000] [--bench build/bench/drum_bench]
#
# One thread; nothing else should run (stop other jobs with kill -STOP).
set -euo pipefail
rounds=2; first=1000; more=2000; bench=build/bench/drum_bench
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --first) first=$2; shift 2 ;;
    --more) more=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "run_scale: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$bench" ] || { echo "run_scale: $bench is not built (cmake -DDRUMSEG_BUILD_BENCH=ON)" >&2; exit 2; }
cpu_of() {  # STEPS WORKLOAD -> CPU seconds of the stepping loop
  "$bench" --workload "$2" --steps "$1" --reps 1 --threads 1 | sed -n 's/.* s wall, \([0-9.]*\) s cpu.*/\1/p'
}
printf "workload\tgrains\tround\tcpu_first_s\tcpu_all_s\tns_per_particle_step\n"
for r in $(seq "$rounds"); do
  for w in "drum-1200 1200" "drum-2400 2400" "drum-20k 20000"; do
    set -- $w
    m=$((more * 20000 / $2))
    a=$(cpu_of "$first" "$1")
    b=$(cpu_of $((first + m)) "$1")
    ns=$(awk -v a="$a" -v b="$b" -v n="$2" -v m="$m" 'BEGIN { printf "%.1f", (b - a) / (n * m) * 1e9 }')
    printf "%s\t%s\t%s\t%s\t%s\t%s\n" "$1" "$2" "$r" "$a" "$b" "$ns"
  done
done
