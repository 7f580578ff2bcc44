"""Which drive model predicts the roll, over every committed run that
records the wall slip (trajectory format 3 on): the continued ensemble runs
(data/results/drive_models), Fig. 10 on poured beds (data/results/fig10_poured)
and the calibration (data/results/calibration/lhs). Reads their committed
CSV files only; nothing is simulated.

A model predicts a run's roll when the roll is significant (the classifier's
claim on the transport Q̄) and the model's sense is the roll's: F̄τ > 0 (ccw)
with Q̄ < 0, F̄τ < 0 (cw) with Q̄ > 0.

    /usr/bin/python3 data/drive_model_totals.py [OUTDIR]

OUTDIR (default data/results/drive_models): totals.md (per source and in
all, each model's matches of the significant rolls) and totals.png (the
drives and the transport against Φ, every run, one figure).
"""
import csv
import math
import os
import sys

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
results = os.path.join(top, "data", "results")
MODELS = [("eq4", "Eq. 4"), ("measured_load", "measured load"), ("slip_weighted", "slip-weighted")]


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return math.nan
    return v


def continued_runs(folder):
    """drive_models.py's CSV: claim, Qbar and the drives per run."""
    rows = []
    with open(os.path.join(results, folder, "drive_models.csv")) as f:
        for r in csv.DictReader(f):
            rows.append({"source": folder, "run": r["run"], "Phi": number(r["Phi"]), "Qbar": number(r["Qbar"]),
                         "Qbar_se": number(r["Qbar_se"]), "significant": r["claim"] == "significant",
                         **{k: number(r[k]) for k, _ in MODELS}})
    return rows


def calibration_runs():
    """calibration_summary.py's outcomes: a run's roll is significant where its
    matches are judged (the summary's rule: claimed, decided, cw or ccw)."""
    rows = []
    with open(os.path.join(results, "calibration", "lhs", "outcomes.csv")) as f:
        for r in csv.DictReader(f):
            if not r["Qbar"]:
                continue  # no bed
            rows.append({"source": "calibration/lhs", "run": f"{r['set']} {r['case']}", "Phi": number(r["Phi"]),
                         "Qbar": number(r["Qbar"]), "Qbar_se": number(r["Qbar_se"]),
                         "significant": r["eq4_matches"] != "", **{k: number(r[k]) for k, _ in MODELS}})
    return rows


def predicts(row, key):
    """True / False where the roll is significant and the model has a value, else None."""
    v = row[key]
    if not row["significant"] or not math.isfinite(v) or v == 0:
        return None
    return (v > 0) == (row["Qbar"] < 0)


def score(rows):
    out = {}
    for key, _ in MODELS:
        judged = [p for p in (predicts(r, key) for r in rows) if p is not None]
        out[key] = (sum(judged), len(judged))
    return out


def write_table(rows, path):
    sources = ["drive_models", "fig10_poured", "calibration/lhs"]
    lines = ["# Which drive model predicts the roll: every committed run with the wall slip (format 3 on)", "",
             "Made by `/usr/bin/python3 data/drive_model_totals.py` from the committed CSV files of "
             "`drive_models/` (ensemble pours continued 25 s), `../fig10_poured/` and `../calibration/lhs/` "
             "(remade when they change). Per source, how often each model's sense is that of a significant roll "
             "(matches of runs judged); runs without a significant roll judge no model.", "",
             "| source | runs | significant rolls | " + " | ".join(name for _, name in MODELS) + " |",
             "|---|---|---|" + "---|" * len(MODELS)]
    for source in sources + ["all"]:
        part = rows if source == "all" else [r for r in rows if r["source"] == source]
        s = score(part)
        cells = [f"{s[k][0]} of {s[k][1]}" for k, _ in MODELS]
        name = "**all**" if source == "all" else f"`{source}`"
        lines.append(f"| {name} | {len(part)} | {sum(r['significant'] for r in part)} | " + " | ".join(cells) + " |")
    misses = {key: [f"{r['run']} ({r['source']}, Φ {r['Phi']:.2f}, {'cw' if r['Qbar'] > 0 else 'ccw'})"
                    for r in rows if predicts(r, key) is False] for key, _ in MODELS}
    lines += ["", "Where each model has the wrong sense:"]
    for key, name in MODELS:
        lines.append(f"- {name}: " + ("; ".join(misses[key]) if misses[key] else "none"))
    lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (top_ax, low_ax) = plt.subplots(2, 1, figsize=(7.5, 7), sharex=True)
    for significant, style in ((True, "o"), (False, "x")):
        part = [r for r in rows if r["significant"] == significant]
        top_ax.errorbar([r["Phi"] for r in part], [r["Qbar"] for r in part], [r["Qbar_se"] for r in part],
                        fmt=style, color="k", ms=4, capsize=2,
                        label="significant roll" if significant else "not significant / undecided")
    top_ax.axhline(0, color="0.6", lw=0.8)
    top_ax.set_ylabel("transport Q̄ [s⁻¹] (> 0 cw)")
    top_ax.legend(fontsize=8)
    for (key, name), colour in zip(MODELS, ("tab:blue", "tab:orange", "tab:green")):
        low_ax.plot([r["Phi"] for r in rows], [r[key] for r in rows], "o", ms=4, color=colour, label=name)
    low_ax.axhline(0, color="0.6", lw=0.8)
    low_ax.set_yscale("symlog", linthresh=0.5)
    low_ax.set_ylabel("F̄τ / mg (> 0 ccw)")
    low_ax.set_xlabel("measured Φ")
    low_ax.legend(fontsize=8)
    top_ax.set_title(f"Drive models and the transport, {len(rows)} committed runs with the wall slip")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(results, "drive_models")
    rows = continued_runs("drive_models") + continued_runs("fig10_poured") + calibration_runs()
    write_table(rows, os.path.join(out, "totals.md"))
    plot(rows, os.path.join(out, "totals.png"))
    print(open(os.path.join(out, "totals.md")).read())


if __name__ == "__main__":
    main()
