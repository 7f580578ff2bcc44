"""Fig. 10 on poured beds from several pours (data/run_fig10_ensemble.sh):
per friction mu and target Phi, the mean over the pours of the transport
Q̄ and of the eulerian-lab Q̄ (the paper's Eq. 6 estimator) with the
between-pour standard error, the measured Phi, Eq. 4 and the slip-weighted
drive at the measured filling; per mu, where each changes sign in Phi
(the pours' means per target, interpolated linearly), against Eq. 4's
Phi* (where Eq. 4 changes sign), with how many of the transport's changes
lie between two points that have no significant pour. Runs are measured over the last 25 s
(`classify --json --from END-25`, as data/drive_models.py does); only
complete runs count, and a target with one pour has no between-pour error.
A run without a complete file in WORKDIR keeps its row of the committed
OUTDIR/runs.csv (made on another machine: data/kept_rows.py); a complete run
in WORKDIR is measured afresh.

    /usr/bin/python3 data/fig10_ensemble_summary.py WORKDIR [OUTDIR]   (default data/results/fig10_ensemble)

OUTDIR/runs.csv (one row per run), fig10.md (the table and the crossings),
fig10.png (Q̄ against Phi, the two estimators side by side, both mu, with
Eq. 4's Phi* per mu where it falls in the measured range and the paper's four
cases with their rolls).
"""
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from drive_models import crossing_text, measure, sign_changes  # noqa: E402  (one measure and one crossing rule)
from ensemble_summary import complete  # noqa: E402  (a run file that finished)
from kept_rows import committed_rows, write_rows  # noqa: E402

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAME = re.compile(r"phi(\d{3})_mu(\d{3})")
PAPER_CASES = ((0.48, "A none"), (0.73, "B ccw"), (0.87, "C none"), (0.95, "D cw"))  # the paper's Φ and roll at μ 0.28


def mean_se(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, math.inf
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1) / n)


