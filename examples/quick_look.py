#!/usr/bin/env python3
"""A quick look at a run: the heights of the heavy and light grains' mass
centres, z_h and z_l, against time (a PNG), and the pattern the classifier
gives with its reason. Reads drumseg HDF5 files and LAMMPS / LIGGGHTS dumps.

    PYTHONPATH=build/python /usr/bin/python3 examples/quick_look.py run.h5 [--out quick_look.png]
    PYTHONPATH=build/python /usr/bin/python3 examples/quick_look.py run.dump.gz dt=1e-5 heavy_types=2
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import drumseg  # noqa: E402


def mass_centres(path, **reader_options):
    """Time and the mean heights of the heavy (drumseg.HEAVY) and light grains, per frame."""
    t, z_heavy, z_light = [], [], []
    for frame in drumseg.open(path, **reader_options):
        heavy = frame.species == drumseg.HEAVY
        t.append(frame.time)
        z_heavy.append(frame.z[heavy].mean())
        z_light.append(frame.z[~heavy].mean())
    return np.array(t), np.array(z_heavy), np.array(z_light)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", help="drumseg .h5 or LAMMPS dump")
    parser.add_argument("options", nargs="*", metavar="key=value",
                        help="reader options of `drumseg analyze --help`, '-' written '_' (dt=1e-5, frame=drum)")
    parser.add_argument("--out", default="quick_look.png", help="the plot (default: quick_look.png)")
    args = parser.parse_args()
    options = dict(o.split("=", 1) for o in args.options)

    t, z_heavy, z_light = mass_centres(args.file, **options)
    label = drumseg.classify(args.file, **options)
    start, end = label["time_s"]["from"], label["time_s"]["to"]

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.axvspan(start, end, color="0.9", label="averaging window")
    ax.plot(t, 1e3 * z_heavy, color="tab:red", label="heavy (steel)")
    ax.plot(t, 1e3 * z_light, color="tab:blue", label="light (glass)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("mass centre height [mm]")
    ax.set_title(f"{args.file}: {label['pattern']}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)

    print(f"{args.file}: {label['pattern']} ({label['reason']})")
    print(f"last frame t = {t[-1]!r} s: z_heavy = {z_heavy[-1]!r} m, z_light = {z_light[-1]!r} m")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
