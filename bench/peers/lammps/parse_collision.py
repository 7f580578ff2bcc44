#!/usr/bin/env python3
"""Parse a LAMMPS log of a collision_*.in deck (thermo: step gap vrel).

Prints the restitution coefficient e = v_out / v_in (v = approach speed,
positive when closing), the contact duration in steps (number of force
evaluations with gap < 0, i.e. the steps at which the contact force acted)
and the continuous contact duration in units of dt (gap interpolated
linearly between steps).
Stdlib only.
"""
import sys


def parse(path):
    rows = []
    in_thermo = False
    with open(path) as fh:
        for line in fh:
            s = line.split()
            if s[:3] == ["Step", "v_gap", "v_vrel"]:
                in_thermo = True
                continue
            if in_thermo:
                if line.startswith("Loop time"):
                    in_thermo = False
                    continue
                try:
                    rows.append((int(s[0]), float(s[1]), float(s[2])))
                except (ValueError, IndexError):
                    pass
    if not rows:
        raise SystemExit(f"{path}: no thermo rows found")
    # a step printed twice (end of one run, start of the next) counts once
    seen = {}
    for r in rows:
        seen.setdefault(r[0], r)
    rows = [seen[k] for k in sorted(seen)]
    v_in = rows[0][2]
    contact = [r for r in rows if r[1] < 0.0]
    if not contact:
        raise SystemExit(f"{path}: no contact")
    last = contact[-1][0]
    after = [r for r in rows if r[0] > last]
    if not after:
        raise SystemExit(f"{path}: run ended inside the contact")
    v_out = -after[-1][2]
    first = contact[0][0]
    contiguous = (last - first + 1) == len(contact)
    # contact duration in units of dt, from linear interpolation of the gap
    # between the steps either side of the first and last crossing of zero
    crossings = []
    for (s0, g0, _), (s1, g1, _) in zip(rows, rows[1:]):
        if (g0 < 0.0) != (g1 < 0.0):
            crossings.append(s0 + g0 / (g0 - g1))
    duration = crossings[-1] - crossings[0] if len(crossings) >= 2 else float("nan")
    return v_in, v_out, len(contact), duration, first, last, contiguous


if __name__ == "__main__":
    for p in sys.argv[1:]:
        v_in, v_out, n, dur, first, last, ok = parse(p)
        print(f"{p}\tv_in={v_in:.6f}\tv_out={v_out:.6f}\te={v_out / v_in:.4f}"
              f"\tsteps={n}\tduration={dur:.2f} dt"
              f"\t(steps {first}..{last}{'' if ok else ', NOT contiguous'})")
