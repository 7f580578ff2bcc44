#!/usr/bin/env bash
# Rewrites the states shipped before /parameters had its digest (first_model/,
# counts_default/, calibrated_*/) in today's file format: `drumseg state`
# of each, which keeps the grains, the config, state.made_by and the
# checkpoint, spells out the keys those runs left at their defaults, and
# seals /parameters with its digest (a changed value is then refused).
# data/compare_states.py checks that every dataset and every attribute of
# the old file is in the new one with the same values; then the old file is
# replaced and index.csv remade. (Checked again after the rewrite of
# 2026-12-25 against the files of e347daa: all 18 the same.)
# Seconds of one core. Usage: bash data/seal_states.sh [DRUMSEG]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
drumseg=${1:-$top/build/app/drumseg}
py=/usr/bin/python3
for dir in "$top"/data/states/first_model "$top"/data/states/counts_default "$top"/data/states/calibrated_*; do
  for old in "$dir"/*.h5; do
    new=$(mktemp --suffix=.h5)
    rm -f "$new"
    "$drumseg" state "$old" --out "$new" >/dev/null
    "$py" "$top/data/compare_states.py" "$old" "$new"
    mv "$new" "$old"
    echo "sealed ${old#$top/}"
  done
  "$py" "$top/data/states_index.py" "$dir" > "$dir/index.csv"
done
