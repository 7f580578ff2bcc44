#!/usr/bin/env bash
# Two threads beside a busy process: drum_bench on drum-2400 (--time 0.05)
# on 1 and on 2 threads, alternating, PAIRS pairs (default 3), with no
# neighbour, beside `sh -c 'while :; do :; done'` at nice 19, and beside one
# at nice 0; prints each run's particle-steps/s and the medians.
#
#   bash bench/run_busy_neighbour.sh [PAIRS] [DRUM_BENCH]
#
# Run it on an otherwise idle machine (pause long runs with kill -STOP).
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
pairs=${1:-3}
exe=${2:-$top/build/bench/drum_bench}
rate() { "$exe" --threads "$1" --time 0.05 --reps 1 2>/dev/null | sed -n 's/.*"threads_[12]_median": \([0-9.e+]*\).*/\1/p'; }
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
for neighbour in none nice19 nice0; do
  pid=
  case $neighbour in
    nice19) nice -n 19 sh -c 'while :; do :; done' & pid=$! ;;
    nice0) sh -c 'while :; do :; done' & pid=$! ;;
  esac
  sleep 0.5
  one=() two=()
  for ((p = 0; p < pairs; ++p)); do
    one+=("$(rate 1)")
    two+=("$(rate 2)")
  done
  [ -n "$pid" ] && kill "$pid"
  m1=$(median "${one[@]}") m2=$(median "${two[@]}")
  echo "$neighbour: 1 thread ${one[*]}; 2 threads ${two[*]}; medians $m1 $m2; 2/1 $(awk -v a="$m2" -v b="$m1" 'BEGIN {printf "%.2f", a / b}')"
done
