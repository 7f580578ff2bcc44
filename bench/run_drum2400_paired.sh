#!/usr/bin/env bash
# drum-2400, drumseg and LAMMPS in pairs: for each repetition and each core
# count (1, then 2), one drumseg run (build/bench/drum_bench, OpenMP threads)
# directly followed by one LAMMPS run (bench/peers/lammps/drum.in, MPI ranks),
# so that both codes see the same machine load. Same workload, model and dt
# (bench/README.md). Prints each pair, the medians and the ratios, and also
# each run's CPU seconds per wall second (own_cores: below the core count
# means another process took the cores), and after each repetition what a
# barrier and a cache line between the cores cost at that time (core_link).
#
#   bash bench/run_drum2400_paired.sh [--reps 5] [--steps 50000] [--baseline DRUM_BENCH]
#        [--steps-per-run K]  (this build's steps in calls of run(K), as drumseg simulate
#        does; not passed to --baseline, whose run() may not have it)
#        (needs: apt-get install -y lammps; settles LAMMPS' bed once)
# --baseline: another build's drum_bench (e.g. main's) run right after this
# build's in each pair, from the same settled state (code "baseline").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/.." && pwd)"
reps=5; steps=50000; baseline=""; per_run=()
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --steps-per-run) per_run=(--steps-per-run "$2"); shift 2 ;;
    *) echo "unknown argument: $1 (allowed: --reps K, --steps N, --baseline DRUM_BENCH, --steps-per-run K)" >&2; exit 2 ;;
  esac
done
cmake --build "$top/build" -j2 --target drum_bench core_link >/dev/null
lmpdir="$here/peers/lammps"; out="$lmpdir/out"; mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ ! -s "$out/drum_settled.restart" ]; then
  echo "settling LAMMPS' bed (drum_settle.in) ..." >&2
  (cd "$lmpdir" && lmp -in drum_settle.in -var out "$out" -log "$out/settle.log" -screen none -nocite)
fi
rows="$out/paired_runs.tsv"
printf 'rep\tcores\tcode\tpsps\town_cores\n' > "$rows"
for rep in $(seq 1 "$reps"); do
  for np in 1 2; do
    line=$(/usr/bin/time -f '%U %S %e' -o "$out/time_ours" \
           "$top/build/bench/drum_bench" --steps "$steps" --reps 1 --threads "$np" "${per_run[@]}" 2>/dev/null | tail -n 1)
    psps=$(echo "$line" | sed -n "s/.*\"threads_${np}_median\": \([0-9.e+]*\).*/\1/p")
    own=$(awk '{ printf "%.2f", ($1 + $2) / $3 }' "$out/time_ours")
    printf '%s\t%s\tdrumseg\t%s\t%s\n' "$rep" "$np" "$psps" "$own" | tee -a "$rows"
    if [ -n "$baseline" ]; then
      line=$(/usr/bin/time -f '%U %S %e' -o "$out/time_base" "$baseline" --steps "$steps" --reps 1 --threads "$np" \
             --state "$top/build/bench/drum-2400.state" 2>/dev/null | tail -n 1)
      psps=$(echo "$line" | sed -n "s/.*\"threads_${np}_median\": \([0-9.e+]*\).*/\1/p")
      own=$(awk '{ printf "%.2f", ($1 + $2) / $3 }' "$out/time_base")
      printf '%s\t%s\tbaseline\t%s\t%s\n' "$rep" "$np" "$psps" "$own" | tee -a "$rows"
    fi
    cmd=(lmp); [ "$np" = 1 ] || cmd=(mpirun --allow-run-as-root -np "$np" lmp)
    (cd "$lmpdir" && /usr/bin/time -f '%U %S %e' -o "$out/time_lmp" "${cmd[@]}" -in drum.in -var out "$out" \
       -var nsteps "$steps" -var tag "paired_np$np" -log "$out/drum_paired_np$np.log" -screen none -nocite)
    psps=$(awk '/^Loop time of/ { printf "%.4e", $12 * $9 / $4 }' "$out/drum_paired_np$np.log")
    own=$(awk '{ printf "%.2f", ($1 + $2) / $3 }' "$out/time_lmp")
    printf '%s\t%s\tlammps\t%s\t%s\n' "$rep" "$np" "$psps" "$own" | tee -a "$rows"
  done
  echo "$rep host: $("$top/build/bench/core_link" | head -n 1)"  # what sharing costs now (core_link.cpp)
done
/usr/bin/python3 - "$rows" <<'PY'
import statistics, sys
rows = [l.split("\t") for l in open(sys.argv[1]).read().splitlines()[1:]]
med = {}
for cores in ("1", "2"):
    for code in ("drumseg", "baseline", "lammps"):
        v = [float(r[3]) for r in rows if r[1] == cores and r[2] == code]
        if not v: continue
        med[cores, code] = statistics.median(v)
        print(f"{cores} core(s) {code:8s} median {med[cores, code]:.3e} particle-steps/s over {len(v)} runs"
              f" (min {min(v):.3e}, max {max(v):.3e})")
    ratios = sorted(float(a[3]) / float(b[3]) for a, b in zip(
        [r for r in rows if r[1] == cores and r[2] == "drumseg"], [r for r in rows if r[1] == cores and r[2] == "lammps"]))
    print(f"{cores} core(s) drumseg / LAMMPS: ratio of medians {med[cores, 'drumseg'] / med[cores, 'lammps']:.2f},"
          f" per pair {ratios[0]:.2f} .. {ratios[-1]:.2f}")
if ("1", "baseline") in med:
    print(f"baseline 2 threads / 1 thread: {med['2', 'baseline'] / med['1', 'baseline']:.2f};"
          f" drumseg / baseline: 1 thread {med['1', 'drumseg'] / med['1', 'baseline']:.2f},"
          f" 2 threads {med['2', 'drumseg'] / med['2', 'baseline']:.2f}")
print(f"drumseg 2 threads / 1 thread: {med['2', 'drumseg'] / med['1', 'drumseg']:.2f};"
      f" LAMMPS 2 ranks / 1 rank: {med['2', 'lammps'] / med['1', 'lammps']:.2f}")
PY
