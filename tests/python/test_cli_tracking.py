"""Tracking a reference with the se3 controller from the command line, as a user types it, and
the messages for a reference or controller that cannot be."""

import json
import subprocess
import sys

import numpy as np
import pyarrow.parquet as pq
import pytest

import gustlab as gl


def gustlab(*args):
    return subprocess.run([sys.executable, "-m", "gustlab", *args], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("controller", ["se3", "indi", "pid"])
def test_fly_tracks_the_figure_eight_and_records_the_reference(tmp_path, controller):
    out = gustlab("fly", "--preset", "f450", "--set", f"control.controller={controller}", "--set",
                  "reference.type=lemniscate", "--set", "reference.start_s=8", "--seconds", "30",
                  "--out", str(tmp_path), "--json")
    assert out.returncode == 0, out.stderr
    t = pq.read_table(tmp_path / "telemetry.parquet").to_pandas()
    for col in ["ref_x_m", "ref_y_m", "ref_z_m", "track_pos_m", "track_att_rad"]:
        assert col in t.columns
    before, flying = t[t.t_s < 8.0], t[t.t_s >= 12.0]
    # Before start_s the reference is the set-point; then it traces the figure-8 of half-length 2 m.
    assert np.allclose(before[["ref_x_m", "ref_y_m", "ref_z_m"]].to_numpy(), [0.0, 0.0, 15.0])
    assert flying.ref_x_m.max() > 1.9 and flying.ref_x_m.min() < -1.9 and flying.ref_y_m.abs().max() > 0.9
    # The vehicle follows it: δ_pos is the L1 error against the reference, track_pos_m its distance.
    assert np.allclose(t.delta_pos_m, (t.x_m - t.ref_x_m).abs() + (t.y_m - t.ref_y_m).abs(), atol=1e-9)
    rms = float(np.sqrt((flying.track_pos_m ** 2).mean()))
    assert rms < 0.15, rms
    assert json.loads(out.stdout)["crashed"] == 0


def test_indi_holds_the_f450_in_a_wind_step_where_pid_is_pushed_off():
    # The 60 s flight of the README: the F450 in a 6 m/s wind that rises over 0.5 s at t = 10 s and
    # stays (a held 1 − cos gust). The pid learns the drag in its integrator; indi cancels it from
    # the measured acceleration (engine test: 4.9 cm against 36.5 cm peak).
    peak = {}
    for c in ["indi", "pid"]:
        sc = gl.load_preset("f450").with_updates({"control": {"controller": c}, "wind": [
            {"type": "gust", "amplitude_mps": 6.0, "direction_deg": 0.0, "start_s": 10.0, "rise_time_s": 0.5,
             "hold": True}]})
        r = gl.Simulator(sc, n=1, seed=1).run(60.0)
        keep = r.channel("t_s")[0] >= 10.0
        assert not r.crashed.any(), c
        peak[c] = float(r.channel("delta_pos_m")[0][keep].max())
    assert peak["indi"] < 0.25 * peak["pid"], peak


def test_se3_tracks_better_than_pid_in_still_air():
    rms = {}
    for c in ["se3", "pid"]:
        sc = gl.load_preset("f450").with_updates(
            {"control": {"controller": c}, "reference": {"type": "lemniscate", "start_s": 8.0}, "wind": []})
        assert sc.wind == ()
        r = gl.Simulator(sc, n=1, seed=1).run(30.0)
        keep = r.channel("t_s")[0] >= 12.0
        rms[c] = float(np.sqrt((r.channel("track_pos_m")[0][keep] ** 2).mean()))
    # Both feed the reference forward; se3 also its jerk (the desired body rates) and tracks the
    # attitude on SO(3): 1.8 cm against 5.2 cm when measured.
    assert rms["se3"] < 0.5 * rms["pid"], rms
    assert rms["se3"] < 0.03, rms


@pytest.mark.parametrize(
    "sets, needles",
    [
        (["control.controller=lqr"], ["control.controller", "lqr", "se3", "thesis-pid"]),
        (["reference.type=spiral"], ["reference.type", "spiral", "lemniscate", "waypoints"]),
        (["reference.type=circle", "reference.period_s=1"],
         ["reference.period_s = 1", "tilt limit", "control.max_tilt_deg"]),
        (["reference.radius_m=-1"], ["reference.radius_m", "-1"]),
        (["reference.type=waypoints"], ["reference.waypoints", "at least one"]),
        (["control.se3.attitude_kr=-5"], ["control.se3.attitude_kr", "-5"]),
        (["control.controller=indi", "control.indi.filter_cutoff_hz=300"],
         ["control.indi.filter_cutoff_hz", "300", "control.rate_hz = 500"]),
        (["control.indi.filter_cutoff_hz=-1"], ["control.indi.filter_cutoff_hz", "-1"]),
    ],
)
def test_a_reference_or_controller_that_cannot_be_is_refused_by_name(sets, needles):
    args = ["fly", "--preset", "f450", "--seconds", "1"]
    for s in sets:
        args += ["--set", s]
    out = gustlab(*args)
    assert out.returncode == 2, (out.returncode, out.stdout, out.stderr)
    for n in needles:
        assert n in out.stderr, (n, out.stderr)
    assert "Traceback" not in out.stderr


def test_help_names_the_controllers_and_references_the_schema_has():
    from gustlab.config import engine_schema

    out = gustlab("--help")
    assert out.returncode == 0
    for c in engine_schema.controllers():
        assert c["name"] in out.stdout, c["name"]
    for r in engine_schema.spec("ReferenceConfig", "type")["values"]:
        assert r in out.stdout, r
