"""Shared helpers of the Python tests: the drumseg executable (DRUMSEG_EXE),
a small simulated drumseg file (DRUMSEG_H5, made by the CTest fixture
h5md_file), LAMMPS dumps written here with known contents, and a comparison
of the module's answers with the command line's JSON."""
import gzip
import json
import math
import os
import subprocess

import numpy as np
import pytest

# CTest counts a file as skipped on exit code 77 (tests/CMakeLists.txt): only
# when every test in it was skipped, never when one failed or passed.
SKIPPED_FILE = 77


def pytest_sessionfinish(session, exitstatus):
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is None or exitstatus != 0:
        return
    stats = reporter.stats
    if stats.get("skipped") and not stats.get("passed") and not stats.get("failed") and not stats.get("error"):
        session.exitstatus = SKIPPED_FILE


def unavailable(reason):
    """Skips a test whose tool is missing, saying which. Under CI=true it fails
    instead: .ci/run installs every tool (scripts/install-deps.sh), so a skip
    there would hide a test that never ran."""
    if os.environ.get("CI") == "true":
        pytest.fail(reason + "; CI installs it, so this test must run there", pytrace=False)
    pytest.skip(reason)


R, T = 0.05, 0.02  # the default drum of the dump reader [m]
RADIUS = 0.002     # grain radius [m]


def exe():
    return os.environ["DRUMSEG_EXE"]


def run_cli(*args, cwd=None):
    """Runs `drumseg ARGS...`; returns (exit code, stdout, stderr)."""
    p = subprocess.run([exe(), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    code, out, err = run_cli(*args)
    assert code == 0, err
    return json.loads(out)


def cli_error(command, *args):
    """The one-line message `drumseg COMMAND ARGS` prints after 'error: ' (exit 2)."""
    code, _, err = run_cli(command, *args)
    assert code == 2, err
    prefix = f"drumseg {command}: error: "
    line = err.strip().splitlines()[-1]
    assert line.startswith(prefix), err
    return line[len(prefix):]


@pytest.fixture(scope="session")
def h5_path():
    path = os.environ["DRUMSEG_H5"]
    assert os.path.exists(path), "the CTest fixture h5md_file writes " + path
    return path


def packed_bed(light_on_top, rng):
    """Grains on a square lattice filling the lower part of the drum (drum
    frame: circle centre (x, z) = (0, R), y in [0, T]); the lower half of
    them heavy when light_on_top, else the upper half."""
    pts = []
    step = 2.05 * RADIUS
    for z in np.arange(RADIUS * 1.01, 0.4 * R, step):
        half = math.sqrt(max(R * R - (z - R) ** 2, 0.0)) - 1.01 * RADIUS
        for x in np.arange(-half, half + 1e-12, step):
            for y in np.arange(RADIUS * 1.01, T - RADIUS, step):
                pts.append((x, y, z))
    pts = np.array(pts)
    rank = np.argsort(np.argsort(pts[:, 2]))
    lower = rank < len(pts) // 2
    heavy = lower if light_on_top else ~lower
    order = rng.permutation(len(pts))  # file ids in no geometric order
    return pts[order], heavy[order]


def write_dump(path, light_on_top=True, frames=20, period=0.0123, lab=False, seed=1):
    """A LAMMPS `dump custom` with ITEM: TIME, atoms in shuffled order,
    columns id type x y z vx vy vz mass radius (type 1 glass, 2 steel; the
    mass gives the species). Positions jitter by 1e-4 m per frame. With lab,
    z is shifted by the drum's default motion A sin(2 pi f t) and vz by its
    velocity. Returns the written frames {time, ids, pos, vel, heavy} in id
    order."""
    rng = np.random.default_rng(seed)
    base, heavy = packed_bed(light_on_top, rng)
    n = len(base)
    ids = np.arange(1, n + 1)
    volume = 4.0 / 3.0 * math.pi * RADIUS ** 3
    mass = np.where(heavy, 7900.0, 2500.0) * volume
    f, gamma, g = 20.0, 2.4, 9.8
    omega = 2 * math.pi * f
    amp = gamma * g / omega ** 2
    written = []
    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "wt") as out:
        for k in range(frames):
            t = k * period
            pos = base + rng.uniform(-1e-4, 1e-4, size=base.shape)
            vel = rng.uniform(-1e-3, 1e-3, size=base.shape)
            fpos, fvel = pos.copy(), vel.copy()
            if lab:
                fpos[:, 2] += amp * math.sin(omega * t)
                fvel[:, 2] += amp * omega * math.cos(omega * t)
            out.write(f"ITEM: TIMESTEP\n{k * 1000}\nITEM: TIME\n{t!r}\nITEM: NUMBER OF ATOMS\n{n}\n")
            out.write(f"ITEM: BOX BOUNDS ff ff ff\n{-R} {R}\n0 {T}\n-0.01 0.11\n")
            out.write("ITEM: ATOMS id type x y z vx vy vz mass radius\n")
            for i in rng.permutation(n):
                out.write(f"{ids[i]} {2 if heavy[i] else 1} {fpos[i, 0]!r} {fpos[i, 1]!r} {fpos[i, 2]!r} "
                          f"{fvel[i, 0]!r} {fvel[i, 1]!r} {fvel[i, 2]!r} {mass[i]!r} {RADIUS!r}\n")
            written.append({"time": t, "ids": ids, "pos": pos, "vel": vel, "heavy": heavy})
    return written


def assert_same(module, cli, where="result"):
    """The module's answer (dicts, numpy arrays, None for null) holds exactly
    the JSON the command line printed."""
    if isinstance(module, np.ndarray):
        expected = np.array([math.nan if v is None else v for v in cli] if cli and not isinstance(cli[0], list)
                            else cli, dtype=module.dtype if module.dtype.kind in "biu" else float)
        assert module.shape == expected.shape, where
        if module.dtype.kind == "f":
            assert np.array_equal(module, expected, equal_nan=True), where
        else:
            assert np.array_equal(module, expected), where
    elif isinstance(module, dict):
        assert isinstance(cli, dict), where
        assert list(module.keys()) == list(cli.keys()), where
        for key in module:
            assert_same(module[key], cli[key], f"{where}[{key!r}]")
    elif isinstance(module, list):
        assert isinstance(cli, list) and len(module) == len(cli), where
        for i, (a, b) in enumerate(zip(module, cli)):
            assert_same(a, b, f"{where}[{i}]")
    else:
        assert type(module) is type(cli) and module == cli, f"{where}: {module!r} != {cli!r}"
