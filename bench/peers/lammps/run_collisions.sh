#!/bin/bash
# Run the LAMMPS head-on collision checks and print e and contact steps per case.
# Usage: bench/peers/lammps/run_collisions.sh      (needs 'lmp' on PATH)
# Logs go to bench/peers/lammps/out/collision_<case>.log (git-ignored); the
# table also goes to bench/peers/lammps/collision_results.txt.
# e_real = v_out/v_in; steps = force evaluations with overlap; dur/dt = contact
# duration from the interpolated zero crossings of the gap.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="$here/out"; mkdir -p "$out"
LMP="${LMP:-lmp}"
cd "$here"

run_case() {  # name deck [extra lmp args]
  local name=$1 deck=$2; shift 2
  "$LMP" -in "$deck" -log "$out/collision_$name.log" -screen none -nocite "$@"
}
run_case glass collision_glass.in
run_case steel collision_steel.in
run_case wall  collision_wall.in
run_case endcap collision_drumwall.in -var face endcap
run_case side   collision_drumwall.in -var face side
# same wall impact split over two 'run' commands: shows the wall fix's tsuji
# re-conversion bug (not a physics case; expect e far below 0.9)
run_case wall_tworuns collision_wall.in -var split 20

{
printf '%-14s %-8s %-7s %-7s %-10s %s\n' case e_real steps dur/dt expect_e "expect_steps(peers.md)"
for c in glass:48 steel:75 wall:55 endcap:55 side:55 wall_tworuns:-; do
  n=${c%%:*}; x=${c##*:}
  python3 parse_collision.py "$out/collision_$n.log" | awk -F'\t' -v n="$n" -v x="$x" '{
    for (i = 1; i <= NF; i++) { split($i, kv, "="); val[kv[1]] = kv[2] }
    d = val["duration"]; sub(/ dt/, "", d)
    printf "%-14s %-8s %-7s %-7s %-10s %s\n", n, val["e"], val["steps"], d, (x == "-" ? "(bug demo)" : "0.900"), x }'
done
} | tee "$here/collision_results.txt"
