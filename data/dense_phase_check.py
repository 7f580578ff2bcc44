#!/usr/bin/env python3
"""Eq. 6 resolved in the phase, from a run with 20 frames per period.

    python3 data/dense_phase_check.py RUN.h5 FROM_S OUT.json

Made for data/run_dense_check.sh (case A, 12 s, frames every T/20). Prints
and writes, over [FROM_S, end]:
  - the in-situ eulerian-lab and eulerian-drum Q̄ stored in the file (every
    7 steps);
  - the same two from the frames: boxes fixed in the lab with lab z and v_z,
    boxes fixed in the drum with drum-frame v_z (20 phases: the frame
    estimate is not aliased at this density, unlike 0.02 s frames);
  - the stroboscopic Q̄ (2 periods) and the period-mean Eulerian Q̄ (Eq. 6
    of the trajectories averaged over each period; from all 20 frames and
    from every 8th frame, as transport_estimators.py does with 0.02 s frames);
  - per phase bin: the grains in the column and their summed drum-frame v_z.
Boxes as analysis/flow_rate.h (25 of 20 x 20 x 5 mm from the drum bottom).
"""
import json
import sys

import h5py
import numpy as np

from transport_estimators import L_Z, blocking_mean_se, in_column, period_mean_series, stroboscopic_series


def mean_se(series, seconds_per_sample):
    """[mean, standard error, window too short] from the blocking scan (analysis/blocking.h)."""
    return blocking_mean_se(series)


def in_situ_mean_se(f, name):
    """[Q̄, se, window too short] of /observables/flow_rate_<name>, the error from the blocking scan of its blocks."""
    g = f[f"observables/flow_rate_{name}"]
    blocks = g["block_means"][:].sum(1)
    return [float(g["mean"][:].sum())] + blocking_mean_se(blocks)[1:]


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
        drum_z = f["observables/drum_position/value"][i0:]
        if "observables/flow_rate_eulerian_lab" not in f:
            sys.exit(f"{path}: no in-situ eulerian-lab flow rate (a file of drumseg format 1, whose one in-situ "
                     "flow rate mixes frames); re-run it")
        in_situ = {name: in_situ_mean_se(f, name) for name in ("eulerian_lab", "eulerian_drum")}
        p = f["parameters"].attrs
        frequency, gamma, g0 = (float(p[k]) for k in ("vibration.frequency", "vibration.gamma", "vibration.g"))
    omega = 2 * np.pi * frequency
    drum_v = gamma * g0 / omega * np.cos(phase)  # z_drum = A sin(phase), A = Gamma g / omega^2
    frame_dt = float(t[1] - t[0])
    per = int(round(1.0 / (frequency * frame_dt)))
    m = in_column(x, z)
    m_lab = in_column(x, z + drum_z[:, None])  # boxes fixed in the lab
    rel = vz * m  # drum boxes, drum-frame v_z
    lab = (vz + drum_v[:, None]) * m_lab  # lab boxes, lab v_z
    k2, sub = 2 * per, per * 2 // 5  # sub: every 8th frame, 5 frames per 2 periods as 0.02 s frames
    res = {
        "file": path, "from_s": t_from, "frames": len(x), "frames_per_period": per,
        "in_situ_eulerian_lab": in_situ["eulerian_lab"],
        "in_situ_eulerian_drum": in_situ["eulerian_drum"],
        "frames_lab": mean_se(lab.sum(1) / L_Z, frame_dt),
        "frames_drum": mean_se(rel.sum(1) / L_Z, frame_dt),
        "stroboscopic_2T": mean_se(stroboscopic_series(x, z, k2, frame_dt), frame_dt),
        "period_mean_eulerian_20_frames": mean_se(period_mean_series(x, z, per, frame_dt), per * frame_dt),
        "period_mean_eulerian_5_frames_per_2T": mean_se(
            period_mean_series(x[::sub], z[::sub], 5, frame_dt * sub), 5 * sub * frame_dt),
    }
    # Paired difference, period by period: Eq. 6 from the frames minus the
    # period-mean Eulerian flux of the same period.
    n = len(x) // per
    eq6_per_period = (rel.sum(1) / L_Z)[:n * per].reshape(n, per).mean(1)[:-1]
    res["frames_drum_minus_period_mean"] = mean_se(eq6_per_period - period_mean_series(x, z, per, frame_dt),
                                                   per * frame_dt)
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
