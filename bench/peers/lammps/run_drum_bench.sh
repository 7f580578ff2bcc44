#!/bin/bash
# drum-2400 throughput benchmark, LAMMPS side.
#
#   bench/peers/lammps/run_drum_bench.sh [--reps K] [--steps N] [--ranks "1 2"]
#                                        [--resettle] [--out DIR] [--quiet-wait S]
#
# 1. settle (drum_settle.in) unless DIR/drum_settled.restart exists (or --resettle);
#    bed statistics from bed_stats.py go to DIR/bed_stats.json
# 2. K repetitions of the timed vibrated run (drum.in, N steps, default 50000
#    = 0.5 s at dt = 1e-5 s) on each rank count, interleaved (1,2,1,2,...)
# 3. table on stdout; results.json next to this script with the median and
#    best particle-steps/s per rank count (= atoms * steps / LAMMPS Loop time)
#
# The machine is shared: before each run the script waits up to S seconds
# (default 60) for the CPUs to be idle (< 15 % busy over 2 s), and it records
# how many cores' worth of *other* work ran during each run (cpu_time_of.py:
# machine busy time from /proc/stat minus the CPU time of lmp/mpirun and the
# ranks), and own_cores = that CPU time / wall time.  Runs with other_cores < 0.2 count as
# "clean" and get their own median/best in results.json.
#
# Needs lmp and mpirun (apt-get install -y lammps) and python3 (stdlib only).
# As root, mpirun needs --allow-run-as-root and the OMPI_ALLOW_RUN_AS_ROOT*
# variables; this script sets them.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
reps=3; steps=50000; ranks="1 2"; resettle=0; out="$here/out"; quiet_wait=60
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    --resettle) resettle=1; shift ;;
    --out) out=$2; shift 2 ;;
    --quiet-wait) quiet_wait=$2; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"; out="$(cd "$out" && pwd)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
LMP="${LMP:-lmp}"
cd "$here"

if [ "$resettle" = 1 ] || [ ! -s "$out/drum_settled.restart" ]; then
  echo "settling (drum_settle.in) ..."
  t0=$(date +%s.%N)
  "$LMP" -in drum_settle.in -var out "$out" -log "$out/settle.log" -screen none -nocite
  t1=$(date +%s.%N)
  python3 -c "print('settle wall time: %.1f s' % ($t1 - $t0))" | tee "$out/settle_walltime.txt"
fi
grep '^SETTLED' "$out/settle.log" || true
python3 bed_stats.py "$out/drum_settled.dump" --json "$out/bed_stats.json"

# busy and total jiffies of the whole machine (cpu line of /proc/stat)
cpu_jiffies() { awk '/^cpu /{ b = $2+$3+$4+$7+$8+$9; print b, b+$5+$6 }' /proc/stat; }
ncpu=$(nproc)
wait_quiet() {  # wait until the machine is < 15 % busy over 2 s, at most $quiet_wait s
  local t_end=$(( $(date +%s) + quiet_wait )) a b
  while :; do
    a=$(cpu_jiffies); sleep 2; b=$(cpu_jiffies)
    busy=$(echo "$a $b" | awk '{ d = $4 - $2; print (d > 0 ? ($3 - $1) / d : 0) }')
    awk -v x="$busy" 'BEGIN { exit !(x < 0.15) }' && return 0
    [ "$(date +%s)" -ge "$t_end" ] && return 0
  done
}

runs_file="$out/runs.tsv"
printf 'rep\tranks\tsteps\tatoms\tloop_s\tpsps\tload1\tzcm_light\tzcm_heavy\tbusy_before\tother_cores\town_cores\n' > "$runs_file"
for rep in $(seq 1 "$reps"); do
  for np in $ranks; do
    tag="np${np}_rep${rep}"
    wait_quiet
    load=$(cut -d' ' -f1 /proc/loadavg)
    if [ "$np" = 1 ]; then
      cmd=("$LMP")
    else
      cmd=(mpirun --allow-run-as-root -np "$np" "$LMP")
    fi
    python3 cpu_time_of.py "${cmd[@]}" -in drum.in -var out "$out" -var nsteps "$steps" \
            -var tag "$tag" -log "$out/drum_$tag.log" -screen none -nocite 3> "$out/cpu_$tag.txt"
    read -r own wall mbusy < "$out/cpu_$tag.txt"
    other=$(awk -v o="$own" -v w="$wall" -v m="$mbusy" 'BEGIN { x = (m - o) / w; printf "%.2f", (x < 0 ? 0 : x) }')
    owncores=$(awk -v o="$own" -v w="$wall" 'BEGIN { printf "%.2f", o / w }')
    awk -v rep="$rep" -v np="$np" -v load="$load" -v busy="$busy" -v other="$other" -v own="$owncores" '
      /^Loop time of/ { loop = $4; procs = $6; st = $9; at = $12 }
      /^DRUM_RESULT/ { for (i = 1; i <= NF; i++) { if ($i == "zcm_light_drum") zl = $(i+1); if ($i == "zcm_heavy_drum") zh = $(i+1) } }
      END { if (procs != np) { print "ranks mismatch" > "/dev/stderr"; exit 1 }
            printf "%s\t%s\t%s\t%s\t%s\t%.4e\t%s\t%s\t%s\t%.3f\t%s\t%s\n", rep, np, st, at, loop, at * st / loop, load, zl, zh, busy, other, own }' \
      "$out/drum_$tag.log" >> "$runs_file"
    tail -n 1 "$runs_file"
  done
