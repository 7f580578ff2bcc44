#!/usr/bin/env python3
"""Bed statistics of a LAMMPS dump of the drum (drum frame, DESIGN.md axes).

Reads the last snapshot of a 'dump custom' file with columns including
id type x y z radius (as drum_settle.in writes), prints and optionally writes
JSON with:
  n, n_light (type 1), n_heavy (type 2)
  z_top_max      = max(z + r) over all grains (m)
  z_top_layer    = mean over surface columns of the column's max(z + r): the
                   drum is cut into d x d columns in (x, y); a column counts as
                   free surface when its highest grain does not touch the
                   cylinder wall (centre more than r + 0.5 mm inside it), so
                   the columns capped by the upper drum wall are left out
  n_columns      = number of such surface columns
  phi_fill, Phi  = filling angle acos(1 - H/R) and fraction phi/pi for
                   H = z_top_layer
  zcm_light, zcm_heavy = species mass centres, z (m); same d for both species
                   so the number mean is the mass mean
Drum frame only: pass --zshift to subtract a drum displacement (lab dumps).
Stdlib only.
"""
import argparse
import json
import math
import sys


def read_last_snapshot(path):
    snap, cols, n_expected = None, None, None
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if line.startswith("ITEM: NUMBER OF ATOMS"):
                n_expected = int(next(lines))
            elif line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                snap = []
                for _ in range(n_expected):
                    snap.append(next(lines).split())
    if snap is None:
        raise SystemExit(f"{path}: no ITEM: ATOMS block")
    idx = {c: i for i, c in enumerate(cols)}
    for need in ("type", "x", "y", "z"):
        if need not in idx:
            raise SystemExit(f"{path}: column {need} missing")
    out = []
    for s in snap:
        r = float(s[idx["radius"]]) if "radius" in idx else None
        out.append((int(s[idx["type"]]), float(s[idx["x"]]), float(s[idx["y"]]),
                    float(s[idx["z"]]), r))
    return out


def stats(grains, R=0.05, d=0.004, zshift=0.0):
    r_default = 0.5 * d
    g = [(t, x, y, z - zshift, (r if r is not None else r_default)) for t, x, y, z, r in grains]
    n_l = sum(1 for t, *_ in g if t == 1)
    n_h = sum(1 for t, *_ in g if t == 2)
    top_max = max(z + r for _, _, _, z, r in g)
    cols = {}
    for t, x, y, z, r in g:
        key = (math.floor(x / d), math.floor(y / d))
        if key not in cols or z + r > cols[key][0]:
            cols[key] = (z + r, x, z, r)
    surface = []
    for top, x, z, r in cols.values():
        rho = math.hypot(x, z - R)          # distance from the drum axis
        if rho < R - r - 0.0005:            # highest grain not against the wall
            surface.append(top)
    H = sum(surface) / len(surface) if surface else float("nan")
    phi = math.acos(max(-1.0, min(1.0, 1.0 - H / R)))
    zl = [z for t, _, _, z, _ in g if t == 1]
    zh = [z for t, _, _, z, _ in g if t == 2]
    return {
        "n": len(g), "n_light": n_l, "n_heavy": n_h,
        "z_top_max": top_max, "z_top_layer": H, "n_columns": len(surface),
        "phi_fill_rad": phi, "Phi": phi / math.pi,
        "zcm_light": sum(zl) / len(zl) if zl else float("nan"),
        "zcm_heavy": sum(zh) / len(zh) if zh else float("nan"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dump")
    ap.add_argument("--R", type=float, default=0.05)
    ap.add_argument("--d", type=float, default=0.004)
    ap.add_argument("--zshift", type=float, default=0.0)
    ap.add_argument("--json", help="write the numbers here too")
    a = ap.parse_args()
    s = stats(read_last_snapshot(a.dump), a.R, a.d, a.zshift)
    print(f"grains {s['n']} (light {s['n_light']}, heavy {s['n_heavy']})")
    print(f"bed top, max(z + r)            : {1e3 * s['z_top_max']:.2f} mm")
    print(f"bed top layer, mean(z + r)     : {1e3 * s['z_top_layer']:.2f} mm over {s['n_columns']} columns")
    print(f"filling phi = acos(1 - H/R)    : {math.degrees(s['phi_fill_rad']):.1f} deg, Phi = {s['Phi']:.3f}")
    print(f"mass centre z light / heavy    : {1e3 * s['zcm_light']:.2f} / {1e3 * s['zcm_heavy']:.2f} mm")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(s, fh, indent=2)


if __name__ == "__main__":
    sys.exit(main())
