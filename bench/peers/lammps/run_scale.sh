#!/usr/bin/env bash
# LAMMPS' cost per particle-step against N on drumseg's scale workloads
# (bench/drum_bench.cpp: drum-1200 ... drum-20k, the drum-2400 model in a
# drum narrowed or widened along its axis). Does a peer's cost rise with N
# as drumseg's does (bench/README.md), where the bigger beds have more
# pairs per grain?
#
# For each workload, once: a bed from drumseg (pour, settle and 0.2 s of
# vibration: `drumseg simulate`, kept in OUT/<workload>.h5), written as a
# LAMMPS deck continued at its time and phase (`drumseg export lammps
# --from-state`). Then, for each round, LAMMPS runs M = MORE x 20000 / N
# steps of it on one rank (the same particle-steps for every workload);
# the cost is LAMMPS' Loop time over M x N, with its neighbours per atom
# (the listed pairs per grain: a half list, skin 1 mm as drumseg's).
#
#   bash bench/peers/lammps/run_scale.sh [--rounds 2] [--more 4000]
#        [--workloads "drum-1200 drum-2400 drum-5k drum-10k drum-20k"]
#        [--out bench/peers/lammps/out/scale] [--drumseg build/app/drumseg]
#
# Needs lmp (apt-get install -y lammps). One rank; nothing else should run.
# The beds take a while the first time (settling 20 000 grains: minutes).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/../../.." && pwd)"
rounds=2; more=4000; out="$here/out/scale"; drumseg="$top/build/app/drumseg"
workloads="drum-1200 drum-2400 drum-5k drum-10k drum-20k"
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --more) more=$2; shift 2 ;;
    --workloads) workloads=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --drumseg) drumseg=$2; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "run_scale: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$drumseg" ] || { echo "run_scale: $drumseg is not built" >&2; exit 2; }
command -v lmp >/dev/null || { echo "run_scale: lmp not found (apt-get install -y lammps)" >&2; exit 2; }
mkdir -p "$out"

# grains of each species and drum thickness [m], as in bench/drum_bench.cpp
geometry() {
  case "$1" in
    drum-1200) echo "600 0.011" ;;
    drum-2400) echo "1200 0.020" ;;
    drum-5k) echo "2500 0.0416666666666667" ;;
    drum-10k) echo "5000 0.0833333333333333" ;;
    drum-20k) echo "10000 0.166666666666667" ;;
    *) echo "run_scale: --workloads: $1 is unknown; allowed: drum-1200, drum-2400, drum-5k, drum-10k, drum-20k" >&2; exit 2 ;;
  esac
}

for w in $workloads; do
  read -r per thick <<< "$(geometry "$w")"
  if [ ! -s "$out/$w.h5" ]; then
    echo "run_scale: $w: bed from drumseg (pour, settle, 0.2 s of vibration) ..." >&2
    "$drumseg" simulate --out "$out/$w.h5" --duration 0.2 --threads 2 -q \
      --light.count "$per" --heavy.count "$per" --drum.thickness "$thick" \
      --light.youngs 1e7 --light.poisson 0.3 --heavy.youngs 1e7 --heavy.poisson 0.3 \
      --wall.youngs 1e7 --wall.poisson 0.3 --contact.tangential mindlin \
      --contact.restitution 0.9 --contact.friction 0.28 --run.dt 1e-5 --run.skin 0.001 \
      --output.frame_interval 0.1
  fi
done

printf "workload\tgrains\tround\tsteps\tloop_s\tns_per_particle_step\tneighbours_per_atom\n"
for r in $(seq "$rounds"); do
  for w in $workloads; do
    read -r per thick <<< "$(geometry "$w")"
    n=$((2 * per)); m=$((more * 20000 / n))
    deck="$out/$w"
    duration=$(/usr/bin/python3 -c "print(repr($m * 1e-5))")
    "$drumseg" export lammps --from-state "$out/$w.h5" --duration "$duration" \
      --dump-interval "$duration" --out "$deck" --force -q
    (cd "$deck" && lmp -in drum.in -var dumpevery 100000000 -log log.lammps -screen none -nocite)
    loop=$(sed -n "s/^Loop time of \([0-9.e+-]*\) on 1 procs for $m steps with $n atoms.*/\1/p" "$deck/log.lammps" | tail -1)
    neigh=$(sed -n 's/^Ave neighs\/atom = \([0-9.e+-]*\).*/\1/p' "$deck/log.lammps" | tail -1)
    [ -n "$loop" ] || { echo "run_scale: $w: no Loop time for $m steps with $n atoms in $deck/log.lammps" >&2; exit 1; }
    ns=$(/usr/bin/python3 -c "print('%.2f' % ($loop / ($m * $n) * 1e9))")
    printf "%s\t%d\t%d\t%d\t%s\t%s\t%s\n" "$w" "$n" "$r" "$m" "$loop" "$ns" "$neigh"
  done
done
