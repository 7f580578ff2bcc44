#!/usr/bin/env python3
"""Eq. 6 resolved in the phase, from a run with 20 frames per period.

    python3 data/dense_phase_check.py RUN.h5 FROM_S OUT.json

Made for data/run_dense_check.sh (case A, 12 s, frames every T/20). Prints
and writes, over [FROM_S, end]:
  - the in-situ Q̄ stored in the file (Eq. 6 every 7 steps);
  - Eq. 6 from the frames, lab-frame and drum-frame v_z (20 phases: the
    frame estimate is not aliased at this density, unlike 0.02 s frames);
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

HALF_WIDTH, L_Z, COUNT = 0.010, 0.005, 25


def in_column(x, z):
    return (np.abs(x) < HALF_WIDTH) & (z >= 0.0) & (z < COUNT * L_Z)


def mean_se(series, seconds_per_sample):
    """[mean, standard error from 1 s blocks]."""
    per_block = max(1, int(round(1.0 / seconds_per_sample)))
    nb = len(series) // per_block
    blocks = series[:nb * per_block].reshape(nb, per_block).mean(1)
    return [float(series.mean()), float(blocks.std(ddof=1) / np.sqrt(nb))]


def period_mean_flux(x, z, k, frame_dt):
    n = len(x) // k
    xm, zm = (a[:n * k].reshape(n, k, -1).mean(1) for a in (x, z))
    return mean_se(((zm[1:] - zm[:-1]) * in_column(xm, zm)[:-1]).sum(1) / (k * frame_dt) / L_Z, k * frame_dt)


def main():
    path, t_from, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    with h5py.File(path, "r") as f:
        g = f["particles/grains"]
        t = g["position/time"][:]
        i0 = int(np.searchsorted(t, t_from - 1e-9))
        x = g["position/value"][i0:, :, 0].astype(np.float64)
        z = g["position/value"][i0:, :, 2].astype(np.float64)
        vz = g["velocity/value"][i0:, :, 2].astype(np.float64)
        phase = f["observables/drum_phase/value"][i0:]
        blocks = f["observables/flow_rate/block_means"][:].sum(1)
        in_situ = [float(f["observables/flow_rate/mean"][:].sum()), float(blocks.std(ddof=1) / np.sqrt(len(blocks)))]
        p = f["parameters"].attrs
        frequency, gamma, g0 = (float(p[k]) for k in ("vibration.frequency", "vibration.gamma", "vibration.g"))
    omega = 2 * np.pi * frequency
    drum_v = gamma * g0 / omega * np.cos(phase)  # z_drum = A sin(phase), A = Gamma g / omega^2
    frame_dt = float(t[1] - t[0])
    per = int(round(1.0 / (frequency * frame_dt)))
    m = in_column(x, z)
    rel = (vz - drum_v[:, None]) * m
    k2 = 2 * per
    res = {
        "file": path, "from_s": t_from, "frames": len(x), "frames_per_period": per,
        "in_situ": in_situ,
        "frames_lab": mean_se((vz * m).sum(1) / L_Z, frame_dt),
        "frames_drum": mean_se(rel.sum(1) / L_Z, frame_dt),
        "stroboscopic_2T": mean_se(((z[k2:] - z[:-k2]) * m[:-k2]).sum(1) / (k2 * frame_dt) / L_Z, frame_dt),
        "period_mean_eulerian_20_frames": period_mean_flux(x, z, per, frame_dt),
        "period_mean_eulerian_5_frames_per_2T": period_mean_flux(x[::per * 2 // 5], z[::per * 2 // 5], 5,
                                                                 frame_dt * (per * 2 // 5)),
    }
    # Paired difference, frame by frame of each period: Eq. 6 from the frames
    # minus the period-mean Eulerian flux of the same period.
    n = len(x) // per
    eq6_per_period = (rel.sum(1) / L_Z)[:n * per].reshape(n, per).mean(1)[:-1]
    xm, zm = (a[:n * per].reshape(n, per, -1).mean(1) for a in (x, z))
    pm_per_period = ((zm[1:] - zm[:-1]) * in_column(xm, zm)[:-1]).sum(1) / (per * frame_dt) / L_Z
    res["frames_drum_minus_period_mean"] = mean_se(eq6_per_period - pm_per_period, per * frame_dt)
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
