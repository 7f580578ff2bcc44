#!/usr/bin/env bash
# drum-2400 monodisperse (the named workload's lattice fill) against the same
# drum poured with diameters uniform in d (1 +- SPREAD) (drum_bench --spread),
# one thread, in pairs: each repetition runs one directly after the other so
# that both see the same machine load. Prints each run's particle-steps per
# second, the medians and their ratio, and the touching pairs per grain of
# each bed (the work a step does besides the grains themselves), so that the
# cost per touching pair can be compared too. Add `--baseline DRUM_BENCH` to
# time another build's monodisperse run as a third member of each pair.
#
#   bash bench/run_polydisperse_paired.sh [--reps 5] [--time 0.2] [--spread 0.05] [--baseline DRUM_BENCH]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/.." && pwd)"
reps=5; time=0.2; spread=0.05; baseline=""
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --spread) spread=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    *) echo "unknown argument: $1 (allowed: --reps K, --time S, --spread S, --baseline DRUM_BENCH)" >&2; exit 2 ;;
  esac
done
bench="$top/build/bench/drum_bench"
cmake --build "$top/build" -j2 --target drum_bench >/dev/null
rate() { "$@" --time "$time" --reps 1 --threads 1 | sed -n 's/.*"threads_1_median": \([0-9.e+]*\).*/\1/p'; }
mono=(); poly=(); base=()
for rep in $(seq 1 "$reps"); do
  mono+=("$(rate "$bench" --workload drum-2400)")
  poly+=("$(rate "$bench" --workload drum-2400 --spread "$spread")")
  # its own settled state: an older build may not read this one's state files
  [ -n "$baseline" ] && base+=("$(rate "$baseline" --workload drum-2400 --state "$top/build/bench/baseline-drum-2400.state")")
  echo "rep $rep: monodisperse ${mono[-1]}  spread $spread ${poly[-1]}${baseline:+  baseline ${base[-1]}} particle-steps/s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
m=$(median "${mono[@]}"); p=$(median "${poly[@]}")
pairs() { "$@" --steps 2000 --reps 1 --threads 1 --count-pairs-from 0 |
          sed -n 's/.*"threads_1_touching_pairs_per_grain": \([0-9.e+]*\).*/\1/p'; }
tm=$(pairs "$bench" --workload drum-2400); tp=$(pairs "$bench" --workload drum-2400 --spread "$spread")
echo "medians: monodisperse $m, spread $spread $p particle-steps/s; ratio $(awk -v a="$p" -v b="$m" 'BEGIN {printf "%.3f", a / b}')"
echo "touching pairs per grain: monodisperse $tm, spread $spread $tp; cost per touching pair, spread / monodisperse:" \
     "$(awk -v a="$p" -v b="$m" -v ta="$tp" -v tb="$tm" 'BEGIN {printf "%.3f", (b * tb) / (a * ta)}')"
if [ -n "$baseline" ]; then
  b=$(median "${base[@]}")
  echo "baseline monodisperse $b particle-steps/s; this build / baseline $(awk -v a="$m" -v b="$b" 'BEGIN {printf "%.3f", a / b}')"
fi
