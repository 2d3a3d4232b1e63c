"""Specific, readable ConfigError messages: field, value, allowed."""

import pickle

import pytest

from gustlab.config import SimConfig, load_preset, load_scenario, loads_scenario
from gustlab.errors import ConfigError, GustlabError, SimulationError


def err(data) -> ConfigError:
    with pytest.raises(ConfigError) as e:
        load_scenario(data)
    return e.value


def test_error_tree():
    assert issubclass(ConfigError, GustlabError) and issubclass(SimulationError, GustlabError)
    e = ConfigError("airframe.rotors", 13, "3 ≤ rotors ≤ 12")
    assert str(e) == "airframe.rotors = 13: allowed 3 ≤ rotors ≤ 12"
    assert pickle.loads(pickle.dumps(e)).problems == e.problems


def test_rotors_13():
    e = err({"airframe": {"rotors": 13}})
    assert (e.field, e.value, e.allowed) == ("airframe.rotors", 13, "3 ≤ rotors ≤ 12")
    assert str(e) == "airframe.rotors = 13: allowed 3 ≤ rotors ≤ 12"


def test_tilt_nan_from_toml():
    with pytest.raises(ConfigError) as e:
        loads_scenario("[airframe]\ntilt_deg = nan\n")
    assert str(e.value) == "airframe.tilt_deg = nan: not a finite number; allowed a finite number, -60 ≤ tilt_deg ≤ 60"


@pytest.mark.parametrize("bad", [float("inf"), float("-inf"), float("nan")])
def test_non_finite_rejected_in_vectors(bad):
    e = err({"control": {"setpoint_position_m": [0.0, bad, 15.0]}})
    assert e.field == "control.setpoint_position_m[1]"


def test_unknown_key_suggests():
    e = err({"airframe": {"rotorz": 6}})
    assert e.field == "airframe.rotorz"
    assert "unknown key (did you mean `rotors`?)" in str(e)
    assert "rotors, arm_length_m" in e.allowed


def test_control_rate_must_divide_physics_rate():
    e = err({"control": {"rate_hz": 300.0}})
    assert e.field == "control.rate_hz" and e.value == 300.0
    assert "1000 Hz" in str(e) and "500" in e.allowed
    # dt-dependent: 300 Hz is fine at dt = 1/3000 s? No (3000/300 = 10 is; 1/dt must be exact).
    load_scenario({"simulation": {"dt_s": 0.002}, "control": {"rate_hz": 250.0}, "run": {"telemetry_hz": 100.0}})
    e = err({"simulation": {"dt_s": 0.002}, "control": {"rate_hz": 1000.0}})
    assert e.field == "control.rate_hz"


def test_telemetry_rate_must_divide_physics_rate():
    e = err({"run": {"telemetry_hz": 3000.0}})
    assert e.field == "run.telemetry_hz"


def test_tricopter_without_yaw_servo():
    e = err({"airframe": {"rotors": 3}})
    assert e.field == "airframe.yaw_servo.enabled" and e.value is False
    assert "tricopter" in str(e) and "servo" in str(e)
    load_scenario({"airframe": {"rotors": 3, "yaw_servo": {"enabled": True}}})


def test_several_problems_each_on_its_own_line():
    e = err({"airframe": {"rotors": 13, "tilt_deg": 90.0}, "rotor": {"prop_radius_m": -1.0}})
    assert set(e.fields) == {"airframe.rotors", "airframe.tilt_deg", "rotor.prop_radius_m"}
    assert len(str(e).splitlines()) == 3


def test_bools_and_strings_are_not_numbers():
    assert err({"airframe": {"rotors": True}}).field == "airframe.rotors"
    assert err({"airframe": {"rotors": "6"}}).field == "airframe.rotors"
    assert err({"airframe": {"rotors": 6.0}}).field == "airframe.rotors"
    assert err({"airframe": {"arm_length_m": "0.2"}}).field == "airframe.arm_length_m"
    assert err({"airframe": {"arm_length_m": False}}).field == "airframe.arm_length_m"
    assert err({"ground": {"enabled": 1}}).field == "ground.enabled"


def test_wind_errors_name_the_element():
    base = load_preset("thesis-quad").to_dict()
    base["wind"][0]["intensity"] = 200.0
    e = err(base)
    assert e.field == "wind[0].intensity" and "0 ≤ intensity ≤ 100" in e.allowed
    assert err({"wind": [{"type": "tornado"}]}).field == "wind[0].type"
    assert err({"wind": [{"velocity_mps": [1, 0, 0]}]}).field == "wind[0].type"
    e = err({"wind": [{"type": "constant", "velocity_mps": [1, 0, 0], "gusty": True}]})
    assert e.field == "wind[0].gusty"


def test_cross_checks_match_validate_rs():
    assert err({"rotor": {"speed_min_rad_s": 900.0}}).field == "rotor.speed_max_rad_s"
    assert err({"airframe": {"mass_mode": "constant_total", "total_mass_kg": 0.1}}).field == "airframe.total_mass_kg"
    assert err({"airframe": {"spin": {"explicit": [1, -1, 1]}}}).field == "airframe.spin"
    assert err({"airframe": {"spin": {"explicit": [1, 2, 1, -1]}}}).field == "airframe.spin"
    assert err({"airframe": {"yaw_servo": {"enabled": True, "rotor": 5}}}).field == "airframe.yaw_servo.rotor"
    assert err({"initial": {"position_m": [0, 0, -0.5]}}).field == "initial.position_m[2]"
    load_scenario({"initial": {"position_m": [0, 0, -0.5]}, "ground": {"enabled": False}})
    assert err({"failures": [{"rotor": 5, "time_s": 1.0, "thrust_fraction": 0.0}]}).field == "failures[0].rotor"
    assert err({"failures": [{"rotor": 0, "time_s": 1.0, "thrust_fraction": 0.0}]}).field == "failures[0].rotor"
    assert err({"run": {"measure_start_s": 30.0}}).field == "run.measure_start_s"
    # a disabled servo is not range-checked (as in validate.rs)
    load_scenario({"airframe": {"yaw_servo": {"enabled": False, "max_angle_deg": 0.0}}})


def test_toml_syntax_error_names_file_and_line(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("[airframe]\nrotors = = 4\n", encoding="utf-8")
    with pytest.raises(ConfigError) as e:
        load_scenario(p)
    prob = e.value.problems[0]
    assert prob.field == str(p) and prob.line == 2 and prob.value == "rotors = = 4"
    assert f"{p}:2:" in str(e.value) and "invalid TOML" in str(e.value)


def test_file_errors_name_the_file(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text("[airframe]\nrotors = 2\n", encoding="utf-8")
    with pytest.raises(ConfigError) as e:
        load_scenario(p)
    assert e.value.field == "airframe.rotors" and str(p) in str(e.value)
    with pytest.raises(ConfigError):
        load_scenario(tmp_path / "missing.toml")


def test_direct_construction_raises_config_error():
    with pytest.raises(ConfigError) as e:
        SimConfig(airframe={"rotors": 2})
    assert e.value.field == "airframe.rotors"
    with pytest.raises(ConfigError):
        SimConfig.model_validate({"fidelity": "thesys"})
