"""drumseg.open: frames of LAMMPS dumps written here with known contents and
of a drumseg HDF5 file read independently with h5py; errors as Python
exceptions."""
import math
import os

import h5py
import numpy as np
import pytest

import drumseg
from conftest import RADIUS, cli_error, write_dump


def test_dump_frames_are_the_written_ones_in_id_order(tmp_path):
    path = tmp_path / "bed.dump"
    written = write_dump(path, frames=5)
    frames = list(drumseg.open(str(path), frame="drum"))
    assert len(frames) == 5
    for f, w in zip(frames, written):
        assert f.time == w["time"]
        assert np.array_equal(f.id, w["ids"])
        assert np.array_equal(f.positions, w["pos"])
        assert np.array_equal(f.velocities, w["vel"])
        assert np.array_equal(f.x, w["pos"][:, 0]) and np.array_equal(f.vz, w["vel"][:, 2])
        assert np.array_equal(f.species, w["heavy"].astype(int))
        assert np.all(f.radius == RADIUS)
        assert len(f) == len(w["ids"])


def test_lab_frame_dump_is_brought_into_the_drum_frame(tmp_path):
    path = tmp_path / "lab.dump.gz"  # gzip: the reader detects it by content
    written = write_dump(path, frames=4, lab=True, period=0.0137)
    f_hz, gamma, g = 20.0, 2.4, 9.8
    omega = 2 * math.pi * f_hz
    amp = gamma * g / omega ** 2
    for f, w in zip(drumseg.open(str(path)), written):
        assert f.drum_position == pytest.approx(amp * math.sin(omega * w["time"]), abs=1e-15)
        assert f.phase == pytest.approx(math.fmod(omega * w["time"], 2 * math.pi), abs=1e-12)
        assert np.allclose(f.z, w["pos"][:, 2], rtol=0, atol=1e-15)
        assert np.allclose(f.vz, w["vel"][:, 2], rtol=0, atol=1e-15)
        assert np.allclose(f.vz_lab, w["vel"][:, 2] + amp * omega * math.cos(omega * w["time"]), rtol=0, atol=1e-15)


def test_hdf5_frames_equal_h5py(h5_path):
    with h5py.File(h5_path, "r") as h:
        pos = h["particles/grains/position/value"][:]
        vel = h["particles/grains/velocity/value"][:]
        time = h["particles/grains/position/time"][:]
        species = h["particles/grains/species"][:]
    with drumseg.open(h5_path) as traj:
        assert traj.format == "drumseg-hdf5"
        first, last, count = traj.time_range()
        frames = list(traj)
    assert count == len(frames) == len(time)
    assert (first, last) == (time[0], time[-1])
    for k, f in enumerate(frames):
        assert f.time == time[k]
        assert np.array_equal(f.positions, pos[k])
        assert np.array_equal(f.velocities, vel[k])
        assert np.array_equal(f.species, species)


def test_arrays_are_read_only_views_that_outlive_the_iterator(tmp_path):
    path = tmp_path / "bed.dump"
    written = write_dump(path, frames=2)
    x = next(iter(drumseg.open(str(path), frame="drum"))).x  # frame and trajectory dropped
    assert not x.flags.owndata and not x.flags.writeable
    with pytest.raises(ValueError):
        x[0] = 1.0
    assert np.array_equal(x, written[0]["pos"][:, 0])


def test_missing_file_is_file_not_found():
    with pytest.raises(FileNotFoundError, match="no-such.h5: no such file"):
        drumseg.open("no-such.h5")


def test_corrupt_files_raise_os_error(tmp_path, h5_path):
    cut = tmp_path / "cut.h5"
    cut.write_bytes(open(h5_path, "rb").read()[:4096])
    with pytest.raises(OSError):
        for _ in drumseg.open(str(cut)):
            pass
    bad = tmp_path / "bad.dump"
    write_dump(bad, frames=2)
    text = bad.read_text().splitlines()
    text[11] = text[11].replace(" ", " x", 1)  # a number that is not one, in the first atom line
    bad.write_text("\n".join(text) + "\n")
    with pytest.raises(OSError, match="bad.dump"):
        list(drumseg.open(str(bad), frame="drum"))


def test_bad_reader_options_raise_value_error_with_the_command_lines_message(tmp_path):
    path = tmp_path / "bed.dump"
    write_dump(path, frames=2)
    with pytest.raises(ValueError) as e:
        drumseg.open(str(path), dt=-1)
    assert str(e.value) == cli_error("analyze", str(path), "--out", str(tmp_path / "o"), "--dt=-1")
    with pytest.raises(ValueError) as e:
        drumseg.open(str(path), drum_axis="z")
    assert str(e.value) == cli_error("analyze", str(path), "--out", str(tmp_path / "o"), "--drum-axis", "z")
    with pytest.raises(ValueError, match="unknown option 'no_such'; allowed: dt, heavy_types"):
        drumseg.open(str(path), no_such=1)
    with pytest.raises(ValueError, match="frequency"):
        drumseg.open(str(path), frequency="fast")


def test_types_choose_the_species(tmp_path):
    path = tmp_path / "bed.dump"
    written = write_dump(path, frames=1)
    f = next(iter(drumseg.open(str(path), frame="drum", heavy_types=[1])))  # type 1 is glass: now "heavy"
    assert np.array_equal(f.species, 1 - written[0]["heavy"].astype(int))


def test_species_ids_are_exported(h5_path):
    """drumseg.HEAVY and drumseg.LIGHT are the ids of Frame.species (and of the file's /particles/grains/species)."""
    assert (drumseg.LIGHT, drumseg.HEAVY) == (0, 1)
    with h5py.File(h5_path, "r") as h:
        species = h["particles/grains/species"][:]
    f = next(iter(drumseg.open(h5_path)))
    assert set(np.unique(f.species)) == {drumseg.LIGHT, drumseg.HEAVY}
    assert np.count_nonzero(f.species == drumseg.HEAVY) == np.count_nonzero(species == drumseg.HEAVY)
