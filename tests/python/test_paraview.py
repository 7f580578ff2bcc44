"""The XDMF sidecar of a drumseg file as ParaView's own XDMF Reader reads it
(pvbatch runs tests/paraview_xdmf.py): the time steps, points and the
velocity, species and radius arrays are the HDF5 file's, and the last frame
renders coloured by species. Skipped, with the reason, without ParaView or
a display; under CI=true that fails instead (scripts/install-deps.sh
installs ParaView and Xvfb for the tests)."""
import contextlib
import json
import os
import shutil
import subprocess

import h5py
import matplotlib.image
import numpy as np
import pytest

from conftest import unavailable

PVBATCH = shutil.which("pvbatch")
SCRIPT = os.path.join(os.path.dirname(__file__), "..", "paraview_xdmf.py")


def needs_paraview():
    if PVBATCH is None:
        unavailable("pvbatch is not installed (Debian: paraview python3-paraview)")


@contextlib.contextmanager
def display():
    """The display to render on: $DISPLAY, else a virtual X server (Xvfb),
    used once it says it is ready (-displayfd). -noreset: ParaView connects,
    disconnects and connects again, and a server resetting after its last
    client refuses the second connection now and then (xvfb-run fails so)."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    ready_r, ready_w = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(ready_w), "-screen", "0", "1024x1024x24", "-nolisten", "tcp",
                             "-noreset"],
                            pass_fds=[ready_w], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(ready_w)
    number = b""
    while not number.endswith(b"\n"):  # "N\n"; Xvfb stops if the pipe closes before it is written
        chunk = os.read(ready_r, 16)
        if not chunk:
            break
        number += chunk
    os.close(ready_r)
    number = number.decode().strip()
    try:
        assert number, "Xvfb did not start"
        yield ":" + number
    finally:
        xvfb.terminate()
        xvfb.wait()


def pvbatch(*args, render=False):
    cmd = [PVBATCH, SCRIPT, *map(str, args)]
    with contextlib.ExitStack() as stack:
        env = dict(os.environ, DISPLAY=stack.enter_context(display())) if render else None
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
    errors = [line for line in p.stderr.splitlines() if "ERR|" in line or "what():" in line or "Error" in line]
    assert p.returncode == 0, "\n".join(errors[:10]) or p.stderr[-2000:]


@pytest.fixture(scope="module")
def h5(h5_path):
    with h5py.File(h5_path, "r") as f:
        return {k: f["particles/grains/" + k][:] for k in
                ("position/value", "velocity/value", "position/time", "species", "radius")}


def test_paraview_reads_the_sidecar_as_drumseg_wrote_it(tmp_path, h5_path, h5):
    needs_paraview()
    out = tmp_path / "read.json"
    pvbatch(h5_path[:-3] + ".xdmf", out)
    read = json.loads(out.read_text())
    assert np.allclose(read["times"], h5["position/time"], rtol=0, atol=1e-12)
    n = len(h5["species"])
    assert read["points"] == n
    assert sorted(read["arrays"]) == ["radius", "species", "velocity"]
    assert np.array_equal(read["positions"], h5["position/value"][-1])
    assert np.array_equal(read["arrays"]["velocity"], h5["velocity/value"][-1])
    assert np.array_equal(read["arrays"]["species"], h5["species"])
    assert np.array_equal(read["arrays"]["radius"], h5["radius"])


def test_paraview_renders_the_last_frame_coloured_by_species(tmp_path, h5_path):
    needs_paraview()
    if not os.environ.get("DISPLAY") and shutil.which("Xvfb") is None:
        unavailable("no display for ParaView's renderer and no Xvfb (Debian: xvfb)")
    png = tmp_path / "last.png"
    pvbatch(h5_path[:-3] + ".xdmf", tmp_path / "read.json", png, render=True)
    rgb = matplotlib.image.imread(png)[:, :, :3]
    blue = (rgb[:, :, 2] > 0.6) & (rgb[:, :, 0] < 0.4)  # light grains (species 0)
    red = (rgb[:, :, 0] > 0.6) & (rgb[:, :, 2] < 0.4)   # heavy grains (species 1)
    assert blue.sum() > 1000 and red.sum() > 1000
