"""drumseg.theory against `drumseg theory --json`: the same numbers, the
table as columns, the same one-line errors."""
import numpy as np
import pytest

import drumseg
from conftest import assert_same, cli_error, cli_json, run_cli


def as_cli(module_table):
    """The module's table with its columns turned back into `theory --json`'s rows."""
    d = dict(module_table)
    cols = d.pop("table")
    n = len(cols["Phi"])
    rows = [{k: (v[i].item() if isinstance(v[i], np.generic) else v[i]) for k, v in cols.items()} for i in range(n)]
    return d, rows


@pytest.mark.parametrize("mu,gamma,Phi", [(0.28, 2.4, "0.1,0.35,0.5,0.62,0.9"), (0.1, 3.0, "0.2,0.75"), (1.5, 0.5, "0")])
def test_table_equals_the_command_line(mu, gamma, Phi):
    module = drumseg.theory.table(mu, gamma, [float(p) for p in Phi.split(",")])
    cli = cli_json("theory", "--json", "--mu", mu, "--gamma", gamma, "--Phi", Phi)
    rest, rows = as_cli(module)
    cli_rows = cli.pop("table")
    assert_same(rest, cli)
    assert rows == cli_rows
    assert isinstance(module["table"]["Fbar_over_mg"], np.ndarray)
    assert module["table"]["direction"].dtype.kind == "U"


def test_default_table_is_the_command_lines_default():
    module = drumseg.theory.table()
    cli = cli_json("theory", "--json")
    assert np.array_equal(module["table"]["Phi"], [r["Phi"] for r in cli["table"]])
    assert np.array_equal(module["table"]["Fbar_over_mg"], [r["Fbar_over_mg"] for r in cli["table"]])
    assert len(module["table"]["Phi"]) == 101


def test_density_keywords_reach_the_buoyancy():
    module = drumseg.theory.table(0.28, 2.4, [0.5], rho_heavy=8000, rho_light=1000, diameter=0.003, g=9.81)
    cli = cli_json("theory", "--json", "--Phi", "0.5", "--rho-heavy", 8000, "--rho-light", 1000,
                   "--diameter", 0.003, "--g", 9.81)
    assert_same(module["buoyancy"], cli["buoyancy"])
    assert module["table"]["drive_to_buoyancy"][0] == cli["table"][0]["drive_to_buoyancy"]


def test_zero_crossings_are_where_the_drive_changes_sign():
    z = drumseg.theory.zero_crossings(0.28, 2.4)
    cli = cli_json("theory", "--json", "--mu", 0.28, "--gamma", 2.4, "--Phi", "0.5")
    assert_same(z["Phi"], cli["zero_crossings_Phi"])
    assert_same(z["phi_rad"], cli["zero_crossings_phi_rad"])
    assert len(z["Phi"]) >= 1
    for Phi in z["Phi"]:
        t = drumseg.theory.table(0.28, 2.4, [Phi - 1e-4, Phi + 1e-4])["table"]["Fbar_over_mg"]
        assert t[0] * t[1] < 0


@pytest.mark.parametrize("kwargs,args", [
    (dict(mu=11.0), ["--mu", "11"]),
    (dict(gamma=0.0), ["--gamma", "0"]),
    (dict(Phi=[0.5, 1.5]), ["--Phi", "0.5,1.5"]),
    (dict(rho_heavy=2000.0), ["--rho-heavy", "2000"]),
    (dict(diameter=1.0), ["--diameter", "1"]),
])
def test_bad_values_raise_value_error_with_the_command_lines_message(kwargs, args):
    with pytest.raises(ValueError) as e:
        drumseg.theory.table(**kwargs)
    assert str(e.value) == cli_error("theory", *args)


def test_zero_crossings_reject_bad_gamma():
    with pytest.raises(ValueError, match=r"gamma = -1 is out of range"):
        drumseg.theory.zero_crossings(0.28, -1.0)


def test_submodule_imports_by_name():
    from drumseg.theory import table
    assert table is drumseg.theory.table


def test_version_is_the_command_lines():
    code, out, _ = run_cli("--version")
    assert code == 0
    assert out.strip() == f"drumseg {drumseg.__version__}"


def test_defaults_are_the_command_lines():
    """The keyword defaults are the theory table's (the paper's drum and grains), as `drumseg theory`."""
    module = drumseg.theory.table(Phi=[0.5])
    cli = cli_json("theory", "--json", "--Phi", "0.5")
    assert module["parameters"] == cli["parameters"]
    # The paper's drum (2R = 100 mm), g, and the grains of reference/parameters.md.
    assert module["parameters"] == {"rho_heavy": 7900.0, "rho_light": 2500.0, "diameter_m": 0.004, "g": 9.8,
                                    "R_m": 0.05}
    assert (module["mu"], module["gamma"]) == (0.28, 2.4)
