#!/usr/bin/env bash
# Grain diameter d for which the paper's grain counts fill the drum to the
# paper's Phi: pour and settle (no vibration) each of the four cases at the
# paper's counts for d = 4.0 ... 4.6 mm and two seeds, and measure the settled
# Phi (drumseg analyze: filling.Phi_measured, from the bed's filling height).
# Both species get the same d; everything else is the default material table.
# Writes data/results/calibration/diameter_fill.csv and diameter_fill.json
# (the d at which each case's settled Phi crosses the paper's, interpolated).
# About 60 fills of 5-10 s of one core each.
#
#   bash data/calibrate_diameter.sh [WORKDIR]    (default /tmp/drumseg-dcal)
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
exe="${DRUMSEG:-$top/build/app/drumseg}"
source "$top/data/first_model.sh"
work="${1:-/tmp/drumseg-dcal}"
out="$top/data/results/calibration"
source "$top/data/case_ini.sh"
mkdir -p "$work" "$out"
csv="$out/diameter_fill.csv"
echo "case,Phi_paper,N_heavy,N_light,d_mm,seed,Phi_settled,H_f_mm,refused" > "$csv"
# case letter and its case file, which holds the paper's Phi and grain counts
cases=("A phi048_mu028" "B phi073_mu028" "C phi087_mu028" "D phi095_mu028")
for c in "${cases[@]}"; do
  read -r letter ini <<<"$c"
  ini="$top/data/cases/$ini.ini"
  phi=$(ini_value "$ini" case.nominal_Phi)
  nh=$(ini_value "$ini" heavy.count)
  nl=$(ini_value "$ini" light.count)
  for d in 4.0 4.1 4.2 4.3 4.4 4.5 4.6; do
    for seed in 1 2; do
      run="$work/${letter}_d${d}_s${seed}"
      dm=$(/usr/bin/python3 -c "print($d/1000)")
      if [ ! -s "$run/summary.json" ]; then
        "$exe" simulate --quiet --force --light.count "$nl" --heavy.count "$nh" \
          --light.diameter "$dm" --heavy.diameter "$dm" --run.seed "$seed" --run.duration 0 "${first_model[@]}" \
          --out "$run.h5" 2>"$run.err" || { echo "$letter,$phi,$nh,$nl,$d,$seed,,,\"$(tail -1 "$run.err" | tr -d '"')\"" >>"$csv"; continue; }
        rm -rf "$run"
        "$exe" analyze "$run.h5" --out "$run" >/dev/null 2>&1
      fi
      /usr/bin/python3 - "$run/summary.json" "$letter,$phi,$nh,$nl,$d,$seed" >>"$csv" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))["filling"]
print(f"{sys.argv[2]},{f['Phi_measured']:.4f},{1000 * f['H_f_m']:.2f},")
PY
    done
  done
  echo "calibrate_diameter: case $letter done" >&2
done
/usr/bin/python3 - "$csv" "$out/diameter_fill.json" <<'PY'
# d at which the seed-mean settled Phi reaches the paper's Phi (linear
# interpolation between the two bracketing diameters; null if not bracketed).
import csv, json, sys
# Fills the config refuses (grains that cannot fit) have no Phi_settled.
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["Phi_settled"]]
result = {}
for letter in sorted({r["case"] for r in rows}):
    rs = [r for r in rows if r["case"] == letter]
    target = float(rs[0]["Phi_paper"])
    ds = sorted({float(r["d_mm"]) for r in rs})
    mean = {d: sum(float(r["Phi_settled"]) for r in rs if float(r["d_mm"]) == d) /
               sum(1 for r in rs if float(r["d_mm"]) == d) for d in ds}
    spread = {d: max(float(r["Phi_settled"]) for r in rs if float(r["d_mm"]) == d) -
                 min(float(r["Phi_settled"]) for r in rs if float(r["d_mm"]) == d) for d in ds}
    d_star = None
    for a, b in zip(ds, ds[1:]):
        if (mean[a] - target) * (mean[b] - target) <= 0 and mean[a] != mean[b]:
            d_star = a + (target - mean[a]) * (b - a) / (mean[b] - mean[a])
            break
    result[letter] = {"Phi_paper": target, "N_per_species": int(rs[0]["N_heavy"]),
                      "Phi_settled_by_d_mm": {f"{d:.1f}": round(mean[d], 4) for d in ds},
                      "seed_spread_by_d_mm": {f"{d:.1f}": round(spread[d], 4) for d in ds},
                      "d_star_mm": None if d_star is None else round(d_star, 3)}
json.dump(result, open(sys.argv[2], "w"), indent=1)
for k, v in result.items():
    print(k, v["Phi_paper"], "d* =", v["d_star_mm"], "mm;", v["Phi_settled_by_d_mm"])
PY
