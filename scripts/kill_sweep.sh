#!/usr/bin/env bash
# Kills a small run just before its N-th write (tests/kill_at_write.cpp,
# preloaded) for TRIALS random N, then resumes it, and counts the resumes
# that fail. Prints one line per trial: N, the run's exit code (137: killed),
# the resume's exit code and its error.
#   bash scripts/kill_sweep.sh [BUILD_DIR] [TRIALS]     (default build, 100)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
trials=${2:-100}
drumseg=$build/app/drumseg
lib=$build/tests/libkill_at_write.so
[ -x "$drumseg" ] && [ -f "$lib" ] || { echo "kill_sweep: build drumseg and kill_at_write in $build first" >&2; exit 2; }
args="simulate --light.count 60 --heavy.count 60 --output.frame_interval 0.01 --output.wall_sample_interval 0.0025
      --quiet --duration 0.3 --output.map_theta_bins 1 --output.map_phase_bins 1 --output.block_time 0.1
      --output.checkpoint_interval 0.002"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
KILL_AT_WRITE=0 KILL_AT_WRITE_COUNT=count LD_PRELOAD=$lib "$drumseg" $args --out ref.h5
writes=$(cat count)
echo "# $writes writes in an uninterrupted run"
failed=0
for _ in $(seq "$trials"); do
  rm -f c.h5 c.xdmf
  n=$(( (RANDOM * 32768 + RANDOM) % writes + 1 ))
  set +e
  ( KILL_AT_WRITE=$n LD_PRELOAD=$lib exec "$drumseg" $args --out c.h5 ) 2>/dev/null
  rc=$?
  err=$("$drumseg" simulate --quiet --resume --out c.h5 2>&1 >/dev/null)
  rc2=$?
  set -e
  echo "$n $rc $rc2 $err"
  if [ "$rc" = 137 ] && [ "$rc2" != 0 ] && [[ "$err" != *"start the run again"* ]]; then failed=$((failed + 1)); fi
done
echo "# resumes failed after a kill past the first checkpoint: $failed"
