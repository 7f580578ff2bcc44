#!/usr/bin/env bash
# Rewrites the states shipped before /parameters had its digest (first_model/,
# counts_default/, calibrated_*/) in today's file format: `drumseg state`
# of each, which keeps the grains, the config, state.made_by and the
# checkpoint, spells out the keys those runs left at their defaults, and
# seals /parameters with its digest (a changed value is then refused). The
# script checks that every dataset of the old file is in the new one with
# the same values, then replaces the old file and remakes index.csv.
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
    "$py" - "$old" "$new" <<'PY'
import sys, h5py, numpy as np
old, new = (h5py.File(p, "r") for p in sys.argv[1:3])
sets = {}
old.visititems(lambda n, o: sets.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
def pairs(blob):  # a slot's config: key NUL value NUL ...
    words = bytes(blob.ravel()).rstrip(b"\0").split(b"\0")
    return dict(zip(words[0::2], words[1::2]))
for name, values in sets.items():
    if name not in new:
        sys.exit(f"{sys.argv[1]}: {name} is missing from the rewritten state")
    if name.endswith("/parameters"):  # the rewritten one spells out the defaults too
        was, now = pairs(values), pairs(new[name][()])
        same = all(now.get(k) == v for k, v in was.items())
    else:
        same = np.array_equal(new[name][()], values)
    if not same:
        sys.exit(f"{sys.argv[1]}: {name} differs in the rewritten state")
text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
for k, v in old["parameters"].attrs.items():
    if text(new["parameters"].attrs[k]) != text(v):
        sys.exit(f"{sys.argv[1]}: parameter {k} differs in the rewritten state")
if "drumseg.digest" not in new["parameters"].attrs:
    sys.exit(f"{sys.argv[1]}: the rewritten state has no digest")
PY
    mv "$new" "$old"
    echo "sealed ${old#$top/}"
  done
  "$py" "$top/data/states_index.py" "$dir" > "$dir/index.csv"
done
