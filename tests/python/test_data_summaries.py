"""The long runs' summaries under data/ on a machine that holds only some of
the runs: a run found in the work folder is measured afresh, a run not found
keeps its row of the committed table, a failed pour is "no bed"; and the
calibration's fit of the transport on its factors."""
import csv
import json
import os
import subprocess
import sys

from conftest import exe, run_cli

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data")
PY = "/usr/bin/python3"


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(dict.fromkeys(k for r in rows for k in r)))
        w.writeheader()
        w.writerows(rows)


def summarise(script, work, out):
    p = subprocess.run([PY, os.path.join(DATA, script), str(work), str(out)], capture_output=True, text=True,
                       env={**os.environ, "DRUMSEG": exe()})
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_the_calibration_keeps_the_committed_rows_of_runs_it_does_not_hold(tmp_path):
    lhs = os.path.join(DATA, "results", "calibration", "lhs")
    design = read(os.path.join(lhs, "design.csv"))[:2]
    first = design[0]["set"]
    committed = [r for r in read(os.path.join(lhs, "outcomes.csv")) if r["set"] == first]
    assert len(committed) == 4
    out, work = tmp_path / "out", tmp_path / "work"
    out.mkdir()
    work.mkdir()
    write(out / "design.csv", design)
    write(out / "outcomes.csv", committed)
    (work / f"phi073_mu028_{design[1]['set']}.failed").write_text("target Phi 0.73 not reached within 40 pours\n")

    summarise("calibration_summary.py", work, out)

    rows = read(out / "outcomes.csv")
    kept = [r for r in rows if r["set"] == first]
    assert [(r["case"], r["Qbar"], r["roll"]) for r in kept] == [(r["case"], r["Qbar"], r["roll"]) for r in committed]
    failed = [r for r in rows if r["set"] == design[1]["set"]]
    assert [(r["case"], r["structure"]) for r in failed] == [("B", "no bed")]
    md = (out / "outcomes.md").read_text()
    assert "5 complete runs (4 of them kept from the committed table" in md
    assert "over the 0 runs that record their run and fill wall time (one thread each; 5 without)" in md


