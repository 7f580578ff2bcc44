#!/usr/bin/env bash
# run.dt = auto against dt = 1e-5 s on the drum's statistics: drum-2400,
# monodisperse lattice and polydisperse pour (spread 0.05), SEEDS seeds
# (default 1-12) of TIME s (default 5) at each dt; each seed's bed is filled
# at 1e-5 s, so the two time steps start from the same bed (paired).
#
#   bash bench/run_dt_agreement.sh OUTDIR [mono|poly|both] [TIME] [SEEDS] [DTS]
#   /usr/bin/python3 bench/dt_agreement_compare.py OUTDIR [OUT.md]
#
# DTS: the time steps, default "1e-5 auto" (1e-5 s is the reference); one
# bed per core: `... OUTDIR mono &` and `... OUTDIR poly &`. A file already
# complete is kept.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUM_AGREEMENT:-$top/build/bench/drum_agreement}"
out=$1 which=${2:-both} time=${3:-5} seeds=${4:-1,2,3,4,5,6,7,8,9,10,11,12} dts=${5:-1e-5 auto}
mkdir -p "$out"
for bed in mono poly; do
  [[ $which == both || $which == "$bed" ]] || continue
  spread=0; [[ $bed == poly ]] && spread=0.05
  for dt in $dts; do
    file="$out/${bed}_dt_${dt}.txt"
    [[ -s $file ]] && grep -q '^throughput' "$file" && continue  # done
    "$exe" --time "$time" --seeds "$seeds" --spread "$spread" --dt "$dt" > "$file.part"
    mv "$file.part" "$file"
  done
done
