#!/usr/bin/python3
"""The runs whose results are already committed under data/results/, one
queue name a line, for the run scripts' queues to skip (data/queue.sh,
QUEUE_SKIP): a queue restarted on a machine that lost its work folder then
makes only what is missing.

  /usr/bin/python3 data/committed_runs.py calibration [OUTDIR]   (default data/results/calibration/lhs)
  /usr/bin/python3 data/committed_runs.py fig10 SEED_DIR [OUTDIR]   (s1, s2; default data/results/fig10_ensemble)
  /usr/bin/python3 data/committed_runs.py ensembles OUTDIR   (e.g. data/results/ensembles)
"""
import csv
import glob
import json
import os
import sys

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The calibration's case letters and the names its runs take (data/calibration_summary.py).
CALIBRATION_STEMS = {"A": "phi048_mu028", "B": "phi073_mu028", "C": "phi087_mu028", "D": "phi095_mu028"}


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def calibration(out):
    return [f"{CALIBRATION_STEMS[r['case']]}_{r['set']}" for r in rows(os.path.join(out, "outcomes.csv"))]


def fig10(seed_dir, out):
    return [r["run"] for r in rows(os.path.join(out, "runs.csv")) if r["seed_dir"] == seed_dir]


def ensembles(out):
    names = []
    for report in sorted(glob.glob(os.path.join(out, "*", "report.json"))):
        with open(report) as f:
            names += [os.path.splitext(os.path.basename(r["file"]))[0] for r in json.load(f)["runs"]]
    return names


def main(argv):
    kind = argv[1] if len(argv) > 1 else ""
    if kind == "calibration" and len(argv) in (2, 3):
        names = calibration(argv[2] if len(argv) == 3 else os.path.join(top, "data/results/calibration/lhs"))
    elif kind == "fig10" and len(argv) in (3, 4):
        names = fig10(argv[2], argv[3] if len(argv) == 4 else os.path.join(top, "data/results/fig10_ensemble"))
    elif kind == "ensembles" and len(argv) == 3:
        names = ensembles(argv[2])
    else:
        sys.exit(__doc__)
    print("\n".join(names))


if __name__ == "__main__":
    main(sys.argv)
