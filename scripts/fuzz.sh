#!/usr/bin/env bash
# Runs every libFuzzer harness of fuzz/ (built by scripts/sanitize.sh in
# build-asan) for SECONDS seconds of wall time each, one per core at a time
# (six harnesses on 2 cores: three rounds, 3 x SECONDS), so that each gets
# its SECONDS of a core; starting from the seed corpus fuzz/corpus/<name>/
# (left unchanged: new inputs go to a scratch corpus). A crash, sanitizer report, leak or timeout fails the run and
# leaves the input in BUILD_DIR/fuzz-artifacts/: add it to
# fuzz/corpus/<name>/ (the fuzz_replay_* tests then run it in every build)
# and fix the bug. Usage:
#   scripts/fuzz.sh [SECONDS] [BUILD_DIR]       (CI: 60 s each; 3 min on 2 cores)
# A long run of one harness, keeping what it finds in the seed corpus:
#   build-asan/fuzz/fuzz_dump -max_total_time=3600 -jobs=2 -workers=2 \
#       -rss_limit_mb=2048 -max_len=16384 fuzz/corpus/dump
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
dir=${2:-build-asan}
targets=(dump dump_gzip config drum hdf5 hdf5_bytes)
for t in "${targets[@]}"; do
  [ -x "$dir/fuzz/fuzz_$t" ] || { echo "fuzz.sh: $dir/fuzz/fuzz_$t not built (clang needed; scripts/sanitize.sh)" >&2; exit 1; }
done
artifacts="$dir/fuzz-artifacts"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
run() {
  local t=$1
  mkdir -p "$scratch/$t"
  # libhdf5 (1.10) leaks on its error paths for damaged files
  # (HDFGroup/hdf5#3790, #6677): the byte-damage harness runs without leak
  # detection, the others with it.
  local asan=$ASAN_OPTIONS
  [ "$t" = hdf5_bytes ] && asan="$asan:detect_leaks=0"
  if ASAN_OPTIONS="$asan" TMPDIR="$scratch" "$dir/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
       -max_len=16384 -print_final_stats=1 -artifact_prefix="$artifacts/$t-" \
       "$scratch/$t" "fuzz/corpus/$t" >"$scratch/$t.log" 2>&1; then
    echo "fuzz $t: ok, $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$scratch/$t.log" | grep -o '[0-9]*$') inputs in ${seconds} s"
  else
    echo "fuzz $t: FAILED (input in $artifacts/)" >&2
    tail -n 40 "$scratch/$t.log" >&2
    return 1
  fi
}
cores=$(nproc)
status=0 running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$cores" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  run "$t" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
