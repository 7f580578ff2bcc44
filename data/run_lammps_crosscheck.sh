#!/usr/bin/env bash
# Case B in another code: the developed bed of data/states/first_model/B_target_s1.h5
# (drumseg, t = 130 s) continued for 30 s in LAMMPS (`drumseg export lammps
# --from-state`: the same grains, contact model, drum and phase) and in
# drumseg itself from the same state, one frame per period in both; then both
# classified with the same estimators (`drumseg classify --json`, the LAMMPS
# dump through the exported drum.ini) and reported side by side.
#
#   bash data/run_lammps_crosscheck.sh [WORKDIR] [STATE]   (default /tmp/drumseg-lammps, B_target_s1)
#   bash data/run_lammps_crosscheck.sh --summarise [WORKDIR] [STATE]
#
# The drumseg run resumes from its checkpoints; the LAMMPS run cannot (its
# wall fixes must be re-created per run, see drum.in) and is rerun from the
# start unless log.lammps says it finished. Needs lmp (Debian package lammps).
# Writes data/results/lammps_crosscheck/: the two classify JSON, report/, and
# the timing of both runs.
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
summarise=0
[ "${1:-}" = --summarise ] && { summarise=1; shift; }
work="${1:-/tmp/drumseg-lammps}"
name="${2:-B_target_s1}"
state="$top/data/states/first_model/$name.h5"
duration=30
out="$top/data/results/lammps_crosscheck"
mkdir -p "$work" "$out"
deck="$work/lammps_$name"

if [ $summarise = 0 ]; then
  source "$top/data/queue.sh"
  if ! grep -q '^Total wall time' "$deck/log.lammps" 2>/dev/null; then
    "$exe" export lammps --quiet --force --from-state "$state" --duration "$duration" --dump-interval 0.05 --out "$deck" || exit 2
    echo "lammps $name: start $(date -u +%FT%TZ)"
    (cd "$deck" && OMP_NUM_THREADS=1 lmp -in drum.in > lmp.out 2>&1)
    echo "lammps $name: exit $? $(date -u +%FT%TZ)"
  fi
  queue_run "$work" "drumseg_$name" --from-state "$state" --duration "$duration" --output.frame_interval 0.05 \
    --output.average_from 0 --output.wall_sample_interval 0 --output.checkpoint_interval 300 --threads 1
  exit 0
fi

export HDF5_USE_FILE_LOCKING=FALSE
lammps=("$deck/dump.lammpstrj" --dt "$(grep -E '^variable +dt ' "$deck/drum.in" | awk '{print $4}')" --drum "$deck/drum.ini" --heavy-types 2)
"$exe" classify "${lammps[@]}" --json > "$out/lammps_$name.classify.json"
"$exe" classify "$work/drumseg_$name.h5" --json > "$out/drumseg_$name.classify.json"
"$exe" report "$work/drumseg_$name.h5" "${lammps[@]}" --out "$out/report" --force --quiet
rm -f "$out/report/figures/"*.svg
{ echo "LAMMPS ($(grep -m1 '^LAMMPS' "$deck/lmp.out")):"; grep -E '^Loop time|^Total wall time' "$deck/lmp.out"
  echo "drumseg:"; grep -E '^simulate: (done|wrote)|particle-steps/s' "$work/drumseg_$name.log" | tail -2; } > "$out/timing.txt"
cp "$deck/drum.in" "$deck/drum.ini" "$out/"
cat "$out/timing.txt"
