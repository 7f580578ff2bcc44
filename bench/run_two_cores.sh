#!/usr/bin/env bash
# What a second core gives on this machine, for drum-2400: per round, one
# drumseg run on 1 thread alone, two independent 1-thread runs at once (their
# summed rate is the most any 2-thread code could reach here: the cores'
# shared caches, memory bandwidth and the hypervisor included), and one run
# on 2 threads. Needs an otherwise idle machine; prints the load before each
# round and the medians.
#
#   bash bench/run_two_cores.sh [--rounds 5] [--steps 20000]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/.." && pwd)"
rounds=5; steps=20000
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    *) echo "unknown argument: $1 (allowed: --rounds K, --steps N)" >&2; exit 2 ;;
  esac
done
bench="$top/build/bench/drum_bench"
cmake --build "$top/build" -j2 --target drum_bench >/dev/null
rate() {  # rate THREADS: particle-steps/s of one run
  "$bench" --steps "$steps" --reps 1 --threads "$1" 2>/dev/null | tail -n 1 |
    sed -n "s/.*\"threads_$1_median\": \([0-9.e+]*\).*/\1/p"
}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
printf 'round\tload1\talone\tpair_a\tpair_b\tthreads2\n' | tee "$tmp/rows"
for r in $(seq 1 "$rounds"); do
  load=$(cut -d' ' -f1 /proc/loadavg)
  alone=$(rate 1)
  rate 1 > "$tmp/a" & rate 1 > "$tmp/b"; wait
  two=$(rate 2)
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$r" "$load" "$alone" "$(cat "$tmp/a")" "$(cat "$tmp/b")" "$two" | tee -a "$tmp/rows"
done
/usr/bin/python3 - "$tmp/rows" <<'PY'
import statistics as st, sys
rows = [l.split("\t") for l in open(sys.argv[1]).read().splitlines()[1:]]
alone = st.median(float(r[2]) for r in rows)
pair = st.median(float(r[3]) + float(r[4]) for r in rows)
two = st.median(float(r[5]) for r in rows)
print(f"1 thread alone        median {alone:.3e} particle-steps/s")
print(f"two 1-thread runs     median {pair:.3e} summed: {pair / alone:.2f}x one alone (the machine's ceiling)")
print(f"2 threads             median {two:.3e}: {two / alone:.2f}x one alone, {two / pair:.2f} of the ceiling")
PY
