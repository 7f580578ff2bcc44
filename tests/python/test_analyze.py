"""drumseg.analyze and drumseg.classify against `drumseg analyze`'s
summary.json and `drumseg classify --json` on the same files and options;
known patterns of static beds; errors as the command line's."""
import json

import numpy as np
import pytest

import drumseg
from conftest import assert_same, cli_error, cli_json, run_cli, write_dump


def cli_summary(tmp_path, path, *options):
    out = tmp_path / "out"
    code, _, err = run_cli("analyze", path, "--out", out, "--force", *options)
    assert code == 0, err
    return json.loads((out / "summary.json").read_text())


def test_analyze_of_a_drumseg_file_is_its_summary_json(tmp_path, h5_path):
    module = drumseg.analyze(h5_path)
    assert_same(module, cli_summary(tmp_path, h5_path))
    for estimator in ("transport", "eulerian-lab", "eulerian-drum", "period-mean-eulerian"):
        assert isinstance(module["flow"][estimator]["Qbar_j"], np.ndarray)
        assert len(module["flow"][estimator]["Qbar_j"]) == 25
    # Q̄ in the paper's units: the volume-flux reading is Q̄ times one grain's
    # share of a 20 x 20 x 5 mm box, 4/3 pi (2 mm)^3 / 2e-6 m^3 = 0.01676 for the
    # default 4 mm grains (a +-5 % pour moves the mean volume by < 1 %).
    for estimator in ("transport", "eulerian-lab", "eulerian-drum"):
        e = module["flow"][estimator]
        assert e["Qbar_volume_flux"] == pytest.approx(e["Qbar"] * 0.016755, rel=0.01)
        assert len(e["box_grains"]) == 25
        if e["samples"] > 0:  # the 0.05 s fixture is too short for a transport pair
            assert np.isfinite(e["Qbar_box_mean"])
    assert module["Qbar_volume_flux"] == module["flow"][module["Qbar_estimator"]]["Qbar_volume_flux"]
    # A file of this version says how the grains at the wall slip.
    lower = module["wall_drive"]["slip"]["lower_wall_rise"]
    assert lower["contacts"] > 0 and 0.0 <= lower["sliding_share"] <= 1.0


def test_analyze_of_a_dump_with_options_is_its_summary_json(tmp_path):
    path = str(tmp_path / "bed.dump")
    write_dump(path, frames=30)
    module = drumseg.analyze(path, frame="drum", from_=0.1, to=0.3, blocks=4, theta_bins=12)
    cli = cli_summary(tmp_path, path, "--frame", "drum", "--from", 0.1, "--to", 0.3, "--blocks", 4,
                      "--theta-bins", 12)
    assert_same(module, cli)
    assert module["time_s"]["from"] == 0.1 and module["time_s"]["to"] == 0.3


@pytest.mark.parametrize("light_on_top,label", [(True, "bne"), (False, "rbne")])
def test_classify_of_a_static_bed_is_its_known_pattern_and_the_command_lines(tmp_path, light_on_top, label):
    path = str(tmp_path / "bed.dump")
    write_dump(path, light_on_top=light_on_top, frames=30)
    module = drumseg.classify(path, frame="drum")
    cli = cli_json("classify", path, "--json", "--frame", "drum")
    assert len(cli) == 1
    assert_same(module, cli[0])
    assert module["pattern"] == label
    assert module["convection"] is False
    assert (module["indices"]["vertical"] > 0) == light_on_top


def test_classify_of_a_drumseg_file_equals_the_command_line(h5_path):
    assert_same(drumseg.classify(h5_path, steady_window=0), cli_json("classify", h5_path, "--json",
                                                                      "--steady-window", 0)[0])


@pytest.mark.parametrize("kwargs,args", [
    (dict(blocks=1), ["--blocks", "1"]),
    (dict(flow="sideways"), ["--flow", "sideways"]),
    (dict(from_="soon"), ["--from", "soon"]),
    (dict(significance=-1), ["--significance=-1"]),
    # Boost's message of a value holding its own placeholder never ended.
    (dict(blocks="%value%"), ["--blocks", "%value%"]),
])
def test_bad_options_raise_value_error_with_the_command_lines_message(tmp_path, h5_path, kwargs, args):
    for call in (drumseg.analyze, drumseg.classify):
        with pytest.raises(ValueError) as e:
            call(h5_path, **kwargs)
        assert str(e.value) == cli_error("analyze", h5_path, "--out", tmp_path / "o", *args)


def test_unknown_option_names_the_allowed_ones(h5_path):
    with pytest.raises(ValueError, match=r"unknown option 'window'; allowed: from_, .*\bto\b"):
        drumseg.analyze(h5_path, window=3)


