#!/usr/bin/env bash
# Cost per particle-step of drum-1200, -2400, -5k, -10k and -20k in the
# vibrated bed, past the start of the vibration: each workload first runs
# FIRST steps from its settled state, untimed (drum_bench --warm-up), then
# M = MORE x 20000 / grains steps timed (the same particle-steps for each).
# The cost is that run's CPU seconds over M x grains, with the listed and
# touching pairs per grain over the same M steps (from a run of its own).
# The first steps after the settled bed starts to shake cost more (a
# 20 000-grain bed 1.9x per step over its first 1000), so a short run's
# mean rate mixes that start with the steady cost. (Until 2026-12-24 the
# cost was the difference of two runs, of FIRST and of FIRST + M steps: for
# drum-20k the first run's noise, 1-2 % of 19 s, was 5-10 % of the 4 s
# difference.)
#
#   bash bench/run_scale.sh [--rounds 2] [--first 20000] [--more 4000] [--bench build/bench/drum_bench]
#
# One thread; nothing else should run (stop other jobs with kill -STOP).
set -euo pipefail
rounds=2; first=20000; more=4000; bench=build/bench/drum_bench
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --first) first=$2; shift 2 ;;
    --more) more=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "run_scale: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$bench" ] || { echo "run_scale: $bench is not built (cmake -DDRUMSEG_BUILD_BENCH=ON)" >&2; exit 2; }
run_of() {  # STEPS WORKLOAD [drum_bench options] -> drum_bench's output
  "$bench" --workload "$2" --steps "$1" --reps 1 --threads 1 "${@:3}"
}
cpu_in() { sed -n 's/.* s wall, \([0-9.]*\) s cpu.*/\1/p'; }  # CPU seconds of the stepping loop
json_in() { sed -n "s/.*\"threads_1_$1\": \([0-9.e+-]*\).*/\1/p"; }
printf "workload\tgrains\tround\twarm_up_steps\ttimed_steps\tcpu_s\tns_per_particle_step\tlisted_pairs_per_grain\ttouching_pairs_per_grain\n"
for r in $(seq "$rounds"); do
  for w in "drum-1200 1200" "drum-2400 2400" "drum-5k 5000" "drum-10k 10000" "drum-20k 20000"; do
    set -- $w
    m=$((more * 20000 / $2))
    out=$(run_of "$m" "$1" --warm-up "$first" --count-pairs-from 0)
    cpu=$(echo "$out" | cpu_in)
    ns=$(awk -v c="$cpu" -v n="$2" -v m="$m" 'BEGIN { printf "%.1f", c / (n * m) * 1e9 }')
    listed=$(echo "$out" | json_in listed_pairs_per_grain)
    touching=$(echo "$out" | json_in touching_pairs_per_grain)
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$1" "$2" "$r" "$first" "$m" "$cpu" "$ns" "$listed" "$touching"
  done
done
