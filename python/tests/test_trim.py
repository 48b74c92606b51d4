"""Vehicle.trim / Vehicle.linearize against `fdyn trim` / `fdyn linearize` (same functions)."""
import numpy as np
import pytest

import fdyn
from conftest import TILTROTOR, cli, read_json


@pytest.fixture(scope="module")
def tiltrotor():
    return fdyn.load_vehicle(TILTROTOR)


def test_vehicle_signals(tiltrotor):
    assert tiltrotor.type == "tiltrotor"
    assert tiltrotor.output_names[:3] == ["x_g", "y_g", "z_g"] and tiltrotor.output_units[7] == "deg"
    assert len(tiltrotor.state_names) == len(tiltrotor.state_units)
    assert "collective" in tiltrotor.input_names


def test_trim_equals_cli(tmp_path, tiltrotor):
    cli("trim", TILTROTOR, "--speed", "30", "--nacelle", "90", "--load-form", "revolution_average",
        "--json", tmp_path / "t.json", "--quiet")
    tr = tiltrotor.trim(speed=30, nacelle=90, load_form="revolution_average")
    assert tr.within_limits and tr.status == "ok" and tr.converged
    assert tr.details == read_json(tmp_path / "t.json")
    # Equilibrium (independent of the solver's own residual): xdot of the body states ~ 0.
    assert tr.residual < 1e-7


def test_trim_units_as_cli(tiltrotor):
    a = tiltrotor.trim(speed="108 km/h", nacelle="90 deg", load_form="revolution_average")
    b = tiltrotor.trim(speed=30, nacelle=90, load_form="revolution_average")
    assert np.array_equal(a.x, b.x) and np.array_equal(a.u, b.u)


def test_linearize_equals_cli(tmp_path, tiltrotor):
    cli("linearize", TILTROTOR, "--speed", "60", "--nacelle", "0", "--rigid", "--outputs", "alpha,V",
        "--json", tmp_path / "l.json", "--quiet")
    lm = tiltrotor.linearize(speed=60, nacelle=0, rigid=True, outputs=["alpha", "V"])
    j = read_json(tmp_path / "l.json")
    assert np.array_equal(lm.A, np.array(j["A"])) and np.array_equal(lm.B, np.array(j["B"]))
    assert np.array_equal(lm.C, np.array(j["C"])) and np.array_equal(lm.D, np.array(j["D"]))
    assert lm.state_names == [s["name"] for s in j["states"]]
    assert lm.input_names == [s["name"] for s in j["inputs"]] and lm.output_names == ["alpha", "V"]
    assert lm.output_units == ["deg", "m/s"]
    assert lm.A.shape == (len(lm.state_names), len(lm.state_names))
    assert lm.B.shape == (len(lm.state_names), len(lm.input_names))
    assert lm.details["modes"] == j["modes"]
