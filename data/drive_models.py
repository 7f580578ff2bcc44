"""Which drive model predicts the roll (data/run_drive_models.sh): for each
continued run, Eq. 4 at the measured filling angle, the measured-load drive
with Eq. 4's phases and over the whole period (the in-situ load sums: the
ensemble's window and the continuation, 50 s), and the slip-weighted drive
(the in-situ slip sums: the 25 s continuation), all over m g, positive =
counterclockwise, beside the transport Q̄ (positive = clockwise roll), the
filling and the rolls of the flow field over the last 25 s.
A model "predicts" a run's roll when the roll is significant (the
classifier's claim) and the model's sense is the roll's: ccw drive with
Q̄ < 0, cw drive with Q̄ > 0.

    /usr/bin/python3 data/drive_models.py WORKDIR OUTDIR

OUTDIR/drive_models.csv (one row per run), drive_models.md (the table and
the counts), drive_models.png (the models and the transport against Φ).
"""
import csv
import glob
import json
import os
import subprocess
import sys

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = os.environ.get("DRUMSEG", os.path.join(top, "build", "app", "drumseg"))
MODELS = [("eq4", "Eq. 4"), ("measured_load", "measured load, Eq. 4's phases"),
          ("measured_load_whole_period", "measured load, whole period"), ("slip_weighted", "slip-weighted")]


def measure(path):
    out = subprocess.run([exe, "classify", "--json", path], check=True, capture_output=True, text=True).stdout
    first = json.loads(out)[0]
    end = first["time_s"]["last"]
    out = subprocess.run([exe, "classify", "--json", path, "--from", str(max(0.0, end - 25.0))], check=True,
                         capture_output=True, text=True).stdout
    r = json.loads(out)[0]
    wall = r.get("wall_drive", {})
    load = wall.get("measured_load", {})
    slip = wall.get("slip", {})
    return {
        "run": os.path.basename(path)[:-3],
        "Phi": r["filling"]["Phi_measured"],
        "window_s": f'{r["time_s"]["from"]:.1f}-{r["time_s"]["to"]:.1f}',
        "Qbar": r["Qbar"], "Qbar_se": r["Qbar_std_error"], "claim": r["Qbar_claim"],
        "Qbar_volume_flux": r.get("Qbar_volume_flux"),
        "Qbar_lab": r["flow"].get("eulerian-lab", {}).get("Qbar"),
        "Qbar_lab_se": r["flow"].get("eulerian-lab", {}).get("std_error"),
        "rolls": r["flow_field"]["rolls"], "roll_sense": r["flow_field"]["sense"],
        "eq4": r["theory"]["eq4_drive_over_mg"],
        "measured_load": load.get("total_over_mg"),
        "measured_load_whole_period": load.get("whole_period", {}).get("total_over_mg"),
        "slip_weighted": slip.get("slip_weighted_over_mg"),
        "lower_rise_sliding": slip.get("lower_wall_rise", {}).get("sliding_share"),
        "lower_descent_sliding": slip.get("lower_wall_descent", {}).get("sliding_share"),
        "pattern": r["pattern"],
    }


def predicts(drive, row):
    if drive is None or row["claim"] != "significant":
        return None
    return (drive > 0) == (row["Qbar"] < 0)


def sign_changes(rows, value):
    """Where value(row) changes sign in Φ, from the mean per Φ (rounded to
    0.01) of the runs that have it, interpolated linearly: the points (Φ,
    mean) and a list of (Φ at the change, the mean's sign before it, Φ before, Φ after)."""
    by_phi = {}
    for r in rows:
        v = value(r)
        if v is not None:
            by_phi.setdefault(round(r["Phi"], 2), []).append(v)
    points = sorted((phi, sum(v) / len(v)) for phi, v in by_phi.items())
    found = []
    for (p0, v0), (p1, v1) in zip(points, points[1:]):
        if v0 == 0 or v0 * v1 < 0:
            found.append((p0 if v0 == 0 else p0 + (p1 - p0) * v0 / (v0 - v1), 1 if v0 > 0 else -1, p0, p1))
    return points, found


