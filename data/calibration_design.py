#!/usr/bin/python3
"""The calibration's space-filling design: a maximin Latin hypercube of 24
parameter sets over the plausible range of the paper's missing Table 1.

Writes, into the directory given (default data/results/calibration/lhs):
  design.txt  one set a line as `drumseg sweep --sets` reads it
  design.csv  the same sets as factor columns (for the outcome fit)

The draw is fixed (seed below): rerunning gives the same file. Each factor's
24 values fall one in each of 24 equal strata of its range; of 4000 random
hypercubes the one with the largest smallest distance between two sets (in
the unit cube) is kept. The two-level factors take the lower level in the
lower half of their strata: 12 sets each way.

    /usr/bin/python3 data/calibration_design.py [OUTDIR]
"""
import csv
import os
import sys

import numpy as np

SETS, CANDIDATES, SEED = 24, 4000, 20261224

# name, (low, high) or (level0, level1), digits, the simulation keys it sets
FACTORS = [
    ("d", (0.0040, 0.0043), 5, ["light.diameter", "heavy.diameter"]),
    ("spread", (0.0, 0.1), 3, ["light.diameter_spread", "heavy.diameter_spread"]),
    ("e_grain", (0.5, 0.95), 3, ["contact.restitution"]),
    ("e_wall", (0.5, 0.95), 3, ["contact.wall_restitution", "contact.plate_restitution"]),
    ("mu_grain", (0.1, 0.5), 3, ["contact.friction"]),
    ("mu_plate", (0.1, 0.5), 3, ["contact.plate_friction"]),
    ("mu_roll", (0.0, 0.1), 3, ["contact.rolling_friction"]),
    ("tangential", ("mindlin", "paper"), None, ["contact.tangential"]),
    ("E", ("1e7", "1e8"), None, ["light.youngs", "heavy.youngs", "wall.youngs"]),
]


def latin_hypercube(rng, n, k):
    """n points in [0, 1)^k, one per stratum of width 1/n in every column."""
    strata = np.array([rng.permutation(n) for _ in range(k)]).T
    return (strata + rng.random((n, k))) / n


def smallest_distance(u):
    d = np.sqrt(((u[:, None, :] - u[None, :, :]) ** 2).sum(-1))
    return d[np.triu_indices(len(u), 1)].min()


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "results/calibration/lhs")
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(SEED)
    best = max((latin_hypercube(rng, SETS, len(FACTORS)) for _ in range(CANDIDATES)), key=smallest_distance)
    rows = []
    for u in best:
        row = {}
        for (name, (a, b), digits, _), x in zip(FACTORS, u):
            row[name] = (a if x < 0.5 else b) if digits is None else round(a + (b - a) * x, digits)
        rows.append(row)
    with open(os.path.join(out, "design.txt"), "w") as f:
        f.write(f"# drumseg calibration design: maximin Latin hypercube, {SETS} sets, seed {SEED}\n")
        f.write(f"# (data/calibration_design.py; smallest distance in the unit cube {smallest_distance(best):.3f})\n")
        f.write("# the rim's friction is the sweep's --mu; the plate's Young's modulus follows the rim's\n")
        for row in rows:
            f.write(" ".join(f"{key}={row[name]}" for name, _, _, keys in FACTORS for key in keys) + "\n")
    with open(os.path.join(out, "design.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["set"] + [name for name, *_ in FACTORS])
        for k, row in enumerate(rows, 1):
            w.writerow([f"set{k:02d}"] + [row[name] for name, *_ in FACTORS])
    print(f"{SETS} sets -> {out}/design.txt, design.csv (smallest distance {smallest_distance(best):.3f})")


if __name__ == "__main__":
    main()
