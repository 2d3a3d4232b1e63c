"""key.path=value overrides: nested values, list elements, TOML literals, bare strings, errors."""

import pytest

from gustlab.config import Scenario, load_preset
from gustlab.errors import ConfigError


@pytest.fixture
def quad() -> Scenario:
    return load_preset("thesis-quad")


def test_nested_values(quad):
    s = quad.with_overrides(["airframe.rotors=6", "airframe.tilt_deg=20.5", "ground.enabled=false",
                             "control.pid.rate.kp=30", "control.setpoint_position_m=[1, 2, 15]"])
    assert s.airframe.rotors == 6 and s.airframe.tilt_deg == 20.5 and s.ground.enabled is False
    assert (s.control.pid.rate.kp, s.control.pid.rate.ki) == (30.0, 5.0)
    assert s.control.setpoint_position_m == (1.0, 2.0, 15.0)
    assert quad.airframe.rotors == 4  # the original is unchanged


def test_list_elements(quad):
    s = quad.with_overrides(["wind[0].intensity=2", "control.setpoint_position_m[2]=20"])
    assert s.wind[0].intensity == 2.0 and s.control.setpoint_position_m == (0.0, 0.0, 20.0)
    s = quad.with_overrides('wind[1]={type = "constant", velocity_mps = [3, 0, 0]}')
    assert s.wind[1].type == "constant" and len(s.wind) == 2
    s = quad.with_overrides(["wind=[]"])
    assert s.wind == ()


def test_strings_bare_and_quoted(quad):
    assert quad.with_overrides(["fidelity=physical"]).fidelity == "physical"
    assert quad.with_overrides(['fidelity="physical"']).fidelity == "physical"
    assert quad.with_overrides(["meta.name=my run"]).meta.name == "my run"
    assert quad.with_overrides(["airframe.spin={explicit = [1, 1, -1, -1]}"]).airframe.spin.explicit == (1, 1, -1, -1)


def test_table_value_merges(quad):
    s = quad.with_overrides(["control.thesis_pid.attitude={kp = 3}"])
    assert (s.control.thesis_pid.attitude.kp, s.control.thesis_pid.attitude.kd) == (3.0, 100.0)


@pytest.mark.parametrize("item,field", [
    ("airframe.rotorz=6", "airframe.rotorz"),
    ("airfram.rotors=6", "airfram"),
    ("wind[0].intensityy=2", "wind[0].intensityy"),
    ("wind[5].intensity=2", "wind[5].intensity"),
    ("airframe.rotors.x=1", "airframe.rotors.x"),
    ("airframe.rotors=13", "airframe.rotors"),
    ("airframe.rotors=six", "airframe.rotors"),
    ("wind[0].intensity=nan", "wind[0].intensity"),
    ("control.rate_hz=300", "control.rate_hz"),
    ("airframe.rotors=", "airframe.rotors"),
])
def test_bad_overrides_name_the_path(quad, item, field):
    with pytest.raises(ConfigError) as e:
        quad.with_overrides([item])
    assert field in str(e.value)


def test_unknown_path_lists_valid_keys(quad):
    with pytest.raises(ConfigError) as e:
        quad.with_overrides(["airframe.rotorz=6"])
    assert "did you mean `rotors`" in str(e.value) and "arm_length_m" in e.value.allowed


@pytest.mark.parametrize("item", ["", "=", "=3", "airframe", "airframe..rotors=3", "wind[x].a=1", "a b=1",
                                  "airframe.rotors[=1"])
def test_malformed_overrides(quad, item):
    with pytest.raises(ConfigError):
        quad.with_overrides([item])