done

python3 - "$runs_file" "$out/bed_stats.json" "$here/results.json" "$steps" <<'PY'
import json, statistics, subprocess, sys, datetime, os, platform
runs_file, bed_file, res_file, steps = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
rows = []
with open(runs_file) as fh:
    hdr = fh.readline().split()
    for line in fh:
        v = line.split()
        rows.append(dict(zip(hdr, v)))
for r in rows:
    for k in ("rep", "ranks", "steps", "atoms"):
        r[k] = int(r[k])
    for k in ("loop_s", "psps", "load1", "zcm_light", "zcm_heavy", "busy_before", "other_cores", "own_cores"):
        r[k] = float(r[k])
def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except Exception:
        return ""
version = sh("lmp -h | sed -n 's/^Large-scale.*Simulator - //p' | head -1")
deb = sh("dpkg-query -W -f='${Version}' lammps")
model = sh("lscpu | sed -n 's/^Model name: *//p' | head -1")
summary = {}
print()
print(f"{'ranks':>5} {'runs':>4} {'median p-steps/s':>17} {'best p-steps/s':>15} {'median loop s':>13} {'clean runs':>10} {'clean median':>12}")
for np in sorted({r['ranks'] for r in rows}):
    sel = [r for r in rows if r['ranks'] == np]
    ps = [r['psps'] for r in sel]
    summary[str(np)] = {
        "runs": len(sel),
        "median_particle_steps_per_s": statistics.median(ps),
        "best_particle_steps_per_s": max(ps),
        "median_loop_s": statistics.median(r['loop_s'] for r in sel),
    }
    clean = [r['psps'] for r in sel if r['other_cores'] < 0.2]
    summary[str(np)]["clean_runs"] = len(clean)
    summary[str(np)]["clean_median_particle_steps_per_s"] = statistics.median(clean) if clean else None
    summary[str(np)]["clean_best_particle_steps_per_s"] = max(clean) if clean else None
    s = summary[str(np)]
    print(f"{np:>5} {len(sel):>4} {s['median_particle_steps_per_s']:>17.3e} "
          f"{s['best_particle_steps_per_s']:>15.3e} {s['median_loop_s']:>13.2f} {len(clean):>10} "
          + (f"{s['clean_median_particle_steps_per_s']:>12.3e}" if clean else f"{'-':>12}"))
with open(bed_file) as fh:
    bed = json.load(fh)
res = {
    "workload": "drum-2400 (1200 glass + 1200 steel, d = 4 mm), LAMMPS, from a settled bed",
    "simulated_time_s": steps * 1e-5, "steps": steps, "dt_s": 1e-5,
    "metric": "particle-steps/s = atoms * steps / LAMMPS 'Loop time'",
    "lammps_version": version, "debian_package": deb,
    "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
    "cpu_model": model, "nproc": os.cpu_count(), "kernel": platform.release(),
    "command_1_rank": f"lmp -in drum.in -var nsteps {steps}",
    "command_2_ranks": f"mpirun --allow-run-as-root -np 2 lmp -in drum.in -var nsteps {steps}",
    "summary_by_ranks": summary,
    "runs": rows,
    "settled_bed": bed,
    "note": ("shared machine: load1 = 1-min load average before each run; busy_before = machine CPU "
             "fraction in the 2 s before the run; other_cores = cores' worth of other work during the run "
             "(machine busy CPU time minus the CPU time of our processes, / wall); own_cores = our CPU "
             "time / wall; clean = other_cores < 0.2"),
}
with open(res_file, "w") as fh:
    json.dump(res, fh, indent=2)
print(f"\nwrote {res_file}")
PY
