#!/usr/bin/env python3
"""Eq. 6 resolved in the phase, from a run with 20 frames per period.

    PYTHONPATH=build/python /usr/bin/python3 data/dense_phase_check.py RUN.h5 FROM_S OUT.json

Made for data/run_dense_check.sh (case A, 12 s, frames every T/20). A
documented analysis script over drumseg; prints and writes, over [FROM_S, end]:
  - drumseg's estimates of the window (`drumseg.analyze(path, from_=FROM_S)`,
    analysis/flow_rate.h): the in-situ eulerian-lab and eulerian-drum Q̄
    stored in the file (every 7 steps), the same two from the frames (20
    phases: the frame estimate is not aliased at this density, unlike 0.02 s
    frames), the transport (stroboscopic) Q̄,
    drumseg's period-mean Eulerian Q̄ (Eq. 6 of the trajectories averaged
    over each period, analysis/period_mean.h) and its paired difference from
    the frames' drum-box Eq. 6, period by period;
  - a diagnostic drumseg does not compute: per phase bin the grains in the
    column and their summed drum-frame v_z.
Errors: drumseg's blocking scan; each value is [mean, se, window too short]
(None: drumseg gives no such flag for the frames' estimates and the paired
difference). Boxes: drumseg's Q_z,j grid (`drumseg.flow_boxes`).
"""
import json
import sys

import h5py
import numpy as np

import drumseg  # PYTHONPATH=build/python

HALF_WIDTH, L_Z, COUNT = (drumseg.flow_boxes[k] for k in ("half_width_m", "height_m", "count"))


def in_column(x, z):
    return (np.abs(x) < HALF_WIDTH) & (z >= 0.0) & (z < COUNT * L_Z)


def se(v):
    """A standard error; None for "inf" (fewer than 2 blocks)."""
    return None if v == "inf" else v


def drumseg_estimates(path, t_from):
    """drumseg's estimates of [t_from, end]: in-situ and from-frames Eulerian, and the transport."""
    flow = drumseg.analyze(path, from_=t_from)["flow"]
    if flow["eulerian-lab"]["source"] != "in-situ":
        sys.exit(f"{path}: no in-situ eulerian-lab flow rate (a file of drumseg format 1, whose one in-situ "
                 "flow rate mixes frames); re-run it")
    out = {}
    for name in ("eulerian-lab", "eulerian-drum"):
        e = flow[name]
        out["in_situ_" + name.replace("-", "_")] = [e["Qbar"], se(e["std_error"]), e["window_too_short"]]
        out["frames_" + name.split("-")[1]] = [e["from_frames"]["Qbar"], se(e["from_frames"]["std_error"]), None]
    t = flow["transport"]
    out["stroboscopic"] = [t["Qbar"], se(t["std_error"]), t["window_too_short"]]
    pm = flow["period-mean-eulerian"]
    if "unavailable" in pm:
        sys.exit(f"{path}: {pm['unavailable']}")
    out["period_mean_eulerian"] = [pm["Qbar"], se(pm["std_error"]), pm["window_too_short"]]
    paired = pm["frames_minus_paired"]["eulerian-drum"]
    out["frames_drum_minus_period_mean"] = [paired["Qbar"], se(paired["std_error"]), None]
    return out


def main():
    path, t_from, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    with h5py.File(path, "r") as f:
        g = f["particles/grains"]
        t = g["position/time"][:]
        i0 = int(np.searchsorted(t, t_from - 1e-9))
        x = g["position/value"][i0:, :, 0].astype(np.float64)
        z = g["position/value"][i0:, :, 2].astype(np.float64)
        vz = g["velocity/value"][i0:, :, 2].astype(np.float64)  # drum frame (sim/trajectory_layout.h)
        phase = f["observables/drum_phase/value"][i0:]
        frequency = float(f["parameters"].attrs["vibration.frequency"])
    frame_dt = float(t[1] - t[0])
    per = int(round(1.0 / (frequency * frame_dt)))
    m = in_column(x, z)
    rel = vz * m  # drum boxes, drum-frame v_z
    res = {"file": path, "from_s": t_from, "frames": len(x), "frames_per_period": per}
    res.update(drumseg_estimates(path, t_from))
    bins = np.round(phase / (2 * np.pi) * per).astype(int) % per
    n_col, flux = m.sum(1), rel.sum(1) / L_Z
    res["phase_bins"] = [{"phase_over_2pi": b / per, "grains_in_column": float(n_col[bins == b].mean()),
                          "flux_drum_frame": float(flux[bins == b].mean())} for b in range(per)]
    json.dump(res, open(out, "w"), indent=1)
    for k, v in res.items():
        if k != "phase_bins":
            print(f"{k:40s} {v}")


if __name__ == "__main__":
    main()
