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
    for estimator in ("transport", "eulerian-lab", "eulerian-drum"):
        assert isinstance(module["flow"][estimator]["Qbar_j"], np.ndarray)
        assert len(module["flow"][estimator]["Qbar_j"]) == 25


def test_analyze_of_a_dump_with_options_is_its_summary_json(tmp_path):
    path = str(tmp_path / "bed.dump")
    write_dump(path, frames=30)
    module = drumseg.analyze(path, frame="drum", from_=0.1, to=0.3, blocks=4, theta_bins=12)
    cli = cli_summary(tmp_path, path, "--frame", "drum", "--from", 0.1, "--to", 0.3, "--blocks", 4,
                      "--theta-bins", 12)
    assert_same(module, cli)
    assert module["time"]["from"] == 0.1 and module["time"]["to"] == 0.3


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
