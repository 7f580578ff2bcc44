#!/usr/bin/env bash
# Additions to data/run_science.sh (called at its end), one thread
# per run:
#   crossing  Eq. 4's zero crossing: mu = 0.28 at target Phi 0.15, 0.2, 0.25 and
#             the Phi 0.3 run extended to 60 s (Phi* = 0.377; its 20 s file
#             is kept in WORKDIR/cross/ for the LAMMPS cross-check); mu = 0.1 at
#             0.15, 0.2 and 0.25, all 40 s (vibrated, these beds measure
#             Phi 0.05-0.1 above their target). mu = 0.1 cannot be run below its Phi* = 0.150:
#             Phi = phi/pi with H_f = R(1 - cos phi) means Phi 0.150 is a bed
#             5.4 mm (1.35 d) high, and one grain alone already measures
#             Phi = 0.128 (a target of 0.08 settled 1 + 1 grains)
#   long      cases B and C extended to 140 s (parameters.md: steady from
#             30-130 s); C, still turning over at 100 s (heavy centre 5 mm
#             above the light, falling 6 mm per 10 s), then to 180 s
#   sens      E = 1e8 and e = 0.8 at the strongly convecting case D (1341 +
#             1341 grains, settled Phi 0.93; 1320 + 1320 at E = 1e8), 20 s
#   seeds     case A (target 0.48) with seeds 2 and 3, 30 s (the seed-1 run
#             is steady from 5 s; 30 s keeps 500 periods after that); case D
#             with seed 2 (1330 + 1330 grains), 20 s
#   phi060    mu = 0.28, Phi 0.6 (in-situ and stroboscopic Q̄ of opposite
#             sign after 20 s) extended to 60 s (20 s file kept, as above)
#   seed_b2, seed_c2  cases B and C with seed 2, as long as seed 1
#   long_d    case D extended from 30 to 60 s, so that its average (the second
#             half when no steady state is found) covers >= 500 periods; its
#             convection collapsed at about 42 s, so on to 75 s; still not
#             steady at 75 s, so on to 180 s (steady from 95 s)
#   seed_c3   case C with seed 3, 180 s, then 240 s
#
# Two streams run side by side; reruns skip what is complete and resume what
# was interrupted. Named stages run just those, in order (e.g. while B and C
# are still being extended by hand):
#
#   bash data/run_science_more.sh [WORKDIR [STAGE...]]   (default /tmp/drumseg-science)
#   STAGE: crossing_a crossing_b long_b long_c sens_d (= sens_d_e08 sens_d_E1e8)
#          seeds_a (= seed_a2 seed_a3) seed_d2 seed_b2 seed_c2 seed_c3 phi060 long_d
set -uo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
work="${1:-/tmp/drumseg-science}"
mkdir -p "$work/sweep" "$work/sens" "$work/seeds"
source "$top/data/first_model.sh"
common=(--average-from 2 --output.block_time 1 --output.frame_interval 0.02 --threads 1 "${first_model[@]}")
sweep() { "$exe" sweep --out "$work/sweep" "${common[@]}" "$@"; }
# Continue a run to `duration` seconds unless it is complete that far.
extend() {
  local file="$1" duration="$2"
  /usr/bin/python3 - "$file" "$duration" <<'PY' || "$exe" simulate --resume --duration "$duration" --threads 1 --out "$file"
import h5py, sys
f = h5py.File(sys.argv[1], "r")
d = f["parameters"].attrs["run.duration"]
done = int(f.attrs.get("complete", 0)) == 1 and float(d.decode() if isinstance(d, bytes) else d) >= float(sys.argv[2])
sys.exit(0 if done else 1)
PY
}

# A 20 s run that is extended is first copied to WORKDIR/cross/, for the
# LAMMPS cross-checks of 20 s.
keep_20s() {
  mkdir -p "$work/cross"
  [ -e "$work/cross/$1.h5" ] || cp "$work/sweep/$1.h5" "$work/cross/$1.h5"
}
crossing_a() {
  sweep --mu 0.28 --Phi 0.15,0.2,0.25 --duration 40
  keep_20s phi030_mu028
  extend "$work/sweep/phi030_mu028.h5" 60
}
crossing_b() { sweep --mu 0.1 --Phi 0.15,0.2,0.25 --duration 40; }
long_b() { extend "$work/sweep/phi073_mu028.h5" 140; }
long_c() { extend "$work/sweep/phi087_mu028.h5" 140; extend "$work/sweep/phi087_mu028.h5" 180; }
# E = 1e8 grains overlap less: 1341 + 1341 do not fit (the pour stalled at
# 1306 heavy grains in), so that run has 1320 + 1320.
d_sens=(--case.nominal_Phi 0.95 --contact.friction 0.28 --run.duration 20 --output.average_from 2
        --output.block_time 1 --output.frame_interval 0.02 --output.wall_sample_interval 0 --threads 1)