def test_fig10_measures_the_runs_it_holds_and_keeps_the_others(tmp_path):
    work, out = tmp_path / "work", tmp_path / "out"
    (work / "s1").mkdir(parents=True)
    out.mkdir()
    run = work / "s1" / "phi030_mu028.h5"
    p = subprocess.run([exe(), "simulate", "--drum.radius", "0.02", "--light.count", "50", "--heavy.count", "50",
                        "--duration", "0.1", "--output.average_from", "0.02", "--quiet", "--out", str(run)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    stale = {"run": "phi030_mu028", "seed_dir": "s1", "Phi": 0.3, "target_Phi": 0.3, "mu": 0.28, "Qbar": 999.0,
             "claim": "significant", "Qbar_lab": "", "eq4": 0.1, "slip_weighted": ""}
    other = {"run": "phi040_mu028", "seed_dir": "s2", "Phi": 0.41, "target_Phi": 0.4, "mu": 0.28, "Qbar": 12.5,
             "claim": "not significant", "Qbar_lab": 3.5, "eq4": 0.05, "slip_weighted": -0.01}
    write(out / "runs.csv", [stale, other])

    summarise("fig10_ensemble_summary.py", work, out)

    rows = {(r["seed_dir"], r["run"]): r for r in read(out / "runs.csv")}
    assert set(rows) == {("s1", "phi030_mu028"), ("s2", "phi040_mu028")}
    fresh = rows[("s1", "phi030_mu028")]
    assert float(fresh["Qbar"]) != 999.0 and fresh["window_s"] == "0.0-0.1"
    assert float(rows[("s2", "phi040_mu028")]["Qbar"]) == 12.5
    assert "2 runs, 1 of them kept from the committed runs.csv" in (out / "fig10.md").read_text()


def test_the_ensembles_keep_the_committed_record_of_pours_made_elsewhere(tmp_path):
    sys.path.insert(0, DATA)
    from ensemble_summary import kept_report
    committed = json.load(open(os.path.join(DATA, "results", "ensembles", "A", "report.json")))
    seeds = sorted(os.path.basename(r["file"]) for r in committed["runs"])
    assert seeds == [f"A_s{k}.h5" for k in range(1, 6)]
    kept = kept_report(committed, {"A_s2", "A_s5"})
    assert sorted(os.path.basename(r["file"]) for r in kept["runs"]) == ["A_s1.h5", "A_s3.h5", "A_s4.h5"]
    assert sorted(os.path.basename(f["file"]) for f in kept["figure_data"]) == ["A_s1.h5", "A_s3.h5", "A_s4.h5"]
    assert kept_report(committed, {f"A_s{k}" for k in range(1, 6)}) is None

    # `drumseg report` of the cut record: an ensemble of the three pours it holds, each as committed.
    (tmp_path / "kept.json").write_text(json.dumps(kept))
    code, _, err = run_cli("report", tmp_path / "kept.json", "--out", tmp_path / "out", "--quiet", "--no-animation")
    assert code == 0, err
    made = json.load(open(tmp_path / "out" / "report.json"))
    assert [e["runs"] for e in made["ensembles"]] == [3]
    before = {r["file"]: r["Qbar"] for r in kept["runs"]}
    assert {r["file"]: r["Qbar"] for r in made["runs"]} == before


def test_a_restarted_queue_makes_only_the_runs_not_committed(tmp_path):
    # A stand-in for drumseg: the real one emits the jobs, each simulate is only written down.
    fake, calls = tmp_path / "drumseg", tmp_path / "calls"
    fake.write_text(f'#!/bin/sh\n[ "$1" = sweep ] && exec {exe()} "$@"\nfor a; do last=$a; done\necho "$last" >> {calls}\n')
    fake.chmod(0o755)
    work = tmp_path / "work"
    p = subprocess.run(["bash", os.path.join(DATA, "run_calibration.sh"), str(work), "set01|set24"],
                       capture_output=True, text=True, env={**os.environ, "DRUMSEG": str(fake)})
    assert p.returncode == 0, p.stderr
    committed = {f"{stem}_set01" for stem in ("phi048_mu028", "phi073_mu028", "phi087_mu028", "phi095_mu028")}
    assert {line.split(":")[0] for line in p.stdout.splitlines() if line.endswith(": committed")} == committed
    made = sorted(os.path.basename(line) for line in calls.read_text().split())
    assert made == sorted(f"{stem}_set24.h5" for stem in ("phi048_mu028", "phi073_mu028", "phi087_mu028", "phi095_mu028"))


def test_the_ensembles_analyse_a_pour_they_hold_beside_the_committed_ones(tmp_path):
    import shutil
    out, work = tmp_path / "out", tmp_path / "work"
    shutil.copytree(os.path.join(DATA, "results", "ensembles"), out)
    work.mkdir()
    # A sixth pour of case A: a tiny drum vibrated past A's window start (30 s).
    p = subprocess.run([exe(), "simulate", "--drum.radius", "0.02", "--light.count", "50", "--heavy.count", "50",
                        "--duration", "30.2", "--output.average_from", "30", "--output.frame_interval", "0.05",
                        "--output.wall_sample_interval", "0", "--quiet", "--out", str(work / "A_s9.h5")],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    committed = {c: json.load(open(out / c / "report.json")) for c in "ABCD"}

    summarise("ensemble_summary.py", work, out)

    made = {c: json.load(open(out / c / "report.json")) for c in "ABCD"}
    stems = lambda j: sorted(os.path.basename(r["file"]) for r in j["runs"])
    assert stems(made["A"]) == sorted([f"A_s{k}.h5" for k in range(1, 6)] + ["A_s9.h5"])
    # The tiny drum is another configuration: the committed five stay one ensemble, as committed.
    assert [(e["runs"], e["Qbar_s-1"]["mean"]) for e in made["A"]["ensembles"]] == \
        [(e["runs"], e["Qbar_s-1"]["mean"]) for e in committed["A"]["ensembles"]]
    for c in "BCD":  # no pour of theirs here: their committed records, unchanged
        assert {r["file"]: r["Qbar"] for r in made[c]["runs"]} == {r["file"]: r["Qbar"] for r in committed[c]["runs"]}
    assert len(read(out / "runs.csv")) == 21


def test_the_calibration_fits_the_transport_on_the_factors(tmp_path):
    sys.path.insert(0, DATA)
    import numpy as np
    from calibration_summary import fit_linear, leave_one_out_rms
    rng = np.random.default_rng(3)
    x = rng.normal(size=(30, 4))
    w = fit_linear(x, 5.0 + x @ np.array([1.0, -2.0, 0.5, 0.0]), 0.0)
    assert np.allclose(w, [5.0, 1.0, -2.0, 0.5, 0.0], atol=1e-10)
    # Leave-one-out of a ridge fit in closed form: residual / (1 - leverage),
    # the leverage from the hat matrix X (X'X + P)^-1 X' (intercept unpenalised).
    y = x @ np.array([1.0, -2.0, 0.5, 0.0]) + rng.normal(scale=0.7, size=30)
    X = np.hstack([np.ones((30, 1)), x])
    P = 2.0 * np.diag([0.0, 1, 1, 1, 1])
    H = X @ np.linalg.solve(X.T @ X + P, X.T)
    closed = np.sqrt(np.mean(((y - H @ y) / (1 - np.diag(H))) ** 2))
    assert abs(leave_one_out_rms(x, y, 2.0) - closed) < 1e-10 * closed

    # Twelve whole sets from the committed table, B's Q̄ made a known function
    # of the plate friction (300 s^-1 per sd): the fit puts that factor first,
    # with its sign, and foretells each left-out run within half of that (12
    # runs for 10 parameters leave each run a high leverage; a fit on the
    # wrong factor is off by about the whole 300).
    lhs = os.path.join(DATA, "results", "calibration", "lhs")
    design = read(os.path.join(lhs, "design.csv"))
    sets = [d["set"] for d in design[:12]]
    committed = [r for r in read(os.path.join(lhs, "outcomes.csv")) if r["set"] in sets]
    plate = np.array([float(d["mu_plate"]) for d in design])
    z = {d["set"]: (float(d["mu_plate"]) - plate.mean()) / plate.std() for d in design}
    for r in committed:
        if r["case"] == "B":
            r["Qbar"] = str(100.0 - 300.0 * z[r["set"]])
    out, work = tmp_path / "out", tmp_path / "work"
    out.mkdir()
    work.mkdir()
    write(out / "design.csv", design)
    write(out / "outcomes.csv", committed)

    summarise("calibration_summary.py", work, out)

    b = json.loads((out / "fit.json").read_text())["transport"]["B"]
    ranked = sorted(b["coefficients"].items(), key=lambda t: -abs(t[1]))
    assert ranked[0][0] == "mu_plate" and ranked[0][1] < -200.0, ranked
    assert b["leave_one_out_rms"] < 150.0, b
    assert b["box_min"] < 0.0 < b["box_max"] and 0.0 < b["box_share_ccw"] < 1.0, b
    assert "## The transport against the factors" in (out / "outcomes.md").read_text()


def test_the_summaries_skip_work_folders_this_machine_does_not_hold(tmp_path):
    before = subprocess.run(["git", "-C", DATA, "status", "--porcelain", "results"], capture_output=True, text=True).stdout
    p = subprocess.run(["bash", os.path.join(DATA, "summarise_long_runs.sh"), str(tmp_path)], capture_output=True,
                       text=True, env={**os.environ, "DRUMSEG": exe()})
    assert p.returncode == 0, p.stderr
    assert p.stdout.count("skipped:") == 4 and "0 summaries remade" in p.stdout, p.stdout
    after = subprocess.run(["git", "-C", DATA, "status", "--porcelain", "results"], capture_output=True, text=True).stdout
    assert after == before, "a skipped summary touched the committed results"
