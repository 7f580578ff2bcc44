#!/usr/bin/python3
"""The calibration's outcome (data/run_calibration.sh over the design of
data/calibration_design.py): each complete run classified over the window
from 15 s to its end (`drumseg classify --json --from 15`), its structure and
roll sense against the paper's, and, once enough sets are complete, a model
of the outcome per case.

  /usr/bin/python3 data/calibration_summary.py WORKDIR [OUTDIR]   (default data/results/calibration/lhs)

A run whose pour cannot reach the paper's Phi (NAME.failed beside it) is an
outcome too: "no bed", not as the paper. A run without a complete file (or a
failed pour) in WORKDIR keeps its row of the committed OUTDIR/outcomes.csv
(made on another machine, or being made again: data/kept_rows.py); a
complete run in WORKDIR is measured afresh.

OUTDIR/outcomes.csv: one row per complete run (set, case, the set's factors,
measured Phi, structure, roll sense, Q̄ ± se, as the paper or not);
OUTDIR/outcomes.md: one row per set, and how often each drive model (Eq. 4,
the measured-load drive, the slip-weighted drive) has the sign of a
significant roll; OUTDIR/fit.json and the fit section of
outcomes.md: per case, a logistic regression of "roll sense as the paper" on
the standardised factors (ridge penalty LAMBDA: 24 points and 9 factors
separate without one), the factors ranked by |coefficient|, and the largest
predicted chance that all four cases match together, searched over the
design's box (the product of the four cases' fitted chances, 20000 random
points: the fits are independent, so this is a guide, not a probability).
Then per case a ridge linear fit of the transport Q̄ itself on the same
factors (Q̄ > 0 clockwise): the factors that move it most, the scatter about
the fit, and the range it predicts over the box, so that a case with no run
as the paper (B) still says whether any corner of the box leans its way.
"""
import csv
import json
import os
import subprocess
import sys

import h5py
import numpy as np

from ensemble_summary import complete  # data/: the script's own folder is on the path
from kept_rows import committed_rows, write_rows

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = os.environ.get("DRUMSEG", os.path.join(top, "build", "app", "drumseg"))
CASES = [("A", "phi048_mu028", "bne", "none"), ("B", "phi073_mu028", "two-eye", "ccw"),
         ("C", "phi087_mu028", "dumpling", "none"), ("D", "phi095_mu028", "two-eye", "cw")]
WINDOW_FROM = 15.0
LAMBDA = 1.0
MIN_SETS_FOR_FIT = 6
# The runs summarised on 2026-12-25 at 11:20 and their core-hours, from before
# each row kept its own wall time (wall_s): counted when the table's rows
# without a time are just as many.
EARLIER_CORE_HOURS = (38, 22.5)
# A run's outcome when its pour cannot reach the paper's Phi: every measured field empty.
NO_BED = {"Phi": None, "fill_Phi": None, "fill_reached": None, "structure": "no bed", "roll": "no bed", "roll_counted": "", "Qbar": None, "Qbar_se": None,
          "structure_as_paper": 0, "roll_as_paper": 0, "both": 0,
          **{k: None for k in ("eq4", "measured_load", "slip_weighted")},
          **{f"{k}_matches": None for k in ("eq4", "measured_load", "slip_weighted")}}


def run_seconds(path):
    with h5py.File(path, "r") as f:
        p = f["parameters"].attrs
        return sum(float(p.get(k, 0) or 0) for k in ("run.wall_seconds", "fill.wall_seconds"))


def fill_of(path):
    """The settled bed's Phi before the shaking, and whether it met the target
    within 0.02 (0: the closest bed the search found, e.g. a drum full at a
    lower Phi)."""
    with h5py.File(path, "r") as f:
        p = f["parameters"].attrs
        text = lambda k: p[k].decode() if isinstance(p.get(k), bytes) else p.get(k)
        phi = text("fill.measured_Phi")
        return (float(phi) if phi is not None else None), int(text("fill.target_reached") or 1)


