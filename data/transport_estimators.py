#!/usr/bin/env python3
"""Why the in-situ (Eulerian, Eq. 6) and the stroboscopic (Lagrangian) Q̄ differ.

    PYTHONPATH=build/python /usr/bin/python3 data/transport_estimators.py OUT_DIR REPORT.json [REPORT.json ...]

A documented analysis script over drumseg: for every drumseg-hdf5 run of the
reports (its file must still exist; the averaging window is the report's) it
sets beside each other
  - the report's in-situ Q̄ (its eulerian-lab estimate; an older report's
    "in-situ") and drumseg's transport (stroboscopic) Q̄ of the same window
    (`drumseg.analyze(path, from_=..., to=...)`, analysis/flow_rate.h);
  - drumseg's period-mean Eulerian Q̄ of the same window (its
    "period-mean-eulerian" estimate, analysis/period_mean.h): each grain's
    position averaged over cycles of k frames spanning a whole number of
    periods (5 frames of 0.02 s = 2 periods at 20 Hz), then Eq. 6's flux of
    these smoothed trajectories. It is Eq. 6 with the motion inside a period
    removed.
Standard errors are drumseg's (the blocking scan, analysis/blocking.h); each
value is [mean, se, window too short]. If the period-mean Eulerian Q̄
agrees with the stroboscopic one and not with the in-situ one, the in-situ -
stroboscopic difference comes from correlations inside a period (the
bounce), not from the two estimators sampling different grains.

Writes OUT_DIR/estimators.json, OUT_DIR/estimators.md (a table) and, with
gnuplot, OUT_DIR/estimators.png (the three Q̄ against Phi for each mu; the
report's runs only, the checks' runs are in the table).
Boxes: drumseg's Q_z,j grid (`drumseg.flow_boxes`) on the centre line from
the drum bottom. The last column is drumseg's paired difference of the
frames' eulerian-lab Eq. 6 and the period-mean Eulerian Q̄, cycle by cycle
(its `frames_minus_paired`, analysis/period_mean.h): the flux of the motion
inside a period.
"""
import json
import os
import subprocess
import sys

import drumseg  # PYTHONPATH=build/python

COUNT, HALF_WIDTH, L_Z = (drumseg.flow_boxes[k] for k in ("count", "half_width_m", "height_m"))


def std_error(e):
    """An estimate's standard error; None for "inf" (fewer than 2 blocks)."""
    return None if e.get("std_error") == "inf" else e.get("std_error")


def triple(e):
    """[Q̄, se, window too short] of one of drumseg's estimates."""
    return [e["Qbar"], std_error(e), e["window_too_short"]]


def estimators(path, t_from, t_to):
    """drumseg's transport (stroboscopic) and period-mean Eulerian Q̄ over [t_from, t_to]."""
    flow = drumseg.analyze(path, from_=t_from, to=t_to)["flow"]
    pm = flow["period-mean-eulerian"]
    period_mean = triple(pm)
    if "unavailable" in pm:  # no estimate: n/a in the table, no point in the figure
        print(f"transport_estimators: {path}: {pm['unavailable']}", file=sys.stderr)
        period_mean = [None, None, True]
    paired = pm.get("frames_minus_paired", {}).get("eulerian-lab")
    frames_minus = [None, None, False] if paired is None or period_mean[0] is None else \
        [paired["Qbar"], None if paired["std_error"] == "inf" else paired["std_error"], False]
    return {"frames_per_cycle": pm["frames_per_cycle"], "stroboscopic": triple(flow["transport"]),
            "period_mean_eulerian": period_mean, "frames_minus_period_mean": frames_minus,
            "column_grains": flow["eulerian-drum"]["column_grains"]}


# A report.json of an older drumseg: "in-situ" (drum boxes summing lab v_z;
# its column sum is eulerian-lab's while no grain leaves the column) and
# "stroboscopic" (= transport).
OLD_NAMES = {"eulerian-lab": "in-situ", "transport": "stroboscopic"}


def estimate(run, name):
    flow = run["flow"] if "flow" in run else {e["name"]: e for e in run.get("estimates", [])}
    for wanted in (name, OLD_NAMES.get(name)):
        if wanted in flow:
            e = flow[wanted]
            return [e.get("Qbar"), std_error(e), e.get("claim") == "window too short"]
    return [None, None, False]


