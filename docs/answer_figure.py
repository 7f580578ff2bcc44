#!/usr/bin/python3
"""The README's picture of the answer, from committed results only:
left, the transport Q̄ of each poured run of the four paper cases
(data/results/ensembles/runs.csv) against the sense of the paper's roll;
right, Q̄(Φ) on poured beds at μ = 0.28 (data/results/fig10_poured/
drive_models.csv) beside the sign of Eq. 4 and of the slip-weighted drive.
Up is clockwise in both panels (Q̄ > 0; a drive F̄τ < 0).

    /usr/bin/python3 docs/answer_figure.py   ->  docs/answer.png
"""
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER_ROLL = {"A": "none", "B": "ccw", "C": "none", "D": "cw"}  # data/results/ensembles/summary.md
PHI_STAR = 0.377  # Eq. 4's zero crossing at mu = 0.28 (drumseg theory)


def rows(path):
    with open(os.path.join(top, path)) as f:
        return list(csv.DictReader(f))


def main():
    ensembles = rows("data/results/ensembles/runs.csv")
    fig10 = sorted(rows("data/results/fig10_poured/drive_models.csv"), key=lambda r: float(r["Phi"]))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [1, 1.3]})

    for k, case in enumerate("ABCD"):
        runs = [r for r in ensembles if r["case"] == case]
        for j, r in enumerate(runs):
            q, se = float(r["Qbar"]), float(r["Qbar_se"])
            left.errorbar(k + (j - 2) * 0.08, q, yerr=2 * se, fmt="o", ms=4, color="C0", capsize=2)
        paper = PAPER_ROLL[case]
        text = {"cw": "paper: cw ↑", "ccw": "paper: ccw ↓", "none": "paper: none"}[paper]
        left.text(k, 0.95, text, transform=left.get_xaxis_transform(), ha="center", fontsize=8, color="C3")
    left.axhline(0, color="0.5", lw=0.8)
    left.set_xticks(range(4), [f"{c}\nΦ {p}" for c, p in zip("ABCD", ("0.48", "0.73", "0.87", "0.95"))])
    left.set_ylabel("transport Q̄ [s⁻¹] (± 2 se; > 0: cw)")
    left.set_title("five poured beds per paper case", fontsize=10)

    phi = [float(r["Phi"]) for r in fig10]
    right.errorbar(phi, [float(r["Qbar"]) for r in fig10], yerr=[2 * float(r["Qbar_se"]) for r in fig10],
                   fmt="o-", color="C0", ms=4, capsize=2, label="transport Q̄ (left axis)")
    right.axhline(0, color="0.5", lw=0.8)
    right.axvline(PHI_STAR, color="C2", ls=":", lw=1)
    right.set_xlabel("measured Φ")
    right.set_ylabel("Q̄ [s⁻¹] (> 0: cw)")
    drive = right.twinx()
    drive.plot(phi, [-float(r["eq4"]) for r in fig10], "s--", color="C2", ms=3, label="Eq. 4, −F̄τ/mg")
    drive.plot(phi, [-float(r["slip_weighted"]) for r in fig10], "^--", color="C1", ms=3,
               label="slip-weighted drive, −F̄τ/mg")
    drive.axhline(0, color="0.8", lw=0.6)
    drive.set_ylabel("−F̄τ/mg (> 0: cw)")
    # Both zeros on one line: the right axis scaled to the left one's range.
    lo, hi = right.get_ylim()
    d_lo, d_hi = drive.get_ylim()
    scale = max(d_hi / hi, d_lo / lo if lo < 0 else 0.0)
    drive.set_ylim(lo * scale, hi * scale)
    lines = right.get_legend_handles_labels()[0] + drive.get_legend_handles_labels()[0]
    labels = right.get_legend_handles_labels()[1] + drive.get_legend_handles_labels()[1]
    right.legend(lines, labels, fontsize=7, loc="upper left", bbox_to_anchor=(0.06, 1.0))
    right.set_title(f"where the roll turns (μ = 0.28, one pour each; Eq. 4's Φ* = {PHI_STAR} dotted)", fontsize=10)
    fig.tight_layout()
    out = os.path.join(top, "docs/answer.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
