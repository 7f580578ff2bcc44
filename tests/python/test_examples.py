"""examples/quick_look.py on a small drumseg file and a dump: it writes a PNG,
prints the command line's label, and the mass centres of its last frame are
those of `drumseg analyze`'s mass_centres.csv."""
import csv
import os
import re
import subprocess
import sys

import pytest

from conftest import cli_json, run_cli, write_dump

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "quick_look.py")


def quick_look(tmp_path, path, *options):
    png = tmp_path / "look.png"
    p = subprocess.run([sys.executable, SCRIPT, path, *options, "--out", str(png)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return p.stdout


def last_centres(tmp_path, path, *options):
    out = tmp_path / "analysis"
    code, _, err = run_cli("analyze", path, "--out", out, *options)
    assert code == 0, err
    rows = list(csv.DictReader(open(out / "mass_centres.csv")))
    return float(rows[-1]["time_s"]), float(rows[-1]["z_heavy_m"]), float(rows[-1]["z_light_m"])


@pytest.mark.parametrize("kind", ["hdf5", "dump"])
def test_quick_look_plots_and_prints_the_label(tmp_path, h5_path, kind):
    if kind == "hdf5":
        path, script_options, cli_options = h5_path, [], []
    else:
        path = str(tmp_path / "bed.dump")
        write_dump(path, frames=12)
        script_options, cli_options = ["frame=drum"], ["--frame", "drum"]
    out = quick_look(tmp_path, path, *script_options)
    label = cli_json("classify", path, "--json", *cli_options)[0]["pattern"]
    assert out.splitlines()[0].startswith(f"{path}: {label} (")
    m = re.search(r"last frame t = (\S+) s: z_heavy = (\S+) m, z_light = (\S+) m", out)
    t, zh, zl = (float(v) for v in m.groups())
    t_cli, zh_cli, zl_cli = last_centres(tmp_path, path, *cli_options)
    assert t == pytest.approx(t_cli, rel=1e-9)
    assert zh == pytest.approx(zh_cli, rel=1e-9)  # the CSV holds 10 digits
    assert zl == pytest.approx(zl_cli, rel=1e-9)