def crossing_text(rows, value):
    """sign_changes in words: positive values are counterclockwise."""
    points, found = sign_changes(rows, value)
    if not found:
        return f"none over Φ {points[0][0]:.2f}-{points[-1][0]:.2f}" if points else "no runs"
    return "; ".join(f"{at:.2f} ({'ccw → cw' if before > 0 else 'cw → ccw'}, between Φ {p0:.2f} and {p1:.2f})"
                     for at, before, p0, p1 in found)


def fmt(v, digits=3):
    return "n/a" if v is None else f"{v:+.{digits}f}" if isinstance(v, float) else str(v)


def main(work, out):
    rows = [measure(p) for p in sorted(glob.glob(os.path.join(work, "*.h5"))) if os.path.exists(p[:-3] + ".done")]
    if not rows:
        sys.exit(f"{work}: no continued run (*.done) yet")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "drive_models.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    significant = [r for r in rows if r["claim"] == "significant"]
    lines = ["| run | Φ | window [s] | Q̄ ± se [s⁻¹] (claim) | flow field | " + " | ".join(n for _, n in MODELS) +
             " | sliding share, lower wall (rise / descent) |",
             "|---|---|---|---|---|" + "---|" * len(MODELS) + "---|"]
    for r in rows:
        marks = []
        for key, _ in MODELS:
            p = predicts(r[key], r)
            marks.append(fmt(r[key]) + ("" if p is None else " ✓" if p else " ✗"))
        lines.append(f'| {r["run"]} | {r["Phi"]:.3f} | {r["window_s"]} | {r["Qbar"]:+.1f} ± {r["Qbar_se"]:.1f} '
                     f'({r["claim"]}) | {r["rolls"]} {r["roll_sense"]} | ' + " | ".join(marks) +
                     f' | {fmt(r["lower_rise_sliding"], 2)} / {fmt(r["lower_descent_sliding"], 2)} |')
    counts = []
    for key, name in MODELS:
        judged = [predicts(r[key], r) for r in significant if r[key] is not None]
        counts.append(f"- {name}: predicts {sum(judged)} of {len(judged)} significant rolls")
    crossings = [f"- {name}: " + crossing_text(rows, lambda r, k=key: r[k]) for key, name in MODELS]
    crossings.append("- transport (−Q̄): " + crossing_text(rows, lambda r: -r["Qbar"]))
    with open(os.path.join(out, "drive_models.md"), "w") as f:
        f.write("# Which drive model predicts the roll\n\n"
                f"Made by `/usr/bin/python3 data/drive_models.py {work} {out}` from the runs of "
                "`data/run_drive_models.sh`. Drives over m g, positive = counterclockwise; Q̄ the transport, "
                "positive = clockwise. ✓: the model's sense is the significant roll's, ✗: it is not.\n\n")
        f.write("\n".join(lines) + "\n\n" + "\n".join(counts) + "\n\n")
        f.write("Where each changes sign in Φ (the runs' mean per Φ, interpolated linearly between neighbours of "
                "opposite sign; counterclockwise below → clockwise above, or the reverse):\n\n")
        f.write("\n".join(crossings) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for (key, name), marker in zip(MODELS, "os^D"):
        pts = [(r["Phi"], r[key]) for r in rows if r[key] is not None]
        if pts:
            ax.plot(*zip(*pts), marker, label=name, alpha=0.8)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("Φ (measured)")
    ax.set_ylabel("drive F̄τ / (m g), + counterclockwise")
    q = ax.twinx()
    q.errorbar([r["Phi"] for r in rows], [-r["Qbar"] for r in rows], yerr=[r["Qbar_se"] for r in rows], fmt="x",
               color="#c0392b", label="−Q̄ transport (+ ccw roll)")
    q.set_ylabel("−Q̄ [s⁻¹], + counterclockwise roll", color="#c0392b")
    for axis in (ax, q):  # both zeros on one line: a sign reads across
        top = max(abs(v) for v in axis.get_ylim())
        axis.set_ylim(-top, top)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = q.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "drive_models.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
