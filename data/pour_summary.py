"""Poured against lattice beds (data/run_pour.sh): one CSV row per run and window.

  /usr/bin/python3 data/pour_summary.py WORKDIR OUT.csv

and beside OUT.csv, OUT.md: per case and fill, over the window 30-60 s, the
mean over the runs (pours) of each measure with the between-run standard
error (sd / sqrt(n); none for one run), the labels and the transport's signs.

For each complete run WORKDIR/*.h5, `drumseg classify --json` over the
settled bed before the shaking has acted (0-1 s) and over the window 30-60 s:
the label, the transport Q-bar with its blocking error, the layering
contrast across the gap, the mean q6 and the crystalline fraction, and the
lateral segregation index I_x with their errors; the fill, spread and
contact model the run was made with (from its /parameters); and, once, the
shipped lattice states of data/states/ at their end times (one frame each,
through the Python module), which made every verdict so far.
"""
import csv
import json
import os
import subprocess
import sys

import h5py
import numpy as np

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = os.environ.get("DRUMSEG", os.path.join(top, "build", "app", "drumseg"))
sys.path.insert(0, os.path.join(top, "build", "python"))

FIELDS = ["run", "case", "fill", "diameter_spread", "tangential", "grains", "window_s", "label", "Qbar",
          "Qbar_se", "layering", "layering_se", "mean_q6", "crystalline_fraction", "crystalline_se", "I_x", "I_x_se"]


def parameters(path):
    with h5py.File(path, "r") as f:
        p = f["parameters"].attrs
        text = lambda k: p[k].decode() if isinstance(p[k], bytes) else str(p[k])
        return {k: text(k) for k in p}, int(f.attrs.get("complete", 0)), len(f["particles/grains/species"])


def row_for(path, window):
    out = subprocess.run([exe, "classify", path, "--from", str(window[0]), "--to", str(window[1]), "--json"],
                         capture_output=True, text=True, check=True).stdout
    j = json.loads(out)[0]
    b = j["bed_structure"]
    return {"window_s": f"{window[0]}-{window[1]}", "label": j["pattern"], "Qbar": j["Qbar"],
            "Qbar_se": j["Qbar_std_error"], "layering": b["gap_layering_contrast"]["mean"],
            "layering_se": b["gap_layering_contrast"]["std_error"], "mean_q6": b["mean_q6"]["mean"],
            "crystalline_fraction": b["crystalline_fraction"]["mean"],
            "crystalline_se": b["crystalline_fraction"]["std_error"],
            "I_x": b["lateral_segregation_index"]["mean"], "I_x_se": b["lateral_segregation_index"]["std_error"]}


def state_row(path):
    import drumseg
    with h5py.File(path, "r") as f:
        slot = sorted(k for k in f["checkpoint"])[-1]
        g = f["checkpoint"][slot]
        x = np.asarray(g["x"])
        species = np.asarray(g["species"])
        p = f["parameters"].attrs
        text = lambda k, d: (p[k].decode() if isinstance(p[k], bytes) else str(p[k])) if k in p else d
        d = float(text("light.diameter", "0.004"))
        radius = np.asarray(g["radius"]) if "radius" in g else np.full(len(species), d / 2)
        t = float(g.attrs["time"])
        b = drumseg.bed_structure(list(x[:, 0]), list(x[:, 1]), list(x[:, 2]), list(radius), [int(s) for s in species],
                                  drum_radius=float(text("drum.radius", "0.05")),
                                  thickness=float(text("drum.thickness", "0.02")))
        return {"run": os.path.basename(path), "case": os.path.basename(path)[0],
                "fill": text("fill.method", "lattice"), "diameter_spread": text("light.diameter_spread", "0"),
                "tangential": text("contact.tangential", "paper"), "grains": len(species),
                "window_s": f"{t:g} (one frame)", "label": "", "Qbar": "", "Qbar_se": "",
                "layering": b["gap_layering_contrast"], "layering_se": "", "mean_q6": b["mean_q6"],
                "crystalline_fraction": b["crystalline_fraction"], "crystalline_se": "",
                "I_x": b["lateral_segregation_index"], "I_x_se": ""}


def main():
    work, out_csv = sys.argv[1], sys.argv[2]
    rows = []
    for name in sorted(os.listdir(work)):
        if not name.endswith(".h5"):
            continue
        path = os.path.join(work, name)
        try:
            p, complete, n = parameters(path)
        except (OSError, KeyError):
            continue
        if not complete:
            continue
        base = {"run": name[:-3], "case": name[0], "fill": p.get("fill.method", "lattice"),
                "diameter_spread": p.get("light.diameter_spread", "0"), "tangential": p.get("contact.tangential", "paper"),
                "grains": n}
        for window in ((0, 1), (30, 60)):
            rows.append({**base, **row_for(path, window)})
    for name in ("A_target_s1.h5", "B_target_s1.h5", "C_target_s1.h5", "D_target_s1.h5"):
        rows.append(state_row(os.path.join(top, "data", "states", "first_model", name)))
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in r.items()})
    write_case_table(rows, out_csv[:-4] + ".md" if out_csv.endswith(".csv") else out_csv + ".md")
    print(f"{out_csv}: {len(rows)} rows")


def mean_se(values):
    v = np.asarray(values, dtype=float)
    if len(v) == 0:
        return "", ""
    return f"{v.mean():.3g}", (f"{v.std(ddof=1) / np.sqrt(len(v)):.2g}" if len(v) > 1 else "–")


def write_case_table(rows, path):
    lines = ["| case | fill (model) | runs | window | layering | crystalline fraction | mean q6 | I_x | Q̄ [s⁻¹] | labels (Q̄/se) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    groups = {}
    for r in rows:
        if r["window_s"] != "30-60" and "one frame" not in str(r["window_s"]):
            continue
        key = (r["case"], r["fill"], "one frame" in str(r["window_s"]))
        groups.setdefault(key, []).append(r)
    for (case, fill, state), rs in sorted(groups.items()):
        cell = lambda k: "%s ± %s" % mean_se([x[k] for x in rs]) if len(rs) > 1 else f"{float(rs[0][k]):.3g}"
        model = f"{fill}, ±{float(rs[0]['diameter_spread']) * 100:g} %, {rs[0]['tangential']}"
        window = rs[0]["window_s"] if state else "30-60 s"
        if state:
            lines.append(f"| {case} | {model} (shipped state) | 1 | {window} | {cell('layering')} | "
                         f"{cell('crystalline_fraction')} | {cell('mean_q6')} | {cell('I_x')} | | |")
            continue
        labels = ", ".join(f"{x['label']} ({float(x['Qbar']) / float(x['Qbar_se']):+.1f})" for x in rs)
        lines.append(f"| {case} | {model} | {len(rs)} | {window} | {cell('layering')} | {cell('crystalline_fraction')} | "
                     f"{cell('mean_q6')} | {cell('I_x')} | {cell('Qbar')} | {labels} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
