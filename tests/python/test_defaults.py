"""Defaults of every model equal the Rust ``Default`` impls in crates/gustlab-core/src/config.rs.

The expected values are written out by hand from config.rs; keep them in sync with it.
"""

import json

from gustlab.config import Meta, Run, Scenario, SimConfig

GAINS = lambda kp, ki, kd: {"kp": kp, "ki": ki, "kd": kd}  # noqa: E731

RUST_DEFAULTS = {
    "fidelity": "physical",
    "airframe": {
        "rotors": 4,
        "arm_length_m": 0.15,
        "tilt_deg": 0.0,
        "cant_deg": 0.0,
        "spin": "alternating",
        "rotor_height_m": 0.0,
        "center_mass_kg": 0.2,
        "arm_mass_kg": 0.125,
        "mass_mode": "parts",
        "total_mass_kg": 0.5,
        "payload_kg": 0.0,
        "body_size_m": [0.10, 0.10, 0.05],
        "yaw_servo": {"enabled": False, "rotor": 1, "max_angle_deg": 30.0, "time_constant_s": 0.02},
    },
    "rotor": {
        "thrust_coefficient": 1.0e-5,
        "torque_coefficient": 1.6e-7,
        "motor_time_constant_s": 0.03,
        "speed_min_rad_s": 0.0,
        "speed_max_rad_s": 900.0,
        "prop_radius_m": 0.1,
        "drag_coefficient": 0.0,
        "ground_effect": False,
    },
    "aero": {
        "drag_linear": [0.0, 0.0, 0.0],
        "drag_quadratic": [0.05, 0.05, 0.08],
        "angular_damping": [2.0e-4, 2.0e-4, 2.0e-4],
        "air_density_kg_m3": 1.225,
    },
    "thesis_model": {
        "frame_rate_hz": 50.0,
        "linear_damping_per_s": 0.5,
        "angular_damping_per_s": 1.0,
        "thrust_max_n": 10.0,
        "torque_per_unit_nm": 0.002,
        "torque_input_max": 100.0,
    },
    "wind": [],
    "control": {
        "controller": "pid",
        "rate_hz": 500.0,
        "keep_attitude": True,
        "keep_altitude": True,
        "keep_position": True,
        "setpoint_position_m": [0.0, 0.0, 15.0],
        "setpoint_yaw_deg": 0.0,
        "max_tilt_deg": 25.0,
        "max_yaw_rate_deg_s": 90.0,
        "pid": {
            "position": GAINS(1.0, 0.05, 1.6),
            "altitude": GAINS(4.0, 0.5, 3.0),
            "attitude": GAINS(8.0, 0.0, 0.0),
            "yaw": GAINS(3.0, 0.0, 0.0),
            "rate": GAINS(25.0, 5.0, 0.0),
            "yaw_rate": GAINS(10.0, 1.0, 0.0),
            "derivative_cutoff_hz": 20.0,
            "max_horizontal_accel_mps2": 6.0,
            "max_rate_rad_s": 6.0,
            "integral_limit_fraction": 0.5,
        },
        "thesis_pid": {
            "attitude": GAINS(2.0, 0.001, 100.0),
            "altitude": GAINS(2.0, 0.001, 50.0),
            "position": GAINS(5.0, 0.0, 50.0),
            "yaw": GAINS(0.0, 0.0, 0.0),
        },
    },
    "initial": {
        "position_m": [0.0, 0.0, 0.0],
        "velocity_mps": [0.0, 0.0, 0.0],
        "attitude_deg": [0.0, 0.0, 0.0],
        "body_rates_rad_s": [0.0, 0.0, 0.0],
        "rotors_at_hover": False,
    },
    "ground": {"enabled": True, "crash_speed_mps": 3.0, "crash_tilt_deg": 60.0},
    "failures": [],
    "simulation": {"dt_s": 0.001, "integrator": "rk4", "gravity_mps2": 9.81},
}


def _types_equal(a, b):
    """Equal values *and* the same JSON types (a float stays a float, an int an int)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_types_equal(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(_types_equal(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


def test_sim_config_defaults_equal_rust_defaults():
    assert SimConfig().to_core_dict() == RUST_DEFAULTS
    assert _types_equal(json.loads(SimConfig().to_core_json()), RUST_DEFAULTS)


def test_scenario_defaults_are_sim_defaults_plus_meta_and_run():
    s = Scenario()
    assert s.sim_config.to_core_dict() == RUST_DEFAULTS
    assert s.run.to_dict() == {"duration_s": 30.0, "seed": 1, "telemetry_hz": 100.0, "measure_start_s": 0.0}
    assert s.meta == Meta()
    assert Run().duration_s == 30.0


def test_every_field_documents_its_unit():
    from gustlab.config import models, scenario

    seen = set()

    def visit(cls):
        if cls in seen:
            return
        seen.add(cls)
        for name, info in cls.model_fields.items():
            assert info.description and "[" in info.description and info.description.endswith("]"), (
                f"{cls.__name__}.{name} lacks a description with [unit]"
            )

    for cls in [scenario.Scenario, scenario.Meta, scenario.Run, models.SimConfig, *_all_sections()]:
        visit(cls)
    assert len(seen) >= 20


def _all_sections():
    from gustlab.config._base import Section

    out, todo = [], list(Section.__subclasses__())
    while todo:
        c = todo.pop()
        out.append(c)
        todo.extend(c.__subclasses__())
    return out


def test_models_are_frozen_and_hashable():
    s = Scenario()
    assert hash(s) == hash(Scenario())
    from gustlab.errors import ConfigError
    import pytest

    with pytest.raises(ConfigError):
        s.airframe.rotors = 6  # type: ignore[misc]