def main(work, out):
    if not os.path.isdir(work):
        sys.exit(f"fig10_ensemble_summary.py: WORKDIR {work} is not a folder")
    key = lambda r: (r["seed_dir"], r["run"])
    found = {}
    for path in sorted(glob.glob(os.path.join(work, "s*", "*.h5"))):
        m = NAME.match(os.path.basename(path))
        if not m or not complete(path):
            continue
        r = measure(path)
        r["seed_dir"] = os.path.basename(os.path.dirname(path))
        r["target_Phi"] = int(m.group(1)) / 100
        r["mu"] = int(m.group(2)) / 100
        found[key(r)] = r
    kept = {k: r for k, r in committed_rows(os.path.join(out, "runs.csv"), key).items() if k not in found}
    rows = [r for _, r in sorted({**kept, **found}.items())]
    if not found and rows:
        print(f"fig10_ensemble_summary.py: warning: no run of {work} measured afresh; the table is the committed one",
              file=sys.stderr)
    if not rows:
        sys.exit(f"{work}: no complete run yet")
    os.makedirs(out, exist_ok=True)
    write_rows(os.path.join(out, "runs.csv"), rows)

    points = {}  # (mu, target) -> the means over its pours
    for key in sorted({(r["mu"], r["target_Phi"]) for r in rows}):
        pours = [r for r in rows if (r["mu"], r["target_Phi"]) == key]
        p = {"mu": key[0], "target": key[1], "pours": len(pours),
             "Phi": sum(r["Phi"] for r in pours) / len(pours)}
        for field in ("Qbar", "Qbar_lab", "eq4", "slip_weighted"):
            values = [r[field] for r in pours if r[field] is not None]
            p[field] = mean_se(values) if values else (None, None)
        p["significant"] = sum(r["claim"] == "significant" for r in pours)
        points[key] = p

    lines = ["| μ | target Φ | pours | measured Φ | transport Q̄ [s⁻¹] | eulerian-lab Q̄ [s⁻¹] | significant (transport) | Eq. 4 / mg | slip-weighted / mg |",
             "|---|---|---|---|---|---|---|---|---|"]

    def pm(v):
        m, se = v
        if m is None:
            return "n/a"
        return f"{m:+.1f} ± {se:.1f}" if math.isfinite(se) else f"{m:+.1f} (one pour)"

    for p in points.values():
        lines.append(f'| {p["mu"]:.2f} | {p["target"]:.2f} | {p["pours"]} | {p["Phi"]:.3f} | {pm(p["Qbar"])} | '
                     f'{pm(p["Qbar_lab"])} | {p["significant"]} of {p["pours"]} | '
                     f'{p["eq4"][0]:+.3f} | ' + ("n/a" if p["slip_weighted"][0] is None else f'{p["slip_weighted"][0]:+.3f}') + " |")
    crossings = []
    for mu in sorted({p["mu"] for p in points.values()}, reverse=True):
        means = [{"Phi": p["Phi"], "Qbar": p["Qbar"][0], "Qbar_lab": p["Qbar_lab"][0], "eq4": p["eq4"][0],
                  "slip_weighted": p["slip_weighted"][0]} for p in points.values() if p["mu"] == mu]
        crossings.append(f"- μ = {mu:.2f}:")
        # The transport's changes between two points without a significant pour are noise until shown otherwise.
        quiet = {round(p["Phi"], 2) for p in points.values() if p["mu"] == mu and p["significant"] == 0}
        ccw_transport = lambda r: None if r["Qbar"] is None else -r["Qbar"]
        _, changes = sign_changes(means, ccw_transport)
        noise = sum(p0 in quiet and p1 in quiet for _, _, p0, p1 in changes)
        crossings.append("  - transport (−Q̄): " + crossing_text(means, ccw_transport) +
                         (f" ({noise} of {len(changes)} between two points without a significant pour)" if noise else ""))
        crossings.append("  - eulerian-lab (−Q̄): " + crossing_text(means, lambda r: None if r["Qbar_lab"] is None else -r["Qbar_lab"]))
        crossings.append("  - Eq. 4 (Φ*): " + crossing_text(means, lambda r: r["eq4"]))
        crossings.append("  - slip-weighted drive: " + crossing_text(means, lambda r: r["slip_weighted"]))
    seeds = sorted({r["seed_dir"] for r in rows})
    with open(os.path.join(out, "fig10.md"), "w") as f:
        f.write("# Fig. 10 on poured beds, several pours per point\n\n"
                f"Made by `/usr/bin/python3 data/fig10_ensemble_summary.py {work} {os.path.relpath(out, top)}` from the complete runs of "
                f"`data/run_fig10_ensemble.sh` ({len(rows)} runs, {len(kept)} of them kept from the committed runs.csv, "
                f"pours {', '.join(seeds)}); each over its last 25 s. "
                "Q̄ > 0: a clockwise roll; drives over m g, positive = counterclockwise; ± the between-pour "
                "standard error.\n\n")
        f.write("\n".join(lines) + "\n\nWhere each changes sign in Φ (counterclockwise below → clockwise above, "
                "or the reverse; the pours' means per target Φ, interpolated linearly):\n\n")
        f.write("\n".join(crossings) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.4), sharey=True)
    for ax, field, title in zip(axes, ("Qbar", "Qbar_lab"), ("transport", "eulerian-lab (Eq. 6)")):
        for mu, colour in ((0.28, "#2c7fb8"), (0.10, "#d95f0e")):
            pts = [p for p in points.values() if abs(p["mu"] - mu) < 1e-9 and p[field][0] is not None]
            if not pts:
                continue
            ax.errorbar([p["Phi"] for p in pts], [p[field][0] for p in pts],
                        yerr=[p[field][1] if math.isfinite(p[field][1]) else 0 for p in pts],
                        fmt="o-", color=colour, capsize=3, label=f"μ = {mu:.2f}")
            single = [r for r in rows if abs(r["mu"] - mu) < 1e-9 and r[field] is not None]
            ax.plot([r["Phi"] for r in single], [r[field] for r in single], ".", color=colour, alpha=0.4)
            means = [{"Phi": p["Phi"], "eq4": p["eq4"][0]} for p in points.values() if abs(p["mu"] - mu) < 1e-9]
            for k, (at, *_) in enumerate(sign_changes(means, lambda r: r["eq4"])[1]):
                ax.axvline(at, color=colour, ls="--", lw=1, label=f"Eq. 4's Φ*, μ = {mu:.2f}" if k == 0 else None)
        for phi, text in PAPER_CASES:
            ax.axvline(phi, color="0.6", ls=":", lw=1)
            ax.annotate(text, (phi, 1.0), xycoords=("data", "axes fraction"), xytext=(0, 2),
                        textcoords="offset points", ha="center", va="bottom", fontsize=7, color="0.35")
        ax.axhline(0, color="k", lw=0.8)
        ax.set_title(title, pad=14)
        ax.set_xlabel("Φ (measured over the window; dotted: the paper's cases at its Φ, at rest)", fontsize=8)
    axes[0].set_ylabel("Q̄ [s⁻¹] (+ clockwise roll)")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig10.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else os.path.join(top, "data/results/fig10_ensemble"))
