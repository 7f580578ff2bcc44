"""The verdict's ensembles (data/run_ensembles.sh): a `drumseg report` of each
paper case's complete runs over the paper's window (from its stable time to
the end, 25 s: A from 30 s, B from 105 s, C and D from 130 s), and one table.

  /usr/bin/python3 data/ensemble_summary.py WORKDIR OUTDIR

OUTDIR/<case>/report.md, report.json: the report of that case's runs (its
"ensembles" entry: each structure's and roll sense's share with 95 % Wilson
intervals, how often as the paper, Q̄ and I_x between pours);
OUTDIR/runs.csv: one row per run; OUTDIR/summary.md: one row per case. The
figures of the reports are not kept (report.md names them).

A pour without a complete file in WORKDIR keeps its record of the committed
OUTDIR/<case>/report.json (made on another machine: `drumseg report` reads
runs from a report.json too); a complete pour in WORKDIR is analysed
afresh. Records are matched by file name (A_s1, ...): each kind of ensemble
(data/run_ensembles.sh's FILL and SET) has its own WORKDIR and OUTDIR.
"""
import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = os.environ.get("DRUMSEG", os.path.join(top, "build", "app", "drumseg"))
CASES = [("A", 30.0), ("B", 105.0), ("C", 130.0), ("D", 130.0)]


def complete(path):
    try:
        with h5py.File(path, "r") as f:
            return int(f.attrs.get("complete", 0)) == 1
    except OSError:
        return False


def share(p):
    return f"{p['count']}/{p['runs']} [{p['wilson95_low']:.2f}, {p['wilson95_high']:.2f}]"


def shares(d):
    return "; ".join(f"{k} {share(v)}" for k, v in d.items() if v["count"] > 0)


def number(x, digits=3):
    return "n/a" if x is None or x == "inf" else f"{x:.{digits}g}"


def stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def kept_report(report, present):
    """The committed report.json (a dict) cut to the runs whose file stems are
    not in present (those made elsewhere), or None if none is left."""
    runs = [r for r in report["runs"] if stem(r["file"]) not in present]
    if not runs:
        return None
    files = {r["file"] for r in runs}
    return {**report, "runs": runs, "figure_data": [f for f in report.get("figure_data", []) if f.get("file") in files]}


def main():
    work, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    rows, summary = [], []
    for case, start in CASES:
        runs = sorted(p for p in glob.glob(f"{work}/{case}_s*.h5") if complete(p))
        folder = os.path.join(out, case)
        committed = os.path.join(folder, "report.json")
        kept = kept_report(json.load(open(committed)), {stem(p) for p in runs}) if os.path.exists(committed) else None
        if not runs and kept is None:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            inputs = list(runs)
            if kept is not None:
                inputs.append(os.path.join(tmp, "kept.json"))
                with open(inputs[-1], "w") as f:
                    json.dump(kept, f)
            subprocess.run([exe, "report", *inputs, "--from", str(start), "--out", folder, "--force", "--quiet",
                            "--no-animation"], check=True)
        shutil.rmtree(os.path.join(folder, "figures"), ignore_errors=True)
        if os.path.exists(os.path.join(folder, "report.html")):
            os.remove(os.path.join(folder, "report.html"))  # the figures embedded: MBs
        report = json.load(open(os.path.join(folder, "report.json")))
        for r in report["runs"]:
            bed = r.get("bed_structure", {})
            mean = lambda k: bed.get(k, {}).get("mean")
            se = lambda k: bed.get(k, {}).get("std_error")
            rows.append({"case": case, "run": os.path.basename(r["file"]), "seed": r["parameters"].get("run.seed"),
                         "grains": r["grains"]["total"], "Phi": r["filling"]["Phi_measured"],
                         "dt": r["parameters"].get("run.dt"), "window_from": r["time_s"]["from"],
                         "window_to": r["time_s"]["to"], "pattern": r["pattern"],
                         "structure": r["structure"]["label"], "roll": r["roll_sense"]["text"],
                         "Qbar": r["Qbar"], "Qbar_se": r["Qbar_std_error"],
                         "I_x": mean("lateral_segregation_index"), "I_x_se": se("lateral_segregation_index"),
                         "layering": mean("gap_layering_contrast"),
                         "crystalline_fraction": mean("crystalline_fraction"),
                         "particle_steps_per_s": r["parameters"].get("run.particle_steps_per_second"),
                         "wall_s": r["parameters"].get("run.wall_seconds")})
        for e in report["ensembles"]:
            summary.append((case, start, e))
        if not report["ensembles"]:  # one run: no ensemble yet
            summary.append((case, start, None))
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["case"])
        w.writeheader()
        w.writerows(rows)
    lines = ["| case | window | pours | paper | structure | roll | structure as the paper | roll as the paper | "
             "both | Q̄ [s⁻¹] between pours (within) | I_x |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for case, start, e in summary:
        if e is None:  # one pour: its own values, no interval worth the name
            r = next(r for r in rows if r["case"] == case)
            lines.append(f"| {case} | {start:g} s - end | 1 | | {r['structure']} | {r['roll']} | | | | "
                         f"{number(r['Qbar'])} ± {number(r['Qbar_se'], 2)} (within) | {number(r['I_x'], 2)} |")
            continue
        q, x = e["Qbar_s-1"], e["lateral_segregation_index"]
        lines.append(f"| {case} | {start:g} s - end | {e['runs']} | {e['paper']['structure']}, {e['paper']['roll']} | "
                     f"{shares(e['structure'])} | {shares(e['roll_sense'])} | {share(e['as_the_paper']['structure'])} | "
                     f"{share(e['as_the_paper']['roll'])} | {share(e['as_the_paper']['both'])} | "
                     f"{number(q['mean'])} ± {number(q['between_run_std_error'], 2)} "
                     f"({number(q['within_run_std_error_rms'], 2)}) | "
                     f"{number(x['mean'], 2)} ± {number(x['between_run_std_error'], 2)} |")
    open(os.path.join(out, "summary.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
