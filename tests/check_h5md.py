#!/usr/bin/env python3
"""Checks a drumseg trajectory as an outside user would: h5py opens it, the
H5MD structure and shapes are right, and every HDF reference of the XDMF
sidecar (the XML ParaView's and OVITO's XDMF readers parse) names a dataset
whose shape matches the declared dimensions. Exit 0 on success."""
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def fail(msg):
    print("check_h5md: FAIL:", msg)
    sys.exit(1)


def main(h5_path, xdmf_path):
    f = h5py.File(h5_path, "r")
    if list(f["h5md"].attrs["version"]) != [1, 1]:
        fail("h5md version")
    n = f["particles/grains/species"].shape[0]
    pos = f["particles/grains/position/value"]
    frames = pos.shape[0]
    if pos.shape != (frames, n, 3) or frames < 2:
        fail(f"position shape {pos.shape}")
    t = f["particles/grains/position/time"][:]
    if not np.all(np.diff(t) > 0):
        fail("time not increasing")
    x = pos[-1]
    R = float(f["parameters"].attrs["drum.radius"])
    T = float(f["parameters"].attrs["drum.thickness"])
    rho = np.hypot(x[:, 0], x[:, 2] - R)
    if rho.max() > R or x[:, 1].min() < 0 or x[:, 1].max() > T:
        fail("grains outside the drum")
    for col in ("time", "phase", "theta", "fn", "ftau", "grain"):
        if col not in f["observables/wall_contacts"]:
            fail("missing wall column " + col)

    root = ET.parse(xdmf_path).getroot()
    if root.tag != "Xdmf":
        fail("root is not Xdmf")
    grids = root.findall("./Domain/Grid/Grid")
    if len(grids) != frames:
        fail(f"{len(grids)} XDMF grids for {frames} frames")
    for item in root.iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        file_name, dataset = item.text.strip().split(":")
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        if dataset not in f or f[dataset].shape != dims:
            fail(f"XDMF reference {dataset} {dims} does not match the file")
    times = [float(g.find("Time").get("Value")) for g in grids]
    if not np.allclose(times, t):
        fail("XDMF times differ from the file's")
    print(f"check_h5md: ok ({frames} frames, {n} grains)")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
