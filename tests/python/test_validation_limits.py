"""Regression tests of issue 12 (Engine and CLI, items 1, 6, 11): values that hung the engine,
`validate` saying ok where `fly` refused, errors blaming the wrong field, and nonsense accepted.

Each case runs `gustlab` as a subprocess with a time limit (a hang fails the test instead of
stalling the suite) and requires exit 2 with the field the user set named in the message.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PRESET = str(ROOT / "python" / "gustlab" / "presets" / "thesis-quad.toml")


def gustlab(*args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    try:
        return subprocess.run([sys.executable, "-m", "gustlab", *args], capture_output=True, text=True,
                              timeout=60, env=env)
    except subprocess.TimeoutExpired:
        pytest.fail(f"gustlab {' '.join(args)} still running after 60 s (hang)")


def refused(out: subprocess.CompletedProcess, field: str) -> None:
    assert out.returncode == 2, (out.returncode, out.stdout, out.stderr)
    assert "Traceback" not in out.stderr, out.stderr
    assert field in out.stderr, out.stderr


# --- item 1: hangs ---------------------------------------------------------------------------
def test_a_denormal_thrust_coefficient_is_refused_not_hung():
    refused(gustlab("validate", PRESET, "--set", "rotor.thrust_coefficient=5e-324"), "rotor.thrust_coefficient")


@pytest.mark.parametrize("arm", ["1e308", "1e200"])
def test_a_huge_tricopter_arm_is_refused_not_hung(arm):
    out = gustlab("fly", "--set", "airframe.rotors=3", "--set", "airframe.yaw_servo.enabled=true",
                  "--set", f"airframe.arm_length_m={arm}", "--seconds", "0.1")
    refused(out, "airframe.arm_length_m")


# --- item 6: validate and fly agree on the flight length ------------------------------------
LENGTHS = [
    pytest.param(["simulation.dt_s=0.05", "control.rate_hz=20", "run.telemetry_hz=20", "run.duration_s=0.01"],
                 "run.duration_s", id="0.01 s flight with dt 0.05 s"),
    pytest.param(["run.duration_s=1.0005"], "run.duration_s", id="not a multiple of dt"),
    pytest.param(["run.duration_s=1.005"], "run.duration_s", id="not a multiple of the telemetry period"),
    pytest.param(["run.duration_s=0.0001"], "run.duration_s", id="shorter than a step"),
    pytest.param(["run.duration_s=1e308"], "run.duration_s", id="1e308 s"),
    pytest.param(["run.duration_s=1e-300"], "run.duration_s", id="1e-300 s"),
]


@pytest.mark.parametrize("sets,field", LENGTHS)
def test_validate_refuses_what_fly_refuses(sets, field):
    args = [a for s in sets for a in ("--set", s)]
    refused(gustlab("validate", PRESET, *args), field)
    refused(gustlab("fly", "--config", PRESET, *args), field)


@pytest.mark.parametrize("seconds", ["1.0005", "1.005", "0.0001", "1e308"])
def test_fly_seconds_and_validate_seconds_are_the_same_check(seconds):
    refused(gustlab("validate", PRESET, "--seconds", seconds), "run.duration_s")
    refused(gustlab("fly", "--preset", "thesis-quad", "--seconds", seconds), "run.duration_s")


def test_a_flight_validate_accepts_is_flown():
    args = ["--set", "simulation.dt_s=0.05", "--set", "control.rate_hz=20", "--set", "run.telemetry_hz=20",
            "--set", "run.duration_s=0.1"]
    assert gustlab("validate", PRESET, *args).returncode == 0
    out = gustlab("fly", "--config", PRESET, *args)
    assert out.returncode == 0, out.stderr


# --- item 11: the right field is blamed, nonsense is refused ---------------------------------
@pytest.mark.parametrize("setting,field", [
    ("airframe.center_mass_kg=1e308", "airframe.center_mass_kg"),
    ("airframe.arm_length_m=1e15", "airframe.arm_length_m"),
    ("run.telemetry_hz=1e-300", "run.telemetry_hz"),
    ("aero.air_density_kg_m3=1e-300", "aero.air_density_kg_m3"),
])
def test_the_error_names_the_field_that_was_set(setting, field):
    refused(gustlab("validate", PRESET, "--set", setting), field)


def test_a_minimum_rotor_speed_above_hover_is_refused():
    # f450 hovers near 600 rad/s; at a minimum of 1000 rad/s it could only climb.
    f450 = str(ROOT / "python" / "gustlab" / "presets" / "f450.toml")
    out = gustlab("validate", f450, "--set", "rotor.speed_min_rad_s=1000", "--set", "rotor.speed_max_rad_s=1006")
    refused(out, "rotor.speed_min_rad_s")
    assert "hover speed" in out.stderr


def test_more_wind_components_than_the_limit_are_refused(tmp_path):
    cfg = tmp_path / "windy.toml"
    cfg.write_text('extends = "thesis-quad"\n' + '[[wind]]\ntype = "constant"\nvelocity_mps = [3.0, 0.0, 0.0]\n' * 3000)
    out = gustlab("validate", str(cfg))
    refused(out, "wind")
    assert "at most" in out.stderr