sens_d_e08() {
  local r
  [ -e "$work/sens/phi095_e08.h5" ] && r=--resume || r=
  "$exe" simulate "${d_sens[@]}" --light.count 1341 --heavy.count 1341 --case.name phi095_mu028_e08 \
    --contact.restitution 0.8 --out "$work/sens/phi095_e08.h5" $r
}
sens_d_E1e8() {
  local r
  [ -e "$work/sens/phi095_E1e8.h5" ] && r=--resume || r=
  "$exe" simulate "${d_sens[@]}" --light.count 1320 --heavy.count 1320 --case.name phi095_mu028_E1e8 \
    --light.youngs 1e8 --heavy.youngs 1e8 --wall.youngs 1e8 --run.dt 3.98e-6 --out "$work/sens/phi095_E1e8.h5" $r
}
sens_d() { sens_d_e08; sens_d_E1e8; }
seed_a() {
  local s="$1" r
  local f="$work/seeds/phi048_mu028_seed$s.h5"
  [ -e "$f" ] && r=--resume || r=
  "$exe" simulate --case.name "phi048_mu028_seed$s" --case.target_Phi 0.48 --run.seed "$s" --contact.friction 0.28 \
    --run.duration 30 --output.average_from 2 --output.block_time 1 --output.frame_interval 0.02 \
    --output.wall_sample_interval 0 --threads 1 --out "$f" $r
}
seed_a2() { seed_a 2; }
seed_a3() { seed_a 3; }
seeds_a() { seed_a2; seed_a3; }
# Case D with seed 2, 20 s, like its sensitivity runs (1330 + 1330: with
# another seed 1341 + 1341 may not fit).
seed_d2() {
  local r f="$work/seeds/phi095_mu028_seed2.h5"
  [ -e "$f" ] && r=--resume || r=
  "$exe" simulate "${d_sens[@]}" --light.count 1330 --heavy.count 1330 --run.seed 2 \
    --case.name phi095_mu028_seed2 --out "$f" $r
}
# Cases B and C with seed 2 at the seed-1 runs' counts (1246 and 1294
# pairs) and lengths, resumable (each
# 2-2.5 h of a core).
seed_bc() {  # NAME PAIRS DURATION [SEED, default 2]
  local name="$1" n="$2" t="$3" seed="${4:-2}" r
  local f="$work/seeds/${name}_mu028_seed$seed.h5"
  [ -e "$f" ] && r=--resume || r=
  "$exe" simulate --case.name "${name}_mu028_seed$seed" --case.nominal_Phi "0.${name#phi0}" --light.count "$n" \
    --heavy.count "$n" --run.seed "$seed" --contact.friction 0.28 --run.duration "$t" --output.average_from 2 \
    --output.block_time 1 --output.frame_interval 0.02 --output.wall_sample_interval 0 --threads 1 --out "$f" $r
}
seed_b2() { seed_bc phi073 1246 140; }
seed_c2() { seed_bc phi087 1294 180; }
# Seeds 1 and 2 of C disagree (heavy core from 60-110 s / arrested, heavy on
# top for 180 s): a third seed, 140 s first, then to 180 s as
# the other two; it began to turn over at 140-180 s, so on to 240 s (the
# 180 s file kept in WORKDIR/cross/).
seed_c3() {
  local f="$work/seeds/phi087_mu028_seed3.h5"
  seed_bc phi087 1294 140 3
  extend "$f" 180
  [ -e "$work/cross/phi087_mu028_seed3_180s.h5" ] || cp "$f" "$work/cross/phi087_mu028_seed3_180s.h5"
  extend "$f" 240
}
phi060() {
  keep_20s phi060_mu028
  extend "$work/sweep/phi060_mu028.h5" 60
}
long_d() {
  [ -e "$work/cross/phi095_mu028_30s.h5" ] || cp "$work/sweep/phi095_mu028.h5" "$work/cross/phi095_mu028_30s.h5"
  extend "$work/sweep/phi095_mu028.h5" 60
  extend "$work/sweep/phi095_mu028.h5" 75
  # Still not steady at 75 s (convection collapsed at 42 s, heavy grains
  # sinking on): on to 180 s, the 75 s file kept as above.
  [ -e "$work/cross/phi095_mu028_75s.h5" ] || cp "$work/sweep/phi095_mu028.h5" "$work/cross/phi095_mu028_75s.h5"
  extend "$work/sweep/phi095_mu028.h5" 180
}
stream_one() { crossing_a; long_b; sens_d; seed_b2; long_d; }
stream_two() { crossing_b; long_c; seeds_a; seed_d2; phi060; seed_c2; seed_c3; }
if [ $# -ge 2 ]; then
  for stage in "${@:2}"; do "$stage"; done
else
  stream_one > "$work/more_one.log" 2>&1 &
  stream_two > "$work/more_two.log" 2>&1
  wait
fi