def factor_columns(design):
    """Each factor as numbers: continuous ones as they are, two-level ones 0 / 1
    (their level names in `levels`)."""
    names = [k for k in design[0] if k != "set"]
    cols, levels = {}, {}
    for n in names:
        values = [row[n] for row in design]
        try:
            cols[n] = np.array([float(v) for v in values])
        except ValueError:
            levels[n] = sorted(set(values))
            cols[n] = np.array([float(levels[n].index(v)) for v in values])
    return names, cols, levels


def fit_logistic(x, y, lam):
    """Ridge logistic regression by Newton's method: w (intercept first, not penalised)."""
    X = np.hstack([np.ones((len(x), 1)), x])
    w = np.zeros(X.shape[1])
    pen = lam * np.eye(X.shape[1])
    pen[0, 0] = 0.0
    for _ in range(100):
        p = 1.0 / (1.0 + np.exp(-X @ w))
        grad = X.T @ (p - y) + pen @ w
        hess = X.T @ (X * (p * (1 - p))[:, None]) + pen
        step = np.linalg.solve(hess, grad)
        w -= step
        if np.max(np.abs(step)) < 1e-10:
            break
    return w


def fit_linear(x, y, lam):
    """Ridge least squares: w (intercept first, not penalised)."""
    X = np.hstack([np.ones((len(x), 1)), x])
    pen = lam * np.eye(X.shape[1])
    pen[0, 0] = 0.0
    return np.linalg.solve(X.T @ X + pen, X.T @ y)


def leave_one_out_rms(x, y, lam):
    """The rms error of each point foretold by the ridge fit of the others."""
    held = []
    for k in range(len(y)):
        w = fit_linear(np.delete(x, k, 0), np.delete(y, k), lam)
        held.append(y[k] - (w[0] + x[k] @ w[1:]))
    return float(np.sqrt(np.mean(np.square(held))))


