"""``to_core_json()`` carries every key of config.rs, in serde's representation.

KEY_TREE is written out by hand from crates/gustlab-core/src/config.rs (struct fields and enum
variants); keep it in sync when config.rs changes.
"""

import json

from gustlab.config import load_preset

GAIN = {"kp", "ki", "kd"}
KEY_TREE = {
    "fidelity": None,
    "airframe": {
        "rotors": None, "arm_length_m": None, "tilt_deg": None, "cant_deg": None, "spin": None,
        "rotor_height_m": None, "center_mass_kg": None, "arm_mass_kg": None, "mass_mode": None,
        "total_mass_kg": None, "payload_kg": None, "body_size_m": None,
        "yaw_servo": {"enabled": None, "rotor": None, "max_angle_deg": None, "time_constant_s": None},
    },
    "rotor": {
        "thrust_coefficient": None, "torque_coefficient": None, "motor_time_constant_s": None,
        "speed_min_rad_s": None, "speed_max_rad_s": None, "prop_radius_m": None, "drag_coefficient": None,
        "ground_effect": None,
    },
    "aero": {"drag_linear": None, "drag_quadratic": None, "angular_damping": None, "air_density_kg_m3": None},
    "thesis_model": {
        "frame_rate_hz": None, "linear_damping_per_s": None, "angular_damping_per_s": None,
        "thrust_max_n": None, "torque_per_unit_nm": None, "torque_input_max": None,
    },
    "wind": "list",
    "control": {
        "controller": None, "rate_hz": None, "keep_attitude": None, "keep_altitude": None,
        "keep_position": None, "setpoint_position_m": None, "setpoint_yaw_deg": None, "max_tilt_deg": None,
        "max_yaw_rate_deg_s": None,
        "pid": {
            "position": GAIN, "altitude": GAIN, "attitude": GAIN, "yaw": GAIN, "rate": GAIN, "yaw_rate": GAIN,
            "derivative_cutoff_hz": None, "max_horizontal_accel_mps2": None, "max_rate_rad_s": None,
            "integral_limit_fraction": None,
        },
        "thesis_pid": {"attitude": GAIN, "altitude": GAIN, "position": GAIN, "yaw": GAIN},
    },
    "initial": {"position_m": None, "velocity_mps": None, "attitude_deg": None, "body_rates_rad_s": None,
                "rotors_at_hover": None},
    "ground": {"enabled": None, "crash_speed_mps": None, "crash_tilt_deg": None},
    "failures": "list",
    "simulation": {"dt_s": None, "integrator": None, "gravity_mps2": None},
}
WIND_KEYS = {
    "thesis": {"type", "direction_deg", "intensity", "direction_fluctuation", "intensity_fluctuation",
               "speed_per_intensity_mps", "noise_rate_per_s"},
    "constant": {"type", "velocity_mps"},
    "gust": {"type", "amplitude_mps", "direction_deg", "start_s", "rise_time_s", "hold"},
    "dryden": {"type", "wind_speed_20ft_mps", "direction_deg", "altitude_m", "min_airspeed_mps"},
}
FAILURE_KEYS = {"rotor", "time_s", "thrust_fraction"}


def _check(tree, data, path=""):
    if isinstance(tree, set):
        assert set(data) == tree, path
        return
    assert set(data) == set(tree), f"{path}: {sorted(set(data) ^ set(tree))}"
    for k, sub in tree.items():
        if isinstance(sub, (dict, set)):
            _check(sub, data[k], f"{path}.{k}")
        elif sub == "list":
            assert isinstance(data[k], list), f"{path}.{k}"


def _full_scenario():
    return load_preset("thesis-quad").with_overrides([
        "wind[1]={type = \"constant\", velocity_mps = [1.0, 2.0, 0.0]}",
        "wind[2]={type = \"gust\", amplitude_mps = 5.0, direction_deg = 90.0, start_s = 3.0, rise_time_s = 1.0,"
        " hold = false}",
        "wind[3]={type = \"dryden\", wind_speed_20ft_mps = 4.0, direction_deg = 0.0, altitude_m = -1.0,"
        " min_airspeed_mps = 0.5}",
        "failures=[{rotor = 2, time_s = 10.0, thrust_fraction = 0.5}]",
        "airframe.spin={explicit = [1, -1, 1, -1]}",
    ])


def test_core_json_has_every_config_rs_key():
    data = json.loads(_full_scenario().to_core_json())
    _check(KEY_TREE, data)
    assert [w["type"] for w in data["wind"]] == ["thesis", "constant", "gust", "dryden"]
    for w in data["wind"]:
        assert set(w) == WIND_KEYS[w["type"]]
    assert set(data["failures"][0]) == FAILURE_KEYS


def test_serde_representations():
    data = json.loads(_full_scenario().to_core_json())
    assert data["fidelity"] == "thesis"
    assert data["control"]["controller"] == "thesis-pid"
    assert data["simulation"]["integrator"] == "rk4"
    assert data["airframe"]["mass_mode"] == "parts"
    assert data["airframe"]["spin"] == {"explicit": [1, -1, 1, -1]}
    assert json.loads(load_preset("thesis-quad").to_core_json())["airframe"]["spin"] == "alternating"
    assert isinstance(data["airframe"]["rotors"], int) and isinstance(data["airframe"]["yaw_servo"]["rotor"], int)
    assert isinstance(data["failures"][0]["rotor"], int)
    assert "meta" not in data and "run" not in data


def test_semi_implicit_and_open_loop_spellings():
    s = load_preset("thesis-quad").with_overrides(["simulation.integrator=semi_implicit",
                                                   "control.controller=open-loop",
                                                   "airframe.mass_mode=constant_total"])
    data = json.loads(s.to_core_json())
    assert data["simulation"]["integrator"] == "semi_implicit"
    assert data["control"]["controller"] == "open-loop"
    assert data["airframe"]["mass_mode"] == "constant_total"
