#!/usr/bin/env python3
"""The calibration screen's table from a drumseg report.json (Markdown on stdout).

    /usr/bin/python3 data/screen_table.py REPORT_DIR/report.json

One row per parameter set (grain diameter, grain-plate friction,
restitution, Young's modulus: the keys data/calibration_screen.sh varies),
one column group per paper case in the report (B, D): drumseg's label, the
transport Q̄ with its error and claim, how far the run had got, and whether
label and roll sense are the paper's. A documented reader of drumseg's
output, not a second analysis: label, Q̄, claim and measured direction come
from the report.json (runs[].pattern, flow.transport (an older report.json:
estimates[]), time_s; paper_reference), and "as the paper" is its
paper_match (analysis::paper_match: the label is the paper's and so is the
measured roll sense). A report.json older than paper_match is refused:
rebuild it with `drumseg report OLD/report.json --out DIR`.
"""
import json
import sys

SET_KEYS = [("light.diameter", "d [mm]", lambda v: f"{1000 * float(v):.1f}"),
            ("contact.plate_friction", "plate μ", lambda v: "= rim" if v == "-1" else v),
            ("contact.restitution", "e", lambda v: "= rim" if v == "-1" else v),
            ("light.youngs", "E [Pa]", lambda v: f"{float(v):.0e}")]


def transport(run):
    if "flow" in run:
        return run["flow"]["transport"]
    return next(e for e in run["estimates"] if e["name"] == "transport")  # an older report.json


def cell(run, match):
    t = transport(run)
    same = match["pattern"] and match["roll"]
    ran = run["time_s"]["last"]
    se = "∞" if t["std_error"] == "inf" else f"{t['std_error']:.1f}"
    return (f"{run['pattern']}, {t['Qbar']:+.1f} ± {se} ({t['claim']}), "
            f"Φ {run.get('filling', run)['Phi_measured']:.2f}, N {run['grains']['heavy'] + run['grains']['light']}, "
            f"{ran:.0f} s{' — **as the paper**' if same else ''}")


def main(path):
    report = json.load(open(path))
    papers = {p["case"]: p for p in report["paper_reference"]}
    if "paper_match" not in report:
        sys.exit(f"{path}: report.json without paper_match; rebuild it with drumseg report OLD/report.json --out DIR")
    matches = {m["file"]: m for m in report["paper_match"]}
    sets, cases = {}, []
    for run in report["runs"]:
        key = tuple(f(run["parameters"].get(k, "?")) for k, _, f in SET_KEYS)
        case = run["paper_case"]
        if case not in cases:
            cases.append(case)
        sets.setdefault(key, {})[case] = run
    cases.sort()
    print("| " + " | ".join(h for _, h, _ in SET_KEYS) + " | "
          + " | ".join(f"{c} (paper: {papers[c]['pattern']}, {'no' if papers[c]['convection'] == 'none' else papers[c]['convection']} roll)" for c in cases) + " |")
    print("|" + "---|" * (len(SET_KEYS) + len(cases)))
    for key in sorted(sets):
        row = [cell(sets[key][c], matches[sets[key][c]["file"]]) if c in sets[key] else "—" for c in cases]
        print("| " + " | ".join(key) + " | " + " | ".join(row) + " |")
    print()
    print("Each cell: drumseg's label, the transport Q̄ [s⁻¹] ± its blocking-scan error "
          "(its claim), the measured Φ, the grains, and the run's length; "
          "the window is the report's (the last half of each run unless a steady state is found).")


if __name__ == "__main__":
    main(sys.argv[1])
