#!/usr/bin/env bash
# Side-by-side benchmark of the workload "drum-2400" (bench/README.md):
# drumseg (build/bench/drum_bench) and LAMMPS (bench/peers/lammps) on the same
# machine in one invocation, K repetitions each for 1 and 2 threads/ranks.
# Writes bench/results/drum2400.json and prints the ratios.
#
#   bash bench/run_drum2400.sh [--reps K]        (needs: apt-get install -y lammps)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/.." && pwd)"
reps=3
[ "${1:-}" = "--reps" ] && reps=$2
cmake --build "$top/build" -j2 --target drum_bench >/dev/null
ours=$("$top/build/bench/drum_bench" --reps "$reps" --threads 1,2 | tee /dev/stderr | tail -n 1)
bash "$here/peers/lammps/run_drum_bench.sh" --reps "$reps" >&2
python3 - "$ours" "$here/peers/lammps/results.json" "$here/results/drum2400.json" <<'PY'
import json, platform, subprocess, sys, datetime
ours = json.loads(sys.argv[1])
lmp = json.load(open(sys.argv[2]))
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
res = {
    "workload": "drum-2400: Phi = 0.95 case, 1200 + 1200 grains, Mindlin, dt = 1e-5 s, 0.5 s from the settled state",
    "metric": "particle-steps/s = N * steps / wall seconds of the stepping loop",
    "date": datetime.datetime.now().isoformat(timespec="seconds"),
    "machine": {"cpu": cpu, "cores": int(subprocess.check_output(["nproc"]).strip())},
    "drumseg": ours,
    "lammps": {k: lmp["summary_by_ranks"][k] for k in lmp["summary_by_ranks"]},
    "lammps_version": lmp.get("lammps_version"),
}
r1 = ours["threads_1_median"] / lmp["summary_by_ranks"]["1"]["median_particle_steps_per_s"]
r2 = ours["threads_2_median"] / lmp["summary_by_ranks"]["2"]["median_particle_steps_per_s"]
res["ratio_drumseg_over_lammps"] = {"1": r1, "2": r2}
json.dump(res, open(sys.argv[3], "w"), indent=2)
print(f"drum-2400 medians: drumseg 1 thread {ours['threads_1_median']:.3e}, 2 threads {ours['threads_2_median']:.3e}")
print(f"                   LAMMPS  1 rank   {lmp['summary_by_ranks']['1']['median_particle_steps_per_s']:.3e}, 2 ranks   {lmp['summary_by_ranks']['2']['median_particle_steps_per_s']:.3e}")
print(f"ratio drumseg/LAMMPS: 1 core {r1:.2f}, 2 cores {r2:.2f}  -> {sys.argv[3]}")
PY