def test_unreadable_files_raise_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        drumseg.classify(str(tmp_path / "none.h5"))
    with pytest.raises(IsADirectoryError):
        drumseg.analyze(str(tmp_path))
    junk = tmp_path / "junk.dump"
    junk.write_text("not a dump\n")
    with pytest.raises(OSError) as e:
        drumseg.analyze(str(junk))
    code, _, err = run_cli("analyze", junk, "--out", tmp_path / "o")
    assert code == 1
    assert err.strip() == "drumseg analyze: error: " + str(e.value)


def test_blocking_error_is_the_librarys_rule_on_closed_forms():
    # Alternating +1, -1: pair means are all 0, so the error levels off at
    # level 0: sd / sqrt(n) = 1 / sqrt(n - 1), with a plateau.
    n = 64
    e = drumseg.blocking_error([1.0 if k % 2 == 0 else -1.0 for k in range(n)])
    assert e["mean"] == 0.0
    assert e["std_error"] == pytest.approx(1 / np.sqrt(n - 1), rel=1e-12)
    assert e["window_too_short"] is False
    assert e["block_length"] == 1
    # Averaged over whole periods first (base_block 2), the oscillation is gone.
    assert drumseg.blocking_error(np.tile([1.0, -1.0], n), base_block=2, spacing=0.5)["std_error"] == 0.0
    single = drumseg.blocking_error([3.0])
    assert single["mean"] == 3.0 and single["std_error"] == np.inf and single["window_too_short"] is True
    with pytest.raises(ValueError, match="min_blocks"):
        drumseg.blocking_error([1.0, 2.0], min_blocks=1)


def test_flow_boxes_are_the_grid_of_summary_jsons_qbar_j(h5_path):
    boxes = drumseg.flow_boxes
    assert boxes["count"] == len(drumseg.analyze(h5_path)["flow"]["transport"]["Qbar_j"])
    # The paper's subregions (its Section 3): 25 of L_x = 20 mm by L_z = 5 mm from the drum bottom.
    assert boxes == {"count": 25, "half_width_m": 0.01, "height_m": 0.005, "bottom_m": 0.0}


def test_period_mean_eulerian_needs_frames_spanning_whole_periods(tmp_path):
    # Frames 0.0123 s apart at 20 Hz: no cycle of whole periods. The estimate
    # says why; asked for, it is the command line's one-line error (exit 2).
    path = str(tmp_path / "bed.dump")
    write_dump(path, frames=30, period=0.0123)
    pm = drumseg.analyze(path, frame="drum")["flow"]["period-mean-eulerian"]
    assert pm["samples"] == 0 and "output.frame_interval" in pm["unavailable"]
    with pytest.raises(ValueError) as e:
        drumseg.analyze(path, frame="drum", flow="period-mean-eulerian")
    assert "output.frame_interval" in str(e.value)
    assert str(e.value) == cli_error("analyze", path, "--out", tmp_path / "o", "--frame", "drum",
                                     "--flow", "period-mean-eulerian")
    # 0.01 s apart: cycles of 5 frames (one period).
    write_dump(path, frames=30, period=0.01)
    pm = drumseg.analyze(path, frame="drum", from_=0.0)["flow"]["period-mean-eulerian"]
    assert pm["frames_per_cycle"] == 5 and pm["samples"] == 5 and "unavailable" not in pm


def test_bed_structure_of_a_layered_frame_with_known_species_means():
    # 4 planes inside the margins (5.2, 8.4, 11.6, 14.8 mm), 2 in them: 4 of 52 bins.
    y = np.repeat(0.002 + 0.0032 * np.arange(6), 50)
    x = np.tile(np.linspace(-0.02, 0.02, 50), 6)
    z = np.full_like(y, 0.03)
    species = np.where(np.arange(len(y)) % 2 == 0, drumseg.HEAVY, drumseg.LIGHT)
    x = np.where(species == drumseg.HEAVY, x + 0.005, x)
    s = drumseg.bed_structure(x, y, z, np.full_like(y, 0.002), species)
    assert s["layering_bins"] == 52
    assert s["gap_layering_contrast"] == pytest.approx(np.sqrt(52 / 4 - 1), abs=1e-12)
    expected = (x[species == drumseg.HEAVY].mean() - x[species == drumseg.LIGHT].mean()) / 0.05
    assert s["lateral_segregation_index"] == pytest.approx(expected, abs=1e-15)
    assert 0 <= s["crystalline_fraction"] <= 1
    with pytest.raises(ValueError):
        drumseg.bed_structure(x, y, z, np.full_like(y, 0.002), species, bin_width=0)


def test_analyze_reports_the_bed_structure(h5_path):
    s = drumseg.analyze(h5_path)["bed_structure"]
    for key in ("gap_layering_contrast", "mean_q6", "crystalline_fraction", "lateral_segregation_index"):
        assert s[key]["frames"] >= 1
    assert s["settings"]["min_solid_bonds"] == 7