def pm(v):
    q, se, short = v
    if q is None:
        return "n/a"
    return f"{q:+.1f} ± " + ("inf" if se is None else f"{se:.1f}") + (" (window too short)" if short else "")


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    rows, seen = [], set()
    for report in sys.argv[2:]:
        for r in json.load(open(report))["runs"]:
            if r.get("format") != "drumseg-hdf5" or r["file"] in seen:
                continue
            seen.add(r["file"])
            if not os.path.exists(r["file"]):
                print(f"transport_estimators: {r['file']} is gone, skipped", file=sys.stderr)
                continue
            e = estimators(r["file"], r["time_s"]["from"], r["time_s"]["to"])
            e.update(file=r["file"], case=r["case"], mu=r["mu"], Phi_measured=r.get("filling", r)["Phi_measured"],
                     window_s=[r["time_s"]["from"], r["time_s"]["to"]], in_situ=estimate(r, "eulerian-lab"),
                     stroboscopic_report=estimate(r, "transport"))
            rows.append(e)
            print(f"{e['case']:22s} Phi {e['Phi_measured']:.3f}  in-situ {pm(e['in_situ']):>16s}  "
                  f"strobe {pm(e['stroboscopic']):>16s}  period-mean {pm(e['period_mean_eulerian']):>16s}",
                  file=sys.stderr)
    first_report = {r["file"] for r in json.load(open(sys.argv[2]))["runs"]}
    rows.sort(key=lambda e: (-e["mu"], e["Phi_measured"]))
    figure(out, [e for e in rows if e["file"] in first_report])
    json.dump({"boxes": {"count": COUNT, "half_width_m": HALF_WIDTH, "height_m": L_Z}, "runs": rows},
              open(os.path.join(out, "estimators.json"), "w"), indent=1)
    with open(os.path.join(out, "estimators.md"), "w") as md:
        md.write("| case | μ | Φ measured | window [s] | Q̄ in-situ (Eq. 6) | Q̄ stroboscopic | "
                 "Q̄ period-mean Eulerian | frames' Eq. 6 − period-mean (paired) |\n|---|---|---|---|---|---|---|---|\n")
        for e in rows:
            md.write(f"| {e['case']} | {e['mu']} | {e['Phi_measured']:.3f} | {e['window_s'][0]:.1f}–"
                     f"{e['window_s'][1]:.1f} | {pm(e['in_situ'])} | {pm(e['stroboscopic'])} | "
                     f"{pm(e['period_mean_eulerian'])} | {pm(e['frames_minus_period_mean'])} |\n")


def figure(out, rows):
    """Q̄(Phi): in-situ, stroboscopic, period-mean Eulerian; one panel per mu."""
    mus = sorted({e["mu"] for e in rows}, reverse=True)
    with open(os.path.join(out, "estimators.dat"), "w") as dat:
        dat.write("# mu Phi in_situ se strobe se period_mean se  (one block per mu)\n")
        for mu in mus:
            for e in (e for e in rows if e["mu"] == mu and None not in e["in_situ"][:2] + e["stroboscopic"][:2]
                      + e["period_mean_eulerian"][:2]):
                dat.write(f"{mu} {e['Phi_measured']:.4f} {e['in_situ'][0]:.3f} {e['in_situ'][1]:.3f} "
                          f"{e['stroboscopic'][0]:.3f} {e['stroboscopic'][1]:.3f} "
                          f"{e['period_mean_eulerian'][0]:.3f} {e['period_mean_eulerian'][1]:.3f}\n")
            dat.write("\n\n")
    panels = []
    for i, mu in enumerate(mus):
        panels.append(
            f"set title 'mu = {mu}'; "
            f"plot 0 lc 'gray' notitle, "
            f"d u ($2-0.003):3:4 index {i} w yerrorlines pt 7 lc rgb '#c0392b' t 'in-situ (Eq. 6, fixed boxes)', "
            f"d u 2:5:6 index {i} w yerrorlines pt 5 lc rgb '#2471a3' t 'stroboscopic (grain displacement)', "
            f"d u ($2+0.003):7:8 index {i} w yerrorlines pt 9 dt 2 lc rgb '#239b56' t 'Eq. 6 of period-mean trajectories'")
    script = (f"set terminal pngcairo size 1400,{520 * len(mus)} font 'DejaVu Sans,12'; "
              f"set output '{os.path.join(out, 'estimators.png')}'; d = '{os.path.join(out, 'estimators.dat')}'; "
              f"set multiplot layout {len(mus)},1; set grid; set key top left; "
              f"set xlabel 'measured Phi'; set ylabel 'Qbar [1/s]  (> 0: cw)'; set yrange [-150:400]; set xrange [0.2:1.0]; "
              + "; ".join(panels) + "; unset multiplot")
    try:
        subprocess.run(["gnuplot", "-e", script], check=True)
    except (OSError, subprocess.CalledProcessError) as err:
        print(f"transport_estimators: no figure ({err})", file=sys.stderr)


if __name__ == "__main__":
    main()