def wilson95(k, n):
    """The 95 % Wilson score interval of a chance seen k times in n."""
    if n == 0:
        return 0.0, 1.0
    zz, p = 1.959964 ** 2, k / n
    centre = (p + zz / (2 * n)) / (1 + zz / n)
    half = 1.959964 * np.sqrt(p * (1 - p) / n + zz / (4 * n * n)) / (1 + zz / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def main():
    work = sys.argv[1]
    if not os.path.isdir(work):
        sys.exit(f"calibration_summary.py: WORKDIR {work} is not a folder")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(top, "data/results/calibration/lhs")
    with open(os.path.join(out, "design.csv")) as f:
        design = list(csv.DictReader(f))
    committed = committed_rows(os.path.join(out, "outcomes.csv"), lambda r: (r["set"], r["case"]))
    rows, kept = [], 0
    for s in design:
        for case, stem, paper_structure, paper_roll in CASES:
            path = os.path.join(work, f"{stem}_{s['set']}.h5")
            failed = os.path.join(work, f"{stem}_{s['set']}.failed")
            if os.path.exists(failed):  # the pour cannot reach the paper's Phi with these grains
                rows.append({**s, **NO_BED, "case": case, "pattern": "no bed: " + open(failed).read().strip(),
                             "wall_s": None})
                continue
            if not complete(path):
                old = committed.get((s["set"], case))
                if old is not None:
                    rows.append({**old, **s})
                    kept += 1
                continue
            text = subprocess.run([exe, "classify", "--json", "--from", str(WINDOW_FROM), path], check=True,
                                  capture_output=True, text=True).stdout
            j = json.loads(text)[0]
            roll = j["roll_sense"]
            counted = roll.get("counted", roll.get("direction", "none"))
            structure = j["structure"]["label"]
            # A roll whose error has no plateau (window too short) is neither
            # a roll nor its absence: never counted as the paper's.
            undecided = "window too short" in roll["text"]
            wall = j.get("wall_drive", {})
            drives = {"eq4": j["theory"].get("eq4_drive_over_mg"),
                      "measured_load": wall.get("measured_load", {}).get("total_over_mg"),
                      "slip_weighted": wall.get("slip", {}).get("slip_weighted_over_mg")}
            # A drive predicts the sense of a significant roll: F̄τ > 0 ccw (Q̄ < 0), F̄τ < 0 cw (Q̄ > 0).
            significant = roll.get("claimed", False) and not undecided and counted in ("cw", "ccw")
            matches = {f"{k}_matches": (None if v is None or not significant else
                                        int((v < 0) == (counted == "cw"))) for k, v in drives.items()}
            fill_Phi, fill_reached = fill_of(path)
            rows.append({**s, "case": case, "Phi": j["filling"]["Phi_measured"], "fill_Phi": fill_Phi,
                         "fill_reached": fill_reached, "structure": structure,
                         "roll": roll["text"], "roll_counted": counted, "Qbar": j["Qbar"],
                         "Qbar_se": j["Qbar_std_error"], "pattern": j["pattern"],
                         "structure_as_paper": int(structure == paper_structure),
                         "roll_as_paper": int(counted == paper_roll and not undecided),
                         "both": int(structure == paper_structure and counted == paper_roll and not undecided),
                         **drives, **matches, "wall_s": run_seconds(path)})
    if not rows:
        print("no complete run yet")
        return
    if kept == len(rows):
        print(f"calibration_summary.py: warning: no run of {work} measured afresh; the table is the committed one",
              file=sys.stderr)
    write_rows(os.path.join(out, "outcomes.csv"), rows)
    timed = [r["wall_s"] for r in rows if r.get("wall_s") is not None]
    untimed = len(rows) - len(timed)
    hours = sum(timed) / 3600
    if untimed == EARLIER_CORE_HOURS[0]:
        hours_text = (f"{EARLIER_CORE_HOURS[1] + hours:.1f} core-hours (run and fill wall time, one thread each: "
                      f"{EARLIER_CORE_HOURS[1]} for the first {EARLIER_CORE_HOURS[0]} runs, whose rows predate their "
                      f"own time, and {hours:.1f} for the {len(timed)} since)")
    else:
        hours_text = (f"{hours:.1f} core-hours over the {len(timed)} runs that record their run and fill wall time "
                      f"(one thread each; {untimed} without)")

    names, cols, levels = factor_columns(design)
    by_set = {}
    for r in rows:
        by_set.setdefault(r["set"], {})[r["case"]] = r
    lines = ["| set | " + " | ".join(names) + " | A | B | C | D | roll as the paper |",
             "|---|" + "---|" * (len(names) + 5)]
    for s in design:
        got = by_set.get(s["set"])
        if not got:
            continue
        cells = []
        for case, *_ in CASES:
            r = got.get(case)
            if r is None:
                cells.append("—")
            elif r["Qbar"] is None:
                cells.append("no bed (the pour cannot reach the paper's Φ)")
            else:
                short = ("" if r["fill_reached"] else
                         f" [poured to Φ {r['fill_Phi']:.3f}, the closest the pour reached]")
                cells.append(f"{r['structure']}, {r['roll']} ({r['Qbar']:+.0f} ± {r['Qbar_se']:.0f})"
                             f"{' ✓' if r['roll_as_paper'] else ''}{short}")
        matched = sum(got[c]["roll_as_paper"] for c in got)
        lines.append(f"| {s['set']} | " + " | ".join(str(s[n]) for n in names) + " | " + " | ".join(cells) +
                     f" | {matched}/{len(got)} |")
    done_sets = [k for k, v in by_set.items() if len(v) == len(CASES)]
    all_four = [k for k in done_sets if all(by_set[k][c]["roll_as_paper"] for c, *_ in CASES)]
    head = [f"# The calibration's outcome", "",
            f"{len(rows)} complete runs ({kept} of them kept from the committed table), "
            f"{len(done_sets)} of {len(design)} sets with all four cases; {hours_text}. Window: "
            f"{WINDOW_FROM:g} s to the end (40 s runs). ✓: the roll sense (counted: significant, or its sign "
            f"where the classifier counts it) as the paper's (A none, B ccw, C none, D cw); a roll whose error "
            f"found no plateau (window too short) is never counted as the paper's.", "",
            f"Sets with all four rolls as the paper: {len(all_four)} of {len(done_sets)}"
            + (f" ({', '.join(all_four)})" if all_four else "") + ".", ""]
    drive_lines = ["## Which drive predicts the roll", "",
                   "Over the runs with a significant roll (the transport Q̄ claimed, cw or ccw): how often each "
                   "drive's sign (F̄τ < 0 cw) is the roll's. Eq. 4 at the measured Φ; the measured-load drive "
                   "(Eq. 4b with the measured wall loads); the slip-weighted drive (friction where grains slide, "
                   "in the sense they slide).", "", "| drive | runs | matches |", "|---|---|---|"]
    for k in ("eq4", "measured_load", "slip_weighted"):
        got = [r[f"{k}_matches"] for r in rows if r[f"{k}_matches"] is not None]
        drive_lines.append(f"| {k} | {len(got)} | {sum(got)} |")
    drive_lines.append("")
    fit = {"lambda": LAMBDA, "window_from_s": WINDOW_FROM, "sets_complete": len(done_sets), "cases": {}}
    fit_lines = []
    if len(done_sets) >= MIN_SETS_FOR_FIT:
        index = {s["set"]: k for k, s in enumerate(design)}
        mean = {n: cols[n].mean() for n in names}
        sd = {n: cols[n].std() or 1.0 for n in names}
        z = lambda n, v: (v - mean[n]) / sd[n]
        rng = np.random.default_rng(1)
        box = np.column_stack([rng.uniform(cols[n].min(), cols[n].max(), 20000) if len(set(cols[n])) > 2
                               else rng.choice(np.unique(cols[n]), 20000) for n in names])
        zbox = np.column_stack([z(n, box[:, k]) for k, n in enumerate(names)])
        chance = np.ones(len(box))
        unfitted = []
        fit_lines += ["## The fit", "", "| case | runs | as the paper | factors by |coefficient| (standardised) |",
                      "|---|---|---|---|"]
        for case, *_ in CASES:
            rs = [r for r in rows if r["case"] == case]
            x = np.array([[z(n, cols[n][index[r["set"]]]) for n in names] for r in rs])
            y = np.array([r["roll_as_paper"] for r in rs], dtype=float)
            if y.sum() in (0, len(y)):
                # All alike: nothing tells the factors apart (the intercept
                # diverges); the chance anywhere in the box is bounded by the
                # 95 % interval of what was seen, and enters the product as
                # its upper end.
                lo, hi = wilson95(int(y.sum()), len(y))
                unfitted.append((case, int(y.sum()), len(y), hi))
                fit["cases"][case] = {"runs": len(rs), "as_paper": int(y.sum()), "fit": None, "wilson95": [lo, hi]}
                fit_lines.append(f"| {case} | {len(rs)} | {int(y.sum())} | no fit: "
                                 f"{'none' if y.sum() == 0 else 'every run'} as the paper; its chance "
                                 f"[{lo:.2f}, {hi:.2f}] (95 % Wilson) |")
                chance *= hi
                continue
            w = fit_logistic(x, y, LAMBDA)
            ranked = sorted(zip(names, w[1:]), key=lambda t: -abs(t[1]))
            fit["cases"][case] = {"runs": len(rs), "as_paper": int(y.sum()), "intercept": w[0],
                                  "coefficients": {n: c for n, c in zip(names, w[1:])}}
            fit_lines.append(f"| {case} | {len(rs)} | {int(y.sum())} | " +
                             ", ".join(f"{n} {c:+.2f}" for n, c in ranked[:4]) + " |")
            chance *= 1.0 / (1.0 + np.exp(-(w[0] + zbox @ w[1:])))
        best = int(np.argmax(chance))
        value = lambda n, v: levels[n][int(v)] if n in levels else v
        fit["best_all_four"] = {"chance": chance[best], "factors": {n: value(n, box[best, k]) for k, n in enumerate(names)}}
        bound = "".join(f" Case {c} ({k} of {n} as the paper) enters as its upper bound {hi:.2f}, so this is at most "
                        "the chance, not a fit of it." for c, k, n, hi in unfitted if k == 0)
        fit["best_all_four"]["bounded_by"] = [c for c, k, n, hi in unfitted if k == 0]
        fit_lines += ["", f"Largest fitted chance that all four rolls match together, over the design's box: "
                      f"{chance[best]:.2f}, at " + ", ".join(f"{n} {levels[n][int(box[best, k])]}" if n in levels
                                               else f"{n} {box[best, k]:.3g}" for k, n in enumerate(names))
                      + "." + bound, ""]
        fit_lines += ["## The transport against the factors", "",
                      "A ridge linear fit (λ = 1) of each case's Q̄ on the standardised factors (Q̄ > 0 clockwise; "
                      "the paper's sense: B < 0, D > 0, A and C none). Scatter: the rms of the runs about the fit; "
                      "leave-one-out: the rms error of each run foretold by the fit of the others. Over the box: "
                      "the fitted Q̄ at its 20000 random points (outside the runs, an extrapolation).", "",
                      "| case | runs | factors by |coefficient| [s⁻¹ per sd] | scatter [s⁻¹] | leave-one-out error [s⁻¹] "
                      "| fitted Q̄ over the box [s⁻¹] | share of the box with the fitted Q̄ < 0 |",
                      "|---|---|---|---|---|---|---|"]
        fit["transport"] = {}
        for case, *_ in CASES:
            rs = [r for r in rows if r["case"] == case and r["Qbar"] not in (None, "")]
            if len(rs) < MIN_SETS_FOR_FIT:
                continue
            x = np.array([[z(n, cols[n][index[r["set"]]]) for n in names] for r in rs])
            q = np.array([float(r["Qbar"]) for r in rs])
            w = fit_linear(x, q, LAMBDA)
            scatter = float(np.sqrt(np.mean((q - (w[0] + x @ w[1:])) ** 2)))
            loo = leave_one_out_rms(x, q, LAMBDA)  # how well the fit foretells a run it has not seen
            over = w[0] + zbox @ w[1:]
            low = int(np.argmin(over))
            ranked = sorted(zip(names, w[1:]), key=lambda t: -abs(t[1]))
            fit["transport"][case] = {"runs": len(rs), "intercept": w[0], "coefficients": dict(zip(names, w[1:])),
                                      "scatter": scatter, "leave_one_out_rms": loo,
                                      "box_min": float(over.min()), "box_max": float(over.max()),
                                      "box_share_ccw": float(np.mean(over < 0)),
                                      "box_min_at": {n: value(n, box[low, k]) for k, n in enumerate(names)}}
            fit_lines.append(f"| {case} | {len(rs)} | " + ", ".join(f"{n} {c:+.0f}" for n, c in ranked[:4]) +
                             f" | {scatter:.0f} | {loo:.0f} | {over.min():+.0f} to {over.max():+.0f} | "
                             f"{np.mean(over < 0):.2f} |")
        if "B" in fit["transport"]:
            b = fit["transport"]["B"]
            fit_lines += ["", f"B's lowest fitted Q̄ ({b['box_min']:+.0f} s⁻¹, against a leave-one-out error of "
                          f"{b['leave_one_out_rms']:.0f}) is at " +
                          ", ".join(f"{n} {v}" if isinstance(v, str) else f"{n} {v:.3g}" for n, v in b["box_min_at"].items()) +
                          ": an extrapolation to a corner of the box, where a set would test it."]
        fit_lines.append("")
    else:
        fit_lines += [f"The fit waits for {MIN_SETS_FOR_FIT} sets with all four cases ({len(done_sets)} so far).", ""]
    with open(os.path.join(out, "fit.json"), "w") as f:
        json.dump(fit, f, indent=2)
    with open(os.path.join(out, "outcomes.md"), "w") as f:
        f.write("\n".join(head + lines + [""] + drive_lines + fit_lines))
    print("\n".join(head + drive_lines + fit_lines))


if __name__ == "__main__":
    main()
