#!/usr/bin/env python3
"""The verdict table of the paper cases from a drumseg report.json (Markdown on stdout).

    python3 data/verdict_table.py MAIN/report.json [CHECKS/report.json ...]

Rows: the drumseg runs of the first report; then, in a second table, the
drumseg runs (files) of the others that are not in the first (sensitivity
runs, seeds, copies of a run at an earlier length: "CASE (FOLDER/STEM)" when
the file's stem is not the case or it lies in WORKDIR/cross/).
LAMMPS dumps of any report fill the LAMMPS column of the run they copy.

One row per drumseg run: N, target (nominal) and measured Phi, mu, the
paper's pattern and Q̄ sign at that Phi, drumseg's label, the eulerian-lab Q̄
(the paper's Eq. 6, in situ: uniform in phase) and the transport
(Lagrangian) Q̄, the LAMMPS run of the same mu and Phi where there is one,
Eq. 4's direction at the measured Phi, the report's verdict (by the Q̄ the
label used: the transport unless --flow said otherwise), the transport's own
verdict against Eq. 4, the averaging window and the time to result.

A documented reader of drumseg's output, not a second analysis: every claim
and verdict comes from the report.json (runs[]: grains, filling.Phi_nominal,
filling.Phi_measured (an older report.json: both at the top), paper_case
(the paper case drumseg matched), mu, pattern, theory.direction, verdict, time_s, parameters,
and per estimate flow{name: ...} (an older report.json: estimates[] with a
name): Qbar, std_error ("inf" below 2 blocks), claim, direction and verdict, the
rules of analysis/significance.h and analysis/theory_comparison.h). A
report.json of a drumseg older than the per-estimate claims and verdicts is
refused: rebuild it with `drumseg report OLD/report.json --out DIR`, which
judges it by today's rules.

A report.json of an older drumseg names the estimates "in-situ" (drum boxes
summing lab v_z, whose column sum is eulerian-lab's while no grain leaves the
column) and "stroboscopic" (= transport); both are read.
"""
import json
import math
import os
import sys


def pm(q, se):
    if q is None:
        return "n/a"
    if se is None or se == "inf" or not math.isfinite(se):  # "inf": fewer than 2 blocks
        return f"{q:+.1f} (no error: < 2 blocks)"
    return f"{q:+.1f} ± {se:.1f}"


OLD_NAMES = {"eulerian-lab": "in-situ", "transport": "stroboscopic"}


def flow_of(run):
    """The run's estimates by name: "flow", or an older report.json's "estimates" list."""
    return run["flow"] if "flow" in run else {e["name"]: e for e in run.get("estimates", [])}


def estimate(run, name):
    """Qbar, std_error, the sense it shows and its verdict (Nones when the run has none)."""
    for wanted in (name, OLD_NAMES.get(name)):
        e = flow_of(run).get(wanted)
        if e is not None:
            if not all(k in e for k in ("claim", "direction", "verdict")):
                sys.exit(f'{run["file"]}: report.json without per-estimate claims and verdicts; '
                         "rebuild it with drumseg report OLD/report.json --out DIR")
            shown = e["claim"] if e["claim"] == "window too short" else e["direction"]
            return e.get("Qbar"), e.get("std_error"), shown, e["verdict"]
    return None, None, "none", "n/a"


def table(rows, peers, paper):
    print("| case | N | Φ target | Φ measured | μ | paper | drumseg label | Q̄ eulerian-lab [s⁻¹] | Q̄ transport [s⁻¹] "
          "| LAMMPS | Eq. 4 | verdict (label's Q̄) | transport vs Eq. 4 | window [s] | run wall [s] (particle-steps/s) |")
    print("|" + "---|" * 15)
    for r in rows:
        n = r["grains"]["heavy"] + r["grains"]["light"]
        filling = r.get("filling", r)  # an older report.json: flat fields
        nominal = filling.get("Phi_nominal")
        p = paper.get(r.get("paper_case"))  # drumseg's match (analysis::paper_case_near); "" for none
        paper_text = "—"
        if p:
            sign = {"none": "no convection", "ccw": "Q̄ < 0 (ccw)", "cw": "Q̄ > 0 (cw)"}[p["convection"]]
            paper_text = f'{p["pattern"]}, {sign}'
        qi, si, ci, _ = estimate(r, "eulerian-lab")
        qs, ss, cs, transport = estimate(r, "transport")
        peer_text = "—"
        for d in peers:
            if abs(d["mu"] - r["mu"]) < 1e-9 and d["case"].startswith(r["case"] + "_"):
                q, s, c, _ = estimate(d, "transport")
                peer_text = f'{d["pattern"]}, transport {pm(q, s)} ({c})'
        params = r.get("parameters", {})
        wall = params.get("run.wall_seconds")
        rate = params.get("run.particle_steps_per_second")
        time_text = f"{float(wall):.0f} ({float(rate):.2g})" if wall and rate else "n/a"
        t = r["time_s"]
        window = f'{t["from"]:.1f}–{t["to"]:.1f} ({t.get("window_source", "")})'
        theory = r["theory"]["direction"] if isinstance(r.get("theory"), dict) else ""
        stem = os.path.splitext(os.path.basename(r["file"]))[0]
        folder = os.path.basename(os.path.dirname(r["file"]))
        name = r["case"] if stem == r["case"] and folder != "cross" else f'{r["case"]} ({folder}/{stem})'
        print(f'| {name} | {n} | {nominal:.2f} | {filling["Phi_measured"]:.3f} | {r["mu"]:g} | {paper_text} '
              f'| {r["pattern"]} | {pm(qi, si)} ({ci}) | {pm(qs, ss)} ({cs}) | {peer_text} '
              f'| {theory} | {r["verdict"]} | {transport} | {window} | {time_text} |')


def main(paths):
    reports = [json.load(open(p)) for p in paths]
    paper = {c["case"]: c for c in reports[0].get("paper_reference", [])}
    peers = [r for rep in reports for r in rep["runs"] if r.get("format") == "lammps-dump"]
    main_rows = [r for r in reports[0]["runs"] if r.get("format") == "drumseg-hdf5"]
    table(main_rows, peers, paper)
    seen = {r["file"] for r in main_rows}
    extra = [r for rep in reports[1:] for r in rep["runs"] if r.get("format") == "drumseg-hdf5" and r["file"] not in seen]
    if extra:
        print()
        table(extra, peers, paper)


if __name__ == "__main__":
    main(sys.argv[1:])
