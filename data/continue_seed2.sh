#!/usr/bin/env bash
# The two seeds-2 runs of data/run_cases.sh that an ended session stopped
# (B_target_s2 at t = 108.55 s, D_target_s2 at 67.57 s), continued from the
# states shipped at that stop (commit 012ecd1, data/states/counts_default/
# in_progress/), as data/results/cases/ has them: B for 30 s more (to
# 138.55 s: a window of 30 s after the paper's 105 s), D to 155 s. A
# continued run equals the extended run bitwise (StateCli.
# ContinuedRunEqualsTheExtendedRunBitwise), so these are run_cases.sh's runs,
# with frames from the state's time on. One thread each, 8 and 30 min.
#
#   bash data/continue_seed2.sh [WORKDIR]   (default /tmp/drumseg-seed2)
#   then: drumseg classify WORKDIR/B_target_s2.h5 --json, the same for D
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
work="${1:-/tmp/drumseg-seed2}"
source "$top/data/queue.sh"
mkdir -p "$work"
for run in "B_target_s2 30" "D_target_s2 87.43"; do
  read -r name more <<<"$run"
  if queue_complete "$work/$name.h5"; then echo "$name: complete"; continue; fi
  state="$work/$name.state.h5"
  [ -e "$state" ] || git -C "$top" show "012ecd1:data/states/counts_default/in_progress/$name.h5" > "$state"
  args=(--from-state "$state" --duration "$more" --output.checkpoint_interval 300 --threads 1)
  [ -e "$work/$name.h5" ] && args=(--resume)  # an interrupted continuation goes on
  "$exe" simulate "${args[@]}" --out "$work/$name.h5" >> "$work/$name.log" 2>&1 &
done
wait
