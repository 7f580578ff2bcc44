"""`drumseg sweep --emit-jobs` as a job list: two tiny runs through GNU
parallel, gathered by `drumseg report` and by the sweep itself; the same
list through scripts/slurm_sweep.sh as an array job of a real one-node
Slurm cluster (started and stopped by the test, slurm_cluster.py), and as
array tasks would run it by hand."""
import contextlib
import json
import os
import shutil
import subprocess

import h5py
import pytest

import slurm_cluster
from conftest import run_cli, unavailable

SLURM = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "slurm_sweep.sh")
# Two runs in a small drum (~100 grains), 0.1 s each: seconds, not minutes.
SWEEP = ["sweep", "--Phi", "0.3,0.5", "--mu", "0.28", "--duration", "0.1", "--average-from", "0.02",
         "--drum.radius", "0.02", "--quiet"]


def emit(out, *args):
    code, jobs, err = run_cli(*args, "--out", out, "--emit-jobs")
    assert code == 0, err
    return [line for line in jobs.splitlines() if line]


def complete(path):
    with h5py.File(path, "r") as f:
        return int(f.attrs["complete"]) == 1


def test_parallel_runs_the_emitted_jobs_and_report_gathers_them(tmp_path):
    if shutil.which("parallel") is None:
        unavailable("GNU parallel is not installed (Debian: parallel)")
    out = tmp_path / "sweep"
    jobs = emit(out, *SWEEP)
    assert len(jobs) == 2
    (tmp_path / "jobs.txt").write_text("\n".join(jobs) + "\n")
    p = subprocess.run(["parallel", "--will-cite", "-j", "2", "--halt", "now,fail=1"],
                       stdin=open(tmp_path / "jobs.txt"), capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    runs = sorted(str(p) for p in out.glob("*.h5"))
    assert [os.path.basename(r) for r in runs] == ["phi030_mu028.h5", "phi050_mu028.h5"]
    for r in runs:
        assert complete(r)
        with h5py.File(r, "r") as f:  # the sweep's own keys reached the jobs
            assert float(f["parameters"].attrs["drum.radius"]) == 0.02
    assert emit(out, *SWEEP) == []  # nothing left to do

    code, _, err = run_cli("report", *runs, "--out", tmp_path / "report", "--no-animation", "--quiet")
    assert code == 0, err
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    assert sorted(os.path.basename(r["file"]) for r in report["runs"]) == ["phi030_mu028.h5", "phi050_mu028.h5"]

    code, _, err = run_cli(*SWEEP, "--out", out)  # skips both, writes the table
    assert code == 0, err
    table = json.loads((out / "sweep.json").read_text())
    assert [r["name"] for r in table] == ["phi030_mu028", "phi050_mu028"]


def test_a_slurm_array_job_runs_the_emitted_jobs_and_the_sweep_gathers_them(tmp_path):
    missing = slurm_cluster.missing_tools()
    if missing:
        unavailable("Slurm is not installed (Debian: slurm-wlm munge): no " + ", ".join(missing))
    out = tmp_path / "sweep"
    jobs = emit(out, *SWEEP)
    listing = tmp_path / "jobs.txt"
    listing.write_text("\n".join(jobs) + "\n")
    with contextlib.ExitStack() as stack:
        try:
            env = stack.enter_context(slurm_cluster.cluster())
        except RuntimeError as e:
            unavailable(f"the one-node Slurm cluster did not start: {e}")
        p = subprocess.run(["sbatch", "--wait", f"--array=1-{len(jobs)}", f"--output={tmp_path}/task-%a.log",
                            SLURM, str(listing)], env=env, cwd=tmp_path, capture_output=True, text=True,
                           timeout=300)
        accounting = subprocess.run(["scontrol", "show", "job"], env=env, capture_output=True, text=True).stdout
    logs = {k: (tmp_path / f"task-{k}.log").read_text() if (tmp_path / f"task-{k}.log").exists() else "(no log)"
            for k in (1, 2)}
    assert p.returncode == 0, p.stderr + "\n".join(logs.values())
    assert "Submitted batch job" in p.stdout
    assert accounting.count("JobState=COMPLETED") == 2, accounting  # the two array tasks
    for k, line in enumerate(jobs, start=1):  # task k ran line k
        assert f"slurm_sweep: task {k} of {listing}: {line}" in logs[k]
    for name in ("phi030_mu028", "phi050_mu028"):
        assert complete(out / f"{name}.h5")
    assert emit(out, *SWEEP) == []
    code, _, err = run_cli(*SWEEP, "--out", out)
    assert code == 0, err
    assert [r["name"] for r in json.loads((out / "sweep.json").read_text())] == ["phi030_mu028", "phi050_mu028"]


def test_slurm_script_runs_the_line_of_its_array_task(tmp_path):
    out = tmp_path / "sweep"
    jobs = emit(out, *SWEEP[:2], "0.5", *SWEEP[3:])
    assert len(jobs) == 1
    listing = tmp_path / "jobs.txt"
    listing.write_text(jobs[0] + "\n")
    env = dict(os.environ, SLURM_ARRAY_TASK_ID="1", SLURM_CPUS_PER_TASK="1")
    p = subprocess.run(["bash", SLURM, str(listing)], env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert complete(out / "phi050_mu028.h5")
    env["SLURM_ARRAY_TASK_ID"] = "2"
    p = subprocess.run(["bash", SLURM, str(listing)], env=env, capture_output=True, text=True)
    assert p.returncode == 2 and "has no line 2 (1 jobs)" in p.stderr
    del env["SLURM_ARRAY_TASK_ID"]
    p = subprocess.run(["bash", SLURM, str(listing)], env=env, capture_output=True, text=True)
    assert p.returncode != 0 and "sbatch --array" in p.stderr
